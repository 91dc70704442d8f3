"""Initial positioning of a seated occupant for approximate equilibrium (Module 7, slides 7-10 to 7-12).

The tutorial's procedure, step by step, as plain functions:

1. :func:`weights_to_balance`: the weight the seat cushion must carry (the
   torso segments plus half the upper legs) and the weight the floorpan must
   carry (the lower legs plus half the upper legs).
2. :func:`normal_share` and :func:`series_deflection`: the component of that
   weight normal to the seat cushion line, and the deflection of the hip
   ellipse and of the seat cushion in series that carries it (slides 7-11,
   7-12: 95.5 lb on a 16 deg cushion is 91.8 lb; the cushion deflects 1.533 in,
   the hip circle .541 in, together 2.074 in).
3. :func:`hip_position_for_deflection`: the hip joint that puts the hip
   ellipse that total deflection into the seat cushion line and tangent to the
   seat back line; :func:`leg_angles_for_deflection`: upper and lower leg
   angles that give a foot ellipse its deflection into the floor.
4. :func:`torso_angles_tangent_to_seat_back`: torso link angles that make a
   torso ellipse tangent to the seat back.
5. :func:`upper_torso_position`: the input coordinates X2, Z2 of the upper
   torso centre of gravity from the hip joint and the torso link angles.

Conventions
-----------
* Units: those of the first argument. A :class:`~mvma2d.deck.model.Deck`
  means the deck's own units (English: in, lb; metric: cm, N); a linkage
  parameter array (``mvma2d.pack.linkage_parameters``, indexed by
  ``layout.P_*``) means SI (m, N). Ellipses and lines passed by hand are in
  those units too. Angles are always degrees.
* Coordinates are vehicle coordinates, x forward and z *down* (Module 8,
  slide 2; ``mvma2d.core.contact``). A point above the origin has z < 0.
* Link angles are the card-301 angles (Module 7, slide 7): measured from the
  vehicle x-axis, counterclockwise as the tutorial draws the occupant facing
  right, so the direction of a link at angle th is ``(cos th, -sin th)``. An
  upright torso is near +90, a thigh rising forward is small and positive, a
  lower leg down and forward near -45 to -90. Card-301 order: head, upper
  torso, middle torso, lower torso, upper leg, lower leg, upper arm, lower
  arm, neck. Functions that need only the torso also take the three torso
  angles (upper, middle, lower torso).
* Points of the linkage come from the model's own kinematics
  (``mvma2d.core.linkage.kinematics``), with the body axes it uses (from a
  body's centre of mass toward its distal end), so a position found here is
  the position the simulation will compute.
* An interior line (:class:`InteriorLine`) runs from endpoint A to endpoint
  B. Its material normal ``n = sigma (-t_z, t_x)``, ``t = (B - A) / |B - A|``,
  points into the material: the deck says which side that is with the
  direction factor (Module 5, slide 8: +1 when the inertial origin is on the
  side to be contacted), turned into ``sigma`` by the core's own rule
  (``contact.material_side_sign``). For a line running forward (A behind B),
  ``sigma = +1`` puts the material below it.
* Deflection (penetration) of an ellipse into a line is the distance its
  farthest boundary point lies beyond the extended line into the material,
  ``d = n . (c - A) + sqrt(a^2 (n . e)^2 + b^2 (n . k)^2)``, negative for a
  gap (slide 6-1-3), with ``c`` the centre, ``a`` and ``b`` the semi-axes
  along and across the link and ``e``, ``k`` the link's unit vectors. Zero is
  tangency. It is the total deflection, shared by the ellipse and line
  materials in series.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np
from scipy.optimize import brentq

from mvma2d.core import contact as cc
from mvma2d.core import layout as L
from mvma2d.core import linkage as cl
from mvma2d.core import materials as cm
from mvma2d.deck import units
from mvma2d.deck.model import Curve, Deck, Ellipse, Material
from mvma2d.pack import gravity_si, linkage_parameters, pack_materials

__all__ = [
    "BalanceWeights", "InteriorLine", "SeriesDeflection", "ellipse_deflection",
    "hip_position_for_deflection", "interior_line", "leg_angles_for_deflection", "normal_share",
    "series_deflection", "torso_angles_tangent_to_seat_back", "upper_torso_position",
    "weights_to_balance",
]

#: Bodies (0-based, layout order) whose points depend only on the hip joint and the link
#: angles: the torso links above the hip and the legs below it. The head hangs on the
#: extensible neck (its length is a coordinate) and the arms on the shoulder excursion.
_TORSO = (L.UPPER_TORSO, L.MIDDLE_TORSO, L.LOWER_TORSO)
_LEGS = (L.UPPER_LEG, L.LOWER_LEG)
_BODY_LABEL = ("head", "upper torso", "middle torso", "lower torso", "upper leg", "lower leg",
               "upper arm", "lower arm")

#: Joints about which :func:`torso_angles_tangent_to_seat_back` may turn the torso above
#: them rigidly, and the bodies (card-301 positions) that turn with it.
_ROTATE_ABOUT = {
    "upper_spine": (L.UPPER_TORSO,),
    "lower_spine": (L.UPPER_TORSO, L.MIDDLE_TORSO),
    "hip": (L.UPPER_TORSO, L.MIDDLE_TORSO, L.LOWER_TORSO),
}

# Root search over a link angle: the grid step must be smaller than the spacing of any two
# roots that matter. Deflection against a line is a smooth, nearly sinusoidal function of
# the angle (two roots per turn, one on each side of the deepest orientation), so 0.5 deg
# misses roots only where they merge at a tangency of the deflection curve itself.
_ANGLE_STEP = math.radians(0.5)
_ANGLE_TOL = 1e-13     # rad
_LENGTH_TOL = 1e-13    # model length units (in, cm or m)
_DOUBLINGS = 64        # bracket search of a curve with no end: up to 2^64 times its scale


# ---------------------------------------------------------------------------
# 1. Weights
# ---------------------------------------------------------------------------


class BalanceWeights(NamedTuple):
    """Weights the seat and the floor must balance (Module 7, slide 7-10), in the deck's force unit."""

    seat: float    #: torso segments (upper, middle, lower torso) plus half the upper legs
    floor: float   #: lower legs plus half the upper legs


