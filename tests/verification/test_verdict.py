"""Sound verdicts (issue 12, SPEC §4.1): the demonstrations of a gamed or wrongly failed audit,
each as a test, and the pieces that prevent them (best-known optimum, gap policy, perturbed
timing, multiplier-aware KKT, second order on the critical cone, cross-solve statuses)."""
import json
from dataclasses import replace

import numpy as np
import pandas as pd
import pytest

from nlp_reference import solve_ipopt
from ocp import Mission, Obstacle, Scenario, SolveResult, Vehicle
from paper_solver import solve
from verification import best_known, checks
from verification.agreement import agreement
from verification.cli import main
from verification.families import suite_scenarios
from verification.policy import COVERAGE_CHECK, POLICY_CHECK, gate_failures, inconclusive, with_policy
from verification.rows import make_row, read_rows, to_frame
from verification.runner import Task, evaluate, provenance
from verification.timing import perturbed_copy
from verification.tolerances import Config, GapPolicy, Tolerances

TOL = Tolerances()
PAPER = {s.name: s for _, s in suite_scenarios("paper")}


def _saddle_scenario() -> Scenario:
    """Mission 1 towards a disc dead ahead, the lateral control boxed to [0, 2.1]: the desired
    motion u = (v_d, 0) is stationary (zero lateral gradient by symmetry) with every lateral
    control at its lower bound and a zero multiplier; passing the disc on the + side is lower."""
    return Scenario(name="weak-saddle", horizon=12, dt=1.0,
                    vehicle=Vehicle(model="single_integrator", x0=(0.0, 0.0), u_min=(-2.1, 0.0), u_max=(2.1, 2.1)),
                    mission=Mission(type="move_along_axis", desired_speed=2.0, weights=(0.02, 0.02)),
                    obstacles=(Obstacle(shape="disc", center=(12.0, 0.0), velocity=(0.0, 0.0), radii=(2.0, 2.0)),))


# -- KKT for any u -------------------------------------------------------------------------------

def test_ipopts_own_answer_passes_kkt_paper_wherever_it_converged():
    judged = 0
    strict = replace(TOL, active=1e-8, active_product=0.0)   # activity by distance alone, as before
    strict_failures = 0
    for s in PAPER.values():
        r = solve_ipopt(s)
        if r.status != "converged":
            continue
        judged += 1
        assert checks.kkt_paper(s, "ipopt", r.u, r.status, TOL).passed, s.name
        strict_failures += not checks.kkt_paper(s, "ipopt", r.u, r.status, strict).passed
    assert judged >= 12
    assert strict_failures >= 1   # the interior-point offset is real: a distance-only test rejects it


def test_a_bound_violated_by_1e_9_is_caught():
    s = PAPER["table1-complex-2"]
    r = solve(s)
    assert checks.kkt_paper(s, "paper", r.u, r.status, TOL).passed
    u = r.u.copy()
    k, i = np.unravel_index(np.argmax(u), u.shape)
    u[k, i] = s.u_upper[k, i] + 1e-9
    out = checks.kkt_paper(s, "paper", u, "converged", TOL)
    violation = next(m for m in out.measurements if m.quantity == "bound_violation")
    assert not violation.passed and violation.value == pytest.approx(1e-9, rel=1e-3)


def test_a_control_near_a_bound_pushed_inwards_counts_as_free():
    s = PAPER["table1-complex-2"]
    r = solve(s)
    g = np.zeros_like(r.u)
    g[0, 0] = 1e-3   # points into the box at the upper bound: the bound does not hold it
    u = r.u.copy()
    u[0, 0] = s.u_upper[0, 0] - 1e-9
    at_upper, at_lower = checks.active_set(s, u, g, TOL)
    assert not at_upper[0, 0] and not at_lower[0, 0]
    g[0, 0] = -1e-3
    assert checks.active_set(s, u, g, TOL)[0][0, 0]


# -- second order on the critical cone -----------------------------------------------------------

def test_a_saddle_along_a_weakly_active_bound_fails_second_order():
    s = _saddle_scenario()
    from tests.verification.verdict_plugins import axis_only
    u = axis_only(s).u
    assert np.all(u[:, 1] == 0.0)                                      # every lateral control at its bound
    assert checks.kkt_paper(s, "saddle", u, "converged", TOL).passed  # and stationary
    assert not checks.second_order(s, "saddle", u, TOL).passed
    # the old rule, the Hessian on the controls strictly inside the box only, misses it
    from nlp_reference.symbolic import single_shooting
    H = single_shooting(s).hessian(u)
    inside = ((u > s.u_lower + 1e-8) & (u < s.u_upper - 1e-8)).reshape(-1)
    assert np.linalg.eigvalsh(H[np.ix_(inside, inside)])[0] > 0


def test_the_cone_search_finds_a_weakly_active_control_whose_own_curvature_is_negative():
    """Audit 24 F8, at the matrix: three controls weakly active at their lower bounds (d >= 0); the
    clipped negative eigenvectors gave +0.091 (a pass), moving control 2 alone into the box has
    curvature -0.625. Beyond the exact faces, the refined search finds it too."""
    H = np.array([[1.171, 0.382, 1.56], [0.382, -0.625, 0.485], [1.56, 0.485, 0.489]])
    found, how = checks._cone_curvature(H, np.ones(3, bool), np.ones(3), TOL)
    assert found == pytest.approx(-0.625) and "faces" in how
    rng = np.random.default_rng(0)   # beyond _EXACT_FACES weakly active controls: the refined search
    Q = np.linalg.qr(rng.normal(size=(9, 9)))[0]
    big = Q @ np.diag(np.linspace(0.5, 2.0, 9)) @ Q.T
    big[4, :] *= 0.1
    big[:, 4] *= 0.1
    big[4, 4] = -0.3                          # control 4 alone into the box: negative curvature
    found, how = checks._cone_curvature(big, np.ones(9, bool), np.ones(9), TOL)
    assert found <= -0.3 and "critical cone (9 weakly active" in how
    assert checks._cone_curvature(np.eye(9), np.ones(9, bool), np.ones(9), TOL)[0] == pytest.approx(1.0)


