"""The command line: run, check, echo, convert; and the safety of the results folder."""

import re

import pandas as pd
import pytest

from mvma2d.cli import INTERRUPTED, main
from mvma2d.output_folder import MANIFEST
from tests.conftest import DECKS

EXAMPLE_1 = str(DECKS / "tutorial_example_1.dat")


def test_run_writes_tables_figures_summary_and_result(tmp_path, capsys):
    out = tmp_path / "ex1"
    assert main(["run", EXAMPLE_1, "--out", str(out)]) == 0
    said = capsys.readouterr().out
    assert f"to {out}/" in said and "MVMA 2-D TUTORIAL EXAMPLE #1" in said
    names = sorted(p.name for p in out.iterdir())
    for name in (MANIFEST, "01_vehicle_response.csv", "10_body_link_angles.csv", "datapackage.json",
                 "46_head_center_of_gravity_motion.csv", "summary.txt", "result.npz", "injury.png",
                 "contact_forces.png", "leg_loads.png", "vehicle_motion.png", "stick_figures.png",
                 "energy_account.png"):
        assert name in names
    assert sum(n.endswith(".csv") for n in names) > 20
    table = pd.read_csv(out / "01_vehicle_response.csv")
    assert len(table) == 41
    for sheet in ("injury.png", "contact_forces.png", "leg_loads.png", "vehicle_motion.png"):
        assert (out / sheet).stat().st_size > 10_000


def test_the_sheet_names_the_folder_check_knows_are_the_sheets_drawn():
    from mvma2d.cli import SHEET_NAMES
    from mvma2d.plot.sheets import SHEETS

    assert SHEET_NAMES == tuple(name for name, _, _ in SHEETS)


def test_run_again_replaces_its_own_files(tmp_path):
    out = tmp_path / "ex1"
    assert main(["run", EXAMPLE_1, "--out", str(out)]) == 0
    assert main(["run", EXAMPLE_1, "--out", str(out)]) == 0


def test_run_refuses_a_folder_with_other_files(tmp_path, capsys):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "notes.txt").write_text("keep me")
    assert main(["run", EXAMPLE_1, "--out", str(out)]) == 1
    assert "did not write (notes.txt)" in capsys.readouterr().err
    assert sorted(p.name for p in out.iterdir()) == ["notes.txt"]
    assert main(["run", EXAMPLE_1, "--out", str(out), "--force"]) == 0
    assert (out / "notes.txt").read_text() == "keep me"
    assert main(["run", EXAMPLE_1, "--out", str(out)]) == 1  # still foreign without --force


def test_run_on_a_broken_deck_reports_and_writes_nothing(tmp_path, capsys):
    bad = tmp_path / "bad.dat"
    bad.write_text((DECKS / "tutorial_example_1.dat").read_text().replace(".0254   .0951", "-.0254  .0951"))
    out = tmp_path / "out"
    assert main(["run", str(bad), "--out", str(out)]) == 1
    err = capsys.readouterr().err
    assert "card 203, field 1" in err and "masses must be positive" in err
    assert not out.exists()


def test_check_lists_errors_and_warnings(capsys):
    assert main(["check", EXAMPLE_1]) == 0
    said = capsys.readouterr().out
    assert "0 errors" in said and "warning: material 'CHESTMATL'" in said


