"""Categories 41 and 42: joint angles and the standard injury indicators against test values."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from mvma2d.core import layout as L
from mvma2d.deck import units
from mvma2d.post.checks import summary
from mvma2d.results.accelerations import (
    body_axis_accelerations,
    filtered_body_axis_accelerations,
    filtered_severity_indices,
    unfiltered_severity_indices,
)
from mvma2d.results.legs import femur_axial_load
from mvma2d.results.occupant import JOINTS, RunView

#: Figure 12-9, the eighteen standard indicators
INDICATORS = (
    "head frontal acceleration (A-P) [g]", "head vertical acceleration (S-I) [g]",
    "head resultant acceleration [g]", "head angular acceleration [rad/s^2]", "head injury criterion (HIC)",
    "face load on a deformable head ellipse [force]", "chest deflection of a deforming chest ellipse [length]",
    "chest load on a deforming chest ellipse [force]", "chest frontal acceleration (A-P) [g]",
    "chest vertical acceleration (S-I) [g]", "chest resultant acceleration, 3 ms average [g]",
    "chest frontal severity index (A-P)", "chest vertical severity index (S-I)", "chest resultant severity index",
    "pelvic horizontal acceleration [g]", "pelvic vertical acceleration [g]", "pelvic resultant acceleration [g]",
    "femur axial load at the sensor [force]",
)


def _intervals(found, scale=1e3) -> str:
    return "; ".join(f"{e.start * scale:g}-{e.end * scale:g}" for e in found)


def joint_angle_tests(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 41, Joint Relative Angle Comparisons Against Upper and Lower Test Values.

    One row per joint: the relative angle's maximum and minimum with their
    times, the high and low test values of cards 1200-1202, and the intervals
    above the high and below the low value as ``start-end`` in ms [angle in
    the table's unit; deg outside 'si'].
    """
    run = RunView(result, 41, every_step)
    out = result.deck.output
    t = result.time[:run.n]
    psi = run.relative_angles[0]
    factor = 1.0 if system == "si" else math.pi / 180.0
    label = "rad" if system == "si" else "deg"
    to_si = units.to_si("angle", result.deck.controls.units)
    rows = []
    for j, name in enumerate(JOINTS):
        high, low = out.angle_high[j] * to_si, out.angle_low[j] * to_si
        s = summary(t, psi[:, j], high, low)
        rows.append({"joint": name, f"maximum [{label}]": s["maximum"] / factor,
                     "time of maximum [ms]": s["time of maximum"] * 1e3, f"minimum [{label}]": s["minimum"] / factor,
                     "time of minimum [ms]": s["time of minimum"] * 1e3, f"high test [{label}]": high / factor,
                     f"low test [{label}]": low / factor, "above high [ms]": _intervals(s["above"]),
                     "below low [ms]": _intervals(s["below"])})
    return pd.DataFrame(rows)


