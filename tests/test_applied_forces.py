"""The applied force record: every external force on the occupant, whatever submodel applied it.

Three submodels write it today: the contacts (Example 1's seat, floor, knee bar, ...), the head
applied force of cards 605, 606, and the belts (Example 2). The checks are Newton's law for the whole linkage (the record
must hold every external force, or the momentum balance fails), the head force's row against
the cards evaluated here by hand, and the tables that read the record (category 5, the
equilibrium residuals) against sums made here from the contact outputs and that oracle.
"""

import numpy as np
import pytest

import mvma2d
from mvma2d.core import layout as L
from mvma2d.core import linkage as cl
from mvma2d.deck.model import HeadForce, Table
from mvma2d.results.occupant import RunView
from tests.conftest import DECKS, head_axes, head_force_in_head_axes

HEAD_FX = Table([0.0, 20.0, 60.0], [0.0, 150.0, 40.0])   # lb
HEAD_FZ = Table([0.0, 60.0], [-20.0, 80.0])


def with_head_force(frame):
    deck = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
    deck.controls.end_time = 60.0
    deck.head_force = HeadForce(frame=frame, point_x=1.0, point_z=-0.5, fx=HEAD_FX, fz=HEAD_FZ)
    return deck


@pytest.fixture(scope="module")
def pushed():
    """Example 1 with contacts and a head force in head axes: two submodels write the record."""
    return mvma2d.simulate(with_head_force(frame=1))


@pytest.fixture(scope="module")
def example_1():
    return mvma2d.simulate(mvma2d.load_deck(DECKS / "tutorial_example_1.dat"))


def head_force_by_hand(result):
    """Cards 605, 606 of :func:`with_head_force` as inertial vectors [N]."""
    return head_force_in_head_axes(result, HEAD_FX, HEAD_FZ)


def momentum_rate(result):
    """sum m (a - g) over every mass point of the linkage, at output rows (n, 2) [N]."""
    run = RunView(result, 5, False)
    _, _, acc = run.points
    masses = np.zeros(cl.NP)
    cl.point_masses(run.linkage, masses)
    gravity = np.array([0.0, result.gravity])
    return np.einsum("p,npc->nc", masses, acc - gravity)


def test_the_record_names_one_row_per_contact_side_and_the_head_force(pushed):
    applied = pushed.model.applied
    contacts = pushed.model.contacts
    assert applied.n == contacts.pairs.shape[0] + 2 * contacts.body_pairs.shape[0] + 1
    assert applied.source[-1] == "head force" and applied.body[-1] == L.HEAD
    assert pushed.histories["applied"].shape == (len(pushed.time), applied.n, L.N_APPLIED)


def test_the_head_force_row_is_the_cards_at_the_head_point(pushed):
    row = pushed.histories["applied"][:, -1]
    expected = head_force_by_hand(pushed)
    assert np.abs(expected).max() > 100.0      # the force is really there
    np.testing.assert_allclose(row[:, [L.AP_FX, L.AP_FZ]], expected, rtol=1e-12, atol=1e-9)
    # the point: head centre of mass + (1, -0.5) in along the head axes
    run = RunView(pushed, 5, False)
    i1, k1 = head_axes(pushed)
    point = run.points[0][:, cl.CM_HEAD] + 0.0254 * (1.0 * i1 - 0.5 * k1)
    np.testing.assert_allclose(row[:, [L.AP_X, L.AP_Z]], point, rtol=0, atol=1e-12)


@pytest.fixture(scope="module")
def belted():
    """Example 2: the three belts write the record too."""
    return mvma2d.simulate(mvma2d.load_deck(DECKS / "tutorial_example_2.dat"))


def test_the_belt_rows_are_the_belt_forces_at_their_routes(belted):
    from mvma2d.pack import belt_routes
    from mvma2d.results.belts import belt_outputs

    applied = belted.model.applied
    rows = belted.histories["applied"]
    belts = belted.model.belts
    k = int(np.argmin(np.abs(belted.time * 1e3 - 40.0)))   # 40 ms: the harness loaded
    for b in belts.active:
        (row,) = np.flatnonzero(np.array(applied.source) == ("lap belt", "upper torso belt", "lower torso belt")[b])
        route = [r for r in belt_routes(belts, belted.model.linkage, belted.histories["q"][k], belted.vehicle[k])
                 if r.name == applied.source[row]][0]
        np.testing.assert_allclose(rows[k, row, [L.AP_X, L.AP_Z]], route.points[1], atol=1e-12)
        # T times the unit vectors from the attachment toward the anchors, from the route
        units = [(a - route.points[1]) / np.linalg.norm(a - route.points[1]) for a in np.delete(route.points, 1, 0)]
        tension = belt_outputs(belted, b)[k, L.BO_TENSION]
        np.testing.assert_allclose(rows[k, row, [L.AP_FX, L.AP_FZ]], tension * np.sum(units, axis=0),
                                   rtol=1e-12, atol=1e-9)
    assert belt_outputs(belted, L.BELT_UPPER)[k, L.BO_TENSION] > 1000 * 4.448   # on the limiter's 1500 lb


