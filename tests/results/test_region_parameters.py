"""Category 2: the penetration limit each segment ran with, and where it came from."""

import copy
import math
import warnings

import pytest

import mvma2d
from tests.conftest import DECKS


def test_with_no_vehicle_motion_category_2_says_there_is_no_limit_not_inf():
    """Issue 12: a vehicle at rest showed an infinite penetration limit for the blank-limit segments."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        deck = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
        deck.vehicle.vx0 = 0.0
        deck.controls.end_time = 2.0
        table = mvma2d.simulate(deck).table(2).set_index("segment")
    limit = table["penetration limit [in]"]
    assert not limit.isin([math.inf]).any()
    # MID IP and LOWER IP leave card 410 field 4 blank and start clear of the occupant: Module 5's
    # max(delta0, v dt) is 0, which would reject every contact, so there is none
    for name in ("MID IP", "LOWER IP"):
        assert math.isnan(limit[name])
        assert table.loc[name, "penetration limit from"] == "none: no initial deflection, vehicle at rest"
    assert limit["CUSHION LINE 1"] == 0.9 and table.loc["CUSHION LINE 1", "penetration limit from"] == "card 410"


def test_a_blank_limit_with_the_vehicle_moving_is_module_5s_advice():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        deck = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
        deck.controls.end_time = 2.0
        table = mvma2d.simulate(copy.deepcopy(deck)).table(2).set_index("segment")
    # v dt = 44 ft/s x 12 in/ft x 1 ms (the IP starts clear, delta0 = 0)
    assert table.loc["MID IP", "penetration limit [in]"] == pytest.approx(44 * 12 * 1e-3, rel=1e-12)
    assert table.loc["MID IP", "penetration limit from"] == "max(delta0, v dt)"
