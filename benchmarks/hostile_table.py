"""The hostile-input corpus of `tests/ocp/test_hostile_input.py` as a table (issue 16, item 5).

Each case goes through the command line in this process, as the tests run it: exit code, wall
time of the call, growth of the peak RSS, and the one line printed. The libraries the commands
import on first use are imported before the first case, so the times are of handling the input.

    python -m benchmarks.hostile_table > reports/hostile_corpus.md
"""
from __future__ import annotations

import contextlib
import io
import resource
import tempfile
import time
from pathlib import Path

from tests.ocp import test_hostile_input as corpus
from verification.cli import main


def _peak_mib() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def _run(argv) -> tuple[int, float, float, str]:
    err = io.StringIO()
    rss0, t0 = _peak_mib(), time.perf_counter()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        try:
            code = main(argv)
        except SystemExit as exc:
            code = exc.code
    return code, (time.perf_counter() - t0) * 1e3, _peak_mib() - rss0, err.getvalue().strip()


def cases(tmp: Path):
    """(kind, case, argv) of every case of the corpus."""
    for i, (name, (make, _message)) in enumerate(corpus.FILES.items()):
        folder = tmp / f"file{i}"
        folder.mkdir()
        yield "file", name, ["solve", str(make(folder))]
    for i, (name, (text, _message)) in enumerate(corpus.BOMBS.items()):
        path = tmp / f"bomb{i}.toml"
        path.write_text(text)
        yield "bomb", name, ["solve", str(path)]
        yield "bomb (--config)", name, ["run", "--config", str(path), "--out", str(tmp / "out")]
    for i, (name, (changes, _key, _message)) in enumerate(corpus.MAGNITUDES.items()):
        path = tmp / f"magnitude{i}.toml"
        path.write_text(corpus._scenario(**changes))
        yield "magnitude", name, ["solve", str(path)]
    for name, (argv, _message) in corpus.OPTIONS.items():
        yield "option", name, argv


def main_table() -> str:
    import verification.best_known, verification.executors, verification.store  # noqa: F401,E401 (first-use imports)
    lines = ["| kind | case | exit | ms | RSS growth MiB | the one line (start) |", "|---|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as tmp, contextlib.chdir(tmp):
        for kind, name, argv in cases(Path(tmp)):
            code, ms, mib, line = _run(argv)
            text = line.replace("|", "\\|").replace(tmp, "TMP")
            lines.append(f"| {kind} | {name} | {code} | {ms:.1f} | {mib:.0f} | {text[:110]} |")
    head = ("# Hostile input: every case of the corpus (`python -m benchmarks.hostile_table`)\n\n"
            "Exit code, wall time of the call in this process, growth of the peak RSS, the one line printed.\n")
    return head + "\n" + "\n".join(lines)


if __name__ == "__main__":
    print(main_table())
