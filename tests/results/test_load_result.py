"""load_result on damaged and foreign files (issue 12): a located ResultFileError for each, never
another exception, and nothing unpickled."""

import json
import warnings

import numpy as np
import pytest

import mvma2d
from mvma2d.errors import ResultFileError
from mvma2d.results.result import FORMAT_VERSION
from tests.conftest import DECKS


@pytest.fixture(scope="module")
def saved(tmp_path_factory):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        deck = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
        deck.controls.end_time = 20.0
        result = mvma2d.simulate(deck)
    path = tmp_path_factory.mktemp("saved") / "result.npz"
    result.save(path)
    return path


def _arrays(path):
    with np.load(path, allow_pickle=False) as data:
        return {k: data[k] for k in data.files}


def _rewrite(tmp_path, arrays, **kwargs):
    path = tmp_path / "damaged.npz"
    np.savez(path, **arrays, **kwargs)
    return path


def test_the_saved_result_reads_back(saved):
    again = mvma2d.load_result(saved)
    assert again.completed and len(again.time) == 5


def test_a_truncated_file(saved, tmp_path):
    path = tmp_path / "truncated.npz"
    path.write_bytes(saved.read_bytes()[:2000])
    with pytest.raises(ResultFileError, match=r"truncated.npz: not a readable result file"):
        mvma2d.load_result(path)


@pytest.mark.parametrize("content", [b"", b"not a zip at all\n", b"PK\x03\x04" + b"\x00" * 40])
def test_a_foreign_file(tmp_path, content):
    path = tmp_path / "foreign.npz"
    path.write_bytes(content)
    with pytest.raises(ResultFileError, match="foreign.npz: not a readable result file"):
        mvma2d.load_result(path)


def test_a_missing_file(tmp_path):
    with pytest.raises(ResultFileError, match="no such file"):
        mvma2d.load_result(tmp_path / "none.npz")


@pytest.mark.parametrize("key", ["meta", "deck", "h_q", "h_step_time", "h_contacts"])
def test_a_missing_array(saved, tmp_path, key):
    arrays = _arrays(saved)
    del arrays[key]
    with pytest.raises(ResultFileError, match=f"damaged.npz: .*{key.removeprefix('h_')}"):
        mvma2d.load_result(_rewrite(tmp_path, arrays))


def test_an_extra_array(saved, tmp_path):
    with pytest.raises(ResultFileError, match="unexpected arrays h_surprise"):
        mvma2d.load_result(_rewrite(tmp_path, _arrays(saved), h_surprise=np.zeros(3)))


@pytest.mark.parametrize("key, value, says", [
    ("h_q", np.zeros((5, 13)), r"'q' is float64 of shape \(5, 13\), expected float64 \(n, 14\)"),
    ("h_qd", np.zeros((4, 14)), "'qd' has 4 rows, 'q' 5"),
    ("h_mu", np.zeros((21, 9), dtype=np.float32), "'mu' is float32"),
    ("h_step_time", np.zeros(30), "'step_vehicle' has 21 rows, 'step_time' 30"),
    ("h_contacts", np.zeros((5, 31)), "'contacts' is float64 of shape"),
])
def test_a_history_of_the_wrong_shape_or_type(saved, tmp_path, key, value, says):
    arrays = _arrays(saved)
    arrays[key] = value
    with pytest.raises(ResultFileError, match=says):
        mvma2d.load_result(_rewrite(tmp_path, arrays))


def test_output_rows_that_do_not_fit_the_steps(saved, tmp_path):
    arrays = _arrays(saved)
    for key in ("h_step_time", "h_step_vehicle", "h_mu"):
        arrays[key] = arrays[key][:10]
    with pytest.raises(ResultFileError, match="5 output rows do not fit 10 integration steps"):
        mvma2d.load_result(_rewrite(tmp_path, arrays))


def test_a_newer_format(saved, tmp_path):
    arrays = _arrays(saved)
    meta = json.loads(str(arrays["meta"]))
    meta["format"] += 1
    arrays["meta"] = np.array(json.dumps(meta))
    with pytest.raises(ResultFileError, match="by a newer mvma2d"):
        mvma2d.load_result(_rewrite(tmp_path, arrays))


@pytest.mark.parametrize("meta, says", [("{not json", "not valid JSON"), ("[1, 2]", "not a JSON object"),
                                        (f'{{"format": {FORMAT_VERSION}}}', "lacks 'completed'")])
def test_a_damaged_meta_record(saved, tmp_path, meta, says):
    arrays = _arrays(saved)
    arrays["meta"] = np.array(meta)
    with pytest.raises(ResultFileError, match=says):
        mvma2d.load_result(_rewrite(tmp_path, arrays))


class _Explodes:
    def __reduce__(self):
        return (exec, ("raise SystemExit('unpickled')",))


def test_an_object_array_is_never_unpickled(saved, tmp_path):
    arrays = _arrays(saved)
    arrays["h_q"] = np.array([_Explodes()], dtype=object)
    path = _rewrite(tmp_path, arrays)
    assert b"unpickled" in path.read_bytes()  # the payload is really in the file
    with pytest.raises(ResultFileError, match="not a readable result file"):
        mvma2d.load_result(path)

