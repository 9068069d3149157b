"""Compiling the kernels (issue 15, item 3): one line on stderr when a kernel actually compiles,
nothing when it comes from numba's cache; a solve compiles only the entry point it uses."""
import os
import subprocess
import sys
import textwrap

from numba import njit
from numba.core.event import install_listener

from paper_solver import PaperSolverOptions, solve
from paper_solver import algorithm as alg
from paper_solver.solver import _CompileNotice


def test_the_notice_is_one_line_for_a_compile_and_silent_otherwise(capsys):
    @njit
    def f(x):
        return x + 1

    with install_listener("numba:compile", _CompileNotice("a test")):
        f(1)
        f(1.5)                                          # a second compile: still one line
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "compiling the numba kernels for a test" in err
    with install_listener("numba:compile", _CompileNotice("again")):
        f(2)                                            # compiled already
    assert capsys.readouterr().err == ""


def test_a_cache_load_prints_no_notice(tmp_path):
    # the same cached function in two fresh processes sharing one NUMBA_CACHE_DIR: the first
    # compiles (one line), the second loads the cache (no line)
    (tmp_path / "cached_kernel.py").write_text(textwrap.dedent("""
        from numba import njit
        @njit(cache=True)
        def f(x):
            return 2 * x
    """))
    code = ("import cached_kernel; from numba.core.event import install_listener; "
            "from paper_solver.solver import _CompileNotice\n"
            "with install_listener('numba:compile', _CompileNotice('t')):\n    cached_kernel.f(3)")
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "cache"),
               PYTHONPATH=os.pathsep.join([str(tmp_path), *sys.path]))
    runs = [subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
            for _ in range(2)]
    assert "compiling the numba kernels for t" in runs[0].stderr
    assert "compiling" not in runs[1].stderr


def test_a_solve_compiles_only_the_entry_point_of_its_line_search():
    from ocp import Mission, Scenario, Vehicle
    # a model and dimension nothing else in this module compiles: the double integrator in 3-D
    v = Vehicle("double_integrator", (0.0, 0.0, 0.0), (-1.0,) * 3, (1.0,) * 3, v0=(0.0, 0.0, 0.0))
    s = Scenario("c", 4, 1.0, v, Mission("move_along_axis", 1.0, (0.1, 0.1)))
    fast, faithful = len(alg.solve_fast_packed.signatures), len(alg.solve_faithful_packed.signatures)
    assert solve(s, options=PaperSolverOptions(line_search="fast")).status == "converged"
    assert len(alg.solve_faithful_packed.signatures) == faithful
    assert len(alg.solve_fast_packed.signatures) <= fast + 1
