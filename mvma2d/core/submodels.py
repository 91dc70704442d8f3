"""The force submodels of the occupant and the one signature they share.

Every force element the right-hand side sums is a *submodel*: a NamedTuple of
its packed arrays (parameters, tables, path state, scratch, and the offsets
the packer gave it in the state vector and the records) with two kernels::

    add_<name>(sub, t, vrow, q, qd, ws, dy, record) -> supplied power [W]
    update_<name>(sub, t, dt, vrow, q, qd, ws)

``add_`` adds the submodel's generalized forces to ``ws.Q`` for the state
``(q, qd)`` at time ``t`` (vehicle row ``vrow`` of ``ws.vehicle``), writes
the rates of its energy slots into ``dy``, and, when ``record``, its element
outputs into ``ws.elements`` and every force it applies to a body into its
rows of ``ws.applied`` (``AP_*``: inertial point and force). It returns the
positive part of its work on the occupant relative to the vehicle (what an
outside source supplied; zero for passive elements). ``update_`` advances the
submodel's path state once per accepted step, from the step's end state.
:func:`mvma2d.core.integrate.derivatives` calls them in a fixed order, so the
generalized forces are summed in the same order at every evaluation.

A submodel with nothing to do (no head force, no contacts) returns at once.
``Workspace`` is the shared scratch of one evaluation: linkage points and
their Jacobians (:func:`linkage.kinematics`), relative joint angles, rates
relative to the vehicle, the generalized forces and the two output records.
"""

import math
from typing import NamedTuple

import numpy as np

from mvma2d.core import belts as cb
from mvma2d.core import interaction as ia
from mvma2d.core import joints as jt
from mvma2d.core import linkage as cl
from mvma2d.core import materials as cmat
from mvma2d.core._jit import helper, jit_inline
from mvma2d.core.layout import (
    BO_ABSORBED,
    BO_DEFLECTION,
    BO_HEADING,
    BO_RATE,
    BO_TENSION,
    BT_APPLIED,
    BT_BASE,
    BT_BODY,
    BT_LENGTH,
    BT_ON,
    BT_STRAIN,
    BT_XI,
    BT_ZETA,
    E_BELT,
    E_FRICTION,
    E_HEAD_FORCE_WORK,
    E_JOINT_WORK,
    E_MUSCLE,
    E_MUSCLE_WORK,
    E_NECK_DAMPER,
    E_NECK_WORK,
    E_SHOULDER_DAMPER,
    E_SHOULDER_WORK,
    E_VISCOUS,
    EL_BELT,
    EL_JOINT,
    EL_MUSCLE_TENSION,
    EL_NECK_DAMPER,
    EL_NECK_MUSCLE,
    EL_NECK_SPRING,
    EL_SHOULDER,
    EL_STOP_ENERGY,
    HEAD,
    HF_FRAME,
    HF_ON,
    HF_POINT_X,
    HF_POINT_Z,
    JC_MUSCLE,
    JR_EXTENSION,
    LN,
    MS_NECK_AXIAL,
    MS_SHOULDER_EXCURSION,
    MS_SHOULDER_LINK,
    N_BELT,
    N_BELT_OUT,
    N_JOINT_COMPONENTS,
    N_JOINT_TORQUE,
    NJ,
    NQ,
    SH_RADIUS,
    TH1,
    XS,
    ZS,
)

_TINY = 1.0e-9  # m: shoulder excursion below which its direction is undefined
_ENERGY = 2 * NQ  # the energy slots follow q and qd in the state


