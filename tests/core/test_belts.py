"""The belt kernels (mvma2d.core.belts) on a point-mass rig, against closed forms (SPEC section 7.1).

The rig is a mass on one strap from a fixed anchor, moving along the strap, integrated here by
a classical Runge-Kutta step with the webbing history updated once per accepted step, as the
integrator does. Units: the tutorial's (lb, in, s) converted to SI for the kernels.
"""

import copy
import math

import numpy as np
import pytest
from scipy.optimize import brentq

import mvma2d
from mvma2d.core import belts as cb
from mvma2d.core import layout as L
from mvma2d.core import materials as cmat
from mvma2d.core import vehicle as cv
from mvma2d.deck.model import Curve, Material
from mvma2d.pack import pack, pack_materials
from tests.conftest import DECKS

IN = 0.0254                 # m
LB = 4.4482216152605        # N
MASS = 0.2 * LB / IN        # 0.2 lb-s^2/in [kg]
SBELT1 = np.array([[0, 0], [.533, 1500], [9.91, 2000], [11.28, 5300], [14.36, 6600], [15.04, 0]])  # in, lb
GBELT1_G = np.array([[0, 0], [.16, 0], [1.37, .56], [6.15, .95], [40, .95]])
GBELT1_R = np.array([[0, 1], [1.37, .33], [2.06, .19], [6.15, .05], [40, .05]])


@pytest.fixture(scope="module")
def webbing():
    """Example 2's webbing materials and a linear elastic one of SBELT1's first slope."""
    deck = mvma2d.load_deck(DECKS / "tutorial_example_2.dat")
    deck.curves["LINEAR"] = Curve(family="webbing", role="static", polynomial=[2814.26])
    deck.materials["LINEAR"] = Material(family="webbing", static_curve="LINEAR")
    return pack_materials(deck, "webbing")


def strap(webbing, material, *, slack=0.0, d0=0.5, breaking=0.0, duration=0.0, segments=1):
    """One belt's parameter row: anchor at the origin, in-plane length d0 [m] at the start."""
    p = np.zeros((1, L.N_BELT_PARAM))
    p[0, L.BT_ON] = 1.0
    p[0, L.BT_SEGMENTS] = segments
    p[0, L.BT_DISTANCE0] = d0
    p[0, L.BT_SLACK] = slack
    p[0, L.BT_LENGTH] = d0 - slack
    p[0, L.BT_MATERIAL] = webbing.rows[material]
    p[0, L.BT_BREAKING] = breaking
    p[0, L.BT_FAILURE_DURATION] = duration
    return p


AT_REST = np.zeros((1, cv.N_COLUMNS))


class Rig:
    """A mass on a strap along +x from the anchor at the origin."""

    def __init__(self, webbing, params):
        self.w, self.p = webbing, params
        self.material_state = np.zeros((1, cmat.N_MATERIAL_STATE))
        self.state = np.full((1, L.N_BELT_STATE), -1.0)

    def tension(self, x, t):
        d, sx, _ = cb.belt_span(self.p, 0, AT_REST, 0, x, 0.0)
        assert sx == -1.0   # toward the anchor
        _, arg = cb.elongation(self.p, 0, d)
        return cb.belt_tension(self.p, 0, self.w.materials, self.w.curves, self.w.points, self.material_state,
                               self.state, t, arg)

    def update(self, x, t):
        d = cb.belt_span(self.p, 0, AT_REST, 0, x, 0.0)[0]
        cb.belt_update(self.p, 0, self.w.materials, self.w.curves, self.w.points, self.material_state, self.state,
                       t, cb.elongation(self.p, 0, d)[1])

    def run(self, v0, dt, t_end):
        """Times, positions, velocities, tensions at every step (x from the start distance)."""
        x, v, t = self.p[0, L.BT_DISTANCE0], v0, 0.0
        self.update(x, t)
        rows = [(t, x, v, self.tension(x, t))]

        def acc(xx, tt):
            return -self.tension(xx, tt) / MASS

        while t < t_end - 0.5 * dt:
            k1x, k1v = v, acc(x, t)
            k2x, k2v = v + 0.5 * dt * k1v, acc(x + 0.5 * dt * k1x, t + 0.5 * dt)
            k3x, k3v = v + 0.5 * dt * k2v, acc(x + 0.5 * dt * k2x, t + 0.5 * dt)
            k4x, k4v = v + dt * k3v, acc(x + dt * k3x, t + dt)
            x += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x)
            v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
            t += dt
            self.update(x, t)
            rows.append((t, x, v, self.tension(x, t)))
        return np.array(rows).T


