"""Sweep throughput (issue 16): runs per minute of Example 1 variants, serially and on a LocalCluster of
this machine's cores, the parallel efficiency and each worker's peak memory, and what the same
number of independent serial processes reach together without Dask (the machine's own scaling).
Prints figures; asserts nothing. ``python validation/sweep_benchmark.py [N]`` (N variants on the cluster, default 200).
"""

import os
import resource
import subprocess
import sys
import time
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import mvma2d  # noqa: E402
from mvma2d.deck.serialize import to_plain  # noqa: E402
from mvma2d.sweeps import latin_hypercube, run_chunk, run_variant, sweep  # noqa: E402

#: four fields of Example 1: the cushion's stiffness, the knee bar's place, the integration step is kept
BOUNDS = {"curves.CSTAT.points[2][1]": (1200.0, 1800.0),
          'regions."KNEE BAR".segments[0].motion[0].xa': (35.5, 37.5),
          'regions."KNEE BAR".segments[0].motion[0].xb': (38.0, 40.0),
          "curves.CSTAT.points[6][1]": (10000.0, 15000.0)}


_SERIAL = """
import sys, time, warnings
warnings.simplefilter("ignore")
sys.path.insert(0, {root!r})
import mvma2d
from mvma2d.sweeps import latin_hypercube, sweep
deck = mvma2d.load_deck({deck!r})
sweep(deck, latin_hypercube({bounds!r}, 2, seed=1), client=False, progress=False)
t = time.perf_counter()
sweep(deck, latin_hypercube({bounds!r}, {n}, seed=5), client=False, progress=False)
print({n} / (time.perf_counter() - t) * 60.0)
"""


def machine_rate(cores: int, n: int) -> float:
    """Runs per minute of ``cores`` serial sweeps in separate processes at once, no Dask: what this
    machine gives to independent processes (its cores share caches, memory and clock)."""
    code = _SERIAL.format(root=str(ROOT), deck=str(ROOT / "decks" / "tutorial_example_1.dat"), bounds=BOUNDS, n=n)
    procs = [subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True) for _ in range(cores)]
    return sum(float(p.communicate()[0].strip().splitlines()[-1]) for p in procs)


def _peak_memory_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def main(n: int = 200) -> None:
    from dask.distributed import Client, LocalCluster

    warnings.simplefilter("ignore")
    deck = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat")
    cores = os.cpu_count() or 1
    sweep(deck, latin_hypercube(BOUNDS, 2, seed=1), client=False, progress=False)   # compile or load the cache
    serial_n = max(20, n // 10)
    t = time.perf_counter()
    serial = sweep(deck, latin_hypercube(BOUNDS, serial_n, seed=2), client=False, progress=False)
    serial_rate = serial_n / (time.perf_counter() - t) * 60.0
    print(f"serial: {serial_n} runs, {serial_rate:8.0f} runs per minute ({60e3 / serial_rate:.1f} ms per run, "
          f"simulate, measures and table included; {(serial['status'] == 'completed').sum()} completed)")
    with LocalCluster(n_workers=cores, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        client.run(run_chunk, to_plain(deck), [(0, {})], run_variant)   # every worker loads the kernels once
        t = time.perf_counter()
        table = sweep(deck, latin_hypercube(BOUNDS, n, seed=4), client=client, progress=False)
        rate = n / (time.perf_counter() - t) * 60.0
        memory = client.run(_peak_memory_mb)
    print(f"LocalCluster of {cores} single-threaded workers: {n} runs, {rate:8.0f} runs per minute, "
          f"parallel efficiency {rate / (cores * serial_rate):.2f} of {cores} x serial "
          f"({(table['status'] == 'completed').sum()} completed)")
    print("peak memory per worker: " + ", ".join(f"{m:.0f} MB" for m in memory.values()))
    independent = machine_rate(cores, serial_n)
    print(f"{cores} independent serial processes at once, no Dask: {independent:8.0f} runs per minute "
          f"({independent / (cores * serial_rate):.2f} of {cores} x serial): Dask reaches {rate / independent:.2f} of it")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 200)
