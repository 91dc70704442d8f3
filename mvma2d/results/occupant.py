"""Occupant result tables: the linkage categories of Module 12 from the recorded histories.

Categories 5, 10-17, 21-32, 37-39 and 46-50, each a builder
``builder(result, system, every_step) -> DataFrame`` for
``mvma2d.results.registry.BUILDERS``. Every table starts with ``time [ms]``
and carries its unit in brackets in every column name. Units follow
``system``:

=============  ============  ============  ================
quantity       'english'     'metric'      'si'
=============  ============  ============  ================
length         in            cm            m
velocity       in/s          cm/s          m/s
force          lb            N             N
torque         in-lb         N-cm          N-m
energy         in-lb         N-cm          J
angle          deg           deg           rad
angular rate   deg/s         deg/s         rad/s
angular acc.   rad/s^2       rad/s^2       rad/s^2
linear acc.    g (deck's)    g (deck's)    m/s^2
=============  ============  ============  ================

The histories are recorded at output steps only, so every builder here
refuses ``every_step=True``. "Relative to the vehicle" means in vehicle
coordinates (axes i_v = e(pitch), k_v = n(pitch), origin the vehicle
origin), rates as the vehicle sees them (``mvma2d.results.frames``).
"""

from __future__ import annotations

from functools import cached_property

import numpy as np
import pandas as pd

from mvma2d.core import layout as L
from mvma2d.core import linkage as cl
from mvma2d.core import vehicle as cv
from mvma2d.deck.model import BODY_LABELS, JOINT_LABELS, MUSCLE_SITE_LABELS, MUSCLE_SITES
from mvma2d.results import frames
from mvma2d.results.format import edit_accelerations, time_ms, unit

#: the eight bodies in the tutorial's order (body b's angle is coordinate TH1 + b)
BODIES = BODY_LABELS
#: the nine link angles TH1..THN
LINKS = BODIES + ("neck",)
#: joint points 8-15 of mvma2d.core.linkage (category 13, 14)
JOINT_POINTS = ("upper neck", "lower neck", "upper spine", "lower spine", "hip", "knee", "shoulder", "elbow")
#: the eight body joints (relative angles, torques, energies), layout.py's order
JOINTS = JOINT_LABELS
#: the eleven muscle sites, in mvma2d.deck.model.MUSCLE_SITES order
SITES = MUSCLE_SITE_LABELS
assert len(SITES) == len(MUSCLE_SITES) == L.N_MUSCLE_SITE
#: quantity kind of each muscle site's tension
SITE_KINDS = ("torque",) * (L.MS_SHOULDER_LINK + 1) + ("force", "force")

