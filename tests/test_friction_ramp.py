"""Joint friction ramps: widened where the step cannot integrate them, kept where it can."""

import copy
import math
import warnings

import numpy as np
import pytest

import mvma2d
from mvma2d.core import layout as L
from mvma2d.pack import pack
from tests.conftest import DECKS, without_contacts


@pytest.fixture(scope="module")
def example_1():
    return mvma2d.load_deck(DECKS / "tutorial_example_1.dat")


def test_example_1_ramps_are_widened_and_said_once(example_1):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", mvma2d.DeckWarning)
        mvma2d.simulate(example_1)
    said = [str(w.message) for w in caught if "joint friction ramps" in str(w.message)]
    assert len(said) == 1 and "joint 3 (upper spine, card 207 field 6) 1 ->" in said[0]


def test_widened_ramp_keeps_the_step_stable(example_1):
    """RK4 on a damper of rate lambda is stable for lambda dt < 2.79; each ramp gets <= 0.5."""
    m = pack(example_1)
    thresholds = m.forces.joints[:, L.J_THRESHOLD]
    assert np.all(thresholds >= math.radians(1.0))
    assert thresholds[2] > math.radians(500)   # the spine, on the light middle torso
    # and the free fall of Example 1's occupant (without the interior) stays a free fall:
    # no friction chatter
    r = mvma2d.simulate(without_contacts(copy.deepcopy(example_1)))
    mu = r.histories["mu"]
    np.testing.assert_allclose(mu[:, [1, 3, 5]], r.gravity, rtol=0, atol=1e-6)


def test_a_small_enough_step_keeps_the_given_ramp(example_1):
    d = copy.deepcopy(example_1)
    d.controls.integration_step = 0.001   # ms
    d.controls.end_time = 0.01
    d.controls.output_step = 0.001
    m = pack(d)
    knee = m.forces.joints[5, L.J_THRESHOLD]
    assert knee == pytest.approx(math.radians(1.0))   # 204 in-lb on the legs' inertia: stable at 1 us


def test_contact_effective_masses_lie_between_the_free_body_and_the_whole_occupant(example_1):
    """Coupling a body to the rest of the linkage only adds inertia (M grows, J M^-1 J' shrinks), so an
    ellipse point's least effective mass is at least its body's alone, 1 / (1/m + r^2/I) with r the
    point's largest distance from the centre of mass, and at most the occupant's total mass."""
    m = pack(example_1)
    c = m.contacts
    masses = m.linkage[L.P_MASS:L.P_MASS + L.NB]
    inertias = m.linkage[L.P_INERTIA:L.P_INERTIA + L.NB]
    total = masses.sum() + m.linkage[L.P_NECK_MASS]
    for e in range(len(c.ellipse_names)):
        b = int(c.ellipses[e, L.CE_BODY])
        reach = math.hypot(abs(c.ellipses[e, L.CE_XI]) + c.ellipses[e, L.CE_ALONG],
                           abs(c.ellipses[e, L.CE_ZETA]) + c.ellipses[e, L.CE_ACROSS])
        free = 1.0 / (1.0 / masses[b] + reach ** 2 / inertias[b])
        assert free <= c.ellipses[e, L.CE_TANGENT_MASS] <= total


def test_widened_contact_ramps_are_said_once_with_the_pair(example_1):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", mvma2d.DeckWarning)
        mvma2d.simulate(example_1)
    said = [str(w.message) for w in caught if "contact friction ramps" in str(w.message)]
    assert len(said) == 1 and "HEEL on FLOOR / FLOOR 10 ->" in said[0] and "card 102 field 7" in said[0]
    # at a quarter of the step the ramps it needs are a quarter as wide
    d = copy.deepcopy(example_1)
    d.controls.integration_step = 0.25
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", mvma2d.DeckWarning)
        mvma2d.simulate(d)
    quarter = [str(w.message) for w in caught if "contact friction ramps" in str(w.message)]
    widest = float(said[0].split("HEEL on FLOOR / FLOOR 10 -> ")[1].split()[0])
    narrower = float(quarter[0].split("HEEL on FLOOR / FLOOR 10 -> ")[1].split()[0])
    assert narrower < 0.5 * widest
