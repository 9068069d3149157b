"""The iteration of Sec. III-B, compiled: Steps 2-6 with the conjugate-gradient directions of
Sec. III-C and the one-dimensional search of Sec. III-D (`line_search`); and the compiled entry
points the Python wrappers call.

Every iterate is sat(previous + alpha p), so it satisfies the bounds, and a step is taken only
when it lowers J: the cost never increases and the current iterate is always the best one
(the anytime property of Sec. III-E).
"""
from __future__ import annotations

import functools

import numpy as np
from numba import njit

from .clock import monotonic_seconds
from .kernels import desired_motion, evaluate, project_gradient, saturate_step
from .fast_search import fast_search
from .fast_search import ray_slope as _slope
from .jit_options import ENTRY, IR_INLINE, KERNEL
from .line_search import line_search
from .problem_data import borrow, unpack


# Direction rules and exit codes shared with the Python wrapper.
FLETCHER_REEVES, POLAK_RIBIERE, STEEPEST_DESCENT, SCALED, VARIABLE_METRIC = 0, 1, 2, 3, 4
EXIT_CONVERGED, EXIT_MAX_ITER, EXIT_TIME_LIMIT, EXIT_LINE_SEARCH_FAILED, EXIT_NUMERICAL = 0, 1, 2, 3, 4
# The first trial step of the fast search (`fast_search`).
GUESS_PREVIOUS, GUESS_CURVATURE, GUESS_FIRST_ORDER = 0, 1, 2


@njit(**KERNEL)
def _scaled_direction(u, u_prev, gamma, gamma_prev, direction):
    """The scaled version of (22)-(24) that Sec. III-C mentions (option ``direction="scaled"``):
    Shanno's scaled conjugate gradient, the memoryless BFGS direction p = -H gamma with
    H = (I - s y^T / s^T y) theta (I - y s^T / s^T y) + s s^T / s^T y, theta = s^T y / y^T y,
    s = u - u_prev the last step, y = gamma - gamma_prev (projected gradients (19)):

        p = -theta gamma + (gamma^T s / y^T y) y + (gamma^T y / y^T y - 2 gamma^T s / s^T y) s.

    Exact line searches make it a conjugate direction of (23) scaled by theta; the scaling
    adapts the step to the curvature, which (23) leaves to the line search. Returns False (a
    restart then) where s^T y <= 0: no curvature information. Not given the problem data: its
    struct costs ~1 us to pass to a function that is not inlined.
    """
    K, m = gamma.shape
    sy, yy, gs, gy = 0.0, 0.0, 0.0, 0.0
    for k in range(K):
        for i in range(m):
            s_ki = u[k, i] - u_prev[k, i]
            y_ki = gamma[k, i] - gamma_prev[k, i]
            sy += s_ki * y_ki
            yy += y_ki * y_ki
            gs += gamma[k, i] * s_ki
            gy += gamma[k, i] * y_ki
    if not (sy > 0.0 and yy > 0.0):
        return False
    theta = sy / yy
    cy, cs = gs / yy, gy / yy - 2.0 * gs / sy
    for k in range(K):
        for i in range(m):
            direction[k, i] = (-theta * gamma[k, i] + cy * (gamma[k, i] - gamma_prev[k, i])
                               + cs * (u[k, i] - u_prev[k, i]))
    return True


# The two-loop recursion may reassociate its sums (vectorised dot products): it shapes a direction,
# which the tests of Step 4 and the line search then check; J and the gradient stay exact.
_VECTOR_KERNEL = dict(KERNEL, fastmath=True)


