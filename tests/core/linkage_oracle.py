"""Independent symbolic reference for the planar 8-body occupant linkage.

This module is a test oracle for ``mvma2d.core.linkage``: it re-derives the
equations of motion from the model statement alone (no code shared with the
kernel or with ``mvma2d.pack``) and turns them into numerical functions.

Derivation (Lagrange, done once per process with sympy):

* every mass point (the eight body centres of mass c1-c8 and the two neck point
  masses at j1 and j2) is written as an explicit (x, z) function of the 14
  generalized coordinates q;
* its velocity is ``v = (d pos / d q) qd`` (exact chain rule, qd independent
  symbols), and the kinetic energy is the scalar
  ``T = 1/2 sum m |v|^2 + 1/2 sum I_b thd_b^2``; the potential is
  ``V = -g sum m z``;
* generalized momenta ``p_i = dT/dqd_i``; mass matrix ``M_ij = dp_i/dqd_j``
  (the Hessian of T in qd); velocity terms
  ``h_i = sum_k (dp_i/dq_k) qd_k - dT/dq_i``, i.e. ``d/dt(dL/dqd) - dL/dq``
  without its ``M qdd`` part; gravity ``Q_i = -dV/dq_i``.

The expressions are lambdified with common-subexpression elimination.

Conventions: x forward, z down, gravity along +z; e(phi) = (cos phi, -sin phi),
n(phi) = (sin phi, cos phi). Coordinates in the order of ``mvma2d.core.layout``:
X2, Z2, th1..th8, thn, Ln, xs, zs. SI units throughout.
"""

from __future__ import annotations

import math
import threading

import numpy as np
import sympy as sp

NQ = 14
_TH1, _THN, _LN, _XS, _ZS = 2, 10, 11, 12, 13

#: keys of the scalar parameters, in the order the lambdified functions take them
SCALAR_KEYS = (
    "neck_mass", "neck_upper_fraction", "C", "l1", "l2", "L2", "d3", "L3", "d4", "L4",
    "d5", "L5", "d6", "xr", "zr", "d7", "L7", "d8", "g",
)
POINT_NAMES = ("c1", "c2", "c3", "c4", "c5", "c6", "c7", "c8",
               "j1", "j2", "j3", "j4", "j5", "j6", "j7", "j8", "j9")

# English-unit factors to SI (written here on purpose, not imported)
_IN = 0.0254
_LBF = 4.4482216152605
_FT = 0.3048
_MASS_EN = _LBF / _IN          # lb-s^2/in -> kg
_INERTIA_EN = _LBF * _IN       # lb-s^2-in -> kg m^2
_DEG = math.pi / 180.0


# --------------------------------------------------------------------------
# symbolic derivation
# --------------------------------------------------------------------------

def _e(phi):
    return sp.Matrix([sp.cos(phi), -sp.sin(phi)])


def _n(phi):
    return sp.Matrix([sp.sin(phi), sp.cos(phi)])


