"""The Runge-Kutta loop: forces on the linkage, accelerations, fixed steps, recording.

State ``y = (q, qd, E, C)``: the 14 coordinates, their rates, the energies
absorbed by the dampers and the work of each force element (``E_*``), and
three energies of each contact interaction (``EC_*``), all integrated with the
motion so that the energy account closes to integration accuracy.

The energy account is kept in the vehicle frame (origin ``r_0``, pitch rate
``w``, angular acceleration ``alpha``). A vehicle-fixed point at ``r`` moves
with ``v_v(r) = v_0 + w R (r - r_0)``, ``R (x, z) = (z, -x)``, and accelerates
with ``a_v(r) = a_0 + alpha R (r - r_0) - w^2 (r - r_0)``. The linkage moving
rigidly with the vehicle has rates ``qd_v`` (X2, Z2 at ``v_v(r_2)``, every
angle at ``w``, LN, xs, zs fixed), so ``u = qd - qd_v`` gives every point's
velocity relative to the vehicle as ``J_p u``. With ``T_rel = u' M u / 2``,
``M qdd + h = Q`` and the point masses ``m_p`` and inertias ``I_b``::

    dT_rel/dt = Q' u - sum_p m_p a_v(r_p) . J_p u - alpha sum_b I_b u_b

``Q' u`` splits into the power of gravity, of each joint, muscle, the neck,
the shoulder, the head force and each contact (normal, friction and moving
region parts); the last two terms are the inertial load, the vehicle's work.
The residual ``T_rel(t) - T_rel(0) - sum W(t)`` is then what the step lost
or made (:mod:`mvma2d.results.energy`). Path-dependent state
(joint-stop and shoulder maxima, muscle dampers) is frozen during a step and
updated once per accepted step from its end state, as the original did.
"""

import math

import numpy as np

from mvma2d.core import interaction as ia
from mvma2d.core import joints as jt
from mvma2d.core import linkage as cl
from mvma2d.core._jit import jit, jit_internal
from mvma2d.core.layout import (
    E_FRICTION,
    E_GRAVITY_WORK,
    E_HEAD_FORCE_WORK,
    E_JOINT_WORK,
    E_MUSCLE,
    E_MUSCLE_WORK,
    E_NECK_DAMPER,
    E_NECK_WORK,
    E_SHOULDER_DAMPER,
    E_SHOULDER_WORK,
    E_SUPPLIED,
    E_VEHICLE_WORK,
    E_VISCOUS,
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
    MU_ANGLES,
    N_CONTACT_ENERGY,
    N_CONTACT_OUT,
    N_ELEMENT,
    N_ENERGY,
    N_JOINT_COMPONENTS,
    N_JOINT_TORQUE,
    NJ,
    NQ,
    P_INERTIA,
    P_MATRIX_BOUND,
    SH_RADIUS,
    ST_NECK,
    ST_NONFINITE,
    ST_OK,
    ST_RUNAWAY,
    ST_SINGULAR,
    TH1,
    TH2,
    TH4,
    THN,
    UPPER_TORSO,
    X2,
    XS,
    Z2,
    ZS,
)
from mvma2d.core.vehicle import ALPHA, AX, AZ, OMEGA, VX, VZ, X, Z


def state_size(n_interactions):
    """Length of the state ``y`` for a model with ``n_interactions`` contact interactions."""
    return 2 * NQ + N_ENERGY + N_CONTACT_ENERGY * n_interactions


#: rates beyond these mean the solution has run away [rad/s, m/s]
RUNAWAY_ANGULAR = 1.0e4
RUNAWAY_LINEAR = 1.0e3
_TINY = 1.0e-9  # m: shoulder excursion below which its direction is undefined


@jit
def _table(times, values, start, stop, t):
    """Piecewise-linear lookup in times[start:stop]; zero for an empty table."""
    if stop <= start:
        return 0.0
    return jt.muscle_activity(times[start:stop], values[start:stop], t)


@jit
def relative_rates(q, qd, pos, vrow, vehicle, u):
    """``u = qd - qd_v``: the rates relative to the linkage moving rigidly with the vehicle."""
    w = vehicle[vrow, OMEGA]
    for k in range(NQ):
        u[k] = qd[k]
    u[X2] -= vehicle[vrow, VX] + w * (pos[UPPER_TORSO, 1] - vehicle[vrow, Z])
    u[Z2] -= vehicle[vrow, VZ] - w * (pos[UPPER_TORSO, 0] - vehicle[vrow, X])
    for b in range(8):
        u[TH1 + b] -= w
    u[THN] -= w


