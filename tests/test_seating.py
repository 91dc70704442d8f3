"""Tests of the Module 7 seating procedure (mvma2d.positioning.seating).

Independent checks: the slide 7-11/7-12 numbers; Example 1's own initial posture
(card 301, card 303) through the model's kinematics (``core.linkage``) and contact
geometry (``core.contact.ellipse_line``); a hand-written chain of the linkage from
the card 201/202 lengths; the circle's centre-to-line distance; and the ellipse's
boundary sampled point by point.
"""

import copy
import math

import numpy as np
import pytest

import mvma2d
from mvma2d.core import contact as cc
from mvma2d.core import layout as L
from mvma2d.core import linkage as cl
from mvma2d.deck.model import Curve, Ellipse
from mvma2d.pack import linkage_parameters, pack
from mvma2d.positioning import (
    InteriorLine,
    ellipse_deflection,
    hip_position_for_deflection,
    interior_line,
    leg_angles_for_deflection,
    normal_share,
    series_deflection,
    torso_angles_tangent_to_seat_back,
    upper_torso_position,
    weights_to_balance,
)
from tests.conftest import DECKS

IN = 0.0254  # m per inch
G_IN = 32.174 * 12.0  # card 101 gravity [in/s^2]

#: Slide 7-12's curves: the seat cushion polynomial (equation 1) and the hip circle,
#: 10 lb at .5 in and 990 lb more per .5 in beyond (equation 3; the slide gives
#: nothing below .5 in, taken here as linear from zero).
SLIDE_CUSHION = Curve(polynomial=[88.45, -33.0, 9.36])
SLIDE_HIP_CIRCLE = [(0.0, 0.0), (0.5, 10.0), (1.0, 1000.0)]


@pytest.fixture(scope="module")
def deck():
    return mvma2d.load_deck(DECKS / "tutorial_example_1.dat")


@pytest.fixture(scope="module")
def model(deck):
    return pack(deck)


@pytest.fixture(scope="module")
def points(model):
    """Example 1's 17 linkage points at t = 0 [in] (vehicle = inertial frame at t = 0)."""
    pos = np.empty((cl.NP, 2))
    jac = np.zeros((cl.NP, 2, L.NQ))
    gam = np.empty((cl.NP, 2))
    cl.kinematics(model.linkage, model.q0, np.zeros(L.NQ), pos, jac, gam)
    return pos / IN


@pytest.fixture(scope="module")
def hip0(points):
    return tuple(points[cl.J_HIP])


# ---------------------------------------------------------------------------
# Independent oracles
# ---------------------------------------------------------------------------


def e(th_deg):
    t = math.radians(th_deg)
    return np.array([math.cos(t), -math.sin(t)])


def n(th_deg):
    t = math.radians(th_deg)
    return np.array([math.sin(t), math.cos(t)])


def chain(deck, hip, angles):
    """Centres of mass of the torso and leg links from the hip joint, by hand [in].

    From the card 201/202 meanings: torso links run from their proximal joint
    toward the head along e(th); the hip is the lower torso's length below the
    lower spine joint, the knee the thigh's length along the upper leg.
    """
    b = deck.body
    th2, th3, th4, th5, th6 = angles[1:6]
    hip = np.asarray(hip, dtype=float)
    lower_spine = hip + b.lower_torso_length * e(th4)
    upper_spine = lower_spine + b.middle_torso_length * e(th3)
    knee = hip + b.upper_leg_length * e(th5)
    return {
        L.UPPER_TORSO: upper_spine + (b.upper_torso_length - b.upper_torso_cm_to_lower_neck) * e(th2),
        L.MIDDLE_TORSO: upper_spine - b.upper_spine_to_middle_torso_cm * e(th3),
        L.LOWER_TORSO: lower_spine - b.lower_spine_to_lower_torso_cm * e(th4),
        L.UPPER_LEG: hip + b.hip_to_upper_leg_cm * e(th5),
        L.LOWER_LEG: knee + b.knee_to_lower_leg_cm * e(th6),
        "knee": knee,
    }