class Workspace(NamedTuple):
    """Scratch shared by the submodels at one evaluation (SI)."""

    linkage: np.ndarray    # (N_LINKAGE,) linkage parameters
    vehicle: np.ndarray    # (rows, 9) vehicle motion at every half step
    pos: np.ndarray        # (NP, 2) point positions
    jac: np.ndarray        # (NP, 2, NQ) their Jacobians
    gam: np.ndarray        # (NP, 2) their velocity-product accelerations
    psi: np.ndarray        # (NJ,) relative joint angles
    psid: np.ndarray       # (NJ,) their rates
    u: np.ndarray          # (NQ,) rates relative to the linkage moving with the vehicle
    rp: np.ndarray         # (2,) scratch for one point: position
    Jp: np.ndarray         # (2, NQ) its Jacobian
    gp: np.ndarray         # (2,) its velocity-product acceleration
    Q: np.ndarray          # (NQ,) generalized forces, summed by the submodels
    M: np.ndarray          # (NQ, NQ) mass matrix (the integrator's)
    Lf: np.ndarray         # (NQ, NQ + 1) its factorization
    h: np.ndarray          # (NQ,) velocity-product terms, then the right-hand side
    elements: np.ndarray   # (N_ELEMENT,) element outputs, EL_* layout
    applied: np.ndarray    # (n_applied, N_APPLIED) applied external forces


class Muscles(NamedTuple):
    """The eleven muscle sites (MUSCLE_SITES order); each submodel reads the sites it spans."""

    params: np.ndarray     # (N_MUSCLE_SITE, N_MUSCLE)
    time: np.ndarray       # activity tables M(t), all sites end to end [s]
    value: np.ndarray
    start: np.ndarray      # (N_MUSCLE_SITE + 1,) int64: site i's rows are start[i]:start[i + 1]
    reference: np.ndarray  # (N_MUSCLE_SITE,) each site's deformation origin (its start value)
    state: np.ndarray      # (N_MUSCLE_SITE, N_MUSCLE_STATE)


class Joints(NamedTuple):
    """The eight body joints with their muscles (cards 205-212, 215-217, 227-234, 238, 239)."""

    rows: np.ndarray       # (N_JOINT_ROWS, N_JOINT)
    state: np.ndarray      # (NJ, N_JOINT_STATE)
    comp: np.ndarray       # (NJ, N_JOINT_TORQUE) scratch: torque components
    muscles: Muscles


class Neck(NamedTuple):
    """The extensible neck's axial spring and damper (cards 213, 242) and its muscle."""

    rows: np.ndarray       # (2, N_NECK_AXIAL): elongation, compression
    muscles: Muscles


class Shoulder(NamedTuple):
    """The shoulder excursion springs and damper (cards 214, 240) and its two muscles."""

    params: np.ndarray     # (N_SHOULDER,)
    state: np.ndarray      # (N_SHOULDER_STATE,)
    muscles: Muscles


class HeadForce(NamedTuple):
    """The force applied to the head (cards 605, 606)."""

    params: np.ndarray     # (N_HEAD_FORCE,)
    time: np.ndarray       # x then z force tables, end to end [s]
    value: np.ndarray      # [N]
    start: np.ndarray      # (3,) int64
    applied_row: int       # its row of the applied force record


class Belts(NamedTuple):
    """The three-belt system (cards 218, 501, 701-703; :mod:`mvma2d.core.belts`)."""

    params: np.ndarray          # (N_BELT, N_BELT_PARAM), BELT_* rows
    materials: np.ndarray       # the webbing materials (core.materials arrays)
    curves: np.ndarray
    points: np.ndarray
    state: np.ndarray           # (N_BELT, N_BELT_STATE)
    material_state: np.ndarray  # (N_BELT, N_MATERIAL_STATE)
    active: int                 # number of belts simulated (0: the submodel does nothing)


class Contacts(NamedTuple):
    """Ellipse-segment and ellipse-ellipse interactions (:mod:`mvma2d.core.interaction`)."""

    ellipses: np.ndarray
    segments: np.ndarray
    motion: np.ndarray
    motion_start: np.ndarray
    pairs: np.ndarray
    body_pairs: np.ndarray
    friction: np.ndarray
    materials: np.ndarray
    curves: np.ndarray
    points: np.ndarray
    controls: np.ndarray
    placed: np.ndarray       # scratch: segment endpoints and velocities at the evaluation
    state: np.ndarray        # (n, N_CONTACT_STATE)
    material_state: np.ndarray  # (2 n, N_MATERIAL_STATE)
    out: np.ndarray          # (n, N_CONTACT_OUT) outputs at the last recorded evaluation
    energy_start: int        # first of its N_CONTACT_ENERGY n slots in the state
    applied_start: int       # first of its rows of the applied force record


