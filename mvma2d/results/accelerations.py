"""Head, chest and pelvis accelerations along their body axes, filtered and not, and the severity
indices from them (categories 6-9), from the MU record.

The original's MU file kept these at every integration step for the output
processor's filters and injury criteria; so does ours (``histories["mu"]``):
the inertial accelerations of the head and upper torso centres of mass and of
the hip joint, with the head, upper torso and lower torso angles.

Axes, as an accelerometer fixed in the body reads them (SAE J211 sense for an
upright occupant): A-P along ``n(th)``, forward (anterior) positive; S-I along
``-e(th)`` (the link line toward the feet), downward (inferior) positive.
The accelerations are kinematic, gravity not removed (free fall reads 1 g
along S-I for an upright body), as in categories 46-48.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from mvma2d.core import layout as L
from mvma2d.post.filters import martin_graham
from mvma2d.post.injury import covers_duration, hic, severity_index, three_ms
from mvma2d.results.format import edit_accelerations, time_ms

#: (name, MU column of the x acceleration, MU column of the body angle)
SITES = (("head", 0, L.MU_ANGLES), ("chest", 2, L.MU_ANGLES + 1), ("pelvis", 4, L.MU_ANGLES + 2))


def body_axis_accelerations(result) -> dict[str, np.ndarray]:
    """A-P, S-I and resultant acceleration of head, chest and pelvis at every step (n, 3) [m/s^2]."""
    mu = result.histories["mu"]
    out = {}
    for name, col, angle in SITES:
        ax, az, th = mu[:, col], mu[:, col + 1], mu[:, angle]
        ap = ax * np.sin(th) + az * np.cos(th)      # along n(th)
        si = -ax * np.cos(th) + az * np.sin(th)     # along -e(th)
        out[name] = np.stack([ap, si, np.hypot(ax, az)], axis=1)
    return out


def unfiltered_body_accelerations(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 6, Unfiltered Body Accelerations (Head, Chest, Pelvis).

    ``<site> A-P acceleration``, ``<site> S-I acceleration``, ``<site>
    resultant acceleration`` for head (centre of mass), chest (upper torso
    centre of mass) and pelvis (hip joint) [g; m/s^2 in 'si'], at output
    steps, or at every integration step with ``every_step``. Values below the
    acceleration edit minimum (card 101 field 4) print as zero.
    """
    return _table(result, system, every_step, body_axis_accelerations(result))


def _table(result, system, every_step, values) -> pd.DataFrame:
    rows = slice(None) if every_step else slice(None, None, result.output_every)
    g = result.gravity
    factor, label = (1.0, "m/s^2") if system == "si" else (g, "g")
    edit = result.deck.controls.acceleration_edit_minimum * g
    data = {"time [ms]": time_ms(result.step_time[rows])}
    for name, v in values.items():
        for c, what in enumerate(("A-P", "S-I", "resultant")):
            data[f"{name} {what} acceleration [{label}]"] = edit_accelerations(v[rows, c], edit) / factor
    return pd.DataFrame(data)


