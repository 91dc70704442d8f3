"""The 80-column card format: numbers, fields, tabs, round trips, the echo."""

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mvma2d.deck import model as m
from mvma2d.io.card_layout import LAYOUTS, cards_markdown
from mvma2d.io.card_writer import write_cards
from mvma2d.io.cards import (
    echo,
    format_number,
    parse_category_list,
    parse_number,
    read_cards,
)
from tests.conftest import DECKS, ROOT

TUTORIAL_DECKS = sorted(DECKS.glob("tutorial_example_*.dat"))


# ------------------------------------------------------------- numbers ----
@pytest.mark.parametrize("text, value", [
    ("123.4", 123.4), ("1.234E2", 123.4), ("1.234D2", 123.4), ("1.234d2", 123.4), (" -.5 ", -0.5),
    ("5", 5.0), ("5.", 5.0), (".000001", 1e-6), ("-33.999", -33.999), ("+2.E-3", 0.002), ("1E5", 1e5),
])
def test_parse_number_formats_of_figure_1_23(text, value):
    assert parse_number(text) == value


@pytest.mark.parametrize("text", ["1.2.3", "abc", "1,5", "1 .5", "E5", "--1", "1.2E", "", "1E999", "-1.D400"])
def test_parse_number_rejects(text):
    with pytest.raises(ValueError):
        parse_number(text)


finite = st.floats(allow_nan=False, allow_infinity=False, width=64)


@given(finite)
@settings(max_examples=500)
def test_format_number_fits_eight_columns_and_reads_back_close(x):
    s = format_number(x)
    assert len(s) <= 8
    y = parse_number(s)
    if x == 0:
        assert y == 0
    elif 1e-9 < abs(x) < 1e9:
        # 8 columns hold at least 3 significant digits anywhere in this range
        assert math.isclose(y, x, rel_tol=5e-3)


@st.composite
def eight_column_numbers(draw):
    """Any F, E or D number text that fits a field (what a deck can hold)."""
    kind = draw(st.sampled_from("FED"))
    sign = draw(st.sampled_from(["", "-"]))
    if kind == "F":
        digits = draw(st.integers(1, 7 - len(sign)))
        point = draw(st.integers(0, digits))
        body = "".join(draw(st.lists(st.sampled_from("0123456789"), min_size=digits, max_size=digits)))
        return sign + body[:point] + "." + body[point:]
    mant = draw(st.sampled_from(["1.", "2.5", "9.99", ".1", "3.25"]))
    exp = draw(st.integers(-9, 9))
    return f"{sign}{mant}{kind}{exp}"


@given(eight_column_numbers())
@settings(max_examples=500)
def test_any_field_value_round_trips_exactly(text):
    x = parse_number(text)
    s = format_number(x)
    assert len(s) <= 8 and parse_number(s) == x


def test_category_list_with_ranges():
    assert parse_category_list("0, 1, 46-48, 10-14,") == [0, 1, 46, 47, 48, 10, 11, 12, 13, 14]
    with pytest.raises(ValueError):
        parse_category_list("3-1")
    with pytest.raises(ValueError):
        parse_category_list("51")


def test_a_category_range_beyond_50_is_refused_before_it_is_expanded():
    """Found by fuzzing output decks: '1-99999999' on card 1001 filled the memory (MemoryError)."""
    with pytest.raises(ValueError, match="reaches outside 0-50"):
        parse_category_list("0, 1-99999999")


# --------------------------------------------------------- round trips ----
@pytest.mark.parametrize("path", TUTORIAL_DECKS, ids=lambda p: p.name)
def test_tutorial_decks_round_trip_through_cards(path):
    first = read_cards(path.read_text(), str(path))
    assert not [i for i in first.issues if i.severity == "error"]
    text, lossy = write_cards(first.deck)
    assert lossy == []
    second = read_cards(text)
    assert second.deck == first.deck
    # and writing is stable: the written form writes itself again unchanged
    assert write_cards(second.deck)[0] == text


def test_fixed_and_tabbed_forms_read_alike():
    fixed = (
        "1.      1.      32.174  0.      0.      200.    1.      5.      10.          101\n"
        "THORAX          CHESTMATL       2.      1.                                   219\n"
        "INSTRUMENT PANELIPMAT           0.      1.      1.      1.                   401\n"
    )
    tabbed = (
        "1.\t1.\t32.174\t0.\t0.\t200.\t1.\t5.\t10.\t101\n"
        "THORAX\t\tCHESTMATL\t\t2.\t1.\t\t\t\t219\n"
        "INSTRUMENT PANEL\tIPMAT\t0.\t1.\t1.\t1.\t401\n"
    )
    a, b = read_cards(fixed), read_cards(tabbed)
    assert a.deck == b.deck
    assert a.deck.ellipses["THORAX"].material == "CHESTMATL"
    assert a.deck.ellipses["THORAX"].link == 2
    assert a.deck.regions["INSTRUMENT PANEL"].material == "IPMAT"
    assert a.deck.reserved["401:INSTRUMENT PANEL.6"] == 1.0


