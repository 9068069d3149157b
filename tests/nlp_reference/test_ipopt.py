"""The IPOPT reference: paper scenarios, result conformance, multipliers, the NLP cache, warm
starts, the status map and forced failures."""
import dataclasses

import numpy as np
import pytest

from ocp import STATUSES, SolveResult, bundled_scenarios, evaluate_cost, load_bundled, simulate
from ocp import results as R
from nlp_reference import IpoptOptions, clear_cache, single_shooting, solve_convex, solve_ipopt
from nlp_reference import ipopt as ipopt_module
from nlp_reference.parameters import parameter_layout, parameter_values

from .conftest import SWEEP, convex_scenario, sweep_scenario

COST_RTOL = 1e-9        # IPOPT's J vs the independent evaluator at IPOPT's u
STATE_ATOL = 1e-8       # IPOPT's x vs simulating its u: the dynamics residual
PG_TOL = 1e-6           # projected gradient (19) at a Solve_Succeeded point
MULTIPLIER_ATOL = 1e-7  # lam_x of the controls vs minus the AD gradient (16)
SAME_RTOL = 1e-12       # one solver, same inputs: cached vs freshly built
WARM_RTOL = 1e-8        # cold vs warm start reaching the same minimum


@pytest.fixture(scope="module")
def bundled_results():
    return {name: (load_bundled(name), solve_ipopt(load_bundled(name))) for name in bundled_scenarios()}


@pytest.mark.parametrize("name", bundled_scenarios())
def test_bundled_scenario_is_solved_and_consistent(bundled_results, name):
    s, r = bundled_results[name]
    assert r.extra["return_status"] == "Solve_Succeeded"
    assert r.status == "converged" and r.success
    np.testing.assert_allclose(evaluate_cost(s, r.u), r.cost, rtol=COST_RTOL)
    np.testing.assert_allclose(r.x, simulate(s, r.u), rtol=0, atol=STATE_ATOL)
    np.testing.assert_allclose(r.extra["nlp_objective"], r.cost, rtol=COST_RTOL)
    assert np.all(r.u >= s.u_lower) and np.all(r.u <= s.u_upper)
    assert r.projected_gradient_inf <= PG_TOL


@pytest.mark.parametrize("name", bundled_scenarios())
def test_bound_multipliers_are_minus_the_gradient(bundled_results, name):
    """Stationarity in u(k): dJ/du(k) + lam_x(k) = 0 (CasADi's sign: + at an upper bound)."""
    s, r = bundled_results[name]
    g = single_shooting(s).gradient(r.u)
    np.testing.assert_allclose(r.lam_u, -g, rtol=0, atol=MULTIPLIER_ATOL)
    at_upper = r.lam_u > MULTIPLIER_ATOL
    at_lower = r.lam_u < -MULTIPLIER_ATOL
    np.testing.assert_allclose(r.u[at_upper], s.u_upper[at_upper], atol=1e-6)
    np.testing.assert_allclose(r.u[at_lower], s.u_lower[at_lower], atol=1e-6)


@pytest.mark.parametrize("model,mission,p", SWEEP)
def test_random_scenarios_with_every_shape_are_solved_to_tolerance(model, mission, p):
    """Seed 0 starts through an obstacle: with IPOPT's gradient-based scaling its tol held only
    for the scaled problem and (19) was 6e-3 at Solve_Succeeded (see IpoptOptions)."""
    s = sweep_scenario(0, model, mission, p, horizon=12)
    r = solve_ipopt(s)
    assert r.status == "converged"
    assert r.projected_gradient_inf <= PG_TOL
    np.testing.assert_allclose(r.lam_u, -single_shooting(s).gradient(r.u), rtol=0, atol=MULTIPLIER_ATOL)
    np.testing.assert_allclose(r.x, simulate(s, r.u), rtol=0, atol=STATE_ATOL)


