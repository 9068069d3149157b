"""Conformance of every solver registry entry (STYLE habit 8, issue 14): each built-in and a
``MODULE:ATTR`` plugin returns every result field with the right shapes and a status of the
vocabulary, honours its wall-time limit, returns the multipliers it declares and, where it
declares a warm start, stays at its own answer when started there."""
import numpy as np
import pytest

from ocp import results as st
from solvers import REFERENCES, REGISTRY, SolverSpecError, capabilities, get_solver
from verification import checks
from verification.families import suite_scenarios
from verification.tolerances import Tolerances

TOL = Tolerances()
PAPER = {s.name: s for _, s in suite_scenarios("paper")}
CONVEX = [s for f, s in suite_scenarios("default", families=["convex"])][:1]
PLUGIN = "tests.verification.plugins:correct"   # the paper solver behind the plugin interface
ENTRIES = sorted(REGISTRY) + [PLUGIN]


def _scenario(name):
    return CONVEX[0] if capabilities(name).convex_only else PAPER["table1-complex-2"]


@pytest.mark.parametrize("name", ENTRIES)
def test_every_registry_entry_returns_every_field_with_the_right_shapes(name):
    entry = capabilities(name)
    s = _scenario(name)
    solve = get_solver(name, time_limit_s=30.0)
    r = solve(s)
    K, m, n = s.horizon, s.control_dim, s.state_dim
    assert r.status in st.STATUSES and r.u.shape == (K, m) and r.x.shape == (K + 1, n)
    assert r.status == "converged" and np.isfinite(r.cost) and r.solve_time_s >= 0 and r.nit >= 0
    assert isinstance(r.message, str) and isinstance(r.extra, dict)
    np.testing.assert_allclose(r.x[0], s.initial_state, rtol=0, atol=0)
    assert np.all(r.u <= s.u_upper) and np.all(r.u >= s.u_lower)
    if entry.multipliers:   # the KKT check of the multiple-shooting NLP reads them
        assert r.lam_dyn.shape == (K, n) and r.lam_u.shape == (K, m)
        assert checks.kkt_ipopt(s, name, r.u, r.x, r.lam_dyn, r.lam_u, r.status, TOL).passed
    else:                   # judged by the projected gradient of its u alone
        assert checks.kkt_paper(s, name, r.u, r.status, TOL).passed
    if entry.warm_start:    # started at its own answer, it stays there
        again = solve(s, warm_start=r)
        assert again.status == "converged"
        assert abs(again.cost - r.cost) <= 1e-7 * max(1.0, abs(r.cost)), (name, again.cost, r.cost)


@pytest.mark.parametrize("name", ENTRIES)
def test_every_registry_entry_honours_its_time_limit(name):
    """A limit no solve can meet: the answer, if any, is reported ``time_limit``, never
    ``converged`` (a solver with a limit of its own stops there; one without is judged after)."""
    s = _scenario(name)
    r = get_solver(name, time_limit_s=1e-9)(s)
    assert r.status == st.TIME_LIMIT, (name, r.status, r.message)
    assert r.u.shape == (s.horizon, s.control_dim) and r.x.shape == (s.horizon + 1, s.state_dim)


def test_a_time_limit_must_be_positive_and_a_name_known():
    with pytest.raises(SolverSpecError, match="must be > 0"):
        get_solver("paper", time_limit_s=0.0)
    with pytest.raises(SolverSpecError, match="expected one of .*'paper'.* or MODULE:ATTR"):
        get_solver("no-such-solver")


def test_the_references_are_entries_with_multipliers_for_any_ocp():
    for name in REFERENCES:
        assert REGISTRY[name].multipliers and not REGISTRY[name].convex_only


def test_paper_faithful_is_the_papers_algorithm_as_written():
    # the built-in `paper_faithful` runs Fletcher-Reeves and the Sec. III-D search (FAITHFUL), the
    # built-in `paper` the default (variable metric, fast search): two different iterations
    from paper_solver import FAITHFUL, solve
    s = PAPER["table1-complex-2"]
    faithful, default = get_solver("paper_faithful")(s), get_solver("paper")(s)
    own = solve(s, options=FAITHFUL)
    assert (faithful.nit, faithful.nfev, faithful.cost) == (own.nit, own.nfev, own.cost)
    assert faithful.nfev > faithful.njev and default.nfev == default.njev   # value-only trials vs fused ones
    np.testing.assert_allclose(faithful.cost, default.cost, rtol=1e-8)
