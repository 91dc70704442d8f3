"""Belt restraints (Module 9): straight webbing from vehicle anchors to points on the body.

A belt of the three-belt system is one straight strap from an anchor ``A``
(fixed in the vehicle) to a point ``P`` fixed on a body link, or the lap
belt: one piece from ``A1`` through ``P`` (where it slides freely) to
``A2``. Its in-plane length is ``d = sum_k |A_k - P|``; the three-dimensional
length adds a constant out-of-plane part ``OPC = l0 - slack - d(0)``, so the
elongation beyond the unstretched length ``l0`` is::

    delta(t) = d(t) + OPC - l0 = d(t) - d(0) - slack

(a negative slack is a pretension: ``delta(0) = -slack > 0``). The tension is
the Module 6 webbing law of :mod:`mvma2d.core.materials` at ``delta`` (or at
the strain ``delta / l0``), with its G/R unloading and spike, times the
failure ramp ``max(0, 1 - (t - t_b) / tau)`` once the belt broke at ``t_b``.
The force on the body is ``T s`` at ``P``, with ``s = sum_k (A_k - P) / |A_k - P|``
the sum of the unit vectors toward the anchors (magnitude ``2 T cos(alpha / 2)``
along the bisector for the lap belt).

The anchors move with the vehicle, so the relative velocity of a segment's
ends along it is the body point's velocity relative to the vehicle, ``J_P u``
(the vehicle's rotation moves ``P - A`` only at right angles to itself)::

    d_dot = -s . (J_P u)

and ``T d_dot`` is the power the belt takes from the occupant, integrated into
its energy slot. Belts do not interact with the contact ellipses: they pass
through the body (SPEC BLT-F3). Parameter rows are ``BT_*`` of
:mod:`mvma2d.core.layout`; geometry in the inertial frame, SI.
"""

import math

from mvma2d.core import materials as cmat
from mvma2d.core._jit import jit
from mvma2d.core.layout import (
    BS_BROKEN,
    BT_ANCHOR,
    BT_BREAKING,
    BT_DISTANCE0,
    BT_FAILURE_DURATION,
    BT_LENGTH,
    BT_MATERIAL,
    BT_SECOND_ANCHOR,
    BT_SEGMENTS,
    BT_SLACK,
    BT_STRAIN,
)
from mvma2d.core.vehicle import THETA, X, Z

_TINY = 1.0e-9  # m: a segment shorter than this has no direction


@jit
def vehicle_point(vehicle, vrow, x, z):
    """Inertial position of the vehicle-fixed point ``(x, z)`` (vehicle frame [m]) at vehicle row ``vrow``.

    ``r = r_0 + x i_v + z k_v`` with ``i_v = (cos th, -sin th)``, ``k_v = (sin th, cos th)``.
    """
    th = vehicle[vrow, THETA]
    c = math.cos(th)
    s = math.sin(th)
    return vehicle[vrow, X] + x * c + z * s, vehicle[vrow, Z] - x * s + z * c


@jit
def belt_span(params, b, vehicle, vrow, px, pz):
    """In-plane length of belt ``b`` with its body point at ``(px, pz)``, and its force direction.

    Returns
    -------
    d : float
        ``sum_k |A_k - P|`` over its one or two segments [m].
    sx, sz : float
        ``sum_k (A_k - P) / |A_k - P|``: the force on the body per unit tension (a segment
        shorter than 1e-9 m adds no direction).
    """
    d = 0.0
    sx = 0.0
    sz = 0.0
    for k in range(int(params[b, BT_SEGMENTS])):
        col = BT_ANCHOR if k == 0 else BT_SECOND_ANCHOR
        ax, az = vehicle_point(vehicle, vrow, params[b, col], params[b, col + 1])
        dx = ax - px
        dz = az - pz
        length = math.sqrt(dx * dx + dz * dz)
        d += length
        if length > _TINY:
            sx += dx / length
            sz += dz / length
    return d, sx, sz


@jit
def elongation(params, b, d):
    """``delta = d - d(0) - slack`` [m], and the webbing law's argument (``delta`` or ``delta / l0``)."""
    delta = d - params[b, BT_DISTANCE0] - params[b, BT_SLACK]
    if params[b, BT_STRAIN] != 0.0:
        return delta, delta / params[b, BT_LENGTH]
    return delta, delta


@jit
def failure_factor(params, b, state, t):
    """The broken belt's ramp ``max(0, 1 - (t - t_b) / tau)``; 1 while intact."""
    tb = state[b, BS_BROKEN]
    if tb < 0.0:
        return 1.0
    tau = params[b, BT_FAILURE_DURATION]
    if tau <= 0.0:
        return 0.0
    return max(0.0, 1.0 - (t - tb) / tau)


@jit
def belt_tension(params, b, materials, curves, points, material_state, state, t, x):
    """Tension [N] of belt ``b`` at the webbing law's argument ``x``: the Module 6 law of its
    webbing (material history in row ``b`` of ``material_state``) times the failure ramp."""
    f = cmat.material_force(materials, int(params[b, BT_MATERIAL]), curves, points, x, material_state, b)
    return f * failure_factor(params, b, state, t)


@jit
def belt_update(params, b, materials, curves, points, material_state, state, t, x):
    """Once per accepted step, at its end (time ``t``, argument ``x``): the webbing's history, and
    the time the belt broke, the first time its law reaches the breaking force."""
    m = int(params[b, BT_MATERIAL])
    cmat.material_update(materials, m, curves, points, x, material_state, b)
    breaking = params[b, BT_BREAKING]
    if breaking > 0.0 and state[b, BS_BROKEN] < 0.0 \
            and cmat.material_force(materials, m, curves, points, x, material_state, b) >= breaking:
        state[b, BS_BROKEN] = t


@jit
def belt_heading(vehicle, vrow, gx, gz):
    """Angle [rad] of the inertial vector ``(gx, gz)`` in the vehicle frame, as the tutorial measures it
    (``atan2(-z, x)``: counterclockwise as drawn, z down)."""
    th = vehicle[vrow, THETA]
    c = math.cos(th)
    s = math.sin(th)
    return math.atan2(-(gx * s + gz * c), gx * c - gz * s)
