"""Hostile input (issue 16, item 5): every case is exit code 2 and one line naming the file (or the
option) and the key, never a traceback, a hang or unbounded memory.

Each case runs under a hang guard: SIGALRM after `GUARD_S` seconds (a FIFO that blocked the
reader would otherwise hang the suite), and it must finish within `CASE_S` seconds of
`time.monotonic()` — a bound on hanging, not a speed claim. The bombs also bound the growth of
the peak RSS of this process (`resource.getrusage`): a 339 KB dotted key used to take 3.9 GB.
"""
import os
import resource
import signal
import time
from contextlib import contextmanager

import pytest

from ocp import ScenarioError, load_scenario
from ocp.magnitudes import check_magnitudes
from ocp.safe_read import MAX_DEPTH, MAX_KEY_PARTS, prescan, read_toml
from verification.cli import main
from verification.tolerances import load_config

CASE_S = 2.0
GUARD_S = 10
RSS_GROWTH_MIB = 200

VALID = """name = "hostile"
horizon = 6
dt = 1.0
[vehicle]
model = "single_integrator"
x0 = [0.0, 0.0]
u_min = [-2.0, -2.0]
u_max = [2.0, 2.0]
[mission]
type = "reach_point"
desired_speed = 2.0
weights = [0.02]
target = [10.0, 0.0]
[[obstacles]]
shape = "disc"
center = [5.0, 0.5]
radius = 1.0
"""


@pytest.fixture(scope="module", autouse=True)
def imported():
    """What the commands import on first use (CasADi, numba, …), imported before the clock starts:
    the bound is on handling the input, not on loading the libraries."""
    import closed_loop  # noqa: F401
    import closed_loop.metrics  # noqa: F401
    import closed_loop.output  # noqa: F401
    import verification.best_known  # noqa: F401
    import verification.executors  # noqa: F401
    import verification.policy  # noqa: F401
    import verification.runner  # noqa: F401
    import verification.store  # noqa: F401


def _peak_mib() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


@contextmanager
def bounded():
    """Fail on a hang (SIGALRM), on more than CASE_S seconds and on RSS growth."""
    def alarm(signum, frame):
        raise TimeoutError(f"hung for {GUARD_S} s")

    old = signal.signal(signal.SIGALRM, alarm)
    signal.alarm(GUARD_S)
    rss0, t0 = _peak_mib(), time.monotonic()
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
    assert time.monotonic() - t0 < CASE_S
    assert _peak_mib() - rss0 < RSS_GROWTH_MIB


def _cli(argv, capsys) -> str:
    """Run the CLI bounded; it must exit 2 with exactly one line; returns that line."""
    with bounded():
        try:
            code = main(argv)
        except SystemExit as exc:  # argparse's own errors (OneLineParser) leave by SystemExit(2)
            code = exc.code
    err = capsys.readouterr().err
    assert code == 2, err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    return err


def _write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return path


def _scenario(**replace) -> str:
    text = VALID
    for old, new in replace.items():
        text = text.replace(old.replace("_eq_", " = "), new)
    return text


# -- the file itself ---------------------------------------------------------------------------

def _fifo(tmp_path):
    path = tmp_path / "fifo.toml"
    os.mkfifo(path)
    return path


def _dev_zero_link(tmp_path):
    path = tmp_path / "zero.toml"
    path.symlink_to("/dev/zero")
    return path


def _sparse_oversized(tmp_path):
    path = _write(tmp_path, "big.toml", VALID)
    os.truncate(path, 1_000_001)
    return path


FILES = {
    "fifo": (_fifo, "is a FIFO"),
    "symlink to /dev/zero": (_dev_zero_link, "is a device (through a symlink)"),
    "directory": (lambda t: t, "is a directory"),
    "dangling symlink": (lambda t: (t / "dangle.toml").symlink_to(t / "nothing") or t / "dangle.toml",
                         "cannot read"),
    "1 MB + 1 byte": (_sparse_oversized, "at most 1000000"),
    "not UTF-8": (lambda t: (t / "latin1.toml").write_bytes(b"name = \"\xe9\"\n") and t / "latin1.toml",
                  "not UTF-8"),
}


@pytest.mark.parametrize("case", FILES)
def test_a_file_that_is_not_a_small_regular_utf8_file_is_refused(tmp_path, capsys, case):
    make, message = FILES[case]
    path = make(tmp_path)
    with bounded(), pytest.raises(ScenarioError, match="key '<file>'") as info:
        load_scenario(path)
    assert message in str(info.value) and str(path) in str(info.value)
    assert message in _cli(["solve", str(path)], capsys)
    line = _cli(["solve", "fig3", "--config", str(path)], capsys)  # the config loader reads the same way
    assert message in line and str(path) in line


