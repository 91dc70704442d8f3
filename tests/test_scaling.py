"""Scaling of the body data set by mass ratio (Module 2, Figure 2-18, slide 2-20)."""

import copy
import math
import types
import typing
import warnings
from dataclasses import dataclass, field, fields, is_dataclass

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import mvma2d
from mvma2d.deck import model as m
from mvma2d.deck import units
from mvma2d.deck.serialize import to_plain
from mvma2d.scaling import (
    CURVES,
    LINEAL_MUSCLE_SITES,
    OCCUPANT_PARTS,
    exponent,
    scale_occupant,
)
from tests.conftest import DECKS

C = 2.0 ** (1 / 3)  # length factor at r = 2


@pytest.fixture(scope="module")
def example1():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        return mvma2d.load_deck(DECKS / "tutorial_example_1.dat")


@pytest.fixture
def deck(example1):
    return copy.deepcopy(example1)


def leaves(obj, path=""):
    """(path, number) of every number in a dataclass tree."""
    plain = to_plain(obj)

    def walk(x, p):
        if isinstance(x, dict):
            for k, v in x.items():
                yield from walk(v, f"{p}.{k}")
        elif isinstance(x, list):
            for i, v in enumerate(x):
                yield from walk(v, f"{p}[{i}]")
        elif isinstance(x, (int, float)) and not isinstance(x, bool):
            yield p, x
    return dict(walk(plain, path))


def test_ratio_of_one_changes_nothing(deck):
    scaled = scale_occupant(deck, 1.0, positions=True)
    assert scaled is not deck
    for f in fields(deck):
        assert getattr(scaled, f.name) == getattr(deck, f.name), f.name
    same, before = leaves(scaled), leaves(deck)
    assert same == before  # exactly, number by number, and of the same types
    assert {k: type(v) for k, v in same.items()} == {k: type(v) for k, v in before.items()}


@settings(max_examples=25, deadline=None)
@given(a=st.floats(0.05, 20.0), b=st.floats(0.05, 20.0))
def test_two_scalings_compose(example1, a, b):
    twice = leaves(scale_occupant(scale_occupant(example1, a, positions=True), b, positions=True))
    once = leaves(scale_occupant(example1, a * b, positions=True))
    assert twice.keys() == once.keys()
    for key, value in once.items():
        assert math.isclose(twice[key], value, rel_tol=1e-12, abs_tol=0.0), key


def test_example_1_at_twice_the_mass_by_hand(deck):
    s = scale_occupant(deck, 2.0)
    # length, mass, inertia
    assert s.body.upper_torso_length == pytest.approx(13.44 * C, rel=1e-14)
    assert s.body.hip_to_upper_leg_cm == pytest.approx(8.2 * C, rel=1e-14)
    assert s.body.masses[1] == pytest.approx(0.0951 * 2, rel=1e-14)
    assert s.body.neck_mass == pytest.approx(0.007 * 2, rel=1e-14)
    assert s.body.moments_of_inertia[1] == pytest.approx(1.97 * 2 ** (5 / 3), rel=1e-14)
    # torsional joint springs (card 207: K1 72, K2 15; elastic .66) times r, angles kept
    upper_spine = s.joints[2].resistance
    assert (upper_spine.stop_linear, upper_spine.stop_quadratic, upper_spine.elastic) == \
        pytest.approx((144.0, 30.0, 1.32), rel=1e-14)
    assert upper_spine.friction_torque == pytest.approx(2000.0, rel=1e-14)  # a torque
    assert (upper_spine.upper_stop, upper_spine.lower_stop, upper_spine.r_ratio) == (-8.0, -25.5, 0.35)
    assert s.joints[2].natural_angle == deck.joints[2].natural_angle
    # neck axial element (card 213): K^(n) as r^((2-n)/3), C as r^(2/3)
    neck = s.neck_elongation
    assert neck.linear == pytest.approx(751.0 * C, rel=1e-14)
    assert neck.cubic == pytest.approx(757.0 / C, rel=1e-14)
    assert neck.damping == pytest.approx(1.98 * C**2, rel=1e-14)
    assert s.shoulder.quadratic == deck.shoulder.quadratic == 230.0       # K^(2): r^0
    assert s.shoulder.sinus_radius == pytest.approx(2.0 * C, rel=1e-14)
    # a body ellipse: position and semi-axes are lengths
    thorax = s.ellipses["THORAX"]
    assert (thorax.x, thorax.z, thorax.semi_axis_along, thorax.semi_axis_across) == \
        pytest.approx((-0.5 * C, -0.68 * C, 5.52 * C, 4.44 * C), rel=1e-14)
    assert (thorax.link, thorax.friction_class, thorax.material) == (2, 1, "CHESTMATL")
    # a body material and its tabular loading curve: deflection as length, force as force
    chest = s.materials["CHESTMATL"]
    assert chest.breakdown_start == pytest.approx(100.0 * C, rel=1e-14)
    assert chest.force_epsilon == pytest.approx(5.0 * C**2, rel=1e-14)
    cstat = s.curves["CSTAT"].points
    assert cstat[1] == pytest.approx([0.01 * C, 1125.0 * C**2], rel=1e-14)
    assert cstat[-1] == pytest.approx([4.25 * C, 12600.0 * C**2], rel=1e-14)
    # its G-ratio (a constant) stays, its R-ratio table keeps its ratios
    g, r = s.ratio_curves["CGR"]
    assert g.polynomial == [0.1]
    assert r.points[1] == pytest.approx([0.01 * C, 0.64], rel=1e-14)


