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
# # Module 2: The Body Linkage
#
# Slide 2-1: "The MVMA-2D crash victim is represented analytically as a 'lumped mass' dynamical
# system ... we approximate the body by a string of rigid links and ... all viscoelastic elements
# affecting angulation of body parts relative to each other act at discrete points connecting the
# links."
#
# Slides 2-2 to 2-7 give the linkage data: link lengths, centre-of-gravity positions, masses and
# moments of inertia (cards 201-204). Slides 2-9 to 2-14 define each joint's data, which slide
# 2-15 sums up: "joint stop locations, the natural or zero-torque position, three coefficients for
# computation of spring torque, the R-ratio for indicating energy absorption for joint unloading
# from the non-linear torque range, constant friction torque, and a viscous torque coefficient"
# (cards 205-212, 217). Muscle tension (slides 2-16 to 2-19) is for simulating living humans; the
# Hybrid II dummy of the examples has none (cards 227-237 left at zero, decks/README.md).
#
# We use `free_fall.dat`: Example 1's Hybrid II linkage and posture with no joint friction, no
# vehicle motion and no interior (decks/README.md).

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
from mvma2d.deck.model import BODY_NAMES, JOINT_NAMES
from mvma2d.widgets.explore import explore

ROOT = next(p for p in [Path.cwd(), *Path.cwd().parents] if (p / "decks").is_dir())
warnings.simplefilter("ignore", mvma2d.DeckWarning)
base = mvma2d.load_deck(ROOT / "decks" / "free_fall.dat")

# %% [markdown]
# ## Masses and inertias (cards 203, 204)
#
# Slide 2-3: "a single two-link leg represents the two legs combined ... the thigh and lower leg
# masses, $M_5$ and $M_6$, should be assigned double values. The arms are similarly treated."
# Masses are in lb-s²/in; with g = 386.09 in/s² they add up to the dummy's weight (163.7 lb in the
# tutorial; reference README fact 3).

# %%
G_IN = base.controls.gravity * 12.0  # in/s^2
body = base.body
table = pd.DataFrame({"mass [lb-s^2/in]": body.masses, "weight [lb]": np.array(body.masses) * G_IN,
                      "moment of inertia [lb-s^2-in]": body.moments_of_inertia},
                     index=[b.replace("_", " ") for b in BODY_NAMES])
display(table.round(4))
total = (sum(body.masses) + body.neck_mass) * G_IN
print(f"with the neck mass {body.neck_mass} lb-s^2/in: {total:.1f} lb")

# %% [markdown]
# ## Joints (cards 205-212, 217)
#
# Relative joint angles follow slide 2-9: "positive when the link nearer the head is positioned
# counterclockwise from its in-line orientation". The spring torque of slide 2-12 is
# $-k_{elastic}\,\delta - (K_1|\Delta| + K_2\Delta^2 + K_3|\Delta|^3)\,\mathrm{sgn}\,\Delta$,
# with $\delta$ the angle from the natural angle and $\Delta$ the angle beyond a stop.

# %%
rows = []
for name, joint in zip(JOINT_NAMES, base.joints):
    r = joint.resistance
    rows.append({"joint": name.replace("_", "-"), "natural [deg]": joint.natural_angle,
                 "upper stop [deg]": r.upper_stop, "lower stop [deg]": r.lower_stop,
                 "K1": r.stop_linear, "K2": r.stop_quadratic, "K3": r.stop_cubic,
                 "elastic": r.elastic, "R-ratio": r.r_ratio, "friction [in-lb]": r.friction_torque})
display(pd.DataFrame(rows).set_index("joint"))

# %% [markdown]
# The knee (slide 2-11): the upper stop is the bent-knee limit (135° here), the lower stop the
# straight leg (0°); the knee has no elastic spring (field 4 is 0) and a quadratic stop
# coefficient of 29.8 in-lb/deg². The hip's stops bracket its natural angle by 0.001°: a stiff
# "stop-only" spring that holds the thigh to the pelvis.
#
# ## A free linkage
#
# With gravity alone and nothing touching it, every part of the linkage falls with g and no joint
# moves: there is nothing to move it relative to the rest.

