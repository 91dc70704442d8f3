"""Issue 12: both tutorial decks, and their TOML forms, mutated by hypothesis as a careless user
or a damaged file would: a field, a line or bytes changed.

Every case must end in a :class:`DeckError`, a :class:`SimulationError` or a result (with
:class:`DeckWarning` warnings at most), never another exception; ``mvma2d check`` must agree
with ``load_deck``; a result (complete or partial) must give every category's table or the
reason it cannot, and its printout. Mutated output decks (cards 1000-1600) are applied to a
saved result as ``mvma2d report --output-deck`` does. ``mvma2d run`` is fuzzed on fewer cases
(it writes figures): exit 0 only with a complete folder, never a traceback.

``MVMA2D_FUZZ_CASES`` sets the cases per strategy (default 60; the run test takes a twentieth); the
cases are the same on every run unless ``MVMA2D_FUZZ_RANDOM`` is set.
The deadline is a bound on a hung or runaway case, not a speed test.
"""

from __future__ import annotations

import contextlib
import copy
import io
import os
import tempfile
import tomllib
import warnings
from datetime import timedelta
from pathlib import Path

import pytest
import tomli_w
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import mvma2d
from mvma2d.cli import main, output_names
from mvma2d.deck.validate import validate
from mvma2d.io.cards import read_cards
from mvma2d.io.text import write_toml
from mvma2d.printout import printout
from tests.conftest import DECKS

CASES = int(os.environ.get("MVMA2D_FUZZ_CASES", "60"))
#: a run a case may take before the deck's own execution time limit (card 102 field 9) stops it [s]
RUN_LIMIT = 5.0
NAMES = ("tutorial_example_1.dat", "tutorial_example_2.dat")
CARD_TEXT = {name: (DECKS / name).read_text() for name in NAMES}


def _toml_forms():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        return {name: write_toml(mvma2d.load_deck(DECKS / name)) for name in NAMES}


TOML_TEXT = _toml_forms()
FUZZ = settings(max_examples=CASES, deadline=timedelta(seconds=60),
                derandomize="MVMA2D_FUZZ_RANDOM" not in os.environ,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])

# --------------------------------------------------------------- mutations ----
FIELD_VALUES = st.one_of(
    st.sampled_from(["", "0.", "-1.", "1E999", "-1D400", "nan", "inf", "1.5", "9999999.", "-999999.",
                     "1E-300", "abc", "2", "-.0", "1.E+30", "HEAD", "HIP", ".", "-", "1..2", "1,5", "\t",
                     "+", "E5", "100000.", "0.0001", "-0.0001", "12345678", "SEAT CUSHION"]),
    st.integers(-100, 100_000).map(lambda n: f"{n}."),
    st.floats(-1e6, 1e6, allow_nan=False).map(lambda x: f"{x:.6g}"[:8]),
    st.text(alphabet=st.characters(codec="latin-1"), max_size=10),
)


def _card_lines(text):
    return [k for k, line in enumerate(text.splitlines()) if line.strip() and not line.startswith("#")]


@st.composite
def card_field(draw):
    """One 8-column field of one card or data line replaced (or a value pushed in, shifting the rest)."""
    name = draw(st.sampled_from(NAMES))
    lines = CARD_TEXT[name].splitlines()
    k = draw(st.sampled_from(_card_lines(CARD_TEXT[name])))
    f = draw(st.integers(1, 10))
    value = draw(FIELD_VALUES)
    line = lines[k].ljust(80)
    at = 8 * (f - 1)
    if draw(st.booleans()):
        line = line[:at] + value.rjust(8)[:8] + line[at + 8:]
    else:
        line = line[:at] + value + line[at:]
    lines[k] = line
    return name, "\n".join(lines) + "\n"


@st.composite
def card_lines(draw):
    """A line deleted, repeated, moved, emptied or renumbered, or the file cut short."""
    name = draw(st.sampled_from(NAMES))
    lines = CARD_TEXT[name].splitlines()
    k = draw(st.sampled_from(_card_lines(CARD_TEXT[name])))
    j = draw(st.integers(0, len(lines)))
    op = draw(st.sampled_from(["delete", "repeat", "move", "cut", "blank fields", "renumber"]))
    line = lines[k]
    if op == "delete":
        del lines[k]
    elif op == "repeat":
        lines.insert(j, line)
    elif op == "move":
        del lines[k]
        lines.insert(min(j, len(lines)), line)
    elif op == "cut":
        lines = lines[:j]
    elif op == "blank fields":
        lines[k] = " " * 72 + line[72:80]
    else:
        number = draw(st.sampled_from(["101", "203", "219", "409", "411", "602", "1000", "1001", "1600", "9999",
                                       "0", "-1", "12.5"]))
        lines[k] = line.ljust(80)[:72] + number.rjust(8)
    return name, "\n".join(lines) + "\n"


