"""Contact materials: loading, breakdown, spike, saturation, hysteresis, shared deflection (Module 6).

One kernel set serves ellipse, region and webbing materials; the deflection
``d`` is whatever the curves are written in (m, or belt strain [-], in which
case forces stay in N and energies come out in N per unit strain).

Arrays (all float64; indices stored as floats and read with ``int()``)
---------------------------------------------------------------------
* ``materials[m, MAT_*]``: one row per material (:mod:`mvma2d.pack.materials`
  builds them from a deck, SI); ``MAT_RIGID`` marks a rigid element.
* ``curves[c, CUR_*]``: one row per curve, its points ``points[k, PT_X/PT_Y]``
  for ``k`` in ``start .. start + count - 1``.  A table (``CURVE_TABLE``) is
  linear between points and held beyond the ends.  A polynomial
  (``CURVE_POLYNOMIAL``) keeps its coefficients in ``PT_Y``:
  ``x^p (c_0 + c_1 x + ...)`` with ``p = CUR_POWER`` (1 for loading curves,
  ``a1 d + ... + a6 d^6``; 0 for ratio curves, ``c0 + ... + c5 d^5``).
  A curve index below zero is the zero curve.
* ``state[s, MST_*]``: the path of one element (zeros: virgin).  Force
  kernels only read it; :func:`material_update` writes it once per accepted
  step with the end-of-step deflection, so all Runge-Kutta stages of a step
  see the same history (as ``core.joints``).

Loading (slides 6-1-5..6-1-7)
-----------------------------
Static curve ``h(d)``: the static curve ``f(d)`` up to ``delta_D``; beyond
it (breakdown, only when ``delta_D > 0``) the straight line
``f(delta_D) (delta_F - d) / (delta_F - delta_D)`` to zero at ``delta_F``,
zero from ``delta_F`` on; points of ``f`` beyond ``delta_D`` are ignored.
Saturation (``F_sat > 0``) limits the static part pointwise:
``f_s(d) = max(0, min(h(d), F_sat))``.  The spike curve ``sp(d)`` (zero for
``d >= delta_B``) is added unsaturated.  Spike rule (slide 6-1-6): while the
largest deflection ``X`` has not exceeded ``delta_A`` the spike is part of the
curve everywhere (loading, unloading, reloading); once it has, the spike is
added only on virgin loading ``d >= X`` (so reloading below ``delta_A``
follows the static curve alone).  The total force is clamped at ``>= 0``.

Unloading and reloading from ``X`` (slides 6-1-8..6-1-13, 6-2-9, 6-2-10)
------------------------------------------------------------------------
With ``F = f_s(X)``, ``A_L = int_0^X f_s`` (:func:`loading_energy`), ``G``,
``R`` the ratio curves at ``X`` clamped to [0, 1], ``omega = G X`` and
``w = X - omega``, the static part below ``X`` follows
``u(d) = F (p t + (1 - p) t^n)``, ``t = (d - omega) / w`` (zero for
``t <= 0``), chosen in this order:

1. saturated at ``X`` (``F_sat > 0`` and ``h(X) >= F_sat``): a straight line
   (``p = 1``) from ``(X, F_sat)`` with slope ``beta`` (``w = F_sat / beta``)
   or, with ``beta = 0``, to ``omega = G X``;
2. ``X <= delta_C`` or no ratio curves: back along the loading curve;
3. otherwise the restored area ``A = R A_L`` over ``[omega, X]``, with
   ``r = A / (F w)``:

   * ``1/3 <= r <= 1/2``: the quadratic ``u = a s + b s^2`` (``s = d - omega``)
     through ``(omega, 0)``, ``(X, F)`` with area ``A``, i.e. ``n = 2``,
     ``p = 6 r - 2`` (``a = p F / w >= 0``, ``b = (1 - p) F / w^2 >= 0``);
   * ``r > 1/2`` (``R > C / A_L``, ``C = F w / 2``: incompatible G and R):
     the straight line to ``omega`` (``p = 1``), ignoring R, and
     ``MST_INCOMPATIBLE`` is set while that curve applies; once a step ends
     below such an ``X`` (the unloading really ignored R), the sticky
     ``MST_UNLOADED_INCOMPATIBLE`` is set and a warning is due;
   * ``0 < r < 1/3``: no quadratic through both points with that area is
     monotonic (it dips below zero), so ``u = F t^n`` with
     ``n = 1 / r - 1 > 2``, which keeps both ``omega`` and ``A`` exact and is
     still concave upward (continuous with the quadratic at ``r = 1/3``);
   * ``A = 0`` (``n`` infinite), ``F <= 0`` or ``w <= 0``: the static force
     drops to zero below ``X``.

Reloading below ``X`` climbs the same curve back to ``(X, F)`` and then
follows the loading curve; the update raises ``X`` and rebuilds the curve.

Shared deflection (slide 6-2-2): see :func:`shared_deformation`.
"""

