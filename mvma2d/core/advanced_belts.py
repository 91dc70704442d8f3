"""The advanced belt system (Module 9, slides 9-6 to 9-11): seven segments, two slip rings, reels.

Topology (SPEC 2.2). The segments form one chain and two ring straps::

    A3 --B7-- R1 --B1-- P1 ~torso~ P2 --B2-- R2 --B3-- P3 ~lap~ P4 --B4-- A4
              |                               |
              B6 -- A1                        B5 -- A2

Each segment is straight between its ends (an anchor fixed in the vehicle, a ring, or a point on
a body link) plus a constant out-of-plane part, so its elongation contribution is
``d_s - d_s(0) - slack_s`` (as in :mod:`mvma2d.core.belts`). Where two neighbouring segments meet
(the *links*: R1, the torso, R2, the lap) they are independent, or one *piece* of webbing slipping
freely (ring type 2, interbelt option 4, lap equalization): a piece carries one tension
``T = f(delta)`` from its total elongation ``delta = sum_s (d_s - d_s(0) - slack_s) - offset``, with
one material history. Pieces meeting at a friction link (ring type 3, interbelt option 1) keep
their own histories and exchange webbing through a slip state: ``offset`` grows on the side that
pulls webbing in. With ``u_j``, ``u_k`` the unit vectors from the meeting point along the two
segments, the normal force is ``N = |T_j u_j + T_k u_k|`` and the link sticks while
``|T_j - T_k| <= mu_s N`` (SPEC ADV-P3); the capstan law ``T_high <= T_low exp(mu theta)``, with
the wrap angle ``theta = pi - angle(u_j, u_k)``, is the option (ADV-P3c). Slip is settled once per
accepted step, at its end, by a one-dimensional root for the webbing moved.

Interbelt options 2 and 3 adjust the torso pair's tensions after the law (ADV-I1): saturation
lowers the greater to the smaller plus the saturation difference; percentage influence adds
``c T_influencing``, bounded, to the other (not while it is slack).

A ring fixed in the vehicle stays at its anchor. A ring on a strap is massless: its position
(vehicle frame) solves ``sum_s T_s u_s = 0`` over the segments that meet there (ADV-R1), by
Newton's method on a finite-difference Jacobian from the last accepted position, each move at
most the ring's ``largest_step``, until every residual is within its ``tolerance``.

An inertia reel pays out its piece at zero tension until it locks (ADV-L1), the piece's offset
following its length; it locks, for good, at the end of the first accepted step at which its
lock time has passed, the inertial acceleration at its anchor or the vehicle's pitch exceeds its
limit (vehicle-sensitive), or the piece's feed-out rate or acceleration does (webbing-sensitive).

Geometry is inertial and SI; rates are relative to the vehicle (a body point's ``J_P u``, a ring's
rate over the last accepted step). Parameter rows are ``SG_*``, ``PC_*``, ``LK_*``, ``RG_*``,
``RL_*`` of :mod:`mvma2d.core.layout`.
"""

import math

from mvma2d.core import materials as cmat
from mvma2d.core._jit import jit
from mvma2d.core.belts import vehicle_point
from mvma2d.core.layout import (
    EN_A,
    EN_B,
    EN_KIND,
    END_ANCHOR,
    END_BODY,
    END_RING,
    LINK_CAPSTAN,
    LINK_FRICTION,
    LINK_INFLUENCE,
    LINK_SATURATION,
    LINK_TORSO,
    LK_BOUND,
    LK_FRACTION,
    LK_INFLUENCING,
    LK_J,
    LK_K,
    LK_KIND,
    LK_RING,
    LK_SATURATION,
    LK_SLIDING,
    LK_STATIC,
    LS_SLIP,
    N_END,
    N_LINK,
    N_REEL,
    N_SEGMENT,
    PC_LENGTH,
    PC_MATERIAL,
    PC_ON,
    PC_REEL,
    PC_STRAIN,
    PS_OFFSET,
    RG_ITERATIONS,
    RG_KIND,
    RG_STEP,
    RG_TOLERANCE,
    RING_FREE,
    RING_STRAPS,
    RL_ACCELERATION,
    RL_ANCHOR,
    RL_FEED_ACCELERATION,
    RL_LOCK_TIME,
    RL_ON,
    RL_PIECE,
    RL_PITCH,
    RL_RATE,
    RL_SENSING,
    RLS_LOCKED,
    RLS_RATE,
    RS_FAILED,
    RS_VX,
    RS_VZ,
    SG_DISTANCE0,
    SG_END,
    SG_ON,
    SG_PIECE,
    SG_SLACK,
)
from mvma2d.core.vehicle import ALPHA, AX, AZ, OMEGA, THETA, X, Z