def ellipse_centre(deck, ellipse, hip, angles):
    """Ellipse centre [in]: body axes point from the centre of mass toward the feet."""
    body = ellipse.link - 1
    sign = -1.0 if body <= L.LOWER_TORSO else 1.0
    th = angles[body]
    return chain(deck, hip, angles)[body] + sign * (ellipse.x * e(th) + ellipse.z * n(th))


def core_deflection(deck, ellipse, line, hip, angles):
    """The model's deflection kernel (core.contact.ellipse_line) at a hand-placed ellipse [in]."""
    c = ellipse_centre(deck, ellipse, hip, angles)
    th = math.radians(angles[ellipse.link - 1])
    return cc.ellipse_line(c[0], c[1], th, ellipse.semi_axis_along, ellipse.semi_axis_across,
                           *line.a, *line.b, float(line.sigma))[0]


def sampled_deflection(deck, ellipse, line, hip, angles, count=200000):
    """Deflection from the boundary sampled point by point: max of n . (p - A) [in]."""
    c = ellipse_centre(deck, ellipse, hip, angles)
    th = angles[ellipse.link - 1]
    phi = np.linspace(0.0, 2.0 * math.pi, count, endpoint=False)
    p = c + np.outer(ellipse.semi_axis_along * np.cos(phi), e(th)) \
        + np.outer(ellipse.semi_axis_across * np.sin(phi), n(th))
    return float(np.max((p - np.asarray(line.a)) @ line.normal))


def circle_deflection(deck, segment, centre, radius):
    """Radius minus the centre's distance to a deck segment, for a centre on its contact side [in].

    The contact side straight from the deck: the side of the origin when the direction
    factor is +1, the other side when it is -1 (Module 5, slide 8; the vehicle starts
    at the inertial origin in Example 1).
    """
    seg = next(s for r in deck.regions.values() for s in r.segments if s.name == segment)
    p = seg.motion[0]
    a, d = np.array([p.xa, p.za]), np.array([p.xb - p.xa, p.zb - p.za])
    cross = lambda x: d[0] * (x[1] - a[1]) - d[1] * (x[0] - a[0])  # noqa: E731
    assert cross(np.asarray(centre)) * cross(np.zeros(2)) * seg.direction_factor > 0.0, "centre behind the line"
    return radius - abs(cross(np.asarray(centre))) / math.hypot(*d)


# ---------------------------------------------------------------------------
# 1. Weights
# ---------------------------------------------------------------------------


def test_seat_share_is_the_three_torso_links_plus_half_the_upper_legs(deck):
    m = deck.body.masses  # card 203 echo: .0254 .0951 .0052 .0982 .0932 .0518 .022 .0256
    torso = (m[1] + m[2] + m[3]) * G_IN
    w = weights_to_balance(deck)
    assert w.seat == pytest.approx(torso + 0.5 * m[4] * G_IN, rel=1e-12)
    assert w.floor == pytest.approx((m[5] + 0.5 * m[4]) * G_IN, rel=1e-12)
    # the evidence: slide 7-11's "torso weight 77 lb" is the three torso links (76.6 lb);
    # with head and neck (89.1 lb) or the arms as well (107.5 lb) it would not be
    assert round(torso) == 77
    assert round(torso + (m[0] + deck.body.neck_mass) * G_IN) == 89
    assert round(torso + (m[0] + deck.body.neck_mass + m[6] + m[7]) * G_IN) == 108   # 107.5 lb
    assert w.seat == pytest.approx(94.63, abs=0.005)
    assert w.floor == pytest.approx(37.99, abs=0.005)


def test_weights_are_in_the_deck_force_unit(deck):
    metric = copy.deepcopy(deck)
    metric.controls.units = 2        # masses now read as kg, gravity 0 as 9.80665 m/s^2
    metric.controls.gravity = 0.0
    m = metric.body.masses
    w = weights_to_balance(metric)
    assert w.seat == pytest.approx((m[1] + m[2] + m[3] + 0.5 * m[4]) * 9.80665, rel=1e-12)


def test_weights_reject_a_negative_mass(deck):
    bad = copy.deepcopy(deck)
    bad.body.masses[2] = -1.0
    with pytest.raises(ValueError, match="deck.body.masses"):
        weights_to_balance(bad)


