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
# # Module 1: Introduction to the MVMA 2-D Crash Victim Simulation
#
# Module 1, slide 2, states the problem the model solves:
#
# > A description of a mechanical or biomechanical system, the occupant, is given. A description of
# > a potentially interacting mechanical system, the occupant compartment, is given. The occupant's
# > position and orientation and their rates of change are specified for some single instant of
# > time. And finally, the motion in space of the occupant compartment as a function of time is
# > specified. It is required to determine the subsequent motion of the occupant and the forces
# > which describe his interaction with the vehicle interior.
#
# Slide 1-3 (Figure 1-2) gives the loop every step repeats: from positions and velocities the
# deflections between body and vehicle elements, from them the interaction forces, from the forces
# (Newton's laws) the accelerations, and by integration over a small time step $\Delta t$ new
# positions and velocities.
#
# This notebook runs the whole of Tutorial Example 1 (Module 13: a 30 mph frontal barrier crash, a
# Hybrid II dummy passenger restrained only by a knee bar, with intrusion of the front of the
# interior) and looks at what comes out.

# %%
import warnings
from pathlib import Path

import ipywidgets as widgets
import matplotlib.pyplot as plt
import pandas as pd
from IPython.display import display

import mvma2d
from mvma2d.plot import stick
from mvma2d.plot.histories import plot_category
from mvma2d.results.categories import TITLES
from mvma2d.widgets.explore import explore

ROOT = next(p for p in [Path.cwd(), *Path.cwd().parents] if (p / "decks").is_dir())
DECKS = ROOT / "decks"

# %% [markdown]
# ## The input: one data deck
#
# Slide 1-27: "Two data decks are required ... The first data deck is read by the Input Processor,
# and the cards are identified by numbers 100 through 1000 ... The second data deck is read by the
# Output Pre-Processor ... 1001 through 1600." mvma2d reads both from one file into one `Deck`.
#
# The tutorial's material warns at load time: the examples' own G- and R-ratios break the
# compatibility condition of Module 6 Part 2 at some deflections (see notebook 06). We note the
# warnings once and silence them for the rest of this notebook.

# %%
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    deck = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
print(f"{len(caught)} warnings while reading, for example:\n  {caught[0].message}")
warnings.simplefilter("ignore", mvma2d.DeckWarning)

print()
for card, title in sorted(deck.titles.items()):
    print(f"card {card}: {title.strip()}")
print(f"\n{len(deck.ellipses)} contact ellipses, {len(deck.regions)} interior regions with "
      f"{sum(len(r.segments) for r in deck.regions.values())} line segments, "
      f"{len(deck.interactions)} allowed interactions (card 106)")
print(f"{deck.controls.end_time:g} ms, integration step {deck.controls.integration_step:g} ms, "
      f"output every {deck.controls.output_step:g} ms (card 101)")

# %% [markdown]
# ## Solving the equations of motion
#
# Slide 1-24 splits the original program into processors: IN reads the cards, GO "solves the
# equations of motion", OUT prints. `mvma2d.simulate` is IN and GO together.

# %%
result = mvma2d.simulate(deck)
print(f"{len(result.step_time) - 1} integration steps in {result.wall_time * 1e3:.1f} ms of solver time")

# %% [markdown]
# ## Occupant motion: stick figures
#
# Slide 13-16: "printer-plot stick figure output ... for each 10 ms of simulation time", frames at
# 0, 80, 120 and 200 ms on the slides. Here with matplotlib: the links, the contact ellipses, the
# interior line segments as they move, and the contact forces as red arrows.

# %%
fig = stick.frame_sequence(result, [0, 40, 80, 120, 160, 200], ncols=3, size=3.6)

# %% [markdown]
# ## Output categories
#
# Slide 1-25: the output processor "deals with fifty different categories of computed results"
# (Figures 12-2a and 12-2b list them). `result.categories` are those this run can tabulate;
# `result.unavailable(n)` says why any other is empty. The airbag (18-20) and steering column
# (33-36) categories are empty here: Example 1 has neither, and mvma2d does not simulate them yet.

# %%
rows = [{"category": n, "title": TITLES[n], "table": "yes" if n in result.categories else "",
         "why not": result.unavailable(n) or ""} for n in TITLES]
pd.set_option("display.max_colwidth", 90)
display(pd.DataFrame(rows).set_index("category"))

# %% [markdown]
# Every category is a pandas DataFrame, with the unit in each column name. Category 46, Head
# Center-of-Gravity Motion, gives the head in vehicle coordinates:

# %%
head = result.table(46)
display(head.iloc[::4, :5])
fig = plot_category(result, 46, columns=["head x [in]", "head z [in]", "head resultant acceleration [g]"])

# %% [markdown]
# ## Try it: the occupant at any time
#
# `show(time_ms)` draws Example 1 at the output time nearest `time_ms` and returns how far the
# head centre of gravity has moved from its place at time zero, in vehicle coordinates (x forward,
# z down).

# %%
HEAD_X, HEAD_Z = head["head x [in]"].to_numpy(), head["head z [in]"].to_numpy()
TIMES = head["time [ms]"].to_numpy()


def show(time_ms=100.0):
    """Draw Example 1 at `time_ms`; return the head's excursion from time zero [in]."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    stick.draw_frame(ax, result, time_ms, force_scale=0.005)   # 0.005 in of arrow per lb
    k = abs(TIMES - time_ms).argmin()
    return {"time [ms]": float(TIMES[k]), "head forward [in]": round(float(HEAD_X[k] - HEAD_X[0]), 2),
            "head down [in]": round(float(HEAD_Z[k] - HEAD_Z[0]), 2)}


explore(show, time_ms=widgets.FloatSlider(value=100.0, min=0.0, max=200.0, step=5.0,
                                          continuous_update=False, description="time [ms]"))

# %% [markdown]
# At 100 ms, the head has moved well forward: the knee bar holds the legs, and the torso pivots
# forward over them until the head meets the windshield and the instrument panel.

# %%
moved = show(100.0)
print(moved)
assert moved["head forward [in]"] > 10.0
assert show(0.0)["head forward [in]"] == 0.0
