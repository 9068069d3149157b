"""The result store (issue 7): a sweep's finished chunks on disk, so that no finished row is lost
and `--resume` re-runs only the chunks that are missing.

Layout of ``OUT/store/``:

- ``manifest.json``: what the sweep is (suite, seed, families, audited solver, config), its chunks
  (chunk id -> the scenarios' indices, families and names, and a fingerprint of the scenarios), the
  code revision it was started at, and one entry per start or resume (`runs`: the chunks that were
  pending then).
- ``parts/chunk-NNNNN.parquet``: the rows of one chunk (pyarrow is a dependency; ``.csv`` only in
  an environment that lacks it, and read back from older stores);
  ``parts/chunk-NNNNN.trajectories.json``: its trajectories for the figures, when it has any.

- ``.lock``: held (``flock``) by the one sweep using the store, and naming it (pid, command,
  start); a second sweep on the same folder is refused. The kernel drops the lock when its
  process ends, however it ends, so a dead sweep never blocks the next.
- ``replaced/``: the project's files (``manifest.json``, ``parts/chunk-*``) of the finished sweep
  that the latest new sweep replaced (one generation: the one before is deleted). Nothing else in
  the folder is touched: files a user put there survive.

Every file is written under a temporary name, flushed to disk and renamed over its final name
(atomic), so a file is either whole or absent, even after a kill or a power cut. A chunk is
finished exactly when its rows part exists (its trajectories are written before it). A chunk is
one file, so running it again replaces it: rows are never duplicated. Rows read back get their
``passed`` recomputed from value and tolerance (`rows.read_rows`).
"""
from __future__ import annotations

import contextlib
import fcntl
import hashlib
import importlib.util
import io
import json
import os
import shlex
import sys
import time
from dataclasses import asdict, is_dataclass
from pathlib import Path

import pandas as pd

from ocp import ScenarioError
from ocp.safe_read import read_json

from .errors import StoreTampered
from .rows import COLUMNS, read_rows, to_frame

FORMAT = "ocp-verify-store/1"
# The manifest lists every chunk's scenarios: 0.35 MB for the 5,660 of suite full.
MAX_MANIFEST_BYTES = 64 << 20
# What a resumed sweep must share with the store; anything else would mix two sweeps' rows.
IDENTITY_KEYS = ("suite", "seed", "families", "audited", "reference", "config")
_FLAGS = {"suite": "--suite", "seed": "--seed", "families": "--family", "audited": "--solver", "reference": "--reference",
          "config": "--config"}
_PARQUET = importlib.util.find_spec("pyarrow") is not None


class StoreError(Exception):
    """A store that cannot be used as asked (mismatch, unfinished, unreadable); one line."""


def fingerprint(value) -> str:
    """A short digest of a value's repr (frozen dataclasses of numbers and strings: stable)."""
    return hashlib.sha256(repr(value).encode()).hexdigest()[:16]


def plain(value):
    """A dataclass (e.g. the Config) as JSON-ready dicts."""
    return asdict(value) if is_dataclass(value) else value


def _fsync_dir(folder: Path) -> None:
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:  # not every platform can open a directory
        return
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def write_atomic(path: Path, data: bytes) -> None:
    """`data` as `path`: a temporary file in the same folder, fsync, then os.replace."""
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    with open(tmp, "wb") as handle:
        handle.write(data)
        handle.flush()
        os.fsync(handle.fileno())
    os.replace(tmp, path)
    _fsync_dir(path.parent)


