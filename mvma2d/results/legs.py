"""Category 40: femur and tibia accelerations and loads.

The tutorial asks for "the position of a simulated femur load sensor and the
upper leg mass between the sensor and the knee" (card 1003, slide 12-9) and
prints axial and shear components of the femur and tibia loads; it does not
give the formula. Ours is Newton's law for the part of the leg beyond the cut,
the way a load cell in a dummy's femur shaft reads it:

* femur, cut at the sensor a distance ``s`` from the hip along the hip-knee
  line: the part beyond it is the upper-leg piece of mass ``m_s`` (card 1003),
  lumped at the middle of the piece between sensor and knee, plus the whole
  lower leg; the external forces on it are those applied to the lower leg and
  those applied to the upper leg at a point beyond the cut (contacts and any
  other submodel's, from the applied force record).
* tibia, cut at the knee (the model has no tibia sensor position): the lower leg.

With ``a`` the inertial accelerations, ``g`` gravity (z down) and ``C`` the
external forces on the part, the force the proximal side exerts on the part is
``F = sum m (a - g) - sum C``; the knee torque and the knee force between the
femur piece and the lower leg are internal to it. Components: axial ``F . u``
with ``u`` the unit vector from hip to knee (femur) or from knee to the lower
leg's centre of mass (tibia), compression positive (the proximal side pushing
the part away); shear ``F . n`` with ``n = (-u_z, u_x)``, the link's normal in
the model's (e, n) sense. Accelerations are kinematic (gravity not removed),
as in categories 6 and 46.

The model's legs are both legs as one (Module 2: "lower leg (both legs)"), so
these are the loads of both legs together; one femur carries about half.

Every point on a rigid link's line accelerates as the linear interpolation of
two of its points, so the femur piece's acceleration is interpolated between
hip and knee.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from mvma2d.core import layout as L
from mvma2d.core import linkage as cl
from mvma2d.deck import units
from mvma2d.results.occupant import RunView


def _axes(tail: np.ndarray, head: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit vector u from ``tail`` to ``head`` and its normal n = (-u_z, u_x), each (n, 2)."""
    d = head - tail
    u = d / np.linalg.norm(d, axis=1)[:, None]
    return u, np.stack([-u[:, 1], u[:, 0]], axis=1)


def _distal_forces(run: RunView, hip: np.ndarray, u: np.ndarray, cut: float) -> tuple[np.ndarray, np.ndarray]:
    """External forces (n, 2) on the lower leg, and on the upper leg beyond ``cut`` [m] from the hip
    (every submodel's, from the applied force record)."""
    applied = np.nan_to_num(run.result.histories["applied"][:run.n])
    lower, femur = np.zeros((run.n, 2)), np.zeros((run.n, 2))
    for k, body in enumerate(run.model.applied.body):
        force = applied[:, k, [L.AP_FX, L.AP_FZ]]
        if body == L.LOWER_LEG:
            lower += force
        elif body == L.UPPER_LEG:
            beyond = np.sum((applied[:, k, [L.AP_X, L.AP_Z]] - hip) * u, axis=1) > cut
            femur += force * beyond[:, None]
    return lower, femur


def leg_loads(result, run: RunView | None = None) -> dict[str, np.ndarray]:
    """Femur and tibia section forces and the accelerations of the parts beyond the cuts, SI.

    Returns
    -------
    dict
        ``femur force``, ``tibia force``: inertial (n, 2) [N]; ``femur axes``,
        ``tibia axes``: (u, n) pairs of (n, 2) unit vectors; ``femur
        acceleration`` (the femur piece's centre), ``tibia acceleration`` (the
        lower leg's centre of mass): inertial (n, 2) [m/s^2]; at output steps. ``run``
        is the caller's view of the result, when it has one.
    """
    run = run or RunView(result, 40, False)
    pos, _, acc = run.points
    hip, knee = pos[:, cl.J_HIP], pos[:, cl.J_KNEE]
    u_femur, n_femur = _axes(hip, knee)
    u_tibia, n_tibia = _axes(knee, pos[:, cl.CM_LOWER_LEG])
    out = result.deck.output
    length = run.linkage[L.P_UPPER_LEG_LENGTH]
    cut = out.femur_sensor_position * units.to_si("length", result.deck.controls.units)
    if not 0.0 <= cut <= length * (1 + 1e-12):
        raise ValueError(f"card 1003 field 4: the femur sensor position {out.femur_sensor_position:g} is not "
                         "between the hip and the knee (0 to the upper leg length of card 207)")
    piece_mass = out.femur_sensor_mass * units.to_si("mass", result.deck.controls.units)
    f = 0.5 * (cut + length) / length
    piece_acc = (1.0 - f) * acc[:, cl.J_HIP] + f * acc[:, cl.J_KNEE]
    gravity = np.array([0.0, result.gravity])
    on_lower, on_femur_piece = _distal_forces(run, hip, u_femur, cut)
    lower_mass = run.linkage[L.P_MASS + L.LOWER_LEG]
    tibia = lower_mass * (acc[:, cl.CM_LOWER_LEG] - gravity) - on_lower
    femur = tibia + piece_mass * (piece_acc - gravity) - on_femur_piece
    return {"femur force": femur, "tibia force": tibia, "femur axes": (u_femur, n_femur),
            "tibia axes": (u_tibia, n_tibia), "femur acceleration": piece_acc,
            "tibia acceleration": acc[:, cl.CM_LOWER_LEG]}


def femur_axial_load(result) -> tuple[np.ndarray, np.ndarray]:
    """Output times [s] and the femur axial load at the sensor [N], compression positive."""
    loads = leg_loads(result)
    axial = np.sum(loads["femur force"] * loads["femur axes"][0], axis=1)
    return result.time[:len(axial)], axial


def femur_and_tibia_loads(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 40, Femur and Tibia Accelerations and Loads.

    For ``femur`` (the sensor of card 1003) and ``tibia`` (the knee):
    ``axial acceleration``, ``shear acceleration`` of the part beyond the cut
    along the link axes [g; m/s^2 in 'si']; ``axial load`` (compression
    positive), ``shear load`` and ``resultant load`` [force]. See the module
    docstring for the definitions.
    """
    if every_step:
        raise ValueError("category 40 is tabulated at output steps only")
    run = RunView(result, 40, False)
    loads = leg_loads(result, run)
    columns = []
    for part in ("femur", "tibia"):
        u, n = loads[f"{part} axes"]
        a, force = loads[f"{part} acceleration"], loads[f"{part} force"]
        columns += [
            (f"{part} axial acceleration", "acceleration", np.sum(a * u, axis=1)),
            (f"{part} shear acceleration", "acceleration", np.sum(a * n, axis=1)),
            (f"{part} axial load", "force", np.sum(force * u, axis=1)),
            (f"{part} shear load", "force", np.sum(force * n, axis=1)),
            (f"{part} resultant load", "force", np.hypot(force[:, 0], force[:, 1])),
        ]
    return run.table(system, columns)
