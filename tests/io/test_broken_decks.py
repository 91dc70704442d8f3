"""A corpus of deliberately broken decks: each must be refused with a located message.

Every ``tests/broken_decks/*.dat`` file (except the ``_valid_base*`` decks they
are made from) carries exactly one defect and starts with two comment lines::

    # defect: <one sentence>
    # expect: line=<N or -> card=<N or -> field=<N or -> text=<fragment>

Loading it must raise :class:`mvma2d.DeckError` (any other exception is a
reader bug) with an issue at the expected line, card and field ('-' means not
checked) whose message contains the fragment (case-insensitive).
"""

from __future__ import annotations

import re
import traceback
from pathlib import Path

import pytest

import mvma2d
from mvma2d.cli import main
from mvma2d.io.decks import parse_deck

HERE = Path(__file__).resolve().parent.parent / "broken_decks"
BASES = sorted(HERE.glob("_valid_base*.dat"))
BROKEN = sorted(p for p in HERE.glob("*.dat") if not p.name.startswith("_"))

_EXPECT = re.compile(
    r"^#\s*expect:\s*line=(?P<line>\d+|-)\s+card=(?P<card>\d+|-)\s+field=(?P<field>\d+|-)"
    r"\s+text=(?P<text>.+?)\s*$")


def expectation(path: Path) -> dict:
    """The ``# defect:`` and ``# expect:`` header of a broken deck."""
    head = path.read_text(encoding="utf-8").splitlines()[:2]
    assert head and head[0].startswith("# defect: "), f"{path.name}: first line must be '# defect: ...'"
    match = _EXPECT.match(head[1]) if len(head) > 1 else None
    assert match, f"{path.name}: second line must be '# expect: line=.. card=.. field=.. text=..'"
    out = {k: (None if v == "-" else int(v)) for k, v in match.groupdict().items() if k != "text"}
    out["text"] = match["text"]
    out["defect"] = head[0][len("# defect: "):]
    return out


def _matches(issue: mvma2d.DeckIssue, want: dict) -> bool:
    for key in ("line", "card", "field"):
        if want[key] is not None and getattr(issue, key) != want[key]:
            return False
    return want["text"].lower() in issue.message.lower()


def test_corpus_is_large_enough():
    assert len(BROKEN) >= 36
    assert sum("\t" in p.read_text(encoding="utf-8") for p in BROKEN) >= 2


@pytest.mark.parametrize("path", BASES, ids=lambda p: p.name)
def test_base_deck_loads(path):
    """The decks the corpus is made from are valid, so each defect is the cause of its error."""
    _, issues = parse_deck(path.read_text(encoding="utf-8"), str(path))
    assert [str(i) for i in issues if i.severity == "error"] == []
    mvma2d.load_deck(path)


@pytest.mark.parametrize("path", BROKEN, ids=lambda p: p.name)
def test_broken_deck_is_refused_with_a_located_message(path):
    want = expectation(path)
    try:
        mvma2d.load_deck(path)
    except mvma2d.DeckError as exc:
        issues = exc.issues
    except Exception:  # a traceback from inside the reader is a bug, not a refusal
        pytest.fail(f"{path.name} ({want['defect']}) raised an exception other than DeckError:\n"
                    + traceback.format_exc())
    else:
        pytest.fail(f"{path.name} ({want['defect']}) loaded without error")
    assert issues, "DeckError carries no issues"
    hits = [i for i in issues if _matches(i, want)]
    shown = "\n".join(f"  {i!s}" for i in issues)
    assert hits, (f"{path.name} ({want['defect']}): no issue at line={want['line']} card={want['card']} "
                  f"field={want['field']} containing {want['text']!r}; got:\n{shown}")
    assert all(i.severity == "error" for i in issues)
    assert str(path) in str(hits[0]), f"message does not name the file: {hits[0]!s}"


CLI_DECKS = ["malformed_number_101.dat", "missing_card_203.dat", "tab_letters_in_number_203.dat"]


@pytest.mark.parametrize("name", CLI_DECKS)
def test_cli_check_lists_every_error(name, capsys):
    path = HERE / name
    assert main(["check", str(path)]) == 1
    out = capsys.readouterr().out
    _, issues = parse_deck(path.read_text(encoding="utf-8"), str(path))
    errors = [i for i in issues if i.severity == "error"]
    assert errors
    for issue in errors:
        assert str(issue) in out
    assert f"{len(errors)} error" in out


def test_cli_check_accepts_the_valid_base(capsys):
    path = HERE / "_valid_base.dat"
    assert main(["check", str(path)]) == 0
    out = capsys.readouterr().out
    assert "0 errors" in out
