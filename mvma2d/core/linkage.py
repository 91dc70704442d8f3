"""Kinematics and mass properties of the planar linkage (Modules 2, 3 and 7).

Every point of the linkage is a chain of terms ``a * u(theta)`` added to the
upper torso centre of mass ``(X2, Z2)``, where ``u`` is ``e(th) = (cos th,
-sin th)`` or ``n(th) = (sin th, cos th)`` (the tutorial's counterclockwise
angles with z down) and ``a`` is a constant length or a coordinate (the neck
length, the shoulder excursion). For each point this module fills its
position ``r``, its Jacobian ``J = dr/dq`` and its velocity-product term
``gamma`` so that ``d2r/dt2 = J qdd + gamma``; from those come the mass matrix
``M = sum m J^T J + sum I e_th e_th^T`` and ``h = sum m J^T gamma``, with the
equations of motion ``M qdd + h = Q``.

Body axes point from a body's centre of mass toward its distal end (toward
the feet): ``i = -e(th), k = -n(th)`` for the head and torso, ``i = e(th),
k = n(th)`` for legs and arms (verified against Figure 13-22's contact point).
"""

import math

import numpy as np

from mvma2d.core._jit import helper, jit, jit_allocating
from mvma2d.core.layout import (
    LN,
    NQ,
    P_ELBOW_TO_LOWER_ARM_CM,
    P_GRAVITY,
    P_HEAD_CM_TO_UPPER_NECK,
    P_HIP_TO_UPPER_LEG_CM,
    P_INERTIA,
    P_KNEE_TO_LOWER_LEG_CM,
    P_LOWER_SPINE_TO_LOWER_CM,
    P_LOWER_TORSO_LENGTH,
    P_MASS,
    P_MIDDLE_TORSO_LENGTH,
    P_NECK_MASS,
    P_NECK_UPPER_FRACTION,
    P_SHOULDER_REST_X,
    P_SHOULDER_REST_Z,
    P_SHOULDER_TO_UPPER_ARM_CM,
    P_UPPER_ARM_LENGTH,
    P_UPPER_LEG_LENGTH,
    P_UPPER_NECK_OFFSET,
    P_UPPER_SPINE_TO_MIDDLE_CM,
    P_UPPER_TORSO_CM_TO_LOWER_NECK,
    P_UPPER_TORSO_LENGTH,
    TH1,
    TH2,
    TH3,
    TH4,
    TH5,
    TH6,
    TH7,
    TH8,
    THN,
    X2,
    XS,
    Z2,
    ZS,
)

# points: the eight centres of mass (in body order), then joints 1-9
CM_HEAD, CM_UPPER_TORSO, CM_MIDDLE_TORSO, CM_LOWER_TORSO = 0, 1, 2, 3
CM_UPPER_LEG, CM_LOWER_LEG, CM_UPPER_ARM, CM_LOWER_ARM = 4, 5, 6, 7
J_UPPER_NECK, J_LOWER_NECK, J_UPPER_SPINE, J_LOWER_SPINE = 8, 9, 10, 11
J_HIP, J_KNEE, J_SHOULDER, J_ELBOW, J_SHOULDER_REST = 12, 13, 14, 15, 16
NP = 17

#: Sign of the body axes relative to e(th), n(th): -1 for head and torso, +1 for limbs.
AXIS_SIGN = np.array([-1.0, -1.0, -1.0, -1.0, 1.0, 1.0, 1.0, 1.0])

_E, _N = 0, 1  # which unit vector a term uses


#: Coordinates each point depends on (its nonzero Jacobian columns), -1 padded.
_C2 = [X2, Z2]
_NECK = _C2 + [TH2]
_HEAD = _NECK + [THN, LN]
_SPINE = _C2 + [TH2]
_ARM = _C2 + [TH2, XS, ZS]
_COLUMN_LISTS = (
    _HEAD + [TH1], _C2, _SPINE + [TH3], _SPINE + [TH3, TH4], _SPINE + [TH3, TH4, TH5],
    _SPINE + [TH3, TH4, TH5, TH6], _ARM + [TH7], _ARM + [TH7, TH8],
    _HEAD, _NECK, _SPINE, _SPINE + [TH3], _SPINE + [TH3, TH4], _SPINE + [TH3, TH4, TH5],
    _ARM, _ARM + [TH7], _C2 + [TH2],
)
COLUMNS = np.full((NP, 8), -1, dtype=np.int64)
N_COLUMNS = np.zeros(NP, dtype=np.int64)
for _p, _cols in enumerate(_COLUMN_LISTS):
    COLUMNS[_p, :len(_cols)] = sorted(_cols)  # ascending, so assemble visits only the upper triangle
    N_COLUMNS[_p] = len(_cols)