# ---------------------------------------------------------------------------
# 2. Normal share and series deflection: slides 7-11 and 7-12
# ---------------------------------------------------------------------------


def test_normal_share_of_95_5_lb_on_a_16_degree_cushion_is_91_8_lb():
    # the slide rounds 95.5 cos 16 = 91.8005 to 91.8
    assert round(normal_share(95.5, 16.0), 1) == 91.8
    assert normal_share(95.5, -16.0) == normal_share(95.5, 16.0)
    line = InteriorLine((0.0, 0.0), (10.0, -10.0 * math.tan(math.radians(16.0))), 1)
    assert line.inclination == pytest.approx(16.0, abs=1e-12)
    assert normal_share(95.5, line) == pytest.approx(normal_share(95.5, 16.0), rel=1e-14)
    with pytest.raises(ValueError, match="weight"):
        normal_share(-1.0, 16.0)


def truncated(x, digits=3):
    return math.floor(x * 10**digits) / 10**digits


@pytest.mark.parametrize("force", [91.8, 95.5 * math.cos(math.radians(16.0))])
def test_slide_7_12_deflections(force):
    """delta_sc = 1.533, delta_H = .541, delta = 2.074 (slide 7-12).

    The exact roots of the slide's own equations are 1.53371 and .54131 (for 91.8
    lb; 1.53372 and .54131 for the unrounded 91.8005, a 4e-6 in difference). The
    cushion's 1.53371 is .71 of a unit in the last printed digit above 1.533, so
    the brief's tolerance of half a unit does not hold: the printed values are the
    exact roots *truncated* to three decimals, both of them, and the printed total
    is the sum of the truncated parts (the exact total 2.07503 would print 2.075).
    The test states exactly that, for the rounded and the unrounded force.
    """
    d = series_deflection(force, SLIDE_CUSHION, SLIDE_HIP_CIRCLE)
    cushion, hip = d.components
    # each root solves its own equation
    assert 88.45 * cushion - 33.0 * cushion**2 + 9.36 * cushion**3 == pytest.approx(force, abs=1e-9)
    assert 10.0 + (hip - 0.5) * 990.0 / 0.5 == pytest.approx(force, abs=1e-9)
    assert truncated(cushion) == 1.533
    assert truncated(hip) == 0.541
    assert round(truncated(cushion) + truncated(hip), 3) == 2.074
    assert d.total == pytest.approx(cushion + hip, abs=1e-15)
    assert 2.074 <= d.total < 2.074 + 0.002   # two truncations, each under one unit


def test_example_1_materials_at_the_printed_initial_force(deck):
    """Figure 13-22 at 0 ms: 174.4 lb with line deflection .87 and ellipse deflection .00."""
    d = series_deflection(174.4, "HIPMATL", "SEAT MATERIAL", deck=deck)
    hip, cushion = d.components
    assert cushion == pytest.approx(0.87, abs=1e-12)            # SMSTAT point (.87, 174.4)
    assert hip == pytest.approx(0.01 * 174.4 / 1125.0, abs=1e-12)  # CSTAT (0, 0) to (.01, 1125)
    assert round(hip, 2) == 0.0
    # a Material object reads the same as its name
    assert series_deflection(174.4, deck.materials["SEAT MATERIAL"], deck=deck).total == pytest.approx(0.87, abs=1e-12)


def test_series_takes_the_first_crossing_of_a_curve_that_rises_and_falls(deck):
    # CSTAT: 1125 lb at .01, 1460 at .05, 1350 at .3, 1260 at .4; 1300 lb is reached first
    # between .01 and .05 (and again between .3 and .4, and beyond 1.1)
    (d,), _ = series_deflection(1300.0, deck.curves["CSTAT"])
    assert d == pytest.approx(0.01 + 0.04 * (1300.0 - 1125.0) / (1460.0 - 1125.0), abs=1e-12)
    rising_falling = Curve(polynomial=[100.0, -10.0])   # peaks at 250 lb at 5 in
    assert series_deflection(200.0, rising_falling).components[0] == pytest.approx(5.0 - math.sqrt(5.0), abs=1e-12)
    with pytest.raises(ValueError, match="exceeds"):
        series_deflection(300.0, rising_falling)


