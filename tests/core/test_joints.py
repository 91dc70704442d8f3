"""Tests of the joint, muscle, neck-axial and shoulder kernels (tutorial Modules 2, 3)."""

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

from mvma2d.core.joints import (
    absorbed_power,
    elastic_torque,
    friction_power,
    friction_torque,
    hysteresis_magnitude,
    joint_stop_absorbed_energy,
    joint_torques,
    joint_update,
    loading_energy,
    loading_magnitude,
    muscle_activity,
    muscle_coefficients,
    muscle_power,
    muscle_tension,
    muscle_update,
    neck_axial_force,
    neck_joint_row,
    neck_joint_torques,
    neck_joint_update,
    shoulder_force,
    shoulder_periodic_factor,
    shoulder_update,
    stop_absorbed_energy,
    stop_torque,
    unloading_curve,
    viscous_power,
    viscous_torque,
)
from mvma2d.core.layout import (
    J_ELASTIC,
    J_FRICTION,
    J_LOWER_STOP,
    J_NATURAL,
    J_R_RATIO,
    J_STOP_CUBIC,
    J_STOP_LINEAR,
    J_STOP_QUADRATIC,
    J_THRESHOLD,
    J_UPPER_STOP,
    J_VISCOUS,
    JS_LOWER_MAX,
    JS_UPPER_MAX,
    JT_ELASTIC,
    JT_FRICTION,
    JT_STOP,
    JT_VISCOUS,
    MU_A1,
    MU_A2,
    MU_A3,
    MUS_DAMPER,
    N_JOINT,
    N_JOINT_STATE,
    N_JOINT_TORQUE,
    N_MUSCLE,
    N_MUSCLE_STATE,
    N_NECK_AXIAL,
    N_SHOULDER,
    N_SHOULDER_STATE,
    NA_CUBIC,
    NA_DAMPING,
    NA_LINEAR,
    NA_QUADRATIC,
    SH_C1,
    SH_C2,
    SH_CUBIC,
    SH_DAMPING,
    SH_LINEAR,
    SH_QUADRATIC,
    SH_RADIUS,
    SH_RESTITUTION,
    SH_S1,
    SH_S2,
    SHS_EXCESS_MAX,
)

DEG = math.pi / 180.0      # [rad]
INLB = 0.1129848           # [N-m] per in-lb, as the brief gives it
# Closed forms differ from the kernels by the round-off of a few dozen
# operations (and of the unit conversions): 1e-12 relative is ~5000 ulp.
ROUND_OFF = 1e-12


def joint_row(k1=0.0, k2=0.0, k3=0.0, elastic=0.0, friction=0.0, threshold=0.0,
              upper=0.0, lower=0.0, r=1.0, viscous=0.0, natural=0.0):
    par = np.zeros(N_JOINT)
    par[J_STOP_LINEAR], par[J_STOP_QUADRATIC], par[J_STOP_CUBIC] = k1, k2, k3
    par[J_ELASTIC], par[J_FRICTION], par[J_THRESHOLD] = elastic, friction, threshold
    par[J_UPPER_STOP], par[J_LOWER_STOP], par[J_R_RATIO] = upper, lower, r
    par[J_VISCOUS], par[J_NATURAL] = viscous, natural
    return par


def hip_row(r=0.5, elastic=0.0):
    """The Hybrid II hip of Tutorial Example 1 (card 209 as the summary prints it), in SI."""
    return joint_row(k1=84.44 * INLB / DEG, k2=-4.81 * INLB / DEG**2, k3=0.1053 * INLB / DEG**3,
                     upper=-49.999 * DEG, lower=-50.001 * DEG, r=r, elastic=elastic,
                     natural=-50.0 * DEG)


def fresh_state():
    return np.zeros(N_JOINT_STATE)


# ---------------------------------------------------------------------------
# elastic and joint-stop torques by hand
# ---------------------------------------------------------------------------


