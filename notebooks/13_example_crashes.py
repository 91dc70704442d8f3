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
# # Module 13: Example Crash Simulations
#
# Slide 13-1: "Data decks are described and assembled in this module for the following two
# simulations: 1. a 30-mph frontal barrier crash with vehicle interior deformation and a dummy
# passenger restrained only by a knee bar; and, 2. a crash with similar occupant and vehicle
# configurations except that the occupant is restrained additionally by a torso harness."
#
# The tutorial prints only part of each deck, some cards twice with OCR disagreements; the decks
# in `decks/` fill the gaps and record every correction and reconstruction (decks/README.md,
# decks/example1_interior.md). This notebook takes Example 1 from cards to printed results; the
# validation notebook compares every printed table.

# %%
import warnings
from pathlib import Path

import ipywidgets as widgets
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import display

import mvma2d
from mvma2d.core import layout as L
from mvma2d.deck.validate import validate
from mvma2d.io.cards import echo
from mvma2d.plot import stick
from mvma2d.plot.energy import plot_energy
from mvma2d.plot.printer_plot import printer_plot
from mvma2d.results.energy import energy_account
from mvma2d.results.vehicle import crash_pulse
from mvma2d.widgets.explore import explore

ROOT = next(p for p in [Path.cwd(), *Path.cwd().parents] if (p / "decks").is_dir())
REFERENCE = ROOT / "validation" / "reference"  # the tutorial's printed tables as CSV
DECK = ROOT / "decks" / "tutorial_example_1.dat"
warnings.simplefilter("ignore", mvma2d.DeckWarning)

# %% [markdown]
# ## The deck as subsets (Figure 13-1)
#
# Slide 13-2: "a complete data set also can be viewed as a collection of subsets which may be
# dealt with individually." What Example 1 holds in each:

# %%
deck = mvma2d.load_deck(DECK)
subsets = {
    "General Controls for IN and GO (101-103)": f"{deck.controls.end_time:g} ms, step {deck.controls.integration_step:g} ms",
    "Vehicle Motion (601-604)": f"{len(deck.vehicle.horizontal.times)}-point horizontal pulse from {deck.vehicle.vx0:g} ft/s",
    "Occupant Description (201-242)": f"8 bodies, {sum(deck.body.masses) + deck.body.neck_mass:.4f} lb-s^2/in; "
                                      f"{len(deck.ellipses)} ellipses, {len([m for m in deck.materials.values() if m.family == 'ellipse'])} body materials",
    "Occupant Position (217, 301-304)": f"upper torso centre at ({deck.initial.x2}, {deck.initial.z2}) in",
    "Vehicle Interior (401-411)": f"{len(deck.regions)} regions, {sum(len(r.segments) for r in deck.regions.values())} segments",
    "Friction Characteristics (412)": f"{len(deck.friction)} class pairs",
    "Allowed Contact Interactions (106)": f"{len(deck.interactions)} pairs",
    "Belt and Airbag Restraint Systems": "none (card 700: NO BELTS)",
    "Categories to be Printed (1001, 1002)": f"{len(deck.output.categories)} categories",
    "HIC, Femur Loads, Filtering (1003, 1004)": f"femur sensor {deck.output.femur_sensor_position} in, "
                                                f"filter {deck.output.cutoff_frequency:g}/{deck.output.termination_frequency:g} Hz",
    "Printer-Plot Time Sequence (1500-1502)": f"{deck.output.plot_frames} frames every {deck.output.plot_increment:g} ms",
}
display(pd.Series(subsets, name="Example 1").to_frame())

# %% [markdown]
# The input processor "echoes" the deck with its fields between asterisks (Figure 13-15), and
# checks it: Example 1 has no errors, only the three G-R compatibility warnings of its materials
# (Module 6).

# %%
print("\n".join(echo(DECK.read_text()).splitlines()[7:16]))
issues = validate(deck)
print(f"\n{sum(i.severity == 'error' for i in issues)} errors, {sum(i.severity == 'warning' for i in issues)} warnings")

# %% [markdown]
# ## The run

