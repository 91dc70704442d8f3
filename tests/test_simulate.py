"""simulate's contract when a run cannot go on: say when, what and why; keep what was computed."""

import copy

import numpy as np
import pytest

import mvma2d
from tests.conftest import DECKS


@pytest.fixture(scope="module")
def free_fall():
    return mvma2d.load_deck(DECKS / "free_fall.dat")


def test_a_runaway_stops_with_time_quantity_and_cause(free_fall):
    d = copy.deepcopy(free_fall)
    d.initial.angles[5] += 30.0          # knee well away from its natural angle ...
    d.joints[5].resistance.elastic = 1e9  # ... on an absurdly stiff spring (in-lb/deg)
    with pytest.raises(mvma2d.SimulationError) as exc:
        mvma2d.simulate(d)
    err = exc.value
    assert "run away" in str(err) and "smaller integration step" in err.cause
    assert err.quantity == "lower leg angle rate"   # the coordinate furthest beyond its limit
    assert 0 <= err.time_ms < 200
    result = err.result
    assert not result.completed and "run away" in result.message
    for name in ("q", "qd", "qdd", "elements", "mu"):  # what was computed, and only that
        assert len(result.histories[name]) >= 1 and np.isfinite(result.histories[name]).all(), name
    assert result.step_time[-1] * 1e3 <= err.time_ms


def test_the_execution_time_limit_stops_the_run(free_fall):
    d = copy.deepcopy(free_fall)
    d.controls.integration_step = 0.01   # 20000 steps: several chunks
    d.controls.execution_time_limit = 1e-9
    with pytest.raises(mvma2d.SimulationError) as exc:
        mvma2d.simulate(d)
    err = exc.value
    assert "execution time limit" in str(err)
    assert 0 < err.time_ms < 200
    assert np.isfinite(err.result.histories["q"]).all()


def test_progress_is_reported(free_fall):
    seen = []
    d = copy.deepcopy(free_fall)
    d.controls.integration_step = 0.1
    mvma2d.simulate(d, progress=seen.append)
    assert seen == sorted(seen) and seen[-1] == 1.0 and len(seen) >= 4


def test_a_singular_mass_matrix_is_reported(free_fall):
    d = copy.deepcopy(free_fall)
    d.controls.matrix_error_bound = 0.999999   # demands a near-diagonal mass matrix
    with pytest.raises(mvma2d.SimulationError) as exc:
        mvma2d.simulate(d)
    assert "singular" in str(exc.value) and exc.value.time_ms == 0.0
    assert len(exc.value.result.histories["q"]) == 0   # nothing was computed, and nothing is pretended


def test_incompatible_unloading_met_in_the_run_is_warned_about_by_interaction():
    """Module 6-2 slide 9: "A warning is printed" when R is ignored for an incompatible G."""
    import warnings

    deck = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
    deck.controls.end_time = 100.0
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", mvma2d.DeckWarning)
        mvma2d.simulate(deck)
    said = [str(w.message) for w in caught if "ignored R" in str(w.message)]
    assert len(said) == 1 and "HIPMATL (HIP on SEAT CUSHION / CUSHION LINE 1)" in said[0]


def _deck_warnings(deck):
    import warnings

    import mvma2d

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = mvma2d.simulate(deck)
    return result, [str(w.message) for w in caught if issubclass(w.category, mvma2d.DeckWarning)]


def test_example_2_runs_its_belts_and_the_advanced_system_runs_too():
    import mvma2d
    from mvma2d.deck.model import AdvancedBeltSystem
    from tests.conftest import DECKS

    deck = mvma2d.load_deck(DECKS / "tutorial_example_2.dat")
    deck.controls.end_time = 10.0
    result, said = _deck_warnings(deck)
    assert not any("does not simulate" in m for m in said)
    assert result.model.belts.active == [0, 1, 2]
    deck.controls.belt_system = 1                    # the lap belt alone
    assert _deck_warnings(deck)[0].model.belts.active == [0]
    deck.controls.belt_system = 3
    deck.advanced_belt = AdvancedBeltSystem()
    result, said = _deck_warnings(deck)   # an advanced system of no segments: nothing to simulate
    assert not any("does not simulate" in m for m in said)
    assert result.model.belts.active == []


def test_a_belt_shorter_than_its_in_plane_length_is_a_deck_error():
    """SPEC BLT-G4a: the unstretched length less the slack must cover the in-plane distance at the
    start (the rest is the constant out-of-plane part)."""
    import pytest

    import mvma2d
    from tests.conftest import DECKS

    deck = mvma2d.load_deck(DECKS / "tutorial_example_2.dat")
    deck.three_belt.upper_length = 14.0              # in-plane 15.04 in at the start
    with pytest.raises(mvma2d.DeckError) as info:
        mvma2d.simulate(deck)
    (issue,) = info.value.issues
    assert (issue.card, issue.field) == (701, 3)
    assert str(issue).count("upper torso belt") == 1 and "15.04 in" in str(issue) and "14 in" in str(issue)


def test_a_belt_without_length_is_a_deck_error():
    import pytest

    import mvma2d
    from tests.conftest import DECKS

    deck = mvma2d.load_deck(DECKS / "tutorial_example_2.dat")
    deck.three_belt.lower_length = 0.0
    with pytest.raises(mvma2d.DeckError, match="lower torso belt: its unstretched length") as info:
        mvma2d.simulate(deck)
    assert [(i.card, i.field) for i in info.value.issues] == [(702, 5)]


def test_a_run_that_stops_at_its_first_step_still_tabulates_what_it_can():
    """A fuzzed deck found it: a run stopped before its first step was recorded has no rows, and
    category 2 (the regions at the start time) read the first row of the record; it is the deck's."""
    import pytest

    import mvma2d
    from tests.conftest import DECKS

    deck = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
    deck.initial.angular_velocities[0] = 1.0e7      # deg/s: beyond the runaway limit at once
    with pytest.raises(mvma2d.SimulationError) as info:
        _deck_warnings(deck)
    result = info.value.result
    assert len(result.time) == 0
    regions = result.table(2)
    assert len(regions) == 11 and regions["penetration limit [in]"].notna().any()   # Example 1's 11 segments
    for n in result.categories:
        result.table(n)
