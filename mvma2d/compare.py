"""Runs beside runs, and beside a physical test: chosen channels overlaid, their differences and
the ISO/TS 18571 rating of each against the reference (:mod:`mvma2d.post.correlation`).

A source is a Result, a saved ``result.npz``, an ISO-MME test (folder or zip), a CSV of test
channels (:func:`mvma2d.read_channels`), or a mapping of names to Series with time [ms] as
the index. A run's channels are those of its ISO-MME export (:mod:`mvma2d.results.isomme`:
SI, ISO channel codes), so that a run and a test name the head's resultant alike; a channel is
chosen by its name or an ISO pattern with ``?`` wildcards (``??HEAD0000??ACR?`` matches a
simulation's ``13HEAD0000H2ACR0`` and a test's ``11HEAD0000H3ACRA``; where it matches one channel
in several filter classes, as a run's unfiltered and filtered ones, the unfiltered), or, in a
run, as ``category:column`` (``48:hip x [in]``).
"""

from __future__ import annotations

import fnmatch
from collections.abc import Mapping
from pathlib import Path
from typing import NamedTuple

import numpy as np
import pandas as pd

from mvma2d.post.correlation import iso18571

__all__ = ["Comparison", "compare", "channels_of"]


def channels_of(source) -> dict[str, pd.Series]:
    """A source's channels by name, each a Series with time [ms] as its index (module docstring)."""
    return _open(source)[0]


def _open(source) -> tuple[dict[str, pd.Series], object]:
    """The source's channels, and the Result it is (None for test data)."""
    from mvma2d.io.channels import read_channels
    from mvma2d.results.result import Result, load_result

    if isinstance(source, (str, Path)):
        path = Path(source)
        source = load_result(path) if path.suffix == ".npz" else read_channels(path)
    if isinstance(source, Result):
        from mvma2d.results.isomme import channels

        out = {}
        for c in channels(source):
            series = pd.Series(c.values, index=pd.Index(c.time * 1e3, name="time [ms]"), name=c.code)
            series.attrs.update(unit=c.unit, description=c.name)
            out[c.code] = series
        return out, source
    if isinstance(source, Mapping):
        return dict(source), None
    raise TypeError(f"a source is a Result, a path or a mapping of names to Series, not {type(source).__name__}")


def pick(found: dict, name: str, result=None) -> pd.Series:
    """The channel ``name`` names in ``found``: the name itself, ``category:column`` in a run
    (``result``), or the one channel an ISO pattern with ``?`` wildcards matches."""
    if ":" in name and result is not None:
        category, column = name.split(":", 1)
        every = int(category) in (1, 6, 7)
        table = result.table(int(category), every_step=every)
        if column not in table.columns:
            raise KeyError(f"category {category} has no column {column!r}; it has {list(table.columns)[1:8]} ...")
        if table["time [ms]"].duplicated().any():
            raise KeyError(f"category {category} has several rows per time (one per contact or belt): name the "
                           "channel by its ISO code, or pass the curve as a Series")
        series = pd.Series(table[column].to_numpy(dtype=float), index=pd.Index(table["time [ms]"], name="time [ms]"),
                           name=name)
        unit = column.rsplit("[", 1)[1].rstrip("]") if "[" in column else ""
        series.attrs.update(unit=unit, description=column)
        return series
    if name in found:
        return found[name]
    matches = [k for k in found if fnmatch.fnmatchcase(k, name.replace("*", "[*]"))]
    if len(matches) > 1 and len({k[:15] for k in matches}) == 1 and len(matches[0]) == 16:
        # one channel in several filter classes (a run's unfiltered and filtered): the unfiltered,
        # unless the pattern names the class
        matches = [k for k in matches if k.endswith("0")] or matches
    if len(matches) == 1:
        return found[matches[0]]
    raise KeyError(f"channel {name!r}: {'several match: ' + ', '.join(matches) if matches else 'none matches'}"
                   f" (the source has {', '.join(list(found)[:12])}{' ...' if len(found) > 12 else ''})")


