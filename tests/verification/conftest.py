"""Fixtures shared by the verification tests."""
import pytest

from verification.cli import main
from verification.rows import read_rows


@pytest.fixture(scope="session")
def fast_config_file(tmp_path_factory):
    """A config with one timing repeat (the suite's checks, a fraction of the time)."""
    path = tmp_path_factory.mktemp("cfg") / "fast.toml"
    path.write_text("[timing]\nrepeats = 1\n")
    return str(path)


@pytest.fixture(scope="session")
def paper_reference(tmp_path_factory, fast_config_file):
    """`gate --suite paper --no-plots` by the local executor in this process, shared by the
    session: (output folder, rows). Without plots: drawing them took 7 of its 11 s, in each
    shard; `test_cli.test_audit_of_a_correct_plugin_passes` draws them from its rows."""
    out = tmp_path_factory.mktemp("reference")
    assert main(["gate", "--no-plots", "--suite", "paper", "--out", str(out), "--jobs", "1", "--chunk-size", "3",
                 "--config", fast_config_file]) == 0
    return out, read_rows(out)


@pytest.fixture(scope="session")
def failing_run(tmp_path_factory, fast_config_file):
    """The output folder of `audit` of a solver that stands still (it fails, exit 1) on the paper
    suite, shared by the session: read it, never write into it."""
    out = tmp_path_factory.mktemp("failing")
    assert main(["audit", "--no-plots", "--solver", "tests.verification.plugins:standing_still", "--suite", "paper",
                 "--family", "paper", "--out", str(out), "--jobs", "1", "--config", fast_config_file]) == 1
    return out
