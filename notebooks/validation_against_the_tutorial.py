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
# # Validation against the tutorial's printed tables
#
# The tutorial prints three tables of results, extracted (uncorrected, OCR and all) to CSV in the
# reference folder (its README):
#
# | file | figure | what |
# |---|---|---|
# | `example1_vehicle_response.csv` | 13-18 | Example 1's vehicle response, every 5 ms |
# | `example1_hip_cushion_contact.csv` | 13-22 | Example 1's HIP ellipse on CUSHION LINE 1 |
# | `example2_upper_torso_belt.csv` | 13-33 | Example 2's upper torso belt |
#
# and a few numbers in the narration and figure headers (slides 13-6 and 13-8, Figure 13-17).
# This notebook sets mvma2d's results beside each, with a plot and a table of differences per
# quantity. The corrections of OCR-damaged cells, the rows compared and the tolerances are those
# of the validation tests (`tests/validation/`), imported from them where they are constants.

# %%
import re
import sys
import warnings
from pathlib import Path

import ipywidgets as widgets
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import display

import mvma2d
from mvma2d.core import layout as L
from mvma2d.core import materials as cm
from mvma2d.plot.printer_plot import printer_plot
from mvma2d.results.vehicle import crash_pulse
from mvma2d.widgets.explore import explore

ROOT = next(p for p in [Path.cwd(), *Path.cwd().parents] if (p / "decks").is_dir())
sys.path.insert(0, str(ROOT))
from tests.conftest import REFERENCE  # noqa: E402
from tests.validation import test_figure_13_18_vehicle_response as t1318  # noqa: E402
from tests.validation import test_figure_13_22_hip_cushion_contact as t1322  # noqa: E402
from tests.validation import test_figure_13_33_upper_torso_belt as t1333  # noqa: E402
from tests.validation.test_slide_13_6_crash_pulse import SLIDE_13_6  # noqa: E402

LB, IN = 4.4482216152605, 0.0254
warnings.simplefilter("ignore", mvma2d.DeckWarning)
example1 = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat")
result = mvma2d.simulate(example1)
summary = []     # one row per compared quantity, gathered section by section

# %% [markdown]
# ## Figure 13-18: vehicle response
#
# The test's corrections of five OCR-damaged cells (a misread digit each; the reference README
# lists them) are applied first; then every one of the 41 rows is compared.

# %%
printed = pd.read_csv(REFERENCE / "example1_vehicle_response.csv").set_index("time_ms")
for t, (column, damaged, corrected) in t1318.OCR_DAMAGED.items():
    assert printed.loc[t, column] == damaged
    printed.loc[t, column] = corrected
ours = result.table(1).set_index("time [ms]")
rows = []
for column, name in {**t1318.OURS, **t1318.ZERO}.items():
    diff = (ours[name].to_numpy() - printed[column].to_numpy())
    tol = t1318.TOLERANCE.get(column, 0.0)
    rows.append({"quantity": name, "largest |difference|": np.abs(diff).max(), "at [ms]": ours.index[np.abs(diff).argmax()],
                 "tolerance": tol, "within": bool(np.abs(diff).max() <= tol + 1e-12)})
table_1318 = pd.DataFrame(rows).set_index("quantity")
display(table_1318.round(4))
summary += [{"figure": "13-18", **r} for r in rows]

fig, axes = plt.subplots(1, 3, figsize=(13, 3.3), layout="constrained")
for ax, (column, name) in zip(axes, t1318.OURS.items()):
    ax.plot(printed.index, printed[column], "ko", ms=3, label="printed (corrected)")
    ax.plot(ours.index, ours[name], label="mvma2d")
    ax.set(xlabel="time [ms]", title=name)
axes[0].legend();

# %% [markdown]
# ## Slide 13-6: the pulse, and slide 13-8: the initial force balance

