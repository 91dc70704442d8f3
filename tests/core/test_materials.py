"""Tests of the Module 6 contact-material kernels and their packing from a deck."""

import math
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

from mvma2d.core import materials as cm
from mvma2d.core.materials import (
    CURVE_POLYNOMIAL,
    CURVE_TABLE,
    MAT_BREAKDOWN_START,
    MAT_EPSILON,
    MAT_G,
    MAT_R,
    MAT_RIGID,
    MAT_SLOPE,
    MAT_SPIKE,
    MAT_STATIC,
    MAT_YIELD,
    MST_ENERGY,
    MST_HYSTERETIC,
    MST_INCOMPATIBLE,
    MST_MAX,
    MST_SPIKE_LOST,
    MST_WIDTH,
    N_CURVE,
    N_MATERIAL,
    N_MATERIAL_STATE,
    absorbed_energy,
    breakdown_force,
    curve_value,
    loading_energy,
    material_force,
    material_update,
    restored_energy,
    shared_deformation,
    spike_force,
    static_force,
    static_integral,
    unloading_curve,
    unloading_force,
)
from mvma2d.deck.model import Curve, Deck, Material, ThreeBeltSystem
from mvma2d.deck.validate import validate
from mvma2d.pack import pack_materials, shared_controls

IN = 0.0254                # [m]
LB = 4.4482216152605       # [N]
# Kernel against closed form: a few dozen operations (Horner, interpolation,
# the 4-point Gauss rule, unit factors) -> 1e-12 relative is thousands of ulp.
ROUND_OFF = 1e-12
# scipy's quad on a piecewise-smooth integrand with its kinks given as
# breakpoints reaches ~1e-13 relative; 1e-9 leaves a wide margin.
QUAD = 1e-9


class Mats:
    """Hand-built material arrays: curves as (kind, power, [(x, y)]), materials as dicts."""

    def __init__(self):
        self.curves, self.points, self.rows = [], [], []

    def curve(self, kind, power, pts):
        self.curves.append([kind, len(self.points), len(pts), power])
        self.points.extend(pts)
        return len(self.curves) - 1

    def table(self, *pts):
        return self.curve(CURVE_TABLE, 0, list(pts))

    def poly(self, *coeffs, power=1):
        return self.curve(CURVE_POLYNOMIAL, power, [(0.0, c) for c in coeffs])

    def material(self, static=-1, spike=-1, g=-1, r=-1, **kw):
        row = np.zeros(N_MATERIAL)
        row[[MAT_STATIC, MAT_SPIKE, MAT_G, MAT_R]] = static, spike, g, r
        for k, v in kw.items():
            row[getattr(cm, "MAT_" + {"yield_deflection": "yield"}.get(k, k).upper())] = v
        self.rows.append(row)
        return len(self.rows) - 1

    def arrays(self):
        return (np.array(self.rows), np.array(self.curves, dtype=float).reshape(-1, N_CURVE),
                np.array(self.points, dtype=float).reshape(-1, 2))


class Element:
    """One element's material and path state, for readable tests."""

    def __init__(self, mats, m):
        self.a, self.c, self.p = mats.arrays()
        self.m = m
        self.state = np.zeros((1, N_MATERIAL_STATE))

    def force(self, d):
        return material_force(self.a, self.m, self.c, self.p, d, self.state, 0)

    def static(self, d):
        return static_force(self.a, self.m, self.c, self.p, d)

    def load(self, *ds):
        for d in ds:
            material_update(self.a, self.m, self.c, self.p, d, self.state, 0)

    def energy(self, d):
        return loading_energy(self.a, self.m, self.c, self.p, d)

    @property
    def omega(self):
        return self.state[0, MST_MAX] - self.state[0, MST_WIDTH]

    def restored_quad(self):
        """Area under the unloading curve, by quadrature (independent of restored_energy)."""
        x = self.state[0, MST_MAX]
        brk = [b for b in (self.omega,) if 0 < b < x]
        return quad(self.force, 0.0, x, points=brk or None, epsabs=0, epsrel=1e-12, limit=200)[0]


def linear_material(k, g=None, r=None, **kw):
    mats = Mats()
    gi = mats.poly(g, power=0) if g is not None else -1
    ri = mats.poly(r, power=0) if r is not None else -1
    return Element(mats, mats.material(mats.poly(k), g=gi, r=ri, **kw))


# ---------------------------------------------------------------------------
# loading curves
# ---------------------------------------------------------------------------


