"""Peak RSS of the sweep's worker processes (issue 16, item 6: goal <= 1 GB per worker).

Runs ``ocp-verify run`` on the first chunks of a suite (``--max-chunks``) in a child process and
samples, every half second, the peak resident set (``VmHWM`` of /proc/PID/status) of each of
its descendants. Linux only (it reads /proc).

    python -m benchmarks.bench_memory --suite full --max-chunks 48 --jobs 2
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def _children(pid: int) -> list[int]:
    try:
        text = Path(f"/proc/{pid}/task/{pid}/children").read_text()
    except OSError:
        return []
    return [int(c) for c in text.split()]


def _descendants(pid: int) -> list[int]:
    found, todo = [], [pid]
    while todo:
        for child in _children(todo.pop()):
            found.append(child)
            todo.append(child)
    return found


def _peak_kib(pid: int) -> int | None:
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1])
    except OSError:
        return None
    return None


def _command(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")[:60]
    except OSError:
        return "?"


def measure(suite: str, max_chunks: int, jobs: int) -> dict[int, tuple[int, str]]:
    """{pid: (peak KiB, command)} of the run's process and every process it started."""
    out = tempfile.mkdtemp(prefix="bench-memory-")
    argv = [sys.executable, "-m", "verification.cli", "run", "--suite", suite, "--max-chunks", str(max_chunks),
            "--jobs", str(jobs), "--no-plots", "--out", out]
    process = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    peaks: dict[int, tuple[int, str]] = {}
    while process.poll() is None:
        for pid in [process.pid] + _descendants(process.pid):
            kib = _peak_kib(pid)
            if kib is not None:   # VmHWM only grows; the command line is read once
                peaks[pid] = (kib, peaks[pid][1] if pid in peaks else _command(pid))
        time.sleep(0.5)
    if process.returncode not in (0, 1):
        raise SystemExit(f"ocp-verify run exited {process.returncode}: {process.stderr.read()[-2000:]}")
    return peaks


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suite", default="full")
    parser.add_argument("--max-chunks", type=int, default=48)
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    args = parser.parse_args(argv)
    t0 = time.perf_counter()
    peaks = measure(args.suite, args.max_chunks, args.jobs)
    print(f"{args.suite}, first {args.max_chunks} chunks, --jobs {args.jobs}: {time.perf_counter() - t0:.0f} s")
    for pid, (kib, command) in sorted(peaks.items(), key=lambda kv: -kv[1][0]):
        print(f"  pid {pid:>7}  peak RSS {kib / 1024:7.0f} MiB  {command}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