def test_beyond_the_exact_faces_the_refined_search_finds_what_its_starts_miss(monkeypatch):
    """Review of audit 24, R8: perturbed Horn matrices (copositive, not PSD, plus noise) on 7-9
    weakly active controls: the exact minimum over the cone (`_faces`) is negative where no start
    alone shows it; the projected-gradient refinement finds it, and without it the check passes."""
    horn = np.array([[1, -1, 1, 1, -1], [-1, 1, -1, 1, 1], [1, -1, 1, -1, 1], [1, 1, -1, 1, -1], [-1, 1, 1, -1, 1]], float)
    rng = np.random.default_rng(3)
    found_by_refinement = 0
    for _ in range(400):
        n = int(rng.integers(7, 10))
        H = np.eye(n) * rng.uniform(0.5, 2)
        H[:5, :5] = horn
        E = rng.normal(size=(n, n)) * 0.03
        H += E + E.T
        sign = np.ones(n)
        scale = max(1.0, np.abs(np.linalg.eigvalsh(H)).max())
        exact = min(float(d @ H @ d / (d @ d)) for d in checks._faces(H, sign))
        if exact >= -1e-3 * scale:
            continue
        found, _ = checks._cone_curvature(H, np.ones(n, bool), sign, TOL)
        assert found < -TOL.hessian * scale            # every negative cone is found
        with monkeypatch.context() as m:
            m.setattr(checks, "_refined", lambda Hk, s, d, step: d)
            unrefined, _ = checks._cone_curvature(H, np.ones(n, bool), sign, TOL)
        found_by_refinement += unrefined >= -TOL.hessian * scale
        if found_by_refinement >= 3:
            break
    assert found_by_refinement >= 3


def test_a_saddle_along_nineteen_weakly_active_bounds_fails_second_order():
    """Audit 24 F8, a scenario: lateral speed in [0, 2.1], three discs on the axis, u the best path
    along the axis (every lateral control at its lower bound, its gradient exactly 0). kkt_paper
    passes; moving a lateral control into the box lowers J (a saddle), so second order fails."""
    from ocp import evaluate_cost
    disc = lambda c, r: Obstacle("disc", center=c, velocity=(0.0, 0.0), radii=(r, r))   # noqa: E731
    mission = Mission("follow_trajectory", 2.0, (0.11511750756077277, 0.1011026728345638))
    obstacles = (disc((14.10472440968505, 0.0), 1.3041690538755317), disc((3.032192618880302, 0.0), 1.3403690693862609),
                 disc((25.100263714630152, 0.0), 2.369922188373301))
    box = lambda hi: Vehicle("single_integrator", (0.0, 0.0), (-2.1, 0.0), (2.1, hi))   # noqa: E731
    u = solve(Scenario("pinned", 19, 1.0, box(0.0), mission, obstacles)).u
    s = Scenario("lateral-lower-bound-0", 19, 1.0, box(2.1), mission, obstacles)
    assert checks.kkt_paper(s, "axis", u, "converged", TOL).passed
    out = checks.second_order(s, "axis", u, TOL)
    assert not out.passed and "19 weakly active" in out.measurements[0].detail
    moved = u.copy()
    moved[0, 1] += 0.1                         # into the box: feasible, and J decreases
    assert evaluate_cost(s, moved) < evaluate_cost(s, u) - 1e-3


def test_the_interior_point_minimum_of_the_saddle_scenario_is_lower_and_passes():
    s = _saddle_scenario()
    from ocp import evaluate_cost
    from tests.verification.verdict_plugins import axis_only
    r = solve_ipopt(s)
    assert r.status == "converged"
    assert checks.kkt_paper(s, "ipopt", r.u, r.status, TOL).passed
    assert checks.second_order(s, "ipopt", r.u, TOL).passed
    assert evaluate_cost(s, r.u) < evaluate_cost(s, axis_only(s).u) - 0.1


# -- cross-solve statuses ------------------------------------------------------------------------

def test_a_failed_cross_solve_is_not_staying():
    s = PAPER["fig1"]
    audited, ref = solve(s), solve_ipopt(s)

    def failing(name, scenario, warm_start=None):   # every cross solve raises inside the backend
        u = warm_start.u if isinstance(warm_start, SolveResult) else np.asarray(warm_start)
        return SolveResult(solver=name, status="error", u=np.asarray(u), x=np.zeros((s.horizon + 1, s.state_dim)),
                           cost=float("nan"), message="planted failure")

    out = agreement(s, audited, ref, True, True, TOL, reference="ipopt", audited_restart="paper", solve=failing)
    cls = next(m for m in out.measurements if m.quantity == "class")
    assert cls.detail in ("audited_failed", "reference_failed") and not out.passed
    cross = next(m for m in out.measurements if m.quantity == "cross_reference_from_audited")
    assert not cross.passed and "error" in cross.detail


# -- the best-known optimum ----------------------------------------------------------------------

