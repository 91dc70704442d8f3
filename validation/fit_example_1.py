"""Fit Example 1's unprinted interior to Figure 13-22 (issue 16 item 5).

The HIP on CUSHION LINE 1 is the one printed interaction of Example 1 (validation/reference/
example1_hip_cushion_contact.csv, 0-90 ms, the 20 ms line deflection corrected from 1.10 to 1.17 as
decks/README.md explains). The knee bar, dash and toe-pan intrusion, floor and windshield material
are guesses (decks/example1_interior.md), and so is the seat's unloading beyond one derived
point; ``FREE`` below lists the fields fitted and their bounds, each a physical range stated
beside it.

Objective. The acceptance criteria of issue 16 are maxima over the printed rows: the normal
force within 10 % of the printed peak (141.5 lb), the position along the line within .03, the
inertial contact point within 0.3 in, and, as plausibility for the late phase, the hip's height in
the vehicle frame at 200 ms within 6 in of its time-zero height. ``score`` is the largest of
those four ratios (1 meets them all). The least-squares stage uses every printed column as a
target, each residual in units of its tolerance (``TARGETS``), plus the hip height at 150, 175
and 200 ms.

Search. (1) A Latin hypercube of ``--n`` designs over the bounds on the sweep engine, each scored.
(2) ``calibrate`` from the ``--starts`` best designs; a refinement is kept only if it lowers the
score. (3) The best design, its fields rounded to what eight card columns hold, is scored again
(and its energy account checked) and, with ``--write``, written to
decks/tutorial_example_1_fitted.dat (an existing file only with ``--force``).

Prints figures; asserts nothing. ``python validation/fit_example_1.py [--n 4000] [--starts 3]
[--seed 7] [--serial] [--write [--force]]``
"""

import argparse
import functools
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import mvma2d  # noqa: E402
from mvma2d.calibration import Target, calibrate  # noqa: E402
from mvma2d.io.decks import deck_text  # noqa: E402
from mvma2d.sweeps import Engine, _child_path, latin_hypercube, simulate_variant, sweep, with_field  # noqa: E402

DECK = ROOT / "decks" / "tutorial_example_1.dat"
OUT = ROOT / "decks" / "tutorial_example_1_fitted.dat"
KNEE_BAR = 'regions."KNEE BAR".segments[0].motion[0]'
#: field -> (lower, upper, digits kept in the card): a physical range for each guess
FREE = {
    KNEE_BAR + ".xa": (33.62, 39.62, 2),      # knee bar ends: 3 in either way of the guess [in]
    KNEE_BAR + ".za": (-23.38, -17.38, 2),
    KNEE_BAR + ".xb": (36.29, 42.29, 2),
    KNEE_BAR + ".zb": (-15.84, -9.84, 2),
    "curves.KBSTAT.points[2][1]": (1000.0, 3000.0, 0),   # knee bar force at .5 in and 4 in [lb]
    "curves.KBSTAT.points[3][1]": (1500.0, 5000.0, 0),
    "ratio_curves.KBGR[0].points[2][1]": (0.3, 0.9, 3),  # knee bar G and R at 1 in: crushable to elastic
    "ratio_curves.KBGR[1].points[2][1]": (0.05, 0.5, 3),
    "regions.DASH.segments[0].motion[2].xa": (40.0, 46.8, 2),     # dash and toe pan at 80 ms: 0-6.8 in,
    "regions.TOEPAN.segments[0].motion[2].xa": (47.0, 53.0, 2),   # 0-6 in of intrusion [in]
    "regions.FLOOR.segments[0].motion[0].za": (-2.0, 0.5, 2),     # floor height under the heel [in]
    "curves.WSSTAT.points[1][1]": (200.0, 3000.0, 0),    # windshield before and at fracture [lb]
    "curves.WSSTAT.points[2][1]": (400.0, 6000.0, 0),
    "ratio_curves.SMGR[0].points[2][1]": (0.02, 0.10, 3),  # seat G at 2.51 in: permanent set <= .26 in
    "ratio_curves.SMGR[1].points[2][1]": (0.3, 0.8, 3),    # seat R at 2.51 in: derived .53
}
HIP = {"ellipse": "HIP", "segment": "CUSHION LINE 1"}
PEAK_FRACTION, POSITION, POINT, HEIGHT = 0.10, 0.03, 0.3, 6.0


