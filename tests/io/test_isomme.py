"""ISO-MME folders (mvma2d.io.isomme): written, read back, and their channel codes checked."""

import numpy as np
import pytest

from mvma2d.io.isomme import Channel, channel_code, read_isomme, write_isomme


def test_a_channel_code_is_its_fields_in_order_and_width():
    code = channel_code(test_object="1", position="1", main_location="HEAD", fine_location_1="00",
                        fine_location_2="00", fine_location_3="H3", physical_dimension="AC", direction="X",
                        filter_class="A")
    assert code == "11HEAD0000H3ACXA" and len(code) == 16
    with pytest.raises(ValueError, match="'main location': 'HED' is not 4"):
        channel_code(test_object="1", position="1", main_location="HED", fine_location_1="00",
                     fine_location_2="00", fine_location_3="H3", physical_dimension="AC", direction="X",
                     filter_class="A")


def test_a_folder_reads_back_to_the_same_channels(tmp_path):
    t = np.linspace(0, 0.01, 11)
    written = [Channel("11HEAD0000H3ACXA", "head", "m/(s*s)", 0.0, 0.001, np.sin(300 * t)),
               Channel("11FEMRLE00H3FOZB", "femur", "N", -0.002, 0.0005, np.array([1.5, np.nan, -2.25e4]))]
    root = write_isomme(tmp_path, "T-1", [("Title", "a test"), ("Mass test object 1", None)], written)
    assert sorted(p.name for p in (root / "Channel").iterdir()) == ["T-1.001", "T-1.002", "T-1.chn"]
    header, back = read_isomme(root)
    assert header["Title"] == "a test" and header["Mass test object 1"] == "NOVALUE"
    assert header["Data format edition number"] == "1.6"
    for a, b in zip(written, back):
        assert (b.code, b.name, b.unit) == (a.code, a.name, a.unit)
        assert b.first_time == a.first_time and b.interval == a.interval
        np.testing.assert_allclose(b.values, a.values, rtol=5e-9, equal_nan=True)   # nine digits written
    np.testing.assert_allclose(back[1].time, [-0.002, -0.0015, -0.001])
    listing = (root / "Channel" / "T-1.chn").read_text()
    assert "Number of channels          :2" in listing and "11FEMRLE00H3FOZB / femur" in listing


def test_a_folder_is_never_written_over_and_codes_never_repeat(tmp_path):
    one = Channel("11HEAD0000H3ACXA", "head", "m/(s*s)", 0.0, 0.001, np.zeros(3))
    write_isomme(tmp_path, "T", [], [one])
    with pytest.raises(FileExistsError):
        write_isomme(tmp_path, "T", [], [one])
    with pytest.raises(ValueError, match="channel codes repeat"):
        write_isomme(tmp_path, "U", [], [one, one])
    with pytest.raises(ValueError, match="letters, digits"):
        write_isomme(tmp_path, "a b", [], [one])


def test_read_channels_takes_an_iso_mme_test_its_zip_or_a_csv(tmp_path):
    import shutil

    import pandas as pd

    from mvma2d import read_channels

    one = Channel("11HEAD0000H3ACRA", "head", "m/(s*s)", 0.0, 0.001, np.array([0.0, 10.0, 5.0]))
    root = write_isomme(tmp_path, "T", [], [one])
    archive = shutil.make_archive(str(tmp_path / "T"), "zip", tmp_path, "T")
    for source in (root, archive, root / "T.mme"):
        head = read_channels(source)["11HEAD0000H3ACRA"]
        assert head.index.tolist() == pytest.approx([0.0, 1.0, 2.0]) and head.tolist() == [0.0, 10.0, 5.0]
        assert head.attrs["unit"] == "m/(s*s)"
    csv = tmp_path / "sled.csv"
    pd.DataFrame({"time [s]": [0.0, 0.001], "pelvis x [in]": [1.0, 2.0], "note": ["a", "b"]}).to_csv(csv, index=False)
    pelvis = read_channels(csv)
    assert list(pelvis) == ["pelvis x [in]"] and pelvis["pelvis x [in]"].index.tolist() == [0.0, 1.0]
    assert pelvis["pelvis x [in]"].attrs["unit"] == "in"
    pd.DataFrame({"t": [0.0], "x": [1.0]}).to_csv(csv, index=False)
    with pytest.raises(ValueError, match="first column should be the time with its unit"):
        read_channels(csv)