def weights_to_balance(deck: Deck) -> BalanceWeights:
    """Weights to be balanced by the seat cushion and by the floorpan (slides 7-10, 7-11).

    The seat share is "the weight of the torso segments plus one half of the
    upper legs segment": the upper, middle and lower torso links (bodies 2, 3
    and 4 of card 203) plus half of body 5. The floor share is "the weight of
    the lower legs plus half the upper-leg weight": body 6 plus half of body 5.
    Head, neck and arms are in neither: the tutorial's "torso weight 77 lb" is
    the three torso links alone. Example 1's card 203 shows it: the torso
    links weigh 76.6 lb (.0951 + .0052 + .0982 lb-s^2/in at 386.09 in/s^2);
    with head and neck they would be 89.1 lb, with the arms as well 107.5 lb.

    Parameters
    ----------
    deck : Deck
        Masses (card 203) and gravity (card 101; 0 takes the standard value).

    Returns
    -------
    BalanceWeights
        ``seat`` and ``floor`` [lb, or N for a metric deck].

    Raises
    ------
    ValueError
        If the deck does not hold eight non-negative body masses.
    """
    masses = np.asarray(deck.body.masses, dtype=np.float64)
    if masses.shape != (8,) or not np.all(np.isfinite(masses)) or np.any(masses < 0.0):
        raise ValueError(f"deck.body.masses: expected eight non-negative masses (card 203), got {deck.body.masses!r}")
    system = deck.controls.units
    weight = masses * units.to_si("mass", system) * gravity_si(deck) / units.to_si("force", system)
    half_upper_legs = 0.5 * weight[L.UPPER_LEG]
    seat = float(weight[list(_TORSO)].sum() + half_upper_legs)
    return BalanceWeights(seat=seat, floor=float(weight[L.LOWER_LEG] + half_upper_legs))


# ---------------------------------------------------------------------------
# Interior lines
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class InteriorLine:
    """A vehicle-interior line segment with its material side, in vehicle coordinates.

    Parameters
    ----------
    a, b : tuple of float
        Endpoints A and B, ``(x, z)`` [model length units].
    sigma : int
        Material side: the material normal is ``n = sigma (-t_z, t_x)`` with
        ``t`` the unit vector from A to B (the core's ``SG_SIGMA``).
    """

    a: tuple[float, float]
    b: tuple[float, float]
    sigma: int

    def __post_init__(self):
        a = _pair(self.a, "a")
        b = _pair(self.b, "b")
        if a == b:
            raise ValueError(f"InteriorLine: endpoints a and b coincide at {a}; a line needs two distinct points")
        if self.sigma not in (1, -1):
            raise ValueError(f"InteriorLine: sigma must be +1 or -1, got {self.sigma!r}")
        object.__setattr__(self, "a", a)
        object.__setattr__(self, "b", b)

    @classmethod
    def from_direction_factor(cls, a, b, direction_factor: int,
                              origin: tuple[float, float] = (0.0, 0.0)) -> InteriorLine:
        """The line with the deck's material-side rule (Module 5, slide 8).

        Parameters
        ----------
        a, b : tuple of float
            Endpoints ``(x, z)`` [model length units].
        direction_factor : int
            +1 if ``origin`` is on the side to be contacted (away from the
            material), -1 if it is behind the surface, on the material side.
        origin : tuple of float, optional
            Where the inertial origin is at time zero, in the same vehicle
            coordinates (the vehicle origin unless the vehicle starts displaced).

        Raises
        ------
        ValueError
            If the direction factor is not +1 or -1, or the origin lies on the
            extended line (the factor then says nothing).
        """
        if direction_factor not in (1, -1):
            raise ValueError(f"direction_factor: expected +1 or -1, got {direction_factor!r}")
        (xa, za), (xb, zb), (xo, zo) = _pair(a, "a"), _pair(b, "b"), _pair(origin, "origin")
        sigma = cc.material_side_sign(xa - xo, za - zo, xb - xo, zb - zo, float(direction_factor))
        return cls((xa, za), (xb, zb), int(sigma))

    @property
    def tangent(self) -> np.ndarray:
        """Unit vector from A to B."""
        d = np.subtract(self.b, self.a)
        return d / math.hypot(*d)

    @property
    def normal(self) -> np.ndarray:
        """Unit material normal, pointing into the material."""
        tx, tz = self.tangent
        return self.sigma * np.array([-tz, tx])

    @property
    def inclination(self) -> float:
        """Angle between the line and the vehicle x-axis, 0 to 90 [deg] (16 for the slide's cushion)."""
        dx, dz = np.subtract(self.b, self.a)
        return math.degrees(math.atan2(abs(dz), abs(dx)))


