"""The only bridge into the core: a Deck becomes flat float64/int64 arrays in SI.

Unit conversion happens here (and when result tables are made), nowhere else.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mvma2d.deck import units
from mvma2d.deck.model import Deck, Table

STANDARD_GRAVITY = {units.ENGLISH: 32.174, units.METRIC: 9.80665}  # ft/s^2, m/s^2 (slide 12-7)
FRAME_INERTIAL, FRAME_VEHICLE = 0, 1  # core.vehicle's frame flag


@dataclass
class TimeControl:
    """Times in seconds; counts of steps."""

    start: float
    end: float
    step: float
    output_every: int   # integration steps per output step
    plot_every: int
    n_steps: int


@dataclass
class VehicleArrays:
    """Prescribed vehicle motion for ``core.vehicle.vehicle_motion``, SI."""

    x_time: np.ndarray
    x_accel: np.ndarray
    z_time: np.ndarray
    z_accel: np.ndarray
    pitch_time: np.ndarray
    pitch_accel: np.ndarray
    frame: int
    a: float
    c: float
    x0: float
    vx0: float
    z0: float
    vz0: float
    theta0: float
    omega0: float


@dataclass
class Model:
    """Everything the core needs, in SI."""

    gravity: float          # m/s^2
    time: TimeControl
    vehicle: VehicleArrays


def gravity_si(deck: Deck) -> float:
    """Acceleration due to gravity [m/s^2] (card 101 field 3, 0 for the standard value)."""
    system = deck.controls.units
    g = deck.controls.gravity or STANDARD_GRAVITY[system]
    return g * units.to_si("gravity", system)


def _table(table: Table, factor: float) -> tuple[np.ndarray, np.ndarray]:
    if not table.times:  # no card: zero acceleration throughout
        return np.zeros(1), np.zeros(1)
    t = np.asarray(table.times, dtype=np.float64) * 1e-3
    with np.errstate(over="ignore"):  # an absurd value becomes inf; simulate reports it
        v = np.asarray(table.values, dtype=np.float64) * factor
    return np.ascontiguousarray(t), np.ascontiguousarray(v)


def time_control(deck: Deck) -> TimeControl:
    c = deck.controls
    step = c.integration_step * 1e-3
    n_steps = int(round((c.end_time - c.start_time) / c.integration_step))
    return TimeControl(c.start_time * 1e-3, c.end_time * 1e-3, step,
                       int(round(c.output_step / c.integration_step)),
                       int(round(c.plot_step / c.integration_step)), n_steps)


def vehicle_arrays(deck: Deck) -> VehicleArrays:
    v = deck.vehicle
    system = deck.controls.units
    g = gravity_si(deck)
    length = units.to_si("length", system)
    linear = {1: g, 2: units.to_si("acceleration", system)}
    pitch = {1: 1.0, 2: math.pi / 180.0}
    xt, xa = _table(v.horizontal, linear[v.horizontal_units])
    zt, za = _table(v.vertical, linear[v.vertical_units])
    pt, pa = _table(v.pitch, pitch[v.pitch_units])
    speed = units.to_si("vehicle_velocity", system)
    return VehicleArrays(
        xt, xa, zt, za, pt, pa,
        FRAME_INERTIAL if v.frame == 1 else FRAME_VEHICLE,
        v.accelerometer_x * length, v.accelerometer_z * length,
        v.x0 * length, v.vx0 * speed, v.z0 * length, v.vz0 * speed,
        math.radians(v.pitch0), v.pitch_rate0 * units.to_si("angular_velocity_rad", system),
    )


def pack(deck: Deck) -> Model:
    """Deck -> Model (SI arrays). The deck must have passed validation."""
    return Model(gravity_si(deck), time_control(deck), vehicle_arrays(deck))