def test_a_linear_strap_on_a_sliding_mass_is_a_spring(webbing):
    """SPEC 7.1.1: k = 2814.26 lb/in, M = 0.2 lb-s^2/in, v0 = 100 in/s: omega = 118.62 rad/s,
    delta_max = v0 / omega = 0.8430 in, T_max = 2372.5 lb at pi / (2 omega) = 13.24 ms; elastic
    (no ratio curves): it leaves at v0, the energy conserved."""
    t, x, v, tension = Rig(webbing, strap(webbing, "LINEAR")).run(100 * IN, 1e-5, 0.03)
    k = 2814.26 * LB / IN
    omega = math.sqrt(k / MASS)
    assert omega == pytest.approx(118.62, abs=0.01)
    d = x - 0.5
    peak = int(np.argmax(tension))
    assert d[peak] / IN == pytest.approx(100 / omega, rel=1e-4)
    assert tension[peak] / LB == pytest.approx(2372.5, rel=1e-4)
    assert t[peak] == pytest.approx(math.pi / (2 * omega), abs=1e-5)
    energy = 0.5 * MASS * v ** 2 + 0.5 * k * np.maximum(d, 0) ** 2
    np.testing.assert_allclose(energy, energy[0], rtol=1e-6)
    assert v[-1] == pytest.approx(-100 * IN, rel=1e-6)   # slack again, leaving at v0


def test_force_limiting_webbing_unloads_along_its_g_r_curve(webbing):
    """SPEC 7.1.2: SBELT1 with GBELT1, v0 = 200 in/s (4000 in-lb): the largest elongation is where
    the loading energy (the area under SBELT1, exact by the trapezoid rule on its straight pieces)
    equals the kinetic energy; the mass leaves at omega = G X with v0 sqrt(R(X))."""
    rig = Rig(webbing, strap(webbing, "6% WEBBING #1"))
    t, x, v, tension = rig.run(200 * IN, 2e-6, 0.06)

    def area(d):
        xs = np.append(SBELT1[SBELT1[:, 0] < d, 0], d)
        return np.trapezoid(np.interp(xs, *SBELT1.T), xs)

    xmax = brentq(lambda d: area(d) - 0.5 * 0.2 * 200.0 ** 2, 0.6, 9.0)
    assert 0.533 < xmax < 9.91   # on the force limiter's plateau, where G/R unloading applies (X > .16)
    d = (x - 0.5) / IN
    assert d.max() == pytest.approx(xmax, rel=1e-4)
    g, r = np.interp(xmax, *GBELT1_G.T), np.interp(xmax, *GBELT1_R.T)
    leaving = np.flatnonzero((np.arange(len(t)) > np.argmax(d)) & (tension == 0))[0]
    assert d[leaving] == pytest.approx(g * xmax, abs=2e-3)  # within one step's travel
    assert -v[-1] / IN == pytest.approx(200 * math.sqrt(r), rel=1e-3)
    state = rig.material_state
    assert cmat.absorbed_energy(state, 0) / (LB * IN) == pytest.approx((1 - r) * area(xmax), rel=1e-3)


def test_pretension_with_fixed_ends_is_the_curve_at_the_negative_slack(webbing):
    """SPEC 7.1.3 and BLT-G5: slack -0.00178 in on SBELT1 pulls 2814.26 x 0.00178 = 5.0094 lb."""
    rig = Rig(webbing, strap(webbing, "6% WEBBING #1", slack=-0.00178 * IN))
    t, x, v, tension = rig.run(0.0, 1e-3, 0.0)
    assert tension[0] / LB == pytest.approx(5.0094, abs=1e-4)


def test_deflection_does_not_depend_on_the_unstretched_length(webbing):
    """BLT-G4: in deflection mode the elongation is d - d(0) - slack whatever the unstretched length
    (it only fixes the out-of-plane part); in strain mode it divides it."""
    a = strap(webbing, "6% WEBBING #1", slack=0.01)
    b = a.copy()
    b[0, L.BT_LENGTH] *= 3.0
    assert cb.elongation(a, 0, 0.55) == cb.elongation(b, 0, 0.55)
    b[0, L.BT_STRAIN] = 1.0
    delta, strain = cb.elongation(b, 0, 0.55)
    assert delta == pytest.approx(0.04) and strain == pytest.approx(0.04 / b[0, L.BT_LENGTH])