def test_tabular_loading_by_hand():
    mats = Mats()
    c = mats.table((0.0, 0.0), (0.01, 100.0), (0.03, 500.0), (0.05, 400.0))
    el = Element(mats, mats.material(c))
    assert el.static(0.005) == pytest.approx(50.0, rel=ROUND_OFF)
    assert el.static(0.02) == pytest.approx(300.0, rel=ROUND_OFF)   # 100 + .01 * 400/.02
    assert el.static(0.04) == pytest.approx(450.0, rel=ROUND_OFF)
    assert el.static(0.01) == 100.0 and el.static(0.03) == 500.0
    assert el.static(0.2) == 400.0                                   # held beyond the end
    assert el.force(0.0) == 0.0 and el.force(-1.0) == 0.0            # no contact
    # area by trapezoids: .5 + 6 + 9 = 15.5 J, plus 400 N held for .05 m beyond
    assert el.energy(0.05) == pytest.approx(15.5, rel=ROUND_OFF)
    assert el.energy(0.1) == pytest.approx(35.5, rel=ROUND_OFF)


def test_polynomial_loading_and_ratio_curves_by_hand():
    mats = Mats()
    c = mats.poly(2.0e4, -1.0e5, 3.0e6)              # 2e4 d - 1e5 d^2 + 3e6 d^3 [N]
    g = mats.poly(0.1, 5.0, power=0)                 # .1 + 5 d
    el = Element(mats, mats.material(c, g=g))
    d = 0.02
    assert el.static(d) == pytest.approx(2e4 * d - 1e5 * d**2 + 3e6 * d**3, rel=ROUND_OFF)
    assert curve_value(el.c, el.p, g, d) == pytest.approx(0.2, rel=ROUND_OFF)
    assert curve_value(el.c, el.p, -1, d) == 0.0     # no curve
    exact = 1e4 * d**2 - 1e5 * d**3 / 3 + 3e6 * d**4 / 4
    assert el.energy(d) == pytest.approx(exact, rel=ROUND_OFF)


def test_breakdown_between_delta_d_and_delta_f():
    mats = Mats()
    # points beyond delta_D = .03 (the 2000 N one) must be ignored
    c = mats.table((0.0, 0.0), (0.02, 400.0), (0.04, 600.0), (0.06, 2000.0))
    el = Element(mats, mats.material(c, breakdown_start=0.03, breakdown_end=0.05))
    assert el.static(0.03) == pytest.approx(500.0, rel=ROUND_OFF)
    assert el.static(0.04) == pytest.approx(250.0, rel=ROUND_OFF)   # halfway down the line
    assert el.static(0.045) == pytest.approx(125.0, rel=ROUND_OFF)
    assert el.static(0.05) == 0.0 and el.static(0.1) == 0.0
    # energy: 4 + 4.5 (to .03) + 500 * .02 / 2 (the triangle) = 13.5 J
    assert el.energy(0.1) == pytest.approx(13.5, rel=ROUND_OFF)
    # a delta_F at or before delta_D drops the force to zero just past delta_D
    el2 = Element(mats, mats.material(c, breakdown_start=0.03, breakdown_end=0.0))
    assert el2.static(0.03) == pytest.approx(500.0) and el2.static(0.0301) == 0.0
    # loaded through the whole breakdown the element is broken: no force on reloading
    g = mats.poly(0.2, power=0)
    el = Element(mats, mats.material(c, g=g, r=g, breakdown_start=0.03, breakdown_end=0.05))
    el.load(0.02, 0.04, 0.06)
    assert el.force(0.03) == 0.0 and el.force(0.07) == 0.0


def test_loading_energy_with_saturation_crossings_against_quad():
    # a polynomial crossing F_sat inside a panel, then breakdown below F_sat
    mats = Mats()
    c = mats.poly(3e4, 0.0, -2e7)                  # peak 3e4 d - 2e7 d^3: max at d = .0224
    el = Element(mats, mats.material(c, saturation=350.0, breakdown_start=0.03, breakdown_end=0.04))
    kinks = [0.03]
    for d in (0.01, 0.02, 0.025, 0.035, 0.05):
        ref = quad(el.static, 0.0, d, points=[k for k in kinks if k < d] or None, epsabs=0,
                   epsrel=1e-13, limit=200)[0]
        assert el.energy(d) == pytest.approx(ref, rel=QUAD)
    # the integral over [a, b] is additive (the update accumulates it step by step)
    total = sum(static_integral(el.a, el.m, el.c, el.p, a, b)
                for a, b in zip(np.linspace(0, 0.05, 8)[:-1], np.linspace(0, 0.05, 8)[1:]))
    assert total == pytest.approx(el.energy(0.05), rel=ROUND_OFF)


