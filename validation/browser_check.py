"""Open the positioning workbench in a real browser and move a slider:
``python validation/browser_check.py [OUT_DIR]``.

Serves notebooks/positioning_workbench.ipynb with Voila, opens it in headless
Chromium (Debian's /usr/bin/chromium, driven by Playwright), waits for the
PostureEditor's figure, types a new lower torso angle into its slider's readout
(what a drag ends in), and waits for the figure and the residual line to be
redrawn. Writes before.png and after.png (whole-page screenshots) into OUT_DIR
(default browser_check/, refused if it exists) and prints the times.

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
            image = page.locator("img.widget-image").first
            image.wait_for(timeout=120_000)
            page.wait_for_function("() => { const i = document.querySelector('img.widget-image');"
                                   " return i && i.naturalWidth > 0; }", timeout=120_000)
            shown = time.perf_counter() - start
            before = image.get_attribute("src")
            page.screenshot(path=str(folder / "before.png"), full_page=True)
            slider = page.locator(".widget-slider", has_text="lower_torso").first
            readout = slider.locator(".widget-readout")
            was = readout.inner_text()
            readout.click()
            page.keyboard.press("Control+A")
            page.keyboard.type("140")
            changed = time.perf_counter()
            page.keyboard.press("Enter")
            page.wait_for_function("(old) => document.querySelector('img.widget-image').src !== old", arg=before,
                                   timeout=30_000)
            redrawn = time.perf_counter() - changed
            # the figure is redrawn before the status line is written: wait for the line to change
            line = page.locator(".widget-html", has_text="largest link angular acceleration").first
            old = line.inner_text()
            try:
                page.wait_for_function("([el, old]) => el.innerText !== old", arg=[line.element_handle(), old],
                                       timeout=5_000)
            except Exception:
                pass
            status = line.inner_text()
            page.screenshot(path=str(folder / "after.png"), full_page=True)
            browser.close()
    finally:
        server.terminate()
        server.wait(timeout=30)
    print(f"figure shown {shown:.1f} s after the page was requested (kernel start included)")
    print(f"lower torso {was} -> 140 deg: figure redrawn {redrawn * 1e3:.0f} ms after Enter (browser round trip)")
    print(f"status line now: {status}")
    print(f"screenshots: {folder / 'before.png'}, {folder / 'after.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