def test_the_lap_belt_is_a_frictionless_pulley():
    """SPEC 7.1.6: anchors (-10, 0), (10, 0), P = (0, 10) [in]: the force per unit tension is sqrt(2)
    along -z; moving P along the ellipse |A1 P| + |P A2| = const changes neither the length nor
    does the force work (it is normal to the ellipse)."""
    p = np.zeros((1, L.N_BELT_PARAM))
    p[0, L.BT_SEGMENTS] = 2
    p[0, L.BT_ANCHOR:L.BT_ANCHOR + 2] = (-10 * IN, 0.0)
    p[0, L.BT_SECOND_ANCHOR:L.BT_SECOND_ANCHOR + 2] = (10 * IN, 0.0)
    d, sx, sz = cb.belt_span(p, 0, AT_REST, 0, 0.0, 10 * IN)
    assert (sx, sz) == pytest.approx((0.0, -math.sqrt(2.0)), abs=1e-12)
    a, c = d / 2, 10 * IN   # semi-major axis, half the distance between the anchors (foci)
    b = math.sqrt(a * a - c * c)
    for phi in np.linspace(0.3, 2.8, 6):
        px, pz = a * math.cos(phi), b * math.sin(phi)
        dd, sx, sz = cb.belt_span(p, 0, AT_REST, 0, px, pz)
        assert dd == pytest.approx(d, rel=1e-12)
        tangent = (-a * math.sin(phi), b * math.cos(phi))
        assert sx * tangent[0] + sz * tangent[1] == pytest.approx(0.0, abs=1e-12)


def test_a_broken_belt_ramps_to_zero_over_its_failure_duration(webbing):
    """BLT-X1 (SPEC 7.1.8): once its law reaches the breaking force, the tension is multiplied by
    1 - (t - t_b) / tau, zero from t_b + tau; the impulse over the ramp is at most F tau / 2."""
    breaking, tau = 1000 * LB, 2e-3
    rig = Rig(webbing, strap(webbing, "LINEAR", breaking=breaking, duration=tau))
    t, x, v, tension = rig.run(100 * IN, 1e-5, 0.02)
    tb = rig.state[0, L.BS_BROKEN]
    assert tb > 0
    law = 2814.26 * LB / IN * np.maximum(x - 0.5, 0)
    k = int(np.searchsorted(t, tb))          # the step at whose end it broke
    assert t[k] == tb and law[k] >= breaking > law[k - 1]
    np.testing.assert_allclose(tension[:k + 1], law[:k + 1], rtol=1e-12)
    ramp = (t > tb) & (t < tb + tau)
    np.testing.assert_allclose(tension[ramp], law[ramp] * (1 - (t[ramp] - tb) / tau), rtol=1e-9)
    assert np.all(tension[t >= tb + tau] == 0.0)
    impulse = np.trapezoid(tension[ramp], t[ramp])
    assert 0 < impulse <= law[ramp].max() * tau / 2
    assert cb.failure_factor(rig.p, 0, np.array([[tb]]), tb) == 1.0
    p0 = rig.p.copy()
    p0[0, L.BT_FAILURE_DURATION] = 0.0
    assert cb.failure_factor(p0, 0, np.array([[tb]]), tb) == 0.0   # no duration: it snaps


def test_headings_and_anchors_are_in_the_vehicle_frame():
    """A pitched, displaced vehicle carries its anchors; the heading is measured in its axes, as
    the tutorial measures it: atan2(-dz, dx) of the line from anchor to body point."""
    vehicle = np.zeros((1, cv.N_COLUMNS))
    vehicle[0, cv.X], vehicle[0, cv.Z], vehicle[0, cv.THETA] = 1.5, -0.2, math.radians(12.0)
    x, z = 0.3, -0.4
    px, pz = cb.vehicle_point(vehicle, 0, x, z)
    th = vehicle[0, cv.THETA]
    i_v, k_v = np.array([math.cos(th), -math.sin(th)]), np.array([math.sin(th), math.cos(th)])
    np.testing.assert_allclose((px, pz), np.array([1.5, -0.2]) + x * i_v + z * k_v, atol=1e-15)
    g = 0.7 * i_v - 0.2 * k_v   # a line 0.7 forward, 0.2 up in the vehicle frame
    assert cb.belt_heading(vehicle, 0, *g) == pytest.approx(math.atan2(0.2, 0.7), abs=1e-14)


def test_a_copy_of_the_deck_packs_the_same_belts():
    """Packing is a pure function of the deck (the editors pack copies)."""
    deck = mvma2d.load_deck(DECKS / "tutorial_example_2.dat")
    a = pack(deck).belts
    b = pack(copy.deepcopy(deck)).belts
    np.testing.assert_array_equal(a.params, b.params)
