"""The advanced belt system's kernels (mvma2d.core.advanced_belts) against closed forms (SPEC 7.2).

Pure-function tests: each builds the kernels' arrays by hand (segments, pieces, links, rings,
reels, the vehicle at rest at the origin unless stated) with linear elastic webbing
``T = k delta`` packed from a small metric deck, and checks one hand calculation. SI throughout.
"""

import math

import numpy as np
import pytest

from mvma2d.core import advanced_belts as ab
from mvma2d.core import layout as L
from mvma2d.core import materials as cmat
from mvma2d.core import vehicle as cv
from mvma2d.core.belts import vehicle_point
from mvma2d.deck.model import Curve, Deck, Material
from mvma2d.pack import pack_materials

G = 9.80665                 # m/s^2
K1 = 1.0e5                  # N/m, the pair's webbing
K2 = 2.0e5                  # N/m, a stiffer strap webbing


@pytest.fixture(scope="module")
def webbing():
    """Two linear elastic webbings in a metric deck (polynomial a1 in N/cm): K1 and K2 N/m."""
    deck = Deck()
    deck.controls.units = 2   # metric: cm, N
    for name, k in (("K1", K1), ("K2", K2)):
        deck.curves[name] = Curve(family="webbing", role="static", polynomial=[k / 100.0])
        deck.materials[name] = Material(family="webbing", static_curve=name)
    return pack_materials(deck, "webbing")


class System:
    """Every array the kernels take, empty: no segment, piece, link, ring or reel."""

    def __init__(self, webbing):
        self.w = webbing
        self.segments = np.zeros((L.N_SEGMENT, L.N_SEGMENT_PARAM))
        self.pieces_p = np.zeros((L.N_SEGMENT, L.N_PIECE_PARAM))
        self.pieces_p[:, L.PC_REEL] = -1.0
        self.piece_state = np.zeros((L.N_SEGMENT, L.N_PIECE_STATE))
        self.links = np.zeros((L.N_LINK, L.N_LINK_PARAM))      # all LINK_INDEPENDENT
        self.link_state = np.zeros((L.N_LINK, L.N_LINK_STATE))
        self.rings = np.zeros((2, L.N_RING_PARAM))
        self.ring_state = np.zeros((2, L.N_RING_STATE))
        self.ring_state[:, L.RS_FAILED] = -1.0
        self.reels = np.zeros((L.N_REEL, L.N_REEL_PARAM))
        self.reel_state = np.zeros((L.N_REEL, L.N_REEL_STATE))
        self.reel_state[:, L.RLS_LOCKED] = -1.0
        self.material_state = np.zeros((L.N_SEGMENT, cmat.N_MATERIAL_STATE))
        self.vehicle = np.zeros((1, cv.N_COLUMNS))
        self.ring_at = np.zeros((2, 2))
        self.body = np.zeros((L.N_SEGMENT, ab.N_BODY_WORK))
        self.work = np.zeros((L.N_SEGMENT, ab.N_SEGMENT_WORK))
        self.pieces = np.zeros((L.N_SEGMENT, ab.N_PIECE_WORK))
        self.newton = np.zeros((4, ab.N_NEWTON_COLUMNS))

    # --- building -----------------------------------------------------------------------------
    def piece(self, g, material, reel=-1):
        self.pieces_p[g, L.PC_ON] = 1.0
        self.pieces_p[g, L.PC_MATERIAL] = self.w.rows[material]
        self.pieces_p[g, L.PC_LENGTH] = 1.0
        self.pieces_p[g, L.PC_REEL] = reel

    def segment(self, s, g, end0, end1, d0, slack=0.0):
        """Segment ``s`` of piece ``g``; an end is ("anchor", x, z), ("ring", r) or ("body", x, z, vx, vz)."""
        sg = self.segments[s]
        sg[L.SG_ON] = 1.0
        sg[L.SG_PIECE] = g
        sg[L.SG_DISTANCE0] = d0
        sg[L.SG_SLACK] = slack
        sg[L.SG_LENGTH] = d0 - slack
        sg[L.SG_APPLIED] = -1.0
        for e, end in enumerate((end0, end1)):
            col = L.SG_END + L.N_END * e
            if end[0] == "anchor":
                sg[col + L.EN_KIND] = L.END_ANCHOR
                sg[col + L.EN_A], sg[col + L.EN_B] = end[1], end[2]
            elif end[0] == "ring":
                sg[col + L.EN_KIND] = L.END_RING
                sg[col + L.EN_A] = end[1]
            else:
                sg[col + L.EN_KIND] = L.END_BODY
                self.body[s] = end[1:]
                sg[L.SG_APPLIED] = s

    def fixed_ring(self, r, x, z):
        self.rings[r, L.RG_KIND] = L.RING_FIXED
        self.rings[r, L.RG_X], self.rings[r, L.RG_Z] = x, z
        self.ring_at[r] = x, z

    def free_ring(self, r, x, z, tolerance, iterations, step):
        self.rings[r, L.RG_KIND] = L.RING_FREE
        self.rings[r, L.RG_X], self.rings[r, L.RG_Z] = x, z
        self.rings[r, L.RG_TOLERANCE] = tolerance
        self.rings[r, L.RG_ITERATIONS] = iterations
        self.rings[r, L.RG_STEP] = step
        self.ring_at[r] = x, z
        self.ring_state[r, L.RS_X], self.ring_state[r, L.RS_Z] = x, z

    # --- kernels ------------------------------------------------------------------------------
    def evaluate(self):
        ab.segment_geometry(self.segments, self.vehicle, 0, self.ring_at, self.ring_state, self.body, self.work)
        ab.piece_tensions(self.segments, self.pieces_p, self.piece_state, self.links, self.reel_state,
                          self.w.materials, self.w.curves, self.w.points, self.material_state, self.work,
                          self.pieces)

    def balance(self):
        return ab.balance_rings(self.segments, self.pieces_p, self.piece_state, self.links, self.rings,
                                self.ring_state, self.reel_state, self.w.materials, self.w.curves, self.w.points,
                                self.material_state, self.vehicle, 0, self.ring_at, self.body, self.work,
                                self.pieces, self.newton)

    def slip(self):
        ab.slip_links(self.segments, self.pieces_p, self.piece_state, self.links, self.link_state,
                      self.reel_state, self.w.materials, self.w.curves, self.w.points, self.material_state,
                      self.work, self.pieces)

    def tension(self, g):
        return self.pieces[g, ab.PW_TENSION]


