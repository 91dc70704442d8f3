"""Occupant result tables (categories 5, 10-17, 21-32, 37-39, 46-50) against independent values.

Two runs: Tutorial Example 1 as given (no contacts in this version, so the
occupant falls freely from the posture of card 301), and the same deck set
moving: initial link, neck and shoulder rates, a pitched and pitching
vehicle, joint dampers, muscles and a head applied force in head axes, run
with a finer step so that the joints, stops and dampers all work.
"""

import math

import numpy as np
import pytest

import mvma2d
from mvma2d.core import layout as L
from mvma2d.core import linkage as cl
from mvma2d.deck.model import HeadForce, Muscle, Table
from mvma2d.pack import pack
from tests.conftest import DECKS, head_force_in_head_axes, without_contacts

OCCUPANT = (5, 10, 11, 12, 13, 14, 15, 16, 17, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 37, 38, 39,
            46, 47, 48, 49, 50)
IN = 0.0254
LBF = 4.4482216152605
DEG = math.pi / 180.0
CARD_301 = [78.5, 97.5, 115.5, 149.5, 19.5, -45.0, -41.0, 3.0, 89.5]   # deg, relative to the vehicle
CARD_217 = [-11.0, -8.0, -18.0, -34.0, -50.0]                            # natural angles of joints 1-5
RATES = [300.0, -200.0, 250.0, -150.0, 400.0, -300.0, 500.0, -400.0, 200.0]  # deg/s, moving run
HEAD_FX = Table([0.0, 50.0, 120.0], [0.0, 200.0, 50.0])   # lb along the head x axis
HEAD_FZ = Table([0.0, 80.0], [30.0, -150.0])              # lb along the head z axis


def tutorial_deck():
    """Example 1's occupant and vehicle motion, without its interior: the occupant moves freely."""
    return without_contacts(mvma2d.load_deck(DECKS / "tutorial_example_1.dat"))


def moving_deck():
    deck = tutorial_deck()
    c = deck.controls
    c.integration_step, c.output_step, c.end_time = 0.25, 0.25, 100.0
    deck.initial.angular_velocities = list(RATES)
    deck.initial.neck_length_rate = 5.0      # in/s
    deck.initial.shoulder_x_rate = 3.0
    deck.initial.shoulder_z_rate = -2.0
    deck.vehicle.pitch0 = 5.0                # deg
    deck.vehicle.pitch_rate0 = 0.5           # rad/s
    deck.head_force = HeadForce(frame=1, point_x=1.0, point_z=-0.5, fx=HEAD_FX, fz=HEAD_FZ)
    for joint in deck.joints:
        joint.resistance.viscous = 0.05      # in-lb-s/deg
    deck.shoulder.damping = 0.5              # lb-s/in
    deck.muscles["hip"] = Muscle(1.0, 0.01, 0.001, Table([0.0, 200.0], [100.0, 100.0]))
    deck.muscles["shoulder_excursion"] = Muscle(20.0, 0.1, 0.01, Table([0.0, 200.0], [20.0, 20.0]))
    deck.muscles["neck_axial"] = Muscle(20.0, 0.1, 0.01, Table([0.0, 200.0], [20.0, 20.0]))
    return deck


@pytest.fixture(scope="module")
def still():
    return mvma2d.simulate(tutorial_deck())


@pytest.fixture(scope="module")
def moving():
    return mvma2d.simulate(moving_deck())


def values(result, category, units="english"):
    """The table without its time column, as an array."""
    return result.table(category, units=units).to_numpy()[:, 1:]


def inertial_points(result):
    """Point positions, velocities, accelerations (n, 17, 2) recomputed from q, qd, qdd."""
    h = result.histories
    n = len(h["q"])
    pos, vel, acc = (np.empty((n, cl.NP, 2)) for _ in range(3))
    cl.point_motion(pack(result.deck).linkage, h["q"], h["qd"], h["qdd"], pos, vel, acc)
    return pos, vel, acc


# --- postures at the start --------------------------------------------------------------------


@pytest.mark.parametrize("run", ["still", "moving"])
def test_link_angles_start_at_card_301(run, request):
    angles = values(request.getfixturevalue(run), 10)[0]
    np.testing.assert_allclose(angles, CARD_301, rtol=0, atol=1e-9)


def test_link_rates_start_at_card_302_in_a_pitching_vehicle(moving):
    np.testing.assert_allclose(values(moving, 11)[0], RATES, rtol=0, atol=1e-9)