def standard_indicator_tests(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 42, Standard List of Quantities to be Compared Against Test Values (Figure 12-9).

    One row per indicator with a test value (cards 1101-1102; 0 untested),
    from the filtered signal where cards 1103-1104 ask for it: the peak and
    its time, whether the test value was exceeded, and the intervals of
    exceedance (``start-end`` ms) for the time histories. Indicators 6-8 read
    the ellipses that have a material (the deformable ones) on the head and
    the upper torso: the magnitude of their summed contact force and the
    largest ellipse share of deflection among their interactions; indicator 18
    is the femur axial load of category 40 (its magnitude), which needs card
    1003. Loads and deflections are never filtered; they and their test
    values are in the deck's units (lb or N, in or cm), accelerations in g.
    """
    run = RunView(result, 42, every_step)
    out = result.deck.output
    measures = {}   # filtered? -> (accelerations, severity indices), each computed once
    rows = []
    for k, (name, test) in enumerate(zip(INDICATORS, out.test_values)):
        if not test:
            continue
        filtered = bool(out.test_filtered[k])
        if filtered not in measures:
            measures[filtered] = (
                (filtered_body_axis_accelerations if filtered else body_axis_accelerations)(result),
                (filtered_severity_indices if filtered else unfiltered_severity_indices)(result, "si")
                .set_index("measure")["value"])
        system = result.deck.controls.units
        label = name.replace("[force]", f"[{units.label('force', system)}]").replace(
            "[length]", f"[{units.label('length', system)}]")
        row = {"indicator": k + 1, "quantity": label, "filtered": filtered, "test value": test}
        t, x, scalar = _indicator(result, run, k, *measures[filtered])
        if t is None and isinstance(x, str):
            row.update({"peak": np.nan, "time of peak [ms]": np.nan, "exceeded": None, "intervals [ms]": x})
        elif scalar:
            row.update({"peak": x, "time of peak [ms]": np.nan, "exceeded": bool(x > test), "intervals [ms]": ""})
        else:
            s = summary(t, np.abs(x), test)
            row.update({"peak": s["maximum"], "time of peak [ms]": s["time of maximum"] * 1e3,
                        "exceeded": bool(s["above"]), "intervals [ms]": _intervals(s["above"])})
        rows.append(row)
    return pd.DataFrame(rows, columns=["indicator", "quantity", "filtered", "test value", "peak",
                                       "time of peak [ms]", "exceeded", "intervals [ms]"])


def _indicator(result, run, k, acc, severity):
    """(t, values, is_scalar) of indicator k (0-based) in SI (g for accelerations); t None and
    values a reason when it cannot be computed for this deck."""
    g = result.gravity
    t = result.step_time
    series = {0: ("head", 0), 1: ("head", 1), 2: ("head", 2), 8: ("chest", 0), 9: ("chest", 1),
              14: ("pelvis", 0), 15: ("pelvis", 1), 16: ("pelvis", 2)}
    if k in series:
        site, c = series[k]
        return t, acc[site][:, c] / g, False
    if k == 3:   # head angular acceleration, at the output steps (qdd is recorded there)
        return result.time[:run.n], run.qdd[:, L.TH1], False
    if k in (5, 6, 7):
        force, deflection = _deformable_ellipse(result, run, L.HEAD if k == 5 else L.UPPER_TORSO)
        if force is None:
            return None, "the deck has no deformable ellipse on the " + ("head" if k == 5 else "upper torso"), False
        kind, x = ("length", deflection) if k == 6 else ("force", force)
        return result.time[:run.n], x / units.to_si(kind, result.deck.controls.units), False
    if k == 17:
        if 40 not in result.categories:
            return None, "needs the femur sensor of card 1003", False
        t, axial = femur_axial_load(result)
        return t, axial / units.to_si("force", result.deck.controls.units), False
    scalars = {4: "head HIC", 10: "chest 3 ms average [g]", 11: "chest frontal (A-P) severity index",
               12: "chest vertical (S-I) severity index", 13: "chest resultant severity index"}
    if k in scalars:
        return None, float(severity[scalars[k]]), True
    return None, "not computed in this version", False


def _deformable_ellipse(result, run, body):
    """Summed force magnitude [N] on ``body``'s ellipses that have a material and their largest
    deflection share [m], at output steps; (None, None) when it has none. The forces are the
    applied force record's rows on those ellipses, whatever submodel applied them."""
    c, applied = run.model.contacts, run.model.applied
    names = list(result.deck.ellipses)
    chosen = {k for k, name in enumerate(names)
              if int(c.ellipses[k, L.CE_BODY]) == body and result.deck.ellipses[name].material}
    if not chosen:
        return None, None
    out = run.result.histories["contacts"][:run.n]
    record = np.nan_to_num(run.result.histories["applied"][:run.n])
    force, deflection = np.zeros((run.n, 2)), np.zeros(run.n)
    for row in np.flatnonzero(np.isin(applied.ellipse, list(chosen))):
        force += record[:, row, [L.AP_FX, L.AP_FZ]]
        k = applied.interaction[row]
        if k >= 0:
            share = L.CO_SECOND if applied.reaction[row] else L.CO_FIRST
            deflection = np.maximum(deflection, np.nan_to_num(out[:, k, share]))
    return np.hypot(force[:, 0], force[:, 1]), deflection


def _variable(result, system, category, column):
    """A recorded variable: column ``column`` (1 = the first after time) of a category's table.

    Returns (t [s], name, values), or (None, reason, None) when the table has no such column (the deck
    check knows the categories, only the run the widths).
    """
    table = result.table(category, units=system)
    if "time [ms]" not in table.columns or not 1 <= column < len(table.columns):
        return None, (f"no column {column} in category {category} (cards 1300-1401 number them from 1 after "
                      f"time; it has {len(table.columns) - 1})"), None
    return table["time [ms]"].to_numpy() * 1e-3, table.columns[column], table.iloc[:, column].to_numpy(float)


def type_a_comparisons(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 43, Individual Type A Comparisons: any recorded variable against high and low values.

    One row per card 1300 comparison, as category 41 does for the joint
    angles: the variable (its category and column name), extremes with times,
    the test values, and the intervals above high and below low (``start-end``
    ms). Values are in the table's units.
    """
    rows = []
    for c in result.deck.output.type_a:
        t, name, x = _variable(result, system, c.category, c.column)
        if t is None:  # the reason in place of the variable
            rows.append({"category": c.category, "variable": name, "high test": c.high, "low test": c.low})
            continue
        s = summary(t, x, c.high, c.low)
        rows.append({"category": c.category, "variable": name, "maximum": s["maximum"],
                     "time of maximum [ms]": s["time of maximum"] * 1e3, "minimum": s["minimum"],
                     "time of minimum [ms]": s["time of minimum"] * 1e3, "high test": c.high, "low test": c.low,
                     "above high [ms]": _intervals(s["above"]), "below low [ms]": _intervals(s["below"])})
    return pd.DataFrame(rows)


def type_b_comparisons(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 44, Individual Type B Comparisons: one recorded variable against another.

    For each card 1401 comparison and output time: both variables, their
    difference (first minus second) and which is larger, in the tables' units.
    """
    frames = []
    for k, c in enumerate(result.deck.output.type_b, start=1):
        t, first, x = _variable(result, system, c.category, c.column)
        t2, second, y = _variable(result, system, c.other_category, c.other_column)
        if t is None or t2 is None:  # one row with the reason in place of the variable
            frames.append(pd.DataFrame({"comparison": [k], "first": [first], "second": [second]}))
            continue
        frames.append(pd.DataFrame({"comparison": k, "time [ms]": t * 1e3, "first": first, "first value": x,
                                    "second": second, "second value": y, "difference": x - y,
                                    "larger": np.where(x > y, "first", np.where(x < y, "second", "equal"))}))
    if not frames:
        return pd.DataFrame(columns=["comparison", "time [ms]", "first", "first value", "second", "second value",
                                     "difference", "larger"])
    return pd.concat(frames, ignore_index=True)