@helper
def _copy(src, dst, pos, jac, gam):
    pos[dst, 0] = pos[src, 0]
    pos[dst, 1] = pos[src, 1]
    gam[dst, 0] = gam[src, 0]
    gam[dst, 1] = gam[src, 1]
    for i in range(N_COLUMNS[src]):
        k = COLUMNS[src, i]
        jac[dst, 0, k] = jac[src, 0, k]
        jac[dst, 1, k] = jac[src, 1, k]


@helper
def _add(p, a, a_rate, a_col, kind, th_col, c, s, qd, pos, jac, gam):
    """Add ``a * u(q[th_col])`` to point ``p``; ``a_col >= 0`` when ``a`` is coordinate ``a_col``.

    ``c, s`` are the cosine and sine of that angle (computed once per evaluation).
    """
    w = qd[th_col]
    if kind == _E:   # e = (c, -s), e' = (-s, -c), e'' = -e
        ux, uz, dx, dz = c, -s, -s, -c
    else:            # n = (s, c), n' = (c, -s) = e, n'' = -n
        ux, uz, dx, dz = s, c, c, -s
    pos[p, 0] += a * ux
    pos[p, 1] += a * uz
    jac[p, 0, th_col] += a * dx
    jac[p, 1, th_col] += a * dz
    gam[p, 0] += -a * w * w * ux + 2.0 * a_rate * w * dx
    gam[p, 1] += -a * w * w * uz + 2.0 * a_rate * w * dz
    if a_col >= 0:
        jac[p, 0, a_col] += ux
        jac[p, 1, a_col] += uz


