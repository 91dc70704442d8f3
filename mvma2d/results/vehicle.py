"""Category 1, Vehicle Response, and the crash pulse in slide 13-6's terms."""

from __future__ import annotations

import numpy as np
import pandas as pd

from mvma2d.core import vehicle as cv
from mvma2d.deck import units
from mvma2d.results.format import KMH, MPH, display_system, edit_accelerations, time_ms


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
