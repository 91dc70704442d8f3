# ---
# jupyter:
#   jupytext:
#     formats: ipynb,py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#       format_version: '1.3'
#       jupytext_version: 1.19.7
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Module 10: Airbag Restraint System
#
# **What mvma2d does today: it reads, checks and writes the airbag cards 901-909 into
# `deck.airbag`, but it does not simulate the airbag yet.** Categories 18-20 (airbag variables,
# contact forces, forces and moments) stay empty and say why. Neither tutorial example uses an
# airbag, and the tutorial prints no airbag card, so the card layouts are mvma2d's own
# (decks/CARDS.md, status "defined"). This notebook explains the submodel in the tutorial's words,
# lists the data it needs, and uses Example 1's airbag-free run to look at the space and the time
# a bag would have; it computes no bag forces.
#
# ## The tutorial's airbag
#
# Slide 10-1: "The estimation of bag forces is based on solution of the differential equations of
# gas thermodynamics. The airbag can contact both the occupant and vehicle interior. Restraining
# forces due to the internal pressure and skin tension are generated when the bag is fully
# inflated." The assumptions of slide 10-2 (Figure 10-2):
#
# * The occupant feels constraint forces only after bag is fully expanded.
# * The skin of the bag does not stretch.
# * The bag cross-section perimeter is circular except where it conforms to the shape of the
#   vehicle interior or to the occupant.
# * Tangential bag forces are negligible.
# * Adiabatic expansion of ideal nitrogen is assumed.
# * Bag pressure does not affect the rate of inflation, which is specified by the user.
# * The attachment point is fixed in the occupant compartment.
# * The effect of skin tension can be approximated from bag pressure, occupant width, and depth of
#   penetration into the bag.
#
# Slide 10-3: the bag expands from a source point fixed in the vehicle along a heading, inside a
# closed area bounded by five occupant line segments (upper, middle and lower torso, upper and
# lower legs), two lines approximating the front of the head (radius RHEAD), one to five frontal
# interior segments through two to six points, and a roof line. "The profile for airbag contact is
# normally identical to the profile of instrument panel lines defined for interaction with the
# vehicle occupant."

# %%
import copy
import dataclasses
import warnings
from pathlib import Path

import ipywidgets as widgets
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import display

import mvma2d
from mvma2d.deck import units
from mvma2d.deck.model import Airbag
from mvma2d.plot import stick
from mvma2d.widgets.explore import explore

ROOT = next(p for p in [Path.cwd(), *Path.cwd().parents] if (p / "decks").is_dir())
warnings.simplefilter("ignore", mvma2d.DeckWarning)
example1 = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat")
example2 = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_2.dat")
print("Example 1 airbag:", example1.airbag, "| Example 2 airbag:", example2.airbag,
      "| card 102 field 2:", example1.controls.airbag, example2.controls.airbag)

# %% [markdown]
# ## The data a bag needs (slide 10-7)
#
# The fields of `mvma2d.deck.model.Airbag`, with the unit in the English system of the examples.
# Two defaults come from slide 10-5: the exhaust pressure "is normally one atmosphere" and "a mean
# ratio [of specific heats] of 1.4 is accurate for either nitrogen or air".

# %%
rows = []
for f in dataclasses.fields(Airbag):
    default = f.default if f.default is not dataclasses.MISSING else f.default_factory()
    rows.append({"field": f.name,
                 "unit": units.label(f.metadata["kind"], 1) if f.metadata["kind"] != "none" else "",
                 "default": default if not dataclasses.is_dataclass(default) else "(table)",
                 "meaning": f.metadata["doc"]})
pd.set_option("display.max_colwidth", 80)
display(pd.DataFrame(rows).set_index("field"))

# %% [markdown]
# Switching the airbag on (card 102 field 2) without cards 901-909 is an error the deck check
# reports, with the card and field:

# %%
deck = copy.deepcopy(example1)
deck.controls.airbag = 1
try:
    mvma2d.simulate(deck)
except mvma2d.DeckError as error:
    print(error)
result = mvma2d.simulate(example1)
print("\ncategory 18:", result.unavailable(18))

# %% [markdown]
# ## The frontal interior profile a bag would react against
#
# Following slide 10-3's advice, a bag in Example 1 would react against the instrument panel's
# lines: the three points of MID IP and LOWER IP (Figure 13-10), which move toward the occupant
# between 40 and 80 ms. The bag would exert no force until full (the first assumption), so until
# then the occupant moves as in this airbag-free run.

# %%
segments = result.table(3).set_index("time [ms]")
PANEL = [("MID IP", "A"), ("MID IP", "B"), ("LOWER IP", "B")]


def panel_points(t):
    """The instrument panel's three points at output time t [ms], vehicle coordinates [in]."""
    row = segments.loc[t]
    return np.array([[row[f"{s} {e} x [in]"], row[f"{s} {e} z [in]"]] for s, e in PANEL])


def gap(point, polyline):
    """Shortest distance from a point to a polyline [in]."""
    best = np.inf
    for a, b in zip(polyline[:-1], polyline[1:]):
        u = np.clip(np.dot(point - a, b - a) / np.dot(b - a, b - a), 0.0, 1.0)
        best = min(best, float(np.hypot(*(point - (a + u * (b - a))))))
    return best


chest = result.table(47).set_index("time [ms]")
head = result.table(46).set_index("time [ms]")
print("instrument panel points at 0 ms:\n", panel_points(0.0))

# %% [markdown]
# ## Try it: when the bag would have to be full
#
# `show(time_ms)` draws Example 1 at a time (think of it as the moment the bag is fully inflated)
# with the panel profile, and returns how far the chest has moved forward and how much room is
# left between the head's centre of gravity and the panel profile. This is the unrestrained
# occupant of Example 1, not an airbag simulation.

# %%
def show(time_ms=40.0):
    """Example 1 at `time_ms`: chest travel [in] and the head's distance to the panel profile [in]."""
    t = float(chest.index[np.abs(chest.index - time_ms).argmin()])
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    stick.draw_frame(ax, result, t, force_scale=0)
    ax.plot(*panel_points(t).T, "o-", color="tab:purple", lw=3, label="bag reaction profile")
    ax.legend(loc="lower left", fontsize=8)
    h = head.loc[t, ["head x [in]", "head z [in]"]].to_numpy(float)
    return {"time [ms]": t, "chest forward [in]": round(float(chest.loc[t, "chest x [in]"] - chest.iloc[0]["chest x [in]"]), 2),
            "head to panel [in]": round(gap(h, panel_points(t)), 2)}


display(explore(show, time_ms=widgets.FloatSlider(value=40.0, min=0.0, max=100.0, step=5.0,
                                                  continuous_update=False, description="time [ms]")))

# %%
early, late = show(20.0), show(60.0)
print("20 ms:", early)
print("60 ms:", late)
assert late["chest forward [in]"] > early["chest forward [in]"]
assert late["head to panel [in]"] < early["head to panel [in]"]

# %% [markdown]
# The later the bag is full, the further the occupant has already travelled and the less room is
# left for the bag between the head and the intruding panel: the reason fire time and inflation
# rate (slides 10-4, 10-5) matter.