class Store:
    """The store in `folder` (usually ``OUT/store``); open it with `open_store`."""

    def __init__(self, folder: Path, manifest: dict):
        self.folder = Path(folder)
        self.parts = self.folder / "parts"
        self.manifest = manifest
        self._written: dict[Path, str] = {}   # sha256 of each part as this process wrote it (or found it)
        self._found: set[Path] = set()        # the parts among them a resumed sweep found

    # -- the manifest ---------------------------------------------------------------------------

    @property
    def chunks(self) -> dict[int, list[int]]:
        """Chunk id -> task indices, as planned when the sweep started."""
        return {c["id"]: [s[0] for s in c["scenarios"]] for c in self.manifest["chunks"]}

    def fingerprints(self) -> dict[str, str] | None:
        """Name -> `fingerprint` of every scenario of the manifest's suite, seed and families, built
        again; None when this version cannot make that suite (an unknown suite or family)."""
        from .families import suite_scenarios
        m = self.manifest
        try:
            scenarios = suite_scenarios(m.get("suite"), m.get("seed"), m.get("families"))
        except (KeyError, ValueError, TypeError):
            return None
        return {s.name: fingerprint(s) for _, s in scenarios}

    def absent_scenarios(self) -> list[str] | None:
        """The scenarios of the manifest's suite, seed and families that no chunk plans (a store
        with chunks deleted, manifest and parts alike, audit 17 F3), in suite order; None when
        this version cannot make that suite (an unknown suite or family)."""
        from .families import suite_scenarios
        m = self.manifest
        try:
            expected = [s.name for _, s in suite_scenarios(m.get("suite"), m.get("seed"), m.get("families"))]
        except (KeyError, ValueError, TypeError):
            return None
        planned = {str(s[2]) for c in m.get("chunks", []) for s in c.get("scenarios", [])}
        return [name for name in expected if name not in planned]

    def _write_manifest(self) -> None:
        write_atomic(self.folder / "manifest.json", json.dumps(self.manifest, indent=1).encode())

    def add_run(self, executor: str, revision: str, pending: list[int]) -> None:
        """Record one start or resume: when, with what, and which chunks were still to run."""
        self.manifest["runs"].append(dict(started=time.strftime("%Y-%m-%dT%H:%M:%S%z"), executor=executor,
                                          revision=revision, pending=pending))
        self._write_manifest()

    # -- the parts ------------------------------------------------------------------------------

    def _part(self, chunk_id: int, suffix: str) -> Path:
        return self.parts / f"chunk-{chunk_id:05d}{suffix}"

    def rows_part(self, chunk_id: int) -> Path | None:
        """The rows file of a finished chunk, None if it is not finished."""
        for suffix in (".parquet", ".csv"):
            path = self._part(chunk_id, suffix)
            if path.is_file():
                return path
        return None

    def finished(self) -> set[int]:
        """Ids of the chunks whose rows are stored."""
        return {k for k in self.chunks if self.rows_part(k) is not None}

    def write_chunk(self, chunk_id: int, rows: list[dict], trajectories: dict) -> Path:
        """Store one finished chunk (trajectories first: the rows part marks it finished)."""
        if trajectories:
            self._write(self._part(chunk_id, ".trajectories.json"), json.dumps(trajectories).encode())
        frame = to_frame(rows)
        buffer = io.BytesIO()
        if _PARQUET:
            frame.to_parquet(buffer, index=False)
        else:
            buffer.write(frame.to_csv(index=False).encode())
        path = self._part(chunk_id, ".parquet" if _PARQUET else ".csv")
        self._write(path, buffer.getvalue())
        other = self._part(chunk_id, ".csv" if _PARQUET else ".parquet")
        other.unlink(missing_ok=True)  # a part of an older attempt in the other format
        self._written.pop(other, None)
        return path

    def _write(self, path: Path, data: bytes) -> None:
        write_atomic(path, data)
        self._written[path] = hashlib.sha256(data).hexdigest()
        self._found.discard(path)

    def adopt_finished(self) -> None:
        """Keep the digests of the finished parts a resumed sweep finds, as of the parts it
        writes: a part changed later during this sweep (by a plugin) then fails its read-back.
        A change made before, between the runs, cannot be told from here (README)."""
        for k in self.finished():
            for path in (self.rows_part(k), self._part(k, ".trajectories.json")):
                if path is not None and path.is_file():
                    self._written[path] = hashlib.sha256(path.read_bytes()).hexdigest()
                    self._found.add(path)

    def _read(self, path: Path) -> bytes:
        """The bytes of `path`, read once and, for a part this process wrote, checked against
        what it wrote (the digests live only in this process's memory, made after any plugin's
        fork) before anything parses them."""
        digest = self._written.get(path)
        data = path.read_bytes() if path.is_file() else None
        if digest is not None and (data is None or hashlib.sha256(data).hexdigest() != digest):
            how = "found it, resuming" if path in self._found else "wrote it"
            raise StoreTampered(f"{path} changed on disk after this run {how} (not by the verifier): "
                                "the run's rows cannot be trusted")
        return data

    def frame(self) -> pd.DataFrame:
        """Every stored row, in task order (a chunk's rows keep their order), ``passed``
        recomputed from value and tolerance by `rows.read_rows`."""
        for path in self._written:   # a rows part this process wrote and that is gone would look unfinished
            if not path.is_file():
                self._read(path)
        frames = [read_rows(path, self._read(path)) for k in sorted(self.chunks)
                  if (path := self.rows_part(k)) is not None]
        if not frames:
            return to_frame([])
        frame = pd.concat(frames, ignore_index=True)
        return frame.sort_values("index", kind="stable").reset_index(drop=True)[COLUMNS]

    def not_reached(self) -> list[tuple[int, str, str]]:
        """(index, family, scenario) of every task in a chunk not finished yet (``--max-chunks``
        stopped before it), in task order."""
        finished = self.finished()
        return sorted(tuple(s[:3]) for c in self.manifest["chunks"] if c["id"] not in finished
                      for s in c["scenarios"])

    def trajectories(self) -> dict[str, dict]:
        """The stored trajectories of the finished chunks, by scenario name."""
        out: dict[str, dict] = {}
        for k in sorted(self.finished()):
            path = self._part(k, ".trajectories.json")
            data = self._read(path)
            if data is not None:
                out.update(json.loads(data))
        return out