# ---------------------------------------------------------------------------
# unloading and reloading
# ---------------------------------------------------------------------------


def ratio_table_material():
    """Table loading with tabular G and R, turnarounds in the quadratic and power regimes."""
    mats = Mats()
    c = mats.table((0.0, 0.0), (0.01, 300.0), (0.03, 600.0), (0.06, 1500.0))
    g = mats.table((0.0, 0.0), (0.01, 0.1), (0.06, 0.4))
    r = mats.table((0.0, 0.8), (0.06, 0.1))
    return Element(mats, mats.material(c, g=g, r=r, yield_deflection=0.002))


@pytest.mark.parametrize("xmax", [0.005, 0.012, 0.02, 0.035, 0.05])
def test_unloading_permanent_set_and_restored_energy(xmax):
    el = ratio_table_material()
    el.load(*np.linspace(0.0, xmax, 7))
    g = curve_value(el.c, el.p, int(el.a[0, MAT_G]), xmax)
    r = curve_value(el.c, el.p, int(el.a[0, MAT_R]), xmax)
    a_l = quad(el.static, 0, xmax, points=[x for x in (0.01, 0.03) if x < xmax] or None)[0]
    assert el.state[0, MST_ENERGY] == pytest.approx(a_l, rel=QUAD)
    assert el.state[0, MST_INCOMPATIBLE] == 0.0
    omega = g * xmax
    assert el.omega == pytest.approx(omega, rel=ROUND_OFF)
    # permanent set: no force below omega, force above it, F at the turnaround
    assert el.force(omega * (1 - 1e-9)) == 0.0
    assert el.force(omega + 0.3 * (xmax - omega)) > 0.0
    assert el.force(xmax) == pytest.approx(el.static(xmax), rel=ROUND_OFF)
    # restored energy R A_L, integrated by quad from the force kernel itself
    assert el.restored_quad() == pytest.approx(r * a_l, rel=QUAD)
    assert restored_energy(el.state, 0) == pytest.approx(r * a_l, rel=QUAD)
    assert absorbed_energy(el.state, 0) == pytest.approx((1 - r) * a_l, rel=QUAD)
    # where the quadratic applies (1/3 <= R A_L / (F w) <= 1/2) it is THE quadratic
    # q(x) = c0 + c1 x + c2 x^2 with q(omega) = 0, q(X) = F, int q = R A_L: solve for it
    f, w = el.static(xmax), xmax - omega
    ratio = r * a_l / (f * w)
    if 1 / 3 <= ratio <= 1 / 2:
        lhs = [[1, omega, omega**2], [1, xmax, xmax**2],
               [w, (xmax**2 - omega**2) / 2, (xmax**3 - omega**3) / 3]]
        coef = np.linalg.solve(lhs, [0.0, f, r * a_l])
        for x in np.linspace(omega, xmax, 9):
            assert el.force(x) == pytest.approx(np.polyval(coef[::-1], x), rel=1e-9, abs=1e-9 * f)


def test_unloading_regimes_are_both_exercised():
    """The parametrized cases above cover the quadratic and the power form."""
    seen = set()
    for xmax in (0.012, 0.05):
        el = ratio_table_material()
        el.load(xmax)
        seen.add(el.state[0, cm.MST_POWER] == 2.0)
    assert seen == {True, False}


def test_elastic_below_yield_and_without_ratio_curves():
    el = ratio_table_material()
    el.load(0.0015)                                  # below delta_C = .002
    assert el.state[0, MST_HYSTERETIC] == 0.0
    assert el.force(0.001) == pytest.approx(el.static(0.001), rel=ROUND_OFF)
    assert absorbed_energy(el.state, 0) == 0.0
    el2 = linear_material(1e4)                       # no ratio curves at all
    el2.load(0.05)
    assert el2.force(0.02) == pytest.approx(200.0, rel=ROUND_OFF)


@settings(max_examples=60, deadline=None)
@given(g=st.floats(0.0, 0.95), r=st.floats(0.0, 1.0), xmax=st.floats(1e-3, 0.1),
       k2=st.floats(-4e4, 4e5))
