"""A result as an ISO-MME test (:mod:`mvma2d.io.isomme`): the channels a crash engineer exchanges,
in SI, with ISO/TS 13499 channel codes.

Channels (test object 1, the vehicle and its occupant; position from the deck, below):

* head, chest and pelvis acceleration along X, along Z and resultant, at every integration step
  (category 6): ``HEAD``, ``CHST`` and ``PELV``, fine locations ``0000``, the dummy's code in
  fine location 3. X is category 6's A-P component and Z its S-I: INFERRED to follow SAE J211
  (X anterior, Z inferior) from Example 1, where the chest pushed back by the thigh (88 ms) and
  the head stopped by the panel (107 ms) read negative A-P and the pelvis pushed up by the
  cushion (40-60 ms) negative S-I.
* femur axial force of each leg (``FEMRLE``, ``FEMRRI``, Z), at the output step (category 40):
  half the planar model's load each (its one leg stands for both, :mod:`mvma2d.post.reference`),
  compression negative as SAE J211 has it.
* each simulated belt's force (``SEBE``, the belt position in fine location 3: B3 upper
  diagonal, B4 lower diagonal, B6 lap outside; 00 otherwise), at the output step.
* the vehicle's acceleration, velocity and displacement along X (and Z when it moves
  vertically), at every step (category 1): ``VEHC``, position 0.

The filter class is 0, unfiltered: a simulation's channels are not filtered. Where card 1004's
Martin-Graham filter acts at the run's step (category 7 differs from 6), the head, chest and
pelvis channels come filtered too, class S (special filter, described in the channel's header):
it is not a CFC class. Position (DEFINED, the deck has no seat): 1 (front
left, a driver) with a steering column, 3 (front right) without. Dummy (DEFINED): H2 or H3
when the deck's titles name a Hybrid II or III, else 00.
"""

from __future__ import annotations

import datetime
import re

import numpy as np

from mvma2d.core import vehicle as cv
from mvma2d.io.isomme import NOVALUE, Channel, channel_code, write_isomme
from mvma2d.post.reference import LEG_SHARE
from mvma2d.results.accelerations import (
    body_axis_accelerations,
    filter_settings,
    filtered_body_axis_accelerations,
)
from mvma2d.results.format import title_lines

ACCELERATION, FORCE, VELOCITY, LENGTH = "m/(s*s)", "N", "m/s", "m"
SITES = {"head": "HEAD", "chest": "CHST", "pelvis": "PELV"}
BELT_PLACES = (("upper torso", "B3"), ("lower torso", "B4"), ("lap", "B6"))


def dummy_code(deck) -> str:
    titles = " ".join(title_lines(deck)).upper()
    if re.search(r"HYBRID\s*(III|3)\b", titles):
        return "H3"
    if re.search(r"HYBRID\s*(II|2)\b", titles):
        return "H2"
    return "00"


def seat_position(deck) -> str:
    return "1" if deck.controls.steering_column else "3"


