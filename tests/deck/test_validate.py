"""Semantic checks: hand-made decks against hand calculations of the tutorial's rules."""

import copy

import pytest

import mvma2d
from mvma2d.deck import model as m
from mvma2d.deck.validate import curve_value, validate
from tests.conftest import DECKS


@pytest.fixture(scope="module")
def example_1():
    return mvma2d.load_deck(DECKS / "tutorial_example_1.dat")


def linear_material_deck(base, g, r, stiffness=100.0):
    """Example 1 with a constant-stiffness material of constant G and R on the HIP."""
    d = copy.deepcopy(base)
    d.curves["LIN"] = m.Curve("ellipse", "static", [[0.0, 0.0], [10.0, 10 * stiffness]])
    d.ratio_curves["LINGR"] = [m.Curve("ellipse", "g_ratio", polynomial=[g]),
                               m.Curve("ellipse", "r_ratio", polynomial=[r])]
    d.materials["LINMAT"] = m.Material("ellipse", breakdown_start=100.0, breakdown_end=101.0,
                                       force_epsilon=5.0, static_curve="LIN", ratio_curve="LINGR")
    d.ellipses["HIP"].material = "LINMAT"
    return d


def warnings_for(deck, name):
    return [i for i in validate(deck) if i.severity == "warning" and repr(name) in i.message]


@pytest.mark.parametrize("g, r, compatible", [(0.3, 0.69, True), (0.3, 0.71, False), (0.0, 1.0, True),
                                              (0.9, 0.05, True), (0.9, 0.15, False)])
def test_slide_6_2_11_constant_stiffness_needs_r_at_most_1_minus_g(example_1, g, r, compatible):
    """For a linear loading curve C/A_L = 1 - G exactly, so R <= 1 - G (Figure 6-29)."""
    found = warnings_for(linear_material_deck(example_1, g, r), "LINMAT")
    assert (not found) == compatible, found


def test_slide_6_2_10_condition_on_a_tabular_curve(example_1):
    """CHESTMATL by hand: linear to 1125 lb at .01 in, then 1460 lb at .05 in; G = .1.

    At d = .05: A_L = 1125*.01/2 + (1125 + 1460)/2 * .04 = 57.325 in-lb,
    C = (.05 - .005) * 1460 / 2 = 32.85, so R must be <= .5730; the R table gives
    .64 - .14 * .04/.29 = .6207 there: incompatible, and already so at smaller d.
    """
    mat = example_1.materials["CHESTMATL"]
    load = example_1.curves[mat.static_curve]
    assert curve_value(load, 0.05) == 1460.0
    r = curve_value(example_1.ratio_curves[mat.ratio_curve][1], 0.05)
    assert r == pytest.approx(0.64 - 0.14 * 0.04 / 0.29)
    area = 1125 * 0.01 / 2 + (1125 + 1460) / 2 * 0.04
    assert r > (0.05 - 0.1 * 0.05) * 1460 / 2 / area
    (w,) = warnings_for(example_1, "CHESTMATL")
    assert "incompatible" in w.message and w.card == 222 and w.field == 9


def test_module_5_penetration_limit_advice(example_1):
    """30 mph = 528 in/s and dt = 1 ms: P.L. >= .528 in (slide 5-9)."""
    d = copy.deepcopy(example_1)
    d.regions["INSTRUMENT PANEL"].segments[0].penetration_limit = 0.3
    (w,) = warnings_for(d, "MID IP")
    assert "max(delta0, 0.528)" in w.message and w.card == 410 and w.field == 4
    d.regions["INSTRUMENT PANEL"].segments[0].penetration_limit = 0.53
    assert warnings_for(d, "MID IP") == []


def test_belt_cards_without_the_belt_switch_warn():
    d = mvma2d.load_deck(DECKS / "tutorial_example_2.dat")
    d.controls.belt_system = 0
    assert any("no belt forces" in i.message for i in validate(d))


def test_tutorial_decks_have_no_errors():
    for name in ("tutorial_example_1.dat", "tutorial_example_2.dat"):
        d = mvma2d.load_deck(DECKS / name)
        assert [i for i in validate(d) if i.severity == "error"] == []


