"""The paper solver (Sec. III): known answers, feasibility and monotonicity of every iterate,
convergence on the paper's scenarios, options, limits and warm starts."""
import numpy as np
import pytest

from ocp import Mission, Scenario, Vehicle, bundled_scenarios, evaluate_cost, load_bundled
from ocp.random_scenarios import random_scenario
from paper_solver import PaperSolverOptions, solve

PG_TOL = 1e-5        # issue 2: converged means ||gamma||_inf <= 1e-5
U_ATOL = 1e-6
COST_RTOL = 1e-12


def si_mission1(v_d, u_max=2.1, K=10):
    vehicle = Vehicle("single_integrator", (0.0, 0.0), (-u_max, -u_max), (u_max, u_max))
    return Scenario("m1", K, 1.0, vehicle, Mission("move_along_axis", v_d, (0.02, 0.02)))


def test_mission1_without_obstacles_returns_the_desired_speed():
    r = solve(si_mission1(2.0))
    assert r.status == "converged" and r.success
    np.testing.assert_allclose(r.u, np.tile([2.0, 0.0], (10, 1)), atol=1e-14)
    assert r.cost == 0.0


def test_desired_speed_above_the_bound_sits_at_the_bound():
    s = si_mission1(3.0, u_max=2.1)
    r = solve(s, warm_start=np.zeros((10, 2)))
    assert r.status == "converged"
    np.testing.assert_allclose(r.u[:, 0], 2.1, atol=0)      # exactly at the bound (sat)
    np.testing.assert_allclose(r.u[:, 1], 0.0, atol=U_ATOL)
    assert r.projected_gradient_inf <= 1e-8
    assert r.cost == pytest.approx(10 * 0.02 * 0.9 ** 2, rel=1e-9)


def test_quadratic_case_has_its_closed_form_optimum():
    # Double integrator, Mission 1, no obstacles, bounds inactive: a linear least-squares problem.
    K, T, a1, a2, a_u = 12, 0.5, 0.04, 0.03, 0.01
    v0 = np.array([0.3, -0.4])
    vehicle = Vehicle("double_integrator", (0.0, 0.0), (-50.0, -50.0), (50.0, 50.0), v0=tuple(v0))
    s = Scenario("q", K, T, vehicle, Mission("move_along_axis", 2.0, (a1, a2), control_weight=a_u))
    L = T * np.tril(np.ones((K, K)))           # v(k) = v0 + T sum_{i<k} a(i), k = 1..K
    expected = np.empty((K, 2))
    for axis, (a, target) in enumerate([(a1, 2.0), (a2, 0.0)]):
        lhs = a * L.T @ L + a_u * np.eye(K)
        expected[:, axis] = np.linalg.solve(lhs, a * L.T @ (target - v0[axis] * np.ones(K)))
    r = solve(s, options=PaperSolverOptions(eps=1e-16))   # tight: u is compared at 1e-5
    assert r.status in ("converged", "line_search_failed")  # 1e-16 may be below what J resolves
    assert r.projected_gradient_inf <= 1e-7
    np.testing.assert_allclose(r.u, expected, atol=1e-5)
    assert r.cost == pytest.approx(evaluate_cost(s, expected), rel=1e-9)


@pytest.mark.parametrize("name", bundled_scenarios())
def test_converges_on_every_bundled_paper_scenario(name):
    s = load_bundled(name)
    r = solve(s)
    assert r.status == "converged", r.message
    assert r.projected_gradient_inf <= PG_TOL
    np.testing.assert_allclose(r.cost, evaluate_cost(s, r.u), rtol=COST_RTOL)
    assert r.u.shape == (s.horizon, 2) and r.x.shape == (s.horizon + 1, 2)


@pytest.mark.parametrize("direction", ["fletcher_reeves", "polak_ribiere", "steepest_descent", "scaled",
                                       "variable_metric"])
