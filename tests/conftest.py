"""Shared fixtures: paths to the project's decks and the tutorial's printed tables."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DECKS = ROOT / "decks"
#: the tutorial's printed tables transcribed to CSV (validation/reference/README.md)
REFERENCE = ROOT / "validation" / "reference"


@pytest.fixture
def reference():
    return REFERENCE


def without_contacts(deck):
    """The deck's occupant alone: no interactions with the interior or between ellipses."""
    deck.interactions = []
    deck.controls.region_interpretation = 0     # an empty list of allowed pairs
    deck.controls.ellipse_pair_interpretation = 0
    deck.controls.body_contact = 1
    return deck
