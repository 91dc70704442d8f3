"""Example 1's vehicle response beside the tutorial's Figure 13-18: ``python validation/figure_13_18.py``.

Prints every printed row with our value and the difference, and marks the
cells whose printed value is an OCR misreading (see the reference README).
"""

from __future__ import annotations

import warnings
from pathlib import Path

import pandas as pd

import mvma2d

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = ROOT / "validation" / "reference"
COLUMNS = {"x_disp_in": "horizontal displacement [in]", "x_vel_mph": "horizontal velocity [mph]",
           "x_accel_g": "horizontal acceleration [g]"}
OCR = {(5.0, "x_vel_mph"), (10.0, "x_accel_g"), (30.0, "x_vel_mph"), (45.0, "x_accel_g"), (85.0, "x_accel_g")}


def main():
    warnings.simplefilter("ignore", mvma2d.DeckWarning)
    ours = mvma2d.simulate(mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat")).table(1)
    printed = pd.read_csv(REFERENCE / "example1_vehicle_response.csv")
    print(f"{'t [ms]':>7} " + " ".join(f"{c + ' printed/ours/diff':>36}" for c in COLUMNS))
    worst = {c: 0.0 for c in COLUMNS}
    for i, row in printed.iterrows():
        cells = []
        for c, name in COLUMNS.items():
            value = ours.loc[i, name]
            diff = value - row[c]
            mark = " OCR" if (row["time_ms"], c) in OCR else "    "
            if (row["time_ms"], c) not in OCR:
                worst[c] = max(worst[c], abs(diff))
            cells.append(f"{row[c]:10.2f} {value:10.4f} {diff:+9.4f}{mark}")
        print(f"{row['time_ms']:7.1f} " + " ".join(cells))
    print("largest difference outside the OCR-damaged cells: "
          + ", ".join(f"{c} {w:.4f}" for c, w in worst.items()))


if __name__ == "__main__":
    main()