def normal_law_ratio(mu, cos_phi):
    """T = T_high / T_low at slip onset of the normal-force law: the root > 1 of
    (T - 1)^2 = mu^2 (T^2 + 1 + 2 T c), i.e. (1 - mu^2) T^2 - 2 (1 + mu^2 c) T + (1 - mu^2) = 0.
    The discriminant (1 + mu^2 c)^2 - (1 - mu^2)^2 is factored, (a - b)(a + b), so that it does
    not cancel when c -> -1 (small wrap)."""
    a = 1.0 + mu * mu * cos_phi
    b = 1.0 - mu * mu
    disc = (mu * mu * (1.0 + cos_phi)) * (a + b)
    return (a + math.sqrt(disc)) / b


def angle(u, v):
    return math.atan2(abs(u[0] * v[1] - u[1] * v[0]), u[0] * v[0] + u[1] * v[1])


# ---------------------------------------------------------------------------------------------
# 1. friction laws
# ---------------------------------------------------------------------------------------------

def test_ring_friction_normal_force_law_at_slip_onset():
    """mu = 0.2, phi = 60 deg (cos phi = 0.5): the ratio T solving (T - 1)^2 = mu^2 (T^2 + 1 + 2T cos phi)
    (the quadratic of normal_law_ratio, T = 1.42154...) is where the excess vanishes; above it slips,
    below it sticks."""
    t = normal_law_ratio(0.2, 0.5)
    assert t == pytest.approx((1.02 + math.sqrt(1.02 ** 2 - 0.96 ** 2)) / 0.96, rel=1e-14)
    # excess is O(1) N here; 1e-9 leaves room only for rounding of the square root
    assert ab.friction_excess(t, 1.0, 0.5, 0.2, False) == pytest.approx(0.0, abs=1e-9)
    assert ab.friction_excess(t + 1e-3, 1.0, 0.5, 0.2, False) > 0.0
    assert ab.friction_excess(t - 1e-3, 1.0, 0.5, 0.2, False) < 0.0
    # homogeneous of degree one in the tensions: the same onset at T_low = 750 N
    assert ab.friction_excess(750.0 * t, 750.0, 0.5, 0.2, False) == pytest.approx(0.0, abs=1e-9 * 750.0)


def test_ring_friction_capstan_law_at_slip_onset():
    """Capstan: T_high = T_low exp(mu theta), wrap theta = pi - phi; phi = 60 deg gives theta = 2 pi / 3."""
    mu, phi = 0.2, math.radians(60.0)
    t = math.exp(mu * (math.pi - phi))
    assert ab.friction_excess(t, 1.0, math.cos(phi), mu, True) == pytest.approx(0.0, abs=1e-12)
    assert ab.friction_excess(1000.0 * t, 1000.0, math.cos(phi), mu, True) == pytest.approx(0.0, abs=1e-9)
    assert ab.friction_excess(t * 1.001, 1.0, math.cos(phi), mu, True) > 0.0


def test_ring_friction_u_turn_normal_law_ratio():
    """U-turn: both segments leave the ring the same way (cos phi = 1, phi = 0): N = T_high + T_low,
    so the onset ratio is (1 + mu) / (1 - mu) = 1.5 for mu = 0.2."""
    mu = 0.2
    t = (1 + mu) / (1 - mu)
    assert normal_law_ratio(mu, 1.0) == pytest.approx(t, rel=1e-14)
    assert ab.friction_excess(t, 1.0, 1.0, mu, False) == pytest.approx(0.0, abs=1e-12)


def test_ring_friction_laws_agree_at_small_wrap():
    """Wrap theta = 1e-3 (phi = pi - theta, cos phi = -cos theta), mu = 0.2: both onset ratios are
    1 + O(mu theta); the normal law's slope is mu / sqrt(1 - mu^2) (N -> T theta / sqrt(1 - mu^2)),
    the capstan's mu, so they differ by mu theta (1 / sqrt(1 - mu^2) - 1) = 2% of mu theta, i.e. much
    less than mu theta, plus O(theta^2)."""
    mu, theta = 0.2, 1e-3
    c = -math.cos(theta)
    normal = normal_law_ratio(mu, c)
    capstan = math.exp(mu * theta)
    # the closed-form ratio is the kernel's onset (n2 ~ theta^2 = 1e-6: rounding ~1e-13 N)
    assert ab.friction_excess(normal, 1.0, c, mu, False) == pytest.approx(0.0, abs=1e-12)
    assert ab.friction_excess(capstan, 1.0, c, mu, True) == pytest.approx(0.0, abs=1e-12)
    # first-order slopes; the O(theta^2) remainder is ~ (mu theta)^2 / 2 relative 1e-4 of the slope
    assert (normal - 1.0) / theta == pytest.approx(mu / math.sqrt(1 - mu * mu), rel=1e-3)
    assert (capstan - 1.0) / theta == pytest.approx(mu, rel=1e-3)
    assert abs(normal - capstan) < 0.05 * mu * theta
    assert abs(normal - capstan) == pytest.approx(mu * theta * (1 / math.sqrt(1 - mu * mu) - 1), rel=0.05)