def test_linear_material_g_r_rule(g, r, xmax, k2):
    """Slide 6-2-11: for a constant-stiffness curve R <= 1 - G is the compatibility condition."""
    el = linear_material(1e4, g=g, r=r, yield_deflection=0.0)
    el.load(xmax)
    assert el.omega == pytest.approx(g * xmax, rel=1e-9, abs=1e-15)
    incompatible = el.state[0, MST_INCOMPATIBLE] == 1.0
    if r > (1 - g) * (1 + 1e-6):
        assert incompatible
    if r < (1 - g) * (1 - 1e-6):
        assert not incompatible
        a_l = 1e4 * xmax**2 / 2
        assert restored_energy(el.state, 0) == pytest.approx(r * a_l, rel=1e-9, abs=1e-12 * a_l)
    # whatever the regime the curve is monotonic and ends at F
    xs = np.linspace(0, xmax, 41)
    fs = [el.force(x) for x in xs]
    assert all(b >= a for a, b in zip(fs, fs[1:]))
    assert fs[-1] == pytest.approx(1e4 * xmax, rel=ROUND_OFF)


def test_incompatible_g_r_falls_back_to_straight_line():
    # linear loading: R <= 1 - G; G = .6, R = .9 is incompatible
    el = linear_material(1e4, g=0.6, r=0.9)
    el.load(0.01, 0.02)
    assert el.state[0, MST_INCOMPATIBLE] == 1.0
    # straight line from (.02, 200 N) to omega = .012
    assert el.force(0.016) == pytest.approx(100.0, rel=ROUND_OFF)
    assert el.force(0.012) == 0.0
    # restores C = (X - omega) F / 2 = .8 J, not R A_L = .9 J
    assert el.restored_quad() == pytest.approx(0.8, rel=QUAD)
    assert restored_energy(el.state, 0) == pytest.approx(0.8, rel=ROUND_OFF)
    # the flag is a warning: it stays once set
    hyst, f, w, p, n, bad = unloading_curve(el.a, 0, el.c, el.p, 0.03, 4.5)
    assert hyst and bad and p == 1.0


def test_reloading_from_partly_unloaded_state():
    el = ratio_table_material()
    el.load(0.01, 0.02, 0.03)
    xmax, f = 0.03, el.static(0.03)
    before = el.state.copy()
    el.load(0.025, 0.02)                     # unloading: the history does not change
    assert np.array_equal(el.state, before)
    down = [el.force(x) for x in (0.02, 0.025, 0.029)]
    el.load(0.025, 0.029)                    # reloading below X: same curve back up
    assert [el.force(x) for x in (0.02, 0.025, 0.029)] == down
    assert el.force(xmax) == pytest.approx(f, rel=ROUND_OFF)
    assert el.force(0.04) == pytest.approx(el.static(0.04), rel=ROUND_OFF)   # continues on the loading curve
    el.load(0.04)
    assert el.state[0, MST_MAX] == 0.04
    assert el.force(0.035) < el.static(0.035)


# ---------------------------------------------------------------------------
# saturation
# ---------------------------------------------------------------------------


def test_saturation_with_unloading_slope_beta():
    el = linear_material(1e4, g=0.3, r=0.2, saturation=150.0, slope=5e4)
    assert el.static(0.01) == pytest.approx(100.0) and el.static(0.03) == 150.0
    el.load(0.01, 0.02, 0.03)
    # line of slope beta from (.03, 150): zero at .03 - 150/5e4 = .027
    assert el.force(0.029) == pytest.approx(100.0, rel=1e-9)
    assert el.force(0.027 - 1e-9) == 0.0
    assert restored_energy(el.state, 0) == pytest.approx(150 * 0.003 / 2, rel=1e-9)
    # A_L: 1e4 * .015^2 / 2 + 150 * .015 = 3.375 J
    assert el.state[0, MST_ENERGY] == pytest.approx(3.375, rel=ROUND_OFF)
    el.load(0.028)
    assert el.force(0.03) == pytest.approx(150.0) and el.force(0.05) == 150.0   # reload, then plastic


def test_saturation_with_g_ratio_line():
    el = linear_material(1e4, g=0.4, r=0.2, saturation=150.0, slope=0.0)
    el.load(0.03)
    # straight line from (.03, 150 N) to omega = .4 * .03 = .012
    assert el.force(0.021) == pytest.approx(75.0, rel=1e-9)
    assert el.force(0.012) == 0.0
    assert el.state[0, MST_INCOMPATIBLE] == 0.0


