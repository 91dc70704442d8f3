"""The energy account as a figure: where the energy put in went, and the residual against its limit."""

from __future__ import annotations

import textwrap

import matplotlib.pyplot as plt
import numpy as np

from mvma2d.results.energy import RESIDUAL_LIMIT, energy_account
from mvma2d.results.format import display_system, title_lines, unit


def energy_groups(account) -> dict[str, np.ndarray]:
    """The account's elements in four groups [J]: joints, neck, shoulder and muscles, contact
    materials (normal forces), contact friction."""
    groups = {"joints": 0.0, "neck, shoulder, muscles": 0.0, "contact materials": 0.0, "contact friction": 0.0}
    for name, energy in account.elements.items():
        if name.endswith(" joint"):
            key = "joints"
        elif name.endswith(" normal"):
            key = "contact materials"
        elif name.endswith(" friction"):
            key = "contact friction"
        else:
            key = "neck, shoulder, muscles"
        groups[key] = groups[key] + energy
    return {k: np.broadcast_to(v, account.time.shape) for k, v in groups.items()}


def plot_energy(result, *, units: str | None = None, figsize=(8, 6)):
    """Two panels: the energy put in and where it is (relative kinetic energy, each group of
    elements), and the residual as a percentage of the energy put in with the warning limit
    (from when 1 % of the run's energy is in).

    Returns
    -------
    matplotlib.figure.Figure
    """
    account = energy_account(result)
    factor, label = unit("energy", display_system(result.deck, units), result.gravity)
    t = account.time * 1e3
    fig, (top, bottom) = plt.subplots(2, 1, figsize=figsize, sharex=True, height_ratios=(3, 1))
    # a fixed layout: the constrained one measured every label again, a third of the figure's time
    fig.subplots_adjust(left=0.1, right=0.97, top=0.9, bottom=0.09, hspace=0.08)
    top.plot(t, account.put_in / factor, color="black", lw=2, label="energy put in")
    net = account.relative_kinetic[0] + sum(account.sources.values())
    top.plot(t, net / factor, color="black", lw=1, ls="--", label="net work of the sources (the lines below add up to it)")
    top.plot(t, account.relative_kinetic / factor, lw=1.5, label="kinetic, relative to the vehicle")
    for name, energy in energy_groups(account).items():
        top.plot(t, energy / factor, lw=1.5, label=name)
    top.set_ylabel(f"energy [{label}]")
    top.legend(fontsize=8, loc="center right")
    top.grid(alpha=0.3)
    # as Account.worst(): not before 1 % of the run's energy is in, where a fraction says nothing
    counted = account.put_in >= 0.01 * np.nanmax(account.put_in, initial=0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        percent = np.where(counted & (account.put_in > 0), 100 * account.residual / account.put_in, np.nan)
    bottom.plot(t, percent, color="tab:red", lw=1.5)
    for sign in (1, -1):
        bottom.axhline(sign * 100 * RESIDUAL_LIMIT, color="gray", ls="--", lw=1)
    bottom.set_ylabel("residual [% put in]")
    bottom.set_xlabel("time [ms]")
    bottom.grid(alpha=0.3)
    heading = textwrap.shorten(" / ".join(title_lines(result.deck)), 95)
    fig.suptitle(f"Energy account (vehicle frame), step {result.deck.controls.integration_step:g} ms\n{heading}",
                 fontsize=10)
    return fig
