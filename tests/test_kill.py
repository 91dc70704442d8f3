"""Issue 12: ``mvma2d run`` killed outright (SIGKILL: no handler, no clean-up) at random points
while it re-runs into a folder that holds an earlier complete run and a file of the user's.

After every kill the folder must hold the old complete set, the new complete set, or be
marked incomplete (``.mvma2d-incomplete``, which ``run`` and ``report`` then mention), and
the user's file must be untouched. Kill times are spread over the whole run (one in each
of ``MVMA2D_KILLS`` equal slices of a measured run, at a seeded random point in it), plus
one kill as soon as the staging folder appears and one as soon as the marker does, so the
write and the moves are hit too.
"""

from __future__ import annotations

import os
import random
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

import mvma2d
from mvma2d.cli import main
from mvma2d.output_folder import INCOMPLETE
from tests.conftest import DECKS

KILLS = int(os.environ.get("MVMA2D_KILLS", "4"))
USER_FILE = "my_notes.txt"

pytestmark = pytest.mark.skipif(sys.platform == "win32", reason="SIGKILL and flock are POSIX")


def _command(deck: Path, out: Path) -> list[str]:
    return [sys.executable, "-m", "mvma2d", "run", str(deck), "--out", str(out), "--force"]


def _contents(folder: Path) -> dict[str, object]:
    """What a results folder says, file by file; the two files that carry wall-clock times are
    compared by what they report, every other file by its bytes."""
    out: dict[str, object] = {}
    for path in sorted(folder.iterdir()):
        if path.name.startswith(".mvma2d") or path.name == USER_FILE:
            continue
        if path.name == "result.npz":
            result = mvma2d.load_result(path)
            out[path.name] = (result.deck.controls.end_time, len(result.time), result.completed)
        elif path.name == "summary.txt":
            out[path.name] = [s for s in path.read_text().splitlines() if "solver time" not in s]
        else:
            out[path.name] = path.read_bytes()
    return out


def _kill_when(process, ready, latest: float) -> float:
    """SIGKILL ``process`` once ``ready()`` is true (or ``latest`` seconds have passed); the time taken."""
    start = time.perf_counter()
    while process.poll() is None and not ready() and time.perf_counter() - start < latest:
        time.sleep(0.0005)
    process.send_signal(signal.SIGKILL)
    process.wait()
    return time.perf_counter() - start


def test_a_killed_run_leaves_the_old_set_the_new_set_or_a_marked_folder(tmp_path):
    with pytest.warns(mvma2d.DeckWarning):
        deck = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
    deck.controls.end_time = 150.0  # the earlier run: shorter, so every table differs from the new one
    old_deck = mvma2d.save_deck(deck, tmp_path / "old.toml")
    new_deck = DECKS / "tutorial_example_1.dat"

    old = tmp_path / "old"
    subprocess.run(_command(old_deck, old), check=True, capture_output=True)
    (old / USER_FILE).write_text("the user's own notes\n")
    new = tmp_path / "new"
    start = time.perf_counter()
    subprocess.run(_command(new_deck, new), check=True, capture_output=True)
    duration = time.perf_counter() - start
    sets = {"old": _contents(old), "new": _contents(new)}
    assert sets["old"].keys() == sets["new"].keys() and sets["old"] != sets["new"]

    rng = random.Random(12)
    delays = [duration * (k + rng.random()) / KILLS for k in range(KILLS)]
    plans = [(f"after {delay:.2f} s", None, delay) for delay in delays]
    plans += [("when staging begins", lambda f: any(p.name.startswith(".mvma2d-staging-") and p.is_dir()
                                                     for p in f.iterdir()), 2 * duration),
              ("when the moves begin", lambda f: (f / INCOMPLETE).exists(), 2 * duration)]
    seen: dict[str, int] = {}
    marked = None
    for k, (when, ready, latest) in enumerate(plans):
        folder = tmp_path / f"kill{k}"
        shutil.copytree(old, folder)
        process = subprocess.Popen(_command(new_deck, folder), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        _kill_when(process, (lambda: False) if ready is None else (lambda f=folder, r=ready: r(f)), latest)
        assert (folder / USER_FILE).read_text() == "the user's own notes\n", when
        if (folder / INCOMPLETE).exists():
            state = "marked incomplete"
            marked = folder
        else:
            now = _contents(folder)
            state = next((name for name, contents in sets.items() if now == contents), None)
            assert state, f"killed {when}: neither the old nor the new complete set, and not marked"
        seen[state] = seen.get(state, 0) + 1
        print(f"killed {when}: {state}")
    print(f"\n{len(plans)} kills: {seen}")

    # a marked folder is named as such by report and completed by the next run
    folder = marked or tmp_path / f"kill{len(plans) - 1}"
    if marked is not None:
        done = subprocess.run([sys.executable, "-m", "mvma2d", "report", str(folder / "result.npz"),
                               "--out", str(tmp_path / "report")], capture_output=True, text=True)
        assert "interrupted while moving its files" in done.stderr
    assert main(["run", str(new_deck), "--out", str(folder), "--force"]) == 0
    assert _contents(folder) == sets["new"] and not (folder / INCOMPLETE).exists()
    assert (folder / USER_FILE).read_text() == "the user's own notes\n"
