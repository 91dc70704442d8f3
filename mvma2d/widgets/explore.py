"""The teaching notebooks' "Try it" cells: controls, the figure a function draws and the numbers it
returns, as one widget.

``ipywidgets.interactive`` draws the figure but not the returned value (its ``auto_display`` is
off; ``interact`` turns it on but displays at once and returns the function). ``explore`` shows
both, the numbers as a table of quantity and value with their units in the names, and keeps the
function itself a plain function that tests call directly.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Mapping

import pandas as pd

__all__ = ["explore", "numbers_table"]


def numbers_table(values) -> pd.DataFrame | None:
    """A mapping of quantity names to numbers as a one-column table; None stays None, a table stays."""
    if values is None or isinstance(values, pd.DataFrame | pd.Series):
        return values
    if not isinstance(values, Mapping):
        raise TypeError(f"expected a mapping of quantity names to numbers, not {type(values).__name__}")
    return pd.DataFrame({"value": pd.Series(list(values.values()), dtype=object)}).set_axis(
        pd.Index(list(values), name="quantity"))


def explore(show: Callable, **controls):
    """``show``'s controls above its figure and the table of the numbers it returns, beside the
    numbers of the controls' starting values (the baseline, computed by the first call).

    Parameters
    ----------
    show : callable
        Draws a figure and returns a mapping of quantity names to numbers (or a DataFrame).
    **controls
        One widget (or interact abbreviation) per argument of ``show``, as for
        ``ipywidgets.interactive``.

    Returns
    -------
    ipywidgets.interactive
        Its ``result`` is the table last shown: ``value``, and after the first change of a control
        ``baseline``, the value at the controls' starting values.
    """
    import ipywidgets as widgets

    first: list = []
    failed: list = []

    @functools.wraps(show)
    def shown(**kwargs):
        try:
            table = numbers_table(show(**kwargs))
        except Exception as exc:
            failed.append(exc)
            raise
        if not first:
            first.append(table)
            return table
        baseline = first[0]
        if isinstance(table, pd.DataFrame) and isinstance(baseline, pd.DataFrame) and list(table.columns) == ["value"]:
            return table.assign(baseline=baseline["value"].reindex(table.index))
        return table

    widget = widgets.interactive(shown, {"auto_display": True}, **controls)
    if failed:   # interactive shows a callback's error and goes on: the cell that builds it must fail
        raise failed[0]
    return widget