@jit
def kinematics(params, q, qd, pos, jac, gam):
    """Positions, Jacobians and velocity-product terms of the 17 linkage points.

    Parameters
    ----------
    params : ndarray (N_LINKAGE,)
        Linkage parameters (layout.P_*), SI.
    q, qd : ndarray (14,)
        Generalized coordinates and rates [m, rad, m/s, rad/s].
    pos : ndarray (17, 2)
        Filled with point positions [m] (inertial x, z).
    jac : ndarray (17, 2, 14)
        Filled with dr/dq. Allocate it with ``np.zeros``: only the columns a
        point depends on (``COLUMNS``) are written, the others stay zero.
    gam : ndarray (17, 2)
        Filled with the velocity-product accelerations (dJ/dt) qd [m/s^2].
    """
    pos[:] = 0.0
    gam[:] = 0.0
    for p in range(NP):  # the other columns of jac are never written, so never read
        for a in range(N_COLUMNS[p]):
            jac[p, 0, COLUMNS[p, a]] = 0.0
            jac[p, 1, COLUMNS[p, a]] = 0.0
    c1, s1 = math.cos(q[TH1]), math.sin(q[TH1])
    c2, s2 = math.cos(q[TH2]), math.sin(q[TH2])
    c3, s3 = math.cos(q[TH3]), math.sin(q[TH3])
    c4, s4 = math.cos(q[TH4]), math.sin(q[TH4])
    c5, s5 = math.cos(q[TH5]), math.sin(q[TH5])
    c6, s6 = math.cos(q[TH6]), math.sin(q[TH6])
    c7, s7 = math.cos(q[TH7]), math.sin(q[TH7])
    c8, s8 = math.cos(q[TH8]), math.sin(q[TH8])
    cn, sn = math.cos(q[THN]), math.sin(q[THN])
    base = CM_UPPER_TORSO
    pos[base, 0] = q[X2]
    pos[base, 1] = q[Z2]
    jac[base, 0, X2] = 1.0
    jac[base, 1, Z2] = 1.0
    l2 = params[P_UPPER_TORSO_CM_TO_LOWER_NECK]
    # neck and head: j2 = c2 + l2 e(th2); j1 = j2 + Ln e(thn); c1 = j1 + l1 e(th1) + C n(th1)
    _copy(base, J_LOWER_NECK, pos, jac, gam)
    _add(J_LOWER_NECK, l2, 0.0, -1, _E, TH2, c2, s2, qd, pos, jac, gam)
    _copy(J_LOWER_NECK, J_UPPER_NECK, pos, jac, gam)
    _add(J_UPPER_NECK, q[LN], qd[LN], LN, _E, THN, cn, sn, qd, pos, jac, gam)
    _copy(J_UPPER_NECK, CM_HEAD, pos, jac, gam)
    _add(CM_HEAD, params[P_HEAD_CM_TO_UPPER_NECK], 0.0, -1, _E, TH1, c1, s1, qd, pos, jac, gam)
    _add(CM_HEAD, params[P_UPPER_NECK_OFFSET], 0.0, -1, _N, TH1, c1, s1, qd, pos, jac, gam)
    # torso chain down to the hip: distal axes are -e(th)
    _copy(base, J_UPPER_SPINE, pos, jac, gam)
    _add(J_UPPER_SPINE, -(params[P_UPPER_TORSO_LENGTH] - l2), 0.0, -1, _E, TH2, c2, s2, qd, pos, jac, gam)
    _copy(J_UPPER_SPINE, CM_MIDDLE_TORSO, pos, jac, gam)
    _add(CM_MIDDLE_TORSO, -params[P_UPPER_SPINE_TO_MIDDLE_CM], 0.0, -1, _E, TH3, c3, s3, qd, pos, jac, gam)
    _copy(J_UPPER_SPINE, J_LOWER_SPINE, pos, jac, gam)
    _add(J_LOWER_SPINE, -params[P_MIDDLE_TORSO_LENGTH], 0.0, -1, _E, TH3, c3, s3, qd, pos, jac, gam)
    _copy(J_LOWER_SPINE, CM_LOWER_TORSO, pos, jac, gam)
    _add(CM_LOWER_TORSO, -params[P_LOWER_SPINE_TO_LOWER_CM], 0.0, -1, _E, TH4, c4, s4, qd, pos, jac, gam)
    _copy(J_LOWER_SPINE, J_HIP, pos, jac, gam)
    _add(J_HIP, -params[P_LOWER_TORSO_LENGTH], 0.0, -1, _E, TH4, c4, s4, qd, pos, jac, gam)
    # leg: distal axes e(th)
    _copy(J_HIP, CM_UPPER_LEG, pos, jac, gam)
    _add(CM_UPPER_LEG, params[P_HIP_TO_UPPER_LEG_CM], 0.0, -1, _E, TH5, c5, s5, qd, pos, jac, gam)
    _copy(J_HIP, J_KNEE, pos, jac, gam)
    _add(J_KNEE, params[P_UPPER_LEG_LENGTH], 0.0, -1, _E, TH5, c5, s5, qd, pos, jac, gam)
    _copy(J_KNEE, CM_LOWER_LEG, pos, jac, gam)
    _add(CM_LOWER_LEG, params[P_KNEE_TO_LOWER_LEG_CM], 0.0, -1, _E, TH6, c6, s6, qd, pos, jac, gam)
    # shoulder: j9 = c2 + xr i2 + zr k2, j7 = j9 + xs i2 + zs k2 (i2 = -e, k2 = -n)
    _copy(base, J_SHOULDER_REST, pos, jac, gam)
    _add(J_SHOULDER_REST, -params[P_SHOULDER_REST_X], 0.0, -1, _E, TH2, c2, s2, qd, pos, jac, gam)
    _add(J_SHOULDER_REST, -params[P_SHOULDER_REST_Z], 0.0, -1, _N, TH2, c2, s2, qd, pos, jac, gam)
    _copy(J_SHOULDER_REST, J_SHOULDER, pos, jac, gam)
    _add_axis(J_SHOULDER, q[XS], qd[XS], XS, _E, c2, s2, qd, pos, jac, gam)
    _add_axis(J_SHOULDER, q[ZS], qd[ZS], ZS, _N, c2, s2, qd, pos, jac, gam)
    # arm
    _copy(J_SHOULDER, CM_UPPER_ARM, pos, jac, gam)
    _add(CM_UPPER_ARM, params[P_SHOULDER_TO_UPPER_ARM_CM], 0.0, -1, _E, TH7, c7, s7, qd, pos, jac, gam)
    _copy(J_SHOULDER, J_ELBOW, pos, jac, gam)
    _add(J_ELBOW, params[P_UPPER_ARM_LENGTH], 0.0, -1, _E, TH7, c7, s7, qd, pos, jac, gam)
    _copy(J_ELBOW, CM_LOWER_ARM, pos, jac, gam)
    _add(CM_LOWER_ARM, params[P_ELBOW_TO_LOWER_ARM_CM], 0.0, -1, _E, TH8, c8, s8, qd, pos, jac, gam)


