"""Symmetric starts (issue 15, item 4): an obstacle dead ahead on the axis of Mission 1 makes the
desired-motion start of Sec. III-B a stationary point whose lateral gradient is exactly zero by
symmetry, a saddle (moving sideways lowers the obstacle term (11)). The solver must not call it
converged: its symmetry probe finds the descent and it reaches a local minimum, which the
verifier's second-order check confirms; a start with zero components that is a minimum stays
where it is."""
import numpy as np
import pytest

from ocp import Mission, Obstacle, Scenario, Vehicle, evaluate_cost
from paper_solver import PaperSolverOptions, solve
from verification.checks import projected_gradient, second_order
from verification.tolerances import Tolerances


def weak_saddle() -> Scenario:
    # lateral control at its lower bound 0 with a zero gradient there: weakly active
    return Scenario(name="weak-saddle", horizon=12, dt=1.0,
                    vehicle=Vehicle(model="single_integrator", x0=(0.0, 0.0), u_min=(-2.1, 0.0), u_max=(2.1, 2.1)),
                    mission=Mission(type="move_along_axis", desired_speed=2.0, weights=(0.02, 0.02)),
                    obstacles=(Obstacle(shape="disc", center=(12.0, 0.0), velocity=(0.0, 0.0), radii=(2.0, 2.0)),))


def symmetric_saddle() -> Scenario:
    # lateral control free in [-2.1, 2.1]; v_d = 2.5 above u_max: the axial control saturates
    return Scenario(name="symmetric-saddle", horizon=12, dt=1.0,
                    vehicle=Vehicle(model="single_integrator", x0=(0.0, 0.0), u_min=(-2.1, -2.1), u_max=(2.1, 2.1)),
                    mission=Mission(type="move_along_axis", desired_speed=2.5, weights=(0.02, 0.02)),
                    obstacles=(Obstacle(shape="disc", center=(12.0, 0.0), velocity=(0.0, 0.0), radii=(2.0, 2.0)),))


def thin_ellipse_on_the_path() -> Scenario:
    # audit 12: an ellipse 2e-6 wide across the path; the desired motion's sample k = 5 sits on
    # its axis, psi = e there (a local maximum along x1), every other term underflows: the
    # gradient is exactly zero everywhere and J is not
    return Scenario(name="thin-ellipse", horizon=25, dt=1.0,
                    vehicle=Vehicle(model="single_integrator", x0=(-10.0, 0.0), u_min=(-2.1, -2.1), u_max=(2.1, 2.1)),
                    mission=Mission(type="move_along_axis", desired_speed=2.0, weights=(0.02, 0.02)),
                    obstacles=(Obstacle(shape="ellipse", center=(0.0, 0.0), velocity=(0.0, 0.0), radii=(1e-6, 1e6)),))


def disc_on_the_trajectory() -> Scenario:
    # audit 13: Mission 2 with a disc on the axis; moving every lateral control alike (the uniform
    # probe) raises the tracking term more than the obstacle term falls: a direction of negative
    # curvature localised near the disc is needed
    return Scenario(name="disc-on-trajectory", horizon=20, dt=1.0,
                    vehicle=Vehicle(model="single_integrator", x0=(0.0, 0.0), u_min=(-2.1, -2.1), u_max=(2.1, 2.1)),
                    mission=Mission(type="follow_trajectory", desired_speed=2.0, weights=(0.02, 0.02)),
                    obstacles=(Obstacle(shape="disc", center=(12.0, 0.0), velocity=(0.0, 0.0), radii=(2.0, 2.0)),))


def disc_in_a_corridor() -> Scenario:
    # audit 13: Mission 1 between walls at +-3, a disc approaching on the axis
    return Scenario(name="disc-in-corridor", horizon=20, dt=1.0,
                    vehicle=Vehicle(model="single_integrator", x0=(0.0, 0.0), u_min=(-2.1, -2.1), u_max=(2.1, 2.1)),
                    mission=Mission(type="move_along_axis", desired_speed=2.0, weights=(0.02, 0.02)),
                    obstacles=(Obstacle(shape="wall", normal=(0.0, -1.0), offset=-3.0),
                               Obstacle(shape="wall", normal=(0.0, 1.0), offset=-3.0),
                               Obstacle(shape="disc", center=(14.0, 0.0), velocity=(-0.5, 0.0), radii=(1.5, 1.5))))


@pytest.mark.parametrize("line_search", ["fast", "faithful"])
@pytest.mark.parametrize("make", [weak_saddle, symmetric_saddle, thin_ellipse_on_the_path, disc_on_the_trajectory,
                                  disc_in_a_corridor])