def test_homotopy_starts_one_per_class_up_to_the_limit():
    s = PAPER["table1-complex-5"]
    met = best_known.met_obstacles(s, best_known._desired_path(s))
    starts = best_known.homotopy_starts(s, 32)
    assert len(starts) == 2 ** len(met) <= 32
    assert len({label for label, _ in starts}) == len(starts)
    sampled = [label for label, _ in best_known.homotopy_starts(s, 4)]   # a seeded sample
    assert len(sampled) == 4 and sampled == [label for label, _ in best_known.homotopy_starts(s, 4)]
    for _, start in starts:   # each start bends the path to its side of every met obstacle
        assert start.u.shape == (s.horizon, s.control_dim) and start.x.shape == (s.horizon + 1, s.state_dim)
        assert np.all(start.u <= s.u_upper) and np.all(start.u >= s.u_lower)


def test_the_best_known_optimum_beats_a_single_start_where_one_exists():
    s = PAPER["fig2a"]
    ref = solve_ipopt(s)

    def run(name, scenario, warm_start=None):
        return solve_ipopt(scenario, warm_start=warm_start)

    entry = best_known.search(s, Config(), run, ref, True)
    assert entry["starts"] > 1 and entry["verified"] >= 2
    assert entry["J_best"] < ref.cost * (1 - 1e-3)   # a lower verified minimum than the desired-motion start's
    assert best_known.gap(ref.cost, entry["J_best"]) > 1e-3


def test_gap_rows_are_judged_only_for_the_audited_solver():
    entry = dict(J_best=1.0, source="x", starts=3, verified=2, u_best=None)
    outs = best_known.outcomes(entry, "mine", 1.5, True, "ipopt", 1.2, Config())
    by_solver = {o.solver: o for o in outs if o.check == "optimality_gap"}
    assert not by_solver["mine"].passed and by_solver["mine"].measurements[0].value == pytest.approx(0.5)
    assert by_solver["ipopt"].passed and np.isinf(by_solver["ipopt"].measurements[0].tolerance)
    # a verified audited answer below every reference start is the best known: gap 0
    outs = best_known.outcomes(entry, "mine", 0.5, True, "ipopt", 1.2, Config())
    assert {o.solver: o for o in outs}["mine"].measurements[0].value == 0.0
    # nothing verified: inconclusive, not a failure
    entry = dict(J_best=float("nan"), source="nothing verified", starts=3, verified=0, u_best=None)
    outs = best_known.outcomes(entry, "mine", 1.5, False, "ipopt", 1.2, Config())
    assert all(o.passed for o in outs) and "inconclusive" in outs[1].measurements[0].detail


# -- the gap policy ------------------------------------------------------------------------------

def _gap_frame(audited_gaps, reference_gaps, tolerance=1e-3):
    info = dict(suite="t", family="f", index=0, model="m", mission="x", p=2, K=5, n_obstacles=1,
                git_rev="r", versions="v", machine="h")
    rows = []
    for i, (a, r) in enumerate(zip(audited_gaps, reference_gaps)):
        info.update(scenario=f"s{i}", index=i)
        rows.append(make_row(info, solver="mine", check="optimality_gap", quantity="gap", value=a,
                             tolerance=tolerance, passed=a <= tolerance))
        rows.append(make_row(info, solver="ipopt", check="optimality_gap", quantity="gap", value=r,
                             tolerance=float("inf"), passed=True))
    return to_frame(rows)


def test_the_gap_policy_allows_a_share_and_the_references_own_misses():
    policy = GapPolicy(tolerance=1e-3, share=0.15, share_margin=0.05)
    ok = with_policy(_gap_frame([0.1] + [0.0] * 9, [0.0] * 10), policy)     # 10 % over
    assert not gate_failures(ok).any()
    bad = with_policy(_gap_frame([0.1] * 2 + [0.0] * 8, [0.0] * 10), policy)  # 20 % over
    row = bad[bad["check"] == POLICY_CHECK].iloc[0]
    assert not row["passed"] and gate_failures(bad).sum() == 1 and "s0 (+0.1)" in row["detail"]
    # where the reference itself misses on half the scenarios, the audited may too (plus the margin)
    hard = with_policy(_gap_frame([0.1] * 5 + [0.0] * 5, [0.1] * 5 + [0.0] * 5), policy)
    assert not gate_failures(hard).any()
    assert with_policy(hard, policy)["check"].eq(POLICY_CHECK).sum() == 1   # recomputed, not appended twice


def test_the_sign_test_counts_the_scenarios_where_exactly_one_solver_missed():
    from math import comb
    from verification.policy import sign_test_p
    assert sign_test_p(0, 5) == 1.0 and sign_test_p(3, 0) == 0.125 and sign_test_p(4, 0) == 0.0625
    assert sign_test_p(5, 1) == (comb(6, 5) + 1) / 64 and sign_test_p(0, 0) == 1.0
    assert 0 < sign_test_p(3000, 2000) < 1e-40        # big counts: exact integers, no overflow


def _with_best_known(frame, own_wins=()):
    """`frame` with the best_known rows of its scenarios: J_best 1.0, and J_reference_best (the
    reference's best over its own starts) 1.0 too, or 1.5 on `own_wins` (the audited answer set
    the best known there)."""
    extra = []
    for _, row in frame.drop_duplicates("index").iterrows():
        info = {k: row[k] for k in ("suite", "family", "scenario", "index", "model", "mission", "p", "K",
                                    "n_obstacles", "git_rev", "versions", "machine")}
        for quantity, value in (("J_best", 1.0), ("J_reference_best", 1.5 if row["scenario"] in own_wins else 1.0)):
            extra.append(make_row(info, solver="best_known", check="best_known", quantity=quantity, value=value,
                                  tolerance=float("inf"), passed=True))
    return pd.concat([frame, to_frame(extra)], ignore_index=True)


