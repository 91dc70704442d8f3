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
# mvma2d simulates the **three-belt system** (card 102 field 1 = 1 or 2): a one-piece lap belt
# sliding freely through its point on the lower torso, and upper and lower torso harness straps,
# each webbing a Module 6 material, and the **advanced belt system** (field 1 = 3): seven
# segments, slip rings, friction, interbelt options and inertia reels (the last section).
#
# ## The tutorial's belt systems
#
# Slide 9-2, the three-belt system: "a) a one-piece lap belt attached to the lower torso element
# and anchored at each end to the vehicle; b) an upper torso harness strap attached to the upper
# torso element and anchored to the vehicle; c) a lower torso harness strap attached arbitrarily
# to any torso element and anchored to the vehicle." Slide 9-3: "belt deflection is defined as the
# difference between stretched belt length and the length of the taut, but unstretched, webbing",
# $\delta = \ell(t) - \ell_0$, with the initial slack $\Delta$ and an out-of-plane component
# "determined for the initial out-of-plane length", so that $\ell(t)$ is the in-plane distance
# from anchor to attachment point plus that constant:
# $\delta(t) = d(t) - d(0) - \Delta$. A negative slack is a pretension.
#
# Example 2 (slides 13-22, 13-23) adds a force-limiting torso harness to Example 1: "in order to
# effectively eliminate the lap belt, a belt material named NO STRENGTH is defined ... The torso
# belts are each pre-tensioned to 5 lb. This is done by assigning negative values for initial slack
# on Cards 701 and 702."

# %%
import copy
import warnings
from pathlib import Path

import ipywidgets as widgets
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import display

import mvma2d
from mvma2d.core import materials as cm
from mvma2d.deck.model import BODY_NAMES, Ring
from mvma2d.pack import belt_routes, pack, vehicle_at
from mvma2d.plot import stick
from mvma2d.plot.belts import plot_belts
from mvma2d.widgets.explore import explore

ROOT = next(p for p in [Path.cwd(), *Path.cwd().parents] if (p / "decks").is_dir())
REFERENCE = ROOT / "validation" / "reference"  # the tutorial's printed tables as CSV
IN, LB = 0.0254, 4.4482216152605      # m per in, N per lb
warnings.simplefilter("ignore", mvma2d.DeckWarning)
deck = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_2.dat")
belts = deck.three_belt
print(f"card 102 field 1 (belt system) = {deck.controls.belt_system}")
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
# The lap belt is NO STRENGTH webbing (a zero loading curve) with both anchors at the vehicle
# origin: it is there because the three-belt system must have one. Both harness straps attach to
# the upper torso (card 702 field 7 is 2).
#
# ## The harness at time zero
#
# Slide 9-4: "The three belt attachment points are defined relative to body joints by $\xi$-$\zeta$
# coordinates." mvma2d measures them from the link's upper joint (the lower neck joint for the
# upper torso), $\xi$ toward the feet and $\zeta$ toward the back. `belt_routes` routes each belt
# for a posture: the printed heading of the upper strap at 0 ms, -26.485°, and its 5.009 lb
# pretension come out to the last digit.

# %%
model = pack(deck)
vehicle0 = vehicle_at(model.vehicle, model.time, np.array([model.time.start]))[0]
routes = belt_routes(model.belts, model.linkage, model.q0, vehicle0)
display(pd.DataFrame({r.name: {"in-plane length [in]": r.in_plane / IN, "out-of-plane part [in]": r.out_of_plane / IN,
                               "elongation [in]": r.elongation / IN} for r in routes}).T.round(4))
belted = mvma2d.simulate(deck)
pages = belted.belts()
display(pages[pages["time [ms]"] == 0].set_index("belt").iloc[:, 1:].round(4))

# %% [markdown]
# ## Belted against unbelted: Example 2 against Example 1
#
# The two decks differ only in the belts: the same occupant, posture, interior and 30 mph pulse.