@njit(**_VECTOR_KERNEL)
def _variable_metric_direction(lower, upper, flat, memory):
    """The variable-metric direction that Sec. III-C lists beside conjugate gradients (option
    ``direction="variable_metric"``): limited-memory BFGS, p = -H gamma by the two-loop recursion
    (Nocedal & Wright, Alg. 7.4) over the last pairs s = u - u_prev, y = gamma - gamma_prev
    (projected gradients (19), as `_scaled_direction`), H_0 = (s^T y / y^T y) I from the newest
    pair; the scaled direction is the case of one pair. p is then set to 0 on the controls held
    at a bound (gamma_i = 0 there by (19)), which keeps the metric to the free controls and sat
    (21) from clipping the step.

    lower, upper: the box (3); not the problem data itself, whose 31-field struct costs ~1 us to
    pass to a function numba does not inline. flat = (u, u_prev, gamma, gamma_prev, direction)
    as 1-D views of length K·m (`flat_views`: made once per solve, not reshaped at every call).
    memory = (S, Y, rho, coef, state): S, Y (M, K·m)
    the pairs in a ring, rho (M) 1/(s^T y),
    coef (M) work, state (2,) int [pairs held, next slot]; a restart empties it
    (`clear_memory`). The pair of the last step is stored first, over the oldest once M are
    held, unless s^T y <= 0 (no curvature along the step: the pairs held stay as they are).
    Returns False (a restart then) when no pair is held.
    """
    S, Y, rho, coef, state = memory
    M, n = S.shape
    uf, upf, gf, gpf, q = flat
    sy, ss, yy = 0.0, 0.0, 0.0
    for j in range(n):
        s_j, y_j = uf[j] - upf[j], gf[j] - gpf[j]
        sy += s_j * y_j
        ss += s_j * s_j
        yy += y_j * y_j
    if sy > 1e-12 * np.sqrt(ss * yy):                         # curvature along the step: keep it
        slot = state[1]                                       # the oldest pair's, once the ring is full
        for j in range(n):
            S[slot, j] = uf[j] - upf[j]
            Y[slot, j] = gf[j] - gpf[j]
        rho[slot] = 1.0 / sy
        state[1] = (slot + 1) % M
        state[0] = min(state[0] + 1, M)
    held = state[0]
    if held == 0:
        return False
    # Each pass over q applies one pair and takes the dot product the next pair needs, indexing
    # the ring directly: row views of S and Y (each a reference-counted array) cost more than the
    # arithmetic at these sizes.
    newest = (state[1] - 1) % M
    dot_next = 0.0
    for j in range(n):
        q[j] = gf[j]                                          # q := gamma
        dot_next += S[newest, j] * gf[j]
    for i in range(held):                                     # newest to oldest
        slot = (newest - i) % M
        a = rho[slot] * dot_next
        coef[slot] = a
        following = (slot - 1) % M
        dot_next = 0.0
        for j in range(n):
            q[j] -= a * Y[slot, j]
            dot_next += S[following, j] * q[j]
    yy = 0.0
    for j in range(n):
        yy += Y[newest, j] * Y[newest, j]
    h0 = 1.0 / (rho[newest] * yy)                             # H_0: s^T y / y^T y, newest pair
    oldest = (newest - held + 1) % M
    dot_next = 0.0
    for j in range(n):
        q[j] *= h0
        dot_next += Y[oldest, j] * q[j]
    for i in range(held - 1, -1, -1):                         # oldest to newest
        slot = (newest - i) % M
        c = coef[slot] - rho[slot] * dot_next
        following = (slot + 1) % M
        dot_next = 0.0
        for j in range(n):
            q[j] += c * S[slot, j]
            dot_next += Y[following, j] * q[j]
    m = lower.shape[0]
    for k in range(n // m):
        for i in range(m):
            j = k * m + i
            if gf[j] == 0.0 and (uf[j] >= upper[i] or uf[j] <= lower[i]):
                q[j] = 0.0                                    # held at its bound
            else:
                q[j] = -q[j]
    return True


@njit(**IR_INLINE)
def flat_views(u, u_prev, gamma, gamma_prev, direction):
    """The arrays of `_variable_metric_direction`'s `flat`, as 1-D borrowed views."""
    n = u.size
    return (borrow(u, 0, (n,)), borrow(u_prev, 0, (n,)), borrow(gamma, 0, (n,)), borrow(gamma_prev, 0, (n,)),
            borrow(direction, 0, (n,)))


@functools.cache   # every solve asks; the arithmetic in Python costs ~3,000 instructions, the lookup ~500
def workspace_size(K: int, m: int, n: int, pairs: int) -> int:
    """float64 count of the work buffer both iterations carve their arrays from (`_workspace`):
    lam and the trial states (K+1, n) each, seven (K, m) arrays, and the variable-metric memory
    (two (M, K·m), two (M))."""
    M = max(pairs, 1)
    return 2 * (K + 1) * n + 7 * K * m + 2 * M * K * m + 2 * M


@njit(**IR_INLINE)
def _take(work, o, rows, cols):
    """(work[o:o + rows·cols] as a borrowed (rows, cols) array, the offset after it)."""
    return borrow(work, o, (rows, cols)), o + rows * cols


@njit(**IR_INLINE)
def _zero(a):
    for j in range(a.size):
        a.flat[j] = 0.0


@njit(**IR_INLINE)
def _workspace(work, K, m, n, pairs):
    """The work arrays of an iteration, borrowed views of `work` (float64, `workspace_size` long),
    which the Python caller holds for the call: a borrowed array passed to the compiled functions
    costs no locked reference-count instructions (measured: ~6 % of a Table I solve's time). The
    previous step, direction and variable-metric memory are zeroed (read before written), the
    rest is written before it is read.

    Returns (lam, x_t, g, gamma, gamma_prev, u_prev, direction, u_t, g_t, memory): lam, x_t
    (K+1, n), the others (K, m), x_t, u_t and g_t the trial point's states, controls and gradient;
    memory that of `_variable_metric_direction`, empty, room for max(pairs, 1) pairs.
    """
    M = max(pairs, 1)
    lam, o = _take(work, 0, K + 1, n)
    x_t, o = _take(work, o, K + 1, n)
    g, o = _take(work, o, K, m)
    gamma, o = _take(work, o, K, m)
    gamma_prev, o = _take(work, o, K, m)
    u_prev, o = _take(work, o, K, m)
    direction, o = _take(work, o, K, m)
    u_t, o = _take(work, o, K, m)
    g_t, o = _take(work, o, K, m)
    S, o = _take(work, o, M, K * m)
    Y, o = _take(work, o, M, K * m)
    rho, o = _take(work, o, 1, M)
    coef, o = _take(work, o, 1, M)
    if o > work.shape[0]:
        raise ValueError("the work buffer is shorter than workspace_size")
    for a in (gamma_prev, u_prev, direction, S, Y, rho, coef):
        _zero(a)
    return lam, x_t, g, gamma, gamma_prev, u_prev, direction, u_t, g_t, (S, Y, rho[0], coef[0],
                                                                       np.zeros(2, dtype=np.int64))


@njit(**KERNEL)
def clear_memory(memory):
    """Empty the variable-metric memory (a restart)."""
    memory[4][0] = 0
    memory[4][1] = 0


@njit(**IR_INLINE)
def _search_direction(d, g, u, u_prev, gamma, gamma_prev, direction, gg, gg_prev, method, restart_b, force,
                      memory, flat):
    """Step 4: direction (K, m) := the conjugate direction (23)-(24) from the previous one, or
    -gamma (22) on a restart (forced, steepest descent, the sufficient-negativity test
    <p, gamma> <= -B ||p|| ||gamma|| failing, or sat blocking the descent part). SCALED: the
    scaled version of (22)-(24) (`_scaled_direction`) in place of (23)-(24); VARIABLE_METRIC:
    the limited-memory BFGS direction (`_variable_metric_direction`, its memory emptied by a
    restart) with the same tests.

    Returns (slope, restarted): slope the right derivative of alpha -> J(sat(u + alpha p)) at 0.
    """
    K, m = d.K, len(d.controls)
    restart = force or method == STEEPEST_DESCENT
    if not restart and method == SCALED:
        restart = not _scaled_direction(u, u_prev, gamma, gamma_prev, direction)
    elif not restart and method == VARIABLE_METRIC:
        restart = not _variable_metric_direction(d.lower, d.upper, flat, memory)
    elif not restart:
        if method == FLETCHER_REEVES:
            beta = gg / gg_prev                               # (24), Fletcher-Reeves
        else:
            beta = 0.0
            for k in range(K):
                for i in range(m):
                    beta += gamma[k, i] * (gamma[k, i] - gamma_prev[k, i])
            beta /= gg_prev                                   # Polak-Ribiere variant of (24)
        for k in range(K):
            for i in range(m):
                direction[k, i] = -gamma[k, i] + beta * direction[k, i]  # (23)
    if not restart:
        pg = 0.0
        pp = 0.0
        for k in range(K):
            for i in range(m):
                pg += direction[k, i] * gamma[k, i]
                pp += direction[k, i] * direction[k, i]
        if not (pg <= -restart_b * np.sqrt(pp) * np.sqrt(gg)):  # sufficient negativity fails (or NaN)
            restart = True
    slope = 0.0
    if not restart:
        slope = _slope(d, g, u, direction)
        restart = not (slope < 0.0)                           # sat blocks the descent part (or NaN)
    if restart:
        clear_memory(memory)
        for k in range(K):
            for i in range(m):
                direction[k, i] = -gamma[k, i]                # (22)
        slope = _slope(d, g, u, direction)
    return slope, restart


# Symmetry probe (issue 15, item 4): the step along the exactly-zero gradient components, as a
# fraction of each control's box width.
_PROBE_STEP = 1e-3


@njit(**KERNEL)
def _symmetry_probe(d, u, g, J, u_t, x_t, g_t, lam):
    """At a point that passed the stop test: is it a saddle held by symmetry?

    A start on a symmetry axis of the problem (an obstacle dead ahead of the desired motion)
    has gradient components that are exactly zero, not small, on the controls that would break
    the symmetry; the stop test then holds at a saddle. The probe moves exactly those
    components (free, or at a bound and moved into the box) by +h and by -h together,
    h = _PROBE_STEP times the box width, and evaluates J at sat(u ± h e) (21). A decrease shows
    negative curvature along e (the first-order change is exactly zero there). It runs only when
    some stage has both exactly-zero and non-zero components (the symmetric signature: the axial
    component works, the lateral one is held at zero); stages where every component is exactly
    zero (the desired motion, beyond every obstacle's reach) are the ordinary case and cost nothing.
    It runs too when every component of every stage is exactly zero but J is not: the desired
    motion costs nothing beyond the obstacles' reach, so J > 0 there means a term that holds u
    by symmetry alone (audit 12: a path crossing a thin ellipse exactly on its axis, a local
    maximum inside it, every other term underflowing to zero, was reported converged).

    Returns (sign, evaluations): sign +1 or -1 of the probe that lowered J most (u_t then holds
    it), 0 when neither lowered J or no component is exactly zero (no evaluation then).
    """
    K, m = d.K, len(d.controls)
    lower, upper = d.lower, d.upper
    mixed = False                      # a stage with both exactly-zero and non-zero components
    all_zero = True                    # every component exactly zero
    for k in range(K):
        zeros = 0
        for i in range(m):
            if g[k, i] == 0.0:
                zeros += 1
        if 0 < zeros < m:
            mixed = True
        if zeros < m:
            all_zero = False
    if not (mixed or (all_zero and J != 0.0)):
        return 0.0, 0
    best_J, best_sign = J, 0.0
    for sign in (1.0, -1.0):
        for k in range(K):
            for i in range(m):
                v = u[k, i]
                if g[k, i] == 0.0:
                    width = upper[i] - lower[i]
                    v += sign * _PROBE_STEP * (width if np.isfinite(width) else 1.0)
                u_t[k, i] = min(max(v, lower[i]), upper[i])
        Jt = evaluate(d, u_t, x_t, g_t, lam, True)  # J at the probe (g_t, lam: work arrays)
        if Jt < best_J:
            best_J, best_sign = Jt, sign
    if best_sign == 0.0:   # no descent along e: along the most negative curvature of the zero block?
        found, nev = _curvature_probe(d, u, g, J, u_t, x_t, g_t, lam)
        return (1.0 if found else 0.0), 2 + nev
    if best_sign == -1.0:
        return best_sign, 2
    if best_sign == 1.0:                                      # u_t holds the -h probe: redo +h
        for k in range(K):
            for i in range(m):
                v = u[k, i]
                if g[k, i] == 0.0:
                    width = upper[i] - lower[i]
                    v += _PROBE_STEP * (width if np.isfinite(width) else 1.0)
                u_t[k, i] = min(max(v, lower[i]), upper[i])
    return best_sign, 2


# The curvature probe's Lanczos steps (each one gradient evaluation) and the finite-difference step
# of its Hessian-vector products (as a fraction of the box width; the FD error stays ~1e-6 relative).
_LANCZOS_STEPS = 8
_FD_STEP = 1e-6


@njit(**KERNEL)
def lowest_eigenpair(alpha, beta, used):
    """The smallest eigenvalue of the symmetric tridiagonal Lanczos matrix T (diagonal
    alpha[:used], off-diagonal beta[:used - 1]), a unit eigenvector of it, and a scale:
    max(1, the Gershgorin bound of |eigenvalue|). Written here, not np.linalg.eigh: numba's eigh calls
    LAPACK through scipy.linalg, imported at the compiled code's first call (0.13-0.2 s charged
    to a first timed solve; the full suite's timing failed on it). Sturm-sequence bisection for
    the eigenvalue (the negative pivots of T - sI count the eigenvalues below s), inverse
    iteration with partial pivoting for the vector (used <= _LANCZOS_STEPS: dense is cheap)."""
    lo, hi = np.inf, -np.inf            # Gershgorin bounds of the spectrum
    for r in range(used):
        radius = (abs(beta[r - 1]) if r > 0 else 0.0) + (abs(beta[r]) if r + 1 < used else 0.0)
        lo = min(lo, alpha[r] - radius)
        hi = max(hi, alpha[r] + radius)
    scale = max(1.0, abs(lo), abs(hi))
    if used == 1:
        return alpha[0], np.ones(1), scale
    tiny = 1e-300
    for _ in range(200):                # bisection: the interval halves until it cannot
        mid = 0.5 * (lo + hi)
        if mid <= lo or mid >= hi:
            break
        below, q = 0, 1.0
        for r in range(used):
            q = alpha[r] - mid - ((beta[r - 1] * beta[r - 1]) / q if r > 0 else 0.0)
            if q == 0.0:
                q = -tiny
            if q < 0.0:
                below += 1
        if below >= 1:
            hi = mid
        else:
            lo = mid
    lowest = 0.5 * (lo + hi)
    shift = lowest - 1e-10 * scale      # just below: T - shift I is regular, its inverse ~ the vector
    vector = np.zeros(used)             # a start with no symmetry (the uniform one can be exactly
    for r in range(used):               # another eigenvector: T's q_0 is the uniform direction)
        vector[r] = 0.5 + (0.6180339887498949 * (r + 1)) % 1.0
    A = np.zeros((used, used))
    y = np.zeros(used)
    for _ in range(4):
        A[:, :] = 0.0
        for r in range(used):
            A[r, r] = alpha[r] - shift
            if r + 1 < used:
                A[r, r + 1] = A[r + 1, r] = beta[r]
            y[r] = vector[r]
        for c in range(used):           # Gaussian elimination with partial pivoting
            pivot = c
            for r in range(c + 1, used):
                if abs(A[r, c]) > abs(A[pivot, c]):
                    pivot = r
            if pivot != c:
                for k in range(used):
                    A[c, k], A[pivot, k] = A[pivot, k], A[c, k]
                y[c], y[pivot] = y[pivot], y[c]
            if abs(A[c, c]) < 1e-300:
                A[c, c] = 1e-300 * scale
            for r in range(c + 1, used):
                f = A[r, c] / A[c, c]
                for k in range(c, used):
                    A[r, k] -= f * A[c, k]
                y[r] -= f * y[c]
        for r in range(used - 1, -1, -1):
            total = y[r]
            for k in range(r + 1, used):
                total -= A[r, k] * vector[k]
            vector[r] = total / A[r, r]
        norm = 0.0
        for r in range(used):
            norm += vector[r] * vector[r]
        norm = np.sqrt(norm)
        if not np.isfinite(norm) or norm == 0.0:
            break
        for r in range(used):
            vector[r] /= norm
    return lowest, vector, scale


@njit(**KERNEL)
def _curvature_probe(d, u, g, J, u_t, x_t, g_t, lam):
    """The uniform probe of `_symmetry_probe` found no descent: the saddle's negative curvature
    may lie along a direction that is not uniform over the stages (audit 13: Mission 2, or a
    corridor, with a disc on the axis; moving every lateral control alike raises the tracking
    and wall terms more than the obstacle term falls). Lanczos (at most _LANCZOS_STEPS steps,
    fully reorthogonalised) on the Hessian of J restricted to the exactly-zero components inside
    the box, its products by forward differences of the gradient (16); if the smallest Ritz
    value is negative, J is evaluated at sat(u ± h z), z the Ritz vector scaled to
    max|z_i| = the box width, h = _PROBE_STEP (the first-order change is zero there).

    Returns (found, evaluations): found when a probe lowered J (u_t then holds it)."""
    K, m = d.K, len(d.controls)
    lower, upper = d.lower, d.upper
    n = K * m
    inside = np.zeros(n)                # 1 on the exactly-zero components strictly inside the box
    width = np.ones(n)
    count = 0
    for k in range(K):
        for i in range(m):
            w = upper[i] - lower[i]
            width[k * m + i] = w if np.isfinite(w) else 1.0
            if g[k, i] == 0.0 and lower[i] < u[k, i] < upper[i]:
                inside[k * m + i] = 1.0
                count += 1
    if count < 1:
        return False, 0
    steps = min(_LANCZOS_STEPS, count)
    Q = np.zeros((steps + 1, n))
    alpha, beta = np.zeros(steps), np.zeros(steps)
    for j in range(n):                  # the uniform direction on the block starts the Krylov space
        Q[0, j] = inside[j] / np.sqrt(count)
    nev, used = 0, 0
    for s in range(steps):
        for k in range(K):              # H q by forward differences: (g(u + e q) - g(u)) / e
            for i in range(m):
                j = k * m + i
                u_t[k, i] = u[k, i] + _FD_STEP * width[j] * Q[s, j]
        evaluate(d, u_t, x_t, g_t, lam, True)
        nev += 1
        w = np.zeros(n)
        for k in range(K):
            for i in range(m):
                j = k * m + i
                if inside[j] != 0.0:
                    w[j] = (g_t[k, i] - g[k, i]) / (_FD_STEP * width[j])
        a = 0.0
        for j in range(n):
            a += Q[s, j] * w[j]
        alpha[s] = a
        used = s + 1
        for r in range(s + 1):          # full reorthogonalisation against the block's basis so far
            c = 0.0
            for j in range(n):
                c += Q[r, j] * w[j]
            for j in range(n):
                w[j] -= c * Q[r, j]
        b = 0.0
        for j in range(n):
            b += w[j] * w[j]
        b = np.sqrt(b)
        if s + 1 < steps:
            beta[s] = b
            if b <= 1e-9 * max(1.0, abs(a)):   # an invariant subspace: the Ritz values are exact
                break
            for j in range(n):
                Q[s + 1, j] = w[j] / b
    lowest, vector, scale = lowest_eigenpair(alpha, beta, used)
    if lowest >= -1e-6 * scale:         # no negative curvature on the block: a minimum there
        return False, nev
    z = np.zeros(n)
    zmax = 0.0
    for j in range(n):
        for r in range(used):
            z[j] += Q[r, j] * vector[r]
        zmax = max(zmax, abs(z[j]))
    if zmax == 0.0:
        return False, nev
    best_J, best_sign = J, 0.0
    for sign in (1.0, -1.0):
        for k in range(K):
            for i in range(m):
                j = k * m + i
                v = u[k, i] + sign * _PROBE_STEP * width[j] * z[j] / zmax
                u_t[k, i] = min(max(v, lower[i]), upper[i])
        Jt = evaluate(d, u_t, x_t, g_t, lam, True)
        nev += 1
        if Jt < best_J:
            best_J, best_sign = Jt, sign
    if best_sign == 0.0:
        return False, nev
    if best_sign == 1.0:                # u_t holds the - probe: the + one again
        for k in range(K):
            for i in range(m):
                j = k * m + i
                v = u[k, i] + _PROBE_STEP * width[j] * z[j] / zmax
                u_t[k, i] = min(max(v, lower[i]), upper[i])
    return True, nev


# `_at_stationary_point`'s code when it left a saddle: iterate on.
_GO_ON = -1


@njit(**IR_INLINE)
def _at_stationary_point(d, u, x, g, lam, gamma, J, gg, ginf, probes, it, max_iter, u_t, x_t, g_t):
    """Step 6 held (<gamma, gamma> < eps) at u. Converged, unless the first such point of the
    solve is a saddle held by symmetry (`_symmetry_probe`): then u moves to the probe's point,
    with x, J, g and gamma there (one more evaluation), or, with no iteration left, the exit is
    max_iter. Shared by both iterations.

    Returns (code, J, gg, ginf, probes, evaluations): an exit code, or _GO_ON after leaving a
    saddle; the evaluations include the one at the probe's point (which brings a gradient)."""
    K, m = d.K, len(d.controls)
    sign, nev = 0.0, 0
    if probes == 0:
        sign, nev = _symmetry_probe(d, u, g, J, u_t, x_t, g_t, lam)
        if nev > 0:
            probes += 1
    if sign == 0.0:
        return EXIT_CONVERGED, J, gg, ginf, probes, nev
    if it >= max_iter:                                        # a saddle, and no iteration left
        return EXIT_MAX_ITER, J, gg, ginf, probes, nev
    for k in range(K):                                        # leave the saddle: the probe's point
        for i in range(m):
            u[k, i] = u_t[k, i]
    J = evaluate(d, u, x, g, lam, True)
    gg, ginf = project_gradient(d, g, u, gamma)
    return _GO_ON, J, gg, ginf, probes, nev + 1


@njit(**IR_INLINE)
def _record(d, it, J, ginf, u, history_J, history_pg, history_u):
    """History of iterate `it`, into the arrays that have a row for it (the others are empty)."""
    if history_J.shape[0] > it:
        history_J[it], history_pg[it] = J, ginf
    if history_u.shape[0] > it:
        m = len(d.controls)
        for k in range(d.K):
            for i in range(m):
                history_u[it, k, i] = u[k, i]


@njit(**KERNEL)
def iterate(d, u, x, work, method, eps, max_iter, restart_b, restart_every, memory_pairs, ls_max_evals, ls_ftol,
            initial_step, deadline, history_J, history_pg, history_u):
    """Steps 2-6 of Sec. III-B from the admissible u (modified in place to the final iterate;
    x (K+1, n) receives its states), the work arrays carved from `work` (`_workspace`).

    Returns (exit code, iterations, cost evaluations, gradient evaluations, restarts, J, <gamma,gamma>,
    ||gamma||_inf, symmetry probes). When the stop test holds with gradient components exactly zero,
    `_symmetry_probe` runs once: if it finds a descent the iteration continues from its point (a
    saddle is never reported converged; with no iteration left the status is max_iter). history_J / history_pg receive J and ||gamma||_inf of every iterate and
    history_u (·, K, m) every iterate, as far as their length allows (pass empty arrays for none).
    """
    K = d.K
    n, m = len(d.states), len(d.controls)
    u, x = borrow(u, 0, (K, m)), borrow(x, 0, (K + 1, n))
    lam, x_work, g, gamma, gamma_prev, u_prev, direction, u_trial, g_work, memory = _workspace(
        work, K, m, n, memory_pairs)
    flat = flat_views(u, u_prev, gamma, gamma_prev, direction)
    check_time = np.isfinite(deadline)

    J = evaluate(d, u, x, g, lam, True)   # Step 2: x by (2), costates (17)-(18), gradient (16)
    gg, ginf = project_gradient(d, g, u, gamma)              # Step 3: (19), <gamma,gamma> (20)
    nfev, njev, restarts = 1, 1, 0
    _record(d, 0, J, ginf, u, history_J, history_pg, history_u)
    it = 0
    since_restart = 0
    gg_prev = 1.0
    alpha_prev = 0.0
    force_restart = True
    probes = 0
    code = EXIT_MAX_ITER
    while True:
        if not np.isfinite(J) or not np.isfinite(gg):
            code = EXIT_NUMERICAL
            break
        if gg < eps:                                          # Step 6: <gamma, gamma> < eps
            code, J, gg, ginf, probes, nev = _at_stationary_point(d, u, x, g, lam, gamma, J, gg, ginf, probes, it,
                                                                  max_iter, u_trial, x_work, g_work)
            nfev += nev
            if code != _GO_ON:
                break
            njev += 1                                         # the gradient at the probe's point
            force_restart = True
            continue
        if it >= max_iter:
            code = EXIT_MAX_ITER
            break
        if check_time and monotonic_seconds() >= deadline:
            code = EXIT_TIME_LIMIT
            break
        # Step 4: search direction
        slope, restart = _search_direction(d, g, u, u_prev, gamma, gamma_prev, direction, gg, gg_prev, method,
                                           restart_b, force_restart or since_restart >= restart_every, memory,
                                           flat)
        if restart:
            since_restart = 0
            restarts += 1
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
            _record(d, it, J, ginf, u, history_J, history_pg, history_u)
            if restart:
                break
            continue
        force_restart = False
        alpha_prev = alpha
        for k in range(K):
            for i in range(m):
                gamma_prev[k, i] = gamma[k, i]
                u_prev[k, i] = u[k, i]
        saturate_step(d, u, alpha, direction, u)              # u := sat(u + alpha p) (21)
        gg_prev = gg
        J = evaluate(d, u, x, g, lam, True)   # Step 2: x by (2), costates (17)-(18), gradient (16)
        gg, ginf = project_gradient(d, g, u, gamma)
        nfev += 1
        njev += 1
        since_restart += 1
        _record(d, it, J, ginf, u, history_J, history_pg, history_u)
    return code, it, nfev, njev, restarts, J, gg, ginf, probes


@njit(**KERNEL)
def iterate_fast(d, u, x, work, method, eps, max_iter, restart_b, restart_every, memory_pairs, ls_max_evals, c1,
                 eta, guess, cubic, initial_step, deadline, history_J, history_pg, history_u):
    """Steps 2-6 of Sec. III-B as `iterate`, with the fast search of `fast_search` in Step 5: its
    accepted trial brings the new iterate's states, J and gradient (16)-(18), so Step 2 of the
    next iteration costs nothing more.

    The first trial of each search (`guess`): GUESS_PREVIOUS the previous step; GUESS_CURVATURE
    the minimiser -phi'(0) / phi'' of the parabola with the curvature per ||p||^2 fitted in the
    previous search, phi'' = c ||p||^2 (a quadratic estimate of the Sec. III-D kind without an
    evaluation); GUESS_FIRST_ORDER the previous step times phi'_prev(0) / phi'(0). The first
    search, or when no estimate exists: initial_step / max|p|.

    The work arrays are carved from `work` (`_workspace`), u and x borrowed as they are there.

    Returns as `iterate`.
    """
    K = d.K
    n, m = len(d.states), len(d.controls)
    u, x = borrow(u, 0, (K, m)), borrow(x, 0, (K + 1, n))
    lam, x_t, g, gamma, gamma_prev, u_prev, direction, u_t, g_t, memory = _workspace(work, K, m, n, memory_pairs)
    flat = flat_views(u, u_prev, gamma, gamma_prev, direction)
    check_time = np.isfinite(deadline)

    J = evaluate(d, u, x, g, lam, True)   # Step 2: x by (2), costates (17)-(18), gradient (16)
    gg, ginf = project_gradient(d, g, u, gamma)              # Step 3: (19), <gamma,gamma> (20)
    nfev, njev, restarts = 1, 1, 0
    _record(d, 0, J, ginf, u, history_J, history_pg, history_u)
    it = 0
    since_restart = 0
    gg_prev = 1.0
    alpha_prev, slope_prev, curvature_per_pp = 0.0, 0.0, 0.0
    force_restart = True
    probes = 0
    code = EXIT_MAX_ITER
    while True:
        if not np.isfinite(J) or not np.isfinite(gg):
            code = EXIT_NUMERICAL
            break
        if gg < eps:                                          # Step 6: <gamma, gamma> < eps
            code, J, gg, ginf, probes, nev = _at_stationary_point(d, u, x, g, lam, gamma, J, gg, ginf, probes, it,
                                                                  max_iter, u_t, x_t, g_t)
            nfev += nev
            if code != _GO_ON:
                break
            njev += 1                                         # the gradient at the probe's point
            force_restart = True
            continue
        if it >= max_iter:
            code = EXIT_MAX_ITER
            break
        if check_time and monotonic_seconds() >= deadline:
            code = EXIT_TIME_LIMIT
            break
        # Step 4: search direction
        slope, restart = _search_direction(d, g, u, u_prev, gamma, gamma_prev, direction, gg, gg_prev, method,
                                           restart_b, force_restart or since_restart >= restart_every, memory,
                                           flat)
        if restart:
            since_restart = 0
            restarts += 1
        # Step 5: the fast search on alpha -> J(sat(u + alpha p)), from a first estimate
        pmax = 0.0
        pp = 0.0
        for k in range(K):
            for i in range(m):
                pmax = max(pmax, abs(direction[k, i]))
                pp += direction[k, i] * direction[k, i]
        t = 0.0
        if (method == SCALED or method == VARIABLE_METRIC) and not restart:
            t = 1.0                                           # the quasi-Newton step of these directions
        elif guess == GUESS_CURVATURE and curvature_per_pp > 0.0:
            t = -slope / (curvature_per_pp * pp)
        elif guess == GUESS_FIRST_ORDER and alpha_prev > 0.0:
            t = alpha_prev * slope_prev / slope
        if not (t > 0.0 and np.isfinite(t)):
            t = alpha_prev if alpha_prev > 0.0 else initial_step / pmax
        alpha, J_new, nev, curvature, accepted = fast_search(d, u, J, direction, slope, t, ls_max_evals,
                                                             c1, eta, cubic, u_t, x_t, g_t, lam)
        nfev += nev
        njev += nev
        it += 1
        # an accepted trial may leave J as it was, to its rounding (approximate Wolfe, fast_search)
        if not (accepted or J_new < J) or slope >= 0.0:
            if restart:                                       # no descent even along -gamma
                code = EXIT_LINE_SEARCH_FAILED
            else:
                force_restart = True
            _record(d, it, J, ginf, u, history_J, history_pg, history_u)
            if restart:
                break
            continue
        force_restart = False
        alpha_prev, slope_prev = alpha, slope
        if curvature > 0.0:
            curvature_per_pp = curvature / pp
        for k in range(K):
            for i in range(m):
                gamma_prev[k, i] = gamma[k, i]
                u_prev[k, i] = u[k, i]
        gg_prev = gg
        if accepted:                                          # the trial is the new iterate (21)
            for k in range(K):
                for i in range(m):
                    u[k, i] = u_t[k, i]
                    g[k, i] = g_t[k, i]
            for k in range(K + 1):
                for i in range(n):
                    x[k, i] = x_t[k, i]
            J = J_new
        else:                                                 # the best trial, evaluated again
            saturate_step(d, u, alpha, direction, u)          # u := sat(u + alpha p) (21)
            J = evaluate(d, u, x, g, lam, True)
            nfev += 1
            njev += 1
        gg, ginf = project_gradient(d, g, u, gamma)
        since_restart += 1
        _record(d, it, J, ginf, u, history_J, history_pg, history_u)
    return code, it, nfev, njev, restarts, J, gg, ginf, probes


# Two entry points, one per line search, chosen in Python: a solve compiles only the search it
# uses (one entry holding both compiled both, twice the cold start for nothing at run time).
@njit(**ENTRY)
def solve_fast_packed(tag, packed, u, x, work, cold_start, method, eps, max_iter, restart_b, restart_every,
                      memory_pairs, ls_max_evals, ls_c1, ls_eta, ls_guess, ls_cubic, initial_step, deadline,
                      history_J, history_pg, history_u):
    """The compiled entry of `paper_solver.solve` with the fast search: Step 1 (the desired
    motion into u) when cold_start, else u is the admissible warm start; then `iterate_fast`
    (work: its buffer, `workspace_size` long)."""
    d = unpack(tag, packed)
    if cold_start:
        desired_motion(d, u)                                  # Step 1 (Sec. III-B)
    return iterate_fast(d, u, x, work, method, eps, max_iter, restart_b, restart_every, memory_pairs,
                        ls_max_evals, ls_c1, ls_eta, ls_guess, ls_cubic, initial_step, deadline, history_J,
                        history_pg, history_u)


@njit(**ENTRY)
def solve_faithful_packed(tag, packed, u, x, work, cold_start, method, eps, max_iter, restart_b, restart_every,
                          memory_pairs, ls_max_evals, ls_ftol, initial_step, deadline, history_J, history_pg,
                          history_u):
    """As `solve_fast_packed` with the faithful search of Sec. III-D: `iterate`."""
    d = unpack(tag, packed)
    if cold_start:
        desired_motion(d, u)                                  # Step 1 (Sec. III-B)
    return iterate(d, u, x, work, method, eps, max_iter, restart_b, restart_every, memory_pairs, ls_max_evals,
                   ls_ftol, initial_step, deadline, history_J, history_pg, history_u)


@njit(**ENTRY)
def gradient_packed(tag, packed, u, x, lam, g, gamma):
    """The compiled entry of `paper_solver.gradient`: x by (2), J, g by (16)-(18), gamma by (19)."""
    d = unpack(tag, packed)
    J = evaluate(d, u, x, g, lam, True)
    project_gradient(d, g, u, gamma)
    return J
