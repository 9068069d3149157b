"""Compiled kernels of the hot path: simulation (2), cost (1) in the SPEC §1.2 convention, and
its gradient by costates (16)-(18). Numba, cached on disk.

Cost split (SPEC §1.2): control stages k = 0…K-1 carry phi_u(u(k), x(k)); state stages
k = 1…K carry phi_x(x(k), k). With x(k+1) = A x(k) + B u(k) and dJ/dx(k), dJ/du(k) the partial
derivatives of all terms at stage k, the costates and the gradient are
    lambda(K) = dJ/dx(K)                                 (18)
    lambda(k) = dJ/dx(k) + A^T lambda(k+1), k = K-1…1      (17)
    g(k)      = dJ/du(k) + B^T lambda(k+1), k = 0…K-1      (16)
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .problem_data import WALL

_JIT = dict(cache=True, nogil=True, error_model="numpy")
# Small kernels are inlined. Each term kernel loops over all stages itself: a call per stage that
# passes arrays costs a reference-count update per array, which dominated the run time.
_INLINE = dict(inline="always", **_JIT)


@njit(**_INLINE)
def simulate(d, u, x):
    """Fill x (K+1, n) from u (K, m) by (2): x(k+1) = A x(k) + B u(k), x(0) = x0."""
    n, m = d.B.shape
    x[0, :] = d.x0
    for k in range(d.K):
        for i in range(n):
            s = 0.0
            for j in range(n):
                s += d.A[i, j] * x[k, j]
            for j in range(m):
                s += d.B[i, j] * u[k, j]
            x[k + 1, i] = s


@njit(**_INLINE)
def _speed_terms(mission, p, desired_speed, weights, target, smoothing, x, speed, speed_col,
                 first, last, grad_x, grad_speed, want_grad):
    """Mission speed terms, Mission 1 (10) or Mission 3 (13)-(14), at stages first…last.

    The speed at stage k is speed[k, speed_col:speed_col+p] (u for the single integrator, the
    speed state of x for the double integrator). Adds dJ/dx(k)[:p] into grad_x and dJ/d speed
    into grad_speed[k, speed_col:] when want_grad.
    """
    value = 0.0
    for k in range(first, last + 1):
        if mission == 0:  # (10): a_1 (v_1 - v_d)^2 + sum_{i>=2} a_i v_i^2
            for i in range(p):
                e = speed[k, speed_col + i] - (desired_speed if i == 0 else 0.0)
                value += weights[i] * e * e
                if want_grad:
                    grad_speed[k, speed_col + i] += 2.0 * weights[i] * e
        elif mission == 2:  # (14) with v_d(k) of (13) from the current position, smoothed by eps
            a = weights[0]
            rr = smoothing * smoothing
            for i in range(p):
                r_i = target[i] - x[k, i]
                rr += r_i * r_i
            rho = np.sqrt(rr)
            re = 0.0
            for i in range(p):
                r_i = target[i] - x[k, i]
                e_i = speed[k, speed_col + i] - desired_speed * r_i / rho
                value += a * e_i * e_i
                re += r_i * e_i
            if want_grad:
                for i in range(p):
                    r_i = target[i] - x[k, i]
                    e_i = speed[k, speed_col + i] - desired_speed * r_i / rho
                    grad_speed[k, speed_col + i] += 2.0 * a * e_i
                    # d/dx of a||s - v_d(x)||^2 = 2 a v_d (e/rho - r (r.e)/rho^3)
                    grad_x[k, i] += 2.0 * a * desired_speed * (e_i / rho - r_i * re / (rho * rr))
    return value


@njit(**_INLINE)
def _trajectory_terms(mission, p, K, dt, desired_speed, weights, start_axis1, x, grad_x, want_grad):
    """Mission 2 (12) at stages 1…K: a1 ||x(k) - x_d(k)||^2 + a2 d[x(k)]^2, with
    x_d(k) = [x_1(0) + v_d k T, 0, …] and d[x] the distance to axis 1."""
    value = 0.0
    if mission != 1:
        return value
    a1, a2 = weights[0], weights[1]
    for k in range(1, K + 1):
        for i in range(p):
            e = x[k, i] - ((start_axis1 + desired_speed * k * dt) if i == 0 else 0.0)
            value += a1 * e * e
            if want_grad:
                grad_x[k, i] += 2.0 * a1 * e
            if i > 0:
                value += a2 * x[k, i] * x[k, i]
                if want_grad:
                    grad_x[k, i] += 2.0 * a2 * x[k, i]
    return value


@njit(**_INLINE)
def _obstacle_terms(p, K, dt, kind, center, velocity, inv_radii, normal, offset, inv_scale, x,
                    grad_x, want_grad):
    """Obstacle penalties psi_j(k) = exp(-gamma_j(k)) (SPEC §1.3 form of (11)) at stages 1…K,
    ellipsoid centres extrapolated at constant speed by (15)."""
    value = 0.0
    for k in range(1, K + 1):
        t = k * dt
        for j in range(kind.shape[0]):
            if kind[j] == WALL:
                gamma = -offset[j]
                for i in range(p):
                    gamma += normal[j, i] * x[k, i]
                psi = np.exp(-gamma * inv_scale[j])
                value += psi
                if want_grad:
                    for i in range(p):
                        grad_x[k, i] -= psi * normal[j, i] * inv_scale[j]
            else:
                gamma = -1.0
                for i in range(p):
                    s = (x[k, i] - center[j, i] - velocity[j, i] * t) * inv_radii[j, i]  # (15)
                    gamma += s * s
                psi = np.exp(-gamma)
                value += psi
                if want_grad:
                    for i in range(p):
                        r = x[k, i] - center[j, i] - velocity[j, i] * t
                        grad_x[k, i] -= psi * 2.0 * r * inv_radii[j, i] * inv_radii[j, i]
    return value


@njit(**_INLINE)
def _all_terms(d, u, x, grad_x, grad_u, want_grad):
    """J of SPEC §1.2 and, when want_grad, its partial derivatives per stage added into
    grad_x (K+1, n) and grad_u (K, m)."""
    p, K = d.p, d.K
    if d.speed_in_control:  # speed = u(k), control stages 0…K-1
        J = _speed_terms(d.mission, p, d.desired_speed, d.weights, d.target, d.smoothing, x, u, 0,
                         0, K - 1, grad_x, grad_u, want_grad)
    else:                   # speed = x(k)[p:2p], state stages 1…K
        J = _speed_terms(d.mission, p, d.desired_speed, d.weights, d.target, d.smoothing, x, x, p,
                         1, K, grad_x, grad_x, want_grad)
    J += _trajectory_terms(d.mission, p, K, d.dt, d.desired_speed, d.weights, d.start_axis1, x,
                           grad_x, want_grad)
    J += _obstacle_terms(p, K, d.dt, d.obs_kind, d.obs_center, d.obs_velocity, d.obs_inv_radii,
                         d.obs_normal, d.obs_offset, d.obs_inv_scale, x, grad_x, want_grad)
    a_u = d.control_weight
    if a_u != 0.0:  # a_u ||a(k)||^2, double integrator
        for k in range(K):
            for i in range(u.shape[1]):
                J += a_u * u[k, i] * u[k, i]
                if want_grad:
                    grad_u[k, i] += 2.0 * a_u * u[k, i]
    return J


@njit(**_INLINE)
def cost(d, u, x):
    """J(u) of SPEC §1.2 for states x already simulated from u."""
    return _all_terms(d, u, x, x, u, False)  # gradients not wanted: the arrays are not written


@njit(**_JIT)
def cost_and_gradient(d, u, x, g, lam):
    """J(u) and its gradient g (K, m) by (16)-(18); x must hold the states simulated from u.
    lam (K+1, n) receives the costates lambda(1…K) (lam[0] holds dJ/dx(0), unused)."""
    K = d.K
    n, m = d.B.shape
    lam[:, :] = 0.0
    g[:, :] = 0.0
    J = _all_terms(d, u, x, lam, g, True)  # lam = dJ/dx(k), g = dJ/du(k) so far
    for k in range(K - 1, 0, -1):          # (18) is lam[K] as it stands; (17) below it
        for i in range(n):
            s = 0.0
            for j in range(n):
                s += d.A[j, i] * lam[k + 1, j]
            lam[k, i] += s
    for k in range(K):                     # (16): g(k) = dJ/du(k) + B^T lambda(k+1)
        for i in range(m):
            s = 0.0
            for j in range(n):
                s += d.B[j, i] * lam[k + 1, j]
            g[k, i] += s
    return J


@njit(**_INLINE)
def project_gradient(g, u, lower, upper, gamma):
    """Projected gradient (19): gamma_i(k) = 0 where u_i(k) sits at a bound and g_i(k) points
    out of the box; g_i(k) elsewhere. Returns <gamma, gamma> of (20) and ||gamma||_inf."""
    K, m = g.shape
    ss = 0.0
    gmax = 0.0
    for k in range(K):
        for i in range(m):
            gi = g[k, i]
            if (u[k, i] >= upper[k, i] and gi < 0.0) or (u[k, i] <= lower[k, i] and gi > 0.0):
                gi = 0.0
            gamma[k, i] = gi
            ss += gi * gi
            if abs(gi) > gmax:
                gmax = abs(gi)
    return ss, gmax


@njit(**_INLINE)
def saturate_step(u, alpha, direction, lower, upper, out):
    """out = sat(u + alpha p), the saturation function (21) applied componentwise."""
    K, m = u.shape
    for k in range(K):
        for i in range(m):
            v = u[k, i] + alpha * direction[k, i]
            if v > upper[k, i]:
                v = upper[k, i]
            elif v < lower[k, i]:
                v = lower[k, i]
            out[k, i] = v


@njit(**_INLINE)
def cost_of_controls(d, u, x):
    """Simulate u, then J(u): one cost evaluation of the line search."""
    simulate(d, u, x)
    return cost(d, u, x)


@njit(**_JIT)
def desired_motion(d, u):
    """Initial guess of Sec. III-B: the desired motion ignoring obstacles, projected onto the box.

    The desired speed is (v_d, 0, …) for Missions 1-2 and v_d(k) of (13) towards the target for
    Mission 3; the single integrator takes it as its control, the double integrator accelerates
    towards it, a(k) = (v_desired - v(k)) / T, saturated.
    """
    p = d.p
    n, m = d.B.shape
    x = d.x0.copy()
    x_next = np.empty(n)
    for k in range(d.K):
        rr = d.smoothing * d.smoothing
        if d.mission == 2:
            for i in range(p):
                rr += (d.target[i] - x[i]) ** 2
        for i in range(m):
            if d.mission == 2:
                want = d.desired_speed * (d.target[i] - x[i]) / np.sqrt(rr)  # (13)
            else:
                want = d.desired_speed if i == 0 else 0.0
            if not d.speed_in_control:
                want = (want - x[p + i]) / d.dt
            u[k, i] = min(max(want, d.lower[k, i]), d.upper[k, i])
        for i in range(n):
            s = 0.0
            for j in range(n):
                s += d.A[i, j] * x[j]
            for j in range(m):
                s += d.B[i, j] * u[k, j]
            x_next[i] = s
        x[:] = x_next
