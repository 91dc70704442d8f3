"""Tests of the prescribed vehicle-motion kernel (tutorial Module 8)."""

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.integrate import quad, solve_ivp

from mvma2d.core.vehicle import (
    ALPHA,
    AX,
    AZ,
    FRAME_INERTIAL,
    FRAME_VEHICLE,
    N_COLUMNS,
    OMEGA,
    THETA,
    VX,
    VZ,
    X,
    Z,
    table_value,
    vehicle_motion,
)

FT = 0.3048  # [m]
INCH = 0.0254  # [m]
MPH = 0.44704  # [m/s]
G = 32.174 * FT  # [m/s^2], the tutorial's g

# Closed-form results differ from the kernel only by round-off of a few
# dozen operations: 1e-13 relative leaves a margin of ~100 ulp.
ROUND_OFF = 1e-13
# solve_ivp (DOP853, rtol 1e-11, restarted at every breakpoint) reaches
# ~1e-12 of the peak magnitude on these runs (measured 9e-13 worst, in z);
# the kernel itself is at round-off, so the tolerance is set by the reference.
SOLVE_IVP_RTOL = 1e-11
SOLVE_IVP_TOL = 1e-10

ZERO = np.zeros(1)


def run(times, x_table=(ZERO, ZERO), z_table=(ZERO, ZERO), pitch_table=(ZERO, ZERO),
        frame=FRAME_INERTIAL, a=0.0, c=0.0, t0=0.0, x0=0.0, vx0=0.0, z0=0.0, vz0=0.0,
        theta0=0.0, omega0=0.0):
    """Call the kernel with float arrays and return the filled ``out``."""
    times = np.asarray(times, dtype=float)
    out = np.full((times.size, N_COLUMNS), np.nan)
    f = [np.asarray(v, dtype=float) for v in (*x_table, *z_table, *pitch_table)]
    vehicle_motion(times, *f, frame, a, c, t0, x0, vx0, z0, vz0, theta0, omega0, out)
    return out


def assert_close(actual, expected, rtol, atol=0.0):
    np.testing.assert_allclose(actual, expected, rtol=rtol, atol=atol)


# A pitching case shared by the solve_ivp tests (SI units).
X_TABLE = (np.array([0.0, 0.01, 0.04, 0.1]), np.array([-50.0, -300.0, 100.0, 20.0]))
Z_TABLE = (np.array([0.0, 0.03, 0.08]), np.array([10.0, -80.0, 40.0]))
P_TABLE = (np.array([0.0, 0.02, 0.05, 0.09]), np.array([0.0, 400.0, -300.0, 50.0]))
INITIAL = dict(t0=0.0, x0=0.5, vx0=13.0, z0=-0.2, vz0=0.3, theta0=0.1, omega0=2.0)
A_OFFSET, C_OFFSET = 1.3, -0.4  # [m]


def reference_ivp(origin_accel, times):
    """Integrate ``y = (x, vx, z, vz, theta, omega)`` with solve_ivp.

    The integration restarts at every table breakpoint so that the solver
    never steps across a kink of the piecewise-linear tables.
    """
    breaks = np.concatenate([X_TABLE[0], Z_TABLE[0], P_TABLE[0], times])
    knots = np.unique(breaks[breaks >= INITIAL["t0"]])
    y = np.array([INITIAL[k] for k in ("x0", "vx0", "z0", "vz0", "theta0", "omega0")])

    def rhs(t, y):
        alpha = np.interp(t, *P_TABLE)
        ax, az = origin_accel(t, y[4], y[5], alpha)
        return [y[1], ax, y[3], az, y[5], alpha]

    states = {knots[0]: y}
    for t_start, t_end in zip(knots[:-1], knots[1:], strict=True):
        sol = solve_ivp(rhs, (t_start, t_end), y, method="DOP853",
                        rtol=SOLVE_IVP_RTOL, atol=1e-14)
        y = sol.y[:, -1]
        states[t_end] = y
    return np.array([states[t] for t in times])


