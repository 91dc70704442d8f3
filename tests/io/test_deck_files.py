"""What a deck file may be (issue 12): UTF-8 with or without a byte-order mark; UTF-16 and binary
files are named as such; a garbage file's errors are listed up to a cap and counted."""

import pytest

import mvma2d
from mvma2d.cli import main
from mvma2d.errors import DeckError
from tests.conftest import DECKS

EXAMPLE_1 = DECKS / "tutorial_example_1.dat"


def test_a_utf8_byte_order_mark_reads_as_the_same_deck(tmp_path):
    bom = tmp_path / "bom.dat"
    bom.write_bytes(b"\xef\xbb\xbf" + EXAMPLE_1.read_bytes())
    with pytest.warns(mvma2d.DeckWarning):
        assert mvma2d.load_deck(bom) == mvma2d.load_deck(EXAMPLE_1)


@pytest.mark.parametrize("encoding", ["utf-16", "utf-16-le", "utf-32"])
def test_a_utf16_file_is_named_as_such(tmp_path, encoding):
    wide = tmp_path / "wide.dat"
    wide.write_bytes(EXAMPLE_1.read_text().encode(encoding))
    with pytest.raises(DeckError, match="UTF-16 .* save it as UTF-8") as caught:
        mvma2d.load_deck(wide)
    assert len(caught.value.issues) == 1


def test_a_binary_file_is_named_as_such(tmp_path, capsys):
    binary = tmp_path / "image.dat"
    binary.write_bytes(b"PK\x03\x04" + bytes(range(256)) * 10)
    with pytest.raises(DeckError, match="NUL bytes .* a binary file"):
        mvma2d.load_deck(binary)
    assert main(["check", str(binary)]) == 1
    assert "a binary file" in capsys.readouterr().err


def test_a_garbage_file_lists_a_capped_number_of_errors(tmp_path, capsys):
    garbage = tmp_path / "garbage.dat"
    garbage.write_text("".join(f"{i:>8}junk junk{i:>63}\n" for i in range(20000)))
    with pytest.raises(DeckError) as caught:
        mvma2d.load_deck(garbage)
    shown = str(caught.value).splitlines()
    assert len(caught.value.issues) > DeckError.SHOWN
    assert len(shown) == DeckError.SHOWN + 1 and shown[-1].startswith("... and ")
    assert main(["check", str(garbage)]) == 1
    out = capsys.readouterr().out.splitlines()
    assert len(out) == DeckError.SHOWN + 2 and out[-2].startswith("... and ")


def test_version(capsys):
    with pytest.raises(SystemExit) as stop:
        main(["--version"])
    assert stop.value.code == 0
    assert capsys.readouterr().out.strip() == f"mvma2d {mvma2d.__version__}"
