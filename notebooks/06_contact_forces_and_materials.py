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
# # Module 6: Generation of Contact Forces on the Occupant
#
# Part 1, slide 6-1-5: "Contact forces in the MVMA 2-D model are directly dependent on
# deformations of the interacting elements but not on deformation rates ... deformations beyond a
# user-defined yield point, or 'elastic limit,' can result in hysteretic energy loss and permanent
# deformation of the element upon unloading." A material has a static loading curve, a yield
# deflection $\delta_C$, breakdown deflections $\delta_D$, $\delta_F$, an optional force saturation
# and inertial spike, and two unloading ratios as functions of the turnaround deflection
# $\delta_{max}$ (slides 6-1-10 to 6-1-12):
#
# * the **G-ratio**, permanent deformation over maximum deflection: $\omega = G\,\delta_{max}$;
# * the **R-ratio**, "the ratio of area A [restored energy] to the sum A plus B [loading energy]".
#
# Part 2, slide 6-2-9: they "cannot in reality be independent ... Should G and R be incompatible
# for some $\delta_{max}$, then the computer model will by default accept the G-ratio and unload to
# $\omega$ on a straight-line curve, ignoring the R value." The condition (slide 6-2-10) is
# $R \le C/A_L$ with $C = (\delta_{max} - \omega) F_{max} / 2$ and $A_L$ the area under the loading
# curve.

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
from mvma2d.deck.model import Interaction, Region, Segment, SegmentPosition
from mvma2d.deck.validate import curve_value
from mvma2d.pack import pack_materials
from mvma2d.plot.printer_plot import deck_geometry
from mvma2d.widgets.explore import explore

ROOT = next(p for p in [Path.cwd(), *Path.cwd().parents] if (p / "decks").is_dir())
IN, LB = 0.0254, 4.4482216152605     # m per in, N per lb
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    example1 = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat")
for w in caught:
    print(str(w.message).split(": warning: ")[-1][:160], "...\n")
warnings.simplefilter("ignore", mvma2d.DeckWarning)

# %% [markdown]
# The tutorial's own data already break the condition at some deflections; mvma2d says so when
# it reads the deck (above).
#
# ## The instrument panel material of Figure 13-10
#
# IPMAT is the one interior material the tutorial prints: a tabular static curve IPSTAT with a
# peak of 760 lb near 0.8 in, a 250 lb plateau and a steep rise from 8 in, and the G- and R-ratio
# tables IPGR.

# %%
ip = example1.materials["IPMAT"]
g_curve, r_curve = example1.ratio_curves[ip.ratio_curve]
static = example1.curves[ip.static_curve]
x = np.linspace(0.0, 12.0, 481)
fig, axes = plt.subplots(1, 3, figsize=(12, 3.2), layout="constrained")
axes[0].plot(*np.array(static.points).T, "x-")
axes[0].set(xlabel="deflection [in]", ylabel="force [lb]", title="static loading curve IPSTAT")
axes[1].plot(x, [curve_value(g_curve, v) for v in x])
axes[1].set(xlabel="maximum deflection [in]", ylabel="G", title="G-ratio (card 405)")
axes[2].plot(x, [curve_value(r_curve, v) for v in x])
axes[2].set(xlabel="maximum deflection [in]", ylabel="R", title="R-ratio (card 406)");

# %% [markdown]
# ## Loading and unloading cycles, computed by the model's material kernels
#
# The same functions the simulation calls at every step (`mvma2d.core.materials`) can be driven
# with a prescribed deflection: load to $\delta_{max}$, then unload to zero. The table checks the
# restored energy against R, and where G and R are incompatible, shows the straight line to
# $\omega$ that replaces it.

# %%
regions = pack_materials(example1, "region")
args = (regions.materials, regions.rows["IPMAT"], regions.curves, regions.points)


def cycle(args, xmax, n=600):
    """Forces [lb] loading 0 -> xmax [in] and unloading back to 0, and the path state after loading."""
    state = np.zeros((1, cm.N_MATERIAL_STATE))
    up, down = np.linspace(0.0, xmax, n), np.linspace(xmax, 0.0, n)
    f_up = []
    for d in up:
        f_up.append(cm.material_force(*args, d * IN, state, 0) / LB)
        cm.material_update(*args, d * IN, state, 0)
    f_down = [cm.material_force(*args, d * IN, state, 0) / LB for d in down]
    return up, np.array(f_up), down, np.array(f_down), state


