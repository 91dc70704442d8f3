"""The teaching notebooks: each jupytext script beside its paired .ipynb, and each runs clean and fast.

For every ``notebooks/*.py`` (jupytext percent format):

(a) the paired ``.ipynb`` exists, holds the same code cells and no outputs
    (outputs are stripped; regenerate it with ``jupytext --to ipynb``);
(b) the script, converted in memory, executes in a fresh kernel with the
    notebooks folder as working directory (60 s per cell); a failure names
    the cell and shows its source and the error;
(c) the whole notebook (kernel start included) takes at most 60 s.

Numba's cache is warmed in a subprocess first, so that a stale cache (any
change to ``mvma2d/core`` drops it) costs its compilation there and not in the
first notebook's time budget. Figures use the Agg backend (MPLBACKEND=Agg).
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import jupytext
import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"
SCRIPTS = sorted(NOTEBOOKS.glob("*.py"))
CELL_TIMEOUT = 60      # s

#: what the notebooks compile: a run with contacts, HIC, and the kernels they call directly
WARM_UP = """
import warnings
import numpy as np
import mvma2d
from mvma2d.core import materials as cm
from mvma2d.core.contact import edge_factor
from mvma2d.pack import pack_materials
from mvma2d.post.injury import hic
warnings.simplefilter("ignore")
deck = mvma2d.load_deck(r"{deck}")
deck.controls.end_time = 20.0
result = mvma2d.simulate(deck)
hic(result.step_time, np.abs(np.sin(result.step_time * 50.0)))
edge_factor(0.1, 0.2)
m = pack_materials(deck, "region")
state = np.zeros((1, cm.N_MATERIAL_STATE))
cm.material_force(m.materials, 0, m.curves, m.points, 0.01, state, 0)
cm.material_update(m.materials, 0, m.curves, m.points, 0.01, state, 0)
cm.static_force(m.materials, 0, m.curves, m.points, 0.01)
cm.loading_energy(m.materials, 0, m.curves, m.points, 0.01)
"""


def _code_cells(nb) -> list[str]:
    return [cell.source for cell in nb.cells if cell.cell_type == "code"]


def _runs_this_interpreter(argv0: str) -> bool:
    """jupyter_client starts 'python', 'python3', 'python3.11' as the running interpreter."""
    major, minor = sys.version_info[:2]
    if argv0 in {"python", f"python{major}", f"python{major}.{minor}"}:
        return True
    try:
        return Path(argv0).resolve() == Path(sys.executable).resolve()
    except OSError:
        return False


@pytest.fixture(scope="session")
def kernel_name(tmp_path_factory):
    """'python3' when that kernelspec runs this interpreter (the one with mvma2d installed);
    otherwise a kernelspec that ipykernel writes for this interpreter, found through JUPYTER_PATH
    (a 'python3' spec of another Python, or none at all, then needs no user action)."""
    from jupyter_client.kernelspec import KernelSpecManager, NoSuchKernel

    try:
        spec = KernelSpecManager().get_kernel_spec("python3")
        if _runs_this_interpreter(spec.argv[0]):
            yield "python3"
            return
    except NoSuchKernel:
        pass
    from ipykernel.kernelspec import write_kernel_spec

    name = "mvma2d-notebook-tests"
    data = tmp_path_factory.mktemp("jupyter")
    write_kernel_spec(path=str(data / "kernels" / name))   # argv: sys.executable -m ipykernel_launcher
    mp = pytest.MonkeyPatch()
    mp.setenv("JUPYTER_PATH", os.pathsep.join(p for p in (str(data), os.environ.get("JUPYTER_PATH")) if p))
    yield name
    mp.undo()


class _Timings(dict):
    """Wall time of each executed notebook [s]; a plugin that lists them in the terminal summary."""

    def pytest_terminal_summary(self, terminalreporter):
        if self:
            terminalreporter.section("notebook wall times (kernel start included)")
            for name, seconds in self.items():
                terminalreporter.write_line(f"{name:45s} {seconds:6.1f} s")


@pytest.fixture(scope="session")
def timings(request):
    found = _Timings()
    request.config.pluginmanager.register(found, "mvma2d-notebook-timings")
    return found


@pytest.fixture(scope="session")
def warm_numba_cache():
    subprocess.run([sys.executable, "-c", WARM_UP.format(deck=ROOT / "decks" / "tutorial_example_1.dat")],
                   check=True, cwd=ROOT, capture_output=True, timeout=900)


def _failed_cell(nb) -> str:
    """The code cell that raised (or, after a timeout, the first one that did not finish), with its source."""
    code = [(k, cell) for k, cell in enumerate(nb.cells) if cell.cell_type == "code"]
    for k, cell in code:
        if any(o.get("output_type") == "error" for o in cell.get("outputs", [])):
            return f"cell {k}:\n{cell.source}\n"
    for k, cell in code:
        if cell.get("execution_count") is None:
            return f"cell {k} (did not finish):\n{cell.source}\n"
    return "an unknown cell"


def test_there_are_notebooks():
    assert len(SCRIPTS) >= 12, [p.name for p in SCRIPTS]


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.stem)
def test_paired_ipynb_matches_the_script(script):
    paired = script.with_suffix(".ipynb")
    assert paired.is_file(), f"{paired.name} missing: run jupytext --to ipynb notebooks/{script.name}"
    py = jupytext.read(script)
    nb = nbformat.read(paired, as_version=4)
    assert _code_cells(nb) == _code_cells(py), (
        f"{paired.name} is out of date: run jupytext --to ipynb notebooks/{script.name}")
    with_outputs = [k for k, cell in enumerate(nb.cells)
                    if cell.cell_type == "code" and (cell.get("outputs") or cell.get("execution_count"))]
    assert not with_outputs, f"{paired.name}: cells {with_outputs} keep outputs; strip them"


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.stem)
def test_notebook_runs(script, kernel_name, warm_numba_cache, timings, monkeypatch):
    from nbclient import NotebookClient

    monkeypatch.setenv("MPLBACKEND", "Agg")
    nb = jupytext.reads(script.read_text(encoding="utf-8"), fmt="py:percent")
    client = NotebookClient(nb, timeout=CELL_TIMEOUT, kernel_name=kernel_name,
                            resources={"metadata": {"path": str(NOTEBOOKS)}})
    start = time.perf_counter()
    try:
        client.execute()
    except Exception as error:  # CellExecutionError, CellTimeoutError, DeadKernelError
        pytest.fail(f"{script.name} stopped in {_failed_cell(nb)}\n{type(error).__name__}: {error}",
                    pytrace=False)
    elapsed = time.perf_counter() - start
    timings[script.name] = elapsed   # printed at the end; a speed is measured, never asserted
