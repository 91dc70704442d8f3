"""The advanced belt system (cards 501, 717-721) as the arrays of :mod:`mvma2d.core.advanced_belts`.

Body ends are measured from the proximal joint of their torso link, as for the three-belt system,
but with zeta positive toward the front (slide 9-4), so it enters the body's k axis (toward the
back) negated. A segment's out-of-plane length is given (slide 9-3); its unstretched length is
its in-plane length at the start time, with the rings at their start places, plus that and its
slack. The deck's topology has been checked by :func:`mvma2d.deck.belt_topology.topology_issues`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mvma2d.core import advanced_belts as ab
from mvma2d.core import layout as L
from mvma2d.core import linkage as cl
from mvma2d.deck import belt_topology as bt
from mvma2d.deck import units
from mvma2d.deck.model import Deck
from mvma2d.pack.materials import MaterialArrays, webbing_in_strain

#: what a blank ring card field means (SI): tolerance [N], iteration limit, largest step [m]
RING_DEFAULTS = (0.1, 20, 0.0254)
#: proximal joint of each torso link (link number 2, 3, 4 of the tutorial)
PROXIMAL_JOINT = {2: cl.J_LOWER_NECK, 3: cl.J_UPPER_SPINE, 4: cl.J_LOWER_SPINE}
_KIND = {"independent": L.LINK_INDEPENDENT, "free": L.LINK_FREE, "friction": L.LINK_FRICTION,
         "capstan": L.LINK_CAPSTAN, "saturation": L.LINK_SATURATION, "influence": L.LINK_INFLUENCE}


@dataclass
class AdvancedBeltArrays:
    """The packed advanced belt system, SI (``core.layout`` rows)."""

    segments: np.ndarray    # (N_SEGMENT, N_SEGMENT_PARAM)
    pieces: np.ndarray      # (N_SEGMENT, N_PIECE_PARAM)
    links: np.ndarray       # (N_LINK, N_LINK_PARAM)
    rings: np.ndarray       # (2, N_RING_PARAM)
    reels: np.ndarray       # (N_REEL, N_REEL_PARAM)

    @classmethod
    def empty(cls) -> AdvancedBeltArrays:
        segments = np.zeros((L.N_SEGMENT, L.N_SEGMENT_PARAM))
        segments[:, L.SG_APPLIED] = -1.0
        pieces = np.zeros((L.N_SEGMENT, L.N_PIECE_PARAM))
        pieces[:, L.PC_REEL] = -1.0
        pieces[:, L.PC_LENGTH] = 1.0
        return cls(segments, pieces, np.zeros((L.N_LINK, L.N_LINK_PARAM)), np.zeros((2, L.N_RING_PARAM)),
                   np.zeros((L.N_REEL, L.N_REEL_PARAM)))

    @property
    def present(self) -> list[int]:
        """The segments simulated (0-6)."""
        return [s for s in range(L.N_SEGMENT) if self.segments[s, L.SG_ON] != 0.0]

    def initial_state(self):
        """Fresh path states: piece offsets, link slips, rings at their start places, reels unlocked."""
        ring_state = np.zeros((2, L.N_RING_STATE))
        ring_state[:, L.RS_X] = self.rings[:, L.RG_X]
        ring_state[:, L.RS_Z] = self.rings[:, L.RG_Z]
        ring_state[:, L.RS_FAILED] = -1.0
        reel_state = np.zeros((L.N_REEL, L.N_REEL_STATE))
        reel_state[:, L.RLS_LOCKED] = -1.0
        return (np.zeros((L.N_SEGMENT, L.N_PIECE_STATE)), np.zeros((L.N_LINK, L.N_LINK_STATE)), ring_state,
                reel_state)


def pack_advanced_belts(deck: Deck, q0: np.ndarray, linkage: np.ndarray, vehicle0: np.ndarray,
                        webbing: MaterialArrays, gravity: float) -> tuple[AdvancedBeltArrays, list[str]]:
    """Pack cards 717-721 (card 102 field 1 = 3) for the start posture ``q0`` and vehicle state
    ``vehicle0``; also each segment's webbing name ("" when absent). ``gravity`` [m/s^2] converts the
    reels' acceleration limits given in g."""
    out = AdvancedBeltArrays.empty()
    names = [""] * L.N_SEGMENT
    adv = deck.advanced_belt
    system = deck.controls.units
    length = units.to_si("length", system)
    si = units.to_si
    anchors = np.asarray(deck.belt_anchors, dtype=np.float64).reshape(4, 2) * length
    cards = {s.number: s for s in adv.segments if 1 <= s.number <= 7}
    for r in (1, 2):
        place, anchor = bt.ring_place(adv, r)
        row = out.rings[r - 1]
        card = bt.ring_card(adv, r)
        if place == "fixed":
            row[L.RG_KIND] = L.RING_FIXED
            row[L.RG_X:L.RG_Z + 1] = anchors[anchor - 1]
        elif place == "free":
            row[L.RG_KIND] = L.RING_FREE
            tol, iterations, step = RING_DEFAULTS
            if card is not None:
                row[L.RG_X], row[L.RG_Z] = card.x0 * length, card.z0 * length
                tol = card.tolerance * si("force", system) or tol
                iterations = card.iteration_limit or iterations
                step = card.largest_step * length or step
            row[L.RG_TOLERANCE], row[L.RG_ITERATIONS], row[L.RG_STEP] = tol, iterations, step
    for number, card in cards.items():
        s = number - 1
        row = out.segments[s]
        row[L.SG_ON] = 1.0
        for e, end in enumerate(bt.ENDS[number]):
            col = L.SG_END + L.N_END * e
            if end == "body":
                row[col + L.EN_KIND] = L.END_BODY
                row[col + L.EN_A] = card.link - 1
                row[col + L.EN_B] = PROXIMAL_JOINT.get(card.link, cl.J_LOWER_SPINE)
                row[col + L.EN_C] = card.attachment[0] * length
                row[col + L.EN_D] = -card.attachment[1] * length   # toward the front: -k
                row[L.SG_APPLIED] = 0.0   # its row is set by Model.submodels
            elif end.startswith("R"):
                row[col + L.EN_KIND] = L.END_RING
                row[col + L.EN_A] = int(end[1]) - 1
            else:
                row[col + L.EN_KIND] = L.END_ANCHOR
                row[col + L.EN_A:col + L.EN_B + 1] = anchors[int(end[1]) - 1]
        row[L.SG_SLACK] = card.slack * length
        names[s] = card.webbing
    work = geometry(out, q0, linkage, vehicle0)
    for s in out.present:
        card = cards[s + 1]
        out.segments[s, L.SG_DISTANCE0] = work[s, ab.SW_LENGTH]
        out.segments[s, L.SG_LENGTH] = (work[s, ab.SW_LENGTH] + card.out_of_plane_length * length
                                        + out.segments[s, L.SG_SLACK])
    strain = 1.0 if webbing_in_strain(deck) else 0.0
    for piece in bt.pieces(adv):
        g = piece[0] - 1
        for number in piece:
            out.segments[number - 1, L.SG_PIECE] = g
        p = out.pieces[g]
        p[L.PC_ON] = 1.0
        p[L.PC_MATERIAL] = webbing.rows.get(names[g], webbing.rows[""])
        p[L.PC_STRAIN] = strain
        p[L.PC_LENGTH] = sum(out.segments[n - 1, L.SG_LENGTH] for n in piece)
    kinds = bt.link_kinds(adv)
    for k, ((_, j, kk, ring), kind) in enumerate(zip(bt.LINKS, kinds, strict=True)):
        row = out.links[k]
        row[L.LK_KIND] = _KIND[kind] if (j in cards and kk in cards) else L.LINK_INDEPENDENT
        row[L.LK_J], row[L.LK_K] = j - 1, kk - 1
        row[L.LK_RING] = ring - 1 if ring is not None else -1
        if ring is not None:
            card = bt.ring_card(adv, ring)
            row[L.LK_STATIC] = row[L.LK_SLIDING] = card.friction if card is not None else 0.0
        elif kind in ("friction", "saturation", "influence"):
            row[L.LK_STATIC], row[L.LK_SLIDING] = adv.static_friction, adv.sliding_friction
            row[L.LK_SATURATION] = adv.saturation_difference * si("force", system)
            row[L.LK_INFLUENCING] = 0.0 if adv.influencing_belt == 1 else 1.0
            row[L.LK_FRACTION] = adv.influence_fraction
            row[L.LK_BOUND] = adv.influence_bound * si("force", system)
    for reel in adv.reels:
        if reel.anchor not in (1, 2, 3) or bt.ANCHOR_SEGMENT[reel.anchor] not in cards:
            continue
        r = reel.anchor - 1
        row = out.reels[r]
        g = int(out.segments[bt.ANCHOR_SEGMENT[reel.anchor] - 1, L.SG_PIECE])
        row[L.RL_ON] = 1.0
        row[L.RL_PIECE] = g
        row[L.RL_SENSING] = reel.sensing
        row[L.RL_LOCK_TIME] = reel.lock_time * si("time", system)
        row[L.RL_ACCELERATION] = reel.acceleration_limit * gravity
        row[L.RL_PITCH] = reel.pitch_limit * si("angle", system)
        row[L.RL_RATE] = reel.feedout_rate_limit * si("velocity", system)
        row[L.RL_FEED_ACCELERATION] = reel.feedout_acceleration_limit * si("acceleration", system)
        row[L.RL_ANCHOR:L.RL_ANCHOR + 2] = anchors[r]
        out.pieces[g, L.PC_REEL] = r
    return out, names



