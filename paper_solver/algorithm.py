"""The iteration of Sec. III-B, compiled: Steps 2-6 with the conjugate-gradient directions of
Sec. III-C and the one-dimensional search of Sec. III-D.

Every iterate is sat(previous + alpha p), so it satisfies the bounds, and a step is taken only
when it lowers J: the cost never increases and the current iterate is always the best one
(the anytime property of Sec. III-E).
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .clock import monotonic_seconds

from .kernels import cost_and_gradient, cost_of_controls, project_gradient, saturate_step, simulate

_JIT = dict(cache=True, nogil=True, error_model="numpy")
_INLINE = dict(inline="always", **_JIT)

# Direction rules and exit codes shared with the Python wrapper.
FLETCHER_REEVES, POLAK_RIBIERE, STEEPEST_DESCENT = 0, 1, 2
EXIT_CONVERGED, EXIT_MAX_ITER, EXIT_TIME_LIMIT, EXIT_LINE_SEARCH_FAILED, EXIT_NUMERICAL = 0, 1, 2, 3, 4


@njit(**_INLINE)
def _phi(d, u, alpha, direction, u_trial, x_work):
    """phi(alpha) = J(sat(u + alpha p)), the function of Step 5."""
    saturate_step(u, alpha, direction, d.lower, d.upper, u_trial)
    value = cost_of_controls(d, u_trial, x_work)
    return value if np.isfinite(value) else np.inf


@njit(**_JIT)
def line_search(d, u, J0, direction, dphi0, alpha0, max_evals, ftol, u_trial, x_work):
    """One-dimensional search of Sec. III-D along p from phi(0) = J0 with slope dphi0 < 0.

    A first estimate by quadratic interpolation of phi(0), phi'(0) and phi(alpha0); then, while
    phi still decreases, steps each of double the length of the previous one; then quadratic
    interpolation on the bracket until the last interpolation improves the best value by less
    than ftol times the decrease reached so far. Returns (alpha, phi(alpha), evaluations) of the
    best point seen; alpha = 0 when no point below J0 was found.
    """
    nev = 1
    best_a, best_J = 0.0, J0
    J_t = _phi(d, u, alpha0, direction, u_trial, x_work)
    if J_t < best_J:
        best_a, best_J = alpha0, J_t
    # First estimate: minimiser of the parabola through phi(0), phi'(0), phi(alpha0).
    curvature = (J_t - J0 - dphi0 * alpha0) / (alpha0 * alpha0)
    if not np.isfinite(J_t):
        a1 = 0.1 * alpha0
    elif curvature > 0.0:
        a1 = min(max(-dphi0 / (2.0 * curvature), 1e-3 * alpha0), 1e3 * alpha0)
    else:
        a1 = 2.0 * alpha0
    J1 = _phi(d, u, a1, direction, u_trial, x_work)
    nev += 1
    if J1 < best_J:
        best_a, best_J = a1, J1
    # Bracket (a < b < c) with phi(b) below phi(a) and phi(c).
    if J1 < J0:
        a, Ja, b, Jb = 0.0, J0, a1, J1
        step = a1
        c, Jc = b, Jb
        while nev < max_evals:
            step *= 2.0  # each step of double the length of the previous one
            c = b + step
            Jc = _phi(d, u, c, direction, u_trial, x_work)
            nev += 1
            if Jc >= Jb:
                break
            a, Ja, b, Jb = b, Jb, c, Jc
        if Jc < Jb or nev >= max_evals:  # still decreasing when the budget ran out
            if Jb < best_J:
                best_a, best_J = b, Jb
            return best_a, best_J, nev
    else:
        # The line minimum lies before a1: shrink by quadratic interpolation of phi(0), phi'(0), phi(c).
        c, Jc = a1, J1
        found = False
        while nev < max_evals:
            if np.isfinite(Jc):
                trial = -dphi0 * c * c / (2.0 * (Jc - J0 - dphi0 * c))
                trial = min(max(trial, 0.1 * c), 0.5 * c)
            else:
                trial = 0.1 * c
            J_trial = _phi(d, u, trial, direction, u_trial, x_work)
            nev += 1
            if J_trial < J0:
                b, Jb = trial, J_trial
                found = True
                break
            c, Jc = trial, J_trial
            if c <= 1e-300:
                break
        if not found:
            return best_a, best_J, nev
        a, Ja = 0.0, J0
        if Jb < best_J:
            best_a, best_J = b, Jb
    # Quadratic interpolation on the bracket until the stop test holds.
    while nev < max_evals:
        num = (b - a) ** 2 * (Jb - Jc) - (b - c) ** 2 * (Jb - Ja)
        den = (b - a) * (Jb - Jc) - (b - c) * (Jb - Ja)
        t = b - 0.5 * num / den if den != 0.0 else -1.0
        width = c - a
        if not (a + 1e-9 * width < t < c - 1e-9 * width) or abs(t - b) < 1e-9 * width:
            # safeguard: a golden-section point in the larger part of the bracket
            t = b + 0.381966 * (c - b) if (c - b) > (b - a) else b - 0.381966 * (b - a)
        Jt = _phi(d, u, t, direction, u_trial, x_work)
        nev += 1
        improvement = Jb - Jt
        if Jt < Jb:
            if t < b:
                c, Jc = b, Jb
            else:
                a, Ja = b, Jb
            b, Jb = t, Jt
        elif t < b:
            a, Ja = t, Jt
        else:
            c, Jc = t, Jt
        if improvement <= ftol * (J0 - Jb) or width <= 1e-12 * b:
            break
    if Jb < best_J:
        best_a, best_J = b, Jb
    return best_a, best_J, nev


@njit(**_INLINE)
def _slope(g, u, direction, lower, upper):
    """Right derivative of alpha -> J(sat(u + alpha p)) at 0: components that sat blocks drop out."""
    K, m = g.shape
    s = 0.0
    for k in range(K):
        for i in range(m):
            pi = direction[k, i]
            if (u[k, i] >= upper[k, i] and pi > 0.0) or (u[k, i] <= lower[k, i] and pi < 0.0):
                continue
            s += g[k, i] * pi
    return s


@njit(**_JIT)
def iterate(d, u, method, eps, max_iter, restart_b, restart_every, ls_max_evals, ls_ftol,
            initial_step, deadline, history_J, history_pg, history_u):
    """Steps 2-6 of Sec. III-B from the admissible u (modified in place to the final iterate).

    Returns (exit code, iterations, cost evaluations, gradient evaluations, restarts, J, <gamma,gamma>,
    ||gamma||_inf). history_J / history_pg (length max_iter + 1) receive J and ||gamma||_inf per iterate,
    history_u (max_iter + 1, K, m) every iterate when it has that many rows (else it is left alone).
    """
    K, m = u.shape
    n = d.A.shape[0]
    x = np.empty((K + 1, n))
    lam = np.zeros((K + 1, n))
    g = np.empty((K, m))
    gamma = np.empty((K, m))
    gamma_prev = np.zeros((K, m))
    direction = np.zeros((K, m))
    u_trial = np.empty((K, m))
    x_work = np.empty((K + 1, n))
    check_time = np.isfinite(deadline)

    simulate(d, u, x)                                        # Step 2: states by (2) ...
    J = cost_and_gradient(d, u, x, g, lam)                   # ... costates (17)-(18), gradient (16)
    gg, ginf = project_gradient(g, u, d.lower, d.upper, gamma)  # Step 3: (19), <gamma,gamma> (20)
    nfev, njev, restarts = 1, 1, 0
    keep_u = history_u.shape[0] > max_iter
    history_J[0], history_pg[0] = J, ginf
    if keep_u:
        history_u[0, :, :] = u
    it = 0
    since_restart = 0
    gg_prev = 1.0
    alpha_prev = 0.0
    force_restart = True
    code = EXIT_MAX_ITER
    while True:
        if not np.isfinite(J) or not np.isfinite(gg):
            code = EXIT_NUMERICAL
            break
        if gg < eps:                                          # Step 6: <gamma, gamma> < eps
            code = EXIT_CONVERGED
            break
        if it >= max_iter:
            code = EXIT_MAX_ITER
            break
        if check_time and monotonic_seconds() >= deadline:
            code = EXIT_TIME_LIMIT
            break
        # Step 4: search direction
        restart = force_restart or method == STEEPEST_DESCENT or since_restart >= restart_every
        if not restart:
            if method == FLETCHER_REEVES:
                beta = gg / gg_prev                           # (24), Fletcher-Reeves
            else:
                beta = 0.0
                for k in range(K):
                    for i in range(m):
                        beta += gamma[k, i] * (gamma[k, i] - gamma_prev[k, i])
                beta /= gg_prev                               # Polak-Ribiere variant of (24)
            pg = 0.0
            pp = 0.0
            for k in range(K):
                for i in range(m):
                    direction[k, i] = -gamma[k, i] + beta * direction[k, i]  # (23)
                    pg += direction[k, i] * gamma[k, i]
                    pp += direction[k, i] * direction[k, i]
            if pg > -restart_b * np.sqrt(pp) * np.sqrt(gg):   # sufficient negativity fails
                restart = True
        slope = 0.0
        if not restart:
            slope = _slope(g, u, direction, d.lower, d.upper)
            restart = slope >= 0.0                            # sat blocks the descent part
        if restart:
            for k in range(K):
                for i in range(m):
                    direction[k, i] = -gamma[k, i]            # (22)
            since_restart = 0
            restarts += 1
            slope = _slope(g, u, direction, d.lower, d.upper)
        # Step 5: one-dimensional search on alpha -> J(sat(u + alpha p))
        pmax = 0.0
        for k in range(K):
            for i in range(m):
                pmax = max(pmax, abs(direction[k, i]))
        alpha0 = alpha_prev if alpha_prev > 0.0 else initial_step / pmax
        alpha, J_new, nev = line_search(d, u, J, direction, slope, alpha0, ls_max_evals, ls_ftol,
                                        u_trial, x_work)
        nfev += nev
        it += 1
        if not (J_new < J) or slope >= 0.0:
            if restart:                                       # no descent even along -gamma
                code = EXIT_LINE_SEARCH_FAILED
            else:
                force_restart = True
            history_J[it], history_pg[it] = J, ginf
            if keep_u:
                history_u[it, :, :] = u
            if restart:
                break
            continue
        force_restart = False
        alpha_prev = alpha
        saturate_step(u, alpha, direction, d.lower, d.upper, u_trial)
        u[:, :] = u_trial
        for k in range(K):
            for i in range(m):
                gamma_prev[k, i] = gamma[k, i]
        gg_prev = gg
        simulate(d, u, x)                                     # Step 2 for the new iterate
        J = cost_and_gradient(d, u, x, g, lam)
        gg, ginf = project_gradient(g, u, d.lower, d.upper, gamma)
        nfev += 1
        njev += 1
        since_restart += 1
        history_J[it], history_pg[it] = J, ginf
        if keep_u:
            history_u[it, :, :] = u
    return code, it, nfev, njev, restarts, J, gg, ginf