def test_hip_stop_torque_by_hand():
    par = hip_row()
    state = fresh_state()
    # 20 deg past either stop: 84.44*20 - 4.81*400 + .1053*8000 = 607.2 in-lb
    t_up = stop_torque(par, par[J_UPPER_STOP] + 20 * DEG, state)
    t_lo = stop_torque(par, par[J_LOWER_STOP] - 20 * DEG, state)
    assert t_up == pytest.approx(-607.2 * INLB, rel=ROUND_OFF)
    assert t_lo == pytest.approx(607.2 * INLB, rel=ROUND_OFF)
    # 5 deg: 422.2 - 120.25 + 13.1625 = 315.1125 in-lb
    t5 = stop_torque(par, par[J_UPPER_STOP] + 5 * DEG, state)
    assert t5 == pytest.approx(-315.1125 * INLB, rel=ROUND_OFF)
    # between the stops (the 0.002 deg gap) and exactly at a stop: nothing
    assert stop_torque(par, -50.0 * DEG, state) == 0.0
    assert stop_torque(par, par[J_UPPER_STOP], state) == 0.0
    assert stop_torque(par, par[J_LOWER_STOP], state) == 0.0
    # reading does not touch the state
    assert np.all(state == 0.0)


def test_elastic_torque_and_components_by_hand():
    par = hip_row(elastic=3.0)  # 3 N-m/rad about the natural -50 deg
    par[J_VISCOUS], par[J_FRICTION], par[J_THRESHOLD] = 2.0, 5.0, 0.5
    psi, psid = -30.0 * DEG, 0.25
    assert elastic_torque(par, psi) == pytest.approx(-3.0 * 20 * DEG, rel=ROUND_OFF)
    assert elastic_torque(par, -50.0 * DEG) == 0.0
    out = np.full(N_JOINT_TORQUE, np.nan)
    total = joint_torques(par, psi, psid, fresh_state(), out)
    m = 84.44 * (20 - 0.001) - 4.81 * (20 - 0.001) ** 2 + 0.1053 * (20 - 0.001) ** 3
    assert out[JT_ELASTIC] == pytest.approx(-3.0 * 20 * DEG, rel=ROUND_OFF)
    assert out[JT_STOP] == pytest.approx(-m * INLB, rel=ROUND_OFF)
    assert out[JT_FRICTION] == pytest.approx(-5.0 * 0.5, rel=ROUND_OFF)
    assert out[JT_VISCOUS] == pytest.approx(-2.0 * 0.25, rel=ROUND_OFF)
    assert total == pytest.approx(out.sum(), rel=ROUND_OFF)


# ---------------------------------------------------------------------------
# joint-stop hysteresis
# ---------------------------------------------------------------------------


def stop_loop(par, xmax, n, upper=True):
    """Load a stop to `xmax` and unload to the stop in `n` steps each, updating each step.

    Returns the work done on the joint by the stop torque (trapezoid rule), the
    peak magnitude, and the state.
    """
    up = np.linspace(0.0, xmax, n + 1)
    path = np.concatenate([up, up[-2::-1]])
    psi = par[J_UPPER_STOP] + path if upper else par[J_LOWER_STOP] - path
    state = fresh_state()
    torque = np.empty_like(psi)
    for i, p in enumerate(psi):
        torque[i] = stop_torque(par, p, state)
        joint_update(par, p, state)
    work = np.sum(0.5 * (torque[1:] + torque[:-1]) * np.diff(psi))
    return work, np.max(np.abs(torque)), state


def loop_tolerance(r, energy, tmax, xmax, h):
    """Error bound of the trapezoid-rule work of a loading-unloading loop [J].

    R = 0 drops vertically at the turnaround, which the trapezoid rule smears
    over one step: an error of Tmax h / 2 (1-2 parts in 1e4 of E here).
    Otherwise the error is the rule's h^2/12 times the integrated |curvature|:
    about Tmax h^2 / (6 w) on an unloading quadratic of width
    w = min(3 R E / Tmax, X), and below Tmax h^2 / X on the loading curves
    used here (polynomials with non-negative coefficients or the bounded
    fallback shape); twice their sum is at most ~1e-7 of E in these tests.
    """
    if r == 0.0:
        return tmax * h
    w = min(3.0 * r * energy / tmax, xmax)
    return 2.0 * tmax * h * h * (1.0 / (6.0 * w) + 1.0 / xmax)


