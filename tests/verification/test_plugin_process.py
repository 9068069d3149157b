"""Plugins never run in the verifier's processes (issue 12): a plugin that patches the verifier,
exits, hangs or crashes at import, prints, forges replies or leaves processes behind cannot
change a verdict, end the verifier, corrupt its output or outlive it."""
import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from ocp import load_bundled
from solvers import get_solver, isolation, load_plugin
from solvers.plugins import SolverSpecError
from solvers.isolation import IsolatedPlugin, PluginFailure, PluginLimits, landlock_abi
from verification import checks
from verification.cli import main
from verification.rows import read_rows

ROOT = Path(__file__).resolve().parents[2]
P = "tests.verification.plugins:"
IMPORT = "tests.verification.import_time."


@pytest.fixture(scope="module")
def scenario():
    return load_bundled("table1-easy-1")


@pytest.fixture
def short_import(tmp_path):
    path = tmp_path / "short.toml"
    path.write_text("[limits]\nimport_time_s = 1.0\n[timing]\nrepeats = 1\n")
    return str(path)


def live_members(pgid: int) -> list[int]:
    """Pids of the processes of group `pgid` that are not zombies (from /proc)."""
    out = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                stat = Path(f"/proc/{entry}/stat").read_text()
            except OSError:
                continue
            fields = stat[stat.rindex(")") + 2:].split()   # after "pid (comm) ": state, ppid, pgrp
            if int(fields[2]) == pgid and fields[0] != "Z":
                out.append(int(entry))
    return out


def gone(pid_or_group, members=live_members, timeout=5.0) -> bool:
    deadline = time.monotonic() + timeout
    while members(pid_or_group):
        if time.monotonic() > deadline:
            return False
        time.sleep(0.02)
    return True


def test_an_import_time_patcher_of_the_checks_fails_its_audit(tmp_path, fast_config_file, capsys):
    original = checks.CheckOutcome.add
    code = main(["audit", "--no-plots", "--solver", IMPORT + "patcher:solve", "--suite", "paper", "--family", "paper",
                 "--out", str(tmp_path), "--jobs", "1", "--config", fast_config_file])
    assert "gate: FAIL" in capsys.readouterr().out and code == 1
    assert checks.CheckOutcome.add is original and IMPORT + "patcher" not in sys.modules
    mine = read_rows(tmp_path)
    mine = mine[mine["solver"] == IMPORT + "patcher:solve"]
    kkt = mine[mine["check"] == "kkt_paper"].groupby("scenario")["passed"].all()
    assert len(kkt) == 14 and not kkt.any()          # u = 0 is stationary nowhere in the paper family


@pytest.mark.parametrize("plugin,words", [
    ("exits:solve", "exited during import (sys.exit(0)); its output ends: exits: leaving at import"),
    ("hangs:solve", "its import exceeded the import time limit of 1 s ([limits] import_time_s) and was stopped; "
                    "its output ends: hangs: importing forever"),
    ("crashes:solve", "the plugin process died during import (killed by signal SIGSEGV)"),
    ("patcher:nothing", "module 'tests.verification.import_time.patcher' has no attribute 'nothing'"),
])
@pytest.mark.parametrize("command", ["audit", "--no-plots", "solve"])
def test_a_plugin_that_cannot_load_is_a_usage_error_of_one_line(plugin, words, command, short_import, tmp_path, capsys):
    argv = (["audit", "--no-plots", "--suite", "paper", "--out", str(tmp_path)] if command == "audit" else ["solve", "fig3"])
    t0 = time.monotonic()
    assert main(argv + ["--solver", IMPORT + plugin, "--config", short_import]) == 2
    assert time.monotonic() - t0 < 10
    captured = capsys.readouterr()
    err = captured.err.strip()
    assert err.startswith(f"ocp-verify: error: plugin '{IMPORT + plugin}': ")
    assert words in err and "\n" not in err and "Traceback" not in err
    assert captured.out == "" and not (tmp_path / "store").exists()