def channels(result) -> list[Channel]:
    """The result's ISO-MME channels (module docstring), SI."""
    deck = result.deck
    position, dummy = seat_position(deck), dummy_code(deck)
    step = float(result.step_time[1] - result.step_time[0]) if len(result.step_time) > 1 else deck.controls.integration_step * 1e-3
    output = step * result.output_every
    start = float(result.step_time[0]) if len(result.step_time) else deck.controls.start_time * 1e-3
    out = []

    def add(location, fine, dimension, direction, name, unit, values, interval, where=position, filter_class="0",
            header=None):
        code = channel_code(test_object="1", position=where, main_location=location, fine_location_1=fine[:2],
                            fine_location_2=fine[2:4], fine_location_3=fine[4:6], physical_dimension=dimension,
                            direction=direction, filter_class=filter_class)
        out.append(Channel(code, name, unit, start, interval, np.asarray(values, dtype=float), header or {}))

    sets = [("0", "", body_axis_accelerations(result), None)]
    settings = filter_settings(result) if 7 in result.categories else None
    if settings is not None:     # card 1004's filter acts at this step: its channels too, class S
        cutoff, termination, weights, extension = settings
        described = {"Channel frequency class": NOVALUE, "Cut off frequency": f"{cutoff:g}",
                     "Comments": f"Martin-Graham filter (card 1004): cut-off {cutoff:g} Hz, termination "
                                 f"{termination:g} Hz, {2 * weights + 1} weights, {extension} end extension"}
        sets.append(("S", ", Martin-Graham filtered", filtered_body_axis_accelerations(result), described))
    for filter_class, filtered, accelerations, header in sets:
        for site, accel in accelerations.items():
            for column, direction, what in ((0, "X", "X (A-P)"), (1, "Z", "Z (S-I)"), (2, "R", "resultant")):
                add(SITES[site], f"0000{dummy}", "AC", direction, f"{site} acceleration {what}{filtered}",
                    ACCELERATION, accel[:, column], step, filter_class=filter_class, header=header)
    if 40 in result.categories:
        axial = result.table(40, units="si")["femur axial load [N]"].to_numpy()
        for side, word in (("LE", "left"), ("RI", "right")):
            add("FEMR", f"{side}00{dummy}", "FO", "Z", f"{word} femur axial force (half the planar load, "
                "compression negative)", FORCE, -LEG_SHARE * axial, output)
    if result.model.belts.active and 4 in result.categories:
        pages = result.belts(units="si")
        used = set()
        for belt, rows in pages.groupby("belt", sort=False):
            place = next((p for words, p in BELT_PLACES if words in belt), "00")
            fine2 = "00"
            while (place, fine2) in used:      # the advanced system's seven segments
                fine2 = f"{int(fine2) + 1:02d}"
            used.add((place, fine2))
            add("SEBE", f"00{fine2}{place}", "FO", "0", f"{belt} force", FORCE,
                rows["resultant force [N]"].to_numpy(), output)
    v = result.step_vehicle
    directions = [("X", cv.X, cv.VX, cv.AX)]
    if np.any(v[:, [cv.Z, cv.VZ, cv.AZ]] != 0):
        directions.append(("Z", cv.Z, cv.VZ, cv.AZ))
    for direction, x, vx, ax in directions:
        for dimension, column, unit, what in (("AC", ax, ACCELERATION, "acceleration"), ("VE", vx, VELOCITY, "velocity"),
                                              ("DS", x, LENGTH, "displacement")):
            add("VEHC", "000000", dimension, direction, f"vehicle {what} {direction}", unit, v[:, column], step,
                where="0")
    return out


def header(result) -> list[tuple[str, object]]:
    """The ``.mme`` lines: the run's titles, its date, and test object 1 (the vehicle with its
    occupant) with its impact velocity [m/s]."""
    lines = title_lines(result.deck)
    velocity = float(result.step_vehicle[0, cv.VX]) if len(result.step_vehicle) else None
    return [("Laboratory name", "mvma2d simulation"), ("Laboratory test ref. number", None),
            ("Customer name", None), ("Title", lines[0] if lines else None),
            ("Medium No./number of media", "1/1"), ("Timestamp", datetime.date.today().isoformat()),
            ("Type of the test", "simulation"), ("Subtype of the test", None), ("Regulation", None),
            ("Date of the test", datetime.date.today().isoformat()), ("Comments", " ".join(lines[1:]) or None),
            ("Number of test objects", 1), ("Name of test object 1", " ".join(lines[1:]) or None),
            ("Velocity test object 1", None if velocity is None else f"{velocity:.6g}"),
            ("Mass test object 1", None), ("Driver position object 1", seat_position(result.deck)),
            ("Impact side test object 1", None), ("Type of test object 1", None)]


def to_isomme(result, folder, test: str = "mvma2d"):
    """Write the result as the ISO-MME test ``folder/test`` (refused if it exists); returns its path."""
    return write_isomme(folder, test, header(result), channels(result))