SHAPES = {
    "hip": (84.44 * INLB / DEG, -4.81 * INLB / DEG**2, 0.1053 * INLB / DEG**3, 30 * DEG),
    "cubic": (0.0, 0.0, 2.0e4, 0.4),
    "linear-quadratic": (150.0, 600.0, 0.0, 0.2),
}


@pytest.mark.parametrize("shape", sorted(SHAPES))
@pytest.mark.parametrize("r", [0.0, 0.1, 0.35, 0.5, 0.9, 1.0])
def test_stop_loop_dissipates_one_minus_r(shape, r):
    k1, k2, k3, xmax = SHAPES[shape]
    par = joint_row(k1, k2, k3, upper=0.1, lower=-0.1, r=r)
    energy = loading_energy(k1, k2, k3, xmax)
    tmax = loading_magnitude(k1, k2, k3, xmax)
    # these shapes never need the monotonic fallback (R E <= 2 T X / 3)
    assert r * energy <= 2.0 * tmax * xmax / 3.0
    n = 20000
    h = xmax / n
    for upper in (True, False):
        work, peak, state = stop_loop(par, xmax, n, upper)
        assert peak == pytest.approx(tmax, rel=ROUND_OFF)
        tol = loop_tolerance(r, energy, tmax, xmax, h)
        assert -work == pytest.approx((1.0 - r) * energy, abs=tol)
        assert stop_absorbed_energy(k1, k2, k3, r, xmax) == pytest.approx(
            (1.0 - r) * energy, rel=ROUND_OFF, abs=ROUND_OFF * energy)
        assert joint_stop_absorbed_energy(par, state) == pytest.approx(
            (1.0 - r) * energy, rel=ROUND_OFF, abs=ROUND_OFF * energy)


def test_stop_loop_monotonic_fallback():
    # f = x - x^2 + x^3/3 (f' = (1 - x)^2 >= 0) on [0, 1]: T = 1/3, E = 1/4 > 2 T X / 3.
    k1, k2, k3, xmax, r = 1.0, -1.0, 1.0 / 3.0, 1.0, 0.95
    par = joint_row(k1, k2, k3, upper=0.0, lower=-1.0, r=r)
    w, a, b, elastic = unloading_curve(k1, k2, k3, r, xmax)
    assert not elastic and w == xmax   # through the origin
    # nearest monotonic quadratic T (2 s - s^2): zero slope at X
    assert a == pytest.approx(2.0 / 3.0, rel=ROUND_OFF)
    assert b == pytest.approx(-1.0 / 3.0, rel=ROUND_OFF)
    expected = 0.25 - 2.0 / 9.0
    assert stop_absorbed_energy(k1, k2, k3, r, xmax) == pytest.approx(expected, rel=ROUND_OFF)
    n = 20000
    work, _, _ = stop_loop(par, xmax, n)
    assert -work == pytest.approx(expected, abs=loop_tolerance(r, 0.25, 1.0 / 3.0, xmax, xmax / n))


