"""Issue 12: an occupant that starts inside the interior is told so, by check and by simulate."""

import copy
import math
import warnings

import numpy as np
import pytest

import mvma2d
from mvma2d.cli import main
from mvma2d.pack import initial_deflections, pack, vehicle_at
from mvma2d.simulate import start_issues
from tests.conftest import DECKS


@pytest.fixture(scope="module")
def example_1():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)  # its G- and R-ratio notes
        return mvma2d.load_deck(DECKS / "tutorial_example_1.dat")


def hip_in_cushion(deck):
    """Initial deflection of the HIP in CUSHION LINE 1 [in], from the packed model."""
    model = pack(deck)
    c = model.contacts
    v0 = vehicle_at(model.vehicle, model.time, np.array([model.time.start]))[0]
    d0 = initial_deflections(c, model.q0, model.linkage, v0, model.time.start) / 0.0254
    e = list(deck.ellipses).index("HIP")
    g = c.segment_names.index(("SEAT CUSHION", "CUSHION LINE 1"))
    (k,) = np.flatnonzero((c.pairs[:, 0] == e) & (c.pairs[:, 1] == g))
    return d0[k]


def lowered(deck, inches):
    d = copy.deepcopy(deck)
    d.initial.z2 += inches  # z points down: the whole occupant moves down, angles unchanged
    return d


def test_the_tutorial_examples_start_without_interpenetration():
    for name in ("tutorial_example_1.dat", "tutorial_example_2.dat"):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", mvma2d.DeckWarning)
            assert start_issues(mvma2d.load_deck(DECKS / name)) == []


def test_a_hip_5_in_below_the_cushion_surface_is_warned_about(example_1, tmp_path, capsys):
    """The hip starts beyond the cushion's penetration limit (0.9 in, card 410): Module 5 takes the
    contact as false and the hip would fall through the seat, which used to run with no warning."""
    deck = lowered(example_1, 5.0)
    seg = example_1.regions["SEAT CUSHION"].segments[0].motion[0]
    # a translated ellipse goes deeper into a line by the translation's component along the normal
    normal_z = abs(seg.xb - seg.xa) / math.hypot(seg.xb - seg.xa, seg.zb - seg.za)
    depth = hip_in_cushion(example_1) + 5.0 * normal_z
    assert hip_in_cushion(deck) == pytest.approx(depth, abs=1e-9)
    says = (f"ellipse 'HIP' starts {depth:.3g} in deep in segment 'CUSHION LINE 1' of 'SEAT CUSHION', beyond its "
            "penetration limit 0.9 in (card 410 field 4): the contact is taken as false")
    assert any(says in i.message and i.severity == "warning" for i in start_issues(deck))

    path = tmp_path / "low.toml"
    mvma2d.save_deck(deck, path)
    assert main(["check", str(path)]) == 0  # a warning, not an error: the user may mean it
    assert says in capsys.readouterr().out

    deck.controls.end_time = 2.0
    with pytest.warns(mvma2d.DeckWarning, match="'HIP' starts .* beyond its penetration limit"):
        mvma2d.simulate(deck)


def test_a_start_deeper_than_the_materials_reach_is_warned_about(example_1):
    """With the limit raised, 10 in down takes the hip past both static curves' last points
    (HIPMATL 4.25 in + SEAT MATERIAL 5 in, cards 225 and 405)."""
    deck = lowered(example_1, 10.0)
    for seg in deck.regions["SEAT CUSHION"].segments:
        seg.penetration_limit = 50.0
    depth = hip_in_cushion(deck)
    assert depth > 9.25
    says = (f"ellipse 'HIP' starts {depth:.3g} in deep in segment 'CUSHION LINE 1' of 'SEAT CUSHION', deeper than "
            "its materials reach (9.25 in: HIPMATL and SEAT MATERIAL)")
    assert any(says in i.message for i in start_issues(deck))