def test_a_file_growing_while_read_is_read_at_most_limit_plus_one_bytes(tmp_path, monkeypatch):
    """/proc files report size 0 and then yield more: the read itself is bounded."""
    path = _write(tmp_path, "grows.toml", "# x\n")
    real_read, asked = os.read, []

    def endless(fd, n):
        asked.append(n)
        return b"#" * n

    monkeypatch.setattr(os, "read", endless)
    with bounded(), pytest.raises(ScenarioError, match="more than 1000000 bytes"):
        read_toml(path)
    assert sum(asked) == 1_000_001
    monkeypatch.setattr(os, "read", real_read)


def test_a_byte_order_mark_is_accepted(tmp_path):
    path = tmp_path / "bom.toml"
    path.write_bytes(b"\xef\xbb\xbf" + VALID.encode())
    assert load_scenario(path).name == "hostile"


# -- structure bombs ---------------------------------------------------------------------------

BOMBS = {
    "4 KB array nesting": ("a = " + "[" * 2000 + "]" * 2000, "nested more than 32"),
    "inline-table nesting": ("a = " + "{ b = " * 1000 + "1" + " }" * 1000, "key path of more than 32"),
    "array of inline tables": ("a = " + "[{ b = " * 500 + "1" + "}]" * 500, "nested more than 32"),
    "339 KB dotted key": ("a" + ".a" * 170_000 + " = 1\n", "key path of more than 32"),
    "long table header": ("[" + ".".join(["t"] * 5000) + "]\n", "table header of more than 32"),
    "long array-of-tables header": ("[[" + ".".join(["t"] * 5000) + "]]\n", "table header of more than 32"),
    "header plus dotted key": ("[" + ".".join(["t"] * 20) + "]\n" + ".".join(["k"] * 13) + " = 1\n",
                               "key path of more than 32"),
}


@pytest.mark.parametrize("case", BOMBS)
def test_a_nesting_or_key_path_bomb_is_refused_before_parsing(tmp_path, capsys, case):
    text, message = BOMBS[case]
    path = _write(tmp_path, "bomb.toml", text)
    with bounded(), pytest.raises(ScenarioError, match="key '<toml>'") as info:
        load_scenario(path)
    assert message in str(info.value) and str(path) in str(info.value)
    assert message in _cli(["solve", str(path)], capsys)
    assert message in _cli(["run", "--config", str(path), "--out", str(tmp_path / "out")], capsys)
    with bounded(), pytest.raises(ScenarioError, match=message):
        load_config(path)


@pytest.mark.parametrize("text", [
    "a = " + "[" * MAX_DEPTH + "]" * MAX_DEPTH,
    ".".join(["k"] * MAX_KEY_PARTS) + " = 1",
    "[" + ".".join(["t"] * (MAX_KEY_PARTS - 1)) + "]\nk = 1",
    "a = \"" + "[" * 100 + "\"\nb = '" + "{" * 100 + "'\nc = \"\"\"\n" + "[" * 100 + "\n\"\"\"",
    '"a.b.c.d.e.f.g.h.i.j.k.l.m.n.o.p.q.r.s.t.u.v.w.x.y.z.0.1.2.3.4.5.6.7" = 1  # [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[',
])
def test_structure_at_the_limits_or_inside_strings_passes_the_prescan(text):
    prescan(text)


# -- magnitudes --------------------------------------------------------------------------------

MAGNITUDES = {
    "dt = 1e300": ({"dt_eq_1.0": "dt = 1e300"}, "dt", "sample time must be within"),
    "dt = 1e-9": ({"dt_eq_1.0": "dt = 1e-9"}, "dt", "sample time must be within"),
    "K = 100000": ({"horizon_eq_6": "horizon = 100000"}, "horizon", "at most 10000"),
    "x0 = 1e7": ({"x0_eq_[0.0, 0.0]": "x0 = [1e7, 0.0]"}, "vehicle.x0", "a position must be within"),
    "target = -1e9": ({"target_eq_[10.0, 0.0]": "target = [-1e9, 0.0]"}, "mission.target", "a position"),
    "radius = 1e-300": ({"radius_eq_1.0": "radius = 1e-300"}, "obstacles[0].radii", "a size must be within"),
    "radius = 1e7": ({"radius_eq_1.0": "radius = 1e7"}, "obstacles[0].radii", "a size must be within"),
    "u_max·dt·K = 6e6": ({"u_max_eq_[2.0, 2.0]": "u_max = [1e6, 2.0]"}, "vehicle.u_max", "reach dt·K·|u|"),
    "desired_speed·dt·K": ({"desired_speed_eq_2.0": "desired_speed = 1e6"}, "mission.desired_speed", "reach"),
    "weight = 1e300": ({"weights_eq_[0.02]": "weights = [1e300]"}, "mission.weights", "a weight"),
    # its square underflows to 0 and J is 0/0 where the path reaches the target
    "smoothing = 1e-200": ({"weights_eq_[0.02]": "weights = [0.02]\nsmoothing = 1e-200"}, "mission.smoothing",
                           "a size must be within"),
    # integers too large for a float: math.isfinite raised OverflowError, exit 3 (audit 18)
    "dt = 10^400": ({"dt_eq_1.0": "dt = 1" + "0" * 400}, "dt", "must be finite"),
    "x0 = 10^400": ({"x0_eq_[0.0, 0.0]": "x0 = [1" + "0" * 400 + ", 0.0]"}, "vehicle.x0", "must be finite"),
    "K = 10^400": ({"horizon_eq_6": "horizon = 1" + "0" * 400}, "horizon", "at most 10000"),
    # past Python's 4300 digits for reading an integer, tomllib itself raised ValueError, exit 3 (audit 19)
    "K = 10^5000": ({"horizon_eq_6": "horizon = 1" + "0" * 5000}, "<toml>", "a number too long to read"),
}


