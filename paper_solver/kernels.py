"""Compiled kernels of the hot path: simulation (2), cost (1) in the SPEC §1.2 convention, and
its gradient by costates (16)-(18). Numba, cached on disk.

Cost split (SPEC §1.2): control stages k = 0…K-1 carry phi_u(u(k), x(k)); state stages
k = 1…K carry phi_x(x(k), k). With x(k+1) = f(x(k), u(k)) (2), f_x(k), f_u(k) its Jacobians at
stage k and dJ/dx(k), dJ/du(k) the partial derivatives of all terms at stage k, the costates
and the gradient are
    lambda(K) = dJ/dx(K)                                      (18)
    lambda(k) = dJ/dx(k) + f_x(k)^T lambda(k+1), k = K-1…1      (17)
    g(k)      = dJ/du(k) + f_u(k)^T lambda(k+1), k = 0…K-1      (16)
The model owns f and the products f_x^T lambda, f_u^T lambda (`model_dispatch`), and the planar
velocity s(x, u) the missions read with its derivatives (SPEC §1.1b).

What makes these fast (each measured): the loops over axes and states run to len(d.axes) and
len(d.states), constants of the compiled type, so they unroll; every term of one stage is
evaluated in one pass over k, with the data's fields read into locals once per call; arrays are
filled by explicit loops, never by slice assignment (numba's broadcasting assignment cost more
than the loops).
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .jit_options import IR_INLINE, KERNEL, LLVM_INLINE
from .model_dispatch import model_desired, model_speed, model_speed_vjp, model_step, model_vjp
from .problem_data import WALL

# An obstacle term psi = exp(-gamma) with gamma >= _FAR (psi < 1.4e-22, and its derivatives
# below 1e-20 for radii >= 0.1) is not evaluated: it is below the rounding of any J the solver
# resolves, and on the scenarios most (stage, obstacle) pairs are that far apart, so the exp
# calls, the bulk of an evaluation, drop to the pairs that matter (issue 15).
_FAR = 50.0


@njit(**IR_INLINE)
def simulate(d, u, x):
    """Fill x (K+1, n) from u (K, m) by (2): x(k+1) = f(x(k), u(k)), x(0) = x0."""
    n = len(d.states)
    tag, dt, prm, x0 = d.tag, d.dt, d.prm, d.x0
    for i in range(n):
        x[0, i] = x0[i]
    for k in range(d.K):
        model_step(tag, x, u, k, dt, prm)


@njit(**KERNEL)
def _time_segment(times, t):
    """(j, tau) with x_d(t) = P_j + tau (P_{j+1} - P_j) on the Mission 2 polyline: linear
    interpolation between the waypoints whose times bracket t; before t_0 the first point
    (j = 0, tau = 0), after t_{n-1} the last (j = n-2, tau = 1)."""
    n = times.shape[0]
    if t <= times[0]:
        return 0, 0.0
    if t >= times[n - 1]:
        return n - 2, 1.0
    j = 0
    while times[j + 1] <= t:
        j += 1
    return j, (t - times[j]) / (times[j + 1] - times[j])


@njit(**KERNEL)
def _nearest_segment(points, x, r):
    """(j, tau, d^2): the point q = P_j + tau (P_{j+1} - P_j) of the polyline nearest to the
    position x[r, :p] (the first segment on a tie), and d[x]^2 = ||x - q||^2."""
    p = points.shape[1]
    best, jb, taub = np.inf, 0, 0.0
    for j in range(points.shape[0] - 1):
        length2, along = 0.0, 0.0
        for i in range(p):
            e = points[j + 1, i] - points[j, i]
            length2 += e * e
            along += (x[r, i] - points[j, i]) * e
        tau = 0.0
        if length2 > 0.0:
            tau = min(max(along / length2, 0.0), 1.0)
        d2 = 0.0
        for i in range(p):
            q = points[j, i] + tau * (points[j + 1, i] - points[j, i])
            d2 += (x[r, i] - q) * (x[r, i] - q)
        if d2 < best:
            best, jb, taub = d2, j, tau
    return jb, taub, best


@njit(**IR_INLINE)
def _terms(d, u, x, grad_x, grad_u, want_grad):
    """J of SPEC §1.2 for the states x simulated from u and, when want_grad, its partial
    derivatives per stage added into grad_x (K+1, n) (dJ/dx(k)) and grad_u (K, m) (dJ/du(k)).

    Pass k of the loop takes the control stage k (the speed terms of a model whose planar
    velocity s depends on u(k), at position x(k), and a_u sum_effort u_i(k)^2) and the state
    stage k+1 (the speed terms of a model whose s is a state function, at position x(k+1), and
    its speed-limit penalty; Mission 2 (12); the obstacles (11)). The derivatives of s go
    through the model's `speed_vjp`.
    """
    p, m = len(d.axes), len(d.controls)
    tag, prm, effort, slots = d.tag, d.prm, d.effort, d.speed_slots
    K, dt = d.K, d.dt
    mission, v_d, w = d.mission, d.desired_speed, d.weights
    target, eps2 = d.target, d.smoothing * d.smoothing
    a_u, start = d.control_weight, d.start_axis1
    c_speed, v_lower, v_upper = d.speed_penalty, d.speed_lower, d.speed_upper
    kind, center, velocity, inv_radii = d.obs_kind, d.obs_center, d.obs_velocity, d.obs_inv_radii
    normal, offset, inv_scale = d.obs_normal, d.obs_offset, d.obs_inv_scale
    n_obs = kind.shape[0]
    wp_t, wp_x = d.wp_times, d.wp_points
    # The planar velocity s is read at stage k from (x(k), u(k)) (single integrator, unicycle,
    # bicycle) or at stage k+1 from x(k+1) (double integrator, unicycle_acc), SPEC §1.4, §1.1b.
    sic = d.speed_in_control
    shift = 0 if sic else 1
    J, J_rounding = 0.0, 0.0
    for k in range(K):
        Js = 0.0             # the terms of pass k
        r = k + shift        # the row of the speed and of the position it is compared at
        if mission == 0:     # (10): a_1 (v_1 - v_d)^2 + sum_{i>=2} a_i v_i^2
            for i in range(p):
                e = model_speed(tag, x, u, k, r, prm, i) - (v_d if i == 0 else 0.0)
                Js += w[i] * e * e
                if want_grad:
                    model_speed_vjp(tag, x, u, k, r, prm, i, 2.0 * w[i] * e, grad_x, grad_u)
        elif mission == 2:   # (14) with v_d(k) of (13) from the current position, smoothed by eps
            rr = eps2
            for i in range(p):
                t_i = target[i] - x[r, i]
                rr += t_i * t_i
            rho = np.sqrt(rr)
            te = 0.0
            for i in range(p):
                t_i = target[i] - x[r, i]
                e_i = model_speed(tag, x, u, k, r, prm, i) - v_d * t_i / rho
                Js += w[0] * e_i * e_i
                te += t_i * e_i
            if want_grad:
                for i in range(p):
                    t_i = target[i] - x[r, i]
                    e_i = model_speed(tag, x, u, k, r, prm, i) - v_d * t_i / rho
                    model_speed_vjp(tag, x, u, k, r, prm, i, 2.0 * w[0] * e_i, grad_x, grad_u)
                    # d/dx of a||s - v_d(x)||^2 = 2 a v_d (e/rho - t (t.e)/rho^3)
                    grad_x[r, i] += 2.0 * w[0] * v_d * (e_i / rho - t_i * te / (rho * rr))
        if a_u != 0.0:       # a_u sum_effort u_i(k)^2 over the model's effort controls (SPEC §1.1b)
            for i in range(m):
                if effort[i] != 0.0:
                    Js += a_u * u[k, i] * u[k, i]
                    if want_grad:
                        grad_u[k, i] += 2.0 * a_u * u[k, i]
        s = k + 1            # state stage
        if c_speed != 0.0:   # SPEC §1.1: c (max(0, v - v_max)^2 + max(0, v_min - v)^2) on the speed states
            for i in range(slots.shape[0]):
                v = x[s, slots[i]]
                e = v - v_upper[i] if v > v_upper[i] else (v - v_lower[i] if v < v_lower[i] else 0.0)
                Js += c_speed * e * e
                if want_grad:
                    grad_x[s, slots[i]] += 2.0 * c_speed * e
        if mission == 1:     # (12): a1 ||x(k) - x_d(k)||^2 + a2 d[x(k)]^2, x_d(k) = [x_1(0) + v_d k T, 0, …]
            for i in range(p):
                e = x[s, i] - ((start + v_d * s * dt) if i == 0 else 0.0)
                Js += w[0] * e * e
                if want_grad:
                    grad_x[s, i] += 2.0 * w[0] * e
                if i > 0:
                    Js += w[1] * x[s, i] * x[s, i]
                    if want_grad:
                        grad_x[s, i] += 2.0 * w[1] * x[s, i]
        elif mission == 3:   # (12) along the polyline: a1 ||x(k) - x_d(k)||^2 + a2 d[x(k)]^2 (SPEC §1.4)
            jt, taut = _time_segment(wp_t, s * dt)
            jn, taun, _d2 = _nearest_segment(wp_x, x, s)
            for i in range(p):
                e = x[s, i] - (wp_x[jt, i] + taut * (wp_x[jt + 1, i] - wp_x[jt, i]))      # x - x_d(k)
                q = x[s, i] - (wp_x[jn, i] + taun * (wp_x[jn + 1, i] - wp_x[jn, i]))      # x - nearest point
                Js += w[0] * e * e + w[1] * q * q
                if want_grad:
                    # d[x]^2 is the squared distance to the nearest segment, a convex set: its exact
                    # derivative is 2 (x - q), q that segment's nearest point (q moves along the
                    # segment orthogonally to x - q, or not at all where clipped to an end). d^2 is
                    # continuous but not smooth where the nearest segment switches (equidistant
                    # segments, e.g. inside a bend); there this is the derivative of the active
                    # (first nearest) segment, a one-sided derivative.
                    grad_x[s, i] += 2.0 * w[0] * e + 2.0 * w[1] * q
        t = s * dt
        for j in range(n_obs):  # psi_j(k) = exp(-gamma_j(k)) (SPEC §1.3 form of (11))
            if kind[j] == WALL:
                gamma = -offset[j]
                for i in range(p):
                    gamma += normal[j, i] * x[s, i]
                if gamma * inv_scale[j] < _FAR:
                    psi = np.exp(-gamma * inv_scale[j])
                    Js += psi
                    if want_grad:
                        for i in range(p):
                            grad_x[s, i] -= psi * normal[j, i] * inv_scale[j]
            else:
                gamma = -1.0
                for i in range(p):
                    q = (x[s, i] - center[j, i] - velocity[j, i] * t) * inv_radii[j, i]  # (15)
                    gamma += q * q
                if gamma < _FAR:
                    psi = np.exp(-gamma)
                    Js += psi
                    if want_grad:
                        for i in range(p):
                            q = (x[s, i] - center[j, i] - velocity[j, i] * t) * inv_radii[j, i]
                            grad_x[s, i] -= 2.0 * psi * q * inv_radii[j, i]
        # J += Js, compensated (Neumaier): the sum's rounding stays one ulp of J at any K
        total = J + Js
        if abs(J) >= abs(Js):
            J_rounding += (J - total) + Js
        else:
            J_rounding += (Js - total) + J
        J = total
    return J + J_rounding


@njit(**KERNEL)
def evaluate(d, u, x, g, lam, want_grad):
    """`fused_evaluation` as a call, for every caller but the fast search's trials."""
    return fused_evaluation(d, u, x, g, lam, want_grad)