@pytest.mark.parametrize("seed", range(12))
def test_every_iterate_is_feasible_and_the_cost_never_increases(direction, seed):
    s = random_scenario(seed)
    r = solve(s, options=PaperSolverOptions(direction=direction, record_history=True, max_iter=300))
    h = r.extra["history"]
    assert len(h["cost"]) == r.nit + 1
    assert np.all(np.diff(h["cost"]) <= 0.0)
    lo, hi = s.u_lower, s.u_upper
    assert np.all(h["u"] >= lo) and np.all(h["u"] <= hi)
    costs = [evaluate_cost(s, u) for u in h["u"]]
    np.testing.assert_allclose(costs, h["cost"], rtol=1e-11)


def test_directions_reach_the_same_optimum():
    s = load_bundled("table1-complex-2")
    costs = {d: solve(s, options=PaperSolverOptions(direction=d, max_iter=20000)).cost
             for d in ("fletcher_reeves", "polak_ribiere", "steepest_descent", "scaled", "variable_metric")}
    assert max(costs.values()) - min(costs.values()) <= 1e-8 * max(costs.values())


def test_conjugate_gradients_need_fewer_iterations_than_steepest_descent():
    s = load_bundled("fig1")
    cg = solve(s, options=PaperSolverOptions(direction="fletcher_reeves"))
    sd = solve(s, options=PaperSolverOptions(direction="steepest_descent", max_iter=20000))
    assert cg.nit < sd.nit


@pytest.mark.parametrize("line_search", ["fast", "faithful"])
def test_scaled_directions_need_fewer_iterations_on_fig1(line_search):
    # the scaled version of (22)-(24) (Sec. III-C) on the ill-conditioned fig1: same optimum,
    # fewer iterations than Fletcher-Reeves (measured 87 against 131 with the fast search)
    s = load_bundled("fig1")
    fr = solve(s, options=PaperSolverOptions(line_search=line_search, direction="fletcher_reeves"))
    scaled = solve(s, options=PaperSolverOptions(line_search=line_search, direction="scaled"))
    assert fr.status == scaled.status == "converged"
    assert scaled.nit < fr.nit
    np.testing.assert_allclose(scaled.cost, fr.cost, rtol=1e-8)


def test_variable_metric_with_one_pair_is_the_scaled_direction():
    # the two-loop recursion over one pair, H_0 = s^T y / y^T y, is Shanno's memoryless BFGS of
    # the scaled direction: with the same tests and search the iterates agree to rounding (the
    # recursion may reassociate its sums) as long as no control sits at a bound
    s = random_scenario(2)
    common = dict(restart_b=0.1, ls_eta=0.1, restart_every=10**6, record_history=True)
    vm = solve(s, options=PaperSolverOptions(direction="variable_metric", vm_memory=1, **common))
    scaled = solve(s, options=PaperSolverOptions(direction="scaled", **common))
    first = 20
    assert vm.nit >= first and scaled.nit >= first
    np.testing.assert_allclose(vm.extra["history"]["cost"][:first], scaled.extra["history"]["cost"][:first],
                               rtol=1e-10)
    wrong = solve(s, options=PaperSolverOptions(direction="variable_metric", vm_memory=2, **common))
    assert not np.allclose(wrong.extra["history"]["cost"][:first], scaled.extra["history"]["cost"][:first],
                           rtol=1e-10)                      # two pairs are another metric: the check can fail


def test_variable_metric_keeps_its_memory_where_the_problem_is_ill_conditioned():
    # random_scenario(7), a double integrator: the quasi-Newton direction rightly makes an angle
    # near 90 degrees with -gamma; the conjugate directions' B = 0.1 rejected it, emptying the
    # memory hundreds of times until max_iter (measured 10000 iterations, 949 restarts); the
    # default B keeps it and converges, to Fletcher-Reeves's optimum, in fewer evaluations
    s = random_scenario(7)
    vm = solve(s)
    fr = solve(s, options=PaperSolverOptions(direction="fletcher_reeves"))
    strict = solve(s, options=PaperSolverOptions(restart_b=0.1, max_iter=3000))
    assert vm.status == fr.status == "converged" and vm.extra["restarts"] == 1
    assert vm.nfev < fr.nfev
    np.testing.assert_allclose(vm.cost, fr.cost, rtol=1e-8)
    assert strict.status == "max_iter" and strict.extra["restarts"] > 100