@helper
def packed_table_value(time, value, start, k, t):
    """Table ``k`` of tables packed end to end (rows ``start[k]:start[k + 1]``) at ``t``: piecewise
    linear, constant beyond its ends, zero when empty."""
    lo = start[k]
    hi = start[k + 1]
    if hi <= lo:
        return 0.0
    return jt.muscle_activity(time[lo:hi], value[lo:hi], t)


@helper
def activity(m, site, t):
    """Muscle activity M(t) of ``site``."""
    return packed_table_value(m.time, m.value, m.start, site, t)


@jit_inline
def add_joints(sub, t, vrow, q, qd, ws, dy, record):
    """Joint resistance torques and the joint muscles."""
    m = sub.muscles
    psi, psid, comp, Q = ws.psi, ws.psid, sub.comp, ws.Q
    cl.relative_angles(q, qd, psi, psid)
    for j in range(NJ):
        if j < 2:
            total = jt.neck_joint_torques(sub.rows[j], sub.rows[JR_EXTENSION + j], psi[j], psid[j], sub.state[j],
                                          comp[j])
        else:
            total = jt.joint_torques(sub.rows[j], psi[j], psid[j], sub.state[j], comp[j])
        act = activity(m, j, t)
        tm = jt.muscle_tension(m.params[j], act, psi[j] - m.reference[j], m.state[j])
        cl.add_joint_torque(j, total + tm, Q)
        dy[_ENERGY + E_FRICTION + j] = jt.absorbed_power(comp[j, 2], psid[j])
        dy[_ENERGY + E_VISCOUS + j] = jt.absorbed_power(comp[j, 3], psid[j])
        dy[_ENERGY + E_MUSCLE + j] = jt.muscle_power(m.params[j], act, psi[j] - m.reference[j], m.state[j])
        dy[_ENERGY + E_JOINT_WORK + j] = total * psid[j]
        dy[_ENERGY + E_MUSCLE_WORK + j] = tm * psid[j]
        if record:
            for c in range(N_JOINT_TORQUE):
                ws.elements[EL_JOINT + N_JOINT_COMPONENTS * j + c] = comp[j, c]
            ws.elements[EL_JOINT + N_JOINT_COMPONENTS * j + JC_MUSCLE] = tm
            ws.elements[EL_MUSCLE_TENSION + j] = tm
            ws.elements[EL_STOP_ENERGY + j] = jt.joint_stop_absorbed_energy(sub.rows[j], sub.state[j])
    return 0.0


@jit_inline
def update_joints(sub, t, dt, vrow, q, qd, ws):
    """Stop maxima and the joint muscles' dampers."""
    m = sub.muscles
    psi, psid = ws.psi, ws.psid
    cl.relative_angles(q, qd, psi, psid)
    for j in range(NJ):
        if j < 2:
            jt.neck_joint_update(sub.rows[j], sub.rows[JR_EXTENSION + j], psi[j], sub.state[j])
        else:
            jt.joint_update(sub.rows[j], psi[j], sub.state[j])
        jt.muscle_update(m.params[j], activity(m, j, t), psi[j] - m.reference[j], dt, m.state[j])