def test_segment_connection_warning(example_1):
    d = copy.deepcopy(example_1)
    d.regions["INSTRUMENT PANEL"].segments[1].motion[0].xa += 1.0
    assert any("starts 1 from the end" in i.message for i in validate(d))


def _errors(deck):
    return [str(i) for i in validate(deck) if i.severity == "error"]


@pytest.mark.parametrize("name", ["integration_step", "end_time", "output_step"])
def test_a_time_control_that_is_not_a_number_is_an_error_not_a_crash(example_1, name):
    """Issue 12: integration_step = nan in a TOML deck crashed check itself."""
    deck = copy.deepcopy(example_1)
    setattr(deck.controls, name, float("nan"))
    errors = _errors(deck)
    assert errors == [f"controls.{name}: error: nan: expected a finite number"]


def test_a_run_of_too_many_steps_is_refused_with_its_memory(example_1):
    """Issue 12: an end time of 1e9 ms asked for gigabytes of records before anything was said."""
    deck = copy.deepcopy(example_1)
    deck.controls.end_time = 1e9
    errors = _errors(deck)
    assert any("card 101, field 6" in e and "1e+09 steps, more than the 2,000,000 a run may take" in e
               and "GiB" in e for e in errors), errors
    with pytest.raises(mvma2d.DeckError, match="more than the 2,000,000"):
        mvma2d.simulate(deck)


@pytest.mark.parametrize("name, field", [("output_step", 8), ("plot_step", 9)])
def test_an_output_step_of_more_steps_than_any_run_is_refused(example_1, name, field):
    """Found by the fuzz test: output_step = 3.19e252 passed as a whole multiple of the step and
    overflowed the kernel's integer. A step merely longer than the run is a warning."""
    deck = copy.deepcopy(example_1)
    setattr(deck.controls, name, 3.1946063969680777e+252)
    assert _errors(deck) == [f"card 101, field {field}: error: {name.replace('_', ' ')} 3.19461e+252 ms is "
                             "3.19e+252 integration steps, more than the 2,000,000 a run may take"]
    with pytest.raises(mvma2d.DeckError, match="more than the 2,000,000"):
        mvma2d.simulate(deck)
    setattr(deck.controls, name, 300.0)
    assert _errors(deck) == []
    assert any(f"{name.replace('_', ' ')} 300 ms is longer than the run (200 ms): only the start" in i.message
               for i in validate(deck) if i.severity == "warning")


@pytest.mark.parametrize("change, says", [
    (lambda o: setattr(o, "femur_sensor_position", 30.0), "femur sensor 30 from the hip lies beyond the knee"),
    (lambda o: setattr(o, "femur_sensor_mass", 1.0), "femur sensor mass 1 exceeds the upper legs' mass"),
    (lambda o: (setattr(o, "hic_start", 80.0), setattr(o, "hic_end", 40.0)), "HIC interval 80-40 ms: the end"),
    (lambda o: setattr(o, "hic_start", 300.0), "starts at 300 ms, after the run ends"),
    (lambda o: (setattr(o, "hic_start", 59.0), setattr(o, "hic_end", 59.5)),
     "HIC interval 59-59.5 ms is shorter than the integration step 1 ms"),
    (lambda o: setattr(o, "hic_end", float("nan")), "output.hic_end: error: nan: expected a finite number"),
    (lambda o: o.categories.append(99), "category 99: expected 0 to 50"),
    (lambda o: o.type_a.append(m.TypeAComparison(category=99, column=1)), "card 1300, field 1: error: category 99"),
    (lambda o: o.type_a.append(m.TypeAComparison(category=8, column=1)), "needs a time-history category"),
    (lambda o: o.type_b.append(m.TypeBComparison(1, 1, 10, 0)), "card 1401, field 4: error: column 0"),
])
def test_output_cards_are_checked_against_the_deck_before_a_run(example_1, change, says):
    """Issue 12: a femur sensor beyond the upper leg, a reversed HIC interval, a test card naming
    category 99 crashed mid-write, after the simulation."""
    deck = copy.deepcopy(example_1)
    change(deck.output)
    errors = _errors(deck)
    assert any(says in e for e in errors), errors
