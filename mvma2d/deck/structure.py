"""Structural checks of a Deck: the shape every later check and the packer rely on.

A card deck cannot break these (its reader builds every list at its length);
a TOML file or a Deck built in Python can. Each issue names its key path
(``body.masses``, ``curves.HSTAT.points[2]``); the TOML reader adds the line.

* Types, finite numbers everywhere, the fixed length of a list whose default
  is not empty (eight masses, nine initial angles, eight joints), material
  families and curve roles: :func:`mvma2d.deck.serialize.from_plain`, on the
  deck turned back into plain data.
* Here: a table has as many values as times; a curve point is a (deflection,
  value) pair, a polynomial has at most six coefficients, a ratio-curve pair
  is a G-ratio then an R-ratio; muscle sites and title cards exist; a region
  segment has at least one position (card 411); only the neck joints have an
  extension set.
"""

from __future__ import annotations

from mvma2d.deck import model as m
from mvma2d.deck.serialize import from_plain, to_plain
from mvma2d.errors import DeckIssue

#: coefficients of a polynomial curve card: fields 4-9 (a1-a6, or c0-c5 for a ratio)
POLYNOMIAL_TERMS = 6


def check_structure(deck: m.Deck, file: str | None = None) -> list[DeckIssue]:
    """Every structural error of ``deck``, each located by its key path.

    Parameters
    ----------
    deck : Deck
    file : str, optional
        File name for messages.

    Returns
    -------
    list of DeckIssue
        Errors only (``key`` set); empty when the deck has the shape the rest of
        mvma2d expects.
    """
    issues: list[DeckIssue] = []
    from_plain(m.Deck, to_plain(deck), "", issues, file)   # types, finite numbers, lengths, choices
    if issues:
        return issues  # the rules below index into lists whose types and lengths must be good
    found: list[tuple[str, str]] = []
    _specific(deck, found)
    return [DeckIssue(msg, file, key=key) for key, msg in found]


def _tables(deck):
    """(path, Table) of every time table in the deck."""
    for site, muscle in deck.muscles.items():
        yield f"muscles.{site}.activity", muscle.activity
    for attr in ("horizontal", "vertical", "pitch"):
        yield f"vehicle.{attr}", getattr(deck.vehicle, attr)
    if deck.head_force is not None:
        yield "head_force.fx", deck.head_force.fx
        yield "head_force.fz", deck.head_force.fz
    if deck.airbag is not None:
        for attr in ("inlet_mass_flow", "supply_temperature", "porosity"):
            yield f"airbag.{attr}", getattr(deck.airbag, attr)


def _curve(path, curve, roles, found):
    if curve.role not in roles:
        found.append((f"{path}.role", f"{curve.role!r}: expected {' or '.join(roles)} here"))
    what = f"the {curve.role.replace('_', '-')} curve"
    if curve.points and curve.polynomial:
        found.append((path, f"{what} has both points and a polynomial; give one of them"))
    elif not curve.points and not curve.polynomial:
        found.append((path, f"{what} has no points and no polynomial"))
    for k, point in enumerate(curve.points):
        if len(point) != 2:
            found.append((f"{path}.points[{k}]", f"expected a (deflection, value) pair, got {len(point)} "
                          f"number{'s' if len(point) != 1 else ''}"))
    if len(curve.polynomial) > POLYNOMIAL_TERMS:
        found.append((f"{path}.polynomial", f"{len(curve.polynomial)} coefficients: a polynomial curve has at "
                      f"most {POLYNOMIAL_TERMS} (fields 4-9 of its card)"))


def _specific(deck, found):
    """What annotations cannot say: paired lengths, shapes of points, references by position."""
    for path, table in _tables(deck):
        if len(table.times) != len(table.values):
            found.append((path, f"{len(table.times)} times but {len(table.values)} values; a table needs "
                          "one value per time"))
    for name, curve in deck.curves.items():
        _curve(f"curves.{name}", curve, ("static", "spike"), found)
    for name, pair in deck.ratio_curves.items():
        if len(pair) != 2:
            found.append((f"ratio_curves.{name}", f"expected a G-ratio and an R-ratio curve, got {len(pair)}"))
            continue
        for k, (curve, role) in enumerate(zip(pair, ("g_ratio", "r_ratio"))):
            _curve(f"ratio_curves.{name}[{k}]", curve, (role,), found)
    for site in deck.muscles:
        if site not in m.MUSCLE_SITES:
            found.append((f"muscles.{site}", f"unknown muscle site; expected one of {', '.join(m.MUSCLE_SITES)}"))
    for k, joint in enumerate(deck.joints[2:], start=2):
        if joint.extension is not None:
            found.append((f"joints[{k}].extension", f"only the neck joints (0 and 1) have an extension set; the "
                          f"{m.JOINT_LABELS[k]} joint has one resistance"))
    for name, region in deck.regions.items():
        for k, seg in enumerate(region.segments):
            if not seg.motion:
                found.append((f"regions.{name}.segments[{k}].motion", f"segment {seg.name!r} has no position; "
                              "a fixed segment needs one (card 411), a moving one a position per time"))
    for n in deck.titles:
        if not (100 <= n <= 900 and n % 100 == 0):
            found.append((f"titles.{n}", "expected a title card number 100, 200, ... 900"))
    for n in deck.not_recorded:
        if not 0 <= n <= 50:
            found.append(("not_recorded", f"category {n}: expected 0 to 50"))
    if deck.airbag is not None and len(deck.airbag.interior_points) % 2:
        found.append(("airbag.interior_points", "expected x, z pairs: an even count of numbers"))
