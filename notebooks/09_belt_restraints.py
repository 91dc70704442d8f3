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
# # Module 9: Belt Restraint Systems
#
# **What mvma2d does today: it reads, checks and writes every belt card (the three-belt system,
# cards 218, 501, 701-703, and the advanced belt system, 710-715, with their webbing materials
# 704-708), but it does not simulate belts yet.** `simulate` warns and the occupant moves as if
# unbelted. This notebook therefore shows the belt data of Tutorial Example 2 and what can be
# computed from it without the belt submodel: the geometry at time zero and the webbing's
# force-deflection behaviour, which the Module 6 material model does compute. It shows no belt
# forces of a simulated crash.
#
# ## The tutorial's belt systems
#
# Slide 9-2, the three-belt system: "a) a one-piece lap belt attached to the lower torso element
# and anchored at each end to the vehicle; b) an upper torso harness strap attached to the upper
# torso element and anchored to the vehicle; c) a lower torso harness strap attached arbitrarily
# to any torso element and anchored to the vehicle." Slide 9-3: "belt deflection is defined as the
# difference between stretched belt length and the length of the taut, but unstretched, webbing",
# $\delta = \ell(t) - \ell_0$, with the initial slack $\Delta$ and an out-of-plane component
# "determined for the initial out-of-plane length" so that $\ell(t)$ is the in-plane distance from
# anchor to attachment point plus that constant. Slide 9-6: the switch on card 102 is 1 for the
# lap belt only, 2 for lap belt and harness, 3 for the advanced system of seven segments, slip
# rings and inertia reels.
#
# Example 2 (slides 13-22, 13-23) adds a force-limiting torso harness to Example 1: "in order to
# effectively eliminate the lap belt, a belt material named NO STRENGTH is defined ... The torso
# belts are each pre-tensioned to 5 lb. This is done by assigning negative values for initial slack
# on Cards 701 and 702."

# %%
import math
import warnings
from pathlib import Path

import ipywidgets as widgets
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import display

import mvma2d
from mvma2d.core import linkage as cl
from mvma2d.core import materials as cm
from mvma2d.deck.model import BODY_NAMES
from mvma2d.pack import pack_materials
from mvma2d.plot import stick
from mvma2d.plot.printer_plot import deck_geometry

ROOT = next(p for p in [Path.cwd(), *Path.cwd().parents] if (p / "decks").is_dir())
REFERENCE = ROOT / "validation" / "reference"  # the tutorial's printed tables as CSV
IN, LB = 0.0254, 4.4482216152605      # m per in, N per lb
warnings.simplefilter("ignore", mvma2d.DeckWarning)
deck = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_2.dat")
belts = deck.three_belt
print(f"card 102 field 1 (belt system) = {deck.controls.belt_system}; advanced belt system: {deck.advanced_belt}")
display(pd.DataFrame({
    "webbing": [belts.lap_webbing, belts.upper_webbing, belts.lower_webbing],
    "attached to": ["lower torso", "upper torso", BODY_NAMES[belts.lower_link - 1].replace("_", " ")],
    "attachment (xi, zeta) [in]": [belts.lap_attachment, belts.upper_attachment, belts.lower_attachment],
    "anchor (x, z) [in]": [deck.belt_anchors[0:2] + deck.belt_anchors[2:4], deck.belt_anchors[4:6],
                           deck.belt_anchors[6:8]],
    "unstretched length [in]": [belts.lap_length, belts.upper_length, belts.lower_length],
    "initial slack [in]": [belts.lap_slack, belts.upper_slack, belts.lower_slack]},
    index=["lap belt", "upper harness", "lower harness"]))

# %% [markdown]
# The lap belt is made of NO STRENGTH webbing (a zero loading curve) with both anchors left at
# the vehicle origin: it is there only because the three-belt submodel must have one. Both harness
# straps attach to the upper torso (card 702 field 7 is 2).
#
# ## What `simulate` does with Example 2