@jit_inline
def add_neck(sub, t, vrow, q, qd, ws, dy, record):
    """Spring and damper along the neck link, and its muscle."""
    m = sub.muscles
    d = q[LN] - m.reference[MS_NECK_AXIAL]
    spring, damper = jt.neck_axial_force(sub.rows[0], sub.rows[1], d, qd[LN])
    act = activity(m, MS_NECK_AXIAL, t)
    tm = jt.muscle_tension(m.params[MS_NECK_AXIAL], act, d, m.state[MS_NECK_AXIAL])
    ws.Q[LN] += spring + damper + tm
    dy[_ENERGY + E_NECK_DAMPER] = jt.absorbed_power(damper, qd[LN])
    dy[_ENERGY + E_MUSCLE + MS_NECK_AXIAL] = jt.muscle_power(m.params[MS_NECK_AXIAL], act, d,
                                                              m.state[MS_NECK_AXIAL])
    dy[_ENERGY + E_NECK_WORK] = (spring + damper) * qd[LN]
    dy[_ENERGY + E_MUSCLE_WORK + MS_NECK_AXIAL] = tm * qd[LN]
    if record:
        ws.elements[EL_NECK_SPRING] = spring
        ws.elements[EL_NECK_DAMPER] = damper
        ws.elements[EL_NECK_MUSCLE] = tm
        ws.elements[EL_MUSCLE_TENSION + MS_NECK_AXIAL] = tm
    return 0.0


@jit_inline
def update_neck(sub, t, dt, vrow, q, qd, ws):
    """The neck muscle's damper."""
    m = sub.muscles
    jt.muscle_update(m.params[MS_NECK_AXIAL], activity(m, MS_NECK_AXIAL, t), q[LN] - m.reference[MS_NECK_AXIAL],
                     dt, m.state[MS_NECK_AXIAL])


@jit_inline
def add_shoulder(sub, t, vrow, q, qd, ws, dy, record):
    """Shoulder springs and damper, the excursion muscle along s and the link muscle about theta_s."""
    m = sub.muscles
    Q = ws.Q
    xs, zs = q[XS], q[ZS]
    fxs, fzs, fxv, fzv = jt.shoulder_force(sub.params, xs, zs, qd[XS], qd[ZS], sub.state)
    Q[XS] += fxs + fxv
    Q[ZS] += fzs + fzv
    dy[_ENERGY + E_SHOULDER_DAMPER] = -(fxv * qd[XS] + fzv * qd[ZS])
    dy[_ENERGY + E_SHOULDER_WORK] = (fxs + fxv) * qd[XS] + (fzs + fzv) * qd[ZS]
    r = math.sqrt(xs * xs + zs * zs)
    te = 0.0
    tl = 0.0
    pe = 0.0
    pl = 0.0
    we = 0.0   # the two muscles' work on the occupant
    wl = 0.0
    if r > _TINY:
        act = activity(m, MS_SHOULDER_EXCURSION, t)
        ye = r - m.reference[MS_SHOULDER_EXCURSION]
        te = jt.muscle_tension(m.params[MS_SHOULDER_EXCURSION], act, ye, m.state[MS_SHOULDER_EXCURSION])
        pe = jt.muscle_power(m.params[MS_SHOULDER_EXCURSION], act, ye, m.state[MS_SHOULDER_EXCURSION])
        Q[XS] += te * xs / r
        Q[ZS] += te * zs / r
        act = activity(m, MS_SHOULDER_LINK, t)
        yl = math.atan2(zs, xs) - m.reference[MS_SHOULDER_LINK]
        tl = jt.muscle_tension(m.params[MS_SHOULDER_LINK], act, yl, m.state[MS_SHOULDER_LINK])
        pl = jt.muscle_power(m.params[MS_SHOULDER_LINK], act, yl, m.state[MS_SHOULDER_LINK])
        # the link angle is undefined at the rest point: fade the torque in over the first
        # tenth of the sinus radius, so its force T/r on joint 7 stays bounded
        r_on = 0.1 * sub.params[SH_RADIUS] if sub.params[SH_RADIUS] > 0.0 else 1.0e-3
        fade = r / r_on if r < r_on else 1.0
        tl *= fade
        pl *= fade
        Q[XS] += -tl * zs / (r * r)
        Q[ZS] += tl * xs / (r * r)
        we = te * (xs * qd[XS] + zs * qd[ZS]) / r
        wl = tl * (xs * qd[ZS] - zs * qd[XS]) / (r * r)
    dy[_ENERGY + E_MUSCLE + MS_SHOULDER_EXCURSION] = pe
    dy[_ENERGY + E_MUSCLE + MS_SHOULDER_LINK] = pl
    dy[_ENERGY + E_MUSCLE_WORK + MS_SHOULDER_EXCURSION] = we
    dy[_ENERGY + E_MUSCLE_WORK + MS_SHOULDER_LINK] = wl
    if record:
        e = ws.elements
        e[EL_SHOULDER] = fxs
        e[EL_SHOULDER + 1] = fzs
        e[EL_SHOULDER + 2] = fxv
        e[EL_SHOULDER + 3] = fzv
        e[EL_SHOULDER + 4] = te
        e[EL_SHOULDER + 5] = tl
        e[EL_MUSCLE_TENSION + MS_SHOULDER_EXCURSION] = te
        e[EL_MUSCLE_TENSION + MS_SHOULDER_LINK] = tl
    return 0.0


