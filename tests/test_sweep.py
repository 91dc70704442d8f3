"""Parameter sweeps (mvma2d.sweep, mvma2d.sweeps; issue 16 items 1-3): field paths, designs, failed and flagged rows,
and the same table serially, on a LocalCluster and on a scheduler started as separate processes."""

import json
import os
import subprocess
import sys
import time
import warnings

import numpy as np
import pandas as pd
import pytest

import mvma2d
from mvma2d.sweeps import grid, key_path, latin_hypercube, sweep, with_field
from tests.conftest import DECKS, ROOT


@pytest.fixture(scope="module")
def example_1():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return mvma2d.load_deck(DECKS / "tutorial_example_1.dat")


#: Example 1 at its own step and at 10 ms, which runs away (the neck at 120 ms), with the output and
#: plot steps both allow
DIVERGING = {"controls.integration_step": [1.0, 10.0], "controls.output_step": [20.0], "controls.plot_step": [20.0],
             "curves.CSTAT.points[2][1]": [1460.0, 1800.0]}


def test_key_paths_name_fields_as_the_toml_form_does():
    assert key_path('regions."KNEE BAR".segments[0].xa') == ["regions", "KNEE BAR", "segments", 0, "xa"]
    assert key_path("controls.integration_step") == ["controls", "integration_step"]
    assert key_path('materials."6% WEBBING #1".spike_peak') == ["materials", "6% WEBBING #1", "spike_peak"]
    with pytest.raises(ValueError):
        key_path("controls..x[")


def test_with_field_changes_one_value_and_shares_the_rest(example_1):
    d = with_field(example_1, 'regions."KNEE BAR".segments[0].motion[0].xa', 36.0)
    assert d.regions["KNEE BAR"].segments[0].motion[0].xa == 36.0
    assert example_1.regions["KNEE BAR"].segments[0].motion[0].xa == 36.62   # the base is not changed
    assert d.regions["WINDSHIELD"] is example_1.regions["WINDSHIELD"] and d.body is example_1.body
    d = with_field(example_1, "controls.belt_system", 2.0)
    assert d.controls.belt_system == 2 and isinstance(d.controls.belt_system, int)
    assert with_field(example_1, "titles.100", "A").titles[100] == "A"
    with pytest.raises(KeyError, match="did you mean integration_step"):
        with_field(example_1, "controls.integraton_step", 1.0)
    with pytest.raises(KeyError, match=r"has no item \[9\]"):
        with_field(example_1, 'regions."KNEE BAR".segments[9].name', "X")
    with pytest.raises(ValueError, match="finite number"):
        with_field(example_1, "controls.integration_step", float("nan"))
    with pytest.raises(ValueError, match="whole number"):
        with_field(example_1, "controls.belt_system", 1.5)


def test_a_variant_is_the_deck_with_its_fields_set(example_1):
    """The sweep's row for a variant holds the measures of that deck simulated on its own."""
    import copy

    from mvma2d.sweeps import summary_measures

    table = sweep(example_1, {"curves.CSTAT.points[2][1]": [1800.0]}, client=False, progress=False)
    d = copy.deepcopy(example_1)
    d.curves["CSTAT"].points[2][1] = 1800.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        expected = summary_measures(mvma2d.simulate(d))
    for name, value in expected.items():
        assert table.loc[0, name] == value, name


def test_designs():
    g = grid({"a": [1, 2, 3], "b": [10.0, 20.0]})
    assert len(g) == 6 and list(g.columns) == ["a", "b"] and set(g["a"]) == {1, 2, 3}
    lhs = latin_hypercube({"x": (0.0, 1.0), "y": (-5.0, 5.0)}, 20, seed=3)
    assert lhs.shape == (20, 2)
    assert lhs["y"].between(-5.0, 5.0).all()
    # a Latin hypercube: one sample in each of the 20 equal bins of each field
    assert sorted(np.floor(lhs["x"] * 20).astype(int)) == list(range(20))
    pd.testing.assert_frame_equal(lhs, latin_hypercube({"x": (0.0, 1.0), "y": (-5.0, 5.0)}, 20, seed=3))


def test_failed_runs_are_rows_with_their_message(example_1):
    table = sweep(example_1, DIVERGING, client=False, progress=False)
    assert len(table) == 4
    assert list(table.columns[:4]) == list(DIVERGING)
    done = table[table["controls.integration_step"] == 1.0]
    stopped = table[table["controls.integration_step"] == 10.0]
    assert (done["status"] == "completed").all() and (done["implausible"] == "").all()
    assert (done["head HIC"] > 100).all()
    assert (stopped["status"] == "stopped").all()
    assert stopped["message"].str.contains("run away").all()
    assert (stopped["failure time [ms]"] > 0).all() and stopped["head HIC"].isna().all()
    # the stiffer cushion curve (CSTAT at 0.05 in) moves the hip's peak on it: the variant took effect
    hip = done["peak normal force: HIP on SEAT CUSHION / CUSHION LINE 1 [lb]"].to_numpy()
    assert hip[0] != hip[1]


