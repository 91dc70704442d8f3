"""Time-zero residuals of a posture and the nearest posture of approximate equilibrium (Module 7).

Slide 7-8: "the best measure of [the user's] success is probably the nearness
to zero of the values calculated by the model at time zero for body link
angular accelerations and upper-torso and hip resultant linear
accelerations". :func:`residuals` computes those, with the total contact
force against the body weight and the joint torques; :func:`solve_equilibrium`
moves the coordinates the user frees until they are as small as they can be.

Both evaluate the model's own equations (one call of the core at the start
time), with the vehicle held still by default: the occupant is to sit at rest
before the crash pulse begins. Coordinates are named as the deck's cards 301
and 303 name them: ``X2``, ``Z2``, the link angles by body (``head``,
``upper_torso``, ..., ``lower_arm``, ``neck``), ``neck_length``,
``shoulder_x``, ``shoulder_z``; values in the deck's units (deg, in or cm).
"""

from __future__ import annotations

import copy
import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from scipy.optimize import least_squares

from mvma2d.core import layout as L
from mvma2d.core import linkage as cl
from mvma2d.core import vehicle as cv
from mvma2d.deck import units
from mvma2d.deck.model import COORDINATE_NAMES, JOINT_NAMES, Deck, Table
from mvma2d.deck.validate import validate
from mvma2d.errors import DeckError
from mvma2d.io.cards import format_number
from mvma2d.pack import pack
from mvma2d.simulate import KernelRun, vehicle_history

#: the 14 coordinates by name, in the core's order (mvma2d.core.layout)
LINKS = COORDINATE_NAMES[L.TH1:L.THN + 1]
COORDINATES = COORDINATE_NAMES
#: what solve_equilibrium moves unless told: the upper torso, the torso and legs (slide 7-10), and the
#: arms with the shoulder coordinates, whose spring must carry the arms' weight. Not the neck length:
#: the neck spring's unstretched length is the initial one, so no initial length loads it.
DEFAULT_FREE = ("X2", "Z2", "upper_torso", "middle_torso", "lower_torso", "upper_leg", "lower_leg",
                "upper_arm", "lower_arm", "shoulder_x", "shoulder_z")
#: a link angular acceleration counts as (this length x it) against g in the least-squares sum [m]
_REFERENCE_LENGTH = 0.25


def get_coordinate(deck: Deck, name: str) -> float:
    """A card 301/303 coordinate of the deck by name, in the deck's units."""
    ini = deck.initial
    if name in LINKS:
        return float(ini.angles[LINKS.index(name)])
    attribute = _ATTRIBUTES.get(name)
    if attribute is None:
        raise KeyError(f"no coordinate {name!r}; coordinates are {', '.join(COORDINATES)}")
    return float(getattr(ini, attribute))


def set_coordinate(deck: Deck, name: str, value: float) -> None:
    """Set a coordinate by name (deck units), in place."""
    ini = deck.initial
    if name in LINKS:
        ini.angles[LINKS.index(name)] = float(value)
    elif name in _ATTRIBUTES:
        setattr(ini, _ATTRIBUTES[name], float(value))
    else:
        raise KeyError(f"no coordinate {name!r}; coordinates are {', '.join(COORDINATES)}")


_ATTRIBUTES = {"X2": "x2", "Z2": "z2", "neck_length": "neck_length", "shoulder_x": "shoulder_x",
               "shoulder_z": "shoulder_z"}


