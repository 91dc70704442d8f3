"""Time-zero residuals (slide 7-8) and the equilibrium solver, on Example 1 and a free fall."""

import copy
import warnings

import numpy as np
import pytest

import mvma2d
from mvma2d.positioning import (
    COORDINATES,
    get_coordinate,
    residuals,
    set_coordinate,
    solve_equilibrium,
)
from tests.conftest import DECKS


@pytest.fixture(scope="module")
def deck():
    warnings.simplefilter("ignore", mvma2d.DeckWarning)
    return mvma2d.load_deck(DECKS / "tutorial_example_1.dat")


@pytest.fixture(scope="module")
def solved(deck):
    return solve_equilibrium(deck, settle_time=0.3)


def test_residuals_are_the_simulation_at_time_zero(deck):
    """The residuals read the same equations simulate integrates: its first recorded row.

    Example 1's pulse starts from zero acceleration, so the deck's own vehicle and a still one
    agree at t = 0 (to round-off); the loaded contacts are category 4's at 0 ms.
    """
    r = residuals(deck, vehicle="deck")
    result = mvma2d.simulate(deck)
    np.testing.assert_allclose(r.qdd, result.histories["qdd"][0], rtol=1e-12, atol=1e-9)
    still = residuals(deck)
    np.testing.assert_allclose(still.qdd, r.qdd, rtol=1e-9, atol=1e-6)
    t4 = result.table(4)
    at_zero = t4[t4["time [ms]"] == 0.0]
    assert r.upward_force == pytest.approx(208.5, abs=0.1)      # README: 208.5 lb (printed 207.1)
    assert r.weight == pytest.approx(163.5, abs=0.05)           # decks/README: the nine masses, 163.5 lb
    loaded = at_zero[at_zero["normal force [lb]"] > 0]
    np.testing.assert_allclose(sorted(r.contacts["normal force [lb]"]), sorted(loaded["normal force [lb]"]),
                               rtol=1e-12)
    assert r.largest_angular_acceleration[0] == "lower_torso"


def test_free_fall_reads_one_g_everywhere_and_no_support():
    r = residuals(mvma2d.load_deck(DECKS / "free_fall.dat"))
    masses = r.point_masses > 0
    np.testing.assert_allclose(r.point_accelerations[masses], [[0.0, 1.0]] * masses.sum(), atol=1e-12)
    assert r.upward_force == 0.0 and len(r.contacts) == 0


def test_coordinates_by_name(deck):
    d = copy.deepcopy(deck)
    for name in COORDINATES:
        set_coordinate(d, name, get_coordinate(deck, name) + 1.0)
        assert get_coordinate(d, name) == get_coordinate(deck, name) + 1.0
    assert d.initial.angles[3] == deck.initial.angles[3] + 1.0          # lower torso, card 301 field 4
    with pytest.raises(KeyError, match="no coordinate 'hip'"):
        get_coordinate(deck, "hip")


def test_solve_equilibrium_balances_example_1(deck, solved):
    """Issue 6: the largest time-zero link angular acceleration falls at least tenfold and the
    upward force comes within 2 % of the weight the contacts can carry at time zero.

    That weight excludes the head and upper neck mass (11.2 lb): the neck spring is unloaded at
    its initial length by definition, so they fall along the neck whatever the posture
    (``Residuals.head_on_neck``); against the whole 163.5 lb the balance reaches -7.5 %.
    """
    before, after = solved.before, solved.after
    assert abs(after.largest_angular_acceleration[1]) * 10 <= abs(before.largest_angular_acceleration[1])
    assert after.upward_force == pytest.approx(after.supported_weight, rel=0.02)
    assert before.upward_force / before.supported_weight - 1 > 0.3       # it started 37 % over
    assert np.hypot(*after.hip_acceleration) < 0.05 and np.hypot(*after.upper_torso_acceleration) < 0.05


def test_solve_equilibrium_moves_only_the_free_coordinates(deck, solved):
    assert deck.initial.x2 == 12.2                                       # the input is untouched
    for name in COORDINATES:
        if name not in solved.free:
            assert get_coordinate(solved.deck, name) == get_coordinate(deck, name)
    for name, (a, b) in solved.changes.items():
        assert get_coordinate(deck, name) == a and get_coordinate(solved.deck, name) == b
        assert abs(b - a) <= (20.0 if name not in ("X2", "Z2", "shoulder_x", "shoulder_z") else 4.0)
    # the returned deck, evaluated afresh, gives the residuals reported as 'after'
    np.testing.assert_allclose(residuals(solved.deck).qdd, solved.after.qdd, rtol=1e-9, atol=1e-9)
    assert list(solved.report().columns) == ["measure", "before", "after", "unit"]


def test_a_frozen_list_is_refused(deck):
    with pytest.raises(KeyError, match="cannot free 'pelvis'"):
        solve_equilibrium(deck, free=["pelvis"])
    with pytest.raises(ValueError, match="free names no coordinate"):
        solve_equilibrium(deck, free=[])


def test_follow_natural_angles_keeps_the_joints_relaxed(deck):
    """Example 1 starts at its natural angles (reference README fact 2): following them, the
    lower spine and hip natural angles move by the lower torso's turn (lower spine psi = th3 - th4,
    hip psi = th4 - th5), and the returned deck carries them."""
    e = solve_equilibrium(deck, free=["X2", "Z2", "lower_torso"], follow_natural_angles=True)
    moved = e.changes["lower_torso"][1] - e.changes["lower_torso"][0]
    assert e.deck.joints[3].natural_angle == pytest.approx(deck.joints[3].natural_angle - moved)
    assert e.deck.joints[4].natural_angle == pytest.approx(deck.joints[4].natural_angle + moved)
    assert e.deck.joints[2].natural_angle == deck.joints[2].natural_angle
    fresh = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
    assert [j.natural_angle for j in deck.joints] == [j.natural_angle for j in fresh.joints]   # input untouched


def test_the_solved_deck_saves_as_cards_exactly(solved, tmp_path):
    """Coordinates are rounded to what an 8-column field holds, so the card deck keeps them."""
    path = mvma2d.save_deck(solved.deck, tmp_path / "seated.dat")
    again = mvma2d.load_deck(path)
    for name in solved.free:
        assert get_coordinate(again, name) == get_coordinate(solved.deck, name)
