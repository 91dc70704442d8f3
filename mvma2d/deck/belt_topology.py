"""The advanced belt system's topology (Module 9, Figures 9-6 to 9-8; SPEC 2.2), read from its cards.

The seven segments form one chain and two ring straps::

    A3 --B7-- R1 --B1-- body ~torso~ body --B2-- R2 --B3-- body ~lap~ body --B4-- A4
              |                                   |
              B6 -- A1                            B5 -- A2

Each place where two neighbouring segments of the chain meet (a *link*: R1, the torso, R2, the
lap) is independent, free slipping (the pair is one piece of webbing with one tension), or
slipping with friction; at the torso, interbelt options 2 and 3 adjust the pair's tensions.
This module says which, from the design card 717 and the ring cards 719, and what a deck must
hold for the topology to make sense. It knows no geometry and no units.
"""

from __future__ import annotations

from mvma2d.deck.model import AdvancedBeltSystem

#: the segments' page names, B1-B7
SEGMENT_NAMES = ("B1 upper torso belt", "B2 lower torso belt", "B3 inboard lap belt", "B4 outboard lap belt",
                 "B5 ring 2 strap", "B6 ring 1 strap", "B7 upper anchor belt")
#: each segment's ends: toward the vehicle (an anchor ``A1``-``A4`` or a ring ``R1``, ``R2``), toward the body
ENDS = {1: ("R1", "body"), 2: ("R2", "body"), 3: ("R2", "body"), 4: ("A4", "body"),
        5: ("A2", "R2"), 6: ("A1", "R1"), 7: ("A3", "R1")}
#: the segment fastened at each anchor of type 1 or 2 (Figure 9-7)
ANCHOR_SEGMENT = {1: 6, 2: 5, 3: 7, 4: 4}
#: the links of the chain: name, segments j and k, the ring they meet at (None: on the body)
LINKS = (("R1", 1, 7, 1), ("torso", 1, 2, None), ("R2", 2, 3, 2), ("lap", 3, 4, None))
#: interbelt option (card 717 field 7) -> link kind at the torso
_TORSO = {0: "independent", 1: "friction", 2: "saturation", 3: "influence", 4: "free"}


def ring_place(ab: AdvancedBeltSystem, ring: int) -> tuple[str, int | None]:
    """Where ring ``ring`` (1, 2) is: ``("fixed", anchor)``, ``("free", None)`` on its strap(s), or
    ``("none", None)``."""
    types = ab.anchor_types
    if ring == 1:
        if types[0] == 3:
            return "fixed", 1
        if types[2] == 3:
            return "fixed", 3
    elif types[1] == 3:
        return "fixed", 2
    return ("free", None) if ab.ring_types[ring - 1] != 0 else ("none", None)


def ring_card(ab: AdvancedBeltSystem, ring: int):
    """The card 719 of ring ``ring`` (1, 2), or None."""
    return next((r for r in ab.rings if r.number == ring), None)


def link_kinds(ab: AdvancedBeltSystem) -> list[str]:
    """Each link's kind, ``LINKS`` order: independent, free, friction, capstan, saturation, influence."""
    kinds = []
    for name, _, _, ring in LINKS:
        if ring is not None:
            t = ab.ring_types[ring - 1]
            card = ring_card(ab, ring)
            kinds.append({2: "free", 3: "capstan" if card is not None and card.friction_law == 2 else "friction"}
                         .get(t, "independent"))
        elif name == "torso":
            kinds.append(_TORSO.get(ab.interbelt_option, "independent"))
        else:
            kinds.append("free" if ab.lap_equalization == 1 else "independent")
    return kinds


def present(ab: AdvancedBeltSystem) -> set[int]:
    """The segment numbers that have a card 718."""
    return {s.number for s in ab.segments if 1 <= s.number <= 7}


def pieces(ab: AdvancedBeltSystem) -> list[list[int]]:
    """The present segments grouped into pieces of webbing (joined at free links), each sorted."""
    seg = present(ab)
    piece = {s: s for s in seg}

    def root(s):
        while piece[s] != s:
            s = piece[s]
        return s

    for (_, j, k, _), kind in zip(LINKS, link_kinds(ab), strict=True):
        if kind == "free" and j in seg and k in seg:
            a, b = sorted((root(j), root(k)))
            piece[b] = a
    groups: dict[int, list[int]] = {}
    for s in sorted(seg):
        groups.setdefault(root(s), []).append(s)
    return list(groups.values())