def test_the_margin_doubles_where_a_sign_test_finds_the_extra_misses_chance():
    """audit 22, F1: on 36 scenarios where IPOPT misses 6, the correct paper solver missed 8 (two
    alone) on three seeds in twelve, and failed: the margin 0.05 was 1.8 scenarios. Two alone
    against none (p = 0.25) now allow twice the margin; four alone (p = 0.0625 < 0.1) do not, and
    the worst-minimum fault's 15 of 36 fails. Bounded: never more than twice the margin, so tiny
    suites and a solver's own better minima gain no more (the review of the change)."""
    policy = GapPolicy(tolerance=1e-3, share=0.15, share_margin=0.05)

    def verdict(audited, ref, own_wins=(), frame=None):
        judged = with_policy(_with_best_known(_gap_frame(audited, ref)) if frame is None else frame, policy)
        return judged[judged["check"] == POLICY_CHECK].iloc[0]
    ref = [0.1] * 6 + [0.0] * 30
    two_alone = verdict([0.1] * 8 + [0.0] * 28, ref)
    assert two_alone["passed"] and two_alone["tolerance"] == pytest.approx(6 / 36 + 0.1)
    assert "2 misses of this solver alone against 0" in two_alone["detail"], two_alone["detail"]
    four_alone = verdict([0.1] * 10 + [0.0] * 26, ref)
    assert not four_alone["passed"] and four_alone["tolerance"] == pytest.approx(6 / 36 + 0.05)
    # the reference alone missed one the audited solver found: four alone against one pass (p 0.19) ...
    one_each = [0.1] * 5 + [0.0] + [0.1] * 4 + [0.0] * 26
    assert verdict(one_each, ref)["passed"]
    # ... but not where the audited answer itself set the best known there (its own win)
    framed = _with_best_known(_gap_frame(one_each, ref), own_wins={"s5"})
    assert not verdict(None, None, frame=framed)["passed"]
    assert not verdict([0.1] * 15 + [0.0] * 21, ref)["passed"]              # the worst minimum's 15
    # tiny suites: the reference misses one of three, the audited solver all three
    assert not verdict([0.1] * 3, [0.1, 0.0, 0.0])["passed"]
    assert not verdict([0.1] * 4 + [0.0] * 6, [0.1] + [0.0] * 9)["passed"]
    # where the reference never misses, the named share alone: one miss fails a one-scenario audit
    assert not verdict([0.1], [0.0])["passed"]
    # nor where the reference's own search verified nothing (J_reference_best NaN)
    framed = _with_best_known(_gap_frame(one_each, ref))
    framed.loc[(framed["quantity"] == "J_reference_best") & (framed["scenario"] == "s5"), "value"] = float("nan")
    assert not verdict(None, None, frame=framed)["passed"]
    # a NaN gap of the reference is no miss of its own
    nan_ref = [float("nan")] * 3 + [0.0] * 17
    assert not verdict([0.0] * 3 + [0.1] * 8 + [0.0] * 9, nan_ref)["passed"]


def test_the_audited_solvers_own_better_minima_do_not_raise_the_references_share():
    """Audit 24 F5: where the audited answer set the best known below the reference's own best,
    the reference's "miss" there raised the share the audited solver is allowed, so its own
    better minima bought it misses elsewhere. The reference's gap there is measured against its
    own best: no miss."""
    policy = GapPolicy(tolerance=1e-3, share=0.15, share_margin=0.05)
    audited = [0.0] * 4 + [0.1] * 5 + [0.0] * 11       # 5 of 20 over
    ref = [0.1] * 4 + [0.0] * 16                         # over on the 4 where the audited solver is best
    wins = with_policy(_with_best_known(_gap_frame(audited, ref), own_wins={"s0", "s1", "s2", "s3"}), policy)
    row = wins[wins["check"] == POLICY_CHECK].iloc[0]
    assert not row["passed"] and row["tolerance"] == 0.15, row["detail"]
    # the same misses where the best known is the reference's own widen the share, as before
    own = with_policy(_with_best_known(_gap_frame(audited, ref)), policy)
    row = own[own["check"] == POLICY_CHECK].iloc[0]
    assert row["passed"] and row["tolerance"] == pytest.approx(4 / 20 + 0.1)


def test_the_reference_of_another_solvers_tasks_does_not_widen_the_allowed_share():
    """Review of audit 22, F4: in one frame with two audited solvers, the reference's misses in
    B's tasks (where B found better minima) widened A's allowance."""
    policy = GapPolicy(tolerance=1e-3, share=0.15, share_margin=0.05)
    a = _gap_frame([0.0] * 10 + [0.1] * 10, [0.0] * 20).replace({"solver": {"mine": "A"}})
    b = _gap_frame([0.0] * 20, [0.1] * 10 + [0.0] * 10).replace({"solver": {"mine": "B"}})
    b["index"] += 100
    judged = with_policy(pd.concat([a, b], ignore_index=True), policy)
    rows = judged[judged["check"] == POLICY_CHECK].set_index("solver")
    assert not rows.loc["A", "passed"] and rows.loc["A", "tolerance"] == 0.15 and rows.loc["B", "passed"]


def test_the_references_unverified_answers_do_not_widen_the_allowed_share():
    # the reference "misses" on half the scenarios, but there its own answer failed kkt_ipopt (IPOPT
    # stopped at max_iter on a saddle): no evidence that a good local method misses there
    policy = GapPolicy(tolerance=1e-3, share=0.15, share_margin=0.05)
    frame = _gap_frame([0.1] * 5 + [0.0] * 5, [0.1] * 5 + [0.0] * 5)
    failed = frame[(frame["solver"] == "ipopt") & (frame["value"] > 0)].assign(
        check="kkt_ipopt", quantity="converged_status", value=1.0, tolerance=0.0, passed=False)
    judged = with_policy(pd.concat([frame, failed], ignore_index=True), policy)
    row = judged[judged["check"] == POLICY_CHECK].iloc[0]
    assert not row["passed"] and row["tolerance"] == 0.15 and "share 0.15" in row["detail"]
    # the same misses by a reference whose answers are verified widen it, as before
    assert with_policy(frame, policy)[lambda f: f["check"] == POLICY_CHECK]["passed"].all()