# %%
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    result = mvma2d.simulate(deck)
print("\n".join(str(w.message) for w in caught if "belt" in str(w.message)))
example1 = mvma2d.simulate(mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat"))
print("largest difference of any coordinate from Example 1's run:",
      np.abs(result.histories["q"] - example1.histories["q"]).max())

# %% [markdown]
# Without belts Example 2 is Example 1 (same occupant, posture, interior and pulse), to the last
# digit.
#
# ## The harness at time zero
#
# Slide 9-4: "The three belt attachment points are defined relative to body joints by $\xi$-$\zeta$
# coordinates." We read the harness points from the lower neck joint along the upper torso's axes
# (x toward the feet, as the link frames of mvma2d): with that reading the upper strap's in-plane
# length is just under its 15.13 in of webbing, and its heading is the printed one (below).

# %%
assert belts.lower_link == 2, "this notebook draws straps on the upper torso only"
GEO = deck_geometry(deck)
THETA = math.radians(deck.initial.angles[1])           # upper torso angle at time zero
SIGN = cl.AXIS_SIGN[1]


def on_upper_torso(xi, zeta):
    """A point given from the lower neck joint along the upper torso's axes, in vehicle coordinates."""
    along = np.array([math.cos(THETA), -math.sin(THETA)])
    across = np.array([math.sin(THETA), math.cos(THETA)])
    return GEO.points[cl.J_LOWER_NECK] + SIGN * (xi * along + zeta * across)


STRAPS = {"upper harness": (on_upper_torso(*belts.upper_attachment), np.array(deck.belt_anchors[4:6]),
                            belts.upper_length, belts.upper_webbing),
          "lower harness": (on_upper_torso(*belts.lower_attachment), np.array(deck.belt_anchors[6:8]),
                            belts.lower_length, belts.lower_webbing)}
webbing = pack_materials(deck, "webbing")


def tension(name, deflection):
    """Static loading tension [lb] of a webbing at a deflection [in] (Module 6 kernels, virgin webbing)."""
    args = (webbing.materials, webbing.rows[name], webbing.curves, webbing.points)
    return cm.material_force(*args, deflection * IN, np.zeros((1, cm.N_MATERIAL_STATE)), 0) / LB


def slope(point, anchor):
    """The strap line's angle from the vehicle x-axis [deg], counterclockwise as the tutorial draws
    angles (z is down), folded into (-90, 90]."""
    angle = (math.degrees(math.atan2(-(anchor[1] - point[1]), anchor[0] - point[0])) + 90.0) % 180.0 - 90.0
    return 90.0 if angle == -90.0 else angle


rows = {}
for strap, (point, anchor, length, material) in STRAPS.items():
    slack = belts.upper_slack if strap == "upper harness" else belts.lower_slack
    in_plane = float(np.hypot(*(anchor - point)))
    rows[strap] = {"in-plane length [in]": in_plane, "out-of-plane part [in]": length - slack - in_plane,
                   "initial deflection [in]": -slack, "initial tension [lb]": tension(material, -slack),
                   "slope [deg]": slope(point, anchor)}
display(pd.DataFrame(rows).T.round(4))

# %% [markdown]
# Figure 13-33's first row for the upper torso belt prints a tension of 5.009 lb and a resultant
# heading of -26.485°: the SBELT1 curve at the 0.00178 in of pretension, and the slope of the strap
# from the attachment point up and back to anchor A3 (decks/README.md).

# %%
fig, ax = plt.subplots(figsize=(6.5, 5))
stick.draw_posture(ax, GEO, title="Example 2 at time zero with its torso harness")
for strap, (point, anchor, *_rest) in STRAPS.items():
    ax.plot(*np.array([point, anchor]).T, "-", color="tab:green", lw=2.5)
    ax.plot(*anchor, "s", color="tab:green")
    ax.annotate(f"{strap} anchor", anchor, fontsize=8, xytext=(4, -8), textcoords="offset points")
ax.set_xlim(-3, 56);

# %% [markdown]
# ## The force-limiting webbing
#
# Cards 704-708 define the webbing materials like any Module 6 material (slide 9-5). SBELT1, the
# upper strap's loading curve, rises steeply to 1500 lb at 0.533 in and then only to 2000 lb at
# 9.91 in: the force limiter. Figure 13-33 (the reference CSV) prints the upper belt's deflection
# and tension every 5 ms of the original program's run. Driving mvma2d's webbing material with
# those printed deflections shows the loading rows on SBELT1 and the unloading from the turnaround
# near 2.95 in on the curve built from GBELT1's G- and R-ratios (slide 6-1-9).

# %%
printed = pd.read_csv(REFERENCE / "example2_upper_torso_belt.csv")
args = (webbing.materials, webbing.rows[belts.upper_webbing], webbing.curves, webbing.points)
state = np.zeros((1, cm.N_MATERIAL_STATE))
replay = []
for d in printed["deflection_in"]:
    replay.append(cm.material_force(*args, d * IN, state, 0) / LB)
    cm.material_update(*args, d * IN, state, 0)
printed["mvma2d webbing model [lb]"] = replay

fig, ax = plt.subplots(figsize=(7, 4))
for name in (belts.upper_webbing, belts.lower_webbing):
    points = np.array(deck.curves[deck.materials[name].static_curve].points)
    ax.plot(*points.T, "-", label=f"{name} loading curve ({deck.materials[name].static_curve})")
ax.plot(printed["deflection_in"], printed["unadjusted_tension_lb"], "ko", ms=4, label="Figure 13-33, printed")
ax.plot(printed["deflection_in"], printed["mvma2d webbing model [lb]"], "r.-", label="webbing model on the printed deflections")
ax.set(xlim=(0, 4), ylim=(0, 2200), xlabel="deflection [in]", ylabel="tension [lb]")
ax.legend(fontsize=8)
display(printed[["time_ms", "deflection_in", "unadjusted_tension_lb", "mvma2d webbing model [lb]"]]
        .iloc[:22].round(3).set_index("time_ms"))

# %% [markdown]
# The loading rows lie on SBELT1 within a few percent (at 0 ms the printed 0.002 in is the
# 0.00178 in pretension rounded, hence 5.6 lb instead of 5.009), except at 20 ms (0.340 in printed with
# 857.8 lb, which SBELT1 puts at 957 lb: one of the two printed numbers is probably misread). On
# unloading both reach zero tension near 2.0 in, the permanent set of GBELT1 at that turnaround;
# between 80 and 100 ms the printed tension is 50 to 110 lb above the model's curve, and at 80 ms
# it already falls while the printed deflection still grows. What the original did there (its
# unloading curve, or a rate or timing effect between the printed rows) the tutorial does not say.
#
# ## Try it: the harness pretension
#
# `show(upper_slack)` changes the upper strap's initial slack (card 701 field 4). It draws the arc
# the attachment point must reach before the strap carries load (radius: the in-plane length plus
# the slack, slide 9-3's definitions), and returns the initial deflection and tension on SBELT1.
# A negative slack is a pretension.

# %%
def show(upper_slack=-0.00178):
    """Upper harness with this initial slack [in]: its engagement arc and initial tension [lb]."""
    point, anchor, length, material = STRAPS["upper harness"]
    in_plane = float(np.hypot(*(anchor - point)))
    radius = in_plane + upper_slack                   # taut when |attachment - anchor| reaches this
    fig, ax = plt.subplots(figsize=(5, 4.5))
    stick.draw_posture(ax, GEO, title=f"upper harness slack {upper_slack:g} in", limits=((-2, 26), (-40, -12)))
    ax.plot(*np.array([point, anchor]).T, "-", color="tab:green", lw=2.5)
    a = np.linspace(-1.2, 0.4, 100)
    ax.plot(anchor[0] + radius * np.cos(a), anchor[1] - radius * np.sin(a), ":", color="tab:green")
    return {"initial deflection [in]": -upper_slack, "initial tension [lb]": round(tension(material, -upper_slack), 3),
            "attachment travel before load [in]": max(upper_slack, 0.0)}


display(widgets.interactive(show, upper_slack=widgets.FloatSlider(value=-0.00178, min=-0.2, max=1.0, step=0.01,
                                                                  readout_format=".3f", continuous_update=False,
                                                                  description="slack [in]")))

# %%
given, tighter, loose = show(-0.00178), show(-0.1), show(0.5)
print("Example 2:", given)
print("slack -0.1 in:", tighter)
print("slack +0.5 in:", loose)
assert abs(given["initial tension [lb]"] - 5.009) < 0.01          # Figure 13-33, 0 ms
assert abs(tighter["initial tension [lb]"] - 1500 / 0.533 * 0.1) < 0.5
assert loose["initial tension [lb]"] == 0.0