import math

import numpy as np

from mvma2d.core._jit import jit
from mvma2d.core.tables import bracket

# material parameter row (SI)
MAT_RIGID = 0              # 1.0: rigid element (no curves)
MAT_SPIKE_PEAK = 1         # delta_A [m]
MAT_SPIKE_CUTOFF = 2       # delta_B [m]; spike zero from here on (0: no spike)
MAT_YIELD = 3              # delta_C [m]
MAT_BREAKDOWN_START = 4    # delta_D [m]; 0: no breakdown
MAT_BREAKDOWN_END = 5      # delta_F [m]
MAT_SATURATION = 6         # F_sat [N]; 0: none
MAT_SLOPE = 7              # beta [N/m], unloading slope from saturation; 0: G-ratio line
MAT_EPSILON = 8            # shared-deflection force epsilon [N]
MAT_STATIC = 9             # curve rows (-1: none)
MAT_SPIKE = 10
MAT_G = 11
MAT_R = 12
N_MATERIAL = 13

# curve row
CUR_KIND = 0
CUR_START = 1              # first row in points
CUR_COUNT = 2              # number of points or coefficients
CUR_POWER = 3              # polynomial: power of the first coefficient
N_CURVE = 4
CURVE_TABLE, CURVE_POLYNOMIAL = 0, 1
PT_X, PT_Y = 0, 1          # columns of points

# per-element path state (zeros: virgin)
MST_MAX = 0                # X, largest deflection at the last accepted step [m]
MST_ENERGY = 1             # A_L(X), static loading energy to X [J]
MST_SPIKE_LOST = 2         # 1.0 once X > delta_A
MST_HYSTERETIC = 3         # 1.0: the unloading curve below applies; 0.0: the loading curve
MST_FORCE = 4              # F, static force at X [N]
MST_WIDTH = 5              # w = X - omega [m]
MST_LINEAR = 6             # p, linear share of the curve [-]
MST_POWER = 7              # n, exponent of the rest [-]
MST_INCOMPATIBLE = 8       # 1.0 while the unloading curve from X is the straight line of incompatible G, R
MST_UNLOADED_INCOMPATIBLE = 9  # 1.0 once a step ended below such an X: unloading ignored R (sticky)
N_MATERIAL_STATE = 10

# 4-point Gauss-Legendre rule on [0, 1]: exact for degree 7 (the 6th-order loading polynomial)
_GL_X, _GL_W = np.polynomial.legendre.leggauss(4)
_GL_U = 0.5 * (_GL_X + 1.0)
_GL_W = 0.5 * _GL_W
_PANELS = 8                # panels per polynomial piece, to find saturation crossings
_COMPATIBLE = 0.5 * (1.0 + 1e-9)   # r above this is incompatible (round-off of a straight line)


# ---------------------------------------------------------------------------
# Curves
# ---------------------------------------------------------------------------