def interior_line(deck: Deck, name: str, region: str | None = None) -> InteriorLine:
    """An interior line segment of the deck at the start time, in vehicle coordinates.

    Parameters
    ----------
    deck : Deck
    name : str
        Segment name (card 409), or the name of a region with a single
        segment.
    region : str, optional
        The region, when segments of several regions share the name.

    Returns
    -------
    InteriorLine
        Endpoints at the deck's start time (card 411 positions are linear in
        time, held before the first and after the last), in the deck's length
        unit; the material side from the direction factor, judged from where
        the inertial origin is at the start (the vehicle's initial position,
        card 601), as ``mvma2d.pack`` does.

    Raises
    ------
    ValueError
        If no segment, or more than one, has that name.
    """
    found = [(rn, r, s) for rn, r in deck.regions.items() if region in (None, rn)
             for s in r.segments if s.name == name]
    if not found and region is None and name in deck.regions and len(deck.regions[name].segments) == 1:
        found = [(name, deck.regions[name], deck.regions[name].segments[0])]
    if len(found) != 1:
        where = f" in region {region!r}" if region is not None else ""
        what = "no segment" if not found else f"{len(found)} segments (regions {[f[0] for f in found]}; pass region=)"
        raise ValueError(f"name: {what} named {name!r}{where}; segments: "
                         f"{[(rn, s.name) for rn, r in deck.regions.items() for s in r.segments]}")
    _, reg, seg = found[0]
    if not seg.motion:
        raise ValueError(f"segment {name!r} has no position (card 411)")
    t0 = deck.controls.start_time
    times = [p.time for p in seg.motion]
    ends = [float(np.interp(t0, times, [getattr(p, f) for p in seg.motion])) for f in ("xa", "za", "xb", "zb")]
    v = deck.vehicle
    c, s = math.cos(math.radians(v.pitch0)), math.sin(math.radians(v.pitch0))
    iv, kv = np.array([c, -s]), np.array([s, c])   # vehicle axes in inertial coordinates
    r0 = np.array([v.x0, v.z0])
    a, b = np.array(ends[:2]), np.array(ends[2:])
    if reg.frame != 0:   # inertial-frame segment: express it in vehicle coordinates at the start
        a = np.array([(a - r0) @ iv, (a - r0) @ kv])
        b = np.array([(b - r0) @ iv, (b - r0) @ kv])
    origin = (float(-r0 @ iv), float(-r0 @ kv))
    return InteriorLine.from_direction_factor(tuple(a), tuple(b), seg.direction_factor, origin)


# ---------------------------------------------------------------------------
# 2. Force balance: normal share and materials in series
# ---------------------------------------------------------------------------


def normal_share(weight: float, line_angle: float | InteriorLine) -> float:
    """Component of a weight normal to a seat line (slide 7-11).

    The tutorial's rule: the normal force on a cushion line at angle alpha
    from the horizontal is ``weight cos(alpha)`` (95.5 lb on 16 deg: 91.8 lb);
    the component along the line, ``weight sin(alpha)``, is left to friction
    and the seat back.

    Parameters
    ----------
    weight : float
        Vertical force to balance [lb or N], >= 0.
    line_angle : float or InteriorLine
        Angle of the line from the horizontal [deg], either sense, or a line
        (its :attr:`InteriorLine.inclination`).

    Returns
    -------
    float
        ``weight |cos(alpha)|`` [lb or N].

    Raises
    ------
    ValueError
        If ``weight`` is negative or not finite, or the angle is not finite.
    """
    weight = _finite(weight, "weight")
    if weight < 0.0:
        raise ValueError(f"weight: expected a force >= 0, got {weight}")
    alpha = line_angle.inclination if isinstance(line_angle, InteriorLine) else _finite(line_angle, "line_angle")
    return weight * abs(math.cos(math.radians(alpha)))


class SeriesDeflection(NamedTuple):
    """Deflections of materials in series carrying one normal force [model length units]."""

    components: tuple[float, ...]   #: each material's deflection, in the order given
    total: float                    #: their sum: the total deflection of the interaction


@dataclass(frozen=True)
class _LoadingCurve:
    """A static force-deflection curve and where it is monotone.

    ``force`` is monotone between consecutive ``knots`` (0 is implied first);
    beyond the last knot it is constant (``bounded``) or monotone without end.
    """

    force: Callable[[float], float]
    knots: tuple[float, ...]
    bounded: bool
    label: str


CurveSpec = Curve | Material | str | Callable[[float], float] | Sequence[Sequence[float]] | None


