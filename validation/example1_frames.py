"""Tutorial Example 1 drawn at 0, 40, 80, 120 and 200 ms, and animated:
``python validation/example1_frames.py [OUT.png [OUT.gif]]``.

The occupant's links, its contact ellipses and the interior segments in
vehicle axes (x forward, z down), as the tutorial's printer plots show them
(Figure 13-17), with the contact forces as red arrows. Writes
example1_frames.png and example1.gif in the current folder unless told
otherwise, and refuses to replace an existing file.
"""

import sys
import time
import warnings
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import mvma2d  # noqa: E402
from mvma2d.plot.stick import frame_sequence, save_gif  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def main(out: str = "example1_frames.png", gif: str = "example1.gif") -> int:
    path = Path(out)
    for p in (path, Path(gif)):
        if p.exists():
            print(f"{p} exists: give another file name", file=sys.stderr)
            return 1
    warnings.simplefilter("ignore", mvma2d.DeckWarning)
    result = mvma2d.simulate(mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat"))
    fig = frame_sequence(result, [0, 40, 80, 120, 200])
    fig.savefig(path, dpi=110)
    start = time.perf_counter()
    save_gif(result, gif, fps=10)
    print(f"wrote {path} and {gif} ({len(result.time)} frames in {time.perf_counter() - start:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
