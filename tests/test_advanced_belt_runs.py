"""The advanced belt system (card 102 field 1 = 3) run through simulate (issue 15, item 2).

The kernels' closed forms are in tests/core/test_advanced_belt_kernels.py; here whole runs: the
advanced system built as Example 2's two independent harness straps reproduces the three-belt
run (a second, separately written formulation of the same belts), the demonstration deck
decks/advanced_belt_example.dat (one piece of webbing from a reel through a D-ring and a tongue)
carries one tension everywhere, locks its reel when the anchor's acceleration first exceeds its
limit, and closes its energy account; friction at the D-ring keeps the two sides within the
normal-force law; a ring on a strap balances; and bad decks fail with the card and line.
"""

import copy
import math
import warnings
from pathlib import Path

import numpy as np
import pytest

import mvma2d
from mvma2d.core import layout as L
from mvma2d.core.advanced_belts import anchor_acceleration
from mvma2d.deck.model import AdvancedBeltSystem, BeltSegment, Curve, Material, Ring
from mvma2d.errors import DeckError, SimulationError
from mvma2d.pack import belt_routes, pack
from mvma2d.results.energy import energy_account
from mvma2d.simulate import step_times, vehicle_history

DECKS = Path(__file__).resolve().parents[1] / "decks"
IN, LB = 0.0254, 4.4482216152605


def _quiet(deck):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return mvma2d.simulate(deck)


def _load(name):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return mvma2d.load_deck(DECKS / name)


@pytest.fixture(scope="module")
def example_2():
    return _load("tutorial_example_2.dat")


@pytest.fixture(scope="module")
def three_point():
    return _load("advanced_belt_example.dat")


@pytest.fixture(scope="module")
def three_point_run(three_point):
    return _quiet(three_point)


def _pages(result, name, column):
    b = result.belts()
    return b[b["belt"] == name][column].to_numpy()


def test_two_independent_straps_reproduce_example_2s_three_belt_run(example_2):
    """Example 2's upper and lower harness straps as B1 and B2 of the advanced system, each ending at
    a ring fixed at its three-belt anchor (ring type 1, a junction): same webbing, slack, and the
    out-of-plane length the three-belt system derives. The advanced kernels compute the same
    straps another way (segment ends, pieces, ring places), so the runs must agree to rounding."""
    three = _quiet(example_2)
    opc = pack(example_2).belts.out_of_plane / IN
    tb = example_2.three_belt
    d = copy.deepcopy(example_2)
    d.controls.belt_system = 3
    d.belt_anchors = [0.0, -33.52, 17.0, -1.2, 0.0, 0.0, 0.0, 0.0]
    d.advanced_belt = AdvancedBeltSystem(ring_types=[1, 1], anchor_types=[3, 3, 0, 0], segments=[
        BeltSegment(1, tb.upper_webbing, float(opc[L.BELT_UPPER]), tb.upper_slack, 2,
                    [tb.upper_attachment[0], -tb.upper_attachment[1]]),   # zeta toward the front
        BeltSegment(2, tb.lower_webbing, float(opc[L.BELT_LOWER]), tb.lower_slack, 2,
                    [tb.lower_attachment[0], -tb.lower_attachment[1]])])
    d.three_belt = None
    advanced = _quiet(d)
    np.testing.assert_allclose(advanced.histories["q"], three.histories["q"], rtol=1e-12, atol=1e-12)
    for old, new in (("upper torso belt", "B1 upper torso belt"), ("lower torso belt", "B2 lower torso belt")):
        for column in ("resultant force [lb]", "deflection [in]", "resultant heading [deg]", "absorbed energy [in-lb]"):
            np.testing.assert_allclose(_pages(advanced, new, column), _pages(three, old, column), rtol=1e-10,
                                       atol=1e-9)
    # a junction fixed at an anchor: the ring carries the strap's own tension
    np.testing.assert_allclose(_pages(advanced, "B1 upper torso belt", "ring equilibrium tension [lb]"),
                               _pages(three, "upper torso belt", "resultant force [lb]"), rtol=1e-12, atol=1e-9)


