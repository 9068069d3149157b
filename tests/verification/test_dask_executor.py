"""The executors: a two-worker Dask LocalCluster gives the local executor's rows, and a worker
that dies during a run (Dask or the local pool) costs a retry, never a row."""
import functools
import json
import os
import signal
import time

import pandas as pd
import pytest
from distributed import Client, LocalCluster

from verification.cli import main
from verification.policy import SUITE, policy_judged
from verification.executors import Chunk, LocalExecutor, evaluate_chunk
from verification.families import suite_scenarios
from verification.rows import read_rows, to_frame
from verification.runner import Task, provenance
from verification.tolerances import Config

from .sweep_helpers import KillFirstChunk, comparable, die_once

KEY = ["index", "solver", "check", "quantity"]


def _paper_tasks(n: int) -> list:
    """Tasks of the first `n` scenarios of the paper suite, one timing repeat each."""
    prov = provenance()
    return [Task(i, family, s, "paper", Config(timing_repeats=1), "paper", prov)
            for i, (family, s) in enumerate(suite_scenarios("paper")[:n])]


CHUNKS_RUN = 2   # of the paper suite's five chunks of 3: both workers busy, a third of the suite's time


def _rows_of_the_reference(frame, paper_reference):
    """Whether `frame`, the rows of `CHUNKS_RUN` chunks of 3, holds exactly the local executor's
    rows of its scenarios: none lost, none twice, the same values (the times aside)."""
    ran = frame[frame["scenario"] != SUITE]
    assert not frame.duplicated(KEY).any() and ran["index"].nunique() == 3 * CHUNKS_RUN
    reference = paper_reference[1]
    reference = reference[reference["index"].isin(ran["index"]) & (reference["scenario"] != SUITE)]
    pd.testing.assert_frame_equal(comparable(ran.sort_values(KEY)), comparable(reference.sort_values(KEY)))
    return True


def test_a_local_dask_cluster_gives_the_rows_of_the_local_executor(tmp_path, fast_config_file, paper_reference):
    out = tmp_path / "dask"
    assert main(["run", "--no-plots", "--suite", "paper", "--out", str(out), "--executor", "dask", "--jobs", "2",
                 "--chunk-size", "3", "--max-chunks", str(CHUNKS_RUN), "--config", fast_config_file]) == 0  # `run`: no gate
    frame = read_rows(out)
    assert _rows_of_the_reference(frame, paper_reference)
    trajectories = json.loads((out / "trajectories.json").read_text())
    reference = json.loads((paper_reference[0] / "trajectories.json").read_text())
    assert set(trajectories) == set(frame.loc[frame["scenario"] != SUITE, "scenario"])
    assert trajectories == {name: reference[name] for name in trajectories}


@pytest.fixture(scope="module")
def cluster():
    """One two-worker cluster for the module's tests that bring their own scheduler."""
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as local, Client(local) as client:
        yield local, client


def test_a_killed_dask_worker_costs_a_retry_not_a_row(tmp_path, cluster, fast_config_file, paper_reference):
    local, client = cluster
    marker = tmp_path / "killed"
    client.register_plugin(KillFirstChunk(str(marker)), name="kill-first-chunk")
    out = tmp_path / "sweep"
    try:
        assert main(["gate", "--no-plots", "--suite", "paper", "--out", str(out), "--executor", "dask",
                     "--scheduler", local.scheduler_address, "--chunk-size", "3", "--max-chunks", str(CHUNKS_RUN),
                     "--config", fast_config_file]) == 1   # INCOMPLETE: the chunks it was not asked to run
    finally:
        client.unregister_worker_plugin("kill-first-chunk")
    assert marker.exists()                      # a worker did die, during the run
    assert _rows_of_the_reference(read_rows(out), paper_reference)   # its chunk ran again, whole


def test_a_dead_local_worker_is_replaced_and_its_chunk_run_again(tmp_path, fast_config_file, paper_reference):
    tasks = _paper_tasks(4)
    chunks = [Chunk(k, (tasks[2 * k], tasks[2 * k + 1])) for k in range(2)]
    executor = LocalExecutor(2, function=functools.partial(die_once, str(tmp_path / "killed")))
    results = dict((chunk.id, result) for chunk, result in executor.run(chunks))
    assert (tmp_path / "killed").exists() and sorted(results) == [0, 1]
    rows = [row for k in (0, 1) for row in results[k].rows]
    assert all(r["check"] != "evaluation_error" and r["quantity"] != "evaluation_error" for r in rows)
    expected = [row for chunk in chunks for row in evaluate_chunk(chunk).rows]
    pd.testing.assert_frame_equal(comparable(to_frame(rows)), comparable(to_frame(expected)))


