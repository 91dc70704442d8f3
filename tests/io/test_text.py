"""The TOML form: exact round trips for both tutorial decks, units stated."""

import pytest

from mvma2d.io.cards import read_cards
from mvma2d.io.decks import looks_like_toml
from mvma2d.io.text import read_toml, write_toml
from tests.conftest import DECKS


@pytest.mark.parametrize("name", ["tutorial_example_1.dat", "tutorial_example_2.dat"])
def test_cards_to_toml_to_cards_is_exact(name):
    deck = read_cards((DECKS / name).read_text()).deck
    text = write_toml(deck)
    assert looks_like_toml(text)
    back, issues = read_toml(text)
    assert issues == []
    assert back == deck


def test_toml_states_units_and_uses_names():
    deck = read_cards((DECKS / "tutorial_example_2.dat").read_text()).deck
    text = write_toml(deck)
    assert "# Unit system 1 (English): length in, force lb" in text
    assert '[units]\nlength = "in"' in text
    assert "[three_belt]" in text and 'upper_webbing = "6% WEBBING #1"' in text
    assert "upper_slack = -0.00178" in text


def test_not_toml_is_a_message():
    deck, issues = read_toml("[controls\nunits = 1")
    assert issues and "not valid TOML" in issues[0].message