_TINY = 1.0e-9          # m: a segment shorter than this has no direction
_FD_STEP = 1.0e-7       # m: the ring balance's finite-difference step
_SLIP_START = 1.0e-5    # m: first bracket of the slip root; doubled up to _SLIP_MAX
_SLIP_MAX = 10.0

# scratch columns of each segment at an evaluation (``work``)
(SW_X0, SW_Z0, SW_X1, SW_Z1,   # its ends, inertial [m]
 SW_LENGTH,                    # in-plane length [m]
 SW_UX, SW_UZ,                 # unit vector from end 0 to end 1
 SW_RATE,                      # rate of its in-plane length [m/s]
 ) = range(8)
N_SEGMENT_WORK = 8
# scratch columns of each piece (``pieces``)
PW_DELTA, PW_RATE, PW_UNADJUSTED, PW_TENSION = range(4)
N_PIECE_WORK = 4
# scratch columns of a body end (``body``): position and velocity relative to the vehicle
BW_X, BW_Z, BW_VX, BW_VZ = range(4)
N_BODY_WORK = 4
#: the ring balance's scratch (4 rows, one per unknown): columns 0-3 the Jacobian, 4 the residual, 5 a
#: trial residual, 6 the step, 7 which ring coordinate (2 r + c) the unknown is
N_NEWTON_COLUMNS = 8


@jit
def end_state(segments, s, e, vehicle, vrow, ring_at, ring_state, body):
    """Position (inertial) and velocity relative to the vehicle of end ``e`` of segment ``s``."""
    col = SG_END + N_END * e
    kind = segments[s, col + EN_KIND]
    if kind == END_ANCHOR:
        x, z = vehicle_point(vehicle, vrow, segments[s, col + EN_A], segments[s, col + EN_B])
        return x, z, 0.0, 0.0
    if kind == END_RING:
        r = int(segments[s, col + EN_A])
        x, z = vehicle_point(vehicle, vrow, ring_at[r, 0], ring_at[r, 1])
        c = math.cos(vehicle[vrow, THETA])
        sn = math.sin(vehicle[vrow, THETA])
        vx = ring_state[r, RS_VX] * c + ring_state[r, RS_VZ] * sn   # vehicle axes to inertial
        vz = -ring_state[r, RS_VX] * sn + ring_state[r, RS_VZ] * c
        return x, z, vx, vz
    return body[s, BW_X], body[s, BW_Z], body[s, BW_VX], body[s, BW_VZ]


@jit
def segment_geometry(segments, vehicle, vrow, ring_at, ring_state, body, work):
    """Ends, in-plane length, direction and length rate of every present segment.

    ``ring_at`` (2, 2) holds the rings' positions (vehicle frame) to use, ``ring_state`` their
    rates (``RS_VX``, ``RS_VZ``), ``body`` (N_SEGMENT, N_BODY_WORK) each segment's body end.
    """
    for s in range(N_SEGMENT):
        if segments[s, SG_ON] == 0.0:
            continue
        x0, z0, v0x, v0z = end_state(segments, s, 0, vehicle, vrow, ring_at, ring_state, body)
        x1, z1, v1x, v1z = end_state(segments, s, 1, vehicle, vrow, ring_at, ring_state, body)
        work[s, SW_X0] = x0
        work[s, SW_Z0] = z0
        work[s, SW_X1] = x1
        work[s, SW_Z1] = z1
        dx = x1 - x0
        dz = z1 - z0
        d = math.sqrt(dx * dx + dz * dz)
        work[s, SW_LENGTH] = d
        ux = dx / d if d > _TINY else 0.0
        uz = dz / d if d > _TINY else 0.0
        work[s, SW_UX] = ux
        work[s, SW_UZ] = uz
        work[s, SW_RATE] = ux * (v1x - v0x) + uz * (v1z - v0z)