# %%
result = mvma2d.simulate(deck)
fig = stick.frame_sequence(result, [0, 80, 120, 200], ncols=4, size=3.4)

# %% [markdown]
# The frames of Figure 13-17 (0, 80, 120, 200 ms) did not survive the OCR, but their headers did:
# "COORDINATE RANGES FOR PLOT ARE X= -6.56 (AT LEFT) TO 65.56 (AT RIGHT) AND Z= 5.00 (AT BOTTOM) TO
# -44.00 (AT TOP) SCALE FACTOR IS (IN) = 5.547 (IN) , X AND Z POINT RESOLUTION ERRORS EQUAL
# RESPECTIVELY 0.277 AND 0.462". mvma2d's printer plot of the same cards:

# %%
page = printer_plot(result, [0.0])[0].splitlines()
print("\n".join(line for line in page if "COORDINATE" in line or "SCALE" in line))

# %% [markdown]
# ## Against the printed numbers
#
# Slide 13-6 gives the pulse's numbers; slide 13-8 "the total initial upward force on the
# occupant ... is 207.1 lb, which does not equal the occupant weight, 163.7 lb"; Figure 13-22
# prints the HIP against CUSHION LINE 1.

# %%
pulse = crash_pulse(result)
upward = -np.nansum(result.histories["contacts"][0, :, L.CO_FZ]) / 4.4482216152605
display(pd.DataFrame({
    "tutorial": [30.0, 32.8, -33.9, 21.8, 207.1],
    "mvma2d": [pulse["impact velocity"], pulse["delta-V"], pulse["peak acceleration"], pulse["crush"], upward]},
    index=["impact velocity [mph]", "delta-V [mph]", "peak acceleration [g]", "crush [in]",
           "initial upward force [lb]"]).round(2))

printed = pd.read_csv(REFERENCE / "example1_hip_cushion_contact.csv").set_index("time_ms")


def hip_on_cushion(result):
    table = result.table(4)
    return table[(table.ellipse == "HIP") & (table.segment == "CUSHION LINE 1")].set_index("time [ms]")


ours = hip_on_cushion(result)
fig, ax = plt.subplots(figsize=(7, 3.5))
ax.plot(printed.index, printed["normal_lb"], "ko", ms=4, label="Figure 13-22, printed")
ax.plot(ours.index, ours["normal force [lb]"], label="mvma2d")
ax.set(xlim=(0, 100), xlabel="time [ms]", ylabel="HIP normal force [lb]")
ax.legend();

# %% [markdown]
# Up to 30 ms the hip follows the printed table closely (the validation notebook gives the
# numbers). From 35 ms the two part: ours stops sliding earlier and peaks at 1326 lb instead of
# 1415 lb. decks/README.md traces this to the knee bar, which holds the legs, and whose place,
# angle and material are guesses: the tutorial does not print its cards.
#
# ## Try it: where the knee bar is
#
# `show(knee_bar_shift)` moves the KNEE BAR segment forward (positive) or back along the vehicle
# x-axis and returns the hip's peak force and when it comes, with the root-mean-square difference
# from the printed forces while the hip loads (35-70 ms) and while it unloads (75-90 ms). This
# explores a reconstruction's uncertainty; it is not a fit, and the deck keeps its documented
# position.

# %%
def show(knee_bar_shift=0.0):
    """Example 1 with the knee bar moved by `knee_bar_shift` [in] along x: HIP on CUSHION LINE 1."""
    deck = mvma2d.load_deck(DECK)
    for seg in deck.regions["KNEE BAR"].segments:
        for p in seg.motion:
            p.xa += knee_bar_shift
            p.xb += knee_bar_shift
    hip = hip_on_cushion(mvma2d.simulate(deck))
    force = hip["normal force [lb]"]

    def rms(first, last):
        p = printed.loc[first:last, "normal_lb"]
        return round(float(np.sqrt(((force.reindex(p.index) - p) ** 2).mean())), 1)

    fig, ax = plt.subplots(figsize=(6, 3.2))
    ax.plot(printed.index, printed["normal_lb"], "ko", ms=4, label="Figure 13-22")
    ax.plot(ours.index, ours["normal force [lb]"], color="0.6", lw=1, label="knee bar as guessed")
    ax.plot(hip.index, force, label=f"knee bar {knee_bar_shift:+g} in")
    ax.set(xlim=(0, 100), xlabel="time [ms]", ylabel="HIP normal force [lb]")
    ax.legend()
    return {"peak [lb]": round(float(force.max()), 1), "at [ms]": float(force.idxmax()),
            "rms difference 35-70 ms [lb]": rms(35, 70), "rms difference 75-90 ms [lb]": rms(75, 90)}