# ---------------------------------------------------------------------------------------------
# 2, 3. interbelt adjustments
# ---------------------------------------------------------------------------------------------

def test_saturation_lowers_the_greater_to_the_smaller_plus_the_difference():
    """min + difference when |T_j - T_k| > difference: (1200, 500; 300) -> (800, 500), and symmetric."""
    assert ab.saturated(1200.0, 500.0, 300.0) == (800.0, 500.0)
    assert ab.saturated(500.0, 1200.0, 300.0) == (500.0, 800.0)
    assert ab.saturated(700.0, 500.0, 300.0) == (700.0, 500.0)   # within the difference: unchanged
    assert ab.saturated(500.0, 800.0, 300.0) == (500.0, 800.0)   # exactly at it: unchanged


def test_percentage_influence_is_bounded_and_never_negative():
    """T_other + a, a = c T_infl clipped to |a| <= bound: c = -0.25, bound 100, (1200, 500): a = -300
    -> -100, 400; bound 0: unbounded, 200; slack other stays 0; 50 - 300 -> 0, never negative."""
    assert ab.influenced(1200.0, 500.0, -0.25, 100.0) == pytest.approx(400.0, abs=1e-12)
    assert ab.influenced(1200.0, 500.0, -0.25, 0.0) == pytest.approx(200.0, abs=1e-12)
    assert ab.influenced(1200.0, 500.0, 0.1, 100.0) == pytest.approx(600.0, abs=1e-12)   # +120 -> +100
    assert ab.influenced(1200.0, 0.0, -0.25, 100.0) == 0.0
    assert ab.influenced(1200.0, 0.0, 0.25, 100.0) == 0.0      # no adjustment while slack, even upward
    assert ab.influenced(1200.0, 50.0, -0.25, 0.0) == 0.0


# ---------------------------------------------------------------------------------------------
# 4. a fixed ring with free slip
# ---------------------------------------------------------------------------------------------

def test_fixed_ring_free_slip_piece_tension_is_k_times_total_elongation(webbing):
    """Ring R1 fixed at (0.1, -0.5); B1 to P1 = (0.4, -0.1) (length 0.5, u = (0.6, 0.8)) and B2 to
    P2 = (-0.2, 0.3) (length sqrt(0.73)) in one piece: T = k sum_s (d_s - d0_s - slack_s) - k offset,
    rate = sum_s u_s . v_s with v1 = (0.3, 0.2), v2 = (-0.1, 0.5) (the ring does not move)."""
    s = System(webbing)
    s.piece(0, "K1")
    s.fixed_ring(0, 0.1, -0.5)
    s.segment(0, 0, ("ring", 0), ("body", 0.4, -0.1, 0.3, 0.2), d0=0.45, slack=0.01)
    s.segment(1, 0, ("ring", 0), ("body", -0.2, 0.3, -0.1, 0.5), d0=0.8, slack=-0.02)
    s.evaluate()
    d2 = math.sqrt(0.73)
    delta = (0.5 - 0.45 - 0.01) + (d2 - 0.8 + 0.02)
    rate = (0.6 * 0.3 + 0.8 * 0.2) + (-0.3 * -0.1 + 0.8 * 0.5) / d2
    np.testing.assert_allclose(s.work[:2, ab.SW_LENGTH], [0.5, d2], rtol=1e-14)
    # a few roundings of O(1) quantities; k from the packed N/cm polynomial (x 100): rel 1e-12
    assert s.pieces[0, ab.PW_DELTA] == pytest.approx(delta, rel=1e-12)
    assert s.tension(0) == pytest.approx(K1 * delta, rel=1e-12)
    assert s.pieces[0, ab.PW_RATE] == pytest.approx(rate, rel=1e-12)
    assert s.pieces[0, ab.PW_UNADJUSTED] == s.tension(0)   # no interbelt option
    s.piece_state[0, L.PS_OFFSET] = 0.01   # webbing slipped into the piece shortens its elongation
    s.evaluate()
    assert s.tension(0) == pytest.approx(K1 * (delta - 0.01), rel=1e-12)


def test_ring_rate_is_in_vehicle_axes_and_anchors_move_with_a_pitched_vehicle(webbing):
    """Vehicle at (1, -0.3) pitched 0.4 rad: B6 from anchor A1 = (0.05, -0.6) to ring R1 at (0, -0.2)
    (vehicle frame), the ring moving at (0.7, -0.4) m/s along i_v, k_v. Its length is |A - R| (frame
    invariant) and its rate the derivative of |vehicle_point(R + v h) - vehicle_point(A)| at h = 0
    (central difference, h = 1e-6 m/(m/s): error ~ h^2 |v|^2 / d ~ 1e-12)."""
    s = System(webbing)
    s.piece(5, "K2")
    s.free_ring(0, 0.0, -0.2, tolerance=1e-5, iterations=10, step=0.01)
    s.segment(5, 5, ("anchor", 0.05, -0.6), ("ring", 0), d0=0.4)
    s.vehicle[0, cv.X], s.vehicle[0, cv.Z], s.vehicle[0, cv.THETA] = 1.0, -0.3, 0.4
    s.ring_state[0, L.RS_VX], s.ring_state[0, L.RS_VZ] = 0.7, -0.4
    s.evaluate()
    a = np.array(vehicle_point(s.vehicle, 0, 0.05, -0.6))

    def length(h):
        return np.linalg.norm(np.array(vehicle_point(s.vehicle, 0, 0.7 * h, -0.2 - 0.4 * h)) - a)

    h = 1e-6
    assert s.work[5, ab.SW_LENGTH] == pytest.approx(math.hypot(0.05, 0.4), rel=1e-14)
    assert s.work[5, ab.SW_RATE] == pytest.approx((length(h) - length(-h)) / (2 * h), abs=1e-8)
    np.testing.assert_allclose(s.work[5, [ab.SW_X0, ab.SW_Z0]], a, atol=1e-15)


