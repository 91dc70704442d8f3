"""Parameter sweeps: one deck, many variants of it, one tidy table of their summary measures.

A *variant* sets deck fields named by their key paths in the TOML form (``controls.integration_step``,
``three_belt.upper_slack``, ``materials.IPMAT.yield_deflection``, ``regions."KNEE BAR".segments[0].motion[0].xa``;
quote a name holding dots, brackets or quotes). ``sweep`` runs every variant, serially or on Dask, and
returns one row per variant: the varied fields, then ``status`` (``completed``, ``stopped`` for a
run that failed with a SimulationError, ``deck error`` for a variant that does not make a valid
deck), ``message``, ``failure time [ms]``, the measures (:func:`summary_measures`) and ``implausible``:
why a completed run is implausible (energy residual over its bound, HIC over 10,000, a measure not
finite), empty when it is not. Failed and flagged runs are rows like the others, never dropped.

The deck travels to the workers in its plain-data form (:func:`mvma2d.deck.serialize.to_plain`),
once per worker; each worker rebuilds it per variant and compiles nothing its numba cache holds.
Rows come back in the design's order and do not depend on where they ran.
"""

from __future__ import annotations

import copy
import difflib
import itertools
import math
import os
import re
import warnings
from collections.abc import Callable, Mapping, Sequence

import numpy as np
import pandas as pd

from mvma2d.deck.model import Deck
from mvma2d.deck.serialize import from_plain, to_plain
from mvma2d.errors import DeckError, DeckWarning, SimulationError

__all__ = ["sweep", "grid", "latin_hypercube", "set_field", "summary_measures", "RESIDUAL_BOUND", "HIC_BOUND"]

#: energy residual, as a fraction of the energy put in, beyond which a completed run is flagged
RESIDUAL_BOUND = 0.01
#: a head HIC beyond which a completed run is flagged as implausible
HIC_BOUND = 10_000.0
_TOKEN = re.compile(r'"((?:[^"\\]|\\.)*)"|([^.\[\]"]+)|\[(\d+)\]|(\.)')


def key_path(key: str) -> list[str | int]:
    """``'regions."KNEE BAR".segments[0].xa'`` -> ``['regions', 'KNEE BAR', 'segments', 0, 'xa']``."""
    parts: list[str | int] = []
    pos = 0
    for m in _TOKEN.finditer(key):
        if m.start() != pos:
            raise ValueError(f"field {key!r}: cannot read it at {key[pos:]!r}")
        pos = m.end()
        quoted, bare, index, _dot = m.groups()
        if quoted is not None:
            parts.append(quoted.replace('\\"', '"'))
        elif bare is not None:
            parts.append(bare.strip())
        elif index is not None:
            parts.append(int(index))
    if pos != len(key) or not parts:
        raise ValueError(f"field {key!r}: expected names joined by dots, with [index] for list items")
    return parts


def set_field(plain: dict, key: str, value) -> None:
    """Set the field ``key`` (a TOML key path) of a deck's plain data to ``value``, in place.

    Raises
    ------
    KeyError
        The path does not name an existing field; the message names the closest names there.
    """
    parts = key_path(key)
    node = plain
    for depth, part in enumerate(parts):
        last = depth == len(parts) - 1
        where = ".".join(str(p) for p in parts[:depth]) or "the deck"
        if isinstance(part, int):
            if not isinstance(node, list) or not -len(node) <= part < len(node):
                raise KeyError(f"field {key!r}: {where} has no item [{part}]")
        elif not isinstance(node, dict) or part not in node:
            names = list(node) if isinstance(node, dict) else []
            close = difflib.get_close_matches(part, names, n=3)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            raise KeyError(f"field {key!r}: {where} has no {part!r}{hint}")
        if last:
            old = node[part]
            if isinstance(old, bool) or (isinstance(old, int) and float(value) == int(float(value))):
                value = type(old)(value)
            node[part] = value.item() if isinstance(value, np.generic) else value
        else:
            node = node[part]


def grid(variants: Mapping[str, Sequence]) -> pd.DataFrame:
    """Every combination of the listed values (a full factorial design), one row per variant."""
    keys = list(variants)
    rows = list(itertools.product(*(list(variants[k]) for k in keys)))
    return pd.DataFrame(rows, columns=keys)