rows = []
fig, ax = plt.subplots(figsize=(7, 4))
for xmax in (0.6, 1.5, 2.16, 4.0):
    up, f_up, down, f_down, state = cycle(args, xmax)
    ax.plot(np.r_[up, down], np.r_[f_up, f_down], label=f"to {xmax:g} in")
    loading, restored = np.trapezoid(f_up, up), -np.trapezoid(f_down, down)
    g, r = curve_value(g_curve, xmax), curve_value(r_curve, xmax)
    limit = (1 - g) * xmax * f_up[-1] / (2 * loading)          # C / A_L, slide 6-2-10
    rows.append({"max deflection [in]": xmax, "G": g, "permanent set G x [in]": g * xmax,
                 "force back to zero at [in]": down[np.argmax(f_down <= 0.0)], "R": r,
                 "restored / loading energy": restored / loading, "limit C/A_L": limit,
                 "G and R compatible": r <= limit})
ax.set(xlabel="deflection [in]", ylabel="force [lb]", title="IPMAT: load, unload (slides 6-1-9 to 6-1-12)")
ax.legend()
display(pd.DataFrame(rows).round(3))

# %% [markdown]
# Where G and R are compatible the restored energy is R of the loading energy and the force
# returns to zero at $\omega = G\,\delta_{max}$; at 2.16 in (the deflection the deck warning
# names) the model unloads on the straight line to $\omega$ and gives back $C/A_L$ instead.
#
# ## A drop test
#
# Slide 1-32 lists "anthropomorphic dummy drops onto a hard surface" among the model's uses. We
# drop `free_fall.dat`'s relaxed dummy, given Example 1's HIP ellipse with its material HIPMATL
# (CSTAT and CGR, printed in Figure 13-7), onto a rigid floor just under the hip, at 200 in/s
# (a fall of 52 in). The floor is rigid, so all the deflection is the hip's. Friction plays no
# part in a straight drop; for plowing friction see Figure 13-22 in the validation notebook.

# %%
base = mvma2d.load_deck(ROOT / "decks" / "free_fall.dat")
base.ellipses["HIP"] = copy.deepcopy(example1.ellipses["HIP"])
base.materials["HIPMATL"] = copy.deepcopy(example1.materials["HIPMATL"])
for name in ("CSTAT", "IZERO"):
    base.curves[name] = copy.deepcopy(example1.curves[name])
base.ratio_curves["CGR"] = copy.deepcopy(example1.ratio_curves["CGR"])
centre = deck_geometry(base).ellipses[0][0]                    # HIP centre at time zero [in]
floor_z = centre[1] + base.ellipses["HIP"].semi_axis_across    # touching the hip's lowest point
base.regions["FLOOR"] = Region(material="", friction_class=1, segments=[Segment(
    name="FLOOR", edge_constant=0.0, direction_factor=-1, penetration_limit=0.528,
    motion=[SegmentPosition(0.0, centre[0] - 15.0, floor_z, centre[0] + 15.0, floor_z)])])
base.interactions = [Interaction("HIP", "FLOOR")]
base.initial.z2_rate = 200.0                                   # in/s downward, the whole linkage
base.controls.end_time, base.controls.integration_step, base.controls.output_step = 40.0, 0.1, 0.1
IMPACT = base.initial.z2_rate
print(f"equivalent drop height {IMPACT ** 2 / (2 * base.controls.gravity * 12):.1f} in")


def drop(g_ratio):
    """The drop test with HIPMATL's G-ratio set to a constant (CGR's is the constant 0.1)."""
    deck = copy.deepcopy(base)
    deck.ratio_curves["CGR"][0].polynomial = [g_ratio]
    return deck, mvma2d.simulate(deck)


deck, result = drop(0.1)
hip = result.table(4)
fig, axes = plt.subplots(1, 2, figsize=(11, 3.6), layout="constrained")
axes[0].plot(hip["time [ms]"], hip["normal force [lb]"])
axes[0].set(xlabel="time [ms]", ylabel="HIP on FLOOR normal force [lb]", title="drop test (category 4)")
axes[1].plot(hip["ellipse deflection [in]"], hip["normal force [lb]"])
axes[1].set(xlabel="HIP deflection [in]", ylabel="normal force [lb]", title="force-deflection loop");

