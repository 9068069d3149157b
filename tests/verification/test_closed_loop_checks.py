"""The closed-loop checks of the suite: they pass on the paper solver, and each catches its fault."""
import numpy as np
import pandas as pd
import pytest

from verification.cli import main
from verification.tables import closed_loop_table
from verification.rows import read_rows


def _classes(frame):
    rows = frame[(frame["check"] == "closed_loop_agreement") & (frame["quantity"] == "class")]
    return dict(zip(rows["scenario"], rows["detail"].str.split(":").str[0]))


@pytest.fixture(scope="module")
def paper_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("cl")
    code = main(["gate", "--suite", "closed_loop", "--family", "closed_loop_paper", "--out", str(out), "--jobs", "1"])
    return code, out, read_rows(out)


def test_paper_solver_passes_the_closed_loop_checks(paper_run):
    code, out, frame = paper_run
    assert code == 0
    assert set(frame["check"]) == {"closed_loop_safety", "closed_loop_timing", "closed_loop_agreement",
                                   "closed_loop_plans", "closed_loop_gap", "gap_policy", "reference_coverage"}
    assert set(frame["solver"]) == {"paper", "ipopt"}
    assert _classes(frame) == {"cl-fig1": "distinct_local_minima", "cl-fig2a": "agree", "cl-fig2b": "agree",
                               "cl-fig3": "agree"}
    for fig in ("fig1", "fig2a", "fig2b", "fig3"):
        assert (out / "plots" / f"closed_loop_{fig}.png").stat().st_size > 10_000
    assert "Closed loop: the rolling horizon" in (out / "summary.md").read_text()


def test_safety_fails_a_path_through_an_obstacle_between_samples_and_passes_one_around():
    """audit 15, F3: a step over a thin obstacle passed `closed_loop_safety` (judged at the
    samples only); the interval is now a failure, for the gradient and the interior-point
    controller alike, while their paths around a disc the samples see pass."""
    from closed_loop import get_controller, metrics, run_closed_loop
    from tests.closed_loop.test_rolling_horizon import ROUND, THIN, obstacle_on_the_way
    from verification.closed_loop_checks import safety
    for solver in ("paper", "ipopt"):
        for obstacle, passes in ((THIN, False), (ROUND, True)):
            run = run_closed_loop(obstacle_on_the_way(obstacle), get_controller(solver), solver_name=solver)
            out = {m.quantity: m for m in safety(run, metrics(run)).measurements}
            assert out["collisions"].value == 0
            assert (out["crossings_between_samples"].value == 0) == passes, (solver, obstacle)
            if not passes:
                assert "k = 2..3 through obstacle 0" in out["crossings_between_samples"].detail


def test_closed_loop_table_has_one_row_per_run(paper_run):
    table = closed_loop_table(paper_run[2])
    assert len(table) == 8 and list(table["controller"][:2]) == ["paper", "ipopt"]
    assert not table["collision"].any() and (table["min_gamma"] > 0).all()


def test_a_blind_controller_fails_safety_and_agreement(tmp_path):
    code = main(["audit", "--no-plots", "--solver", "tests.closed_loop.plugins:straight_ahead", "--suite", "closed_loop",
                 "--family", "closed_loop_paper", "--out", str(tmp_path), "--jobs", "1"])
    assert code == 1
    frame = read_rows(tmp_path)
    fig1 = frame[(frame["scenario"] == "cl-fig1") & (frame["check"] == "closed_loop_safety")]
    blind = fig1[fig1["solver"] == "tests.closed_loop.plugins:straight_ahead"].set_index("quantity")
    assert blind.loc["min_gamma", "value"] < 0 and not blind.loc["collisions", "passed"]
    assert fig1[fig1["solver"] == "ipopt"]["passed"].all()
    assert _classes(frame)["cl-fig1"] == "audited_failed"   # its plan at the split is not stationary


def test_a_slow_controller_fails_the_real_time_check(tmp_path):
    config = tmp_path / "strict.toml"
    config.write_text("[tolerances]\nrealtime_factor = 1e-9\n")
    out = tmp_path / "out"
    assert main(["gate", "--no-plots", "--suite", "closed_loop", "--family", "closed_loop_paper", "--out", str(out),
                 "--jobs", "1", "--config", str(config)]) == 1
    frame = read_rows(out)
    timing = frame[(frame["check"] == "closed_loop_timing") & (frame["quantity"] == "step_max_s")]
    assert len(timing) == 8 and not timing["passed"].any()
    assert frame[frame["check"] == "closed_loop_safety"]["passed"].all()


def _run(u, x, solver):
    from types import SimpleNamespace
    plans = [SimpleNamespace(k=k) for k in range(len(u))]
    return SimpleNamespace(u=np.asarray(u, dtype=float), x=np.asarray(x, dtype=float), plans=plans, solver=solver,
                           replan_every=1)