def test_beta_line_reaching_zero_deflection_above_zero_force():
    el = linear_material(1e4, saturation=100.0, slope=1e3)   # F_sat / beta = .1 > X
    el.load(0.02)
    assert el.force(1e-9) == pytest.approx(100.0 - 1e3 * 0.02, rel=1e-6)
    assert restored_energy(el.state, 0) == pytest.approx(el.restored_quad(), rel=QUAD)


# ---------------------------------------------------------------------------
# inertial spike
# ---------------------------------------------------------------------------


def spike_material(**kw):
    mats = Mats()
    c = mats.poly(1e4)                                           # 1e4 d [N], elastic (no G, R)
    sp = mats.table((0.0, 0.0), (0.01, 300.0), (0.03, 0.0))     # peak at delta_A = .01
    return Element(mats, mats.material(c, spike=sp, spike_peak=0.01, spike_cutoff=0.03, **kw))


def test_spike_added_on_first_loading_and_lost_past_delta_a():
    el = spike_material()
    assert el.force(0.005) == pytest.approx(50 + 150, rel=ROUND_OFF)
    assert el.force(0.02) == pytest.approx(200 + 150, rel=ROUND_OFF)
    assert el.force(0.04) == pytest.approx(400, rel=ROUND_OFF)          # zero beyond delta_B
    el.load(0.008)                                                      # not past delta_A
    assert el.state[0, MST_SPIKE_LOST] == 0.0
    assert el.force(0.004) == pytest.approx(40 + 120, rel=ROUND_OFF)   # still on the combined curve
    el.load(0.012)                                                      # past delta_A: lost
    assert el.state[0, MST_SPIKE_LOST] == 1.0
    assert el.force(0.005) == pytest.approx(50, rel=ROUND_OFF)          # static curve only
    assert el.force(0.011) == pytest.approx(110, rel=ROUND_OFF)
    # fresh loading beyond X (.012) is still on the combined curve until delta_B
    assert el.force(0.02) == pytest.approx(200 + 150, rel=ROUND_OFF)
    assert spike_force(el.a, 0, el.c, el.p, 0.03) == 0.0


def test_saturation_limits_only_the_static_part():
    el = spike_material(saturation=60.0)
    assert el.force(0.005) == pytest.approx(50 + 150, rel=ROUND_OFF)
    assert el.force(0.01) == pytest.approx(60 + 300, rel=ROUND_OFF)
    assert el.force(0.02) == pytest.approx(60 + 150, rel=ROUND_OFF)


# ---------------------------------------------------------------------------
# shared deformation
# ---------------------------------------------------------------------------


def shared(el1, el2, d, *, guess=-1.0, k=0.0, largest=0.2 * IN, smallest=0.05 * IN, limit=10):
    mats, curves, points = el1.a, el1.c, el1.p
    return shared_deformation(mats, curves, points, el1.m, el1.state, 0, el2.m, el2.state, 0, d,
                              guess, k, largest, smallest, limit)


def pair(*specs):
    """Elements whose materials share one set of arrays; each spec makes a row from a Mats."""
    mats = Mats()
    ms = [spec(mats) for spec in specs]
    return [Element(mats, m) for m in ms]


def test_rigid_elements():
    rigid, soft = pair(lambda M: M.material(rigid=1.0),
                       lambda M: M.material(M.poly(1e4), epsilon=1.0))
    assert rigid.force(0.01) == 0.0
    assert shared(rigid, soft, 0.01) == (0.0, 0.01, pytest.approx(100.0), True)
    assert shared(soft, rigid, 0.01) == (0.01, 0.0, pytest.approx(100.0), True)
    d1, d2, f, ok = shared(rigid, rigid, 0.01, k=1e5 * LB / IN)
    assert (d1, d2, ok) == (0.005, 0.005, True)
    assert f == pytest.approx(1e5 * LB / IN * 0.01, rel=ROUND_OFF)
    assert shared(soft, soft, 0.0) == (0.0, 0.0, 0.0, True)


def hand_deck(epsilon=1.0):
    """README fact 6: the seat cushion polynomial and the hip circle table, English units."""
    deck = Deck()
    deck.materials["SEAT"] = Material(family="region", force_epsilon=epsilon, static_curve="SPOLY",
                                      breakdown_start=100.0, breakdown_end=101.0)
    deck.materials["HIPMATL"] = Material(family="ellipse", force_epsilon=5.0, static_curve="HTAB",
                                         ratio_curve="HGR")
    deck.curves["SPOLY"] = Curve("region", "static", polynomial=[88.45, -33.0, 9.36])
    deck.curves["HTAB"] = Curve("ellipse", "static", points=[[0, 0], [0.5, 10], [1.0, 1000]])
    deck.ratio_curves["HGR"] = [Curve("ellipse", "g_ratio", polynomial=[0.1]),
                                Curve("ellipse", "r_ratio", points=[[0, 1.0], [1.0, 0.3]])]
    return deck