# ---------------------------------------------------------------------------------------------
# 5. a free ring on a strap
# ---------------------------------------------------------------------------------------------

def free_ring_on_a_strap(webbing, r, start, tolerance, iterations, step):
    """Ring ``r`` free on strap B6 from A1 = (0.05, -0.6) (stiffer webbing), the pair B1, B2 through
    it in one piece to P1 = (-0.3, 0.3), P2 = (0.3, 0.3); every segment 2 cm pretensioned at the
    ring's start ``start``."""
    s = System(webbing)
    s.piece(0, "K1")
    s.piece(5, "K2")
    s.free_ring(r, *start, tolerance=tolerance, iterations=iterations, step=step)
    anchor, p1, p2 = np.array([0.05, -0.6]), np.array([-0.3, 0.3]), np.array([0.3, 0.3])
    at = np.array(start)
    s.segment(5, 5, ("anchor", *anchor), ("ring", r), d0=np.linalg.norm(at - anchor), slack=-0.02)
    s.segment(0, 0, ("ring", r), ("body", *p1, 0.0, 0.0), d0=np.linalg.norm(p1 - at), slack=-0.02)
    s.segment(1, 0, ("ring", r), ("body", *p2, 0.0, 0.0), d0=np.linalg.norm(p2 - at), slack=-0.02)
    return s, anchor, p1, p2


def hand_residual(s, r, anchor, p1, p2):
    """sum_s T_s u_s at the ring's place, by hand from T = k (d - d0 - slack), u away from the ring."""
    at = s.ring_at[r]
    seg = s.segments
    d = [np.linalg.norm(at - anchor), np.linalg.norm(p1 - at), np.linalg.norm(p2 - at)]
    t_strap = K2 * max(0.0, d[0] - seg[5, L.SG_DISTANCE0] - seg[5, L.SG_SLACK])
    t_pair = K1 * max(0.0, d[1] - seg[0, L.SG_DISTANCE0] - seg[0, L.SG_SLACK]
                      + d[2] - seg[1, L.SG_DISTANCE0] - seg[1, L.SG_SLACK])
    f = t_strap * (anchor - at) / d[0] + t_pair * ((p1 - at) / d[1] + (p2 - at) / d[2])
    return f, t_strap, t_pair


def test_free_ring_on_a_strap_balances_and_the_strap_bisects_the_pair(webbing):
    """ADV-R1 with free slip: the ring settles where |sum T u| <= tolerance (1e-5 N), and since the
    pair carries one tension T, T (u1 + u2) lies on the bisector of u1, u2: the strap (away from the
    ring) makes equal angles with them. Angle error ~ residual / T ~ 1e-5 / 4e3: 1e-6 rad is ample."""
    s, anchor, p1, p2 = free_ring_on_a_strap(webbing, 0, (0.0, -0.2), tolerance=1e-5, iterations=50, step=0.02)
    f0, _, _ = hand_residual(s, 0, anchor, p1, p2)
    assert np.hypot(*f0) > 100.0   # the start is far from the balance
    assert s.balance() == -1
    assert s.ring_state[0, L.RS_FAILED] == -1.0
    f, t_strap, t_pair = hand_residual(s, 0, anchor, p1, p2)
    assert t_strap > 1000.0 and t_pair > 1000.0   # all taut
    assert np.hypot(*f) < 1e-5 * 1.01   # the kernel's residual; my recomputation agrees to rounding
    # the balanced state is left in work and pieces
    assert s.tension(0) == pytest.approx(t_pair, rel=1e-12)
    assert s.tension(5) == pytest.approx(t_strap, rel=1e-12)
    at = s.ring_at[0]
    assert angle(anchor - at, p1 - at) == pytest.approx(angle(anchor - at, p2 - at), abs=1e-6)
    assert angle(anchor - at, p1 - at) > 2.0   # and it is the genuine bisector (not a fold)


def test_free_ring_balance_is_the_same_in_a_pitched_vehicle(webbing):
    """The balance in the vehicle frame does not depend on the vehicle's pose: with the vehicle at
    (1, -0.3) pitched 0.4 rad and the body points carried with it, the ring's place (vehicle frame)
    is the one found at rest. Both are within 1e-5 N of balance, |dF/dx| ~ 1e5 N/m: 1e-8 m."""
    s, anchor, p1, p2 = free_ring_on_a_strap(webbing, 0, (0.0, -0.2), tolerance=1e-5, iterations=50, step=0.02)
    assert s.balance() == -1
    at_rest = s.ring_at[0].copy()
    s, anchor, p1, p2 = free_ring_on_a_strap(webbing, 0, (0.0, -0.2), tolerance=1e-5, iterations=50, step=0.02)
    s.vehicle[0, cv.X], s.vehicle[0, cv.Z], s.vehicle[0, cv.THETA] = 1.0, -0.3, 0.4
    for k, p in ((0, p1), (1, p2)):
        s.body[k, :2] = vehicle_point(s.vehicle, 0, *p)
    assert s.balance() == -1
    np.testing.assert_allclose(s.ring_at[0], at_rest, rtol=0, atol=1e-8)


@pytest.mark.parametrize("iterations", [0, 1])
def test_free_ring_that_cannot_converge_reports_its_index_and_residual(webbing, iterations):
    """Ring R2 (index 1), 0 or 1 iteration of at most 1e-4 m from a start 0.2 m off: balance_rings
    returns 1 and stores the residual |sum T u| at the ring's final place in RS_FAILED."""
    s, anchor, p1, p2 = free_ring_on_a_strap(webbing, 1, (0.0, -0.2), tolerance=1e-5, iterations=iterations,
                                             step=1e-4)
    s.ring_at[1] = (0.2, -0.3)   # moved away from where the pretension was set
    start = s.ring_at[1].copy()
    assert s.balance() == 1
    moved = np.hypot(*(s.ring_at[1] - start))
    assert moved <= iterations * 1e-4 * (1 + 1e-12)
    f, _, _ = hand_residual(s, 1, anchor, p1, p2)
    assert s.ring_state[1, L.RS_FAILED] >= 0.0
    assert s.ring_state[1, L.RS_FAILED] == pytest.approx(np.hypot(*f), rel=1e-9)
    assert s.ring_state[1, L.RS_FAILED] > 1e-5
    assert s.ring_state[0, L.RS_FAILED] == -1.0


