"""The typed input model: dataclasses, units, validation, scaling."""

from mvma2d.deck.model import *  # noqa: F401,F403
from mvma2d.deck.model import Deck  # noqa: F401