display(explore(show, knee_bar_shift=widgets.FloatSlider(value=0.0, min=-2.0, max=4.0, step=0.5,
                                                         continuous_update=False, description="shift [in]")))

# %%
given, forward = show(0.0), show(2.0)
print("as reconstructed:", given)
print("2 in forward:    ", forward)
assert abs(forward["peak [lb]"] - 1415.1) < abs(given["peak [lb]"] - 1415.1)
assert forward["rms difference 35-70 ms [lb]"] < given["rms difference 35-70 ms [lb]"]

# %% [markdown]
# Moved 2 in forward, the knee bar catches the knees later, the hip slides on, and its force
# follows the printed rise to the printed peak of 1415 lb at 55 ms; but it then unloads about 5 ms
# later than printed, so the difference from 75 to 90 ms grows. The dash, the toe pan and the floor
# under the heels are guesses too, so this alone does not locate the original knee bar.
#
# ## Is the 1 ms step small enough?
#
# The tutorial runs both examples at 1 ms. Two checks say whether that resolves the crash. The
# energy account (README, "Energy, friction and the integration step") balances the relative
# kinetic energy against the work of the vehicle's inertial load, gravity and the intruding
# regions and the energy each joint and contact took; what is left over is the step's own
# error. The step check runs the deck again at half the step and compares each contact.

# %%
account = energy_account(result)
print(account.describe("in-lb", 0.1129848290276167))   # J per in-lb: the deck's units, as the figure
plot_energy(result)
plt.show()
worst, _, _ = account.worst()
assert worst < 0.01

# %%
found = mvma2d.check_step(result.deck)
print(found.report())

# %% [markdown]
# The account closes to a quarter of a percent, but the contacts do not all converge: the toe on
# the intruding dash peaks at 2931 lb at 1 ms and 4784 lb at 0.25 ms, and settles near 3720 lb
# at 0.03 ms. Module 5's default penetration limit, max(delta0, v dt), is part of the cause:
# it shrinks with the step, so which deflections count as real changes too. Quantities read from
# one contact of Example 1 at 1 ms carry that uncertainty.
#
# ## Example 2
#
# Slide 13-22: Example 2 "uses the same occupant description data subset and the occupant is
# positioned within the vehicle in an identical manner ... The primary difference ... is that ...
# the occupant in Example 2 is additionally restrained by a torso harness": two straps of
# force-limiting webbing from anchors behind the shoulder and at the buckle to the chest, each
# pretensioned to 5 lb (notebook 09 takes them apart). The harness holds the torso back, the
# knee bar and the legs take the rest:

# %%
second = mvma2d.simulate(mvma2d.load_deck(ROOT / "decks" / "tutorial_example_2.dat"))
pages = second.belts()
peaks = pages.groupby("belt", sort=False)["resultant force [lb]"].max()
measures = {}
for label, run in (("Example 1", result), ("Example 2", second)):
    t = run.table(8).set_index("measure")["value"]
    measures[label] = {"head HIC": t["head HIC"], "chest 3 ms clip [g]": t["chest 3 ms clip [g]"],
                       "head forward travel in the vehicle [in]": run.table(46)["head x [in]"].max()
                       - run.table(46)["head x [in]"].iloc[0]}
display(pd.DataFrame(measures).round(1))
print("peak belt tensions [lb]:", peaks.round(0).to_dict())
fig = stick.frame_sequence(second, [0, 40, 80, 120], ncols=4, size=3.4)
