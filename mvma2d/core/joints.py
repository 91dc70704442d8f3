"""Joint resistance, muscles, the neck axial element and the shoulder (Modules 2, 3).

Every element is a small kernel of plain floats and float64 rows:

* body joints (slides 2-12..2-15): a parameter row with the ``J_*`` indices of
  :mod:`mvma2d.core.layout`, the relative angle ``psi`` [rad] and its rate
  ``psid`` [rad/s]; elastic, joint-stop, friction and viscous torques are
  available one by one (output categories 23-26) or together in an ``out``
  row indexed by ``JT_*``;
* the Maxwell muscle element (slides 2-16..2-19), rows indexed by ``MU_*``;
* the neck axial element (slide 3-9), rows indexed by ``NA_*``;
* the shoulder excursion (slide 3-14), a row indexed by ``SH_*``.

Path-dependent state (largest joint-stop penetrations, largest shoulder
excess, muscle damper elongations) lives in float64 arrays laid out by the
``JS_*``, ``SHS_*`` and ``MUS_*`` indices.  The force and torque kernels only
read it, so that the four Runge-Kutta stages of a step all see the same
history; the ``*_update`` kernels write it, once per accepted step, with the
end-of-step coordinates.

Sign convention: every returned torque or force is the generalized force on
the coordinate it is computed from (``psi``, a length, ``xs``/``zs``), so a
resisting element returns a value of the opposite sign to its deformation.

Hysteresis (slide 2-13)
-----------------------
With ``x >= 0`` the penetration past a stop, ``f(x) = K1 x + K2 x^2 + K3 x^3``
the loading magnitude, ``X`` the largest ``x`` reached, ``T = f(X)`` and
``E = K1 X^2/2 + K2 X^3/3 + K3 X^4/4`` the loading energy, the unloading
magnitude ``u(x)`` (for ``x < X``) is a quadratic through ``(X, T)`` with area
``A = R E`` over ``[0, X]``:

* ``3 A <= T X``: ``u = T ((x - x0) / (X - x0))^2`` for ``x >= x0``, zero
  below, with ``x0 = X - 3 A / T`` (``R = 0`` gives ``x0 = X``: the torque
  drops to zero as soon as the stop unloads);
* ``T X / 3 < A <= 2 T X / 3``: ``u = a x + b x^2`` with
  ``a = (6 A - 2 T X) / X^2`` and ``b = (3 T X - 6 A) / X^3``;
* ``A > 2 T X / 3`` (a concave loading curve, e.g. ``K2 < 0``, with ``R``
  near one): no quadratic through the origin and ``(X, T)`` with that area is
  monotonic on ``[0, X]``; the nearest monotonic one is used,
  ``u = T (2 x / X - (x / X)^2)`` (area ``2 T X / 3``, zero slope at ``X``),
  so such a stop restores less than ``R E``;
* ``R >= 1``: unloading follows the loading curve exactly.

Both quadratic forms are continuous in ``A`` at ``A = T X / 3`` (where both are
``T (x / X)^2``).  Reloading below ``X`` climbs the same curve back to
``(X, T)`` and then follows ``f``; the update raises ``X``.  ``R`` is clamped
to ``[0, 1]``; if ``T <= 0`` (coefficients making the stop push outward) the
stop unloads along its loading curve, and if ``E < 0`` with ``T > 0`` the
restored energy is taken as zero.
"""

import math

from mvma2d.core._jit import jit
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
from mvma2d.core.vehicle import table_value

# ---------------------------------------------------------------------------
# Polynomial loading with quadratic unloading (shared by joint stops and the
# shoulder excess)
# ---------------------------------------------------------------------------