@functools.lru_cache(maxsize=1)
def printed() -> pd.DataFrame:
    ref = pd.read_csv(ROOT / "validation" / "reference" / "example1_hip_cushion_contact.csv")
    ref = ref[ref.time_ms <= 90.0].reset_index(drop=True)
    ref.loc[ref.time_ms == 20.0, "defl_line_in"] = 1.17   # the OCR misreading (decks/README.md)
    return ref


def criteria(result) -> dict:
    """The four acceptance ratios of issue 16 (each <= 1 when met) and the energy residual."""
    ref = printed()
    t = result.table(4)
    t = t[(t.ellipse == "HIP") & (t.segment == "CUSHION LINE 1")].set_index("time [ms]").reindex(ref.time_ms)
    force = np.abs(t["normal force [lb]"].fillna(0.0).to_numpy() - ref.normal_lb) / ref.normal_lb.max()
    position = np.abs(t["position"].fillna(0.0).to_numpy() - ref.position_s)
    point = np.hypot(t["contact x [in]"].to_numpy() - ref.contact_a_x_in, t["contact z [in]"].to_numpy() - ref.contact_a_z_in)
    point = np.where(np.isfinite(point), point, np.inf)   # no contact where one was printed
    hip = result.table(48)
    rise = np.interp(200.0, hip["time [ms]"], hip["hip z [in]"]) - hip["hip z [in]"].iloc[0]
    out = {"force": force.max() / PEAK_FRACTION, "force at [ms]": ref.time_ms[force.argmax()],
           "position": position.max() / POSITION, "position at [ms]": ref.time_ms[position.argmax()],
           "point": point.max() / POINT, "point at [ms]": ref.time_ms[point.argmax()],
           "height": abs(rise) / HEIGHT, "hip height change at 200 ms [in]": rise}
    out["score"] = max(out["force"], out["position"], out["point"], out["height"])
    return {k: float(v) for k, v in out.items()}


def targets(z0: float) -> list[Target]:
    ref = printed()

    def column(printed_name, ours, tolerance, weight=1.0):
        return Target(ref, 4, ours, where=HIP, reference_column=printed_name, time_column="time_ms",
                      scale=tolerance, weight=weight, name=ours)

    peak = ref.normal_lb.max()
    return [column("normal_lb", "normal force [lb]", PEAK_FRACTION * peak),
            column("tangential_lb", "tangential force [lb]", PEAK_FRACTION * ref.tangential_lb.max(), 0.5),
            column("defl_line_in", "line deflection [in]", 0.1, 0.5),
            column("defl_ellipse_in", "ellipse deflection [in]", 0.1, 0.5),
            column("position_s", "position", POSITION),
            column("contact_a_x_in", "contact x [in]", POINT),
            column("contact_a_z_in", "contact z [in]", POINT),
            column("contact_b_x_in", "contact body x [in]", POINT, 0.5),
            column("contact_b_z_in", "contact body z [in]", POINT, 0.5),
            Target(pd.DataFrame({"time [ms]": [150.0, 175.0, 200.0], "hip z [in]": [z0] * 3}), 48,
                   "hip z [in]", scale=HEIGHT, weight=3.0, name="hip height 150-200 ms")]


def with_fields(deck, values: dict):
    for key, value in values.items():
        deck = with_field(deck, key, value)
    return deck


def rounded(values: dict) -> dict:
    return {k: round(float(v), FREE[k][2]) for k, v in values.items()}