@jit_inline
def update_shoulder(sub, t, dt, vrow, q, qd, ws):
    """The largest excess beyond the sinus circle and the two muscles' dampers."""
    m = sub.muscles
    jt.shoulder_update(sub.params, q[XS], q[ZS], sub.state)
    r = math.sqrt(q[XS] ** 2 + q[ZS] ** 2)
    if r > _TINY:
        jt.muscle_update(m.params[MS_SHOULDER_EXCURSION], activity(m, MS_SHOULDER_EXCURSION, t),
                         r - m.reference[MS_SHOULDER_EXCURSION], dt, m.state[MS_SHOULDER_EXCURSION])
        jt.muscle_update(m.params[MS_SHOULDER_LINK], activity(m, MS_SHOULDER_LINK, t),
                         math.atan2(q[ZS], q[XS]) - m.reference[MS_SHOULDER_LINK], dt, m.state[MS_SHOULDER_LINK])


@jit_inline
def add_head_force(sub, t, vrow, q, qd, ws, dy, record):
    """The head applied force at its point on the head, in inertial or head axes."""
    dy[_ENERGY + E_HEAD_FORCE_WORK] = 0.0
    if sub.params[HF_ON] == 0.0:
        return 0.0
    fx = packed_table_value(sub.time, sub.value, sub.start, 0, t)
    fz = packed_table_value(sub.time, sub.value, sub.start, 1, t)
    rp, Jp = ws.rp, ws.Jp
    # int(HEAD), not the literal: Python's calls of point and this one share one compiled point
    cl.point(cl.CM_HEAD, int(HEAD), sub.params[HF_POINT_X], sub.params[HF_POINT_Z], q, qd, ws.pos, ws.jac,
             ws.gam, rp, Jp, ws.gp)
    if sub.params[HF_FRAME] != 0.0:  # head axes i1 = -e(th1), k1 = -n(th1)
        c = math.cos(q[TH1])
        s = math.sin(q[TH1])
        fx, fz = -(fx * c + fz * s), -(-fx * s + fz * c)
    cl.add_point_force(Jp, fx, fz, ws.Q)
    work = 0.0
    for k in range(NQ):
        work += (Jp[0, k] * fx + Jp[1, k] * fz) * ws.u[k]
    dy[_ENERGY + E_HEAD_FORCE_WORK] = work
    if record:
        ia.record_applied(ws.applied, sub.applied_row, rp[0], rp[1], fx, fz)
    return max(work, 0.0)


@jit_inline
def update_head_force(sub, t, dt, vrow, q, qd, ws):
    """A prescribed force has no path state."""


@jit_inline
def add_contacts(sub, t, vrow, q, qd, ws, dy, record):
    """Every contact force (:func:`interaction.add_contact_forces`)."""
    if sub.pairs.shape[0] + sub.body_pairs.shape[0] == 0:
        return 0.0
    return ia.add_contact_forces(
        t, vrow, ws.vehicle, q, qd, ws.pos, ws.jac, sub.ellipses, sub.segments, sub.motion, sub.motion_start,
        sub.pairs, sub.body_pairs, sub.friction, sub.materials, sub.curves, sub.points, sub.controls, sub.placed,
        sub.state, sub.material_state, ws.Q, sub.out, record, dy[sub.energy_start:], ws.applied,
        sub.applied_start)