@jit
def piece_force(pieces_p, g, delta, materials, curves, points, material_state, reel_state):
    """Tension [N] of piece ``g`` at elongation ``delta`` [m]: its webbing law (argument ``delta`` or
    ``delta / l0``), zero while its reel is unlocked."""
    reel = int(pieces_p[g, PC_REEL])
    if reel >= 0 and reel_state[reel, RLS_LOCKED] < 0.0:
        return 0.0
    x = delta / pieces_p[g, PC_LENGTH] if pieces_p[g, PC_STRAIN] != 0.0 else delta
    return cmat.material_force(materials, int(pieces_p[g, PC_MATERIAL]), curves, points, x, material_state, g)


@jit
def saturated(t_j, t_k, difference):
    """Interbelt option 2: the tensions after lowering the greater to the smaller plus ``difference``."""
    if t_j - t_k > difference:
        return t_k + difference, t_k
    if t_k - t_j > difference:
        return t_j, t_j + difference
    return t_j, t_k


@jit
def influenced(t_influencing, t_other, fraction, bound):
    """Interbelt option 3: ``t_other + a``, ``a = fraction t_influencing`` bounded by ``|a| <= bound``,
    never below zero; no adjustment while the other belt is slack (``t_other == 0``)."""
    if t_other <= 0.0:
        return t_other
    a = fraction * t_influencing
    if bound > 0.0 and abs(a) > bound:
        a = math.copysign(bound, a)
    return max(0.0, t_other + a)


@jit
def piece_tensions(segments, pieces_p, piece_state, links, reel_state, materials, curves, points,
                   material_state, work, pieces):
    """Elongation, rate and tension of every piece, then the torso pair's interbelt adjustment."""
    for g in range(N_SEGMENT):
        pieces[g, PW_DELTA] = -piece_state[g, PS_OFFSET]
        pieces[g, PW_RATE] = 0.0
    for s in range(N_SEGMENT):
        if segments[s, SG_ON] == 0.0:
            continue
        g = int(segments[s, SG_PIECE])
        pieces[g, PW_DELTA] += work[s, SW_LENGTH] - segments[s, SG_DISTANCE0] - segments[s, SG_SLACK]
        pieces[g, PW_RATE] += work[s, SW_RATE]
    for g in range(N_SEGMENT):
        if pieces_p[g, PC_ON] == 0.0:
            continue
        t = piece_force(pieces_p, g, pieces[g, PW_DELTA], materials, curves, points, material_state, reel_state)
        pieces[g, PW_UNADJUSTED] = t
        pieces[g, PW_TENSION] = t
    kind = links[LINK_TORSO, LK_KIND]
    if kind == LINK_SATURATION or kind == LINK_INFLUENCE:
        gj = int(segments[int(links[LINK_TORSO, LK_J]), SG_PIECE])
        gk = int(segments[int(links[LINK_TORSO, LK_K]), SG_PIECE])
        tj = pieces[gj, PW_UNADJUSTED]
        tk = pieces[gk, PW_UNADJUSTED]
        if kind == LINK_SATURATION:
            tj, tk = saturated(tj, tk, links[LINK_TORSO, LK_SATURATION])
        elif links[LINK_TORSO, LK_INFLUENCING] == 0.0:
            tk = influenced(tj, tk, links[LINK_TORSO, LK_FRACTION], links[LINK_TORSO, LK_BOUND])
        else:
            tj = influenced(tk, tj, links[LINK_TORSO, LK_FRACTION], links[LINK_TORSO, LK_BOUND])
        pieces[gj, PW_TENSION] = tj
        pieces[gk, PW_TENSION] = tk


@jit
def away(segments, work, s, ring):
    """Unit vector of segment ``s`` pointing away from its end at ring ``ring`` (``ring = -1``: away
    from its body end)."""
    for e in range(2):
        col = SG_END + N_END * e
        kind = segments[s, col + EN_KIND]
        if (ring < 0 and kind == END_BODY) or (ring >= 0 and kind == END_RING and segments[s, col + EN_A] == ring):
            sign = 1.0 if e == 0 else -1.0
            return sign * work[s, SW_UX], sign * work[s, SW_UZ]
    return 0.0, 0.0


@jit
def ring_force(segments, work, pieces, ring, skip=-1):
    """``sum_s T_s u_s`` [N] over the segments with an end at ``ring`` (but ``skip``): the net pull on it."""
    fx = 0.0
    fz = 0.0
    for s in range(N_SEGMENT):
        if segments[s, SG_ON] == 0.0 or s == skip:
            continue
        ux, uz = away(segments, work, s, ring)
        t = pieces[int(segments[s, SG_PIECE]), PW_TENSION]
        fx += t * ux
        fz += t * uz
    return fx, fz


