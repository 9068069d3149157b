"""The result store: chunk plans, atomic parts, resume after a killed client, and the one-line
refusals (another sweep's store, an unfinished store, bad executor arguments)."""
import collections
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from verification import store as store_module
from verification.cli import main
from verification.executors import plan_chunks
from verification.families import FAMILIES, suite_scenarios
from verification.rows import read_rows
from verification.store import StoreError, open_store

from .sweep_helpers import comparable

ROOT = Path(__file__).resolve().parents[2]
KEY = ["index", "solver", "check", "quantity"]


def test_chunks_cover_every_task_once_and_mix_the_families():
    families = [f for f, _ in suite_scenarios("full")]
    assert len(families) >= 5000 and set(families) == set(FAMILIES)
    assert collections.Counter(families)["closed_loop_random"] <= 200
    plan = plan_chunks(families, 25)
    assert sorted(i for chunk in plan for i in chunk) == list(range(len(families)))
    assert max(map(len, plan)) == 25 and plan == plan_chunks(families, 25)
    share = collections.Counter(families)
    for chunk in plan[:8]:  # each chunk is a stratified sample: every family within one of its share
        counts = collections.Counter(families[i] for i in chunk)
        for family, n in share.items():
            assert abs(counts[family] - 25 * n / len(families)) < 1.5


def _identity(**changes):
    identity = dict(suite="paper", seed=0, families=None, audited="paper", reference="ipopt",
                    config={"tolerances": {"pg_inf": 1e-5}, "timing_repeats": 1})
    identity.update(changes)
    return identity


def _ids(n=5):
    return [(i, "paper", f"s{i}", f"fp{i}") for i in range(n)]


def _rows(index, n=2):
    return [dict(suite="paper", family="paper", scenario=f"s{index}", index=index, model="m", mission="mi", p=2,
                 K=3, n_obstacles=0, solver="paper", role="audited", check="kkt_paper", quantity=f"q{j}", value=0.1 * j,
                 tolerance=1.0, passed=True, status="converged", detail="", cost=1.5, nit=3,
                 solve_time_s=1e-3, setup_time_s=0.0, git_rev="r", versions="v", machine="m") for j in range(n)]


def _open(folder, resume=False, **changes):
    return open_store(folder, _identity(**changes), _ids(), [[0, 2, 4], [1, 3]], "rev", resume, "local")


def test_parts_are_atomic_and_a_rerun_chunk_replaces_its_rows(tmp_path):
    store, _ = _open(tmp_path / "store")
    store.write_chunk(1, _rows(1) + _rows(3), {})
    store.write_chunk(1, _rows(1) + _rows(3), {})   # the same chunk again: replaced, not appended
    store.write_chunk(0, _rows(0) + _rows(2) + _rows(4), {"s0": {"paper": {"x": [[0.0]]}}})
    assert store.finished() == {0, 1}
    assert not list(store.parts.glob(".*tmp*"))
    frame = store.frame()
    assert list(frame["index"]) == [0, 0, 1, 1, 2, 2, 3, 3, 4, 4] and not frame.duplicated(KEY).any()
    assert store.trajectories() == {"s0": {"paper": {"x": [[0.0]]}}}
    manifest = json.loads((store.folder / "manifest.json").read_text())
    assert manifest["suite"] == "paper" and manifest["revision"] == "rev"
    assert [c["scenarios"] for c in manifest["chunks"]] == [[[0, "paper", "s0"], [2, "paper", "s2"], [4, "paper", "s4"]],
                                                           [[1, "paper", "s1"], [3, "paper", "s3"]]]