def test_polynomial_loading_curve_coefficients_scale_as_k_n(deck):
    deck.curves["CSTAT"] = m.Curve("ellipse", "static", polynomial=[1000.0, 50.0, 4.0])
    deck.ratio_curves["CGR"][1] = m.Curve("ellipse", "r_ratio", polynomial=[0.9, -0.2, 0.03])
    s = scale_occupant(deck, 2.0)
    a1, a2, a3 = s.curves["CSTAT"].polynomial
    assert a1 == pytest.approx(1000.0 * 2 ** (1 / 3), rel=1e-14)   # n = 1
    assert a2 == pytest.approx(50.0, rel=1e-14)                    # n = 2
    assert a3 == pytest.approx(4.0 * 2 ** (-1 / 3), rel=1e-14)     # n = 3
    c0, c1, c2 = s.ratio_curves["CGR"][1].polynomial
    assert (c0, c1, c2) == pytest.approx((0.9, -0.2 / C, 0.03 / C**2), rel=1e-14)


def test_torsional_damping_and_friction_threshold_follow_time_as_r_to_one_third(deck):
    deck.joints[4].resistance.viscous = 0.5
    s = scale_occupant(deck, 2.0)
    assert s.joints[4].resistance.viscous == pytest.approx(0.5 * 2 ** (4 / 3), rel=1e-14)
    assert s.joints[4].resistance.friction_threshold == pytest.approx(1.0 / C, rel=1e-14)


def test_muscles_scale_by_their_units_at_torque_and_lineal_sites(deck):
    activity = m.Table([0.0, 50.0, 170.0], [0.0, 0.0, 100.0])
    deck.muscles["knee"] = m.Muscle(10.0, 0.2, 0.003, copy.deepcopy(activity))
    deck.muscles["neck_axial"] = m.Muscle(10.0, 0.2, 0.003, copy.deepcopy(activity))
    s = scale_occupant(deck, 2.0)
    knee, neck = s.muscles["knee"], s.muscles["neck_axial"]
    assert (knee.a1, knee.a2, knee.a3) == pytest.approx((20.0, 0.2, 0.003 * C), rel=1e-14)
    assert knee.activity.values == pytest.approx([0.0, 0.0, 200.0], rel=1e-14)   # a torque
    assert (neck.a1, neck.a2, neck.a3) == pytest.approx((10.0 * C, 0.2 / C, 0.003), rel=1e-14)
    assert neck.activity.values == pytest.approx([0.0, 0.0, 100.0 * C**2], rel=1e-14)  # a force
    # the tables run on the crash clock, which is not scaled
    assert knee.activity.times == neck.activity.times == activity.times
    assert "neck_axial" in LINEAL_MUSCLE_SITES and "knee" not in LINEAL_MUSCLE_SITES


def test_interior_vehicle_and_controls_are_unchanged(deck):
    s = scale_occupant(deck, 2.0, positions=True)
    for name in ("controls", "regions", "friction", "interactions", "vehicle", "output",
                 "belt_anchors", "three_belt", "advanced_belt", "airbag", "steering",
                 "head_force", "reserved", "titles"):
        assert getattr(s, name) == getattr(deck, name), name
    for name, mat in deck.materials.items():
        if mat.family == "region":
            assert s.materials[name] == mat
            for curve in (mat.static_curve, mat.spike_curve):
                assert s.curves[curve] == deck.curves[curve]
            assert s.ratio_curves[mat.ratio_curve] == deck.ratio_curves[mat.ratio_curve]
    assert s.regions["INSTRUMENT PANEL"].segments[0].motion[0].xa == 44.9


def test_curve_shared_with_an_interior_material_is_refused(deck):
    deck.materials["IPMAT"].static_curve = "CSTAT"
    with pytest.raises(ValueError, match="'CSTAT'.*'IPMAT'"):
        scale_occupant(deck, 2.0)
    deck.materials["IPMAT"].static_curve = "IPSTAT"
    deck.materials["KBMAT"].ratio_curve = "CGR"   # the R-ratio table changes with deflection
    with pytest.raises(ValueError, match="'CGR'.*'KBMAT'"):
        scale_occupant(deck, 2.0)
    deck.materials["KBMAT"].ratio_curve = "KBGR"
    # the zero spike curve IZERO is shared too, but scaling leaves it as it is
    assert scale_occupant(deck, 2.0).curves["IZERO"] == deck.curves["IZERO"]


def test_input_deck_is_not_modified(deck):
    before = copy.deepcopy(deck)
    scaled = scale_occupant(deck, 0.5, positions=True)
    assert deck == before
    scaled.body.masses[0] = -1.0
    scaled.curves["CSTAT"].points[1][1] = -1.0
    assert deck == before  # a deep copy: nothing shared


