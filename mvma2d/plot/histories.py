"""Time-history figures of any category's columns."""

from __future__ import annotations

import math

import matplotlib.pyplot as plt

from mvma2d.results import categories
from mvma2d.results.format import title_lines


def plot_category(result, category, *, columns=None, units=None, every_step=False, ncols=3, figsize=None):
    """Small multiples of a category's columns against time.

    Parameters
    ----------
    result : Result
    category : int or str
    columns : list of str, optional
        Column names to draw; all but time by default.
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
    time = table.columns[0]
    columns = [c for c in table.columns[1:]] if columns is None else list(columns)
    nrows = math.ceil(len(columns) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=figsize or (4 * ncols, 2.6 * nrows), squeeze=False,
                             sharex=True, layout="constrained")
    for ax, col in zip(axes.flat, columns):
        ax.plot(table[time], table[col], lw=1.5)
        ax.set_title(col, fontsize=9)
        ax.grid(alpha=0.3)
    for ax in list(axes.flat)[len(columns):]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel(time)
    heading = " / ".join(title_lines(result.deck))
    fig.suptitle(f"{categories.TITLES[n]}\n{heading}", fontsize=10)
    return fig
