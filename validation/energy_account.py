"""Energy-account figures for the notes and the README: ``python validation/energy_account.py``.

For each tutorial example at 1 ms and 0.25 ms: the energy put in, the largest residual
fraction (and where), the residual at the end, and the solver time; then the same runs with
the contact friction bound switched off (each ellipse's effective mass set to infinity, so the
card's ramp is used as given), to show what the bound removes; then Example 1's contact
friction ramps: the heel's effective mass, mu N dt / (V m) of the card's ramp at its largest
normal force, and the widest ramp the bound used.
"""

from __future__ import annotations

import copy
import time
import warnings
from pathlib import Path

import numpy as np

import mvma2d
from mvma2d.core import contact as cc
from mvma2d.core import layout as L
from mvma2d.core.contact import FRICTION_RAMP_LIMIT
from mvma2d.pack import pack
from mvma2d.results.energy import energy_account
from mvma2d.results.result import Result
from mvma2d.simulate import KernelRun, vehicle_history

ROOT = Path(__file__).resolve().parents[1]
J_PER_IN_LB = 0.1129848290276167


def run(deck, bounded=True):
    """(Result, solver seconds) through the core, optionally without the friction bound."""
    model = pack(deck)
    if not bounded:
        model.contacts.ellipses[:, L.CE_TANGENT_MASS] = np.inf
    tc = model.time
    kernel = KernelRun(model, vehicle_history(model, tc.start + np.arange(2 * tc.n_steps + 1) * (0.5 * tc.step)))
    kernel.advance(0, 1)  # compiled outside the timing
    kernel = KernelRun(model, kernel.vehicle_half)
    start = time.perf_counter()
    kernel.advance(0, tc.n_steps + 1)
    wall = time.perf_counter() - start
    result = Result(deck, kernel.histories(int(kernel.status[1])), model.gravity, tc.output_every)
    result.keep_model(model)
    return result, model, wall


def main() -> None:
    warnings.simplefilter("ignore", mvma2d.DeckWarning)
    print("energy account, vehicle frame; residual fraction = |residual| / energy put in so far")
    print(f"{'deck':24s} {'step':>6s} {'bound':>5s} {'put in [J]':>10s} {'largest':>9s} {'at [ms]':>7s} "
          f"{'end [J]':>9s} {'solver':>8s}")
    for name in ("tutorial_example_1.dat", "tutorial_example_2.dat"):
        deck = mvma2d.load_deck(ROOT / "decks" / name)
        for bounded in (True, False):
            for step in (1.0, 0.25):
                d = copy.deepcopy(deck)
                d.controls.integration_step = step
                result, model, wall = run(d, bounded)
                a = energy_account(result)
                fraction, _, t = a.worst()
                print(f"{name:24s} {step:6g} {'on' if bounded else 'off':>5s} {a.put_in[-1]:10.1f} "
                      f"{100 * fraction:8.3f}% {t * 1e3:7.0f} {a.residual[-1]:9.3f} {wall * 1e3:6.1f} ms")
    deck = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat")
    result, model, _ = run(deck, bounded=False)
    c = pack(deck).contacts   # the effective masses the bound would use
    names = c.interaction_names()
    out = result.histories["contacts"]
    print("\nExample 1 at 1 ms without the bound: contact friction ramps past the step's limit")
    print(f"{'contact':28s} {'m [kg]':>7s} {'peak N [N]':>10s} {'mu N dt/(V m)':>13s} {'widened V [in/s]':>16s}")
    for k, (ellipse, against, _segment) in enumerate(names):
        normal = np.nanmax(np.nan_to_num(out[:, k, L.CO_NORMAL]), initial=0.0)
        if normal <= 0.0 or k >= len(c.pairs):   # ellipse pairs have no friction
            continue
        e, g = c.pairs[k]
        f = c.friction[int(c.ellipses[e, L.CE_CLASS]), int(c.segments[g, L.SG_CLASS])]
        mass = c.ellipses[e, L.CE_TANGENT_MASS]
        mu_n = f[0] * normal
        rate = mu_n * model.time.step / (c.controls[L.CC_FRICTION_SPEED] * mass)
        widened = cc.stable_friction_speed(c.controls[L.CC_FRICTION_SPEED], mu_n, model.time.step, mass)
        if rate > FRICTION_RAMP_LIMIT:
            print(f"{ellipse + ' on ' + against:28s} {mass:7.2f} {normal:10.0f} {rate:13.1f} {widened / 0.0254:16.1f}")
    print(f"(RK4 is stable for a damper up to rate times step 2.79; the bound holds it to {FRICTION_RAMP_LIMIT})")


if __name__ == "__main__":
    main()