@jit
def loading_magnitude(k1, k2, k3, x):
    """Loading magnitude ``K1 x + K2 x^2 + K3 x^3`` of a stop (slide 2-12).

    Parameters
    ----------
    k1, k2, k3 : float
        Linear, quadratic, cubic coefficients [N-m/rad^n or N/m^n].
    x : float
        Penetration past the stop, ``>= 0`` [rad or m].

    Returns
    -------
    float
        Magnitude of the resisting torque or force [N-m or N].
    """
    return x * (k1 + x * (k2 + x * k3))


@jit
def loading_energy(k1, k2, k3, x):
    """Energy stored by loading a stop from 0 to `x` along its loading curve.

    Parameters
    ----------
    k1, k2, k3 : float
        Linear, quadratic, cubic coefficients [N-m/rad^n or N/m^n].
    x : float
        Penetration, ``>= 0`` [rad or m].

    Returns
    -------
    float
        ``K1 x^2/2 + K2 x^3/3 + K3 x^4/4`` [J].
    """
    return x * x * (k1 / 2.0 + x * (k2 / 3.0 + x * k3 / 4.0))


@jit
def unloading_curve(k1, k2, k3, r, xmax):
    """Quadratic unloading curve from the turnaround `xmax` (slide 2-13).

    The curve is ``u(x) = a s + b s^2`` with ``s = w - (xmax - x)`` (that is
    ``x - x0``, ``x0 = xmax - w``) for ``x0 <= x <= xmax`` and zero for
    ``x < x0``; see the module docstring for the three forms, their valid
    ranges and the monotonic fallback.  The width `w` is returned rather
    than ``x0`` so that ``s`` stays accurate near the turnaround when `w` is
    small (small R).

    Parameters
    ----------
    k1, k2, k3 : float
        Loading coefficients [N-m/rad^n or N/m^n].
    r : float
        R-ratio: fraction of the loading energy restored on complete
        unloading [-]; clamped to ``[0, 1]``.
    xmax : float
        Largest penetration reached, ``>= 0`` [rad or m].

    Returns
    -------
    w : float
        Width ``xmax - x0`` of the loaded part of the curve; the unloading
        torque is zero below ``x0 = xmax - w`` [rad or m].
    a : float
        Linear coefficient in ``s`` [N-m/rad or N/m].
    b : float
        Quadratic coefficient in ``s`` [N-m/rad^2 or N/m^2].
    elastic : bool
        True when the stop unloads along its loading curve (``R >= 1``, no
        history, or a non-positive turnaround magnitude); then `w`, `a`,
        `b` are zero and meaningless.
    """
    tmax = loading_magnitude(k1, k2, k3, xmax)
    if r >= 1.0 or xmax <= 0.0 or tmax <= 0.0:
        return 0.0, 0.0, 0.0, True
    area = max(r, 0.0) * loading_energy(k1, k2, k3, xmax)
    # a loading curve with negative stored energy restores nothing
    area = max(area, 0.0)
    tx = tmax * xmax
    if 3.0 * area <= tx:
        width = 3.0 * area / tmax   # xmax - x0: the area of T (s/w)^2 over w is T w / 3
        b = tmax / (width * width) if width > 0.0 else math.inf
        if b == math.inf:
            # R = 0 (or so small that b overflows): vertical drop at xmax
            return 0.0, 0.0, 0.0, False
        return width, 0.0, b, False
    # monotonic on [0, xmax] only while the slope at xmax, (4 T X - 6 A) / X^2, is >= 0
    area = min(area, 2.0 * tx / 3.0)
    a = (6.0 * area - 2.0 * tx) / (xmax * xmax)
    b = (3.0 * tx - 6.0 * area) / (xmax * xmax * xmax)
    return xmax, a, b, False