def test_an_implausible_run_is_flagged_not_dropped(example_1, monkeypatch):
    import mvma2d.sweeps as sw

    monkeypatch.setattr(sw, "HIC_BOUND", 100.0)   # Example 1's HIC (2649) is then implausible
    table = sweep(example_1, {"controls.integration_step": [1.0]}, client=False, progress=False)
    assert table.loc[0, "status"] == "completed"
    assert "head HIC 2649 > 100" in table.loc[0, "implausible"]


def test_a_variant_that_breaks_the_deck_is_a_row(example_1):
    table = sweep(example_1, {"controls.output_step": [5.0, 2.5]}, client=False, progress=False)
    assert list(table["status"]) == ["completed", "deck error"]
    assert "output step" in table.loc[1, "message"]


def _count_rebuilds():
    """On a worker: count how often the sweep's deck cache misses."""
    from mvma2d import sweeps

    original = sweeps._worker_deck
    sweeps.REBUILDS = 0

    def counting(plain):
        sweeps.REBUILDS += not (sweeps._LAST and sweeps._LAST[0][0] is plain)
        return original(plain)

    sweeps._worker_deck = counting


def _rebuilds():
    from mvma2d import sweeps

    return sweeps.REBUILDS


def test_a_local_cluster_gives_the_serial_table_bit_for_bit(example_1):
    serial = sweep(example_1, DIVERGING, client=False, progress=False)
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        client.run(_count_rebuilds)
        parallel = sweep(example_1, DIVERGING, client=client, progress=False, chunk=1)
        # each worker rebuilt the deck for its first chunk only (the deck is scattered as one object)
        assert max(client.run(_rebuilds).values()) == 1
        # a second sweep of another base deck on the same workers: they rebuild it, not reuse the first
        other = with_field(example_1, "curves.CSTAT.points[1][1]", 1500.0)
        again = sweep(other, {"controls.integration_step": [1.0]}, client=client, progress=False)
    pd.testing.assert_frame_equal(parallel, serial, check_exact=True)
    pd.testing.assert_frame_equal(again, sweep(other, {"controls.integration_step": [1.0]}, client=False,
                                               progress=False), check_exact=True)


def test_a_sweep_runs_through_a_scheduler_address(example_1, tmp_path):
    """A scheduler and two workers started as separate processes (``dask scheduler``, ``dask worker``)
    on localhost; the sweep connects by address and gives the serial table."""
    file = tmp_path / "scheduler.json"
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    scheduler = subprocess.Popen([sys.executable, "-m", "dask", "scheduler", "--host", "127.0.0.1", "--port", "0",
                                  "--no-dashboard", "--scheduler-file", str(file)], env=env,
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    workers = None
    try:
        for _ in range(600):
            if file.exists() and file.read_text().strip():
                break
            time.sleep(0.1)
        address = json.loads(file.read_text())["address"]
        workers = subprocess.Popen([sys.executable, "-m", "dask", "worker", address, "--nworkers", "2",
                                    "--nthreads", "1", "--no-dashboard"], env=env, cwd=tmp_path,
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        from dask.distributed import Client

        with Client(address) as client:
            client.wait_for_workers(2, timeout=120)
        table = sweep(example_1, DIVERGING, client=address, progress=False)
    finally:
        for p in (workers, scheduler):
            if p is not None:
                p.terminate()
                p.wait(timeout=30)
    pd.testing.assert_frame_equal(table, sweep(example_1, DIVERGING, client=False, progress=False), check_exact=True)


def test_the_sweep_command_writes_a_table_and_never_overwrites(tmp_path, capsys):
    from mvma2d.cli import main

    out = tmp_path / "sweep.csv"
    args = ["sweep", str(DECKS / "tutorial_example_1.dat"), "--vary", "controls.integration_step=1,10",
            "--vary", "controls.output_step=20", "--vary", "controls.plot_step=20", "--serial", "--quiet",
            "--out", str(out)]
    assert main(args) == 0
    assert "2 runs, 1 completed, 1 stopped, 0 flagged implausible" in capsys.readouterr().out
    table = pd.read_csv(out)   # plain CSV: one header row
    assert list(table["status"]) == ["completed", "stopped"]
    before = out.read_bytes()
    assert main(args) == 1
    assert "exists" in capsys.readouterr().err and out.read_bytes() == before
    assert main(["sweep", str(DECKS / "tutorial_example_1.dat"), "--vary", "controls.integration_step", "--serial",
                 "--out", str(tmp_path / "x.csv")]) == 1
    assert "expected FIELD=V1,V2" in capsys.readouterr().err
    assert main(["sweep", str(DECKS / "tutorial_example_1.dat"), "--vary", "controls.integraton_step=1", "--serial",
                 "--out", str(tmp_path / "y.csv")]) == 1
    assert "did you mean integration_step" in capsys.readouterr().err
    lhs = tmp_path / "lhs.csv"
    assert main(["sweep", str(DECKS / "tutorial_example_1.dat"), "--design", "lhs", "--n", "3", "--vary",
                 "curves.CSTAT.points[2][1]=1200:1800", "--serial", "--quiet", "--out", str(lhs)]) == 0
    assert pd.read_csv(lhs)["curves.CSTAT.points[2][1]"].between(1200, 1800).all()
