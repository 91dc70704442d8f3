"""Issue 18: every CSV a run writes reads back with plain pandas.read_csv to the same names and values.

Found by a new user: the files began with '#' comment lines, so plain read_csv failed, and
comment='#' cut names holding '#' (Example 2's "6% WEBBING #1" lost 26 rows of category 0).
"""

import json
import warnings

import numpy as np
import pandas as pd
import pytest

import mvma2d
from tests.conftest import DECKS


@pytest.fixture(scope="module", params=["tutorial_example_1.dat", "tutorial_example_2.dat"])
def written(request, tmp_path_factory):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        result = mvma2d.simulate(mvma2d.load_deck(DECKS / request.param))
    folder = tmp_path_factory.mktemp(request.param.split(".")[0])
    paths = result.to_csv(folder)
    return result, folder, paths


def expected_table(result, resource):
    if resource["path"] == "energy_account.csv":
        return result.energy()
    if resource["path"].endswith("_belts.csv"):
        return result.belts()
    return result.table(resource["category"])


def same(back: pd.DataFrame, table: pd.DataFrame) -> None:
    assert list(back.columns) == [str(c) for c in table.columns]
    assert len(back) == len(table)
    for name, column in table.items():
        got = back[str(name)]
        if pd.api.types.is_numeric_dtype(column) and not pd.api.types.is_bool_dtype(column):
            np.testing.assert_allclose(got.to_numpy(dtype=float), column.to_numpy(dtype=float), rtol=1e-9,
                                       atol=0, equal_nan=True, err_msg=name)
        else:   # text, or category 0's mixed values: as written; an empty cell reads as missing
            for a, b in zip(got, column):
                assert (is_missing(a) and is_missing(b)) or str(a) == str(b), (name, a, b)


def is_missing(value) -> bool:
    """None, NaN or empty text: what an empty CSV cell is to any reader."""
    return value is None or value == "" or (isinstance(value, float) and np.isnan(value))


def test_every_csv_reads_back_with_plain_read_csv_to_the_same_names_and_values(written):
    result, folder, paths = written
    package = json.loads((folder / "datapackage.json").read_text(encoding="utf-8"))
    assert [r["path"] for r in package["resources"]] == [p.name for p in paths[:-1]]
    for resource in package["resources"]:
        table = expected_table(result, resource)
        back = pd.read_csv(folder / resource["path"])
        same(back, table)
        assert resource["rows"] == len(table)
        assert [f["name"] for f in resource["schema"]["fields"]] == [str(c) for c in table.columns]


def test_names_holding_a_hash_survive(written):
    result, folder, _ = written
    if "EXAMPLE #2" not in result.deck.titles.get(100, ""):
        pytest.skip("Example 2 names a material '6% WEBBING #1'")
    table = result.table(0)
    back = pd.read_csv(folder / "00_formatted_printout_of_input_quantities.csv")
    assert len(back) == len(table)
    assert back.astype(str).apply(lambda c: c.str.contains("WEBBING #1")).any().any()


def test_read_csv_keeps_strings_as_written_and_attaches_the_description(written):
    result, folder, _ = written
    table = result.table(0)
    back = mvma2d.read_csv(folder / "00_formatted_printout_of_input_quantities.csv")
    for name, column in table.items():
        if not pd.api.types.is_numeric_dtype(column):
            assert back[str(name)].tolist() == ["" if v is None else str(v) for v in column]
    assert back.attrs["category"] == 0 and back.attrs["title"].startswith("category 0")
    vehicle = mvma2d.read_csv(folder / "01_vehicle_response.csv")
    assert vehicle.attrs["units"]["time [ms]"] == "ms"
    assert vehicle.attrs["sampling"] == "every output step"


def test_a_table_takes_time_as_its_index(written):
    result, _, _ = written
    by_time = result.table(1, index="time")
    assert by_time.index.name == "time [ms]" and "time [ms]" not in by_time.columns
    assert by_time.index.tolist() == result.table(1)["time [ms]"].tolist()
    with pytest.raises(ValueError, match="not a time history"):
        result.table(8, index="time")
    with pytest.raises(ValueError, match="expected None or 'time'"):
        result.table(1, index="step")
