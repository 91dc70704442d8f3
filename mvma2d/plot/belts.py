"""The belts' tensions and elongations against time (category 4's belt pages), with printed data beside them."""

from __future__ import annotations

from matplotlib.figure import Figure

#: the file ``mvma2d run`` draws it to
FIGURE_NAME = "04_belts.png"


def plot_belts(result, *, printed=None, printed_label: str = "printed", units: str | None = None):
    """Tension and elongation of every simulated belt against time.

    Parameters
    ----------
    result : Result
    printed : pandas.DataFrame, optional
        Points to draw beside the upper torso belt (e.g. Figure 13-33's, from
        ``validation/reference/example2_upper_torso_belt.csv``): columns ``time_ms``,
        ``unadjusted_tension_lb`` and ``deflection_in``, in the deck's English units.
    units : {None, 'english', 'metric', 'si'}
        As :meth:`Result.belts`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    pages = result.belts(units=units)
    fig = Figure(figsize=(7.5, 6.0))      # no pyplot: a run's folder check names this file before any figure
    top, bottom = fig.subplots(2, 1, sharex=True)
    force = next(c for c in pages.columns if c.startswith("resultant force"))
    length = next(c for c in pages.columns if c.startswith("deflection ["))
    for name, page in pages.groupby("belt", sort=False):
        if not (page[force] > 0).any():
            top.plot([], [], label=f"{name} ({page['webbing'].iloc[0]}): no tension")
            continue
        line, = top.plot(page["time [ms]"], page[force], label=f"{name} ({page['webbing'].iloc[0]})")
        bottom.plot(page["time [ms]"], page[length], color=line.get_color())
    if printed is not None:
        top.plot(printed["time_ms"], printed["unadjusted_tension_lb"], "k.", label=f"upper torso belt, {printed_label}")
        bottom.plot(printed["time_ms"], printed["deflection_in"], "k.")
    top.set_ylabel(force)
    bottom.set_ylabel(f"elongation {length.split(' ', 1)[1]}")
    bottom.axhline(0.0, color="0.7", lw=0.8)
    bottom.set_xlabel("time [ms]")
    top.legend(fontsize=8)
    top.set_title("belts (category 4); elongation below zero: slack")
    fig.tight_layout()
    return fig
