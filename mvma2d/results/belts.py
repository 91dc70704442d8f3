"""The belt pages of category 4 (Module 12; Figure 13-33) and the belts' peaks for the summary."""

from __future__ import annotations

import numpy as np
import pandas as pd

from mvma2d.core import layout as L
from mvma2d.results import categories
from mvma2d.results.format import time_ms, unit
from mvma2d.results.occupant import RunView

#: the file the belt pages are written to, beside category 4's
CSV_NAME = f"{categories.slug(4)}_belts.csv"
#: the torso link each belt attaches to, in the page heading's words
_LINKS = {1: "UPPER TORSO", 2: "MIDDLE TORSO", 3: "LOWER TORSO", -1: "NO"}


def belt_outputs(result, belt: int) -> np.ndarray:
    """The recorded outputs (n, N_BELT_OUT) of belt page ``belt``, SI, ``BO_*`` columns."""
    start = L.EL_BELT + L.N_BELT_OUT * belt
    return result.histories["elements"][:, start:start + L.N_BELT_OUT]


def page_heading(result, belt: int) -> str:
    """Figure 13-33's heading of a belt page: the belt, its webbing, its link (no link material:
    attachments are rigid)."""
    b = result.model.belts
    link = _LINKS[b.bodies[belt]]
    return f"CONTACT FORCE FOR {b.names[belt].upper()} MADE OF {b.materials[belt]} VS. {link} LINK MADE OF"


def belt_forces(result, system: str, every_step: bool = False) -> pd.DataFrame:
    """The belt pages of category 4, one row per simulated belt and output time.

    Columns, as Figure 13-33 prints them: ``belt`` (``lap belt``, ``upper torso belt``,
    ``lower torso belt``, or the advanced system's segments ``B1 upper torso belt`` to
    ``B7 upper anchor belt``), ``webbing``; ``deflection`` [length]: the elongation of its
    webbing beyond the unstretched length, negative while slack (a segment paired with others
    into one piece of webbing prints the piece's); ``strain`` (elongation over the unstretched
    length); ``deflection rate`` [velocity]; ``ring equilibrium tension`` [force]: the pull on
    the segment's ring of its segments other than the ring strap, which the strap (or the
    vehicle, for a fixed ring) balances, 0 without a ring; ``unadjusted tension``, ``tension adjustment`` (interbelt options 2 and 3),
    ``resultant force`` [force] (a broken three-belt belt's tension falls along its failure ramp);
    ``resultant heading`` [deg]: the angle of the line from its anchor (or ring) to its body end
    in the vehicle frame (for the lap belt, of the force's reverse), 0 without tension;
    ``absorbed energy`` [energy]: what a complete unloading from the largest elongation so far
    would leave absorbed, (1 - R) A_L where the G/R unloading applies (Figure 13-33 prints it
    once, on the first row after the turnaround: 3428.47 in-lb at 75 ms, the same quantity).
    """
    run = RunView(result, 4, every_step)
    lf, ll = unit("length", system, result.gravity)
    vf, vl = unit("velocity", system, result.gravity)
    ff, fl = unit("force", system, result.gravity)
    ef, el = unit("energy", system, result.gravity)
    t = time_ms(result.time[:run.n])
    frames_ = []
    belts = result.model.belts
    for b in belts.active:
        o = belt_outputs(result, b)[:run.n]
        tension = o[:, L.BO_TENSION] / ff
        frames_.append(pd.DataFrame({
            "belt": belts.names[b], "webbing": belts.materials[b], "time [ms]": t,
            f"deflection [{ll}]": o[:, L.BO_DEFLECTION] / lf,
            "strain": o[:, L.BO_DEFLECTION] / belts.lengths[b],
            f"deflection rate [{vl}]": o[:, L.BO_RATE] / vf,
            f"ring equilibrium tension [{fl}]": o[:, L.BO_RING_TENSION] / ff,
            f"unadjusted tension [{fl}]": o[:, L.BO_UNADJUSTED] / ff,
            f"tension adjustment [{fl}]": o[:, L.BO_ADJUSTMENT] / ff, f"resultant force [{fl}]": tension,
            "resultant heading [deg]": np.degrees(o[:, L.BO_HEADING]),
            f"absorbed energy [{el}]": o[:, L.BO_ABSORBED] / ef,
        }))
    if not frames_:
        return pd.DataFrame({"belt": [], "webbing": [], "time [ms]": []})
    return pd.concat(frames_, ignore_index=True)


def peak_tensions(result) -> dict[str, tuple[float, float]]:
    """Each simulated belt's largest tension [N] and its time [s]."""
    peaks = {}
    for b in result.model.belts.active:
        tension = belt_outputs(result, b)[:, L.BO_TENSION]
        if len(tension) == 0 or not np.isfinite(tension).any():
            continue
        k = int(np.nanargmax(tension))
        peaks[result.model.belts.names[b]] = (float(tension[k]), float(result.time[k]))
    return peaks