LOCK_NAME = ".lock"
REPLACED = "replaced"


def _holder(fd: int) -> str:
    """Who holds the lock, from what it wrote into the lock file."""
    try:
        info = json.loads(os.pread(fd, 65536, 0) or b"{}")
        return f"pid {info['pid']}, started {info['started']}: {info['command']}"
    except (OSError, ValueError, KeyError, TypeError):
        return "its details are not written yet"


@contextlib.contextmanager
def locked(folder: Path, command: str | None = None):
    """Hold the lock of the store in `folder` (created if missing) for the ``with`` block.

    Raises
    ------
    StoreError
        Another process holds it; the message names that process (pid, start, command).
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    fd = os.open(folder / LOCK_NAME, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        holder = _holder(fd)
        os.close(fd)
        raise StoreError(f"{folder} is in use by another sweep ({holder}); wait for it to end "
                         "or use another --out") from None
    try:
        command = command or shlex.join(["ocp-verify", *sys.argv[1:]])
        info = dict(pid=os.getpid(), started=time.strftime("%Y-%m-%dT%H:%M:%S%z"), command=command)
        os.ftruncate(fd, 0)
        os.pwrite(fd, json.dumps(info).encode(), 0)
        yield
    finally:
        os.close(fd)  # releases the lock; the file stays (removing it would race a waiting sweep)


def _project_files(folder: Path) -> list[Path]:
    """The files this project writes in a store folder (what replacing a sweep moves away)."""
    files = [folder / "manifest.json"] if (folder / "manifest.json").exists() else []
    parts = folder / "parts"
    if parts.is_dir():
        files += sorted(p for p in parts.glob("chunk-*") if p.is_file())
    return files


def _discard_temporaries(folder: Path) -> None:
    """Remove the temporary files of writes cut short by a kill (ours: ``.NAME.tmp-PID``)."""
    for stale in [*folder.glob(".*.tmp-*"), *(folder / "parts").glob(".*.tmp-*")]:
        stale.unlink(missing_ok=True)


def _move_away(folder: Path) -> None:
    """Move the project's files of the sweep in `folder` to `folder`/replaced/ (deleting the
    project's files of the generation before there); any other file stays where it is."""
    target = folder / REPLACED
    for old in _project_files(target):
        old.unlink()
    with contextlib.suppress(OSError):
        (target / "parts").rmdir()  # only if empty: a user's file in it keeps it
    for path in _project_files(folder):
        destination = target / path.relative_to(folder)
        destination.parent.mkdir(parents=True, exist_ok=True)
        os.replace(path, destination)
    _discard_temporaries(folder)


def _read_manifest(folder: Path) -> dict:
    path = folder / "manifest.json"
    try:   # bounded: a manifest of 200,000 nested brackets was exit 3 (audit 14, F3)
        manifest = read_json(path, limit=MAX_MANIFEST_BYTES, what="store manifest")
    except ScenarioError as exc:
        raise StoreError(f"cannot read the store's manifest: {exc}; move {folder} away to start a new sweep") from None
    if not isinstance(manifest, dict) or manifest.get("format") != FORMAT:
        raise StoreError(f"{path}: not an ocp-verify store manifest (format {FORMAT!r})")
    return manifest


def read_store(folder: Path) -> Store:
    """The store in `folder`, opened to read only (no lock, nothing moved or written).

    Raises
    ------
    StoreError
        `folder` holds no readable store manifest.
    """
    return Store(Path(folder), _read_manifest(Path(folder)))


def _flatten(value, prefix: str = "") -> dict:
    """Nested dicts as {"a.b": leaf}."""
    if not isinstance(value, dict):
        return {prefix.rstrip("."): value}
    return {k: v for key, item in value.items() for k, v in _flatten(item, f"{prefix}{key}.").items()}