def test_partial_unload_then_reload():
    k1, k2, k3 = SHAPES["hip"][:3]
    r = 0.35
    par = joint_row(k1, k2, k3, upper=0.2, lower=-0.2, r=r)
    state = fresh_state()
    x1 = 25 * DEG
    joint_update(par, 0.2 + x1, state)           # loaded to x1
    assert state[JS_UPPER_MAX] == pytest.approx(x1, rel=ROUND_OFF)
    t1 = loading_magnitude(k1, k2, k3, x1)
    e1 = loading_energy(k1, k2, k3, x1)
    x0 = x1 - 3.0 * r * e1 / t1                  # 3 R E <= T X for this shape and R
    assert 0.0 < x0 < x1

    def unloading(x):
        return t1 * ((x - x0) / (x1 - x0)) ** 2 if x > x0 else 0.0

    # unload to half, then reload to x1: the same curve both ways, state unchanged
    xs = np.concatenate([np.linspace(x1, 0.5 * x1, 200), np.linspace(0.5 * x1, x1, 200)])
    for x in xs:
        assert -stop_torque(par, 0.2 + x, state) == pytest.approx(unloading(x), rel=1e-11)
        joint_update(par, 0.2 + x, state)
        assert state[JS_UPPER_MAX] == pytest.approx(x1, rel=ROUND_OFF)
    # beyond x1: the loading curve again, and the maximum rises
    for x in np.linspace(x1, 1.4 * x1, 50)[1:]:
        assert -stop_torque(par, 0.2 + x, state) == pytest.approx(
            loading_magnitude(k1, k2, k3, x), rel=ROUND_OFF)
        joint_update(par, 0.2 + x, state)
    assert state[JS_UPPER_MAX] == pytest.approx(1.4 * x1, rel=ROUND_OFF)
    # the new unloading curve starts at the new turnaround
    x2 = 1.4 * x1
    x = 0.999 * x2
    assert -stop_torque(par, 0.2 + x, state) == pytest.approx(
        hysteresis_magnitude(k1, k2, k3, r, x, x2), rel=ROUND_OFF)
    assert -stop_torque(par, 0.2 + x, state) < loading_magnitude(k1, k2, k3, x)


def test_upper_and_lower_stops_keep_separate_histories():
    k1, k2, k3 = 100.0, 0.0, 0.0
    par = joint_row(k1, k2, k3, upper=0.3, lower=-0.5, r=0.2)
    state = fresh_state()
    for psi in np.linspace(0.0, 0.5, 51):         # upper stop to 0.2 past it
        joint_update(par, psi, state)
    for psi in np.linspace(0.5, -0.6, 111):       # back, and 0.1 past the lower stop
        joint_update(par, psi, state)
    assert state[JS_UPPER_MAX] == pytest.approx(0.2, rel=ROUND_OFF)
    assert state[JS_LOWER_MAX] == pytest.approx(0.1, rel=ROUND_OFF)
    # each side unloads on its own curve: linear loading, R = .2, 3 R E = 0.6 T X / 2 < T X
    for xmax, stop, sign in ((0.2, 0.3, -1.0), (0.1, -0.5, 1.0)):
        t = k1 * xmax
        x0 = xmax - 3.0 * 0.2 * (k1 * xmax**2 / 2.0) / t
        x = 0.5 * (x0 + xmax)
        psi = stop - sign * x
        expected = sign * t * ((x - x0) / (xmax - x0)) ** 2
        assert stop_torque(par, psi, state) == pytest.approx(expected, rel=ROUND_OFF)
    # a fresh lower history would load instead
    other = state.copy()
    other[JS_LOWER_MAX] = 0.0
    assert stop_torque(par, -0.55, other) == pytest.approx(k1 * 0.05, rel=ROUND_OFF)
    assert stop_torque(par, -0.55, state) < k1 * 0.05


@settings(max_examples=200, deadline=None)
@given(k1=st.floats(0.0, 1e3), k2=st.floats(-1e3, 1e3), k3=st.floats(0.0, 1e3),
       xmax=st.floats(1e-2, 1.0), r=st.floats(0.0, 0.999))
def test_unloading_curve_properties(k1, k2, k3, xmax, r):
    tmax = loading_magnitude(k1, k2, k3, xmax)
    energy = loading_energy(k1, k2, k3, xmax)
    assume(tmax > 1e-6 and energy > 1e-6 * tmax * xmax)
    x = np.linspace(0.0, xmax, 401)
    u = np.array([hysteresis_magnitude(k1, k2, k3, r, v, xmax) for v in x])
    # through (X, T), non-negative and non-decreasing on [0, X]
    assert u[-1] == pytest.approx(tmax, rel=1e-9)
    assert np.all(u >= 0.0)
    assert np.all(np.diff(u) >= -1e-9 * tmax)
    s, a, b, _ = unloading_curve(k1, k2, k3, r, xmax)
    x0 = xmax - s
    if s > 0.0:  # R = 0 drops vertically at X (s = 0): nothing to check there
        assert s * (a + b * s) == pytest.approx(tmax, rel=1e-12)
    # restored area R E, capped at the monotonic limit 2 T X / 3; quad is an independent check
    target = min(r * energy, 2.0 * tmax * xmax / 3.0)
    area = quad(lambda v: hysteresis_magnitude(k1, k2, k3, r, v, xmax), 0.0, xmax,
                points=[x0] if 0.0 < x0 < xmax else None, epsabs=1e-13 * tmax * xmax)[0]
    assert area == pytest.approx(target, rel=1e-8, abs=1e-10 * tmax * xmax)
    assert energy - stop_absorbed_energy(k1, k2, k3, r, xmax) == pytest.approx(
        target, rel=1e-9, abs=1e-12 * tmax * xmax)