def test_echo_prints_every_card(capsys):
    assert main(["echo", EXAMPLE_1]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert any(" 602 *23." in line for line in lines)
    assert any(" 1600 *" in line for line in lines)


def test_convert_both_ways_and_never_overwrites(tmp_path, capsys):
    toml = tmp_path / "ex1.toml"
    back = tmp_path / "ex1.dat"
    assert main(["convert", EXAMPLE_1, str(toml)]) == 0
    assert main(["convert", str(toml), str(back)]) == 0
    assert main(["convert", str(toml), str(back)]) == 1
    assert "exists" in capsys.readouterr().err
    assert main(["convert", str(toml), str(back), "--force"]) == 0
    assert main(["echo", str(toml)]) == 0


def test_convert_into_a_missing_folder_is_a_message(tmp_path, capsys):
    assert main(["convert", EXAMPLE_1, str(tmp_path / "no" / "ex1.toml")]) == 1
    assert "cannot write the deck: No such file or directory" in capsys.readouterr().err


def test_an_interrupted_convert_leaves_the_users_earlier_file(tmp_path, monkeypatch):
    """save_deck writes beside the file and renames: a kill mid-write cannot truncate the user's deck."""
    import mvma2d.io.decks as decks

    target = tmp_path / "mine.toml"
    target.write_text("# my deck, edited by hand\n")

    def dies(src, dst):
        raise KeyboardInterrupt

    monkeypatch.setattr(decks.os, "replace", dies)
    assert main(["convert", EXAMPLE_1, str(target), "--force"]) == INTERRUPTED
    assert target.read_text() == "# my deck, edited by hand\n"
    assert [p.name for p in tmp_path.iterdir()] == ["mine.toml"]


def test_missing_file_is_a_message_not_a_traceback(tmp_path, capsys):
    assert main(["check", str(tmp_path / "nope.dat")]) == 1
    assert "cannot read the deck" in capsys.readouterr().err
    assert main(["run", str(tmp_path / "nope.dat")]) == 1


@pytest.mark.parametrize("argv", [[], ["frobnicate"]])
def test_usage_errors(argv):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2


OUTPUT_DECK = """\
                                                                            1000
1, 6, 8                                                                     1001
0.      0.      0.      11.55   .025                                        1003
40.     300.    400.    0.      .85     41.     5.      5.                  1004
                                                                            1600
"""


def test_report_redoes_the_output_step_with_other_output_cards(tmp_path, capsys, monkeypatch):
    """mvma2d report: a saved result and new cards 1001-1600 give new tables, without simulating."""
    import mvma2d

    run = tmp_path / "ex1"
    assert main(["run", EXAMPLE_1, "--out", str(run)]) == 0
    deck = tmp_path / "filter.dat"
    deck.write_text(OUTPUT_DECK)

    def no_simulation(*args, **kwargs):
        raise AssertionError("report must not simulate")

    monkeypatch.setattr(mvma2d, "simulate", no_simulation)
    out = tmp_path / "report"
    assert main(["report", str(run / "result.npz"), "--output-deck", str(deck), "--out", str(out), "--gif"]) == 0
    from PIL import Image

    with Image.open(out / "animation.gif") as gif:
        assert gif.n_frames == 41                      # one per 5 ms output step, 0-200 ms
    printed = (out / "printout.txt").read_text()
    # the new card 1001 asks for 1, 6 and 8: the printout holds those, in that order
    assert [line.split(":")[0] for line in printed.splitlines() if line.startswith("CATEGORY ")] == [
        "CATEGORY 1", "CATEGORY 6", "CATEGORY 8"]
    assert "femur load (category 40" in (out / "summary.txt").read_text()
    unfiltered = pd.read_csv(out / "08_unfiltered_severity_indices.csv").set_index("measure")
    filtered = pd.read_csv(out / "09_filtered_severity_indices.csv").set_index("measure")
    # card 1004 now filters at 300 / 400 Hz, below the 500 Hz the 1 ms record resolves: HIC drops a little
    assert filtered.loc["head HIC", "value"] < unfiltered.loc["head HIC", "value"]
    before = pd.read_csv(run / "08_unfiltered_severity_indices.csv").set_index("measure")
    assert unfiltered.loc["head HIC", "value"] == pytest.approx(before.loc["head HIC", "value"], rel=1e-12)


def test_report_refuses_input_cards_and_names_bad_fields(tmp_path, capsys):
    run = tmp_path / "ex1"
    assert main(["run", EXAMPLE_1, "--out", str(run)]) == 0
    bad = tmp_path / "bad.dat"
    bad.write_text(OUTPUT_DECK.replace("1, 6, 8 ", "1 6 8   "))
    assert main(["report", str(run / "result.npz"), "--output-deck", str(bad), "--out", str(tmp_path / "r")]) == 1
    err = capsys.readouterr().err
    assert "card 1001, field 1" in err and "nothing was written" in err
    assert not (tmp_path / "r").exists()
    full = tmp_path / "full.dat"
    full.write_text(open(EXAMPLE_1).read())
    assert main(["report", str(run / "result.npz"), "--output-deck", str(full), "--out", str(tmp_path / "r")]) == 1
    assert "holds cards 1000-1600 only" in capsys.readouterr().err


def test_run_that_stops_at_its_first_step_writes_what_it_can(tmp_path, capsys):
    """Nothing recorded (the occupant runs away at 0 ms): the deck's tables (categories 0 and 2),
    the printout with the reasons, the initial posture's printer plot, an empty energy account,
    the summary and the result; no figure of a run that has no rows, no traceback."""
    import mvma2d

    deck = mvma2d.load_deck(EXAMPLE_1)
    deck.initial.angular_velocities[0] = 1.0e7      # deg/s: beyond the runaway limit at once
    path = tmp_path / "runaway.toml"
    mvma2d.save_deck(deck, path)
    out = tmp_path / "out"
    assert main(["run", str(path), "--out", str(out)]) == 1
    said = capsys.readouterr()
    assert "Traceback" not in said.err and "the solution has run away; at t = 0 ms" in said.err
    written = sorted(p.name for p in out.iterdir() if not p.name.startswith("."))
    assert written == sorted(["00_formatted_printout_of_input_quantities.csv", "02_real_line_region_parameters.csv",
                              "45_printer_plots.txt", "datapackage.json", "energy_account.csv", "printout.txt", "result.npz",
                              "summary.txt"])
    assert "the run recorded nothing" in (out / "printout.txt").read_text()


def test_run_without_figures_and_only_some_categories_writes_just_those(tmp_path, capsys):
    out = tmp_path / "few"
    assert main(["run", EXAMPLE_1, "--out", str(out), "--no-figures", "--only", "1,4,8-9"]) == 0
    written = sorted(p.name for p in out.iterdir() if not p.name.startswith("."))
    assert written == sorted(["01_vehicle_response.csv", "04_contact_forces_including_occupant_vehicle_occupant.csv",
                              "08_unfiltered_severity_indices.csv", "09_filtered_severity_indices.csv",
                              "datapackage.json", "energy_account.csv", "printout.txt", "result.npz", "summary.txt"])
    printed = (out / "printout.txt").read_text()
    assert "CATEGORY 4:" in printed and "CATEGORY 10:" not in printed


def test_only_names_the_categories_it_cannot_read(capsys):
    with pytest.raises(SystemExit):
        main(["run", EXAMPLE_1, "--only", "1,x"])
    assert "'x' is not a category number or range" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["run", EXAMPLE_1, "--only", "60"])
    assert "the categories are 0 to 50" in capsys.readouterr().err