@dataclass
class Residuals:
    """The time-zero measures of slide 7-8 for one posture; forces and torques in the deck's
    output units (card 101), accelerations in g and rad/s^2.

    Attributes
    ----------
    angular_accelerations : dict
        Link name -> angular acceleration [rad/s^2].
    upper_torso_acceleration, hip_acceleration : numpy.ndarray
        (x, z) linear accelerations along the vehicle axes [g].
    upward_force : float
        Total external force on the occupant against the vehicle's -z (contacts, the head force and any
        other applied force; an ellipse pair is internal) [force].
    weight : float
        The occupant's weight [force].
    joint_torques : dict
        Joint name -> total torque [torque].
    contacts : pandas.DataFrame
        The interactions carrying force: names, deflection [length], normal force [force].
    qdd : numpy.ndarray
        The 14 generalized accelerations (SI), for solvers.
    point_accelerations : numpy.ndarray
        (17, 2) accelerations of the linkage points along the vehicle axes [g]
        (``mvma2d.core.linkage`` point order), with ``point_masses`` (17,) [kg].
    """

    angular_accelerations: dict
    upper_torso_acceleration: np.ndarray
    hip_acceleration: np.ndarray
    upward_force: float
    weight: float
    joint_torques: dict
    contacts: pd.DataFrame
    qdd: np.ndarray
    point_accelerations: np.ndarray = field(repr=False, default=None)
    point_masses: np.ndarray = field(repr=False, default=None)
    units: dict = field(default_factory=dict)

    @property
    def largest_angular_acceleration(self) -> tuple[str, float]:
        """(link, value) of the link angular acceleration of largest magnitude [rad/s^2]."""
        name = max(self.angular_accelerations, key=lambda k: abs(self.angular_accelerations[k]))
        return name, self.angular_accelerations[name]

    @property
    def force_ratio(self) -> float:
        """Total upward external force over body weight."""
        return self.upward_force / self.weight

    @property
    def head_on_neck(self) -> float:
        """Weight of the head and the upper neck mass [force]. The neck spring's unstretched length
        is the initial neck length (card 303), so at time zero the neck carries no axial force and
        this weight, along the neck, is not passed on to the seat: no posture changes that."""
        return float((self.point_masses[cl.CM_HEAD] + self.point_masses[cl.J_UPPER_NECK])
                     * self.weight / self.point_masses.sum())

    @property
    def supported_weight(self) -> float:
        """The weight the contacts can carry at time zero: body weight less :attr:`head_on_neck` [force]."""
        return self.weight - self.head_on_neck

    def table(self) -> pd.DataFrame:
        """Every measure as a row: measure, value, unit."""
        u = self.units
        rows = [(f"{k} angular acceleration", v, "rad/s^2") for k, v in self.angular_accelerations.items()]
        for name, a in (("upper torso", self.upper_torso_acceleration), ("hip", self.hip_acceleration)):
            rows += [(f"{name} x acceleration", a[0], "g"), (f"{name} z acceleration", a[1], "g"),
                     (f"{name} resultant acceleration", float(np.hypot(*a)), "g")]
        rows += [("total upward external force", self.upward_force, u.get("force", "")),
                 ("body weight", self.weight, u.get("force", "")),
                 ("upward force / weight", self.force_ratio, "ratio"),
                 ("weight less head on the unloaded neck", self.supported_weight, u.get("force", "")),
                 ("upward force / that", self.upward_force / self.supported_weight, "ratio")]
        rows += [(f"{k} torque", v, u.get("torque", "")) for k, v in self.joint_torques.items()]
        return pd.DataFrame(rows, columns=["measure", "value", "unit"])

    def summary(self) -> str:
        """One line: the largest link angular acceleration, the torso and hip accelerations, the force balance."""
        link, value = self.largest_angular_acceleration
        return (f"largest link angular acceleration {value:.3g} rad/s^2 ({link}); upper torso "
                f"{np.hypot(*self.upper_torso_acceleration):.3g} g, hip {np.hypot(*self.hip_acceleration):.3g} g; "
                f"upward force {self.upward_force:.1f} against weight {self.weight:.1f} {self.units.get('force', '')} "
                f"({100 * (self.force_ratio - 1):+.1f} %; {100 * (self.upward_force / self.supported_weight - 1):+.1f} % "
                f"of the {self.supported_weight:.1f} below the unloaded neck)")