# %%
unbelted = mvma2d.simulate(mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat"))


def injury(result):
    t = result.table(8).set_index("measure")["value"]
    return {"head HIC": t["head HIC"], "head HIC15": t["head HIC15"], "chest 3 ms [g]": t["chest 3 ms clip [g]"]}


display(pd.DataFrame({"Example 1, unbelted": injury(unbelted), "Example 2, force-limited harness": injury(belted)}).round(1))
fig, axes = plt.subplots(1, 2, figsize=(11, 3.6), sharey=True)
for ax, (name, r) in zip(axes, (("head", 46), ("chest", 47))):
    for label, result in (("Example 1, unbelted", unbelted), ("Example 2, belted", belted)):
        t = result.table(r)
        col = next(c for c in t.columns if "resultant acceleration" in c)
        ax.plot(t["time [ms]"], t[col], label=label)
    ax.set(title=f"{name} resultant acceleration", xlabel="time [ms]", ylabel=col.split("[")[-1].rstrip("]"))
axes[0].legend()
stick.frame_sequence(belted, [0, 40, 80, 120], size=3.0);

# %% [markdown]
# ## Figure 13-33: the simulated upper belt beside the printed one
#
# The printed points are the reference CSV, as printed. The force limiter (SBELT1 rises to 1500 lb
# at 0.533 in, then only to 2000 lb at 9.91 in) holds the tension near 1500-1600 lb whatever the
# occupant does, so the peak tension is what the simulation must get right, and does (1584 lb
# against 1621). The elongation depends on how far the occupant travels forward, which the
# reconstructed knee bar and seat limit sooner than the original's (decks/README.md): 2.2 in
# against 2.9.

# %%
printed = pd.read_csv(REFERENCE / "example2_upper_torso_belt.csv")
display(plot_belts(belted, printed=printed, printed_label="Figure 13-33"))

# %% [markdown]
# The webbing law alone, fed the printed elongations (with the four misread digits of
# decks/README.md corrected and the turnaround at 2.893 in that the printed absorbed energy
# 3428.47 in-lb implies), reproduces the printed tensions on the loading and unloading branches:

# %%
webbing = model.belts.webbing
args = (webbing.materials, webbing.rows[belts.upper_webbing], webbing.curves, webbing.points)
state = np.zeros((1, cm.N_MATERIAL_STATE))
corrected = printed["deflection_in"].copy()
corrected[printed.time_ms.isin([0.0, 30.0, 50.0, 80.0, 130.0])] = [0.00178, 0.467, 0.954, 2.847, 0.887]
replay = []
for t, d in zip(printed.time_ms, corrected):
    if t == 75.0:
        cm.material_update(*args, 2.89328 * IN, state, 0)
    cm.material_update(*args, d * IN, state, 0)
    replay.append(cm.material_force(*args, d * IN, state, 0) / LB)
printed["webbing law [lb]"] = replay
fig, ax = plt.subplots(figsize=(7, 4))
points = np.array(deck.curves[deck.materials[belts.upper_webbing].static_curve].points)
ax.plot(*points.T, "-", color="0.6", label="SBELT1 loading curve")
ax.plot(corrected, printed["unadjusted_tension_lb"], "ko", ms=4, label="Figure 13-33")
ax.plot(corrected, printed["webbing law [lb]"], "r.-", label="webbing law on the printed elongations")
ax.set(xlim=(0, 3.2), ylim=(0, 1800), xlabel="elongation [in]", ylabel="tension [lb]")
ax.legend(fontsize=8)
print(f"absorbed energy after the turnaround: {cm.absorbed_energy(state, 0) / (LB * IN):.2f} in-lb "
      f"(printed at 75 ms: {printed.absorbed_energy_ft_lb[15]:.2f}, labelled FT-LBS)")

# %% [markdown]
# ## Try it: the force limiter
#
# `limiter(level)` moves SBELT1's plateau (1500 lb at 0.533 in to 2000 lb at 9.91 in) to start at
# `level` instead, keeping its 500 lb rise, runs Example 2 again, and returns the peak belt
# tension, the largest elongation, the chest and head responses. A lower limiter lets the chest
# travel further and lowers its acceleration, until the webbing runs out of stroke: past 9.91 in
# SBELT1 stiffens (5300 lb at 11.28 in), and at 600 lb the belt bottoms out near 90 ms with a
# late spike of chest acceleration (51 g over 3 ms, against 34.5 g at 1500 lb). A stiff limiter
# (2500 lb) stops the chest in half the stroke, at 43 g.

# %%
def limiter(level=1500.0):
    """Example 2 with the upper harness's limiter at ``level`` [lb]: its responses."""
    d = copy.deepcopy(deck)
    curve = d.curves[d.materials[belts.upper_webbing].static_curve]
    first = level / (1500.0 / 0.533)                            # keep SBELT1's first slope
    curve.points[1] = [first, level]
    curve.points[2] = [9.91, level + 500.0]
    d.three_belt.upper_slack = -5.0 / (1500.0 / 0.533)          # the 5 lb pretension
    r = mvma2d.simulate(d)
    up = r.belts().query("belt == 'upper torso belt'")
    out = {"limiter [lb]": level, "peak tension [lb]": round(float(up["resultant force [lb]"].max()), 1),
           "largest elongation [in]": round(float(up["deflection [in]"].max()), 3),
           **{k: round(float(v), 1) for k, v in injury(r).items()}}
    fig, ax = plt.subplots(figsize=(6, 3))
    t = r.table(47)
    col = next(c for c in t.columns if "resultant acceleration" in c)
    ax.plot(t["time [ms]"], t[col], label=f"limiter {level:.0f} lb")
    t1 = belted.table(47)
    ax.plot(t1["time [ms]"], t1[col], "--", color="0.5", label="Example 2 as printed (1500 lb)")
    ax.set(title="chest resultant acceleration", xlabel="time [ms]", ylabel=col.split("[")[-1].rstrip("]"))
    ax.legend()
    plt.show()
    return out


display(explore(limiter, level=widgets.FloatSlider(value=1500.0, min=600.0, max=3000.0, step=100.0,
                                                   continuous_update=False, description="limiter [lb]")))

# %%
sweep = pd.DataFrame([limiter(level) for level in (900.0, 1500.0, 2500.0)]).set_index("limiter [lb]")
display(sweep)
assert sweep["peak tension [lb]"].is_monotonic_increasing
assert sweep["largest elongation [in]"].is_monotonic_decreasing
assert abs(sweep.loc[1500.0, "peak tension [lb]"] - 1584.1) < 1.0      # Example 2 itself

# %% [markdown]
# ## The advanced belt system: a three-point belt through a D-ring
#
# Slide 9-6: "seven belt segments which may be independent or, at option, may be paired ... by
# use of various free slipping and friction elections", two slip rings and inertia reels.
# `decks/advanced_belt_example.dat` is Example 2 with one piece of the same webbing from an inertia
# reel (A3, locking above 0.7 g) up through a D-ring fixed at A1, across the chest, through the
# buckle's tongue (R2 at A2) and over the lap to A4: ring type 2 everywhere, free slipping. The
# tutorial prints no advanced-system example; this deck is a demonstration, its reel, lap point
# and outboard anchor placed by hand.
#
# `d_ring(friction)` makes the D-ring a friction ring (ring type 3, slide 9-11: "coefficients of
# friction for belts slipping through rings") with that coefficient: the webbing then slips
# through it only while the shoulder belt B1 pulls harder than the reel side B7 by more than
# mu times the ring's normal force, so B1 carries more than B7, and the reel side less.
# Measured: the shoulder belt stays on the 1500 lb limiter (peak 1539 lb) at every friction, while
# the reel side falls from 1539 lb (free slip) to 1108 lb at mu = 0.2 and 769 lb at 0.4, and the
# D-ring's load (the resultant of both sides) from 2500 to 1924 lb. With one webbing curve given
# in deflection for the whole 100 in piece the belt is stiff: its tension rings in the first 40 ms.

# %%
three_point = mvma2d.load_deck(ROOT / "decks" / "advanced_belt_example.dat")


FRICTIONLESS = mvma2d.simulate(three_point).belts().query("belt == 'B1 upper torso belt'")


def d_ring(friction=0.0):
    """The three-point belt with D-ring friction ``friction``: peak tensions either side [lb]."""
    d = copy.deepcopy(three_point)
    if friction > 0.0:
        d.advanced_belt.ring_types[0] = 3
        d.advanced_belt.rings = [Ring(number=1, friction=friction)]
    r = mvma2d.simulate(d)
    pages = r.belts()
    shoulder = pages.query("belt == 'B1 upper torso belt'")
    reel = pages.query("belt == 'B7 upper anchor belt'")
    out = {"friction": round(friction, 3), "peak B1 shoulder [lb]": round(float(shoulder["resultant force [lb]"].max()), 1),
           "peak B7 reel side [lb]": round(float(reel["resultant force [lb]"].max()), 1),
           "peak D-ring load [lb]": round(float(shoulder["ring equilibrium tension [lb]"].max()), 1),
           **{k: round(float(v), 1) for k, v in injury(r).items()}}
    fig, ax = plt.subplots(figsize=(6, 3))
    ax.plot(FRICTIONLESS["time [ms]"], FRICTIONLESS["resultant force [lb]"], color="0.6", lw=1,
            label="B1, frictionless ring")
    ax.plot(shoulder["time [ms]"], shoulder["resultant force [lb]"], label="B1 shoulder belt")
    ax.plot(reel["time [ms]"], reel["resultant force [lb]"], "--", label="B7 to the reel")
    ax.set(title=f"D-ring friction {friction:.2f}", xlabel="time [ms]", ylabel="tension [lb]")
    ax.legend()
    plt.show()
    return out


display(explore(d_ring, friction=widgets.FloatSlider(value=0.0, min=0.0, max=0.6, step=0.05,
                                                     continuous_update=False,
                                                     description="D-ring mu")))

# %%
rings = pd.DataFrame([d_ring(mu) for mu in (0.0, 0.2, 0.4)]).set_index("friction")
display(rings)
assert rings.loc[0.0, "peak B1 shoulder [lb]"] == rings.loc[0.0, "peak B7 reel side [lb]"]   # one piece
assert (rings["peak B7 reel side [lb]"] <= rings["peak B1 shoulder [lb]"]).all()