def _derive():
    q = sp.symbols("q0:14", real=True)
    qd = sp.symbols("qd0:14", real=True)
    m = sp.symbols("m1:9", positive=True)
    inertia = sp.symbols("I1:9", positive=True)
    (mn, f, C, l1, l2, L2, d3, L3, d4, L4, d5, L5, d6, xr, zr, d7, L7, d8,
     g) = sp.symbols(" ".join(SCALAR_KEYS), real=True)

    X2, Z2 = q[0], q[1]
    th = {b: q[_TH1 + b - 1] for b in range(1, 9)}
    thn, Ln, xs, zs = q[_THN], q[_LN], q[_XS], q[_ZS]

    ax_i, ax_k = {}, {}
    for b in range(1, 9):
        sign = -1 if b <= 4 else 1
        ax_i[b] = sign * _e(th[b])
        ax_k[b] = sign * _n(th[b])

    P = {}
    P["c2"] = sp.Matrix([X2, Z2])
    P["j2"] = P["c2"] - l2 * ax_i[2]
    P["j1"] = P["j2"] + Ln * _e(thn)
    P["c1"] = P["j1"] - l1 * ax_i[1] - C * ax_k[1]
    P["j3"] = P["c2"] + (L2 - l2) * ax_i[2]
    P["c3"] = P["j3"] + d3 * ax_i[3]
    P["j4"] = P["j3"] + L3 * ax_i[3]
    P["c4"] = P["j4"] + d4 * ax_i[4]
    P["j5"] = P["j4"] + L4 * ax_i[4]
    P["c5"] = P["j5"] + d5 * ax_i[5]
    P["j6"] = P["j5"] + L5 * ax_i[5]
    P["c6"] = P["j6"] + d6 * ax_i[6]
    P["j9"] = P["c2"] + xr * ax_i[2] + zr * ax_k[2]
    P["j7"] = P["j9"] + xs * ax_i[2] + zs * ax_k[2]
    P["c7"] = P["j7"] + d7 * ax_i[7]
    P["j8"] = P["j7"] + L7 * ax_i[7]
    P["c8"] = P["j8"] + d8 * ax_i[8]

    masses = [(m[b - 1], P[f"c{b}"]) for b in range(1, 9)]
    masses += [(f * mn, P["j1"]), ((1 - f) * mn, P["j2"])]

    qv = sp.Matrix(q)
    qdv = sp.Matrix(qd)
    T = sp.Integer(0)
    V = sp.Integer(0)
    for mass, pos in masses:
        v = pos.jacobian(qv) * qdv
        T += mass * (v[0] ** 2 + v[1] ** 2) / 2
        V += -g * mass * pos[1]
    for b in range(1, 9):
        T += inertia[b - 1] * qd[_TH1 + b - 1] ** 2 / 2

    mom = [sp.diff(T, qd[i]) for i in range(NQ)]
    M = sp.Matrix(NQ, NQ, lambda i, j: sp.diff(mom[i], qd[j]) if j >= i else 0)
    for i in range(NQ):
        for j in range(i):
            M[i, j] = M[j, i]
    h = sp.Matrix([sum(sp.diff(mom[i], q[k]) * qd[k] for k in range(NQ)) - sp.diff(T, q[i])
                   for i in range(NQ)])
    Qg = sp.Matrix([-sp.diff(V, q[i]) for i in range(NQ)])

    pv = list(m) + list(inertia) + [mn, f, C, l1, l2, L2, d3, L3, d4, L4, d5, L5, d6,
                                    xr, zr, d7, L7, d8, g]
    pts = sp.Matrix.hstack(*[P[name] for name in POINT_NAMES])   # 2 x 17

    def lam(args, expr):
        return sp.lambdify(args, expr, modules="numpy", cse=True)

    return {
        "M": lam([pv, q], M),
        "h": lam([pv, q, qd], h),
        "Qg": lam([pv, q], Qg),
        "TV": lam([pv, q, qd], [T, V]),
        "points": lam([pv, q], pts),
    }


_FUNCS = None
_LOCK = threading.Lock()


def _funcs():
    global _FUNCS
    if _FUNCS is None:
        with _LOCK:
            if _FUNCS is None:
                _FUNCS = _derive()
    return _FUNCS


# --------------------------------------------------------------------------
# numerical interface
# --------------------------------------------------------------------------

def _pvec(p) -> list[float]:
    masses = [float(x) for x in p["masses"]]
    inertias = [float(x) for x in p["inertias"]]
    if len(masses) != 8 or len(inertias) != 8:
        raise ValueError("masses and inertias need 8 values each")
    return masses + inertias + [float(p[k]) for k in SCALAR_KEYS]


def _qvec(x) -> list[float]:
    x = np.asarray(x, dtype=float).reshape(-1)
    if x.shape != (NQ,):
        raise ValueError(f"expected {NQ} values, got {x.shape}")
    return list(x)