def latin_hypercube(bounds: Mapping[str, tuple[float, float]], n: int, *, seed: int = 0) -> pd.DataFrame:
    """``n`` variants on a Latin hypercube (scipy.stats.qmc) scaled to each field's ``(low, high)``."""
    from scipy.stats import qmc

    keys = list(bounds)
    lo = np.array([bounds[k][0] for k in keys], dtype=float)
    hi = np.array([bounds[k][1] for k in keys], dtype=float)
    sample = qmc.LatinHypercube(d=len(keys), seed=seed).random(n)
    return pd.DataFrame(qmc.scale(sample, lo, hi), columns=keys)


def summary_measures(result) -> dict:
    """The measures of one run, in the deck's output units (names carry them).

    Head HIC, HIC15, HIC36, head and chest resultant severity indices and the chest 3 ms clip
    (category 8, unfiltered); peak femur and tibia axial loads (category 40, both legs); the peak
    normal force of each contact (category 4) and the peak tension of each belt; the energy
    residual's worst fraction of the energy put in. A measure whose category the deck does not
    record is absent.
    """
    from mvma2d.results.belts import peak_tensions
    from mvma2d.results.energy import energy_account
    from mvma2d.results.format import display_system, unit

    out: dict[str, float] = {}
    if not len(result.time):
        return out
    cats = result.categories
    if 8 in cats:
        t = result.table(8).set_index("measure")["value"]
        for name, label in (("head HIC", "head HIC"), ("head HIC15", "head HIC15"), ("head HIC36", "head HIC36"),
                            ("head severity index", "head SI"), ("chest resultant severity index", "chest SI"),
                            ("chest 3 ms clip [g]", "chest 3 ms [g]")):
            out[label] = float(t.get(name, np.nan))
    if 40 in cats:
        t = result.table(40)
        for part in ("femur", "tibia"):
            col = next((c for c in t.columns if c.startswith(f"{part} axial load")), None)
            if col is not None:
                out[f"peak {col}"] = float(np.nanmax(t[col].to_numpy())) if len(t) else np.nan
    if 4 in cats:
        t = result.table(4)
        force = next((c for c in t.columns if c.startswith("normal force")), None)
        if force is not None and len(t):
            for (ellipse, against, segment), group in t.groupby(["ellipse", "against", "segment"], sort=False):
                where = f"{against} / {segment}" if segment else against
                out[f"peak {force.split(' [')[0]}: {ellipse} on {where} [{force.split('[')[1]}"] = \
                    float(np.nanmax(group[force].to_numpy()))
    factor, label = unit("force", display_system(result.deck, None), result.gravity)
    for name, (tension, _) in peak_tensions(result).items():
        out[f"peak tension: {name} [{label}]"] = tension / factor
    fraction, _, _ = energy_account(result).worst()
    out["energy residual [fraction of put in]"] = float(fraction)
    return out


def _implausible(measures: dict) -> str:
    flags = []
    residual = measures.get("energy residual [fraction of put in]", np.nan)
    if residual > RESIDUAL_BOUND:
        flags.append(f"energy residual {100 * residual:.3g} % of the energy put in (bound {100 * RESIDUAL_BOUND:g} %)")
    if measures.get("head HIC", 0.0) > HIC_BOUND:
        flags.append(f"head HIC {measures['head HIC']:.0f} > {HIC_BOUND:g}")
    bad = [k for k, v in measures.items() if not math.isfinite(v)]
    if bad:
        flags.append("not finite: " + ", ".join(bad))
    return "; ".join(flags)


def run_variant(plain: dict, fields: Mapping, measures: Callable | None = None) -> dict:
    """Build the variant ``fields`` of the deck ``plain`` (plain data), simulate it and summarize it."""
    from mvma2d.simulate import simulate

    row = {"status": "completed", "message": "", "failure time [ms]": np.nan}
    data = copy.deepcopy(plain)
    try:
        for key, value in fields.items():
            set_field(data, key, value)
    except (KeyError, ValueError, TypeError) as exc:
        return dict(row, status="deck error", message=str(exc.args[0]) if exc.args else repr(exc))
    issues: list = []
    deck = from_plain(Deck, data, issues=issues)
    if issues:
        return dict(row, status="deck error", message="; ".join(str(i) for i in issues))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeckWarning)
        try:
            result = simulate(deck)
        except DeckError as exc:
            return dict(row, status="deck error", message=str(exc))
        except SimulationError as exc:
            return dict(row, status="stopped", message=str(exc), **{"failure time [ms]": exc.time_ms})
    values = summary_measures(result)
    if measures is not None:
        values.update(measures(result))
    return dict(row, **values, implausible=_implausible(values))