def _bytes(draw, data: bytes) -> bytes:
    op = draw(st.sampled_from(["flip", "insert", "delete", "bom", "utf-16", "nul", "crlf", "latin-1"]))
    at = draw(st.integers(0, len(data)))
    if op == "flip":
        spots = draw(st.lists(st.integers(0, len(data) - 1), min_size=1, max_size=20))
        out = bytearray(data)
        for s in spots:
            out[s] = draw(st.integers(0, 255))
        return bytes(out)
    if op == "insert":
        return data[:at] + draw(st.binary(min_size=1, max_size=40)) + data[at:]
    if op == "delete":
        return data[:at] + data[at + draw(st.integers(1, 400)):]
    if op == "bom":
        return b"\xef\xbb\xbf" + data
    if op == "utf-16":
        return data.decode("utf-8").encode("utf-16")
    if op == "nul":
        return data[:at] + b"\0" + data[at:]
    if op == "crlf":
        return data.replace(b"\n", b"\r\n")
    return data.replace(b"SEAT", "SÉAT".encode("latin-1"))


@st.composite
def card_bytes(draw):
    name = draw(st.sampled_from(NAMES))
    return name, _bytes(draw, CARD_TEXT[name].encode())


@st.composite
def toml_bytes(draw):
    name = draw(st.sampled_from(NAMES))
    return name, _bytes(draw, TOML_TEXT[name].encode())


def _paths(node, path=()):
    """Every key path in plain TOML data, tables and lists included."""
    yield path
    if isinstance(node, dict):
        for key, value in node.items():
            yield from _paths(value, path + (key,))
    elif isinstance(node, list):
        for k, value in enumerate(node):
            yield from _paths(value, path + (k,))


TOML_VALUES = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True), st.integers(-2**70, 2**70), st.booleans(),
    st.text(max_size=12), st.sampled_from(["ellipse", "region", "webbing", "static", "HIPMATL", "", "g_ratio"]),
    st.lists(st.floats(-1e3, 1e3), max_size=12), st.lists(st.lists(st.floats(-10, 10), max_size=3), max_size=4),
    st.just({}), st.just([]), st.dictionaries(st.sampled_from(["times", "values", "x", "material"]),
                                              st.floats(-1, 1), max_size=2),
)


@st.composite
def toml_field(draw):
    """One value of the TOML form replaced, deleted, or a list shortened or lengthened."""
    name = draw(st.sampled_from(NAMES))
    data = tomllib.loads(TOML_TEXT[name])
    paths = [p for p in _paths(data) if p]
    path = draw(st.sampled_from(paths))
    parent = data
    for key in path[:-1]:
        parent = parent[key]
    key = path[-1]
    op = draw(st.sampled_from(["replace", "replace", "delete", "shorten", "lengthen", "rename"]))
    value = parent[key]
    if op == "delete" or (op == "rename" and isinstance(parent, list)):
        del parent[key]
    elif op == "rename":
        parent[draw(st.text(min_size=1, max_size=8))] = parent.pop(key)
    elif op == "shorten" and isinstance(value, list) and value:
        del value[draw(st.integers(0, len(value) - 1)):]
    elif op == "lengthen" and isinstance(value, list) and value:
        value.extend(value[:draw(st.integers(1, len(value)))])
    else:
        parent[key] = draw(TOML_VALUES)
    return name, tomli_w.dumps(data)


STRATEGIES = {"card field": card_field(), "card lines": card_lines(), "card bytes": card_bytes(),
              "toml field": toml_field(), "toml bytes": toml_bytes()}


# ----------------------------------------------------------------- outcome ----
def _write(folder: Path, content, toml: bool) -> Path:
    path = folder / ("deck.toml" if toml else "deck.dat")
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content, encoding="utf-8")
    return path


def _quietly(call, *args):
    """``call(*args)`` with its printing captured: (return value, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        value = call(*args)
    return value, out.getvalue(), err.getvalue()


def _check_result(result):
    """A result, complete or partial, gives every category's table or the reason it cannot."""
    for n in range(51):
        if n in result.categories:
            result.table(n)
        else:
            assert result.unavailable(n), f"category {n}: neither a table nor a reason"
    printout(result)