@njit(**LLVM_INLINE)
def fused_evaluation(d, u, x, g, lam, want_grad):
    """Simulate u into x by (2) and return J(u); when want_grad, also its gradient g (K, m) by
    (16)-(18), lam (K+1, n) receiving the costates lambda(1…K) (lam[0] is not a costate).
    Without want_grad, g and lam are not touched.

    A simulation, the terms and their partial derivatives in one pass over k (`_terms`),
    then the costate pass: nothing is evaluated twice between J and its gradient. Without
    want_grad (the faithful line search), pass u and x as g and lam. Inlined by LLVM into
    `evaluate` (the call every other caller makes) and into the fast search's trial loop.
    """
    simulate(d, u, x)                      # (2)
    K = d.K
    n, m = len(d.states), len(d.controls)
    tag, dt, prm = d.tag, d.dt, d.prm
    if want_grad:
        for k in range(K + 1):
            for i in range(n):
                lam[k, i] = 0.0
        for k in range(K):
            for i in range(m):
                g[k, i] = 0.0
    J = _terms(d, u, x, lam, g, want_grad)  # lam = dJ/dx(k), g = dJ/du(k) so far
    if want_grad:
        # (18) is lam[K] as it stands; going back, stage k adds f_x(k)^T lambda(k+1) into lam[k]
        # (17) and f_u(k)^T lambda(k+1) into g[k] (16), lambda(k+1) being complete by then
        for k in range(K - 1, -1, -1):
            model_vjp(tag, x, u, k, dt, prm, lam, g)
    return J