@jit
def curve_value(curves, points, c, x):
    """Value of curve `c` at `x`.

    Parameters
    ----------
    curves : ndarray of float64, shape (n_curves, N_CURVE)
        Curve rows (``CUR_*``).
    points : ndarray of float64, shape (n_points, 2)
        Table points or polynomial coefficients (``PT_X``, ``PT_Y``).
    c : int
        Curve row; below zero the zero curve.
    x : float
        Abscissa [m, strain or the ratio curves' deflection].

    Returns
    -------
    float
        Table: linear between points, held beyond the ends; polynomial:
        ``x^p sum_k c_k x^k`` [N or -].
    """
    if c < 0:
        return 0.0
    start = int(curves[c, CUR_START])
    n = int(curves[c, CUR_COUNT])
    if n == 0:
        return 0.0
    if curves[c, CUR_KIND] == CURVE_POLYNOMIAL:
        v = 0.0
        for k in range(start + n - 1, start - 1, -1):
            v = v * x + points[k, PT_Y]
        for _ in range(int(curves[c, CUR_POWER])):
            v *= x
        return v
    last = start + n - 1
    if x <= points[start, PT_X]:
        return points[start, PT_Y]
    if x >= points[last, PT_X]:
        return points[last, PT_Y]
    lo = bracket(points[:, PT_X], start, last, x)
    hi = lo + 1
    x0, x1 = points[lo, PT_X], points[hi, PT_X]
    return points[lo, PT_Y] + (points[hi, PT_Y] - points[lo, PT_Y]) * (x - x0) / (x1 - x0)


@jit
def breakdown_force(materials, m, curves, points, d):
    """Static curve with breakdown, before saturation: ``h(d)`` of the module docstring.

    Parameters
    ----------
    materials : ndarray of float64, shape (n_materials, N_MATERIAL)
        Material rows (``MAT_*``).
    m : int
        Material row.
    curves, points : ndarray of float64
        Curve rows and points.
    d : float
        Deflection [m or strain].

    Returns
    -------
    float
        ``f(d)`` below ``delta_D``; the breakdown line from ``f(delta_D)`` to
        zero at ``delta_F`` beyond it; zero from ``delta_F`` on [N].
    """
    c = int(materials[m, MAT_STATIC])
    dd = materials[m, MAT_BREAKDOWN_START]
    if dd <= 0.0 or d <= dd:
        return curve_value(curves, points, c, d)
    df = materials[m, MAT_BREAKDOWN_END]
    if d >= df:
        return 0.0
    return curve_value(curves, points, c, dd) * (df - d) / (df - dd)


@jit
def static_force(materials, m, curves, points, d):
    """Static loading force ``f_s(d) = max(0, min(h(d), F_sat))`` (slides 6-1-5, 6-1-7).

    Parameters
    ----------
    materials, m, curves, points
        As :func:`breakdown_force`.
    d : float
        Deflection [m or strain].

    Returns
    -------
    float
        Static force on the loading curve [N].
    """
    f = breakdown_force(materials, m, curves, points, d)
    fsat = materials[m, MAT_SATURATION]
    if fsat > 0.0 and f > fsat:
        f = fsat
    return max(f, 0.0)


@jit
def spike_force(materials, m, curves, points, d):
    """Inertial spike curve ``sp(d)``, zero from ``delta_B`` on (slide 6-1-6).

    Parameters
    ----------
    materials, m, curves, points
        As :func:`breakdown_force`.
    d : float
        Deflection [m or strain].

    Returns
    -------
    float
        Spike force, whatever the history [N].
    """
    if d >= materials[m, MAT_SPIKE_CUTOFF]:
        return 0.0
    return curve_value(curves, points, int(materials[m, MAT_SPIKE]), d)


# ---------------------------------------------------------------------------
# Loading energy
# ---------------------------------------------------------------------------


@jit
def _gauss(materials, m, curves, points, a, b):
    s = 0.0
    for i in range(_GL_U.shape[0]):
        s += _GL_W[i] * static_force(materials, m, curves, points, a + (b - a) * _GL_U[i])
    return s * (b - a)