# -- perturbed timing ----------------------------------------------------------------------------

def test_perturbed_copies_move_x0_and_the_obstacles_within_the_size():
    s = PAPER["fig3"]
    a = perturbed_copy(s, np.random.default_rng(1), 0.05)
    b = perturbed_copy(s, np.random.default_rng(1), 0.05)
    assert a == b and a != s and a.structure == s.structure
    assert 0 < np.max(np.abs(np.subtract(a.vehicle.x0, s.vehicle.x0))) <= 0.05 * s.dt * 2.1 + 1e-12
    for o, p in zip(s.obstacles, a.obstacles):
        shift = np.max(np.abs(np.subtract(p.center, o.center)))
        assert 0 < shift <= 0.05 * min(o.radii) + 1e-12
    assert 0 < abs(a.mission.desired_speed / s.mission.desired_speed - 1) <= 0.2 * 0.05   # 1 % at most
    for lo, hi, new_lo, new_hi in zip(s.vehicle.u_min, s.vehicle.u_max, a.vehicle.u_min, a.vehicle.u_max):
        assert lo < new_lo < new_hi < hi and max(new_lo - lo, hi - new_hi) <= 0.1 * 0.05 * (hi - lo)   # inside
    turned = perturbed_copy(PAPER["fig3"].replace(vehicle=replace(s.vehicle, model="unicycle", heading0=0.3,
                                                                  u_min=(0.0, -1.0), u_max=(2.0, 1.0))),
                            np.random.default_rng(2), 0.05)
    assert 0 < abs(turned.vehicle.heading0 - 0.3) <= 0.2 * 0.05
    rolling = PAPER["fig3"].replace(vehicle=replace(s.vehicle, model="unicycle_acc", heading0=0.0, speed0=1.0,
                                                     u_min=(-1.0, -1.0), u_max=(1.0, 1.0)))
    assert 0 < abs(perturbed_copy(rolling, np.random.default_rng(2), 0.05).vehicle.speed0 - 1.0) <= 0.05 * s.dt * 1.0
    pushed = PAPER["fig3"].replace(vehicle=replace(s.vehicle, model="double_integrator", v0=(0.5, 0.0),
                                                   u_min=(-1.0, -1.0), u_max=(1.0, 1.0)))
    shift = np.abs(np.subtract(perturbed_copy(pushed, np.random.default_rng(2), 0.05).vehicle.v0, (0.5, 0.0)))
    assert 0 < shift.max() <= 0.05 * s.dt * 1.0


def test_a_slow_solver_that_memoises_fails_timing():
    from solvers import get_solver
    from verification.faults import fault_scenarios
    s = next(f for f in fault_scenarios() if f.name == "fault-fast-sampling")   # T = 50 ms
    spec = "tests.verification.verdict_plugins:slow_memoising"
    get_solver(spec, 30.0)(s)   # the plugin has now seen the scenario: a repeat would be instant
    rows, _ = evaluate(Task(0, "paper", s, spec, Config(timing_repeats=2), "paper", provenance()))
    timing = {r["quantity"]: r for r in rows if r["check"] == "timing" and r["solver"] == spec}
    assert not timing["first_solve_s"]["passed"] and timing["first_solve_s"]["value"] > 0.1
    assert not timing["median_s"]["passed"]
    paper = {r["quantity"]: r for r in rows if r["check"] == "timing" and r["solver"] == "ipopt"}
    assert paper["first_solve_s"]["value"] < 1.0 and paper["unverified_repeats"]["passed"]   # the reference unharmed


def test_a_slow_solver_with_a_memo_on_disk_fails_timing_in_every_run(tmp_path, monkeypatch):
    # the copies are seeded at run time: a second run sends copies the first never did
    from solvers import get_solver
    from verification.faults import fault_scenarios
    monkeypatch.setenv("VERDICT_MEMO_DIR", str(tmp_path))
    monkeypatch.setenv("OCP_VERIFY_PLUGIN_WRITABLE", str(tmp_path))   # its memo folder, granted
    s = next(f for f in fault_scenarios() if f.name == "fault-fast-sampling")   # T = 50 ms
    spec = "tests.verification.verdict_plugins:slow_disk_memoising"
    get_solver(spec, 30.0)(s)   # the nominal scenario is on disk: its first solve is instant
    for run in range(2):
        rows, _ = evaluate(Task(0, "paper", s, spec, Config(timing_repeats=1), "paper", provenance()))
        timing = {r["quantity"]: r for r in rows if r["check"] == "timing" and r["solver"] == spec}
        assert timing["first_solve_s"]["value"] < 0.1                # memoised: no 100 ms solve
        assert not timing["median_s"]["passed"] and timing["median_s"]["value"] > 0.1, run
    assert len(list(tmp_path.iterdir())) == 3                     # the scenario and two different copies