def test_one_piece_of_webbing_carries_one_tension(three_point_run):
    """Free slip at the D-ring, over the torso, at the tongue and over the lap makes B7-B1-B2-B3-B4
    one piece (ADV-P2): one tension from their total elongation, on every page."""
    names = ["B1 upper torso belt", "B2 lower torso belt", "B3 inboard lap belt", "B4 outboard lap belt",
             "B7 upper anchor belt"]
    tensions = np.array([_pages(three_point_run, n, "resultant force [lb]") for n in names])
    assert tensions.max() > 1000.0   # it does restrain: the 1500 lb force limiter is reached
    np.testing.assert_array_equal(tensions, np.broadcast_to(tensions[0], tensions.shape))
    deflections = np.array([_pages(three_point_run, n, "deflection [in]") for n in names])
    np.testing.assert_array_equal(deflections, np.broadcast_to(deflections[0], deflections.shape))


def test_the_reel_locks_when_its_anchor_first_exceeds_the_limit(three_point, three_point_run):
    """Vehicle-sensitive reel at A3 with 0.7 g: it locks at the end of the first accepted step whose
    inertial acceleration at the anchor (a_0 + alpha x r + omega x (omega x r)) exceeds 0.7 g (the
    pulse starts at 1.7 g: at 1 ms), and the webbing carries no tension before (ADV-L1)."""
    model = pack(three_point)
    times = step_times(model)
    vehicle = vehicle_history(model, times)
    ax, az = np.array([anchor_acceleration(vehicle, k, -4.0 * IN, -10.0 * IN) for k in range(len(times))]).T
    first = 1 + int(np.argmax(np.hypot(ax, az)[1:] > 0.7 * model.gravity))   # steps end at 1, 2, ...
    assert np.hypot(ax, az)[first] > 0.7 * model.gravity
    lock = three_point_run.histories["elements"][:, L.EL_REEL + 2]
    assert lock[-1] == pytest.approx(times[first], abs=1e-12)
    t = three_point_run.time
    assert np.all(_pages(three_point_run, "B1 upper torso belt", "resultant force [lb]")[t < times[first]] == 0.0)


def test_the_d_ring_carries_the_resultant_of_both_sides(three_point, three_point_run):
    """Ring equilibrium tension at a fixed ring: |T u_B1 + T u_B7|, the pull on the D-ring's mount,
    from the recorded posture's segment directions."""
    r = three_point_run
    model = pack(three_point)
    tension = _pages(r, "B1 upper torso belt", "resultant force [lb]")
    ring = _pages(r, "B1 upper torso belt", "ring equilibrium tension [lb]")
    k = int(np.argmax(tension))
    routes = {x.name: x.points for x in belt_routes(model.belts, model.linkage, r.histories["q"][k], r.vehicle[k])}
    u1 = routes["B1 upper torso belt"][1] - routes["B1 upper torso belt"][0]
    u7 = routes["B7 upper anchor belt"][0] - routes["B7 upper anchor belt"][1]   # from the ring to A3
    pull = tension[k] * (u1 / np.linalg.norm(u1) + u7 / np.linalg.norm(u7))
    assert ring[k] == pytest.approx(np.linalg.norm(pull), rel=1e-9)


def test_the_energy_account_closes(three_point_run):
    """Within 1 % of the energy put in, as for the tutorial's examples (test_energy_account): the belt
    pages with a body end are elements of the account; the ring straps do no work on the occupant."""
    a = energy_account(three_point_run)
    assert abs(a.residual[-1]) < 0.01 * a.put_in[-1]
    assert "B7 upper anchor belt" not in a.elements
    assert a.elements["B1 upper torso belt"][-1] != 0.0