@jit
def inertial_load_power(lp, pos, jac, u, vrow, vehicle):
    """Power [W] of the inertial load ``-m a_v(r)`` on every mass point and ``-I alpha`` on every body."""
    w = vehicle[vrow, OMEGA]
    alpha = vehicle[vrow, ALPHA]
    power = 0.0
    for p in range(cl.N_MASS_POINTS):
        dx = pos[p, 0] - vehicle[vrow, X]
        dz = pos[p, 1] - vehicle[vrow, Z]
        ax = vehicle[vrow, AX] + alpha * dz - w * w * dx
        az = vehicle[vrow, AZ] - alpha * dx - w * w * dz
        vx = 0.0
        vz = 0.0
        for a in range(cl.N_COLUMNS[p]):
            k = cl.COLUMNS[p, a]
            vx += jac[p, 0, k] * u[k]
            vz += jac[p, 1, k] * u[k]
        power -= cl.point_mass(lp, p) * (ax * vx + az * vz)
    for b in range(8):
        power -= lp[P_INERTIA + b] * alpha * u[TH1 + b]
    return power


@jit_internal
def derivatives(t, y, dy, lp, jrows, neck, shoulder, muscles, m_time, m_value, m_start,
                reference, head, hf_time, hf_value, hf_start,
                jstate, sstate, mstate, pos, jac, gam, M, Lf, h, Q, psi, psid, comp, elements, record,
                rp, Jp, gp, u, vrow, vehicle, contact, contact_state, material_state, contact_out):
    """dy/dt at (t, y); returns (status, detail).

    ``vehicle[vrow]`` is the vehicle motion at ``t``; ``contact`` the arrays of
    :func:`interaction.add_contact_forces` (``ContactModel.kernel_arrays``),
    whose outputs go to ``contact_out`` when ``record``.

    ``record`` fills ``elements`` with the element outputs (EL_* layout);
    ``rp``, ``Jp``, ``gp`` are scratch for the point of the head force, ``u``
    (14,) for the rates relative to the vehicle.
    ``reference`` holds each muscle site's deformation origin (its value at
    the start time) in MUSCLE_SITES order.
    """
    q = y[:NQ]
    qd = y[NQ:2 * NQ]
    worst = -1
    ratio = 1.0
    for k in range(NQ):  # a Runge-Kutta stage may run away before a step completes
        if not (math.isfinite(q[k]) and math.isfinite(qd[k])):
            return ST_NONFINITE, k
        r = abs(qd[k]) / (RUNAWAY_LINEAR if (k < 2 or k >= LN) else RUNAWAY_ANGULAR)
        if r > ratio:
            worst = k
            ratio = r
    if worst >= 0:
        return ST_RUNAWAY, worst  # the coordinate furthest beyond its limit
    cl.kinematics(lp, q, qd, pos, jac, gam)
    cl.assemble(lp, jac, gam, qd, M, h)
    ne = 2 * NQ
    relative_rates(q, qd, pos, vrow, vehicle, u)
    dy[ne + E_VEHICLE_WORK] = inertial_load_power(lp, pos, jac, u, vrow, vehicle)
    Q[:] = 0.0
    cl.add_gravity(lp, jac, Q)
    gravity = 0.0
    for k in range(NQ):
        gravity += Q[k] * u[k]
    dy[ne + E_GRAVITY_WORK] = gravity
    supplied = max(gravity, 0.0) + max(dy[ne + E_VEHICLE_WORK], 0.0)
    ellipses, segments, motion, motion_start, pairs, body_pairs, friction, materials, curves, points, controls, \
        placed = contact
    if pairs.shape[0] + body_pairs.shape[0] > 0:
        supplied += ia.add_contact_forces(
            t, vrow, vehicle, q, qd, pos, jac, ellipses, segments, motion, motion_start, pairs, body_pairs,
            friction, materials, curves, points, controls, placed, contact_state, material_state, Q, contact_out,
            record, dy[ne + N_ENERGY:])
    cl.relative_angles(q, qd, psi, psid)
    for j in range(NJ):
        if j < 2:
            total = jt.neck_joint_torques(jrows[j], jrows[JR_EXTENSION + j], psi[j], psid[j], jstate[j], comp[j])
        else:
            total = jt.joint_torques(jrows[j], psi[j], psid[j], jstate[j], comp[j])
        act = _table(m_time, m_value, m_start[j], m_start[j + 1], t)
        tm = jt.muscle_tension(muscles[j], act, psi[j] - reference[j], mstate[j])
        cl.add_joint_torque(j, total + tm, Q)
        dy[ne + E_FRICTION + j] = jt.absorbed_power(comp[j, 2], psid[j])
        dy[ne + E_VISCOUS + j] = jt.absorbed_power(comp[j, 3], psid[j])
        dy[ne + E_MUSCLE + j] = jt.muscle_power(muscles[j], act, psi[j] - reference[j], mstate[j])
        dy[ne + E_JOINT_WORK + j] = total * psid[j]
        dy[ne + E_MUSCLE_WORK + j] = tm * psid[j]
        if record:
            for c in range(N_JOINT_TORQUE):
                elements[EL_JOINT + N_JOINT_COMPONENTS * j + c] = comp[j, c]
            elements[EL_JOINT + N_JOINT_COMPONENTS * j + JC_MUSCLE] = tm
            elements[EL_MUSCLE_TENSION + j] = tm
    # extensible neck: spring and damper along the neck link, and its muscle
    d = q[LN] - reference[MS_NECK_AXIAL]
    spring, damper = jt.neck_axial_force(neck[0], neck[1], d, qd[LN])
    act = _table(m_time, m_value, m_start[MS_NECK_AXIAL], m_start[MS_NECK_AXIAL + 1], t)
    tm = jt.muscle_tension(muscles[MS_NECK_AXIAL], act, d, mstate[MS_NECK_AXIAL])
    Q[LN] += spring + damper + tm
    dy[ne + E_NECK_DAMPER] = jt.absorbed_power(damper, qd[LN])
    dy[ne + E_MUSCLE + MS_NECK_AXIAL] = jt.muscle_power(muscles[MS_NECK_AXIAL], act, d, mstate[MS_NECK_AXIAL])
    dy[ne + E_NECK_WORK] = (spring + damper) * qd[LN]
    dy[ne + E_MUSCLE_WORK + MS_NECK_AXIAL] = tm * qd[LN]
    # shoulder excursion: springs, damper, the excursion muscle along s, the link muscle about theta_s
    xs, zs = q[XS], q[ZS]
    fxs, fzs, fxv, fzv = jt.shoulder_force(shoulder, xs, zs, qd[XS], qd[ZS], sstate)
    Q[XS] += fxs + fxv
    Q[ZS] += fzs + fzv
    dy[ne + E_SHOULDER_DAMPER] = -(fxv * qd[XS] + fzv * qd[ZS])
    dy[ne + E_SHOULDER_WORK] = (fxs + fxv) * qd[XS] + (fzs + fzv) * qd[ZS]
    r = math.sqrt(xs * xs + zs * zs)
    te = 0.0
    tl = 0.0
    pe = 0.0
    pl = 0.0
    we = 0.0   # the two muscles' work on the occupant
    wl = 0.0
    if r > _TINY:
        act = _table(m_time, m_value, m_start[MS_SHOULDER_EXCURSION], m_start[MS_SHOULDER_EXCURSION + 1], t)
        ye = r - reference[MS_SHOULDER_EXCURSION]
        te = jt.muscle_tension(muscles[MS_SHOULDER_EXCURSION], act, ye, mstate[MS_SHOULDER_EXCURSION])
        pe = jt.muscle_power(muscles[MS_SHOULDER_EXCURSION], act, ye, mstate[MS_SHOULDER_EXCURSION])
        Q[XS] += te * xs / r
        Q[ZS] += te * zs / r
        act = _table(m_time, m_value, m_start[MS_SHOULDER_LINK], m_start[MS_SHOULDER_LINK + 1], t)
        yl = math.atan2(zs, xs) - reference[MS_SHOULDER_LINK]
        tl = jt.muscle_tension(muscles[MS_SHOULDER_LINK], act, yl, mstate[MS_SHOULDER_LINK])
        pl = jt.muscle_power(muscles[MS_SHOULDER_LINK], act, yl, mstate[MS_SHOULDER_LINK])
        # the link angle is undefined at the rest point: fade the torque in over the first
        # tenth of the sinus radius, so its force T/r on joint 7 stays bounded
        r_on = 0.1 * shoulder[SH_RADIUS] if shoulder[SH_RADIUS] > 0.0 else 1.0e-3
        fade = r / r_on if r < r_on else 1.0
        tl *= fade
        pl *= fade
        Q[XS] += -tl * zs / (r * r)
        Q[ZS] += tl * xs / (r * r)
        we = te * (xs * qd[XS] + zs * qd[ZS]) / r
        wl = tl * (xs * qd[ZS] - zs * qd[XS]) / (r * r)
    dy[ne + E_MUSCLE + MS_SHOULDER_EXCURSION] = pe
    dy[ne + E_MUSCLE + MS_SHOULDER_LINK] = pl
    dy[ne + E_MUSCLE_WORK + MS_SHOULDER_EXCURSION] = we
    dy[ne + E_MUSCLE_WORK + MS_SHOULDER_LINK] = wl
    dy[ne + E_HEAD_FORCE_WORK] = 0.0
    # force applied to the head (cards 605, 606)
    if head[HF_ON] != 0.0:
        fx = _table(hf_time, hf_value, hf_start[0], hf_start[1], t)
        fz = _table(hf_time, hf_value, hf_start[1], hf_start[2], t)
        # int(HEAD), not the literal: Python's calls of point and this one share one compiled point
        cl.point(cl.CM_HEAD, int(HEAD), head[HF_POINT_X], head[HF_POINT_Z], q, qd, pos, jac, gam, rp, Jp, gp)
        if head[HF_FRAME] != 0.0:  # head axes i1 = -e(th1), k1 = -n(th1)
            c = math.cos(q[TH1])
            s = math.sin(q[TH1])
            fx, fz = -(fx * c + fz * s), -(-fx * s + fz * c)
        cl.add_point_force(Jp, fx, fz, Q)
        work = 0.0
        for k in range(NQ):
            work += (Jp[0, k] * fx + Jp[1, k] * fz) * u[k]
        dy[ne + E_HEAD_FORCE_WORK] = work
        supplied += max(work, 0.0)
    dy[ne + E_SUPPLIED] = supplied
    if record:
        elements[EL_NECK_SPRING] = spring
        elements[EL_NECK_DAMPER] = damper
        elements[EL_NECK_MUSCLE] = tm
        elements[EL_SHOULDER] = fxs
        elements[EL_SHOULDER + 1] = fzs
        elements[EL_SHOULDER + 2] = fxv
        elements[EL_SHOULDER + 3] = fzv
        elements[EL_SHOULDER + 4] = te
        elements[EL_SHOULDER + 5] = tl
        elements[EL_MUSCLE_TENSION + MS_NECK_AXIAL] = elements[EL_NECK_MUSCLE]
        elements[EL_MUSCLE_TENSION + MS_SHOULDER_EXCURSION] = te
        elements[EL_MUSCLE_TENSION + MS_SHOULDER_LINK] = tl
        for j in range(NJ):
            elements[EL_STOP_ENERGY + j] = jt.joint_stop_absorbed_energy(jrows[j], jstate[j])
    for k in range(NQ):
        h[k] = Q[k] - h[k]
    pivot = cl.solve(M, h, lp[P_MATRIX_BOUND], dy[NQ:2 * NQ], Lf)
    if pivot >= 0:
        return ST_SINGULAR, pivot
    for k in range(NQ):
        dy[k] = qd[k]
        if not math.isfinite(dy[NQ + k]):
            return ST_NONFINITE, k
    return ST_OK, -1