class TimeZero:
    """Evaluates :class:`Residuals` for postures of one deck, quickly enough for a slider.

    The deck is copied and validated once; each evaluation sets the
    coordinates, packs the copy and runs the core for its first step.

    Parameters
    ----------
    deck : Deck
        Never modified.
    vehicle : {'still', 'deck'}
        'still' holds the vehicle at rest (no acceleration tables, no pitch
        rate); 'deck' keeps its prescribed motion at the start time.
    follow_natural_angles : bool
        Move each joint's natural angle with its relative angle, keeping the
        deck's initial joint preloads (zero when, as in Example 1, the posture
        starts at the natural angles).
    """

    def __init__(self, deck: Deck, *, vehicle: str = "still", follow_natural_angles: bool = False):
        if vehicle not in ("still", "deck"):
            raise ValueError(f"vehicle must be 'still' or 'deck', not {vehicle!r}")
        work = copy.deepcopy(deck)
        c = work.controls
        c.end_time = c.start_time + c.integration_step
        c.output_step = c.integration_step
        c.plot_step = c.integration_step
        if vehicle == "still":
            v = work.vehicle
            v.horizontal, v.vertical, v.pitch = Table(), Table(), Table()
            v.vx0 = v.vz0 = v.pitch_rate0 = 0.0
        errors = [i for i in validate(work) if i.severity == "error"]
        if errors:
            raise DeckError(errors)
        self.deck = work
        self.follow_natural_angles = follow_natural_angles
        self._natural = [j.natural_angle for j in deck.joints]
        self._psi0 = _relative_angles_deg(deck.initial.angles)
        system = deck.controls.output_units or deck.controls.units
        self.force_unit = units.to_si("force", system)
        self.torque_unit = units.to_si("torque", system)
        self.length_unit = units.to_si("length", system)
        self.labels = {k: units.label(k, system) for k in ("force", "torque", "length")}

    def posture(self, values: dict | None = None) -> Deck:
        """The working deck with ``values`` (name -> deck units) set, and natural angles if they follow."""
        for name, value in (values or {}).items():
            set_coordinate(self.deck, name, value)
        if self.follow_natural_angles:
            psi = _relative_angles_deg(self.deck.initial.angles)
            for j, joint in enumerate(self.deck.joints):
                joint.natural_angle = self._natural[j] + psi[j] - self._psi0[j]
        return self.deck

    def __call__(self, values: dict | None = None) -> Residuals:
        deck = self.posture(values)
        model = pack(deck)
        tc = model.time
        run = KernelRun(model, vehicle_history(model, tc.start + np.arange(3) * (0.5 * tc.step)))
        run.advance(0, 1)
        self.last_model, self.last_run = model, run     # for drawing what was evaluated
        first = {name: rows[0] for name, rows in run.histories(0).items()}
        q, qd, qdd = first["q"], first["qd"], first["qdd"]
        g = model.gravity
        pos, vel, acc = (np.empty((1, cl.NP, 2)) for _ in range(3))
        cl.point_motion(model.linkage, q[None].copy(), qd[None].copy(), qdd[None].copy(), pos, vel, acc)
        pitch = run.vehicle_half[0, cv.THETA]
        along = _along_vehicle(pitch)
        masses = np.zeros(cl.NP)
        cl.point_masses(model.linkage, masses)
        c = model.contacts
        out = first["contacts"]
        # every external force, whatever applied it; an ellipse pair's two sides cancel
        force = np.nan_to_num(first["applied"][:, [L.AP_FX, L.AP_FZ]]).sum(axis=0)
        rows = [(a, b, s, out[k, L.CO_DEFLECTION] / self.length_unit, out[k, L.CO_NORMAL] / self.force_unit)
                for k, (a, b, s) in enumerate(c.interaction_names()) if np.nan_to_num(out[k, L.CO_NORMAL]) > 0]
        torques = first["elements"][L.EL_JOINT:L.EL_JOINT + L.NJ * L.N_JOINT_COMPONENTS].reshape(L.NJ, -1).sum(axis=1)
        return Residuals(
            angular_accelerations={name: float(qdd[L.TH1 + i]) for i, name in enumerate(LINKS)},
            upper_torso_acceleration=along @ qdd[[L.X2, L.Z2]] / g,
            hip_acceleration=along @ acc[0, cl.J_HIP] / g,
            upward_force=float(-(along @ force)[1]) / self.force_unit,
            weight=float(masses.sum() * g) / self.force_unit,
            joint_torques={name: float(t) / self.torque_unit for name, t in zip(JOINT_NAMES, torques)},
            contacts=pd.DataFrame(rows, columns=["ellipse", "against", "segment",
                                                 f"deflection [{self.labels['length']}]",
                                                 f"normal force [{self.labels['force']}]"]),
            qdd=qdd.copy(), point_accelerations=acc[0] @ along.T / g, point_masses=masses, units=self.labels)