def test_readme_fact_6_shared_deflection_through_the_deck():
    deck = hand_deck()
    ma = pack_materials(deck)
    seat, hip = ma.rows["SEAT"], ma.rows["HIPMATL"]
    # exact components: the cubic's real root and the table's linear piece
    roots = np.roots([9.36, -33.0, 88.45, -91.8])
    d_seat = float(roots[np.abs(roots.imag) < 1e-9].real[0])
    d_hip = 0.5 + (91.8 - 10.0) * 0.5 / 990.0
    ctl = shared_controls(deck.controls)
    state = np.zeros((2, N_MATERIAL_STATE))
    d1, d2, f, ok = shared_deformation(ma.materials, ma.curves, ma.points, seat, state, 0, hip, state, 1,
                                       (d_seat + d_hip) * IN, -1.0, 0.0, ctl.largest, ctl.smallest,
                                       ctl.limit)
    assert ok
    # balanced within eps = min(1, 5) = 1 lb; the slopes there are 53.3 and 1980 lb/in, so each
    # component is within 1/2033 = .0005 in of the exact one, and the printed values are rounded
    # to .001 in: .002 in covers both
    assert d1 / IN == pytest.approx(1.533, abs=0.002)
    assert d2 / IN == pytest.approx(0.541, abs=0.002)
    assert (d1 + d2) / IN == pytest.approx(2.074, abs=0.002)
    assert d1 / IN == pytest.approx(d_seat, abs=5e-4)
    assert f / LB == pytest.approx(91.8, abs=1.0)
    f1 = material_force(ma.materials, seat, ma.curves, ma.points, d1, state, 0)
    f2 = material_force(ma.materials, hip, ma.curves, ma.points, d2, state, 1)
    assert abs(f1 - f2) <= 1.0 * LB


def test_pack_materials_units_rows_and_rigid_row():
    deck = hand_deck()
    ma = pack_materials(deck, "ellipse")
    assert set(ma.rows) == {"HIPMATL", ""}
    hip, rigid = ma.rows["HIPMATL"], ma.rows[""]
    assert ma.materials[rigid, MAT_RIGID] == 1.0 and ma.materials[hip, MAT_RIGID] == 0.0
    assert ma.materials[hip, MAT_EPSILON] == pytest.approx(5 * LB, rel=ROUND_OFF)
    d = 0.75 * IN
    assert static_force(ma.materials, hip, ma.curves, ma.points, d) == pytest.approx(505 * LB, rel=ROUND_OFF)
    assert curve_value(ma.curves, ma.points, int(ma.materials[hip, MAT_G]), d) == pytest.approx(0.1)
    assert curve_value(ma.curves, ma.points, int(ma.materials[hip, MAT_R]), d) == pytest.approx(0.475)
    seat_deck = pack_materials(deck, "region")
    s = seat_deck.rows["SEAT"]
    x = 1.2
    lbs = 88.45 * x - 33 * x**2 + 9.36 * x**3
    assert static_force(seat_deck.materials, s, seat_deck.curves, seat_deck.points, x * IN) == \
        pytest.approx(lbs * LB, rel=ROUND_OFF)
    assert seat_deck.materials[s, MAT_BREAKDOWN_START] == pytest.approx(100 * IN)
    assert seat_deck.materials[s, MAT_G] == -1.0          # no ratio curves: elastic


def test_pack_and_validate_agree_on_incompatible_g_r():
    deck = hand_deck()
    deck.materials["BAD"] = Material(family="region", static_curve="LIN", ratio_curve="BGR",
                                     breakdown_start=4.0, breakdown_end=5.0)
    deck.curves["LIN"] = Curve("region", "static", polynomial=[100.0])
    deck.ratio_curves["BGR"] = [Curve("region", "g_ratio", polynomial=[0.6]),
                                Curve("region", "r_ratio", polynomial=[0.5])]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        issues = validate(deck)
    assert any("BAD" in i.message and "incompatible" in i.message for i in issues)
    assert not any("SEAT" in i.message and "incompatible" in i.message for i in issues)
    ma = pack_materials(deck)
    state = np.zeros((1, N_MATERIAL_STATE))
    material_update(ma.materials, ma.rows["BAD"], ma.curves, ma.points, 2.0 * IN, state, 0)
    assert state[0, MST_INCOMPATIBLE] == 1.0