@helper
def _add_axis(p, a, a_rate, a_col, kind, c, s, qd, pos, jac, gam):
    """Add a coordinate times an upper torso axis (i2 = -e(th2) or k2 = -n(th2)); c, s of th2."""
    # -a u(th2): a negative coefficient whose coordinate column carries -u
    _add(p, -a, -a_rate, -1, kind, TH2, c, s, qd, pos, jac, gam)
    if kind == _E:
        jac[p, 0, a_col] -= c
        jac[p, 1, a_col] += s
    else:
        jac[p, 0, a_col] -= s
        jac[p, 1, a_col] -= c


#: Points 0 to N_MASS_POINTS - 1 carry mass: the eight centres of mass and the two neck joints.
N_MASS_POINTS = 10


@jit
def point_mass(params, p):
    """Mass at point ``p`` [kg]: a body mass at its centre, the neck mass split between joints 1 and 2."""
    if p < 8:
        return params[P_MASS + p]
    f = params[P_NECK_UPPER_FRACTION]
    if p == J_UPPER_NECK:
        return f * params[P_NECK_MASS]
    if p == J_LOWER_NECK:
        return (1.0 - f) * params[P_NECK_MASS]
    return 0.0


@jit
def point_masses(params, masses):
    """Fill ``masses`` (17,) with the mass at every point [kg] (zero where none)."""
    for p in range(NP):
        masses[p] = point_mass(params, p)


#: The angle and length columns of each mass point's upper-triangle products, flattened
#: (entries _PAIR_START[p]:_PAIR_START[p + 1] belong to point p) so that assemble's inner
#: loop has no branches. X2 and Z2 are left out: their Jacobian columns are the unit
#: vectors of x and z for every point, so their rows of M are plain sums of m dr/dq.
_PAIRS = [[(COLUMNS[p, a], COLUMNS[p, b]) for a in range(N_COLUMNS[p]) for b in range(a, N_COLUMNS[p])
           if COLUMNS[p, a] > Z2] for p in range(N_MASS_POINTS)]
_PAIR_START = np.cumsum([0] + [len(x) for x in _PAIRS])
_PAIR_I = np.array([i for x in _PAIRS for i, _ in x], dtype=np.int64)
_PAIR_J = np.array([j for x in _PAIRS for _, j in x], dtype=np.int64)


@jit
def assemble(params, jac, gam, qd, M, h):
    """Mass matrix and velocity-product terms from the point Jacobians.

    Fills ``M`` (14, 14) and ``h`` (14,) so that ``M qdd + h = Q``.
    """
    M[:] = 0.0
    h[:] = 0.0
    for p in range(N_MASS_POINTS):
        mass = point_mass(params, p)
        jx = jac[p, 0]
        jz = jac[p, 1]
        M[X2, X2] += mass
        for k in range(_PAIR_START[p], _PAIR_START[p + 1]):
            i = _PAIR_I[k]
            j = _PAIR_J[k]
            M[i, j] += mass * (jx[i] * jx[j] + jz[i] * jz[j])
        gx = mass * gam[p, 0]
        gz = mass * gam[p, 1]
        for a in range(N_COLUMNS[p]):
            i = COLUMNS[p, a]
            h[i] += jx[i] * gx + jz[i] * gz
            if i > Z2:
                M[X2, i] += mass * jx[i]
                M[Z2, i] += mass * jz[i]
    M[Z2, Z2] = M[X2, X2]
    for b in range(8):
        M[TH1 + b, TH1 + b] += params[P_INERTIA + b]
    for i in range(NQ):
        for j in range(i + 1, NQ):
            M[j, i] = M[i, j]