def _full(x, shape) -> np.ndarray:
    return np.array(np.broadcast_to(np.asarray(x, dtype=float), shape))


def oracle_mass_matrix(p, q) -> np.ndarray:
    """Mass matrix M(q), (14, 14): T = 1/2 qd^T M qd."""
    return _full(_funcs()["M"](_pvec(p), _qvec(q)), (NQ, NQ))


def oracle_bias(p, q, qd) -> np.ndarray:
    """Velocity-product terms h(q, qd), (14,): M qdd + h = Q."""
    return _full(_funcs()["h"](_pvec(p), _qvec(q), _qvec(qd)), (NQ, 1)).reshape(NQ)


def oracle_gravity(p, q) -> np.ndarray:
    """Generalized gravity forces Q_gravity = -dV/dq, (14,)."""
    return _full(_funcs()["Qg"](_pvec(p), _qvec(q)), (NQ, 1)).reshape(NQ)


def oracle_accelerations(p, q, qd, Q_applied=None) -> np.ndarray:
    """qdd solving M qdd = Q_gravity + Q_applied - h."""
    rhs = oracle_gravity(p, q) - oracle_bias(p, q, qd)
    if Q_applied is not None:
        rhs = rhs + np.asarray(Q_applied, dtype=float)
    return np.linalg.solve(oracle_mass_matrix(p, q), rhs)


def oracle_energy(p, q, qd) -> tuple[float, float]:
    """(kinetic energy T, potential energy V), V = -g * sum(m z)."""
    T, V = _funcs()["TV"](_pvec(p), _qvec(q), _qvec(qd))
    return float(T), float(V)


def oracle_points(p, q) -> dict[str, np.ndarray]:
    """Inertial (x, z) of c1..c8 and j1..j9, each an array of shape (2,)."""
    pts = _full(_funcs()["points"](_pvec(p), _qvec(q)), (2, len(POINT_NAMES)))
    return {name: pts[:, k].copy() for k, name in enumerate(POINT_NAMES)}


def mass_points(p) -> list[tuple[str, float]]:
    """(point name, mass) of every mass point of the linkage."""
    out = [(f"c{b}", float(p["masses"][b - 1])) for b in range(1, 9)]
    f, mn = float(p["neck_upper_fraction"]), float(p["neck_mass"])
    out += [("j1", f * mn), ("j2", (1.0 - f) * mn)]
    return out


# --------------------------------------------------------------------------
# deck conversion (independent of mvma2d.pack)
# --------------------------------------------------------------------------

def _factors(deck):
    units = int(deck.controls.units)
    if units == 1:    # English: in, lb-s^2/in, lb-s^2-in, ft/s^2
        return {"length": _IN, "mass": _MASS_EN, "inertia": _INERTIA_EN, "gravity": _FT}
    if units == 2:    # metric: cm, kg, kg-cm^2, m/s^2
        return {"length": 0.01, "mass": 1.0, "inertia": 1e-4, "gravity": 1.0}
    raise ValueError(f"unknown unit system {units}")


def params_from_deck(deck) -> dict:
    """The oracle's parameter dict, SI, from an mvma2d Deck."""
    b = deck.body
    u = _factors(deck)
    L = u["length"]
    return {
        "masses": [u["mass"] * x for x in b.masses],
        "inertias": [u["inertia"] * x for x in b.moments_of_inertia],
        "neck_mass": u["mass"] * b.neck_mass,
        "neck_upper_fraction": float(b.neck_mass_upper_fraction),
        "C": L * b.upper_neck_offset,
        "l1": L * b.head_cm_to_upper_neck,
        "l2": L * b.upper_torso_cm_to_lower_neck,
        "L2": L * b.upper_torso_length,
        "d3": L * b.upper_spine_to_middle_torso_cm,
        "L3": L * b.middle_torso_length,
        "d4": L * b.lower_spine_to_lower_torso_cm,
        "L4": L * b.lower_torso_length,
        "d5": L * b.hip_to_upper_leg_cm,
        "L5": L * b.upper_leg_length,
        "d6": L * b.knee_to_lower_leg_cm,
        "xr": L * b.shoulder_rest_x,
        "zr": L * b.shoulder_rest_z,
        "d7": L * b.shoulder_to_upper_arm_cm,
        "L7": L * b.upper_arm_length,
        "d8": L * b.elbow_to_lower_arm_cm,
        "g": u["gravity"] * deck.controls.gravity,
    }