@njit(**LLVM_INLINE)
def project_gradient(d, g, u, gamma):
    """Projected gradient (19): gamma_i(k) = 0 where u_i(k) sits at a bound and g_i(k) points
    out of the box; g_i(k) elsewhere. Returns <gamma, gamma> of (20) and ||gamma||_inf."""
    m = len(d.controls)
    lower, upper = d.lower, d.upper
    ss = 0.0
    gmax = 0.0
    for k in range(d.K):
        for i in range(m):
            gi = g[k, i]
            if (u[k, i] >= upper[i] and gi < 0.0) or (u[k, i] <= lower[i] and gi > 0.0):
                gi = 0.0
            gamma[k, i] = gi
            ss += gi * gi
            if abs(gi) > gmax:
                gmax = abs(gi)
    return ss, gmax


@njit(**LLVM_INLINE)
def saturate_step(d, u, alpha, direction, out):
    """out = sat(u + alpha p), the saturation function (21) applied componentwise."""
    m = len(d.controls)
    lower, upper = d.lower, d.upper
    for k in range(d.K):
        for i in range(m):
            v = u[k, i] + alpha * direction[k, i]
            if v > upper[i]:
                v = upper[i]
            elif v < lower[i]:
                v = lower[i]
            out[k, i] = v


@njit(**KERNEL)
def desired_motion(d, u):
    """Initial guess of Sec. III-B: the desired motion ignoring obstacles, projected onto the box.

    The desired planar velocity is (v_d, 0, …) for Missions 1-2, the velocity of x_d from kT to
    (k+1)T, (x_d(k+1) - x_d(k)) / T, along a Mission 2 polyline, and v_d(k) of (13) towards the
    target for Mission 3; the model turns it into a control (`model_desired`: the single
    integrator takes it as its control, the double integrator accelerates towards it,
    a(k) = (v_desired - v(k)) / T, the unicycle turns towards it), saturated, and steps (2).
    """
    p, n, m = len(d.axes), len(d.states), len(d.controls)
    tag, dt, prm, lower, upper = d.tag, d.dt, d.prm, d.lower, d.upper
    x = np.empty((d.K + 1, n))
    want = np.empty(p)
    for i in range(n):
        x[0, i] = d.x0[i]
    for k in range(d.K):
        rr = d.smoothing * d.smoothing
        if d.mission == 2:
            for i in range(p):
                rr += (d.target[i] - x[k, i]) ** 2
        j0, tau0, j1, tau1 = 0, 0.0, 0, 0.0
        if d.mission == 3:
            j0, tau0 = _time_segment(d.wp_times, k * dt)
            j1, tau1 = _time_segment(d.wp_times, (k + 1) * dt)
        for i in range(p):
            if d.mission == 2:
                want[i] = d.desired_speed * (d.target[i] - x[k, i]) / np.sqrt(rr)  # (13)
            elif d.mission == 3:
                pts = d.wp_points
                x_now = pts[j0, i] + tau0 * (pts[j0 + 1, i] - pts[j0, i])
                x_next = pts[j1, i] + tau1 * (pts[j1 + 1, i] - pts[j1, i])
                want[i] = (x_next - x_now) / dt
            else:
                want[i] = d.desired_speed if i == 0 else 0.0
        model_desired(tag, x, u, k, want, dt, prm)
        for i in range(m):
            u[k, i] = min(max(u[k, i], lower[i]), upper[i])
        model_step(tag, x, u, k, dt, prm)   # (2)
