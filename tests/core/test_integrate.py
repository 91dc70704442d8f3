"""The Runge-Kutta loop against conservation laws: energy, linear and angular momentum.

A conservative linkage (joint springs about the natural angles, neck and
shoulder springs, no stops, dampers, friction or muscles) moving freely must
keep its total energy; without gravity also its linear momentum, and its
angular momentum about the inertial origin. Fourth-order Runge-Kutta at
dt = 0.1 ms on motions with rates of a few rad/s leaves an energy error of
order (omega dt)^4 per unit time: far below the 1e-6 asked.
"""

import numpy as np
import pytest

import mvma2d
from mvma2d.core import layout as L
from mvma2d.core import linkage as cl
from mvma2d.pack import pack
from mvma2d.simulate import KernelRun, vehicle_history
from tests.conftest import DECKS


def conservative_model(gravity=True, dt=1e-4, end=0.2, seed=3):
    deck = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
    deck.controls.integration_step = dt * 1e3
    deck.controls.output_step = dt * 1e3 * 10
    deck.controls.end_time = end * 1e3
    m = pack(deck)
    f = m.forces
    f.joints[:, [L.J_STOP_LINEAR, L.J_STOP_QUADRATIC, L.J_STOP_CUBIC, L.J_FRICTION, L.J_VISCOUS]] = 0.0
    f.joints[:, L.J_ELASTIC] = 20.0          # N-m/rad at every joint: conservative springs
    f.neck[:, L.NA_DAMPING] = 0.0
    f.shoulder[L.SH_DAMPING] = 0.0
    f.shoulder[L.SH_RESTITUTION] = 1.0
    f.muscles[:] = 0.0
    if not gravity:
        m.linkage[L.P_GRAVITY] = 0.0
    rng = np.random.default_rng(seed)
    qd = m.qd0.copy()
    qd[L.X2] = qd[L.Z2] = 0.0   # no common translation: energy is the linkage's own motion
    qd[L.TH1:L.THN + 1] += rng.uniform(-3, 3, 9)   # rad/s
    qd[L.LN] += 0.05
    qd[L.XS] += 0.1
    qd[L.ZS] -= 0.1
    return m, qd


def integrate(m, qd0):
    tc = m.time
    c = m.contacts  # free motion: no interactions
    c.pairs = np.zeros((0, 2), dtype=np.int64)
    c.body_pairs = np.zeros((0, 2), dtype=np.int64)
    m.qd0 = qd0
    run = KernelRun(m, vehicle_history(m, tc.start + np.arange(2 * tc.n_steps + 1) * (0.5 * tc.step)))
    run.advance(0, tc.n_steps + 1)
    assert run.status[0] == L.ST_OK, run.status
    return run.rec_y[:, :L.NQ], run.rec_y[:, L.NQ:2 * L.NQ], run.rec_qdd


def energy(m, q, qd):
    """Kinetic + gravity + spring energy of every recorded row [J]."""
    f = m.forces
    out = np.empty(len(q))
    M = np.empty((L.NQ, L.NQ))
    h = np.empty(L.NQ)
    pos = np.empty((cl.NP, 2))
    jac = np.zeros((cl.NP, 2, L.NQ))
    gam = np.empty((cl.NP, 2))
    psi = np.empty(L.NJ)
    psid = np.empty(L.NJ)
    masses = np.zeros(cl.NP)
    cl.point_masses(m.linkage, masses)
    for k in range(len(q)):
        cl.mass_matrix(m.linkage, q[k], qd[k], M, h)
        cl.kinematics(m.linkage, q[k], qd[k], pos, jac, gam)
        cl.relative_angles(q[k], qd[k], psi, psid)
        kinetic = 0.5 * qd[k] @ M @ qd[k]
        gravity = -m.linkage[L.P_GRAVITY] * (masses @ pos[:, 1])
        joints = 0.5 * np.sum(f.joints[:8, L.J_ELASTIC] * (psi - f.joints[:8, L.J_NATURAL]) ** 2)
        d = q[k, L.LN] - f.reference[L.MS_NECK_AXIAL]
        row = f.neck[0] if d > 0 else f.neck[1]
        neck = row[0] * d**2 / 2 + row[1] * abs(d) ** 3 / 3 + row[2] * d**4 / 4
        r = np.hypot(q[k, L.XS], q[k, L.ZS])
        e = max(0.0, r - f.shoulder[L.SH_RADIUS])
        shoulder = (f.shoulder[L.SH_LINEAR] * r**2 / 2 + f.shoulder[L.SH_QUADRATIC] * e**3 / 3
                    + f.shoulder[L.SH_CUBIC] * e**4 / 4)
        out[k] = kinetic + gravity + joints + neck + shoulder
    return out


def momentum(m, q, qd):
    """Linear momentum (2) and angular momentum about the origin of every row."""
    pos = np.empty((cl.NP, 2))
    jac = np.zeros((cl.NP, 2, L.NQ))
    gam = np.empty((cl.NP, 2))
    masses = np.zeros(cl.NP)
    cl.point_masses(m.linkage, masses)
    inertia = m.linkage[L.P_INERTIA:L.P_INERTIA + 8]
    lin = np.empty((len(q), 2))
    ang = np.empty(len(q))
    for k in range(len(q)):
        cl.kinematics(m.linkage, q[k], qd[k], pos, jac, gam)
        v = jac @ qd[k]
        lin[k] = masses @ v
        # counterclockwise as drawn (x right, z down) is -(x vz - z vx) in (x, z) components
        ang[k] = np.sum(masses * (pos[:, 1] * v[:, 0] - pos[:, 0] * v[:, 1])) + inertia @ qd[k, L.TH1:L.TH1 + 8]
    return lin, ang


@pytest.mark.parametrize("gravity", [False, True], ids=["no gravity", "gravity"])
def test_conservative_free_motion_keeps_its_energy(gravity):
    m, qd0 = conservative_model(gravity)
    q, qd, _ = integrate(m, qd0)
    e = energy(m, q, qd)
    assert np.ptp(q[:, L.TH1:L.THN + 1], axis=0).max() > 0.5   # the linkage really moves (rad)
    assert np.max(np.abs(e - e[0])) / abs(e[0]) < 1e-6


def test_free_motion_without_gravity_keeps_its_momenta():
    m, qd0 = conservative_model(gravity=False)
    q, qd, _ = integrate(m, qd0)
    lin, ang = momentum(m, q, qd)
    scale = np.abs(lin).max() + 1.0
    assert np.max(np.abs(lin - lin[0])) < 1e-10 * scale
    assert np.max(np.abs(ang - ang[0])) < 1e-8 * (abs(ang[0]) + 1.0)


def test_energy_error_falls_as_the_fourth_power_of_the_step():
    errors = []
    for dt in (4e-4, 2e-4):
        m, qd0 = conservative_model(gravity=True, dt=dt, end=0.1)
        q, qd, _ = integrate(m, qd0)
        e = energy(m, q, qd)
        errors.append(np.max(np.abs(e - e[0])))
    assert 8 < errors[0] / errors[1] < 64   # 16 for a fourth-order method