def test_hand_calculation_constant_and_two_segment():
    # Constant table: x = x0 + v0 t + a t^2 / 2.
    t = np.array([0.0, 0.013, 0.04, 0.1])
    out = run(t, x_table=([0.0, 0.05], [-120.0, -120.0]), x0=0.3, vx0=15.0)
    assert_close(out[:, VX], 15.0 - 120.0 * t, ROUND_OFF)
    assert_close(out[:, X], 0.3 + 15.0 * t - 60.0 * t**2, ROUND_OFF)
    assert_close(out[:, AX], -120.0, 0.0)

    # Two segments: (0, -50) -> (0.02, -300) -> (0.05, -100), held after.
    def step(v, x, a0, a1, h):
        return v + a0 * h + (a1 - a0) * h / 2, x + v * h + a0 * h**2 / 2 + (a1 - a0) * h**2 / 6

    v1, x1 = step(15.0, 0.3, -50.0, -300.0, 0.02)    # t = 0.02
    v2, x2 = step(v1, x1, -300.0, -100.0, 0.03)      # t = 0.05
    v3, x3 = step(v2, x2, -100.0, -100.0, 0.03)      # t = 0.08, constant
    vh, xh = step(15.0, 0.3, -50.0, -175.0, 0.01)    # t = 0.01, mid-segment
    out = run([0.01, 0.02, 0.05, 0.08], x_table=([0.0, 0.02, 0.05], [-50.0, -300.0, -100.0]),
              x0=0.3, vx0=15.0)
    assert_close(out[:, VX], [vh, v1, v2, v3], ROUND_OFF)
    assert_close(out[:, X], [xh, x1, x2, x3], ROUND_OFF)
    assert_close(out[:, AX], [-175.0, -300.0, -100.0, -100.0], ROUND_OFF)
    # Nothing moves in z or pitch.
    assert np.all(out[:, [Z, VZ, AZ, THETA, OMEGA, ALPHA]] == 0.0)


EXAMPLE1_MS = np.array([0, 1, 7, 12, 13.5, 18, 21.5, 28, 32, 33, 36, 37, 42, 47, 50, 54, 58,
                        61, 76, 90, 100, 120, 300])
EXAMPLE1_G = np.array([-1.7, -1.4, -33.9, 2.8, 3.9, -21.2, -12.4, -9.2, -24.0, -24.0, -9.9,
                       -9.9, -26.9, -31.8, -25.9, -27.2, -32.2, -29.0, -6.9, -1.4, -1.4, 0, 0])


def test_tutorial_example1_pulse():
    table = (EXAMPLE1_MS / 1000.0, EXAMPLE1_G * G)
    v0 = 44.0 * FT
    times = np.arange(0, 301, 5) / 1000.0
    out = run(times, x_table=table, vx0=v0)

    def accel(s):
        return np.interp(s, *table)

    ref_v = np.empty_like(times)
    ref_x = np.empty_like(times)
    for k, t in enumerate(times):
        pts = table[0][(table[0] > 0) & (table[0] < t)]
        kw = dict(points=pts if pts.size else None, epsabs=1e-14, epsrel=1e-13, limit=500)
        ref_v[k] = v0 + quad(accel, 0.0, t, **kw)[0] if t > 0 else v0
        ref_x[k] = v0 * t + quad(lambda s, t=t: (t - s) * accel(s), 0.0, t, **kw)[0] if t > 0 else 0
    # quad converges to ~1e-14 on these piecewise polynomials; 1e-12 m/s
    # and 1e-12 m is far below anything physical and above its noise.
    assert_close(out[:, VX], ref_v, 0.0, atol=1e-12)
    assert_close(out[:, X], ref_x, 0.0, atol=1e-12)

    # Values printed in the tutorial (rounded to 0.01 in and 0.01 mph).
    out = run([0.070, 0.200], x_table=table, vx0=v0)
    assert abs(out[0, X] / INCH - 21.79) < 0.02
    assert abs(out[1, VX] / MPH - (-2.83)) < 0.02


def test_constant_pitch_acceleration_is_exact_parabola():
    t0, theta0, omega0, alpha = 0.01, 0.2, -3.0, 37.5
    times = np.linspace(t0, 0.2, 41)
    out = run(times, pitch_table=([0.0], [alpha]), t0=t0, theta0=theta0, omega0=omega0,
              x0=0.1, vx0=2.0)
    dt = times - t0
    assert_close(out[:, THETA], theta0 + omega0 * dt + alpha * dt**2 / 2, ROUND_OFF, 1e-16)
    assert_close(out[:, OMEGA], omega0 + alpha * dt, ROUND_OFF, 1e-16)
    assert np.all(out[:, ALPHA] == alpha)
    # No linear acceleration and a = c = 0: the origin coasts.
    assert_close(out[:, X], 0.1 + 2.0 * dt, ROUND_OFF)