@jit
def hysteresis_magnitude(k1, k2, k3, r, x, xmax):
    """Resisting magnitude at penetration `x` given the largest one so far.

    Parameters
    ----------
    k1, k2, k3 : float
        Loading coefficients [N-m/rad^n or N/m^n].
    r : float
        R-ratio [-].
    x : float
        Current penetration [rad or m]; zero magnitude for ``x <= 0``.
    xmax : float
        Largest penetration at the last accepted step [rad or m].

    Returns
    -------
    float
        ``f(x)`` at or beyond `xmax` (loading, including within-step
        excursions past the stored maximum), the unloading curve below it
        [N-m or N].
    """
    if x <= 0.0:
        return 0.0
    if x >= xmax:
        return loading_magnitude(k1, k2, k3, x)
    w, a, b, elastic = unloading_curve(k1, k2, k3, r, xmax)
    if elastic:
        return loading_magnitude(k1, k2, k3, x)
    s = w - (xmax - x)   # xmax - x is exact near the turnaround
    if s <= 0.0:
        return 0.0
    return s * (a + b * s)


@jit
def stop_absorbed_energy(k1, k2, k3, r, xmax):
    """Energy absorbed by a loading to `xmax` followed by complete unloading.

    Parameters
    ----------
    k1, k2, k3 : float
        Loading coefficients [N-m/rad^n or N/m^n].
    r : float
        R-ratio [-].
    xmax : float
        Turnaround penetration [rad or m].

    Returns
    -------
    float
        Loading energy minus the area under the unloading curve [J];
        ``(1 - R) E`` except where the monotonic fallback applies.
    """
    if xmax <= 0.0:
        return 0.0
    energy = loading_energy(k1, k2, k3, xmax)
    w, a, b, elastic = unloading_curve(k1, k2, k3, r, xmax)
    if elastic:
        return 0.0
    return energy - w * w * (a / 2.0 + b * w / 3.0)


# ---------------------------------------------------------------------------
# Body joints (slides 2-12..2-15)
# ---------------------------------------------------------------------------


@jit
def elastic_torque(par, psi):
    """Linear elastic torque about the natural angle.

    Parameters
    ----------
    par : ndarray of float64, shape (N_JOINT,)
        Joint resistance row (``J_*``).
    psi : float
        Relative joint angle [rad].

    Returns
    -------
    float
        ``-elastic (psi - natural)`` [N-m].
    """
    return -par[J_ELASTIC] * (psi - par[J_NATURAL])


@jit
def stop_torque(par, psi, state):
    """Nonlinear joint-stop torque with hysteresis (slides 2-12, 2-13).

    Parameters
    ----------
    par : ndarray of float64, shape (N_JOINT,)
        Joint resistance row (``J_*``).
    psi : float
        Relative joint angle [rad].
    state : ndarray of float64, shape (N_JOINT_STATE,)
        Largest penetrations past the upper and lower stops (``JS_*``) [rad];
        read only.

    Returns
    -------
    float
        ``-sgn(D) m(|D|)`` summed over the stops that are penetrated, ``D =
        psi - upper > 0`` or ``D = psi - lower < 0``, with ``m`` the loading
        or unloading magnitude of that side's history [N-m].
    """
    k1 = par[J_STOP_LINEAR]
    k2 = par[J_STOP_QUADRATIC]
    k3 = par[J_STOP_CUBIC]
    r = par[J_R_RATIO]
    torque = 0.0
    # each side is tested on its own: with upper < lower (odd data) both act
    d = psi - par[J_UPPER_STOP]
    if d > 0.0:
        torque -= hysteresis_magnitude(k1, k2, k3, r, d, state[JS_UPPER_MAX])
    d = par[J_LOWER_STOP] - psi
    if d > 0.0:
        torque += hysteresis_magnitude(k1, k2, k3, r, d, state[JS_LOWER_MAX])
    return torque


@jit
def viscous_torque(par, psid):
    """Viscous torque.

    Parameters
    ----------
    par : ndarray of float64, shape (N_JOINT,)
        Joint resistance row (``J_*``).
    psid : float
        Relative angular rate [rad/s].

    Returns
    -------
    float
        ``-viscous psid`` [N-m].
    """
    return -par[J_VISCOUS] * psid