# %%
fall = mvma2d.simulate(base)
angles = fall.table(49)
print("largest change of any relative joint angle in 200 ms of free fall: "
      f"{(angles.iloc[:, 1:] - angles.iloc[0, 1:]).abs().to_numpy().max():.2e} deg")

# %% [markdown]
# ## A knee against its stop
#
# Now kick the lower legs: an initial angular velocity of the lower leg link (card 302, field 6)
# of -1000 deg/s bends the knee. The free linkage flexes until the knee reaches its upper stop,
# is pushed back by the stop torque, and rebounds. Slide 2-13: "The first property is the
# 'R-ratio' for the joint. This is the fraction of the energy stored in the nonlinear loading of a
# joint stop which will be conserved upon complete unloading of the stop."

# %%
def kicked(r_ratio):
    deck = copy.deepcopy(base)
    deck.initial.angular_velocities[5] = -1000.0      # lower leg, deg/s
    deck.joints[5].resistance.r_ratio = r_ratio       # knee, card 210 field 9
    deck.controls.output_step = 1.0                   # ms, for smooth curves
    return deck


def knee_histories(result):
    """Time [ms], knee angle [deg], its rate [deg/s] and the knee's joint-stop torque [in-lb]."""
    return (result.table(49)["time [ms]"].to_numpy(), result.table(49)["knee angle [deg]"].to_numpy(),
            result.table(50)["knee angular velocity [deg/s]"].to_numpy(),
            result.table(24)["knee joint-stop torque [in-lb]"].to_numpy())


kick = mvma2d.simulate(kicked(0.5))
t, angle, rate, stop = knee_histories(kick)
fig, axes = plt.subplots(1, 2, figsize=(10, 3.5), layout="constrained")
axes[0].plot(t, angle)
axes[0].axhline(base.joints[5].resistance.upper_stop, color="k", ls=":", label="upper stop")
axes[0].set(xlabel="time [ms]", ylabel="knee angle [deg]", title="knee relative angle")
axes[0].legend()
axes[1].plot(angle, stop)
axes[1].set_xlim(base.joints[5].resistance.upper_stop - 5, angle.max() + 2)
axes[1].set(xlabel="knee angle [deg]", ylabel="joint-stop torque [in-lb]",
            title="loading and unloading of the stop (slide 2-13)");

# %% [markdown]
# The stop torque loads along the stop curve and unloads along a lower curve: the loop's area is
# the energy the stop absorbed (category 27 records it).

# %% [markdown]
# ## Try it: the knee stop's R-ratio
#
# `show(r_ratio)` reruns the kick with another knee R-ratio and returns the knee's approach and
# rebound angular velocities. R = 1 gives back all the stop's stored energy; small R almost none.

# %%
BASELINE = knee_histories(kick)   # R = 0.5, as the deck has it


def show(r_ratio=0.5):
    """Kick the knee into its stop with this R-ratio; return the approach and rebound speeds [deg/s]."""
    result = mvma2d.simulate(kicked(r_ratio))
    t, angle, rate, stop = knee_histories(result)
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(BASELINE[0], BASELINE[2], color="0.6", lw=1, label="R = 0.5 (the deck)")
    ax.plot(t, rate, label=f"R = {r_ratio:g}")
    ax.set(xlabel="time [ms]", ylabel="knee angle velocity [deg/s]", title=f"knee R-ratio {r_ratio:g}")
    ax.legend()
    ax.axhline(0.0, color="k", lw=0.5)
    k = int(np.argmax(angle >= base.joints[5].resistance.upper_stop))   # the knee reaches its stop
    return {"approach [deg/s]": round(float(rate[k]), 1), "rebound [deg/s]": round(float(-rate[k:].min()), 1),
            "absorbed by the stop [in-lb]":
                round(float(result.table(27)["knee joint-stop energy [in-lb]"].iloc[-1]), 1)}


display(explore(show, r_ratio=widgets.FloatSlider(value=0.5, min=0.05, max=1.0, step=0.05,
                                                  continuous_update=False, description="R-ratio")))

# %%
soft, elastic = show(0.1), show(1.0)
print("R = 0.1:", soft)
print("R = 1.0:", elastic)
assert soft["rebound [deg/s]"] < 0.5 * elastic["rebound [deg/s]"]
assert soft["absorbed by the stop [in-lb]"] > 10 * max(elastic["absorbed by the stop [in-lb]"], 1.0)