def test_parts_are_csv_without_pyarrow_and_parquet_with_it(tmp_path, monkeypatch):
    monkeypatch.setattr(store_module, "_PARQUET", False)
    store, _ = _open(tmp_path / "csv")
    assert store.write_chunk(0, _rows(0), {}).suffix == ".csv"
    pd.testing.assert_frame_equal(store.frame(), read_rows(store.rows_part(0)))
    pytest.importorskip("pyarrow")
    monkeypatch.setattr(store_module, "_PARQUET", True)
    assert store.write_chunk(0, _rows(0), {}).suffix == ".parquet" and store.rows_part(0).suffix == ".parquet"
    assert len(store.frame()) == 2


@pytest.mark.parametrize("change,words", [
    (dict(suite="default"), "--suite 'paper', this command has 'default'"),
    (dict(seed=3), "--seed 0, this command has 3"),
    (dict(families=["convex"]), "--family (all of the suite's), this command has ['convex']"),
    (dict(audited="m:f"), "--solver 'paper', this command has 'm:f'"),
    (dict(config={"tolerances": {"pg_inf": 1e-5}, "timing_repeats": 5}), "--config timing_repeats = 1"),
])
def test_resume_refuses_the_store_of_another_sweep(tmp_path, change, words):
    store, _ = _open(tmp_path / "store")
    store.write_chunk(0, _rows(0), {})
    with pytest.raises(StoreError, match="cannot resume") as info:
        _open(tmp_path / "store", resume=True, **change)
    assert words in str(info.value)
    resumed, note = _open(tmp_path / "store", resume=True)
    assert resumed.finished() == {0} and "1 of 2 chunks" in note


def test_an_unfinished_store_is_never_replaced_without_resume(tmp_path):
    store, _ = _open(tmp_path / "store")
    store.write_chunk(0, _rows(0), {})
    with pytest.raises(StoreError, match=r"unfinished sweep \(1 of 2 chunks\).*--resume"):
        _open(tmp_path / "store")
    store.write_chunk(1, _rows(1), {})
    fresh, _ = _open(tmp_path / "store")          # a finished sweep is replaced by a new one
    assert fresh.finished() == set()


def test_resume_refuses_when_the_scenarios_changed(tmp_path):
    store, _ = _open(tmp_path / "store")
    store.write_chunk(0, _rows(0), {})
    ids = _ids()
    ids[3] = (3, "paper", "s3", "another fingerprint")
    with pytest.raises(StoreError, match="scenarios of chunk 1 differ"):
        open_store(tmp_path / "store", _identity(), ids, [[0, 1, 2, 3, 4]], "rev", True, "local")


def _part_stats(parts: Path) -> dict:
    return {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in parts.glob("chunk-*") if p.is_file()}


def test_a_killed_client_resumes_without_recomputing_or_duplicating(tmp_path, fast_config_file, paper_reference):
    out = tmp_path / "sweep"
    argv = ["run", "--no-plots", "--suite", "paper", "--out", str(out), "--jobs", "1", "--chunk-size", "2",
            "--executor", "local", "--config", fast_config_file]
    log = tmp_path / "client.log"
    with open(log, "wb") as stderr:
        process = subprocess.Popen([sys.executable, "-m", "verification.cli", *argv], cwd=ROOT,
                                   start_new_session=True, stdout=subprocess.DEVNULL, stderr=stderr)
    parts = out / "store" / "parts"
    try:
        deadline = time.monotonic() + 60
        while not list(parts.glob("chunk-*.csv")) + list(parts.glob("chunk-*.parquet")):
            assert process.poll() is None and time.monotonic() < deadline, log.read_text()
            time.sleep(0.02)
    finally:
        os.killpg(process.pid, signal.SIGKILL)   # the client and anything it started
        process.wait()
    before = _part_stats(parts)
    manifest = json.loads((out / "store" / "manifest.json").read_text())
    n_chunks = len(manifest["chunks"])
    finished = {int(name[6:11]) for name in before if not name.endswith(".trajectories.json")}
    assert 1 <= len(finished) < n_chunks

    assert main(argv) == 2                      # without --resume the unfinished store is kept
    assert main(argv + ["--resume"]) == 0
    after = _part_stats(parts)
    assert {name: after[name] for name in before} == before   # not rewritten, let alone recomputed
    runs = json.loads((out / "store" / "manifest.json").read_text())["runs"]
    assert len(runs) == 2 and set(runs[1]["pending"]) == set(range(n_chunks)) - finished
    frame = read_rows(out)
    assert not frame.duplicated(KEY).any()
    pd.testing.assert_frame_equal(comparable(frame), comparable(paper_reference[1]))