def test_series_accepts_callables_rigid_elements_and_tables():
    d = series_deflection(50.0, lambda x: 100.0 * x, None, "", [(0.0, 0.0), (2.0, 100.0)])
    assert d.components == pytest.approx((0.5, 0.0, 0.0, 1.0), abs=1e-12)
    assert d.total == pytest.approx(1.5, abs=1e-12)
    assert series_deflection(0.0, SLIDE_CUSHION).total == 0.0


def test_series_material_breakdown_and_saturation(deck):
    d2 = copy.deepcopy(deck)
    d2.materials["SEAT MATERIAL"].breakdown_start = 1.0   # breaks down from 1 in, gone at 2 in
    d2.materials["SEAT MATERIAL"].breakdown_end = 2.0
    at_1 = 198.0 + (231.4 - 198.0) * (1.0 - 0.95) / (1.06 - 0.95)   # SMSTAT between .95 and 1.06
    with pytest.raises(ValueError, match="exceeds the largest force"):
        series_deflection(at_1 + 0.01, "SEAT MATERIAL", deck=d2)
    assert series_deflection(200.0, "SEAT MATERIAL", deck=d2).total == pytest.approx(
        0.95 + 0.05 * (200.0 - 198.0) / (at_1 - 198.0), abs=1e-12)
    d2.materials["SEAT MATERIAL"].breakdown_start = 0.0
    d2.materials["SEAT MATERIAL"].saturation_force = 500.0
    with pytest.raises(ValueError, match="exceeds"):
        series_deflection(600.0, "SEAT MATERIAL", deck=d2)


@pytest.mark.parametrize("force, curves, kwargs, match", [
    (9000.0, ("SEAT MATERIAL",), "deck", "exceeds the largest force the curve gives, 8000"),
    (-1.0, (SLIDE_CUSHION,), None, "force: expected a normal force >= 0"),
    (10.0, (), None, "at least one"),
    (10.0, ("SEAT MATERIAL",), None, "needs deck="),
    (10.0, ("NO SUCH",), "deck", "no material 'NO SUCH'"),
    (10.0, ([(0.0, 0.0), (0.0, 5.0)],), None, "strictly increasing"),
    (10.0, (42,), None, "expected a Curve"),
])
def test_series_errors_say_which_argument(deck, force, curves, kwargs, match):
    with pytest.raises(ValueError, match=match):
        series_deflection(force, *curves, **({"deck": deck} if kwargs else {}))


# ---------------------------------------------------------------------------
# Interior lines
# ---------------------------------------------------------------------------


def test_interior_lines_have_the_model_material_side(deck, model):
    sigma = model.contacts.segments[:, L.SG_SIGMA]
    for g, (region, name) in enumerate(model.contacts.segment_names):
        assert interior_line(deck, name, region=region).sigma == sigma[g], name
    assert interior_line(deck, "CUSHION LINE 1").normal[1] > 0.9     # material below the cushion
    assert interior_line(deck, "SEAT BACK").normal[0] < -0.9         # behind the seat back
    np.testing.assert_allclose(interior_line(deck, "FLOOR").normal, [0.0, 1.0], atol=1e-15)
    assert interior_line(deck, "CUSHION LINE 1").inclination == pytest.approx(21.55, abs=0.005)


def test_interior_line_side_follows_a_displaced_vehicle(deck):
    # the vehicle origin starts 5 in below the inertial origin: the inertial origin is at
    # vehicle z = -5, above the floor (z = -.88), so FLOOR's DF -1 now puts the material above
    moved = copy.deepcopy(deck)
    moved.vehicle.z0 = 5.0
    sigma = pack(moved).contacts.segments[:, L.SG_SIGMA]
    names = pack(moved).contacts.segment_names
    for g, (region, name) in enumerate(names):
        assert interior_line(moved, name, region=region).sigma == sigma[g], name
    assert interior_line(moved, "FLOOR").normal[1] == -1.0