# ---------------------------------------------------------------------------
# friction and viscous torques
# ---------------------------------------------------------------------------


def test_friction_ramp_and_viscous():
    par = joint_row(friction=12.0, threshold=0.4, viscous=3.5)
    rates = np.array([0.0, 0.1, 0.2, 0.399, 0.4, 0.41, 2.0, 50.0])
    expected = np.array([-12.0 * min(v / 0.4, 1.0) for v in rates])
    got = np.array([friction_torque(par, v) for v in rates])
    np.testing.assert_allclose(got, expected, rtol=ROUND_OFF)
    # odd in psid
    np.testing.assert_array_equal([friction_torque(par, -v) for v in rates], -got)
    # linear below the threshold: slope F / V
    assert friction_torque(par, 0.1) == pytest.approx(-12.0 * 0.25, rel=ROUND_OFF)
    # viscous proportional, odd
    for v in (-3.0, -0.2, 0.0, 0.7, 9.0):
        assert viscous_torque(par, v) == pytest.approx(-3.5 * v, rel=ROUND_OFF)
    # powers: the absorbed (positive) rates of work
    assert friction_power(par, -2.0) == pytest.approx(24.0, rel=ROUND_OFF)
    assert friction_power(par, 0.2) == pytest.approx(12.0 * 0.5 * 0.2, rel=ROUND_OFF)
    assert viscous_power(par, -2.0) == pytest.approx(14.0, rel=ROUND_OFF)
    assert absorbed_power(viscous_torque(par, 1.5), 1.5) == pytest.approx(viscous_power(par, 1.5))


def test_friction_without_threshold_is_a_sign():
    par = joint_row(friction=7.0, threshold=0.0)
    assert friction_torque(par, 1e-9) == -7.0
    assert friction_torque(par, -1e-9) == 7.0
    assert friction_torque(par, 0.0) == 0.0


# ---------------------------------------------------------------------------
# neck joints
# ---------------------------------------------------------------------------


def test_neck_flexion_extension_switch():
    natural = 0.1
    flexion = joint_row(elastic=10.0, natural=natural, upper=2.0, lower=-0.3, k1=100.0,
                        viscous=1.0)
    extension = joint_row(elastic=30.0, natural=natural, upper=0.4, lower=-2.0, k1=500.0,
                          viscous=4.0)
    below = np.nextafter(natural, -1.0)
    assert neck_joint_row(flexion, extension, below) is flexion
    assert neck_joint_row(flexion, extension, natural) is extension
    out = np.zeros(N_JOINT_TORQUE)
    state = fresh_state()
    neck_joint_torques(flexion, extension, 0.0, 1.0, state, out)
    assert out[JT_ELASTIC] == pytest.approx(1.0, rel=ROUND_OFF)       # -10 (0 - .1)
    assert out[JT_VISCOUS] == pytest.approx(-1.0, rel=ROUND_OFF)
    neck_joint_torques(flexion, extension, 0.2, 1.0, state, out)
    assert out[JT_ELASTIC] == pytest.approx(-3.0, rel=ROUND_OFF)      # -30 (.2 - .1)
    assert out[JT_VISCOUS] == pytest.approx(-4.0, rel=ROUND_OFF)
    # the extension row's upper stop (0.4) acts in extension, the flexion lower stop in flexion
    neck_joint_torques(flexion, extension, 0.5, 0.0, state, out)
    assert out[JT_STOP] == pytest.approx(-500.0 * 0.1, rel=ROUND_OFF)
    neck_joint_torques(flexion, extension, -0.5, 0.0, state, out)
    assert out[JT_STOP] == pytest.approx(100.0 * 0.2, rel=ROUND_OFF)
    neck_joint_update(flexion, extension, 0.5, state)
    neck_joint_update(flexion, extension, -0.5, state)
    assert state[JS_UPPER_MAX] == pytest.approx(0.1, rel=ROUND_OFF)
    assert state[JS_LOWER_MAX] == pytest.approx(0.2, rel=ROUND_OFF)