# %% [markdown]
# The hip loads along CSTAT (the 1460 lb point at 0.05 in, the 1260 lb plateau, then the climb
# toward 12600 lb at 4.25 in), turns at about 2 in and unloads along the curve the model built
# from G and R at that deflection: concave upward, reaching zero force at the permanent set
# $\omega = G\,\delta_{max}$ = 0.2 in.
#
# ## Try it: the G-ratio
#
# `show(g_ratio)` reruns the drop with another constant G-ratio for HIPMATL. It returns the
# turnaround deflection, the permanent set $\omega$, whether G and R are compatible there, and the
# hip's rebound speed.
#
# `simulate` warns that G and R "were incompatible at a turnaround" only when an unloading really
# followed the straight line: here at G = 0.9, not at 0.1 or 0.5. (The deck check when the deck
# is read is stricter: it tests every possible turnaround, and finds CGR incompatible already at
# 0.02 in, a deflection this drop passes without turning there.)

# %%
ellipse_materials = pack_materials(base, "ellipse")
hip_args = (ellipse_materials.materials, ellipse_materials.rows["HIPMATL"], ellipse_materials.curves,
            ellipse_materials.points)


BASELINE = drop(0.1)[1].table(4)   # G = 0.1, as the deck has it


def show(g_ratio=0.1):
    """Drop test with this G-ratio: turnaround, permanent set, compatibility, rebound speed."""
    deck, result = drop(g_ratio)
    hip = result.table(4)
    d, f = hip["ellipse deflection [in]"].to_numpy(), hip["normal force [lb]"].to_numpy()
    xmax = float(d.max())
    r = curve_value(deck.ratio_curves["CGR"][1], xmax)
    f_max = cm.static_force(*hip_args, xmax * IN) / LB
    a_l = cm.loading_energy(*hip_args, xmax * IN) / (LB * IN)           # in-lb
    limit = (1.0 - g_ratio) * xmax * f_max / (2.0 * a_l)
    rebound = -float(result.table(48)["hip z velocity [in/s]"].min())
    fig, ax = plt.subplots(figsize=(6, 3.6))
    ax.plot(BASELINE["ellipse deflection [in]"], BASELINE["normal force [lb]"], color="0.6", lw=1, label="G = 0.1")
    ax.plot(d, f, label=f"G = {g_ratio:g}")
    ax.axvline(g_ratio * xmax, color="k", ls=":", label="permanent set G x")
    ax.set(xlabel="HIP deflection [in]", ylabel="normal force [lb]", title=f"G = {g_ratio:g}")
    ax.legend()
    return {"turnaround [in]": round(xmax, 3), "permanent set [in]": round(g_ratio * xmax, 3),
            "R": round(r, 3), "limit C/A_L": round(limit, 3), "compatible": bool(r <= limit),
            "rebound [in/s]": round(rebound, 1), "(rebound/impact)^2": round((rebound / IMPACT) ** 2, 2)}


display(explore(show, g_ratio=widgets.FloatSlider(value=0.1, min=0.0, max=0.95, step=0.05,
                                                  continuous_update=False, description="G-ratio")))

# %%
low, middle, high = show(0.1), show(0.5), show(0.9)
for g, out in ((0.1, low), (0.5, middle), (0.9, high)):
    print(f"G = {g}:", out)
assert low["compatible"] and middle["compatible"] and not high["compatible"]
assert abs(middle["rebound [in/s]"] - low["rebound [in/s]"]) < 0.05 * low["rebound [in/s]"]
assert high["rebound [in/s]"] < 0.7 * low["rebound [in/s]"]

# %% [markdown]
# While G and R are compatible, G moves the permanent set but the rebound hardly changes: the
# energy given back is R of the loading energy. Past the compatibility limit the model ignores R
# and unloads on the straight line to $\omega$, which restores less, and the hip bounces back
# slower. Slide 6-2-8's rule of thumb reads an overall R-ratio from the bounce; here
# (rebound/impact)² is near R at the turnaround, though the folding body makes it only a rough
# estimate.
