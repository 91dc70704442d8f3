"""The step advisor (mvma2d.step_check, ``mvma2d check DECK --step``) on decks whose answer is known:
a soft pad resolved at 1 ms, a pad a hundred times stiffer that needs half of it (its energy
account misses by 3.4 % at 1 ms, 0.25 % at 0.5 ms)."""

import pytest

import mvma2d
from mvma2d.cli import main
from tests.test_energy_account import on_a_pad


def pad(stiffness):
    deck = on_a_pad(1.0, drop=6.0, end=300.0)
    deck.curves["PAD LOAD"].polynomial = [stiffness]   # lb/in
    return deck


def test_a_resolved_deck_is_converged_at_its_own_step():
    found = mvma2d.check_step(pad(5000.0))
    assert found.recommended == 1.0
    assert [r.step for r in found.runs] == [1.0, 0.5]
    row = found.table.iloc[0]
    assert row["contact"] == "HIP on FLOOR" and abs(row["peak change"]) < 0.01
    assert "converged: 1 ms agrees with half of it" in found.report()


def test_a_stiff_pad_needs_half_the_step():
    found = mvma2d.check_step(pad(500000.0))
    assert found.recommended == 0.5
    assert [r.step for r in found.runs] == [1.0, 0.5, 0.25]
    assert found.runs[0].residual > 0.01 > found.runs[1].residual
    first = found.table[found.table["step [ms]"] == 1.0].iloc[0]
    assert abs(first["peak change"]) > 0.05   # 1 ms: the peak is 6.8 % below half the step's


def test_a_deck_that_does_not_converge_says_so():
    found = mvma2d.check_step(pad(500000.0), halvings=1)
    assert found.recommended is None
    assert "not converged down to 0.5 ms" in found.report()


@pytest.mark.parametrize("stiffness, status, says", [(5000.0, 0, "converged: 1 ms"),
                                                      (500000.0, 0, "converged: 0.5 ms")])
def test_the_check_command_runs_the_step_check(tmp_path, capsys, stiffness, status, says):
    path = tmp_path / "pad.toml"
    mvma2d.save_deck(pad(stiffness), path)
    assert main(["check", str(path), "--step"]) == status
    out = capsys.readouterr().out
    assert "step check: 1 ms against 0.5 ms" in out and says in out and "HIP on FLOOR" in out


def test_example_1_is_not_converged_at_its_own_step(capsys):
    """Module 5's default penetration limit max(delta0, v dt) shrinks with the step, and the toe on the
    intruding dash follows it: 2931 lb at 1 ms, 3846 at 0.5 ms, 4784 at 0.25 ms (measured); the
    command says so and exits with status 2."""
    from tests.conftest import DECKS

    assert main(["check", str(DECKS / "tutorial_example_1.dat"), "--step"]) == 2
    out = capsys.readouterr().out
    assert "not converged down to 0.25 ms" in out
    toe = next(line for line in out.splitlines() if line.strip().startswith("TOE on DASH"))
    assert "1 ms 2931" in toe
