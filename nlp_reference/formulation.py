"""The multiple-shooting NLP of SPEC §3 ordered by stage, shared by IPOPT (`nlp_reference.ipopt`)
and FATROP (`nlp_reference.fatrop`), which, exploiting the structure, needs the stage order.

Decision variables ``w = [x(0), u(0), x(1), u(1), …, u(K-1), x(K)]`` (stage k holds x(k) and
u(k)); constraints ``g = [x(0) - x0, x(1) - f(x(0), u(0)), …, x(K) - f(x(K-1), u(K-1))]``, all
equalities, in the same stage order; the cost J of SPEC §1.2 and the dynamics f (2) from
`nlp_reference.symbolic` and the model's CasADi step. x(0) is a variable fixed by its first
constraint, so every stage has the same shape (FATROP's structure detection finds it). Every
number of the scenario is a parameter, so one formulation serves one problem structure.

Multipliers follow CasADi's convention (L = J + lam_gᵀ g + lam_xᵀ w), so the rows of the
dynamics multipliers, ``lam_g[n:]`` reshaped (K, n), are the project's ``lam_g`` (row k:
x(k+1) - f(x(k), u(k)) = 0) and the u-part of lam_x its ``lam_x``: the KKT check
(`verification.checks.kkt_ipopt`) reads both solvers' answers alike.
"""
from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from ocp import Scenario

from .cache import StructureCache
from .parameters import ParameterLayout, control_dim, model_params, parameter_layout, state_dim
from .symbolic import cost_expression, step


@dataclass(frozen=True)
class StagewiseNlp:
    """The NLP of one problem structure; `x_index`/`u_index` map stages to positions in w."""

    structure: tuple
    layout: ParameterLayout
    n: int
    m: int
    K: int
    nlp: dict                 # {"x": w, "p": P, "f": J, "g": g} for ca.nlpsol
    x_index: np.ndarray       # (K+1, n) positions of x(k) in w
    u_index: np.ndarray       # (K, m) positions of u(k) in w

    @property
    def size(self) -> int:
        return self.K * (self.n + self.m) + self.n

    def bounds(self, scenario: Scenario) -> tuple[np.ndarray, np.ndarray]:
        """(lbx, ubx): the control box on the u entries; states free."""
        lbx, ubx = np.full(self.size, -np.inf), np.full(self.size, np.inf)
        lbx[self.u_index] = scenario.u_lower
        ubx[self.u_index] = scenario.u_upper
        return lbx, ubx

    def pack(self, u: np.ndarray, x: np.ndarray) -> np.ndarray:
        """w from controls (K, m) and states (K+1, n)."""
        w = np.empty(self.size)
        w[self.u_index] = u
        w[self.x_index] = x
        return w

    def unpack(self, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(u (K, m), x (K+1, n)) from w."""
        w = np.asarray(w, dtype=float).reshape(-1)
        return w[self.u_index].copy(), w[self.x_index].copy()


_CACHE: StructureCache = StructureCache()  # LRU, `nlp_reference.cache`


def stagewise(structure: tuple) -> StagewiseNlp:
    """The stage-ordered NLP of `structure` (built once, LRU-cached)."""
    if structure in _CACHE:
        return _CACHE[structure]
    model, _mission, K, p, _shapes = structure
    n, m = state_dim(model, p), control_dim(model, p)
    layout = parameter_layout(structure)
    P = ca.SX.sym("par", layout.size)
    par = layout.unpack(P)
    X = [ca.SX.sym(f"x{k}", n) for k in range(K + 1)]
    U = [ca.SX.sym(f"u{k}", m) for k in range(K)]
    w = [v for k in range(K) for v in (X[k], U[k])] + [X[K]]
    g = [X[0] - par["x0"]]
    g += [X[k + 1] - step(model, X[k], U[k], par["dt"], p, model_params(par)) for k in range(K)]   # (2)
    J = cost_expression(structure, X, U, par)
    stride = n + m
    x_index = np.array([[k * stride + i for i in range(n)] for k in range(K + 1)])
    u_index = np.array([[k * stride + n + i for i in range(m)] for k in range(K)])
    built = StagewiseNlp(structure, layout, n, m, K, {"x": ca.vertcat(*w), "p": P, "f": J, "g": ca.vertcat(*g)},
                         x_index, u_index)
    _CACHE[structure] = built
    return built