def test_a_chunk_whose_worker_always_dies_becomes_failed_rows(tmp_path):
    [task] = _paper_tasks(1)
    executor = LocalExecutor(2, retries=1, function=_always_dies)
    [(chunk, result)] = list(executor.run([Chunk(0, (task,))]))
    assert [r["quantity"] for r in result.rows] == ["evaluation_error"]
    assert "died 2 times" in result.rows[0]["detail"] and not result.rows[0]["passed"]


def _always_dies(chunk):
    import os
    os._exit(17)


def test_a_plugin_solver_runs_in_its_own_process_inside_a_dask_worker(tmp_path, cluster, fast_config_file):
    out = tmp_path / "plugin"
    solver = "tests.verification.plugins:correct"
    code = main(["audit", "--no-plots", "--solver", solver, "--suite", "paper", "--out", str(out), "--executor", "dask",
                 "--scheduler", cluster[0].scheduler_address, "--chunk-size", "3", "--max-chunks", "1",
                 "--config", fast_config_file])
    assert code == 1                            # one chunk of five: the gate says INCOMPLETE
    frame = read_rows(out)
    scenarios = frame[frame["scenario"] != SUITE]
    assert scenarios["scenario"].nunique() == 3
    assert scenarios[~policy_judged(scenarios)]["passed"].all()   # the gaps are the policy's, on the whole suite
    statuses = frame[(frame["solver"] == solver) & (frame["check"] == "kkt_paper")]["status"]
    assert set(statuses) == {"converged"}      # (a daemonic worker could not start the plugin's process)


def test_only_the_chunk_whose_worker_dies_is_charged_its_neighbours_finish(tmp_path):
    """A broken pool used to charge every unfinished chunk a death: a chunk running beside the one
    that kills its worker reached "died 3 times" and became evaluation_error rows."""
    tasks = _paper_tasks(6)
    chunks = [Chunk(k, (tasks[k],)) for k in range(6)]
    culprit = tasks[2].scenario.name
    executor = LocalExecutor(2, retries=2, function=functools.partial(_dies_on, culprit, str(tmp_path)))
    results = dict((chunk.id, result) for chunk, result in executor.run(chunks))
    assert sorted(results) == list(range(6))
    failed = {k for k, r in results.items() if any(row["quantity"] == "evaluation_error" for row in r.rows)}
    assert failed == {2}
    assert "died 3 times" in results[2].rows[0]["detail"]
    # 3 of the culprit's runs charged, each alone or as the only one running; the others ran to the end
    assert len(list(tmp_path.glob("run-2-*"))) >= 3
    expected = [row for k in (0, 1, 3, 4, 5) for row in evaluate_chunk(chunks[k]).rows]
    got = [row for k in (0, 1, 3, 4, 5) for row in results[k].rows]
    pd.testing.assert_frame_equal(comparable(to_frame(got)), comparable(to_frame(expected)))


def _dies_on(name, folder, chunk):
    import os
    import uuid
    open(os.path.join(folder, f"run-{chunk.id}-{uuid.uuid4().hex}"), "w").close()
    if any(task.scenario.name == name for task in chunk.tasks):
        os._exit(17)
    return evaluate_chunk(chunk)


def test_workers_that_die_before_marking_a_chunk_end_in_failed_rows_not_a_loop(monkeypatch):
    import verification.executors as executors
    monkeypatch.setattr(executors, "_started_marker", _dies_before_marking)
    [task] = _paper_tasks(1)
    results = list(LocalExecutor(2, retries=1, function=_always_dies).run([Chunk(0, (task,)), Chunk(1, (task,))]))
    assert sorted(chunk.id for chunk, _ in results) == [0, 1]      # each run alone, charged, given up
    assert all("died 2 times" in r.rows[0]["detail"] for _, r in results)


def _dies_before_marking(function, markers, chunk):
    import os
    os._exit(17)