# ---------------------------------------------------------------------------------------------
# 6. friction links at a fixed ring
# ---------------------------------------------------------------------------------------------

def friction_ring(webbing, kind, mu, high_j=True, delta_high=0.03, delta_low=0.01, mu_static=None):
    """Ring R1 fixed at the origin; B1 (piece 0) to (0.5, 0) and B2 (piece 1) to 0.5 (cos 60, sin 60):
    cos phi = 0.5 between the vectors away from the ring; the link B1 (j) - B2 (k) of ``kind``.
    Elongations by pretension: ``delta_high`` on j's piece (k's if not ``high_j``), ``delta_low`` on the other."""
    s = System(webbing)
    s.piece(0, "K1")
    s.piece(1, "K1")
    s.fixed_ring(0, 0.0, 0.0)
    dj, dk = (delta_high, delta_low) if high_j else (delta_low, delta_high)
    s.segment(0, 0, ("ring", 0), ("body", 0.5, 0.0, 0.0, 0.0), d0=0.5, slack=-dj)
    c, sn = math.cos(math.pi / 3), math.sin(math.pi / 3)
    s.segment(1, 1, ("ring", 0), ("body", 0.5 * c, 0.5 * sn, 0.0, 0.0), d0=0.5, slack=-dk)
    lk = s.links[L.LINK_RING1]
    lk[L.LK_KIND] = kind
    lk[L.LK_J], lk[L.LK_K], lk[L.LK_RING] = 0, 1, 0
    lk[L.LK_STATIC] = mu if mu_static is None else mu_static
    lk[L.LK_SLIDING] = mu
    s.evaluate()
    return s


def expected_slip(ratio, delta_high, delta_low):
    """Equal stiffness k: x moves from low to high, T_h + T_l = k (dh + dl) is kept, T_h = ratio T_l."""
    t_low = K1 * (delta_high + delta_low) / (1.0 + ratio)
    t_high = ratio * t_low
    return t_high, t_low, delta_high - t_high / K1


@pytest.mark.parametrize("high_j", [True, False])
def test_friction_ring_slips_to_the_normal_force_law(webbing, high_j):
    """LINK_FRICTION, mu = 0.2, 3000 N vs 1000 N at phi = 60 deg (ratio 3 > 1.4215: it slips). After
    slip_links: T_h - T_l = mu |T_h u_j + T_l u_k|, T_h / T_l = the quadratic's root, the webbing x
    moved from the slack piece to the tight one (its offset +x, the other's -x, sum 0), LS_SLIP = +x
    when j is the tight side, -x otherwise. The root is bisected 60 times: 1e-9 relative is rounding."""
    s = friction_ring(webbing, L.LINK_FRICTION, 0.2, high_j=high_j)
    gh, gl = (0, 1) if high_j else (1, 0)
    assert s.tension(gh) == pytest.approx(3000.0, rel=1e-12)
    assert s.tension(gl) == pytest.approx(1000.0, rel=1e-12)
    s.slip()
    th, tl = s.tension(gh), s.tension(gl)
    uh, ul = s.work[gh, ab.SW_UX:ab.SW_UZ + 1], s.work[gl, ab.SW_UX:ab.SW_UZ + 1]   # both leave the ring (end 0)
    assert th - tl == pytest.approx(0.2 * np.linalg.norm(th * uh + tl * ul), rel=1e-9)
    t_high, t_low, x = expected_slip(normal_law_ratio(0.2, 0.5), 0.03, 0.01)
    assert th == pytest.approx(t_high, rel=1e-9)
    assert tl == pytest.approx(t_low, rel=1e-9)
    assert x > 0.0
    assert s.piece_state[gh, L.PS_OFFSET] == pytest.approx(x, rel=1e-9)
    assert s.piece_state[gl, L.PS_OFFSET] == pytest.approx(-x, rel=1e-9)
    assert s.piece_state[gh, L.PS_OFFSET] + s.piece_state[gl, L.PS_OFFSET] == pytest.approx(0.0, abs=1e-15)
    assert s.link_state[L.LINK_RING1, L.LS_SLIP] == pytest.approx(x if high_j else -x, rel=1e-9)
    # the scratch the kernel leaves is what piece_tensions gives from the new offsets
    settled = s.pieces.copy()
    s.evaluate()
    np.testing.assert_allclose(s.pieces[:2], settled[:2], rtol=1e-12)


def test_friction_ring_sticks_below_the_threshold(webbing):
    """1200 N vs 1000 N (ratio 1.2 < 1.4215): no slip, nothing changes."""
    s = friction_ring(webbing, L.LINK_FRICTION, 0.2, delta_high=0.012, delta_low=0.01)
    before = s.pieces.copy()
    s.slip()
    np.testing.assert_array_equal(s.pieces, before)
    np.testing.assert_array_equal(s.piece_state, 0.0)
    np.testing.assert_array_equal(s.link_state, 0.0)


def test_frictionless_link_equalizes_the_tensions(webbing):
    """mu = 0: it slips until T_h = T_l = k (dh + dl) / 2 = 2000 N, x = 0.01 m (like free slip)."""
    s = friction_ring(webbing, L.LINK_FRICTION, 0.0)
    s.slip()
    assert s.tension(0) == pytest.approx(2000.0, rel=1e-9)
    assert s.tension(1) == pytest.approx(2000.0, rel=1e-9)
    assert s.link_state[L.LINK_RING1, L.LS_SLIP] == pytest.approx(0.01, rel=1e-9)


