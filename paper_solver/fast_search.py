"""The fast one-dimensional search (`PaperSolverOptions(line_search="fast")`), compiled: the
Sec. III-D search with fewer evaluations per iteration (issue 15, item 2).

On phi(alpha) = J(sat(u + alpha p)), like the faithful search (`line_search`): a first estimate,
steps that grow while phi still decreases, quadratic interpolation once the line minimum is
exceeded. What differs, each lever an option measured in `benchmarks/bench_line_search.py`:

* every trial point is one fused evaluation of J and its gradient (16)-(18) (simulation,
  costates, gradient in one pass): the gradient an accepted step needs is already there, and
  nothing is recomputed (no second simulation, no second J) between the search and Step 2 of
  the next iteration;
* the first trial is the quadratic estimate of the step from the slope phi'(0) and the
  curvature of phi remembered from the previous search (`guess`), and it is accepted as soon as
  it decreases enough: the sufficient-decrease (Armijo) test phi(t) <= phi(0) + c1 t phi'(0)
  and, with the slope phi'(t) that the fused evaluation gives for free, |phi'(t)| <= eta |phi'(0)|
  (eta = inf: sufficient decrease alone);
* when the test fails, the next trial is the minimiser of the parabola through phi(lo),
  phi'(lo), phi(t) (lo the last point known to lie before the line minimum, initially 0), i.e.
  the quadratic interpolation of Sec. III-D, safeguarded into the bracket; while phi still
  decreases with a steep slope the step at least doubles (the doubling of Sec. III-D);
* where J decreases by less than its rounding can hide (`_NOISE`, relative), the sufficient
  decrease is not asked for, the slope alone decides (|phi'(t)| <= eta |phi'(0)|), J still not
  rising: the approximate Wolfe conditions of Hager and Zhang (2005), without their tolerance
  for a rise. Near a minimum of a large J (137 on a perturbed copy of 3d-215) the decreases
  left were a few ulps, the Armijo test failed on rounding, and the solve ended
  `line_search_failed` at ||gamma||_inf 5e-6, short of the stop test;
* a trial that leaves J unchanged to its rounding while phi'(t) < 0 is too short to resolve,
  not past the line minimum: the step grows a hundredfold (before any bracket). Without it, a
  first estimate from a curvature fitted on a tiny step (1e-15, say) only shrank, and the search
  failed along a descent direction (a perturbed copy of nl-bicycle-011, seed 4579844762937604264).

The deviations from the paper: the line search reads the gradient at its trial points (the
paper's search uses values only), and it stops at the first point that decreases enough instead
of interpolating until the interpolation gains nothing. The faithful search stays available as
``line_search="faithful"``.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .jit_options import IR_INLINE, KERNEL
from .kernels import fused_evaluation, saturate_step


# A trial whose J differs from the last point's by at most this, relative, is flat to J's rounding.
_FLAT = 1e-15
# A change of J by at most this, relative, may be rounding (sums over stages and obstacles, each
# term rounded): there the sufficient-decrease test cannot tell, and the slope test decides.
_NOISE = 1e-12


@njit(**IR_INLINE)
def ray_slope(d, g, u, direction):
    """Right derivative of alpha -> J(sat(u + alpha p)) at the point u, with g the gradient
    there: the components that sat blocks (at a bound, p pointing out) drop out."""
    m = len(d.controls)
    lower, upper = d.lower, d.upper
    s = 0.0
    for k in range(d.K):
        for i in range(m):
            pi = direction[k, i]
            if (u[k, i] >= upper[i] and pi > 0.0) or (u[k, i] <= lower[i] and pi < 0.0):
                continue
            s += g[k, i] * pi
    return s


@njit(**KERNEL)
def _parabola_min(a, Ja, sa, t, Jt):
    """Minimiser of the parabola through phi(a), phi'(a) = sa < 0 and phi(t), t > a; -1 if it
    has no minimum (curvature <= 0 or not finite)."""
    h = t - a
    curvature = (Jt - Ja - sa * h) / (h * h)
    if not (curvature > 0.0) or not np.isfinite(curvature):
        return -1.0
    return a - sa / (2.0 * curvature)


@njit(**KERNEL)
def _cubic_min(a, Ja, sa, t, Jt, st):
    """Minimiser of the cubic through phi(a), phi'(a) = sa < 0, phi(t), phi'(t) = st, a < t
    (Nocedal & Wright (3.59)); -1 if it has none."""
    d1 = sa + st - 3.0 * (Ja - Jt) / (a - t)
    disc = d1 * d1 - sa * st
    if not (disc >= 0.0) or not np.isfinite(disc):
        return -1.0
    d2 = np.sqrt(disc)
    den = st - sa + 2.0 * d2
    if den == 0.0:
        return -1.0
    return t - (t - a) * (st + d2 - d1) / den


@njit(**IR_INLINE)
def fast_search(d, u, J0, direction, slope, t, max_evals, c1, eta, cubic, u_t, x_t, g_t, lam):
    """Fast search along p from phi(0) = J0 with slope phi'(0) = slope < 0, first trial t > 0.
    Inlined by numba into `iterate_fast`; its trial evaluation is inlined by LLVM
    (`jit_options.LLVM_INLINE`): as a plain call it made the solves 1.75x slower.

    Each trial t is one fused evaluation: u_t = sat(u + t p) (21), x_t by (2), J and the
    gradient g_t by (16)-(18) (lam the costates). cubic: interpolate with the cubic through the
    values and slopes at both ends instead of the parabola through phi(lo), phi'(lo), phi(t). Accepted: the first trial with
    phi(t) <= J0 + c1 t phi'(0) and |phi'(t)| <= eta |phi'(0)|; u_t, x_t, g_t then hold the
    accepted point; where 0 <= J0 - phi(t) <= _NOISE max(1, |J0|) (a decrease J's rounding can
    hide), the slope test alone (eta finite). At most max_evals evaluations.

    Returns (alpha, phi(alpha), evaluations, curvature, accepted). accepted False: no trial passed
    the test, alpha is the best trial seen below J0 (0 if none) and u_t, x_t, g_t hold the last
    trial, not necessarily alpha. curvature: the parabola's second derivative fitted along the
    line (phi(0), phi'(0), phi(alpha)), for the next search's first estimate (0 if unknown).
    """
    lo, J_lo, s_lo = 0.0, J0, slope
    hi = np.inf
    noise = _NOISE * max(1.0, abs(J0)) if np.isfinite(eta) else -1.0   # approximate Wolfe only with a slope test
    best_a, best_J = 0.0, J0
    nev = 0
    while nev < max_evals:
        saturate_step(d, u, t, direction, u_t)                # sat(u + t p) (21)
        Jt = fused_evaluation(d, u_t, x_t, g_t, lam, True)  # x_t by (2), J, g_t by (16)-(18)
        nev += 1
        if not np.isfinite(Jt):
            Jt = np.inf
        st = ray_slope(d, g_t, u_t, direction)
        if Jt < best_J:
            best_a, best_J = t, Jt
        decreases = Jt <= J0 + c1 * t * slope
        if (decreases or J0 - noise <= Jt <= J0) and abs(st) <= eta * abs(slope):
            return t, Jt, nev, 2.0 * (Jt - J0 - slope * t) / (t * t), True
        flat = abs(Jt - J_lo) <= _FLAT * max(1.0, abs(J_lo))
        if flat and st < 0.0 and not np.isfinite(hi):
            # J did not change to its rounding while phi still descends: the step is below what
            # J resolves (a first trial from a curvature fitted on a tiny step, say), not past
            # the line minimum; shrinking would never resolve it, so grow it
            t = 100.0 * t
        elif decreases and Jt < J_lo and st < 0.0:
            # still before the line minimum: lo moves to t; the parabola through phi(lo),
            # phi'(lo), phi(t) would lie below t, so extrapolate with the slopes (secant on
            # phi'), at least doubling the step (Sec. III-D)
            t_next = 2.0 * t
            if s_lo < st:                                     # phi' rises: its zero by the secant
                t_next = max(t_next, t - st * (t - lo) / (st - s_lo))
            t_next = min(t_next, 8.0 * t)
            lo, J_lo, s_lo = t, Jt, st
            if np.isfinite(hi):
                t_next = min(t_next, lo + 0.9 * (hi - lo))
            t = t_next
        else:
            # the line minimum is exceeded (or phi rose): quadratic interpolation (Sec. III-D)
            hi = t
            if cubic and np.isfinite(Jt):                     # option: the slopes too (a cubic)
                t_next = _cubic_min(lo, J_lo, s_lo, t, Jt, st)
            else:
                t_next = _parabola_min(lo, J_lo, s_lo, t, Jt)
            width = hi - lo
            if t_next < 0.0:
                t_next = lo + 0.5 * width
            t = min(max(t_next, lo + 0.1 * width), lo + 0.9 * width)
            if width <= 1e-14 * hi:
                break
    curvature = 0.0
    if best_a > 0.0:
        curvature = 2.0 * (best_J - J0 - slope * best_a) / (best_a * best_a)
    return best_a, best_J, nev, curvature, False
