"""The paper's solver (Papageorgiou & Steinkogler 1994, Sec. III): single shooting, costates for
the gradient, projected conjugate gradients with the Sec. III-D line search, compiled with numba."""
from . import numba_compile

numba_compile.apply()   # before anything compiles: faster inlining, cache writes safe in parallel

from .objective import Objective, objective
from .solver import (FAITHFUL, PaperSolverOptions, compile_kernels, gradient, initial_controls, load_cached_kernels,
                     ready_kernels, solve)

__all__ = ["solve", "PaperSolverOptions", "FAITHFUL", "compile_kernels", "gradient", "initial_controls", "objective",
           "Objective", "ready_kernels", "load_cached_kernels"]
