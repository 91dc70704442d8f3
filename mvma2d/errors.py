"""Exceptions and the issue record that every layer above the core shares."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class DeckIssue:
    """One problem found in a deck, located as precisely as the input allows.

    Parameters
    ----------
    message : str
        What is wrong and what was expected.
    file, line, card, field : optional
        Where: file path, 1-based line number, card number, 1-based field
        number (fields 1-9 of eight columns each).
    severity : str
        ``"error"`` or ``"warning"``.
    key : str, optional
        Where in the TOML form (or a Deck built in Python): the key path,
        ``body.masses`` or ``curves.HSTAT.points[2]``.
    """

    message: str
    file: str | None = None
    line: int | None = None
    card: int | None = None
    field: int | None = None
    severity: str = "error"
    key: str | None = None

    def __str__(self) -> str:
        where = []
        if self.file:
            where.append(str(self.file))
        if self.line is not None:
            where.append(f"line {self.line}")
        if self.card is not None:
            where.append(f"card {self.card}")
        if self.field is not None:
            where.append(f"field {self.field}")
        if self.key:
            where.append(self.key)
        prefix = ", ".join(where)
        kind = "warning" if self.severity == "warning" else "error"
        return f"{prefix}: {kind}: {self.message}" if prefix else f"{kind}: {self.message}"


class DeckError(ValueError):
    """A deck that cannot be read or is not a valid simulation input.

    ``issues`` lists every error found (not only the first); ``str()`` shows
    them one per line, the first :data:`SHOWN` of them and a count of the rest
    (a garbage file can hold tens of thousands).
    """

    #: how many issues ``str()`` shows
    SHOWN = 50

    def __init__(self, issues: list[DeckIssue] | DeckIssue | str):
        if isinstance(issues, str):
            issues = [DeckIssue(issues)]
        elif isinstance(issues, DeckIssue):
            issues = [issues]
        self.issues = list(issues)
        lines = [str(i) for i in self.issues[:self.SHOWN]]
        if len(self.issues) > self.SHOWN:
            lines.append(f"... and {len(self.issues) - self.SHOWN} more errors")
        super().__init__("\n".join(lines))


class SimulationError(RuntimeError):
    """A simulation that stopped: says when, which quantity and the likely cause.

    ``result`` holds what was computed up to the stop (a :class:`mvma2d.Result`);
    ``interrupted`` is True when the user stopped the run (Ctrl-C).
    """

    def __init__(self, message: str, *, time_ms: float | None = None,
                 quantity: str | None = None, cause: str | None = None, result=None,
                 interrupted: bool = False):
        self.interrupted = interrupted
        self.time_ms = time_ms
        self.quantity = quantity
        self.cause = cause
        self.result = result
        parts = [message]
        if time_ms is not None:
            parts.append(f"at t = {time_ms:.4g} ms")
        if quantity:
            parts.append(f"quantity: {quantity}")
        if cause:
            parts.append(f"likely cause: {cause}")
        super().__init__("; ".join(parts))


class ResultFileError(ValueError):
    """A file that is not a readable mvma2d result; the message names the file and what is wrong."""


class DeckWarning(UserWarning):
    """Legal but suspect input (for example incompatible G- and R-ratios)."""
