"""How long a posture slider change takes, in the kernel and in a browser:
``python validation/widget_timing.py [--kernel-only]``.

Kernel: the Workbench's posture editor on an ipympl canvas (as a front end has it, so the
canvas sends only the changed pixels) has each of Example 1's 14 coordinate sliders moved a
little, several times, the way a student drags them; printed is the time from the slider's new
value to the image the canvas sends: residuals (one core step at the start time) and redraw
separately.

Browser (needs ``pip install -e ".[browser]"`` and Chromium): Voila serves
notebooks/positioning_workbench.ipynb in headless Chromium; the mouse drags the lower_torso
slider's handle in steps of 4 px, pausing between them, and each step is timed from the
pointer event to the canvas painted with its result (both on the page's clock, see
validation/browser.py).
"""

import statistics
import sys
import time
import warnings
from pathlib import Path

import mvma2d
from mvma2d.positioning import COORDINATES, get_coordinate
from mvma2d.widgets import Workbench

ROOT = Path(__file__).resolve().parents[1]


def summary(label: str, values) -> str:
    return (f"{label:34s} median {statistics.median(values):6.1f} ms   max {max(values):6.1f} ms"
            f"   ({len(values)} changes)")


def kernel() -> None:
    warnings.simplefilter("ignore", mvma2d.DeckWarning)
    deck = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat")
    start = time.perf_counter()
    bench = Workbench(deck, interactive=True)
    print(f"workbench built in {time.perf_counter() - start:.2f} s (kernels loaded from numba's cache)")
    editor = bench.posture
    if editor.canvas is None:
        print("ipympl is missing: timing the static images instead")
    else:
        editor.canvas.syncing_data_url = False       # what a connected front end switches off
        editor.canvas.draw()                         # the first full draw keeps the background
    total, drawing = [], []
    for repeat in range(4):
        for name in COORDINATES:
            step = 0.5 if name not in ("X2", "Z2", "neck_length", "shoulder_x", "shoulder_z") else 0.05
            editor.sliders[name].value = get_coordinate(editor.deck, name) + (step if repeat % 2 == 0 else -step)
            total.append(editor.last_update_seconds * 1e3)
            drawing.append(editor.redraw_seconds * 1e3)
    residual = [t - d for t, d in zip(total, drawing)]
    print("kernel: slider value to the image sent")
    for label, values in (("  total", total), ("  residuals", residual), ("  redraw", drawing)):
        print(summary(label, values))


def in_browser(moves: int = 20) -> None:
    import browser  # validation/browser.py, beside this script

    why = browser.missing()
    if why:
        print(f"browser: skipped, {why}")
        return
    with browser.voila(ROOT / "notebooks" / "positioning_workbench.ipynb") as url, browser.page_at(url) as page:
        page.locator(".widget-html", has_text="largest link angular acceleration").first.wait_for(timeout=180_000)
        page.wait_for_function("() => window.__paints.length > 0", timeout=60_000)
        time.sleep(2)
        slider, handle = browser.slider_handle(page, "lower_torso")
        box = handle.bounding_box()
        x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        page.mouse.move(x, y)
        page.mouse.down()
        latency = []
        for k in range(1, moves + 1):
            t0 = browser.now(page)
            page.mouse.move(x + 4 * (k if k <= moves // 2 else moves - k), y)
            painted = browser.wait_for_paint(page, t0, quiet=0.3)
            event = page.evaluate("t0 => window.__inputs.filter(e => e[0] === 'pointermove' && e[1] > t0)"
                                  ".map(e => e[1]).pop()", t0)
            latency.append(painted - event)
        page.mouse.up()
    print("browser: pointer event to the painted canvas (Voila, headless Chromium)")
    print(summary("  lower_torso dragged 4 px a step", latency))


def main(argv) -> None:
    kernel()
    if "--kernel-only" not in argv:
        in_browser()


if __name__ == "__main__":
    main(sys.argv[1:])