def test_capstan_link_slips_to_the_exponential_law(webbing):
    """LINK_CAPSTAN, mu = 0.2, wrap theta = pi - 60 deg: T_h = T_l exp(mu theta) after slip (ratio
    1.5196 < 3), T_h + T_l = 4000 N kept."""
    s = friction_ring(webbing, L.LINK_CAPSTAN, 0.2)
    s.slip()
    ratio = math.exp(0.2 * (math.pi - math.pi / 3))
    assert s.tension(0) == pytest.approx(ratio * s.tension(1), rel=1e-9)
    t_high, t_low, x = expected_slip(ratio, 0.03, 0.01)
    assert s.tension(0) == pytest.approx(t_high, rel=1e-9)
    assert s.link_state[L.LINK_RING1, L.LS_SLIP] == pytest.approx(x, rel=1e-9)


def test_friction_ring_sticks_on_static_and_slides_on_sliding_friction(webbing):
    """The stick test uses LK_STATIC, the slide LK_SLIDING: 1200 N vs 1000 N sticks on mu_s = 0.6
    (onset ratio 3.39 at cos phi = 0.5) even though mu = 0.1 would slide (onset 1.10); 3000 N vs
    1000 N beyond mu_s = 0.3 (onset 1.68) slides to the mu = 0.2 ratio 1.4215, where it then sticks."""
    assert normal_law_ratio(0.1, 0.5) < 1.2 < normal_law_ratio(0.6, 0.5)
    s = friction_ring(webbing, L.LINK_FRICTION, 0.1, delta_high=0.012, delta_low=0.01, mu_static=0.6)
    s.slip()
    assert s.link_state[L.LINK_RING1, L.LS_SLIP] == 0.0
    s = friction_ring(webbing, L.LINK_FRICTION, 0.2, mu_static=0.3)
    assert normal_law_ratio(0.3, 0.5) < 3.0
    s.slip()
    assert s.tension(0) / s.tension(1) == pytest.approx(normal_law_ratio(0.2, 0.5), rel=1e-9)


# ---------------------------------------------------------------------------------------------
# 7. inertia reels
# ---------------------------------------------------------------------------------------------

def vehicle_sensitive_reel(limit):
    reels = np.zeros((L.N_REEL, L.N_REEL_PARAM))
    reels[0, L.RL_ON] = 1.0
    reels[0, L.RL_SENSING] = 1.0
    reels[0, L.RL_ACCELERATION] = limit
    reels[0, L.RL_ANCHOR], reels[0, L.RL_ANCHOR + 1] = 0.3, -0.6
    state = np.zeros((L.N_REEL, L.N_REEL_STATE))
    state[:, L.RLS_LOCKED] = -1.0
    return reels, state


@pytest.mark.parametrize("ax_g, locks", [(-1.4, False), (-2.1, True)])
def test_vehicle_sensitive_reel_locks_above_its_acceleration_limit(ax_g, locks):
    """Limit 2 g; a translating vehicle (no rotation) with AX = -1.4 g does not lock it, -2.1 g does."""
    reels, state = vehicle_sensitive_reel(2.0 * G)
    vehicle = np.zeros((1, cv.N_COLUMNS))
    vehicle[0, cv.AX] = ax_g * G
    assert ab.reel_locks(reels, state, 0, 0.01, 1e-4, vehicle, 0, 0.0) is locks


def test_reel_lock_time_and_pitch_triggers():
    """Lock time 20 ms: locks from t >= 0.02; pitch limit 0.1 rad: locks when |theta| > 0.1."""
    reels, state = vehicle_sensitive_reel(0.0)
    vehicle = np.zeros((1, cv.N_COLUMNS))
    reels[0, L.RL_LOCK_TIME] = 0.02
    assert not ab.reel_locks(reels, state, 0, 0.0199, 1e-4, vehicle, 0, 0.0)
    assert ab.reel_locks(reels, state, 0, 0.02, 1e-4, vehicle, 0, 0.0)
    reels[0, L.RL_LOCK_TIME] = 0.0
    reels[0, L.RL_PITCH] = 0.1
    vehicle[0, cv.THETA] = -0.09
    assert not ab.reel_locks(reels, state, 0, 0.0, 1e-4, vehicle, 0, 0.0)
    vehicle[0, cv.THETA] = -0.11
    assert ab.reel_locks(reels, state, 0, 0.0, 1e-4, vehicle, 0, 0.0)


def rotating_vehicle(t):
    """A vehicle with constant a_0 = (3, -4) m/s^2 and pitch acceleration alpha = -15 rad/s^2, at time
    t from (X, Z) = (0.5, -0.2), V = (10, 1), theta = 0.3, omega = 2."""
    v = np.zeros((1, cv.N_COLUMNS))
    v[0, cv.AX], v[0, cv.AZ], v[0, cv.ALPHA] = 3.0, -4.0, -15.0
    v[0, cv.VX], v[0, cv.VZ], v[0, cv.OMEGA] = 10.0 + 3.0 * t, 1.0 - 4.0 * t, 2.0 - 15.0 * t
    v[0, cv.X] = 0.5 + 10.0 * t + 0.5 * 3.0 * t * t
    v[0, cv.Z] = -0.2 + 1.0 * t - 0.5 * 4.0 * t * t
    v[0, cv.THETA] = 0.3 + 2.0 * t - 0.5 * 15.0 * t * t
    return v