def test_a_part_changed_on_disk_during_the_run_fails_the_run(tmp_path, fast_config_file, monkeypatch, capsys):
    # a plugin (same user) rewrites the finished parts so that every row passes: the digests
    # this process kept of what it wrote catch it, and the run fails instead of passing. Landlock
    # keeps a plugin out of the output folder; granted it (as where the kernel has no Landlock),
    # the digests still catch it
    monkeypatch.setenv("TAMPER_OUT", str(tmp_path))
    monkeypatch.setenv("OCP_VERIFY_PLUGIN_WRITABLE", str(tmp_path))
    # two chunks of one scenario: the plugin rewrites the first chunk's part during the second
    code = main(["audit", "--no-plots", "--solver", "tests.verification.plugins:tampers", "--suite", "paper",
                 "--out", str(tmp_path), "--jobs", "1", "--chunk-size", "1", "--max-chunks", "2",
                 "--config", fast_config_file])
    err = capsys.readouterr().err
    assert code == 1 and "changed on disk after this run wrote it (not by the verifier)" in err
    assert "chunk-00000" in err and "INCOMPLETE" not in err   # the tampering is the verdict, not the stop


def test_a_resumed_sweep_checks_the_parts_it_found_too(tmp_path, fast_config_file, monkeypatch, capsys):
    # the first run stops after one chunk; the resumed one audits a plugin that rewrites that
    # chunk's part during the sweep: the digest taken when the sweep reopened catches it
    args = ["audit", "--no-plots", "--suite", "paper", "--family", "paper", "--out", str(tmp_path), "--jobs", "1",
            "--chunk-size", "1", "--max-chunks", "1", "--config", fast_config_file]   # one scenario per run
    monkeypatch.setenv("TAMPER_OUT", str(tmp_path))
    monkeypatch.setenv("OCP_VERIFY_PLUGIN_WRITABLE", str(tmp_path))   # as without Landlock
    assert main(args + ["--solver", "tests.verification.plugins:tampers"]) == 1   # INCOMPLETE
    capsys.readouterr()
    code = main(args + ["--solver", "tests.verification.plugins:tampers", "--resume"])
    err = capsys.readouterr().err
    assert code == 1 and "changed on disk after this run found it, resuming (not by the verifier)" in err


@pytest.mark.parametrize("tamper", ["rewrite", "remove"])
def test_a_part_this_process_wrote_is_checked_before_it_is_read_back(tmp_path, tamper):
    from verification.errors import StoreTampered
    store, _ = _open(tmp_path / "store")
    store.write_chunk(0, _rows(0), {"s0": {"paper": {"x": [[0.0, 0.0]]}}})
    assert len(store.frame()) == 2 and set(store.trajectories()) == {"s0"}
    part = store.rows_part(0)
    if tamper == "rewrite":
        part.write_bytes(part.read_bytes() + b"\n")
    else:
        part.unlink()
    with pytest.raises(StoreTampered, match="changed on disk after this run wrote it"):
        store.frame()