def test_initial_positions_scale_only_in_the_occupant_frame_and_only_when_asked(deck):
    deck.initial.shoulder_x = 0.4
    assert scale_occupant(deck, 2.0).initial == deck.initial
    init = scale_occupant(deck, 2.0, positions=True).initial
    assert init.neck_length == pytest.approx(3.28 * C, rel=1e-14)
    assert init.shoulder_x == pytest.approx(0.4 * C, rel=1e-14)
    assert (init.x2, init.z2, init.angles) == (12.2, -21.4, deck.initial.angles)


def test_natural_frequencies_scale_as_r_to_minus_one_third(deck):
    def frequencies(d):
        si = units.to_si
        sys_ = d.controls.units
        x, f = d.curves[d.materials["CHESTMATL"].static_curve].points[1]
        chest = math.sqrt(f / x * si("stiffness_1", sys_) / (d.body.masses[1] * si("mass", sys_)))
        neck = math.sqrt(d.neck_elongation.linear * si("stiffness_1", sys_)
                         / (d.body.neck_mass * si("mass", sys_)))
        spine = math.sqrt(d.joints[2].resistance.stop_linear * si("torsional_stiffness_1", sys_)
                          / (d.body.moments_of_inertia[2] * si("inertia", sys_)))
        return chest, neck, spine

    for r in (0.3, 2.0, 7.5):
        for w1, w2 in zip(frequencies(scale_occupant(deck, r)), frequencies(deck)):
            assert w1 / w2 == pytest.approx(r ** (-1 / 3), rel=1e-12)


@pytest.mark.parametrize("bad", [0.0, -1.0, math.nan, math.inf, -math.inf])
def test_ratio_not_finite_and_positive_raises_value_error(deck, bad):
    with pytest.raises(ValueError, match="mass_ratio"):
        scale_occupant(deck, bad)


def test_non_number_ratio_raises_type_error(deck):
    with pytest.raises(TypeError, match="mass_ratio"):
        scale_occupant(deck, "2")


def _element(tp):
    """The dataclass inside a field's type (through Optional, list and dict), or None."""
    while True:
        origin = typing.get_origin(tp)
        if origin in (typing.Union, types.UnionType):
            tp = next(a for a in typing.get_args(tp) if a is not type(None))
        elif origin in (list, dict):
            tp = typing.get_args(tp)[-1]
        else:
            return tp if is_dataclass(tp) else None


def _kinds(cls, path, owner="none"):
    """(path, kind) of every leaf field of a dataclass type; a Table's values take its owner's kind."""
    hints = typing.get_type_hints(cls)
    for f in fields(cls):
        inner = _element(hints[f.name])
        where = f"{path}.{f.name}"
        if inner is None:
            kind = owner if (cls is m.Table and f.name == "values") else f.metadata["kind"]
            yield where, kind
        else:
            yield from _kinds(inner, where, f.metadata["kind"])


def test_every_kind_in_the_body_data_has_a_scaling_law():
    hints = typing.get_type_hints(m.Deck)
    parts = (*OCCUPANT_PARTS, "materials", "initial")
    seen = set()
    for part in parts:
        for where, kind in _kinds(_element(hints[part]), part):
            seen.add(kind)
            for lineal in (False, True):  # muscle kinds resolve by site; the others ignore it
                try:
                    exponent(kind, lineal=lineal)
                except LookupError as exc:
                    pytest.fail(f"{where}: {exc}")
    for where, kind in _kinds(m.Curve, "curves"):
        assert kind in CURVES or exponent(kind) == 0, where
    assert {"length", "mass", "inertia", "muscle_activity", "time"} <= seen


def test_unknown_kind_raises_a_clear_error(deck):
    with pytest.raises(LookupError, match="'furlongs'.*EXPONENTS"):
        exponent("furlongs")

    @dataclass
    class Strange:
        reach: float = field(default=1.0, metadata={"kind": "furlongs", "doc": ""})

    deck.body = Strange()
    with pytest.raises(LookupError, match=r"body\.reach.*'furlongs'"):
        scale_occupant(deck, 2.0)


def test_scaled_deck_round_trips_through_toml_and_cards(deck, tmp_path):
    scaled = scale_occupant(deck, 2.0)
    path = mvma2d.save_deck(scaled, tmp_path / "scaled.toml")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        assert mvma2d.load_deck(path) == scaled
    # r = 8 scales by powers of two, so every number still fits its 8 columns exactly
    eight = scale_occupant(deck, 8.0, positions=True)
    path = mvma2d.save_deck(eight, tmp_path / "scaled8.dat")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        assert mvma2d.load_deck(path) == eight


def test_scaled_deck_simulates_for_5_ms(deck):
    scaled = scale_occupant(deck, 0.7, positions=True)
    scaled.controls.end_time = 5.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        result = mvma2d.simulate(scaled)
    table = result.table(1)
    assert len(table) >= 2 and table.notna().all().all()