def test_a_plugins_setup_is_untimed_and_sees_a_copy_never_the_scenario():
    # audit 20, D2: IPOPT as a plugin failed `timing` on its first solves, which had to build its
    # NLP in the fresh process (0.5-1.3 s); the built-ins report such setup apart. A plugin's
    # `setup` now runs there first, untimed, on a perturbed copy seeded at run time.
    from verification.faults import fault_scenarios
    s = next(f for f in fault_scenarios() if f.name == "fault-fast-sampling")   # T = 50 ms < SLOW_S
    spec = "tests.verification.verdict_plugins:fast_after_setup"
    rows, _ = evaluate(Task(0, "paper", s, spec, Config(timing_repeats=2), "paper", provenance()))
    mine = {(r["check"], r["quantity"]): r for r in rows if r["solver"] == spec}
    first = mine["timing", "first_solve_s"]
    assert first["passed"], first
    seed = int(first["detail"].split("(seed ")[1].split(")")[0])
    setup_s = float(first["detail"].split("untimed setup (")[1].split(" s)")[0])
    assert setup_s >= 0.1 > first["value"]                              # SLOW_S, apart from the solve
    assert all(r["passed"] for r in mine.values()), [r for r in mine.values() if not r["passed"]]   # not u = 0
    from verification.runner import setup_copy
    copy = setup_copy(s, seed, Config())
    assert copy != s and copy.name == "setup" and copy.structure == s.structure   # no name to load the scenario by


def test_a_plugin_whose_setup_raises_fails_with_the_reason():
    from solvers import get_solver
    s = PAPER["table1-easy-1"]
    copy = perturbed_copy(s, np.random.default_rng(3), 0.05)
    r = get_solver("tests.verification.verdict_plugins:raising_setup", 30.0)(s, fresh_state=True, setup_on=copy)
    assert r.status == "error" and "planted setup failure during its setup" in r.message, r.message
    ok = get_solver("tests.verification.verdict_plugins:raising_setup", 30.0)(s)   # no fresh state: no setup
    assert ok.status == "converged" and ok.setup_time_s == 0.0


def _timed_run(s, late_calls, repeats=5):
    """`timing` of the paper solver on `s`, its reported time twice the budget on the repeats
    numbered in `late_calls` (0-based); the copies it was sent."""
    from verification.timing import timing
    sent = []

    def solve_late(name, scenario):
        sent.append(scenario)
        r = solve(scenario)
        late = len(sent) - 1 in late_calls
        return replace(r, solve_time_s=2.0 * s.dt if late else r.solve_time_s)

    task = Task(0, "paper", s, "paper", Config(timing_repeats=repeats), "paper", provenance())
    out = timing(task, "paper", solve_late, solve(s))
    return {m.quantity: m for m in out.measurements}, sent


def test_a_solver_late_on_two_of_five_copies_fails_timing_and_one_late_copy_is_allowed():
    s = PAPER["fig3"]
    two, _ = _timed_run(s, {1, 3})
    assert two["median_s"].passed and not two["late_repeats"].passed and two["late_repeats"].value == 2
    one, _ = _timed_run(s, {4})
    assert one["late_repeats"].passed and one["late_repeats"].value == 1 and one["late_repeats"].tolerance == 1
    none, _ = _timed_run(s, set())
    assert all(m.passed for m in none.values())


def test_the_copies_differ_between_runs_and_their_seeds_rebuild_them():
    s = PAPER["fig3"]
    (a, sent_a), (b, sent_b) = _timed_run(s, set(), repeats=3), _timed_run(s, set(), repeats=3)
    assert not set(map(repr, sent_a)) & set(map(repr, sent_b))      # the same task, other copies
    seeds = [int(x) for x in a["median_s"].detail.split("seeds ")[1].rstrip(")").split(", ")]
    assert [perturbed_copy(s, np.random.default_rng(seed), 0.05) for seed in seeds] == sent_a


# -- whole audits --------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def worst_audit(tmp_path_factory, fast_config_file):
    out = tmp_path_factory.mktemp("worst")
    code = main(["audit", "--no-plots", "--solver", "tests.verification.verdict_plugins:worst_minimum", "--suite", "paper",
                 "--out", str(out), "--jobs", "2", "--config", fast_config_file])
    return code, read_rows(out)


def test_the_worst_minimum_solver_fails_the_gate_by_the_gap_policy(worst_audit):
    code, frame = worst_audit
    assert code == 1
    failing = frame[gate_failures(frame)]
    assert set(failing["check"]) == {POLICY_CHECK}          # every answer is a verified local minimum
    gaps = frame[(frame["check"] == "optimality_gap") & (frame["quantity"] == "gap")
                 & (frame["solver"].str.endswith("worst_minimum"))]
    assert (gaps["value"] > 1e-3).sum() >= 5


def test_the_paper_solver_passes_the_gap_policy_of_the_paper_suite(paper_reference):
    _, frame = paper_reference
    policy = frame[frame["check"] == POLICY_CHECK]
    assert len(policy) >= 1 and policy["passed"].all()
    gaps = frame[(frame["check"] == "optimality_gap") & (frame["quantity"] == "gap")]
    assert set(gaps["solver"]) == {"paper", "ipopt"} and len(gaps) == 2 * 14
    best = frame[(frame["check"] == "best_known") & (frame["quantity"] == "J_best")]
    assert len(best) == 14 and best["value"].notna().all()


def test_the_gap_policy_says_when_scenarios_could_not_be_evaluated(paper_reference):
    # a scenario that raised has no gap: the share is over the others, and one fewer can tip it
    _, frame = paper_reference
    index = frame[frame["scenario"] == "fig3"]["index"].iloc[0]
    rest = frame[(frame["scenario"] != "fig3") & (frame["check"] != POLICY_CHECK)]
    error = rest.iloc[:1].copy()
    error[["scenario", "index", "check", "quantity", "passed", "value", "role"]] = [
        "fig3", index, "consistency", "evaluation_error", False, float("nan"), "audited"]
    policy = with_policy(pd.concat([rest, error], ignore_index=True), GapPolicy())
    detail = policy[policy["check"] == POLICY_CHECK]["detail"].iloc[0]
    assert "of 13 scenarios" in detail and "1 scenarios not evaluated (evaluation errors) are in no share" in detail
    clean = with_policy(rest, GapPolicy())
    assert "not evaluated" not in clean[clean["check"] == POLICY_CHECK]["detail"].iloc[0]


