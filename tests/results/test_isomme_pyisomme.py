"""Issue 18: pyisomme, an independent ISO-MME reader, reads Example 1's export: every channel
code valid in its code table, every channel equal to ours to print precision.

pyisomme pins numpy 1.26, pandas 2.2 and matplotlib 3.7, which mvma2d's own environment is past,
so it runs in a virtual environment of its own: ``$MVMA2D_PYISOMME_PYTHON``, or one built once in
build/pyisomme-venv (``pip install pyisomme==1.1.0``, a few minutes). The test skips, saying why,
where that environment cannot be built (no network).
"""

import json
import os
import subprocess
import sys
import venv
import warnings

import numpy as np
import pytest

import mvma2d
from mvma2d.io.isomme import read_isomme
from tests.conftest import DECKS, ROOT

VENV = ROOT / "build" / "pyisomme-venv"
READ = """
import json, sys, pyisomme
(test,) = pyisomme.read(sys.argv[1])
print(json.dumps({"test": test.test_number, "title": str(test.test_info.get("Title")), "channels": [
    {"code": str(c.code), "valid": bool(c.code.is_valid()), "unit": str(c.unit),
     "time": c.data.index.tolist(), "values": c.data.iloc[:, 0].tolist()} for c in test.channels]}))
"""


def pyisomme_python() -> str:
    given = os.environ.get("MVMA2D_PYISOMME_PYTHON")
    if given:
        return given
    python = VENV / ("Scripts/python.exe" if sys.platform == "win32" else "bin/python")
    if not python.exists() or subprocess.run([str(python), "-c", "import pyisomme"], capture_output=True).returncode:
        try:
            venv.create(VENV, with_pip=True, clear=True)
            built = subprocess.run([str(python), "-m", "pip", "install", "-q", "pyisomme==1.1.0"],
                                   capture_output=True, text=True, timeout=1200)
        except (OSError, subprocess.TimeoutExpired) as exc:
            pytest.skip(f"could not build pyisomme's environment in {VENV}: {exc}")
        if built.returncode:
            pytest.skip(f"could not install pyisomme into {VENV}: {built.stderr.strip().splitlines()[-1:]}")
    return str(python)


def test_pyisomme_reads_example_1s_export_to_the_same_channels(tmp_path):
    python = pyisomme_python()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        result = mvma2d.simulate(mvma2d.load_deck(DECKS / "tutorial_example_1.dat"))
    root = result.to_isomme(tmp_path, test="EX1")
    read = subprocess.run([python, "-c", READ, str(root)], capture_output=True, text=True, timeout=600)
    assert read.returncode == 0, read.stderr[-2000:]
    theirs = json.loads(read.stdout.strip().splitlines()[-1])
    _, ours = read_isomme(root)
    assert theirs["test"] == "EX1" and theirs["title"] == "MVMA 2-D TUTORIAL EXAMPLE #1"
    assert [c["code"] for c in theirs["channels"]] == [c.code for c in ours]
    for mine, other in zip(ours, theirs["channels"]):
        assert other["valid"], f"{other['code']} is not valid in pyisomme's code table"
        np.testing.assert_allclose(other["values"], mine.values, rtol=0, atol=0, equal_nan=True)
        np.testing.assert_allclose(other["time"], mine.time, rtol=1e-12, atol=1e-12)
    units = {c["code"][12:14]: c["unit"].replace(" ", "") for c in theirs["channels"]}
    assert units == {"AC": "m/s2", "FO": "N", "VE": "m/s", "DS": "m"}
    # and both equal the run's own numbers to the nine digits written
    head = next(c for c in theirs["channels"] if c["code"] == "13HEAD0000H2ACR0")
    table = result.table(6, every_step=True, units="si")["head resultant acceleration [m/s^2]"]
    np.testing.assert_allclose(head["values"], table, rtol=5e-9, atol=1e-9)