monotone = st.one_of(
    st.tuples(st.just("poly"), st.floats(1e3, 1e6), st.floats(0.0, 1e7), st.floats(0.0, 1e9)),
    st.tuples(st.just("table"), st.lists(st.floats(1e2, 1e5), min_size=1, max_size=5),
              st.floats(1e-3, 0.03), st.just(0.0)),
)


def make(mats, spec, eps):
    kind, a, b, c = spec
    if kind == "poly":
        return mats.material(mats.poly(a, b, c), epsilon=eps)
    pts, x, y = [(0.0, 0.0)], 0.0, 0.0
    for slope in a:                      # increasing segments of width b
        x, y = x + b, y + slope * b
        pts.append((x, y))
    pts.append((x + 1.0, y + a[-1]))     # gently on beyond the last point
    return mats.material(mats.table(*pts), epsilon=eps)


@settings(max_examples=80, deadline=None)
@given(s1=monotone, s2=monotone, d=st.floats(1e-4, 0.1), eps=st.floats(0.1, 10.0),
       loaded=st.floats(0.0, 1.0))
def test_shared_deformation_balances_random_monotone_pairs(s1, s2, d, eps, loaded):
    mats = Mats()
    m1, m2 = make(mats, s1, eps), make(mats, s2, 2 * eps)
    el1, el2 = Element(mats, m1), Element(mats, m2)
    d1, d2, f, ok = shared(el1, el2, d, limit=60)
    assert ok and d1 >= 0 and d2 >= 0 and d1 + d2 == pytest.approx(d, rel=1e-14)
    assert abs(el1.force(d1) - el2.force(d2)) <= eps
    assert f == pytest.approx(0.5 * (el1.force(d1) + el2.force(d2)))
    # with histories: both loaded part way, each keeps its own (elastic here) curve
    el1.load(loaded * d1)
    el2.load(loaded * d2)
    d1, d2, f, ok = shared(el1, el2, d, guess=0.5 * d, limit=60)
    assert ok and abs(el1.force(d1) - el2.force(d2)) <= eps


def test_shared_deformation_each_element_uses_its_own_history():
    soft, stiff = pair(lambda M: M.material(M.poly(1e4), g=M.poly(0.5, power=0), r=M.poly(0.3, power=0),
                                            epsilon=0.01),
                       lambda M: M.material(M.poly(4e4), epsilon=0.01))
    d1v, _, _, _ = shared(soft, stiff, 0.02, limit=60)
    assert d1v == pytest.approx(0.016, rel=1e-6)    # virgin: 1e4 d1 = 4e4 (.02 - d1)
    soft.load(0.02)                                  # soft now unloads below .02, omega = .01
    d1, d2, f, ok = shared(soft, stiff, 0.02, limit=60)
    assert ok
    assert soft.force(d1) == pytest.approx(stiff.force(d2), abs=0.01)
    assert 0.01 < d1 < 0.02 and d1 > d1v             # the softened element takes more
    assert stiff.state[0, MST_MAX] == 0.0            # and the other's history is its own


def test_shared_deformation_trial_adjustment_limits():
    a, b = pair(lambda M: M.material(M.poly(1000.0), epsilon=1e-2),
                lambda M: M.material(M.poly(1000.0), epsilon=1e-2))
    # largest: from the guess .9 each adjustment moves .01 at most -> .89, .88 after 3 evaluations
    d1, d2, f, ok = shared(a, b, 1.0, guess=0.9, largest=0.01, smallest=0.001, limit=3)
    assert not ok and d1 == pytest.approx(0.88)
    # smallest: a proposed change of 1e-4 is raised to .01 (inside the bracket) -> not done after 2
    d1, d2, f, ok = shared(a, b, 1.0, guess=0.4999, largest=0.2, smallest=0.01, limit=2)
    assert not ok and d1 == pytest.approx(0.4999)
    d1, d2, f, ok = shared(a, b, 1.0, guess=0.4999, largest=0.2, smallest=0.01, limit=3)
    assert ok and d1 == pytest.approx(0.5)


