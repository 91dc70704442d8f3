"""Category 6: head, chest and pelvis accelerations along the body axes."""

import copy
import math
import warnings

import numpy as np
import pytest

import mvma2d
from mvma2d.deck import model as m
from tests.conftest import DECKS


@pytest.fixture(scope="module")
def free_fall():
    return mvma2d.simulate(mvma2d.load_deck(DECKS / "free_fall.dat"))


def test_free_fall_resolves_one_g_along_the_tilted_body_axes(free_fall):
    """1 g straight down seen along n(th) (A-P) and -e(th) (S-I): g cos th and g sin th."""
    t = free_fall.table(6, every_step=True)
    angles = free_fall.deck.initial.angles   # head, upper torso, middle, lower torso, ...
    for site, th in (("head", angles[0]), ("chest", angles[1]), ("pelvis", angles[3])):
        c, s = math.cos(math.radians(th)), math.sin(math.radians(th))
        # RK4 keeps the relaxed linkage rigid in a uniform field to round-off
        np.testing.assert_allclose(t[f"{site} A-P acceleration [g]"], c, atol=1e-9)
        np.testing.assert_allclose(t[f"{site} S-I acceleration [g]"], s, atol=1e-9)
        np.testing.assert_allclose(t[f"{site} resultant acceleration [g]"], 1.0, atol=1e-9)
    assert len(t) == len(free_fall.step_time)
    assert len(free_fall.table(6)) == len(free_fall.time)


def test_resultant_matches_category_46(free_fall):
    """The head resultant is the magnitude category 46 prints at the output steps."""
    six = free_fall.table(6)["head resultant acceleration [g]"].to_numpy()
    forty_six = free_fall.table(46)["head resultant acceleration [g]"].to_numpy()
    np.testing.assert_allclose(six, forty_six, rtol=1e-12)


def test_severity_indices_of_one_g_for_200_ms(free_fall):
    """Category 8 of a free fall: the head and chest resultants are 1 g throughout.

    HIC = max (t2 - t1) [mean a]^2.5 = the whole 0.2 s, HIC15 and HIC36 their windows; a
    severity index is the integral of a^2.5, 0.2 g^2.5 s; both 3 ms values are 1 g.
    """
    t = free_fall.table(8).set_index("measure")
    assert t.loc["head HIC", "value"] == pytest.approx(0.2, rel=1e-9)
    assert (t.loc["head HIC", "t1 [ms]"], t.loc["head HIC", "t2 [ms]"]) == pytest.approx((0.0, 200.0))
    assert t.loc["head HIC15", "value"] == pytest.approx(0.015, rel=1e-9)
    assert t.loc["head HIC36", "value"] == pytest.approx(0.036, rel=1e-9)
    assert t.loc["head severity index", "value"] == pytest.approx(0.2, rel=1e-9)
    assert t.loc["chest resultant severity index", "value"] == pytest.approx(0.2, rel=1e-9)
    # the chest (upper torso at 97.5 deg) sees cos and sin of it along A-P and S-I
    th = math.radians(free_fall.deck.initial.angles[1])
    assert t.loc["chest frontal (A-P) severity index", "value"] == pytest.approx(0.2 * abs(math.cos(th)) ** 2.5)
    assert t.loc["chest 3 ms average [g]", "value"] == pytest.approx(1.0, rel=1e-9)
    assert t.loc["chest 3 ms clip [g]", "value"] == pytest.approx(1.0, rel=1e-9)


def test_filtered_accelerations_keep_a_steady_signal_and_need_card_1004(free_fall):
    import copy

    with pytest.raises(KeyError, match="needs the Martin-Graham filter settings of card 1004"):
        free_fall.table(7)
    r = copy.copy(free_fall)
    r.deck = copy.deepcopy(free_fall.deck)
    out = r.deck.output
    out.cutoff_frequency, out.termination_frequency, out.filter_weights = 100.0, 200.0, 41
    t = r.table(7, every_step=True)
    # a constant passes a unit-DC-gain filter unchanged (polar ends keep it too)
    np.testing.assert_allclose(t["head resultant acceleration [g]"], 1.0, atol=1e-9)
    nine = r.table(9).set_index("measure")
    assert nine.loc["head HIC", "value"] == pytest.approx(0.2, rel=1e-9)


def test_filter_settings_respect_the_nyquist_frequency(free_fall):
    """Example 1's card 1004 (500 / 560 Hz, 201 weights) at its 1 ms step: nothing above 500 Hz exists."""
    import copy

    from mvma2d.results.accelerations import filter_settings

    r = copy.copy(free_fall)
    r.deck = copy.deepcopy(free_fall.deck)
    out = r.deck.output
    out.cutoff_frequency, out.termination_frequency, out.filter_weights = 500.0, 560.0, 201
    assert filter_settings(r) is None          # cut-off at Nyquist: passed unfiltered
    out.cutoff_frequency = 300.0
    assert filter_settings(r) == (300.0, 500.0, 100, "polar")   # termination lowered to Nyquist