@jit
def _panel(materials, m, curves, points, a, b):
    """Integral over a smooth panel, split where the curve crosses F_sat (one crossing at most)."""
    fsat = materials[m, MAT_SATURATION]
    if fsat > 0.0:
        above_a = breakdown_force(materials, m, curves, points, a) > fsat
        if above_a != (breakdown_force(materials, m, curves, points, b) > fsat):
            lo, hi = a, b
            for _ in range(80):
                mid = 0.5 * (lo + hi)
                if mid <= lo or mid >= hi:
                    break
                if (breakdown_force(materials, m, curves, points, mid) > fsat) == above_a:
                    lo = mid
                else:
                    hi = mid
            return (_gauss(materials, m, curves, points, a, lo)
                    + _gauss(materials, m, curves, points, lo, b))
    return _gauss(materials, m, curves, points, a, b)


@jit
def static_integral(materials, m, curves, points, a, b):
    """Area under the static loading curve ``f_s`` from `a` to `b` (``0 <= a <= b``).

    The interval is cut at the table points, ``delta_D`` and ``delta_F``; each
    piece (linear, or polynomial in 8 panels) is cut again where ``h``
    crosses ``F_sat`` and integrated by 4-point Gauss-Legendre, exact to
    round-off for tables and polynomials up to degree 7.

    Parameters
    ----------
    materials, m, curves, points
        As :func:`breakdown_force`.
    a, b : float
        Limits [m or strain].

    Returns
    -------
    float
        ``int_a^b f_s(x) dx`` [J or N per unit strain].
    """
    c = int(materials[m, MAT_STATIC])
    dd = materials[m, MAT_BREAKDOWN_START]
    df = materials[m, MAT_BREAKDOWN_END]
    table = c >= 0 and curves[c, CUR_KIND] == CURVE_TABLE
    total = 0.0
    x = a
    while x < b:
        nxt = b
        broken = dd > 0.0 and x >= dd
        if dd > 0.0:
            if x < dd < nxt:
                nxt = dd
            if x < df < nxt:
                nxt = df
        if table and not broken:
            start = int(curves[c, CUR_START])
            for k in range(start, start + int(curves[c, CUR_COUNT])):
                if x < points[k, PT_X]:
                    nxt = min(nxt, points[k, PT_X])
                    break
        panels = 1 if table or broken else _PANELS
        h = (nxt - x) / panels
        for i in range(panels):
            hi = nxt if i == panels - 1 else x + (i + 1) * h
            total += _panel(materials, m, curves, points, x + i * h, hi)
        x = nxt
    return total


@jit
def loading_energy(materials, m, curves, points, d):
    """Loading energy ``A_L(d)``: area under the static loading curve from 0 to `d` (slide 6-2-10 (7)).

    Parameters
    ----------
    materials, m, curves, points
        As :func:`breakdown_force`.
    d : float
        Deflection [m or strain].

    Returns
    -------
    float
        ``int_0^d f_s`` [J or N per unit strain]; the spike is not included.
    """
    return static_integral(materials, m, curves, points, 0.0, max(d, 0.0))


# ---------------------------------------------------------------------------
# Unloading curve, force, update
# ---------------------------------------------------------------------------


@jit
def unloading_curve(materials, m, curves, points, xmax, energy):
    """Unloading curve from the turnaround `xmax` (module docstring, rules 1-3).

    Parameters
    ----------
    materials, m, curves, points
        As :func:`breakdown_force`.
    xmax : float
        Turnaround deflection ``X`` [m or strain].
    energy : float
        ``A_L(X)`` [J or N per unit strain].

    Returns
    -------
    hysteretic : bool
        False: unload along the loading curve (then the rest is meaningless).
    force : float
        ``F``, static force at ``X`` [N].
    width : float
        ``w = X - omega`` [m or strain]; 0: the static force drops to zero below ``X``.
    linear : float
        ``p`` [-].
    power : float
        ``n`` [-].
    incompatible : bool
        G and R incompatible at ``X``: straight line to ``omega`` (rule 3).
    """
    f = static_force(materials, m, curves, points, xmax)
    fsat = materials[m, MAT_SATURATION]
    g = min(max(curve_value(curves, points, int(materials[m, MAT_G]), xmax), 0.0), 1.0)
    if fsat > 0.0 and breakdown_force(materials, m, curves, points, xmax) >= fsat:
        beta = materials[m, MAT_SLOPE]
        width = fsat / beta if beta > 0.0 else xmax * (1.0 - g)
        return True, f, width, 1.0, 1.0, False
    if xmax <= materials[m, MAT_YIELD] or int(materials[m, MAT_G]) < 0:
        return False, f, 0.0, 0.0, 0.0, False
    r_curve = int(materials[m, MAT_R])
    r = min(max(curve_value(curves, points, r_curve, xmax), 0.0), 1.0) if r_curve >= 0 else 1.0
    width = xmax * (1.0 - g)
    area = r * max(energy, 0.0)
    if f <= 0.0 or width <= 0.0:
        return True, f, max(width, 0.0), 1.0, 1.0, False
    ratio = area / (f * width)
    if ratio > _COMPATIBLE:
        return True, f, width, 1.0, 1.0, True
    if ratio >= 1.0 / 3.0:
        return True, f, width, 6.0 * ratio - 2.0, 2.0, False
    return True, f, width, 0.0, 1.0 / ratio - 1.0 if ratio > 0.0 else math.inf, False