def test_a_symmetric_start_is_not_reported_converged_at_the_saddle(make, line_search):
    s = make()
    tol = Tolerances()
    start = solve(s, options=PaperSolverOptions(max_iter=0, line_search=line_search))
    assert not second_order(s, "paper", start.u, tol).passed      # the start is a saddle
    r = solve(s, options=PaperSolverOptions(line_search=line_search))
    if r.status == "converged":
        assert second_order(s, "paper", r.u, tol).passed
        assert np.max(np.abs(projected_gradient(s, r.u, tol)[0])) <= 1e-5   # by CasADi AD
    assert r.cost < start.cost
    assert r.extra['symmetry_probes'] >= 1
    np.testing.assert_allclose(r.cost, evaluate_cost(s, r.u), rtol=1e-12)
    assert np.all(r.u >= s.u_lower) and np.all(r.u <= s.u_upper)


@pytest.mark.parametrize("v_d,probes", [(2.0, 0), (3.0, 1)])
def test_zero_gradient_components_at_a_minimum_leave_the_answer_unchanged(v_d, probes):
    # Mission 1 without obstacles: the start is the optimum with lateral gradient exactly 0.
    # v_d = 2: every component is 0, no probe runs; v_d = 3 > u_max: the axial control sits at its
    # bound with a non-zero gradient, the probe runs, finds no descent, and the answer stays the
    # exact desired motion.
    vehicle = Vehicle("single_integrator", (0.0, 0.0), (-2.1, -2.1), (2.1, 2.1))
    s = Scenario("m1", 10, 1.0, vehicle, Mission("move_along_axis", v_d, (0.02, 0.02)))
    r = solve(s)
    assert r.status == "converged" and r.nit == 0
    np.testing.assert_allclose(r.u, np.tile([min(v_d, 2.1), 0.0], (10, 1)), atol=0)
    assert r.extra['symmetry_probes'] == probes
    # the uniform probe's two evaluations; then the curvature probe's one Lanczos step (the lateral
    # block's Hessian is a multiple of the identity: an invariant subspace at once, no descent)
    assert r.nfev == 1 + 3 * probes


# fig1: beyond the obstacles' reach the axial gradient is exactly zero while the walls act on
# the lateral one, so the probe runs once (two cost evaluations of ~300) and finds no descent.
@pytest.mark.parametrize("name,probes", [("fig1", 1), ("table1-complex-2", 0), ("table1-complex-5", 0)])
def test_an_ordinary_solve_runs_at_most_one_probe(name, probes):
    from ocp import load_bundled
    r = solve(load_bundled(name))
    assert r.status == "converged" and r.extra['symmetry_probes'] == probes


def test_the_lowest_eigenpair_of_a_lanczos_matrix_matches_lapack():
    # the curvature probe's own eigen-solver (no LAPACK in the kernel) against numpy's eigh, on
    # random tridiagonals of every size it meets, with clusters, tiny couplings and the case where
    # the uniform vector is exactly another eigenvector (equal diagonal, two stages)
    from paper_solver.algorithm import _LANCZOS_STEPS, lowest_eigenpair
    rng = np.random.default_rng(7)
    cases = [(np.array([-219.24, -219.24]), np.array([0.0167]))]
    for t in range(600):
        n = int(rng.integers(1, _LANCZOS_STEPS + 1))
        a, b = rng.normal(size=n) * 10 ** rng.uniform(-3, 3), rng.normal(size=max(n - 1, 0)) * 10 ** rng.uniform(-3, 3)
        if t % 5 == 0:
            b *= 1e-6
        if t % 7 == 0:
            a[:] = a[0]
        cases.append((a, b))
    for a, b in cases:
        n = len(a)
        T = np.diag(a) + np.diag(b, 1) + np.diag(b, -1)
        values = np.linalg.eigvalsh(T)
        lowest, vector, scale = lowest_eigenpair.py_func(a, np.append(b, 0.0), n)
        size = max(1.0, np.abs(values).max())
        assert abs(lowest - values[0]) <= 1e-12 * size
        assert abs(np.linalg.norm(vector) - 1.0) <= 1e-12
        assert np.linalg.norm(T @ vector - lowest * vector) <= 1e-8 * size
        assert scale >= size * (1 - 1e-12)


def test_a_first_solve_imports_nothing(tmp_path):
    # the kernels loaded ahead (as a pool's parent does), the first solve, whose curvature probe
    # runs, must not import a module: an import there (numba's eigh imported scipy.linalg at the
    # compiled code's first call) is charged to the first timed solve of a worker
    import subprocess
    import sys
    code = ("import sys\n"
            "from paper_solver import compile_kernels, solve\n"
            "from tests.paper_solver.test_saddle import disc_on_the_trajectory\n"
            "s = disc_on_the_trajectory()\n"
            "compile_kernels(parts=('fast',), pairs=[(s.vehicle.model, s.p)])\n"
            "before = set(sys.modules)\n"
            "r = solve(s)\n"
            "print(r.status, r.extra['symmetry_probes'], sorted(set(sys.modules) - before))\n")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    status, probes, new = run.stdout.strip().split(" ", 2)
    assert status == "converged" and int(probes) >= 1, run.stdout
    assert new == "[]", f"the first solve imported {new}"
