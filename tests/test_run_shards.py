"""`tests/run_shards.py`, the runner of `make test`: every test file in exactly one shard, the
shards balanced, a bad TEST_SHARDS a one-line error, a failing shard a failing run, and
every shard's failures known to `--lf` afterwards."""
import json
import subprocess
import sys

import pytest

from tests import run_shards


def test_every_file_is_in_exactly_one_shard_and_the_shards_are_balanced():
    files = run_shards.test_files()
    assert "tests/verification/test_cli.py" in files and "tests/test_run_shards.py" in files
    shards = run_shards.deal(files, 2)
    dealt = [f for shard in shards for f in shard]
    assert sorted(dealt) == sorted(files) and len(dealt) == len(set(dealt))
    loads = [sum(run_shards.WEIGHTS.get(f, run_shards.DEFAULT_WEIGHT) for f in shard) for shard in shards]
    heaviest = max(run_shards.WEIGHTS.values())
    assert max(loads) - min(loads) <= heaviest


def test_every_weighed_file_exists():
    # a renamed file would leave its weight behind and count as DEFAULT_WEIGHT
    assert set(run_shards.WEIGHTS) <= set(run_shards.test_files())


def test_more_shards_than_files_gives_no_empty_shard():
    assert run_shards.deal(["a", "b"], 5) == [["a"], ["b"]]
    with pytest.raises(ValueError, match="shards = 0"):
        run_shards.deal(["a"], 0)


@pytest.mark.parametrize("value", ["two", "0"])
def test_a_bad_shard_count_is_one_line_naming_it(value):
    r = subprocess.run([sys.executable, "-m", "tests.run_shards"], env={"TEST_SHARDS": value, "PATH": ""},
                       capture_output=True, text=True, cwd=run_shards.ROOT)
    assert r.returncode != 0 and f"TEST_SHARDS = {value!r}" in r.stderr and "Traceback" not in r.stderr


def test_a_failing_shard_fails_the_run(tmp_path, monkeypatch):
    good, bad = tmp_path / "test_good.py", tmp_path / "test_bad.py"
    good.write_text("def test_ok():\n    assert True\n")
    bad.write_text("def test_no():\n    assert False\n")
    monkeypatch.setattr(run_shards, "test_files", lambda: [str(good), str(bad)])
    monkeypatch.setenv("TEST_SHARDS", "2")
    assert run_shards.main(["-q", "-p", "no:cacheprovider"]) == 1
    monkeypatch.setattr(run_shards, "test_files", lambda: [str(good)])
    assert run_shards.main(["-q", "-p", "no:cacheprovider"]) == 0


def test_a_shard_with_no_test_left_by_k_is_not_a_failure():
    assert run_shards.combined_status([0, 5]) == 0 and run_shards.combined_status([5, 5]) == 5
    assert run_shards.combined_status([1, 5]) == 1 and run_shards.combined_status([5, 2]) == 2
    assert run_shards.combined_status([0, 0]) == 0


def test_arguments_naming_tests_or_basetemp_run_one_plain_pytest():
    assert run_shards._plain(["tests/ocp"]) and run_shards._plain(["tests/ocp/test_models.py::test_x"])
    assert run_shards._plain(["--basetemp=/tmp/x"]) and run_shards._plain(["--basetemp", "/tmp/x"])
    assert not run_shards._plain(["-x", "-k", "cli", "-p", "no:cacheprovider"])


def test_undecodable_output_of_a_shard_does_not_stop_the_run(tmp_path, monkeypatch):
    # strict decoding killed the relay thread; the shard then blocked on a full pipe for ever
    noisy = tmp_path / "test_noisy.py"
    noisy.write_text("import sys\n\ndef test_bytes():\n    for _ in range(2000):\n"
                     "        sys.stdout.buffer.write(b'\\xff\\xfe not utf-8 ' * 20 + b'\\n')\n    sys.stdout.flush()\n")
    quiet = tmp_path / "test_quiet.py"
    quiet.write_text("def test_ok():\n    assert True\n")
    monkeypatch.setattr(run_shards, "test_files", lambda: [str(noisy), str(quiet)])
    monkeypatch.setenv("TEST_SHARDS", "2")
    assert run_shards.main(["-q", "-s", "-p", "no:cacheprovider"]) == 0