def test_vehicle_frame_accelerometer_against_solve_ivp_and_inverse():
    a, c = A_OFFSET, C_OFFSET

    def origin_accel(t, th, om, al):
        # Slide 8-5, written out independently of the kernel.
        xdd_v = np.interp(t, *X_TABLE) - c * al + a * om**2
        zdd_v = np.interp(t, *Z_TABLE) + a * al + c * om**2
        return (xdd_v * math.cos(th) + zdd_v * math.sin(th),
                -xdd_v * math.sin(th) + zdd_v * math.cos(th))

    times = np.linspace(0.0, 0.15, 31)
    out = run(times, X_TABLE, Z_TABLE, P_TABLE, FRAME_VEHICLE, a, c, **INITIAL)
    ref = reference_ivp(origin_accel, times)
    for col, j in zip((X, VX, Z, VZ, THETA, OMEGA), range(6), strict=True):
        scale = np.max(np.abs(ref[:, j]))
        assert_close(out[:, col], ref[:, j], 0.0, atol=SOLVE_IVP_TOL * scale)

    # Inverse: the accelerometer reading rebuilt from the kernel's origin
    # motion reproduces the table values at the table times.
    t_tab = np.unique(np.concatenate([X_TABLE[0], Z_TABLE[0]]))
    o = run(t_tab, X_TABLE, Z_TABLE, P_TABLE, FRAME_VEHICLE, a, c, **INITIAL)
    th, om, al = o[:, THETA], o[:, OMEGA], o[:, ALPHA]
    along_i = o[:, AX] * np.cos(th) - o[:, AZ] * np.sin(th)
    along_k = o[:, AX] * np.sin(th) + o[:, AZ] * np.cos(th)
    reading_x = along_i + c * al - a * om**2
    reading_z = along_k - a * al - c * om**2
    # Round-off of a rotation and a few products of ~300 m/s^2 terms.
    assert_close(reading_x, np.interp(t_tab, *X_TABLE), 0.0, atol=1e-11)
    assert_close(reading_z, np.interp(t_tab, *Z_TABLE), 0.0, atol=1e-11)


def test_inertial_frame_with_offset_and_pitch_against_solve_ivp():
    a, c = A_OFFSET, C_OFFSET

    def origin_accel(t, th, om, al):
        # a_0 = a_P + (a om^2 - c al) i_v + (a al + c om^2) k_v.
        ri = a * om**2 - c * al
        rk = a * al + c * om**2
        return (np.interp(t, *X_TABLE) + ri * math.cos(th) + rk * math.sin(th),
                np.interp(t, *Z_TABLE) - ri * math.sin(th) + rk * math.cos(th))

    times = np.linspace(0.0, 0.15, 31)
    out = run(times, X_TABLE, Z_TABLE, P_TABLE, FRAME_INERTIAL, a, c, **INITIAL)
    ref = reference_ivp(origin_accel, times)
    for col, j in zip((X, VX, Z, VZ, THETA, OMEGA), range(6), strict=True):
        scale = np.max(np.abs(ref[:, j]))
        assert_close(out[:, col], ref[:, j], 0.0, atol=SOLVE_IVP_TOL * scale)
    # The reported accelerations are those the ODE used.
    expected = np.array([origin_accel(t, r[THETA], r[OMEGA], r[ALPHA])
                         for t, r in zip(times, out, strict=True)])
    assert_close(out[:, [AX, AZ]], expected, ROUND_OFF, 1e-12)


def test_sparse_output_times_match_dense_in_fast_rotation():
    # The state at a time must not depend on which other times are asked
    # for.  With only two output times the vehicle-frame quadrature spans
    # pieces over which theta turns by several radians (omega ~30 rad/s), so
    # this exercises the sub-division and the Gauss-Legendre order; the dense
    # run (0.1 ms steps) is quadrature-exact on tiny pieces.
    kw = dict(INITIAL, omega0=30.0)
    dense_t = np.linspace(0.0, 0.3, 3001)
    dense = run(dense_t, X_TABLE, Z_TABLE, P_TABLE, FRAME_VEHICLE, A_OFFSET, C_OFFSET, **kw)
    sparse = run([0.0, 0.3], X_TABLE, Z_TABLE, P_TABLE, FRAME_VEHICLE, A_OFFSET, C_OFFSET, **kw)
    # 3000 accumulated steps of round-off (measured 3.6e-13 of the peak, in z).
    scale = np.max(np.abs(dense), axis=0)
    assert np.all(np.abs(sparse[-1] - dense[-1]) <= 2e-12 * scale)
    assert abs(dense[-1, THETA] - 0.1) > 6.0  # really a fast rotation