@jit
def ring_load(segments, work, pieces, ring):
    """Ring equilibrium tension [N]: the pull on ``ring`` of its segments other than its ring strap
    (B6 for R1, B5 for R2), which the strap, or the vehicle for a fixed ring, balances."""
    fx, fz = ring_force(segments, work, pieces, ring, RING_STRAPS[ring])
    return math.sqrt(fx * fx + fz * fz)


@jit
def segment_ring(segments, s):
    """The ring (0, 1) at an end of segment ``s``, -1 none."""
    for e in range(2):
        col = SG_END + N_END * e
        if segments[s, col + EN_KIND] == END_RING:
            return int(segments[s, col + EN_A])
    return -1


@jit
def evaluate(segments, pieces_p, piece_state, links, rings, ring_state, reel_state, materials, curves, points,
             material_state, vehicle, vrow, ring_at, body, work, pieces, residual):
    """Geometry and tensions with the rings at ``ring_at``; the net pull on each free ring into
    ``residual`` (4,): R1 x, z, R2 x, z [N]."""
    segment_geometry(segments, vehicle, vrow, ring_at, ring_state, body, work)
    piece_tensions(segments, pieces_p, piece_state, links, reel_state, materials, curves, points, material_state,
                   work, pieces)
    for r in range(2):
        fx = 0.0
        fz = 0.0
        if rings[r, RG_KIND] == RING_FREE:
            fx, fz = ring_force(segments, work, pieces, r)
        residual[2 * r] = fx
        residual[2 * r + 1] = fz


@jit
def _solve_small(a, b, n, x):
    """x = a^-1 b for the leading n x n block (Gaussian elimination, partial pivoting, in place);
    False when singular."""
    for i in range(n):
        p = i
        for k in range(i + 1, n):
            if abs(a[k, i]) > abs(a[p, i]):
                p = k
        if abs(a[p, i]) < 1.0e-12:
            return False
        if p != i:
            for c in range(n):
                a[i, c], a[p, c] = a[p, c], a[i, c]
            b[i], b[p] = b[p], b[i]
        for k in range(i + 1, n):
            f = a[k, i] / a[i, i]
            for c in range(i, n):
                a[k, c] -= f * a[i, c]
            b[k] -= f * b[i]
    for i in range(n - 1, -1, -1):
        v = b[i]
        for c in range(i + 1, n):
            v -= a[i, c] * x[c]
        x[i] = v / a[i, i]
    return True


