"""The reference solvers of SPEC §3: CasADi multiple shooting + IPOPT (and FATROP, on the same
NLP ordered by stage) for every scenario, and
cvxpy + Clarabel for the convex ones; plus the single-shooting J(u) with exact AD derivatives
that the verification uses as an independent gradient. Imports `ocp` only, never the paper
solver."""
from .convex import solve_convex
from .fatrop import FatropOptions, solve_fatrop
from .ipopt import clear_cache, solve_ipopt
from .options import IpoptOptions
from .symbolic import SingleShooting, single_shooting

__all__ = ["solve_ipopt", "IpoptOptions", "solve_fatrop", "FatropOptions", "solve_convex", "single_shooting", "SingleShooting",
           "clear_cache"]