def series_deflection(force: float, *curves: CurveSpec, deck: Deck | None = None) -> SeriesDeflection:
    """Deflection of each of two or more materials in series under one normal force (slides 7-11, 7-12).

    Materials in series carry the same force (slide 6-2-2); each deflects by
    the smallest deflection at which its static loading curve reaches the
    force, and the total deflection is their sum. The slide's example::

        series_deflection(91.8, Curve(polynomial=[88.45, -33.0, 9.36]),
                          [(0.0, 0.0), (0.5, 10.0), (1.0, 1000.0)])

    gives the seat cushion 1.5337 in and the hip circle .5413 in (the slide
    prints them truncated, 1.533 and .541, and their sum 2.074).

    Parameters
    ----------
    force : float
        Normal force [lb or N], >= 0.
    *curves
        One static force-deflection curve per material, each

        * a deck :class:`~mvma2d.deck.model.Curve`: polynomial coefficients
          ``F = K1 d + K2 d^2 + ... + K6 d^6``, or a table of ``(d, F)``
          points, linear between them and held beyond the last (as the model
          reads it);
        * a sequence of ``(d, F)`` pairs: such a table (a yield offset is a
          table too: the slide's hip circle, 10 lb at .5 in then 990 lb per
          .5 in, is ``[(0, 0), (.5, 10), (1, 1000)]``; the slide gives only
          the part from .5 in on);
        * a material name, or a :class:`~mvma2d.deck.model.Material`, with
          ``deck``: its static loading curve as the model applies it, with
          breakdown and force saturation (the inertial spike is not static
          and is left out);
        * a callable ``F(d)``, which must be continuous and non-decreasing;
        * ``None`` or ``""``: a rigid element, which does not deflect (two
          rigid elements give zero; the card-103 stiffness the model uses
          for rigid-on-rigid contact is not applied).

        Table and polynomial curves may rise and fall: the first crossing
        (the loading path from zero) is taken.
    deck : Deck, optional
        Needed for material names; its units are those of the curves.

    Returns
    -------
    SeriesDeflection
        ``components`` in the order given, and ``total``, in the curves'
        deflection unit (a deck's: in or cm).

    Raises
    ------
    ValueError
        If the force is negative, no curve is given, a curve is malformed,
        or the force exceeds what a curve can give.
    """
    force = _finite(force, "force")
    if force < 0.0:
        raise ValueError(f"force: expected a normal force >= 0, got {force}")
    if not curves:
        raise ValueError("curves: expected at least one force-deflection curve")
    parts = []
    for k, spec in enumerate(curves):
        curve = _loading_curve(spec, deck, k)
        parts.append(0.0 if curve is None else _deflection_for_force(curve, force))
    return SeriesDeflection(tuple(parts), float(sum(parts)))


def _loading_curve(spec, deck: Deck | None, k: int) -> _LoadingCurve | None:
    """Any accepted curve form as a :class:`_LoadingCurve` (None for a rigid element)."""
    label = f"curves[{k}]"
    if spec is None or (isinstance(spec, str) and spec == ""):
        return None
    if isinstance(spec, str | Material):
        if deck is None:
            raise ValueError(f"{label}: a material needs deck= to find its static curve")
        if isinstance(spec, str):
            if spec not in deck.materials:
                raise ValueError(f"{label}: no material {spec!r} in the deck; materials: {sorted(deck.materials)}")
            label, material = f"material {spec!r}", deck.materials[spec]
        else:
            material = spec
        curve = deck.curves.get(material.static_curve)
        if curve is None or not (curve.points or curve.polynomial):
            raise ValueError(f"{label}: no static loading curve {material.static_curve!r} in the deck")
        return _material_curve(material, curve, deck.controls.units, label)
    if isinstance(spec, Curve):
        return _material_curve(Material(), spec, units.ENGLISH, label)
    if callable(spec):
        return _LoadingCurve(lambda d: float(spec(d)), (), False, label)
    try:
        points = np.asarray(spec, dtype=np.float64)
    except (TypeError, ValueError):
        points = None
    if points is None or points.ndim != 2 or points.shape[1] != 2 or points.shape[0] < 2:
        raise ValueError(f"{label}: expected a Curve, a material name, a callable, None or (d, F) pairs; "
                         f"got {spec!r}")
    return _material_curve(Material(), Curve(points=points.tolist()), units.ENGLISH, label)


def _material_curve(material: Material, curve: Curve, system: int, label: str) -> _LoadingCurve:
    """The static loading force of one material, evaluated by the core's own kernel.

    The material is packed alone (``pack_materials``) so that tables, polynomials,
    breakdown and saturation read exactly as in a simulation; the unit factors
    cancel, so a bare curve may be in any consistent units.
    """
    if curve.polynomial:
        coefficients = np.asarray(curve.polynomial, dtype=np.float64)
        if coefficients.ndim != 1 or not np.all(np.isfinite(coefficients)):
            raise ValueError(f"{label}: polynomial coefficients must be finite numbers, got {curve.polynomial!r}")
        # F = sum K_j d^j, j >= 1: monotone between the positive real roots of F'
        slope = np.arange(1, coefficients.size + 1) * coefficients
        turns = np.roots(slope[::-1])   # empty for a straight line
        knots = sorted(float(r.real) for r in turns if abs(r.imag) <= 1e-9 * max(1.0, abs(r)) and r.real > 0.0)
        bounded = False
    else:
        points = np.asarray(curve.points, dtype=np.float64)
        if (points.ndim != 2 or points.shape[1] != 2 or points.shape[0] < 1
                or not np.all(np.isfinite(points)) or np.any(np.diff(points[:, 0]) <= 0.0)):
            raise ValueError(f"{label}: a table needs finite (d, F) pairs with d strictly increasing, "
                             f"got {curve.points!r}")
        knots = [float(x) for x in points[:, 0] if x > 0.0]   # linear between points: monotone
        bounded = True                                        # held beyond the last point
    start, end = material.breakdown_start, material.breakdown_end
    if start > 0.0:   # the breakdown line runs down to zero at delta_F, zero beyond
        knots = [x for x in knots if x < start] + [start] + ([end] if end > start else [])
        bounded = True
    one = Deck()
    one.controls.units = system
    one.materials["m"] = replace(material, static_curve="c", spike_curve="", ratio_curve="")
    one.curves["c"] = curve
    arrays = pack_materials(one)
    row = arrays.rows["m"]
    to_m = units.to_si("length", system)
    to_n = units.to_si("force", system)

    def force(d: float) -> float:
        return cm.static_force(arrays.materials, row, arrays.curves, arrays.points, d * to_m) / to_n

    return _LoadingCurve(force, tuple(knots), bounded, label)


