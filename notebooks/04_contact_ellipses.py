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
# # Module 4: Contact Surfaces Attached to the Occupant
#
# Slide 4-3: "This contact-sensing occupant profile is a set of ellipses of arbitrary number and
# dimensions, fixed to body links at arbitrary positions. The only restriction is that either the
# major or minor axis of each ellipse must be parallel to the body link to which it is attached.
# Material properties may be assigned for each ellipse, or an ellipse can be specified as rigid."
#
# Example 1 defines ten ellipses on cards 219 (name, material, link, friction class) and 220
# (position on the link from its centre of mass, and the two semi-axes). Only THORAX and HIP have
# a material (CHESTMATL, HIPMATL); the others are rigid (slide 13-7).

# %%
import copy
import math
import warnings
from pathlib import Path

import ipywidgets as widgets
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import display

import mvma2d
from mvma2d.core import layout as L
from mvma2d.deck.model import BODY_NAMES
from mvma2d.plot import stick
from mvma2d.plot.printer_plot import deck_geometry, printer_plot_deck
from mvma2d.widgets.explore import explore

ROOT = next(p for p in [Path.cwd(), *Path.cwd().parents] if (p / "decks").is_dir())
warnings.simplefilter("ignore", mvma2d.DeckWarning)
base = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat")

ellipses = pd.DataFrame([{"ellipse": name, "link": BODY_NAMES[e.link - 1].replace("_", " "),
                          "material": e.material or "(rigid)", "friction class": e.friction_class,
                          "x [in]": e.x, "z [in]": e.z, "semi-axis along [in]": e.semi_axis_along,
                          "semi-axis across [in]": e.semi_axis_across}
                         for name, e in base.ellipses.items()]).set_index("ellipse")
display(ellipses)

# %% [markdown]
# ## The profile from the input alone
#
# Slide 12-13: "The model can produce a stick-figure plot based on input data alone." Here is the
# printer plot of the deck at time zero (card 1500's margins; lower-case letters are the ellipses,
# capitals the interior regions, digits the joints), then the same posture drawn with matplotlib.

# %%
print(printer_plot_deck(base))

# %%
fig, ax = plt.subplots(figsize=(7, 5))
stick.draw_posture(ax, deck_geometry(base), title="Example 1 at time zero, from the input")
for name, (centre, *_rest) in zip(base.ellipses, deck_geometry(base).ellipses):
    ax.annotate(name, centre, fontsize=7, ha="center", va="center", color="tab:blue")

# %% [markdown]
# ## Allowed interactions and the length rule
#
# Slide 4-4 recommends "inhibition switches" so that the model need not check every ellipse
# against every region. Example 1 lists its allowed pairs on card 106 (slide 13-12): 21 ellipse–
# region pairs of 10 × 9 = 90 possible, and one ellipse pair, THIGH against THORAX (ellipse pairs
# interact through replacement circles, slide 4-8).
#
# Slide 4-5 gives a rule: "a contact-sensing ellipse should not be longer than any line segment
# that it must contact". A check of Example 1's allowed pairs against it:

# %%
def segment_length(seg):
    p = seg.motion[0]
    return math.hypot(p.xb - p.xa, p.zb - p.za)


pairs = [(i.first, i.second) for i in base.interactions if i.second in base.regions]
print(f"{len(pairs)} ellipse-region pairs of {len(base.ellipses) * len(base.regions)} possible: "
      f"{1 - len(pairs) / (len(base.ellipses) * len(base.regions)):.0%} fewer to check")
rule = []
for first, second in pairs:
    e = base.ellipses[first]
    for seg in base.regions[second].segments:
        longest = 2 * max(e.semi_axis_along, e.semi_axis_across)
        rule.append({"ellipse": first, "segment": seg.name, "ellipse length [in]": longest,
                     "segment length at 0 ms [in]": round(segment_length(seg), 2),
                     "follows the rule": longest <= segment_length(seg)})
rule = pd.DataFrame(rule)
display(rule[~rule["follows the rule"]])

