"""PostureEditor: the 14 coordinates of cards 301 and 303, the time-zero residuals, the solver."""

from __future__ import annotations

import asyncio
import threading
import time

import ipywidgets as w
import numpy as np

from mvma2d.deck import units
from mvma2d.deck.model import Deck
from mvma2d.plot.printer_plot import geometry
from mvma2d.plot.stick import draw_links, draw_posture, force_arrows
from mvma2d.positioning.equilibrium import (
    COORDINATES,
    DEFAULT_FREE,
    LINKS,
    SolveCancelled,
    TimeZero,
    get_coordinate,
    set_coordinate,
    solve_equilibrium,
)
from mvma2d.widgets._base import Editor

#: slider half-ranges around the loaded value: (angles [deg], lengths [in], lengths [cm]) by the range
#: control's choice; steps of a tenth of a degree and a hundredth of an inch (0.025 cm)
RANGES = {"fine": (30.0, 3.0, 7.5), "wide": (90.0, 9.0, 22.5), "full": (180.0, 30.0, 75.0)}
ANGLE_STEP, INCH_STEP, CM_STEP = 0.1, 0.01, 0.025
#: the residual table's colours against the goal of slide 7-8, "nearness to zero" (the tutorial gives
#: no numbers; these are DEFINED): |value| up to the first is green, up to the second amber, beyond red.
#: Example 1's own start (upper torso 0.89 g, hip 1.71 g, upward force +27 % of the weight, which
#: the tutorial calls "not great enough to significantly affect the simulation results") is amber-red.
GOALS = {"g": (0.1, 1.0), "rad/s^2": (10.0, 100.0), "ratio": (0.05, 0.30)}
COLOURS = ("#1b5e20", "#e65100", "#b00020")
#: acceleration arrows: one g is this fraction of the frame's width
ACCELERATION_SCALE = 0.03


