"""Speed figures for the note and the README: run ``python validation/performance.py``.

Prints best-of-N wall times after compilation (the first call of a numba
kernel compiles it or loads it from the cache; that is reported apart).
"""

from __future__ import annotations

import time
import warnings
from pathlib import Path

import numpy as np

import mvma2d
from mvma2d.core import vehicle as cv
from mvma2d.io.decks import deck_text, parse_deck
from mvma2d.pack import pack

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE_1 = ROOT / "decks" / "tutorial_example_1.dat"


def best(fn, repeat=7, number=1):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        for _ in range(number):
            fn()
        times.append((time.perf_counter() - start) / number)
    return min(times)


def main():
    warnings.simplefilter("ignore", mvma2d.DeckWarning)
    text = EXAMPLE_1.read_text()
    print(f"mvma2d {mvma2d.__version__}, numpy {np.__version__}")
    print(f"read and check Example 1 card deck:   {best(lambda: parse_deck(text)) * 1e3:8.2f} ms")
    deck = mvma2d.load_deck(EXAMPLE_1)
    toml = deck_text(deck, "toml")
    print(f"write Example 1 as TOML:               {best(lambda: deck_text(deck, 'toml')) * 1e3:8.2f} ms")
    print(f"read and check Example 1 TOML:         {best(lambda: parse_deck(toml)) * 1e3:8.2f} ms")
    print(f"write Example 1 as cards:              {best(lambda: deck_text(deck, 'cards')) * 1e3:8.2f} ms")

    model = pack(deck)
    v = model.vehicle
    args = (v.x_time, v.x_accel, v.z_time, v.z_accel, v.pitch_time, v.pitch_accel,
            v.frame, v.a, v.c, model.time.start, v.x0, v.vx0, v.z0, v.vz0, v.theta0, v.omega0)
    start = time.perf_counter()
    cv.vehicle_motion(np.zeros(1), *args, np.empty((1, cv.N_COLUMNS)))
    print(f"first vehicle kernel call (compile or cache load): {(time.perf_counter() - start) * 1e3:8.1f} ms")
    for dt_ms in (1.0, 0.1):
        # every Runge-Kutta stage time of a 200 ms run: t, t + dt/2, t + dt
        times = np.arange(0.0, 0.2 + 1e-12, dt_ms * 1e-3 / 2)
        out = np.empty((times.size, cv.N_COLUMNS))
        t = best(lambda times=times, out=out: cv.vehicle_motion(times, *args, out), number=20)
        print(f"vehicle motion at every half step, 200 ms, dt = {dt_ms:g} ms ({times.size} times): "
              f"{t * 1e6:8.1f} us")
    print(f"mvma2d.simulate(Example 1), whole call: {best(lambda: mvma2d.simulate(deck)) * 1e3:8.2f} ms")


if __name__ == "__main__":
    main()