def test_frames_agree_without_pitch():
    times = np.linspace(0.0, 0.12, 25)
    kw = dict(a=A_OFFSET, c=C_OFFSET, x0=0.5, vx0=13.0, z0=-0.2, vz0=0.3)
    inertial = run(times, X_TABLE, Z_TABLE, frame=FRAME_INERTIAL, **kw)
    vehicle = run(times, X_TABLE, Z_TABLE, frame=FRAME_VEHICLE, **kw)
    # Closed form versus Gauss-Legendre of a linear integrand: round-off.
    assert_close(vehicle, inertial, ROUND_OFF, 1e-15)


def test_constant_pitch_angle_rotates_the_tables():
    # With theta fixed the vehicle-frame tables equal inertial tables
    # rotated by theta: a sign check of the rotation (shared time axis).
    theta = 0.3
    t_tab = np.array([0.0, 0.02, 0.06])
    fx, fz = np.array([-100.0, -250.0, 30.0]), np.array([20.0, -60.0, 5.0])
    gx = fx * math.cos(theta) + fz * math.sin(theta)
    gz = -fx * math.sin(theta) + fz * math.cos(theta)
    times = np.linspace(0.0, 0.1, 11)
    vehicle = run(times, (t_tab, fx), (t_tab, fz), frame=FRAME_VEHICLE, theta0=theta)
    inertial = run(times, (t_tab, gx), (t_tab, gz), frame=FRAME_INERTIAL, theta0=theta)
    assert_close(vehicle, inertial, ROUND_OFF, 1e-14)


def test_constant_extrapolation():
    table = ([0.01, 0.02], [-100.0, -200.0])
    assert table_value(np.array(table[0]), np.array(table[1]), -5.0) == -100.0
    assert table_value(np.array(table[0]), np.array(table[1]), 0.015) == -150.0
    assert table_value(np.array(table[0]), np.array(table[1]), 7.0) == -200.0
    assert table_value(np.array([0.5]), np.array([3.0]), 0.0) == 3.0

    times = np.array([0.0, 0.005, 0.01, 0.02, 0.03, 0.05])
    out = run(times, x_table=table, pitch_table=table, vx0=10.0)
    assert np.array_equal(out[:, AX], [-100.0, -100.0, -100.0, -200.0, -200.0, -200.0])
    assert np.array_equal(out[:, ALPHA], out[:, AX])
    area = -100.0 * 0.01 - 150.0 * 0.01 - 200.0 * 0.03
    assert_close(out[-1, VX], 10.0 + area, ROUND_OFF)
    assert_close(out[-1, OMEGA], area, ROUND_OFF)
    # Before the table the acceleration is the first value, not zero.
    assert_close(out[1, VX], 10.0 - 100.0 * 0.005, ROUND_OFF)


@settings(deadline=None, max_examples=200)
@given(
    st.lists(st.floats(0.0, 0.2), min_size=1, max_size=5, unique=True),
    st.lists(st.floats(-500.0, 500.0), min_size=5, max_size=5),
    st.floats(-0.05, 0.1),
    st.floats(0.0, 0.3),
    st.lists(st.floats(0.0, 1.0), max_size=4),
    st.floats(-20.0, 20.0),
)
def test_velocity_is_trapezoid_area(tab_t, tab_a, t0, span, fractions, v0):
    tab_t = np.sort(tab_t)
    assume(np.all(np.diff(tab_t) > 1e-6))
    tab_a = np.array(tab_a[: tab_t.size])
    t_end = t0 + span
    times = np.sort(np.concatenate([[t0], t0 + span * np.array(fractions), [t_end]]))
    times = np.clip(times, t0, t_end)
    out = run(times, x_table=(tab_t, tab_a), t0=t0, vx0=v0)

    # The table is linear between these knots, so the trapezoid is exact.
    knots = np.unique(np.concatenate([[t0, t_end], tab_t[(tab_t > t0) & (tab_t < t_end)]]))
    values = np.interp(knots, tab_t, tab_a)
    area = np.sum(0.5 * (values[1:] + values[:-1]) * np.diff(knots))
    # Round-off relative to the sum of the magnitudes being added.
    scale = abs(v0) + np.sum(np.abs(values)) * span + 1e-300
    assert abs(out[-1, VX] - (v0 + area)) <= 1e-13 * scale


@pytest.mark.parametrize("frame", [FRAME_INERTIAL, FRAME_VEHICLE])
def test_repeated_times_and_bad_frame(frame):
    out = run([0.0, 0.01, 0.01, 0.02], X_TABLE, Z_TABLE, P_TABLE, frame, **INITIAL)
    assert np.array_equal(out[1], out[2])
    with pytest.raises(ValueError):
        run([0.0], frame=2)
