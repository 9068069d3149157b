"""The one-dimensional search of Sec. III-D on costs whose answers are known: on a quadratic
along the line, the first estimate is the exact line minimum and the interpolation that would
only confirm it is not evaluated; with exact line searches, conjugate gradients (22)-(24) end in
as many iterations as the Hessian has distinct eigenvalues. Known-good call counts: they must
not grow. Both searches: the faithful one (`line_search="faithful"`) and the fast one (the
default, issue 15), which must reach the faithful one's optimum with fewer evaluations."""
import numpy as np
import pytest

from ocp import Mission, Scenario, Vehicle, evaluate_cost
from paper_solver import PaperSolverOptions, solve
from paper_solver import algorithm as alg

from paper_solver import FAITHFUL   # Fletcher-Reeves (22)-(24) and the Sec. III-D search


def quadratic(weights, K=10):
    """Mission 1 (10) without obstacles, wide box: J = sum a_i (u_i - v_d e_1)^2, Hessian
    2 diag(a) on every stage."""
    vehicle = Vehicle("single_integrator", (0.0, 0.0), (-5.0, -5.0), (5.0, 5.0))
    return Scenario("q", K, 1.0, vehicle, Mission("move_along_axis", 2.0, weights))


@pytest.mark.parametrize("weights,iterations", [((0.03, 0.03), 1), ((0.03, 0.05), 2)])
def test_exact_line_searches_on_a_quadratic(weights, iterations):
    s = quadratic(weights)
    r = solve(s, options=FAITHFUL, warm_start=np.tile([0.5, 1.0], (s.horizon, 1)))
    assert r.status == "converged" and r.nit == iterations
    # per iteration: phi(alpha0), the first estimate (the line minimum), one doubled step to
    # see it exceeded; the interpolation is predicted to gain nothing and is skipped; then
    # the gradient at the new iterate. Plus the gradient at the start.
    assert r.njev == iterations + 1
    assert r.nfev == 1 + 4 * iterations
    np.testing.assert_allclose(r.u, np.tile([2.0, 0.0], (s.horizon, 1)), atol=1e-12)
    assert evaluate_cost(s, r.u) < 1e-24


@pytest.mark.parametrize("line_search", ["faithful", "fast"])
def test_a_saturating_step_still_finds_the_box_optimum(line_search):
    # v_d above the bound: the line minimum of J(sat(u + alpha p)) is a kink, not a parabola.
    vehicle = Vehicle("single_integrator", (0.0, 0.0), (-1.0, -1.0), (1.5, 1.0))
    s = Scenario("kink", 8, 1.0, vehicle, Mission("move_along_axis", 2.0, (0.03, 0.05)))
    r = solve(s, options=PaperSolverOptions(line_search=line_search), warm_start=np.zeros((8, 2)))
    assert r.status == "converged"
    np.testing.assert_allclose(r.u, np.tile([1.5, 0.0], (8, 1)), atol=1e-9)
    assert r.nfev <= 40


@pytest.mark.parametrize("interpolation", ["quadratic", "cubic"])
def test_fast_search_on_a_quadratic_fuses_every_evaluation(interpolation):
    # Every trial of the fast search is one fused evaluation of J and its gradient (nfev ==
    # njev), the accepted one is the next iterate (no evaluation repeated); on a quadratic the
    # interpolation from phi(0), phi'(0), phi(t) (and phi'(t)) is the exact line minimum, so a
    # rejected first trial is followed by an accepted one (more in the first search, which extrapolates
    # from initial_step by at most eight times per trial; a probe adds two cost-only evaluations, and the
    # curvature probe after it at most PROBE_MAX).
    s = quadratic((0.03, 0.05))
    options = PaperSolverOptions(ls_interpolation=interpolation, eps=1e-20)
    r = solve(s, options=options, warm_start=np.tile([0.5, 1.0], (s.horizon, 1)))
    assert r.status in ("converged", "line_search_failed")
    assert 0 <= r.nfev - r.njev - 2 * r.extra["symmetry_probes"] <= PROBE_MAX * r.extra["symmetry_probes"]
    assert r.njev <= 4 * r.nit + 1
    np.testing.assert_allclose(r.u, np.tile([2.0, 0.0], (s.horizon, 1)), atol=1e-9)


# The evaluations the curvature probe may add to a symmetry probe that found no descent: its
# Lanczos steps and the two evaluations along the Ritz vector.
PROBE_MAX = alg._LANCZOS_STEPS + 2

# Known-good evaluation counts of the default, the fast search with the variable metric (measured
# 70, 17, 25, 22; with Fletcher-Reeves 314, 30, 62, 45; faithful 489, 108, 155, 195): must not grow.
FAST_NFEV = {"fig1": 72, "table1-complex-1": 18, "table1-complex-3": 26, "table1-complex-5": 23}