def _deflection_for_force(curve: _LoadingCurve, force: float) -> float:
    """Smallest deflection >= 0 at which the curve reaches ``force``.

    Bracket: the curve is monotone between knots, so the first knot where it
    reaches the force and the knot before it (where it is still below) hold
    exactly one crossing, and it is the first; beyond the last knot the
    bracket is found by doubling. ``brentq`` then converges on it.
    """
    if force == 0.0:
        return 0.0

    def value(d):
        f = curve.force(d)
        if not math.isfinite(f):
            raise ValueError(f"{curve.label}: force at deflection {d} is {f}")
        return f

    lo = 0.0
    f_lo = value(lo)
    if f_lo >= force:
        return 0.0
    for x in curve.knots:
        f_x = value(x)
        if f_x >= force:
            return brentq(lambda d: value(d) - force, lo, x, xtol=_LENGTH_TOL, maxiter=500)
        lo, f_lo = x, f_x
    largest = max([value(x) for x in curve.knots], default=f_lo)
    if curve.bounded:
        raise ValueError(f"{curve.label}: force {force} exceeds the largest force the curve gives, {largest:.6g}")
    step = max(lo, 1.0)
    for _ in range(_DOUBLINGS):
        hi = lo + step
        f_hi = value(hi)
        if f_hi >= force:
            return brentq(lambda d: value(d) - force, lo, hi, xtol=_LENGTH_TOL, maxiter=500)
        if f_hi < f_lo:   # falling past its last turning point: it never comes back
            break
        largest = max(largest, f_hi)
        lo, f_lo, step = hi, f_hi, 2.0 * step
    raise ValueError(f"{curve.label}: force {force} exceeds what the curve can give "
                     f"(largest found {largest:.6g}, up to deflection {lo:.6g})")


# ---------------------------------------------------------------------------
# 3-5. Geometry
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class _Frame:
    """The linkage in SI and the model's length unit."""

    linkage: np.ndarray
    length: float        # m per model length unit
    deck: Deck | None


def _frame(model) -> _Frame:
    if isinstance(model, Deck):
        return _Frame(linkage_parameters(model), units.to_si("length", model.controls.units), model)
    p = np.asarray(model, dtype=np.float64) if isinstance(model, np.ndarray | list | tuple) else None
    if p is None or p.shape != (L.N_LINKAGE,) or not np.all(np.isfinite(p)):
        raise ValueError(f"model: expected a Deck or a linkage parameter array of shape ({L.N_LINKAGE},) "
                         f"(mvma2d.pack.linkage_parameters), got {type(model).__name__}")
    return _Frame(np.ascontiguousarray(p), 1.0, None)


def _angles(angles, name: str) -> tuple[np.ndarray, tuple[int, ...]]:
    """Card-301 angles [deg] (or the three torso angles) as the nine q angles [rad] and the bodies given."""
    try:
        a = np.asarray(angles, dtype=np.float64)
    except (TypeError, ValueError):
        a = None
    if a is None or a.ndim != 1 or a.size not in (3, 9) or not np.all(np.isfinite(a)):
        raise ValueError(f"{name}: expected 3 torso angles (upper, middle, lower torso) or 9 card-301 "
                         f"angles [deg], got {angles!r}")
    full = np.zeros(9)
    if a.size == 3:
        full[list(_TORSO)] = a
        return np.radians(full), _TORSO
    return np.radians(a), _TORSO + _LEGS


def _ellipse(frame: _Frame, ellipse, name: str, given: tuple[int, ...]) -> tuple[int, np.ndarray]:
    """Body (0-based) and ``[xi, zeta, a, b]`` [m] of a contact ellipse whose position the angles fix."""
    label = name
    if isinstance(ellipse, str):
        if frame.deck is None or ellipse not in frame.deck.ellipses:
            known = sorted(frame.deck.ellipses) if frame.deck is not None else "(no deck given)"
            raise ValueError(f"{name}: no contact ellipse {ellipse!r}; ellipses: {known}")
        label, ellipse = f"{name} {ellipse!r}", frame.deck.ellipses[ellipse]
    if not isinstance(ellipse, Ellipse):
        raise ValueError(f"{name}: expected an ellipse name or a deck Ellipse, got {ellipse!r}")
    body = int(ellipse.link) - 1
    if body not in given:
        allowed = ", ".join(_BODY_LABEL[b] for b in given)
        raise ValueError(f"{label}: is on the {_BODY_LABEL[body] if 0 <= body < 8 else f'link {ellipse.link}'}; "
                         f"expected an ellipse on the {allowed} (the links the given angles and the hip fix)")
    dims = np.array([ellipse.x, ellipse.z, ellipse.semi_axis_along, ellipse.semi_axis_across]) * frame.length
    if not np.all(np.isfinite(dims)) or dims[2] < 0.0 or dims[3] < 0.0:
        raise ValueError(f"{label}: expected finite offsets and semi-axes >= 0, got {ellipse!r}")
    return body, dims


def _line(frame: _Frame, line, name: str) -> tuple[np.ndarray, np.ndarray]:
    """Point A [m] and material normal of an interior line (an InteriorLine or a deck segment name)."""
    if isinstance(line, str):
        if frame.deck is None:
            raise ValueError(f"{name}: a segment name needs a Deck as the model")
        line = interior_line(frame.deck, line)
    if not isinstance(line, InteriorLine):
        raise ValueError(f"{name}: expected an InteriorLine or a segment name, got {line!r}")
    return np.asarray(line.a) * frame.length, line.normal