@pytest.mark.parametrize("memory", [1, 3, 20, 60])
def test_variable_metric_memory_sizes_reach_the_same_optimum(memory):
    s = load_bundled("fig1")          # 59 iterations with 20 pairs: the ring of 1 and 3 wraps many times
    r = solve(s, options=PaperSolverOptions(vm_memory=memory))
    fr = solve(s, options=PaperSolverOptions(direction="fletcher_reeves"))
    assert r.status == "converged" and r.projected_gradient_inf <= PG_TOL
    np.testing.assert_allclose(r.cost, fr.cost, rtol=1e-8)


@pytest.mark.parametrize("field,value", [("vm_memory", 0), ("vm_memory", 2.5), ("restart_b", 0.0), ("ls_eta", 1e-5)])
def test_bad_variable_metric_options_are_refused(field, value):
    with pytest.raises(ValueError, match=field):
        PaperSolverOptions(**{field: value})


def test_direction_dependent_defaults_follow_the_direction():
    vm, fr = PaperSolverOptions(), PaperSolverOptions(direction="fletcher_reeves")
    assert (vm.negativity_b, vm.wolfe_eta, vm.restart_period(40)) == (1e-6, 0.9, 2 ** 62)
    assert (fr.negativity_b, fr.wolfe_eta, fr.restart_period(40)) == (0.1, 0.1, 40)
    given = PaperSolverOptions(restart_b=0.2, ls_eta=0.5, restart_every=7)
    assert (given.negativity_b, given.wolfe_eta, given.restart_period(40)) == (0.2, 0.5, 7)


def test_iteration_limit_returns_the_iterate_with_status():
    s = load_bundled("fig1")
    r = solve(s, options=PaperSolverOptions(max_iter=3))
    assert r.status == "max_iter" and r.nit == 3 and not r.success
    assert np.all(r.u <= s.u_upper) and np.all(r.u >= s.u_lower)
    assert r.cost == pytest.approx(evaluate_cost(s, r.u), rel=COST_RTOL)


def test_options_reused_or_replaced_give_what_they_say():
    # the entry point's arguments are cached on each (frozen) options object: a reused object gives
    # the same solve, a replaced one its own, and equality and repr see only the fields
    from dataclasses import replace
    s = load_bundled("fig1")
    options = PaperSolverOptions(max_iter=3)
    first, again = solve(s, options=options), solve(s, options=options)
    assert first.nit == again.nit == 3 and np.array_equal(first.u, again.u)
    longer = replace(options, max_iter=5)
    assert solve(s, options=longer).nit == 5 and solve(s, options=options).nit == 3
    faithful = replace(options, line_search="faithful")
    assert solve(s, options=faithful).nfev > first.nfev     # its own search, not the fast one's arguments
    assert options == PaperSolverOptions(max_iter=3) and "_kernel" not in repr(options)


def test_time_limit_returns_a_feasible_best_iterate():
    s = random_scenario(7)   # a slow, ill-conditioned case (double integrator, Mission 2)
    r = solve(s, options=PaperSolverOptions(time_limit_s=1e-4, max_iter=100000))
    assert r.status == "time_limit"
    assert np.all(r.u <= s.u_upper) and np.all(r.u >= s.u_lower)
    start = solve(s, options=PaperSolverOptions(max_iter=0))
    assert r.cost <= start.cost


def test_warm_start_at_the_optimum_stays_there():
    s = load_bundled("fig3")
    first = solve(s)
    again = solve(s, warm_start=first.u)
    assert again.nit <= 1
    np.testing.assert_allclose(again.u, first.u, atol=1e-6)


