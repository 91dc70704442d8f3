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
# # Module 12: Model Operation and the Output Processor
#
# Slide 12-2: the original program ran as processors in turn: IN read the cards, GO "solves the
# equations of motion, and incorporates the computed results into the binary tables", OUTP read
# the output cards 1001-1600 and OUT "prints a comprehensive summary of all recorded information as
# the user specifies". Slide 12-4: the MU file "contains head, chest, and hip acceleration
# information for every integration time step". Slide 12-6: "The output processors may be re-run
# with specification of different categories for printout as many times as desired as long as the
# binary tables remain undisturbed."
#
# In mvma2d, `simulate` is IN and GO and returns a `Result` (its `histories` are the binary
# tables; `histories["mu"]` is the MU record); every category table, filter and test is computed
# from it on request, so changing the output cards needs no new simulation (`mvma2d report` does
# the same from a saved result).

# %%
import copy
import dataclasses
import warnings
from pathlib import Path

import ipywidgets as widgets
import matplotlib.pyplot as plt
import numpy as np
from IPython.display import display

import mvma2d
from mvma2d import printout
from mvma2d.post.checks import exceedances
from mvma2d.post.filters import cfc_filter, martin_graham, martin_graham_weights
from mvma2d.post.injury import hic, severity_index, three_ms
from mvma2d.widgets.explore import explore

ROOT = next(p for p in [Path.cwd(), *Path.cwd().parents] if (p / "decks").is_dir())
warnings.simplefilter("ignore", mvma2d.DeckWarning)
deck = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat")
result = mvma2d.simulate(deck)
print("MU record:", result.histories["mu"].shape, "(every integration step)")

# %% [markdown]
# ## Which categories, in which order
#
# Slide 12-5: categories 1-40 and 46-50 "may be optionally recorded on binary files under control
# of the recording switches" (cards 107-111), and the output cards 1001-1002 give the categories to
# print and their order, "entirely general except that category number zero ... must occur first
# if it occurs at all". Example 1 omits cards 107-111 (everything recorded) and lists the default
# order (slide 13-13); Example 2 switches some categories off (Figure 13-29):

# %%
example2 = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_2.dat")
print("Example 1 print order (cards 1001-1002):", printout.print_order(result))
print("Example 2, not recorded (cards 107-111):", example2.not_recorded)
print()
print(printout.category_text(result, 1)[:1200])

# %% [markdown]
# ## Digital filtering: the Martin-Graham filter
#
# Slide 12-10: "A Martin-Graham low-pass digital filter is used in the MVMA 2-D model ... Filter
# controls required from the user include cut-off frequency, termination frequency, and the number
# of filter weights. Also, the user can specify that either a polar image or a mirror image be used
# for analytical extensions of the unfiltered signal." Figure 12-6's gain, from mvma2d's weights:

# %%
dt = float(result.step_time[1] - result.step_time[0])
f = np.linspace(0.0, 0.5 / dt, 501)
fig, ax = plt.subplots(figsize=(6, 3.2))
for cutoff, termination in ((100.0, 150.0), (200.0, 300.0)):
    w = martin_graham_weights(dt, cutoff, termination, 100)
    k = np.arange(-100, 101)
    ax.plot(f, [float(np.sum(w * np.cos(2 * np.pi * x * k * dt))) for x in f], label=f"{cutoff:g} / {termination:g} Hz")
ax.set(xlabel="frequency [Hz]", ylabel="gain", title=f"Martin-Graham gain, 201 weights, {dt * 1e3:g} ms samples")
ax.legend();

# %% [markdown]
# Example 1's card 1004 asks for a 500 Hz cut-off and 560 Hz termination with 201 weights, but its
# 1 ms integration step resolves frequencies only up to 500 Hz (the Nyquist frequency): there is
# nothing above the cut-off to remove, and category 7 (filtered) equals category 6. We filter the
# head's resultant acceleration at 100/150 Hz instead, and with the SAE J211 class 60 filter that
# mvma2d adds (not in the tutorial).

# %%
assert np.allclose(result.table(7).iloc[:, 1:], result.table(6).iloc[:, 1:])
t = result.step_time
head = result.table(6, every_step=True)
a = head["head resultant acceleration [g]"].to_numpy()
axes = head[["head A-P acceleration [g]", "head S-I acceleration [g]"]].to_numpy()
mg = np.hypot(*martin_graham(axes, dt, 100.0, 150.0, 100).T)
cfc = np.hypot(*cfc_filter(axes, dt, 60).T)
fig, ax = plt.subplots(figsize=(8, 3.2))
ax.plot(t * 1e3, a, lw=1, label="unfiltered (category 6)")
ax.plot(t * 1e3, mg, label="Martin-Graham 100/150 Hz")
ax.plot(t * 1e3, cfc, label="CFC 60")
ax.set(xlim=(50, 130), xlabel="time [ms]", ylabel="head resultant [g]")
ax.legend();