@jit_inline
def update_contacts(sub, t, dt, vrow, q, qd, ws):
    """Penetration episodes, material histories and splits (:func:`interaction.update_contacts`)."""
    if sub.pairs.shape[0] + sub.body_pairs.shape[0] == 0:
        return
    cl.kinematics(ws.linkage, q, qd, ws.pos, ws.jac, ws.gam)
    ia.update_contacts(t, vrow, ws.vehicle, q, qd, ws.pos, ws.jac, sub.ellipses, sub.segments, sub.motion,
                       sub.motion_start, sub.pairs, sub.body_pairs, sub.materials, sub.curves, sub.points,
                       sub.controls, sub.placed, sub.state, sub.material_state)


@jit_inline
def add_belts(sub, t, vrow, q, qd, ws, dy, record):
    """Each belt's tension along its segments, at its body point."""
    for b in range(N_BELT):
        dy[_ENERGY + E_BELT + b] = 0.0
    if sub.active == 0:
        return 0.0
    p = sub.params
    rp, Jp = ws.rp, ws.Jp
    for b in range(N_BELT):
        if p[b, BT_ON] == 0.0:
            continue
        cl.point(int(p[b, BT_BASE]), int(p[b, BT_BODY]), p[b, BT_XI], p[b, BT_ZETA], q, qd, ws.pos, ws.jac,
                 ws.gam, rp, Jp, ws.gp)
        d, sx, sz = cb.belt_span(p, b, ws.vehicle, vrow, rp[0], rp[1])
        delta, x = cb.elongation(p, b, d)
        tension = cb.belt_tension(p, b, sub.materials, sub.curves, sub.points, sub.material_state, sub.state, t, x)
        fx = tension * sx
        fz = tension * sz
        cl.add_point_force(Jp, fx, fz, ws.Q)
        rate = 0.0  # -s . (J_P u): the elongation rate
        for k in range(NQ):
            rate -= (Jp[0, k] * sx + Jp[1, k] * sz) * ws.u[k]
        dy[_ENERGY + E_BELT + b] = tension * rate
        if record:
            out = EL_BELT + N_BELT_OUT * b
            ws.elements[out + BO_DEFLECTION] = delta
            ws.elements[out + BO_RATE] = rate
            ws.elements[out + BO_TENSION] = tension
            ws.elements[out + BO_HEADING] = cb.belt_heading(ws.vehicle, vrow, -sx, -sz) if tension > 0.0 else 0.0
            scale = p[b, BT_LENGTH] if p[b, BT_STRAIN] != 0.0 else 1.0  # N per unit strain -> J
            ws.elements[out + BO_ABSORBED] = cmat.absorbed_energy(sub.material_state, b) * scale
            ia.record_applied(ws.applied, int(p[b, BT_APPLIED]), rp[0], rp[1], fx, fz)
    return 0.0


@jit_inline
def update_belts(sub, t, dt, vrow, q, qd, ws):
    """The webbing histories and the breaking of each belt."""
    if sub.active == 0:
        return
    p = sub.params
    cl.kinematics(ws.linkage, q, qd, ws.pos, ws.jac, ws.gam)
    for b in range(N_BELT):
        if p[b, BT_ON] == 0.0:
            continue
        cl.point(int(p[b, BT_BASE]), int(p[b, BT_BODY]), p[b, BT_XI], p[b, BT_ZETA], q, qd, ws.pos, ws.jac,
                 ws.gam, ws.rp, ws.Jp, ws.gp)
        d, _, _ = cb.belt_span(p, b, ws.vehicle, vrow, ws.rp[0], ws.rp[1])
        _, x = cb.elongation(p, b, d)
        cb.belt_update(p, b, sub.materials, sub.curves, sub.points, sub.material_state, sub.state, t, x)
