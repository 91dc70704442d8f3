"""PostureEditor: the 14 coordinates of cards 301 and 303, the time-zero residuals, the solver."""

from __future__ import annotations

import time

import ipywidgets as w

from mvma2d.deck import units
from mvma2d.deck.model import Deck
from mvma2d.plot.printer_plot import geometry
from mvma2d.plot.stick import draw_posture, force_arrows, frame_limits
from mvma2d.positioning.equilibrium import (
    COORDINATES,
    DEFAULT_FREE,
    LINKS,
    TimeZero,
    get_coordinate,
    set_coordinate,
    solve_equilibrium,
)
from mvma2d.widgets._base import Editor


class PostureEditor(Editor):
    """Slide the occupant into position and watch the time-zero residuals of slide 7-8.

    One slider per coordinate (link angles [deg], X2, Z2, neck length and
    shoulder xs, zs [deck length]); the stick figure with the interior and the
    contact forces at time zero; the residuals; a button that runs
    :func:`mvma2d.positioning.solve_equilibrium` on the chosen coordinates;
    saving to a card or TOML deck. Callbacks: :meth:`set_coordinate`,
    :meth:`solve`, :meth:`save`; ``widget`` is the whole editor to display.

    Parameters
    ----------
    deck : Deck
        Copied; the editor never changes the caller's deck.
    """

    def __init__(self, deck: Deck):
        super().__init__(deck)
        self.evaluate = TimeZero(self.deck)
        self._quiet = False
        english = self.deck.controls.units == units.ENGLISH
        span = 10.0 if english else 25.0
        self.sliders = {}
        for name in COORDINATES:
            value = get_coordinate(self.deck, name)
            if name in LINKS:
                slider = w.FloatSlider(value=value, min=-180.0, max=180.0, step=0.5, description=name)
            else:
                slider = w.FloatSlider(value=value, min=value - span, max=value + span, step=0.02,
                                       description=name)
            slider.continuous_update = False
            slider.observe(lambda change, n=name: self._on_slider(n, change), names="value")
            self.sliders[name] = slider
        self.free = w.SelectMultiple(options=COORDINATES, value=DEFAULT_FREE, description="free", rows=8)
        self.solve_button = w.Button(description="solve equilibrium", button_style="primary")
        self.solve_button.on_click(lambda _: self.solve())
        self.table = w.HTML()
        self.residuals = None
        self.last_update_seconds = 0.0
        self.update()
        controls = w.VBox(list(self.sliders.values()))
        actions = w.VBox([self.free, self.solve_button, self.path, self.overwrite, self.save_button])
        self.widget = w.VBox([w.HBox([controls, w.VBox([self.image, self.table])]), actions, self.status])

    def _on_slider(self, name, change):
        if not self._quiet:
            self.set_coordinate(name, change["new"])

    def set_coordinate(self, name: str, value: float):
        """Move one coordinate (deck units), recompute the residuals and redraw; returns them."""
        set_coordinate(self.deck, name, value)
        return self.update()

    def update(self):
        """Residuals of the editor's deck, then the figure and the table; returns the residuals."""
        start = time.perf_counter()
        values = {name: get_coordinate(self.deck, name) for name in COORDINATES}
        self.residuals = self.evaluate(values)
        self.redraw()
        self.table.value = self._table_html()
        self.last_update_seconds = time.perf_counter() - start
        self.say(self.residuals.summary())
        return self.residuals

    def draw(self, ax) -> None:
        model, run = self.evaluate.last_model, self.evaluate.last_run
        metres = units.to_si("length", self.deck.controls.output_units or self.deck.controls.units)
        newtons = self.evaluate.force_unit
        vehicle = run.vehicle_half[0]
        first = run.histories(0)
        geo = geometry(model, first["q"][0], vehicle, model.time.start, metres)
        arrows = force_arrows(first["applied"][0], vehicle, metres, newtons)
        limits = frame_limits(geo.outline_points())
        width = limits[0][1] - limits[0][0]
        scale = 0.15 * width / self.residuals.weight if self.residuals.weight > 0 else 0.0
        draw_posture(ax, geo, arrows=arrows, force_scale=scale, label=self.length_label,
                     title="time zero: applied forces in red", limits=limits)

    def _table_html(self) -> str:
        t = self.residuals.table()
        rows = "".join(f"<tr><td>{m}</td><td style='text-align:right'>{v:.4g}</td><td>{u}</td></tr>"
                       for m, v, u in t.itertuples(index=False))
        return f"<table style='font-size:small'>{rows}</table>"

    def solve(self, free=None, *, settle_time: float = 0.3):
        """Run :func:`solve_equilibrium` on the chosen coordinates (default: the ``free`` box) and take
        its posture; the sliders follow. Returns the :class:`Equilibrium`."""
        free = tuple(self.free.value if free is None else free)
        try:
            found = solve_equilibrium(self.deck, free, settle_time=settle_time)
        except (KeyError, ValueError) as exc:
            self.say(f"cannot solve: {exc}", error=True)
            return None
        self.deck = found.deck
        self.evaluate = TimeZero(self.deck)
        self._quiet = True
        try:
            for name, slider in self.sliders.items():
                value = get_coordinate(self.deck, name)
                slider.min, slider.max = min(slider.min, value), max(slider.max, value)
                slider.value = value
        finally:
            self._quiet = False
        self.update()
        self.say("solved: before " + found.before.summary() + "<br>after " + found.after.summary())
        return found
