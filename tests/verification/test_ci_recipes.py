"""The CI recipes of docs/ci (issue 16, item 4): their shell steps, run as the CI would run them,
in a copy of the checkout whose baseline (main's stored run) is the paper suite's reference run.

The GitHub job sweeps the paper suite again: baseline mode on an unchanged run must pass. The
GitLab job resumes the reference sweep copied into its ci-out/ (no chunk left to run), so that
it exercises the recipe, not the suite, a second time."""
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

yaml = pytest.importorskip("yaml")   # a dependency of dask

REPO = Path(__file__).resolve().parents[2]
KNOWN_ACTIONS = ("actions/checkout@", "actions/setup-python@", "actions/cache@", "actions/cache/restore@",
                 "actions/cache/save@", "actions/upload-artifact@")


@pytest.fixture
def workspace(tmp_path, paper_reference, fast_config_file):
    """A checkout as the CI sees it: the sources the recipes touch copied, the venv linked."""
    ws = tmp_path / "checkout"
    for folder in ("ocp", "paper_solver", "docs/ci", "verification/expected_failures"):
        shutil.copytree(REPO / folder, ws / folder, ignore=shutil.ignore_patterns("__pycache__"))
    for name in ("Makefile", "pyproject.toml"):
        shutil.copy2(REPO / name, ws / name)   # keeps its mtime: `make install` has nothing to do
    # the project's venv behind a venv folder of the checkout's own, installed as of now: the
    # recipe's `make install` finds nothing to do and never reinstalls into the real venv
    venv = ws / ".venv"
    venv.mkdir()
    for part in ("bin", "lib", "lib64", "include"):
        if (REPO / ".venv" / part).exists():
            (venv / part).symlink_to(REPO / ".venv" / part)
    shutil.copy2(REPO / ".venv" / "pyvenv.cfg", venv / "pyvenv.cfg")
    (venv / ".installed").touch()
    # tests never assert wall times (STYLE habit 9): the timing ratio is not judged here
    env = dict(os.environ, OCP_SUITE="paper", PYTHONPATH=str(REPO),
               OCP_GATE_ARGS=f"--config {fast_config_file} --chunk-size 3 --jobs 1 --no-plots --timing-threshold 1e9")
    env.pop("NUMBA_CACHE_DIR", None)
    return ws, env, Path(paper_reference[0])


def _bash(script: str, cwd: Path, env: dict) -> subprocess.CompletedProcess:
    return subprocess.run(["bash", "-e", "-c", script], cwd=cwd, env=env, capture_output=True, text=True, timeout=300)


def test_the_github_actions_job_passes_an_unchanged_run_against_mains_stored_run(workspace, tmp_path):
    ws, env, reference = workspace
    env["GITHUB_STEP_SUMMARY"] = str(tmp_path / "step_summary.md")
    job = yaml.safe_load((REPO / "docs/ci/github-actions.yml").read_text())["jobs"]["gate"]
    ran = []
    for step in job["steps"]:
        if "uses" in step:
            assert step["uses"].startswith(KNOWN_ACTIONS), step["uses"]
            if step["uses"].startswith("actions/cache/restore@") and step["with"]["path"] == "baseline":
                shutil.copytree(reference, ws / "baseline")   # what the cache action restores
            continue
        done = _bash(step["run"], ws, env)
        assert done.returncode == 0, (step["name"], done.stdout[-3000:], done.stderr[-3000:])
        ran.append((step["name"], done.stdout))
    assert [name for name, _ in ran] == ["Install", "Gate", "Keep this run as the next baseline"]
    gate = ran[1][1]
    assert "comparing with main's stored run" in gate and "gate: PASS" in gate and "ocp-verify: PASS" in gate
    assert "**PASS: no regressions**" in (tmp_path / "step_summary.md").read_text()
    assert (ws / "ci-out/junit.xml").is_file() and (ws / "baseline/results.csv").is_file()


def test_the_gitlab_job_fetches_mains_artifacts_and_gates_against_them(workspace, tmp_path):
    ws, env, reference = workspace
    shutil.copytree(reference, ws / "ci-out")   # a finished sweep: --resume runs no chunk
    env["OCP_GATE_ARGS"] += " --resume"
    artifacts = tmp_path / "artifacts.zip"   # main's job artifacts, as the API serves them
    with zipfile.ZipFile(artifacts, "w") as z:   # `paths: [ci-out/]`: the rows and the store beside them
        for path in reference.rglob("*"):
            if path.is_file():
                z.write(path, Path("ci-out") / path.relative_to(reference))
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    fake_curl = bin_dir / "curl"   # writes the artifacts zip to --output, like the artifacts API
    fake_curl.write_text(f"#!{sys.executable}\nimport shutil, sys\n"
                         f"shutil.copy({str(artifacts)!r}, sys.argv[sys.argv.index('--output') + 1])\n")
    fake_curl.chmod(0o755)
    env.update(PATH=f"{bin_dir}{os.pathsep}{env['PATH']}", CI_API_V4_URL="https://gitlab.invalid/api/v4",
               CI_PROJECT_ID="1", CI_JOB_TOKEN="token", CI_DEFAULT_BRANCH="main", CI_JOB_NAME="ocp-verify")
    job = yaml.safe_load((REPO / "docs/ci/gitlab-ci.yml").read_text())["ocp-verify"]
    script = "\n".join(job["before_script"] + job["script"])
    done = _bash(script, ws, env)
    assert done.returncode == 0, (done.stdout[-3000:], done.stderr[-3000:])
    assert "comparing with main's stored run" in done.stdout and "gate: PASS" in done.stdout
    assert (ws / "baseline/results.csv").is_file() and (ws / "ci-out/regressions.md").is_file()
    assert job["artifacts"]["reports"]["junit"] == "ci-out/junit.xml"
