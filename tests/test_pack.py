"""pack: the vehicle-relative input (cards 301-304, 601) as inertial SI initial state."""

import copy
import math

import numpy as np
import pytest

import mvma2d
from mvma2d.core import layout as L
from tests.conftest import DECKS


@pytest.fixture(scope="module")
def pitched():
    deck = mvma2d.load_deck(DECKS / "free_fall.dat")
    d = copy.deepcopy(deck)
    d.vehicle.pitch0 = 12.0            # deg, nose up
    d.vehicle.pitch_rate0 = 3.0        # rad/s
    d.vehicle.vx0 = 44.0               # ft/s
    d.vehicle.x0, d.vehicle.z0 = 10.0, -5.0
    d.controls.end_time = 5.0
    return d, mvma2d.simulate(d)


def test_occupant_at_rest_in_a_pitching_vehicle_starts_with_no_relative_motion(pitched):
    deck, result = pitched
    angles = result.table(10).iloc[0]
    np.testing.assert_allclose(angles.to_numpy()[1:], deck.initial.angles, atol=1e-9)
    assert (result.table(11).iloc[0].to_numpy()[1:] == pytest.approx(0.0, abs=1e-9))
    velocities = result.table(14).iloc[0].to_numpy()[1:]
    assert velocities == pytest.approx(0.0, abs=1e-9)


def test_inertial_state_is_the_vehicle_frame_rotated_and_moving(pitched):
    from mvma2d.pack import pack

    deck, _ = pitched
    m = pack(deck)
    th = math.radians(12.0)
    x, z = 12.2 * 0.0254, -21.4 * 0.0254
    x0, z0 = 10.0 * 0.0254, -5.0 * 0.0254
    # r = r_O + x e(th) + z n(th), e = (cos, -sin), n = (sin, cos)
    assert m.q0[L.X2] == pytest.approx(x0 + x * math.cos(th) + z * math.sin(th), rel=1e-15)
    assert m.q0[L.Z2] == pytest.approx(z0 - x * math.sin(th) + z * math.cos(th), rel=1e-15)
    # velocity: v_O + w (-x n + z e); the angles carry the pitch and its rate
    w = 3.0
    assert m.qd0[L.X2] == pytest.approx(44 * 0.3048 + w * (-x * math.sin(th) + z * math.cos(th)), rel=1e-14)
    assert m.qd0[L.Z2] == pytest.approx(w * (-x * math.cos(th) - z * math.sin(th)), rel=1e-14)
    assert m.q0[L.TH2] == pytest.approx(math.radians(97.5) + th, rel=1e-15)
    assert m.qd0[L.TH2] == w


def test_remembered_tangent_masses_are_the_computed_ones_for_each_variant():
    """A pack remembers the tangent masses of its last inputs: a variant that changes an ellipse gets
    its own, equal to a fresh computation, and the base deck gets its first values back bit for bit."""
    from mvma2d.pack import contacts, pack
    from mvma2d.sweeps import with_field

    deck = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
    first = pack(deck).contacts.ellipses[:, L.CE_TANGENT_MASS].copy()
    bigger = with_field(deck, "ellipses.HIP.semi_axis_along", 6.0)
    model = pack(bigger)
    e = model.contacts.ellipse_names.index("HIP")
    fresh = contacts.tangent_masses(model.contacts.ellipses, model.q0, model.linkage)
    np.testing.assert_array_equal(model.contacts.ellipses[:, L.CE_TANGENT_MASS], fresh)
    assert fresh[e] != first[e]
    np.testing.assert_array_equal(pack(deck).contacts.ellipses[:, L.CE_TANGENT_MASS], first)