def test_stopping_a_shard_stops_the_processes_it_started(tmp_path):
    # SIGTERM to the runner left both pytest shards (and their children) running under init
    import os
    import time
    pid_file = tmp_path / "grandchild"
    code = ("import subprocess, sys, time\n"
            f"p = subprocess.Popen([sys.executable, '-c', 'import time; time.sleep(60)'])\n"
            f"open({str(pid_file)!r}, 'w').write(str(p.pid))\n"
            "time.sleep(60)\n")
    child = subprocess.Popen([sys.executable, "-c", code], start_new_session=True)
    deadline = time.monotonic() + 20
    while not (pid_file.exists() and pid_file.read_text()) and time.monotonic() < deadline:
        time.sleep(0.05)
    grandchild = int(pid_file.read_text())
    run_shards._stop([child], run_shards.signal.SIGTERM)
    assert child.poll() is not None
    time.sleep(0.2)
    stat = f"/proc/{grandchild}/stat"
    # gone, or a zombie its new parent (init) has not reaped yet: not running either way
    assert not os.path.exists(stat) or open(stat).read().rsplit(")", 1)[1].split()[0] == "Z"


def test_a_sharded_run_leaves_the_failures_of_every_shard_for_lf(tmp_path, monkeypatch):
    a, b = tmp_path / "test_a.py", tmp_path / "test_b.py"
    a.write_text("def test_a_ok():\n    assert True\n\ndef test_a_no():\n    assert False\n")
    b.write_text("def test_b_no():\n    assert False\n")
    cache = tmp_path / "project_cache"
    (cache / "v" / "cache").mkdir(parents=True)
    # a failure of a test this run does not collect (another file) stays known
    (cache / "v" / "cache" / "lastfailed").write_text(json.dumps({"tests/elsewhere.py::test_x": True}))
    monkeypatch.setattr(run_shards, "CACHE", cache)
    monkeypatch.setattr(run_shards, "test_files", lambda: [str(a), str(b)])
    monkeypatch.setenv("TEST_SHARDS", "2")
    assert run_shards.main(["-q"]) == 1

    def failed():
        return {k.split("::")[-1] for k in json.loads((cache / "v" / "cache" / "lastfailed").read_text())}
    assert failed() == {"test_a_no", "test_b_no", "test_x"}    # both shards' failures, not the last one's


def test_merging_keeps_what_no_shard_ran_and_drops_what_a_shard_fixed(tmp_path, monkeypatch):
    cache = tmp_path / "project_cache"
    monkeypatch.setattr(run_shards, "CACHE", cache)
    (cache / "v" / "cache").mkdir(parents=True)
    (cache / "v" / "cache" / "lastfailed").write_text(json.dumps({"f.py::fixed": True, "g.py::elsewhere": True,
                                                                  "h.py": True}))
    shards = []
    for number, (failed, ids) in enumerate([({"f.py::new": True}, ["f.py::fixed", "f.py::new"]),
                                            ({"g.py::elsewhere": True}, ["k.py::ok"])]):
        shard = tmp_path / f"shard{number}"
        run_shards.seed_cache(shard)                                   # each starts with the project's
        assert json.loads((shard / "v" / "cache" / "lastfailed").read_text())["f.py::fixed"]
        seeded = json.loads((shard / "v" / "cache" / "lastfailed").read_text())
        seeded.pop("f.py::fixed") if "f.py::fixed" in ids else None   # pytest drops what passed
        if number == 0:
            seeded.pop("h.py")                                         # a collection error fixed
        (shard / "v" / "cache" / "lastfailed").write_text(json.dumps({**seeded, **failed}))
        (shard / "v" / "cache" / "nodeids").write_text(json.dumps(ids))
        shards.append(shard)
    assert set(run_shards.merge_caches(shards)) == {"f.py::new", "g.py::elsewhere"}
