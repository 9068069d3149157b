"""Power-law fit y ≈ c·x^b by least squares on log y = log c + b log x (the scaling exponent)."""
from __future__ import annotations

from typing import NamedTuple

import numpy as np


class PowerFit(NamedTuple):
    """``y ≈ prefactor · x**exponent``; `r2` is the coefficient of determination in log-log."""

    exponent: float
    prefactor: float
    r2: float
    points: int


def loglog_fit(x, y) -> PowerFit:
    """Fit y = c x^b by ordinary least squares on (log x, log y).

    Parameters
    ----------
    x, y : array_like, shape (n,)
        Positive numbers, n >= 2 distinct x; non-positive or non-finite pairs are dropped.

    Returns
    -------
    PowerFit
        NaN exponent and prefactor when fewer than two usable distinct x remain.
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if x.shape != y.shape or x.ndim != 1:
        raise ValueError(f"x and y must be 1-D of the same length, got shapes {x.shape} and {y.shape}")
    keep = np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
    lx, ly = np.log(x[keep]), np.log(y[keep])
    if np.unique(lx).size < 2:
        return PowerFit(float("nan"), float("nan"), float("nan"), int(keep.sum()))
    b, a = np.polyfit(lx, ly, 1)
    residual = ly - (a + b * lx)
    total = ly - ly.mean()
    ss_tot = float(total @ total)
    r2 = 1.0 - float(residual @ residual) / ss_tot if ss_tot > 0 else 1.0
    return PowerFit(float(b), float(np.exp(a)), r2, int(keep.sum()))
