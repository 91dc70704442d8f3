"""How the kernels compile: one specialization per argument types, never one per literal value.

The first run compiles every kernel, so each needless specialization costs
every new user seconds (issue 11: kinematics alone once asked for 35, one per
point number it passed as a constant).
"""

import warnings

import numba
import pytest
from numba.core import types

import mvma2d
from mvma2d.core import contact, integrate, interaction, joints, linkage, materials, tables, vehicle
from tests.conftest import DECKS

MODULES = (contact, integrate, interaction, joints, linkage, materials, tables, vehicle)


def _dispatchers():
    for module in MODULES:
        for name, obj in vars(module).items():
            if isinstance(obj, numba.core.dispatcher.Dispatcher) and obj.py_func.__module__ == module.__name__:
                yield f"{module.__name__}.{name}", obj


@pytest.fixture(scope="module")
def compiled():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", mvma2d.DeckWarning)
        mvma2d.simulate(mvma2d.load_deck(DECKS / "tutorial_example_1.dat"))
    return dict(_dispatchers())


def test_example_1_compiles_no_kernel_for_a_literal_value(compiled):
    literal = {name: [str(s) for s in d.signatures if any(isinstance(a, (types.Literal, types.Omitted)) for a in s)]
               for name, d in compiled.items()}
    assert {k: v for k, v in literal.items() if v} == {}


def test_example_1_compiles_each_kernel_once(compiled):
    several = {name: len(d.signatures) for name, d in compiled.items() if len(d.signatures) > 1}
    assert several == {}


def test_the_step_loops_callees_have_no_python_entry_point():
    """derivatives and update_path_state take 40 arrays: a Python wrapper for them cost seconds to compile."""
    assert not isinstance(integrate.derivatives, numba.core.dispatcher.Dispatcher)
    assert not isinstance(integrate.update_path_state, numba.core.dispatcher.Dispatcher)
