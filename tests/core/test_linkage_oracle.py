"""The symbolic linkage oracle checks itself, then (once it exists) the numba kernel.

The self-checks need nothing but the oracle. The kernel comparisons skip until
``mvma2d.core.linkage`` provides ``mass_matrix`` and ``gravity_forces``.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import mvma2d
from mvma2d.core import layout
from tests.conftest import DECKS
from tests.core import linkage_oracle as lo

IN = 0.0254
N_STATES = 24


# --------------------------------------------------------------------------
# fixtures and helpers
# --------------------------------------------------------------------------

@pytest.fixture(scope="module")
def deck():
    return mvma2d.load_deck(DECKS / "tutorial_example_1.dat")


@pytest.fixture(scope="module")
def p1(deck):
    return lo.params_from_deck(deck)


@pytest.fixture(scope="module")
def state1(deck):
    return lo.initial_state_from_deck(deck)


def random_state(rng):
    """Angles in +-pi, X2, Z2 in +-1 m, Ln in [0.05, 0.12], xs, zs in +-0.03; rates up to 20 rad/s, 5 m/s."""
    q = np.empty(lo.NQ)
    qd = np.empty(lo.NQ)
    q[[layout.X2, layout.Z2]] = rng.uniform(-1.0, 1.0, 2)
    q[layout.TH1:layout.THN + 1] = rng.uniform(-np.pi, np.pi, 9)
    q[layout.LN] = rng.uniform(0.05, 0.12)
    q[[layout.XS, layout.ZS]] = rng.uniform(-0.03, 0.03, 2)
    linear = [layout.X2, layout.Z2, layout.LN, layout.XS, layout.ZS]
    qd[:] = rng.uniform(-20.0, 20.0, lo.NQ)
    qd[linear] = rng.uniform(-5.0, 5.0, len(linear))
    return q, qd


def random_params(p, rng):
    """Example 1's parameters, each scaled by a random factor (zr keeps its sign, none vanish)."""
    out = dict(p)
    out["masses"] = [m * rng.uniform(0.5, 2.0) for m in p["masses"]]
    out["inertias"] = [i * rng.uniform(0.5, 2.0) for i in p["inertias"]]
    for key in lo.SCALAR_KEYS:
        if key == "neck_upper_fraction":
            out[key] = rng.uniform(0.1, 0.9)
        elif key == "g":
            out[key] = p[key] * rng.uniform(0.5, 2.0)
        else:
            base = p[key] if p[key] != 0.0 else 0.02
            out[key] = base * rng.uniform(0.5, 2.0)
    return out


def kinetic(p, q, qd):
    return lo.oracle_energy(p, q, qd)[0]


def polarized_hessian(T, n=lo.NQ):
    """Exact Hessian of a quadratic form T(v) = 1/2 v^T M v by polarization."""
    eye = np.eye(n)
    H = np.empty((n, n))
    for i in range(n):
        H[i, i] = 2.0 * T(eye[i])
        for j in range(i):
            H[i, j] = H[j, i] = 0.5 * (T(eye[i] + eye[j]) - T(eye[i] - eye[j]))
    return H


def rel(a, b):
    """|a - b| relative to |b| (Frobenius / Euclidean norms)."""
    return np.linalg.norm(np.asarray(a) - np.asarray(b)) / np.linalg.norm(b)


def linear_momentum(p, q, qd, eps=1e-6):
    """sum m v over every mass point, v by central differences of the oracle's points."""
    plus, minus = lo.oracle_points(p, q + eps * qd), lo.oracle_points(p, q - eps * qd)
    return sum(m * (plus[k] - minus[k]) / (2 * eps) for k, m in lo.mass_points(p))


def angular_momentum(p, q, qd, eps=1e-6):
    """About the origin: sum m (z vx - x vz) + sum I thd (a body turning at +thd has L = +I thd)."""
    pts = lo.oracle_points(p, q)
    plus, minus = lo.oracle_points(p, q + eps * qd), lo.oracle_points(p, q - eps * qd)
    L = 0.0
    for k, m in lo.mass_points(p):
        x, z = pts[k]
        vx, vz = (plus[k] - minus[k]) / (2 * eps)
        L += m * (z * vx - x * vz)
    return L + float(np.dot(p["inertias"], qd[layout.TH1:layout.TH1 + 8]))


def integrate(p, q0, qd0, t_end=0.2):
    def rhs(_t, y):
        q, qd = y[:lo.NQ], y[lo.NQ:]
        return np.concatenate([qd, lo.oracle_accelerations(p, q, qd)])

    sol = solve_ivp(rhs, (0.0, t_end), np.concatenate([q0, qd0]), method="DOP853",
                    rtol=1e-10, atol=1e-12, dense_output=False,
                    t_eval=np.linspace(0.0, t_end, 21))
    assert sol.success, sol.message
    return sol


