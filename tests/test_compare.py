"""mvma2d.compare and mvma2d compare: runs beside runs and tests, rated by ISO/TS 18571."""

import copy
import warnings

import numpy as np
import pandas as pd
import pytest

import mvma2d
from mvma2d.cli import main
from tests.conftest import DECKS


def series(values, unit="m/(s*s)", dt_ms=0.1):
    s = pd.Series(np.asarray(values, float), index=pd.Index(np.arange(len(values)) * dt_ms, name="time [ms]"))
    s.attrs["unit"] = unit
    return s


T = np.arange(0, 100, 0.1)
PULSE = np.where((T > 20) & (T < 60), 100 * np.sin(np.pi * (T - 20) / 40), 0.0)


@pytest.fixture(scope="module")
def example_1():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        return mvma2d.simulate(mvma2d.load_deck(DECKS / "tutorial_example_1.dat"))


def test_a_source_beside_itself_rates_one_and_a_scaled_one_less():
    test = {"11HEAD0000H3ACRA": series(PULSE)}
    same = mvma2d.compare(test, {"11HEAD0000H3ACRA": series(PULSE)}, channels=["11HEAD0000H3ACRA"])
    assert same.table.loc[0, "overall"] == 1.0 and same.table.loc[0, "peak difference [%]"] == 0.0
    scaled = mvma2d.compare(test, {"13HEAD0000H2ACR0": series(1.1 * PULSE)}, channels=["??HEAD0000??ACR?"])
    row = scaled.table.iloc[0]
    assert row["overall"] < 1.0 and row["peak difference [%]"] == pytest.approx(10.0)


def test_a_run_is_matched_to_a_test_by_its_iso_code(example_1):
    run = mvma2d.compare(example_1, example_1, channels=["??HEAD0000??ACR?", "48:hip x [in]"])
    assert run.table["overall"].tolist() == pytest.approx([1.0, 1.0])
    assert list(run.curves) == ["??HEAD0000??ACR?", "48:hip x [in]"]
    head = run.curves["??HEAD0000??ACR?"]["reference"]
    assert head.name == "13HEAD0000H2ACR0" and head.attrs["unit"] == "m/(s*s)"


def test_a_pattern_that_matches_a_channel_in_two_filter_classes_takes_the_unfiltered(example_1):
    """Found in CI: at a 0.5 ms step card 1004's filter acts, the export adds class S channels, and
    ??HEAD0000??ACR? matched two."""
    filtered = copy.deepcopy(example_1.deck)
    filtered.output.cutoff_frequency, filtered.output.termination_frequency = 100.0, 150.0
    both = mvma2d.simulate(filtered)             # its head resultant comes unfiltered (0) and filtered (S)
    found = mvma2d.compare(both, both, channels=["??HEAD0000??ACR?", "??HEAD0000??ACRS"])
    assert [c["reference"].name for c in found.curves.values()] == ["13HEAD0000H2ACR0", "13HEAD0000H2ACRS"]


def test_what_cannot_be_compared_is_refused_with_what_there_is(example_1):
    with pytest.raises(KeyError, match=r"none matches \(the source has 13HEAD0000H2ACX0"):
        mvma2d.compare(example_1, example_1, channels=["??NECK????????????"])
    with pytest.raises(KeyError, match="several match"):
        mvma2d.compare(example_1, example_1, channels=["??HEAD0000??AC??"])
    with pytest.raises(ValueError, match="different units"):
        mvma2d.compare({"a": series(PULSE)}, {"a": series(PULSE, unit="g")}, channels=["a"])
    with pytest.raises(KeyError, match="several rows per time"):
        mvma2d.compare(example_1, example_1, channels=["4:normal force [lb]"])
    with pytest.raises(ValueError, match="at least one source"):
        mvma2d.compare(example_1, channels=["a"])


def test_the_cli_rates_two_runs_and_a_test(tmp_path, capsys):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        deck = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
    half = copy.deepcopy(deck)
    half.controls.integration_step = 0.5
    mvma2d.save_deck(half, tmp_path / "half.toml")
    assert main(["run", str(DECKS / "tutorial_example_1.dat"), "--out", str(tmp_path / "a"), "--no-figures",
                 "--isomme"]) == 0
    assert main(["run", str(tmp_path / "half.toml"), "--out", str(tmp_path / "b"), "--no-figures"]) == 0
    capsys.readouterr()
    out = tmp_path / "cmp"
    assert main(["compare", str(tmp_path / "a" / "result.npz"), str(tmp_path / "b" / "result.npz"),
                 "--test", str(tmp_path / "a" / "isomme.zip"), "--channel", "??HEAD0000??ACR?",
                 "--out", str(out)]) == 0
    said = capsys.readouterr().out
    assert "reference: test" in said and "excellent" in said
    table = pd.read_csv(out / "comparison.csv")
    assert table["source"].tolist() == ["a", "b"]
    assert table.loc[0, "overall"] == pytest.approx(1.0, abs=1e-6)      # the run against its own export
    assert table.loc[1, "overall"] < 1.0
    assert (out / "comparison.png").stat().st_size > 10_000
    assert main(["compare", str(tmp_path / "a" / "result.npz"), str(tmp_path / "b" / "result.npz"),
                 "--channel", "??HEAD0000??ACR?", "--out", str(out)]) == 1
    assert "exist: choose another --out or pass --force" in capsys.readouterr().err
