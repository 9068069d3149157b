"""The costate recursion (17)-(18) and the gradient (16) of the single-shooting cost, from
CasADi AD partials of J and the model's Jacobians of (2).

Two users: the agreement check's primal-dual warm start (the multipliers a KKT point at u would
have, `agreement.primal_dual_start`) and the planted costate faults of `faults`, which change
the Jacobians before the recursion.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ocp import Scenario, simulate


class StageDerivatives(NamedTuple):
    """The partials of J and the model's Jacobians of (2) along one u.

    Attributes
    ----------
    x : ndarray, shape (K+1, n)
        The states simulated from u.
    dJdx0 : ndarray, shape (n,)
        The partial of J with respect to x(0).
    dJdx : ndarray, shape (K, n)
        Row k: the partial of J with respect to x(k+1).
    dJdu : ndarray, shape (K, m)
        Row k: the partial of J with respect to u(k).
    fx, fu : ndarray, shapes (K, n, n) and (K, n, m)
        Row k: the Jacobians of x(k+1) = f(x(k), u(k)).
    """

    x: np.ndarray
    dJdx0: np.ndarray
    dJdx: np.ndarray
    dJdu: np.ndarray
    fx: np.ndarray
    fu: np.ndarray


def stage_derivatives(scenario: Scenario, u) -> StageDerivatives:
    """x, dJ/dx, dJ/du and the model's Jacobians f_x, f_u of (2) at every stage of u, by AD."""
    from nlp_reference.parameters import parameter_values
    from nlp_reference.symbolic import stage_jacobians
    from .checks import _MultipleShootingPartials  # the same AD partials the KKT check uses
    x = simulate(scenario, u)
    fns = _MultipleShootingPartials.get(scenario)
    args = (x[1:].T, np.asarray(u).T, parameter_values(scenario))
    dJdx, dJdu = (np.asarray(a).T for a in fns.partials(*args))
    fx, fu = stage_jacobians(scenario, x, u)
    return StageDerivatives(x, np.asarray(fns.start_partial(*args)).reshape(-1), dJdx, dJdu, fx, fu)


def costates(dJdx: np.ndarray, fx: np.ndarray) -> np.ndarray:
    """The costates of (17)-(18): lambda(K) = dJ/dx(K), lambda(k) = dJ/dx(k) + f_x(k)^T lambda(k+1).

    Parameters
    ----------
    dJdx : ndarray, shape (K, n)
        Row k: dJ/dx(k+1).
    fx : ndarray, shape (K, n, n)
        Row k: f_x at stage k.

    Returns
    -------
    ndarray, shape (K, n)
        Row k: lambda(k+1).
    """
    K = dJdx.shape[0]
    lam = np.zeros_like(dJdx)
    lam[K - 1] = dJdx[K - 1]
    for k in range(K - 2, -1, -1):
        lam[k] = dJdx[k] + fx[k + 1].T @ lam[k + 1]
    return lam


def gradient(dJdu: np.ndarray, fu: np.ndarray, lam: np.ndarray) -> np.ndarray:
    """The gradient (16) of J: g(k) = dJ/du(k) + f_u(k)^T lambda(k+1); shape (K, m)."""
    return dJdu + np.einsum("kn,knm->km", lam, fu)
