"""RegionEditor: vehicle-interior regions and their line segments (cards 401-411)."""

from __future__ import annotations

import ipywidgets as w
import numpy as np

from mvma2d.core import layout as L
from mvma2d.deck.model import Deck
from mvma2d.widgets._base import LABEL, Editor

#: per-segment numbers the editor shows
SEGMENT_NUMBERS = ("edge_constant", "penetration_limit")
ENDPOINTS = ("xa", "za", "xb", "zb")
RIGID = "(rigid)"


class RegionEditor(Editor):
    """Edit regions and segments by their numbers, as text, or by dragging endpoints in the figure.

    The figure hatches each segment's material side as the model reads its
    direction factor (card 409). An endpoint edit applies at the start time
    and moves the segment's later positions (card 411) by the same amount, so
    a prescribed intrusion keeps its shape. Callbacks: :meth:`select`,
    :meth:`set_segment_field`, :meth:`set_endpoint`, :meth:`set_region_field`, :meth:`apply_text`,
    :meth:`press`, :meth:`drag`, :meth:`release`, :meth:`save`. Dragging
    needs an interactive matplotlib canvas (ipympl in a notebook): :meth:`interactive` makes
    one, :meth:`connect` takes one; the arrow keys nudge the endpoint last picked (:meth:`nudge`).
    With ``workbench`` the editor edits the workbench's one deck instead of a copy.
    """

    def __init__(self, deck: Deck, *, workbench=None):
        super().__init__(deck, size=(6.5, 4.5), workbench=workbench)
        self._quiet = False
        self.region = w.Dropdown(description="region", options=list(self.deck.regions), style=LABEL)
        self.segment = w.Dropdown(description="segment", style=LABEL)
        length = self.input_length_label
        self.ends = {f: w.FloatText(description=f"{f} [{length}]", style=LABEL) for f in ENDPOINTS}
        self.numbers = {"edge_constant": w.FloatText(description="edge constant", style=LABEL),
                        "penetration_limit": w.FloatText(description=f"penetration limit [{length}]", style=LABEL)}
        self.direction = w.Dropdown(options=[("+1", 1), ("-1", -1)], description="direction factor", style=LABEL)
        self.material = w.Dropdown(description="material", style=LABEL)
        self.friction_class = w.BoundedIntText(min=1, max=10, description="friction class", style=LABEL)
        self.region.observe(lambda c: self._quiet or self.select(c["new"]), names="value")
        self.segment.observe(lambda c: self._quiet or self.select(self.region.value, c["new"]), names="value")
        for f, box in self.ends.items():
            box.observe(lambda c, f=f: self._quiet or self._endpoint_box(f, c["new"]), names="value")
        for f, box in self.numbers.items():
            box.observe(lambda c, f=f: self._quiet or self.set_segment_field(f, c["new"]), names="value")
        self.direction.observe(lambda c: self._quiet or self.set_segment_field("direction_factor", c["new"]),
                               names="value")
        self.material.observe(lambda c: self._quiet or self.set_region_field("material", c["new"]), names="value")
        self.friction_class.observe(lambda c: self._quiet or self.set_region_field("friction_class", c["new"]),
                                    names="value")
        self.text = w.Textarea(layout=w.Layout(width="38em", height="8em"))
        self.apply_button = w.Button(description="apply text")
        self.apply_button.on_click(lambda _: self.apply_text(self.text.value))
        self.current = (None, None)
        self._dragging = None
        self._end = "A"          # the endpoint the arrow keys move
        self._sides = []
        if self.deck.regions:
            self.select(next(iter(self.deck.regions)))
        form = w.VBox([self.region, self.material, self.friction_class, self.segment, *self.ends.values(),
                       self.direction, *self.numbers.values()])
        self.widget = w.VBox([w.HBox([form, self.view]), w.HBox([self.text, self.apply_button]),
                              w.HBox([self.path, self.overwrite, self.save_button]), self.status])

    # -- selection and fields ---------------------------------------------------------------

    def select(self, region: str, segment: int | None = None):
        """Show region ``region`` and its segment number ``segment`` (from 0; default the first)."""
        if region not in self.deck.regions:
            raise KeyError(f"no region {region!r}; the deck has {', '.join(self.deck.regions) or 'none'}")
        r = self.deck.regions[region]
        segment = 0 if segment is None else int(segment)
        if not 0 <= segment < len(r.segments):
            raise IndexError(f"region {region!r} has {len(r.segments)} segments")
        self.current = (region, segment)
        s = r.segments[segment]
        self._quiet = True
        try:
            self.region.value = region
            self.segment.options = [(f"{k}: {g.name or '(unnamed)'}", k) for k, g in enumerate(r.segments)]
            self.segment.value = segment
            for f, box in self.ends.items():
                box.value = getattr(s.motion[0], f) if s.motion else 0.0
            for f, box in self.numbers.items():
                box.value = getattr(s, f)
            self.direction.value = 1 if s.direction_factor >= 0 else -1
            materials = [n for n, m in self.deck.materials.items() if m.family == "region"]
            self.material.options = [RIGID] + materials
            self.material.value = r.material if r.material in materials else RIGID
            self.friction_class.value = r.friction_class
            self.text.value = self.segments_text()
        finally:
            self._quiet = False
        self.redraw()
        return s

    #: the columns of :meth:`segments_text`, one segment a line
    TEXT_COLUMNS = ("name", "xa", "za", "xb", "zb", "direction_factor", "edge_constant", "penetration_limit")

    def segments_text(self) -> str:
        """The selected region's segments as text, one a line: name (quoted if it has spaces), the
        endpoints at the start time, direction factor, edge constant, penetration limit."""
        region = self.deck.regions[self.current[0]]
        lines = ["# " + " ".join(self.TEXT_COLUMNS)]
        for g in region.segments:
            p = g.motion[0]
            lines.append(f'"{g.name}" {p.xa:g} {p.za:g} {p.xb:g} {p.zb:g} {g.direction_factor:d} '
                         f"{g.edge_constant:g} {g.penetration_limit:g}")
        return "\n".join(lines)

    def apply_text(self, text: str) -> bool:
        """Set the selected region's segments from :meth:`segments_text`'s form (as many lines as it
        has segments, in order; ``#`` lines ignored). Nothing changes unless every line reads; the
        status names the first bad line and field."""
        import shlex

        region = self.deck.regions[self.current[0]]
        rows = [line for line in text.splitlines() if line.strip() and not line.lstrip().startswith("#")]
        if len(rows) != len(region.segments):
            self.say(f"the text has {len(rows)} segment lines; {self.current[0]} has {len(region.segments)}",
                     error=True)
            return False
        parsed = []
        for number, line in enumerate(rows, 1):
            words = shlex.split(line)
            if len(words) != len(self.TEXT_COLUMNS):
                self.say(f"line {number}: {len(words)} fields, expected {len(self.TEXT_COLUMNS)} "
                         f"({' '.join(self.TEXT_COLUMNS)})", error=True)
                return False
            try:
                values = [float(v) for v in words[1:5]] + [int(words[5])] + [float(v) for v in words[6:]]
            except ValueError:
                bad = next(c for c, v in zip(self.TEXT_COLUMNS[1:], words[1:]) if not _number(v))
                self.say(f"line {number}, {bad}: not a number", error=True)
                return False
            parsed.append((words[0], values))
        segment = self.current[1]
        for k, (name, (xa, za, xb, zb, direction, edge, limit)) in enumerate(parsed):
            g = region.segments[k]
            g.name, g.direction_factor, g.edge_constant, g.penetration_limit = name, direction, edge, limit
            self.current = (self.current[0], k)
            self._quiet = True
            try:
                self._move(g, "A", xa, za)
                self._move(g, "B", xb, zb)
            finally:
                self._quiet = False
        self.current = (self.current[0], segment)
        self.changed()
        return True

    def refresh(self) -> None:
        self._quiet = True
        try:
            self.region.options = list(self.deck.regions)
        finally:
            self._quiet = False
        region, k = self.current
        if region in self.deck.regions and k is not None and k < len(self.deck.regions[region].segments):
            self.select(region, k)
        elif self.deck.regions:
            self.select(next(iter(self.deck.regions)))
        if self.current[0] is not None:
            self.say(self.describe())

    def _segment(self):
        region, k = self.current
        if region is None:
            raise KeyError("no region selected")
        return self.deck.regions[region].segments[k]

    def set_segment_field(self, field: str, value) -> None:
        """``edge_constant``, ``penetration_limit``, ``direction_factor`` or ``name`` of the selected segment."""
        if field not in SEGMENT_NUMBERS + ("direction_factor", "name"):
            raise KeyError(f"segments have no editable field {field!r}")
        setattr(self._segment(), field, int(value) if field == "direction_factor" else
                value if field == "name" else float(value))
        self.changed()

    def set_region_field(self, field: str, value) -> None:
        """``material`` (a region material name, '' or '(rigid)') or ``friction_class`` of the region."""
        if field not in ("material", "friction_class"):
            raise KeyError(f"regions have no editable field {field!r}")
        if field == "material" and value == RIGID:
            value = ""
        setattr(self.deck.regions[self.current[0]], field, value)
        self.changed()

    def set_endpoint(self, end: str, x: float, z: float) -> None:
        """Put endpoint ``'A'`` or ``'B'`` of the selected segment at (x, z) at the start time
        (vehicle or inertial frame as the region says); later positions move with it."""
        if end not in ("A", "B"):
            raise ValueError(f"end must be 'A' or 'B', not {end!r}")
        x, z = float(x), float(z)    # a mouse event's numpy floats must not end up in the deck
        s = self._segment()
        self._move(s, end, x, z)
        fx, fz = ("xa", "za") if end == "A" else ("xb", "zb")
        self._quiet = True
        try:
            self.ends[fx].value, self.ends[fz].value = x, z
        finally:
            self._quiet = False
        self.changed()

    @staticmethod
    def _move(s, end: str, x: float, z: float) -> None:
        if not s.motion:
            raise ValueError("the segment has no position (card 410/411)")
        fx, fz = ("xa", "za") if end == "A" else ("xb", "zb")
        dx, dz = x - getattr(s.motion[0], fx), z - getattr(s.motion[0], fz)
        for position in s.motion:
            setattr(position, fx, getattr(position, fx) + dx)
            setattr(position, fz, getattr(position, fz) + dz)

    def _endpoint_box(self, field: str, value: float) -> None:
        s = self._segment()
        end = "A" if field in ("xa", "za") else "B"
        x, z = (getattr(s.motion[0], f"x{end.lower()}"), getattr(s.motion[0], f"z{end.lower()}"))
        self.set_endpoint(end, value if field[0] == "x" else x, value if field[0] == "z" else z)

    # -- dragging -----------------------------------------------------------------------------

    def press(self, x: float, z: float, tolerance: float = 1.0) -> tuple | None:
        """Pick the nearest segment endpoint within ``tolerance`` [length] of (x, z); returns
        (region, segment, end) or None."""
        best, pick = tolerance, None
        for name, r in self.deck.regions.items():
            for k, s in enumerate(r.segments):
                if not s.motion:
                    continue
                p = s.motion[0]
                for end, (ex, ez) in (("A", (p.xa, p.za)), ("B", (p.xb, p.zb))):
                    d = float(np.hypot(ex - x, ez - z))
                    if d <= best:
                        best, pick = d, (name, k, end)
        self._dragging = pick
        if pick is not None:
            self.select(pick[0], pick[1])
            self._end = pick[2]
            p = self.deck.regions[pick[0]].segments[pick[1]].motion[0]
            self._grab = (x, z, *((p.xa, p.za) if pick[2] == "A" else (p.xb, p.zb)))
        return pick

    def drag(self, x: float, z: float) -> None:
        """Move the picked endpoint by as much as the pointer moved since the press (it does not
        jump to the pointer, which need only be near it), to a thousandth of a length unit: a
        pixel is a hundred times coarser, and the text view shows no rounding noise."""
        if self._dragging is not None:
            x0, z0, ex, ez = self._grab
            self.set_endpoint(self._dragging[2], round(ex + float(x) - x0, 3), round(ez + float(z) - z0, 3))

    def release(self) -> None:
        """End a drag: the whole drag is one step of a workbench's history."""
        dragged, self._dragging = self._dragging, None
        if dragged is not None:
            self.committed()

    def connect(self, canvas) -> None:
        """Draw into an interactive canvas and take its mouse and arrow keys (:meth:`use_canvas`)."""
        self.use_canvas(canvas)

    def nudge(self, dx: float, dz: float) -> None:
        """Move the endpoint last picked (end A of the selected segment if none) by (dx, dz)."""
        s = self._segment()
        end = self._end
        p = s.motion[0]
        x, z = (p.xa, p.za) if end == "A" else (p.xb, p.zb)
        self.set_endpoint(end, x + dx, z + dz)

    # -- drawing ------------------------------------------------------------------------------

    def changed(self) -> None:
        """After an edit: the text view shows the segments as they are now (so that applying it
        never undoes a drag), then the checks and the figure."""
        if self.current[0] is not None:
            self._quiet = True
            try:
                self.text.value = self.segments_text()
            finally:
                self._quiet = False
        super().changed()

    def describe(self) -> str:
        region, k = self.current
        g = self.deck.regions[region].segments[k]
        unit = self.input_length_label
        if not g.motion:
            return f"{region} segment {k} '{g.name}': no position"
        p = g.motion[0]
        return (f"{region} segment {k} '{g.name}': A ({p.xa:g}, {p.za:g}) {unit}, B ({p.xb:g}, {p.zb:g}) {unit}; "
                f"direction factor {g.direction_factor:+d}, edge constant {g.edge_constant:g}, "
                f"penetration limit {g.penetration_limit:g} {unit}")

    def draw(self, ax) -> None:
        from mvma2d.pack import pack
        from mvma2d.plot.printer_plot import deck_geometry
        from mvma2d.plot.stick import draw_posture, hatch_material_sides

        if self.errors():
            raise ValueError("; ".join(self.errors()[:2]))
        geo = deck_geometry(self.deck)
        segments = pack(self.deck).contacts.segments
        self._sides = [float(v) for v in segments[:, L.SG_SIGMA]]
        selected = None
        if self.current[0] is not None:
            names = list(self.deck.regions)
            selected = sum(len(self.deck.regions[n].segments) for n in names[:names.index(self.current[0])])
            selected += self.current[1]
        limits = self.frame(geo.outline_points())
        draw_posture(ax, geo, label=self.length_label, title="material sides hatched; selected segment red",
                     limits=limits)
        hatch_material_sides(ax, geo, self._sides, 0.03 * (limits[0][1] - limits[0][0]), highlight=selected)
        if selected is not None:
            ax.plot(*geo.segments[selected][1].T, "-", color="tab:red", lw=3)


def _number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True