# %% [markdown]
# Ten allowed pairs break it. All but one involve the two short segments, LOWER IP (4.4 in, printed
# in Figure 13-10) and CUSHION LINE 2 (4.2 in, a reconstruction): each joins a longer segment of the
# same region (MID IP, CUSHION LINE 1), which takes over when the contact point of a long ellipse
# runs past the short segment's end. The exception is the 14 in THIGH ellipse on the 13.5 in
# CUSHION LINE 1, where slide 4-5 would suggest two or three circles instead.
#
# ## An ellipse's size and its contact force
#
# Slide 6-1-3 (Module 6): the deflection is "the distance of maximum penetration of the ellipse
# beyond the line". At time zero the HIP circle (radius 4.5 in) presses 0.87 in into CUSHION LINE 1
# (Figure 13-22: 0.87 in, 174.4 lb).

# %%
def at_time_zero(deck):
    """Run 5 ms; return category 4's rows at 0 ms and the total upward contact force [lb]."""
    deck = copy.deepcopy(deck)
    deck.controls.end_time = 5.0
    result = mvma2d.simulate(deck)
    table = result.table(4)
    upward = -np.nansum(result.histories["contacts"][0, :, L.CO_FZ]) / 4.4482216152605   # N -> lb
    return table[table["time [ms]"] == 0.0], upward


rows, upward = at_time_zero(base)
display(rows[["ellipse", "against", "segment", "deflection [in]", "normal force [lb]"]].round(3))
print(f"total upward force {upward:.1f} lb (slide 13-8 prints 207.1 lb against a weight of 163.7 lb)")

# %% [markdown]
# ## Try it: the HIP radius
#
# `show(hip_radius)` changes both semi-axes of the HIP ellipse (card 220) and returns its
# deflection into CUSHION LINE 1 and the force at time zero.

# %%
def show(hip_radius=4.5):
    """HIP as a circle of this radius [in]: its time-zero contact with CUSHION LINE 1."""
    deck = copy.deepcopy(base)
    deck.ellipses["HIP"].semi_axis_along = deck.ellipses["HIP"].semi_axis_across = hip_radius
    rows, upward = at_time_zero(deck)
    hip = rows[(rows.ellipse == "HIP") & (rows.segment == "CUSHION LINE 1")]
    fig, ax = plt.subplots(figsize=(5, 4))
    stick.draw_posture(ax, deck_geometry(deck), title=f"HIP radius {hip_radius:g} in", limits=((5, 35), (-25, 0)))
    return {"HIP deflection [in]": round(float(hip["deflection [in]"].sum()), 3),
            "HIP normal force [lb]": round(float(hip["normal force [lb]"].sum()), 1),
            "total upward force [lb]": round(float(upward), 1)}


display(explore(show, hip_radius=widgets.FloatSlider(value=4.5, min=3.5, max=5.0, step=0.1,
                                                     continuous_update=False, description="HIP radius")))

# %%
smaller, given, larger = show(4.0), show(4.5), show(5.0)
print("4.0 in:", smaller)
print("4.5 in:", given)
print("5.0 in:", larger)
assert smaller["HIP normal force [lb]"] < given["HIP normal force [lb]"]
assert abs(given["HIP deflection [in]"] - 0.87) < 0.01
assert larger["HIP normal force [lb]"] == 0.0

# %% [markdown]
# A larger hip sinks deeper and pushes harder, as expected, but at 5 in the contact disappears.
# Its first deflection, 1.37 in, is larger than CUSHION LINE 1's penetration limit of 0.9 in, so
# the model takes it for an apparent deflection "that should produce no force" (Module 5, slide 9;
# notebook 05). Raise the limit and the contact comes back:

# %%
deck = copy.deepcopy(base)
deck.ellipses["HIP"].semi_axis_along = deck.ellipses["HIP"].semi_axis_across = 5.0
deck.regions["SEAT CUSHION"].segments[0].penetration_limit = 2.0
rows, _ = at_time_zero(deck)
hip = rows[(rows.ellipse == "HIP") & (rows.segment == "CUSHION LINE 1")]
print(hip[["deflection [in]", "normal force [lb]"]].round(2).to_string(index=False))
assert hip["deflection [in]"].iloc[0] > 0.9