def _point(value, name: str, frame: _Frame) -> np.ndarray:
    return np.asarray(_pair(value, name)) * frame.length


def _posture(frame: _Frame, theta: np.ndarray, hip: np.ndarray):
    """Kinematics of the linkage at link angles ``theta`` with the hip joint at ``hip`` [m].

    Every point is (X2, Z2) plus terms in the angles, so placing the hip is a shift of X2, Z2.
    """
    q = np.zeros(L.NQ)
    q[L.TH1:L.THN + 1] = theta
    pos = np.empty((cl.NP, 2))
    jac = np.zeros((cl.NP, 2, L.NQ))
    gam = np.empty((cl.NP, 2))
    cl.kinematics(frame.linkage, q, np.zeros(L.NQ), pos, jac, gam)
    shift = hip - pos[cl.J_HIP]
    q[L.X2], q[L.Z2] = shift
    pos += shift
    return q, pos, jac, gam


def _centre(frame: _Frame, theta: np.ndarray, hip: np.ndarray, body: int, dims: np.ndarray) -> np.ndarray:
    """Centre [m] of an ellipse on ``body`` (offsets along and across the link from its centre of mass)."""
    q, pos, jac, gam = _posture(frame, theta, hip)
    r, J, g = np.empty(2), np.empty((2, L.NQ)), np.empty(2)
    cl.point(body, body, dims[0], dims[1], q, np.zeros(L.NQ), pos, jac, gam, r, J, g)
    return r


def _support(theta: float, dims: np.ndarray, n: np.ndarray) -> float:
    """Extent of the ellipse along the unit direction n: sqrt(a^2 (n.e)^2 + b^2 (n.k)^2) [m]."""
    c, s = math.cos(theta), math.sin(theta)
    return math.hypot(dims[2] * (n[0] * c - n[1] * s), dims[3] * (n[0] * s + n[1] * c))


def _deflection(frame, theta, hip, body, dims, line) -> float:
    a, n = line
    return float(n @ (_centre(frame, theta, hip, body, dims) - a)) + _support(theta[body], dims, n)


def ellipse_deflection(model, ellipse, line, hip, angles) -> float:
    """Deflection (penetration) of a contact ellipse into an interior line, for a posture.

    Parameters
    ----------
    model : Deck or ndarray
        The deck (its units) or a linkage parameter array (SI).
    ellipse : str or Ellipse
        Contact ellipse (cards 219, 220) on a torso or leg link.
    line : str or InteriorLine
        Interior line (a segment name of the deck, or a line).
    hip : tuple of float
        Hip joint ``(x, z)`` in vehicle coordinates [in, cm or m].
    angles : sequence of float
        Nine card-301 link angles [deg], or three torso angles for a torso
        ellipse.

    Returns
    -------
    float
        Total deflection into the material side of the extended line [in, cm
        or m]; negative is the gap, zero tangency.
    """
    frame = _frame(model)
    theta, given = _angles(angles, "angles")
    body, dims = _ellipse(frame, ellipse, "ellipse", given)
    d = _deflection(frame, theta, _point(hip, "hip", frame), body, dims, _line(frame, line, "line"))
    return d / frame.length


def hip_position_for_deflection(model, hip_ellipse, angles, seat_cushion, seat_back, deflection: float,
                                seat_back_deflection: float = 0.0) -> tuple[float, float]:
    """Hip joint that seats the hip ellipse with a given deflection into the cushion, tangent to the seat back.

    Slide 7-10: position the hip ellipse so that it is tangent to the seat
    back, producing no normal force, with the total hip and seat cushion
    deflection that balances the seat share of the weight. With the lower
    torso angle fixed, the ellipse keeps its orientation, its extent along
    each line's normal is a constant, and the two deflections are linear in
    the hip joint: two lines, two unknowns, solved exactly.

    Parameters
    ----------
    model : Deck or ndarray
        The deck (its units) or a linkage parameter array (SI).
    hip_ellipse : str or Ellipse
        The hip ellipse (e.g. Example 1's HIP circle on the lower torso), on a
        torso link (or a leg link, with nine angles).
    angles : sequence of float
        Three torso angles or nine card-301 angles [deg]; the lower torso
        angle sets the ellipse's place relative to the hip joint.
    seat_cushion, seat_back : str or InteriorLine
        The seat cushion line and the seat back line.
    deflection : float
        Total deflection into the seat cushion line [in, cm or m] (e.g. the
        ``total`` of :func:`series_deflection`).
    seat_back_deflection : float, optional
        Deflection into the seat back line; 0 (the default) is tangency, a
        negative value leaves a gap.

    Returns
    -------
    tuple of float
        Hip joint ``(x, z)`` in vehicle coordinates [in, cm or m].

    Raises
    ------
    ValueError
        If the two lines are parallel, or an argument is malformed.

    Notes
    -----
    The deflections are against the extended lines; check that the contact
    points lie on the segments, where the model's edge factor is 1.
    """
    frame = _frame(model)
    theta, given = _angles(angles, "angles")
    body, dims = _ellipse(frame, hip_ellipse, "hip_ellipse", given)
    targets = (_finite(deflection, "deflection"), _finite(seat_back_deflection, "seat_back_deflection"))
    lines = (_line(frame, seat_cushion, "seat_cushion"), _line(frame, seat_back, "seat_back"))
    offset = _centre(frame, theta, np.zeros(2), body, dims)   # ellipse centre from the hip joint
    # n . (hip + offset - A) + h = d for each line: linear in the hip joint
    normals = np.array([n for _, n in lines])
    rhs = np.array([target * frame.length + n @ (a - offset) - _support(theta[body], dims, n)
                    for target, (a, n) in zip(targets, lines)])
    det = normals[0, 0] * normals[1, 1] - normals[0, 1] * normals[1, 0]
    if abs(det) < 1e-9:
        raise ValueError("seat_cushion, seat_back: the lines are parallel, so no hip position touches both "
                         "with the given deflections")
    hip = np.linalg.solve(normals, rhs) / frame.length
    return float(hip[0]), float(hip[1])