@jit_internal
def update_path_state(t, dt, y, lp, jrows, shoulder, muscles, m_time, m_value, m_start, reference,
                      jstate, sstate, mstate, psi, psid, pos, jac, gam, vrow, vehicle, contact, contact_state,
                      material_state):
    """Once per accepted step: stop and shoulder maxima, muscle dampers, contact histories."""
    q = y[:NQ]
    qd = y[NQ:2 * NQ]
    ellipses, segments, motion, motion_start, pairs, body_pairs, friction, materials, curves, points, controls, \
        placed = contact
    if pairs.shape[0] + body_pairs.shape[0] > 0:
        cl.kinematics(lp, q, qd, pos, jac, gam)
        ia.update_contacts(t, vrow, vehicle, q, qd, pos, jac, ellipses, segments, motion, motion_start, pairs,
                           body_pairs, materials, curves, points, controls, placed, contact_state,
                           material_state)
    cl.relative_angles(q, qd, psi, psid)
    for j in range(NJ):
        if j < 2:
            jt.neck_joint_update(jrows[j], jrows[JR_EXTENSION + j], psi[j], jstate[j])
        else:
            jt.joint_update(jrows[j], psi[j], jstate[j])
        act = _table(m_time, m_value, m_start[j], m_start[j + 1], t)
        jt.muscle_update(muscles[j], act, psi[j] - reference[j], dt, mstate[j])
    jt.shoulder_update(shoulder, q[XS], q[ZS], sstate)
    act = _table(m_time, m_value, m_start[MS_NECK_AXIAL], m_start[MS_NECK_AXIAL + 1], t)
    jt.muscle_update(muscles[MS_NECK_AXIAL], act, q[LN] - reference[MS_NECK_AXIAL], dt, mstate[MS_NECK_AXIAL])
    r = math.sqrt(q[XS] ** 2 + q[ZS] ** 2)
    if r > _TINY:
        act = _table(m_time, m_value, m_start[MS_SHOULDER_EXCURSION], m_start[MS_SHOULDER_EXCURSION + 1], t)
        jt.muscle_update(muscles[MS_SHOULDER_EXCURSION], act, r - reference[MS_SHOULDER_EXCURSION], dt,
                         mstate[MS_SHOULDER_EXCURSION])
        act = _table(m_time, m_value, m_start[MS_SHOULDER_LINK], m_start[MS_SHOULDER_LINK + 1], t)
        jt.muscle_update(muscles[MS_SHOULDER_LINK], act, math.atan2(q[ZS], q[XS]) - reference[MS_SHOULDER_LINK],
                         dt, mstate[MS_SHOULDER_LINK])


