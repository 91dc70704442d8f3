"""How the kernels compile: one specialization per argument types, never one per literal value.

The first run compiles every kernel, so each needless specialization costs
every new user seconds (issue 11: kinematics alone once asked for 35, one per
point number it passed as a constant). What a process loads from numba's cache
shows no signatures of the kernels' callees, so the compile is watched in a
fresh process with an empty cache (about a minute).
"""

import json
import os
import subprocess
import sys

import pytest

from tests.conftest import DECKS, ROOT

REPORT = """
import json, warnings
import numba
import mvma2d
from mvma2d.core import contact, integrate, interaction, joints, linkage, materials, tables, vehicle
warnings.simplefilter("ignore")
mvma2d.simulate(mvma2d.load_deck(r"{deck}"))
report = {{}}
for module in (contact, integrate, interaction, joints, linkage, materials, tables, vehicle):
    for name, obj in vars(module).items():
        if isinstance(obj, numba.core.dispatcher.Dispatcher) and obj.py_func.__module__ == module.__name__:
            report[module.__name__ + "." + name] = {{
                "signatures": [str(s) for s in obj.signatures],
                "literal": [str(s) for s in obj.signatures
                            if any(isinstance(a, (numba.types.Literal, numba.types.Omitted)) for a in s)],
                "python_entry": not obj.targetoptions.get("no_cpython_wrapper", False)}}
print(json.dumps(report))
"""


@pytest.fixture(scope="module")
def compiled(tmp_path_factory):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path_factory.mktemp("numba-cache")))
    run = subprocess.run([sys.executable, "-c", REPORT.format(deck=DECKS / "tutorial_example_1.dat")],
                         capture_output=True, text=True, env=env, cwd=ROOT, timeout=600)
    assert run.returncode == 0, run.stderr
    return json.loads(run.stdout.strip().splitlines()[-1])


def test_example_1_compiles_no_kernel_for_a_literal_value(compiled):
    assert {name: k["literal"] for name, k in compiled.items() if k["literal"]} == {}


def test_example_1_compiles_each_kernel_once(compiled):
    assert {name: len(k["signatures"]) for name, k in compiled.items() if len(k["signatures"]) > 1} == {}
    assert len(compiled["mvma2d.core.integrate.derivatives"]["signatures"]) == 1  # the report sees callees


def test_the_step_loops_callees_have_no_python_entry_point(compiled):
    """derivatives and update_path_state are called only from the step loop: a Python wrapper for them cost
    seconds to compile."""
    for name in ("derivatives", "update_path_state"):
        assert compiled[f"mvma2d.core.integrate.{name}"]["python_entry"] is False