# ---------------------------------------------------------------------------
# Maxwell muscle
# ---------------------------------------------------------------------------

MUSCLE = np.zeros(N_MUSCLE)
MUSCLE[MU_A1], MUSCLE[MU_A2], MUSCLE[MU_A3] = 50.0, 20.0, 2.0


def test_muscle_activity_table_and_coefficients():
    time = np.array([0.0, 0.05, 0.17])        # reflex 50 ms, contraction 120 ms
    level = np.array([0.0, 0.0, 1.5])
    assert muscle_activity(time, level, -1.0) == 0.0
    assert muscle_activity(time, level, 0.11) == pytest.approx(0.75, rel=ROUND_OFF)
    assert muscle_activity(time, level, 1.0) == 1.5
    k, c = muscle_coefficients(MUSCLE, -1.5)  # |M|
    assert (k, c) == (pytest.approx(80.0), pytest.approx(3.0))


def test_muscle_step_response_is_exact():
    m, y0, dt = 1.5, 0.1, 1e-3
    k, c = 80.0, 3.0
    state = np.zeros(N_MUSCLE_STATE)
    t = 0.0
    for _ in range(300):
        # the deformation jumped to y0 at t = 0 and is held: T = -k y0 exp(-k t / c)
        assert muscle_tension(MUSCLE, m, y0, state) == pytest.approx(
            -k * y0 * math.exp(-k * t / c), rel=ROUND_OFF)
        muscle_update(MUSCLE, m, y0, dt, state)
        t += dt
    assert state[MUS_DAMPER] == pytest.approx(y0 * (1.0 - math.exp(-k * t / c)), rel=ROUND_OFF)


@pytest.mark.parametrize("dt", [1e-4, 1e-5])
def test_muscle_ramp_response(dt):
    # y = v t: c dx/dt = k (v t - x), x(0) = 0, so T = -k (y - x) = -c v (1 - exp(-t / tau))
    m, v = 1.5, 2.0
    k, c = 80.0, 3.0
    tau = c / k
    state = np.zeros(N_MUSCLE_STATE)
    n = int(round(0.2 / dt))
    err = 0.0
    for i in range(1, n + 1):
        t = i * dt
        muscle_update(MUSCLE, m, v * t, dt, state)
        exact = -c * v * (1.0 - math.exp(-t / tau))
        err = max(err, abs(muscle_tension(MUSCLE, m, v * t, state) - exact))
    # Holding y at its end value over a step makes the spring stretch lag by
    # about v dt / 2 at steady state: error ~ (dt / 2 tau) c v.  Allow dt / tau
    # and require the error to be of that order (first order, not smaller).
    assert err <= (dt / tau) * c * v
    assert err >= 0.1 * (dt / tau) * c * v


def test_slack_muscle_has_no_tension():
    state = np.array([0.03])
    # M = 0: c = 0 although k = a1 > 0
    assert muscle_tension(MUSCLE, 0.0, 0.2, state) == 0.0
    assert muscle_power(MUSCLE, 0.0, 0.2, state) == 0.0
    muscle_update(MUSCLE, 0.0, 0.2, 1e-3, state)
    assert state[MUS_DAMPER] == 0.2
    # a3 = 0: no damper at any activity
    par = MUSCLE.copy()
    par[MU_A3] = 0.0
    assert muscle_tension(par, 3.0, -0.4, state) == 0.0