def moderate_velocities(rng):
    qd = np.zeros(lo.NQ)
    qd[[layout.X2, layout.Z2]] = rng.uniform(-0.5, 0.5, 2)
    qd[layout.TH1:layout.THN + 1] = rng.uniform(-3.0, 3.0, 9)
    qd[[layout.LN, layout.XS, layout.ZS]] = rng.uniform(-0.02, 0.02, 3)
    return qd


# --------------------------------------------------------------------------
# oracle self-checks
# --------------------------------------------------------------------------

def test_deck_conversion_to_si(deck, p1, state1):
    assert p1["masses"][0] == pytest.approx(0.0254 * 4.4482216152605 / 0.0254, rel=1e-14)
    assert p1["inertias"][0] == pytest.approx(0.198 * 4.4482216152605 * 0.0254, rel=1e-14)
    assert p1["g"] == pytest.approx(9.80665, rel=1e-4)
    assert p1["L2"] == pytest.approx(13.44 * IN, rel=1e-14)
    assert p1["zr"] == pytest.approx(-0.88 * IN, rel=1e-14)
    q, qd = state1
    assert q[layout.TH4] == pytest.approx(np.radians(149.5))
    assert q[layout.THN] == pytest.approx(np.radians(89.5))
    assert q[layout.LN] == pytest.approx(3.28 * IN)
    assert not qd.any()
    arr = lo.params_to_array(p1, layout)
    back = lo.params_from_array(arr, layout)
    assert back.keys() == p1.keys()
    np.testing.assert_array_equal(lo.params_to_array(back, layout), arr)


def test_example_1_initial_geometry(p1, state1):
    pts = lo.oracle_points(p1, state1[0])
    np.testing.assert_allclose(pts["c4"] / IN, [18.13, -9.82], atol=0.01)
    np.testing.assert_allclose(pts["j5"] / IN, [18.82, -9.41], atol=0.01)
    assert np.linalg.norm(pts["j1"] - pts["j2"]) / IN == pytest.approx(3.28, abs=1e-12)
    np.testing.assert_allclose(pts["c2"] / IN, [12.2, -21.4], atol=1e-12)
    np.testing.assert_allclose(pts["j7"], pts["j9"], atol=1e-15)   # shoulder at rest


def test_link_lengths_at_random_states():
    rng = np.random.default_rng(11)
    p = random_params(lo.params_from_deck(mvma2d.load_deck(DECKS / "tutorial_example_1.dat")), rng)
    for _ in range(10):
        q, _qd = random_state(rng)
        P = lo.oracle_points(p, q)
        d = {k: np.linalg.norm(P[a] - P[b]) for k, (a, b) in {
            "Ln": ("j1", "j2"), "L2": ("j2", "j3"), "L3": ("j3", "j4"), "L4": ("j4", "j5"),
            "L5": ("j5", "j6"), "L7": ("j7", "j8"), "d3": ("j3", "c3"), "d4": ("j4", "c4"),
            "d5": ("j5", "c5"), "d6": ("j6", "c6"), "d7": ("j7", "c7"), "d8": ("j8", "c8"),
            "l2": ("c2", "j2")}.items()}
        for k, v in d.items():
            want = q[layout.LN] if k == "Ln" else p[k]
            assert v == pytest.approx(want, rel=1e-12), k
        assert np.linalg.norm(P["c1"] - P["j1"]) == pytest.approx(np.hypot(p["l1"], p["C"]))
        assert np.linalg.norm(P["j9"] - P["c2"]) == pytest.approx(np.hypot(p["xr"], p["zr"]))
        assert np.linalg.norm(P["j7"] - P["j9"]) == pytest.approx(np.hypot(q[layout.XS], q[layout.ZS]))


def test_mass_matrix_symmetric_positive_definite(p1, state1):
    rng = np.random.default_rng(1)
    states = [state1[0]] + [random_state(rng)[0] for _ in range(N_STATES)]
    for q in states:
        M = lo.oracle_mass_matrix(p1, q)
        assert M.shape == (14, 14)
        np.testing.assert_array_equal(M, M.T)
        assert np.linalg.eigvalsh(M).min() > 0.0
        np.linalg.cholesky(M)


def test_mass_matrix_is_hessian_of_kinetic_energy(p1):
    rng = np.random.default_rng(2)
    for _ in range(5):
        q, qd = random_state(rng)
        M = lo.oracle_mass_matrix(p1, q)
        H = polarized_hessian(lambda v, q=q: kinetic(p1, q, v))
        assert rel(H, M) < 1e-12
        assert kinetic(p1, q, qd) == pytest.approx(0.5 * qd @ M @ qd, rel=1e-12)