def test_interior_line_errors(deck):
    with pytest.raises(ValueError, match="no segment named 'NOPE'"):
        interior_line(deck, "NOPE")
    with pytest.raises(ValueError, match="coincide"):
        InteriorLine((1.0, 2.0), (1.0, 2.0), 1)
    with pytest.raises(ValueError, match="direction_factor"):
        InteriorLine.from_direction_factor((0.0, 1.0), (1.0, 1.0), 0)


# ---------------------------------------------------------------------------
# Geometry against the model: Example 1's own posture
# ---------------------------------------------------------------------------


def test_upper_torso_position_reproduces_example_1_card_303(deck, model, hip0):
    angles = deck.initial.angles
    for given in (angles, angles[1:4]):
        x2, z2 = upper_torso_position(deck, hip0, given)
        assert x2 == pytest.approx(12.2, abs=1e-9)
        assert z2 == pytest.approx(-21.4, abs=1e-9)
    # SI with the linkage array: metres in, metres out
    x2, z2 = upper_torso_position(model.linkage, np.asarray(hip0) * IN, angles)
    assert (x2, z2) == pytest.approx((model.q0[L.X2], model.q0[L.Z2]), abs=1e-12)


def test_hand_chain_agrees_with_the_kinematics(deck, points, hip0):
    """The oracle used below is itself checked: its centres of mass are the model's."""
    c = chain(deck, hip0, deck.initial.angles)
    for body in (L.UPPER_TORSO, L.MIDDLE_TORSO, L.LOWER_TORSO, L.UPPER_LEG, L.LOWER_LEG):
        np.testing.assert_allclose(c[body], points[body], atol=1e-9)
    np.testing.assert_allclose(c["knee"], points[cl.J_KNEE], atol=1e-9)


@pytest.mark.parametrize("name", ["THORAX", "HIP", "THIGH", "KNEE", "SHANK", "HEEL", "TOE"])
def test_ellipse_deflection_is_the_model_deflection(deck, model, hip0, name):
    ellipse = deck.ellipses[name]
    body = ellipse.link - 1
    pos = np.empty((cl.NP, 2))
    jac = np.zeros((cl.NP, 2, L.NQ))
    gam = np.empty((cl.NP, 2))
    qd = np.zeros(L.NQ)
    cl.kinematics(model.linkage, model.q0, qd, pos, jac, gam)
    r, J, g = np.empty(2), np.empty((2, L.NQ)), np.empty(2)
    cl.point(body, body, ellipse.x * IN, ellipse.z * IN, model.q0, qd, pos, jac, gam, r, J, g)
    for line_name in ("CUSHION LINE 1", "SEAT BACK", "FLOOR"):
        line = interior_line(deck, line_name)
        expected = cc.ellipse_line(r[0] / IN, r[1] / IN, model.q0[L.TH1 + body], ellipse.semi_axis_along,
                                   ellipse.semi_axis_across, *line.a, *line.b, float(line.sigma))[0]
        assert ellipse_deflection(deck, name, line_name, hip0, deck.initial.angles) == pytest.approx(
            expected, abs=1e-9)


def test_hip_position_reproduces_example_1(deck, hip0):
    """Given Example 1's own deflections at t = 0, the hip comes back where card 303 puts it."""
    angles = deck.initial.angles
    hip = deck.ellipses["HIP"]
    cushion, back = interior_line(deck, "CUSHION LINE 1"), interior_line(deck, "SEAT BACK")
    d_cushion = core_deflection(deck, hip, cushion, hip0, angles)
    d_back = core_deflection(deck, hip, back, hip0, angles)
    assert d_cushion == pytest.approx(0.872, abs=5e-4)   # Figure 13-22: .87 at 0 ms
    assert d_back == pytest.approx(-0.004, abs=5e-4)     # the reconstructed seat back: .004 gap
    found = hip_position_for_deflection(deck, "HIP", angles, "CUSHION LINE 1", "SEAT BACK", d_cushion, d_back)
    assert found == pytest.approx(hip0, abs=1e-9)