class PostureEditor(Editor):
    """Slide the occupant into position and watch the time-zero residuals of slide 7-8.

    One slider per coordinate (link angles [deg], X2, Z2, neck length and
    shoulder xs, zs [deck length]) over a fine range around the loaded value
    (:data:`RANGES`, widened by the range control), updating while dragged at the
    pace the redraw allows; the stick figure with the interior and the contact
    forces and accelerations at time zero; the residuals, coloured against their
    goal (:data:`GOALS`); a button that runs
    :func:`mvma2d.positioning.solve_equilibrium` on the chosen coordinates in the
    background (with progress and cancel); saving to a card or TOML deck.
    Callbacks: :meth:`set_coordinate`, :meth:`set_range`, :meth:`solve`,
    :meth:`cancel`, :meth:`save`; ``widget`` is the whole editor to display.

    Parameters
    ----------
    deck : Deck
        Copied; the editor never changes the caller's deck.
    workbench : Workbench, optional
        Edit the workbench's one deck instead of a copy (:class:`mvma2d.widgets.Workbench`).
    """

    def __init__(self, deck: Deck, *, workbench=None):
        super().__init__(deck, workbench=workbench)
        self.evaluate = TimeZero(self.deck)
        self._quiet = False
        self.english = self.deck.controls.units == units.ENGLISH
        self.length_unit = units.label("length", self.deck.controls.units)
        self.sliders = {}
        for name in COORDINATES:
            unit = "deg" if name in LINKS else self.length_unit
            slider = w.FloatSlider(value=get_coordinate(self.deck, name), description=f"{name} [{unit}]",
                                   continuous_update=True, readout_format=".2f",
                                   style={"description_width": "10em"}, layout=w.Layout(width="26em"))
            slider.observe(lambda change, n=name: self._on_slider(n, change), names="value")
            self.sliders[name] = slider
        options = [(f"\u00b1{a:g} deg, \u00b1{(i if self.english else cm):g} {self.length_unit}", key)
                   for key, (a, i, cm) in RANGES.items()]
        self.range = w.ToggleButtons(options=options, value="fine", description="range",
                                     style={"button_width": "11em"})
        self.range.observe(lambda change: self.set_range(change["new"]), names="value")
        self.set_range("fine")
        self._pending: dict = {}
        self._flush_scheduled = False
        self._last_done = 0.0
        self.free = w.SelectMultiple(options=COORDINATES, value=DEFAULT_FREE, description="free", rows=8)
        self.solve_button = w.Button(description="solve equilibrium", button_style="primary")
        self.solve_button.on_click(lambda _: self.solve(background=True))
        self.cancel_button = w.Button(description="cancel", disabled=True)
        self.cancel_button.on_click(lambda _: self.cancel())
        self.progress = w.HTML()
        self._cancel = threading.Event()
        self._thread: threading.Thread | None = None
        self.before = None    # the posture a solve started from, drawn dashed until the next change
        self.table = w.HTML()
        self.residuals = None
        self.last_update_seconds = 0.0
        self.update()
        controls = w.VBox([self.range, *self.sliders.values()])
        actions = w.VBox([self.free, w.HBox([self.solve_button, self.cancel_button, self.progress]), self.path,
                          self.overwrite, self.save_button])
        self.widget = w.VBox([w.HBox([controls, w.VBox([self.view, self.table])]), actions, self.status])

    def set_range(self, choice: str) -> None:
        """Centre every slider on its coordinate's value with the half-range of ``choice`` (a key of
        :data:`RANGES`) and its fine step."""
        angle, inches, cm = RANGES[choice]
        span = inches if self.english else cm
        self._quiet = True
        try:
            for name, slider in self.sliders.items():
                value = get_coordinate(self.deck, name)
                half, step = (angle, ANGLE_STEP) if name in LINKS else (span, INCH_STEP if self.english else CM_STEP)
                # widen first: a slider clamps its value to its current range
                slider.min, slider.max = min(slider.min, value - half), max(slider.max, value + half)
                slider.min, slider.max = value - half, value + half
                slider.step = step
                slider.value = value
        finally:
            self._quiet = False

    def _on_slider(self, name, change):
        """A slider moved: apply it at once, or, while updates come faster than one takes, keep the
        latest value and apply it when the last update's time has passed (the drag never queues
        more redraws than the kernel can make)."""
        if self._quiet:
            return
        step = self.sliders[name].step or 0.0
        if name not in self._pending and abs(change["new"] - get_coordinate(self.deck, name)) <= 0.5 * step + 1e-12:
            # the front end's echo of a value set here, snapped to the slider's step (a solved
            # posture is not on the step's grid): nothing moved, and the posture keeps its digits
            return
        self._pending[name] = change["new"]
        wait = self.last_update_seconds - (time.perf_counter() - self._last_done)
        try:
            loop = asyncio.get_running_loop()
        except RuntimeError:
            loop = None
        if wait <= 0 or loop is None:
            self._flush()
        elif not self._flush_scheduled:
            self._flush_scheduled = True
            loop.call_later(wait, self._flush)

    def _flush(self) -> None:
        self._flush_scheduled = False
        pending, self._pending = self._pending, {}
        if pending:
            self.before = None
            for name, value in pending.items():
                set_coordinate(self.deck, name, value)
            self.update()
            self.committed()

    def set_coordinate(self, name: str, value: float):
        """Move one coordinate (deck units), recompute the residuals and redraw; the slider follows
        (its range widens if it must). Returns the residuals."""
        set_coordinate(self.deck, name, float(value))
        self._show_value(name, float(value))
        self.before = None
        found = self.update()
        self.committed()
        return found

    def _show_value(self, name: str, value: float) -> None:
        slider = self.sliders[name]
        self._quiet = True
        try:
            slider.min, slider.max = min(slider.min, value), max(slider.max, value)
            slider.value = value
        finally:
            self._quiet = False

    def update(self):
        """Residuals of the editor's deck, then the figure and the table; returns the residuals."""
        start = time.perf_counter()
        values = {name: get_coordinate(self.deck, name) for name in COORDINATES}
        self.residuals = self.evaluate(values)
        self.redraw()
        self.table.value = self._table_html()
        self._last_done = time.perf_counter()
        self.last_update_seconds = self._last_done - start
        self.say(self.residuals.summary())
        return self.residuals

    def draw(self, ax) -> None:
        run = self.evaluate.last_run
        metres = units.to_si("length", self.deck.controls.output_units or self.deck.controls.units)
        geo = self._geometry()
        arrows = force_arrows(run.histories(0)["applied"][0], run.vehicle_half[0], metres, self.evaluate.force_unit)
        limits = self.frame(geo.outline_points())
        width = limits[0][1] - limits[0][0]
        scale = 0.15 * width / self.residuals.weight if self.residuals.weight > 0 else 0.0
        if self.before is not None:
            draw_links(ax, self.before, color="tab:orange", lw=1.2, ls="--")
            ax.text(0.98, 0.02, "before the solve", transform=ax.transAxes, ha="right", fontsize=8,
                    color="tab:orange")
        draw_posture(ax, geo, arrows=arrows, force_scale=scale, label=self.length_label,
                     title="time zero: forces in red, accelerations in blue", limits=limits)
        # each mass's simulated time-zero acceleration: what equilibrium must bring to zero
        per_g = ACCELERATION_SCALE * width
        a = self.residuals.point_accelerations
        moving = (self.residuals.point_masses > 0) & np.any(a != 0.0, axis=1)
        if moving.any():   # one artist for all the arrows: fifteen annotations cost 20 ms a redraw
            ax.quiver(geo.points[moving, 0], geo.points[moving, 1], per_g * a[moving, 0], per_g * a[moving, 1],
                      angles="xy", scale_units="xy", scale=1.0, color="tab:blue", width=0.004)
        ax.text(0.02, 0.02, f"1 g = {per_g:.2g} {self.length_label}", transform=ax.transAxes, fontsize=8,
                color="tab:blue")

    def _table_html(self) -> str:
        t = self.residuals.table()
        rows = []
        for measure, value, unit in t.itertuples(index=False):
            shown = value - 1.0 if unit == "ratio" else value    # a ratio's goal is 1
            colour = goal_colour(shown, unit)
            style = f"color:{colour}" if colour else ""
            rows.append(f"<tr><td>{measure}</td><td style='text-align:right;{style}'>{float(value):.4g}</td>"
                        f"<td>{unit}</td></tr>")
        return f"<table style='font-size:small'>{''.join(rows)}</table>"

    def solve(self, free=None, *, settle_time: float = 0.3, background: bool = False):
        """Run :func:`solve_equilibrium` on the chosen coordinates (default: the ``free`` box) and take
        its posture; the sliders follow and the posture it started from is drawn dashed.

        With ``background`` (the button's way) the solve runs in a thread, so the interface keeps
        answering: the progress line counts evaluations and the cost, ``cancel`` stops it; the
        thread is returned (``join`` it to wait). Otherwise returns the :class:`Equilibrium`, or None
        when it could not solve or was cancelled (the status says why)."""
        free = tuple(self.free.value if free is None else free)
        if self._thread is not None and self._thread.is_alive():
            self.say("a solve is already running", error=True)
            return None
        self._cancel.clear()
        if not background:
            return self._solve(free, settle_time)
        self._thread = threading.Thread(target=self._solve, args=(free, settle_time), daemon=True)
        self._thread.start()
        return self._thread

    def refresh(self) -> None:
        """Re-read the deck (another editor, undo or reset changed it): a new time-zero model, the
        sliders, the residuals and the figure."""
        from mvma2d.errors import DeckError

        try:
            self.evaluate = TimeZero(self.deck)
        except DeckError as exc:
            self.say(f"the deck has errors; the posture waits: {exc}", error=True)
            return
        self.before = None
        for name in self.sliders:
            self._show_value(name, get_coordinate(self.deck, name))
        self.update()

    def cancel(self) -> None:
        """Stop a running solve at its next evaluation; the posture stays as it was."""
        self._cancel.set()

    def _report(self, evaluations: int, cost: float) -> bool:
        self.progress.value = f"{evaluations} evaluations, cost {cost:.3g}"
        return self._cancel.is_set()

    def _solve(self, free, settle_time):
        # the sliders wait too: a drag during the solve would be overwritten by its posture
        for control in (self.solve_button, *self.sliders.values(), self.range):
            control.disabled = True
        self.cancel_button.disabled = False
        self.progress.value = "settling" if settle_time > 0 else "solving"
        start = self.deck
        try:
            found = solve_equilibrium(start, free, settle_time=settle_time, progress=self._report)
        except SolveCancelled as exc:
            self.say(f"solve {exc}; the posture is as it was")
            return None
        except (KeyError, ValueError) as exc:
            self.say(f"cannot solve: {exc}", error=True)
            return None
        finally:
            for control in (self.solve_button, *self.sliders.values(), self.range):
                control.disabled = False
            self.cancel_button.disabled = True
        before_geometry = self._geometry()
        self.deck = found.deck
        self.evaluate = TimeZero(self.deck)
        for name in self.sliders:
            self._show_value(name, get_coordinate(self.deck, name))
        self.before = before_geometry
        self.update()
        self.committed()
        self.say("solved: before " + found.before.summary() + "<br>after " + found.after.summary())
        return found

    def _geometry(self):
        """The posture now, as the figure draws it."""
        model, run = self.evaluate.last_model, self.evaluate.last_run
        metres = units.to_si("length", self.deck.controls.output_units or self.deck.controls.units)
        return geometry(model, run.histories(0)["q"][0], run.vehicle_half[0], model.time.start, metres)

def goal_colour(value: float, unit: str) -> str:
    """The colour of a residual's distance from its goal of zero (:data:`GOALS`); '' for a unit
    without a goal (forces and torques: the force balance is judged by its ratio)."""
    if unit not in GOALS:
        return ""
    green, amber = GOALS[unit]
    size = abs(float(value))
    return COLOURS[0] if size <= green else COLOURS[1] if size <= amber else COLOURS[2]