def test_equal_decisions_with_a_cost_gap_from_stopping_tolerances_agree():
    """cl-unicycle-000's case: every control and state within agree_state_atol, the closed-loop
    costs 1.1e-5 apart (over closed_loop_cost_rtol): agree, not 'both_failed'."""
    from verification.closed_loop_checks import agreement
    from verification.tolerances import Tolerances
    tol = Tolerances()
    u = np.zeros((4, 2))
    x = np.zeros((5, 3))
    a, r = _run(u + 4e-5, x + 4e-5, "paper"), _run(u, x, "ipopt")
    out = agreement(a, r, {"closed_loop_cost": 0.9608250}, {"closed_loop_cost": 0.9608360}, tol)
    cls = next(m for m in out.measurements if m.quantity == "class")
    assert out.passed and cls.detail.startswith("agree")
    drifted = _run(u + 4e-5, x + np.linspace(0, 10 * tol.agree_state_atol, 5)[:, None], "paper")
    out = agreement(drifted, r, {"closed_loop_cost": 0.9608250}, {"closed_loop_cost": 0.9608360}, tol)
    assert not out.passed and "both_failed" in next(m for m in out.measurements if m.quantity == "class").detail


def test_at_the_split_each_plan_is_judged_on_its_own_ocp():
    """audit 22, F2 (cl-unicycle-002): at the split the two controllers' states differed by
    3.2e-5, and IPOPT's plan, stationary to 1e-10 on its own OCP, was judged on the paper
    controller's: 1.7e-5 > pg_inf, a false reference_failed (and a failing reference_coverage)."""
    import dataclasses
    from types import SimpleNamespace
    from nlp_reference import solve_ipopt
    from ocp import load_bundled
    from paper_solver import solve
    from verification.closed_loop_checks import agreement
    from verification.tolerances import Tolerances
    s = load_bundled("fig3")
    shifted = s.replace(vehicle=dataclasses.replace(s.vehicle, x0=(s.vehicle.x0[0] + 2e-3, s.vehicle.x0[1])))
    mine, theirs = solve(s), solve_ipopt(shifted)
    assert mine.status == theirs.status == "converged"
    runs = []
    for ocp, r, name, offset in ((s, mine, "paper", 0.0), (shifted, theirs, "ipopt", 0.01)):
        plan = SimpleNamespace(k=0, scenario=ocp, u=r.u, fallback=False)
        # the applied controls 0.01 apart: the split at k = 0 (how the runs came to split is not under test)
        runs.append(SimpleNamespace(u=r.u + offset, x=r.x, plans=[plan], solver=name, replan_every=1))
    audited, ref = runs
    out = agreement(audited, ref, {"closed_loop_cost": mine.cost}, {"closed_loop_cost": theirs.cost}, Tolerances())
    cls = next(m for m in out.measurements if m.quantity == "class")
    assert cls.detail.startswith("distinct_local_minima"), cls.detail
    # IPOPT's plan on the other controller's OCP is not stationary: what the check judged before
    from verification import checks
    on_other = checks.kkt_paper(s, "plan", theirs.u, "converged", Tolerances())
    assert not on_other.passed
    # a plan that is wrong for its own OCP still fails there
    wrong = SimpleNamespace(k=0, scenario=shifted, u=np.clip(theirs.u + 0.05, *np.array([shifted.vehicle.u_min,
                                                                                      shifted.vehicle.u_max])),
                            fallback=False)
    bad_ref = SimpleNamespace(u=ref.u, x=ref.x, plans=[wrong], solver="ipopt", replan_every=1)
    out = agreement(audited, bad_ref, {"closed_loop_cost": mine.cost}, {"closed_loop_cost": theirs.cost}, Tolerances())
    assert next(m for m in out.measurements if m.quantity == "class").detail.startswith("reference_failed")


def test_plans_labelled_converged_must_be_stationary_for_their_own_ocp():
    """closed_loop_plans: a controller that optimises once, then replays its shifted plan as
    "converged", fails (audit 10: it passed every other closed-loop check on cl-fig1); the paper
    solver (gradient) and IPOPT (interior point) as controllers pass."""
    from types import SimpleNamespace
    from closed_loop import get_controller, run_closed_loop
    from closed_loop.controller import shifted
    from paper_solver import solve
    from verification.closed_loop_checks import plans
    from verification.families import suite_scenarios
    from verification.tolerances import Tolerances
    scenario = next(s for _, s in suite_scenarios("closed_loop", families=["closed_loop_paper"]) if s.name == "cl-fig1")
    memory = {}

    def lazy(ocp, warm_start=None):
        if "u" not in memory:
            memory["u"] = solve(ocp).u
        else:
            memory["u"] = np.clip(shifted(memory["u"], scenario.closed_loop.replan_every), ocp.u_lower, ocp.u_upper)
        return SimpleNamespace(u=memory["u"], status="converged", nit=1, cost=float("nan"), message="",
                               setup_time_s=0.0)
    out = plans(run_closed_loop(scenario, lazy, solver_name="lazy"), Tolerances())
    false = out.measurements[0]
    assert false.quantity == "false_convergence" and false.value > 0 and not out.passed
    memory.clear()

    def lazy_but_honest(ocp, warm_start=None):         # the same plans, the replayed ones said to be max_iter
        first = "u" not in memory
        reply = lazy(ocp, warm_start)
        reply.status = "converged" if first else "max_iter"
        return reply
    out = plans(run_closed_loop(scenario, lazy_but_honest, solver_name="lazy"), Tolerances())
    by = {m.quantity: m for m in out.measurements}
    assert by["false_convergence"].value == 0 and by["not_converged"].value > 0 and not out.passed
    for name in ("paper", "ipopt"):
        out = plans(run_closed_loop(scenario, get_controller(name), solver_name=name), Tolerances())
        assert out.passed and out.measurements[0].value == 0, out.measurements[0].detail