@jit_allocating
def gravity_forces(params, q, Q):
    """Generalized gravity forces [N, N-m]: Q = sum m g dz/dq over every mass point."""
    pos = np.empty((NP, 2))
    jac = np.zeros((NP, 2, NQ))
    gam = np.empty((NP, 2))
    kinematics(params, q, np.zeros(NQ), pos, jac, gam)
    Q[:] = 0.0
    add_gravity(params, jac, Q)


@jit
def add_gravity(params, jac, Q):
    """Add the gravity generalized forces given the point Jacobians."""
    g = params[P_GRAVITY]
    for p in range(N_MASS_POINTS):
        mg = point_mass(params, p) * g
        for a in range(N_COLUMNS[p]):
            k = COLUMNS[p, a]
            Q[k] += mg * jac[p, 1, k]


@jit_allocating
def mass_matrix(params, q, qd, M, h):
    """Mass matrix M and velocity-product terms h at a state (M qdd + h = Q)."""
    pos = np.empty((NP, 2))
    jac = np.zeros((NP, 2, NQ))
    gam = np.empty((NP, 2))
    kinematics(params, q, qd, pos, jac, gam)
    assemble(params, jac, gam, qd, M, h)


#: Elimination order: the head, spine-and-leg and arm branches, then the upper torso base.
#: No point depends on coordinates of two branches, so M couples branches only through the
#: base (an arrowhead of blocks): each branch block is factored on its own and the base
#: takes the Schur complement. Rows ``_BRANCH_START[b]:_BRANCH_START[b + 1]`` of ORDER
#: are branch ``b``; the last three rows are the base.
ORDER = np.array([TH1, THN, LN, TH3, TH4, TH5, TH6, TH7, TH8, XS, ZS, X2, Z2, TH2])
_BRANCH_START = np.array([0, 3, 7, 11])
_BASE = 11


@jit
def solve(M, rhs, bound, x, L):
    """Solve M x = rhs for the linkage's mass matrix by block Cholesky factorisation.

    Works in the elimination ``ORDER``, never touching the entries between
    branches, which are zero. Returns the coordinate of the first failing
    pivot, or -1: a pivot fails when it falls below ``bound`` times its
    diagonal entry (the deck's relative error bound, card 102 field 8). ``L``
    is scratch (14, 15): the factor, and in its last column the permuted
    solution.
    """
    n = NQ
    y = n  # column of L holding the permuted right-hand side, then the solution
    for b in range(3):
        lo = _BRANCH_START[b]
        hi = _BRANCH_START[b + 1]
        for j in range(lo, hi):
            cj = ORDER[j]
            s = M[cj, cj]
            for k in range(lo, j):
                s -= L[j, k] * L[j, k]
            if not s > bound * M[cj, cj]:
                return cj
            d = math.sqrt(s)
            L[j, j] = d
            inv = 1.0 / d
            for i in range(j + 1, hi):
                t = M[ORDER[i], cj]
                for k in range(lo, j):
                    t -= L[i, k] * L[j, k]
                L[i, j] = t * inv
            for i in range(_BASE, n):
                t = M[ORDER[i], cj]
                for k in range(lo, j):
                    t -= L[i, k] * L[j, k]
                L[i, j] = t * inv
        for i in range(lo, hi):  # forward: L y = P rhs within the branch
            t = rhs[ORDER[i]]
            for k in range(lo, i):
                t -= L[i, k] * L[k, y]
            L[i, y] = t / L[i, i]
    for j in range(_BASE, n):  # the base: Schur complement of the three branches
        cj = ORDER[j]
        s = M[cj, cj]
        for k in range(j):
            s -= L[j, k] * L[j, k]
        if not s > bound * M[cj, cj]:
            return cj
        d = math.sqrt(s)
        L[j, j] = d
        inv = 1.0 / d
        for i in range(j + 1, n):
            t = M[ORDER[i], cj]
            for k in range(j):
                t -= L[i, k] * L[j, k]
            L[i, j] = t * inv
        t = rhs[cj]
        for k in range(j):
            t -= L[j, k] * L[k, y]
        L[j, y] = t / d
    for i in range(n - 1, _BASE - 1, -1):  # backward: L^T z = y, base first
        t = L[i, y]
        for k in range(i + 1, n):
            t -= L[k, i] * L[k, y]
        L[i, y] = t / L[i, i]
    for b in range(3):
        lo = _BRANCH_START[b]
        hi = _BRANCH_START[b + 1]
        for i in range(hi - 1, lo - 1, -1):
            t = L[i, y]
            for k in range(i + 1, hi):
                t -= L[k, i] * L[k, y]
            for k in range(_BASE, n):
                t -= L[k, i] * L[k, y]
            L[i, y] = t / L[i, i]
    for i in range(n):
        x[ORDER[i]] = L[i, y]
    return -1


