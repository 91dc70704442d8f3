"""The block-sparse mass-matrix solve against a dense one, and its singularity test."""

import numpy as np

import mvma2d
from mvma2d.core import layout as L
from mvma2d.core import linkage as cl
from mvma2d.pack import pack
from tests.conftest import DECKS


def test_branches_couple_only_through_the_base():
    m = pack(mvma2d.load_deck(DECKS / "tutorial_example_1.dat"))
    rng = np.random.default_rng(5)
    M = np.empty((L.NQ, L.NQ))
    h = np.empty(L.NQ)
    branches = [[L.TH1, L.THN, L.LN], [L.TH3, L.TH4, L.TH5, L.TH6], [L.TH7, L.TH8, L.XS, L.ZS]]
    for _ in range(10):
        q = m.q0 + rng.normal(0, 0.5, L.NQ)
        cl.mass_matrix(m.linkage, q, rng.normal(0, 3, L.NQ), M, h)
        for a in range(3):
            for b in range(3):
                if a != b:
                    assert np.all(M[np.ix_(branches[a], branches[b])] == 0.0)


def test_solve_matches_a_dense_solve():
    m = pack(mvma2d.load_deck(DECKS / "tutorial_example_1.dat"))
    rng = np.random.default_rng(7)
    M = np.empty((L.NQ, L.NQ))
    h = np.empty(L.NQ)
    x = np.empty(L.NQ)
    Lf = np.empty((L.NQ, L.NQ + 1))
    for _ in range(20):
        q = m.q0 + rng.normal(0, 0.5, L.NQ)
        cl.mass_matrix(m.linkage, q, np.zeros(L.NQ), M, h)
        rhs = rng.normal(0, 100, L.NQ)
        assert cl.solve(M, rhs, 1e-6, x, Lf) == -1
        np.testing.assert_allclose(x, np.linalg.solve(M, rhs), rtol=1e-10, atol=1e-10 * np.abs(x).max())


def test_singular_pivot_is_named():
    m = pack(mvma2d.load_deck(DECKS / "tutorial_example_1.dat"))
    p = m.linkage.copy()
    p[L.P_INERTIA + L.UPPER_ARM] = 0.0
    p[L.P_MASS + L.UPPER_ARM] = 0.0
    p[L.P_INERTIA + L.LOWER_ARM] = 0.0
    p[L.P_MASS + L.LOWER_ARM] = 0.0     # nothing moves with the arm coordinates
    M = np.empty((L.NQ, L.NQ))
    h = np.empty(L.NQ)
    cl.mass_matrix(p, m.q0, np.zeros(L.NQ), M, h)
    pivot = cl.solve(M, np.ones(L.NQ), 1e-6, np.empty(L.NQ), np.empty((L.NQ, L.NQ + 1)))
    assert pivot == L.TH7