@jit
def unloading_force(state, s, d):
    """Static part of the force below the turnaround, from the stored curve.

    Parameters
    ----------
    state : ndarray of float64, shape (n_elements, N_MATERIAL_STATE)
        Path states (``MST_*``); read only.
    s : int
        Element row.
    d : float
        Deflection, ``<= X`` [m or strain].

    Returns
    -------
    float
        ``F (p t + (1 - p) t^n)``, ``t = (w - (X - d)) / w``; zero for ``t <= 0`` [N].
    """
    w = state[s, MST_WIDTH]
    if w <= 0.0:
        return 0.0
    t = (w - (state[s, MST_MAX] - d)) / w   # X - d is exact near the turnaround
    if t <= 0.0:
        return 0.0
    p = state[s, MST_LINEAR]
    return state[s, MST_FORCE] * (p * t + (1.0 - p) * math.pow(t, state[s, MST_POWER]))


@jit
def material_force(materials, m, curves, points, d, state, s):
    """Force of a deformable element at deflection `d` given its history.

    Parameters
    ----------
    materials : ndarray of float64, shape (n_materials, N_MATERIAL)
        Material rows (``MAT_*``).
    m : int
        Material row.
    curves, points : ndarray of float64
        Curve rows and points.
    d : float
        Deflection [m or strain]; no force for ``d <= 0``.
    state : ndarray of float64, shape (n_elements, N_MATERIAL_STATE)
        Path states (``MST_*``) at the last accepted step; read only.
    s : int
        Element row.

    Returns
    -------
    float
        Static part (loading curve at or beyond ``X`` or while unloading is
        elastic, the unloading curve below ``X``) plus the spike where it
        applies, clamped at ``>= 0`` [N].  Zero for a rigid material (see
        :func:`shared_deformation`).
    """
    if d <= 0.0 or materials[m, MAT_RIGID] != 0.0:
        return 0.0
    xmax = state[s, MST_MAX]
    if d >= xmax or state[s, MST_HYSTERETIC] == 0.0:
        f = static_force(materials, m, curves, points, d)
    else:
        f = unloading_force(state, s, d)
    if d >= xmax or state[s, MST_SPIKE_LOST] == 0.0:
        f += spike_force(materials, m, curves, points, d)
    return max(f, 0.0)


