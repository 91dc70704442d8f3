"""Runs that stop early (issue 12): Ctrl-C keeps the partial result and exits 130; every category of
a run stopped within its first 3 ms gives its table or says why it cannot."""

import importlib

import pytest

import mvma2d
from mvma2d.cli import INTERRUPTED, main, output_names
from tests.conftest import DECKS

EXAMPLE_1 = DECKS / "tutorial_example_1.dat"
sim = importlib.import_module("mvma2d.simulate")  # the module; mvma2d.simulate is also the function


def _interrupt_after(monkeypatch, chunks):
    """Ctrl-C once ``chunks`` calls of the core have run (the kernel itself cannot be interrupted)."""
    real = sim.KernelRun.advance
    calls = []

    def advance(self, first, last):
        if len(calls) == chunks + 1:  # + the compile call simulate makes first
            raise KeyboardInterrupt
        calls.append(first)
        real(self, first, last)

    monkeypatch.setattr(sim.KernelRun, "advance", advance)


def _every_category_is_a_table_or_a_reason(result):
    for n in range(51):
        if n in result.categories:
            result.table(n)
        else:
            assert result.unavailable(n), n


def test_ctrl_c_keeps_the_partial_result(monkeypatch):
    deck = mvma2d.load_deck(EXAMPLE_1)
    monkeypatch.setattr(sim, "CHUNK", 50)
    _interrupt_after(monkeypatch, 1)
    with pytest.raises(mvma2d.SimulationError, match=r"interrupted \(Ctrl-C\); at t = 49 ms") as caught:
        mvma2d.simulate(deck)
    assert caught.value.interrupted
    result = caught.value.result
    assert not result.completed and result.step_time[-1] == pytest.approx(0.049)
    assert len(result.time) == 10  # 0, 5, ..., 45 ms
    _every_category_is_a_table_or_a_reason(result)


def test_a_run_stopped_within_its_first_3_ms_gives_every_table(monkeypatch):
    deck = mvma2d.load_deck(EXAMPLE_1)
    deck.controls.output_step = 1.0
    monkeypatch.setattr(sim, "CHUNK", 2)
    _interrupt_after(monkeypatch, 1)
    with pytest.raises(mvma2d.SimulationError) as caught:
        mvma2d.simulate(deck)
    result = caught.value.result
    assert result.step_time[-1] == pytest.approx(0.001)
    _every_category_is_a_table_or_a_reason(result)
    severity = result.table(8).set_index("measure")
    assert severity.loc["chest 3 ms clip [g]", "value"] != severity.loc["chest 3 ms clip [g]", "value"]  # NaN


def test_a_run_that_fails_in_its_first_step_gives_every_table_from_its_one_record():
    """Found by the fuzz test: the filtered categories took the step from the record's first two
    times, and a run that ran away in its first step has one."""
    deck = mvma2d.load_deck(EXAMPLE_1)
    deck.joints[2].resistance.elastic = 3.4e16  # upper spine spring: runs away at once
    with pytest.raises(mvma2d.SimulationError, match="run away") as caught:
        mvma2d.simulate(deck)
    result = caught.value.result
    assert len(result.step_time) == 1
    _every_category_is_a_table_or_a_reason(result)
    assert len(result.table(7)) == 1


def test_mvma2d_run_of_a_run_that_stops_in_its_first_3_ms_writes_what_it_has_and_exits_1(tmp_path, capsys):
    """Issue 12: the partial result's tables raised and mvma2d run printed a traceback."""
    deck = mvma2d.load_deck(EXAMPLE_1)
    deck.joints[2].resistance.elastic = 3.4e16
    path = mvma2d.save_deck(deck, tmp_path / "runaway.toml")
    out = tmp_path / "run"
    assert main(["run", str(path), "--out", str(out)]) == 1
    err = capsys.readouterr().err
    assert "simulation stopped: the solution has run away; at t = 0 ms" in err and "Traceback" not in err
    saved = mvma2d.load_result(out / "result.npz")
    assert not saved.completed and len(saved.step_time) == 1
    assert set(output_names(saved, False)) <= {p.name for p in out.iterdir()}


def test_ctrl_c_in_mvma2d_run_writes_the_partial_result_and_exits_130(monkeypatch, tmp_path, capsys):
    monkeypatch.setattr(sim, "CHUNK", 50)
    _interrupt_after(monkeypatch, 2)
    out = tmp_path / "run"
    assert main(["run", str(EXAMPLE_1), "--out", str(out)]) == INTERRUPTED
    assert "interrupted (Ctrl-C); at t = 99 ms" in capsys.readouterr().err
    saved = mvma2d.load_result(out / "result.npz")
    assert not saved.completed and saved.time[-1] == pytest.approx(0.095)


def test_ctrl_c_while_writing_exits_130_with_one_line_and_leaves_nothing_half_written(monkeypatch, tmp_path,
                                                                                       capsys):
    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(mvma2d.Result, "save", interrupted)
    out = tmp_path / "run"
    assert main(["run", str(EXAMPLE_1), "--out", str(out)]) == INTERRUPTED
    assert capsys.readouterr().err.strip().splitlines()[-1] == ("mvma2d: interrupted (Ctrl-C); nothing more "
                                                              "was written")
    assert sorted(p.name for p in out.iterdir() if not p.name.startswith(".mvma2d")) == []