def leg_angles_for_deflection(model, hip, foot_ellipse, floor, deflection: float, *,
                              upper_leg_angle: float | None = None, lower_leg_angle: float | None = None,
                              knee_z: float | None = None,
                              trial_angles: tuple[float, float] = (20.0, -45.0)) -> tuple[float, float]:
    """Upper and lower leg angles that give a foot ellipse its deflection into the floor (slide 7-10).

    Two unknowns and one deflection: the user chooses the extra condition,
    exactly one of

    * ``upper_leg_angle``: the thigh angle is given, the lower leg angle is
      solved;
    * ``lower_leg_angle``: the lower leg angle is given, the thigh angle is
      solved;
    * ``knee_z``: the knee height is given; it fixes the thigh angle
      (``z_knee = z_hip - L sin(th5)``, L the hip-knee length of card 201),
      then the lower leg angle is solved.

    Each angle solved (or the thigh angle from the knee height, which has
    two solutions) is the one nearest ``trial_angles``, searched over a full
    turn either way: the usual seated posture has the thigh rising slightly
    forward and the lower leg down and forward.

    Parameters
    ----------
    model : Deck or ndarray
        The deck (its units) or a linkage parameter array (SI).
    hip : tuple of float
        Hip joint ``(x, z)`` [in, cm or m], e.g. from
        :func:`hip_position_for_deflection`.
    foot_ellipse : str or Ellipse
        An ellipse on the lower leg (e.g. Example 1's HEEL) or upper leg.
    floor : str or InteriorLine
        The floor line.
    deflection : float
        Total deflection into the floor line [in, cm or m] (from
        :func:`series_deflection` with the floor share of
        :func:`weights_to_balance`).
    upper_leg_angle, lower_leg_angle : float, optional
        The given link angle [deg].
    knee_z : float, optional
        The given knee joint z [in, cm or m] (z down).
    trial_angles : tuple of float, optional
        Trial (upper leg, lower leg) angles [deg].

    Returns
    -------
    tuple of float
        Upper and lower leg angles [deg], card-301 sense.

    Raises
    ------
    ValueError
        If not exactly one condition is given, the knee height is out of
        reach, or no angle gives the deflection.
    """
    frame = _frame(model)
    conditions = {"upper_leg_angle": upper_leg_angle, "lower_leg_angle": lower_leg_angle, "knee_z": knee_z}
    chosen = [k for k, v in conditions.items() if v is not None]
    if len(chosen) != 1:
        raise ValueError(f"upper_leg_angle, lower_leg_angle, knee_z: expected exactly one extra condition, "
                         f"got {chosen or 'none'}")
    trial = np.radians(_pair(trial_angles, "trial_angles"))
    hip_m = _point(hip, "hip", frame)
    theta = np.zeros(9)
    theta[list(_LEGS)] = trial
    body, dims = _ellipse(frame, foot_ellipse, "foot_ellipse", _LEGS)
    target = _finite(deflection, "deflection") * frame.length
    line = _line(frame, floor, "floor")
    if knee_z is not None:
        length = frame.linkage[L.P_UPPER_LEG_LENGTH]
        s = (hip_m[1] - _finite(knee_z, "knee_z") * frame.length) / length
        if abs(s) > 1.0:
            raise ValueError(f"knee_z: {knee_z} is out of reach of a {length / frame.length:.6g} long thigh "
                             f"from a hip at z = {hip_m[1] / frame.length:.6g}")
        candidates = (math.asin(s), math.pi - math.asin(s))
        theta[L.UPPER_LEG] = min((trial[0] + _wrap(c - trial[0]) for c in candidates), key=lambda c: abs(c - trial[0]))
    elif upper_leg_angle is not None:
        theta[L.UPPER_LEG] = math.radians(_finite(upper_leg_angle, "upper_leg_angle"))
    else:
        theta[L.LOWER_LEG] = math.radians(_finite(lower_leg_angle, "lower_leg_angle"))
    unknown = L.UPPER_LEG if lower_leg_angle is not None else L.LOWER_LEG
    turned = _nearest_angle(
        lambda phi: _deflection(frame, _turn(theta, (unknown,), phi), hip_m, body, dims, line) - target,
        f"{_BODY_LABEL[unknown]} angle", deflection, frame.length)
    theta = _turn(theta, (unknown,), turned)
    return float(math.degrees(theta[L.UPPER_LEG])), float(math.degrees(theta[L.LOWER_LEG]))