@jit
def balance_rings(segments, pieces_p, piece_state, links, rings, ring_state, reel_state, materials, curves,
                  points, material_state, vehicle, vrow, ring_at, body, work, pieces, newton):
    """Place every free ring where the pull on it vanishes (ADV-R1), from ``ring_at`` (vehicle frame,
    updated in place), leaving the geometry and tensions of the balanced state in ``work`` and
    ``pieces``. Returns the first ring that did not converge within its iteration limit (its
    residual in ``ring_state[r, RS_FAILED]``), or -1."""
    free = 0
    index = newton[:, 7]   # which unknown is which ring coordinate: 2 r + c
    limit = 0
    for r in range(2):
        ring_state[r, RS_FAILED] = -1.0
        if rings[r, RG_KIND] == RING_FREE:
            for c in range(2):
                index[free] = 2 * r + c
                free += 1
            limit = max(limit, int(rings[r, RG_ITERATIONS]))
    jac = newton[:4, :4]
    res = newton[:, 4]
    trial = newton[:, 5]
    step = newton[:, 6]
    for it in range(limit + 1):
        evaluate(segments, pieces_p, piece_state, links, rings, ring_state, reel_state, materials, curves, points,
                 material_state, vehicle, vrow, ring_at, body, work, pieces, res)
        converged = True
        for r in range(2):
            if rings[r, RG_KIND] == RING_FREE and math.hypot(res[2 * r], res[2 * r + 1]) > rings[r, RG_TOLERANCE]:
                converged = False
        if converged or free == 0:
            return -1
        if it == limit:
            break
        for j in range(free):
            rj = int(index[j])
            ring_at[rj // 2, rj % 2] += _FD_STEP
            evaluate(segments, pieces_p, piece_state, links, rings, ring_state, reel_state, materials, curves,
                     points, material_state, vehicle, vrow, ring_at, body, work, pieces, trial)
            ring_at[rj // 2, rj % 2] -= _FD_STEP
            for i in range(free):
                jac[i, j] = (trial[int(index[i])] - res[int(index[i])]) / _FD_STEP
        for i in range(free):
            trial[i] = -res[int(index[i])]
        singular = not _solve_small(jac, trial, free, step)   # the step in the vehicle frame
        c = math.cos(vehicle[vrow, THETA])
        sn = math.sin(vehicle[vrow, THETA])
        for r in range(2):
            if rings[r, RG_KIND] != RING_FREE:
                continue
            i = 0
            while int(index[i]) != 2 * r:
                i += 1
            if singular:   # no stiffness: move along the pull, which slackens what pulls
                fx, fz = res[2 * r], res[2 * r + 1]
                f = math.hypot(fx, fz)
                vx = rings[r, RG_STEP] * (fx * c - fz * sn) / f if f > 0.0 else 0.0
                vz = rings[r, RG_STEP] * (fx * sn + fz * c) / f if f > 0.0 else 0.0
            else:
                vx, vz = step[i], step[i + 1]
            m = math.hypot(vx, vz)
            if m > rings[r, RG_STEP]:   # at most its largest step
                vx *= rings[r, RG_STEP] / m
                vz *= rings[r, RG_STEP] / m
            ring_at[r, 0] += vx
            ring_at[r, 1] += vz
    for r in range(2):
        if rings[r, RG_KIND] == RING_FREE and math.hypot(res[2 * r], res[2 * r + 1]) > rings[r, RG_TOLERANCE]:
            ring_state[r, RS_FAILED] = math.hypot(res[2 * r], res[2 * r + 1])
            return r
    return -1


@jit
def friction_excess(t_high, t_low, cos_phi, mu, capstan):
    """How far the pair exceeds its friction at the meeting point [N] (positive: it slips).

    Normal-force law: ``(T_high - T_low) - mu |T_high u_j + T_low u_k|`` with
    ``cos(phi) = u_j . u_k``; capstan: ``T_high - T_low exp(mu (pi - phi))``.
    """
    if capstan:
        phi = math.acos(min(1.0, max(-1.0, cos_phi)))
        return t_high - t_low * math.exp(mu * (math.pi - phi))
    n2 = t_high * t_high + t_low * t_low + 2.0 * t_high * t_low * cos_phi
    return (t_high - t_low) - mu * math.sqrt(max(n2, 0.0))


@jit
def slip_links(segments, pieces_p, piece_state, links, link_state, reel_state, materials, curves, points,
               material_state, work, pieces):
    """Settle the friction links once per accepted step (ADV-P3): a link that no longer sticks moves
    webbing from its slacker piece to its tighter one until the excess over sliding friction is
    zero. Two sweeps over the chain, so that neighbouring links see each other's slip."""
    for _sweep in range(2):
        for k in range(N_LINK):
            kind = links[k, LK_KIND]
            if kind != LINK_FRICTION and kind != LINK_CAPSTAN:
                continue
            sj = int(links[k, LK_J])
            sk = int(links[k, LK_K])
            gj = int(segments[sj, SG_PIECE])
            gk = int(segments[sk, SG_PIECE])
            ring = int(links[k, LK_RING])
            ujx, ujz = away(segments, work, sj, ring)
            ukx, ukz = away(segments, work, sk, ring)
            cos_phi = ujx * ukx + ujz * ukz
            tj = pieces[gj, PW_TENSION]
            tk = pieces[gk, PW_TENSION]
            high, low = (gj, gk) if tj >= tk else (gk, gj)
            capstan = kind == LINK_CAPSTAN
            if friction_excess(pieces[high, PW_TENSION], pieces[low, PW_TENSION], cos_phi, links[k, LK_STATIC],
                               capstan) <= 0.0:
                continue
            mu = links[k, LK_SLIDING]
            dh = pieces[high, PW_DELTA]
            dl = pieces[low, PW_DELTA]
            lo = 0.0
            hi = _SLIP_START
            while hi < _SLIP_MAX:
                th = piece_force(pieces_p, high, dh - hi, materials, curves, points, material_state, reel_state)
                tl = piece_force(pieces_p, low, dl + hi, materials, curves, points, material_state, reel_state)
                if friction_excess(th, tl, cos_phi, mu, capstan) <= 0.0:
                    break
                lo = hi
                hi *= 2.0
            for _ in range(60):
                mid = 0.5 * (lo + hi)
                th = piece_force(pieces_p, high, dh - mid, materials, curves, points, material_state, reel_state)
                tl = piece_force(pieces_p, low, dl + mid, materials, curves, points, material_state, reel_state)
                if friction_excess(th, tl, cos_phi, mu, capstan) > 0.0:
                    lo = mid
                else:
                    hi = mid
            x = hi
            piece_state[high, PS_OFFSET] += x
            piece_state[low, PS_OFFSET] -= x
            link_state[k, LS_SLIP] += x if high == gj else -x
            pieces[high, PW_DELTA] = dh - x
            pieces[low, PW_DELTA] = dl + x
            pieces[high, PW_TENSION] = piece_force(pieces_p, high, dh - x, materials, curves, points,
                                                   material_state, reel_state)
            pieces[low, PW_TENSION] = piece_force(pieces_p, low, dl + x, materials, curves, points, material_state,
                                                  reel_state)
            pieces[high, PW_UNADJUSTED] = pieces[high, PW_TENSION]
            pieces[low, PW_UNADJUSTED] = pieces[low, PW_TENSION]


@jit
def anchor_acceleration(vehicle, vrow, x, z):
    """Inertial acceleration [m/s^2] of the vehicle-fixed point ``(x, z)`` (vehicle frame):
    ``a_0 + alpha x r + omega x (omega x r)``."""
    px, pz = vehicle_point(vehicle, vrow, x, z)
    dx = px - vehicle[vrow, X]
    dz = pz - vehicle[vrow, Z]
    w = vehicle[vrow, OMEGA]
    alpha = vehicle[vrow, ALPHA]
    return vehicle[vrow, AX] + alpha * dz - w * w * dx, vehicle[vrow, AZ] - alpha * dx - w * w * dz


@jit
def reel_locks(reels, reel_state, r, t, dt, vehicle, vrow, rate):
    """Whether reel ``r`` (unlocked) locks at the end of an accepted step ending at ``t`` [s], with
    its piece's feed-out ``rate`` [m/s] there."""
    if reels[r, RL_SENSING] == 1.0:
        lock_time = reels[r, RL_LOCK_TIME]
        if lock_time > 0.0:
            return t >= lock_time
        limit = reels[r, RL_ACCELERATION]
        if limit > 0.0:
            ax, az = anchor_acceleration(vehicle, vrow, reels[r, RL_ANCHOR], reels[r, RL_ANCHOR + 1])
            if math.hypot(ax, az) > limit:
                return True
        pitch = reels[r, RL_PITCH]
        return pitch > 0.0 and abs(vehicle[vrow, THETA]) > pitch
    limit = reels[r, RL_RATE]
    if limit > 0.0 and rate > limit:
        return True
    limit = reels[r, RL_FEED_ACCELERATION]
    return limit > 0.0 and dt > 0.0 and (rate - reel_state[r, RLS_RATE]) / dt > limit


@jit
def update_reels(segments, pieces_p, piece_state, reels, reel_state, t, dt, vehicle, vrow, work, pieces):
    """Once per accepted step: lock the reels whose trigger has come; an unlocked reel's piece has
    paid out to zero elongation (its offset follows its length)."""
    for r in range(N_REEL):
        if reels[r, RL_ON] == 0.0 or reel_state[r, RLS_LOCKED] >= 0.0:
            continue
        g = int(reels[r, RL_PIECE])
        rate = pieces[g, PW_RATE]
        piece_state[g, PS_OFFSET] += pieces[g, PW_DELTA]   # taut at zero tension
        pieces[g, PW_DELTA] = 0.0
        if reel_locks(reels, reel_state, r, t, dt, vehicle, vrow, rate):
            reel_state[r, RLS_LOCKED] = t
        reel_state[r, RLS_RATE] = rate


@jit
def update_materials(pieces_p, materials, curves, points, material_state, pieces):
    """Once per accepted step: each piece's webbing history at its end-of-step elongation."""
    for g in range(N_SEGMENT):
        if pieces_p[g, PC_ON] == 0.0:
            continue
        x = pieces[g, PW_DELTA]
        if pieces_p[g, PC_STRAIN] != 0.0:
            x /= pieces_p[g, PC_LENGTH]
        cmat.material_update(materials, int(pieces_p[g, PC_MATERIAL]), curves, points, x, material_state, g)