def test_hip_circle_seated_with_the_slide_deflection_on_example_1_lines(deck):
    """Slide 7-12's 2.074 in into Example 1's CUSHION LINE 1, tangent to its SEAT BACK."""
    angles = deck.initial.angles
    hip = deck.ellipses["HIP"]   # a 4.5 in circle on the lower torso
    cushion, back = interior_line(deck, "CUSHION LINE 1"), interior_line(deck, "SEAT BACK")
    found = hip_position_for_deflection(deck, "HIP", angles, cushion, back, 2.074)
    centre = ellipse_centre(deck, hip, found, angles)
    assert circle_deflection(deck, "CUSHION LINE 1", centre, 4.5) == pytest.approx(2.074, abs=1e-9)
    assert circle_deflection(deck, "SEAT BACK", centre, 4.5) == pytest.approx(0.0, abs=1e-9)
    assert core_deflection(deck, hip, cushion, found, angles) == pytest.approx(2.074, abs=1e-9)
    assert core_deflection(deck, hip, back, found, angles) == pytest.approx(0.0, abs=1e-9)
    # sunk 2.074 - .872 = 1.20 in deeper than Example 1 along the cushion normal, as the
    # seat back's direction allows: the hip moves down and forward, along the seat back
    assert found[1] > -9.41 and found[0] > 18.81


def test_hip_position_for_an_elliptical_hip(deck):
    hip = Ellipse(material="", link=4, x=-0.5, z=0.3, semi_axis_along=5.0, semi_axis_across=3.5)
    angles = deck.initial.angles[1:4]   # the three torso angles
    full = deck.initial.angles
    cushion, back = interior_line(deck, "CUSHION LINE 1"), interior_line(deck, "SEAT BACK")
    found = hip_position_for_deflection(deck, hip, angles, cushion, back, 1.5, seat_back_deflection=0.25)
    assert core_deflection(deck, hip, cushion, found, full) == pytest.approx(1.5, abs=1e-9)
    assert core_deflection(deck, hip, back, found, full) == pytest.approx(0.25, abs=1e-9)
    assert sampled_deflection(deck, hip, cushion, found, full) == pytest.approx(1.5, abs=1e-6)
    assert sampled_deflection(deck, hip, back, found, full) == pytest.approx(0.25, abs=1e-6)


def test_end_to_end_example_1_weights_slide_curves_example_1_lines(deck):
    """Example 1's weights and lines with slide 7-12's curves (Example 1's own are not the slide's).

    Example 1's HIPMATL uses the stiff chest curve CSTAT (1125 lb at .01 in) and its
    SEAT MATERIAL the table SMSTAT (174.4 lb at .87 in), not the slide's hip circle and
    polynomial cushion; its cushion line rises 21.5 deg, not 16.
    """
    cushion = interior_line(deck, "CUSHION LINE 1")
    normal = normal_share(weights_to_balance(deck).seat, cushion)
    assert normal == pytest.approx(94.63 * math.cos(math.radians(21.55)), abs=0.01)
    d = series_deflection(normal, SLIDE_CUSHION, SLIDE_HIP_CIRCLE)
    angles = deck.initial.angles
    found = hip_position_for_deflection(deck, "HIP", angles, cushion, "SEAT BACK", d.total)
    hip = deck.ellipses["HIP"]
    assert core_deflection(deck, hip, cushion, found, angles) == pytest.approx(d.total, abs=1e-9)
    assert core_deflection(deck, hip, interior_line(deck, "SEAT BACK"), found, angles) == pytest.approx(
        0.0, abs=1e-9)
    # and Example 1's own materials carry the same force with far less deflection
    own = series_deflection(normal, "HIPMATL", "SEAT MATERIAL", deck=deck)
    assert own.total < 0.5 < d.total
    x2, z2 = upper_torso_position(deck, found, angles)
    centres = chain(deck, found, angles)
    np.testing.assert_allclose((x2, z2), centres[L.UPPER_TORSO], atol=1e-9)


