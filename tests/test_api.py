"""The public API: load, save, simulate, tables, CSV, saved results, safety of user files."""

import warnings

import numpy as np
import pandas as pd
import pytest

import mvma2d
from mvma2d.io.decks import looks_like_toml
from tests.conftest import DECKS

EXAMPLE_1 = DECKS / "tutorial_example_1.dat"


@pytest.fixture(scope="module")
def deck():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        return mvma2d.load_deck(EXAMPLE_1)


@pytest.fixture(scope="module")
def result(deck):
    return mvma2d.simulate(deck)


def test_load_deck_warns_about_the_tutorials_incompatible_g_and_r(deck):
    with pytest.warns(mvma2d.DeckWarning, match="CHESTMATL.*incompatible"):
        mvma2d.load_deck(EXAMPLE_1)


def test_toml_round_trip_through_files(deck, tmp_path):
    path = mvma2d.save_deck(deck, tmp_path / "example1.toml")
    assert looks_like_toml(path.read_text())
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        assert mvma2d.load_deck(path) == deck
    cards = mvma2d.save_deck(mvma2d.load_deck(path), tmp_path / "back.dat")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        assert mvma2d.load_deck(cards) == deck


def test_save_deck_never_overwrites_unasked(deck, tmp_path):
    path = tmp_path / "mine.dat"
    path.write_text("my own notes\n")
    with pytest.raises(FileExistsError):
        mvma2d.save_deck(deck, path)
    assert path.read_text() == "my own notes\n"
    mvma2d.save_deck(deck, path, overwrite=True)
    assert "MVMA 2-D TUTORIAL EXAMPLE #1" in path.read_text()


def test_toml_units_table_is_checked(deck, tmp_path):
    path = mvma2d.save_deck(deck, tmp_path / "d.toml")
    text = path.read_text().replace('length = "in"', 'length = "cm"')
    path.write_text(text)
    with pytest.raises(mvma2d.DeckError, match="units.length says 'cm'"):
        mvma2d.load_deck(path)


def test_toml_mistakes_name_their_key(deck, tmp_path):
    path = mvma2d.save_deck(deck, tmp_path / "d.toml")
    text = path.read_text().replace("end_time = 200.0", 'end_time = "long"').replace(
        "integration_step = 1.0", "integraton_step = 1.0")
    path.write_text(text)
    with pytest.raises(mvma2d.DeckError) as exc:
        mvma2d.load_deck(path)
    shown = str(exc.value).splitlines()
    lines = text.splitlines()
    by_key = {i.key: i for i in exc.value.issues}
    assert by_key["controls.end_time"].message == "expected a number, got 'long'"
    assert lines[by_key["controls.end_time"].line - 1].startswith("end_time =")
    assert by_key["controls.integraton_step"].message == "unknown field; did you mean 'integration_step'?"
    assert lines[by_key["controls.integraton_step"].line - 1].startswith("integraton_step =")
    assert any(s.startswith(f"{path}, line ") and ", controls.end_time: error: expected a number" in s for s in shown)


def test_table_by_number_or_name_with_units_in_columns(result):
    a = result.table(1)
    b = result.table("vehicle response")
    pd.testing.assert_frame_equal(a, b)
    assert a.columns[0] == "time [ms]"
    assert all("[" in c and c.endswith("]") for c in a.columns)
    si = result.table(1, units="si")
    assert si["horizontal velocity [m/s]"].iloc[0] == pytest.approx(44 * 0.3048)
    metric = result.table(1, units="metric")
    assert metric["horizontal velocity [km/h]"].iloc[0] == pytest.approx(44 * 0.3048 * 3.6)


def test_categories_with_nothing_to_show_say_why(result):
    assert result.deck.airbag is None and result.deck.steering is None
    with pytest.raises(KeyError, match=r"category 18 \(Airbag Variables\): the deck has no airbag"):
        result.table(18)
    assert result.unavailable(35) == "the deck has no steering column (card 801)"
    assert result.unavailable(45).startswith("printer plots are text")
    assert result.unavailable(1) is None
    with pytest.raises(KeyError, match="no output category 51"):
        result.table(51)


def test_category_switched_off_on_cards_107_111(deck):
    import copy

    d = copy.deepcopy(deck)
    d.not_recorded = [1, 10]
    r = mvma2d.simulate(d)
    assert 1 not in r.categories and 10 not in r.categories and 13 in r.categories
    with pytest.raises(KeyError, match="not recorded: its switch on cards 107-111 is 1"):
        r.table(1)


def test_acceleration_editing_sets_small_values_to_zero(deck):
    import copy

    d = copy.deepcopy(deck)
    d.controls.acceleration_edit_minimum = 2.0  # g
    t = mvma2d.simulate(d).table(1)
    acc = t["horizontal acceleration [g]"]
    assert ((acc == 0) | (acc.abs() >= 2.0)).all()
    assert (acc == 0).sum() > 10  # the quiet tail after 90 ms


def test_csv_is_plain_and_its_titles_are_in_the_data_package(result, tmp_path):
    import json

    paths = result.to_csv(tmp_path)
    assert len(paths) == len(result.categories) + 2 > 20   # the energy account and datapackage.json
    assert [p.name for p in paths[-2:]] == ["energy_account.csv", "datapackage.json"]
    energy = pd.read_csv(paths[-2])
    assert list(energy.columns) == list(result.energy().columns)
    assert paths[0].name == "00_formatted_printout_of_input_quantities.csv"
    path = paths[1]
    assert path.name == "01_vehicle_response.csv"
    assert path.read_text().splitlines()[0] == ",".join(result.table(1).columns)
    back = pd.read_csv(path)
    np.testing.assert_allclose(back.to_numpy(), result.table(1).to_numpy(), rtol=1e-9)
    package = json.loads(paths[-1].read_text())
    assert package["title"] == "MVMA 2-D TUTORIAL EXAMPLE #1"
    first = next(r for r in package["resources"] if r["path"] == path.name)
    assert first["title"] == "category 1: Vehicle Response" and first["rows"] == len(back)
    assert {"name": "time [ms]", "type": "number", "unit": "ms"} in first["schema"]["fields"]


def test_saved_result_reloads_identically(result, tmp_path):
    path = result.save(tmp_path / "run.npz")
    again = mvma2d.load_result(path)
    assert again.deck == result.deck
    pd.testing.assert_frame_equal(again.table(1), result.table(1))
    assert again.completed and again.wall_time == result.wall_time


def test_simulate_refuses_a_deck_with_errors(deck):
    import copy

    d = copy.deepcopy(deck)
    d.body.masses[0] = -1.0
    with pytest.raises(mvma2d.DeckError, match="mass of the head"):
        mvma2d.simulate(d)


def test_simulation_error_keeps_the_result(deck):
    import copy

    d = copy.deepcopy(deck)
    d.vehicle.horizontal.values[5] = 1e308  # overflows when integrated
    with pytest.raises(mvma2d.SimulationError) as exc:
        mvma2d.simulate(d)
    err = exc.value
    assert err.time_ms is not None and err.quantity and err.cause
    assert err.result is not None and not err.result.completed
    assert np.isfinite(err.result.vehicle[0]).all()
