"""Issue 12: the TOML form (and a Deck built in Python) checked for shape before anything uses it.

Each case is one of the defects the issue lists; each must end in a located
error from ``check`` (``parse_deck``) and from ``simulate``, never a crash or
a run on nonsense.
"""

import copy
import tomllib

import pytest
import tomli_w

import mvma2d
from mvma2d.io.decks import parse_deck
from mvma2d.io.text import write_toml
from tests.conftest import DECKS


@pytest.fixture(scope="module")
def example_1():
    return mvma2d.load_deck(DECKS / "tutorial_example_1.dat")


@pytest.fixture(scope="module")
def plain(example_1):
    return tomllib.loads(write_toml(example_1))


def check(plain, change):
    """Errors of ``check`` on the TOML text of ``plain`` after ``change``, and that text's lines."""
    data = copy.deepcopy(plain)
    change(data)
    text = tomli_w.dumps(data)
    _, issues = parse_deck(text, "d.toml")
    return [i for i in issues if i.severity == "error"], text.splitlines()


def only_error(plain, change, key, says):
    errors, lines = check(plain, change)
    assert [(e.key, e.message) for e in errors] == [(key, says)]
    return errors[0], lines


def first(d, table):
    return next(iter(d[table].values()))


def test_a_table_whose_times_and_values_differ_in_length_is_refused(plain, example_1):
    """The kernel's table_value read past the end of the values: 1e-322 g at 200 ms."""
    error, lines = only_error(plain, lambda d: d["vehicle"]["horizontal"]["values"].pop(), "vehicle.horizontal",
                              "23 times but 22 values; a table needs one value per time")
    assert lines[error.line - 1] == "[vehicle.horizontal]"
    deck = copy.deepcopy(example_1)
    deck.vehicle.horizontal.values.pop()
    with pytest.raises(mvma2d.DeckError, match="vehicle.horizontal: error: 23 times but 22 values"):
        mvma2d.simulate(deck)


@pytest.mark.parametrize("key, count, expected", [("body.masses", 7, 8), ("joints", 3, 8),
                                                  ("initial.angles", 3, 9)])
def test_seven_masses_three_joints_or_three_initial_angles_are_refused(plain, example_1, key, count, expected):
    """They crashed simulate with a broadcast or index error."""
    def cut(d):
        table, _, name = key.rpartition(".")
        owner = d[table] if table else d
        owner[name] = owner[name][:count]
    error, lines = only_error(plain, cut, key, f"expected {expected} values, got {count}")
    assert lines[error.line - 1].startswith(("[[joints]]", key.rpartition(".")[2] + " ="))
    deck = copy.deepcopy(example_1)
    table, _, name = key.rpartition(".")
    owner = getattr(deck, table) if table else deck
    setattr(owner, name, getattr(owner, name)[:count])
    with pytest.raises(mvma2d.DeckError, match=f"{key}: error: expected {expected} values"):
        mvma2d.simulate(deck)


@pytest.mark.parametrize("point, got", [([0.0, 0.0, 3.0], "3 numbers"), ([0.0], "1 number")])
def test_a_ragged_curve_point_is_refused_by_check(plain, point, got):
    """It crashed check itself (numpy's inhomogeneous shape)."""
    error, lines = only_error(plain, lambda d: first(d, "curves")["points"].__setitem__(0, point),
                              "curves.CSTAT.points[0]", f"expected a (deflection, value) pair, got {got}")
    assert lines[error.line - 1].startswith("points =")


def test_an_unknown_material_family_is_refused_by_check(plain):
    """It crashed check with KeyError: 'foam'."""
    error, lines = only_error(plain, lambda d: first(d, "materials").__setitem__("family", "foam"),
                              "materials.CHESTMATL.family", "'foam': expected one of ellipse, region, webbing")
    assert lines[error.line - 1] == 'family = "foam"'


def test_a_segment_with_no_motion_is_refused_not_given_another_segments(plain):
    """``motion = []`` silently took the next segment's positions."""
    error, lines = only_error(
        plain, lambda d: d["regions"]["INSTRUMENT PANEL"]["segments"][0].__setitem__("motion", []),
        "regions.INSTRUMENT PANEL.segments[0].motion",
        "segment 'MID IP' has no position; a fixed segment needs one (card 411), a moving one a position per time")
    assert lines[error.line - 1].startswith("motion =")


@pytest.mark.parametrize("change, key, says", [
    (lambda d: first(d, "ratio_curves").pop(), "ratio_curves.CGR", "expected a G-ratio and an R-ratio curve, got 1"),
    (lambda d: first(d, "curves").__setitem__("points", []), "curves.CSTAT", "the static curve has no points and no polynomial"),
    (lambda d: first(d, "curves").__setitem__("polynomial", [1.0]), "curves.CSTAT",
     "the static curve has both points and a polynomial; give one of them"),
    (lambda d: first(d, "curves").__setitem__("role", "g_ratio"), "curves.CSTAT.role",
     "'g_ratio': expected static or spike here"),
    (lambda d: d.__setitem__("muscles", {"hipp": {"a1": 1.0}}), "muscles.hipp",
     "unknown muscle site; expected one of head_neck, neck_upper_torso, upper_spine, lower_spine, hip, knee, "
     "shoulder, elbow, shoulder_link, shoulder_excursion, neck_axial"),
    (lambda d: d["joints"][4].__setitem__("extension", d["joints"][4]["resistance"]), "joints[4].extension",
     "only the neck joints (0 and 1) have an extension set; the hip joint has one resistance"),
    (lambda d: d["shoulder"].__setitem__("periodic", [0.0] * 3), "shoulder.periodic", "expected 4 values, got 3"),
    (lambda d: d["body"]["masses"].__setitem__(2, float("inf")), "body.masses[2]", "inf: expected a finite number"),
    (lambda d: d["controls"].__setitem__("units", 1.5), "controls.units", "expected a whole number, got 1.5"),
])
def test_other_shapes_the_packer_relies_on(plain, change, key, says):
    only_error(plain, change, key, says)


def test_nan_in_an_acceleration_table_is_an_error_with_its_line(plain):
    """Non-finite numbers passed in tables, where ordinary fields were checked."""
    error, lines = only_error(plain, lambda d: d["vehicle"]["horizontal"]["values"].__setitem__(3, float("nan")),
                              "vehicle.horizontal.values[3]", "nan: expected a finite number")
    assert lines[error.line - 1].startswith("values = [")


def test_the_tutorial_decks_pass_the_structural_check():
    for name in ("tutorial_example_1.dat", "tutorial_example_2.dat"):
        deck = mvma2d.load_deck(DECKS / name)
        _, issues = parse_deck(write_toml(deck), "d.toml")
        assert [i for i in issues if i.severity == "error"] == []
