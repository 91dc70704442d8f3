"""Result tables: one builder per output category, SI histories in, pandas out.

Columns carry their unit in brackets; time is in ms. Units follow the deck's
output system (card 101 field 2, or its input system), or SI on request.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from mvma2d.core import vehicle as cv
from mvma2d.deck import units
from mvma2d.results.occupant import (
    body_joint_absorbed_energies,
    body_joint_coordinates,
    body_joint_torques,
    body_joint_velocities,
    body_kinetic_energies,
    body_link_angles,
    body_link_angular_accelerations,
    body_link_angular_velocities,
    center_of_mass_moments,
    center_of_mass_x_forces,
    center_of_mass_z_forces,
    chest_motion,
    head_motion,
    hip_motion,
    joint_energy_friction,
    joint_energy_stop,
    joint_energy_viscous,
    joint_relative_angle_velocities,
    joint_relative_angles,
    joint_torque_elastic,
    joint_torque_friction,
    joint_torque_stop,
    joint_torque_viscous,
    muscle_energies,
    muscle_tension_forces,
    neck_and_shoulder_forces,
    neck_joint_coordinates,
    neck_reaction_forces,
    shoulder_joint_coordinates,
)

MPH = 0.44704      # m/s
KMH = 1.0 / 3.6    # m/s


def display_system(deck, requested) -> str:
    """'english', 'metric' or 'si' for a table request (None takes the deck's)."""
    if requested is None:
        system = deck.controls.output_units or deck.controls.units
        return "english" if system == units.ENGLISH else "metric"
    req = str(requested).lower()
    if req not in ("english", "metric", "si"):
        raise ValueError(f"units {requested!r}: expected 'english', 'metric' or 'si'")
    return req


def edit_accelerations(values: np.ndarray, minimum_si: float) -> np.ndarray:
    """Acceleration editing (slide 12-7): magnitudes below the minimum print as zero."""
    out = values.copy()
    if minimum_si > 0:
        out[np.abs(out) < minimum_si] = 0.0
    return out


def time_ms(seconds: np.ndarray) -> np.ndarray:
    """Times in ms, free of the float noise of step counting (175 * 0.001 s is not 0.175 s)."""
    return np.round(seconds * 1e3, 9)


def vehicle_response(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 1 as Figure 13-18 prints it (or at every integration step)."""
    v = result.step_vehicle if every_step else result.vehicle
    seconds = result.step_time if every_step else result.time
    g = result.gravity
    edit = result.deck.controls.acceleration_edit_minimum * g
    if system == "si":
        length, lu, speed, su, vspeed, vsu, acc, au = 1.0, "m", 1.0, "m/s", 1.0, "m/s", 1.0, "m/s^2"
        angle, angu = 1.0, "rad"
    else:
        sysno = units.ENGLISH if system == "english" else units.METRIC
        length, lu = units.to_si("length", sysno), units.label("length", sysno)
        speed, su = (MPH, "mph") if system == "english" else (KMH, "km/h")
        vspeed, vsu = units.to_si("vehicle_velocity", sysno), units.label("vehicle_velocity", sysno)
        acc, au = g, "g"
        angle, angu = np.pi / 180.0, "deg"
    cols = {
        "time [ms]": time_ms(seconds),
        f"horizontal displacement [{lu}]": v[:, cv.X] / length,
        f"horizontal velocity [{su}]": v[:, cv.VX] / speed,
        f"horizontal acceleration [{au}]": edit_accelerations(v[:, cv.AX], edit) / acc,
        f"vertical displacement [{lu}]": v[:, cv.Z] / length,
        f"vertical velocity [{vsu}]": v[:, cv.VZ] / vspeed,
        f"vertical acceleration [{au}]": edit_accelerations(v[:, cv.AZ], edit) / acc,
        f"pitch angle [{angu}]": v[:, cv.THETA] / angle,
        "pitch velocity [rad/s]": v[:, cv.OMEGA],
        "pitch acceleration [rad/s^2]": v[:, cv.ALPHA],
    }
    return pd.DataFrame(cols)


from mvma2d.results import accelerations, checks, input_summary, interior, legs  # noqa: E402  (they build on the helpers above)

#: category -> builder(result, system, every_step) -> DataFrame
BUILDERS = {
    0: input_summary.input_summary,
    1: vehicle_response,
    2: interior.region_parameters,
    3: interior.segment_movement,
    4: interior.contact_interactions,
    6: accelerations.unfiltered_body_accelerations,
    7: accelerations.filtered_body_accelerations,
    8: accelerations.unfiltered_severity_indices,
    9: accelerations.filtered_severity_indices,
    5: neck_reaction_forces,
    10: body_link_angles,
    11: body_link_angular_velocities,
    12: body_link_angular_accelerations,
    13: body_joint_coordinates,
    14: body_joint_velocities,
    15: body_joint_torques,
    16: body_joint_absorbed_energies,
    17: body_kinetic_energies,
    21: neck_joint_coordinates,
    22: shoulder_joint_coordinates,
    23: joint_torque_elastic,
    24: joint_torque_stop,
    25: joint_torque_friction,
    26: joint_torque_viscous,
    27: joint_energy_stop,
    28: joint_energy_friction,
    29: joint_energy_viscous,
    30: center_of_mass_x_forces,
    31: center_of_mass_z_forces,
    32: center_of_mass_moments,
    37: neck_and_shoulder_forces,
    38: muscle_tension_forces,
    39: muscle_energies,
    40: legs.femur_and_tibia_loads,
    46: head_motion,
    47: chest_motion,
    48: hip_motion,
    49: joint_relative_angles,
    50: joint_relative_angle_velocities,
    41: checks.joint_angle_tests,
    42: checks.standard_indicator_tests,
    43: checks.type_a_comparisons,
    44: checks.type_b_comparisons,
}


def crash_pulse(result) -> dict:
    """The pulse as slide 13-6 describes it: impact velocity, delta-V, peak acceleration, crush.

    From the vehicle motion at every integration step, in the deck's output
    units (velocity in mph or km/h, crush in in or cm).
    """
    t = vehicle_response(result, display_system(result.deck, None), every_step=True)
    x, v, a = t.columns[1], t.columns[2], t.columns[3]
    k = int(t[a].abs().to_numpy().argmax())
    return {
        "impact velocity": float(t[v].iloc[0]),
        "delta-V": float(t[v].iloc[0] - t[v].min()),
        "peak acceleration": float(t[a].iloc[k]),
        "peak time": float(t["time [ms]"].iloc[k]),
        "crush": float(t[x].max() - t[x].iloc[0]),
        "velocity unit": v.split("[")[1].rstrip("]"),
        "length unit": x.split("[")[1].rstrip("]"),
    }
