"""What the editors share: a private copy of the deck, a figure shown as a PNG image, a status
line, and saving that never replaces a file unless asked."""

from __future__ import annotations

import copy
import io
import time
from pathlib import Path

import ipywidgets as w
from matplotlib.figure import Figure

from mvma2d.deck import units
from mvma2d.deck.model import Deck
from mvma2d.deck.validate import validate
from mvma2d.errors import DeckError

#: a form label wide enough for the longest ("penetration limit [in]", "semi axis across")
LABEL = {"description_width": "11em"}


class Editor:
    """Base of the editors: ``deck`` is the editor's own copy, or with ``workbench`` the workbench's
    one deck; every change goes to it, and each completed edit is reported (:meth:`committed`).

    Subclasses build their controls, call :meth:`redraw` after each change
    and keep their callbacks plain methods, so tests drive them without a
    browser. The figure is a matplotlib ``Figure`` (no pyplot state) shown
    through an ``ipywidgets.Image``, which every front end displays, or on an
    interactive canvas (:meth:`interactive`, :meth:`use_canvas`).
    """

    def __init__(self, deck: Deck, *, size=(6.0, 4.5), workbench=None):
        self.workbench = workbench
        self._deck = None if workbench is not None else copy.deepcopy(deck)
        self.figure = Figure(figsize=size)
        self.ax = self.figure.add_subplot()
        self.image = w.Image(format="png")
        self.view = w.Box([self.image])     # the image, or the interactive canvas that replaces it
        self.status = w.HTML()
        self.path = w.Text(description="save as", placeholder="deck.dat or deck.toml")
        self.overwrite = w.Checkbox(description="replace an existing file", value=False)
        self.save_button = w.Button(description="save deck")
        self.save_button.on_click(lambda _: self.save(self.path.value, overwrite=self.overwrite.value))
        self.redraw_seconds = 0.0
        self.canvas = None
        self.hidden = False        # a workbench tab not shown: its figure waits until it is (show)
        self._stale = False
        self._limits = None        # the frame kept while what is drawn stays inside it
        self._background = None    # an interactive canvas's axes without the drawing (blitting)
        self._background_key = None
        system = self.deck.controls.output_units or self.deck.controls.units
        self.length_label = units.label("length", system)                               # the figure's
        self.input_length_label = units.label("length", self.deck.controls.units)      # the deck's

    @property
    def deck(self) -> Deck:
        """The deck edited: the editor's own copy, or its workbench's one deck."""
        return self.workbench.deck if self.workbench is not None else self._deck

    @deck.setter
    def deck(self, value: Deck) -> None:
        if self.workbench is not None:
            self.workbench.deck = value
        else:
            self._deck = value

    def committed(self) -> None:
        """An edit is complete: a workbench records it (undo) and shows it in its other editors.
        During a mouse drag nothing is complete until the button is released: a drag is one step."""
        if self.workbench is not None and getattr(self, "_dragging", None) is None:
            self.workbench.commit(self)

    def refresh(self) -> None:
        """Show the deck again after something else changed it (another editor, undo, reset)."""
        self.redraw()

    def show(self) -> None:
        """The editor is on screen again: draw what changed while it was hidden."""
        self.hidden = False
        if self._stale:
            self.redraw()

    def frame(self, points):
        """Axis limits around ``points`` that stay put while the drawing stays well inside them, so
        the view does not jitter during a drag (and an interactive canvas redraws only the drawing)."""
        from mvma2d.plot.stick import frame_limits

        new = frame_limits(points)
        old = self._limits
        if old is not None:
            inside = all(min(o) <= min(n) and max(n) <= max(o) for o, n in zip(old, new))
            extent = [(max(n) - min(n)) / (max(o) - min(o)) for o, n in zip(old, new)]
            if inside and min(extent) >= 0.8:
                return old
        self._limits = frame_limits(points, margin=0.08)
        return self._limits

    def say(self, text: str, *, error: bool = False) -> None:
        colour = "#b00020" if error else "#1b5e20"
        self.status.value = f"<span style='color:{colour}'>{text}</span>"

    def errors(self) -> list[str]:
        """The deck's validation errors now, as text (empty when it can run)."""
        return [str(i) for i in validate(self.deck) if i.severity == "error"]

    def use_canvas(self, canvas) -> None:
        """Draw into ``canvas``'s figure from now on (an interactive canvas, e.g. ipympl's), so that
        what the mouse changes is what the canvas shows; the PNG image is no longer updated. A
        canvas that is a widget takes the image's place."""
        self.canvas = canvas
        self.figure = canvas.figure
        self.figure.clear()
        self.ax = self.figure.add_subplot()
        if isinstance(canvas, w.DOMWidget):
            self.view.children = (canvas,)
        canvas.mpl_connect("draw_event", lambda e: self._capture_background())
        self.redraw()
        if hasattr(self, "press"):
            self._hook(canvas)

    def _hook(self, canvas) -> None:
        """The canvas's mouse to :meth:`press`, ``drag``, ``release`` and its arrow keys to ``key``
        (the figure is drawn in output length units; the callbacks take the deck's)."""
        from mvma2d.plot.printer_plot import display_length_unit

        per_input = display_length_unit(self.deck)[2]      # display units per input unit
        canvas.mpl_connect("button_press_event", lambda e: e.xdata is not None
                           and self.press(e.xdata / per_input, e.ydata / per_input))
        canvas.mpl_connect("motion_notify_event", lambda e: self._dragging is not None and e.xdata is not None
                           and self.drag(e.xdata / per_input, e.ydata / per_input))
        canvas.mpl_connect("button_release_event", lambda e: self.release())
        canvas.mpl_connect("key_press_event", lambda e: self.key(e.key))

    def key(self, key: str | None) -> bool:
        """An arrow key nudges the selection by one step (0.1 in or 0.25 cm; with shift ten), up
        being up on the screen (-z); returns whether the key was one."""
        steps = {"left": (-1, 0), "right": (1, 0), "up": (0, -1), "down": (0, 1)}
        name = (key or "").replace("shift+", "")
        if name not in steps or not hasattr(self, "nudge"):
            return False
        step = (0.1 if self.deck.controls.units == units.ENGLISH else 0.25) * (10 if "shift+" in (key or "") else 1)
        self.nudge(steps[name][0] * step, steps[name][1] * step)
        return True

    def interactive(self) -> bool:
        """Replace the PNG image with an ipympl canvas of the same size that follows every change and,
        in editors that can, takes the mouse and the arrow keys. False (the image stays) where
        ipympl is missing."""
        try:
            from ipympl.backend_nbagg import Canvas, FigureManager
        except ImportError:
            return False
        canvas = Canvas(Figure(figsize=self.figure.get_size_inches()))
        FigureManager(canvas, 0)
        canvas.header_visible = False
        self.use_canvas(canvas)
        return True

    def _drawing(self) -> list:
        """The artists :meth:`draw` made (the axes, ticks and labels are kept between redraws)."""
        return [*self.ax.lines, *self.ax.patches, *self.ax.texts, *self.ax.collections]

    def _axes_key(self):
        """What the axes without the drawing look like: their background can be reused while it holds."""
        ax = self.ax
        return (ax.get_xlim(), ax.get_ylim(), ax.get_title(), ax.get_xlabel(), ax.get_ylabel(),
                tuple(self.figure.bbox.size), self.figure.dpi)

    def _capture_background(self) -> None:
        """After a full draw of the canvas (the drawing is animated, so left out): keep the axes as
        the background, then draw the drawing on them; the canvas sends the image after this."""
        if not hasattr(self.canvas, "copy_from_bbox"):
            return
        self._background = self.canvas.copy_from_bbox(self.figure.bbox)
        self._background_key = self._axes_key()
        for artist in self._drawing():
            self.ax.draw_artist(artist)

    def redraw(self) -> None:
        """Draw the deck into the figure and show it; a deck that cannot be drawn says why. A hidden
        editor only notes that its figure is out of date (:meth:`show` draws it)."""
        if self.hidden:
            self._stale = True
            return
        self._stale = False
        start = time.perf_counter()
        # remove the drawn artists but keep the axes: rebuilding the ticks took half the redraw
        for artist in self._drawing():
            artist.remove()
        try:
            self.draw(self.ax)
        except (DeckError, ValueError, KeyError, IndexError) as exc:
            self.say(f"cannot draw this deck: {exc}", error=True)
            return
        if self.canvas is not None:
            self._to_canvas()
        else:
            buffer = io.BytesIO()
            self.figure.savefig(buffer, format="png", dpi=80)
            self.image.value = buffer.getvalue()
        self.redraw_seconds = time.perf_counter() - start

    def _to_canvas(self) -> None:
        """Onto the interactive canvas: while the axes look as they did at the last full draw, only
        the drawing is drawn over their saved background and sent (a third of a full draw's time,
        and no round trip to the browser); otherwise a full draw is asked for."""
        drawing = self._drawing()
        for artist in drawing:
            artist.set_animated(True)
        if self._background is None or self._background_key != self._axes_key():
            self.canvas.draw_idle()
            return
        self.canvas.restore_region(self._background)
        for artist in drawing:
            self.ax.draw_artist(artist)
        self.canvas.blit(self.figure.bbox)

    def changed(self) -> None:
        """After an edit: report the deck's errors (the edit stays, for correction), or redraw and
        describe what is selected now."""
        problems = self.errors()
        if problems:
            self.say("; ".join(problems[:3]), error=True)
        else:
            self.redraw()
            self.say(self.describe())
        self.committed()   # an edit with errors is kept for correction, and can be undone

    def describe(self) -> str:  # pragma: no cover - every editor says what it has selected
        raise NotImplementedError

    def draw(self, ax) -> None:  # pragma: no cover - every editor draws its own
        raise NotImplementedError

    def save(self, path, *, overwrite: bool = False) -> Path | None:
        """Write the edited deck (cards, or TOML for a ``.toml`` suffix); never replaces a file
        unless ``overwrite``. Returns the path, or None when nothing was written (the status says why)."""
        from mvma2d.io.decks import save_deck

        if not str(path).strip():
            self.say("give a file name to save to", error=True)
            return None
        problems = self.errors()
        if problems:
            self.say("not saved: the deck has errors: " + "; ".join(problems[:3]), error=True)
            return None
        try:
            written = save_deck(self.deck, path, overwrite=overwrite)
        except (FileExistsError, OSError, ValueError) as exc:
            self.say(f"not saved: {exc}", error=True)
            return None
        self.say(f"saved {written}")
        return written

