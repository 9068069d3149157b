"""Command-line values checked before any work starts (issue 16, item 5): one line, exit code 2.

`check_arguments` looks at every option a command has (``--out``, ``--seed``, ``--jobs``,
``--chunk-size``, ``--max-chunks``, ``--connect-timeout``, ``--steps``, ``--replan-every``,
``--budget-ms``, ``--random-motion``, ``--plugin-path``, ``--junit``) and raises `BadArgument` with a one-line message for a value
that would otherwise fail later with a traceback, or silently mean something else.
`OneLineParser` makes argparse's own errors (a missing argument, an unknown choice, ``--jobs x``)
one line as well.

An output folder (``--out``) must be a directory or not exist yet; its nearest existing ancestor
must be a writable directory on a real file system, not on a virtual one such as ``/proc``,
``/sys`` or ``/dev`` (which accept some writes and mean nothing by them) and not read-only.
"""
from __future__ import annotations

import argparse
import math
import os
import sys
from pathlib import Path

MAX_SEED = 2**32 - 1           # what numpy's SeedSequence takes as one word; more is no more random
MAX_JOBS = 1024
MAX_CHUNK_SIZE = 100_000
MAX_CONNECT_TIMEOUT_S = 86_400.0
VIRTUAL_FILE_SYSTEMS = frozenset({"proc", "sysfs", "devtmpfs", "devpts", "cgroup", "cgroup2", "debugfs", "tracefs",
                                  "securityfs", "configfs", "pstore", "bpf", "fusectl", "mqueue", "efivarfs",
                                  "binfmt_misc", "autofs", "hugetlbfs", "rpc_pipefs", "nsfs"})


class UsageError(Exception):
    """Bad command-line input; printed as one line, exit code 2."""


class BadArgument(ValueError):
    """A command-line value out of range; its message is the one line the CLI prints."""


class OneLineParser(argparse.ArgumentParser):
    """argparse, with its usage errors printed as one line (exit code 2) instead of usage + error."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _mount_type(path: Path) -> str:
    """The file-system type of the mount holding `path` (from /proc/self/mounts; '' if unknown)."""
    best, kind = "", ""
    try:
        with open("/proc/self/mounts", encoding="utf-8", errors="replace") as mounts:
            for line in mounts:
                fields = line.split()
                if len(fields) < 3:
                    continue
                point = fields[1].replace("\\040", " ")
                text = str(path)
                if (text == point or text.startswith(point.rstrip("/") + "/")) and len(point) >= len(best):
                    best, kind = point, fields[2]
    except OSError:
        pass
    return kind


def check_out(value: str, flag: str = "--out") -> None:
    """`value` can be an output folder (module docstring); BadArgument naming it otherwise."""
    path = Path(value)
    if path.exists() and not path.is_dir():
        raise BadArgument(f"{flag} {value}: exists and is not a directory")
    try:
        resolved = path.resolve()
    except (OSError, RuntimeError) as exc:  # a symlink loop
        raise BadArgument(f"{flag} {value}: cannot be resolved: {exc}") from None
    existing = resolved
    while not existing.exists():
        existing = existing.parent
    if not existing.is_dir():
        raise BadArgument(f"{flag} {value}: {existing} is not a directory")
    kind = _mount_type(existing)
    first = resolved.parts[1] if len(resolved.parts) > 1 else ""
    if kind in VIRTUAL_FILE_SYSTEMS or (not kind and first in ("proc", "sys", "dev")):
        raise BadArgument(f"{flag} {value}: {existing} is on the virtual file system {kind or '/' + first}; "
                         "choose a folder on a real disk")
    try:
        read_only = bool(os.statvfs(existing).f_flag & os.ST_RDONLY)
    except OSError:
        read_only = False
    if read_only or not os.access(existing, os.W_OK | os.X_OK):
        raise BadArgument(f"{flag} {value}: {existing} is not writable")


def check_out_file(value: str, flag: str) -> None:
    """`value` can be an output file (``--junit``): a regular file or nothing yet, in a folder
    that `check_out` accepts; checked before any work, as the file is written after the sweep."""
    path = Path(value)
    if path.exists() and not path.is_file():
        raise BadArgument(f"{flag} {value}: exists and is not a regular file")
    if path.name in ("", ".", ".."):
        raise BadArgument(f"{flag} {value}: names a folder, not a file")
    check_out(str(path.parent), flag=f"{flag} {value}: its folder")


# What a sweep writes into its --out folder (and the store below it): no other output may take their place.
RUN_FILES = ("results.csv", "results.parquet", "trajectories.json", "summary.md", "summary.html", "table1.md",
             "regressions.md")


def check_not_the_runs_own(value: str, out: str, flag: str) -> None:
    """`value` is not a file the run writes in `out` nor anything in its store (audit 13: a
    --junit of OUT/store/manifest.json overwrote the run's evidence and the gate still passed)."""
    try:
        target, folder = Path(value).resolve(), Path(out).resolve()
    except (OSError, RuntimeError):
        return   # unresolvable: check_out and check_out_file have said so
    if target in {folder / name for name in RUN_FILES} or folder / "store" in target.parents:
        raise BadArgument(f"{flag} {value}: is one of the run's own files in --out {out}; choose another path")


def check_plugin_folder(folder: str) -> None:
    """A ``--plugin-path`` value: an existing folder, and no separator inside (the folders travel
    joined by os.pathsep in the plugin's environment)."""
    if not folder or os.pathsep in folder:
        raise BadArgument(f"--plugin-path {folder!r}: one folder per option, without {os.pathsep!r}")
    if not os.path.isdir(folder):
        raise BadArgument(f"--plugin-path {folder!r}: not a folder")


def _integer(flag: str, value, low: int, high: int) -> None:
    if value is not None and value < low:
        raise BadArgument(f"{flag} must be >= {low}, got {value}")
    if value is not None and value > high:
        raise BadArgument(f"{flag} must be <= {high}, got {value}")


def _number(flag: str, value, high: float) -> None:
    if value is not None and not (math.isfinite(value) and 0 < value <= high):
        raise BadArgument(f"{flag} must be a finite number > 0 and <= {high:g}, got {value}")


def check_arguments(args: argparse.Namespace) -> None:
    """Every numeric option and output folder of the parsed command (module docstring)."""
    from ocp.scenario import MAX_CLOSED_LOOP_STEPS
    get = lambda name: getattr(args, name, None)  # noqa: E731 - the options a command has
    _integer("--seed", get("seed"), 0, MAX_SEED)
    _integer("--random-motion", get("random_motion"), 0, MAX_SEED)
    _integer("--jobs", get("jobs"), 1, MAX_JOBS)
    _integer("--chunk-size", get("chunk_size"), 1, MAX_CHUNK_SIZE)
    _integer("--max-chunks", get("max_chunks"), 1, sys.maxsize)
    _integer("--steps", get("steps"), 1, MAX_CLOSED_LOOP_STEPS)
    _integer("--replan-every", get("replan_every"), 1, MAX_CLOSED_LOOP_STEPS)
    _number("--connect-timeout", get("connect_timeout"), MAX_CONNECT_TIMEOUT_S)
    _number("--budget-ms", get("budget_ms"), 1e9)
    for folder in get("plugin_path") or ():
        check_plugin_folder(folder)
    if get("out") is not None:
        check_out(args.out)
    if get("junit") is not None:
        check_out_file(args.junit, "--junit")
        if get("out") is not None:
            check_not_the_runs_own(args.junit, args.out, "--junit")
