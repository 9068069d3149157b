"""The one-dimensional search of Sec. III-D (Step 5), compiled.

On phi(alpha) = J(sat(u + alpha p)): a first estimate of the step by quadratic interpolation;
then, while phi still decreases, further steps, each of double the length of the previous one;
once the line minimum has been exceeded, quadratic interpolation on the bracket until the stop
test holds.

The search is written as one loop around a single evaluation of phi, each phase choosing the
next trial step: a cost evaluation is then one inlined copy of the kernels (not one per call
site, which made compilation minutes long, nor a call, whose argument passing cost a quarter of
the solve time).
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .jit_options import KERNEL
from .kernels import fused_evaluation, saturate_step

# Below this relative difference the bracket's values are too close to rounding for the
# parabola's prediction to mean anything; the interpolation point is then evaluated.
_RESOLVED = 1e-12
# Phases: which trial step the next evaluation is.
_AT_ALPHA0, _FIRST_ESTIMATE, _DOUBLING, _SHRINKING, _INTERPOLATING = 0, 1, 2, 3, 4


@njit(**KERNEL)
def _interpolation(a, Ja, b, Jb, c, Jc, J0, ftol):
    """Next trial step in the bracket a < b < c (phi(b) below phi(a), phi(c)): the minimiser t
    of the parabola through the three points, or a golden-section point where t falls outside
    the bracket or onto b.

    Returns (t, stop). stop: the parabola predicts at t an improvement on phi(b) below the stop
    test, so evaluating t would only confirm b (this includes t on b); the prediction is used
    only when the bracket's values stand clear of rounding.
    """
    num = (b - a) ** 2 * (Jb - Jc) - (b - c) ** 2 * (Jb - Ja)
    den = (b - a) * (Jb - Jc) - (b - c) * (Jb - Ja)
    t = b - 0.5 * num / den if den != 0.0 else -1.0
    width = c - a
    inside = a + 1e-9 * width < t < c - 1e-9 * width
    if inside and min(Ja, Jc) - Jb > _RESOLVED * (1.0 + abs(Jb)):
        f_ab = (Jb - Ja) / (b - a)                        # the parabola's value at t
        f_abc = ((Jc - Jb) / (c - b) - f_ab) / (c - a)
        predicted = Ja + f_ab * (t - a) + f_abc * (t - a) * (t - b)
        if Jb - predicted <= ftol * (J0 - Jb):
            return t, True
    if not inside or abs(t - b) < 1e-9 * width:
        # safeguard: a golden-section point in the larger part of the bracket
        return (b + 0.381966 * (c - b) if (c - b) > (b - a) else b - 0.381966 * (b - a)), False
    return t, False


@njit(**KERNEL)
def _shrunk(c, Jc, J0, dphi0):
    """A step before c when phi(c) >= phi(0): the minimiser of the parabola through phi(0),
    phi'(0), phi(c), kept within [0.1 c, 0.5 c] (0.1 c when phi(c) is not finite)."""
    if not np.isfinite(Jc):
        return 0.1 * c
    trial = -dphi0 * c * c / (2.0 * (Jc - J0 - dphi0 * c))
    return min(max(trial, 0.1 * c), 0.5 * c)


@njit(**KERNEL)
def line_search(d, u, J0, direction, dphi0, alpha0, max_evals, ftol, u_trial, x_work):
    """One-dimensional search of Sec. III-D along p from phi(0) = J0 with slope dphi0 < 0.

    A first estimate by quadratic interpolation of phi(0), phi'(0) and phi(alpha0); then, while
    phi still decreases, steps each of double the length of the previous one (from the first
    estimate: a1, 3 a1, 7 a1, …); then quadratic interpolation on the bracket until an
    interpolation improves the best value by less than ftol times the decrease reached so far.
    The parabola through the bracket predicts that improvement before its minimiser is
    evaluated; when the prediction is already below the test, the search stops without the
    evaluation. If the first estimate does not lower phi, steps are shrunk by interpolation of
    phi(0), phi'(0) and the last trial until one does. At most max_evals evaluations.

    Returns (alpha, phi(alpha), evaluations) of the best point seen; alpha = 0 when no point
    below J0 was found. u_trial and x_work are work arrays (K, m) and (K+1, n).
    """
    best_a, best_J = 0.0, J0
    a, Ja, b, Jb, c, Jc = 0.0, J0, 0.0, J0, 0.0, J0
    step = 0.0
    phase = _AT_ALPHA0
    t = alpha0
    nev = 0
    while True:
        saturate_step(d, u, t, direction, u_trial)            # phi(t) = J(sat(u + t p)) (21)
        Jt = fused_evaluation(d, u_trial, x_work, u_trial, x_work, False)  # x_work by (2), J (1)
        if not np.isfinite(Jt):
            Jt = np.inf
        nev += 1
        if Jt < best_J:
            best_a, best_J = t, Jt
        if nev >= max_evals:
            break
        if phase == _AT_ALPHA0:
            # First estimate: minimiser of the parabola through phi(0), phi'(0), phi(alpha0).
            curvature = (Jt - J0 - dphi0 * t) / (t * t)
            if not np.isfinite(Jt):
                t = 0.1 * t
            elif curvature > 0.0:
                t = min(max(-dphi0 / (2.0 * curvature), 1e-3 * t), 1e3 * t)
            else:
                t = 2.0 * t
            phase = _FIRST_ESTIMATE
        elif phase == _FIRST_ESTIMATE:
            if Jt < J0:                                       # descent: double the steps from here
                a, Ja, b, Jb = 0.0, J0, t, Jt
                step = 2.0 * t
                t = b + step
                phase = _DOUBLING
            else:                                             # the line minimum lies before t
                c, Jc = t, Jt
                t = _shrunk(c, Jc, J0, dphi0)
                phase = _SHRINKING
        elif phase == _DOUBLING:
            if Jt < Jb:                                       # still decreasing: a step twice as long
                a, Ja, b, Jb = b, Jb, t, Jt
                step *= 2.0
                t = b + step
            else:                                             # the line minimum is exceeded
                c, Jc = t, Jt
                t, stop = _interpolation(a, Ja, b, Jb, c, Jc, J0, ftol)
                if stop:
                    break
                phase = _INTERPOLATING
        elif phase == _SHRINKING:
            if Jt < J0:                                       # bracket (0, t, c)
                a, Ja, b, Jb = 0.0, J0, t, Jt
                t, stop = _interpolation(a, Ja, b, Jb, c, Jc, J0, ftol)
                if stop:
                    break
                phase = _INTERPOLATING
            else:
                c, Jc = t, Jt
                if c <= 1e-300:
                    break
                t = _shrunk(c, Jc, J0, dphi0)
        else:                                                 # _INTERPOLATING: t was in (a, c)
            width = c - a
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
            t, stop = _interpolation(a, Ja, b, Jb, c, Jc, J0, ftol)
            if stop:
                break
    return best_a, best_J, nev
