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
# # Module 5: Contact Surfaces Attached to the Vehicle
#
# Slide 5-3: "The user defines a contact-sensing vehicle-interior profile as a set of 'regions.'
# ... The line segments comprising a region are connected end to end ... All line segments in a
# region are considered to have the same load-deflection characteristics since materials are
# prescribed for regions, not for segments."
#
# For each segment (slides 5-6 and 5-7): its endpoint coordinates, "as tabular functions of time"
# if it moves; a **direction factor** "which indicates the side of the line segment that is
# capable of producing contact forces"; and a **penetration limit** "used by the computer model to
# identify cases where a deflection is only apparent and should produce no force". Module 6
# Part 2 adds an **edge constant** that softens the segment near its ends.
#
# Example 1's interior has nine regions; the tutorial prints only the INSTRUMENT PANEL's cards
# (Figure 13-10), the other eight are reconstructions documented in `decks/example1_interior.md`.

# %%
import copy
import warnings
from pathlib import Path

import ipywidgets as widgets
import matplotlib.pyplot as plt
import numpy as np
from IPython.display import display

import mvma2d
from mvma2d.core.contact import edge_factor
from mvma2d.plot import stick
from mvma2d.widgets.explore import explore

ROOT = next(p for p in [Path.cwd(), *Path.cwd().parents] if (p / "decks").is_dir())
warnings.simplefilter("ignore", mvma2d.DeckWarning)
base = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat")
result = mvma2d.simulate(base)

# %% [markdown]
# ## The segments as the run used them (category 2)
#
# Category 2, Real Line Region Parameters: one row per segment. `material side x, z` is the unit
# normal pointing into the material at time zero (from the direction factor); a blank penetration
# limit on card 410 is replaced by Module 5's advice (below).

# %%
display(result.table(2).round(3))

# %% [markdown]
# **Direction factors** (slide 5-8): "If the inertial origin is on the side of the surface which
# should be contacted, that is, away from the 'material side,' then the direction factor is
# D. F. = +1." The vehicle origin of Example 1 (here also the inertial origin at time zero) lies
# behind the seat at floor level: behind the SEAT BACK, under the FLOOR line (z = -0.88 in) and
# behind CUSHION LINE 2, whose factors are -1, and on the contact side of every other segment.
# The figure of the next section draws each segment's material side as a short arrow.
#
# **Penetration limits** (slide 5-9): "P.L. is best set equal to its lower bound:
# P.L. = max($\delta_0$, $v_{max}^{(rel.)}\,\Delta t$)". For a 30 mph (528 in/s) crash and a 1 ms
# step that is 0.528 in, the value most of Example 1's segments carry. CUSHION LINE 1 needs more:
# the HIP starts 0.87 in deep in it (Figure 13-22), a real initial deflection $\delta_0$, and its
# limit is 0.9 in.

# %%
v_dt = base.vehicle.vx0 * 12.0 * base.controls.integration_step * 1e-3   # ft/s -> in/s, ms -> s
first = result.table(4)
hip0 = first[(first["time [ms]"] == 0) & (first.ellipse == "HIP") & (first.segment == "CUSHION LINE 1")]
delta0 = float(hip0["deflection [in]"].iloc[0])
print(f"v dt = {v_dt:.3f} in, delta0 on CUSHION LINE 1 = {delta0:.3f} in -> advice max = {max(v_dt, delta0):.3f} in; "
      f"card 410 gives {base.regions['SEAT CUSHION'].segments[0].penetration_limit} in")
assert max(v_dt, delta0) <= base.regions["SEAT CUSHION"].segments[0].penetration_limit

# %% [markdown]
# **Edge constants** (slide 6-2-5): the force is multiplied by an effectiveness factor $E(s)$, with
# $s$ the contact point's position from endpoint A (0) to B (1); "The effectiveness factor
# increases linearly from 0 to 1 from a contact point position of non-dimensional distance
# $\lambda$ beyond an endpoint to a position of distance $\lambda$ within the endpoint."

# %%
s = np.linspace(-0.3, 1.3, 641)
fig, ax = plt.subplots(figsize=(6, 3))
for lam in (0.0, 0.164, 0.5):
    ax.plot(s, [edge_factor(x, lam) for x in s], label=f"$\\lambda$ = {lam:g}")
ax.axvspan(0, 1, color="0.9")
ax.set(xlabel="contact position s (0 at A, 1 at B)", ylabel="effectiveness factor E",
       title="Figures 6-21, 6-22 (0.164: Example 1's seat)")