# %% [markdown]
# ## Injury measures
#
# Slide 12-10: "Either filtered or unfiltered accelerations may be used in determinations of the
# Head Injury Criterion, HIC, and head and chest Severity Indices." HIC is
# $\max (t_2 - t_1)\,[\frac{1}{t_2 - t_1}\int_{t_1}^{t_2} a\,dt]^{2.5}$ over all intervals (the
# 15 ms and 36 ms windows are later rules); the Severity Index is $\int a^{2.5}\,dt$. Category 8
# prints them:

# %%
display(result.table(8).round(2))
h = hic(t, a)
chest = result.table(6, every_step=True)["chest resultant acceleration [g]"]
print(f"hic(): {h.value:.1f} from {h.t1 * 1e3:g} to {h.t2 * 1e3:g} ms; severity_index(): {severity_index(t, a):.1f}")
print(f"chest 3 ms average (Figure 12-9, item 11): {three_ms(t, chest, 'average'):.1f} g; "
      f"3 ms clip (the later rule): {three_ms(t, chest):.1f} g")

# %% [markdown]
# These head numbers are large because the unbelted occupant's head strikes the windshield and the
# intruding panel near 105 ms, regions that are reconstructions (decks/example1_interior.md); the
# tutorial prints none of Example 1's injury measures.
#
# ## Femur and tibia loads (category 40)
#
# Slide 12-9: "femur and tibia loads will be printed if the user requests Category Number 40 ...
# Associated input data read by OUTP are the position of a simulated femur load sensor and the
# upper leg mass between the sensor and the knee" (card 1003: 11.55 in, 0.025 lb-s²/in).

# %%
legs = result.table(40)
fig, ax = plt.subplots(figsize=(7, 3))
for col in ("femur axial load [lb]", "femur shear load [lb]", "tibia axial load [lb]"):
    ax.plot(legs["time [ms]"], legs[col], label=col)
ax.set(xlabel="time [ms]", ylabel="load [lb]", title="category 40")
ax.legend(fontsize=8);

# %% [markdown]
# ## Tests against threshold values
#
# Slide 12-11: any of the eighteen indicators of Figure 12-9 can be checked against a test value;
# "For each time range during which a test value is exceeded, output is produced ... the peak
# value, the time at which the peak occurs, and the time duration". Example 1 asks for none, so
# we add four tests here (cards 1100-1102) without simulating again; the test values are this
# notebook's choice, not the tutorial's.

# %%
tested = copy.deepcopy(deck)
tested.output.standard_tests = 1
for indicator, value in ((3, 80.0), (5, 1000.0), (11, 60.0), (18, 2250.0)):
    tested.output.test_values[indicator - 1] = value
again = dataclasses.replace(result, deck=tested)          # same histories, new output cards
display(again.table(42))
print("head resultant above 80 g from-to [ms]:",
      [(round(e.start * 1e3, 1), round(e.end * 1e3, 1)) for e in exceedances(t, a, 80.0)])

# %% [markdown]
# ## Try it: the filter's cut-off frequency
#
# `show(cutoff)` changes card 1004's cut-off (termination 1.5 times higher, within the 500 Hz the
# 1 ms step allows) and reruns only the output processor: it returns the filtered head peak and
# the filtered HIC of categories 7 and 9.

# %%
def show(cutoff=100.0):
    """Categories 7 and 9 with card 1004's cut-off [Hz]; no new simulation."""
    cards = copy.deepcopy(deck)
    cards.output.cutoff_frequency, cards.output.termination_frequency = cutoff, min(1.5 * cutoff, 500.0)
    out = dataclasses.replace(result, deck=cards)
    filtered = out.table(7, every_step=True)
    fig, ax = plt.subplots(figsize=(6, 3))
    ax.plot(t * 1e3, a, lw=1, label="unfiltered")
    ax.plot(t * 1e3, filtered["head resultant acceleration [g]"], label=f"filtered, {cutoff:g} Hz")
    ax.set(xlim=(50, 130), xlabel="time [ms]", ylabel="head resultant [g]")
    ax.legend()
    hic_row = out.table(9).set_index("measure").loc["head HIC"]
    return {"filtered head peak [g]": round(float(filtered["head resultant acceleration [g]"].max()), 1),
            "filtered HIC": round(float(hic_row["value"]), 1)}


display(explore(show, cutoff=widgets.FloatSlider(value=100.0, min=20.0, max=300.0, step=10.0,
                                                 continuous_update=False, description="cut-off [Hz]")))

# %%
low, high = show(30.0), show(300.0)
print("30 Hz:", low)
print("300 Hz:", high)
assert low["filtered head peak [g]"] < high["filtered head peak [g]"] <= a.max() + 1.0
assert low["filtered HIC"] < high["filtered HIC"]
