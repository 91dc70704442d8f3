"""Figure 13-33: Example 2's upper torso belt, read from the reference CSV.

Three kinds of check (SPEC 6.6):

A. Exact, from the deck's geometry at time zero: the pretensions (negative slacks on cards
   701, 702 over each webbing's first slope), the heading of the line from anchor A3 to the
   attachment (which proves the attachment is measured from the lower neck joint), the
   out-of-plane parts. Tolerance: the last printed digit.
B. The webbing law alone, fed the printed elongations (OCR-corrected where SPEC 6.5 shows the
   arithmetic; at 0 ms the deck's slack, which the printed .002 rounds), with the turnaround at
   2.89328 in (solved from the printed absorbed energy 3428.47 in-lb). On 15 of the 21 loaded
   rows the printed tension lies between the law at the printed elongation plus and minus half
   its last digit (0.0005 in; 1.4 lb on the first slope, 0.03 lb on the limiter), widened by
   0.2 % for the original's single precision. The other six rows are cells that disagree with
   their own neighbours (SPEC 6.5 A-C), each held to the bound its damage explains: 10 ms 1.1 %
   (elongation probably .186), 15 and 20 ms 2.5 % and 12 % (tension falling while elongation
   rises), 35 ms 0.7 % (its two printed tension copies differ by 1 lb), 90 ms 5 % and 100 ms 9 %
   (tension cells inconsistent with the curve through their neighbours). Zero tension below the
   unloading root.
C. The whole simulation, banded: the cabin interior, the knee bar and the seat of Example 2 are
   reconstructions (decks/README.md; issue 16 fits them), so the occupant's forward travel, and
   with it the elongation, is not a prediction we can hold to the printed cells. The force
   limiter makes the tension insensitive to it: any elongation from 0.533 to 3.5 in gives
   1500-1658 lb. The bands are the printed events widened by the difference the reconstructed
   interior makes (measured: plateau reached at 35 ms against 40, peak elongation 2.17 in at
   80 ms against 2.89 at 70-75, slack at 100 ms against 105). At the deck's 1 ms step: the peak
   elongation is 1.99 in at 0.1 ms, half of the difference from the joint friction ramps, which
   are widened to the step (decks/README.md; with the 1 ms ramps held, 0.25 and 0.1 ms give 2.09
   in), half the 1 ms step's own error; the peak tension moves by 6 lb.
"""

import numpy as np
import pandas as pd
import pytest

import mvma2d
from mvma2d.core import layout as L
from mvma2d.core import materials as cmat
from mvma2d.pack import pack
from tests.conftest import DECKS, REFERENCE

IN = 0.0254
LB = 4.4482216152605
#: SPEC 6.5: single misread digits, each exposed by the central differences of the printed rates
CORRECTED_DEFLECTION = {0.0: (0.002, 0.00178), 30.0: (0.447, 0.467), 50.0: (0.854, 0.954), 80.0: (2.947, 2.847),
                        130.0: (0.987, 0.887)}
TURNAROUND = 2.89328   # in: (1 - R) A_L = 3428.47 in-lb, between the 70 and 75 ms rows
HALF_DIGIT = 0.0005    # in: half the last printed digit of an elongation
DAMAGED = {10.0: 0.011, 15.0: 0.025, 20.0: 0.12, 35.0: 0.007, 90.0: 0.05, 100.0: 0.09}


@pytest.fixture(scope="module")
def printed():
    return pd.read_csv(REFERENCE / "example2_upper_torso_belt.csv").set_index("time_ms")


@pytest.fixture(scope="module")
def deck():
    return mvma2d.load_deck(DECKS / "tutorial_example_2.dat")


@pytest.fixture(scope="module")
def run(deck):
    return mvma2d.simulate(deck)


@pytest.fixture(scope="module")
def pages(run):
    return run.belts()


def test_time_zero_tensions_heading_and_out_of_plane_parts(pages, printed, run):
    first = pages[pages["time [ms]"] == 0.0].set_index("belt")
    up = first.loc["upper torso belt"]
    assert up["resultant force [lb]"] == pytest.approx(printed.loc[0.0, "unadjusted_tension_lb"], abs=0.001)
    assert up["resultant force [lb]"] == pytest.approx(5.0094, abs=1e-4)       # 1500 / .533 x .00178
    assert first.loc["lower torso belt", "resultant force [lb]"] == pytest.approx(4.995, abs=0.001)
    assert up["resultant heading [deg]"] == pytest.approx(printed.loc[0.0, "resultant_heading_deg"], abs=0.001)
    assert up["deflection [in]"] == pytest.approx(0.00178, abs=1e-9)
    assert round(up["deflection [in]"], 3) == printed.loc[0.0, "deflection_in"]
    belts = run.model.belts
    np.testing.assert_allclose(belts.out_of_plane[[L.BELT_UPPER, L.BELT_LOWER]] / IN, [0.0886, 0.1907], atol=1e-4)
    assert np.all(belts.out_of_plane[belts.active] >= 0)


