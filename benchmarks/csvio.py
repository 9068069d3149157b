"""Flat CSV rows in and out (one measurement per row; the report reads nothing else).
A path ending in ``.gz`` is gzip-compressed text (for the large per-repeat tables)."""
from __future__ import annotations

import csv
import gzip
from pathlib import Path


def _open(path: Path, mode: str):
    if path.suffix == ".gz":
        return gzip.open(path, mode + "t", newline="")
    return path.open(mode, newline="")


def write_rows(path: Path, rows: list[dict]) -> Path:
    """Write `rows` (dicts with the same keys, in order) to `path`; floats with full precision."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if not rows:
        raise ValueError(f"no rows to write to {path}")
    with _open(path, "w") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        for row in rows:
            writer.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in row.items()})
    return path


def _parse(text: str):
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def read_rows(path: Path) -> list[dict]:
    """The rows of a CSV written by `write_rows`, numbers parsed back (ints, then floats)."""
    with _open(Path(path), "r") as f:
        return [{k: _parse(v) for k, v in row.items()} for row in csv.DictReader(f)]