def test_dynamics_multipliers_are_minus_the_costate():
    """Single integrator, Mission 1: g(k) = 2a(u(k) - v_d e1) + T λ(k+1) with λ(k+1) = -lam_g[k]."""
    s = load_bundled("fig1")
    r = solve_ipopt(s)
    a = s.mission.axis_weights(s.p)
    desired = np.array([s.mission.desired_speed, 0.0])
    g = 2 * a * (r.u - desired) - s.dt * r.lam_dyn
    np.testing.assert_allclose(r.lam_u, -g, rtol=0, atol=MULTIPLIER_ATOL)


def test_result_has_every_field_with_its_shape(bundled_results):
    s, r = bundled_results["table1-complex-2"]
    K, m, n = s.horizon, s.control_dim, s.state_dim
    assert isinstance(r, SolveResult) and r.solver == "ipopt" and r.status in STATUSES
    assert r.u.shape == (K, m) and r.x.shape == (K + 1, n)
    np.testing.assert_array_equal(r.x[0], s.initial_state)
    assert r.nit > 0 and r.nfev > 0 and r.njev > 0 and r.solve_time_s > 0 and r.setup_time_s >= 0
    assert r.lam_dyn.shape == (K, n) and r.lam_u.shape == (K, m)   # the typed multipliers
    # the full vectors in the stage-wise layout of nlp_reference.formulation (x(0) a variable)
    shapes = {"lam_x_states": (K, n), "lam_x_full": (K * (n + m) + n,), "lam_g_full": ((K + 1) * n,),
              "w": (K * (n + m) + n,)}
    assert {key: r.extra[key].shape for key in shapes} == shapes
    np.testing.assert_array_equal(r.extra["lam_x_states"], 0.0)  # the states have no bounds
    assert set(r.to_json_dict()) >= {"solver", "status", "success", "cost", "u", "x", "iterations",
                                     "solve_time_s", "projected_gradient_inf"}


def test_family_reuses_one_nlp_and_matches_fresh_builds(fig1_family):
    clear_cache()
    cached = [solve_ipopt(s) for s in fig1_family]
    assert ipopt_module.cache_size() == 1
    assert cached[0].setup_time_s > 0
    assert all(r.setup_time_s == 0.0 for r in cached[1:])
    for s, r in zip(fig1_family, cached):
        clear_cache()
        fresh = solve_ipopt(s)
        assert fresh.setup_time_s > 0
        assert fresh.extra["return_status"] == r.extra["return_status"] == "Solve_Succeeded"
        np.testing.assert_allclose(fresh.u, r.u, rtol=SAME_RTOL, atol=SAME_RTOL)
        np.testing.assert_allclose(fresh.cost, r.cost, rtol=SAME_RTOL)
        assert fresh.nit == r.nit
    # the variants really are different problems
    assert len({round(r.cost, 6) for r in cached}) == len(cached)


@pytest.mark.parametrize("name", ["fig1", "fig3", "table1-complex-5"])
def test_warm_start_from_previous_solution_takes_fewer_iterations(bundled_results, name):
    s, previous = bundled_results[name]
    obstacles = list(s.obstacles)
    j = next(i for i, o in enumerate(obstacles) if not o.is_wall)
    obstacles[j] = dataclasses.replace(obstacles[j], center=tuple(np.add(obstacles[j].center, (0.1, -0.05))))
    perturbed = s.replace(obstacles=tuple(obstacles))
    cold = solve_ipopt(perturbed)
    warm = solve_ipopt(perturbed, warm_start=previous)
    assert cold.status == warm.status == "converged"
    assert warm.nit < cold.nit
    np.testing.assert_allclose(warm.cost, cold.cost, rtol=WARM_RTOL)
    np.testing.assert_allclose(warm.u, cold.u, rtol=0, atol=1e-5)


def test_warm_start_at_own_solution_stays_there(bundled_results):
    s, r = bundled_results["fig3"]
    again = solve_ipopt(s, warm_start=r)
    assert again.status == "converged" and again.nit <= 2
    np.testing.assert_allclose(again.u, r.u, rtol=0, atol=1e-8)


def test_primal_warm_start_from_controls_or_another_solvers_result():
    s = convex_scenario("double_integrator", "follow_trajectory", 2, 3.0)
    reference = solve_convex(s)
    for start in (reference.u, reference):
        r = solve_ipopt(s, warm_start=start)
        assert r.status == "converged"
        np.testing.assert_allclose(r.u, reference.u, rtol=0, atol=1e-6)