@jit
def material_update(materials, m, curves, points, d, state, s):
    """Record the deflection of an accepted step (call once per step, end-of-step `d`).

    When `d` exceeds ``X``: adds ``int_X^d f_s`` to ``MST_ENERGY``, raises
    ``X``, marks the spike lost if ``X > delta_A`` and rebuilds the unloading
    curve (:func:`unloading_curve`), ``MST_INCOMPATIBLE`` saying whether it is
    the incompatible-G-R straight line. When `d` is below ``X`` on such a
    curve, sets the sticky ``MST_UNLOADED_INCOMPATIBLE``.

    Parameters
    ----------
    materials, m, curves, points
        As :func:`material_force`.
    d : float
        Deflection at the end of the accepted step [m or strain].
    state : ndarray of float64, shape (n_elements, N_MATERIAL_STATE)
        Path states, row `s` updated in place.
    s : int
        Element row.
    """
    xmax = state[s, MST_MAX]
    if d < xmax and state[s, MST_INCOMPATIBLE] != 0.0:
        state[s, MST_UNLOADED_INCOMPATIBLE] = 1.0
    if d <= xmax or materials[m, MAT_RIGID] != 0.0:
        return
    state[s, MST_ENERGY] += static_integral(materials, m, curves, points, xmax, d)
    state[s, MST_MAX] = d
    if d > materials[m, MAT_SPIKE_PEAK]:
        state[s, MST_SPIKE_LOST] = 1.0
    hyst, f, w, p, n, bad = unloading_curve(materials, m, curves, points, d, state[s, MST_ENERGY])
    state[s, MST_HYSTERETIC] = 1.0 if hyst else 0.0
    state[s, MST_FORCE] = f
    state[s, MST_WIDTH] = w
    state[s, MST_LINEAR] = p
    state[s, MST_POWER] = n
    state[s, MST_INCOMPATIBLE] = 1.0 if bad else 0.0


@jit
def restored_energy(state, s):
    """Static energy given back by a complete unloading from ``X`` (area A of slide 6-1-11).

    Parameters
    ----------
    state : ndarray of float64, shape (n_elements, N_MATERIAL_STATE)
        Path states (``MST_*``).
    s : int
        Element row.

    Returns
    -------
    float
        ``int_0^X`` of the unloading curve (``A_L`` when unloading is
        elastic) [J or N per unit strain].
    """
    if state[s, MST_HYSTERETIC] == 0.0:
        return state[s, MST_ENERGY]
    w = state[s, MST_WIDTH]
    if w <= 0.0:
        return 0.0
    t0 = max(0.0, 1.0 - state[s, MST_MAX] / w)   # a beta line may reach d = 0 above zero force
    p = state[s, MST_LINEAR]
    n = state[s, MST_POWER]
    return state[s, MST_FORCE] * w * (p * (1.0 - t0 * t0) / 2.0
                                      + (1.0 - p) * (1.0 - math.pow(t0, n + 1.0)) / (n + 1.0))


@jit
def absorbed_energy(state, s):
    """Static energy absorbed by loading to ``X`` and unloading completely (area B, slide 6-1-11).

    Parameters
    ----------
    state : ndarray of float64, shape (n_elements, N_MATERIAL_STATE)
        Path states (``MST_*``).
    s : int
        Element row.

    Returns
    -------
    float
        ``A_L(X) - restored`` [J or N per unit strain]; ``(1 - R) A_L`` where
        the quadratic (or power) curve applies.
    """
    return state[s, MST_ENERGY] - restored_energy(state, s)


# ---------------------------------------------------------------------------
# Shared deflection (slide 6-2-2)
# ---------------------------------------------------------------------------