def topology_issues(ab: AdvancedBeltSystem) -> list[tuple[str, tuple, int, int]]:
    """What does not fit Figures 9-7 and 9-8: (message, source key, card, field) for each problem."""
    issues = []
    types = ab.anchor_types
    seg = present(ab)
    index = {s.number: k for k, s in enumerate(ab.segments)}
    design = ("card", 717)
    for i, t in enumerate(types, start=1):
        allowed = (0, 1) if i == 4 else (0, 1, 2, 3)
        if t not in allowed:
            issues.append((f"anchor A{i} type {t}: expected {', '.join(map(str, allowed))} (Figure 9-7)", design, 717,
                           2 + i))
    for r, t in enumerate(ab.ring_types, start=1):
        if t not in (0, 1, 2, 3):
            issues.append((f"ring R{r} type {t}: expected 0 none, 1 junction, 2 free slip, 3 friction (Figure 9-8)",
                           design, 717, r))
    if types[0] == 3 and types[2] == 3:
        issues.append(("anchors A1 and A3 both hold R1 (type 3): only one can", design, 717, 5))
    if types[2] == 3 and ab.ring_types[0] in (2, 3):
        issues.append(("R1 fixed at A3 (anchor type 3) is a junction: ring type 1, since B7 then has no anchor",
                       design, 717, 1))
    for i, s in ANCHOR_SEGMENT.items():
        fastened = types[i - 1] in (1, 2)
        if fastened and s not in seg:
            issues.append((f"anchor A{i} type {types[i - 1]} fastens {SEGMENT_NAMES[s - 1]}, but it has no card 718",
                           design, 717, 2 + i))
        if s in seg and not fastened:
            issues.append((f"{SEGMENT_NAMES[s - 1]} ends at anchor A{i}, whose type {types[i - 1]} is not 1 (fixed) "
                           "or 2 (inertia reel)", (718, index[s]), 718, 3))
    for r in (1, 2):
        place, _ = ring_place(ab, r)
        users = [s for s, ends in ENDS.items() if f"R{r}" in ends and s in seg]
        if place == "none" and users:
            issues.append((f"{SEGMENT_NAMES[users[0] - 1]} ends at R{r}, but R{r} has ring type 0 and no anchor of "
                           "type 3", design, 717, r))
        if place == "free" and users:
            straps = [s for s in ((6, 7) if r == 1 else (5, 3)) if s in seg]
            if ab.ring_types[r - 1] != 1:
                straps = [s for s in straps if s in (5, 6)]
            if not straps:
                issues.append((f"R{r} is on a strap (no anchor of type 3 holds it), but its strap "
                               f"{SEGMENT_NAMES[(5 if r == 1 else 4)]} has no card 718", design, 717, r))
            card = ring_card(ab, r)
            if card is None:
                issues.append((f"R{r} on a strap needs a card 719 with its place at the start time (fields 6-7)",
                               design, 717, r))
            elif card.x0 == 0.0 and card.z0 == 0.0:
                issues.append((f"R{r} on a strap needs its place at the start time: card 719 fields 6-7",
                               (719, ab.rings.index(card)), 719, 6))
        if ab.ring_types[r - 1] in (2, 3):
            pair = (1, 7) if r == 1 else (2, 3)
            missing = [s for s in pair if s not in seg]
            if missing:
                issues.append((f"ring R{r} type {ab.ring_types[r - 1]} passes B{pair[0]}-B{pair[1]} through it, but "
                               f"{SEGMENT_NAMES[missing[0] - 1]} has no card 718", design, 717, r))
    for piece in pieces(ab):
        webbings = {ab.segments[index[s]].webbing for s in piece}
        if len(webbings) > 1:
            names = "-".join(f"B{s}" for s in piece)
            issues.append((f"{names} slip freely as one piece of webbing, so they must share one webbing; they name "
                           f"{', '.join(sorted(webbings))}", (718, index[piece[-1]]), 718, 1))
    for s in (1, 2, 3, 4):
        if s in seg and ab.segments[index[s]].link not in (2, 3, 4):
            issues.append((f"{SEGMENT_NAMES[s - 1]}: link {ab.segments[index[s]].link}, expected a torso link 2, 3 "
                           "or 4", (718, index[s]), 718, 6))
    reeled = {}
    for k, reel in enumerate(ab.reels):
        if reel.anchor not in (1, 2, 3):
            continue   # validate reports it
        if types[reel.anchor - 1] != 2:
            issues.append((f"inertia reel at anchor A{reel.anchor}, whose type {types[reel.anchor - 1]} is not 2",
                           (720, k), 720, 1))
        if reel.sensing not in (1, 2):
            issues.append((f"inertia reel sensing {reel.sensing}: expected 1 vehicle, 2 webbing", (720, k), 720, 2))
        reeled.setdefault(reel.anchor, k)
    for i in (1, 2, 3):
        if types[i - 1] == 2 and i not in reeled:
            issues.append((f"anchor A{i} has an inertia reel (type 2) but no card 720", design, 717, 2 + i))
    return issues