def test_hip_position_errors(deck):
    flat = InteriorLine((0.0, 0.0), (10.0, 0.0), 1)
    flat2 = InteriorLine((0.0, -3.0), (10.0, -3.0), -1)
    with pytest.raises(ValueError, match="parallel"):
        hip_position_for_deflection(deck, "HIP", deck.initial.angles, flat, flat2, 1.0)
    with pytest.raises(ValueError, match="angles: expected"):
        hip_position_for_deflection(deck, "HIP", [1.0, 2.0], flat, "SEAT BACK", 1.0)
    with pytest.raises(ValueError, match="is on the head"):
        hip_position_for_deflection(deck, "HEAD", deck.initial.angles, flat, "SEAT BACK", 1.0)
    with pytest.raises(ValueError, match="is on the upper leg"):   # three angles cannot place a leg
        hip_position_for_deflection(deck, "THIGH", deck.initial.angles[1:4], flat, "SEAT BACK", 1.0)
    with pytest.raises(ValueError, match="model: expected a Deck"):
        hip_position_for_deflection("deck", "HIP", deck.initial.angles, flat, "SEAT BACK", 1.0)
    with pytest.raises(ValueError, match="needs a Deck"):
        hip_position_for_deflection(linkage_parameters(deck), deck.ellipses["HIP"], deck.initial.angles,
                                    "CUSHION LINE 1", "SEAT BACK", 1.0)


# ---------------------------------------------------------------------------
# Legs
# ---------------------------------------------------------------------------


def test_leg_angles_reproduce_example_1(deck, points, hip0):
    heel = deck.ellipses["HEEL"]
    floor = interior_line(deck, "FLOOR")
    d = core_deflection(deck, heel, floor, hip0, deck.initial.angles)
    assert d == pytest.approx(0.033, abs=5e-4)
    for condition in ({"upper_leg_angle": 19.5}, {"lower_leg_angle": -45.0},
                      {"knee_z": points[cl.J_KNEE][1]}):
        found = leg_angles_for_deflection(deck, hip0, "HEEL", "FLOOR", d, **condition)
        assert found == pytest.approx((19.5, -45.0), abs=1e-9), condition


def test_leg_angles_for_the_floor_share(deck, hip0):
    """The floor share (37.99 lb) on FLRMAT under the rigid HEEL: .095 in into the floor."""
    floor = interior_line(deck, "FLOOR")
    d = series_deflection(weights_to_balance(deck).floor, deck.ellipses["HEEL"].material, "FLRMAT", deck=deck)
    assert d.components == pytest.approx((0.0, 0.1 * 37.991059 / 40.0), abs=1e-6)
    heel = deck.ellipses["HEEL"]
    for condition in ({"upper_leg_angle": 15.0}, {"lower_leg_angle": -60.0}, {"knee_z": -14.0}):
        th5, th6 = leg_angles_for_deflection(deck, hip0, "HEEL", floor, d.total, **condition)
        angles = [0.0, 0.0, 0.0, 0.0, th5, th6, 0.0, 0.0, 0.0]
        centre = ellipse_centre(deck, heel, hip0, angles)
        assert centre[1] + 1.2 - (-0.88) == pytest.approx(d.total, abs=1e-9)   # the heel circle's bottom
        assert core_deflection(deck, heel, floor, hip0, angles) == pytest.approx(d.total, abs=1e-9)
        assert -90.0 < th6 < 0.0 and -30.0 < th5 < 45.0   # foot ahead of the knee, thigh forward
    assert leg_angles_for_deflection(deck, hip0, "HEEL", floor, d.total, upper_leg_angle=15.0)[0] == pytest.approx(15.0, abs=1e-12)
    th5, _ = leg_angles_for_deflection(deck, hip0, "HEEL", floor, d.total, knee_z=-14.0)
    assert chain(deck, hip0, [0, 0, 0, 0, th5, 0])["knee"][1] == pytest.approx(-14.0, abs=1e-9)


def test_leg_angles_for_an_off_axis_toe(deck, hip0):
    toe = deck.ellipses["TOE"]
    floor = interior_line(deck, "FLOOR")
    th5, th6 = leg_angles_for_deflection(deck, hip0, "TOE", floor, 0.1, upper_leg_angle=19.5)
    angles = [0.0, 0.0, 0.0, 0.0, th5, th6, 0.0, 0.0, 0.0]
    assert sampled_deflection(deck, toe, floor, hip0, angles) == pytest.approx(0.1, abs=1e-6)
    assert abs(th6 - (-45.0)) < 90.0   # the solution nearest the trial lower leg angle


