"""Results folders written safely (issue 12): nothing outside the folder is touched, nothing of the
user's is replaced, a write is all or nothing, one run at a time, and the folder is checked first."""

import os

import pytest

import mvma2d
from mvma2d import output_folder as of
from mvma2d.cli import INTERRUPTED, main
from tests.conftest import DECKS

EXAMPLE_1 = str(DECKS / "tutorial_example_1.dat")


@pytest.fixture
def no_simulation(monkeypatch):
    """Fail the test if a run gets as far as simulating."""
    def refuse(*args, **kwargs):
        raise AssertionError("simulated before the folder was checked")
    monkeypatch.setattr(mvma2d, "simulate", refuse)


def _files(folder):
    return {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file() and not p.name.startswith(".mvma2d")}


def test_manifest_naming_files_outside_the_folder_deletes_nothing(tmp_path):
    out = tmp_path / "run"
    precious = tmp_path / "precious.txt"
    precious.write_text("mine")
    absolute = tmp_path / "absolute.txt"
    absolute.write_text("mine too")
    assert main(["run", EXAMPLE_1, "--out", str(out)]) == 0
    with (out / of.MANIFEST).open("a") as fh:
        fh.write(f"../precious.txt\n{absolute}\n.\n..\n")
    assert main(["run", EXAMPLE_1, "--out", str(out)]) == 0
    assert precious.read_text() == "mine" and absolute.read_text() == "mine too"
    assert "../precious.txt" not in of.manifest_names(out) and str(absolute) not in of.manifest_names(out)


def test_force_never_replaces_the_users_summary(tmp_path, capsys, no_simulation):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "summary.txt").write_text("my own summary")
    assert main(["run", EXAMPLE_1, "--out", str(out), "--force"]) == 1
    assert "never replaces a file it did not write" in capsys.readouterr().err
    assert (out / "summary.txt").read_text() == "my own summary"


def test_a_file_as_out_is_refused_before_simulating(tmp_path, capsys, no_simulation):
    target = tmp_path / "a_file"
    target.write_text("x")
    assert main(["run", EXAMPLE_1, "--out", str(target)]) == 1
    assert "is a file, not a folder" in capsys.readouterr().err
    assert main(["run", EXAMPLE_1, "--out", str(target / "below")]) == 1
    assert "cannot be made" in capsys.readouterr().err


def test_not_writable_folder_is_reported(tmp_path, monkeypatch):
    """A folder the user may not write into (os.access says no: the tests run as root, who may write anywhere)."""
    monkeypatch.setattr(of.os, "access", lambda path, mode: False)
    with pytest.raises(of.FolderError, match="is not writable"):
        of.check_folder(tmp_path / "out", ["summary.txt"], force=False)


def test_a_second_run_into_a_locked_folder_is_refused(tmp_path):
    out = tmp_path / "run"
    with of.staged(out, ["a.txt"], force=False) as staging:
        (staging / "a.txt").write_text("first")
        with pytest.raises(of.FolderError, match="another mvma2d run is writing"):
            with of.staged(out, ["a.txt"], force=False):
                pass
    assert (out / "a.txt").read_text() == "first"


def test_an_interrupted_write_leaves_the_earlier_complete_set(tmp_path):
    out = tmp_path / "run"
    with of.staged(out, ["a.txt", "b.txt"], force=False) as staging:
        (staging / "a.txt").write_text("old a")
        (staging / "b.txt").write_text("old b")
    with pytest.raises(KeyboardInterrupt):
        with of.staged(out, ["a.txt", "b.txt"], force=False) as staging:
            (staging / "a.txt").write_text("new a")
            (staging / "b.txt").write_text("new b, trunc")
            raise KeyboardInterrupt  # Ctrl-C while b.txt is being written
    assert _files(out) == {"a.txt": b"old a", "b.txt": b"old b"}
    assert not any(p.name.startswith(".mvma2d-staging") for p in out.iterdir())


def test_a_run_killed_while_writing_result_npz_leaves_no_truncated_result(tmp_path, monkeypatch):
    out = tmp_path / "run"
    assert main(["run", EXAMPLE_1, "--out", str(out)]) == 0
    before = _files(out)
    real_save = mvma2d.Result.save

    def killed(self, path):
        real_save(self, path)
        with open(path, "r+b") as fh:  # half written
            fh.truncate(1000)
        raise KeyboardInterrupt

    monkeypatch.setattr(mvma2d.Result, "save", killed)
    assert main(["run", EXAMPLE_1, "--out", str(out)]) == INTERRUPTED
    assert _files(out) == before
    mvma2d.load_result(out / "result.npz")


def test_a_run_killed_while_moving_files_is_marked_and_the_next_run_completes(tmp_path, monkeypatch):
    out = tmp_path / "run"
    with of.staged(out, ["a.txt", "b.txt"], force=False) as staging:
        (staging / "a.txt").write_text("old a")
        (staging / "b.txt").write_text("old b")
    moved = []
    real_replace = os.replace

    def dies_after_one(src, dst):
        if str(dst).endswith(".txt"):
            if moved:
                raise KeyboardInterrupt
            moved.append(dst)
        real_replace(src, dst)

    monkeypatch.setattr(of.os, "replace", dies_after_one)
    with pytest.raises(KeyboardInterrupt):
        with of.staged(out, ["a.txt", "b.txt"], force=False) as staging:
            (staging / "a.txt").write_text("new a")
            (staging / "b.txt").write_text("new b")
    monkeypatch.setattr(of.os, "replace", real_replace)
    assert (out / of.INCOMPLETE).exists()
    notes = of.check_folder(out, ["a.txt", "b.txt"], force=False)
    assert notes and "interrupted" in notes[0]
    with of.staged(out, ["a.txt", "b.txt"], force=False) as staging:
        (staging / "a.txt").write_text("third a")
        (staging / "b.txt").write_text("third b")
    assert not (out / of.INCOMPLETE).exists()
    assert _files(out) == {"a.txt": b"third a", "b.txt": b"third b"}


def test_files_an_earlier_run_wrote_and_this_one_does_not_are_removed(tmp_path):
    out = tmp_path / "run"
    with of.staged(out, ["a.txt", "gone.txt"], force=False) as staging:
        (staging / "a.txt").write_text("a")
        (staging / "gone.txt").write_text("g")
    (out / "mine.txt").write_text("the user's")
    with of.staged(out, ["a.txt"], force=True) as staging:
        (staging / "a.txt").write_text("a2")
    assert _files(out) == {"a.txt": b"a2", "mine.txt": b"the user's"}
    assert of.manifest_names(out) == {"a.txt"}


def test_report_from_a_folder_marked_incomplete_says_so(tmp_path, capsys):
    """The marker an interrupted move leaves is recognised by report as well as by run."""
    deck = mvma2d.load_deck(DECKS / "free_fall.dat")
    deck.controls.end_time = 5.0
    folder = tmp_path / "run"
    folder.mkdir()
    mvma2d.simulate(deck).save(folder / "result.npz")
    (folder / of.INCOMPLETE).write_text("an mvma2d run was moving its files into place\n")
    target = tmp_path / "a_file"
    target.write_text("x")
    assert main(["report", str(folder / "result.npz"), "--out", str(target)]) == 1  # stops at the folder check
    err = capsys.readouterr().err
    assert "was interrupted while moving its files into place; result.npz is whole but may be from the run " \
           "before it" in err