def test_only_the_scenario_whose_worker_dies_is_charged_its_chunk_mates_are_evaluated(tmp_path):
    """Deaths were charged per chunk: the culprit's chunk-mates became evaluation_error rows too."""
    tasks = _paper_tasks(5)
    chunks = [Chunk(0, tuple(tasks[:3])), Chunk(1, tuple(tasks[3:]))]
    culprit = tasks[1].scenario.name
    executor = LocalExecutor(2, retries=1, function=functools.partial(_dies_on, culprit, str(tmp_path)))
    results = dict((chunk.id, result) for chunk, result in executor.run(chunks))
    rows = to_frame(results[0].rows + results[1].rows)
    errors = rows[rows["quantity"] == "evaluation_error"]
    assert list(errors["scenario"]) == [culprit] and "while this scenario was running" in errors["detail"].iloc[0]
    assert [r["scenario"] for r in results[0].rows if r["quantity"] == "evaluation_error"] == [culprit]
    innocent = [row for row in results[0].rows + results[1].rows if row["scenario"] != culprit]
    expected = [row for chunk in (Chunk(0, (tasks[0], tasks[2])), chunks[1]) for row in evaluate_chunk(chunk).rows]
    pd.testing.assert_frame_equal(comparable(to_frame(innocent)), comparable(to_frame(expected)))
    assert list(dict.fromkeys(r["scenario"] for r in results[0].rows)) == [t.scenario.name for t in tasks[:3]]  # task order


def test_a_chunk_that_removes_the_markers_is_evaluated_not_a_crash(tmp_path):
    tasks = _paper_tasks(4)
    chunks = [Chunk(k, (tasks[2 * k], tasks[2 * k + 1])) for k in range(2)]
    executor = LocalExecutor(2, function=functools.partial(_removes_markers_then_dies_once, str(tmp_path / "died")))
    results = dict((chunk.id, result) for chunk, result in executor.run(chunks))
    assert sorted(results) == [0, 1] and (tmp_path / "died").exists()
    assert not any(row["quantity"] == "evaluation_error" for r in results.values() for row in r.rows)


def _removes_markers_then_dies_once(marker, chunk):
    import glob
    import os
    import shutil
    import tempfile
    for folder in glob.glob(os.path.join(tempfile.gettempdir(), "ocp-verify-started-*")):
        shutil.rmtree(folder, ignore_errors=True)
    return die_once(marker, chunk)


def test_a_worker_killed_during_an_audit_is_said_in_the_reports(tmp_path, fast_config_file, monkeypatch):
    """It was on stderr only: the reruns passed and nothing in summary.md or the JUnit said that
    a worker had died. The worker is killed from here while it waits on the audited solver (a
    plugin killed its own worker before; its process may no longer signal it, audit 15)."""
    import threading
    import xml.etree.ElementTree as ET
    marker = tmp_path / "killed"
    monkeypatch.setenv("KILL_ONCE_MARKER", str(marker))
    monkeypatch.setenv("OCP_VERIFY_PLUGIN_WRITABLE", str(tmp_path))   # the marker's folder, granted
    stop = threading.Event()

    def kill_the_worker_named_in_the_marker():
        while not stop.is_set() and not marker.exists():
            time.sleep(0.01)
        if marker.exists():
            os.kill(int(marker.read_text()), signal.SIGKILL)
    killer = threading.Thread(target=kill_the_worker_named_in_the_marker, daemon=True)
    killer.start()
    out = tmp_path / "audit"
    try:
        code = main(["audit", "--no-plots", "--solver", "tests.verification.plugins:has_its_worker_killed_once",
                     "--suite", "paper", "--out", str(out), "--jobs", "2", "--chunk-size", "3", "--config",
                     fast_config_file, "--timing-threshold", "1e9"])
    finally:
        stop.set()
        killer.join(timeout=10)
    assert marker.exists() and code == 0      # the reruns are right: a pass, said with its death
    assert "A worker process died 1 times during this sweep" in (out / "summary.md").read_text()
    props = {p.get("name"): p.get("value") for p in ET.parse(out / "junit.xml").getroot().iter("property")}
    assert props["worker_deaths"] == "1"
    assert not (read_rows(out)["quantity"] == "evaluation_error").any()