# %%
pulse = crash_pulse(result)
upward = -np.nansum(result.histories["contacts"][0, :, L.CO_FZ]) / LB
weight = (sum(example1.body.masses) + example1.body.neck_mass) * example1.controls.gravity * 12.0
rows = [{"quantity": f"{k} (slide 13-6)", "printed": v, "mvma2d": pulse[k], "tolerance": 0.05} for k, v in SLIDE_13_6.items()]
rows += [{"quantity": "total initial upward force [lb] (slide 13-8)", "printed": 207.1, "mvma2d": upward,
          "tolerance": 0.10 * 207.1},
         {"quantity": "occupant weight [lb] (slide 13-8)", "printed": 163.7, "mvma2d": weight, "tolerance": 0.002 * 163.7}]
for r in rows:
    r["difference"] = r["mvma2d"] - r["printed"]
    r["within"] = abs(r["difference"]) <= r["tolerance"]
display(pd.DataFrame(rows).set_index("quantity").round(3))
summary += [{"figure": "13-6, 13-8", "quantity": r["quantity"], "largest |difference|": abs(r["difference"]),
             "tolerance": r["tolerance"], "within": r["within"]} for r in rows]

# %% [markdown]
# The initial upward force is 208.5 lb against the printed 207.1 lb; the interior under the
# occupant is reconstructed (decks/example1_interior.md), so the test allows 10 %.
#
# ## Figure 13-22: the HIP on CUSHION LINE 1
#
# The test compares the rows 0-30 ms: CUSHION LINE 1 and the seat material were reconstructed from
# this very table, so 0 ms checks the reconstruction and the later rows the dynamics (sliding on
# the cushion against plowing friction, card 412). From 35 ms the knee bar, a guess, holds the legs
# and the two part (notebook 13); those rows are shown, not held to a tolerance. The 20 ms
# deflection, printed 1.10 for a smooth 1.17, is the one OCR correction.

# %%
printed = pd.read_csv(REFERENCE / "example1_hip_cushion_contact.csv", comment="#").set_index("time_ms")
for t, (column, damaged, corrected) in t1322.OCR_DAMAGED.items():
    assert printed.loc[t, column] == damaged
    printed.loc[t, column] = corrected
table = result.table(4)
ours = table[(table.ellipse == "HIP") & (table.segment == "CUSHION LINE 1")].set_index("time [ms]").reindex(printed.index)
QUANTITIES = {   # printed column(s) -> ours, tolerance on 0-30 ms (tests/validation/test_figure_13_22_...)
    "deflection [in]": (printed.defl_line_in + printed.defl_ellipse_in, ours["deflection [in]"], 0.025, "abs"),
    "normal force [lb]": (printed.normal_lb, ours["normal force [lb]"], 0.03, "rel"),
    "tangential force [lb]": (printed.tangential_lb, ours["tangential force [lb]"], 0.05, "rel"),
    "position along the line": (printed.position_s, ours["position"], 0.006, "abs"),
    "contact x, inertial [in]": (printed.contact_a_x_in, ours["contact x [in]"], 0.1, "abs"),
    "contact z, inertial [in]": (printed.contact_a_z_in, ours["contact z [in]"], 0.015, "abs"),
    "contact x on the body [in]": (printed.contact_c_x_in, ours["contact body x [in]"], 0.06, "abs"),
    "contact z on the body [in]": (printed.contact_c_z_in, ours["contact body z [in]"], 0.06, "abs"),
}
early, late = t1322.ROWS, [t for t in printed.index if 35.0 <= t <= 90.0]
rows = []
for name, (p, o, tol, kind) in QUANTITIES.items():
    skip = t1322.INCONSISTENT_FRICTION if name.startswith("tangential") else set()
    rows_early = [t for t in early if t not in skip and not (name.startswith("tangential") and t == 0.0)]
    d_early = (o[rows_early] - p[rows_early]) / (p[rows_early] if kind == "rel" else 1.0)
    d_late = (o[late] - p[late]).abs()
    rows.append({"quantity": name, "tolerance (0-30 ms)": f"{tol:g}" + (" relative" if kind == "rel" else ""),
                 "largest difference 0-30 ms": d_early.abs().max(), "within": bool(d_early.abs().max() <= tol),
                 "largest |difference| 35-90 ms, not tested": d_late.max(), "at [ms]": d_late.idxmax()})