class Comparison(NamedTuple):
    """What :func:`compare` found: ``table`` (one row per channel and compared source: the
    rating's scores, time shift, peaks and their difference), ``curves`` (channel -> label ->
    Series) and the labels, the reference's first."""

    table: pd.DataFrame
    curves: dict
    labels: list

    def figure(self):
        """One panel per channel: every source's curve, the reference's black."""
        from matplotlib.figure import Figure

        n = len(self.curves)
        fig = Figure(figsize=(9, 0.8 + 2.6 * n))
        axes = fig.subplots(n, 1, squeeze=False)[:, 0]
        for ax, (channel, curves) in zip(axes, self.curves.items()):
            for k, (label, series) in enumerate(curves.items()):
                ax.plot(series.index, series.to_numpy(), lw=1.8 if k == 0 else 1.3, color="black" if k == 0 else None,
                        label=label if k == 0 else f"{label}: ISO 18571 {self._overall(channel, label):.3f}")
            unit = next(iter(curves.values())).attrs.get("unit", "")
            ax.set_ylabel(f"[{unit}]" if unit else "")
            ax.set_title(channel, fontsize=9)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
        axes[-1].set_xlabel("time [ms]")
        fig.subplots_adjust(left=0.1, right=0.97, top=1 - 0.5 / (0.8 + 2.6 * n), bottom=0.5 / (0.8 + 2.6 * n),
                            hspace=0.45)
        return fig

    def _overall(self, channel, label) -> float:
        row = self.table[(self.table["channel"] == channel) & (self.table["source"] == label)]
        return float(row["overall"].iloc[0])


def compare(reference, *others, channels, labels=None, interval=None) -> Comparison:
    """Rate each source's channels against the reference's (ISO/TS 18571) and set them side by side.

    Parameters
    ----------
    reference, *others
        Sources (module docstring): the reference first (a test, or the run others are
        measured against).
    channels : list of str
        Channel names or patterns; each is looked up in every source.
    labels : list of str, optional
        A label per source; default ``reference``, ``1``, ``2``...
    interval : (float, float), optional
        The evaluation interval [ms]; default where the curves share time.

    Returns
    -------
    Comparison

    Raises
    ------
    KeyError
        A channel a source does not have (the message lists what it has).
    ValueError
        Units that differ between the sources for one channel.
    """
    sources = [reference, *others]
    if not others:
        raise ValueError("compare needs a reference and at least one source to set beside it")
    labels = list(labels) if labels is not None else ["reference", *(str(k) for k in range(1, len(others) + 1))]
    if len(labels) != len(sources):
        raise ValueError(f"{len(labels)} labels for {len(sources)} sources")
    opened = [_open(s) for s in sources]
    rows, curves = [], {}
    for channel in channels:
        picked = [pick(found, channel, result) for found, result in opened]
        units = {p.attrs.get("unit", "") for p in picked} - {""}
        if len(units) > 1:
            raise ValueError(f"channel {channel!r}: the sources give it in different units ({', '.join(sorted(units))})")
        curves[channel] = dict(zip(labels, picked))
        ref = picked[0]
        window = None if interval is None else (interval[0] * 1e-3, interval[1] * 1e-3)
        for label, series in zip(labels[1:], picked[1:]):
            rating = iso18571(ref.index.to_numpy() * 1e-3, ref.to_numpy(), series.index.to_numpy() * 1e-3,
                              series.to_numpy(), interval=window)
            k_ref, k = int(np.nanargmax(np.abs(ref.to_numpy()))), int(np.nanargmax(np.abs(series.to_numpy())))
            peak_ref, peak = float(ref.iloc[k_ref]), float(series.iloc[k])
            rows.append({"channel": channel, "source": label, "overall": rating.overall, "grade": rating.grade,
                         "corridor": rating.corridor, "phase": rating.phase, "magnitude": rating.magnitude,
                         "slope": rating.slope, "time shift [ms]": rating.shift * 1e3,
                         "peak": peak, "peak time [ms]": float(series.index[k]), "reference peak": peak_ref,
                         "reference peak time [ms]": float(ref.index[k_ref]),
                         "peak difference [%]": 100 * (peak - peak_ref) / peak_ref if peak_ref else np.nan,
                         "unit": next(iter(units), "")})
    return Comparison(pd.DataFrame(rows), curves, labels)
