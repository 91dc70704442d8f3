"""Deck materials and curves (Module 6) as the SI arrays of :mod:`mvma2d.core.materials`.

A companion of :mod:`mvma2d.pack`: unit conversion happens here, with the
factors of :mod:`mvma2d.deck.units`.  Webbing curves in strain (card 702 or
710 ``webbing_measure`` 2) keep their deflections unconverted.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mvma2d.core import materials as cm
from mvma2d.deck import units
from mvma2d.deck.model import Curve, Deck, GeneralControls


@dataclass
class MaterialArrays:
    """Inputs of the material kernels, SI."""

    materials: np.ndarray   # (n, N_MATERIAL), indexed by cm.MAT_*; the last row is rigid
    curves: np.ndarray      # (n_curves, N_CURVE), cm.CUR_*
    points: np.ndarray      # (n_points, 2), cm.PT_X, cm.PT_Y
    rows: dict[str, int]    # material name -> row; "" (a blank material: rigid) -> the rigid row


@dataclass
class SharedControls:
    """Card 103 in SI, the scalar arguments of ``cm.shared_deformation``."""

    largest: float                 # m
    smallest: float                # m
    limit: int
    rigid_region_stiffness: float  # N/m
    rigid_body_stiffness: float    # N/m


def webbing_in_strain(deck: Deck) -> bool:
    """True when the belt system's webbing curves are in strain (webbing measure 2)."""
    belt = deck.advanced_belt if deck.advanced_belt is not None else deck.three_belt
    return belt is not None and belt.webbing_measure == 2


def shared_controls(controls: GeneralControls) -> SharedControls:
    """The shared-deflection controls of card 103 in SI."""
    si = units.to_si
    system = controls.units
    return SharedControls(controls.largest_trial_adjustment * si("length", system),
                          controls.smallest_trial_adjustment * si("length", system),
                          controls.shared_iteration_limit,
                          controls.rigid_region_stiffness * si("stiffness_1", system),
                          controls.rigid_body_stiffness * si("stiffness_1", system))


def _curve_rows(curve: Curve, ratio: bool, length: float, force: float):
    """(kind, power, [(x, y)]) of one curve in SI; a polynomial keeps its coefficients in y."""
    if curve.polynomial:
        power = 0 if ratio else 1
        value = 1.0 if ratio else force
        return (cm.CURVE_POLYNOMIAL, power,
                [(0.0, c * value / length ** (k + power)) for k, c in enumerate(curve.polynomial)])
    value = 1.0 if ratio else force
    return cm.CURVE_TABLE, 0, [(x * length, y * value) for x, y in curve.points]


def pack_materials(deck: Deck, family: str | None = None) -> MaterialArrays:
    """Materials of one family (``ellipse``, ``region``, ``webbing``; None: all) and their curves.

    Undefined curve names and blank curves become -1 (the zero curve); a
    material without ratio curves unloads along its loading curve.
    """
    system = deck.controls.units
    force = units.to_si("force", system)
    strain = webbing_in_strain(deck)
    names = [n for n, mat in deck.materials.items() if family is None or mat.family == family]
    mats = np.zeros((len(names) + 1, cm.N_MATERIAL))
    curve_rows: list[list[float]] = []
    points: list[tuple[float, float]] = []
    seen: dict[tuple, int] = {}

    def add(key, curve: Curve | None, ratio: bool, length: float) -> int:
        if curve is None or not (curve.points or curve.polynomial):
            return -1
        if key not in seen:
            kind, power, pts = _curve_rows(curve, ratio, length, force)
            seen[key] = len(curve_rows)
            curve_rows.append([kind, len(points), len(pts), power])
            points.extend(pts)
        return seen[key]

    for row, name in enumerate(names):
        mat = deck.materials[name]
        length = 1.0 if (mat.family == "webbing" and strain) else units.to_si("length", system)
        r = mats[row]
        r[cm.MAT_SPIKE_PEAK] = mat.spike_peak * length
        r[cm.MAT_SPIKE_CUTOFF] = mat.spike_cutoff * length
        r[cm.MAT_YIELD] = mat.yield_deflection * length
        r[cm.MAT_BREAKDOWN_START] = mat.breakdown_start * length
        r[cm.MAT_BREAKDOWN_END] = mat.breakdown_end * length
        r[cm.MAT_SATURATION] = mat.saturation_force * force
        r[cm.MAT_SLOPE] = mat.saturation_slope * force / length
        r[cm.MAT_EPSILON] = mat.force_epsilon * force
        r[cm.MAT_STATIC] = add(("load", mat.static_curve, length), deck.curves.get(mat.static_curve),
                               False, length)
        r[cm.MAT_SPIKE] = add(("load", mat.spike_curve, length), deck.curves.get(mat.spike_curve),
                              False, length)
        pair = deck.ratio_curves.get(mat.ratio_curve) or [None, None]
        r[cm.MAT_G] = add(("g", mat.ratio_curve, length), pair[0], True, length)
        r[cm.MAT_R] = add(("r", mat.ratio_curve, length), pair[1], True, length)
    rigid = mats[-1]
    rigid[cm.MAT_RIGID] = 1.0
    rigid[[cm.MAT_STATIC, cm.MAT_SPIKE, cm.MAT_G, cm.MAT_R]] = -1.0
    rows = {name: k for k, name in enumerate(names)}
    rows[""] = len(names)
    curves = np.asarray(curve_rows, dtype=np.float64).reshape(-1, cm.N_CURVE)
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    return MaterialArrays(np.ascontiguousarray(mats), np.ascontiguousarray(curves),
                          np.ascontiguousarray(pts), rows)
