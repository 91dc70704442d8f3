"""Test channels to set beside a run: from an ISO-MME test (folder or zip) or a CSV file, as one
``pandas.Series`` per channel with time [ms] as the index."""

from __future__ import annotations

import re
from pathlib import Path

import pandas as pd

from mvma2d.io.isomme import read_isomme

_TIME_UNITS = {"ms": 1.0, "s": 1e3, "us": 1e-3}


def read_channels(path) -> dict[str, pd.Series]:
    """Every channel of a test, by name: an ISO-MME test (its channel codes are the names) or a CSV
    file (its first column time, named with its unit in brackets, ``time [ms]`` or ``time [s]``;
    every other numeric column a channel, named as its header).

    Each Series has time [ms] as its index, its values in the file's unit, and in ``attrs`` its
    ``unit`` and ``description`` (the ISO-MME channel name), so that a comparison can check units.

    Raises
    ------
    ValueError
        For a file that is neither, or a CSV whose first column is not a time with its unit.
    """
    path = Path(path)
    if path.is_dir() or path.suffix.lower() in (".zip", ".mme"):
        _, channels = read_isomme(path.parent if path.suffix.lower() == ".mme" else path)
        out = {}
        for c in channels:
            series = pd.Series(c.values, index=pd.Index(c.time * 1e3, name="time [ms]"), name=c.code)
            series.attrs.update(unit=c.unit, description=c.name)
            out[c.code] = series
        return out
    table = pd.read_csv(path)
    first = str(table.columns[0])
    match = re.fullmatch(r"\s*time\s*\[(ms|s|us)\]\s*", first, flags=re.IGNORECASE)
    if match is None:
        raise ValueError(f"{path}: the first column should be the time with its unit, 'time [ms]' or "
                         f"'time [s]'; it is {first!r}")
    time = pd.Index(table[first].to_numpy(dtype=float) * _TIME_UNITS[match.group(1).lower()], name="time [ms]")
    out = {}
    for name in table.columns[1:]:
        if not pd.api.types.is_numeric_dtype(table[name]):
            continue
        series = pd.Series(table[name].to_numpy(dtype=float), index=time, name=str(name))
        unit = re.search(r"\[([^\]]+)\]\s*$", str(name))
        series.attrs.update(unit=unit.group(1) if unit else "", description=str(name))
        out[str(name)] = series
    return out
