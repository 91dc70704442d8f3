"""The printed output: cards 1001-1002 choose the categories and their order (Figure 13-13)."""

import copy

import pytest

import mvma2d
from mvma2d.deck.model import DEFAULT_CATEGORY_ORDER
from mvma2d.printout import category_text, print_order, printout
from mvma2d.results import categories
from tests.conftest import DECKS


@pytest.fixture(scope="module")
def example_1():
    return mvma2d.simulate(mvma2d.load_deck(DECKS / "tutorial_example_1.dat"))


def headings(text):
    return [int(line.split(":")[0].split()[1]) for line in text.splitlines() if line.startswith("CATEGORY ")]


def test_example_1_prints_in_the_order_of_its_cards_1001_1002(example_1):
    """Example 1's cards spell out the default order; every category appears once, in it."""
    assert print_order(example_1) == list(DEFAULT_CATEGORY_ORDER)
    assert headings(printout(example_1)) == list(DEFAULT_CATEGORY_ORDER)


def test_other_cards_choose_and_reorder(example_1):
    r = copy.copy(example_1)
    r.deck = copy.deepcopy(example_1.deck)
    r.deck.output.categories = [40, 1, 18]
    text = printout(r)
    assert headings(text) == [40, 1, 18]
    assert "femur axial load [lb]" in text
    assert "nothing to show: the deck has no airbag (cards 901-909)" in text
    r.deck.output.categories = []
    assert print_order(r) == list(DEFAULT_CATEGORY_ORDER)


def test_a_category_switched_off_says_so_under_its_title(example_1):
    r = copy.copy(example_1)
    r.deck = copy.deepcopy(example_1.deck)
    r.deck.not_recorded = [10]
    text = category_text(r, 10)
    assert categories.TITLES[10].upper() in text
    assert "nothing to show: not recorded: its switch on cards 107-111 is 1" in text


def test_every_printed_table_fits_its_title_lines_and_category_0_lists_the_input(example_1):
    text = category_text(example_1, 0)
    assert text.splitlines()[0] == "MVMA 2-D TUTORIAL EXAMPLE #1"
    assert any(line.startswith("controls.gravity") and "32.174 ft/s^2" in line for line in text.splitlines())
    plots = category_text(example_1, 45)
    assert "SCALE FACTOR" in plots.upper()