def test_usage_errors_of_a_sweep_exit_2_with_one_line(tmp_path, fast_config_file, paper_reference, capsys):
    other = tmp_path / "other"
    shutil.copytree(paper_reference[0] / "store", other / "store")
    cases = [
        (["run", "--no-plots", "--suite", "closed_loop", "--resume", "--out", str(other)], "--suite 'paper', this command has 'closed_loop'"),
        (["gate", "--no-plots", "--executor", "nope"], "--executor 'nope': must be one of local, dask"),
        (["run", "--no-plots", "--scheduler", "tcp://127.0.0.1:9"], "needs --executor dask"),
        (["audit", "--no-plots", "--solver", "tests.verification.plugins:correct", "--chunk-size", "0"], "--chunk-size must be >= 1"),
        (["run", "--no-plots", "--executor", "dask", "--scheduler", "tcp://127.0.0.1:9", "--connect-timeout", "0.5"],
         "cannot reach the Dask scheduler at tcp://127.0.0.1:9"),
    ]
    for argv, words in cases:
        if "--out" not in argv:
            argv = argv + ["--out", str(tmp_path / "fresh")]
        assert main(argv + ["--suite", "paper"] * ("--suite" not in argv) + ["--config", fast_config_file]) == 2
        err = capsys.readouterr().err.strip()
        assert words in err and "\n" not in err and "Traceback" not in err, (argv, err)
    assert not (tmp_path / "fresh").exists()     # a refused command leaves no store behind
    assert sorted(os.listdir(other / "store" / "parts")) == sorted(os.listdir(paper_reference[0] / "store" / "parts"))


def test_a_new_sweep_moves_only_the_projects_files_away(tmp_path):
    folder = tmp_path / "store"
    store, _ = _open(folder)
    store.write_chunk(0, _rows(0), {"s0": {}})
    store.write_chunk(1, _rows(1), {})
    (folder / "notes.txt").write_text("mine")
    (folder / "parts" / "my-table.csv").write_text("mine too")
    first = json.loads((folder / "manifest.json").read_text())
    parts = [store.rows_part(0).name, store.rows_part(1).name]
    fresh, note = _open(folder)
    assert fresh.finished() == set() and f"moved to {folder / 'replaced'}" in note
    assert (folder / "notes.txt").read_text() == "mine" and (folder / "parts" / "my-table.csv").is_file()
    replaced = folder / "replaced"
    assert json.loads((replaced / "manifest.json").read_text()) == first
    assert sorted(p.name for p in (replaced / "parts").iterdir()) == sorted(["chunk-00000.trajectories.json", *parts])
    fresh.write_chunk(0, _rows(0), {})
    fresh.write_chunk(1, _rows(1), {})
    (replaced / "parts" / "kept.txt").write_text("a user's file in replaced/")
    _open(folder)                                   # one generation: the older one's own files go
    assert sorted(p.name for p in (replaced / "parts").iterdir()) == sorted(["kept.txt", *parts])
    assert (folder / "notes.txt").is_file()


def test_chunks_without_a_manifest_are_never_taken_for_finished_ones(tmp_path):
    folder = tmp_path / "store"
    (folder / "parts").mkdir(parents=True)
    (folder / "parts" / "chunk-00000.csv").write_text("stale")
    store, _ = _open(folder, resume=True)
    assert store.finished() == set() and (folder / "replaced" / "parts" / "chunk-00000.csv").is_file()


def test_a_second_sweep_on_a_locked_store_is_refused_naming_the_holder(tmp_path):
    folder = tmp_path / "store"
    with store_module.locked(folder, "ocp-verify run --out X"):
        with pytest.raises(StoreError, match=rf"in use by another sweep \(pid {os.getpid()}, started .*: "
                                             r"ocp-verify run --out X\)"):
            with store_module.locked(folder):
                pass
    with store_module.locked(folder):               # released at the end of the block
        pass