@jit
def friction_torque(par, psid):
    """Constant friction torque with the velocity-threshold ramp (slide 2-14).

    Parameters
    ----------
    par : ndarray of float64, shape (N_JOINT,)
        Joint resistance row (``J_*``).
    psid : float
        Relative angular rate [rad/s].

    Returns
    -------
    float
        ``-F clamp(psid / V, -1, 1)``; with ``V <= 0``, ``-F sgn(psid)`` [N-m].
    """
    f = par[J_FRICTION]
    v = par[J_THRESHOLD]
    if v > 0.0:
        ratio = psid / v
        if ratio > 1.0:
            ratio = 1.0
        elif ratio < -1.0:
            ratio = -1.0
        return -f * ratio
    if psid > 0.0:
        return -f
    if psid < 0.0:
        return f
    return 0.0


@jit
def joint_torques(par, psi, psid, state, out):
    """All four torque components of one joint.

    Parameters
    ----------
    par : ndarray of float64, shape (N_JOINT,)
        Joint resistance row (``J_*``).
    psi : float
        Relative joint angle [rad].
    psid : float
        Its rate [rad/s].
    state : ndarray of float64, shape (N_JOINT_STATE,)
        Stop history (``JS_*``) [rad]; read only.
    out : ndarray of float64, shape (N_JOINT_TORQUE,)
        Filled with the elastic, joint-stop, friction and viscous torques at
        ``JT_ELASTIC``, ``JT_STOP``, ``JT_FRICTION``, ``JT_VISCOUS`` [N-m].

    Returns
    -------
    float
        Their sum [N-m].
    """
    out[JT_ELASTIC] = elastic_torque(par, psi)
    out[JT_STOP] = stop_torque(par, psi, state)
    out[JT_FRICTION] = friction_torque(par, psid)
    out[JT_VISCOUS] = viscous_torque(par, psid)
    return out[JT_ELASTIC] + out[JT_STOP] + out[JT_FRICTION] + out[JT_VISCOUS]


@jit
def joint_update(par, psi, state):
    """Record the stop penetrations of an accepted step (call once per step).

    Parameters
    ----------
    par : ndarray of float64, shape (N_JOINT,)
        Joint resistance row (``J_*``).
    psi : float
        Relative joint angle at the end of the accepted step [rad].
    state : ndarray of float64, shape (N_JOINT_STATE,)
        Stop history (``JS_*``) [rad]; each side's maximum is raised to the
        current penetration when that is larger.
    """
    d = psi - par[J_UPPER_STOP]
    if d > state[JS_UPPER_MAX]:
        state[JS_UPPER_MAX] = d
    d = par[J_LOWER_STOP] - psi
    if d > state[JS_LOWER_MAX]:
        state[JS_LOWER_MAX] = d


@jit
def neck_joint_row(flexion, extension, psi):
    """Pick the resistance row of a neck joint (slide 2-15).

    Parameters
    ----------
    flexion, extension : ndarray of float64, shape (N_JOINT,)
        The joint's flexion and extension rows (``J_*``); both must carry
        the same natural angle, the flexion row's is the one compared.
    psi : float
        Relative joint angle [rad].

    Returns
    -------
    ndarray of float64
        `flexion` when ``psi < natural``, otherwise `extension`.

    Notes
    -----
    One stop history serves both rows: its upper side is penetrated in
    practice only with the extension row, its lower side with the flexion
    row, so pass the same ``state`` to :func:`joint_torques` and
    :func:`joint_update` with whichever row this returns.
    """
    if psi < flexion[J_NATURAL]:
        return flexion
    return extension