@jit
def shared_deformation(materials, curves, points, m1, state1, s1, m2, state2, s2, d, guess,
                       rigid_stiffness, largest, smallest, limit):
    """Split a total deflection between two elements so that their forces balance.

    Solves ``d1 + d2 = d``, ``g(d1) = f1(d1) - f2(d - d1) = 0``, each ``f``
    being :func:`material_force` with its own material and history.

    * ``d <= 0``: no contact, ``(0, 0, 0, True)``.
    * Both rigid: ``F = rigid_stiffness d``, reported as ``d1 = d2 = d / 2``.
    * One rigid: all the deflection goes to the other, ``F = f(d)``.
    * Otherwise a bracketed search with ``eps = min(eps1, eps2)``
      (``MAT_EPSILON``): ``g(0) = -f2(d) <= 0 <= g(d) = f1(d)`` bracket a
      root; an end within ``eps`` is returned at once.  The first trial
      ``d1`` is `guess` if inside ``(0, d)`` (e.g. the previous step's
      split), else the false-position point of the ends (exact for two
      linear materials).  Each evaluation counts as one adjustment, at most
      `limit`; after each the bracket shrinks to the sign change and the next
      trial is the Illinois false-position point of the bracket, its change
      from the current trial limited to `largest` and raised to `smallest`
      when the raised point stays strictly inside the bracket (bisection if
      the point would leave it).  The search stops when ``|g| <= eps``.  The
      bracket never grows and never loses the sign change, so the search
      cannot diverge; where a force curve jumps (breakdown, spike loss, a
      vertical unloading drop) no balance may exist and the bracket end with
      the smaller ``|g|`` is returned.

    Parameters
    ----------
    materials, curves, points : ndarray of float64
        Material rows, curve rows, points.
    m1, m2 : int
        Material rows of the two elements.
    state1, state2 : ndarray of float64, shape (n, N_MATERIAL_STATE)
        Path states of each element (may be the same array); read only.
    s1, s2 : int
        Their rows.
    d : float
        Total deflection [m].
    guess : float
        Starting ``d1`` [m]; outside ``(0, d)`` for none.
    rigid_stiffness : float
        Stiffness of a rigid-rigid contact [N/m] (card 103: rigid region or
        rigid body stiffness).
    largest, smallest : float
        Largest and smallest trial adjustments of ``d1`` [m].
    limit : int
        Largest number of adjustments.

    Returns
    -------
    d1, d2 : float
        Component deflections [m], ``d1 + d2 = d``.
    force : float
        ``(f1(d1) + f2(d2)) / 2`` [N].
    balanced : bool
        ``|f1(d1) - f2(d2)| <= eps`` (always True for the rigid cases).
    """
    if d <= 0.0:
        return 0.0, 0.0, 0.0, True
    rigid1 = materials[m1, MAT_RIGID] != 0.0
    rigid2 = materials[m2, MAT_RIGID] != 0.0
    if rigid1 and rigid2:
        return 0.5 * d, 0.5 * d, rigid_stiffness * d, True
    if rigid1:
        return 0.0, d, material_force(materials, m2, curves, points, d, state2, s2), True
    if rigid2:
        return d, 0.0, material_force(materials, m1, curves, points, d, state1, s1), True
    eps = min(materials[m1, MAT_EPSILON], materials[m2, MAT_EPSILON])
    lo, f1lo, f2lo = 0.0, 0.0, material_force(materials, m2, curves, points, d, state2, s2)
    hi, f1hi, f2hi = d, material_force(materials, m1, curves, points, d, state1, s1), 0.0
    glo, ghi = f1lo - f2lo, f1hi - f2hi
    if -glo <= eps:
        return lo, d, 0.5 * f2lo, True
    if ghi <= eps:
        return hi, 0.0, 0.5 * f1hi, True
    x = guess if 0.0 < guess < d else lo - glo * (hi - lo) / (ghi - glo)
    wlo, whi = glo, ghi          # Illinois-weighted end values
    side = 0                     # end replaced last: -1 lo, +1 hi
    for _ in range(limit):
        f1 = material_force(materials, m1, curves, points, x, state1, s1)
        f2 = material_force(materials, m2, curves, points, d - x, state2, s2)
        g = f1 - f2
        if abs(g) <= eps:
            return x, d - x, 0.5 * (f1 + f2), True
        if g < 0.0:
            lo, f1lo, f2lo, glo, wlo = x, f1, f2, g, g
            if side == -1:
                whi *= 0.5
            side = -1
        else:
            hi, f1hi, f2hi, ghi, whi = x, f1, f2, g, g
            if side == 1:
                wlo *= 0.5
            side = 1
        step = lo - wlo * (hi - lo) / (whi - wlo) - x
        if abs(step) > largest:
            step = math.copysign(largest, step)
        elif abs(step) < smallest and lo < x + math.copysign(smallest, step) < hi:
            step = math.copysign(smallest, step)
        x = x + step
        if not lo < x < hi:
            x = 0.5 * (lo + hi)
    if -glo < ghi:
        return lo, d - lo, 0.5 * (f1lo + f2lo), False
    return hi, d - hi, 0.5 * (f1hi + f2hi), False