@jit
def point(p_base, body, xi, zeta, q, qd, pos, jac, gam, r, J, g):
    """A body-fixed point ``xi i_b + zeta k_b`` from point ``p_base`` (usually the body's centre of mass).

    Fills r (2,), J (2, 14) and g (2,) for the point, from the linkage
    kinematics already computed in pos, jac, gam.
    """
    th_col = TH1 + body
    th = q[th_col]
    w = qd[th_col]
    sign = AXIS_SIGN[body]
    c = math.cos(th)
    s = math.sin(th)
    # offset = sign * (xi e + zeta n); its derivative sign * (xi e' + zeta n')
    ox = sign * (xi * c + zeta * s)
    oz = sign * (-xi * s + zeta * c)
    dx = sign * (-xi * s + zeta * c)
    dz = sign * (-xi * c - zeta * s)
    r[0] = pos[p_base, 0] + ox
    r[1] = pos[p_base, 1] + oz
    for k in range(NQ):
        J[0, k] = jac[p_base, 0, k]
        J[1, k] = jac[p_base, 1, k]
    J[0, th_col] += dx
    J[1, th_col] += dz
    g[0] = gam[p_base, 0] - w * w * ox
    g[1] = gam[p_base, 1] - w * w * oz


@jit
def add_point_force(J, fx, fz, Q):
    """Q += J^T F for a force (fx, fz) [N] at a point with Jacobian J."""
    for k in range(NQ):
        Q[k] += J[0, k] * fx + J[1, k] * fz


@jit
def relative_angles(q, qd, psi, psid):
    """The eight relative joint angles and rates (see layout.py for the definitions)."""
    pi = math.pi
    psi[0] = q[TH1] - q[THN]
    psi[1] = q[THN] - q[TH2]
    psi[2] = q[TH2] - q[TH3]
    psi[3] = q[TH3] - q[TH4]
    psi[4] = q[TH4] - q[TH5] - pi
    psi[5] = q[TH5] - q[TH6]
    psi[6] = q[TH2] - q[TH7] - pi
    psi[7] = q[TH7] - q[TH8]
    psid[0] = qd[TH1] - qd[THN]
    psid[1] = qd[THN] - qd[TH2]
    psid[2] = qd[TH2] - qd[TH3]
    psid[3] = qd[TH3] - qd[TH4]
    psid[4] = qd[TH4] - qd[TH5]
    psid[5] = qd[TH5] - qd[TH6]
    psid[6] = qd[TH2] - qd[TH7]
    psid[7] = qd[TH7] - qd[TH8]


#: coordinate of the link nearer the head (a) and nearer the feet (b) at each joint
JOINT_A = np.array([TH1, THN, TH2, TH3, TH4, TH5, TH2, TH7])
JOINT_B = np.array([THN, TH2, TH3, TH4, TH5, TH6, TH7, TH8])


@jit
def add_joint_torque(joint, torque, Q):
    """A joint torque [N-m] that tends to increase the relative angle: +T on link a, -T on link b."""
    Q[JOINT_A[joint]] += torque
    Q[JOINT_B[joint]] -= torque


@jit_allocating
def point_motion(params, Q, QD, QDD, pos_out, vel_out, acc_out):
    """Position, velocity and acceleration of the 17 points for every recorded row.

    Q, QD, QDD : (n, 14); pos_out, vel_out, acc_out : (n, 17, 2), inertial SI.
    """
    pos = np.empty((NP, 2))
    jac = np.zeros((NP, 2, NQ))
    gam = np.empty((NP, 2))
    for row in range(Q.shape[0]):
        kinematics(params, Q[row], QD[row], pos, jac, gam)
        for p in range(NP):
            for c in range(2):
                v = 0.0
                a = gam[p, c]
                for k in range(NQ):
                    v += jac[p, c, k] * QD[row, k]
                    a += jac[p, c, k] * QDD[row, k]
                pos_out[row, p, c] = pos[p, c]
                vel_out[row, p, c] = v
                acc_out[row, p, c] = a