table_1322 = pd.DataFrame(rows).set_index("quantity")
display(table_1322.round(3))
summary += [{"figure": "13-22 (0-30 ms)", "quantity": r["quantity"], "largest |difference|": r["largest difference 0-30 ms"],
             "tolerance": float(r["tolerance (0-30 ms)"].split()[0]), "within": r["within"]} for r in rows]

# %% [markdown]
# The same comparison as one number per curve: `mvma2d.compare` rates a curve against a reference
# by ISO/TS 18571's objective rating (corridor, phase, magnitude and slope scores between 0 and 1,
# weighted 0.4, 0.2, 0.2, 0.2; 1 is identical). Here the hip's normal force and deflection against
# Figure 13-22 over every printed row (5 ms apart, resampled at the standard's 10 kHz): the early
# rows agree to the tolerances above, the later ones carry the guessed knee bar.

# %%
def as_series(values, unit):
    values = values.dropna()
    series = pd.Series(values.to_numpy(dtype=float), index=pd.Index(values.index, name="time [ms]"))
    series.attrs["unit"] = unit
    return series


figure_13_22 = {name: as_series(QUANTITIES[name][0], "lb" if "force" in name else "in")
                for name in ("normal force [lb]", "deflection [in]")}
simulated = {name: as_series(QUANTITIES[name][1], "lb" if "force" in name else "in") for name in figure_13_22}
hip_rating = mvma2d.compare(figure_13_22, simulated, channels=list(figure_13_22), labels=["Figure 13-22", "mvma2d"])
display(hip_rating.table[["channel", "overall", "grade", "corridor", "phase", "magnitude", "slope",
                          "time shift [ms]", "peak difference [%]"]].round(3))
assert hip_rating.table["overall"].between(0.0, 1.0).all()

# %%
fig, axes = plt.subplots(1, 3, figsize=(13, 3.3), layout="constrained")
for ax, name in zip(axes, ("deflection [in]", "normal force [lb]", "position along the line")):
    p, o, *_ = QUANTITIES[name]
    p = p.where(printed.normal_lb > 0) if name.startswith("position") else p   # printed 0.0 once apart
    ax.plot(printed.index, p, "ko", ms=3, label="printed")
    ax.plot(printed.index, o, label="mvma2d")
    ax.axvspan(0, 30, color="0.92")
    ax.set(xlim=(0, 100), xlabel="time [ms]", title=name)
axes[0].legend();

# %% [markdown]
# After 30 ms the differences grow, as notebook 13 shows. The largest is in the friction: from
# 55 ms our tangential force changes sign (the contact point on the hip slides back along the
# cushion line) while the printed hip keeps sliding forward at $\mu N$ with $\mu$ up to 1.6.
#
# The printed friction follows card 412's plowing law $\mu = 0.25 + 0.125\,d + 0.125\,d^2$ (reference
# README fact 4), and so does ours by construction; the 25 ms row is the one no friction law
# through its neighbours reproduces (the test's "inconsistent" row):

# %%
ratio = pd.DataFrame({"printed T/N": printed.tangential_lb / printed.normal_lb,
                      "card 412 mu(printed d)": t1322.card_412_mu(printed.defl_line_in),
                      "mvma2d T/N": ours["tangential force [lb]"] / ours["normal force [lb]"]}).loc[5.0:30.0]
display(ratio.round(3))

# %% [markdown]
# ## Figure 13-33: Example 2's upper torso belt
#
# Example 2 runs belted. Three comparisons, as `tests/validation/test_figure_13_33_upper_torso_belt.py`
# makes them: the first row, which depends only on the deck (the pretension on the webbing curve
# and the strap's geometry at time zero), to the last printed digit; the webbing law fed the
# printed elongations (the four misread digits corrected, the turnaround where the printed
# absorbed energy puts it); and the simulated belt against the printed events, in bands, since
# the interior it depends on is reconstructed.