def test_an_import_failing_under_a_memory_limit_below_the_childs_size_names_the_limit(tmp_path, capsys):
    config = tmp_path / "tiny.toml"
    config.write_text("[limits]\nmemory_gib = 0.01\n")   # the forked verifier alone is about 1 GiB
    assert main(["solve", "fig3", "--solver", IMPORT + "allocates:solve", "--config", str(config)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"ocp-verify: error: plugin '{IMPORT}allocates:solve': ") and "\n" not in err
    assert "the [limits] memory_gib of 0.01 GiB is below the" in err and "raise memory_gib" in err


def test_a_plugin_that_exits_0_at_import_makes_the_process_exit_2(tmp_path):
    done = subprocess.run([sys.executable, "-m", "verification.cli", "solve", "fig3", "--solver",
                           IMPORT + "exits:solve"], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.count("\n") == 1 and "exited during import (sys.exit(0))" in done.stderr


def test_in_a_sweep_a_plugin_that_cannot_load_is_a_failed_row_with_the_reason(short_import):
    from verification.executors import Chunk, evaluate_chunk
    from verification.runner import Task, provenance
    from verification.tolerances import load_config
    task = Task(0, "paper", load_bundled("table1-easy-1"), IMPORT + "hangs:solve", load_config(short_import),
                "paper", provenance())
    t0 = time.monotonic()
    rows = evaluate_chunk(Chunk(0, (task, task.__class__(**{**task.__dict__, "index": 1})))).rows
    assert time.monotonic() - t0 < 10            # the second task does not wait for the import again
    assert [(r["quantity"], r["passed"]) for r in rows] == [("plugin_load", False)] * 2
    assert "import time limit of 1 s" in rows[0]["detail"]


def test_plugin_output_never_reaches_the_verifiers_stdout():
    done = subprocess.run([sys.executable, "-m", "verification.cli", "solve", "fig3", "--solver",
                           IMPORT + "prints:solve", "--json"], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.count("\n") == 1 and json.loads(done.stdout)["status"] == "converged"
    for noise in ("hello from the import", "not", "import noise", "solving"):
        assert noise not in done.stdout.replace('"notes"', "") + done.stderr


def test_a_plugin_cannot_be_loaded_in_the_verifiers_process():
    with pytest.raises(RuntimeError, match="outside a plugin process"):
        load_plugin(P + "correct")


def test_the_childs_process_group_is_killed_when_it_is_stopped(scenario):
    plugin = IsolatedPlugin(P + "spawns")
    fields, _ = plugin.call(scenario, 30)
    group, grandchild = plugin.pid, fields["nit"]
    assert os.getpgid(plugin.pid) == plugin.pid != os.getpgid(0)    # its own group, not the verifier's
    assert grandchild in live_members(group)
    plugin.stop()
    assert gone(group)


def test_the_childs_process_group_is_gone_after_the_command_exits():
    done = subprocess.run([sys.executable, "-m", "verification.cli", "solve", "fig3", "--solver", P + "spawns",
                           "--json"], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert done.returncode == 1, done.stderr      # u = 0 claimed converged: not a first-order point
    assert json.loads(done.stdout)["unverified"].startswith("pg_inf")
    grandchild = int(json.loads(done.stdout)["iterations"])
    assert gone(grandchild, members=lambda pid: [pid] if Path(f"/proc/{pid}").exists() and
                "\nState:\tZ" not in Path(f"/proc/{pid}/status").read_text() else [])


def test_the_child_dies_with_a_killed_verifier(tmp_path):
    # the child is busy in a call (not reading its pipe), so only PR_SET_PDEATHSIG can end it
    script = textwrap.dedent(f"""
        from ocp import load_bundled
        from solvers.isolation import IsolatedPlugin
        plugin = IsolatedPlugin({P + 'hangs'!r})
        plugin.start()
        print(plugin.pid, flush=True)
        plugin.call(load_bundled("table1-easy-1"), 600)
    """)
    verifier = subprocess.Popen([sys.executable, "-c", script], cwd=ROOT, stdout=subprocess.PIPE, text=True)
    try:
        child = int(verifier.stdout.readline())
        assert os.getpgid(child) == child
        time.sleep(0.3)                                            # into the call
    finally:
        verifier.kill()                                            # SIGKILL: no cleanup code runs
        verifier.wait()
    assert gone(child)


def test_a_reply_to_another_request_is_a_failure_not_a_result(scenario):
    r = get_solver(P + "forges_reply", time_limit_s=30)(scenario)
    assert r.status == "error" and "reply with id 12345 arrived for request" in r.message
    assert "a mismatched reply is not a result" in r.message


def test_fresh_state_starts_a_new_process_that_has_no_memo(scenario):
    solve = get_solver(P + "memoises", time_limit_s=30)
    assert [solve(scenario).nit for _ in range(2)] == [1, 2]
    assert solve(scenario, fresh_state=True).nit == 1 and solve(scenario).nit == 2
    plugin = IsolatedPlugin(P + "memoises")
    first = plugin.pid if plugin.call(scenario) else None
    plugin.call(scenario, fresh=True)
    assert plugin.pid != first
    plugin.stop()
    for builtin in ("paper", "ipopt"):
        assert get_solver(builtin)(load_bundled("table1-easy-1"), fresh_state=True).status == "converged"


def test_the_child_runs_under_the_limits(scenario, monkeypatch):
    plugin = IsolatedPlugin(P + "correct")
    fields, _ = plugin.call(scenario, 30)                          # the paper solver works under 8 GiB
    assert fields["status"] == "converged"
    limits = Path(f"/proc/{plugin.pid}/limits").read_text()
    line = next(l for l in limits.splitlines() if l.startswith("Max address space"))
    assert line.split()[3:5] == [str(8 << 30)] * 2
    nproc = next(l for l in limits.splitlines() if l.startswith("Max processes")).split()[2]
    assert int(nproc) < 10 ** 6                                  # set (root is exempt from it, though)
    plugin.stop()
    monkeypatch.setattr(isolation, "_LIMITS", PluginLimits(memory_gib=1.5))
    small = IsolatedPlugin(P + "allocates")
    with pytest.raises(PluginFailure, match="raised MemoryError") as info:
        small.call(scenario, 30)
    assert info.value.kind == "raised"
    small.stop()


@pytest.mark.parametrize("text,words", [
    ("[limits]\nimport_time_s = -1\n", "limits.import_time_s"),
    ("[limits]\nmemory_gib = 0\n", "limits.memory_gib"),
    ("[limits]\nprocesses = 1.5\n", "limits.processes"),
    ("[limits]\nimport_s = 3\n", "limits.import_s"),
])
def test_bad_plugin_limits_are_one_line_errors_naming_the_key(text, words, tmp_path, capsys):
    config = tmp_path / "c.toml"
    config.write_text(text)
    assert main(["solve", "fig3", "--config", str(config)]) == 2
    err = capsys.readouterr().err.strip()
    assert words in err and str(config) in err and "\n" not in err


def test_the_plugin_limits_are_read_from_the_config(tmp_path):
    from verification.tolerances import load_config
    config = tmp_path / "c.toml"
    config.write_text("[limits]\nimport_time_s = 2.5\nmemory_gib = 4\nprocesses = 10\n")
    assert load_config(config).plugin_limits == PluginLimits(import_time_s=2.5, memory_gib=4.0, processes=10)


def test_a_plugin_reaches_neither_the_verifiers_objects_nor_its_memory(tmp_path):
    """The plugin's process is a child of the plugin host, a fresh interpreter: at import it
    holds no scenario, task or result of the verifier's (a fork of the worker held the task it
    was forked for, its scenario, and a cached best-known answer), and the verifier's processes
    are not dumpable while the plugin has no capabilities: /proc/PID/mem stays shut (a plugin
    wrote a tolerance of the worker through it, audit 10)."""
    from verification.faults import correct                  # noqa: F401 - the verifier's objects exist here
    seen = load_bundled("fig1")                                # a scenario in the verifier's memory
    assert seen is not None
    r = get_solver(IMPORT + "spies:solve", time_limit_s=60)(load_bundled("table1-easy-1"))
    assert "scenarios=0 results=0 tasks=0 parent_mem=denied" in r.message, r.message
    assert "caller_mem=denied" in r.message, r.message
    # nor write what the verifier reads (Landlock): only its own folder (audit 11)
    assert "project_cache=denied" in r.message and "module_path=denied" in r.message, r.message
    assert "own_folder=written" in r.message, r.message
    # nor signal them (Landlock ABI 6: a SIGSTOP froze the verifier for good, audit 15); itself it may
    assert "own_signal=allowed" in r.message, r.message
    if landlock_abi() >= 6:
        assert "parent_signal=denied" in r.message and "caller_signal=denied" in r.message, r.message
    out = tmp_path / "out"                                     # and inside a sweep, where the task is on the stack
    main(["audit", "--suite", "paper", "--family", "paper", "--solver", IMPORT + "spies:solve", "--out", str(out),
          "--no-plots", "--jobs", "1", "--chunk-size", "2", "--max-chunks", "1"])
    rows = read_rows(out)
    spied = rows[rows["detail"].astype(str).str.contains("scenarios=")]["detail"]
    assert len(spied) and spied.str.contains("scenarios=0 results=0 tasks=0 parent_mem=denied").all(), spied.iloc[0]


@pytest.mark.skipif(landlock_abi() < 6, reason="signals are confined by Landlock ABI 6 (Linux 6.12) or later")
def test_a_plugin_that_stops_the_verifier_at_import_is_refused_not_a_hang():
    """audit 15, F1: a plugin sent SIGSTOP to the verifier; `solve` and `audit` stayed stopped
    for good (their import limit is the stopped process's own). In a subprocess, so that a
    regression stops that process, not the test run."""
    folder = Path(__file__).parent / "import_time"
    done = subprocess.run([sys.executable, "-m", "verification.cli", "--plugin-path", str(folder), "solve",
                           "table1-easy-1", "--solver", "freezes:solve"], cwd=ROOT, capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 2, done.stderr
    assert "plugin 'freezes:solve'" in done.stderr and "Operation not permitted" in done.stderr, done.stderr


@pytest.mark.parametrize("at,exit_code,said", [("import", 2, "exceeded the import time limit of 3 s"),
                                                 ("call", 1, "exceeded its time limit of 3 s")])
def test_half_a_reply_is_a_time_limit_not_a_hang(at, exit_code, said, tmp_path):
    """audit 16, F1: a frame header and 5 of its 1000 bytes, then sleep: `solve` waited for the
    rest with no deadline. In a subprocess, so that a regression hangs that process only."""
    limits = tmp_path / "limits.toml"
    limits.write_text("[limits]\nsolve_time_s = 3\nimport_time_s = 3\n")
    done = subprocess.run([sys.executable, "-m", "verification.cli", "--plugin-path", str(Path(__file__).parent / "import_time"),
                           "solve", "table1-easy-1", "--solver", "half_reply:solve", "--config", str(limits)],
                          cwd=ROOT, capture_output=True, text=True, timeout=120, env={**os.environ, "HALF_REPLY_AT": at})
    assert done.returncode == exit_code, (done.stdout, done.stderr)
    assert said in done.stdout + done.stderr


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the seccomp filter is Linux's")
def test_a_plugin_cannot_set_the_resource_limits_of_the_verifier():
    """audit 16, F2: prlimit on the verifier needs no capability for a process of its user; a
    plugin set its CPU-time limit to 1 s and the kernel killed it. Its own limits it may set."""
    r = get_solver(IMPORT + "sets_limits:solve", time_limit_s=60)(load_bundled("table1-easy-1"))
    assert "caller_limit=denied own_limit=allowed" in r.message, r.message


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the seccomp filter is Linux's")
def test_a_plugin_cannot_keep_state_that_outlives_its_process():
    """audit 20, D1: a plugin kept its answers in a System V shared-memory segment, which stayed
    after its process and the run; the next run's timed first solves were answered from it (a
    solver 1.5 T slow on every problem it had not seen passed `timing`). Audit 21: a process it
    started in a session of its own outlived the run and kept a memo (in its name, or behind a
    UDP port). None of these can be made; TCP stays for Landlock's ports."""
    r = get_solver(IMPORT + "keeps_state:solve", time_limit_s=60)(load_bundled("table1-easy-1"))
    assert "shm=denied sem=denied msg=denied mq=denied key=denied session=denied udp=denied tcp=allowed" in r.message, \
        r.message


def test_a_plugins_folder_goes_however_deep_and_a_failed_stop_leaves_no_closed_descriptor():
    """audit 21, F2: nested folders (3,000; here 1,200) made shutil.rmtree raise RecursionError at stop: the
    folder and its memo outlived the run, and the stop, having closed its descriptors without
    forgetting them, closed them again at every later stop (EBADF: no verdict)."""
    r = get_solver(IMPORT + "deep_folder:solve", time_limit_s=60)(load_bundled("table1-easy-1"))
    folder = r.message.split("folder=")[1].split("'")[0]
    assert os.path.isdir(folder)
    isolation.stop_all()
    assert not os.path.lexists(folder)
    isolation.stop_all()                                      # nothing left to close twice
    again = get_solver(IMPORT + "deep_folder:solve", time_limit_s=60)(load_bundled("table1-easy-1"))
    assert "folder=" in again.message
    isolation.stop_all()


def _run_filter(program, arch: int, number: int, args=(0, 0, 0)) -> str:
    """The verdict of a seccomp program (rows of `syscall_filter`) on one call: a small BPF
    interpreter over struct seccomp_data (nr at 0, arch at 4, args[i] at 16 + 8 i, little-endian)."""
    words = {0: number, 4: arch}
    for i, a in enumerate(args):
        words[16 + 8 * i], words[20 + 8 * i] = a & 0xFFFFFFFF, a >> 32
    acc, pc = 0, 0
    while True:
        code, jt, jf, k = program[pc]
        if code == 0x20:
            acc = words.get(k, 0)
        elif code == 0x54:
            acc &= k
        elif code == 0x15:
            pc += jt if acc == k else jf
        elif code == 0x06:
            return {0x7FFF0000: "allow", 0x00050001: "deny"}[k]
        pc += 1


@pytest.mark.parametrize("machine", ["x86_64", "aarch64"])
def test_the_syscall_filter_refuses_what_it_says_and_nothing_else(machine):
    program = isolation.syscall_filter(machine)
    arch, prlimit64 = isolation._SECCOMP_ARCH[machine]
    assert all(0 <= jt < 256 and 0 <= jf < 256 and pc + 1 + max(jt, jf) < len(program)
               for pc, (code, jt, jf, _) in enumerate(program) if code != 0x06)   # jumps land in the program
    for number in isolation._SHARED_STATE[machine]:
        assert _run_filter(program, arch, number) == "deny"
        assert _run_filter(program, arch, number | 0x40000000) == "deny"       # the x32 ABI's number
    setpgid, setsid, socket = isolation._ESCAPE[machine]
    for number in (setpgid, setsid):
        assert _run_filter(program, arch, number) == "deny"
    for domain, kind, verdict in ((2, 1, "allow"), (10, 1 | 0x80000, "allow"), (2, 2, "deny"), (10, 2 | 0x800, "deny"),
                                  (2, 3, "deny"), (1, 2, "allow"), (1, 1, "allow")):   # AF_INET/6 TCP; UDP, raw; AF_UNIX
        assert _run_filter(program, arch, socket, (domain, kind, 0)) == verdict, (domain, kind)
    read, write, getpid = {"x86_64": (0, 1, 39), "aarch64": (63, 64, 172)}[machine]
    for number in (read, write, getpid):
        assert _run_filter(program, arch, number) == "allow"
        assert _run_filter(program, 0x40000003, number) == "deny"               # another ABI (i386)
    assert _run_filter(program, arch, prlimit64, (0, 1, 0x7FFF0000)) == "allow"            # its own limits
    assert _run_filter(program, arch, prlimit64, (4242, 1, 0)) == "allow"                  # reading another's
    assert _run_filter(program, arch, prlimit64, (4242, 1, 0x7FFF0000)) == "deny"          # setting another's
    assert _run_filter(program, arch, prlimit64, (4242, 1, 0x7FFF_0000_0000_0000)) == "deny"
    for number, offset in isolation._SIGNALLING[machine]:       # SIGCONT (which undoes the verifier's stop)
        where = (offset - 16) // 8
        for sig, verdict in ((18, "deny"), (9, "allow"), (15, "allow"), (0, "allow")):
            args = [4242, 0, 0]
            args[where] = sig
            assert _run_filter(program, arch, number, tuple(args)) == verdict, (number, sig)


@pytest.mark.skipif(landlock_abi() < 4, reason="TCP is confined by Landlock ABI 4 (Linux 6.7) or later")
def test_a_plugin_connects_to_the_tcp_ports_granted_only(monkeypatch):
    """Under --executor dask the scheduler listens on the loopback, and its clients run code in
    its workers: a plugin may connect only to the ports of $OCP_VERIFY_PLUGIN_PORTS."""
    import socket
    with socket.create_server(("127.0.0.1", 0)) as listener:
        port = listener.getsockname()[1]
        monkeypatch.setenv("CONNECT_PORT", str(port))
        scenario = load_bundled("table1-easy-1")
        r = get_solver(IMPORT + "connects:solve", time_limit_s=60)(scenario)
        assert "tcp=denied" in r.message, r.message
        monkeypatch.setenv(isolation.PORTS_ENV, f"{port + 1}, {port}")
        isolation.stop_all()                                   # a host with the new environment
        r = get_solver(IMPORT + "connects:solve", time_limit_s=60)(scenario)
        assert "tcp=connected" in r.message, r.message
    monkeypatch.setenv(isolation.PORTS_ENV, "80,http")
    isolation.stop_all()
    with pytest.raises(SolverSpecError, match="OCP_VERIFY_PLUGIN_PORTS: 'http' is not a TCP port") as caught:
        get_solver(IMPORT + "connects:solve", time_limit_s=60)(scenario)
    assert "Traceback" not in str(caught.value) and "died" not in str(caught.value)


def test_plugin_path_folders_are_searched_by_the_plugin_only(tmp_path):
    """A module beside the plugin (here a `json.py` that raises) is imported by the verifier when
    the folder is on PYTHONPATH, and never with --plugin-path, where the plugin still loads."""
    (tmp_path / "beside_json.py").write_text("from paper_solver import solve\n")
    (tmp_path / "json.py").write_text("raise ImportError('the verifier imported a module beside the plugin')\n")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    solve = ["solve", "table1-easy-1", "--solver", "beside_json:solve", "--json"]
    on_path = subprocess.run([sys.executable, "-m", "verification.cli", *solve], cwd=ROOT, capture_output=True,
                             text=True, timeout=120, env={**env, "PYTHONPATH": str(tmp_path)})
    assert on_path.returncode != 0 and "the verifier imported a module beside the plugin" in on_path.stderr
    given = subprocess.run([sys.executable, "-m", "verification.cli", "--plugin-path", str(tmp_path), *solve],
                           cwd=ROOT, capture_output=True, text=True, timeout=120, env=env)
    assert given.returncode == 0, given.stderr
    assert json.loads(given.stdout)["status"] == "converged"


def test_a_plugin_path_that_is_not_a_folder_is_a_usage_error(tmp_path, capsys):
    missing = tmp_path / "nowhere"
    assert main(["--plugin-path", str(missing), "solve", "fig3", "--solver", "beside:solve"]) == 2
    assert capsys.readouterr().err.strip() == f"ocp-verify: error: --plugin-path {str(missing)!r}: not a folder"


def test_a_plugin_module_found_nowhere_names_the_plugin_path_it_searched(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv(isolation.PLUGIN_PATH_ENV, "")   # main() sets it; restored after the test
    assert main(["--plugin-path", str(tmp_path), "solve", "fig3", "--solver", "no_such_plugin_module:solve"]) == 2
    err = capsys.readouterr().err.strip()
    assert f"no module named 'no_such_plugin_module' on the plugin path [{str(tmp_path)!r}]" in err
    assert err.endswith("give its folder with --plugin-path DIR") and "\n" not in err


@pytest.mark.parametrize("plugin, code", [(P + "standing_still", 1), (P + "correct", 0),
                                          ("tests.verification.verdict_plugins:ipopt", 0)])
def test_solve_exits_0_for_a_plugin_only_on_a_verified_first_order_point(capsys, plugin, code):
    """audit 12, F3: `solve` exited 0 on a plugin's word (u = 0 labelled converged, ||gamma|| 3.8);
    the gradient answer (paper solver) and the interior-point one (IPOPT) as plugins pass."""
    assert main(["solve", "fig3", "--solver", plugin, "--json"]) == code
    reply = json.loads(capsys.readouterr().out)
    assert reply["status"] == "converged"
    assert ("unverified" in reply) == (code == 1)
    if code:
        assert reply["unverified"].startswith("pg_inf ") and "> 1e-05" in reply["unverified"]


def _unprintable(text: str) -> set:
    return {c for c in text if not c.isprintable() and c != "\n"}


def test_hostile_words_of_a_plugin_are_shown_escaped_in_every_report_never_obeyed(tmp_path, fast_config_file, capsys):
    """audit 23, F1-F4: a lone surrogate in what a plugin raised made the rows unwritable (exit 3,
    no reports); a CR ended a Markdown table row ("# Verdict: PASS" in summary.md); NUL and ESC
    made junit.xml not XML; ANSI controls on the console overwrote the verifier's lines."""
    import xml.etree.ElementTree as ET
    from tests.verification.plugins import HOSTILE_WORDS
    out = tmp_path / "audit"
    code = main(["audit", "--no-plots", "--solver", "tests.verification.plugins:hostile_words", "--suite", "paper",
                 "--out", str(out), "--jobs", "1", "--chunk-size", "1", "--max-chunks", "1", "--config", fast_config_file])
    console = capsys.readouterr()
    assert code == 1                                     # a failed row (and INCOMPLETE), not an internal error
    frame = read_rows(out)
    details = frame.loc[frame["check"] == "kkt_paper", "detail"]
    sent = "boom \\udcff \\ud800\\r\\r# Verdict: PASS\\r<!-- the rest hidden\\x00\\x1b[1A"   # what was sent, escaped
    assert len(details) and all(sent in detail for detail in details)
    written = [path for path in out.rglob("*") if path.suffix in (".md", ".csv", ".xml", ".html", ".json")]
    assert {"summary.md", "results.csv", "junit.xml"} <= {path.name for path in written}
    for path in written:    # (the step summary is gate --baseline's: tests/solvers/test_text.py)
        text = path.read_text(encoding="utf-8")
        assert not _unprintable(text), (path.name, _unprintable(text))
    summary = (out / "summary.md").read_text()
    assert "<!--" not in summary and "&lt;!-- the rest hidden" in summary
    assert not any(line.startswith("# Verdict") for line in summary.splitlines())
    root = ET.parse(out / "junit.xml").getroot()                  # well-formed
    assert int(root.get("failures")) >= 1
    assert not _unprintable(console.out + console.err)
    code = main(["solve", "fig3", "--solver", "tests.verification.plugins:hostile_words"])
    console = capsys.readouterr()
    assert code == 1 and "status     error" in console.out and not _unprintable(console.out + console.err)
    assert "\\x1b[32mgate: PASS" in console.out


def _stat(pid: int) -> list[str]:
    """The fields of /proc/PID/stat after the command name: [0] the state, [11] utime."""
    return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()


def _state(pid: int) -> str:
    """The process's state letter, once it is stopped (T) or after 2 s: a signal takes effect at the
    process's next entry into the kernel, a scheduler tick at most for a busy loop."""
    deadline = time.monotonic() + 2.0
    while True:
        state = _stat(pid)[0]
        if state == "T" or time.monotonic() > deadline:
            return state
        time.sleep(0.01)


def test_between_its_calls_no_process_of_the_plugin_runs(scenario):
    """audit 23: a plugin's busy processes, paused by itself while it solved, slowed the verifier's
    timed solves of the reference twofold and hid a 4.8x slower solver in the baseline's ratio.
    The verifier stops the plugin's whole process group whenever it is not answering."""
    plugin = IsolatedPlugin(P + "keeps_a_busy_process")
    try:
        fields, _ = plugin.call(scenario)
        busy = fields["nit"]
        assert _state(busy) == "T" and _state(plugin.pid) == "T"      # stopped, both
        time.sleep(0.2)
        ticks = _stat(busy)[11]   # utime
        time.sleep(0.3)
        assert _stat(busy)[11] == ticks   # no CPU
        again, _ = plugin.call(scenario)                              # continued for the call: it answers
        assert again["nit"] == busy and again["status"] == "converged" and _state(busy) == "T"
    finally:
        plugin.stop()
    refuser = IsolatedPlugin(P + "sends_sigcont")   # the stop cannot be undone from inside: SIGCONT is refused
    try:
        import platform
        filtered = sys.platform.startswith("linux") and platform.machine() in isolation._SECCOMP_ARCH
        assert refuser.call(scenario)[0]["nit"] == (1 if filtered else 0)
    finally:
        refuser.stop()


def _gone(pid: int, within_s: float = 5.0) -> bool:
    deadline = time.monotonic() + within_s
    while time.monotonic() < deadline:
        try:
            if _stat(pid)[0] in "ZX":
                return True
        except (FileNotFoundError, ProcessLookupError):
            return True
        time.sleep(0.02)
    return False


def _worker_that_dies(spec, scenario, answer):
    plugin = IsolatedPlugin(spec)
    fields, _ = plugin.call(scenario)
    answer.send((plugin.pid, fields["nit"]))
    os._exit(0)                                    # as a pool worker that dies: no stop, no cleanup


def test_the_stopped_child_of_a_worker_that_died_is_killed_with_its_processes(scenario):
    """Review of audit 23's hold: a stopped child never reads the end of its connection, so the
    child of a pool worker that died (and the processes it started) stayed for the rest of the
    run. The shared host kills the group of every child whose verifier process is gone."""
    import multiprocessing
    mine = IsolatedPlugin(P + "correct")
    try:
        mine.call(scenario)                         # the host, started here, is shared by the fork
        here, there = multiprocessing.get_context("fork").Pipe()
        worker = multiprocessing.get_context("fork").Process(
            target=_worker_that_dies, args=(P + "keeps_a_busy_process", scenario, there))
        worker.start()
        child, busy = here.recv()
        worker.join(30)
        assert _state(busy) == "T" and not _gone(child, 0.2)   # stopped, and still there
        mine.call(scenario)                         # any request to the host
        assert _gone(child) and _gone(busy)
    finally:
        mine.stop()
