"""The nonlinear models of SPEC §1.1b in the paper solver: the compiled gradient (16) through the
model's per-stage Jacobian products (17)-(18) against CasADi AD and against central differences
of the independent evaluator; known answers; paper solver and IPOPT on the same optimum; and a
model defined outside the package that registers with one call and solves."""
from dataclasses import replace

import numpy as np
import pytest
from numba import njit

from ocp import Mission, Scenario, Vehicle, evaluate_cost
from ocp.models import MODELS, CompiledModel, VehicleModel, register_model
from ocp.random_scenarios import NONLINEAR_MODEL_NAMES, random_scenario
from ocp.scenario import MISSIONS
from paper_solver import PaperSolverOptions, gradient, solve

from .test_gradient import GRAD_RTOL, central_differences, random_controls

AD_RTOL = 1e-10      # compiled gradient against CasADi AD (both exact up to rounding)
COST_RTOL = 1e-12
ANSWER_ATOL = 1e-5   # known optimum, reached to the stop test ||gamma|| < 1e-5

CASES = [(model, mission, seed) for model in NONLINEAR_MODEL_NAMES for mission in MISSIONS for seed in range(2)]


def _scenario(model, mission, seed):
    s = random_scenario(2000 + seed, model=model, mission=mission, n_obstacles=1 + seed, horizon=6 + seed,
                        walls=seed == 0)
    if model == "unicycle_acc" and seed == 1:   # speed limits of SPEC §1.1, active at the random u
        s = s.replace(vehicle=replace(s.vehicle, v_min=(0.3,), v_max=(0.6,), speed_penalty=5.0))
    return s


@pytest.mark.parametrize("model,mission,seed", CASES)
def test_gradient_against_ad_and_finite_differences(model, mission, seed):
    from nlp_reference import single_shooting
    s = _scenario(model, mission, seed)
    u = random_controls(s, np.random.default_rng(seed))
    J, g, _ = gradient(s, u)
    shooting = single_shooting(s)
    np.testing.assert_allclose(J, evaluate_cost(s, u), rtol=COST_RTOL)
    np.testing.assert_allclose(g, shooting.gradient(u), rtol=AD_RTOL, atol=AD_RTOL * np.abs(g).max())
    g_fd = central_differences(s, u)
    err = np.linalg.norm(g - g_fd) / max(np.linalg.norm(g_fd), 1e-12)
    assert err <= GRAD_RTOL, f"relative gradient error {err:.3e} on {s.structure}"


def _straight_run(model: str, heading0: float = 0.0) -> Scenario:
    extra = {"wheelbase": 2.0} if model == "bicycle" else {}
    if model == "unicycle_acc":
        vehicle = Vehicle(model, (0.0, 0.0), (-1.0, -0.5), (1.0, 0.5), heading0=heading0, speed0=2.0)
    else:
        vehicle = Vehicle(model, (0.0, 0.0), (0.0, -0.5), (3.0, 0.5), heading0=heading0, **extra)
    return Scenario("straight", 10, 1.0, vehicle, Mission("move_along_axis", 2.0, (0.02, 0.02)))


@pytest.mark.parametrize("model", NONLINEAR_MODEL_NAMES)
def test_known_answer_straight_run(model):
    """Obstacle-free Mission 1 heading along axis 1: the optimum is J = 0 at u = (v_d, 0) (unicycle,
    bicycle) or u = (0, 0) at speed v_d (unicycle_acc). Started away from it, the solver returns it."""
    s = _straight_run(model)
    answer = np.tile([0.0 if model == "unicycle_acc" else 2.0, 0.0], (s.horizon, 1))
    assert evaluate_cost(s, answer) == 0.0
    cold = solve(s)
    assert cold.status == "converged" and cold.nit == 0   # the desired motion (Sec. III-B) is optimal
    np.testing.assert_allclose(cold.u, answer, atol=1e-12)
    start = answer + np.random.default_rng(3).uniform(-0.3, 0.3, answer.shape)
    r = solve(s, warm_start=start, options=PaperSolverOptions(eps=1e-14))
    assert r.status == "converged" and r.cost < 1e-9
    # the last turn rate (steering angle) moves only θ(K), which no term reads: J is flat in it
    free = np.ones(answer.shape, bool)
    free[-1, 1] = not s.model.speed_in_control
    np.testing.assert_allclose(r.u[free], answer[free], atol=ANSWER_ATOL)
    assert np.all(np.abs(r.gradient if hasattr(r, "gradient") else gradient(s, r.u)[1]) < ANSWER_ATOL)