def test_anchor_acceleration_of_a_rotating_vehicle():
    """a = a_0 + alpha x r + omega x (omega x r), r = x i_v + z k_v, with the pitch vector along +y
    (x forward, z down, y = z cross x: counterclockwise as drawn, nose up): computed with 3-D cross
    products, and by a central second difference of vehicle_point over time (h = 1e-4 s: truncation
    h^2 / 12 |r''''| ~ 1e-8, rounding eps |r| / h^2 ~ 1e-8 m/s^2; 1e-6 is safe)."""
    x, z = 0.4, -0.7
    v = rotating_vehicle(0.0)
    got = np.array(ab.anchor_acceleration(v, 0, x, z))
    th = v[0, cv.THETA]
    i_v, k_v = np.array([math.cos(th), -math.sin(th)]), np.array([math.sin(th), math.cos(th)])
    r = x * i_v + z * k_v
    r3 = np.array([r[0], 0.0, r[1]])
    w3 = np.array([0.0, v[0, cv.OMEGA], 0.0])
    al3 = np.array([0.0, v[0, cv.ALPHA], 0.0])
    a3 = np.array([3.0, 0.0, -4.0]) + np.cross(al3, r3) + np.cross(w3, np.cross(w3, r3))
    np.testing.assert_allclose(got, a3[[0, 2]], rtol=0, atol=1e-12)
    h = 1e-4
    p = [np.array(vehicle_point(rotating_vehicle(t), 0, x, z)) for t in (-h, 0.0, h)]
    fd = (p[0] - 2.0 * p[1] + p[2]) / (h * h)
    np.testing.assert_allclose(got, fd, rtol=0, atol=1e-6)


def test_vehicle_sensitive_reel_senses_the_acceleration_at_its_anchor():
    """Limit 2 g, the vehicle origin not accelerating but spinning at omega = 10 rad/s: the anchor
    (0.3, -0.6), |r| = 0.6708 m, has centripetal omega^2 |r| = 67.08 m/s^2 > 2 g: it locks; at
    omega = 5 (16.77 < 19.61) it does not."""
    reels, state = vehicle_sensitive_reel(2.0 * G)
    vehicle = np.zeros((1, cv.N_COLUMNS))
    vehicle[0, cv.OMEGA] = 10.0
    assert ab.reel_locks(reels, state, 0, 0.0, 1e-4, vehicle, 0, 0.0)
    vehicle[0, cv.OMEGA] = 5.0
    assert not ab.reel_locks(reels, state, 0, 0.0, 1e-4, vehicle, 0, 0.0)


def reel_on_a_strap(webbing, sensing_rate=0.0, feed_acceleration=0.0):
    """B1 from an anchor at the origin to a body point on +x at 0.5 m, its piece paid out by reel 0
    (webbing-sensitive), 1 cm slack."""
    s = System(webbing)
    s.piece(0, "K1", reel=0)
    s.segment(0, 0, ("anchor", 0.0, 0.0), ("body", 0.5, 0.0, 0.0, 0.0), d0=0.5, slack=0.01)
    rl = s.reels[0]
    rl[L.RL_ON], rl[L.RL_PIECE], rl[L.RL_SENSING] = 1.0, 0, 2.0
    rl[L.RL_RATE], rl[L.RL_FEED_ACCELERATION] = sensing_rate, feed_acceleration
    return s


def step_reel(s, t, dt, a):
    """Feed-out p = a t^2 / 2 at rate a t: the body point there; geometry, tensions, update_reels."""
    s.body[0] = 0.5 + 0.5 * a * t * t, 0.0, a * t, 0.0
    s.evaluate()
    tension = s.tension(0)
    ab.update_reels(s.segments, s.pieces_p, s.piece_state, s.reels, s.reel_state, t, dt, s.vehicle, 0, s.work,
                    s.pieces)
    return tension


def test_webbing_sensitive_reel_locks_at_the_first_step_past_its_rate_limit(webbing):
    """p = a t^2 / 2, a = 100 m/s^2, v_L = 1.234 m/s, dt = 1 ms: the rate a t first exceeds v_L at the
    step ending at ceil(v_L / a / dt) dt = 13 ms (v_L / a = 12.34 ms falls between steps). Until then
    it pays out at zero tension, its offset following the elongation p - slack; then it holds, the
    tension k (p(t) - p(t_lock))."""
    a, v_l, dt = 100.0, 1.234, 1e-3
    s = reel_on_a_strap(webbing, sensing_rate=v_l)
    lock_step = math.ceil(v_l / a / dt)
    assert lock_step == 13
    for k in range(1, 25):
        t = k * dt
        p = 0.5 * a * t * t
        tension = step_reel(s, t, dt, a)
        if k <= lock_step:
            assert tension == 0.0   # unlocked during the step (and the lock step itself)
            assert s.pieces[0, ab.PW_DELTA] == 0.0
            assert s.piece_state[0, L.PS_OFFSET] == pytest.approx(p - 0.01, abs=1e-15)
            assert s.reel_state[0, L.RLS_RATE] == pytest.approx(a * t, rel=1e-12)   # its feed-out rate
        if k < lock_step:
            assert s.reel_state[0, L.RLS_LOCKED] == -1.0
        if k == lock_step:
            assert s.reel_state[0, L.RLS_LOCKED] == t
        if k > lock_step:
            p_lock = 0.5 * a * (lock_step * dt) ** 2
            assert tension == pytest.approx(K1 * (p - p_lock), rel=1e-9)
            assert s.piece_state[0, L.PS_OFFSET] == pytest.approx(p_lock - 0.01, abs=1e-15)
            assert s.reel_state[0, L.RLS_LOCKED] == pytest.approx(lock_step * dt, abs=0.0)   # for good