ax.legend();

# %% [markdown]
# ## Moving segments: intrusion
#
# Slide 13-9: "Solid lines indicate positions of line segments before frontal interior penetration
# into the occupant compartment, which begins at 40 ms. All penetration occurs between 40 and
# 80 ms". Four segments move: MID IP and LOWER IP (the instrument panel, printed), DASH and TOEPAN
# (reconstructed). Category 3 gives every segment's endpoints at every output time; the cross
# marks the vehicle origin.

# %%
moves = result.table(3).set_index("time [ms]")
sides = result.table(2).set_index("segment")
fig, ax = plt.subplots(figsize=(7, 5))
for name in sides.index:
    a0 = moves.loc[0, [f"{name} A x [in]", f"{name} A z [in]"]].to_numpy(float)
    b0 = moves.loc[0, [f"{name} B x [in]", f"{name} B z [in]"]].to_numpy(float)
    moving = sides.loc[name, "positions"] > 1
    ax.plot(*np.array([a0, b0]).T, "-", color="tab:brown" if moving else "0.5", lw=2)
    mid, normal = 0.5 * (a0 + b0), sides.loc[name, ["material side x", "material side z"]].to_numpy(float)
    ax.annotate("", xy=mid + 3 * normal, xytext=mid, arrowprops={"arrowstyle": "->", "color": "0.3"})
    ax.annotate(name, mid, fontsize=7, xytext=(4, 4), textcoords="offset points")
    if moving:
        a1 = moves.loc[80, [f"{name} A x [in]", f"{name} A z [in]"]].to_numpy(float)
        b1 = moves.loc[80, [f"{name} B x [in]", f"{name} B z [in]"]].to_numpy(float)
        ax.plot(*np.array([a1, b1]).T, "--", color="tab:brown", lw=2)
ax.plot(0, 0, "k+", ms=12)
ax.set(xlabel="x [in]", ylabel="z [in]", aspect="equal",
       title="interior at 0 ms; moving segments at 80 ms dashed; arrows: material side")
ax.invert_yaxis()

# %% [markdown]
# ## Try it: how much intrusion
#
# `show(intrusion)` scales every moving segment's displacement from its time-zero position
# (0: no intrusion, 1: Example 1) and returns the peak forces of the contacts the intrusion
# touches.

# %%
def with_intrusion(factor):
    deck = copy.deepcopy(base)
    for region in deck.regions.values():
        for seg in region.segments:
            p0 = seg.motion[0]
            for p in seg.motion[1:]:
                for end in ("xa", "za", "xb", "zb"):
                    setattr(p, end, getattr(p0, end) + factor * (getattr(p, end) - getattr(p0, end)))
    return deck


def peak(table, ellipse, region):
    rows = table[(table.ellipse == ellipse) & (table.against == region)]
    return round(float(rows["normal force [lb]"].max()), 1) if len(rows) else 0.0


def show(intrusion=1.0):
    """Example 1 with the intrusion scaled; peak forces [lb] of the contacts it changes."""
    run = mvma2d.simulate(with_intrusion(intrusion))
    fig, ax = plt.subplots(figsize=(5.5, 4))
    stick.draw_frame(ax, run, 105.0, force_scale=0.005)
    ax.set_title(f"intrusion x {intrusion:g}, 105 ms")
    table = run.table(4)
    return {"HEAD on INSTRUMENT PANEL [lb]": peak(table, "HEAD", "INSTRUMENT PANEL"),
            "TOE on DASH [lb]": peak(table, "TOE", "DASH"), "HEEL on FLOOR [lb]": peak(table, "HEEL", "FLOOR")}


display(explore(show, intrusion=widgets.FloatSlider(value=1.0, min=0.0, max=1.5, step=0.25,
                                                    continuous_update=False, description="intrusion")))

# %%
none, given, more = show(0.0), show(1.0), show(1.5)
print("no intrusion:", none)
print("Example 1:   ", given)
print("x 1.5:       ", more)
assert none["HEAD on INSTRUMENT PANEL [lb]"] == 0.0 and none["TOE on DASH [lb]"] == 0.0
assert more["HEAD on INSTRUMENT PANEL [lb]"] > given["HEAD on INSTRUMENT PANEL [lb]"] > 0.0

# %% [markdown]
# Without intrusion the head reaches only the windshield; the intruding panel meets it near
# 105 ms, and the dash pushes on the toes. The interior's lower part is reconstructed, so these
# numbers show the mechanism, not the tutorial's results (no printed table covers them).