@pytest.mark.parametrize("case", MAGNITUDES)
def test_numbers_outside_the_meaningful_range_are_refused(tmp_path, capsys, case):
    changes, key, message = MAGNITUDES[case]
    text = _scenario(**changes)
    assert text != VALID
    path = _write(tmp_path, "big-numbers.toml", text)
    with bounded(), pytest.raises(ScenarioError, match=message) as info:
        load_scenario(path)
    assert info.value.key == key and str(path) in str(info.value)
    line = _cli(["solve", str(path)], capsys)
    assert f"key '{key}'" in line


def test_every_family_and_bundled_scenario_is_inside_the_magnitude_bounds():
    from ocp import bundled_path, bundled_scenarios
    from verification.families import suite_scenarios
    for _family, scenario in suite_scenarios("default", seed=0):  # every family (the full suite: 2 s more)
        check_magnitudes(scenario)
    for name in bundled_scenarios():
        load_scenario(bundled_path(name))  # the loader applies the bounds


# -- command-line values -----------------------------------------------------------------------

OPTIONS = {
    "--seed -1": (["run", "--seed", "-1"], "--seed must be >= 0, got -1"),
    "--seed 2**40": (["gate", "--seed", str(2**40)], "--seed must be <= 4294967295"),
    "--jobs 0": (["run", "--jobs", "0"], "--jobs must be >= 1, got 0"),
    "--jobs x": (["run", "--jobs", "x"], "argument --jobs: invalid int value"),
    "--chunk-size 0": (["run", "--chunk-size", "0"], "--chunk-size must be"),
    "--max-chunks -2": (["run", "--max-chunks", "-2"], "--max-chunks must be"),
    "--connect-timeout inf": (["run", "--connect-timeout", "inf"], "--connect-timeout must be a finite number"),
    "--connect-timeout nan": (["run", "--connect-timeout", "nan"], "--connect-timeout must be a finite number"),
    "faults --jobs -1": (["faults", "--jobs", "-1"], "--jobs must be"),
    "simulate --steps 0": (["simulate", "fig3", "--steps", "0"], "--steps must be"),
    "simulate --replan-every -1": (["simulate", "fig3", "--replan-every", "-1"], "--replan-every must be"),
    "simulate --budget-ms nan": (["simulate", "fig3", "--budget-ms", "nan"], "--budget-ms must be a finite"),
    "simulate --random-motion -1": (["simulate", "fig3", "--random-motion", "-1"], "--random-motion must be"),
    "--out /proc/x": (["run", "--out", "/proc/x"], "virtual file system proc"),
    "--out /sys/x": (["gate", "--out", "/sys/x/y"], "virtual file system sysfs"),
    "--suite bogus": (["run", "--suite", "bogus"], "unknown suite 'bogus'; known: ['closed_loop', 'default', 'full'"),
    "--family bogus": (["run", "--family", "bogus"], "unknown families ['bogus']; known: ['3d', 'closed_loop_paper'"),
    "solve unknown name": (["solve", "no-such-scenario"], "nor a bundled scenario; bundled: fig1, fig2a"),
}


@pytest.mark.parametrize("case", OPTIONS)
def test_a_bad_command_line_value_is_one_line_exit_2(tmp_path, capsys, monkeypatch, case):
    argv, message = OPTIONS[case]
    monkeypatch.chdir(tmp_path)  # the default --out folders land here, untouched
    assert message in _cli(argv, capsys)
    assert not (tmp_path / "reports").exists() and not (tmp_path / "closed_loop_out").exists()


def test_out_naming_a_file_is_refused(tmp_path, capsys):
    file = _write(tmp_path, "a-file", "x")
    assert "exists and is not a directory" in _cli(["run", "--out", str(file)], capsys)
    assert "is not a directory" in _cli(["simulate", "fig3", "--out", str(file / "below")], capsys)


