"""The Deck as readable TOML: the tutorial's names instead of card numbers.

The file starts with comment lines giving the unit of every quantity kind in
the deck's unit system, and a ``[units]`` table stating the same; reading
checks that table against ``controls.units`` so that a file edited into the
wrong system is caught. Numbers are written exactly (TOML floats round-trip).
"""

from __future__ import annotations

import tomllib

import tomli_w

from mvma2d.deck import units
from mvma2d.deck.model import Deck
from mvma2d.deck.serialize import from_plain, to_plain
from mvma2d.errors import DeckIssue

_SHOWN_KINDS = ("length", "force", "mass", "inertia", "time", "angle", "torque", "velocity",
                "vehicle_velocity", "gravity", "stiffness_1", "damping", "pressure")


def _units_table(system: int) -> dict[str, str]:
    return {kind: units.label(kind, system) for kind in _SHOWN_KINDS}


def write_toml(deck: Deck) -> str:
    """Deck as TOML text."""
    system = deck.controls.units
    head = [
        "# MVMA 2-D deck (mvma2d TOML form). Field names follow the tutorial; see decks/CARDS.md.",
        f"# Unit system {system} ({'English' if system == units.ENGLISH else 'metric'}): "
        + ", ".join(f"{k} {v}" for k, v in _units_table(system).items()) + ".",
        "",
    ]
    plain = {"units": _units_table(system), **to_plain(deck)}
    return "\n".join(head) + tomli_w.dumps(plain)


def read_toml(text: str, file: str | None = None) -> tuple[Deck, list[DeckIssue]]:
    """Parse TOML text into a Deck; return it with every issue found."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        return Deck(), [DeckIssue(f"not valid TOML: {exc}", file)]
    issues: list[DeckIssue] = []
    stated = data.pop("units", None)
    deck = from_plain(Deck, data, "", issues, file)
    if isinstance(stated, dict):
        expected = _units_table(deck.controls.units)
        for kind, label in stated.items():
            if kind in expected and label != expected[kind]:
                issues.append(DeckIssue(
                    f"units.{kind} says {label!r} but controls.units = {deck.controls.units} "
                    f"uses {expected[kind]!r}; convert the values or fix controls.units", file))
    return deck, issues