def test_kinetic_energy_from_point_velocities(p1):
    """T rebuilt from finite-difference velocities of oracle_points (independent of the T expression)."""
    rng = np.random.default_rng(3)
    eps = 1e-6
    for _ in range(5):
        q, qd = random_state(rng)
        plus, minus = lo.oracle_points(p1, q + eps * qd), lo.oracle_points(p1, q - eps * qd)
        T = sum(0.5 * m * np.sum(((plus[k] - minus[k]) / (2 * eps)) ** 2)
                for k, m in lo.mass_points(p1))
        T += 0.5 * float(np.dot(p1["inertias"], qd[layout.TH1:layout.TH1 + 8] ** 2))
        assert kinetic(p1, q, qd) == pytest.approx(T, rel=1e-7)


def test_bias_matches_christoffel_symbols_of_mass_matrix(p1):
    """h_i = sum_jk (dM_ij/dq_k - 1/2 dM_jk/dq_i) qd_j qd_k, dM/dq by central differences."""
    rng = np.random.default_rng(4)
    eps = 1e-6
    for _ in range(4):
        q, qd = random_state(rng)
        dM = np.empty((lo.NQ, lo.NQ, lo.NQ))          # dM[:, :, k] = dM/dq_k
        for k in range(lo.NQ):
            dq = np.zeros(lo.NQ)
            dq[k] = eps
            dM[:, :, k] = (lo.oracle_mass_matrix(p1, q + dq) - lo.oracle_mass_matrix(p1, q - dq)) / (2 * eps)
        h = np.einsum("ijk,j,k->i", dM, qd, qd) - 0.5 * np.einsum("jki,j,k->i", dM, qd, qd)
        assert rel(lo.oracle_bias(p1, q, qd), h) < 1e-7


def test_bias_is_quadratic_in_rates(p1):
    rng = np.random.default_rng(5)
    q, qd = random_state(rng)
    np.testing.assert_array_equal(lo.oracle_bias(p1, q, np.zeros(lo.NQ)), np.zeros(lo.NQ))
    h = lo.oracle_bias(p1, q, qd)
    assert rel(lo.oracle_bias(p1, q, 3.0 * qd), 9.0 * h) < 1e-12
    assert rel(lo.oracle_bias(p1, q, -qd), h) < 1e-12


def test_gravity_is_minus_gradient_of_potential(p1):
    rng = np.random.default_rng(6)
    eps = 1e-6
    for _ in range(4):
        q, qd = random_state(rng)
        grad = np.empty(lo.NQ)
        for k in range(lo.NQ):
            dq = np.zeros(lo.NQ)
            dq[k] = eps
            grad[k] = (lo.oracle_energy(p1, q + dq, qd)[1] - lo.oracle_energy(p1, q - dq, qd)[1]) / (2 * eps)
        Qg = lo.oracle_gravity(p1, q)
        assert rel(Qg, -grad) < 1e-8
        total = sum(m for _k, m in lo.mass_points(p1))
        assert Qg[layout.Z2] == pytest.approx(total * p1["g"], rel=1e-13)
        assert Qg[layout.X2] == 0.0


def test_energy_is_conserved_with_gravity(p1, state1):
    rng = np.random.default_rng(7)
    q0 = state1[0]
    qd0 = moderate_velocities(rng)
    sol = integrate(p1, q0, qd0)
    E = np.array([sum(lo.oracle_energy(p1, y[:lo.NQ], y[lo.NQ:])) for y in sol.y.T])
    T0 = lo.oracle_energy(p1, q0, qd0)[0]
    assert T0 > 1.0                                      # the test really moves the linkage
    assert np.abs(E - E[0]).max() / abs(E[0]) < 1e-8
    # the motion is not trivial: kinetic and potential energy trade
    V = np.array([lo.oracle_energy(p1, y[:lo.NQ], y[lo.NQ:])[1] for y in sol.y.T])
    assert np.ptp(V) > 1e-3 * abs(E[0])


def test_momentum_is_conserved_without_gravity(p1, state1):
    p0 = dict(p1, g=0.0)
    rng = np.random.default_rng(8)
    q0 = state1[0]
    qd0 = moderate_velocities(rng)
    sol = integrate(p0, q0, qd0)
    P = np.array([linear_momentum(p0, y[:lo.NQ], y[lo.NQ:]) for y in sol.y.T])
    L = np.array([angular_momentum(p0, y[:lo.NQ], y[lo.NQ:]) for y in sol.y.T])
    E = np.array([sum(lo.oracle_energy(p0, y[:lo.NQ], y[lo.NQ:])) for y in sol.y.T])
    scale = np.linalg.norm(P[0])
    assert scale > 0.1
    assert np.abs(P - P[0]).max() / scale < 1e-7
    assert np.abs(L - L[0]).max() / abs(L[0]) < 1e-7
    assert np.abs(E - E[0]).max() / abs(E[0]) < 1e-8