def test_muscle_power_is_damper_dissipation():
    state = np.array([0.02])
    m, y = 1.5, 0.05
    k, c = 80.0, 3.0
    rate = k * (y - 0.02) / c                 # dx_d/dt from c dx_d/dt = k (y - x_d)
    assert muscle_power(MUSCLE, m, y, state) == pytest.approx(c * rate**2, rel=ROUND_OFF)
    assert muscle_tension(MUSCLE, m, y, state) == pytest.approx(-k * 0.03, rel=ROUND_OFF)
    assert state[MUS_DAMPER] == 0.02          # read only


# ---------------------------------------------------------------------------
# neck axial element
# ---------------------------------------------------------------------------


def test_neck_axial_elongation_and_compression():
    elong = np.zeros(N_NECK_AXIAL)
    comp = np.zeros(N_NECK_AXIAL)
    elong[NA_LINEAR], elong[NA_QUADRATIC], elong[NA_CUBIC], elong[NA_DAMPING] = 1e5, 2e6, 3e7, 100.0
    comp[NA_LINEAR], comp[NA_QUADRATIC], comp[NA_CUBIC], comp[NA_DAMPING] = 4e5, 5e6, 6e7, 300.0
    spring, damper = neck_axial_force(elong, comp, 0.01, 0.5)
    assert spring == pytest.approx(-(1000.0 + 200.0 + 30.0), rel=ROUND_OFF)
    assert damper == pytest.approx(-50.0, rel=ROUND_OFF)
    spring, damper = neck_axial_force(elong, comp, -0.01, 0.5)
    assert spring == pytest.approx(4000.0 + 500.0 + 60.0, rel=ROUND_OFF)  # pushes the neck longer
    assert damper == pytest.approx(-150.0, rel=ROUND_OFF)
    spring, damper = neck_axial_force(elong, comp, -0.01, -0.5)
    assert damper == pytest.approx(150.0, rel=ROUND_OFF)
    # at zero deformation: no spring force, damper of the side being entered
    assert neck_axial_force(elong, comp, 0.0, 0.5) == (0.0, pytest.approx(-50.0))
    assert neck_axial_force(elong, comp, 0.0, -0.5) == (0.0, pytest.approx(150.0))


# ---------------------------------------------------------------------------
# shoulder excursion
# ---------------------------------------------------------------------------


def shoulder_row(k1=2e4, k2=3e6, k3=4e8, c=50.0, radius=0.02, rest=1.0, periodic=(0, 0, 0, 0)):
    par = np.zeros(N_SHOULDER)
    par[SH_LINEAR], par[SH_QUADRATIC], par[SH_CUBIC], par[SH_DAMPING] = k1, k2, k3, c
    par[SH_RADIUS], par[SH_RESTITUTION] = radius, rest
    par[SH_C1], par[SH_S1], par[SH_C2], par[SH_S2] = periodic
    return par


def test_shoulder_linear_inside_the_sinus_circle():
    par = shoulder_row()
    state = np.zeros(N_SHOULDER_STATE)
    for xs, zs in ((0.01, 0.0), (-0.005, 0.012), (0.0, -0.0199), (0.0, 0.0)):
        fx, fz, vx, vz = shoulder_force(par, xs, zs, 0.3, -0.4, state)
        assert (fx, fz) == (pytest.approx(-2e4 * xs, abs=1e-12), pytest.approx(-2e4 * zs, abs=1e-12))
        assert (vx, vz) == (pytest.approx(-15.0), pytest.approx(20.0))