@pytest.mark.parametrize("name", sorted(FAST_NFEV))
def test_fast_and_faithful_searches_reach_the_same_optimum(name):
    from ocp import load_bundled
    s = load_bundled(name)
    fast = solve(s)
    faithful = solve(s, options=FAITHFUL)
    assert fast.status == faithful.status == "converged"
    np.testing.assert_allclose(fast.cost, faithful.cost, rtol=1e-6)
    np.testing.assert_allclose(fast.cost, evaluate_cost(s, fast.u), rtol=1e-12)
    assert fast.projected_gradient_inf <= 1e-5
    probes = fast.extra["symmetry_probes"]      # each: two cost-only evaluations, then at most the curvature probe's
    assert 2 * probes <= fast.nfev - fast.njev <= (2 + PROBE_MAX) * probes
    assert fast.njev <= FAST_NFEV[name] < faithful.nfev


@pytest.mark.parametrize("guess", ["curvature", "previous", "first_order"])
@pytest.mark.parametrize("eta", [0.1, float("inf")])
def test_every_fast_variant_keeps_iterates_feasible_and_monotone(guess, eta):
    from ocp.random_scenarios import random_scenario
    for seed in range(4):
        s = random_scenario(seed)
        r = solve(s, options=PaperSolverOptions(ls_guess=guess, ls_eta=eta, record_history=True, max_iter=300))
        h = r.extra["history"]
        assert np.all(np.diff(h["cost"]) <= 0.0)
        assert np.all(h["u"] >= s.u_lower) and np.all(h["u"] <= s.u_upper)


@pytest.mark.parametrize("name", ["fig1", "table1-complex-3"])
@pytest.mark.parametrize("step", [1e-17, 1e-30])
def test_a_first_trial_too_short_for_J_to_resolve_grows_instead_of_failing(name, step):
    # a first step whose change of J is below its rounding looked past the line minimum, and the
    # search shrank it until it gave up: line_search_failed at the start, along -gamma (it happened
    # with a first estimate from a curvature fitted on a tiny step, on a perturbed nl-bicycle-011)
    from ocp import load_bundled
    s = load_bundled(name)
    r = solve(s, options=PaperSolverOptions(initial_step=step))
    assert r.status == "converged" and r.projected_gradient_inf <= 1e-5
    np.testing.assert_allclose(r.cost, solve(s).cost, rtol=1e-6)


def _copy_of_session_14(scenario, rng, size):
    """The perturbed copy `verification.timing.perturbed_copy` made until audit 23 (x(0) and the
    obstacle centres only), which these seeds were found with: the problems stay those that failed."""
    from dataclasses import replace
    v = scenario.vehicle
    reach = size * scenario.dt * max(1e-9, float(np.max(np.abs(np.concatenate([v.u_min, v.u_max])))))
    x0 = tuple(float(c) for c in np.asarray(v.x0) + rng.uniform(-reach, reach, scenario.p))
    obstacles = tuple(o if o.is_wall else replace(
        o, center=tuple(float(c) for c in np.asarray(o.center) + rng.uniform(-1, 1, scenario.p) * size * min(o.radii)))
        for o in scenario.obstacles)
    return scenario.replace(vehicle=replace(v, x0=x0), obstacles=obstacles)


def test_the_perturbed_copy_where_the_fast_search_failed_converges():
    from verification.families import suite_scenarios
    s = dict((s.name, s) for _, s in suite_scenarios("default", families=["nonlinear"]))["nl-bicycle-011"]
    copy = _copy_of_session_14(s, np.random.default_rng(4579844762937604264), 0.05)   # its seed in the timing row
    r = solve(copy)
    assert r.status == "converged" and r.projected_gradient_inf <= 1e-5
    np.testing.assert_allclose(r.cost, solve(copy, options=FAITHFUL).cost, rtol=1e-6)


@pytest.mark.parametrize("seed", [3021995987649489208, 6872335372650933461])
def test_near_the_minimum_of_a_large_cost_the_slope_decides_where_J_cannot(seed):
    """Perturbed copies of 3d-215 (J = 137; the seeds of a full-suite timing row): the decreases
    left near the minimum were a few ulps of J, the sufficient-decrease test failed on rounding
    and the solve ended line_search_failed at ||gamma||_inf 5e-6; the faithful search (values
    only, the same directions) converges there. With the slope test alone where J cannot tell
    (approximate Wolfe), the fast search converges to the same minimum, J never rising."""
    from verification.families import suite_scenarios
    from verification.tolerances import Config
    s = dict((s.name, s) for _, s in suite_scenarios("full", families=["3d"]))["3d-215"]
    copy = _copy_of_session_14(s, np.random.default_rng(seed), Config().timing_perturbation)
    r = solve(copy, options=PaperSolverOptions(record_history=True))
    assert r.status == "converged" and r.projected_gradient_inf <= 1e-5
    assert np.all(np.diff(r.extra["history"]["cost"]) <= 0.0)
    np.testing.assert_allclose(r.cost, solve(copy, options=PaperSolverOptions(line_search="faithful")).cost, rtol=1e-12)


@pytest.mark.parametrize("bad,match", [({"line_search": "exact"}, "line_search"), ({"ls_guess": "x"}, "ls_guess"),
                                       ({"ls_interpolation": "linear"}, "ls_interpolation"),
                                       ({"ls_c1": 0.7}, "ls_c1"), ({"ls_eta": 1e-5}, "ls_eta")])
def test_bad_line_search_options_are_refused(bad, match):
    with pytest.raises(ValueError, match=match):
        PaperSolverOptions(**bad)
