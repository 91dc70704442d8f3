"""Scaling of an occupant's body data set by mass ratio (Module 2, Figure 2-18, slide 2-20).

``scale_occupant(deck, M1/M2)`` turns the body data of the "scaled" system
(subscript 2, the given deck) into those of the "scaled to" system
(subscript 1). Slide 2-20 rests on three assumptions: (1) every length scales
by one constant, (2) equal mass densities, (3) equal material constants (equal
Young's modulus E). With ``r = M1/M2``:

* mass m = rho V, so V and m go as r, and a length L as r^(1/3);
* equal E and equal strains give equal stresses, so a force F = stress x area
  goes as r^(2/3);
* equal wave speeds sqrt(E/rho) make a mechanical time t ~ L / wave speed go as
  r^(1/3). This agrees with Newton: m L / t^2 ~ r^(1 + 1/3 - 2/3) = r^(2/3) = F.

Figure 2-18 follows (length, area, volume, mass, inertia m L^2, damping F/v,
K^(n) = F/delta^n, K_theta^(n) = T/dtheta^n). The body data also hold kinds
the figure does not list; from the same three rules:

=======================  ================  ======================================
kind                     exponent of r     derivation
=======================  ================  ======================================
force                    2/3               stress (equal) x area
torque                   1                 force x length; so friction torques too
torsional_damping        4/3               torque / angular velocity, r / r^(-1/3)
velocity                 0                 length / time
angular_velocity         -1/3              angle / time (joint friction threshold)
stiffness_1 (beta)       1/3               force / length (material unloading slope)
muscle (torque sites)    a1: 1, a2: 0,     k = a1 + a2 |M| is a torsional stiffness
                         a3: 1/3, M: 1     (r), M a torque (r); c = a3 |M| is a
                                           torsional damping (r^(4/3))
muscle (lineal sites)    a1: 1/3, a2:      k is a lineal stiffness (r^(1/3)), M a
                         -1/3, a3: 0,      force (r^(2/3)), c a lineal damping
                         M: 2/3            (r^(2/3)); the shoulder excursion and
                                           neck axial elements are lineal
=======================  ================  ======================================

Force-deflection curves of body materials (static and inertial spike) scale
deflection as a length and force as a force, so a polynomial's coefficient of
d^n goes as r^((2 - n)/3), as K^(n) does. G- and R-ratio curves scale only their
deflection axis (coefficient of d^n as r^(-n/3)); G-R compatibility (Module 6-2,
slide 10) is kept, since both its areas go as force x length. Only the
materials the ellipses name are scaled, each curve once; a curve that an
interior material also uses is refused (ValueError) unless scaling leaves it
unchanged, as it does Example 1's zero spike curve IZERO.

The joint friction threshold (an angular velocity) follows the mechanical time,
r^(-1/3); ``simulate`` widens a ramp too steep for the integration step, as it
does for any deck.

Not scaled, by choice:

* angles (stops, natural angles), ratios (R-ratios, restitution, the shoulder's
  periodic coefficients, the neck mass fraction), switches, counts and names;
* the time axis of the muscle activity tables M(t): it is the simulation's
  clock, set by the crash pulse, which is not scaled, and the reflex and
  contraction times (slide 2-17) are neural, outside the three assumptions.
  Kind ``time`` therefore has exponent 0 here; it stands for clock times only;
* ``Deck.reserved`` values (fields the tutorial does not explain: no kind);
* everything outside the body data set: controls (card 103's rigid
  stiffnesses), vehicle motion, interior regions and their materials and curves,
  friction pairs (mu1, mu2 belong to an ellipse class *and* a region class),
  belts and webbing, the airbag, the steering column, the head force, the output
  deck. Some of these hold body-frame lengths the user may want to scale too:
  belt attachment points on the links (cards 218, 718), the airbag's occupant
  widths and profile points, the head force's point, the femur load sensor's
  position and mass (card 1003).

Initial positions are vehicle-relative and are kept unless ``positions=True``,
which also scales the occupant-frame ones: the neck length and the shoulder
excursion coordinates xs, zs (card 303), body lengths. X2, Z2 (the upper torso
centre of mass in the vehicle frame), the link angles and all rates stay; a
scaled occupant may need repositioning on its seat.
"""

from __future__ import annotations

import copy
import math
import numbers
from collections.abc import Callable
from dataclasses import fields, is_dataclass
from fractions import Fraction

from mvma2d.deck.model import Curve, Deck, Table

__all__ = ["CURVES", "EXPONENTS", "LINEAL_MUSCLE_SITES", "OCCUPANT_PARTS", "exponent",
           "scale_occupant"]

_F = Fraction

