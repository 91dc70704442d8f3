"""Every notebook in a real browser, as a student opens it: ``python validation/notebooks_in_browser.py
[--lab] [--voila] [NAME ...]``.

JupyterLab (``--lab``, the default; needs ``pip install -e ".[lab]"``, which the quick start does
not install): each notebook opened fresh, Run > Run All Cells from the menu, the run waited for, the
outputs searched for errors, then the first slider of every "Try it" control dragged with the
mouse and its numbers table waited for. Voila (``--voila``; tests/test_browser.py does the same in
the suite): each notebook rendered as an application, the same checks. Prints one line per
notebook and front end; exits 1 if any failed. Headless Chromium from the system, as in
validation/browser.py.
"""

from __future__ import annotations

import contextlib
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import browser  # validation/browser.py, beside this script

NOTEBOOKS = browser.ROOT / "notebooks"


@contextlib.contextmanager
def lab_server():
    """JupyterLab on a free port over notebooks/, with its own settings (every cell kept in the
    page, so that the controls below the fold can be found) and no token; yields its address."""
    with tempfile.TemporaryDirectory() as settings:
        tracker = Path(settings) / "@jupyterlab" / "notebook-extension" / "tracker.jupyterlab-settings"
        tracker.parent.mkdir(parents=True)
        tracker.write_text(json.dumps({"windowingMode": "none"}))
        env = dict(os.environ, JUPYTERLAB_SETTINGS_DIR=settings, JUPYTERLAB_WORKSPACES_DIR=settings)
        with browser.server(["jupyter", "lab", "--no-browser", "--port={port}", "--ServerApp.token=",
                             "--ServerApp.password=", "--ServerApp.ip=127.0.0.1",
                             "--ServerApp.disable_check_xsrf=True", "--allow-root"], NOTEBOOKS, env) as url:
            yield url


def run_in_lab(page, timeout: float = 600.0) -> float:
    """Run > Run All Cells, then wait until no cell is queued or running; the seconds it took."""
    page.locator(".jp-Notebook .jp-Cell").first.wait_for(timeout=180_000)
    time.sleep(3)            # the kernel starts
    start = time.monotonic()
    page.locator(".lm-MenuBar-itemLabel", has_text="Run").first.click()
    page.locator(".lm-Menu-itemLabel").get_by_text("Run All Cells", exact=True).click()
    time.sleep(2)
    prompts = page.locator(".jp-InputArea-prompt")
    while time.monotonic() - start < timeout:
        texts = prompts.all_inner_texts()
        if texts and not any("*" in t for t in texts) and any(t.strip("[]: ") for t in texts):
            return time.monotonic() - start
        time.sleep(0.5)
    raise TimeoutError(f"the notebook was still running after {timeout:g} s")


def drag_posture(page) -> tuple[bool, str]:
    """The workbench: drag the lower_torso slider 20 px and wait for the posture canvas to be
    painted and the residual line rewritten."""
    slider, handle = browser.slider_handle(page, "lower_torso")
    handle.scroll_into_view_if_needed()
    status = page.locator(".widget-html", has_text="largest link angular acceleration").first
    old, was = status.inner_text(), browser.slider_value(slider)
    box = handle.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    t0 = browser.now(page)
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 20, y, steps=5)
    page.mouse.up()
    try:
        browser.wait_for_paint(page, t0)
        page.wait_for_function("([el, old]) => el.innerText !== old", arg=[status.element_handle(), old],
                               timeout=30_000)
    except Exception as exc:   # noqa: BLE001 - reported as the check's result
        return False, f"lower_torso drag: no new figure or residuals ({type(exc).__name__})"
    return True, f"lower_torso {was:.2f} -> {browser.slider_value(slider):.2f}: figure and residuals redrawn"


def check(page, notebook: Path) -> tuple[bool, str]:
    tries = notebook.with_suffix(".py").read_text().count("explore(")
    errors = browser.errors_shown(page)
    records = browser.try_controls(page) if not errors else []
    posture = drag_posture(page) if not errors and notebook.stem == "positioning_workbench" else (True, "")
    errors += browser.errors_shown(page)
    ok = (not errors and posture[0] and len(records) == tries
          and all(r["shown"] and r["after"] != r["before"] for r in records))
    drags = ", ".join(f"{r['control']} {r['before']} -> {r['after']}: "
                      + (f"table in {r['seconds']:.1f} s" if r["shown"] else "NO TABLE") for r in records)
    found = f"{len(records)} of {tries} controls" + (f" ({drags})" if drags else "") + (
        f"; {posture[1]}" if posture[1] else "")
    return ok, found + (f"; ERRORS: {errors[0][:300]!r}" if errors else "")


def main(argv: list[str]) -> int:
    why = browser.missing()
    if why:
        print(f"cannot run: {why}")
        return 1
    fronts = [f for f in ("--lab", "--voila") if f in argv] or ["--lab"]
    names = [a for a in argv if not a.startswith("--")]
    notebooks = [NOTEBOOKS / (n if n.endswith(".ipynb") else n + ".ipynb") for n in names] or sorted(
        NOTEBOOKS.glob("*.ipynb"))
    failed = 0
    if "--lab" in fronts:
        try:
            import jupyterlab  # noqa: F401
        except ImportError:
            print('JupyterLab: skipped, pip install -e ".[lab]"')
            fronts.remove("--lab")
    for front in fronts:
        server = lab_server() if front == "--lab" else browser.voila(NOTEBOOKS)
        with server as url:
            for notebook in notebooks:
                start = time.monotonic()
                try:
                    if front == "--lab":
                        with browser.page_at(url + f"lab/tree/{notebook.name}?reset") as page:
                            ran = run_in_lab(page)
                            ok, found = check(page, notebook)
                    else:
                        with browser.page_at(url + f"voila/render/{notebook.name}") as page:
                            page.locator("body").wait_for(timeout=600_000)
                            with contextlib.suppress(Exception):   # can wait minutes beside a live kernel
                                page.wait_for_load_state("networkidle", timeout=30_000)
                            ran = time.monotonic() - start
                            ok, found = check(page, notebook)
                except Exception as exc:           # noqa: BLE001 - reported per notebook, the others go on
                    ok, ran, found = False, time.monotonic() - start, f"FAILED: {type(exc).__name__}: {exc}"[:400]
                failed += not ok
                print(f"{front[2:]:5s} {notebook.stem:36s} {'ok  ' if ok else 'FAIL'} ran in {ran:5.1f} s; {found}",
                      flush=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