def test_out_in_an_unwritable_directory_is_refused(tmp_path, capsys, monkeypatch):
    locked = tmp_path / "locked"
    locked.mkdir()
    if os.geteuid() == 0:  # root writes anywhere: what the check asks the OS is replaced instead
        real = os.access
        monkeypatch.setattr(os, "access", lambda p, mode: False if str(p) == str(locked) else real(p, mode))
    else:
        locked.chmod(0o500)
    assert "is not writable" in _cli(["run", "--out", str(locked / "reports")], capsys)


def test_version_is_printed(capsys):
    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0
    assert capsys.readouterr().out.startswith("ocp-verify ")


def test_suite_and_family_choices_are_in_the_help(capsys):
    with pytest.raises(SystemExit):
        main(["run", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "default | paper" in text and "closed_loop_unicycle" in text and "nonlinear" in text


# -- wall-time limits --------------------------------------------------------------------------

@pytest.mark.parametrize("command", ["solve", "simulate"])
def test_solve_and_simulate_honour_the_config_time_limit(tmp_path, capsys, command):
    """A solve that would take long stops at [limits] solve_time_s and says so."""
    obstacles = "".join(f"[[obstacles]]\nshape = \"disc\"\ncenter = [{5.0 + 3 * j}, {(-1) ** j * 0.5}]\n"
                        f"radius = 1.0\n" for j in range(20))
    text = _scenario(**{"horizon_eq_6": "horizon = 4000", "target_eq_[10.0, 0.0]": "target = [100.0, 0.0]"})
    path = _write(tmp_path, "long.toml", text.split("[[obstacles]]")[0] + obstacles)
    config = _write(tmp_path, "limits.toml", "[limits]\nsolve_time_s = 0.2\n")
    argv = ["solve", str(path), "--config", str(config), "--json"] if command == "solve" else \
        ["simulate", str(path), "--config", str(config), "--steps", "1", "--out", str(tmp_path / "cl")]
    from paper_solver import compile_kernels
    compile_kernels()  # once per process, not part of what is bounded
    t0 = time.monotonic()
    code = main(argv)
    assert time.monotonic() - t0 < 10 * CASE_S
    out = capsys.readouterr()
    if command == "solve":
        assert code == 1 and '"status": "time_limit"' in out.out
    else:
        assert code == 0 and "budget hits 1" in out.out


@pytest.mark.parametrize("text", ["[" * 200_000 + "]" * 200_000, '{"a":' * 100_000 + "1" + "}" * 100_000])
def test_a_deeply_nested_store_manifest_is_exit_2_naming_it(tmp_path, capsys, text):
    """audit 14, F3: a store's manifest of 200,000 nested brackets was exit 3 (RecursionError) for
    --baseline, --resume and report; JSON files the verifier reads back are bounded in size and
    depth like its TOML inputs (ocp.safe_read.read_json)."""
    import json
    from ocp.safe_read import read_json
    store = tmp_path / "run" / "store"
    store.mkdir(parents=True)
    (store / "manifest.json").write_text(text)
    with pytest.raises(ScenarioError, match=rf"nested deeper than {MAX_DEPTH} levels"):
        read_json(store / "manifest.json", limit=1 << 20, what="store manifest")
    assert main(["gate", "--suite", "paper", "--no-plots", "--out", str(tmp_path / "o"),
                 "--baseline", str(tmp_path / "run")]) == 2
    assert main(["gate", "--suite", "paper", "--no-plots", "--out", str(tmp_path / "run"), "--resume"]) == 2
    err = capsys.readouterr().err
    assert err.count("manifest.json: key '<json>': nested deeper than") == 2 and "Traceback" not in err
    nested = {"a": [{"b": ["x]]]}" * 3]}] * 2}      # brackets inside strings do not count
    (store / "ok.json").write_text(json.dumps([[[nested]]] * 3))
    assert read_json(store / "ok.json", limit=1 << 20, what="test file") == [[[nested]]] * 3


def test_an_integer_too_long_to_read_in_a_config_or_a_json_file_is_exit_2(tmp_path, capsys):
    from ocp.safe_read import read_json
    config = _write(tmp_path, "long.toml", "[limits]\nsolve_time_s = 1" + "0" * 5000 + "\n")
    with bounded(), pytest.raises(ScenarioError, match="a number too long to read") as info:
        load_config(config)
    assert info.value.key == "<toml>" and str(config) in str(info.value)
    manifest = _write(tmp_path, "manifest.json", '{"seed": 1' + "0" * 5000 + "}")
    with bounded(), pytest.raises(ScenarioError, match="a number too long to read"):
        read_json(manifest, limit=1 << 20, what="store manifest")