def header(base, values: dict, found: dict, guess: dict, how: str) -> str:
    lines = ["MVMA 2-D Tutorial Example 1 with its unprinted interior FITTED to Figure 13-22",
             "(HIP on CUSHION LINE 1, 0-90 ms) by validation/fit_example_1.py; decks/README.md gives the",
             "provenance. Everything else is tutorial_example_1.dat. Fitted fields (guess -> fitted):"]
    lines += [f"  {k}: {guessed(base, k)} -> {v}" for k, v in values.items()]
    lines += [how, "Acceptance ratios (<= 1 meets issue 16's criterion; the guess in brackets):"]
    lines += [f"  {k}: {found[k]:.3f} ({guess[k]:.3f})" for k in ("force", "position", "point", "height")]
    return "".join(f"# {line}\n" for line in lines)


def guessed(deck, key):
    return _child_path(deck, key)[0][-1]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=4000)
    parser.add_argument("--starts", type=int, default=3)
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--serial", action="store_true")
    parser.add_argument("--write", action="store_true")
    parser.add_argument("--force", action="store_true")
    args = parser.parse_args()
    if args.write and OUT.exists() and not args.force:
        print(f"{OUT} exists; pass --force to replace it", file=sys.stderr)
        return 1
    warnings.simplefilter("ignore")
    pd.set_option("display.width", 250)
    base = mvma2d.load_deck(DECK)
    run = mvma2d.simulate(base)
    guess = criteria(run)
    z0 = run.table(48)["hip z [in]"].iloc[0]
    bounds = {k: (lo, hi) for k, (lo, hi, _) in FREE.items()}
    client = False if args.serial else None
    t0 = time.perf_counter()
    with Engine(base, client) as engine:
        engine_client = engine.client if engine.client is not None else False
        table = sweep(base, latin_hypercube(bounds, args.n, seed=args.seed), client=engine_client,
                      measures=criteria, progress=True)
        t1 = time.perf_counter()
        done = table[table.status == "completed"].sort_values("score")
        print(f"stage 1: {args.n} designs in {t1 - t0:.0f} s, {len(done)} completed; best scores "
              + ", ".join(f"{s:.2f}" for s in done.score.head(5)))
        candidates = [(row.score, {k: float(row[k]) for k in FREE}, "Latin hypercube")
                      for _, row in done.head(args.starts).iterrows()]
        for score, values, _ in list(candidates):
            start = with_fields(base, values)
            fit = calibrate(start, bounds, targets(z0), client=engine_client, max_evaluations=40)
            refined = dict(zip(FREE, fit.parameters["fitted"], strict=True))
            _, result = simulate_variant(base, refined)
            new = criteria(result)["score"] if result is not None else np.inf
            print(f"stage 2: from score {score:.3f}: {fit.runs} runs, score {new:.3f} "
                  f"({fit.optimizer.message})")
            if new < score:
                candidates.append((new, refined, f"least squares from a design of score {score:.3f}"))
    score, values, how = min(candidates, key=lambda c: c[0])
    values = rounded(values)
    fitted = with_fields(base, values)
    result = mvma2d.simulate(fitted)
    found = criteria(result)
    energy = result.energy()
    print(f"search: {time.perf_counter() - t0:.0f} s; best ({how}), rounded to its card columns:")
    print(pd.DataFrame({"guess": {k: guessed(base, k) for k in FREE}, "fitted": values,
                        "lower": {k: v[0] for k, v in FREE.items()},
                        "upper": {k: v[1] for k, v in FREE.items()}}).to_string())
    print(pd.DataFrame({"guess": guess, "fitted": found}).round(3).to_string())
    worst = energy["residual fraction"].abs()
    print(f"energy residual: at worst {worst.max():.2e} of the energy put in "
          f"({energy['time [ms]'][worst.idxmax()]:g} ms), {worst.iloc[-1]:.2e} at the end")
    if args.write:
        text = header(base, values, found, guess, f"Search: {args.n} Latin hypercube designs (seed {args.seed}), "
                      f"then least squares; the best: {how}.") + deck_text(fitted, "cards")
        OUT.write_text(text, encoding="utf-8")
        print(f"wrote {OUT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
