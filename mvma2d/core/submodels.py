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

from mvma2d.core import advanced_belts as ab
from mvma2d.core import belts as cb
from mvma2d.core import interaction as ia
from mvma2d.core import joints as jt
from mvma2d.core import linkage as cl
from mvma2d.core import materials as cmat
from mvma2d.core._jit import helper, jit_inline, jit_internal
from mvma2d.core.layout import (
    BO_ABSORBED,
    BO_ADJUSTMENT,
    BO_DEFLECTION,
    BO_HEADING,
    BO_RATE,
    BO_RING_TENSION,
    BO_TENSION,
    BO_UNADJUSTED,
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
    EL_REEL,
    EL_RING,
    EL_SHOULDER,
    EL_SLIP,
    EL_STOP_ENERGY,
    EN_A,
    EN_B,
    EN_C,
    EN_D,
    HEAD,
    HF_FRAME,
    HF_ON,
    HF_POINT_X,
    HF_POINT_Z,
    JC_MUSCLE,
    JR_EXTENSION,
    LN,
    LS_SLIP,
    MS_NECK_AXIAL,
    MS_SHOULDER_EXCURSION,
    MS_SHOULDER_LINK,
    N_BELT,
    N_BELT_OUT,
    N_BELT_PAGE,
    N_END,
    N_JOINT_COMPONENTS,
    N_JOINT_TORQUE,
    N_LINK,
    N_REEL,
    N_SEGMENT,
    NJ,
    NQ,
    PC_LENGTH,
    PC_STRAIN,
    RG_KIND,
    RING_FREE,
    RLS_LOCKED,
    RS_FAILED,
    RS_VX,
    RS_VZ,
    RS_X,
    RS_Z,
    SG_APPLIED,
    SG_END,
    SG_ON,
    SG_PIECE,
    SH_RADIUS,
    TH1,
    XS,
    ZS,
)
from mvma2d.core.vehicle import relative_rates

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


class AdvancedBelts(NamedTuple):
    """The advanced belt system (cards 717-721; :mod:`mvma2d.core.advanced_belts`)."""

    segments: np.ndarray     # (N_SEGMENT, N_SEGMENT_PARAM), SG_* rows
    pieces: np.ndarray       # (N_SEGMENT, N_PIECE_PARAM), PC_*
    links: np.ndarray        # (N_LINK, N_LINK_PARAM), LK_*
    rings: np.ndarray        # (2, N_RING_PARAM), RG_*
    reels: np.ndarray        # (N_REEL, N_REEL_PARAM), RL_*
    piece_state: np.ndarray  # (N_SEGMENT, N_PIECE_STATE)
    link_state: np.ndarray   # (N_LINK, N_LINK_STATE)
    ring_state: np.ndarray   # (2, N_RING_STATE)
    reel_state: np.ndarray   # (N_REEL, N_REEL_STATE)
    ring_at: np.ndarray      # scratch (2, 2): the rings' positions at the evaluation, vehicle frame
    body: np.ndarray         # scratch (N_SEGMENT, N_BODY_WORK): each segment's body end
    body_jac: np.ndarray     # scratch (N_SEGMENT, 2, NQ): its Jacobian
    work: np.ndarray         # scratch (N_SEGMENT, N_SEGMENT_WORK)
    piece_work: np.ndarray   # scratch (N_SEGMENT, N_PIECE_WORK)
    newton: np.ndarray       # scratch (4, N_NEWTON_COLUMNS)


class Belts(NamedTuple):
    """The belt system of card 102 field 1: the three-belt system (cards 218, 501, 701-703;
    :mod:`mvma2d.core.belts`) or the advanced one (``advanced``). Either fills the belt pages."""

    system: int                 # card 102 field 1: 0 none, 1 lap belt, 2 three belts, 3 advanced
    params: np.ndarray          # (N_BELT, N_BELT_PARAM), BELT_* rows
    materials: np.ndarray       # the webbing materials (core.materials arrays)
    curves: np.ndarray
    points: np.ndarray
    state: np.ndarray           # (N_BELT, N_BELT_STATE)
    material_state: np.ndarray  # (N_BELT_PAGE, N_MATERIAL_STATE): each belt's or piece's webbing
    active: int                 # number of belts or segments simulated (0: the submodel does nothing)
    advanced: AdvancedBelts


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
    for b in range(N_BELT_PAGE):
        dy[_ENERGY + E_BELT + b] = 0.0
    if sub.active == 0:
        return 0.0
    if sub.system == 3:
        return add_advanced_belts(sub, t, vrow, q, qd, ws, dy, record)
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
            scale = p[b, BT_LENGTH] if p[b, BT_STRAIN] != 0.0 else 1.0  # N per unit strain -> J
            heading = cb.belt_heading(ws.vehicle, vrow, -sx, -sz) if tension > 0.0 else 0.0
            record_belt_page(ws.elements, b, delta, rate, tension, heading,
                             cmat.absorbed_energy(sub.material_state, b) * scale, 0.0, tension)
            ia.record_applied(ws.applied, int(p[b, BT_APPLIED]), rp[0], rp[1], fx, fz)
    return 0.0


