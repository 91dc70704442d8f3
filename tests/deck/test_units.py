"""Unit factors against hand values; pack gives the same SI motion from either unit system."""

import copy
import math

import numpy as np
import pytest

import mvma2d
from mvma2d.deck import units
from mvma2d.pack import gravity_si, pack
from mvma2d.simulate import step_times, vehicle_history
from tests.conftest import DECKS


@pytest.mark.parametrize("kind, english, metric", [
    ("length", 0.0254, 0.01),
    ("force", 4.4482216152605, 1.0),
    ("mass", 4.4482216152605 / 0.0254, 1.0),          # 1 lb-s^2/in = 175.127 kg
    ("inertia", 4.4482216152605 * 0.0254, 1e-4),      # lb-s^2-in, kg-cm^2
    ("torque", 4.4482216152605 * 0.0254, 0.01),
    ("torsional_stiffness_1", 4.4482216152605 * 0.0254 * 180 / math.pi, 0.01 * 180 / math.pi),
    ("vehicle_velocity", 0.3048, 1.0),
    ("time", 1e-3, 1e-3),
])
def test_factors_to_si(kind, english, metric):
    assert units.to_si(kind, units.ENGLISH) == pytest.approx(english, rel=1e-15)
    assert units.to_si(kind, units.METRIC) == pytest.approx(metric, rel=1e-15)


def test_hybrid_ii_weight_from_card_203():
    """Reference README fact 3: the masses sum to 163.5 lb at g = 386.09 in/s^2."""
    deck = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
    total = sum(deck.body.masses) + deck.body.neck_mass
    assert total == pytest.approx(0.4235, abs=1e-4)
    weight_lb = total * units.to_si("mass", 1) * gravity_si(deck) / units.to_si("force", 1)
    assert weight_lb == pytest.approx(163.5, abs=0.1)


def test_metric_deck_gives_the_same_si_motion():
    english = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
    metric = copy.deepcopy(english)
    metric.controls.units = 2
    metric.controls.output_units = 0                     # tables in the input system
    metric.controls.gravity = 32.174 * 0.3048            # m/s^2
    metric.vehicle.vx0 = 44 * 0.3048                     # m/s
    metric.vehicle.horizontal_units = 2                  # cm/s^2 instead of g
    g_cm = 32.174 * 30.48
    metric.vehicle.horizontal.values = [a * g_cm for a in english.vehicle.horizontal.values]
    a, b = pack(english).vehicle, pack(metric).vehicle
    np.testing.assert_allclose(a.x_accel, b.x_accel, rtol=1e-14)
    assert a.vx0 == pytest.approx(b.vx0, rel=1e-15)
    ma, mb = pack(english), pack(metric)
    times = step_times(ma)
    va, vb = vehicle_history(ma, times), vehicle_history(mb, times)
    np.testing.assert_allclose(va, vb, rtol=1e-12, atol=1e-15)
    assert vb[0, 1] / (1 / 3.6) == pytest.approx(48.28032, rel=1e-6)   # 44 ft/s in km/h