def test_a_plugins_setup_runs_untimed_before_the_closed_loop():
    """audit 20, D2 in the closed loop: a plugin's first plan paid its per-structure build, timed
    in `step_max_s`, where the built-ins report it apart. Its setup (SLOW_S) now runs first,
    untimed, on a perturbed copy, in a fresh process."""
    from tests.verification import verdict_plugins
    from tests.verification.test_verdict import provenance
    from verification.families import suite_scenarios
    from verification.runner import ClosedLoopContext, _safe_solve
    from verification.task import Task
    from verification.tolerances import Config
    _, s = next(item for item in suite_scenarios("closed_loop", families=["closed_loop_paper"]) if item[1].name == "cl-fig3")
    spec = "tests.verification.verdict_plugins:fast_after_setup"
    task = Task(0, "closed_loop_paper", s, spec, Config(), "closed_loop", provenance())
    context = ClosedLoopContext(task, _safe_solve)
    run = context.run("audited")
    assert max(p.solve_time_s for p in run.plans) < verdict_plugins.SLOW_S    # the setup was not in a plan
    assert all(p.status == "converged" for p in run.plans)                    # nor was any plan u = 0


def test_a_plugins_failed_setup_before_the_closed_loop_fails_its_timing_with_the_reason():
    """audit 21, left open in session 15: the failed pre-run was dropped, and the loop's plans
    were judged as if the set-up had run."""
    from tests.verification.test_verdict import provenance
    from verification.check_registry import _closed_loop_timing
    from verification.families import suite_scenarios
    from verification.runner import ClosedLoopContext, _safe_solve
    from verification.task import Task
    from verification.tolerances import Config
    _, s = next(item for item in suite_scenarios("closed_loop", families=["closed_loop_paper"]) if item[1].name == "cl-fig3")
    outcomes = {}
    for spec in ("tests.verification.verdict_plugins:raising_setup", "tests.verification.verdict_plugins:fast_after_setup"):
        context = ClosedLoopContext(Task(0, "closed_loop_paper", s, spec, Config(), "closed_loop", provenance()), _safe_solve)
        outcomes[spec.rsplit(":")[1]] = _closed_loop_timing(context, "audited")
    failed = {m.quantity: m for m in outcomes["raising_setup"].measurements}["setup_failed"]
    assert not failed.passed and "planted setup failure" in failed.detail and not outcomes["raising_setup"].passed
    assert "setup_failed" not in {m.quantity for m in outcomes["fast_after_setup"].measurements}
    assert outcomes["fast_after_setup"].passed


def test_a_split_whose_cross_solve_fails_is_unconfirmed_not_the_references_failure():
    """Review of audit 24, R9: the closed-loop twin of F3. On cl-fig1 the two controllers part
    (distinct_local_minima, `paper_run`); with the reference's cross solve from the audited plan
    ending max_iter, the audited plan is unconfirmed: audited_failed, not reference_failed."""
    from closed_loop import get_controller, metrics, run_closed_loop
    from ocp import results as st
    from verification.closed_loop_checks import agreement
    from verification.families import suite_scenarios
    from verification.tolerances import Tolerances
    scenario = dict((s.name, s) for _, s in suite_scenarios("closed_loop", families=["closed_loop_paper"]))["cl-fig1"]
    runs = {name: run_closed_loop(scenario, get_controller(name), solver_name=name) for name in ("paper", "ipopt")}
    calls = []

    def cross_fails(name, ocp, warm_start=None):
        calls.append(name)
        return st.failed_result(name, ocp, "planted: no convergence from the audited plan", status=st.MAX_ITER)
    out = agreement(runs["paper"], runs["ipopt"], metrics(runs["paper"]), metrics(runs["ipopt"]), Tolerances(),
                    cross_fails, reference="ipopt", audited_restart="paper")
    cls = next(m for m in out.measurements if m.quantity == "class")
    assert calls == ["ipopt"] and cls.detail.startswith("audited_failed") and not out.passed
