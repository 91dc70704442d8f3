"""Open the positioning workbench in a real browser and move a slider:
``python validation/browser_check.py [OUT_DIR]``.

Serves notebooks/positioning_workbench.ipynb with Voila, opens it in headless
Chromium (Debian's /usr/bin/chromium, driven by Playwright), waits for the
Workbench's posture figure, types a new lower torso angle into its slider's
readout (what a drag ends in) and waits for the residual line to be rewritten;
then, on the regions tab, drags the knee bar's end with the mouse on the
interactive canvas and undoes it. Writes before.png, after.png and dragged.png
(whole-page screenshots) into OUT_DIR (default browser_check/, refused if it
exists) and prints the times and values.

Needs: ``pip install -e ".[browser]"`` and ``apt-get install chromium``; it is a
manual check, not part of the test suite.
"""

import socket
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = "/usr/bin/chromium"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def drag_knee_bar(page) -> tuple[str, str]:
    """On the regions tab, drag KNEE BAR's end A 2 in along x on the interactive canvas, then undo;
    returns the xa field after each. The canvas's pixels are mapped to the data by the pointer
    readout in its footer at two places (the browser lays the figure out at its own size)."""
    import re

    page.get_by_role("tab", name="regions").first.click()
    time.sleep(2)
    figure = next(f for f in page.locator(".jupyter-matplotlib-figure").all() if f.is_visible())
    box = figure.locator(".jupyter-matplotlib-canvas-div").bounding_box()
    footer = figure.locator(".jupyter-matplotlib-footer")

    def readout(px, py):
        page.mouse.move(box["x"] + px, box["y"] + py)
        time.sleep(1.0)
        return [float(v) for v in re.findall(r"[-+]?\d+\.?\d*", footer.inner_text().replace("\u2212", "-"))][:2]

    (x1, z1), (x2, z2) = readout(150, 100), readout(500, 350)
    sx, sz = (x2 - x1) / 350, (z2 - z1) / 250                 # data units per pixel
    ax, ay = box["x"] + 150 + (36.62 - x1) / sx, box["y"] + 100 + (-20.38 - z1) / sz
    page.mouse.move(ax, ay)
    page.mouse.down()
    for k in range(1, 11):
        page.mouse.move(ax + 0.2 * k / sx, ay, steps=2)
        time.sleep(0.2)
    page.mouse.up()
    time.sleep(3)
    field = page.locator(".widget-text", has_text="xa [in]").first.locator("input")
    dragged = field.input_value()
    page.get_by_role("button", name="undo").first.click()
    time.sleep(3)
    return dragged, field.input_value()


def main(out: str = "browser_check") -> int:
    from playwright.sync_api import sync_playwright

    folder = Path(out)
    if folder.exists():
        print(f"{folder} exists: give another folder", file=sys.stderr)
        return 1
    folder.mkdir(parents=True)
    port = free_port()
    server = subprocess.Popen(
        [sys.executable, "-m", "voila", "positioning_workbench.ipynb", "--no-browser", f"--port={port}",
         "--Voila.ip=127.0.0.1", "--VoilaConfiguration.file_allowlist=['.*']"],
        cwd=ROOT / "notebooks", stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS, headless=True)
            page = browser.new_page(viewport={"width": 1400, "height": 1100})
            start = time.perf_counter()
            for _ in range(60):                                # Voila starts its server
                try:
                    page.goto(f"http://127.0.0.1:{port}/", timeout=120_000)
                    break
                except Exception:
                    time.sleep(1)
            canvas = page.locator(".jupyter-matplotlib-canvas-div").first      # the posture tab's figure
            canvas.wait_for(timeout=120_000)
            line = page.locator(".widget-html", has_text="largest link angular acceleration").first
            line.wait_for(timeout=120_000)
            shown = time.perf_counter() - start
            page.screenshot(path=str(folder / "before.png"), full_page=True)
            slider = page.locator(".widget-slider", has_text="lower_torso").first
            readout = slider.locator(".widget-readout")
            was = readout.inner_text()
            old = line.inner_text()
            readout.click()
            page.keyboard.press("Control+A")
            page.keyboard.type("140")
            changed = time.perf_counter()
            page.keyboard.press("Enter")
            page.wait_for_function("([el, old]) => el.innerText !== old", arg=[line.element_handle(), old],
                                   timeout=30_000)
            redrawn = time.perf_counter() - changed      # the residuals are written after the figure
            status = line.inner_text()
            page.screenshot(path=str(folder / "after.png"), full_page=True)
            dragged, undone = drag_knee_bar(page)
            page.screenshot(path=str(folder / "dragged.png"), full_page=True)
            browser.close()
    finally:
        server.terminate()
        server.wait(timeout=30)
    print(f"figure shown {shown:.1f} s after the page was requested (kernel start included)")
    print(f"lower torso {was} -> 140 deg: figure redrawn {redrawn * 1e3:.0f} ms after Enter (browser round trip)")
    print(f"status line now: {status}")
    print(f"regions tab: KNEE BAR end A dragged 2 in along x on the canvas: xa 36.62 -> {dragged}; "
          f"undo -> {undone}")
    print(f"screenshots: {folder / 'before.png'}, {folder / 'after.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