class RunView:
    """One builder call's view of a Result: the histories, and what is derived from them, once."""

    def __init__(self, result, category: int, every_step: bool):
        if every_step:
            raise ValueError(f"category {category} is tabulated at output steps only")
        self.result = result
        h = result.histories
        self.q, self.qd, self.qdd = h["q"], h["qd"], h["qdd"]
        self.elements, self.energy = h["elements"], h["energy"]
        self.n = len(self.q)
        self.vehicle = result.vehicle[:self.n]

    @property
    def model(self):
        return self.result.model

    @property
    def linkage(self) -> np.ndarray:
        return self.model.linkage

    @cached_property
    def points(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Inertial position, velocity, acceleration (n, 17, 2) of the linkage points."""
        pos, vel, acc = (np.empty((self.n, cl.NP, 2)) for _ in range(3))
        cl.point_motion(self.linkage, np.ascontiguousarray(self.q), np.ascontiguousarray(self.qd),
                        np.ascontiguousarray(self.qdd), pos, vel, acc)
        return pos, vel, acc

    @cached_property
    def relative_angles(self) -> tuple[np.ndarray, np.ndarray]:
        """The eight relative joint angles and their rates (n, 8) [rad, rad/s]."""
        psi, psid = np.empty((self.n, L.NJ)), np.empty((self.n, L.NJ))
        for row in range(self.n):
            cl.relative_angles(self.q[row], self.qd[row], psi[row], psid[row])
        return psi, psid

    def link_angles(self, order: int) -> np.ndarray:
        """Link angles (order 0), rates (1) or accelerations (2) relative to the vehicle (n, 9)."""
        q = (self.q, self.qd, self.qdd)[order][:, L.TH1:L.THN + 1]
        pitch = self.vehicle[:, (cv.THETA, cv.OMEGA, cv.ALPHA)[order]]
        return q - pitch[:, None]

    def joint_component(self, component: int) -> np.ndarray:
        """Component ``component`` (0 elastic .. 4 muscle) of the eight joint torques (n, 8) [N-m]."""
        return self.elements[:, [L.EL_JOINT + L.N_JOINT_COMPONENTS * j + component for j in range(L.NJ)]]

    def joint_torques(self) -> np.ndarray:
        """Total torque at the eight joints (n, 8) [N-m]."""
        return sum(self.joint_component(c) for c in range(L.N_JOINT_COMPONENTS))

    def table(self, system: str, columns) -> pd.DataFrame:
        """A DataFrame from (name, kind, SI values) triples, time first."""
        data = {"time [ms]": time_ms(self.result.time[:self.n])}
        for name, kind, values in columns:
            factor, label = unit(kind, system, self.result.gravity)
            data[f"{name} [{label}]"] = np.asarray(values, dtype=np.float64) / factor
        return pd.DataFrame(data)


def _each(names, quantity: str, kind: str, values: np.ndarray) -> list:
    """One column per name from the columns of ``values`` (n, len(names))."""
    return [(f"{name} {quantity}".strip(), kind, values[:, i]) for i, name in enumerate(names)]


def _xz(names, quantity: str, kind: str, values: np.ndarray) -> list:
    """x and z columns per name from ``values`` (n, len(names), 2)."""
    return [(f"{name} {axis} {quantity}".strip(), kind, values[:, i, c])
            for i, name in enumerate(names) for c, axis in enumerate("xz")]


# ---------------------------------------------------------------------------
# Link angles and joint coordinates (categories 10-14, 49, 50)
# ---------------------------------------------------------------------------


def body_link_angles(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 10, Body Link Angles.

    ``<link> angle``: theta - pitch for the head, upper torso, middle torso,
    lower torso, upper leg, lower leg, upper arm, lower arm and neck [angle].
    """
    run = RunView(result, 10, every_step)
    return run.table(system, _each(LINKS, "angle", "angle", run.link_angles(0)))


def body_link_angular_velocities(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 11, Body Link Angular Velocities.

    ``<link> angular velocity``: theta_dot - pitch rate for the nine links of
    category 10 [angular velocity].
    """
    run = RunView(result, 11, every_step)
    return run.table(system, _each(LINKS, "angular velocity", "angular_velocity", run.link_angles(1)))


def body_link_angular_accelerations(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 12, Body Link Angular Accelerations.

    ``<link> angular acceleration``: theta_ddot - pitch acceleration for the
    nine links of category 10 [rad/s^2 in every system].
    """
    run = RunView(result, 12, every_step)
    return run.table(system, _each(LINKS, "angular acceleration", "angular_acceleration", run.link_angles(2)))


def body_joint_coordinates(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 13, Body Joint Coordinates.

    ``<joint> x``, ``<joint> z``: vehicle coordinates of the upper neck,
    lower neck, upper spine, lower spine, hip, knee, shoulder and elbow
    joints [length].
    """
    run = RunView(result, 13, every_step)
    pos = run.points[0][:, cl.J_UPPER_NECK:cl.J_ELBOW + 1]
    return run.table(system, _xz(JOINT_POINTS, "", "length", frames.relative_position(run.vehicle, pos)))


def body_joint_velocities(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 14, Body Joint Velocities.

    ``<joint> x velocity``, ``<joint> z velocity``: rates of the vehicle
    coordinates of category 13 as the vehicle sees them
    (``frames.relative_velocity``) [velocity].
    """
    run = RunView(result, 14, every_step)
    pos, vel, _ = run.points
    joints = slice(cl.J_UPPER_NECK, cl.J_ELBOW + 1)
    rel = frames.relative_velocity(run.vehicle, pos[:, joints], vel[:, joints])
    return run.table(system, _xz(JOINT_POINTS, "velocity", "velocity", rel))


def joint_relative_angles(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 49, Joint Relative Angles.

    ``<joint> angle``: the relative angles of the head-neck, neck-upper torso,
    upper spine, lower spine, hip, knee, shoulder and elbow joints (Module 2,
    ``mvma2d.core.linkage.relative_angles``) [angle].
    """
    run = RunView(result, 49, every_step)
    return run.table(system, _each(JOINTS, "angle", "angle", run.relative_angles[0]))


def joint_relative_angle_velocities(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 50, Joint Relative Angle Velocities.

    ``<joint> angular velocity``: rates of the eight relative angles of
    category 49 [angular velocity].
    """
    run = RunView(result, 50, every_step)
    return run.table(system, _each(JOINTS, "angular velocity", "angular_velocity", run.relative_angles[1]))


# ---------------------------------------------------------------------------
# Joint torques and absorbed energies (categories 15, 16, 23-29)
# ---------------------------------------------------------------------------


def body_joint_torques(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 15, Body Joint Torques.

    ``<joint> torque``: total torque at the eight joints of category 49,
    elastic + joint stop + friction + viscous + muscle (positive tends to
    increase the relative angle) [torque].
    """
    run = RunView(result, 15, every_step)
    return run.table(system, _each(JOINTS, "torque", "torque", run.joint_torques()))


def _torque_component(result, system, every_step, category, component, word) -> pd.DataFrame:
    run = RunView(result, category, every_step)
    return run.table(system, _each(JOINTS, f"{word} torque", "torque", run.joint_component(component)))


def joint_torque_elastic(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 23, Joint Torque Elastic Components: ``<joint> elastic torque`` [torque]."""
    return _torque_component(result, system, every_step, 23, L.JT_ELASTIC, "elastic")


def joint_torque_stop(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 24, Joint Torque Joint-Stop Components: ``<joint> joint-stop torque`` [torque]."""
    return _torque_component(result, system, every_step, 24, L.JT_STOP, "joint-stop")


def joint_torque_friction(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 25, Joint Torque Friction Components: ``<joint> friction torque`` [torque]."""
    return _torque_component(result, system, every_step, 25, L.JT_FRICTION, "friction")


def joint_torque_viscous(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 26, Joint Torque Viscosity Components: ``<joint> viscous torque`` [torque]."""
    return _torque_component(result, system, every_step, 26, L.JT_VISCOUS, "viscous")


def _joint_energies(run: RunView) -> dict[str, np.ndarray]:
    """Absorbed energy components (n, 8) [J] at the eight joints."""
    e = run.energy
    return {"joint-stop": run.elements[:, L.EL_STOP_ENERGY:L.EL_STOP_ENERGY + L.NJ],
            "friction": e[:, L.E_FRICTION:L.E_FRICTION + L.NJ],
            "viscous": e[:, L.E_VISCOUS:L.E_VISCOUS + L.NJ],
            "muscle": e[:, L.E_MUSCLE:L.E_MUSCLE + L.NJ]}


def body_joint_absorbed_energies(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 16, Body Joint Absorbed Energies.

    ``<joint> absorbed energy``: per joint of category 49, the energy its
    stops would absorb on unloading now plus the energy absorbed by its
    friction, viscous damper and muscle damper since the start [energy].
    """
    run = RunView(result, 16, every_step)
    return run.table(system, _each(JOINTS, "absorbed energy", "energy", sum(_joint_energies(run).values())))


def _energy_component(result, system, every_step, category, word) -> pd.DataFrame:
    run = RunView(result, category, every_step)
    return run.table(system, _each(JOINTS, f"{word} energy", "energy", _joint_energies(run)[word]))


def joint_energy_stop(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 27, Joint Absorbed Energy Joint Stop Components.

    ``<joint> joint-stop energy``: what the joint's stops would absorb on
    unloading from the largest penetration reached so far [energy].
    """
    return _energy_component(result, system, every_step, 27, "joint-stop")


def joint_energy_friction(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 28, Joint Absorbed Energy Friction Components: ``<joint> friction energy`` [energy]."""
    return _energy_component(result, system, every_step, 28, "friction")


def joint_energy_viscous(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 29, Joint Absorbed Energy Viscosity Components: ``<joint> viscous energy`` [energy]."""
    return _energy_component(result, system, every_step, 29, "viscous")


# ---------------------------------------------------------------------------
# Kinetic energies and centre of mass loads (categories 17, 30-32)
# ---------------------------------------------------------------------------


def body_kinetic_energies(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 17, Body Kinetic Energies.

    ``<body> kinetic energy``: 1/2 m |v_cm|^2 + 1/2 I theta_dot^2 (inertial)
    for the eight bodies; ``neck kinetic energy``: 1/2 m |v|^2 of the neck
    mass (card 201), which the linkage carries as point masses at the upper
    and lower neck joints; ``total kinetic energy``: their sum, the
    kinetic energy 1/2 qd^T M qd of the whole linkage [energy].
    """
    run = RunView(result, 17, every_step)
    p = run.linkage
    vel = run.points[1]
    mass = p[L.P_MASS:L.P_MASS + L.NB]
    inertia = p[L.P_INERTIA:L.P_INERTIA + L.NB]
    bodies = 0.5 * mass * np.sum(vel[:, :L.NB] ** 2, axis=-1) + 0.5 * inertia * run.qd[:, L.TH1:L.TH8 + 1] ** 2
    masses = np.zeros(cl.NP)
    cl.point_masses(p, masses)
    neck_points = [cl.J_UPPER_NECK, cl.J_LOWER_NECK]
    neck = 0.5 * np.sum(masses[neck_points] * np.sum(vel[:, neck_points] ** 2, axis=-1), axis=-1)
    columns = _each(BODIES, "kinetic energy", "energy", bodies)
    columns += [("neck kinetic energy", "energy", neck),
                ("total kinetic energy", "energy", bodies.sum(axis=1) + neck)]
    return run.table(system, columns)


def _cm_forces(run: RunView) -> np.ndarray:
    """m a of each body's centre of mass along the vehicle axes (n, 8, 2) [N]."""
    acc = run.points[2][:, :L.NB]
    return run.linkage[L.P_MASS:L.P_MASS + L.NB, None] * frames.components_along_vehicle(run.vehicle, acc)


def center_of_mass_x_forces(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 30, Center of Mass X-Component Forces.

    ``<body> x force``: the net force m a on each of the eight bodies'
    centre of mass (inertial acceleration) along the vehicle x axis [force].
    """
    run = RunView(result, 30, every_step)
    return run.table(system, _each(BODIES, "x force", "force", _cm_forces(run)[..., 0]))


def center_of_mass_z_forces(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 31, Center of Mass Z-Component Forces.

    ``<body> z force``: as category 30, along the vehicle z axis [force].
    """
    run = RunView(result, 31, every_step)
    return run.table(system, _each(BODIES, "z force", "force", _cm_forces(run)[..., 1]))


def center_of_mass_moments(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 32, Center of Mass Resultant Moments.

    ``<body> moment``: I theta_ddot (inertial angular acceleration) of each of
    the eight bodies about its centre of mass [torque].
    """
    run = RunView(result, 32, every_step)
    moments = run.linkage[L.P_INERTIA:L.P_INERTIA + L.NB] * run.qdd[:, L.TH1:L.TH8 + 1]
    return run.table(system, _each(BODIES, "moment", "torque", moments))


# ---------------------------------------------------------------------------
# Neck, shoulder and muscles (categories 5, 21, 22, 37-39)
# ---------------------------------------------------------------------------


def applied_forces_on(run: RunView, body: int) -> np.ndarray:
    """Sum of every external force applied to ``body`` at each output row (n, 2), inertial [N].

    Read from the applied force record (``histories["applied"]``, rows named by
    ``Model.applied``), so it holds whatever submodel applied them: contacts, the head
    force of cards 605, 606, and any other.
    """
    rows = run.model.applied.on(body)
    applied = run.result.histories["applied"][:run.n][:, rows]
    return np.nan_to_num(applied[..., [L.AP_FX, L.AP_FZ]]).sum(axis=1)


def neck_reaction_forces(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 5, Neck Reaction Forces.

    The force the neck exerts on the head at the upper neck joint,
    F = m_head (a_head - g) - F_applied with g = (0, +g) (z down), a_head the
    inertial acceleration of the head centre of mass and F_applied every external
    force on the head (:func:`applied_forces_on`: its contacts, category 4, and the
    head applied force of cards 605, 606):

    ``x force``, ``z force``: F along the vehicle x and z axes [force];
    ``axial force``: F . i1, ``shear force``: F . k1, along the head axes
    i1 = -e(th1), k1 = -n(th1) [force]; ``resultant force``: |F| [force];
    ``head-neck torque``: the total torque of joint 1 (category 15) [torque].
    """
    run = RunView(result, 5, every_step)
    acc = run.points[2][:, cl.CM_HEAD]
    gravity = np.array([0.0, result.gravity])
    force = run.linkage[L.P_MASS + L.HEAD] * (acc - gravity) - applied_forces_on(run, L.HEAD)
    along = frames.components_along_vehicle(run.vehicle, force)
    cos, sin = np.cos(run.q[:, L.TH1]), np.sin(run.q[:, L.TH1])
    axial = -force[:, 0] * cos + force[:, 1] * sin    # i1 = (-cos, sin)
    shear = -force[:, 0] * sin - force[:, 1] * cos    # k1 = (-sin, -cos)
    return run.table(system, [
        ("x force", "force", along[:, 0]), ("z force", "force", along[:, 1]),
        ("axial force", "force", axial), ("shear force", "force", shear),
        ("resultant force", "force", np.hypot(force[:, 0], force[:, 1])),
        ("head-neck torque", "torque", run.joint_torques()[:, 0]),
    ])


def neck_joint_coordinates(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 21, Neck Joint Coordinates.

    ``neck angle``: theta_n - pitch [angle]; ``neck length``: Ln [length];
    ``neck elongation``: Ln - Ln0, Ln0 its value in the first row [length];
    ``neck angular velocity``: theta_n_dot - pitch rate [angular velocity];
    ``neck length rate``: dLn/dt [velocity].
    """
    run = RunView(result, 21, every_step)
    length = run.q[:, L.LN]
    return run.table(system, [
        ("neck angle", "angle", run.link_angles(0)[:, L.THN - L.TH1]),
        ("neck length", "length", length),
        ("neck elongation", "length", length - length[0]),
        ("neck angular velocity", "angular_velocity", run.link_angles(1)[:, L.THN - L.TH1]),
        ("neck length rate", "velocity", run.qd[:, L.LN]),
    ])


def shoulder_joint_coordinates(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 22, Shoulder Joint Coordinates.

    ``shoulder xs``, ``shoulder zs``: the shoulder joint from its rest point
    along the upper torso axes [length]; ``shoulder excursion``:
    r = hypot(xs, zs) [length]; ``shoulder link angle``: atan2(zs, xs)
    [angle]; ``shoulder xs rate``, ``shoulder zs rate`` [velocity].
    """
    run = RunView(result, 22, every_step)
    xs, zs = run.q[:, L.XS], run.q[:, L.ZS]
    return run.table(system, [
        ("shoulder xs", "length", xs), ("shoulder zs", "length", zs),
        ("shoulder excursion", "length", np.hypot(xs, zs)),
        ("shoulder link angle", "angle", np.arctan2(zs, xs)),
        ("shoulder xs rate", "velocity", run.qd[:, L.XS]),
        ("shoulder zs rate", "velocity", run.qd[:, L.ZS]),
    ])


def neck_and_shoulder_forces(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 37, Neck and Shoulder Forces.

    ``neck spring force``, ``neck damper force``, ``neck muscle force`` and
    their sum ``neck axial force`` along the neck (positive lengthens)
    [force]; ``shoulder spring x force``, ``shoulder spring z force``,
    ``shoulder damper x force``, ``shoulder damper z force`` along the upper
    torso axes, and ``shoulder resultant force``, the magnitude of spring +
    damper (the excursion muscle excluded) [force].
    """
    run = RunView(result, 37, every_step)
    el = run.elements
    neck = el[:, [L.EL_NECK_SPRING, L.EL_NECK_DAMPER, L.EL_NECK_MUSCLE]]
    sh = el[:, L.EL_SHOULDER:L.EL_SHOULDER + 4]
    return run.table(system, _each(("neck spring", "neck damper", "neck muscle"), "force", "force", neck) + [
        ("neck axial force", "force", neck.sum(axis=1)),
        ("shoulder spring x force", "force", sh[:, 0]), ("shoulder spring z force", "force", sh[:, 1]),
        ("shoulder damper x force", "force", sh[:, 2]), ("shoulder damper z force", "force", sh[:, 3]),
        ("shoulder resultant force", "force", np.hypot(sh[:, 0] + sh[:, 2], sh[:, 1] + sh[:, 3])),
    ])


def muscle_tension_forces(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 38, Muscle Tension Forces.

    ``<site> muscle tension`` for the eleven sites of
    ``mvma2d.deck.model.MUSCLE_SITES``: the eight joints and the shoulder
    link [torque], the shoulder excursion and the neck axial muscle [force].
    """
    run = RunView(result, 38, every_step)
    tension = run.elements[:, L.EL_MUSCLE_TENSION:L.EL_MUSCLE_TENSION + L.N_MUSCLE_SITE]
    return run.table(system, [(f"{site} muscle tension", kind, tension[:, k])
                              for k, (site, kind) in enumerate(zip(SITES, SITE_KINDS))])


def muscle_energies(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 39, Muscle Tension Energy Absorption.

    ``<site> muscle energy``: energy absorbed by the damper of each of the
    eleven muscle sites of category 38 since the start [energy].
    """
    run = RunView(result, 39, every_step)
    energy = run.energy[:, L.E_MUSCLE:L.E_MUSCLE + L.N_MUSCLE_SITE]
    return run.table(system, _each(SITES, "muscle energy", "energy", energy))


# ---------------------------------------------------------------------------
# Head, chest and hip motion (categories 46-48)
# ---------------------------------------------------------------------------


def _point_motion(result, system, every_step, category, point, name) -> pd.DataFrame:
    run = RunView(result, category, every_step)
    pos, vel, acc = (a[:, point] for a in run.points)
    rel = frames.relative_position(run.vehicle, pos)
    rate = frames.relative_velocity(run.vehicle, pos, vel)
    along = frames.components_along_vehicle(run.vehicle, acc)
    # acceleration editing (card 101 field 4, slide 12-7), as in category 1: each printed value
    edit = result.deck.controls.acceleration_edit_minimum * result.gravity
    resultant = edit_accelerations(np.hypot(along[:, 0], along[:, 1]), edit)
    along = edit_accelerations(along, edit)
    return run.table(system, [
        (f"{name} x", "length", rel[:, 0]), (f"{name} z", "length", rel[:, 1]),
        (f"{name} x velocity", "velocity", rate[:, 0]), (f"{name} z velocity", "velocity", rate[:, 1]),
        (f"{name} x acceleration", "acceleration", along[:, 0]),
        (f"{name} z acceleration", "acceleration", along[:, 1]),
        (f"{name} resultant acceleration", "acceleration", resultant),
    ])


def head_motion(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 46, Head Center-of-Gravity Motion.

    ``head x``, ``head z``: the head centre of mass in vehicle coordinates
    [length]; ``head x velocity``, ``head z velocity``: their rates as the
    vehicle sees them [velocity]; ``head x acceleration``, ``head z
    acceleration``: its inertial acceleration (gravity not removed: free
    fall reads 1 g along z) resolved along the vehicle axes, and ``head
    resultant acceleration``, its magnitude [g; m/s^2 in 'si']; values below the
    acceleration edit minimum (card 101 field 4) print as zero, as in category 1.
    """
    return _point_motion(result, system, every_step, 46, cl.CM_HEAD, "head")


def chest_motion(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 47, Chest Center-of-Gravity Motion: the upper torso centre of mass, columns
    ``chest ...`` as category 46."""
    return _point_motion(result, system, every_step, 47, cl.CM_UPPER_TORSO, "chest")


def hip_motion(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 48, Hip Motion: the hip joint, columns ``hip ...`` as category 46."""
    return _point_motion(result, system, every_step, 48, cl.J_HIP, "hip")