@pytest.mark.parametrize("name", ["example_1", "pushed", "belted"])
def test_the_record_holds_every_external_force(name, request):
    """Newton for the whole linkage: the joints' and ellipse pairs' forces are internal, so
    sum m (a - g) is the sum of the record's rows at every output time."""
    result = request.getfixturevalue(name)
    total = np.nan_to_num(result.histories["applied"][..., [L.AP_FX, L.AP_FZ]]).sum(axis=1)
    rate = momentum_rate(result)
    scale = np.abs(rate).max()
    assert scale > 1000.0                       # the crash loads the occupant: a real test
    np.testing.assert_allclose(total, rate, rtol=0, atol=1e-9 * scale)


def test_the_contact_rows_are_the_contact_outputs(example_1):
    c = example_1.model.contacts
    n = c.pairs.shape[0]
    out = example_1.histories["contacts"]
    rows = example_1.histories["applied"]
    np.testing.assert_array_equal(rows[:, :n, [L.AP_X, L.AP_Z, L.AP_FX, L.AP_FZ]],
                                  out[:, :n, [L.CO_X, L.CO_Z, L.CO_FX, L.CO_FZ]])


def test_neck_forces_count_the_head_force(pushed):
    """Category 5 = m_head (a_head - g) - contact forces on the head's ellipses - the cards' force."""
    run = RunView(pushed, 5, False)
    c = pushed.model.contacts
    head_ellipses = np.flatnonzero(c.ellipses[:, L.CE_BODY] == L.HEAD)
    on_head = np.zeros((run.n, 2))
    out = np.nan_to_num(pushed.histories["contacts"])
    for k, (e, _) in enumerate(c.pairs):
        if e in head_ellipses:
            on_head += out[:, k, [L.CO_FX, L.CO_FZ]]
    acc = run.points[2][:, cl.CM_HEAD]
    force = (run.linkage[L.P_MASS + L.HEAD] * (acc - np.array([0.0, pushed.gravity])) - on_head
             - head_force_by_hand(pushed))
    table = pushed.table(5, units="si")
    np.testing.assert_allclose(table["resultant force [N]"], np.hypot(force[:, 0], force[:, 1]), rtol=1e-9,
                               atol=1e-6)


def test_the_equilibrium_residuals_count_the_head_force():
    """The upward force of the posture check is every external force at time zero."""
    from mvma2d.positioning.equilibrium import TimeZero

    pushed_up = with_head_force(frame=0)
    pushed_up.head_force.fx = Table([0.0, 1.0], [0.0, 0.0])
    pushed_up.head_force.fz = Table([0.0, 1.0], [-40.0, -40.0])   # 40 lb upward (z down), inertial
    plain = TimeZero(mvma2d.load_deck(DECKS / "tutorial_example_1.dat"))()
    lifted = TimeZero(pushed_up)()
    assert lifted.upward_force - plain.upward_force == pytest.approx(40.0, abs=1e-9)


def test_the_equilibrium_residuals_count_the_belt_pretension():
    """A 200 lb pretension of the lower harness (slack -200 lb over SBELT2's 2904 lb/in) pulls the
    chest toward anchor A4, nearly straight down (heading 85 deg): the upward force of the
    posture check falls by its vertical component, computed here from the route by hand."""
    from mvma2d.pack import belt_routes
    from mvma2d.positioning.equilibrium import TimeZero

    deck = mvma2d.load_deck(DECKS / "tutorial_example_2.dat")
    plain = TimeZero(deck)()
    deck.three_belt.lower_slack = -200.0 / 2904.04
    pulled = TimeZero(deck)
    after = pulled()
    model = pulled.last_model
    route = [r for r in belt_routes(model.belts, model.linkage, model.q0, pulled.last_run.vehicle_half[0])
             if r.name == "lower torso belt"][0]
    toward = route.points[0] - route.points[1]
    slope = 1150.0 / 0.396                                   # lb/in, SBELT2's first piece
    added = (200.0 / 2904.04 - 0.00172) * slope              # lb, over the deck's own 5 lb
    down = added * toward[1] / np.linalg.norm(toward)        # along z (down); the vehicle is level
    assert down > 190.0
    assert plain.upward_force - after.upward_force == pytest.approx(down, rel=1e-9)


def test_the_head_force_row_does_the_work_the_energy_account_books():
    """The work slot the kernel integrates (E_HEAD_FORCE_WORK) against the record's own force and
    point: W = integral of F . (v_p - v_vehicle(p)) dt, with v_p by central differences of the
    recorded point and the trapezoid rule over 0.1 ms output steps. Both errors are O(dt^2),
    about 1e-4 of W here; the tolerance is 1e-3 of the largest |W|."""
    from mvma2d.core import vehicle as cv

    deck = with_head_force(frame=1)
    deck.controls.integration_step = deck.controls.output_step = 0.1
    r = mvma2d.simulate(deck)
    row = r.histories["applied"][:, -1]
    t, v = r.time, r.vehicle
    point, force = row[:, [L.AP_X, L.AP_Z]], row[:, [L.AP_FX, L.AP_FZ]]
    velocity = np.gradient(point, t, axis=0)
    rel = point - v[:, [cv.X, cv.Z]]
    frame = v[:, [cv.VX, cv.VZ]] + v[:, [cv.OMEGA]] * np.stack([rel[:, 1], -rel[:, 0]], axis=1)
    power = np.sum(force * (velocity - frame), axis=1)
    work = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(t))])
    booked = r.histories["energy"][:, L.E_HEAD_FORCE_WORK]
    scale = np.abs(booked).max()
    assert scale > 1.0   # J: the force does real work
    np.testing.assert_allclose(work[1:-1], booked[1:-1], rtol=0, atol=1e-3 * scale)
