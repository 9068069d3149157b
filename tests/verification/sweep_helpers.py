"""Helpers of the sweep tests (executors, store): comparable rows and planted worker deaths.

The killers are importable here so that worker processes (forked pool workers, spawned Dask
workers) can unpickle them; each kills once, the marker file says it did.
"""
import os

import numpy as np
from distributed import WorkerPlugin

from verification.executors import evaluate_chunk
from verification.rows import TIMING_CHECKS, TIMING_COLUMNS


def comparable(frame):
    """The rows without what differs between two runs of the same code: the times, and the
    timing checks' details (they name the copies' seeds, drawn at run time)."""
    frame = frame.drop(columns=TIMING_COLUMNS).reset_index(drop=True)
    timed = frame["check"].isin(TIMING_CHECKS)
    frame.loc[timed, "value"], frame.loc[timed, "detail"] = np.nan, ""
    return frame


def _first(marker: str) -> bool:
    """True for the one caller that creates `marker` (O_EXCL: two workers cannot both win)."""
    try:
        os.close(os.open(marker, os.O_CREAT | os.O_EXCL | os.O_WRONLY))
        return True
    except FileExistsError:
        return False


def die_once(marker: str, chunk):
    """A chunk function for the local executor whose first call kills its worker process."""
    if _first(marker):
        os._exit(17)
    return evaluate_chunk(chunk)


class KillFirstChunk(WorkerPlugin):
    """Kills the Dask worker process that starts the first ocp-verify chunk."""

    def __init__(self, marker: str):
        self.marker = marker

    def transition(self, key, start, finish, **kwargs):
        if finish == "executing" and str(key).startswith("ocp-verify-chunk-") and _first(self.marker):
            os._exit(17)