def settle(evaluate: TimeZero, free, duration: float = 0.3) -> dict:
    """Dynamic relaxation: run the still vehicle from the posture, holding the coordinates that are
    not free, and stop the motion whenever the kinetic energy passes a peak; returns the posture
    reached {name: value} [deck units].

    Kinetic damping finds the rest position through dead zones (a shoulder inside its sinus
    circle, arms in free fall) where a gradient search sees nothing to follow.
    """
    deck = copy.deepcopy(evaluate.posture({}))
    deck.controls.end_time = deck.controls.start_time + duration * 1e3
    model = pack(deck)
    # the card's contact friction ramps as given: settling seeks where the occupant rests, and a ramp
    # widened for the step (core.contact.stable_friction_speed) lets stuck contacts creep away from
    # it; kinetic damping removes whatever energy the steep ramp makes
    model.contacts.ellipses[:, L.CE_TANGENT_MASS] = math.inf
    tc = model.time
    run = KernelRun(model, vehicle_history(model, tc.start + np.arange(2 * tc.n_steps + 1) * (0.5 * tc.step)))
    held = np.array([name not in free for name in COORDINATES])
    q0 = run.q.copy()
    M, h = np.empty((L.NQ, L.NQ)), np.empty(L.NQ)
    previous = 0.0
    for step in range(tc.n_steps):
        run.advance(step, step + 1)
        if run.status[0] != L.ST_OK:
            break
        run.q[held] = q0[held]
        run.qd[held] = 0.0
        qd = run.qd
        cl.mass_matrix(model.linkage, run.q.copy(), qd.copy(), M, h)
        kinetic = 0.5 * qd @ M @ qd
        if kinetic < previous:          # past a peak: stop everything and fall again from here
            run.qd[:] = 0.0
            kinetic = 0.0
        previous = kinetic
    pitch = model.vehicle.theta0
    system = deck.controls.units
    length = units.to_si("length", system)
    q = run.q
    c, s_ = math.cos(pitch), math.sin(pitch)
    dx, dz = q[L.X2] - model.vehicle.x0, q[L.Z2] - model.vehicle.z0
    values = {"X2": (dx * c + dz * s_) / length, "Z2": (-dx * s_ + dz * c) / length,
              "neck_length": q[L.LN] / length, "shoulder_x": q[L.XS] / length, "shoulder_z": q[L.ZS] / length}
    values.update({name: math.degrees(q[L.TH1 + i] - pitch) for i, name in enumerate(LINKS)})
    return {name: values[name] for name in free}


def residuals(deck: Deck, *, vehicle: str = "still") -> Residuals:
    """The time-zero measures of slide 7-8 for the deck's initial posture (cards 301-304).

    Parameters
    ----------
    deck : Deck
    vehicle : {'still', 'deck'}
        Hold the vehicle at rest (default) or use its prescribed motion at the start.

    Returns
    -------
    Residuals
        Link angular accelerations [rad/s^2], upper torso and hip linear
        accelerations [g], total upward external force and body weight [force],
        joint torques [torque], the loaded contacts.
    """
    return TimeZero(deck, vehicle=vehicle)()


def _relative_angles_deg(angles) -> np.ndarray:
    q = np.zeros(L.NQ)
    q[L.TH1:L.THN + 1] = np.radians(angles)
    psi, psid = np.empty(L.NJ), np.empty(L.NJ)
    cl.relative_angles(q, np.zeros(L.NQ), psi, psid)
    return np.degrees(psi)


def _along_vehicle(pitch: float) -> np.ndarray:
    """Rows: the vehicle axes i_v = e(pitch), k_v = n(pitch) in inertial components."""
    c, s = math.cos(pitch), math.sin(pitch)
    return np.array([[c, -s], [s, c]])


@dataclass
class Equilibrium:
    """What :func:`solve_equilibrium` found."""

    deck: Deck                  # the input deck with the new initial posture (and natural angles)
    before: Residuals
    after: Residuals
    free: tuple
    changes: dict               # coordinate -> (before, after) [deck units]
    optimizer: object           # scipy.optimize.OptimizeResult

    def report(self) -> pd.DataFrame:
        """Residuals before and after, side by side."""
        a, b = self.before.table(), self.after.table()
        return pd.DataFrame({"measure": a["measure"], "before": a["value"], "after": b["value"], "unit": a["unit"]})


class SolveCancelled(Exception):
    """:func:`solve_equilibrium` stopped because its ``progress`` callback asked it to."""

    def __init__(self, evaluations: int):
        super().__init__(f"cancelled after {evaluations} evaluations")
        self.evaluations = evaluations


