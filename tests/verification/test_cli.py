"""The CLI: gate and audit exit codes, JUnit XML parsed back, reports rebuilt from saved rows,
and one-line errors for bad input."""
import json
from pathlib import Path
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from verification.cli import main
from verification.rows import read_rows


@pytest.fixture(scope="module")
def fast_config(tmp_path_factory):
    path = tmp_path_factory.mktemp("cfg") / "fast.toml"
    path.write_text("[timing]\nrepeats = 1\n")
    return str(path)


def junit_cases(path):
    root = ET.parse(path).getroot()
    return [(c.get("classname"), c.get("name"), c.find("failure")) for c in root.iter("testcase")]


def test_gate_passes_on_the_paper_suite_and_writes_junit(paper_reference):
    out, _ = paper_reference        # `gate --suite paper`, shared by the session: it exited 0
    cases = junit_cases(out / "junit.xml")
    frame = read_rows(out)
    expected = len(frame.groupby(["family", "scenario", "solver", "check"]))
    assert len(cases) == expected and expected >= 14 * 8
    assert all(failure is None for _, _, failure in cases)
    assert {"kkt_paper[paper]", "kkt_ipopt[ipopt]", "agreement[both]", "timing[paper]"} <= {n for _, n, _ in cases}
    for name in ("summary.md", "summary.html", "table1.md", "results.csv", "trajectories.json"):
        assert (out / name).is_file()


def test_report_rebuilds_the_same_tables_from_saved_rows(paper_reference, tmp_path):
    out = paper_reference[0]
    assert main(["report", "--no-plots", str(out), "--out", str(tmp_path)]) == 0
    assert (tmp_path / "summary.md").read_text() == (out / "summary.md").read_text()
    assert (tmp_path / "table1.md").read_text() == (out / "table1.md").read_text()


def _edited(out, tmp_path, edit):
    from verification.rows import write_rows
    frame = read_rows(out)
    folder = tmp_path / "edited"
    write_rows(edit(frame.copy()), folder)
    return folder


def _relabel_failing(frame):
    failing = ~frame["passed"] & (frame["role"] == "audited")
    frame.loc[failing, "role"] = "reference"            # would be inconclusive: the reference's failures
    return frame


def _rename_to_gap(frame):
    failing = ~frame["passed"] & (frame["role"] == "audited")
    frame.loc[failing, ["check", "quantity"]] = ["optimality_gap", "gap"]   # judged by the policy only
    return frame


def _minus_inf(frame):
    failing = ~frame["passed"]
    frame.loc[failing, "value"] = -np.inf                # passes any tolerance
    return frame


def _minus_huge(frame):
    failing = ~frame["passed"]
    frame.loc[failing, "value"] = -1e308                 # as does any negative error or norm
    return frame


@pytest.mark.parametrize("edit, words", [(_relabel_failing, "kkt_paper as 'reference'"),
                                         (_rename_to_gap, "share (scenario, solver, role, check, quantity)"),
                                         (_minus_inf, "a negative value on"),
                                         (_minus_huge, "of quantities that cannot be negative")])
