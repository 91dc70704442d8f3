"""The layering of DESIGN.md, enforced: import-linter contracts and a lint pass."""

import shutil
import subprocess
import sys

import pytest

from tests.conftest import ROOT


def test_import_contracts_hold():
    exe = shutil.which("lint-imports")
    if exe is None:
        pytest.fail("import-linter is not installed (pip install -e '.[dev]')")
    run = subprocess.run([exe, "--config", str(ROOT / "pyproject.toml")], cwd=ROOT,
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr


def test_ruff_is_clean():
    run = subprocess.run([sys.executable, "-m", "ruff", "check", "mvma2d", "tests", "validation", "notebooks"],
                         cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr


def test_the_contracts_layer_the_whole_package_and_forbid_sibling_cycles():
    """The contracts lint-imports checks above include the package-wide ones, not only local ones."""
    import tomllib

    contracts = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]["contracts"]
    layered = [c for c in contracts if c["type"] == "layers" and c.get("containers") == ["mvma2d"]]
    assert layered and {"core", "pack", "results", "simulate", "cli"} <= {
        name.strip() for layer in layered[0]["layers"] for name in layer.split("|")}
    assert any(c["type"] == "acyclic_siblings" and c["ancestors"] == ["mvma2d"] for c in contracts)
