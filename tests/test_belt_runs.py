"""The three-belt system in whole runs: webbing in strain against webbing in deflection, and a working
lap belt (Example 2's is of NO STRENGTH)."""

import copy
import warnings

import numpy as np
import pytest

import mvma2d
from mvma2d.core import layout as L
from mvma2d.core.materials import N_MATERIAL_STATE
from mvma2d.deck.model import Curve
from mvma2d.pack import pack
from mvma2d.results.belts import belt_outputs
from mvma2d.results.energy import RESIDUAL_LIMIT, energy_account
from tests.conftest import DECKS


def quiet(deck):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        return mvma2d.simulate(deck)


@pytest.fixture(scope="module")
def example_2():
    return mvma2d.load_deck(DECKS / "tutorial_example_2.dat")


def in_strain(deck):
    """The same deck with its webbing curves in strain (card 702 field 8 = 2): each curve, ratio
    curve and material deflection divided by the unstretched length of the belt that uses it."""
    d = copy.deepcopy(deck)
    tb = d.three_belt
    tb.webbing_measure = 2
    for name, length in ((tb.upper_webbing, tb.upper_length), (tb.lower_webbing, tb.lower_length),
                         (tb.lap_webbing, tb.lap_length)):
        mat = d.materials[name]
        for field in ("spike_peak", "spike_cutoff", "yield_deflection", "breakdown_start", "breakdown_end"):
            setattr(mat, field, getattr(mat, field) / length)
        static = d.curves[mat.static_curve]
        if static.points:
            d.curves[mat.static_curve + " STRAIN"] = Curve(family="webbing", role="static",
                                                           points=[[x / length, y] for x, y in static.points])
        else:   # a polynomial a1 d + ...: in strain a_k l0^k
            d.curves[mat.static_curve + " STRAIN"] = Curve(
                family="webbing", role="static", polynomial=[a * length ** (k + 1) for k, a in enumerate(static.polynomial)])
        mat.static_curve += " STRAIN"
        g, r = d.ratio_curves[mat.ratio_curve]
        scaled = []
        for c in (g, r):
            if c.points:
                scaled.append(Curve(family="webbing", role=c.role, points=[[x / length, y] for x, y in c.points]))
            else:
                scaled.append(Curve(family="webbing", role=c.role,
                                    polynomial=[a * length ** k for k, a in enumerate(c.polynomial)]))
        d.ratio_curves[mat.ratio_curve + f" {name}"] = scaled
        mat.ratio_curve += f" {name}"
    return d


def test_webbing_in_strain_gives_the_same_belt_as_in_deflection(example_2):
    """SPEC 7.1.5: a strain curve g(eps) = f(eps l0) is the same webbing. Belt by belt, through
    loading, unloading and reloading, the packed belts give the same tension to round-off; the
    whole run is the same until 25 ms (after that a contact's discrete event, a friction ramp or a
    penetration state, amplifies the round-off of x / l0 to 1e-6 in)."""
    from mvma2d.core import belts as cb

    strained = in_strain(example_2)
    a, b = pack(example_2).belts, pack(strained).belts
    assert b.params[:, L.BT_STRAIN].tolist() == [1.0, 1.0, 1.0] and a.params[:, L.BT_STRAIN].sum() == 0
    for belt in (L.BELT_UPPER, L.BELT_LOWER):
        states = [(np.zeros((L.N_BELT, N_MATERIAL_STATE)), np.full((L.N_BELT, L.N_BELT_STATE), -1.0)) for _ in range(2)]
        d0 = a.params[belt, L.BT_DISTANCE0]
        loaded = 0
        for t, stretch in enumerate([0.002, 0.01, 0.05, 0.07, 0.065, 0.04, 0.03, 0.06, 0.08, 0.01]):  # m
            tension = []
            for model, (material_state, state) in zip((a, b), states):
                _, x = cb.elongation(model.params, belt, d0 + stretch)
                w = model.webbing
                cb.belt_update(model.params, belt, w.materials, w.curves, w.points, material_state, state, t, x)
                tension.append(cb.belt_tension(model.params, belt, w.materials, w.curves, w.points, material_state,
                                               state, t, x))
            assert tension[1] == pytest.approx(tension[0], rel=1e-12, abs=1e-9)
            loaded += tension[0] > 0
        assert 5 <= loaded < 10        # loading, unloading below the permanent set, reloading
    short = copy.deepcopy(example_2)
    short.controls.end_time = 25.0
    strained.controls.end_time = 25.0
    x, y = quiet(short).histories["elements"], quiet(strained).histories["elements"]
    np.testing.assert_allclose(y, x, rtol=0, atol=1e-9 * np.abs(x).max())