def torso_angles_tangent_to_seat_back(model, hip, torso_ellipse, seat_back, angles, *,
                                      rotate_about: str = "lower_spine",
                                      deflection: float = 0.0) -> tuple[float, float, float]:
    """Torso link angles that make a torso ellipse tangent to the seat back (slide 7-10).

    The torso above a chosen joint is turned rigidly (its relative joint
    angles kept) until the ellipse just touches the seat back line, or has
    the given deflection into it. The turn nearest the trial angles is taken.

    Parameters
    ----------
    model : Deck or ndarray
        The deck (its units) or a linkage parameter array (SI).
    hip : tuple of float
        Hip joint ``(x, z)`` [in, cm or m].
    torso_ellipse : str or Ellipse
        The ellipse to touch the seat back (e.g. Example 1's THORAX on the
        upper torso); it must be on a link that turns.
    seat_back : str or InteriorLine
        The seat back line.
    angles : sequence of float
        Trial torso angles: three (upper, middle, lower torso) or nine
        card-301 angles [deg].
    rotate_about : {"upper_spine", "lower_spine", "hip"}, optional
        The joint the torso turns about: ``"upper_spine"`` turns the upper
        torso alone, ``"lower_spine"`` (default) the upper and middle torso
        together (the lower torso, which carries the hip ellipse, stays as
        placed), ``"hip"`` all three torso links.
    deflection : float, optional
        Deflection into the seat back [in, cm or m]; 0 is tangency.

    Returns
    -------
    tuple of float
        Upper, middle and lower torso angles [deg].

    Raises
    ------
    ValueError
        If ``rotate_about`` is unknown, the ellipse does not turn with the
        links, or no turn gives the deflection.
    """
    frame = _frame(model)
    theta, _ = _angles(angles, "angles")
    if rotate_about not in _ROTATE_ABOUT:
        raise ValueError(f"rotate_about: expected one of {sorted(_ROTATE_ABOUT)}, got {rotate_about!r}")
    turning = _ROTATE_ABOUT[rotate_about]
    body, dims = _ellipse(frame, torso_ellipse, "torso_ellipse", turning)
    hip_m = _point(hip, "hip", frame)
    line = _line(frame, seat_back, "seat_back")
    target = _finite(deflection, "deflection") * frame.length
    turned = _nearest_angle(
        lambda phi: _deflection(frame, _turn(theta, turning, phi), hip_m, body, dims, line) - target,
        f"turn about the {rotate_about.replace('_', ' ')}", deflection, frame.length)
    theta = _turn(theta, turning, turned)
    return tuple(float(math.degrees(theta[b])) for b in _TORSO)


def upper_torso_position(model, hip, angles) -> tuple[float, float]:
    """Input coordinates X2, Z2 of the upper torso centre of gravity (card 303) from the hip joint.

    Slide 7-10: "the coordinates of the hip joint position together with the
    established torso link angles and dimensions completely determine the
    coordinates X2 and Z2". Computed with the model's kinematics: the
    linkage at these angles is shifted so that its hip joint lies at ``hip``.

    Parameters
    ----------
    model : Deck or ndarray
        The deck (its units) or a linkage parameter array (SI).
    hip : tuple of float
        Hip joint ``(x, z)`` in vehicle coordinates [in, cm or m].
    angles : sequence of float
        Three torso angles (upper, middle, lower torso) or nine card-301
        angles [deg]; only the torso angles matter.

    Returns
    -------
    tuple of float
        ``(X2, Z2)`` [in, cm or m].
    """
    frame = _frame(model)
    theta, _ = _angles(angles, "angles")
    q = _posture(frame, theta, _point(hip, "hip", frame))[0]
    return float(q[L.X2] / frame.length), float(q[L.Z2] / frame.length)


# ---------------------------------------------------------------------------
# Helpers
# ---------------------------------------------------------------------------


def _finite(value, name: str) -> float:
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name}: expected a number, got {value!r}") from None
    if not math.isfinite(x):
        raise ValueError(f"{name}: expected a finite number, got {value!r}")
    return x


def _pair(value, name: str) -> tuple[float, float]:
    try:
        x, z = value
    except (TypeError, ValueError):
        raise ValueError(f"{name}: expected a point (x, z), got {value!r}") from None
    return _finite(x, f"{name}[0]"), _finite(z, f"{name}[1]")


def _wrap(phi: float) -> float:
    """Angle difference in [-pi, pi)."""
    return (phi + math.pi) % (2.0 * math.pi) - math.pi


def _turn(theta: np.ndarray, bodies: tuple[int, ...], phi: float) -> np.ndarray:
    out = theta.copy()
    out[list(bodies)] += phi
    return out


def _nearest_angle(residual: Callable[[float], float], what: str, target: float, length: float) -> float:
    """The root of ``residual(phi)`` nearest phi = 0 within a turn either way [rad].

    ``residual`` is the deflection less ``target`` [m]; ``length`` is metres per
    model length unit (for the message). A sign change between neighbouring
    grid angles brackets a root (the residual is continuous); ``brentq``
    refines each, and the nearest wins.
    """
    grid = np.arange(-round(math.pi / _ANGLE_STEP), round(math.pi / _ANGLE_STEP) + 1) * _ANGLE_STEP
    values = np.array([residual(phi) for phi in grid])
    roots = list(grid[values == 0.0])
    for k in np.flatnonzero(values[:-1] * values[1:] < 0.0):
        roots.append(brentq(residual, grid[k], grid[k + 1], xtol=_ANGLE_TOL, maxiter=500))
    if not roots:
        reach = values / length + target
        raise ValueError(f"deflection: no {what} gives a deflection of {target}; over a full turn it "
                         f"ranges only from {reach.min():.6g} to {reach.max():.6g}")
    return float(min(roots, key=abs))