def test_relative_angles_start_at_the_natural_angles(still):
    """The tutorial's Example 1 check: natural angles of joints 1-5 set to the initial posture."""
    psi = values(still, 49)[0]
    np.testing.assert_allclose(psi[:5], CARD_217, rtol=0, atol=1e-9)
    # knee th5 - th6, shoulder th2 - th7 - 180, elbow th7 - th8 (Module 2) from card 301
    np.testing.assert_allclose(psi[5:], [19.5 + 45.0, 97.5 + 41.0 - 180.0, -41.0 - 3.0], rtol=0, atol=1e-9)
    np.testing.assert_allclose(values(still, 23)[0, :5], 0.0, rtol=0, atol=1e-9)


@pytest.mark.parametrize("run", ["still", "moving"])
def test_hip_and_knee_start_where_measured(run, request):
    """Hip (18.81, -9.41) in, knee (33.71, -14.68) in, also in a vehicle pitched 5 degrees."""
    t = request.getfixturevalue(run).table(13, units="english")
    row = t.iloc[0]
    got = [row["hip x [in]"], row["hip z [in]"], row["knee x [in]"], row["knee z [in]"]]
    np.testing.assert_allclose(got, [18.81, -9.41, 33.71, -14.68], rtol=0, atol=0.01)


def test_joint_coordinates_at_start_do_not_depend_on_the_vehicle_pitch(still, moving):
    np.testing.assert_allclose(values(moving, 13)[0], values(still, 13)[0], rtol=0, atol=1e-9)


def test_neck_and_shoulder_coordinates_start_at_cards_303_304(moving):
    neck = moving.table(21, units="english").iloc[0]
    np.testing.assert_allclose(neck.to_numpy()[1:], [89.5, 3.28, 0.0, 200.0, 5.0], rtol=0, atol=1e-9)
    shoulder = moving.table(22, units="english").iloc[0]
    assert shoulder["shoulder xs [in]"] == shoulder["shoulder zs [in]"] == 0.0
    np.testing.assert_allclose([shoulder["shoulder xs rate [in/s]"], shoulder["shoulder zs rate [in/s]"]],
                               [3.0, -2.0], rtol=0, atol=1e-9)


# --- velocities and energies ----------------------------------------------------------------------


def test_joints_start_at_rest_in_the_moving_vehicle(still):
    """Example 1's occupant starts with the compartment (30 mph): no velocity relative to it."""
    assert still.histories["qd"][0, L.X2] > 13.0
    np.testing.assert_allclose(values(still, 14)[0], 0.0, rtol=0, atol=1e-9)


def test_joint_velocities_are_the_rates_of_the_joint_coordinates(moving):
    x = moving.table(13, units="si").to_numpy()
    v = values(moving, 14, "si")
    t = x[:, 0] * 1e-3
    central = (x[2:, 1:] - x[:-2, 1:]) / (t[2:] - t[:-2])[:, None]
    scale = np.abs(v).max()
    assert np.abs(central - v[1:-1]).max() < 2e-3 * scale


@pytest.mark.parametrize("run", ["still", "moving"])
def test_total_kinetic_energy_is_the_mass_matrix_quadratic_form(run, request):
    result = request.getfixturevalue(run)
    total = result.table(17, units="si")["total kinetic energy [J]"].to_numpy()
    p = pack(result.deck).linkage
    M, h = np.empty((L.NQ, L.NQ)), np.empty(L.NQ)
    expected = []
    for q, qd in zip(result.histories["q"], result.histories["qd"]):
        cl.mass_matrix(p, q, qd, M, h)
        expected.append(0.5 * qd @ M @ qd)
    np.testing.assert_allclose(total, expected, rtol=1e-9, atol=0)


def test_joint_torques_and_energies_add_up(moving):
    muscles = values(moving, 38)[:, :8]
    torque = values(moving, 15)
    parts = sum(values(moving, n) for n in (23, 24, 25, 26)) + muscles
    np.testing.assert_allclose(torque, parts, rtol=1e-12, atol=1e-9 * np.abs(torque).max())
    energy = values(moving, 16)
    parts = sum(values(moving, n) for n in (27, 28, 29)) + values(moving, 39)[:, :8]
    np.testing.assert_allclose(energy, parts, rtol=1e-12, atol=1e-9 * np.abs(energy).max())
    # the moving run exercises every component
    for n in (23, 24, 25, 26, 27, 28, 29):
        assert np.abs(values(moving, n)).max() > 1.0, n
    assert np.abs(muscles).max() > 1.0


@pytest.mark.parametrize("category", [28, 29, 39])
def test_absorbed_energies_never_decrease(moving, category):
    e = values(moving, category)
    assert e.max() > 0.1
    assert (np.diff(e, axis=0) >= -1e-12 * e.max()).all()


# --- accelerations and forces ----------------------------------------------------------------------


