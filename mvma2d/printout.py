"""The printed output of a run: the categories of cards 1001-1002, in their order, as one text.

The original's output processor printed the requested categories one after
another under the deck's titles; ``printout`` does the same from a Result.
A category asked for but with nothing to show (switched off on cards
107-111, an airbag category without an airbag, a test nobody asked for)
prints its title and the reason instead of a table. Category 45 is the
printer plots of ``mvma2d.plot.printer_plot``.
"""

from __future__ import annotations

from mvma2d.deck.model import DEFAULT_CATEGORY_ORDER
from mvma2d.results import categories
from mvma2d.results.format import title_lines
from mvma2d.results.result import Result

#: a line printer's width [characters]
LINE_WIDTH = 132


def print_order(result: Result) -> list[int]:
    """Categories in printing order: cards 1001-1002 as given, else Figure 13-13's default order."""
    return list(result.deck.output.categories) or list(DEFAULT_CATEGORY_ORDER)


def category_text(result: Result, category: int, *, units: str | None = None,
                  printer_plots: str | None = None) -> str:
    """One category as printed: a heading, then its table, its printer plots (``printer_plots``
    if already drawn), or why it has none."""
    from mvma2d.plot.printer_plot import printer_plot_text

    heading = "\n".join(title_lines(result.deck) + [f"CATEGORY {category}: {categories.TITLES[category]}".upper()])
    if category == 45:
        return heading + "\n\n" + (printer_plot_text(result) if printer_plots is None else printer_plots)
    reason = result.unavailable(category)
    if reason is not None:
        return heading + f"\n\n  nothing to show: {reason}\n"
    table = result.table(category, units=units)
    if category == 0:   # one quantity a line, as Figure 13-16 lists them
        width = int(table["quantity"].str.len().max())
        body = "\n".join(f"{q:<{width}}  {f'{v} {u}'.strip():<24}  {m}".rstrip()
                         for q, m, v, u in table[["quantity", "meaning", "value", "unit"]].itertuples(index=False))
    else:
        body = _text(table)
    if category == 4:  # then a page per belt, as Figure 13-33
        from mvma2d.results.belts import page_heading

        belts = result.belts(units=units)
        for b in result.model.belts.active:
            page = belts[belts["belt"] == result.model.belts.names[b]].drop(columns=["belt", "webbing"])
            body += "\n" + page_heading(result, b) + "\n\n" + _text(page) + "\n"
    return heading + "\n\n" + body + "\n"


def _text(table) -> str:
    return table.to_string(index=False, line_width=LINE_WIDTH, float_format=lambda x: f"{x:.6g}")


def printout(result: Result, *, units: str | None = None, printer_plots: str | None = None,
             categories: list[int] | None = None) -> str:
    """Every category of :func:`print_order` (or ``categories``), each after a rule where the
    original began a page (category 45 from ``printer_plots`` when the caller has drawn them)."""
    order = print_order(result) if categories is None else categories
    return ("=" * LINE_WIDTH + "\n").join(category_text(result, n, units=units, printer_plots=printer_plots)
                                          for n in order)