@jit
def _advance(first, last, t0, dt, output_every, y, lp, jrows, neck, shoulder, muscles, m_time, m_value, m_start,
             reference, head, hf_time, hf_value, hf_start, jstate, sstate, mstate, rec_y, rec_qdd, rec_el, mu,
             status, pos, jac, gam, M, Lf, h, Q, psi, psid, comp, elements, rp, Jp, gp, u, k1, k2, k3, k4, ys,
             vehicle, contact, contact_state, material_state, rec_contact, contact_out):
    """The step loop of :func:`run`, on the scratch arrays it allocated."""
    ny = y.shape[0]
    for s in range(first, last):
        t = t0 + s * dt
        is_output = s % output_every == 0
        code, detail = derivatives(t, y, k1, lp, jrows, neck, shoulder, muscles, m_time, m_value, m_start,
                                   reference, head, hf_time, hf_value, hf_start, jstate, sstate, mstate,
                                   pos, jac, gam, M, Lf, h, Q, psi, psid, comp, elements, is_output, rp, Jp, gp, u,
                                   2 * s, vehicle, contact, contact_state, material_state, contact_out)
        if code != ST_OK:  # step s is not recorded
            status[0], status[1], status[2], status[3] = code, s, detail, 0
            return
        for p, pt in enumerate((cl.CM_HEAD, cl.CM_UPPER_TORSO, cl.J_HIP)):
            for c in range(2):
                a = gam[pt, c]
                for k in range(NQ):
                    a += jac[pt, c, k] * k1[NQ + k]
                mu[s, 2 * p + c] = a
        for p, col in enumerate((TH1, TH2, TH4)):  # to resolve them along the body axes later
            mu[s, MU_ANGLES + p] = y[col]
        if is_output:
            row = s // output_every
            for k in range(ny):  # element by element: a slice assignment may allocate
                rec_y[row, k] = y[k]
            for k in range(NQ):
                rec_qdd[row, k] = k1[NQ + k]
            for k in range(N_ELEMENT):
                rec_el[row, k] = elements[k]
            for k in range(contact_out.shape[0]):
                for c in range(contact_out.shape[1]):
                    rec_contact[row, k, c] = contact_out[k, c]
        status[1] = s
        status[3] = 1
        if s == mu.shape[0] - 1:
            break  # the final state is recorded, not advanced
        # classical fourth-order Runge-Kutta
        stages = (k2, k3, k4)
        for i in range(3):
            frac = 0.5 if i < 2 else 1.0
            kprev = k1 if i == 0 else stages[i - 1]
            vrow = 2 * s + (1 if i < 2 else 2)  # vehicle rows are half steps apart
            for k in range(ny):
                ys[k] = y[k] + frac * dt * kprev[k]
            # bool(False), not the literal False: one compiled derivatives serves both calls
            code, detail = derivatives(t + frac * dt, ys, stages[i], lp, jrows, neck, shoulder, muscles,
                                       m_time, m_value, m_start, reference, head, hf_time, hf_value, hf_start,
                                       jstate, sstate, mstate, pos, jac, gam, M, Lf, h, Q, psi, psid, comp,
                                       elements, bool(False), rp, Jp, gp, u, vrow, vehicle, contact, contact_state,  # noqa: UP018
                                       material_state, contact_out)
            if code != ST_OK:
                status[0], status[1], status[2] = code, s, detail
                return
        for k in range(ny):
            ys[k] = y[k] + dt / 6.0 * (k1[k] + 2.0 * k2[k] + 2.0 * k3[k] + k4[k])
        for k in range(ny):
            if not math.isfinite(ys[k]):
                status[0], status[1], status[2] = ST_NONFINITE, s, k
                return
        if ys[LN] <= 0.0:
            status[0], status[1], status[2] = ST_NECK, s, LN
            return
        for k in range(ny):
            y[k] = ys[k]
        update_path_state(t + dt, dt, y, lp, jrows, shoulder, muscles, m_time, m_value, m_start, reference,
                          jstate, sstate, mstate, psi, psid, pos, jac, gam, 2 * (s + 1), vehicle, contact,
                          contact_state, material_state)
    status[0] = ST_OK