def initial_state_from_deck(deck) -> tuple[np.ndarray, np.ndarray]:
    """(q, qd) in SI for the deck's initial occupant state (vehicle at rest, zero pitch)."""
    ini = deck.initial
    L = _factors(deck)["length"]
    q = np.zeros(NQ)
    qd = np.zeros(NQ)
    q[0], q[1] = L * ini.x2, L * ini.z2
    qd[0], qd[1] = L * ini.x2_rate, L * ini.z2_rate
    q[_TH1:_THN + 1] = _DEG * np.asarray(ini.angles, dtype=float)
    qd[_TH1:_THN + 1] = _DEG * np.asarray(ini.angular_velocities, dtype=float)
    q[_LN], qd[_LN] = L * ini.neck_length, L * ini.neck_length_rate
    q[_XS], qd[_XS] = L * ini.shoulder_x, L * ini.shoulder_x_rate
    q[_ZS], qd[_ZS] = L * ini.shoulder_z, L * ini.shoulder_z_rate
    return q, qd


#: oracle scalar key -> name of its index constant in mvma2d.core.layout
LAYOUT_NAMES = {
    "neck_mass": "P_NECK_MASS", "neck_upper_fraction": "P_NECK_UPPER_FRACTION",
    "C": "P_UPPER_NECK_OFFSET", "l1": "P_HEAD_CM_TO_UPPER_NECK",
    "l2": "P_UPPER_TORSO_CM_TO_LOWER_NECK", "L2": "P_UPPER_TORSO_LENGTH",
    "d3": "P_UPPER_SPINE_TO_MIDDLE_CM", "L3": "P_MIDDLE_TORSO_LENGTH",
    "d4": "P_LOWER_SPINE_TO_LOWER_CM", "L4": "P_LOWER_TORSO_LENGTH",
    "d5": "P_HIP_TO_UPPER_LEG_CM", "L5": "P_UPPER_LEG_LENGTH",
    "d6": "P_KNEE_TO_LOWER_LEG_CM", "xr": "P_SHOULDER_REST_X", "zr": "P_SHOULDER_REST_Z",
    "d7": "P_SHOULDER_TO_UPPER_ARM_CM", "L7": "P_UPPER_ARM_LENGTH",
    "d8": "P_ELBOW_TO_LOWER_ARM_CM", "g": "P_GRAVITY",
}


def params_to_array(p, layout) -> np.ndarray:
    """Pack the oracle dict into the kernel's linkage array using ``layout``'s P_* indices."""
    a = np.zeros(layout.N_LINKAGE)
    a[layout.P_MASS:layout.P_MASS + 8] = p["masses"]
    a[layout.P_INERTIA:layout.P_INERTIA + 8] = p["inertias"]
    for key, attr in LAYOUT_NAMES.items():
        a[getattr(layout, attr)] = p[key]
    return a


def params_from_array(a, layout) -> dict:
    """Inverse of :func:`params_to_array`."""
    a = np.asarray(a, dtype=float)
    p = {
        "masses": [float(x) for x in a[layout.P_MASS:layout.P_MASS + 8]],
        "inertias": [float(x) for x in a[layout.P_INERTIA:layout.P_INERTIA + 8]],
    }
    for key, attr in LAYOUT_NAMES.items():
        p[key] = float(a[getattr(layout, attr)])
    return p