@pytest.mark.parametrize("model", NONLINEAR_MODEL_NAMES)
def test_paper_and_ipopt_reach_the_same_optimum(model):
    from nlp_reference import solve_ipopt
    s = random_scenario(7, model=model, mission="move_along_axis", n_obstacles=1, horizon=12, walls=False)
    paper, ipopt = solve(s), solve_ipopt(s)
    assert paper.status == "converged" and ipopt.status == "converged"
    np.testing.assert_allclose(paper.cost, ipopt.cost, rtol=1e-6)
    np.testing.assert_allclose(paper.u, ipopt.u, atol=1e-3)


# ---- a model defined outside the package: a single integrator with a drift w = (0.5, 0)
@njit(cache=True)
def _drift_step(x, u, k, dt, prm):
    x[k + 1, 0] = x[k, 0] + dt * (u[k, 0] + prm[0])
    x[k + 1, 1] = x[k, 1] + dt * u[k, 1]


@njit(cache=True)
def _drift_vjp(x, u, k, dt, prm, lam, g):
    for i in range(2):
        lam[k, i] += lam[k + 1, i]
        g[k, i] += dt * lam[k + 1, i]


@njit(cache=True)
def _drift_speed(x, u, k, r, prm, i):
    return u[k, i] + (prm[0] if i == 0 else 0.0)


@njit(cache=True)
def _drift_speed_vjp(x, u, k, r, prm, i, ds, gx, gu):
    gu[k, i] += ds


@njit(cache=True)
def _drift_desired(x, u, k, want, dt, prm):
    u[k, 0] = want[0] - prm[0]
    u[k, 1] = want[1]


def _drift_model() -> VehicleModel:
    drift = MODELS["single_integrator"]
    return replace(
        drift, name="test_drifting_integrator", space_dims=(2,), is_linear=False, matrices=None,
        params=lambda vehicle: (0.5,), param_names=("drift",),
        step=lambda x, u, dt, prm: x + dt * (u + np.array([prm[0], 0.0])),
        speed=lambda x, u, prm: u + np.array([prm[0], 0.0]),
        compiled=CompiledModel(_drift_step, _drift_vjp, _drift_speed, _drift_speed_vjp, _drift_desired),
        casadi_step=lambda x, u, dt, prm: x + dt * (u + np.array([[1.0], [0.0]]) * prm[0]),
        casadi_speed=lambda x, u, prm: u + np.array([[1.0], [0.0]]) * prm[0],
        casadi_desired=lambda x, want, dt, prm: want - np.array([[1.0], [0.0]]) * prm[0])


def test_a_model_defined_outside_registers_with_one_call_and_solves():
    from nlp_reference import single_shooting, solve_ipopt
    register_model(_drift_model())
    try:
        s = Scenario("drift", 8, 1.0, Vehicle("test_drifting_integrator", (0.0, 0.5), (-3.0, -3.0), (3.0, 3.0)),
                     Mission("reach_point", 2.0, (0.05,), target=(12.0, 0.0)))
        u = random_controls(s, np.random.default_rng(1))
        J, g, _ = gradient(s, u)
        np.testing.assert_allclose(J, evaluate_cost(s, u), rtol=COST_RTOL)
        np.testing.assert_allclose(g, single_shooting(s).gradient(u), rtol=AD_RTOL, atol=AD_RTOL * np.abs(g).max())
        paper, ipopt = solve(s), solve_ipopt(s)
        assert paper.status == "converged" and ipopt.status == "converged"
        np.testing.assert_allclose(paper.cost, ipopt.cost, rtol=1e-6, atol=1e-9)
    finally:
        MODELS.pop("test_drifting_integrator", None)


@njit(cache=True)
def _other_drift_step(x, u, k, dt, prm):    # the drift on axis 2: another model in the same file
    x[k + 1, 0] = x[k, 0] + dt * u[k, 0]
    x[k + 1, 1] = x[k, 1] + dt * (u[k, 1] + prm[0])


def test_two_models_of_one_name_in_one_file_get_their_own_compiled_type():
    """audit 21, F4: the tag's type named the model and digested the files of its functions:
    two models registered under one name whose functions live in one file got one type, and the
    second was solved with the first one's compiled dynamics (J 1e-35 against the evaluator's
    0.82), in the process and from numba's disk cache. The digest covers the functions' code."""
    from paper_solver.model_dispatch import model_tag
    first = _drift_model()
    second = replace(first, compiled=replace(first.compiled, step=_other_drift_step))
    try:
        register_model(first)
        a = model_tag(first.name)._numba_type_.name
        register_model(second)
        b = model_tag(second.name)._numba_type_.name
        register_model(first)
        assert a != b and model_tag(first.name)._numba_type_.name == a   # the same functions: the same type again
    finally:
        MODELS.pop(first.name, None)