@helper
def record_belt_page(elements, page, deflection, rate, tension, heading, absorbed, ring_tension, unadjusted):
    """Belt page ``page``'s outputs (``BO_*``) into the element record."""
    out = EL_BELT + N_BELT_OUT * page
    elements[out + BO_DEFLECTION] = deflection
    elements[out + BO_RATE] = rate
    elements[out + BO_TENSION] = tension
    elements[out + BO_HEADING] = heading
    elements[out + BO_ABSORBED] = absorbed
    elements[out + BO_RING_TENSION] = ring_tension
    elements[out + BO_UNADJUSTED] = unadjusted
    elements[out + BO_ADJUSTMENT] = tension - unadjusted


@jit_inline
def place_body_ends(a, q, qd, ws):
    """Position, velocity relative to the vehicle and Jacobian of every segment's body end (end 1)."""
    seg = a.segments
    for s in range(N_SEGMENT):
        if seg[s, SG_ON] == 0.0 or seg[s, SG_APPLIED] < 0.0:
            continue
        col = SG_END + N_END
        Jp = a.body_jac[s]
        cl.point(int(seg[s, col + EN_B]), int(seg[s, col + EN_A]), seg[s, col + EN_C], seg[s, col + EN_D], q, qd,
                 ws.pos, ws.jac, ws.gam, ws.rp, Jp, ws.gp)
        vx = 0.0
        vz = 0.0
        for k in range(NQ):
            vx += Jp[0, k] * ws.u[k]
            vz += Jp[1, k] * ws.u[k]
        a.body[s, ab.BW_X] = ws.rp[0]
        a.body[s, ab.BW_Z] = ws.rp[1]
        a.body[s, ab.BW_VX] = vx
        a.body[s, ab.BW_VZ] = vz


@jit_inline
def balance_belt_system(sub, vrow, ws):
    """The advanced system's rings balanced from their last accepted places; -1 or the ring that failed."""
    a = sub.advanced
    for r in range(2):
        a.ring_at[r, 0] = a.ring_state[r, RS_X]
        a.ring_at[r, 1] = a.ring_state[r, RS_Z]
    return ab.balance_rings(a.segments, a.pieces, a.piece_state, a.links, a.rings, a.ring_state, a.reel_state,
                            sub.materials, sub.curves, sub.points, sub.material_state, ws.vehicle, vrow, a.ring_at,
                            a.body, a.work, a.piece_work, a.newton)


