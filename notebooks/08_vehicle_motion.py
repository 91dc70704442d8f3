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
# # Module 8: Crash Deceleration Profiles and Head Applied Forces
#
# Slide 8-1: "The crash victim's environment is made to be dynamic by specifying a vehicular
# motion ... unless the model is being used to solve a free motion problem, it is always
# necessary to prescribe a vehicular motion."
#
# Slides 8-2 and 8-3: the occupant compartment has three degrees of freedom (horizontal, vertical,
# pitch, positive counterclockwise). For each the user gives an initial position and velocity
# (card 601) and an acceleration history as a table (cards 602-604), "in g's or ... in/sec² or
# m/sec²", linear accelerations "either as relative to an inertial frame of reference or as
# relative to a rotating coordinate frame fixed to the vehicle", measured at an accelerometer at
# (a, c) in vehicle coordinates. Slide 8-4: "The user can approximate a continuous accelerometer
# trace to any desired degree of accuracy by connected straight-line segments."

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
from mvma2d.plot.histories import plot_category
from mvma2d.results.vehicle import crash_pulse
from mvma2d.widgets.explore import explore

ROOT = next(p for p in [Path.cwd(), *Path.cwd().parents] if (p / "decks").is_dir())
warnings.simplefilter("ignore", mvma2d.DeckWarning)
base = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat")
v = base.vehicle
print(f"card 601: x0 = {v.x0}, initial velocity {v.vx0} ft/s = {v.vx0 * 3600 / 5280:.1f} mph, "
      f"accelerometer at (a, c) = ({v.accelerometer_x}, {v.accelerometer_z}) in")
print(f"card 602: {len(v.horizontal.times)} points, units {'g' if v.horizontal_units == 1 else 'in/s^2'}, "
      f"frame {'inertial' if v.frame == 1 else 'vehicle'}; cards 603, 604: vertical and pitch all zero")

# %% [markdown]
# ## Example 1's pulse
#
# Slide 13-6: "defined by twenty-three time-acceleration points on cards following the 602-card.
# The crash simulated is for an impact velocity of 30 mph, a $\Delta V$ of 32.8 mph, 33.9 g's peak
# acceleration, and a stopping distance (or 'crush') of 21.8 inches." Two table values are
# corrections of the raw card figure (42 and 76 ms; decks/README.md): with them the integral
# reproduces Figure 13-18's displacements.

# %%
result = mvma2d.simulate(base)
steps = result.table(1, every_step=True)
fig, ax = plt.subplots(figsize=(8, 3.5))
ax.plot(steps["time [ms]"], steps["horizontal acceleration [g]"], label="category 1, every 1 ms step")
ax.plot(v.horizontal.times, v.horizontal.values, "o", ms=4, label="card 602 points")
ax.set(xlim=(0, 150), xlabel="time [ms]", ylabel="horizontal acceleration [g]", title="Figure 13-6")
ax.legend()
pulse = crash_pulse(result)
display(pd.DataFrame({"slide 13-6": [30.0, 32.8, -33.9, 21.8],
                      "mvma2d": [pulse[k] for k in ("impact velocity", "delta-V", "peak acceleration", "crush")]},
                     index=["impact velocity [mph]", "delta-V [mph]", "peak acceleration [g]", "crush [in]"]).round(2))

# %% [markdown]
# Category 1, Vehicle Response, integrates the table exactly (Figure 13-18 and the validation
# notebook compare it row by row). Slide 8-5's transformation between vehicle-frame and inertial
# components,
# $\ddot x^{(inertial)} = \ddot x^{(vehicle)}\cos\theta_v + \ddot z^{(vehicle)}\sin\theta_v$, reduces to
# the identity here: the pitch is zero throughout.

# %%
fig = plot_category(result, 1, columns=["horizontal displacement [in]", "horizontal velocity [mph]",
                                        "horizontal acceleration [g]"])