#: Quantity kind (``mvma2d.deck.units``) -> exponent of the mass ratio M1/M2.
EXPONENTS: dict[str, Fraction] = {
    **dict.fromkeys(("none", "switch", "count", "name", "text", "ratio", "mass_fraction",
                     "angle"), _F(0)),
    "time": _F(0),  # clock times only (muscle activity tables); see the module notes
    "length": _F(1, 3),
    "area": _F(2, 3),
    "mass": _F(1),
    "inertia": _F(5, 3),
    "force": _F(2, 3),
    "torque": _F(1),
    "velocity": _F(0),
    "angular_velocity": _F(-1, 3),
    "damping": _F(2, 3),
    "torsional_damping": _F(4, 3),
    "stiffness_1": _F(1, 3),   # K^(n): (2 - n)/3
    "stiffness_2": _F(0),
    "stiffness_3": _F(-1, 3),
    "torsional_stiffness_1": _F(1),
    "torsional_stiffness_2": _F(1),
    "torsional_stiffness_3": _F(1),
    # muscle coefficients, once their site has said torque or lineal
    "per_angle": _F(0),
    "seconds_per_angle": _F(1, 3),
    "per_length": _F(-1, 3),
    "seconds_per_length": _F(0),
}

#: Curve kind -> (exponent of its deflection axis, of its values, power of d of
#: the first polynomial coefficient): loading curves are a1 d + ... + a6 d^6,
#: ratio curves c0 + c1 d + ... + c5 d^5.
CURVES: dict[str, tuple[Fraction, Fraction, int]] = {
    "loading_curve": (_F(1, 3), _F(2, 3), 1),
    "ratio_curve": (_F(1, 3), _F(0), 0),
}

#: Muscle kinds name a torque-site or a lineal-site quantity (cards 227-237).
_MUSCLE_KINDS = {
    "muscle_stiffness": ("torsional_stiffness_1", "stiffness_1"),
    "muscle_gain": ("per_angle", "per_length"),
    "muscle_damping": ("seconds_per_angle", "seconds_per_length"),
    "muscle_activity": ("torque", "force"),
}
#: Muscle sites whose element acts along a length rather than an angle.
LINEAL_MUSCLE_SITES = ("shoulder_excursion", "neck_axial")

#: Deck fields that make up the body data set; the materials (and their curves)
#: named by the ellipses are added to them.
OCCUPANT_PARTS = ("body", "joints", "neck_elongation", "neck_compression", "shoulder",
                  "muscles", "ellipses")
#: Card 303 quantities measured in the occupant's own frame (``positions=True``).
_OCCUPANT_FRAME_INITIAL = ("neck_length", "neck_length_rate", "shoulder_x", "shoulder_x_rate",
                           "shoulder_z", "shoulder_z_rate")


def exponent(kind: str, *, lineal: bool = False) -> Fraction:
    """Exponent of the mass ratio M1/M2 by which a quantity of this kind scales.

    Parameters
    ----------
    kind : str
        A quantity kind of a deck field (``mvma2d.deck.units.KINDS``).
    lineal : bool
        For the muscle kinds only: the site is a lineal one (shoulder excursion,
        neck axial) rather than a torque site.

    Raises
    ------
    LookupError
        If the kind has no scaling law here (so that no new field goes unscaled
        silently).
    """
    if kind in _MUSCLE_KINDS:
        kind = _MUSCLE_KINDS[kind][lineal]
    try:
        return EXPONENTS[kind]
    except KeyError:
        raise LookupError(f"no scaling law for quantity kind {kind!r}; add it to "
                          "mvma2d.scaling.EXPONENTS") from None


