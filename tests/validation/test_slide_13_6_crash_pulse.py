"""Slide 13-6: "an impact velocity of 30 mph, a delta-V of 32.8 mph, 33.9 g's peak acceleration,
and a stopping distance (or "crush") of 21.8 inches".

The narration rounds to one decimal, so each value is checked to +-0.05 of it.
"""

import pytest

import mvma2d
from mvma2d.results.vehicle import crash_pulse
from tests.conftest import DECKS

SLIDE_13_6 = {"impact velocity": 30.0, "delta-V": 32.8, "peak acceleration": -33.9, "crush": 21.8}


@pytest.fixture(scope="module")
def pulse():
    return crash_pulse(mvma2d.simulate(mvma2d.load_deck(DECKS / "tutorial_example_1.dat")))


@pytest.mark.parametrize("quantity", list(SLIDE_13_6))
def test_slide_13_6_example_1_pulse(pulse, quantity):
    assert pulse[quantity] == pytest.approx(SLIDE_13_6[quantity], abs=0.05)


def test_slide_13_6_peak_is_the_7_ms_table_point(pulse):
    assert pulse["peak time"] == 7.0
    assert (pulse["velocity unit"], pulse["length unit"]) == ("mph", "in")
