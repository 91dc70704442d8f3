"""The belt system: the three-belt system (cards 218, 501, 701-703) as the arrays of
:mod:`mvma2d.core.belts`, or the advanced system (:mod:`mvma2d.pack.advanced_belts`), and what
each belt page is; belt routes for a posture.

Three-belt attachment points are measured from the proximal joint of their link (SPEC BLT-G2,
confirmed by Example 2's printed heading): the lower neck joint for the upper torso,
the upper spine joint for the middle torso, the lower spine joint for the lower torso,
with zeta along the body's k axis (toward the back). The out-of-plane part of each
length is fixed by the initial geometry (BLT-G4), so the packer computes the in-plane
length at the start time from the initial posture.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mvma2d.core import advanced_belts as ab
from mvma2d.core import belts as cb
from mvma2d.core import layout as L
from mvma2d.core import linkage as cl
from mvma2d.deck import units
from mvma2d.deck.belt_topology import SEGMENT_NAMES
from mvma2d.deck.model import Deck
from mvma2d.errors import DeckIssue
from mvma2d.pack.advanced_belts import PROXIMAL_JOINT, AdvancedBeltArrays, pack_advanced_belts
from mvma2d.pack.advanced_belts import geometry as advanced_geometry
from mvma2d.pack.materials import MaterialArrays, pack_materials, webbing_in_strain

#: the belts in BELT_* order, as the output pages name them (Figure 13-33: "UPPER TORSO BELT")
BELT_NAMES = ("lap belt", "upper torso belt", "lower torso belt")
#: where each belt's fields are: (length, slack) card and fields, attachment card and first field
_CARDS = {L.BELT_LAP: ((701, 1, 2), (218, 1)), L.BELT_UPPER: ((701, 3, 4), (218, 6)),
          L.BELT_LOWER: ((702, 5, 6), (218, 8))}


@dataclass
class BeltModel:
    """The packed belt system, SI: the three-belt system's ``params`` or the ``advanced`` arrays, and
    what each belt page (``core.layout.N_BELT_PAGE``: a belt, or a segment B1-B7) is."""

    system: int                 # card 102 field 1
    params: np.ndarray          # (N_BELT, N_BELT_PARAM), core.layout BT_*
    webbing: MaterialArrays     # the webbing materials
    advanced: AdvancedBeltArrays
    names: list[str]            # each page's name ("" when off): BELT_NAMES or SEGMENT_NAMES
    materials: list[str]        # each page's webbing name
    bodies: list[int]           # each page's body (0-7) with the body end, -1 none
    lengths: np.ndarray         # (N_BELT_PAGE,) unstretched three-dimensional length of its webbing [m]
    out_of_plane: np.ndarray    # (N_BELT_PAGE,) the constant out-of-plane part of each length [m]

    @property
    def active(self) -> list[int]:
        """The belt pages simulated."""
        return [b for b in range(L.N_BELT_PAGE) if self.names[b]]


def belt_model(deck: Deck, q0: np.ndarray, linkage: np.ndarray, vehicle0: np.ndarray,
               gravity: float = 9.80665) -> BeltModel:
    """Pack the belt system: card 102 field 1 = 1 the lap belt, 2 the three belts, 3 the advanced system.

    ``vehicle0`` is the vehicle motion at the start time (``core.vehicle`` columns), ``gravity``
    [m/s^2] the deck's g (inertia reel limits). The pages' rows of the applied force record are set
    by ``Model.submodels``.
    """
    webbing = pack_materials(deck, "webbing")
    switch = deck.controls.belt_system
    out = BeltModel(switch, np.zeros((L.N_BELT, L.N_BELT_PARAM)), webbing, AdvancedBeltArrays.empty(),
                    [""] * L.N_BELT_PAGE, [""] * L.N_BELT_PAGE, [-1] * L.N_BELT_PAGE, np.ones(L.N_BELT_PAGE),
                    np.zeros(L.N_BELT_PAGE))
    if switch == 3 and deck.advanced_belt is not None:
        adv, names = pack_advanced_belts(deck, q0, linkage, vehicle0, webbing, gravity)
        out.advanced = adv
        for s in adv.present:
            g = int(adv.segments[s, L.SG_PIECE])
            out.names[s] = SEGMENT_NAMES[s]
            out.materials[s] = names[s]
            body_end = adv.segments[s, L.SG_APPLIED] >= 0.0
            out.bodies[s] = int(adv.segments[s, L.SG_END + L.N_END + L.EN_A]) if body_end else -1
            out.lengths[s] = adv.pieces[g, L.PC_LENGTH]
            out.out_of_plane[s] = adv.segments[s, L.SG_LENGTH] - adv.segments[s, L.SG_SLACK] \
                - adv.segments[s, L.SG_DISTANCE0]
        return out
    tb = deck.three_belt
    if tb is None or switch not in (1, 2):
        return out
    params = out.params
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
        out.names[b] = BELT_NAMES[b]
        out.materials[b] = material
        out.bodies[b] = link - 1
        out.lengths[b] = p[L.BT_LENGTH]
        out.out_of_plane[b] = p[L.BT_LENGTH] - p[L.BT_SLACK] - p[L.BT_DISTANCE0]
    return out


def belt_issues(deck: Deck, belts: BeltModel) -> list[DeckIssue]:
    """Errors for a belt without a positive unstretched length, or whose in-plane length at the start
    already exceeds its unstretched length less its slack: its out-of-plane part would be negative
    (SPEC BLT-G4a)."""
    system = deck.controls.units
    length = units.to_si("length", system)
    unit = units.label("length", system)
    issues = []
    if belts.system == 3:
        adv = deck.advanced_belt
        index = {seg.number: k for k, seg in enumerate(adv.segments)}
        for s in belts.active:
            seg = adv.segments[index[s + 1]]
            name = belts.names[s]
            if seg.out_of_plane_length < 0.0:
                issues.append(DeckIssue(f"{name}: its out-of-plane length (card 718 field 4) cannot be negative, got "
                                        f"{seg.out_of_plane_length:.4g} {unit}", card=718, field=4))
            elif belts.advanced.segments[s, L.SG_LENGTH] <= 0.0:
                issues.append(DeckIssue(
                    f"{name}: its slack {seg.slack:.4g} {unit} (card 718 field 5) leaves no unstretched length: the "
                    f"in-plane length at the start is {belts.advanced.segments[s, L.SG_DISTANCE0] / length:.4g} "
                    f"{unit}", card=718, field=5))
        return issues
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

    name: str               # its page name (BELT_NAMES, SEGMENT_NAMES)
    points: np.ndarray      # (2, 2) anchor (or ring), attachment (or ring); the lap belt (3, 2): A1, attachment, A2
    in_plane: float         # in-plane length [m]
    out_of_plane: float     # the constant out-of-plane part [m]
    elongation: float       # of its webbing beyond the unstretched length [m]; negative while slack


def belt_routes(belts: BeltModel, linkage: np.ndarray, q: np.ndarray, vehicle_row: np.ndarray,
                rings: np.ndarray | None = None) -> list[BeltRoute]:
    """Route each simulated belt for the coordinates ``q`` (inertial) and the vehicle state
    ``vehicle_row`` (``core.vehicle`` columns): anchor to attachment point (and on to the second
    anchor for the lap belt), with its in-plane length and elongation. For the advanced system,
    each segment between its ends, the rings at ``rings`` (2, 2; vehicle frame, as recorded in
    ``EL_RING``; default their start places); the elongation is its piece's without slip."""
    q = np.ascontiguousarray(q, dtype=np.float64)
    if belts.system == 3:
        adv = belts.advanced
        work = advanced_geometry(adv, q, linkage, vehicle_row, rings)
        delta = np.zeros(L.N_SEGMENT)
        for s in adv.present:
            delta[int(adv.segments[s, L.SG_PIECE])] += (work[s, ab.SW_LENGTH] - adv.segments[s, L.SG_DISTANCE0]
                                                        - adv.segments[s, L.SG_SLACK])
        return [BeltRoute(belts.names[s], work[s, ab.SW_X0:ab.SW_Z1 + 1].reshape(2, 2).copy(),
                          float(work[s, ab.SW_LENGTH]), float(belts.out_of_plane[s]),
                          float(delta[int(adv.segments[s, L.SG_PIECE])])) for s in adv.present]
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
