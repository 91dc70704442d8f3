"""simulate(deck) -> Result: validate, pack into SI arrays, run the core, keep the histories."""

from __future__ import annotations

import time as _time
from collections.abc import Callable

import numpy as np

from mvma2d.core import vehicle as cv
from mvma2d.deck.model import Deck
from mvma2d.deck.validate import validate
from mvma2d.errors import DeckError, SimulationError
from mvma2d.pack import pack
from mvma2d.results.result import Result

__all__ = ["simulate"]


def step_times(model) -> np.ndarray:
    """Times of every accepted integration step [s], the start time included."""
    tc = model.time
    return tc.start + np.arange(tc.n_steps + 1) * tc.step


def simulate(deck: Deck, *, progress: Callable[[float], None] | None = None) -> Result:
    """Run a simulation.

    Parameters
    ----------
    deck : Deck
        A checked deck (``load_deck`` checks it; this function checks it again).
    progress : callable, optional
        Called with the fraction done (0 to 1) as the run advances.

    Returns
    -------
    Result

    Raises
    ------
    DeckError
        If the deck has errors.
    SimulationError
        If the run stops early; its ``result`` keeps what was computed.

    Notes
    -----
    This version computes the prescribed vehicle motion (Module 8); the
    occupant linkage follows in later versions.
    """
    errors = [i for i in validate(deck) if i.severity == "error"]
    if errors:
        raise DeckError(errors)
    model = pack(deck)
    times = step_times(model)
    out = np.empty((times.size, cv.N_COLUMNS))
    v = model.vehicle
    args = (v.x_time, v.x_accel, v.z_time, v.z_accel, v.pitch_time, v.pitch_accel,
            v.frame, v.a, v.c, model.time.start, v.x0, v.vx0, v.z0, v.vz0, v.theta0, v.omega0)
    compile_start = _time.perf_counter()
    cv.vehicle_motion(times[:1], *args, out[:1])  # compiles (or loads the cache) outside the timing
    compile_time = _time.perf_counter() - compile_start
    start = _time.perf_counter()
    cv.vehicle_motion(times, *args, out)
    wall = _time.perf_counter() - start
    result = Result(deck, {"step_time": times, "step_vehicle": out}, model.gravity, model.time.output_every,
                    wall_time=wall,
                    meta={"compile_time": compile_time})
    bad = ~np.isfinite(out).all(axis=1)
    if bad.any():
        k = int(np.argmax(bad))
        column = int(np.argmax(~np.isfinite(out[k])))
        result.completed = False
        result.message = "vehicle motion is not finite"
        raise SimulationError("the prescribed vehicle motion is not finite", time_ms=times[k] * 1e3,
                              quantity=f"vehicle column {column}",
                              cause="acceleration table values too large or not numbers", result=result)
    if progress is not None:
        progress(1.0)
    return result