def _variant(deck, **changes):
    d = copy.deepcopy(deck)
    for key, value in changes.items():
        setattr(d.advanced_belt, key, value)
    return d


def test_friction_at_the_d_ring_keeps_its_sides_within_the_normal_force_law(three_point):
    """Ring type 3 at R1 with mu = 0.3: B1 and B7 become separate pieces exchanging webbing; at every
    output the pair sticks or slips at the limit, |T1 - T7| <= mu |T1 u1 + T7 u7| (ADV-P3), and
    friction shows (the sides differ)."""
    d = _variant(three_point, ring_types=[3, 2], rings=[Ring(number=1, friction=0.3)])
    r = _quiet(d)
    model = pack(d)
    t1 = _pages(r, "B1 upper torso belt", "resultant force [lb]")
    t7 = _pages(r, "B7 upper anchor belt", "resultant force [lb]")
    assert np.max(np.abs(t1 - t7)) > 10.0
    for k in np.flatnonzero((t1 > 1.0) | (t7 > 1.0)):
        routes = {x.name: x.points for x in belt_routes(model.belts, model.linkage, r.histories["q"][k], r.vehicle[k])}
        u1 = routes["B1 upper torso belt"][1] - routes["B1 upper torso belt"][0]
        u7 = routes["B7 upper anchor belt"][0] - routes["B7 upper anchor belt"][1]
        n = np.linalg.norm(t1[k] * u1 / np.linalg.norm(u1) + t7[k] * u7 / np.linalg.norm(u7))
        assert abs(t1[k] - t7[k]) <= 0.3 * n * (1 + 1e-6) + 1e-6
    account = energy_account(r)
    assert abs(account.residual[-1]) < 0.01 * account.put_in[-1]


def _ring_on_a_strap(deck, **ring):
    """R1 on a strap B6 to A1 (anchor type 1) instead of fixed: the D-ring hangs from a short loop of
    linear webbing, 20000 lb/in (a force-limiting strap could not hold the pull of both sides of
    the force-limited belt, about 2 T cos(alpha / 2) > T: no balance would exist)."""
    d = copy.deepcopy(deck)
    d.curves["LOOP"] = Curve(family="webbing", role="static", polynomial=[20000.0])
    d.materials["LOOP"] = Material(family="webbing", static_curve="LOOP")
    d.belt_anchors[0:2] = [0.0, -36.52]   # A1, 3 in above the ring's start place
    ab = d.advanced_belt
    ab.anchor_types = [1, 3, 2, 1]
    ab.segments.append(BeltSegment(6, "LOOP", 0.0, 0.0, 2, [0.0, 0.0]))
    ab.rings = [Ring(number=1, x0=0.0, z0=-33.52, **ring)]
    return d


def test_a_ring_on_a_strap_balances(three_point):
    """ADV-R1 at every loaded output: the recorded ring place has the pull of B6, B1 and B7 summing to
    zero within its tolerance (0.1 N), and the strap bisects the freely slipping pair B1-B7. The
    pull across the strap, T (sin b1 - sin b7) with b the angles of B1 and B7 from the strap's
    reverse, is at most that residual, so |b1 - b7| <= 0.1 N / (T min(cos b1, cos b7))."""
    d = _ring_on_a_strap(three_point)
    r = _quiet(d)
    model = pack(d)
    t = _pages(r, "B1 upper torso belt", "resultant force [lb]") * LB
    t6 = _pages(r, "B6 ring 1 strap", "resultant force [lb]") * LB
    loaded = np.flatnonzero(t > 100.0 * LB)
    assert len(loaded) > 10
    for k in loaded:
        rings = r.histories["elements"][k, L.EL_RING:L.EL_RING + 4].reshape(2, 2)
        routes = {x.name: x.points for x in belt_routes(model.belts, model.linkage, r.histories["q"][k],
                                                        r.vehicle[k], rings)}
        ring = routes["B6 ring 1 strap"][1]

        def unit(p, ring=ring):
            return (p - ring) / np.linalg.norm(p - ring)

        u1, u7, u6 = (unit(routes["B1 upper torso belt"][1]), unit(routes["B7 upper anchor belt"][0]),
                      unit(routes["B6 ring 1 strap"][0]))
        assert np.linalg.norm(t[k] * (u1 + u7) + t6[k] * u6) < 0.1 + 1e-9
        b1, b7 = math.pi - math.acos(np.dot(u6, u1)), math.pi - math.acos(np.dot(u6, u7))
        assert abs(b1 - b7) <= 0.1 / (t[k] * min(math.cos(b1), math.cos(b7))) + 1e-12
    account = energy_account(r)
    assert abs(account.residual[-1]) < 0.01 * account.put_in[-1]