# %% [markdown]
# ## Try it: a harder or softer crash
#
# `show(pulse_scale)` multiplies every acceleration of card 602 by a factor (the timing stays) and
# returns slide 13-6's numbers with the chest's peak resultant acceleration (category 6). Below
# about 0.91 the vehicle would not come to rest from 30 mph and "crush" would lose its meaning.

# %%
BASELINE = mvma2d.simulate(base).table(6)   # card 602 as printed


def show(pulse_scale=1.0):
    """Example 1 with card 602 scaled: the pulse's numbers and the chest's peak acceleration."""
    deck = copy.deepcopy(base)
    deck.vehicle.horizontal.values = [a * pulse_scale for a in deck.vehicle.horizontal.values]
    run = mvma2d.simulate(deck)
    p = crash_pulse(run)
    chest = run.table(6)
    fig, ax = plt.subplots(figsize=(6, 3.2))
    ax.plot(BASELINE["time [ms]"], BASELINE["chest resultant acceleration [g]"], color="0.6", lw=1, label="pulse x 1")
    ax.plot(chest["time [ms]"], chest["chest resultant acceleration [g]"], label=f"pulse x {pulse_scale:g}")
    ax.legend()
    ax.set(xlabel="time [ms]", ylabel="chest resultant [g]", title=f"pulse x {pulse_scale:g}")
    return {"delta-V [mph]": round(p["delta-V"], 2), "peak [g]": round(p["peak acceleration"], 2),
            "crush [in]": round(p["crush"], 2),
            "chest peak [g]": round(float(chest["chest resultant acceleration [g]"].max()), 1)}


display(explore(show, pulse_scale=widgets.FloatSlider(value=1.0, min=0.95, max=1.5, step=0.05,
                                                      continuous_update=False, description="pulse x")))

# %%
given, harder = show(1.0), show(1.25)
print("Example 1: ", given)
print("pulse x 1.25:", harder)
assert abs(harder["delta-V [mph]"] - 1.25 * given["delta-V [mph]"]) < 0.01
assert harder["crush [in]"] < given["crush [in]"]
assert harder["chest peak [g]"] > given["chest peak [g]"]

# %% [markdown]
# $\Delta V$ and the peak scale with the table; the vehicle stops in a shorter distance, and the
# unbelted occupant meets the knee bar and the interior harder.
#
# ## Head applied force
#
# Slide 8-6: "The MVMA Two-Dimensional Crash Victim Simulator provides as well for a special,
# direct forcing excitation ... the direct application of a time-dependent force vector to any
# desired point on the head." Figure 8-6's example, a "500 lb., 10 msec half-sine force applied at
# the base of the skull ... 30° above the inertial horizontal axis", is `head_jerk.dat` (cards 605,
# 606); notebook 03 follows what it does to the neck. Its tables approximate
# $F_x = 500\cos(\pi/6)\sin(2\pi t/0.02)$ and $F_z = -500\sin(\pi/6)\sin(2\pi t/0.02)$ by straight
# lines through 1 ms points:

# %%
jerk = mvma2d.load_deck(ROOT / "decks" / "head_jerk.dat")
hf = jerk.head_force
t = np.linspace(0.0, 10.0, 201)
fig, ax = plt.subplots(figsize=(6, 3.2))
ax.plot(t, 500 * np.cos(np.pi / 6) * np.sin(2 * np.pi * t * 1e-3 / 0.02), "k:", label="Figure 8-6 formula")
ax.plot(t, -500 * np.sin(np.pi / 6) * np.sin(2 * np.pi * t * 1e-3 / 0.02), "k:")
ax.plot(hf.fx.times, hf.fx.values, "o-", ms=3, label="card 605 Fx")
ax.plot(hf.fz.times, hf.fz.values, "o-", ms=3, label="card 606 Fz")
ax.set(xlim=(0, 12), xlabel="time [ms]", ylabel="force [lb]",
       title=f"applied at ({hf.point_x}, {hf.point_z}) in from the head centre of gravity")
ax.legend();