@pytest.mark.parametrize("category, name", [(46, "head"), (47, "chest"), (48, "hip")])
def test_free_fall_reads_one_g_down(still, category, name):
    row = still.table(category, units="english").iloc[0]
    got = [row[f"{name} x acceleration [g]"], row[f"{name} z acceleration [g]"],
           row[f"{name} resultant acceleration [g]"]]
    np.testing.assert_allclose(got, [0.0, 1.0, 1.0], rtol=0, atol=1e-9)


def test_head_chest_hip_accelerations_match_the_kernel_record(moving):
    """The MU record of the integrator (every step, inertial) resolved along the pitched vehicle axes."""
    mu = moving.histories["mu"][::moving.output_every]
    pitch = moving.vehicle[:, 6]
    c, s = np.cos(pitch), np.sin(pitch)
    for k, (category, name) in enumerate([(46, "head"), (47, "chest"), (48, "hip")]):
        t = moving.table(category, units="si")
        ax, az = mu[:, 2 * k], mu[:, 2 * k + 1]
        np.testing.assert_allclose(t[f"{name} x acceleration [m/s^2]"], ax * c - az * s, rtol=1e-10, atol=1e-9)
        np.testing.assert_allclose(t[f"{name} z acceleration [m/s^2]"], ax * s + az * c, rtol=1e-10, atol=1e-9)


def test_centre_of_mass_forces_add_up_to_gravity_and_the_head_force(moving):
    """Newton for the whole linkage: sum of m a (bodies and neck masses) = total weight + applied force."""
    p = pack(moving.deck).linkage
    _, _, acc = inertial_points(moving)
    m_upper = p[L.P_NECK_UPPER_FRACTION] * p[L.P_NECK_MASS]
    neck = m_upper * acc[:, cl.J_UPPER_NECK] + (p[L.P_NECK_MASS] - m_upper) * acc[:, cl.J_LOWER_NECK]
    total_mass = p[L.P_MASS:L.P_MASS + 8].sum() + p[L.P_NECK_MASS]
    rhs = head_force_in_head_axes(moving, HEAD_FX, HEAD_FZ) + np.array([0.0, total_mass * moving.gravity]) - neck
    pitch = moving.vehicle[:, 6]
    c, s = np.cos(pitch), np.sin(pitch)
    fx = values(moving, 30, "si").sum(axis=1)
    fz = values(moving, 31, "si").sum(axis=1)
    scale = np.abs(rhs).max()
    np.testing.assert_allclose(fx, rhs[:, 0] * c - rhs[:, 1] * s, rtol=0, atol=1e-9 * scale)
    np.testing.assert_allclose(fz, rhs[:, 0] * s + rhs[:, 1] * c, rtol=0, atol=1e-9 * scale)


def test_no_neck_force_in_free_fall(still):
    np.testing.assert_allclose(values(still, 5)[0], 0.0, rtol=0, atol=1e-6)


def test_neck_reaction_balances_the_neck_elements(moving):
    """Category 5 against the neck's own equations of motion (Lagrange, coordinates Ln and theta_n).

    Along e(thn): F . e = neck axial force (category 37) - m_u (a_j1 - g) . e; across it:
    F . n = (T1 - T2) / Ln - m_u (a_j1 - g) . n, with T1, T2 the torques of joints 1 and 2
    (category 15) and m_u the neck mass at the upper neck joint. The head applied force
    acts on the head, so category 5 must have taken it out.
    """
    p = pack(moving.deck).linkage
    _, _, acc = inertial_points(moving)
    q = moving.histories["q"]
    thn, ln = q[:, L.THN], q[:, L.LN]
    e = np.stack([np.cos(thn), -np.sin(thn)], axis=-1)
    n = np.stack([np.sin(thn), np.cos(thn)], axis=-1)
    inertia = p[L.P_NECK_UPPER_FRACTION] * p[L.P_NECK_MASS] * (acc[:, cl.J_UPPER_NECK] - [0.0, moving.gravity])
    t5 = moving.table(5, units="si")
    phi = moving.table(21, units="si")["neck angle [rad]"].to_numpy()    # thn - pitch
    fx, fz = t5["x force [N]"].to_numpy(), t5["z force [N]"].to_numpy()  # vehicle axes
    along = fx * np.cos(phi) - fz * np.sin(phi)
    across = fx * np.sin(phi) + fz * np.cos(phi)
    axial = moving.table(37, units="si")["neck axial force [N]"].to_numpy()
    torques = values(moving, 15, "si")
    np.testing.assert_allclose(t5["head-neck torque [N-m]"], torques[:, 0], rtol=1e-12, atol=0)
    scale = np.abs(t5["resultant force [N]"]).max()
    assert scale > 100.0
    np.testing.assert_allclose(along, axial - np.sum(inertia * e, axis=1), rtol=0, atol=1e-8 * scale)
    np.testing.assert_allclose(across, (torques[:, 0] - torques[:, 1]) / ln - np.sum(inertia * n, axis=1),
                               rtol=0, atol=1e-8 * scale)
    # the same force along the head axes i1 = -e(th1), k1 = -n(th1), from the head angle to the vehicle
    phi1 = moving.table(10, units="si")["head angle [rad]"].to_numpy()
    np.testing.assert_allclose(t5["axial force [N]"], -fx * np.cos(phi1) + fz * np.sin(phi1), rtol=0,
                               atol=1e-9 * scale)
    np.testing.assert_allclose(t5["shear force [N]"], -fx * np.sin(phi1) - fz * np.cos(phi1), rtol=0,
                               atol=1e-9 * scale)
    np.testing.assert_allclose(t5["resultant force [N]"], np.hypot(fx, fz), rtol=1e-12, atol=1e-9 * scale)