def test_bad_warm_starts_are_value_errors(bundled_results):
    s, _ = bundled_results["fig1"]
    with pytest.raises(ValueError, match=r"warm_start has shape \(3, 2\)"):
        solve_ipopt(s, warm_start=np.zeros((3, 2)))
    with pytest.raises(ValueError, match="warm_start contains non-finite"):
        solve_ipopt(s, warm_start=np.full((s.horizon, 2), np.nan))
    _, other = bundled_results["table1-complex-1"]  # K = 20, not 25
    with pytest.raises(ValueError, match="warm_start: an IPOPT result of sizes"):
        solve_ipopt(s, warm_start=other)


def test_max_iter_is_reported_not_raised():
    s = load_bundled("fig1")
    r = solve_ipopt(s, options=IpoptOptions(max_iter=1))
    assert r.status == "max_iter" and not r.success and r.nit == 1
    assert r.extra["return_status"] == "Maximum_Iterations_Exceeded"
    assert r.u.shape == (s.horizon, 2) and r.x.shape == (s.horizon + 1, 2)


def test_wall_time_limit_is_reported_not_raised():
    r = solve_ipopt(load_bundled("fig3"), options=IpoptOptions(max_wall_time=1e-9))
    assert r.status == "time_limit" and r.extra["return_status"] == "Maximum_WallTime_Exceeded"


@pytest.mark.parametrize("entry", ["x0", "dt", "weights", "obstacles[2].center", "obstacles[0].offset"])
def test_nan_parameter_is_a_failure_status(entry):
    s = load_bundled("fig1")
    params = parameter_values(s)
    params[parameter_layout(s.structure).slices()[entry]] = np.nan
    r = ipopt_module._solve(s, params, IpoptOptions(), None)
    assert r.status in (R.NUMERICAL_ERROR, R.ERROR) and not r.success
    assert r.u.shape == (s.horizon, 2)


def test_exception_inside_the_solver_is_a_result(monkeypatch):
    s = load_bundled("fig3")
    nlp, _ = ipopt_module._get_nlp(s.structure, IpoptOptions(), False)

    def broken(**kwargs):
        raise RuntimeError("simulated CasADi failure")

    monkeypatch.setattr(ipopt_module, "_get_nlp", lambda *a, **kw: (dataclasses.replace(nlp, solver=broken), 0.0))
    r = solve_ipopt(s)
    assert r.status == "error" and "simulated CasADi failure" in r.message
    assert r.u.shape == (s.horizon, 2) and r.x.shape == (s.horizon + 1, 2)


@pytest.mark.parametrize("return_status,expected", [
    ("Solve_Succeeded", "converged"), ("Solved_To_Acceptable_Level", "inaccurate"),
    ("Maximum_Iterations_Exceeded", "max_iter"), ("Maximum_WallTime_Exceeded", "time_limit"),
    ("Maximum_CpuTime_Exceeded", "time_limit"), ("Infeasible_Problem_Detected", "infeasible"),
    ("Restoration_Failed", "numerical_error"), ("Error_In_Step_Computation", "numerical_error"),
    ("Invalid_Number_Detected", "numerical_error"), ("Not_Enough_Degrees_Of_Freedom", "numerical_error"),
    ("Invalid_Option", "error"), ("Something_New", "error"),
])
def test_status_map(return_status, expected):
    assert ipopt_module.map_status(return_status) == expected


def test_status_map_uses_the_project_vocabulary():
    assert set(ipopt_module.IPOPT_STATUS.values()) <= set(STATUSES)


@pytest.mark.parametrize("field,value", [
    ("tol", 0.0), ("tol", float("nan")), ("acceptable_tol", -1.0), ("max_iter", -1), ("max_iter", 2.5),
    ("max_wall_time", 0.0), ("print_level", 13), ("linear_solver", "umfpack"), ("jit", "yes"),
    ("nlp_scaling_method", "user-scaling"),
    ("bound_relax_factor", -1e-8), ("warm_start_push", 0.0), ("extra", (("tol", 1e-3),)),
    ("extra", (("mu_strategy",),)), ("extra", "mu_strategy"),
])
def test_bad_options_name_the_field(field, value):
    with pytest.raises(ValueError, match=f"IpoptOptions.{field}"):
        IpoptOptions(**{field: value})


