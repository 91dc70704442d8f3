"""A fresh machine: the first run says it compiles, later runs say nothing; ``python -m mvma2d``;
the quick start that .ci/run executes."""

import io
import re
import subprocess
import sys
import warnings

import numba
import numpy as np

import mvma2d
from mvma2d.compile_notice import compile_notice
from mvma2d.core import kernel_names
from mvma2d.core import linkage as cl
from tests.conftest import DECKS, ROOT


def test_a_compile_is_announced_before_it_starts_and_counted():
    # a kernel compiled afresh: a new uncached dispatcher of point_mass, as an empty cache has
    uncached = numba.njit(cache=False)(cl.point_mass.py_func)
    stream = io.StringIO()
    with compile_notice(stream) as listener:
        assert stream.getvalue() == ""
        uncached(np.ones(40), 3)
    said = stream.getvalue().splitlines()
    assert said[0].startswith("compiling mvma2d's kernels for this machine, once (about")
    assert "mvma2d.core.linkage.point_mass" in listener.done
    assert re.fullmatch(r"compiled \d+ kernels in \d+ s", said[-1])


def test_a_run_from_the_cache_says_nothing():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        deck = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
        mvma2d.simulate(deck)  # compiles here, if this process has not yet
        stream = io.StringIO()
        with compile_notice(stream):
            mvma2d.simulate(deck)
    assert stream.getvalue() == ""


def test_the_count_covers_every_kernel_and_helper():
    names = kernel_names()
    assert {"mvma2d.core.integrate._advance", "mvma2d.core.integrate.derivatives",
            "mvma2d.core.linkage._add", "mvma2d.core.materials.material_force"} <= names
    assert len(names) > 80


def test_python_dash_m_is_the_mvma2d_command():
    run = subprocess.run([sys.executable, "-m", "mvma2d", "check", str(DECKS / "tutorial_example_1.dat")],
                         capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 0, run.stderr
    assert run.stdout.rstrip().endswith("0 errors, 3 warnings")


def test_the_quick_start_is_two_commands_the_second_the_test_suite():
    readme = (ROOT / "README.md").read_text()
    block = readme.split("## Quick start", 1)[1].split("```", 2)[1]
    commands = [line for line in block.splitlines() if line.strip()]
    assert commands == ['pip install -e ".[dev]" && mvma2d run decks/tutorial_example_1.dat', "python -m pytest"]
    assert "README.md" in (ROOT / ".ci" / "run").read_text()  # .ci/run reads them from there