def test_report_refuses_rows_edited_to_hide_a_failure(failing_run, tmp_path, capsys, edit, words):
    capsys.readouterr()
    assert main(["report", str(_edited(failing_run, tmp_path, edit))]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "not a run's rows" in err[0] and words in err[0]


def test_report_of_the_results_file_itself_writes_beside_it(paper_reference, tmp_path):
    import shutil
    run = tmp_path / "run"
    shutil.copytree(paper_reference[0], run)
    assert main(["report", "--no-plots", str(run / "results.csv")]) == 0     # was exit 3: the file taken for the output folder
    assert (run / "summary.md").read_text() == (paper_reference[0] / "summary.md").read_text()


def test_the_summary_of_an_incomplete_run_says_incomplete(tmp_path, fast_config):
    out = tmp_path / "part"
    assert main(["gate", "--no-plots", "--suite", "paper", "--family", "paper", "--out", str(out), "--jobs", "1",
                 "--chunk-size", "7", "--max-chunks", "1", "--config", fast_config]) == 1
    first = lambda folder: (folder / "summary.md").read_text().split("\n\n")[1]   # noqa: E731
    assert first(out).startswith("**INCOMPLETE (1 chunks not run)**")
    assert main(["report", "--no-plots", str(out), "--out", str(tmp_path / "again")]) == 0
    assert first(tmp_path / "again").startswith("**INCOMPLETE (1 chunks not run)**")


def test_report_of_a_folder_holding_only_results_parquet(paper_reference, tmp_path):
    (tmp_path / "results.parquet").write_bytes((paper_reference[0] / "results.parquet").read_bytes())
    assert main(["report", "--no-plots", str(tmp_path)]) == 0
    tables = lambda folder: (folder / "summary.md").read_text().split("Plots")[0]   # noqa: E731 (no trajectories.json)
    # the run's config is in its store's manifest, which this folder lacks: its settings line goes
    settings = "Judged with settings of the run's --config that are not the defaults: timing_repeats 1 (default 5)."
    assert settings in tables(paper_reference[0]) and settings not in tables(tmp_path)
    drop = lambda text: [line for line in text.splitlines() if line.strip() and not line.startswith(settings)]  # noqa: E731
    assert drop(tables(tmp_path)) == drop(tables(paper_reference[0]))


def test_report_of_a_runs_store_folder_rebuilds_the_runs_reports(paper_reference, tmp_path):
    import shutil
    run = tmp_path / "run"
    shutil.copytree(paper_reference[0], run)
    (run / "summary.md").unlink()
    assert main(["report", "--no-plots", str(run / "store")]) == 0   # was: "no saved rows at run/store/results.csv"
    assert (run / "summary.md").read_text() == (paper_reference[0] / "summary.md").read_text()


def test_report_refuses_rows_whose_gap_policy_row_was_dropped(paper_reference, tmp_path, capsys):
    from verification.policy import POLICY_CHECK
    dropped = _edited(paper_reference[0], tmp_path, lambda f: f[f["check"] != POLICY_CHECK])
    assert main(["report", str(dropped)]) == 2
    assert "have no gap_policy row optimality_gap_share" in capsys.readouterr().err


def test_report_judges_the_gap_policy_by_the_runs_own_policy(tmp_path, fast_config_file):
    # a strict policy fails the paper solver's few worse minima; a report must not judge them by
    # the default policy (which passes them): with the run's store it makes the policy rows again
    # by the store's policy, without one it keeps the file's
    from verification.policy import POLICY_CHECK
    strict = tmp_path / "strict.toml"
    strict.write_text(Path(fast_config_file).read_text() + "\n[gap_policy]\nshare = 0.01\nshare_margin = 0.01\ndiscordance_level = 1.0\n")
    out = tmp_path / "run"
    assert main(["gate", "--no-plots", "--suite", "paper", "--family", "paper", "--out", str(out), "--jobs", "1",
                 "--config", str(strict)]) == 1
    verdict = lambda folder: (folder / "summary.md").read_text().split("\n\n")[1]   # noqa: E731
    assert verdict(out).startswith("**FAIL**")
    alone = tmp_path / "alone"            # the results file without its store (a CI artifact)
    alone.mkdir()
    (alone / "results.csv").write_bytes((out / "results.csv").read_bytes())
    assert main(["report", "--no-plots", str(alone)]) == 0 and verdict(alone).startswith("**FAIL**")
    frame = read_rows(out)
    frame.loc[frame["check"] == POLICY_CHECK, "tolerance"] = 1.0                     # "allowed: everything"
    frame.to_csv(out / "results.csv", index=False)
    assert main(["report", "--no-plots", str(out), "--out", str(tmp_path / "again")]) == 0
    assert verdict(tmp_path / "again").startswith("**FAIL**")


def test_audit_of_a_wrong_solver_fails_with_the_catching_checks(failing_run):
    # the audit itself (exit 1) is the session's `failing_run`
    failed = {name for _, name, failure in junit_cases(failing_run / "junit.xml") if failure is not None}
    solver = "tests.verification.plugins:standing_still"
    assert f"kkt_paper[{solver}]" in failed and f"consistency[{solver}]" in failed
    assert "kkt_ipopt[ipopt]" not in failed


def test_audit_of_a_correct_plugin_passes(tmp_path, fast_config, paper_reference):
    code = main(["audit", "--no-plots", "--solver", "tests.verification.plugins:correct", "--suite", "paper", "--family", "paper",
                 "--out", str(tmp_path), "--jobs", "1", "--config", fast_config])
    assert code == 0
    # --no-plots: the tables, no PNG; `report` without it draws them from the saved rows
    assert (tmp_path / "summary.md").is_file() and (tmp_path / "summary.html").is_file()
    assert not list(tmp_path.rglob("*.png")) and ".png" not in (tmp_path / "summary.md").read_text()
    import shutil
    drawn = tmp_path / "drawn"
    shutil.copytree(paper_reference[0], drawn)
    assert main(["report", str(drawn)]) == 0
    assert (drawn / "plots" / "trajectories_fig1.png").is_file() and ".png" in (drawn / "summary.md").read_text()


def test_a_crashing_plugin_is_a_failed_row_not_a_crash(tmp_path, fast_config):
    code = main(["audit", "--no-plots", "--solver", "tests.verification.plugins:raises", "--suite", "paper",
                 "--out", str(tmp_path), "--jobs", "1", "--config", fast_config])
    assert code == 1
    frame = read_rows(tmp_path)
    raised = frame[(frame["solver"] == "tests.verification.plugins:raises") & (frame["check"] == "kkt_paper")]
    assert len(raised) and set(raised["status"]) == {"error"}


@pytest.mark.parametrize("argv,words", [
    (["gate", "--no-plots", "--suite", "nonexistent"], "unknown suite"),
    (["run", "--no-plots", "--family", "nope"], "unknown families"),
    (["audit", "--no-plots", "--solver", "no_such_module:f"], "cannot import"),
    (["audit", "--no-plots", "--solver", "json"], "MODULE:ATTR"),
    (["solve", "missing.toml"], "cannot read"),
    (["report", "/nonexistent/folder"], "no saved rows"),
    (["solve", "fig3", "--solver", "clarabel"], "not a convex QP"),
])
def test_usage_errors_exit_2_with_one_line(argv, words, capsys, tmp_path):
    assert main(argv + (["--out", str(tmp_path)] if argv[0] in ("gate", "run", "audit") else [])) == 2
    err = capsys.readouterr().err.strip()
    assert words in err and "\n" not in err and "Traceback" not in err


def _tolerance_abc(lines):
    header = lines[0].split(",")
    first = lines[1].split(",")   # the first row has no quoted commas (its detail is empty or plain)
    first[header.index("tolerance")] = "abc"
    return lines[:1] + [",".join(first)] + lines[2:]


@pytest.mark.parametrize("edit,words", [(lambda lines: lines[:1], "holds no rows"),
                                        (_tolerance_abc, "column 'tolerance' is not numeric")])
def test_a_results_file_with_no_rows_or_a_bad_cell_is_one_line_naming_it(paper_reference, tmp_path, capsys, edit, words):
    # zero rows once passed the report ("PASS: 0 failing checks")
    lines = (paper_reference[0] / "results.csv").read_text().splitlines()
    bad = tmp_path / "results.csv"
    bad.write_text("\n".join(edit(lines)) + "\n")
    assert main(["report", str(tmp_path), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip()
    assert words in err and str(bad) in err and "\n" not in err


def test_bad_config_names_the_key(tmp_path):
    cfg = tmp_path / "bad.toml"
    cfg.write_text("[tolerances]\npg_inf = -1.0\n")
    assert main(["gate", "--no-plots", "--suite", "paper", "--config", str(cfg), "--out", str(tmp_path)]) == 2


@pytest.mark.parametrize("key,value", [("timing.repeats", "1000000000"), ("timing.perturbation", "1e300"),
                                       ("limits.solve_time_s", "1e300"), ("limits.import_time_s", "1e300"),
                                       ("limits.memory_gib", "1e300"), ("limits.processes", "10000000000"),
                                       ("gap_policy.max_starts", "1000000000000")])
def test_a_config_value_beyond_its_maximum_is_a_one_line_error(tmp_path, capsys, key, value):
    # a billion repeats was a hang, 1e300 s an OverflowError deep in the standard library
    from verification.tolerances import MAXIMA
    table, name = key.split(".")
    cfg = tmp_path / "huge.toml"
    cfg.write_text(f"[{table}]\n{name} = {value}\n")
    assert main(["solve", "fig3", "--config", str(cfg)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and key in err and str(cfg) in err and f"at most {MAXIMA[key]:g}" in err
    cfg.write_text(f"[{table}]\n{name} = {MAXIMA[key]!r}\n")   # the maximum itself is accepted
    from verification.tolerances import load_config
    load_config(cfg)


def test_solve_json_has_the_fixed_keys(capsys):
    assert main(["solve", "fig3", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert {"solver", "status", "success", "cost", "u", "x", "iterations", "solve_time_s",
            "projected_gradient_inf"} <= set(out)
    assert len(out["x"]) == 26 and len(out["u"]) == 25


@pytest.mark.parametrize("solver", ["ipopt", "clarabel", "tests.verification.plugins:correct"])
def test_solve_with_every_solver_kind(solver, capsys, tmp_path):
    path = tmp_path / "qp.toml"
    path.write_text("""horizon = 6
dt = 1.0
[vehicle]
model = "single_integrator"
x0 = [0.0, 0.5]
u_min = [-2.1, -2.1]
u_max = [2.1, 2.1]
[mission]
type = "follow_trajectory"
desired_speed = 2.0
weights = [0.02, 0.02]
""")
    assert main(["solve", str(path), "--solver", solver, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["status"] == "converged" and out["solver"] == solver
    assert out["cost"] == pytest.approx(0.0, abs=1e-8)   # x(1) can reach the trajectory at once
    assert out["projected_gradient_inf"] is not None and out["projected_gradient_inf"] <= 1e-5


def test_a_failed_solve_says_why_in_one_line(capsys):
    assert main(["solve", "fig3", "--solver", "tests.verification.plugins:returns_nan"]) == 1
    lines = capsys.readouterr().out.splitlines()
    assert "status     error" in lines and lines[-1].startswith("message    ") and "contains NaN" in lines[-1]


def test_a_reader_that_leaves_stdout_is_exit_141_not_an_internal_error():
    """audit 13, C2: `solve ... | head` could end in "internal error: BrokenPipeError", exit 3."""
    import subprocess
    import sys
    root = Path(__file__).resolve().parents[2]
    child = subprocess.Popen([sys.executable, "-m", "verification.cli", "solve", "fig1"], cwd=root,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    child.stdout.close()               # the reader is gone before the first line is written
    err = child.stderr.read()
    assert child.wait(timeout=120) == 141 and "internal error" not in err and "Traceback" not in err, err