def test_the_summary_gives_units_references_the_leg_share_and_the_idle_filter(tmp_path, capsys):
    assert main(["run", EXAMPLE_1, "--out", str(tmp_path / "s"), "--no-figures"]) == 0
    said = capsys.readouterr().out
    assert "HIC15 2182 (103-112 ms; reference 700)" in said
    assert "chest 3 ms clip 73.5 g (reference 60 g)" in said
    femur = next(line for line in said.splitlines() if line.startswith("femur load"))
    both, per_leg = (float(v) for v in re.findall(r"(?:compression|per leg) (\d+) lb", femur))
    assert per_leg == pytest.approx(both / 2, abs=0.5) and "reference 2248 lb per femur" in femur
    assert "500 Hz is at or above the 500 Hz Nyquist frequency of the 1 ms step" in said
    assert "reference values: FMVSS No. 208" in said
    assert "categories with tables: 0-17, 21-32, 37-40, 46-50" in said
    assert "impact velocity 30.0 mph" in said


def test_run_writes_the_iso_mme_test_zipped_when_asked(tmp_path):
    import zipfile

    from mvma2d.io.isomme import read_isomme

    out = tmp_path / "iso"
    assert main(["run", EXAMPLE_1, "--out", str(out), "--no-figures", "--isomme"]) == 0
    with zipfile.ZipFile(out / "isomme.zip") as archive:
        names = archive.namelist()
        archive.extractall(tmp_path / "unzipped")
    assert "tutorial_example_1/tutorial_example_1.mme" in names
    header, channels = read_isomme(tmp_path / "unzipped" / "tutorial_example_1")
    assert header["Title"] == "MVMA 2-D TUTORIAL EXAMPLE #1" and len(channels) > 10
