"""Editors for notebooks: posture (with the time-zero residuals and the equilibrium solver),
contact ellipses and interior regions, and the Workbench that puts all three on one deck with undo,
redo, reset and one save. Alone, each edits its own copy of a Deck, keeps every field it
does not show, and saves card or TOML decks; its callbacks are plain methods. ``explore`` is the
teaching notebooks' "Try it" widget: controls, a figure and the numbers it computes."""

from mvma2d.widgets.ellipses import EllipseEditor
from mvma2d.widgets.explore import explore
from mvma2d.widgets.posture import PostureEditor
from mvma2d.widgets.regions import RegionEditor
from mvma2d.widgets.workbench import Workbench

__all__ = ["EllipseEditor", "PostureEditor", "RegionEditor", "Workbench", "explore"]