def solve_equilibrium(deck: Deck, free=DEFAULT_FREE, *, vehicle: str = "still",
                      follow_natural_angles: bool = False, max_angle_change: float = 20.0,
                      max_length_change: float | None = None, max_evaluations: int = 2000,
                      settle_time: float = 0.0, card_precision: bool = True,
                      progress: Callable[[int, float], bool | None] | None = None) -> Equilibrium:
    """The nearest posture, moving only ``free`` coordinates, that minimises the time-zero accelerations.

    Minimises, with ``scipy.optimize.least_squares``, the sum of squares of
    the nine link angular accelerations (each times 0.25 m, against g), the
    upper torso and hip linear accelerations [g], and the linear
    accelerations of every mass of the linkage weighted by its share of the
    body mass (so the whole body's force balance counts: the head on its
    neck spring and the arms on the shoulder springs carry a fifth of
    Example 1's weight), plus a small pull (1e-3 per degree or per 0.1 in)
    toward the starting posture so that of equally good postures the nearest
    wins.

    Parameters
    ----------
    deck : Deck
        Never modified.
    free : sequence of str
        Coordinates to move (see :data:`COORDINATES`); default :data:`DEFAULT_FREE`.
    vehicle : {'still', 'deck'}
        As in :func:`residuals`.
    follow_natural_angles : bool
        Move the natural angles with the posture (see :class:`TimeZero`); the
        returned deck then carries the new natural angles too.
    max_angle_change : float
        Bound on each angle's change [deg].
    max_length_change : float or None
        Bound on each length's change [deck length unit]; None takes 4 in (10 cm).
    max_evaluations : int
        Residual evaluations allowed.
    settle_time : float
        Before the least-squares search, let the free coordinates settle for
        this long [s] under kinetic damping (:func:`settle`); 0 does not.
    card_precision : bool
        Round the solved coordinates (and natural angles) to what an 8-column
        card field holds, so that the deck saves as cards exactly; the
        ``after`` residuals are those of the rounded posture.
    progress : callable, optional
        ``progress(evaluations, cost)`` after each residual evaluation of the search (cost: half
        the sum of squares); returning True stops it with :class:`SolveCancelled`.

    Returns
    -------
    Equilibrium
        The new deck, the residuals before and after, the changes.

    Raises
    ------
    SolveCancelled
        When ``progress`` asked to stop; the deck is not changed.
    """
    free = tuple(free)
    for name in free:
        if name not in COORDINATES:
            raise KeyError(f"cannot free {name!r}; coordinates are {', '.join(COORDINATES)}")
    if not free:
        raise ValueError("free names no coordinate to move")
    evaluate = TimeZero(deck, vehicle=vehicle, follow_natural_angles=follow_natural_angles)
    before = evaluate({})
    length_step = 0.1 if deck.controls.units == units.ENGLISH else 0.25
    if max_length_change is None:
        max_length_change = 4.0 if deck.controls.units == units.ENGLISH else 10.0
    is_angle = np.array([name in LINKS for name in free])
    scale = np.where(is_angle, 1.0, length_step)
    bound = np.where(is_angle, max_angle_change, max_length_change) / scale
    start = np.array([get_coordinate(deck, name) for name in free])
    if settle_time > 0:
        settled = settle(evaluate, free, settle_time)
        origin = np.array([settled[name] for name in free])
    else:
        origin = start
    g = 9.80665     # [m/s^2], only to make the sum dimensionless
    share = np.sqrt(before.point_masses / before.point_masses.sum())[:, None]

    def vector(r: Residuals, u: np.ndarray) -> np.ndarray:
        ang = np.array(list(r.angular_accelerations.values())) * _REFERENCE_LENGTH / g
        balance = 3.0 * (r.upward_force - r.supported_weight) / r.weight
        return np.concatenate([ang, r.upper_torso_acceleration, r.hip_acceleration,
                               (share * r.point_accelerations).ravel(), [balance], 1e-3 * u])

    count = [0]

    def fun(u):
        x = start + u * scale
        out = vector(evaluate(dict(zip(free, x))), u)
        count[0] += 1
        if progress is not None and progress(count[0], 0.5 * float(out @ out)):
            raise SolveCancelled(count[0])
        return out

    u0 = np.clip((origin - start) / scale, -bound, bound)
    solution = least_squares(fun, u0, bounds=(-bound, bound), diff_step=1e-3, max_nfev=max_evaluations)
    best = start + solution.x * scale
    if card_precision:
        best = np.array([float(format_number(v)) for v in best])
    after = evaluate(dict(zip(free, best)))
    out = copy.deepcopy(deck)
    for name, value in zip(free, best):
        set_coordinate(out, name, float(value))
    if follow_natural_angles:
        for joint, solved in zip(out.joints, evaluate.deck.joints):
            joint.natural_angle = solved.natural_angle
            if card_precision:
                joint.natural_angle = float(format_number(joint.natural_angle))
    return Equilibrium(out, before, after, free, {n: (float(a), float(b)) for n, a, b in zip(free, start, best)},
                       solution)