# %%
example2 = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_2.dat")
belt = pd.read_csv(REFERENCE / "example2_upper_torso_belt.csv").set_index("time_ms")
run2 = mvma2d.simulate(example2)
pages = run2.belts()
upper = pages[pages.belt == "upper torso belt"].set_index("time [ms]")
first = upper.loc[0.0]
rows = [{"quantity": "initial tension [lb]", "printed": belt.loc[0.0, "unadjusted_tension_lb"],
         "mvma2d": first["resultant force [lb]"], "tolerance": 0.001},
        {"quantity": "initial heading [deg]", "printed": belt.loc[0.0, "resultant_heading_deg"],
         "mvma2d": first["resultant heading [deg]"], "tolerance": 0.001}]
webbing = run2.model.belts.webbing
args = (webbing.materials, webbing.rows[example2.three_belt.upper_webbing], webbing.curves, webbing.points)
state, replay = np.zeros((1, cm.N_MATERIAL_STATE)), []
corrected = belt.deflection_in.copy()
for t, (_, now) in t1333.CORRECTED_DEFLECTION.items():
    corrected[t] = now
for t, d in corrected.items():
    if t == 75.0:
        cm.material_update(*args, t1333.TURNAROUND * IN, state, 0)
    cm.material_update(*args, d * IN, state, 0)
    replay.append(cm.material_force(*args, d * IN, state, 0) / LB)
belt["webbing law [lb]"] = replay
rows.append({"quantity": "absorbed energy after the turnaround [in-lb]", "printed": belt.loc[75.0, "absorbed_energy_ft_lb"],
             "mvma2d": cm.absorbed_energy(state, 0) / (LB * IN), "tolerance": 0.5})
rows.append({"quantity": "peak tension, simulated [lb]", "printed": belt.unadjusted_tension_lb.max(),
             "mvma2d": upper["resultant force [lb]"].max(), "tolerance": 60.0})
for r in rows:
    r["difference"] = r["mvma2d"] - r["printed"]
    r["within"] = abs(r["difference"]) <= r["tolerance"]
display(pd.DataFrame(rows).set_index("quantity").round(4))
summary += [{"figure": "13-33", "quantity": r["quantity"], "largest |difference|": abs(r["difference"]),
             "tolerance": r["tolerance"], "within": r["within"]} for r in rows]

# %%
fig, ax = plt.subplots(figsize=(7, 3.5))
ax.plot(belt.index, belt.unadjusted_tension_lb, "ko", ms=3, label="Figure 13-33, printed")
ax.plot(belt.index, belt["webbing law [lb]"], "x", color="tab:red", label="webbing law on the printed elongations")
ax.plot(upper.index, upper["resultant force [lb]"], label="mvma2d, simulated")
ax.set(xlim=(0, 150), xlabel="time [ms]", ylabel="upper torso belt tension [lb]")
ax.legend();

# %% [markdown]
# The simulated belt reaches the limiter at 35 ms (printed: between 35 and 40), peaks at 1584 lb
# against 1621 and goes slack at 100 ms (printed 105). It stretches less (2.2 in against 2.9):
# the reconstructed knee bar and seat hold the occupant back sooner than the original interior
# did, the difference Example 1 shows against Figure 13-22 after 30 ms.

# %% [markdown]
# The largest loading difference is the 20 ms row, whose printed deflection and tension disagree
# with the printed loading curve itself (one is probably misread); the unloading rows (80-100 ms)
# lie 50-110 lb above the model's unloading curve (notebook 09).
#
# ## Figure 13-17: the printer-plot frame
#
# The frames themselves did not survive the OCR, their headers did.

# %%
header = " ".join(line for line in printer_plot(result, [0.0])[0].splitlines() if "COORDINATE" in line or "SCALE" in line)
numbers = [float(x) for x in re.findall(r"-?\d+\.\d+", header)]
printed_header = {"x left": -6.56, "x right": 65.56, "z bottom": 5.00, "z top": -44.00, "scale": 5.547,
                  "x resolution": 0.277, "z resolution": 0.462}
rows = [{"quantity": k, "printed": v, "mvma2d": n, "difference": n - v}
        for (k, v), n in zip(printed_header.items(), numbers)]
