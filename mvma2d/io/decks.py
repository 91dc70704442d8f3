"""Load and save decks in either format, chosen by content (load) or suffix (save)."""

from __future__ import annotations

import os
import re
import tempfile
import warnings
from pathlib import Path

from mvma2d.deck.model import Deck
from mvma2d.deck.validate import validate
from mvma2d.errors import DeckError, DeckIssue, DeckWarning
from mvma2d.io.card_writer import write_cards
from mvma2d.io.cards import read_cards
from mvma2d.io.text import locate_keys, read_toml, write_toml

_TOML_LINE = re.compile(r"^\s*(\[|[A-Za-z_][\w.\-\"]*\s*=)")


def looks_like_toml(text: str) -> bool:
    """True if the text is a TOML deck rather than a card deck."""
    for line in text.splitlines():
        s = line.strip()
        if not s or s.startswith("#"):
            continue
        return bool(_TOML_LINE.match(line))
    return False


def parse_deck(text: str, file: str | None = None) -> tuple[Deck, list[DeckIssue]]:
    """Read deck text of either format and check it; return the deck and every issue."""
    if looks_like_toml(text):
        deck, issues = read_toml(text, file)
        if not any(i.severity == "error" for i in issues):
            issues += locate_keys(validate(deck, file=file), text)
        return deck, issues
    read = read_cards(text, file)
    issues = list(read.issues)
    if not any(i.severity == "error" for i in issues):
        issues += validate(read.deck, source=read.source, file=file, present=read.present)
    return read.deck, issues


def read_deck_text(path) -> str:
    """A deck file's text: UTF-8 (or ASCII), a byte-order mark allowed.

    Raises
    ------
    DeckError
        If the file cannot be read, is UTF-16 or UTF-32 text (a Windows editor's
        "Unicode"), or holds NUL bytes (a binary file, not a deck).
    """
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise DeckError(DeckIssue(f"cannot read the deck: {exc.strerror}", str(path))) from None
    if data.startswith((b"\xff\xfe", b"\xfe\xff")) or (len(data) > 1 and data[1:2] == b"\0" and data[:1] != b"\0"):
        raise DeckError(DeckIssue("the file is UTF-16 (or UTF-32) text: save it as UTF-8 or ASCII", str(path)))
    nul = data.find(b"\0")
    if nul >= 0:
        raise DeckError(DeckIssue(f"the file holds NUL bytes (the first at byte {nul}): a binary file, "
                                  "not a card or TOML deck", str(path)))
    return data.decode("utf-8-sig", errors="replace")


def load_deck(path) -> Deck:
    """Read a card deck or a TOML deck (told apart by content) and check it.

    Parameters
    ----------
    path : str or path-like

    Returns
    -------
    Deck

    Raises
    ------
    DeckError
        Listing every error, each with file, line, card number and field
        where the input allows. Warnings are issued as :class:`DeckWarning`.
    """
    path = Path(path)
    deck, issues = parse_deck(read_deck_text(path), str(path))
    errors = [i for i in issues if i.severity == "error"]
    if errors:
        raise DeckError(errors)
    for issue in issues:
        warnings.warn(DeckWarning(str(issue)), stacklevel=2)
    return deck


def deck_text(deck: Deck, fmt: str) -> str:
    """Deck as text: ``fmt`` is ``"cards"`` or ``"toml"``."""
    if fmt == "toml":
        return write_toml(deck)
    text, lossy = write_cards(deck)
    if lossy:
        raise DeckError([DeckIssue(f"cannot be written exactly in 8 columns: {x}; save as .toml to keep "
                                   "every digit") for x in lossy])
    return text


def save_deck(deck: Deck, path, *, overwrite: bool = False) -> Path:
    """Write a deck: TOML for a ``.toml`` suffix, 80-column cards otherwise.

    Refuses to replace an existing file unless ``overwrite`` is true, and to
    round numbers that do not fit eight columns (save as TOML instead). The
    text goes to a temporary file beside ``path``, renamed over it only when
    whole: an interrupted save leaves the earlier file as it was.
    """
    path = Path(path)
    if path.exists() and not overwrite:
        raise FileExistsError(f"{path} exists; pass overwrite=True (or --force) to replace it")
    text = deck_text(deck, "toml" if path.suffix.lower() == ".toml" else "cards")
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".partial")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path
