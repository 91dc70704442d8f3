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
# must establish an initial positioning". Here is that pre-processor: the posture, the contact
# ellipses and the interior regions, three tabs on one deck. Drag a slider: the stick figure, the
# contact forces (red) and accelerations (blue) at time zero and the residuals of slide 7-8
# follow, coloured against their goal. **solve equilibrium** moves the coordinates selected in
# *free* to the nearest posture of approximate equilibrium, in the background (cancel stops it);
# the posture it started from stays dashed. **undo**, **redo** and **reset to loaded** walk the
# edits of all three tabs; **save deck** writes one card (`.dat`) or TOML (`.toml`) deck with
# everything, and asks before it replaces a file. Every field no tab shows is saved as it was read.

# %%
import warnings
from pathlib import Path

import mvma2d
from mvma2d.widgets import Workbench

warnings.simplefilter("ignore", mvma2d.DeckWarning)
ROOT = next(p for p in [Path.cwd(), *Path.cwd().parents] if (p / "decks").is_dir())
deck = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat")
bench = Workbench(deck)
bench.widget

# %% [markdown]
# The callbacks are plain methods; this is what a slider drag, then a knee bar moved on the regions
# tab, then undo do:

# %%
residual = bench.posture.set_coordinate("lower_torso", 148.0)
print(residual.summary())
print(f"slider to redrawn figure: {bench.posture.last_update_seconds * 1e3:.0f} ms")
bench.regions.select("KNEE BAR")
bench.regions.set_endpoint("A", 37.0, -20.0)
print("unsaved changes:", bench.dirty, "| steps:", bench.position)
bench.undo()
print("knee bar A after undo:", bench.deck.regions["KNEE BAR"].segments[0].motion[0].xa)

# %% [markdown]
# ## Dragging with the mouse
#
# With ipympl installed (`%matplotlib widget`), `bench.regions.connect(fig.canvas)` on an
# interactive figure draws the regions there and lets you drag segment endpoints with the mouse;
# the text view and the form follow every drag.