def test_infeasible_warm_start_is_projected_and_bad_shapes_refused():
    s = si_mission1(2.0)
    r = solve(s, warm_start=np.full((10, 2), 9.0))
    assert np.all(r.u <= 2.1)
    with pytest.raises(ValueError, match="warm_start has shape"):
        solve(s, warm_start=np.zeros((9, 2)))
    with pytest.raises(ValueError, match="non-finite"):
        solve(s, warm_start=np.full((10, 2), np.nan))


@pytest.mark.parametrize("field,value", [("direction", "newton"), ("eps", 0.0), ("max_iter", -1),
                                         ("restart_b", 1.5), ("ls_max_evals", 1), ("time_limit_s", -1.0),
                                         ("restart_every", 0), ("max_iter", 2 ** 63), ("ls_max_evals", 2 ** 64),
                                         ("restart_every", 2 ** 63), ("vm_memory", 2 ** 63)])
def test_bad_options_name_the_field(field, value):
    with pytest.raises(ValueError, match=field):
        PaperSolverOptions(**{field: value})


def test_unknown_option_is_an_error():
    with pytest.raises(TypeError):
        PaperSolverOptions(tolerance=1e-3)


def test_result_has_every_field():
    s = load_bundled("fig3")
    r = solve(s)
    for name in ("u", "x", "cost", "status", "success", "nit", "nfev", "njev", "solve_time_s",
                 "setup_time_s", "projected_gradient_inf", "message"):
        assert hasattr(r, name)
    d = r.to_json_dict()
    assert {"solver", "status", "success", "cost", "u", "x", "iterations", "solve_time_s",
            "projected_gradient_inf"} <= set(d)
    assert np.asarray(d["x"]).shape == (s.horizon + 1, 2)


def test_the_result_is_built_with_each_value_in_its_own_field():
    """`_run` builds its SolveResult positionally (half the instructions of keywords): a field
    added or moved in ocp.results must not shift the values into other fields."""
    from dataclasses import fields
    s = load_bundled("table1-complex-1")
    r = solve(s)
    assert [f.name for f in fields(r)] == ["solver", "status", "u", "x", "cost", "nit", "nfev", "njev",
                                           "solve_time_s", "setup_time_s", "message",
                                           "projected_gradient_inf", "lam_dyn", "lam_u", "extra"]
    assert (r.solver, r.status, r.u.shape, r.x.shape) == ("paper", "converged", (20, 2), (21, 2))
    assert r.nfev >= r.nit > 0 and r.njev > 0 and r.message == f"exit after {r.nit} iterations"
    assert 0 < r.solve_time_s < 1 and 0 < r.projected_gradient_inf < 1e-4
    assert r.lam_dyn is None and r.lam_u is None and set(r.extra) == {"pg_inner", "restarts", "symmetry_probes"}
    assert r.cost == pytest.approx(evaluate_cost(s, r.u), rel=1e-12)


