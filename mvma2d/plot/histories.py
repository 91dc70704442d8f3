"""Time-history figures of any category's columns."""

from __future__ import annotations

import math
import textwrap

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from mvma2d.results import categories
from mvma2d.results.format import title_lines


def plot_category(result, category, *, columns=None, units=None, every_step=False, ncols=3, figsize=None, most=10):
    """A category's numbers as a figure, whatever the table's shape.

    * A time history (one row per time): small multiples, one panel per numeric column.
    * A long table (several rows per time, as category 4's one row per contact): one panel per
      numeric column, one line per key (its text columns: ellipse, against, segment...), the
      ``most`` keys with the largest peaks.
    * A table without time (categories 8, 9 and 41-44, one row per measure): a bar per row of its
      ``value`` column (or first numeric column), each labelled with its number.

    Text columns are never drawn as numbers.

    Parameters
    ----------
    result : Result
    category : int or str
    columns : list of str, optional
        Numeric column names to draw; all by default.
    units : {None, 'english', 'metric', 'si'}
    every_step : bool
        Draw every integration step (categories recorded that finely).
    ncols : int
        Panels per row.

    Returns
    -------
    matplotlib.figure.Figure
    """
    n = categories.lookup(category)
    table = result.table(n, units=units, every_step=every_step)
    numeric = [c for c in table.columns if pd.api.types.is_numeric_dtype(table[c])
               and not pd.api.types.is_bool_dtype(table[c])]
    text = [c for c in table.columns if c not in numeric]
    heading = textwrap.shorten(" / ".join(title_lines(result.deck)), 100)
    time = next((c for c in table.columns if str(c).startswith("time [")), None)
    if time is None:
        return _bars(table, n, text, numeric, columns, heading, figsize)
    columns = [c for c in numeric if c != time] if columns is None else list(columns)
    # a long table's rows are told apart by the text columns that lead it (category 4: ellipse,
    # against, segment); later text columns (a contact's state) change along a history
    after = list(table.columns[list(table.columns).index(time) + 1:])
    keys = after[:next((k for k, c in enumerate(after) if c in numeric), len(after))]
    long = bool(keys) and table[time].duplicated().any()
    nrows = max(1, math.ceil(len(columns) / ncols))
    fig, axes = plt.subplots(nrows, ncols, figsize=figsize or (4 * ncols, 2.6 * nrows), squeeze=False,
                             sharex=True, layout="constrained")
    groups = _keys(table, keys, columns, most) if long else [((), table)]
    for ax, col in zip(axes.flat, columns):
        for key, rows in groups:
            ax.plot(rows[time], rows[col], lw=1.3, label=" / ".join(dict.fromkeys(str(k) for k in key if str(k))) or None)
        ax.set_title(col, fontsize=9)
        ax.grid(alpha=0.3)
    if long and groups:
        axes.flat[0].legend(fontsize=6.5, loc="best")
    for ax in list(axes.flat)[len(columns):]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel(time)
    fig.suptitle(f"{categories.TITLES[n]}\n{heading}", fontsize=10)
    return fig


def _keys(table, keys, columns, most):
    """The long table's rows by key (the values of its ``keys`` columns), the ``most`` largest by
    peak first; keys whose numbers are zero throughout left out."""
    peaks = []
    for key, rows in table.groupby(keys, sort=False):
        peak = float(np.nanmax(np.abs(rows[columns].to_numpy(dtype=float)), initial=0.0))
        if peak > 0:
            peaks.append((peak, key if isinstance(key, tuple) else (key,), rows))
    peaks.sort(key=lambda p: -p[0])
    return [(key, rows) for _, key, rows in peaks[:most]]


def _bars(table, n, text, numeric, columns, heading, figsize):
    """One bar per row of a table without time, labelled with its number."""
    label = text[0] if text else None
    value = (columns or ["value" if "value" in numeric else (numeric[0] if numeric else None)])[0]
    fig, ax = plt.subplots(figsize=figsize or (8, 0.5 + 0.35 * max(len(table), 1)), layout="constrained")
    if value is None or not len(table):
        ax.text(0.5, 0.5, "no numbers to draw", transform=ax.transAxes, ha="center")
        ax.set_axis_off()
    else:
        names = table[label].astype(str) if label else table.index.astype(str)
        values = table[value].to_numpy(dtype=float)
        ax.barh(range(len(values)), np.nan_to_num(values), color="tab:blue")
        ax.set_yticks(range(len(values)), names, fontsize=8)
        ax.invert_yaxis()
        for k, v in enumerate(values):
            ax.text(np.nan_to_num(v), k, f" {v:.4g}", va="center", fontsize=8)
        positive = values[np.isfinite(values) & (values > 0)]
        if positive.size and (values[np.isfinite(values)] > 0).all() and positive.max() / positive.min() > 100:
            ax.set_xscale("log")
        ax.set_xlabel(value)
        ax.grid(alpha=0.3, axis="x")
    fig.suptitle(f"{categories.TITLES[n]}\n{heading}", fontsize=10)
    return fig