@jit
def neck_joint_torques(flexion, extension, psi, psid, state, out):
    """:func:`joint_torques` for a neck joint with the row picked by `psi`.

    Parameters
    ----------
    flexion, extension : ndarray of float64, shape (N_JOINT,)
        Flexion and extension rows (``J_*``).
    psi, psid : float
        Relative angle [rad] and rate [rad/s].
    state : ndarray of float64, shape (N_JOINT_STATE,)
        Stop history [rad]; read only.
    out : ndarray of float64, shape (N_JOINT_TORQUE,)
        Torque components [N-m].

    Returns
    -------
    float
        Total torque [N-m].
    """
    return joint_torques(neck_joint_row(flexion, extension, psi), psi, psid, state, out)


@jit
def neck_joint_update(flexion, extension, psi, state):
    """:func:`joint_update` for a neck joint with the row picked by `psi`.

    Parameters
    ----------
    flexion, extension : ndarray of float64, shape (N_JOINT,)
        Flexion and extension rows (``J_*``).
    psi : float
        Relative angle at the end of the accepted step [rad].
    state : ndarray of float64, shape (N_JOINT_STATE,)
        Stop history [rad], updated in place.
    """
    joint_update(neck_joint_row(flexion, extension, psi), psi, state)


# ---------------------------------------------------------------------------
# Energy bookkeeping
# ---------------------------------------------------------------------------


@jit
def absorbed_power(force, rate):
    """Power absorbed by a resisting element.

    Parameters
    ----------
    force : float
        Generalized force or torque of the element [N or N-m].
    rate : float
        Rate of the coordinate it acts on [m/s or rad/s].

    Returns
    -------
    float
        ``-force rate`` [W]; positive when the element absorbs energy.
    """
    return -force * rate


@jit
def friction_power(par, psid):
    """Power absorbed by the constant-friction torque of a joint.

    Parameters
    ----------
    par : ndarray of float64, shape (N_JOINT,)
        Joint resistance row (``J_*``).
    psid : float
        Relative angular rate [rad/s].

    Returns
    -------
    float
        ``-T_f psid >= 0`` [W].
    """
    return -friction_torque(par, psid) * psid


@jit
def viscous_power(par, psid):
    """Power absorbed by the viscous torque of a joint.

    Parameters
    ----------
    par : ndarray of float64, shape (N_JOINT,)
        Joint resistance row (``J_*``).
    psid : float
        Relative angular rate [rad/s].

    Returns
    -------
    float
        ``viscous psid^2`` [W].
    """
    return par[J_VISCOUS] * psid * psid


@jit
def joint_stop_absorbed_energy(par, state):
    """Energy a joint's stops absorb if unloaded completely from their histories.

    Parameters
    ----------
    par : ndarray of float64, shape (N_JOINT,)
        Joint resistance row (``J_*``).
    state : ndarray of float64, shape (N_JOINT_STATE,)
        Stop history (``JS_*``) [rad].

    Returns
    -------
    float
        Sum over both stops of loading energy minus restored energy [J].
    """
    k1 = par[J_STOP_LINEAR]
    k2 = par[J_STOP_QUADRATIC]
    k3 = par[J_STOP_CUBIC]
    r = par[J_R_RATIO]
    return (stop_absorbed_energy(k1, k2, k3, r, state[JS_UPPER_MAX])
            + stop_absorbed_energy(k1, k2, k3, r, state[JS_LOWER_MAX]))


# ---------------------------------------------------------------------------
# Muscle Maxwell element (slides 2-16..2-19)
# ---------------------------------------------------------------------------


@jit
def muscle_activity(time, values, t):
    """Muscle activity level ``M(t)`` from its piecewise-linear table.

    Parameters
    ----------
    time : ndarray of float64
        Strictly increasing table times [s].
    values : ndarray of float64
        Activity levels at those times [-, the deck's activity unit].
    t : float
        Time [s].

    Returns
    -------
    float
        Linear interpolation, constant beyond the ends.
    """
    return table_value(time, values, t)