def run_chunk(plain: dict, rows: list[tuple[int, dict]], measures: Callable | None = None) -> list[tuple[int, dict]]:
    """Run a chunk of ``(index, fields)`` variants of one deck: what a worker does with one task."""
    return [(i, run_variant(plain, fields, measures)) for i, fields in rows]


def _design(variants) -> pd.DataFrame:
    if isinstance(variants, pd.DataFrame):
        return variants.reset_index(drop=True)
    if isinstance(variants, Mapping):
        return grid(variants)
    raise TypeError("variants: expected a dict of field -> values (a full grid) or a DataFrame of rows")


def _chunks(n: int, workers: int, chunk: int | None) -> int:
    if chunk:
        return chunk
    return max(1, min(64, n // (8 * max(workers, 1))))   # 8 tasks per worker: balanced, few round trips


def sweep(deck: Deck, variants, *, client=None, measures: Callable | None = None, progress: bool = True,
          chunk: int | None = None) -> pd.DataFrame:
    """Run every variant of ``deck`` and return one row per variant.

    Parameters
    ----------
    deck : Deck
        The base deck; it is not changed.
    variants : dict or DataFrame
        Field key paths (as the TOML form names them) to lists of values, for every combination
        (:func:`grid`), or a DataFrame with one column per field and one row per variant (for
        example :func:`latin_hypercube`).
    client : None, False, str or dask.distributed.Client
        ``None`` starts a Dask LocalCluster of one single-threaded process per core and closes it
        afterwards; a scheduler address (``"tcp://host:8786"``) or a Client runs on that cluster;
        ``False`` runs serially in this process.
    measures : callable, optional
        ``measures(result) -> dict`` of further measures for each completed run (it must be
        picklable to run on a cluster).
    progress : bool
        A progress bar on stderr.
    chunk : int, optional
        Variants per task; default a size that gives each worker about eight tasks.

    Returns
    -------
    DataFrame
        The design's columns, then status, message, failure time [ms], the measures and implausible.
    """
    from tqdm.auto import tqdm

    design = _design(variants)
    plain = to_plain(deck)
    if len(design):   # a field that does not exist is the caller's mistake: say so before running anything
        trial = copy.deepcopy(plain)
        for key in design.columns:
            set_field(trial, key, design[key].iloc[0])
    rows = [(i, {k: v for k, v in zip(design.columns, values, strict=True)})
            for i, values in enumerate(design.itertuples(index=False, name=None))]
    results: dict[int, dict] = {}
    bar = tqdm(total=len(rows), disable=not progress, desc="sweep", unit="run")
    try:
        if client is False:
            for i, fields in rows:
                results[i] = run_variant(plain, fields, measures)
                bar.update(1)
        else:
            _on_dask(client, plain, rows, measures, chunk, results, bar)
    finally:
        bar.close()
    table = pd.concat([design, pd.DataFrame([results[i] for i in range(len(rows))])], axis=1)
    table["implausible"] = table["implausible"].fillna("") if "implausible" in table else ""
    first = list(design.columns) + ["status", "message", "failure time [ms]"]
    return table[first + [c for c in table.columns if c not in first and c != "implausible"] + ["implausible"]]


def _on_dask(client, plain, rows, measures, chunk, results, bar) -> None:
    from dask.distributed import Client, LocalCluster, as_completed

    own = []
    if client is None:
        cluster = LocalCluster(n_workers=os.cpu_count() or 1, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
        own = [client, cluster]
    elif isinstance(client, str):
        client = Client(client)
        own = [client]
    try:
        workers = len(client.scheduler_info().get("workers", {})) or 1
        size = _chunks(len(rows), workers, chunk)
        deck = client.scatter(plain, broadcast=True)
        futures = [client.submit(run_chunk, deck, rows[k:k + size], measures, pure=False)
                   for k in range(0, len(rows), size)]
        for future in as_completed(futures):
            for i, row in future.result():
                results[i] = row
                bar.update(1)
    finally:
        for thing in own:
            thing.close()
