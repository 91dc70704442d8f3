"""EllipseEditor: the contact-sensing ellipses of cards 219 and 220 on their links."""

from __future__ import annotations

import math
from dataclasses import fields

import ipywidgets as w
import numpy as np
from matplotlib.patches import Ellipse as EllipsePatch

from mvma2d.deck.model import BODY_NAMES, Deck, Ellipse
from mvma2d.widgets._base import LABEL, Editor

#: the numeric fields an ellipse editor shows, with their card 220 meaning
NUMBERS = ("x", "z", "semi_axis_along", "semi_axis_across")
RIGID = "(rigid)"


class EllipseEditor(Editor):
    """Add, remove, move and resize ellipses on their links; choose material and friction class.

    The figure is the initial posture from the input alone, the selected
    ellipse in red. Callbacks: :meth:`select`, :meth:`set_field`,
    :meth:`add`, :meth:`remove`, :meth:`press`, :meth:`drag`, :meth:`release`,
    :meth:`nudge`, :meth:`save`; on an interactive canvas (:meth:`interactive`) the mouse drags an
    ellipse on its link and the arrow keys nudge it. Every other field of the deck is kept as it
    was. With ``workbench`` the editor edits the workbench's one deck instead of a copy.
    """

    def __init__(self, deck: Deck, *, workbench=None):
        super().__init__(deck, workbench=workbench)
        self._quiet = False
        self.names = w.Dropdown(description="ellipse", style=LABEL)
        self.link = w.Dropdown(options=[(b.replace("_", " "), k + 1) for k, b in enumerate(BODY_NAMES)],
                               description="link", style=LABEL)
        self.numbers = {f: w.FloatText(description=f.replace("_", " ") + f" [{self.input_length_label}]",
                                       style=LABEL) for f in NUMBERS}
        self.material = w.Dropdown(description="material", style=LABEL)
        self.friction_class = w.BoundedIntText(min=1, max=5, description="friction class", style=LABEL)
        self.new_name = w.Text(description="new name", style=LABEL)
        self.add_button = w.Button(description="add ellipse")
        self.remove_button = w.Button(description="remove ellipse", button_style="danger")
        self.add_button.on_click(lambda _: self.add(self.new_name.value, link=self.link.value))
        self.remove_button.on_click(lambda _: self.remove(self.names.value))
        self.names.observe(lambda c: self._quiet or self.select(c["new"]), names="value")
        self.link.observe(lambda c: self._quiet or self.set_field("link", c["new"]), names="value")
        for f, box in self.numbers.items():
            box.observe(lambda c, f=f: self._quiet or self.set_field(f, c["new"]), names="value")
        self.material.observe(lambda c: self._quiet or self.set_field("material", c["new"]), names="value")
        self.friction_class.observe(lambda c: self._quiet or self.set_field("friction_class", c["new"]),
                                    names="value")
        self.selected = None
        self._dragging = None
        self._refresh_lists()
        self._select_first()
        form = w.VBox([self.names, self.link, *self.numbers.values(), self.material, self.friction_class,
                       w.HBox([self.new_name, self.add_button]), self.remove_button])
        self.widget = w.VBox([w.HBox([form, self.view]), w.HBox([self.path, self.overwrite, self.save_button]),
                              self.status])

    # -- dragging ---------------------------------------------------------------------------

    def press(self, x: float, z: float, tolerance: float = 1.0) -> str | None:
        """Pick the ellipse whose centre is nearest (x, z) [deck length, vehicle frame at time zero],
        within ``tolerance`` or its smaller semi-axis; returns its name or None."""
        best, pick = math.inf, None
        for name, c in self._centres().items():
            e = self.deck.ellipses[name]
            d = float(np.hypot(c[0] - x, c[1] - z))
            if d <= max(tolerance, min(e.semi_axis_along, e.semi_axis_across)) and d < best:
                best, pick = d, name
        self._dragging = pick
        if pick is not None:
            self.select(pick)
            self._grab = (np.array([x, z]), *self._frame(pick))
        return pick

    def drag(self, x: float, z: float) -> None:
        """Move the picked ellipse so that the point grabbed follows (x, z) on its link."""
        if self._dragging is None:
            return
        grabbed, local, centre, to_local = self._grab
        moved = local + to_local @ (np.array([float(x), float(z)]) - grabbed)
        self._place(self._dragging, moved)

    def release(self) -> None:
        """End a drag: the whole drag is one step of a workbench's history."""
        dragged, self._dragging = self._dragging, None
        if dragged is not None:
            self.committed()

    def nudge(self, dx: float, dz: float) -> None:
        """Move the selected ellipse's centre by (dx, dz) in the vehicle frame."""
        if self.selected is None:
            return
        local, _, to_local = self._frame(self.selected)
        self._place(self.selected, local + to_local @ np.array([float(dx), float(dz)]))

    def _place(self, name: str, local) -> None:
        e = self.deck.ellipses[name]
        e.x, e.z = float(local[0]), float(local[1])
        self._quiet = True
        try:
            self.numbers["x"].value, self.numbers["z"].value = e.x, e.z
        finally:
            self._quiet = False
        self.changed()

    def _centres(self) -> dict:
        from mvma2d.plot.printer_plot import deck_geometry, display_length_unit

        per_input = display_length_unit(self.deck)[2]
        geo = deck_geometry(self.deck)
        return {name: np.asarray(g[0]) / per_input for name, g in zip(self.deck.ellipses, geo.ellipses, strict=True)}

    def _frame(self, name: str):
        """The ellipse's link coordinates (x, z), its centre in the vehicle frame and the matrix that
        turns a vehicle-frame move into a link-coordinate one. The centre is affine in (x, z): the
        matrix comes from two unit moves, so no sign convention of the link axes is assumed here."""
        e = self.deck.ellipses[name]
        local = np.array([e.x, e.z])
        base = self._centres()[name]
        columns = []
        try:
            for unit in ((1.0, 0.0), (0.0, 1.0)):
                e.x, e.z = local[0] + unit[0], local[1] + unit[1]
                columns.append(self._centres()[name] - base)
        finally:   # the probe moves must never stay in the deck
            e.x, e.z = float(local[0]), float(local[1])
        return local, base, np.linalg.inv(np.column_stack(columns))

    def refresh(self) -> None:
        self._refresh_lists()
        if self.selected in self.deck.ellipses:
            self.select(self.selected)
        else:
            self._select_first()
        if self.selected is not None:
            self.say(self.describe())

    def _refresh_lists(self) -> None:
        self._quiet = True
        try:
            self.names.options = list(self.deck.ellipses)
            materials = [n for n, m in self.deck.materials.items() if m.family == "ellipse"]
            self.material.options = [RIGID] + materials
        finally:
            self._quiet = False

    def select(self, name: str) -> Ellipse:
        """Show ellipse ``name`` in the form and highlight it."""
        if name not in self.deck.ellipses:
            raise KeyError(f"no ellipse {name!r}; the deck has {', '.join(self.deck.ellipses) or 'none'}")
        self.selected = name
        e = self.deck.ellipses[name]
        self._quiet = True
        try:
            self.names.value = name
            self.link.value = e.link
            for f, box in self.numbers.items():
                box.value = getattr(e, f)
            self.material.value = e.material if e.material in self.material.options else RIGID
            self.friction_class.value = e.friction_class
        finally:
            self._quiet = False
        self.redraw()
        return e

    def set_field(self, field: str, value) -> None:
        """Change one field of the selected ellipse (deck units; ``material`` by name, '' or
        '(rigid)' for rigid) and redraw; a value the deck rejects is reported, and kept for
        correction."""
        if self.selected is None:
            self.say("no ellipse selected", error=True)
            return
        known = {f.name for f in fields(Ellipse)}
        if field not in known:
            raise KeyError(f"ellipses have no field {field!r}; they have {', '.join(sorted(known))}")
        if field == "material" and value == RIGID:
            value = ""
        setattr(self.deck.ellipses[self.selected], field, value)
        self.changed()

    def add(self, name: str, *, link: int = 1, **values) -> Ellipse:
        """A new ellipse ``name`` on ``link`` (1-8), semi-axes 1 length unit unless given."""
        name = name.strip().upper()
        if not name:
            self.say("give the new ellipse a name", error=True)
            return None
        if name in self.deck.ellipses:
            self.say(f"an ellipse {name!r} exists already", error=True)
            return None
        values = {"semi_axis_along": 1.0, "semi_axis_across": 1.0, **values}
        self.deck.ellipses[name] = Ellipse(link=link, **values)
        self._refresh_lists()
        added = self.select(name)
        self.committed()
        return added

    def remove(self, name: str) -> list:
        """Remove ellipse ``name`` and the card 106 interactions that name it; returns those."""
        if name not in self.deck.ellipses:
            raise KeyError(f"no ellipse {name!r}")
        del self.deck.ellipses[name]
        dropped = [i for i in self.deck.interactions if name in (i.first, i.second)]
        self.deck.interactions = [i for i in self.deck.interactions if name not in (i.first, i.second)]
        self.selected = None
        self._refresh_lists()
        self._select_first()
        self.say(f"removed {name} and {len(dropped)} interaction{'s' * (len(dropped) != 1)} naming it")
        self.committed()
        return dropped

    def describe(self) -> str:
        e, unit = self.deck.ellipses[self.selected], self.input_length_label
        return (f"{self.selected} on the {BODY_NAMES[e.link - 1].replace('_', ' ')}: centre ({e.x:g}, {e.z:g}) {unit}, "
                f"semi axes {e.semi_axis_along:g} along and {e.semi_axis_across:g} across {unit}, "
                f"material {e.material or '(rigid)'}, friction class {e.friction_class}")

    def _select_first(self) -> None:
        if self.deck.ellipses:
            self.select(next(iter(self.deck.ellipses)))
        else:
            self.redraw()

    def draw(self, ax) -> None:
        from mvma2d.plot.printer_plot import deck_geometry
        from mvma2d.plot.stick import draw_posture

        if self.errors():
            raise ValueError("; ".join(self.errors()[:2]))
        geo = deck_geometry(self.deck)
        draw_posture(ax, geo, label=self.length_label, title="from the input: selected ellipse in red",
                     limits=self.frame(geo.outline_points()))
        names = list(self.deck.ellipses)
        if self.selected in names:
            centre, along, across, angle = geo.ellipses[names.index(self.selected)]
            ax.add_patch(EllipsePatch(centre, 2 * along, 2 * across, angle=-math.degrees(angle), fill=False,
                                      color="tab:red", lw=2.5))