def geometry(arrays: AdvancedBeltArrays, q: np.ndarray, linkage: np.ndarray, vehicle_row: np.ndarray,
             ring_at: np.ndarray | None = None) -> np.ndarray:
    """Every segment's ends, in-plane length and direction (``core.advanced_belts`` ``SW_*`` columns) for
    the coordinates ``q``, the vehicle state ``vehicle_row`` and the rings at ``ring_at`` (2, 2; vehicle
    frame; default their start places), at rest."""
    q = np.ascontiguousarray(q, dtype=np.float64)
    pos, jac, gam = np.empty((cl.NP, 2)), np.zeros((cl.NP, 2, L.NQ)), np.empty((cl.NP, 2))
    cl.kinematics(linkage, q, np.zeros(L.NQ), pos, jac, gam)
    r, J, g = np.empty(2), np.empty((2, L.NQ)), np.empty(2)
    body = np.zeros((L.N_SEGMENT, ab.N_BODY_WORK))
    seg = arrays.segments
    col = L.SG_END + L.N_END
    for s in arrays.present:
        if seg[s, col + L.EN_KIND] == L.END_BODY:
            cl.point(int(seg[s, col + L.EN_B]), int(seg[s, col + L.EN_A]), seg[s, col + L.EN_C],
                     seg[s, col + L.EN_D], q, np.zeros(L.NQ), pos, jac, gam, r, J, g)
            body[s, ab.BW_X], body[s, ab.BW_Z] = r
    if ring_at is None:
        ring_at = arrays.rings[:, L.RG_X:L.RG_Z + 1].copy()
    vehicle = np.ascontiguousarray(vehicle_row, dtype=np.float64).reshape(1, -1)
    work = np.zeros((L.N_SEGMENT, ab.N_SEGMENT_WORK))
    ab.segment_geometry(seg, vehicle, 0, np.ascontiguousarray(ring_at, dtype=np.float64),
                        np.zeros((2, L.N_RING_STATE)), body, work)
    return work