def test_webbing_sensitive_reel_locks_on_feed_acceleration(webbing):
    """Feed acceleration limit: (rate - last rate) / dt = a. a = 100 m/s^2 over a 50 m/s^2 limit locks at
    the first step; a 150 m/s^2 limit never locks it."""
    s = reel_on_a_strap(webbing, feed_acceleration=50.0)
    step_reel(s, 1e-3, 1e-3, 100.0)
    assert s.reel_state[0, L.RLS_LOCKED] == 1e-3
    s = reel_on_a_strap(webbing, feed_acceleration=150.0)
    for k in range(1, 20):
        step_reel(s, k * 1e-3, 1e-3, 100.0)
    assert s.reel_state[0, L.RLS_LOCKED] == -1.0


def test_piece_force_is_zero_while_its_reel_is_unlocked(webbing):
    """piece_force: 0 at any elongation with the reel unlocked; k delta once locked."""
    s = reel_on_a_strap(webbing)
    args = (webbing.materials, webbing.curves, webbing.points, s.material_state, s.reel_state)
    assert ab.piece_force(s.pieces_p, 0, 0.05, *args) == 0.0
    s.reel_state[0, L.RLS_LOCKED] = 0.01
    assert ab.piece_force(s.pieces_p, 0, 0.05, *args) == pytest.approx(K1 * 0.05, rel=1e-12)
    s.pieces_p[0, L.PC_REEL] = -1.0
    s.reel_state[0, L.RLS_LOCKED] = -1.0
    assert ab.piece_force(s.pieces_p, 0, 0.05, *args) == pytest.approx(K1 * 0.05, rel=1e-12)


def test_frictionless_fixed_ring_conserves_energy_and_acts_as_a_spring_from_the_ring(webbing):
    """SPEC 7.2.1: a 1 kg mass on webbing running from an anchor through a fixed frictionless ring
    (B7 anchor-ring and B1 ring-mass, one piece): the anchor side keeps its length, so the mass
    moves exactly as on a spring of stiffness K1 and rest length |R - P(0)| fixed at the ring,
    integrated here separately; kinetic plus strain energy 1/2 K1 delta^2 is conserved. RK4 at
    1e-5 s (a period is 20 ms): where the webbing goes taut or slack the force's slope jumps and
    RK4 loses its order, so the energy drifts by about 2e-7 relative over this run; 1e-6 bounds it."""
    sys_ = System(webbing)
    sys_.piece(0, "K1")
    sys_.fixed_ring(0, 0.0, 0.0)
    sys_.segment(6, 0, ("anchor", 0.0, -0.5), ("ring", 0), 0.5)
    p0 = np.array([0.3, 0.0])
    v0 = np.array([1.0, 0.5])
    sys_.segment(0, 0, ("ring", 0), ("body", *p0, *v0), 0.3)
    mass = 1.0

    def belt_accel(y):
        sys_.body[0] = y
        sys_.evaluate()
        ux, uz = ab.away(sys_.segments, sys_.work, 0, -1)
        t = sys_.tension(0)
        return np.array([y[2], y[3], t * ux / mass, t * uz / mass])

    def spring_accel(y):
        r = np.hypot(y[0], y[1])
        f = K1 * max(r - 0.3, 0.0)
        return np.array([y[2], y[3], -f * y[0] / r / mass, -f * y[1] / r / mass])

    def rk4(f, y, dt):
        k1 = f(y)
        k2 = f(y + 0.5 * dt * k1)
        k3 = f(y + 0.5 * dt * k2)
        k4 = f(y + dt * k3)
        return y + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)

    def energy(y):
        delta = np.hypot(y[0], y[1]) - 0.3
        return 0.5 * mass * (y[2] ** 2 + y[3] ** 2) + 0.5 * K1 * max(delta, 0.0) ** 2

    y = np.array([*p0, *v0])
    z = y.copy()
    e0 = energy(y)
    for _ in range(3000):   # 30 ms: a stretch, the rebound, a slack flight
        y = rk4(belt_accel, y, 1e-5)
        z = rk4(spring_accel, z, 1e-5)
    np.testing.assert_allclose(y, z, rtol=0, atol=1e-12)
    assert energy(y) == pytest.approx(e0, rel=1e-6)
    assert sys_.work[6, ab.SW_LENGTH] == pytest.approx(0.5, abs=1e-15)   # the anchor side never moves


def test_a_two_g_reel_locks_at_1_111_ms_on_example_1s_pulse():
    """SPEC 7.2.7: Example 1's pulse (card 602: -1.4 g at 1 ms, -33.9 g at 7 ms, no pitch) crosses 2 g
    at 1 + 0.6 / 32.5 x 6 = 1.1108 ms (from the deck's table); a vehicle-sensitive 2 g reel at the
    vehicle origin, checked at the ends of 1 us steps, locks at the first one past it."""
    import warnings

    import mvma2d
    from mvma2d.pack import pack
    from mvma2d.simulate import vehicle_history
    from tests.conftest import DECKS

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        deck = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
    table = deck.vehicle.horizontal
    (t1, a1), (t2, a2) = zip(table.times[1:3], table.values[1:3], strict=True)
    crossing = (t1 + (-2.0 - a1) / (a2 - a1) * (t2 - t1)) * 1e-3
    assert crossing == pytest.approx(1.1108e-3, abs=1e-7)
    model = pack(deck)
    dt = 1e-6
    times = np.arange(0.0, 3e-3, dt)
    vehicle = vehicle_history(model, times)
    reels = np.zeros((L.N_REEL, L.N_REEL_PARAM))
    reels[0, L.RL_ON] = reels[0, L.RL_SENSING] = 1.0
    reels[0, L.RL_ACCELERATION] = 2.0 * model.gravity
    state = np.zeros((L.N_REEL, L.N_REEL_STATE))
    state[:, L.RLS_LOCKED] = -1.0
    lock = next(times[k] for k in range(1, len(times)) if ab.reel_locks(reels, state, 0, times[k], dt, vehicle, k, 0.0))
    assert crossing <= lock < crossing + dt
