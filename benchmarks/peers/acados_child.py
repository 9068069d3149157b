"""The acados side of the acados peer: a child process in its own venv (``.venv-acados``).

Run as ``.venv-acados/bin/python benchmarks/peers/acados_child.py`` by
`benchmarks.peers.acados_peer`; it reads one JSON command per line on stdin and answers one
JSON line on stdout. It lives apart because its registry build (``comma-deps-acados``) ships
its own ``casadi`` package (for CPython 3.12), which would replace the project's.

The OCP is the project's: the dynamics `nlp_reference.symbolic.step` and the stage costs from
`nlp_reference.symbolic.cost_expression`, imported from the repository without the package's
``__init__`` (which needs the reference's IPOPT and cvxpy parts, not installed here). acados
wants one stage cost l(x(k), u(k), p_k) for all stages; with the stage index k as the last
entry of the stage parameter p_k, it is the project's cost of a one-step structure at time
k·T: ``cost_expression((model, mission, 1, p, shapes), [x, x], [u], par with T → k·T)``, i.e.
the control terms at (x(k), u(k)) plus the state terms at x(k) and time k·T (obstacle centres
(15) and Mission 2's x_d(k) are the only places where T enters the cost). The terminal cost is
the same at u = 0 with the control terms at x = 0. So acados minimises J(u) of SPEC §1.2 plus
a constant (the state terms at the fixed x(0) and the control terms at 0); its own cost value
is never used (the verdict is the evaluator's).

The generated C code and its library are kept per name (structure, box and options) under the
code directory and loaded on the next setup of that name, not rebuilt.

Commands: ``setup`` (structure, parameter vector, box, u0, x(0…K), code directory; ``build``
false: the formulation only), ``solve``
(from the setup's start; answers the ``solve()`` call's seconds, status, SQP iterations, u),
``cost`` (acados' objective and its gradient in u along the rollout, for the tests), ``quit``.
"""
from __future__ import annotations

import json
import os
import sys
import time
import types
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
_pkg = types.ModuleType("nlp_reference")            # the package without its __init__
_pkg.__path__ = [str(ROOT / "nlp_reference")]
sys.modules["nlp_reference"] = _pkg

import casadi as ca  # noqa: E402  (acados' vendored casadi)
import numpy as np  # noqa: E402

from nlp_reference.parameters import parameter_layout, state_dim  # noqa: E402
from nlp_reference.symbolic import cost_expression, rollout, step  # noqa: E402

# SQP with the exact Hessian of the Lagrangian, its eigenvalues projected to >= 1e-4 where the
# obstacle penalties make it indefinite, plus a Levenberg-Marquardt term of 1e-6 (without it
# HPIPM fails on the first QP of table1-easy-1, table1-complex-1 and fig1, acados status 4;
# 1e-3 converges but doubles the iterations; 1e-6 and 1e-5 alike), a merit line search,
# HPIPM on the partially condensed QPs; tolerances as tight as IPOPT's (benchmarks/README.md).
SOLVER_OPTIONS = {"nlp_solver_type": "SQP", "hessian_approx": "EXACT", "regularize_method": "PROJECT",
                  "levenberg_marquardt": 1e-6,
                  "globalization": "MERIT_BACKTRACKING", "qp_solver": "PARTIAL_CONDENSING_HPIPM",
                  "nlp_solver_max_iter": 1000, "nlp_solver_tol_stat": 1e-9, "nlp_solver_tol_eq": 1e-10,
                  "nlp_solver_tol_ineq": 1e-10, "nlp_solver_tol_comp": 1e-10, "print_level": 0}
STATUS = {0: "converged", 1: "numerical_error", 2: "max_iter", 3: "line_search_failed", 4: "numerical_error"}


def stage_costs(structure, x, u, P):
    """(stage cost l(x, u, p_k), terminal cost m(x, p_K)) with P = [parameter vector, k]."""
    model, mission, _K, p, shapes = structure
    one = (model, mission, 1, p, shapes)
    layout = parameter_layout(structure)
    par = layout.unpack(P[:layout.size])
    par_k = dict(par, dt=P[layout.size] * par["dt"])   # time k·T for the state terms at "step 1"
    stage = cost_expression(one, [x, x], [u], par_k)
    terminal = cost_expression(one, [ca.DM.zeros(x.shape[0]), x], [ca.DM.zeros(u.shape[0])], par_k)
    return stage, terminal


