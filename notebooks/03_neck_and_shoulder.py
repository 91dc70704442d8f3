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
# # Module 3: Neck and Shoulder Models
#
# **The neck.** Slide 3-7: "angular motions of the head and neck are lumped at two articulations
# ... The two joints of the analytical model are not joined by a rigid link but rather by
# deformable viscoelastic elements, so a third degree of freedom is a mode for compression and
# elongation of the neck. Motion in this mode tends to be small even in high-G environments since
# the intervertebral discs are stiff." Slide 3-8 places the upper neck joint at a rearward offset
# $C$ and a distance $l_1$ below the head centre of mass, the lower neck joint a distance $l_2$
# from the upper torso centre of mass along its axis, and asks for the initial neck length.
# Slide 3-9: the spring and damper resisting compression and elongation "need not have the same
# values for compression and elongation", and the neck joints may have different coefficients in
# flexion and in extension.
#
# **The shoulder.** Slide 3-14: joint 9 is the rest position of the glenoid fossa, fixed on the
# upper torso; joint 7, with the humeral head, moves away from it. "Excursion of this point away
# from point 9 is resisted by linear spring and damping elements until the joint sinus circle is
# reached. Excursions exceeding the radius of this circle are resisted further by quadratic and
# cubic spring elements."
#
# To load both we use `head_jerk.dat`, the head applied force of Figure 8-6 (Module 8): a 500 lb,
# 10 ms half-sine at the base of the skull, 30° above the horizontal, on Example 1's dummy with
# nothing else touching it.

# %%
import copy
import warnings
from pathlib import Path

import ipywidgets as widgets
import matplotlib.pyplot as plt
import pandas as pd
from IPython.display import display

import mvma2d
from mvma2d.widgets.explore import explore

ROOT = next(p for p in [Path.cwd(), *Path.cwd().parents] if (p / "decks").is_dir())
warnings.simplefilter("ignore", mvma2d.DeckWarning)
base = mvma2d.load_deck(ROOT / "decks" / "head_jerk.dat")

# %% [markdown]
# ## The neck and shoulder data of the deck

# %%
b, i = base.body, base.initial
print(f"upper neck joint: C = {b.upper_neck_offset} in rearward, l1 = {b.head_cm_to_upper_neck} in below "
      f"the head centre of mass (cards 201, 202)")
print(f"lower neck joint: l2 = {b.upper_torso_cm_to_lower_neck} in from the upper torso centre of mass")
print(f"initial neck length {i.neck_length} in (card 303); neck mass {b.neck_mass} lb-s^2/in, "
      f"{b.neck_mass_upper_fraction:.0%} of it at the upper joint")
springs = pd.DataFrame([vars(base.neck_elongation), vars(base.neck_compression)],
                       index=["elongation (213)", "compression (242)"])
springs.columns = ["linear [lb/in]", "quadratic [lb/in^2]", "cubic [lb/in^3]", "damping [lb-s/in]"]
display(springs)
flex = {f"{name} {how}": vars(r) for name, joint in (("head-neck", base.joints[0]), ("neck-torso", base.joints[1]))
        for how, r in (("flexion", joint.resistance), ("extension", joint.extension))}
display(pd.DataFrame(flex).T[["stop_linear", "stop_quadratic", "elastic", "upper_stop", "lower_stop", "r_ratio"]])
s = base.shoulder
print(f"shoulder (card 214): linear {s.linear} lb/in, quadratic {s.quadratic} lb/in^2 beyond the sinus circle of "
      f"radius {s.sinus_radius} in, R-ratio {s.restitution}")

# %% [markdown]
# The Example 1 dummy has the same coefficients for neck elongation and compression, and a flexion
# and an extension set at each neck joint (cards 205, 206 and 215, 216): the flexion stops lie
# 14° below the natural angles -11° and -8°, the extension stops 10° above them, and the
# extension stops are three times stiffer.
#
# ## The head jerk

# %%
jerk = mvma2d.simulate(base)
neck, forces, angles, shoulder = jerk.table(21), jerk.table(37), jerk.table(49), jerk.table(22)
t = neck["time [ms]"]
fig, axes = plt.subplots(2, 2, figsize=(10, 6), sharex=True, layout="constrained")
axes[0, 0].plot(t, neck["neck elongation [in]"])
axes[0, 0].set(ylabel="neck elongation [in]", title="neck stretch (category 21)")
axes[0, 1].plot(t, forces["neck axial force [lb]"])
axes[0, 1].set(ylabel="neck axial force [lb]", title="neck spring and damper (category 37)")
for col, natural in (("head-neck angle [deg]", -11.0), ("neck-upper torso angle [deg]", -8.0)):
    line, = axes[1, 0].plot(t, angles[col], label=col.split(" angle")[0])
    axes[1, 0].axhline(natural, color=line.get_color(), ls=":")
axes[1, 0].set(xlabel="time [ms]", ylabel="relative angle [deg]", title="neck joints (dotted: natural angles)")
axes[1, 0].legend()
axes[1, 1].plot(t, shoulder["shoulder excursion [in]"])
axes[1, 1].axhline(base.shoulder.sinus_radius, color="k", ls=":", label="sinus radius")
axes[1, 1].set(xlabel="time [ms]", ylabel="excursion of joint 7 from 9 [in]", title="shoulder (category 22)")
axes[1, 1].legend();

# %% [markdown]
# The neck stretches by about 0.3 in while the force pulls the head forward and up (category 37's
# axial force is positive when it lengthens the neck, so the springs' pull back reads negative);
# the stretch then rings down through the neck damper. The head first extends a few degrees, then
# both neck joints flex past their flexion stops (-25° and -22°). The shoulder joint lags behind
# the torso, which the neck pulls forward, by about 0.15 in: well inside the 2 in sinus circle, so
# only the linear shoulder spring acts.
#
# ## Try it: the neck's elongation stiffness
#
# `show(stiffness_factor)` multiplies the linear and cubic elongation coefficients of card 213 by
# a factor and returns the largest neck elongation and axial force.

# %%
BASELINE = mvma2d.simulate(base).table(21)   # card 213 as the deck has it


def show(stiffness_factor=1.0):
    """Head jerk with card 213's springs scaled; return the peak neck elongation [in] and force [lb]."""
    deck = copy.deepcopy(base)
    deck.neck_elongation.linear *= stiffness_factor
    deck.neck_elongation.cubic *= stiffness_factor
    result = mvma2d.simulate(deck)
    neck, forces = result.table(21), result.table(37)
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(BASELINE["time [ms]"], BASELINE["neck elongation [in]"], color="0.6", lw=1, label="card 213 x 1")
    ax.plot(neck["time [ms]"], neck["neck elongation [in]"], label=f"card 213 x {stiffness_factor:g}")
    ax.legend()
    ax.set(xlabel="time [ms]", ylabel="neck elongation [in]", title=f"card 213 x {stiffness_factor:g}")
    return {"peak elongation [in]": round(float(neck["neck elongation [in]"].max()), 3),
            "peak axial force [lb]": round(float(forces["neck axial force [lb]"].abs().max()), 1)}


display(explore(show, stiffness_factor=widgets.FloatLogSlider(
    value=1.0, base=10, min=-1, max=1, step=0.1, continuous_update=False, description="x card 213")))

# %%
soft, given = show(0.25), show(1.0)
print("card 213 x 0.25:", soft)
print("card 213 x 1:   ", given)
assert soft["peak elongation [in]"] > 1.5 * given["peak elongation [in]"]