def test_a_pair_without_curvature_leaves_a_full_memory_as_it_was():
    # the ring holds M pairs; a step with s^T y <= 0 is not stored, and must not overwrite the
    # oldest pair either (its slot is the next one to write); a step with curvature replaces it
    from numba import njit
    from paper_solver.algorithm import _variable_metric_direction, flat_views

    @njit
    def direction_of(lower, upper, u, u_prev, gamma, gamma_prev, memory):
        d = np.zeros_like(gamma)
        ok = _variable_metric_direction(lower, upper, flat_views(u, u_prev, gamma, gamma_prev, d), memory)
        return ok, d

    def memory_of(K, m, M):   # empty: (S, Y, rho, coef, [pairs held, next slot])
        return (np.zeros((M, K * m)), np.zeros((M, K * m)), np.zeros(M), np.zeros(M), np.zeros(2, dtype=np.int64))

    K, m, M = 4, 2, 3
    lower, upper = np.full(m, -10.0), np.full(m, 10.0)
    rng = np.random.default_rng(5)
    memory = memory_of(K, m, M)
    u_prev = np.zeros((K, m))
    for _ in range(M):                                   # fill the ring with pairs of curvature 2
        u = rng.uniform(-1, 1, (K, m))
        gamma = rng.normal(size=(K, m))
        assert direction_of(lower, upper, u, u_prev, gamma, gamma - 2.0 * (u - u_prev), memory)[0]
    held = [a.copy() for a in memory]
    assert held[4][0] == M
    u = rng.uniform(-1, 1, (K, m))
    gamma = rng.normal(size=(K, m))
    ok, d = direction_of(lower, upper, u, u_prev, gamma, gamma + 2.0 * (u - u_prev), memory)   # s^T y < 0
    S, Y, rho, _work, state = range(5)
    assert ok and all(np.array_equal(held[i], memory[i]) for i in (S, Y, rho, state))
    assert float(np.sum(d * gamma)) < 0.0                 # still a descent direction from the pairs held
    ok, _ = direction_of(lower, upper, u, u_prev, gamma, gamma - 2.0 * (u - u_prev), memory)
    assert ok and not np.array_equal(held[S], memory[S])  # a pair with curvature replaces the oldest


def test_a_huge_memory_is_allocated_only_as_far_as_the_iterations_can_fill_it():
    # vm_memory=1e12 allocated in full was a MemoryError (audit); no more than max_iter + 1 pairs
    # can ever be stored, so that many are allocated, and the solve is the one of that memory
    s = load_bundled("table1-complex-2")
    huge = solve(s, options=PaperSolverOptions(vm_memory=10**12, max_iter=8))
    same = solve(s, options=PaperSolverOptions(vm_memory=9, max_iter=8))
    assert huge.nit == same.nit == 8 and huge.cost == same.cost


@pytest.mark.parametrize("faithful", [False, True], ids=["fast", "faithful"])
def test_an_iteration_refuses_a_work_buffer_shorter_than_its_arrays(faithful):
    # both iterations carve their arrays from the caller's buffer as borrowed views: one element
    # short would let them run past its end, so the entry point refuses it
    from paper_solver import FAITHFUL
    from paper_solver import algorithm as alg
    from paper_solver.problem_data import pack, tag_of
    from paper_solver.solver import _DEFAULT_OPTIONS, _NO_HISTORIES
    o = FAITHFUL if faithful else _DEFAULT_OPTIONS
    entry = alg.solve_faithful_packed if faithful else alg.solve_fast_packed
    s = load_bundled("table1-complex-2")
    packed = pack(s)
    K, m, n = s.horizon, s.control_dim, len(packed[3])
    head, tail = o._kernel_options
    size = alg.workspace_size(K, m, n, o._pairs)
    for length, fails in ((size - 1, True), (size, False)):
        u, x, work = np.empty((K, m)), np.empty((K + 1, n)), np.full(length, np.nan)
        args = (tag_of(s), packed, u, x, work, True, *head, o.restart_period(m * K), *tail, np.inf, *_NO_HISTORIES)
        if fails:
            with pytest.raises(ValueError, match="work buffer is shorter"):
                entry(*args)
        else:   # a buffer full of NaN: every array the iteration reads first is zeroed or written
            assert entry(*args)[0] == alg.EXIT_CONVERGED
            assert np.array_equal(u, solve(s, options=o).u)


def test_a_fortran_ordered_warm_start_gives_the_answer_of_a_c_ordered_one():
    # the kernels read u through views that assume C order: a Fortran-ordered warm start (a
    # transposed array, say) must be laid out again, not read in the wrong order
    s = load_bundled("table1-complex-2")
    u0 = solve(s, options=PaperSolverOptions(max_iter=3)).u
    c_order = solve(s, warm_start=u0)
    f_order = solve(s, warm_start=np.asfortranarray(u0))
    assert np.asfortranarray(u0).flags.f_contiguous and not np.asfortranarray(u0).flags.c_contiguous
    assert np.array_equal(c_order.u, f_order.u) and c_order.cost == f_order.cost and c_order.nit == f_order.nit


