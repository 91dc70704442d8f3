"""The three-belt system (cards 218, 501, 701-703) as the arrays of :mod:`mvma2d.core.belts`.

Attachment points are measured from the proximal joint of their link (SPEC BLT-G2,
confirmed by Example 2's printed heading): the lower neck joint for the upper torso,
the upper spine joint for the middle torso, the lower spine joint for the lower torso,
with zeta along the body's k axis (toward the back). The out-of-plane part of each
length is fixed by the initial geometry (BLT-G4), so the packer computes the in-plane
length at the start time from the initial posture.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mvma2d.core import belts as cb
from mvma2d.core import layout as L
from mvma2d.core import linkage as cl
from mvma2d.deck import units
from mvma2d.deck.model import Deck
from mvma2d.errors import DeckIssue
from mvma2d.pack.materials import MaterialArrays, pack_materials, webbing_in_strain

#: the belts in BELT_* order, as the output pages name them (Figure 13-33: "UPPER TORSO BELT")
BELT_NAMES = ("lap belt", "upper torso belt", "lower torso belt")
#: proximal joint of each torso link (link number 2, 3, 4 of the tutorial)
PROXIMAL_JOINT = {2: cl.J_LOWER_NECK, 3: cl.J_UPPER_SPINE, 4: cl.J_LOWER_SPINE}
#: where each belt's fields are: (length, slack) card and fields, attachment card and first field
_CARDS = {L.BELT_LAP: ((701, 1, 2), (218, 1)), L.BELT_UPPER: ((701, 3, 4), (218, 6)),
          L.BELT_LOWER: ((702, 5, 6), (218, 8))}


@dataclass
class BeltModel:
    """The packed three-belt system, SI."""

    params: np.ndarray          # (N_BELT, N_BELT_PARAM), core.layout BT_*
    webbing: MaterialArrays     # the webbing materials
    materials: list[str]        # each belt's webbing name ("" when off)
    out_of_plane: np.ndarray    # (N_BELT,) the constant out-of-plane part of each length [m]

    @property
    def active(self) -> list[int]:
        """The belts simulated (BELT_* numbers)."""
        return [b for b in range(L.N_BELT) if self.params[b, L.BT_ON] != 0.0]


def belt_model(deck: Deck, q0: np.ndarray, linkage: np.ndarray, vehicle0: np.ndarray) -> BeltModel:
    """Pack the three-belt system (card 102 field 1 = 1: the lap belt; 2: with the harness).

    ``vehicle0`` is the vehicle motion at the start time (``core.vehicle`` columns). The belts'
    rows of the applied force record (``BT_APPLIED``) are set by ``Model.submodels``.
    """
    params = np.zeros((L.N_BELT, L.N_BELT_PARAM))
    webbing = pack_materials(deck, "webbing")
    names = [""] * L.N_BELT
    tb = deck.three_belt
    switch = deck.controls.belt_system
    if tb is None or switch not in (1, 2):
        return BeltModel(params, webbing, names, np.zeros(L.N_BELT))
    length = units.to_si("length", deck.controls.units)
    force = units.to_si("force", deck.controls.units)
    time = units.to_si("time", deck.controls.units)
    a = np.asarray(deck.belt_anchors, dtype=np.float64) * length
    belts = {
        L.BELT_LAP: (4, tb.lap_attachment, (a[0:2], a[2:4]), tb.lap_length, tb.lap_slack, tb.lap_webbing,
                     tb.lap_breaking_force),
        L.BELT_UPPER: (2, tb.upper_attachment, (a[4:6],), tb.upper_length, tb.upper_slack, tb.upper_webbing,
                       tb.torso_breaking_force),
        L.BELT_LOWER: (tb.lower_link, tb.lower_attachment, (a[6:8],), tb.lower_length, tb.lower_slack,
                       tb.lower_webbing, tb.torso_breaking_force),
    }
    pos, jac, gam = np.empty((cl.NP, 2)), np.zeros((cl.NP, 2, L.NQ)), np.empty((cl.NP, 2))
    cl.kinematics(linkage, q0, np.zeros(L.NQ), pos, jac, gam)
    r, J, g = np.empty(2), np.empty((2, L.NQ)), np.empty(2)
    vehicle = np.ascontiguousarray(vehicle0, dtype=np.float64).reshape(1, -1)
    for b, (link, attachment, anchors, unstretched, slack, material, breaking) in belts.items():
        if b != L.BELT_LAP and switch == 1:
            continue
        p = params[b]
        p[L.BT_ON] = 1.0
        p[L.BT_BODY] = link - 1
        p[L.BT_BASE] = PROXIMAL_JOINT[link]
        p[L.BT_XI], p[L.BT_ZETA] = attachment[0] * length, attachment[1] * length
        p[L.BT_ANCHOR:L.BT_ANCHOR + 2] = anchors[0]
        if len(anchors) == 2:
            p[L.BT_SECOND_ANCHOR:L.BT_SECOND_ANCHOR + 2] = anchors[1]
        p[L.BT_SEGMENTS] = len(anchors)
        p[L.BT_SLACK] = slack * length
        p[L.BT_LENGTH] = unstretched * length
        p[L.BT_STRAIN] = 1.0 if webbing_in_strain(deck) else 0.0
        p[L.BT_MATERIAL] = webbing.rows.get(material, webbing.rows[""])
        p[L.BT_BREAKING] = breaking * force
        p[L.BT_FAILURE_DURATION] = tb.failure_duration * time
        cl.point(int(p[L.BT_BASE]), int(p[L.BT_BODY]), p[L.BT_XI], p[L.BT_ZETA], q0, np.zeros(L.NQ), pos, jac,
                 gam, r, J, g)
        p[L.BT_DISTANCE0] = cb.belt_span(params, b, vehicle, 0, r[0], r[1])[0]
        names[b] = material
    out_of_plane = params[:, L.BT_LENGTH] - params[:, L.BT_SLACK] - params[:, L.BT_DISTANCE0]
    return BeltModel(params, webbing, names, np.where(params[:, L.BT_ON] != 0.0, out_of_plane, 0.0))


def belt_issues(deck: Deck, belts: BeltModel) -> list[DeckIssue]:
    """Errors for a belt without a positive unstretched length, or whose in-plane length at the start
    already exceeds its unstretched length less its slack: its out-of-plane part would be negative
    (SPEC BLT-G4a)."""
    system = deck.controls.units
    length = units.to_si("length", system)
    unit = units.label("length", system)
    issues = []
    for b in belts.active:
        (card, f_length, f_slack), (attach_card, attach_field) = _CARDS[b]
        p = belts.params[b]
        if p[L.BT_LENGTH] <= 0.0:
            issues.append(DeckIssue(f"{BELT_NAMES[b]}: its unstretched length (card {card} field {f_length}) must be "
                                    f"positive, got {p[L.BT_LENGTH] / length:.4g} {unit}", card=card, field=f_length))
            continue
        if belts.out_of_plane[b] >= -1e-9:
            continue
        issues.append(DeckIssue(
            f"{BELT_NAMES[b]}: its unstretched length {p[L.BT_LENGTH] / length:.4g} {unit} (card {card} field "
            f"{f_length}) less its slack {p[L.BT_SLACK] / length:.4g} {unit} (field {f_slack}) is shorter than the "
            f"in-plane distance {p[L.BT_DISTANCE0] / length:.4g} {unit} from its anchor (card 501) to its "
            f"attachment (card {attach_card} fields {attach_field}-{attach_field + 1}) at the start: the length "
            "must include the out-of-plane part of the belt; lengthen it or move the anchor or the attachment",
            card=card, field=f_length))
    return issues


@dataclass
class BeltRoute:
    """One belt's geometry for a posture (inertial, SI)."""

    name: str               # BELT_NAMES
    points: np.ndarray      # (2, 2) anchor, attachment; the lap belt (3, 2): A1, attachment, A2
    in_plane: float         # in-plane length [m]
    out_of_plane: float     # the constant out-of-plane part [m]
    elongation: float       # beyond the unstretched length [m]; negative while slack