def test_unknown_ipopt_option_is_a_value_error():
    with pytest.raises(ValueError, match="IpoptOptions.extra.*no_such_option"):
        solve_ipopt(load_bundled("fig1"), options=IpoptOptions(extra=(("no_such_option", 1),)))


def test_options_must_be_ipopt_options():
    with pytest.raises(TypeError, match="IpoptOptions"):
        solve_ipopt(load_bundled("fig1"), options={"tol": 1e-8})


def test_extra_option_reaches_ipopt():
    s = load_bundled("fig3")
    default = solve_ipopt(s)
    monotone = solve_ipopt(s, options=IpoptOptions(extra=(("mu_strategy", "adaptive"),)))
    assert monotone.status == "converged"
    assert monotone.nit != default.nit
    np.testing.assert_allclose(monotone.cost, default.cost, rtol=WARM_RTOL)


def test_cold_start_is_the_desired_motion_projected_on_the_box():
    from nlp_reference.guess import desired_motion
    s = convex_scenario("single_integrator", "move_along_axis", 2, 3.0)  # v_d above u_max = 1.5
    u, x = desired_motion(s, parameter_values(s))
    np.testing.assert_array_equal(u, np.tile([1.5, 0.0], (s.horizon, 1)))
    np.testing.assert_allclose(x, simulate(s, u), rtol=0, atol=1e-14)
    s = load_bundled("fig3")  # Mission 3: towards x_f along axis 1 at v_d (13), slowing near it
    u, _ = desired_motion(s, parameter_values(s))
    position = -10.0
    for k in range(s.horizon):
        gap = 16.0 - position
        np.testing.assert_allclose(u[k, 0], 2.0 * gap / np.hypot(gap, s.mission.smoothing), rtol=1e-12)
        position += u[k, 0] * s.dt
    np.testing.assert_array_equal(u[:, 1], 0.0)
    d = convex_scenario("double_integrator", "move_along_axis", 2, 1.0)  # a = (v_des - v) / T, clipped
    u, x = desired_motion(d, parameter_values(d))
    np.testing.assert_allclose(u[0], np.clip((np.array([1.0, 0.0]) - d.initial_state[2:]) / d.dt, -1.0, 1.5))
    np.testing.assert_allclose(x[1:, 2:], np.tile([1.0, 0.0], (d.horizon, 1)), atol=1e-14)


def test_an_nlp_build_longer_than_the_time_limit_is_a_time_limit_result():
    # the symbolic build costs about 1 ms per stage and obstacle: K = 150 with 20 obstacles is
    # seconds of build, which once ran on regardless of max_wall_time (1000 x 1000: minutes)
    import time as clock

    from ocp import Mission, Obstacle, Scenario, Vehicle
    from nlp_reference import IpoptOptions
    obstacles = tuple(Obstacle("disc", center=(5.0 + 3 * j, (-1) ** j * 4.0), velocity=(0.0, 0.0), radii=(1.0, 1.0))
                      for j in range(20))
    s = Scenario("big-build", 150, 0.2, Vehicle("single_integrator", (0.0, 0.0), (-2.1, -2.1), (2.1, 2.1)),
                 Mission("move_along_axis", 2.0, (0.02, 0.02)), obstacles)
    t0 = clock.perf_counter()
    r = solve_ipopt(s, options=IpoptOptions(max_wall_time=0.2))
    assert clock.perf_counter() - t0 < 0.2 + 2.0          # the build stopped at its deadline, give or take a stage
    assert r.status == "time_limit" and "building the NLP (K = 150, 20 obstacles) exceeded" in r.message
    assert np.all(np.isnan(r.u)) and r.setup_time_s >= 0.2
    assert solve_ipopt(s).status == "converged"           # nothing half-built was kept