def test_applied_forces_enter_the_accelerations(p1, state1):
    q = state1[0]
    rng = np.random.default_rng(9)
    qd = moderate_velocities(rng)
    Qa = rng.normal(size=lo.NQ)
    M = lo.oracle_mass_matrix(p1, q)
    qdd = lo.oracle_accelerations(p1, q, qd, Qa)
    lhs = M @ qdd + lo.oracle_bias(p1, q, qd)
    assert rel(lhs, lo.oracle_gravity(p1, q) + Qa) < 1e-12


# --------------------------------------------------------------------------
# the numba kernel against the oracle (skips until the kernel exists)
# --------------------------------------------------------------------------

def kernel():
    cl = pytest.importorskip("mvma2d.core.linkage")
    missing = [name for name in ("mass_matrix", "gravity_forces") if not hasattr(cl, name)]
    if missing:
        pytest.skip(f"mvma2d.core.linkage has no {', '.join(missing)} yet")
    return cl


def kernel_eval(cl, params, q, qd):
    M = np.zeros((lo.NQ, lo.NQ))
    h = np.zeros(lo.NQ)
    Qg = np.zeros(lo.NQ)
    q = np.ascontiguousarray(q, dtype=np.float64)
    qd = np.ascontiguousarray(qd, dtype=np.float64)
    cl.mass_matrix(params, q, qd, M, h)
    cl.gravity_forces(params, q, Qg)
    return M, h, Qg


def packed_linkage(deck):
    from mvma2d.pack import pack

    model = pack(deck)
    if not hasattr(model, "linkage"):
        pytest.skip("mvma2d.pack.Model has no linkage array yet")
    return np.ascontiguousarray(model.linkage, dtype=np.float64)


def parameter_set(name, deck):
    """(kernel params array, oracle dict) for a named parameter set."""
    if name == "example1-pack":
        arr = packed_linkage(deck)
        return arr, lo.params_from_deck(deck)
    if name == "example1-layout":
        p = lo.params_from_deck(deck)
        return lo.params_to_array(p, layout), p
    if name == "random-params":
        p = random_params(lo.params_from_deck(deck), np.random.default_rng(12))
        return lo.params_to_array(p, layout), p
    raise ValueError(name)


PARAMETER_SETS = ["example1-pack", "example1-layout", "random-params"]


def test_packed_linkage_matches_oracle_conversion(deck):
    arr = packed_linkage(deck)
    want = lo.params_to_array(lo.params_from_deck(deck), layout)
    assert arr.shape == (layout.N_LINKAGE,)
    physical = np.arange(layout.N_LINKAGE) != layout.P_MATRIX_BOUND  # a solver control, not physics
    np.testing.assert_allclose(arr[physical], want[physical], rtol=1e-12, atol=0.0)
    assert arr[layout.P_MATRIX_BOUND] == deck.controls.matrix_error_bound


@pytest.mark.parametrize("which", PARAMETER_SETS)
def test_kernel_matches_oracle_at_random_states(which, deck):
    cl = kernel()
    params, p = parameter_set(which, deck)
    rng = np.random.default_rng(20)
    states = [lo.initial_state_from_deck(deck)] + [random_state(rng) for _ in range(N_STATES)]
    for n, (q, qd) in enumerate(states):
        M, h, Qg = kernel_eval(cl, params, q, qd)
        Mo = lo.oracle_mass_matrix(p, q)
        Qgo = lo.oracle_gravity(p, q)
        assert rel(M, Mo) < 1e-9, f"state {n}: M"
        assert rel(Qg, Qgo) < 1e-9, f"state {n}: Q_gravity"
        if np.any(qd):
            ho = lo.oracle_bias(p, q, qd)
            assert rel(h, ho) < 1e-9, f"state {n}: h"
        else:
            assert np.abs(h).max() <= 1e-12 * np.linalg.norm(Mo), f"state {n}: h at rest"
        qdd = np.linalg.solve(M, Qg - h)
        qddo = lo.oracle_accelerations(p, q, qd)
        assert rel(qdd, qddo) < 1e-9, f"state {n}: qdd"


@pytest.mark.parametrize("which", ["example1-layout", "random-params"])
def test_kernel_mass_matrix_is_hessian_of_oracle_kinetic_energy(which, deck):
    cl = kernel()
    params, p = parameter_set(which, deck)
    rng = np.random.default_rng(21)
    for _ in range(5):
        q, qd = random_state(rng)
        M, _h, _Qg = kernel_eval(cl, params, q, qd)
        H = polarized_hessian(lambda v, q=q: kinetic(p, q, v))
        assert rel(M, H) < 1e-9
