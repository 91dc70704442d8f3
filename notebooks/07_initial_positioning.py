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
# # Module 7: initial positioning of the occupant
#
# Fourteen coordinates place the occupant at time zero (slide 7-13): nine link angles and the
# upper torso centre of gravity X2, Z2 in the vehicle frame, the shoulder joint coordinates in
# the upper torso frame, and the neck length. The tutorial asks the user to place the occupant
# "so that the occupant will be seated at rest in a condition approximating force and moment
# equilibrium at crash onset", and names the measure of success (slide 7-8): "the nearness to
# zero of the values calculated by the model at time zero for body link angular accelerations
# and upper-torso and hip resultant linear accelerations".
#
# This notebook follows the procedure of slides 7-10 to 7-12 with `mvma2d.positioning`, then
# lets the model itself find the nearest posture of equilibrium.

# %%
import warnings
from pathlib import Path

import ipywidgets as w
import matplotlib.pyplot as plt

import mvma2d
from mvma2d.positioning import (
    normal_share,
    residuals,
    series_deflection,
    solve_equilibrium,
    weights_to_balance,
)
from mvma2d.widgets.explore import explore

warnings.simplefilter("ignore", mvma2d.DeckWarning)
ROOT = next(p for p in [Path.cwd(), *Path.cwd().parents] if (p / "decks").is_dir())
deck = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat")

# %% [markdown]
# ## Slides 7-11 and 7-12: how deep must the hip sit in the cushion?
#
# "If the torso weight is 77 lb and the upper legs weight is 37 lb, the force to be balanced in
# the z-direction is 95.5 lb. The force normal to a seat cushion line at an angle of 16° from the
# horizontal should be 95.5 times the cosine of 16°, or 91.8 lb." The hip circle and the cushion
# are two materials in series: each deflects until it carries the force.

# %%
force = normal_share(95.5, 16.0)
cushion = [0.0, 88.45, -33.0, 9.36]          # F = 88.45 d - 33 d^2 + 9.36 d^3 (slide 7-12, equation 1)


def cushion_force(d):
    return sum(c * d**k for k, c in enumerate(cushion))


hip_circle = [(0.0, 0.0), (0.5, 10.0), (1.0, 1000.0)]   # 10 lb at .5 in, then 990 lb per .5 in (equation 3)
split = series_deflection(round(force, 1), cushion_force, hip_circle)
print(f"normal force {force:.2f} lb; cushion {split.components[0]:.4f} in + hip circle "
      f"{split.components[1]:.4f} in = {split.total:.4f} in")
print("slide 7-12 prints 1.533 + .541 = 2.074: the exact roots truncated to three decimals")

# %% [markdown]
# Example 1's own weights, from its link masses (the torso is links 2-4, as the slide's 77 lb):

# %%
weights = weights_to_balance(deck)
print(f"seat share {weights.seat:.1f} lb, floor share {weights.floor:.1f} lb")

# %% [markdown]
# ## Slide 7-8: how far from equilibrium is Example 1 at time zero?
#
# The tutorial admits its example is only approximately balanced: "the resulting total initial
# upward force on the occupant ... is 207.1 lb, which does not equal the occupant weight, 163.7
# lb". `residuals` evaluates the model's own equations at time zero with the vehicle at rest.

# %%
before = residuals(deck)
print(before.summary())
before.table().head(14)

# %% [markdown]
# One fact of the model shows here: the neck spring's unstretched length *is* the initial neck
# length, so at time zero the neck carries no axial force and the head (with the upper neck
# mass) falls along it, whatever the posture. Its weight is `head_on_neck`; the seat, floor and
# seat back can carry only the rest, `supported_weight`.

# %%
print(f"head on the unloaded neck {before.head_on_neck:.1f} lb; the contacts can carry "
      f"{before.supported_weight:.1f} lb of {before.weight:.1f} lb")

# %% [markdown]
# ## Try it: lift the occupant
#
# The slider moves Z2 (the upper torso centre of gravity; z is down, so a smaller value is
# higher). The callback is a plain function: the cell after the slider calls it directly.

# %%
def upward_force_at(z2=deck.initial.z2):
    """Total upward contact force at time zero [lb] with the upper torso at Z2 = z2 [in]."""
    moved = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat")
    moved.initial.z2 = z2
    r = residuals(moved)
    print(r.summary())
    return r.upward_force


explore(lambda z2: {"upward contact force [lb]": round(upward_force_at(z2), 1)},
        z2=w.FloatSlider(value=deck.initial.z2, min=-23.0, max=-20.0, step=0.05))

# %%
lifted = upward_force_at(deck.initial.z2 - 0.4)
assert lifted < before.upward_force          # 0.4 in higher, the cushion pushes less
print(f"{before.upward_force:.1f} lb -> {lifted:.1f} lb")

# %% [markdown]
# ## The pre-processor the tutorial did not have
#
# `solve_equilibrium` moves the coordinates you free (by default X2, Z2, the torso and leg angles,
# the arms and the shoulder coordinates) to the nearest posture whose time-zero accelerations are
# smallest: a short settling run under kinetic damping, then a least-squares search.

# %%
found = solve_equilibrium(deck, settle_time=0.3)
print("before:", found.before.summary())
print("after: ", found.after.summary())
{name: f"{a:g} -> {b:.2f}" for name, (a, b) in found.changes.items()}

# %%
from mvma2d.plot.printer_plot import deck_geometry  # noqa: E402
from mvma2d.plot.stick import draw_posture  # noqa: E402

fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharex=True, sharey=True)
for ax, d, title in ((axes[0], deck, "Example 1 as printed"), (axes[1], found.deck, "after solve_equilibrium")):
    draw_posture(ax, deck_geometry(d), title=title)
fig.tight_layout()