def test_a_lock_of_a_killed_process_does_not_block(tmp_path):
    folder = tmp_path / "store"
    holder = subprocess.Popen([sys.executable, "-c", "import sys, time\nfrom verification.store import locked\n"
                               f"with locked({str(folder)!r}):\n    print('held', flush=True); time.sleep(600)"],
                              cwd=ROOT, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        with pytest.raises(StoreError, match=f"pid {holder.pid}"):
            with store_module.locked(folder):
                pass
    finally:
        holder.kill()
        holder.wait()
    with store_module.locked(folder):
        pass


def test_two_concurrent_sweeps_on_one_out_give_one_refusal(tmp_path, fast_config_file):
    out, marker = tmp_path / "out", tmp_path / "marker"
    argv = [sys.executable, "-m", "verification.cli", "audit", "--solver", "tests.verification.plugins:waits_for_marker",
            "--suite", "paper", "--family", "paper", "--chunk-size", "1", "--max-chunks", "1", "--jobs", "1",
            "--out", str(out), "--config", fast_config_file]
    env = {**os.environ, "OCP_VERIFY_TEST_MARKER": str(marker)}
    first = subprocess.Popen(argv, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 60            # until the first holds the lock (its plugin waits)
        while f'"pid": {first.pid}' not in ((out / "store" / ".lock").read_text()
                                           if (out / "store" / ".lock").exists() else ""):
            assert first.poll() is None and time.monotonic() < deadline
            time.sleep(0.02)
        second = subprocess.run(argv, cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
        marker.touch()
        out_first, err_first = first.communicate(timeout=120)
    finally:
        first.kill()
    assert second.returncode == 2 and second.stdout == ""
    assert second.stderr.count("\n") == 1 and f"in use by another sweep (pid {first.pid}, started " in second.stderr
    assert "ocp-verify audit --solver tests.verification.plugins:waits_for_marker" in second.stderr
    assert first.returncode == 1 and "gate: INCOMPLETE" in out_first, err_first   # one chunk of 14: ran, unrefused
    assert len(list((out / "store" / "parts").glob("chunk-*.*[tv]"))) == 1


def test_a_users_file_in_the_store_survives_a_new_run(tmp_path, fast_config_file, paper_reference):
    out = tmp_path / "out"
    shutil.copytree(paper_reference[0] / "store", out / "store")
    (out / "store" / "README.txt").write_text("my notes on this sweep")
    old = sorted(p.name for p in (out / "store" / "parts").glob("chunk-*"))
    assert main(["run", "--no-plots", "--suite", "paper", "--out", str(out), "--jobs", "1", "--chunk-size", "3", "--max-chunks", "1",
                 "--config", fast_config_file]) == 0
    assert (out / "store" / "README.txt").read_text() == "my notes on this sweep"
    assert sorted(p.name for p in (out / "store" / "replaced" / "parts").iterdir()) == old
    assert len(read_rows(out).query("scenario != '(suite)'")["scenario"].unique()) == 3


def test_a_tampered_passed_column_is_read_back_as_failing(tmp_path, monkeypatch):
    rows = _rows(0, n=3)
    rows[1].update(value=2.0, tolerance=1.0)                  # fails: 2 > 1
    rows[2].update(value=float("nan"), tolerance=1.0)         # fails: NaN
    frame = pd.DataFrame(rows)
    frame["passed"] = True                                    # what an edited file claims
    frame.to_csv(tmp_path / "results.csv", index=False)
    assert list(read_rows(tmp_path)["passed"]) == [True, False, False]
    monkeypatch.setattr(store_module, "_PARQUET", False)
    store, _ = _open(tmp_path / "store")
    path = store.write_chunk(0, rows, {})
    frame.to_csv(path, index=False)                           # a tampered part in the store
    assert list(store.frame()["passed"]) == [True, False, False]


def test_pyarrow_is_a_dependency_so_parts_are_parquet(tmp_path):
    """Issue 16 (9): one store format. pyarrow is in pyproject's dependencies, so it is here."""
    import pyarrow  # noqa: F401 - a failure to import is the finding
    assert store_module._PARQUET
    store, _ = _open(tmp_path / "parquet")
    assert store.write_chunk(0, _rows(0), {}).suffix == ".parquet"
