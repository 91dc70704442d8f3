"""The Deck as readable TOML: the tutorial's names instead of card numbers.

The file starts with comment lines giving the unit of every quantity kind in
the deck's unit system, and a ``[units]`` table stating the same; reading
checks that table against ``controls.units`` so that a file edited into the
wrong system is caught. Numbers are written exactly (TOML floats round-trip).
"""

from __future__ import annotations

import dataclasses
import re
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
    issues = locate_keys(issues, text)
    if isinstance(stated, dict) and deck.controls.units in (units.ENGLISH, units.METRIC):
        expected = _units_table(deck.controls.units)
        for kind, label in stated.items():
            if kind in expected and label != expected[kind]:
                issues.append(DeckIssue(
                    f"units.{kind} says {label!r} but controls.units = {deck.controls.units} "
                    f"uses {expected[kind]!r}; convert the values or fix controls.units", file))
    return deck, issues


def locate_keys(issues: list[DeckIssue], text: str) -> list[DeckIssue]:
    """The issues with the TOML line of each one's key path (or of its nearest table) filled in."""
    lines = _key_lines(text)
    return [dataclasses.replace(i, line=_line_of(i.key, lines)) if i.key and i.line is None else i
            for i in issues]


_BARE = r'[A-Za-z0-9_-]+|"[^"]*"|\'[^\']*\''
_KEY = re.compile(rf"^\s*((?:{_BARE})(?:\s*\.\s*(?:{_BARE}))*)\s*=")
_HEADER = re.compile(rf"^\s*(\[\[?)\s*((?:{_BARE})(?:\s*\.\s*(?:{_BARE}))*)\s*\]")


def _parts(key: str) -> list[str]:
    return [p.strip("\"'") for p in re.findall(_BARE, key)]


def _key_lines(text: str) -> dict[str, int]:
    """Key path -> first line, as far as table headers and ``key =`` lines tell.

    ``[[joints]]`` headers are counted (``joints[4]``); a value inside an inline
    array or table takes the line of its key.
    """
    lines: dict[str, int] = {}
    counts: dict[str, int] = {}
    table = ""
    for number, line in enumerate(text.splitlines(), start=1):
        header = _HEADER.match(line)
        if header:
            parts = _parts(header.group(2))
            table = _indexed(parts[:-1], counts)
            table = f"{table}.{parts[-1]}" if table else parts[-1]
            if header.group(1) == "[[":
                lines.setdefault(table, number)
                counts[table] = counts.get(table, -1) + 1
                table = f"{table}[{counts[table]}]"
            lines.setdefault(table, number)
            continue
        key = _KEY.match(line)
        if key:
            path = ".".join(_parts(key.group(1)))
            lines.setdefault(f"{table}.{path}" if table else path, number)
    return lines


def _indexed(parts, counts):
    """A header's dotted parent path, with the current element of each array of tables in it."""
    path = ""
    for part in parts:
        path = f"{path}.{part}" if path else part
        if path in counts:
            path = f"{path}[{counts[path]}]"
    return path


def _line_of(key, lines):
    """The line of ``key`` or of its nearest ancestor the text names."""
    while key:
        if key in lines:
            return lines[key]
        cut = max(key.rfind("."), key.rfind("["))
        key = key[:cut] if cut > 0 else ""
    return None