def test_shared_deformation_without_a_balance_returns_the_bracket():
    # element 1 lost its spike at X = .01: its force jumps up by 100 N at d1 = .01, across the
    # other's 5000 (.04 - d1): g goes from -50 N to +50 N with no zero
    mats = Mats()
    m1 = mats.material(mats.poly(1e4), spike=mats.poly(100.0, power=0), spike_cutoff=0.05,
                       spike_peak=0.0, epsilon=5.0)
    m2 = mats.material(mats.poly(5e3), epsilon=5.0)
    el1, el2 = Element(mats, m1), Element(mats, m2)
    el1.load(0.01)
    assert el1.state[0, MST_SPIKE_LOST] == 1.0
    d1, d2, f, ok = shared(el1, el2, 0.04, limit=80)
    assert not ok
    assert d1 == pytest.approx(0.01, abs=1e-9) and d1 + d2 == pytest.approx(0.04)
    assert 100.0 <= f <= 200.0


# ---------------------------------------------------------------------------
# every kernel compiles
# ---------------------------------------------------------------------------


def test_every_kernel_is_compiled_by_numba():
    el = ratio_table_material()
    el.load(0.02)
    a, c, p, s = el.a, el.c, el.p, el.state
    curve_value(c, p, 0, 0.01)
    breakdown_force(a, 0, c, p, 0.01)
    static_force(a, 0, c, p, 0.01)
    spike_force(a, 0, c, p, 0.01)
    static_integral(a, 0, c, p, 0.0, 0.01)
    loading_energy(a, 0, c, p, 0.01)
    unloading_curve(a, 0, c, p, 0.02, 1.0)
    unloading_force(s, 0, 0.015)
    material_force(a, 0, c, p, 0.015, s, 0)
    material_update(a, 0, c, p, 0.01, s, 0)
    restored_energy(s, 0)
    absorbed_energy(s, 0)
    shared_deformation(a, c, p, 0, s, 0, 0, s, 0, 0.01, -1.0, 0.0, 0.005, 0.001, 10)
    for k in (curve_value, breakdown_force, static_force, spike_force, static_integral,
              loading_energy, unloading_curve, unloading_force, material_force, material_update,
              restored_energy, absorbed_energy, shared_deformation):
        assert k.signatures, k.__name__
    assert math.isfinite(restored_energy(s, 0))


def test_pack_webbing_in_strain_keeps_deflections_unconverted():
    deck = Deck()
    deck.three_belt = ThreeBeltSystem(webbing_measure=2)
    deck.materials["WEB"] = Material(family="webbing", yield_deflection=0.01, saturation_force=2000.0,
                                     saturation_slope=1e5, static_curve="WS")
    deck.curves["WS"] = Curve("webbing", "static", points=[[0, 0], [0.1, 3000]])
    ma = pack_materials(deck, "webbing")
    w = ma.rows["WEB"]
    assert ma.materials[w, MAT_YIELD] == 0.01                        # strain, not converted
    assert ma.materials[w, MAT_SLOPE] == pytest.approx(1e5 * LB)     # lb per unit strain -> N
    assert static_force(ma.materials, w, ma.curves, ma.points, 0.05) == pytest.approx(1500 * LB)


def test_incompatible_g_r_is_reported_only_once_unloading_uses_it():
    """Loading past an incompatible X sets the current-curve flag, not the warning; a step that
    ends below X on that curve sets the sticky warning flag; a compatible new X clears the first."""
    from mvma2d.core.materials import MST_UNLOADED_INCOMPATIBLE

    el = linear_material(1e4, g=0.6, r=0.9)          # R > 1 - G: incompatible at every X
    el.load(0.01, 0.02)
    assert el.state[0, MST_INCOMPATIBLE] == 1.0 and el.state[0, MST_UNLOADED_INCOMPATIBLE] == 0.0
    el.load(0.02)                                     # holding at X is not unloading
    assert el.state[0, MST_UNLOADED_INCOMPATIBLE] == 0.0
    el.load(0.019)
    assert el.state[0, MST_UNLOADED_INCOMPATIBLE] == 1.0
    el.load(0.03, 0.0)
    assert el.state[0, MST_UNLOADED_INCOMPATIBLE] == 1.0   # sticky
    ok = linear_material(1e4, g=0.1, r=0.5)          # compatible
    ok.load(0.02, 0.01, 0.0)
    assert ok.state[0, MST_INCOMPATIBLE] == 0.0 and ok.state[0, MST_UNLOADED_INCOMPATIBLE] == 0.0