@pytest.fixture(scope="module")
def lap_belted():
    """Example 2 with its lap belt alone (card 102 field 1 = 1), of webbing #2 instead of NO
    STRENGTH: Example 1's occupant with a lap belt. Its two anchors, seen from the side, near
    (12, -1) in, below and behind the hip; 0.5 in slack; the lap point 6 in along the lower torso
    from the lower spine joint."""
    deck = mvma2d.load_deck(DECKS / "tutorial_example_2.dat")
    deck.controls.belt_system = 1
    tb = deck.three_belt
    tb.lap_webbing = tb.lower_webbing
    tb.lap_attachment = [6.0, 0.0]
    deck.belt_anchors[0:4] = [12.0, -1.0, 12.5, -1.0]
    tb.lap_length, tb.lap_slack = 60.0, 0.5
    return quiet(deck)


def test_a_lap_belt_holds_the_pelvis_and_accounts_for_its_energy(lap_belted):
    out = belt_outputs(lap_belted, L.BELT_LAP)
    assert out[:, L.BO_TENSION].max() > 1000 * 4.448
    assert out[0, L.BO_DEFLECTION] == pytest.approx(-0.5 * 0.0254)          # slack at the start
    assert lap_belted.model.belts.active == [L.BELT_LAP]
    a = energy_account(lap_belted)
    assert a.worst()[0] < RESIDUAL_LIMIT
    assert a.elements["lap belt"][-1] > 0            # the webbing took energy from the occupant
    loaded = out[:, L.BO_TENSION] > 0
    # one piece sliding through the lap point: the force on it is 2 T cos(alpha/2) < 2 T, along the bisector
    row = lap_belted.model.applied.source.index("lap belt")
    force = np.hypot(*lap_belted.histories["applied"][loaded, row][:, [L.AP_FX, L.AP_FZ]].T)
    assert np.all(force < 2 * out[loaded, L.BO_TENSION]) and np.all(force > 1.5 * out[loaded, L.BO_TENSION])


def test_a_torso_belt_that_breaks_falls_to_zero_over_its_failure_duration(example_2):
    """BLT-X1 in a whole run: a 1000 lb torso breaking force (card 701 field 6) with Example 2's
    10 ms failure duration (field 7). The upper belt's law reaches 1000 lb near 15 ms; from the end
    of that step its tension is the law times the ramp, zero 10 ms later and for good; the energy
    account still closes."""
    deck = copy.deepcopy(example_2)
    deck.three_belt.torso_breaking_force = 1000.0
    deck.controls.output_step = 1.0
    run = quiet(deck)
    upper = belt_outputs(run, L.BELT_UPPER)
    tension = upper[:, L.BO_TENSION] / 4.4482216152605
    t = run.time * 1e3
    first = int(np.argmax(tension >= 1000.0))
    assert 8.0 < t[first] < 30.0
    assert np.all(tension[t >= t[first] + 11.0] == 0.0)           # within a step of the 10 ms ramp
    ramp = (t > t[first] + 1.0) & (t < t[first] + 9.0)
    assert np.all(tension[ramp] > 0.0)                            # a ramp, not a snap
    late = (t > t[first] + 5.0) & (t < t[first] + 9.0)
    assert tension[late].max() < 0.5 * 2000.0   # ramp <= 1/2 from 5 ms on; SBELT1 <= 2000 lb to 9.91 in
    assert energy_account(run).worst()[0] < RESIDUAL_LIMIT

