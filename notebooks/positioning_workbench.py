# ---
# jupyter:
#   jupytext:
#     formats: ipynb,py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Positioning workbench: Example 1
#
# Module 7: "in lieu of a pre-processor computer model or special subroutines, the user himself
# must establish an initial positioning". Here is that pre-processor. Drag a slider: the stick
# figure, the contact forces at time zero (red arrows) and the residuals of slide 7-8 follow.
# **solve equilibrium** moves the coordinates selected in *free* to the nearest posture of
# approximate equilibrium; **save deck** writes a card (`.dat`) or TOML (`.toml`) deck and never
# replaces a file unless asked. Every field the editor does not show is saved as it was read.

# %%
import warnings
from pathlib import Path

import mvma2d
from mvma2d.widgets import EllipseEditor, PostureEditor, RegionEditor

warnings.simplefilter("ignore", mvma2d.DeckWarning)
ROOT = next(p for p in [Path.cwd(), *Path.cwd().parents] if (p / "decks").is_dir())
deck = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat")
posture = PostureEditor(deck)
posture.widget

# %% [markdown]
# The editor's callbacks are plain methods; this is what a slider drag does:

# %%
residual = posture.set_coordinate("lower_torso", 148.0)
print(residual.summary())
print(f"slider to redrawn figure: {posture.last_update_seconds * 1e3:.0f} ms")

# %% [markdown]
# ## Contact ellipses (cards 219, 220) and interior regions (cards 401-411)
#
# The ellipse editor moves and resizes ellipses on their links and sets their material and
# friction class; the region editor edits segment endpoints, direction factors, edge constants
# and penetration limits, and hatches each segment's material side as the model reads the
# direction factor. With ipympl installed, `regions.connect(fig.canvas)` on an interactive
# figure lets you drag endpoints with the mouse.

# %%
ellipses = EllipseEditor(deck)
ellipses.widget

# %%
regions = RegionEditor(deck)
regions.widget