def run(first, last, t0, dt, output_every, y, lp, jrows, neck, shoulder, muscles, m_time, m_value, m_start,
        reference, head, hf_time, hf_value, hf_start, jstate, sstate, mstate,
        rec_y, rec_qdd, rec_el, mu, status, vehicle, contact, contact_state, material_state, rec_contact):
    """Integrate steps ``first`` to ``last - 1`` (evaluating and recording at each step's start).

    ``vehicle`` holds the vehicle motion at every half step from ``t0`` (row
    ``2 s`` at step ``s``); ``contact`` the contact arrays, ``contact_state``
    and ``material_state`` their path state, ``rec_contact`` (rows,
    interactions, N_CONTACT_OUT) the recorded contact outputs.

    ``y`` (:func:`state_size`,) is advanced in place. Rows ``s // output_every`` of ``rec_y``
    (y), ``rec_qdd`` and ``rec_el`` are filled at output steps; ``mu[s]`` (9,)
    gets the inertial accelerations of the head and upper torso centres of
    mass and the hip joint (x, z each) and the head, upper torso and lower
    torso angles at every step. ``status`` (4,) receives (code,
    step reached, detail, whether that step was recorded); on failure ``y``
    holds the state that failed.

    A plain Python wrapper: it allocates the scratch arrays and calls the
    compiled step loop, so the whole program is compiled (and cached) once, for
    the loop, rather than a second time for an allocating wrapper around it.
    """
    pos = np.empty((cl.NP, 2))
    jac = np.zeros((cl.NP, 2, NQ))
    gam = np.empty((cl.NP, 2))
    M = np.empty((NQ, NQ))
    Lf = np.empty((NQ, NQ + 1))
    h = np.empty(NQ)
    Q = np.empty(NQ)
    psi = np.empty(NJ)
    psid = np.empty(NJ)
    comp = np.empty((NJ, N_JOINT_TORQUE))
    elements = np.zeros(N_ELEMENT)
    rp = np.empty(2)
    Jp = np.empty((2, NQ))
    gp = np.empty(2)
    u = np.empty(NQ)
    k1 = np.empty(y.shape[0])
    k2 = np.empty(y.shape[0])
    k3 = np.empty(y.shape[0])
    k4 = np.empty(y.shape[0])
    ys = np.empty(y.shape[0])
    _advance(first, last, t0, dt, output_every, y, lp, jrows, neck, shoulder, muscles, m_time, m_value, m_start,
             reference, head, hf_time, hf_value, hf_start, jstate, sstate, mstate, rec_y, rec_qdd, rec_el, mu,
             status, pos, jac, gam, M, Lf, h, Q, psi, psid, comp, elements, rp, Jp, gp, u, k1, k2, k3, k4, ys,
             vehicle, contact, contact_state, material_state, rec_contact,
             np.zeros((contact_state.shape[0], N_CONTACT_OUT)))