@jit
def muscle_coefficients(par, m):
    """Spring and damper coefficients of a muscle at activity `m`.

    Parameters
    ----------
    par : ndarray of float64, shape (N_MUSCLE,)
        Muscle row (``MU_*``).
    m : float
        Activity level ``M(t)``.

    Returns
    -------
    k : float
        ``a1 + a2 |M|`` [N-m/rad or N/m].
    c : float
        ``a3 |M|`` [N-m-s/rad or N-s/m].
    """
    am = abs(m)
    return par[MU_A1] + par[MU_A2] * am, par[MU_A3] * am


@jit
def muscle_tension(par, m, y, state):
    """Tension of a Maxwell muscle element.

    Parameters
    ----------
    par : ndarray of float64, shape (N_MUSCLE,)
        Muscle row (``MU_*``).
    m : float
        Activity level at the evaluation time.
    y : float
        Deformation: ``psi - psi0`` for an angle muscle [rad], a length
        change for the neck and shoulder force muscles [m].
    state : ndarray of float64, shape (N_MUSCLE_STATE,)
        Damper elongation ``x_d`` at ``MUS_DAMPER`` [rad or m]; read only.

    Returns
    -------
    float
        ``-k (y - x_d)`` [N-m or N]; zero when ``c <= 0`` (a slack element:
        no damper to hold the spring).
    """
    k, c = muscle_coefficients(par, m)
    if c <= 0.0:
        return 0.0
    return -k * (y - state[MUS_DAMPER])


@jit
def muscle_update(par, m, y, dt, state):
    """Advance the damper elongation over an accepted step (call once per step).

    Solves ``c dx_d/dt = k (y - x_d)`` exactly with `y`, `k` and `c` held at
    the values passed (those at the end of the step):
    ``x_d <- y + (x_d - y) exp(-k dt / c)``.

    Parameters
    ----------
    par : ndarray of float64, shape (N_MUSCLE,)
        Muscle row (``MU_*``).
    m : float
        Activity level at the end of the step.
    y : float
        Deformation at the end of the step [rad or m].
    dt : float
        Step length [s].
    state : ndarray of float64, shape (N_MUSCLE_STATE,)
        ``x_d`` at ``MUS_DAMPER`` [rad or m], updated in place; with
        ``c <= 0`` it is set to `y` (the slack element follows).
    """
    k, c = muscle_coefficients(par, m)
    if c <= 0.0:
        state[MUS_DAMPER] = y
        return
    state[MUS_DAMPER] = y + (state[MUS_DAMPER] - y) * math.exp(-k * dt / c)


@jit
def muscle_power(par, m, y, state):
    """Power dissipated in the damper of a Maxwell muscle element.

    Parameters
    ----------
    par : ndarray of float64, shape (N_MUSCLE,)
        Muscle row (``MU_*``).
    m : float
        Activity level.
    y : float
        Deformation [rad or m].
    state : ndarray of float64, shape (N_MUSCLE_STATE,)
        Damper elongation [rad or m]; read only.

    Returns
    -------
    float
        ``c (dx_d/dt)^2 = T^2 / c >= 0`` [W]; zero for a slack element.
    """
    k, c = muscle_coefficients(par, m)
    if c <= 0.0:
        return 0.0
    t = muscle_tension(par, m, y, state)
    return t * t / c


# ---------------------------------------------------------------------------
# Neck axial element (slide 3-9)
# ---------------------------------------------------------------------------


@jit
def neck_axial_force(elongation, compression, d, dd):
    """Spring and damper forces of the extensible neck link.

    Parameters
    ----------
    elongation, compression : ndarray of float64, shape (N_NECK_AXIAL,)
        Rows (``NA_*``) of cards 213 and 242.
    d : float
        Deformation ``Ln - Ln0`` from the initial neck length [m].
    dd : float
        Its rate [m/s].

    Returns
    -------
    spring : float
        ``-(k1 d + k2 d|d| + k3 d^3)`` [N], positive lengthening.
    damper : float
        ``-c dd`` [N].

    Notes
    -----
    The elongation row applies for ``d > 0``, the compression row for
    ``d < 0``; at ``d == 0`` (spring force zero) the damper of the side the
    link is moving into is used.
    """
    if d > 0.0 or (d == 0.0 and dd > 0.0):
        row = elongation
    else:
        row = compression
    spring = -d * (row[NA_LINEAR] + abs(d) * row[NA_QUADRATIC] + d * d * row[NA_CUBIC])
    return spring, -row[NA_DAMPING] * dd