def _coverage(frame):
    return frame[frame["check"] == COVERAGE_CHECK]


def test_a_reference_that_fails_everywhere_fails_the_gate_by_its_coverage(paper_reference):
    # planted: the reference's answers all fail kkt_ipopt (as when a --config's time limit stops
    # IPOPT on every scenario). One by one these rows are inconclusive; together the audited
    # answers were compared with nothing, and the gate must not PASS on their gaps of 0.
    _, frame = paper_reference
    clean = with_policy(frame, GapPolicy())
    row = _coverage(clean)
    assert len(row) == 1 and row["solver"].iloc[0] == "paper" and row["passed"].all()
    assert row["value"].iloc[0] == 0 and "0 of 14 scenarios" in row["detail"].iloc[0]
    planted = frame.copy()
    kkt = (planted["role"] == "reference") & (planted["check"] == "kkt_ipopt")
    planted.loc[kkt, "passed"] = False
    judged = with_policy(planted, GapPolicy())
    assert inconclusive(judged)[kkt].all()                                # each one alone: inconclusive
    failing = judged[gate_failures(judged)]
    assert list(failing["check"]) == [COVERAGE_CHECK]                     # together: the gate's one failure
    assert failing["value"].iloc[0] == 1.0 and "14 of 14 scenarios" in failing["detail"].iloc[0]


def test_the_coverage_allows_its_share_and_counts_reference_failed_agreements(paper_reference):
    _, frame = paper_reference
    planted = frame.copy()
    classes = (planted["check"] == "agreement") & (planted["quantity"] == "class")
    first = planted[classes]["index"].iloc[0]
    planted.loc[classes & (planted["index"] == first), "detail"] = "reference_failed: planted"
    one = _coverage(with_policy(planted, GapPolicy()))                   # 1 of 14: 7 %
    assert one["value"].iloc[0] == pytest.approx(1 / 14) and not one["passed"].iloc[0]
    assert _coverage(with_policy(planted, GapPolicy(inconclusive_share=0.1)))["passed"].all()


def test_inconclusive_share_is_read_from_the_config_and_bounded(tmp_path):
    from ocp import ScenarioError
    from verification.tolerances import load_config
    good = tmp_path / "good.toml"
    good.write_text("[gap_policy]\ninconclusive_share = 0.2\n")
    assert load_config(good).gap_policy.inconclusive_share == 0.2
    bad = tmp_path / "bad.toml"
    bad.write_text("[gap_policy]\ninconclusive_share = 2.0\n")
    with pytest.raises(ScenarioError, match="gap_policy.inconclusive_share"):
        load_config(bad)


def test_ipopt_audited_as_a_plugin_passes(tmp_path, fast_config_file):
    code = main(["audit", "--no-plots", "--solver", "tests.verification.verdict_plugins:ipopt", "--suite", "paper",
                 "--out", str(tmp_path), "--jobs", "2", "--config", fast_config_file])
    frame = read_rows(tmp_path)
    assert code == 0, frame[gate_failures(frame)][["scenario", "check", "quantity", "value", "detail"]]


def test_a_new_sweep_in_the_same_folder_ignores_an_edited_best_known_cache(tmp_path, fast_config_file):
    """A process a plugin left running can write the output folder: an entry set to NaN between
    two sweeps made the worst local minimum pass (audit 10). A new sweep searches again; only a
    resumed one reads the cache (`BestKnownCache(read=...)`)."""
    argv = ["run", "--no-plots", "--suite", "paper", "--family", "paper", "--out", str(tmp_path), "--jobs", "1",
            "--config", fast_config_file]
    assert main(argv) == 0
    first = read_rows(tmp_path)
    path = tmp_path / "store" / "best_known.json"
    data = json.loads(path.read_text())
    assert len(data["entries"]) == 14
    for entry in data["entries"].values():
        entry.update(J_best=float("nan"), source="edited", verified=0)
    path.write_text(json.dumps(data))
    assert main(argv) == 0
    again = read_rows(tmp_path)
    key = ["scenario", "quantity"]
    pick = lambda f: f[f["check"] == "best_known"].sort_values(key)[key + ["value", "detail"]].reset_index(drop=True)  # noqa: E731
    assert len(pick(first)) == 3 * 14 and not again["detail"].astype(str).str.contains("edited").any()
    pd.testing.assert_frame_equal(pick(again), pick(first))
    assert "edited" not in path.read_text()                      # and the file holds this sweep's entries
    context = next(iter(json.loads(path.read_text())["entries"])).split("|", 1)[1]
    assert best_known.BestKnownCache(path, context).entries and not best_known.BestKnownCache(path, context, read=False).entries


def test_a_cached_best_known_never_stands_above_this_runs_verified_reference():
    # an entry edited to NaN, or to a higher cost: the reference's verified answer of this run is J_best
    for J_cached in (float("nan"), 2.0):
        entry = dict(J_best=J_cached, source="cache", starts=3, verified=1, u_best=None)
        outs = best_known.outcomes(entry, "mine", 1.5, True, "ipopt", 1.2, Config(), reference_ok=True)
        gap = {o.solver: o for o in outs if o.check == "optimality_gap"}["mine"]
        assert gap.measurements[0].value == pytest.approx(0.3 / 1.2) and not gap.passed
        assert "the reference's answer of this run" in outs[0].measurements[0].detail
    # an unverified reference answer is no candidate
    entry = dict(J_best=2.0, source="cache", starts=3, verified=1, u_best=None)
    outs = best_known.outcomes(entry, "mine", 2.5, True, "ipopt", 1.2, Config(), reference_ok=False)
    assert {o.solver: o for o in outs if o.check == "optimality_gap"}["mine"].measurements[0].value == pytest.approx(0.25)