def _difference(key: str, stored, given) -> str:
    """What differs, in the command's words: "--suite 'full', this command has 'paper'"."""
    if key == "config":  # name the first setting that differs, not two whole configs
        a, b = _flatten(stored or {}), _flatten(given or {})
        name = next((k for k in sorted(set(a) | set(b)) if a.get(k) != b.get(k)), "?")
        return f"--config {name} = {a.get(name)!r}, this command has {b.get(name)!r}"
    if key == "families":
        show = lambda v: "(all of the suite's)" if v is None else repr(v)  # noqa: E731
        return f"--family {show(stored)}, this command has {show(given)}"
    return f"{_FLAGS[key]} {stored!r}, this command has {given!r}"


def open_store(folder: Path, identity: dict, scenarios: list[tuple[int, str, str, str]],
               plan: list[list[int]], revision: str, resume: bool, executor: str) -> tuple[Store, str]:
    """The store for a sweep, created or (with `resume`) reopened; returns (store, a note).

    Call it holding `locked` (folder). Without `resume`, a finished sweep's files are moved to
    ``folder/replaced/`` (module docstring); nothing else in `folder` is removed.

    Parameters
    ----------
    identity : dict
        The `IDENTITY_KEYS` of this command (config as plain dicts).
    scenarios : list of (index, family, name, fingerprint)
        Every task of the suite, by index.
    plan : list of list of int
        Task indices per chunk, used when a new store is made (a resumed one keeps its own).

    Raises
    ------
    StoreError
        `resume` with a store of another sweep (naming what differs) or whose scenarios changed;
        without `resume`, a store holding an unfinished sweep (it is never thrown away silently).
    """
    folder = Path(folder)
    note = ""
    if (folder / "manifest.json").exists():
        manifest = _read_manifest(folder)
        store = Store(folder, manifest)
        done, total = len(store.finished()), len(manifest["chunks"])
        if resume:
            for key in IDENTITY_KEYS:
                if manifest.get(key) != identity.get(key):
                    raise StoreError(f"cannot resume {folder}: it holds a sweep with "
                                     f"{_difference(key, manifest.get(key), identity.get(key))}")
            _check_scenarios(store, scenarios)
            _discard_temporaries(folder)
            store.adopt_finished()
            if manifest.get("revision") != revision:
                note = (f"the store was started at revision {manifest.get('revision')}, this is {revision}; "
                        "every row keeps its own git_rev")
            store.add_run(executor, revision, sorted(set(store.chunks) - store.finished()))
            return store, note or f"resuming: {done} of {total} chunks already in {folder}"
        if 0 < done < total:
            raise StoreError(f"{folder} holds an unfinished sweep ({done} of {total} chunks): continue it "
                             f"with --resume, or remove {folder} to start over")
        _move_away(folder)  # a finished sweep is replaced, like the reports built from it
        note = f"the finished sweep stored in {folder} was moved to {folder / REPLACED}"
    else:
        if resume:
            note = f"nothing to resume in {folder}: starting a new sweep"
        if _project_files(folder):  # chunks without a manifest: of no known sweep, never reused
            _move_away(folder)
    chunks = [dict(id=k, scenarios=[list(scenarios[i][:3]) for i in indices],
                   fingerprint=fingerprint([scenarios[i][3] for i in indices]))
              for k, indices in enumerate(plan)]
    manifest = dict(format=FORMAT, **{key: identity.get(key) for key in IDENTITY_KEYS}, revision=revision,
                    n_scenarios=len(scenarios), chunks=chunks, runs=[])
    (folder / "parts").mkdir(parents=True, exist_ok=True)
    store = Store(folder, manifest)
    store.add_run(executor, revision, list(range(len(plan))))
    return store, note


def _check_scenarios(store: Store, scenarios: list[tuple[int, str, str, str]]) -> None:
    """The suite must still generate the stored sweep's scenarios (same code of the families)."""
    if store.manifest.get("n_scenarios") != len(scenarios):
        raise StoreError(f"cannot resume {store.folder}: it holds {store.manifest.get('n_scenarios')} scenarios, "
                         f"this command has {len(scenarios)}")
    for chunk in store.manifest["chunks"]:
        indices = [s[0] for s in chunk["scenarios"]]
        same_names = all(list(scenarios[i][:3]) == s for i, s in zip(indices, chunk["scenarios"]))
        if not same_names or fingerprint([scenarios[i][3] for i in indices]) != chunk["fingerprint"]:
            raise StoreError(f"cannot resume {store.folder}: the scenarios of chunk {chunk['id']} differ from the "
                             f"stored ones (the families changed since revision {store.manifest.get('revision')})")