# ---------------------------------------------------------------------------
# Shoulder excursion (slide 3-14)
# ---------------------------------------------------------------------------


@jit
def shoulder_periodic_factor(par, theta_s):
    """Direction factor of the shoulder spring coefficients.

    Parameters
    ----------
    par : ndarray of float64, shape (N_SHOULDER,)
        Shoulder row (``SH_*``).
    theta_s : float
        ``atan2(zs, xs)`` [rad].

    Returns
    -------
    float
        ``1 + c1 cos ts + s1 sin ts + c2 cos 2ts + s2 sin 2ts`` [-].
    """
    return (1.0 + par[SH_C1] * math.cos(theta_s) + par[SH_S1] * math.sin(theta_s)
            + par[SH_C2] * math.cos(2.0 * theta_s) + par[SH_S2] * math.sin(2.0 * theta_s))


@jit
def shoulder_force(par, xs, zs, xsd, zsd, state):
    """Generalized forces of the shoulder excursion element on ``xs`` and ``zs``.

    Parameters
    ----------
    par : ndarray of float64, shape (N_SHOULDER,)
        Shoulder row (``SH_*``).
    xs, zs : float
        Joint 7 from the rest point 9 in upper torso axes [m].
    xsd, zsd : float
        Their rates [m/s].
    state : ndarray of float64, shape (N_SHOULDER_STATE,)
        Largest excess beyond the sinus circle at ``SHS_EXCESS_MAX`` [m];
        read only.

    Returns
    -------
    fx_spring, fz_spring : float
        ``-phi k1 s`` plus, beyond the circle (``e = r - R > 0``),
        ``-phi m(e) s / r`` with ``m`` the loading magnitude ``k2 e^2 + k3
        e^3`` or its quadratic unloading curve (R-ratio = restitution) [N].
    fx_viscous, fz_viscous : float
        ``-c ds/dt`` [N].

    Notes
    -----
    ``phi`` is :func:`shoulder_periodic_factor` at ``theta_s = atan2(zs,
    xs)``.  The unloading curve is built from the unscaled coefficients and
    then scaled by ``phi``, which is the same curve as building it from the
    scaled ones (the construction is homogeneous in the coefficients).
    """
    r = math.hypot(xs, zs)
    phi = shoulder_periodic_factor(par, math.atan2(zs, xs))
    k1 = phi * par[SH_LINEAR]
    fx = -k1 * xs
    fz = -k1 * zs
    e = r - par[SH_RADIUS]
    if e > 0.0:
        g = phi * hysteresis_magnitude(0.0, par[SH_QUADRATIC], par[SH_CUBIC],
                                       par[SH_RESTITUTION], e, state[SHS_EXCESS_MAX])
        fx -= g * xs / r
        fz -= g * zs / r
    c = par[SH_DAMPING]
    return fx, fz, -c * xsd, -c * zsd


@jit
def shoulder_update(par, xs, zs, state):
    """Record the shoulder excess of an accepted step (call once per step).

    Parameters
    ----------
    par : ndarray of float64, shape (N_SHOULDER,)
        Shoulder row (``SH_*``).
    xs, zs : float
        Excursion at the end of the step [m].
    state : ndarray of float64, shape (N_SHOULDER_STATE,)
        Largest excess [m], raised in place when exceeded.
    """
    e = math.hypot(xs, zs) - par[SH_RADIUS]
    if e > state[SHS_EXCESS_MAX]:
        state[SHS_EXCESS_MAX] = e