# called, not inlined: inlined into every right-hand side, the advanced system more than doubled the
# first run's compile time (37 -> 70 s), while a call costs nothing next to its ring balance
@jit_internal
def add_advanced_belts(sub, t, vrow, q, qd, ws, dy, record):
    """The advanced system: rings balanced, each segment's tension at its body end."""
    a = sub.advanced
    seg = a.segments
    place_body_ends(a, q, qd, ws)
    balance_belt_system(sub, vrow, ws)
    for s in range(N_SEGMENT):
        if seg[s, SG_ON] == 0.0:
            continue
        g = int(seg[s, SG_PIECE])
        tension = a.piece_work[g, ab.PW_TENSION]
        if seg[s, SG_APPLIED] >= 0.0:
            ux, uz = ab.away(seg, a.work, s, -1)
            fx = tension * ux
            fz = tension * uz
            cl.add_point_force(a.body_jac[s], fx, fz, ws.Q)
            dy[_ENERGY + E_BELT + s] = -(fx * a.body[s, ab.BW_VX] + fz * a.body[s, ab.BW_VZ])
            if record:
                ia.record_applied(ws.applied, int(seg[s, SG_APPLIED]), a.body[s, ab.BW_X], a.body[s, ab.BW_Z], fx,
                                  fz)
        if record:
            p = a.pieces
            scale = p[g, PC_LENGTH] if p[g, PC_STRAIN] != 0.0 else 1.0
            ring = ab.segment_ring(seg, s)
            heading = cb.belt_heading(ws.vehicle, vrow, a.work[s, ab.SW_UX], a.work[s, ab.SW_UZ]) \
                if tension > 0.0 else 0.0
            record_belt_page(ws.elements, s, a.piece_work[g, ab.PW_DELTA], a.piece_work[g, ab.PW_RATE], tension,
                             heading, cmat.absorbed_energy(sub.material_state, g) * scale,
                             ab.ring_load(seg, a.work, a.piece_work, ring) if ring >= 0 else 0.0,
                             a.piece_work[g, ab.PW_UNADJUSTED])
    if record:
        for r in range(2):
            ws.elements[EL_RING + 2 * r] = a.ring_at[r, 0]
            ws.elements[EL_RING + 2 * r + 1] = a.ring_at[r, 1]
        for k in range(N_LINK):
            ws.elements[EL_SLIP + k] = a.link_state[k, LS_SLIP]
        for r in range(N_REEL):
            ws.elements[EL_REEL + r] = a.reel_state[r, RLS_LOCKED]
    return 0.0


@helper
def belt_failure(sub):
    """The ring (0, 1) of the advanced system whose force balance failed, or -1."""
    if sub.system != 3 or sub.active == 0:
        return -1
    for r in range(2):
        if sub.advanced.ring_state[r, RS_FAILED] >= 0.0:
            return r
    return -1


@jit_inline
def update_belts(sub, t, dt, vrow, q, qd, ws):
    """The webbing histories and the breaking of each belt; the advanced system's reels, slips
    and rings."""
    if sub.active == 0:
        return
    cl.kinematics(ws.linkage, q, qd, ws.pos, ws.jac, ws.gam)
    if sub.system == 3:
        update_advanced_belts(sub, t, dt, vrow, q, qd, ws)
        return
    p = sub.params
    for b in range(N_BELT):
        if p[b, BT_ON] == 0.0:
            continue
        cl.point(int(p[b, BT_BASE]), int(p[b, BT_BODY]), p[b, BT_XI], p[b, BT_ZETA], q, qd, ws.pos, ws.jac,
                 ws.gam, ws.rp, ws.Jp, ws.gp)
        d, _, _ = cb.belt_span(p, b, ws.vehicle, vrow, ws.rp[0], ws.rp[1])
        _, x = cb.elongation(p, b, d)
        cb.belt_update(p, b, sub.materials, sub.curves, sub.points, sub.material_state, sub.state, t, x)


@jit_internal
def update_advanced_belts(sub, t, dt, vrow, q, qd, ws):
    """Reels locked, friction links settled, rings' places and rates, webbing histories."""
    a = sub.advanced
    relative_rates(q, qd, ws.pos, vrow, ws.vehicle, ws.u)
    place_body_ends(a, q, qd, ws)
    balance_belt_system(sub, vrow, ws)
    ab.update_reels(a.segments, a.pieces, a.piece_state, a.reels, a.reel_state, t, dt, ws.vehicle, vrow, a.work,
                    a.piece_work)
    ab.slip_links(a.segments, a.pieces, a.piece_state, a.links, a.link_state, a.reel_state, sub.materials,
                  sub.curves, sub.points, sub.material_state, a.work, a.piece_work)
    for r in range(2):
        if a.rings[r, RG_KIND] == RING_FREE and dt > 0.0:
            a.ring_state[r, RS_VX] = (a.ring_at[r, 0] - a.ring_state[r, RS_X]) / dt
            a.ring_state[r, RS_VZ] = (a.ring_at[r, 1] - a.ring_state[r, RS_Z]) / dt
            a.ring_state[r, RS_X] = a.ring_at[r, 0]
            a.ring_state[r, RS_Z] = a.ring_at[r, 1]
    ab.update_materials(a.pieces, sub.materials, sub.curves, sub.points, sub.material_state, a.piece_work)