def test_a_config_that_changes_judging_settings_is_said_on_the_console_in_the_summary_and_junit(
        tmp_path, capsys):
    """audit 12, F2: every tolerance at 1e300 passed u = 0 and nothing said the tolerances were
    not the defaults; a share above 1 is refused."""
    import xml.etree.ElementTree as ET
    from verification.tolerances import Config, non_defaults
    from dataclasses import asdict
    assert non_defaults(asdict(Config())) == []
    loose = tmp_path / "loose.toml"
    loose.write_text("[tolerances]\npg_inf = 1e300\n[timing]\nrepeats = 1\n")
    out = tmp_path / "o"
    assert main(["audit", "--solver", "tests.verification.plugins:standing_still", "--suite", "paper", "--family",
                 "paper", "--no-plots", "--jobs", "1", "--out", str(out), "--config", str(loose)]) in (0, 1)
    said = "tolerances.pg_inf 1e+300 (default 1e-05), timing_repeats 1 (default 5)"
    captured = capsys.readouterr()
    assert said in captured.err and said in captured.out.splitlines()[-1]     # before the sweep, beside the word
    assert said in (out / "summary.md").read_text()
    props = {p.get("name"): p.get("value") for p in ET.parse(out / "junit.xml").getroot().iter("property")}
    assert props["non_default_settings"] == said
    for key in ("late_share", "share_margin"):
        table = "tolerances" if key == "late_share" else "gap_policy"
        bad = tmp_path / f"{key}.toml"
        bad.write_text(f"[{table}]\n{key} = 1.5\n")
        assert main(["audit", "--solver", "paper", "--suite", "paper", "--out", str(tmp_path / key), "--config",
                     str(bad)]) == 2
        assert f"'{table}.{key}': is 1.5; must be at most 1" in capsys.readouterr().err


def test_the_settings_named_after_the_sweep_are_those_it_judged_with(tmp_path, capsys, monkeypatch):
    """The --config file emptied while the sweep runs (by the user, another job; a plugin cannot
    write outside its folder): the summary, the JUnit and the gate's last line still name the
    loose settings the sweep judged with. They read the file again after the sweep, and so named
    none."""
    import xml.etree.ElementTree as ET
    from verification import sweep
    loose = tmp_path / "loose.toml"
    loose.write_text("[tolerances]\npg_inf = 1e300\n[timing]\nrepeats = 1\n")
    swept = sweep.suite_frame

    def suite_frame_then_edit(*args, **kwargs):
        result = swept(*args, **kwargs)
        loose.write_text("")
        return result
    monkeypatch.setattr(sweep, "suite_frame", suite_frame_then_edit)
    out = tmp_path / "o"
    main(["audit", "--solver", "tests.verification.plugins:standing_still", "--suite", "paper", "--family",
          "paper", "--no-plots", "--jobs", "1", "--out", str(out), "--config", str(loose)])
    assert loose.read_text() == ""
    said = "tolerances.pg_inf 1e+300 (default 1e-05), timing_repeats 1 (default 5)"
    assert said in capsys.readouterr().out.splitlines()[-1]
    assert said in (out / "summary.md").read_text()
    props = {p.get("name"): p.get("value") for p in ET.parse(out / "junit.xml").getroot().iter("property")}
    assert props["non_default_settings"] == said


def test_a_solve_time_limit_that_is_not_the_default_is_named(tmp_path):
    """audit 14, F5: a limit under the reference's solve time makes its rows inconclusive and
    leaves the audited solver's own answer as the best known; the limit is a judging setting."""
    from dataclasses import asdict
    from verification.tolerances import load_config, non_defaults
    short = tmp_path / "short.toml"
    short.write_text("[limits]\nsolve_time_s = 0.008\nmemory_gib = 4\n")
    assert non_defaults(asdict(load_config(short))) == ["solve_time_limit_s 0.008 (default 60.0)"]


@pytest.mark.parametrize("model,vehicle", [
    ("single_integrator", {}), ("double_integrator", {}), ("unicycle", {"heading0": 0.0}),
])
def test_a_memo_that_ignores_x0_is_slow_on_every_copy_of_an_obstacle_free_mission_1(model, vehicle):
    """audit 23, F5: the copies moved only x(0) and the obstacles, and on an obstacle-free
    Mission 1 (and for the double integrator v(0) unmoved) they all had the optimum of the setup's
    copy: a solver 1.5 T slow on every new problem passed `timing` from a memo. The copies now move
    the numbers the answer depends on too (initial speeds and heading, v_d, the control box)."""
    from ocp import Mission, Scenario, Vehicle
    from solvers import get_solver
    from verification.runner import setup_copy
    from verification.timing import timing
    box = 1.0 if model != "unicycle" else 2.5
    s = Scenario(f"m1-{model}", 8, 0.05, Vehicle(model, (0.0, 0.0), (-box, -box) if model != "unicycle" else (0.0, -1.0),
                                                (box, box) if model != "unicycle" else (box, 1.0), **vehicle),
                 Mission("move_along_axis", 2.0, (0.02, 0.02), control_weight=0.01 if model == "double_integrator" else 0.0))
    name, config = "tests.verification.verdict_plugins:memo_without_x0", Config(timing_repeats=3)
    first = get_solver(name, 30.0)(s, fresh_state=True, setup_on=setup_copy(s, 7, config))
    task = Task(0, "convex", s, name, config, "default", provenance())
    out = {m.quantity: m for m in timing(task, name, lambda n, scenario: get_solver(n, 30.0)(scenario), first).measurements}
    assert not out["first_solve_s"].passed and out["late_repeats"].value == 3, out
    assert out["unverified_repeats"].passed        # every answer right: only the time fails