def belt_routes(belts: BeltModel, linkage: np.ndarray, q: np.ndarray, vehicle_row: np.ndarray) -> list[BeltRoute]:
    """Route each simulated belt for the coordinates ``q`` (inertial) and the vehicle state
    ``vehicle_row`` (``core.vehicle`` columns): anchor to attachment point (and on to the second
    anchor for the lap belt), with its in-plane length and elongation."""
    q = np.ascontiguousarray(q, dtype=np.float64)
    pos, jac, gam = np.empty((cl.NP, 2)), np.zeros((cl.NP, 2, L.NQ)), np.empty((cl.NP, 2))
    cl.kinematics(linkage, q, np.zeros(L.NQ), pos, jac, gam)
    r, J, g = np.empty(2), np.empty((2, L.NQ)), np.empty(2)
    vehicle = np.ascontiguousarray(vehicle_row, dtype=np.float64).reshape(1, -1)
    routes = []
    for b in belts.active:
        p = belts.params[b]
        cl.point(int(p[L.BT_BASE]), int(p[L.BT_BODY]), p[L.BT_XI], p[L.BT_ZETA], q, np.zeros(L.NQ), pos, jac, gam,
                 r, J, g)
        anchors = [cb.vehicle_point(vehicle, 0, p[L.BT_ANCHOR], p[L.BT_ANCHOR + 1])]
        if p[L.BT_SEGMENTS] == 2:
            anchors.append(cb.vehicle_point(vehicle, 0, p[L.BT_SECOND_ANCHOR], p[L.BT_SECOND_ANCHOR + 1]))
        points = np.array([anchors[0], r.copy()] + anchors[1:])
        d = cb.belt_span(belts.params, b, vehicle, 0, r[0], r[1])[0]
        routes.append(BeltRoute(BELT_NAMES[b], points, d, float(belts.out_of_plane[b]),
                                cb.elongation(belts.params, b, d)[0]))
    return routes