def test_a_ring_balance_that_cannot_converge_stops_the_run_with_its_residual(three_point):
    """A largest step of 1e-4 in cannot follow the ring: the run stops with a SimulationError naming
    the ring, its residual and card 719, and keeps what it computed."""
    d = _ring_on_a_strap(three_point, iteration_limit=2, largest_step=1e-4)
    with pytest.raises(SimulationError) as caught:
        _quiet(d)
    message = str(caught.value)
    assert "ring R1" in message and "card 719" in message
    assert caught.value.result is not None


def test_a_reel_without_its_card_names_the_line_and_the_card(three_point, tmp_path):
    d = _variant(three_point, reels=[])
    path = tmp_path / "no_reel.dat"
    mvma2d.save_deck(d, path)
    with pytest.raises(DeckError) as caught:
        mvma2d.simulate(mvma2d.load_deck(path))
    text = str(caught.value)
    assert "anchor A3 has an inertia reel (type 2) but no card 720" in text
    assert "card 717" in text and "line" in text


def test_free_slip_across_two_webbings_is_a_deck_error(three_point):
    d = copy.deepcopy(three_point)
    d.advanced_belt.segments[1].webbing = "6% WEBBING #2"
    with pytest.raises(DeckError, match="must share one webbing"):
        mvma2d.simulate(d)


def test_the_advanced_cards_round_trip_through_cards_and_toml(three_point, tmp_path):
    """Cards 717-721, every field set (ring start place and friction law, interbelt values, a
    webbing-sensitive reel), written and read back as cards and as TOML."""
    d = _ring_on_a_strap(three_point, friction=0.25, tolerance=0.05, iteration_limit=30, largest_step=0.5,
                         friction_law=2)
    ab = d.advanced_belt
    ab.interbelt_option, ab.static_friction, ab.sliding_friction = 1, 0.4, 0.3
    ab.saturation_difference, ab.influencing_belt, ab.influence_fraction, ab.influence_bound = 300.0, 2, -0.25, 100.0
    ab.reels[0].sensing, ab.reels[0].feedout_rate_limit, ab.reels[0].feedout_acceleration_limit = 2, 40.0, 2000.0
    for suffix in (".dat", ".toml"):
        path = tmp_path / f"deck{suffix}"
        mvma2d.save_deck(d, path)
        assert _load_path(path).advanced_belt == ab, suffix


def _load_path(path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return mvma2d.load_deck(path)


def test_a_ring_on_a_strap_without_its_start_place_names_its_card_719_line(three_point, tmp_path):
    d = _ring_on_a_strap(three_point)
    d.advanced_belt.rings[0].x0 = d.advanced_belt.rings[0].z0 = 0.0
    path = tmp_path / "no_place.dat"
    mvma2d.save_deck(d, path)
    line = next(k for k, text in enumerate(path.read_text().splitlines(), start=1) if text.rstrip().endswith("719"))
    with pytest.raises(DeckError) as caught:
        mvma2d.simulate(_load_path(path))
    assert f"line {line}, card 719, field 6" in str(caught.value)