def test_the_printed_page_has_no_ring_tension_or_adjustment(printed):
    """What lets the three-belt pages print zero ring tension and adjustment and the tension twice:
    Figure 13-33 does, to its single-precision rounding (0.002 lb), except the 0 ms ring tension 9.0,
    OCR damage (every other row prints 0.0)."""
    assert (printed["ring_equilibrium_tension_lb"].drop(0.0) == 0).all()
    assert printed.loc[0.0, "ring_equilibrium_tension_lb"] == 9.0
    assert (printed["tension_adjustment_lb"] == 0).all()
    resultant = printed["resultant_force_lb"].drop(35.0)   # 35 ms: its two tension copies differ by 1 lb
    np.testing.assert_allclose(resultant, printed["unadjusted_tension_lb"].drop(35.0), rtol=0, atol=0.0021)


def test_the_webbing_law_fed_the_printed_elongations(deck, printed):
    model = pack(deck)
    b = model.belts
    w = b.webbing
    m = int(b.params[L.BELT_UPPER, L.BT_MATERIAL])
    state = np.zeros((1, cmat.N_MATERIAL_STATE))
    deflection = printed["deflection_in"].copy()
    for t, (was, now) in CORRECTED_DEFLECTION.items():
        assert deflection[t] == was
        deflection[t] = now

    def law(d):
        return cmat.material_force(w.materials, m, w.curves, w.points, max(d, 0.0) * IN, state, 0) / LB

    inside = 0
    for t, d in deflection.items():
        if t == 75.0:   # the turnaround lies between 70 and 75 ms
            cmat.material_update(w.materials, m, w.curves, w.points, TURNAROUND * IN, state, 0)
        cmat.material_update(w.materials, m, w.curves, w.points, d * IN, state, 0)
        tension = printed.loc[t, "unadjusted_tension_lb"]
        if t in DAMAGED:
            assert law(d) == pytest.approx(tension, rel=DAMAGED[t]), t
            assert law(d) != pytest.approx(tension, rel=0.002 + 0.0005 * 2814 / tension), t  # damaged indeed
            continue
        low, high = sorted((law(d - HALF_DIGIT), law(d + HALF_DIGIT)))
        assert low - 0.002 * tension <= tension <= high + 0.002 * tension, t
        inside += tension > 0
    assert inside == 15
    for t in range(105, 150, 5):
        assert law(deflection[float(t)]) == 0.0 and printed.loc[float(t), "unadjusted_tension_lb"] == 0.0
    absorbed = cmat.absorbed_energy(state, 0) / (LB * IN)
    assert absorbed == pytest.approx(printed.loc[75.0, "absorbed_energy_ft_lb"], abs=0.5)  # in-lb, not ft-lb
    omega = state[0, cmat.MST_MAX] - state[0, cmat.MST_WIDTH]
    assert omega / IN == pytest.approx(1.980, abs=0.003)


def test_the_simulated_belt_against_the_printed_events(pages, printed):
    up = pages[pages.belt == "upper torso belt"].set_index("time [ms]")
    tension = up["resultant force [lb]"]
    peak = tension.max()
    assert 1500.0 <= peak <= 1660.0                   # on the limiter: printed 1621.4
    assert abs(peak - printed["unadjusted_tension_lb"].max()) < 60.0
    plateau = tension[tension >= 1500.0].index.min()
    assert 30.0 <= plateau <= 45.0                    # printed: between 35 and 40 ms
    elongation = up["deflection [in]"]
    assert 65.0 <= elongation.idxmax() <= 85.0        # printed: 70-75 ms
    assert 1.8 <= elongation.max() <= 3.4             # printed: 2.89 in
    loaded = tension[tension > 0.0]
    slack = tension[(tension.index > elongation.idxmax()) & (tension == 0.0)].index.min()
    assert 95.0 <= slack <= 110.0                     # printed: between 100 and 105 ms
    heading = up.loc[loaded.index, "resultant heading [deg]"]
    assert heading.max() <= -25.0 and heading.min() >= -31.5   # printed: -25.47 to -30.92 while loaded
    assert (up.loc[up.index >= 150.0, "resultant force [lb]"] == 0).all()
    lower = pages[pages.belt == "lower torso belt"]["resultant force [lb]"]
    assert lower.max() < 1650.0                       # SBELT2's plateau runs to 9.56 in
    lap = pages[pages.belt == "lap belt"]["resultant force [lb]"]
    assert (lap == 0).all()                           # NO STRENGTH webbing