def filter_settings(result) -> tuple[float, float, int, str] | None:
    """Card 1004's Martin-Graham settings as the record allows them: (cutoff [Hz], termination [Hz], N, extension).

    Card 1004 gives the number of weights; an odd count (Example 1: 201) is read as the
    whole symmetric filter, 2N + 1 taps. Frequencies above the record's Nyquist frequency
    1 / (2 dt) cannot be represented: the termination is lowered to it, and a cut-off at or
    above it leaves nothing to filter (None is returned then).
    """
    out = result.deck.output
    if out.cutoff_frequency <= 0 or out.termination_frequency <= 0 or out.filter_weights <= 0:
        raise ValueError("filtered categories need card 1004: cut-off and termination frequencies and "
                         "the number of weights")
    nyquist = 0.5 / (result.deck.controls.integration_step * 1e-3)  # the deck's step: a record may hold one
    if out.cutoff_frequency >= nyquist:
        return None
    n = max(1, (int(out.filter_weights) - 1) // 2)
    extension = "mirror" if out.end_extension == 1 else "polar"
    return out.cutoff_frequency, min(out.termination_frequency, nyquist), n, extension


def filtered_body_axis_accelerations(result) -> dict[str, np.ndarray]:
    """:func:`body_axis_accelerations` through card 1004's Martin-Graham filter (resultant from the
    filtered components)."""
    raw = body_axis_accelerations(result)
    settings = filter_settings(result)
    if settings is None:   # the cut-off is above what the step resolves: nothing to remove
        return raw
    cutoff, termination, n, extension = settings
    dt = result.deck.controls.integration_step * 1e-3
    out = {}
    for name, v in raw.items():
        f = martin_graham(v[:, :2], dt, cutoff, termination, n, extension)
        out[name] = np.column_stack([f, np.hypot(f[:, 0], f[:, 1])])
    return out


def filtered_body_accelerations(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 7, Filtered Body Accelerations (Head, Chest, Pelvis).

    Category 6's A-P and S-I components through the Martin-Graham filter of
    card 1004 (:func:`filter_settings`), filtered over every integration step,
    and the resultant of the filtered components [g; m/s^2 in 'si'].
    """
    return _table(result, system, every_step, filtered_body_axis_accelerations(result))


def _severity_rows(result, values) -> pd.DataFrame:
    t = result.step_time
    if t.size < 2:  # a run stopped at its first step has no pulse to measure
        return pd.DataFrame(columns=["measure", "value", "t1 [ms]", "t2 [ms]"])
    g = result.gravity
    out = result.deck.output
    start = out.hic_start * 1e-3 if out.hic_start > 0 else t[0]
    end = out.hic_end * 1e-3 if out.hic_end > 0 else t[-1]
    span = (t >= start - 1e-12) & (t <= end + 1e-12)
    head = values["head"][:, 2] / g
    chest = values["chest"][:, 2] / g
    rows = []
    measurable = span.sum() >= 2  # a card 1003 interval holding under two recorded steps has no HIC
    for label, window in (("HIC", None), ("HIC15", 0.015), ("HIC36", 0.036)):
        h = hic(t[span], head[span], window) if measurable else None
        rows.append((f"head {label}", *((h.value, h.t1 * 1e3, h.t2 * 1e3) if h else (np.nan,) * 3)))
    rows.append(("head severity index", severity_index(t, head), np.nan, np.nan))
    for c, what in enumerate(("frontal (A-P)", "vertical (S-I)", "resultant")):   # Figure 12-9 items 12-14
        rows.append((f"chest {what} severity index", severity_index(t, values["chest"][:, c] / g), np.nan, np.nan))
    for label, method in (("average", "average"), ("clip", "cumulative")):
        # a run stopped within its first 3 ms has no 3 ms interval: the measure is undefined, not an error
        value = three_ms(t, chest, method=method) if covers_duration(t) else np.nan
        rows.append((f"chest 3 ms {label} [g]", value, np.nan, np.nan))
    return pd.DataFrame(rows, columns=["measure", "value", "t1 [ms]", "t2 [ms]"])


def unfiltered_severity_indices(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 8, Unfiltered Severity Indices: one row per measure.

    From the resultant head and chest accelerations of category 6 at every
    integration step, in g: head HIC over the card 1003 interval (whole run
    when blank) with no window, and HIC15 and HIC36, each with its t1 and t2;
    Gadd severity indices of the head resultant and of the chest's A-P, S-I
    and resultant accelerations (Figure 12-9 items 12-14); the chest's largest 3 ms average
    (the original's "3 msec average", Figure 12-9 item 11) and its 3 ms clip
    (the level exceeded for 3 ms in all, the modern limit's definition).
    """
    return _severity_rows(result, body_axis_accelerations(result))


def filtered_severity_indices(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """Category 9, Filtered Severity Indices: category 8 from the filtered accelerations of category 7."""
    return _severity_rows(result, filtered_body_axis_accelerations(result))
