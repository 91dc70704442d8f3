"""How long a PostureEditor slider change takes after compilation: ``python validation/widget_timing.py``.

Moves each of Example 1's 14 coordinate sliders a little, several times, the
way a student drags them, and prints the time from the slider's new value to
the redrawn figure and residual table: the residual evaluation (one core step
at the start time, the deck packed anew) and the redraw (stick figure, contact
arrows, PNG for the notebook's image widget) separately.
"""

import statistics
import time
import warnings
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import mvma2d  # noqa: E402
from mvma2d.positioning import COORDINATES, get_coordinate  # noqa: E402
from mvma2d.widgets import PostureEditor  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    warnings.simplefilter("ignore", mvma2d.DeckWarning)
    deck = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat")
    start = time.perf_counter()
    editor = PostureEditor(deck)            # compiles or loads the kernels
    print(f"editor built in {time.perf_counter() - start:.2f} s (kernels loaded from numba's cache)")
    total, drawing = [], []
    for repeat in range(4):
        for name in COORDINATES:
            step = 0.5 if name not in ("X2", "Z2", "neck_length", "shoulder_x", "shoulder_z") else 0.05
            editor.sliders[name].value = get_coordinate(editor.deck, name) + (step if repeat % 2 == 0 else -step)
            total.append(editor.last_update_seconds * 1e3)
            drawing.append(editor.redraw_seconds * 1e3)
    residual = [t - d for t, d in zip(total, drawing)]
    for label, values in (("slider to redrawn figure", total), ("  residuals", residual), ("  redraw", drawing)):
        print(f"{label:26s} median {statistics.median(values):6.1f} ms   max {max(values):6.1f} ms"
              f"   ({len(values)} changes)")


if __name__ == "__main__":
    main()