class Session:
    def __init__(self, cmd):
        from acados.acados_template import AcadosModel, AcadosOcp, AcadosOcpSolver
        t0 = time.perf_counter()
        self.structure = tuple(cmd["structure"][:4]) + (tuple(cmd["structure"][4]),)
        model_name, _mission, K, p, _shapes = self.structure
        n, m = state_dim(model_name, p), p
        layout = parameter_layout(self.structure)
        x, u, P = ca.SX.sym("x", n), ca.SX.sym("u", m), ca.SX.sym("p", layout.size + 1)
        par = layout.unpack(P[:layout.size])
        model = AcadosModel()
        model.name = cmd["name"]
        model.x, model.u, model.p = x, u, P
        model.disc_dyn_expr = step(model_name, x, u, par["dt"], p)      # (2)
        model.cost_expr_ext_cost, model.cost_expr_ext_cost_e = stage_costs(self.structure, x, u, P)
        ocp = AcadosOcp()
        ocp.model = model
        ocp.dims.N = K
        ocp.cost.cost_type = ocp.cost.cost_type_e = "EXTERNAL"
        ocp.constraints.idxbu = np.arange(m)
        ocp.constraints.lbu = np.asarray(cmd["lbu"], dtype=float)
        ocp.constraints.ubu = np.asarray(cmd["ubu"], dtype=float)
        ocp.constraints.x0 = np.asarray(cmd["x"][0], dtype=float)
        ocp.parameter_values = np.zeros(layout.size + 1)
        for key, value in dict(SOLVER_OPTIONS, **cmd.get("options", {})).items():
            setattr(ocp.solver_options, key, value)
        ocp.solver_options.integrator_type = "DISCRETE"
        ocp.solver_options.tf = float(K)
        ocp.code_export_directory = str(Path(cmd["directory"]) / "c_generated_code")
        self.K, self.n, self.m = K, n, m
        self.par = np.asarray(cmd["par"], dtype=float)
        self.u0 = np.asarray(cmd["u0"], dtype=float).reshape(K, m)
        self.x0 = np.asarray(cmd["x"], dtype=float).reshape(K + 1, n)
        self.P, self.x_sym, self.u_sym = P, x, u
        self.solver, self.cached = None, False
        if cmd.get("build", True):
            directory = Path(cmd["directory"])
            lib = directory / "c_generated_code" / f"libacados_ocp_solver_{cmd['name']}.so"
            self.cached = lib.exists()            # the same name is the same code: load, not rebuild
            cwd = os.getcwd()
            directory.mkdir(parents=True, exist_ok=True)
            os.chdir(directory)                   # acados builds in the working directory
            try:
                self.solver = AcadosOcpSolver(ocp, json_file=str(directory / "ocp.json"),
                                              build=not self.cached, generate=not self.cached)
            finally:
                os.chdir(cwd)
            for k in range(K + 1):
                self.solver.set(k, "p", np.append(self.par, float(k)))
        self.setup_s = time.perf_counter() - t0

    def solve(self):
        s = self.solver
        for k in range(self.K):
            s.set(k, "x", self.x0[k])
            s.set(k, "u", self.u0[k])
        s.set(self.K, "x", self.x0[self.K])
        t0 = time.perf_counter()
        status = s.solve()
        t = time.perf_counter() - t0
        u = np.array([s.get(k, "u") for k in range(self.K)])
        return {"time_s": t, "status": STATUS.get(int(status), "error"), "acados_status": int(status),
                "nit": int(np.asarray(s.get_stats("sqp_iter")).ravel()[0]), "u": u.tolist()}

    def cost(self, u_list):
        """acados' objective Σ l + m along the rollout of u, and its gradient in u."""
        K, m = self.K, self.m
        U = ca.SX.sym("U", K * m)
        states = rollout(self.structure, U, parameter_layout(self.structure).unpack(ca.DM(self.par)))
        f = ca.Function("stage_and_terminal", [self.x_sym, self.u_sym, self.P],
                        list(stage_costs(self.structure, self.x_sym, self.u_sym, self.P)))
        total = 0
        for k in range(K):
            total += f(states[k], U[k * m:(k + 1) * m], np.append(self.par, float(k)))[0]
        total += f(states[K], ca.DM.zeros(m), np.append(self.par, float(K)))[1]
        F = ca.Function("objective", [U], [total, ca.gradient(total, U)])
        J, g = F(np.asarray(u_list, dtype=float).reshape(-1))
        return {"cost": float(J), "gradient": np.asarray(g).reshape(-1).tolist()}


def main():
    # The protocol gets its own copy of stdout; fd 1 itself goes to /dev/null, so nothing that
    # make, acados' C code or acados_template prints can reach the parent as a reply.
    protocol = os.fdopen(os.dup(1), "w")
    null = os.open(os.devnull, os.O_WRONLY)
    os.dup2(null, 1)
    sys.stdout = open(os.devnull, "w")
    session = None
    for line in sys.stdin:
        cmd = json.loads(line)
        try:
            if cmd["cmd"] == "setup":
                session = Session(cmd)
                out = {"setup_s": session.setup_s, "cached": session.cached}
            elif cmd["cmd"] == "solve":
                out = session.solve()
            elif cmd["cmd"] == "cost":
                out = session.cost(cmd["u"])
            elif cmd["cmd"] == "version":
                import acados  # noqa: F401
                from importlib.metadata import version
                out = {"version": f"comma-deps-acados {version('comma-deps-acados')}, casadi {ca.__version__}"}
            else:
                break
        except Exception as exc:  # reported to the parent, which says why the peer is absent
            out = {"error": f"{type(exc).__name__}: {exc}"}
        protocol.write(json.dumps(out) + "\n")
        protocol.flush()


if __name__ == "__main__":
    main()