def scale_occupant(deck: Deck, mass_ratio: float, *, positions: bool = False) -> Deck:
    """A copy of the deck with its body data set scaled by the mass ratio M1/M2.

    Parameters
    ----------
    deck : Deck
        The "scaled" system (subscript 2); never modified.
    mass_ratio : float
        M1/M2 [-], the "scaled to" occupant's mass over the given one's; finite
        and positive.
    positions : bool
        Also scale the occupant-frame initial positions (neck length, shoulder
        xs, zs); the vehicle-frame ones never are.

    Returns
    -------
    Deck
        The "scaled to" system (subscript 1).

    Raises
    ------
    TypeError
        If ``mass_ratio`` is not a real number.
    ValueError
        If ``mass_ratio`` is not finite and positive, or a loading or ratio curve
        of a body material is also used, with a different result, by a material
        that is not scaled (give the body material a curve of its own).
    LookupError
        If a body data field has a quantity kind without a scaling law.
    """
    if isinstance(mass_ratio, bool) or not isinstance(mass_ratio, numbers.Real):
        raise TypeError(f"mass_ratio must be a real number, got {mass_ratio!r}")
    r = float(mass_ratio)
    if not (math.isfinite(r) and r > 0.0):
        raise ValueError(f"mass_ratio must be finite and positive (M1/M2), got {mass_ratio!r}")

    def factor(kind: str, lineal: bool = False) -> float | None:
        e = exponent(kind, lineal=lineal)
        return None if e == 0 else _power(r, e)

    out = copy.deepcopy(deck)
    for name in OCCUPANT_PARTS:
        if name == "muscles":
            for site, muscle in out.muscles.items():
                lineal = site in LINEAL_MUSCLE_SITES
                _scale(muscle, lambda k, lineal=lineal: factor(k, lineal), f"muscles[{site!r}]")
        else:
            setattr(out, name, _scaled(getattr(out, name), "none", factor, name))
    _scale_materials(deck, out, r, factor)
    if positions:
        init = out.initial
        for f in fields(init):
            if f.name in _OCCUPANT_FRAME_INITIAL:
                setattr(init, f.name, _scaled(getattr(init, f.name), f.metadata["kind"], factor,
                                              f"initial.{f.name}"))
    return out


def _scale(obj, factor: Callable[[str], float | None], path: str) -> None:
    """Scale every field of a dataclass tree in place, each by its kind."""
    for f in fields(obj):
        value = getattr(obj, f.name)
        kind = f.metadata["kind"]
        if isinstance(value, Table):
            # a time history: its values have the owner's kind, its times the clock's
            value.times = _scaled(value.times, "time", factor, f"{path}.{f.name}.times")
            value.values = _scaled(value.values, kind, factor, f"{path}.{f.name}.values")
        else:
            setattr(obj, f.name, _scaled(value, kind, factor, f"{path}.{f.name}"))


def _scaled(value, kind: str, factor, path: str):
    if is_dataclass(value):
        _scale(value, factor, path)
        return value
    if isinstance(value, dict):
        return {k: _scaled(v, kind, factor, f"{path}[{k!r}]") for k, v in value.items()}
    if isinstance(value, list):
        return [_scaled(v, kind, factor, f"{path}[{i}]") for i, v in enumerate(value)]
    try:
        k = factor(kind)
    except LookupError as exc:
        raise LookupError(f"{path}: {exc}") from None
    if k is None or value is None or isinstance(value, (str, bool)):
        return value
    return value * k


def _scale_materials(deck: Deck, out: Deck, r: float, factor) -> None:
    """Scale the materials the ellipses name, and their curves, each once."""
    body = {e.material for e in out.ellipses.values() if e.material in out.materials}
    loading, ratio = set(), set()
    for name in body:
        mat = out.materials[name]
        _scale(mat, factor, f"materials[{name!r}]")
        loading |= {c for c in (mat.static_curve, mat.spike_curve) if c in out.curves}
        if mat.ratio_curve in out.ratio_curves:
            ratio.add(mat.ratio_curve)
    for name in loading:
        _scale_curve(out.curves[name], r, "loading_curve")
    for name in ratio:
        for curve in out.ratio_curves[name]:
            _scale_curve(curve, r, "ratio_curve")
    # a curve shared with an unscaled (interior) material cannot serve both, unless
    # scaling leaves it as it was (Example 1's zero spike curve IZERO)
    loading = {c for c in loading if out.curves[c] != deck.curves[c]}
    ratio = {c for c in ratio if out.ratio_curves[c] != deck.ratio_curves[c]}
    for name, mat in out.materials.items():
        shared = ({mat.static_curve, mat.spike_curve} & loading) | ({mat.ratio_curve} & ratio)
        if name not in body and shared:
            raise ValueError(f"curve {min(shared)!r} of a body ellipse material is also used by "
                             f"{mat.family} material {name!r}, which is not scaled; give the body "
                             "material a curve of its own")


def _scale_curve(curve: Curve, r: float, kind: str) -> None:
    """Deflection axis as a length, values by the curve kind; coefficients to match."""
    x_e, y_e, power = CURVES[kind]
    x, y = _power(r, x_e), _power(r, y_e)
    curve.points = [[d * x, v * y] for d, v in curve.points]
    # the coefficient of d^n carries value / length^n
    curve.polynomial = [c * _power(r, y_e - (k + power) * x_e) for k, c in enumerate(curve.polynomial)]


def _power(r: float, e: Fraction) -> float:
    """r^e, exact for whole e (torsional stiffness, mass) and for perfect cubes r."""
    whole, thirds = divmod(3 * e, 3)
    if thirds.denominator != 1:
        return r ** float(e)
    return r ** int(whole) * math.cbrt(r) ** int(thirds)