# --- units ---------------------------------------------------------------------------------------------


def unit_of(column):
    assert column.endswith("]") and " [" in column, column
    name, unit = column[:-1].rsplit(" [", 1)
    assert unit, column
    return name, unit


@pytest.mark.parametrize("category", OCCUPANT)
def test_units_agree_through_their_factors(moving, category):
    g = moving.gravity
    english = {"in": ("m", IN), "in/s": ("m/s", IN), "lb": ("N", LBF), "in-lb": (None, LBF * IN),
               "deg": ("rad", DEG), "deg/s": ("rad/s", DEG), "rad/s^2": ("rad/s^2", 1.0), "g": ("m/s^2", g)}
    metric = {"cm": ("m", 0.01), "cm/s": ("m/s", 0.01), "N": ("N", 1.0), "N-cm": (None, 0.01),
              "deg": ("rad", DEG), "deg/s": ("rad/s", DEG), "rad/s^2": ("rad/s^2", 1.0), "g": ("m/s^2", g)}
    si = moving.table(category, units="si")
    assert si.columns[0] == "time [ms]"
    for system, factors in (("english", english), ("metric", metric)):
        table = moving.table(category, units=system)
        assert list(table.columns[:1]) == ["time [ms]"]
        np.testing.assert_array_equal(table["time [ms]"], si["time [ms]"])
        assert len(table.columns) == len(si.columns)
        for col, si_col in zip(table.columns[1:], si.columns[1:]):
            name, unit = unit_of(col)
            si_name, si_unit = unit_of(si_col)
            assert name == si_name
            expected_unit, factor = factors[unit]
            if expected_unit is None:   # torque or energy
                expected_unit = "J" if "energy" in name else "N-m"
            assert si_unit == expected_unit, (col, si_col)
            np.testing.assert_allclose(table[col].to_numpy() * factor, si[si_col].to_numpy(), rtol=1e-12,
                                       atol=1e-12 * max(1.0, np.abs(si[si_col]).max()))


def english_unit(name):
    """The English unit a column's quantity calls for, from its name."""
    torque_sites = ("head-neck", "neck-upper torso", "upper spine", "lower spine", "hip", "knee", "shoulder",
                    "elbow", "shoulder link")
    if "energy" in name or "torque" in name or "moment" in name:
        return "in-lb"
    if name.endswith("muscle tension"):
        return "in-lb" if name[:-len(" muscle tension")] in torque_sites else "lb"
    if "force" in name:
        return "lb"
    if "angular acceleration" in name:
        return "rad/s^2"
    if "acceleration" in name:
        return "g"
    if "angular velocity" in name:
        return "deg/s"
    if "angle" in name:
        return "deg"
    if "velocity" in name or "rate" in name:
        return "in/s"
    return "in"


@pytest.mark.parametrize("category", OCCUPANT)
def test_column_units_follow_their_quantity(still, category):
    for col in still.table(category, units="english").columns[1:]:
        name, unit = unit_of(col)
        assert unit == english_unit(name), col


@pytest.mark.parametrize("category", OCCUPANT)
def test_tables_are_at_output_steps_only(still, category):
    with pytest.raises(ValueError, match=f"category {category} is tabulated at output steps only"):
        still.table(category, every_step=True)
    t = still.table(category)
    assert len(t) == len(still.histories["q"]) and np.isfinite(t.to_numpy()).all()


def test_acceleration_editing_applies_to_head_chest_and_hip():
    """Card 101 field 4 edits categories 46-48 as it edits category 1 (slide 12-7)."""

    d = tutorial_deck()
    d.controls.acceleration_edit_minimum = 0.5   # g: free fall's 0 g along x prints 0, 1 g along z stays
    t = mvma2d.simulate(d).table(46)
    assert (t["head x acceleration [g]"] == 0.0).all()
    assert t["head z acceleration [g]"].to_numpy() == pytest.approx(1.0, abs=1e-9)