def test_shoulder_beyond_the_circle_is_continuous():
    par = shoulder_row()
    state = np.zeros(N_SHOULDER_STATE)
    ts = 0.7
    ux, uz = math.cos(ts), math.sin(ts)
    radius = par[SH_RADIUS]

    def radial(r):
        fx, fz, _, _ = shoulder_force(par, r * ux, r * uz, 0.0, 0.0, state)
        return fx * ux + fz * uz, fx * uz - fz * ux

    # by hand beyond the circle, purely radial
    r, e = 0.03, 0.01
    f_r, f_t = radial(r)
    assert f_r == pytest.approx(-(2e4 * r + 3e6 * e**2 + 4e8 * e**3), rel=ROUND_OFF)
    assert f_t == pytest.approx(0.0, abs=ROUND_OFF * abs(f_r))
    # continuous at r = R: the jump across it is of the order of the linear spring's change
    eps = 1e-9
    jump = radial(radius * (1 + eps))[0] - radial(radius * (1 - eps))[0]
    assert abs(jump) <= 2e4 * 2 * radius * eps * 1.01 + 3e6 * (radius * eps) ** 2 * 1.01


def test_shoulder_restitution_loop():
    periodic = (0.2, -0.1, 0.05, 0.15)
    for rest in (0.0, 0.3, 1.0):
        par = shoulder_row(rest=rest, periodic=periodic)
        ts = -1.1
        phi = shoulder_periodic_factor(par, ts)
        xmax, n = 0.015, 20000
        up = np.linspace(0.0, xmax, n + 1)
        e = np.concatenate([up, up[-2::-1]])
        r = par[SH_RADIUS] + e
        state = np.zeros(N_SHOULDER_STATE)
        f_r = np.empty_like(r)
        for i, ri in enumerate(r):
            fx, fz, _, _ = shoulder_force(par, ri * math.cos(ts), ri * math.sin(ts), 0, 0, state)
            f_r[i] = fx * math.cos(ts) + fz * math.sin(ts)
            shoulder_update(par, ri * math.cos(ts), ri * math.sin(ts), state)
        assert state[SHS_EXCESS_MAX] == pytest.approx(xmax, rel=1e-9)
        work = np.sum(0.5 * (f_r[1:] + f_r[:-1]) * np.diff(r))
        energy = phi * (3e6 * xmax**3 / 3 + 4e8 * xmax**4 / 4)   # the linear spring is conservative
        tmax = phi * (3e6 * xmax**2 + 4e8 * xmax**3)
        # the linear spring contributes nothing net over the loop, and its
        # trapezoid error cancels between the two legs
        assert -work == pytest.approx((1 - rest) * energy,
                                      abs=loop_tolerance(rest, energy, tmax, xmax, xmax / n))


def test_shoulder_periodic_factor():
    periodic = (0.2, -0.1, 0.05, 0.15)
    par = shoulder_row(periodic=periodic)
    state = np.zeros(N_SHOULDER_STATE)
    for ts in (0.0, 0.5 * math.pi, math.pi - 1e-12, -0.5 * math.pi, 1.0, -2.5):
        phi = (1 + 0.2 * math.cos(ts) - 0.1 * math.sin(ts) + 0.05 * math.cos(2 * ts)
               + 0.15 * math.sin(2 * ts))
        assert shoulder_periodic_factor(par, ts) == pytest.approx(phi, rel=ROUND_OFF)
        for r in (0.01, 0.025):                    # inside and beyond the circle
            xs, zs = r * math.cos(ts), r * math.sin(ts)
            e = max(r - 0.02, 0.0)
            mag = phi * (2e4 * r + 3e6 * e**2 + 4e8 * e**3)
            fx, fz, vx, vz = shoulder_force(par, xs, zs, 0.1, 0.2, state)
            assert (fx, fz) == (pytest.approx(-mag * math.cos(ts), rel=ROUND_OFF, abs=1e-12 * mag),
                                pytest.approx(-mag * math.sin(ts), rel=ROUND_OFF, abs=1e-12 * mag))
            assert (vx, vz) == (pytest.approx(-5.0), pytest.approx(-10.0))  # not scaled by phi
    # the factor really changes the force with direction
    f0 = shoulder_force(par, 0.01, 0.0, 0, 0, state)[0]
    f1 = shoulder_force(par, -0.01, 0.0, 0, 0, state)[0]
    assert f0 == pytest.approx(-2e4 * 0.01 * 1.25, rel=ROUND_OFF)
    assert f1 == pytest.approx(2e4 * 0.01 * 0.85, rel=ROUND_OFF)