def deck_outcome(content, toml: bool) -> str:
    """check, load_deck, simulate and the output step on one mutated deck; the way it ended."""
    with tempfile.TemporaryDirectory() as tmp, warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        path = _write(Path(tmp), content, toml)
        code, _, _ = _quietly(main, ["check", str(path)])
        assert code in (0, 1)
        try:
            deck = mvma2d.load_deck(path)
        except mvma2d.DeckError as exc:
            assert code == 1, "check said 0 errors, load_deck refused the deck"
            assert exc.issues
            return "deck error"
        assert code == 0, "check reported errors, load_deck accepted the deck"
        deck.controls.execution_time_limit = min(deck.controls.execution_time_limit or RUN_LIMIT, RUN_LIMIT)
        try:
            result = mvma2d.simulate(deck)
        except mvma2d.SimulationError as exc:
            assert exc.result is not None and not exc.result.completed
            _check_result(exc.result)
            return "simulation error"
        assert result.completed
        _check_result(result)
        return "result"


SEEN: dict[str, dict[str, int]] = {}


@pytest.mark.parametrize("strategy", list(STRATEGIES))
def test_fuzzed_decks_end_in_a_deck_error_a_simulation_error_or_a_result(strategy):
    counts = SEEN.setdefault(strategy, {})

    @FUZZ
    @given(STRATEGIES[strategy])
    def case(named):
        _, content = named
        how = deck_outcome(content, toml=strategy.startswith("toml"))
        counts[how] = counts.get(how, 0) + 1

    case()
    print(f"\n{strategy}: {sum(counts.values())} cases: {counts}")
    assert sum(counts.values()) >= CASES // 2  # the strategy really produced cases


@st.composite
def output_deck(draw):
    """Example 1's output deck (cards 1000-1600) with one to three fields replaced, as ``report`` takes it."""
    lines = CARD_TEXT[NAMES[0]].splitlines()
    lines = lines[next(k for k, line in enumerate(lines) if line[72:80].strip() == "1000"):]
    for _ in range(draw(st.integers(1, 3))):
        k = draw(st.integers(1, len(lines) - 1))
        f = draw(st.integers(1, 9))
        line = lines[k].ljust(80)
        lines[k] = line[:8 * (f - 1)] + draw(FIELD_VALUES).rjust(8)[:8] + line[8 * f:]
    return "\n".join(lines) + "\n"


def test_fuzzed_output_decks_on_a_saved_result_give_tables_or_deck_errors():
    """What ``mvma2d report --output-deck`` does with a mutated output deck: read, validate against the
    result's deck, then every category and the printout (two defects found this way: a category range
    1-99999999 filled the memory, a HIC interval between two steps raised)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        deck = mvma2d.load_deck(DECKS / NAMES[0])
        deck.controls.end_time = 60.0
        base = mvma2d.simulate(deck)
    counts: dict[str, int] = {}

    @FUZZ
    @given(output_deck())
    def case(text):
        read = read_cards(text, "output.dat")
        deck = copy.deepcopy(base.deck)
        deck.output = read.deck.output
        errors = [i for i in [*read.issues, *validate(deck, source=read.source)] if i.severity == "error"]
        how = "deck error" if errors else "tables"
        if not errors:
            result = copy.copy(base)
            result.deck = deck
            _check_result(result)
        counts[how] = counts.get(how, 0) + 1

    case()
    print(f"\noutput decks: {sum(counts.values())} cases: {counts}")


@pytest.mark.parametrize("strategy", ["card field", "toml field"])
def test_mvma2d_run_on_fuzzed_decks_exits_0_only_with_a_complete_folder(strategy):
    codes: dict[int, int] = {}

    @settings(FUZZ, max_examples=max(2, CASES // 20))
    @given(STRATEGIES[strategy])
    def case(named):
        _, content = named
        with tempfile.TemporaryDirectory() as tmp, warnings.catch_warnings():
            warnings.simplefilter("ignore", mvma2d.DeckWarning)
            path = _write(Path(tmp), content, strategy.startswith("toml"))
            out = Path(tmp) / "out"
            code, _, err = _quietly(main, ["run", str(path), "--out", str(out)])
            assert "Traceback" not in err
            codes[code] = codes.get(code, 0) + 1
            if code == 0:
                result = mvma2d.load_result(out / "result.npz")
                assert result.completed
                assert set(output_names(result, False)) <= {p.name for p in out.iterdir()}
                assert not (out / ".mvma2d-incomplete").exists()
            else:
                assert code == 1 and err.strip(), "a failing run says why"

    case()
    print(f"\nmvma2d run, {strategy}: exit codes {codes}")