display(pd.DataFrame(rows).set_index("quantity"))
summary += [{"figure": "13-17", "quantity": r["quantity"], "largest |difference|": abs(r["difference"]),
             "tolerance": 0.001, "within": abs(r["difference"]) <= 0.001} for r in rows]

# %% [markdown]
# ## Try it: the integration step
#
# The original run used a 1 ms step (card 101; slide 13-4). `show(integration_step)` runs Example 1
# with another step and returns the largest 0-30 ms differences from Figure 13-22 with the test's
# tolerances in mind (0.025 in, 3 %), the largest vehicle displacement difference from Figure 13-18
# and the hip's peak force.

# %%
HIP_CSV = pd.read_csv(REFERENCE / "example1_hip_cushion_contact.csv", comment="#").set_index("time_ms")
for t, (column, _printed, corrected) in t1322.OCR_DAMAGED.items():
    HIP_CSV.loc[t, column] = corrected
VEHICLE_CSV = pd.read_csv(REFERENCE / "example1_vehicle_response.csv").set_index("time_ms")


BASELINE = result.table(4).query("ellipse == 'HIP' and segment == 'CUSHION LINE 1'")   # the 1 ms step


def show(integration_step=1.0):
    """Example 1 at another integration step [ms]: its differences from Figures 13-22 and 13-18."""
    deck = mvma2d.load_deck(ROOT / "decks" / "tutorial_example_1.dat")
    deck.controls.integration_step = integration_step
    run = mvma2d.simulate(deck)
    table = run.table(4)
    hip = table[(table.ellipse == "HIP") & (table.segment == "CUSHION LINE 1")].set_index("time [ms]")
    hip = hip.reindex(HIP_CSV.index)
    rows = t1322.ROWS
    printed_d = HIP_CSV.defl_line_in + HIP_CSV.defl_ellipse_in
    fig, ax = plt.subplots(figsize=(6, 3.2))
    ax.plot(HIP_CSV.index, HIP_CSV.normal_lb, "ko", ms=3, label="Figure 13-22")
    ax.plot(BASELINE["time [ms]"], BASELINE["normal force [lb]"], color="0.6", lw=1, label="step 1 ms (the deck)")
    ax.plot(hip.index, hip["normal force [lb]"], label=f"step {integration_step:g} ms")
    ax.set(xlim=(0, 100), xlabel="time [ms]", ylabel="HIP normal force [lb]")
    ax.legend()
    vehicle = run.table(1).set_index("time [ms]")["horizontal displacement [in]"]
    return {"deflection, 0-30 ms [in]": round(float((hip.loc[rows, "deflection [in]"] - printed_d[rows]).abs().max()), 4),
            "normal force, 0-30 ms [relative]": round(float(((hip.loc[rows, "normal force [lb]"] - HIP_CSV.normal_lb[rows])
                                                             / HIP_CSV.normal_lb[rows]).abs().max()), 4),
            "vehicle displacement [in]": round(float((vehicle - VEHICLE_CSV.x_disp_in).abs().max()), 4),
            "peak normal force [lb]": round(float(hip["normal force [lb]"].max()), 1)}


display(explore(show, integration_step=widgets.SelectionSlider(
    options=[0.1, 0.25, 0.5, 1.0], value=1.0, continuous_update=False, description="step [ms]")))

# %%
given, half = show(1.0), show(0.5)
print("1 ms:  ", given)
print("0.5 ms:", half)
assert half["deflection, 0-30 ms [in]"] <= 0.025 and half["normal force, 0-30 ms [relative]"] <= 0.03
assert half["vehicle displacement [in]"] == given["vehicle displacement [in]"]

# %% [markdown]
# Halving the step moves the 0-30 ms comparison by a few thousandths, inside the tolerances; the
# vehicle motion, integrated exactly, does not change at all.
#
# ## Summary

# %%
summary = pd.DataFrame(summary)[["figure", "quantity", "largest |difference|", "tolerance", "within"]]
display(summary.round(4))
print(f"{int(summary['within'].sum())} of {len(summary)} compared quantities within their tolerances")
assert summary["within"].all()