def test_packed_numbers_shorter_than_their_layout_are_refused():
    # the problem data are views of the packed numbers without bounds checks: a layout longer
    # than the array (a model's pack gone wrong) must be an error, not reads past its end
    from paper_solver import algorithm as alg
    from paper_solver.problem_data import pack, tag_of
    s = load_bundled("table1-complex-2")
    packed = pack(s)
    short = packed[:-1] + (packed[-1][:-1].copy(),)
    K, m, n = s.horizon, s.control_dim, len(packed[3])
    x, lam, g, gamma = np.empty((K + 1, n)), np.empty((K + 1, n)), np.empty((K, m)), np.empty((K, m))
    u = solve(s).u
    with pytest.raises(ValueError, match="shorter than their layout"):
        alg.gradient_packed(tag_of(s), short, u, x, lam, g, gamma)
    assert np.isfinite(alg.gradient_packed(tag_of(s), packed, u, x, lam, g, gamma))


def test_options_of_other_number_types_compile_nothing_and_solve_alike():
    # an int where a float is expected (initial_step=1, time_limit_s=10) or a NumPy integer made
    # numba compile another entry point, 16 s inside the solve's own time limit: it returned
    # "time_limit" after 0 iterations. The options reach the kernels as the types compiled for.
    from paper_solver import algorithm as alg
    s = load_bundled("table1-complex-2")
    floats = solve(s, options=PaperSolverOptions(initial_step=1.0, time_limit_s=10.0, max_iter=500))
    compiled = len(alg.solve_fast_packed.signatures)
    others = PaperSolverOptions(initial_step=1, time_limit_s=10, max_iter=np.int64(500), ls_max_evals=np.int64(40),
                                ls_c1=np.float32(1e-4), vm_memory=np.int64(20))
    r = solve(s, options=others)
    solve(s, options=PaperSolverOptions(time_limit_s=np.float32(10), eps=np.float32(1e-10)))  # float32 + float: float32
    faithful = PaperSolverOptions(direction="fletcher_reeves", line_search="faithful", restart_every=5.0,
                                  ls_max_evals=np.int64(40))
    solve(s, options=PaperSolverOptions(direction="fletcher_reeves", line_search="faithful", restart_every=5))
    faithful_signatures = len(alg.solve_faithful_packed.signatures)
    solve(s, options=faithful)
    assert len(alg.solve_fast_packed.signatures) == compiled
    assert len(alg.solve_faithful_packed.signatures) == faithful_signatures
    assert r.status == floats.status == "converged"
    assert np.array_equal(r.u, floats.u) and r.nit == floats.nit


@pytest.mark.parametrize("model", ["single_integrator", "double_integrator", "unicycle", "bicycle"])
def test_the_compiled_entry_called_directly_gives_the_dispatchers_answer(model):
    # `_run` calls the compiled entry point numba's dispatcher chose on the first call, without
    # typing the arguments again: the same answer as the dispatcher's, cold and warm started
    from paper_solver import algorithm as alg
    from paper_solver import solver
    s = random_scenario(31, model=model, n_obstacles=2, horizon=12)
    first = solve(s)                                   # through the dispatcher, or the entry found before
    packed = solver.pack(s)
    key = (alg.solve_fast_packed, solver.tag_of(s), len(packed[2]), len(packed[3]), len(packed[4]))
    assert type(solver._ENTRIES[key]).__name__ == "builtin_function_or_method"   # the compiled wrapper itself
    del solver._ENTRIES[key]
    by_dispatcher = solve(s)
    direct = solve(s)
    assert key in solver._ENTRIES
    for r in (first, direct):
        assert np.array_equal(r.u, by_dispatcher.u) and r.cost == by_dispatcher.cost and r.nit == by_dispatcher.nit
    warm = by_dispatcher.u * 0.5
    assert np.array_equal(solve(s, warm_start=warm).u, solve(s, warm_start=warm).u)