def test_trailing_blanks_past_column_80_are_accepted():
    """Issue 12: an editor's padding beyond column 80 made a valid card an error."""
    card = "1.      1.      32.174  0.      0.      200.    1.      5.      10.          101"
    assert read_cards(card + "     \n").deck == read_cards(card + "\n").deck
    assert not [i for i in read_cards(card + "     \n").issues if "columns long" in i.message]
    assert [i.line for i in read_cards(card + "   x\n").issues if "84 columns long" in i.message] == [1]


def test_a_tab_separated_card_with_a_blank_field_left_out_warns():
    """Issue 12: one tab instead of two shifted every later field silently (card 201 field 6 is blank)."""
    full = "1.1\t13.44\t3.4\t5.\t15.8\t\t10.3\t3.25\t-.88\t201\n"
    short = "1.1\t13.44\t3.4\t5.\t15.8\t10.3\t3.25\t-.88\t201\n"
    assert [i for i in read_cards(full).issues if "tab-separated" in i.message] == []
    (warning,) = [i for i in read_cards(short).issues if "tab-separated" in i.message]
    assert (warning.severity, warning.line, warning.card, warning.field) == ("warning", 1, 201, 9)
    assert "gives 8 of its 9 fields; shoulder_rest_z taken as blank" in warning.message
    assert read_cards(short).deck.body.upper_torso_to_shoulder == 10.3  # the shift the warning is about


def test_tutorial_text_figure_13_7_joint_cards_read_as_printed():
    """Lines copied verbatim (tabs and all) from the tutorial's Figure 13-7."""
    text = (
        "12.8\t.58\t0.\t.52\t17.4\t1.\t\t-25.\t.35\t205\n"
        "84.44\t-4.810\t.1053\t0.\t850.\t1.\t-49.999\t-50.001\t.5\t209\n"
        "CSTAT\t\t0.\t0.\t\t\t\t\t\t\t225\n"
        "CSTAT\t\t.01\t1125.\t\t\t\t\t\t\t225\n"
    )
    d = read_cards(text).deck
    hip = d.joints[4].resistance
    assert (hip.stop_linear, hip.stop_quadratic, hip.stop_cubic) == (84.44, -4.81, 0.1053)
    assert (hip.upper_stop, hip.lower_stop, hip.r_ratio) == (-49.999, -50.001, 0.5)
    assert d.joints[0].resistance.upper_stop == 0.0 and d.joints[0].resistance.lower_stop == -25.0
    assert d.curves["CSTAT"].points == [[0.0, 0.0], [0.01, 1125.0]]


def test_polynomial_curve_card():
    text = "CGR             -1.     .1                                                   223\n"
    d = read_cards(text).deck
    assert d.ratio_curves["CGR"][0].polynomial == [0.1]
    written = [line for line in write_cards(d)[0].splitlines() if line.endswith(" 223")]
    assert written == ["CGR             -1.     .1".ljust(72) + "     223"]


def test_lossy_values_are_reported_not_hidden():
    d = m.Deck()
    d.controls.end_time = 1.0 / 3.0
    text, lossy = write_cards(d)
    assert lossy and "card 101 field 6" in lossy[0]


def test_echo_in_the_manner_of_figure_13_15():
    lines = echo((DECKS / "tutorial_example_1.dat").read_text()).splitlines()
    first101 = next(line for line in lines if " 101 *" in line)
    assert first101.split("*")[1:10] == ["1.      ", "1.      ", "32.174  ", "0.      ", "0.      ",
                                         "200.    ", "1.      ", "5.      ", "10.     "]
    data = next(line for line in lines if "-33.90" in line)
    assert "    7.00*  -33.90*" in data


def test_cards_reference_is_up_to_date():
    assert (ROOT / "decks" / "CARDS.md").read_text() == cards_markdown()


def test_cards_reference_covers_every_card_the_tutorial_mentions(reference):
    """Figure 1-25 (cards referenced by modules) and Figure 13-1 (data subsets)."""
    import re

    import pandas as pd

    chunks = list(pd.read_csv(reference / "figure_1_25_cards_by_module.csv", dtype=str)["cards"])
    chunks += list(pd.read_csv(reference / "figure_13_1_data_subsets.csv", dtype=str)["cards"])
    numbers = set()
    for chunk in chunks:
        if chunk == "100, 200, ..., 900":  # the title cards of Figure 13-1
            numbers.update(range(100, 1000, 100))
            continue
        for a, b in re.findall(r"\b(\d{3,4})(?:\s*-\s*(\d{3,4}))?\b", chunk):
            lo, hi = int(a), int(b or a)
            if hi - lo > 100:
                continue  # "1100 - 1401": a group of Figure 13-1, its cards listed in Figure 1-25
            numbers.update(range(lo, hi + 1))
    numbers = {n for n in numbers if 100 <= n <= 1600}
    assert len(numbers) > 120
    missing = sorted(n for n in numbers if n not in LAYOUTS)
    assert missing == []


def test_names_longer_than_their_columns_are_reported():
    d = m.Deck()
    d.ellipses["A NAME LONGER THAN SIXTEEN"] = m.Ellipse(material="", link=1)
    d.materials["MAT"] = m.Material("ellipse", static_curve="LONGCURVE")
    _, lossy = write_cards(d)
    assert any("'A NAME LONGER THAN SIXTEEN' is longer than its 16 columns" in x for x in lossy)
    assert any("card 222 field 7: name 'LONGCURVE' is longer than its 8 columns" in x for x in lossy)
