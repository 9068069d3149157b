"""`tests/run_shards.py`, the runner of `make test`: every test file in exactly one shard, the
shards balanced, a bad TEST_SHARDS a one-line error, and a failing shard a failing run."""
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