def test_categories_41_and_42_test_a_free_fall_against_chosen_values(free_fall):
    """A free fall holds every joint at its initial angle and reads 1 g: the tests follow by hand."""
    import copy

    assert 41 not in free_fall.categories and 42 not in free_fall.categories   # not asked for
    r = copy.copy(free_fall)
    r.deck = copy.deepcopy(free_fall.deck)
    out = r.deck.output
    out.angle_tests = 1
    out.angle_high = [100.0] * 8
    out.angle_low = [-100.0] * 8
    out.angle_high[4] = -60.0          # the hip sits at -50 deg: above this all along
    t41 = r.table(41).set_index("joint")
    assert t41.loc["hip", "maximum [deg]"] == pytest.approx(-50.0, abs=1e-6)
    assert t41.loc["hip", "above high [ms]"] == "0-200"
    assert t41.loc["knee", "above high [ms]"] == "" and t41.loc["knee", "below low [ms]"] == ""
    out.standard_tests = 1
    out.test_values = [0.0] * 18
    out.test_values[2] = 0.5           # head resultant: 1 g throughout
    out.test_values[4] = 0.1           # HIC: 0.2 (see the category 8 test)
    out.test_values[5] = 100.0         # face load: not computed
    t42 = r.table(42).set_index("indicator")
    assert list(t42.index) == [3, 5, 6]
    assert t42.loc[3, "exceeded"] and t42.loc[3, "intervals [ms]"] == "0-200"
    assert t42.loc[3, "peak"] == pytest.approx(1.0)
    assert t42.loc[5, "exceeded"] and t42.loc[5, "peak"] == pytest.approx(0.2)
    assert t42.loc[6, "intervals [ms]"] == "the deck has no deformable ellipse on the head"
    assert 41 in r.categories and 42 in r.categories


def test_type_a_and_b_comparisons_of_recorded_variables(free_fall):
    """Type A: the head's z in the vehicle against values; Type B: the head resultant against the chest's."""
    import copy

    from mvma2d.deck.model import TypeAComparison, TypeBComparison

    r = copy.copy(free_fall)
    r.deck = copy.deepcopy(free_fall.deck)
    assert 43 not in r.categories and 44 not in r.categories
    z = r.table(46)["head z [in]"].to_numpy()   # column 2 of category 46 (x, z, ...)
    middle = 0.5 * (z[0] + z[-1])                 # the head falls: below this early, above it late
    r.deck.output.type_a = [TypeAComparison(category=46, column=2, high=middle, low=-1e9)]
    r.deck.output.type_b = [TypeBComparison(category=6, column=3, other_category=6, other_column=6)]
    a = r.table(43).iloc[0]
    assert a["variable"] == "head z [in]" and a["maximum"] == pytest.approx(z.max())
    start, end = (float(v) for v in a["above high [ms]"].split("-"))
    # z = z0 + g t^2 / 2 crosses the middle at t = T / sqrt(2)
    assert start == pytest.approx(200.0 / math.sqrt(2.0), abs=0.5) and end == 200.0
    b = r.table(44)
    assert (b["first"] == "head resultant acceleration [g]").all()
    np.testing.assert_allclose(b["difference"], 0.0, atol=1e-9)    # both read 1 g
    assert 43 in r.categories and 44 in r.categories
    r.deck.output.type_a = [TypeAComparison(category=46, column=99)]  # a table, not an error (issue 12)
    assert r.table(43)["variable"].iloc[0].startswith("no column 99 in category 46")


def test_input_summary_lists_the_deck_with_its_units():
    """Category 0: every input value with its meaning and deck unit (Figure 13-16's content)."""
    r = mvma2d.simulate(mvma2d.load_deck(DECKS / "free_fall.dat"))
    t = r.table(0).set_index("quantity")
    assert t.loc["controls.integration_step", "value"] == 1.0 and t.loc["controls.integration_step", "unit"] == "ms"
    assert t.loc["initial.angles[3]", "value"] == 149.5 and t.loc["initial.angles[3]", "unit"] == "deg"
    assert t.loc["body.masses[1]", "unit"] == "lb-s^2/in"
    assert t.loc["controls.units", "unit"] == ""   # a switch has no unit
    assert 0 in r.categories


def test_a_comparison_of_a_column_the_table_lacks_says_so_in_its_table():
    """Only the run knows a table's width: category 43 names the missing column instead of raising."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        deck = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
        deck.controls.end_time = 20.0
        deck.output.type_a = [m.TypeAComparison(category=10, column=500, high=1.0, low=-1.0),
                              m.TypeAComparison(category=10, column=1, high=1.0, low=-1.0)]
        deck.output.type_b = [m.TypeBComparison(10, 500, 10, 1)]
        result = mvma2d.simulate(deck)
    a = result.table(43)
    assert a["variable"].iloc[0].startswith("no column 500 in category 10")
    assert a["variable"].iloc[1] == result.table(10).columns[1]
    assert result.table(44)["first"].iloc[0].startswith("no column 500 in category 10")


def test_a_hic_interval_holding_one_step_gives_nan_not_an_error(free_fall):
    """Found by fuzzing output decks: a card 1003 interval between two steps raised from hic()."""
    r = copy.copy(free_fall)
    r.deck = copy.deepcopy(free_fall.deck)
    r.deck.output.hic_start, r.deck.output.hic_end = 59.0, 59.5
    hic = r.table(8).set_index("measure")
    for label in ("HIC", "HIC15", "HIC36"):
        assert math.isnan(hic.loc[f"head {label}", "value"])
    assert hic.loc["head severity index", "value"] > 0  # the other measures are the whole run's
