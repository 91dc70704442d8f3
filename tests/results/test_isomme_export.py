"""Issue 18: a run as an ISO-MME test (Result.to_isomme, mvma2d run --isomme).

The channel codes are checked field by field against the ISO/TS 13499 code table's entries for
what mvma2d writes (copied below as facts: code, meaning); the values against the run's tables.
tests/results/test_isomme_pyisomme.py reads the same export with pyisomme.
"""

import re
import warnings

import numpy as np
import pytest

import mvma2d
from mvma2d.io.isomme import read_isomme
from tests.conftest import DECKS

#: the ISO/TS 13499 (RED B 1.6) code table entries mvma2d uses, field by field
CODE_TABLE = {
    "test object": {"1": "Vehicle 1"},
    "position": {"0": "Undefined", "1": "Front left", "3": "Front right"},
    "main location": {"HEAD": "Head", "CHST": "Chest", "PELV": "Pelvis", "FEMR": "Femur", "SEBE": "Seat Belt",
                      "VEHC": "Vehicle"},
    "fine location 1": {"00": "Not defined", "LE": "Left", "RI": "Right"},
    "fine location 2": {"00": "Not defined"},
    "fine location 3": {"00": "Not defined", "H2": "Hybrid II Mid-Sized Male Dummy",
                        "H3": "Hybrid III Mid-Sized Adult Male Dummy", "B3": "belt at upper diagonal belt",
                        "B4": "belt at lower diagonal belt", "B6": "belt at lap belt outside"},
    "physical dimension": {"AC": "Acceleration", "FO": "Force", "VE": "Velocity", "DS": "Displacement"},
    "direction": {"0": "Undefined/other", "X": "Longitudinal", "Z": "Vertical", "R": "Resultant"},
    "filter class": {"0": "Unfiltered", "S": "Special Filter"},
}
WIDTHS = (1, 1, 4, 2, 2, 2, 2, 1, 1)
UNITS = {"AC": "m/(s*s)", "FO": "N", "VE": "m/s", "DS": "m"}


def fields(code: str) -> dict:
    out, k = {}, 0
    for name, width in zip(CODE_TABLE, WIDTHS):
        out[name] = code[k:k + width]
        k += width
    return out


@pytest.fixture(scope="module", params=["tutorial_example_1.dat", "tutorial_example_2.dat"])
def exported(request, tmp_path_factory):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        result = mvma2d.simulate(mvma2d.load_deck(DECKS / request.param))
    root = result.to_isomme(tmp_path_factory.mktemp("iso"), test="EX" + request.param[-5])
    return result, root


def test_every_channel_code_follows_the_code_table(exported):
    _, root = exported
    _, channels = read_isomme(root)
    codes = [c.code for c in channels]
    assert len(set(codes)) == len(codes)
    for code in codes:
        assert re.fullmatch(r"[0-9A-Z]{16}", code), code
        for name, value in fields(code).items():
            assert value in CODE_TABLE[name], f"{code}: {name} {value!r} is not in the code table"
    for c in channels:
        assert c.unit == UNITS[fields(c.code)["physical dimension"]], c.code


def test_the_export_holds_the_body_femur_belt_and_vehicle_channels(exported):
    result, root = exported
    _, channels = read_isomme(root)
    codes = {c.code for c in channels}
    for site in ("HEAD", "CHST", "PELV"):
        for direction in "XZR":
            assert f"13{site}0000H2AC{direction}0" in codes
    assert {"13FEMRLE00H2FOZ0", "13FEMRRI00H2FOZ0", "10VEHC000000ACX0", "10VEHC000000VEX0"} <= codes
    belted = bool(result.model.belts.active)
    assert ({"13SEBE0000B6FO00", "13SEBE0000B3FO00", "13SEBE0000B4FO00"} <= codes) == belted


def test_the_channels_equal_the_run_to_print_precision(exported):
    result, root = exported
    header, channels = read_isomme(root)
    by_code = {c.code: c for c in channels}
    every = result.table(6, every_step=True, units="si")
    head = by_code["13HEAD0000H2ACR0"]
    np.testing.assert_allclose(head.values, every["head resultant acceleration [m/s^2]"], rtol=5e-9, atol=1e-9)
    np.testing.assert_allclose(head.time, result.step_time, atol=1e-12)
    chest_x = by_code["13CHST0000H2ACX0"]
    np.testing.assert_allclose(chest_x.values, every["chest A-P acceleration [m/s^2]"], rtol=5e-9, atol=1e-9)
    femur = by_code["13FEMRLE00H2FOZ0"]
    axial = result.table(40, units="si")["femur axial load [N]"]
    np.testing.assert_allclose(femur.values, -0.5 * axial, rtol=5e-9, atol=1e-9)   # compression negative
    assert femur.interval == pytest.approx(result.deck.controls.output_step * 1e-3)
    vehicle = by_code["10VEHC000000VEX0"]
    assert vehicle.values[0] == pytest.approx(30 * 0.44704, rel=1e-6)
    assert float(header["Velocity test object 1"]) == pytest.approx(30 * 0.44704, rel=1e-5)
    assert header["Title"].startswith("MVMA 2-D TUTORIAL EXAMPLE")
    if result.model.belts.active:
        pages = result.belts(units="si")
        lap = pages[pages["belt"] == "lap belt"]["resultant force [N]"]
        np.testing.assert_allclose(by_code["13SEBE0000B6FO00"].values, lap, rtol=5e-9, atol=1e-9)


def test_a_filter_that_acts_adds_the_filtered_channels_as_class_s(tmp_path):
    import copy

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        deck = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
    deck = copy.deepcopy(deck)
    deck.output.cutoff_frequency, deck.output.termination_frequency = 100.0, 150.0   # below 500 Hz: it acts
    result = mvma2d.simulate(deck)
    _, channels = read_isomme(result.to_isomme(tmp_path))
    by_code = {c.code: c for c in channels}
    filtered = by_code["13HEAD0000H2ACRS"]
    assert "Martin-Graham" in filtered.header["Comments"] and filtered.header["Cut off frequency"] == "100"
    every = result.table(7, every_step=True, units="si")
    np.testing.assert_allclose(filtered.values, every["head resultant acceleration [m/s^2]"], rtol=5e-9, atol=1e-9)
    assert "13HEAD0000H2ACR0" in by_code                    # the unfiltered channel stays
    # Example 1 as given: its 500 Hz cut-off has no effect at 1 ms, so no class S channel
    _, plain = read_isomme(mvma2d.simulate(mvma2d.load_deck(DECKS / "tutorial_example_1.dat")).to_isomme(tmp_path / "x"))
    assert not [c for c in plain if c.code.endswith("S")]