def test_leg_angle_errors(deck, hip0):
    with pytest.raises(ValueError, match="exactly one extra condition"):
        leg_angles_for_deflection(deck, hip0, "HEEL", "FLOOR", 0.1)
    with pytest.raises(ValueError, match="exactly one extra condition"):
        leg_angles_for_deflection(deck, hip0, "HEEL", "FLOOR", 0.1, upper_leg_angle=10.0, knee_z=-12.0)
    with pytest.raises(ValueError, match="knee_z: .* out of reach"):
        leg_angles_for_deflection(deck, hip0, "HEEL", "FLOOR", 0.1, knee_z=-40.0)
    with pytest.raises(ValueError, match="deflection: no lower leg angle"):
        leg_angles_for_deflection(deck, hip0, "HEEL", "FLOOR", 30.0, upper_leg_angle=19.5)
    with pytest.raises(ValueError, match="is on the lower torso"):
        leg_angles_for_deflection(deck, hip0, "HIP", "FLOOR", 0.1, upper_leg_angle=19.5)


# ---------------------------------------------------------------------------
# Torso
# ---------------------------------------------------------------------------


def test_torso_angles_reproduce_example_1(deck, hip0):
    thorax = deck.ellipses["THORAX"]
    back = interior_line(deck, "SEAT BACK")
    d = core_deflection(deck, thorax, back, hip0, deck.initial.angles)
    assert d == pytest.approx(-0.004, abs=5e-4)
    for joint in ("upper_spine", "lower_spine", "hip"):
        found = torso_angles_tangent_to_seat_back(deck, hip0, "THORAX", "SEAT BACK", deck.initial.angles,
                                                  rotate_about=joint, deflection=d)
        assert found == pytest.approx((97.5, 115.5, 149.5), abs=1e-9), joint


@pytest.mark.parametrize("joint, kept", [
    ("upper_spine", lambda a: (a[1], a[2])),            # middle and lower torso stay
    ("lower_spine", lambda a: (a[0] - a[1], a[2])),     # upper spine angle and lower torso stay
    ("hip", lambda a: (a[0] - a[1], a[1] - a[2])),      # both spine angles stay
])
def test_torso_made_tangent_to_the_seat_back(deck, joint, kept):
    trial = (90.0, 110.0, 149.5)     # an upright trial torso, clear of the seat back
    hip = hip_position_for_deflection(deck, "HIP", trial, "CUSHION LINE 1", "SEAT BACK", 2.074)
    found = torso_angles_tangent_to_seat_back(deck, hip, "THORAX", "SEAT BACK", trial, rotate_about=joint)
    assert kept(found) == pytest.approx(kept(trial), abs=1e-9)
    angles = [0.0, *found, 0.0, 0.0, 0.0, 0.0, 0.0]
    thorax, back = deck.ellipses["THORAX"], interior_line(deck, "SEAT BACK")
    assert core_deflection(deck, thorax, back, hip, angles) == pytest.approx(0.0, abs=1e-9)
    assert sampled_deflection(deck, thorax, back, hip, angles) == pytest.approx(0.0, abs=1e-6)
    assert found[0] > trial[0]       # the torso leans back onto the seat back
    if joint != "hip":               # the hip circle stays where it was placed
        assert core_deflection(deck, deck.ellipses["HIP"], back, hip, angles) == pytest.approx(0.0, abs=1e-9)


def test_torso_angle_errors(deck, hip0):
    with pytest.raises(ValueError, match="rotate_about"):
        torso_angles_tangent_to_seat_back(deck, hip0, "THORAX", "SEAT BACK", deck.initial.angles,
                                          rotate_about="knee")
    with pytest.raises(ValueError, match="is on the lower torso"):
        torso_angles_tangent_to_seat_back(deck, hip0, "HIP", "SEAT BACK", deck.initial.angles)
    with pytest.raises(ValueError, match="deflection: no turn about the lower spine"):
        torso_angles_tangent_to_seat_back(deck, hip0, "THORAX", "SEAT BACK", deck.initial.angles,
                                          deflection=40.0)
