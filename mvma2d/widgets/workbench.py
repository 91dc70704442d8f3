"""Workbench: the posture, ellipse and region editors on one deck, with undo, redo, reset and one
save that asks before it replaces a file."""

from __future__ import annotations

import copy
from pathlib import Path

import ipywidgets as w

from mvma2d.deck.model import Deck
from mvma2d.deck.validate import validate
from mvma2d.widgets.ellipses import EllipseEditor
from mvma2d.widgets.posture import PostureEditor
from mvma2d.widgets.regions import RegionEditor

__all__ = ["Workbench"]


class Workbench:
    """One deck that every editor edits: a solved posture and a moved knee bar are one deck, saved
    once.

    Each completed edit (a slider's value, a field, a solve, a drag) is a step of the history:
    :meth:`undo` and :meth:`redo` walk it and :meth:`reset` returns to the loaded deck (a step
    too, so it can be undone). After any step every editor shows the deck as it is now. The
    marker says whether the deck differs from the one last loaded or saved. Saving over an
    existing file asks in the interface (replace / keep it); the callbacks are plain methods.

    Parameters
    ----------
    deck : Deck
        Copied; the workbench never changes the caller's deck.
    interactive : bool or None
        Interactive figures (ipympl): region endpoints and ellipse centres dragged with the mouse
        and nudged with the arrow keys. None: when ipympl can be imported; otherwise (and with
        False) static images, which every front end shows.
    """

    def __init__(self, deck: Deck, *, interactive: bool | None = None):
        self.loaded = copy.deepcopy(deck)
        self.deck = copy.deepcopy(deck)
        self.history = [copy.deepcopy(deck)]
        self.position = 0
        self.saved = copy.deepcopy(deck)
        self._replaying = False
        self.posture = PostureEditor(self.deck, workbench=self)
        self.ellipses = EllipseEditor(self.deck, workbench=self)
        self.regions = RegionEditor(self.deck, workbench=self)
        self.editors = (self.posture, self.ellipses, self.regions)
        self.interactive = interactive is not False and all([e.interactive() for e in self.editors])
        for editor in self.editors:   # one save, the workbench's
            for control in (editor.path, editor.overwrite, editor.save_button):
                control.layout.display = "none"
        self.undo_button = w.Button(description="undo", icon="undo")
        self.redo_button = w.Button(description="redo", icon="repeat")
        self.reset_button = w.Button(description="reset to loaded")
        self.marker = w.HTML()
        self.path = w.Text(description="save as", placeholder="deck.dat or deck.toml")
        self.save_button = w.Button(description="save deck", button_style="primary")
        self.status = w.HTML()
        self.confirm_text = w.HTML()
        self.replace_button = w.Button(description="replace it", button_style="danger")
        self.keep_button = w.Button(description="keep it")
        self.confirm = w.HBox([self.confirm_text, self.replace_button, self.keep_button],
                              layout=w.Layout(display="none"))
        self.undo_button.on_click(lambda _: self.undo())
        self.redo_button.on_click(lambda _: self.redo())
        self.reset_button.on_click(lambda _: self.reset())
        self.save_button.on_click(lambda _: self.save(self.path.value))
        self.replace_button.on_click(lambda _: self.save(self.path.value, overwrite=True))
        self.keep_button.on_click(lambda _: self._ask(None))
        self.tabs = tabs = w.Tab(children=[e.widget for e in self.editors])
        for k, title in enumerate(("posture", "ellipses", "regions")):
            tabs.set_title(k, title)
        tabs.observe(lambda change: self.show_tab(change["new"]), names="selected_index")
        self.show_tab(0)
        bar = w.HBox([self.undo_button, self.redo_button, self.reset_button, self.marker])
        self.widget = w.VBox([bar, tabs, w.HBox([self.path, self.save_button]), self.confirm, self.status])
        self._show_state()
        if interactive and not self.interactive:
            self.status.value = "ipympl cannot be imported: the figures are static images (pip install ipympl)"

    def show_tab(self, index: int) -> None:
        """The editor of tab ``index`` is on screen: it draws what changed meanwhile; the others
        draw nothing until they are shown (a posture drag redraws one figure, not three)."""
        for k, editor in enumerate(self.editors):
            if k == index:
                editor.show()
            else:
                editor.hidden = True

    @property
    def dirty(self) -> bool:
        """Whether the deck differs from the one last loaded or saved."""
        return self.deck != self.saved

    def commit(self, source=None) -> None:
        """Record the deck as a step of the history (editors call this after each edit) and show it
        in the other editors; nothing happens if it did not change."""
        if self._replaying or self.deck == self.history[self.position]:
            return
        del self.history[self.position + 1:]
        self.history.append(copy.deepcopy(self.deck))
        self.position += 1
        self._show(skip=source)

    def undo(self) -> bool:
        """Back one step; False when there is none."""
        if self.position == 0:
            self.status.value = "nothing to undo"
            return False
        self.position -= 1
        self._restore()
        return True

    def redo(self) -> bool:
        """Forward one step; False when there is none."""
        if self.position == len(self.history) - 1:
            self.status.value = "nothing to redo"
            return False
        self.position += 1
        self._restore()
        return True

    def reset(self) -> None:
        """The loaded deck again, as a new step (undo brings the edits back)."""
        self.deck = copy.deepcopy(self.loaded)
        self.commit()
        self.status.value = "reset to the loaded deck"

    def save(self, path, *, overwrite: bool = False) -> Path | None:
        """Write the deck (cards, or TOML for ``.toml``). An existing file is replaced only with
        ``overwrite``: the interface asks first. Returns the path, or None when nothing was
        written (the status says why)."""
        from mvma2d.io.decks import save_deck

        path = str(path).strip()
        if not path:
            self.status.value = "give a file name to save to"
            return None
        problems = [str(i) for i in validate(self.deck) if i.severity == "error"]
        if problems:
            self.status.value = "not saved: the deck has errors: " + "; ".join(problems[:3])
            return None
        if Path(path).exists() and not overwrite:
            self._ask(f"{path} exists: replace it?")
            return None
        try:
            written = save_deck(self.deck, path, overwrite=overwrite)
        except (OSError, ValueError) as exc:
            self.status.value = f"not saved: {exc}"
            return None
        self._ask(None)
        self.saved = copy.deepcopy(self.deck)
        self.status.value = f"saved {written}"
        self._show_state()
        return written

    def _ask(self, question: str | None) -> None:
        self.confirm_text.value = question or ""
        self.confirm.layout.display = "flex" if question else "none"
        if question:
            self.status.value = ""

    def _restore(self) -> None:
        self.deck = copy.deepcopy(self.history[self.position])
        self._show()

    def _show(self, skip=None) -> None:
        self._replaying = True
        try:
            for editor in self.editors:
                if editor is not skip:
                    editor.refresh()
        finally:
            self._replaying = False
        self._show_state()

    def _show_state(self) -> None:
        self.undo_button.disabled = self.position == 0
        self.redo_button.disabled = self.position == len(self.history) - 1
        self.marker.value = ("<b style='color:#e65100'>&#9679; unsaved changes</b>" if self.dirty
                             else "<span style='color:#1b5e20'>no unsaved changes</span>")
