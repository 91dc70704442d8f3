"""Category 40: femur and tibia loads, checked against a free fall and against the rest of the body."""

import copy

import numpy as np
import pytest

import mvma2d
from mvma2d.core import layout as L
from mvma2d.core import linkage as cl
from mvma2d.results.legs import leg_loads
from mvma2d.results.occupant import RunView, applied_forces_on
from tests.conftest import DECKS


@pytest.fixture(scope="module")
def example_1():
    return mvma2d.simulate(mvma2d.load_deck(DECKS / "tutorial_example_1.dat"))


def with_sensor(result, position, mass):
    """The same result read with another card 1003 sensor (deck units: in, lb-s^2/in)."""
    r = copy.copy(result)
    r.deck = copy.deepcopy(result.deck)
    r.deck.output.femur_sensor_position, r.deck.output.femur_sensor_mass = position, mass
    return r


def test_example_1_card_1003_gives_category_40(example_1):
    t = example_1.table(40)
    assert list(t.columns[1:6]) == ["femur axial acceleration [g]", "femur shear acceleration [g]",
                                    "femur axial load [lb]", "femur shear load [lb]", "femur resultant load [lb]"]
    # the knee bar pushes the knees back toward the hips: the femurs go into compression
    assert t["femur axial load [lb]"].max() > 500.0
    assert t["femur axial load [lb]"].max() > -t["femur axial load [lb]"].min()


def test_category_40_needs_card_1003(example_1):
    assert 40 not in with_sensor(example_1, 0.0, 0.0).categories
    with pytest.raises(ValueError, match="card 1003 field 4"):
        with_sensor(example_1, 20.0, 0.0).table(40)     # beyond the 15 in upper leg


def test_free_fall_loads_nothing():
    """Everything falls at g with no contact: every section force is zero, the parts read 1 g."""
    r = with_sensor(mvma2d.simulate(mvma2d.load_deck(DECKS / "free_fall.dat")), 11.55, 0.025)
    loads = leg_loads(r)
    weight = r.gravity * sum(RunView(r, 40, False).linkage[L.P_MASS:L.P_MASS + L.NB])
    for part in ("femur", "tibia"):
        assert np.abs(loads[f"{part} force"]).max() < 1e-9 * weight
        np.testing.assert_allclose(loads[f"{part} acceleration"], [[0.0, r.gravity]] * len(r.time), atol=1e-9)


def test_femur_sensor_carries_the_knee_bar_force(example_1):
    """Between the tibia cut and the 11.55 in sensor lie only the KNEE ellipse's contacts.

    With no piece mass, the femur load less the tibia load is the force on the KNEE ellipse
    (it is 7 in beyond the upper leg's centre of mass; the THIGH ellipse's contacts stay near
    mid-thigh, short of the sensor), read here straight from the contact record.
    """
    r = with_sensor(example_1, 11.55, 0.0)
    loads = leg_loads(r)
    c = RunView(r, 40, False).model.contacts
    knee = list(r.deck.ellipses).index("KNEE")
    record = np.nan_to_num(r.histories["contacts"][:, :, [L.CO_FX, L.CO_FZ]])
    on_knee = sum(record[:, k] for k, (e, _) in enumerate(c.pairs) if e == knee)
    assert not any(knee in pair for pair in c.body_pairs)
    assert np.abs(on_knee).max() > 1000.0          # the knee bar pushes hard
    np.testing.assert_allclose(loads["tibia force"] - loads["femur force"], on_knee, rtol=0,
                               atol=1e-9 * np.abs(on_knee).max())


def test_hip_load_balances_the_rest_of_the_body(example_1):
    """Cut at the hip with the whole upper leg: the force on the leg is minus the force on the rest.

    The rest (head, neck masses, torso, arms) is an independent free body: its m (a - g) less its
    contact forces and the head applied force is what the legs push on it. The femur formula lumps
    the piece at mid-femur, so the difference m (a_mid - a_cm) is put back. Tolerance: round-off
    on forces of thousands of newtons.
    """
    r = with_sensor(example_1, 0.0, 0.0)
    run = RunView(r, 40, False)
    p = run.linkage
    upper_leg_mass = p[L.P_MASS + L.UPPER_LEG]
    r.deck.output.femur_sensor_mass = upper_leg_mass / mvma2d.deck.units.to_si("mass", r.deck.controls.units)
    loads = leg_loads(r)
    pos, _, acc = run.points
    correction = upper_leg_mass * (loads["femur acceleration"] - acc[:, cl.CM_UPPER_LEG])
    on_leg = loads["femur force"] - correction

    masses = np.zeros(cl.NP)
    cl.point_masses(p, masses)
    rest = [cl.CM_HEAD, cl.CM_UPPER_TORSO, cl.CM_MIDDLE_TORSO, cl.CM_LOWER_TORSO, cl.CM_UPPER_ARM,
            cl.CM_LOWER_ARM, cl.J_UPPER_NECK, cl.J_LOWER_NECK]
    gravity = np.array([0.0, r.gravity])
    on_rest = sum(masses[k] * (acc[:, k] - gravity) for k in rest)
    for body in (L.HEAD, L.UPPER_TORSO, L.MIDDLE_TORSO, L.LOWER_TORSO, L.UPPER_ARM, L.LOWER_ARM):
        on_rest = on_rest - applied_forces_on(run, body)
    scale = np.abs(on_leg).max()
    assert scale > 1000.0           # the seat and knee bar load the body: a real test
    np.testing.assert_allclose(on_leg, -on_rest, rtol=0, atol=1e-9 * scale)
