"""mvma2d: an open re-creation of the MVMA Two-Dimensional Crash Victim Simulator.

Public API::

    deck = mvma2d.load_deck("decks/tutorial_example_1.dat")   # card deck or TOML
    result = mvma2d.simulate(deck)
    result.table(1)            # category 1, Vehicle Response, as a DataFrame
    result.energy()            # the energy account and its residual
    mvma2d.check_step(deck)    # does halving the integration step change the result?
    mvma2d.sweep(deck, {"controls.integration_step": [1.0, 0.5]})   # variants (on Dask) -> a table
    mvma2d.calibrate(deck, {"friction[0].mu0": (0.1, 0.5)}, mvma2d.Target(test, 4, "position"))
    result.to_csv("out/")      # plain CSV and datapackage.json; mvma2d.read_csv reads one back
    result.to_isomme("out/")   # an ISO-MME test; mvma2d.read_channels reads one (or a CSV of test channels)
    mvma2d.compare(test, result, channels=["??HEAD0000??ACR?"]).table   # ISO/TS 18571 ratings
    result.save("run.npz"); mvma2d.load_result("run.npz")
    mvma2d.save_deck(deck, "example1.toml")
"""

from mvma2d.calibration import Target, calibrate
from mvma2d.compare import compare
from mvma2d.deck.model import Deck
from mvma2d.errors import DeckError, DeckIssue, DeckWarning, ResultFileError, SimulationError
from mvma2d.io.channels import read_channels
from mvma2d.io.decks import load_deck, save_deck
from mvma2d.results.result import Result, load_result
from mvma2d.results.tables import read_csv
from mvma2d.simulate import simulate
from mvma2d.step_check import check_step
from mvma2d.sweeps import sweep

__version__ = "0.1.0"
__all__ = ["Deck", "DeckError", "DeckIssue", "DeckWarning", "ResultFileError", "SimulationError", "Result",
           "load_deck", "save_deck", "simulate", "check_step", "sweep", "calibrate", "Target", "load_result", "read_csv", "read_channels", "compare",
           "__version__"]
