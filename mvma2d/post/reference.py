"""Injury reference values: published limits to read a run's measures against, labelled as
reference, never as a pass or fail of the model.

The values are the frontal-impact limits of FMVSS No. 208 (49 CFR 571.208, S6.2 and S6.6 for the
Hybrid III 50th percentile adult male), the mid-size adult male the tutorial's Hybrid II
examples stand for. A planar model represents both legs by one, so its femur load is that of
both legs together; a per-leg value is half of it (the legs symmetric) and is what the femur
limit, stated per leg, applies to.
"""

from __future__ import annotations

from typing import NamedTuple

SOURCE = "FMVSS No. 208, 49 CFR 571.208 S6 (Hybrid III 50th percentile male)"


class Reference(NamedTuple):
    """One published limit."""

    value: float        #: the limit, in ``unit``
    unit: str           #: '' for a dimensionless measure
    what: str           #: the measure it applies to, in words
    source: str = SOURCE


#: HIC over a 15 ms window; the chest's 3 ms clip (the level exceeded for 3 ms in all);
#: the axial compressive load of each femur [N]
HIC15 = Reference(700.0, "", "head HIC15")
CHEST_3MS = Reference(60.0, "g", "chest resultant acceleration, 3 ms clip")
FEMUR_PER_LEG = Reference(10_000.0, "N", "axial compressive load of each femur")

#: the share of the planar (both-legs) femur load one leg carries, the legs being symmetric
LEG_SHARE = 0.5
