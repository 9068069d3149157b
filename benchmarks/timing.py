"""Timing protocol: warm-up, then rounds in which every solver runs once, in rotating order.

All solvers of one comparison are timed in the same process and the same rounds, so load from
other work on the machine hits them alike; the ratios are the figures to read. The garbage
collector runs once before the rounds and is off during them (as in `timeit`): a collection
inside a timed call, or one just before it (which empties the caches), would land on whichever
solver happened to be next.
"""
from __future__ import annotations

import contextlib
import gc
from typing import Callable, Mapping, TypeVar

import numpy as np

T = TypeVar("T")


@contextlib.contextmanager
def _collector_off():
    """One collection now, none inside the timed calls."""
    enabled = gc.isenabled()
    gc.collect()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


def alternate(runners: Mapping[str, Callable[[], T]], repeats: int, warmup: int = 1) -> dict[str, list[T]]:
    """Call each runner `warmup` times (discarded), then `repeats` rounds of one call each.

    Round r calls the runners starting at the (r mod n)-th one, so each solver is equally often
    first, second, … in a round.

    Returns
    -------
    dict
        runner name -> its `repeats` results, in call order.
    """
    if repeats < 1:
        raise ValueError(f"repeats = {repeats!r}; must be >= 1")
    names = list(runners)
    for name in names:
        for _ in range(warmup):
            runners[name]()
    results: dict[str, list[T]] = {name: [] for name in names}
    with _collector_off():
        for r in range(repeats):
            shift = r % len(names)
            for name in names[shift:] + names[:shift]:
                results[name].append(runners[name]())
    return results


def in_blocks(runners: Mapping[str, Callable[[], T]], repeats: int, block: int = 25) -> dict[str, list[T]]:
    """Each runner's `repeats` calls in blocks of `block` back to back, the blocks of the runners
    taking turns (rotating order), after one discarded warm-up call each: the other protocol the
    issues allow ("measured in one run"). Alternation (`alternate`) starts every call with caches
    that the other solvers' calls emptied, which costs a 20 µs solve more than it costs a 2 ms one;
    in a block every call but the first finds its own code and data still cached.

    Returns runner name -> its `repeats` results, in call order."""
    if repeats < 1 or block < 1:
        raise ValueError(f"repeats = {repeats!r}, block = {block!r}; both must be >= 1")
    names = list(runners)
    for name in names:
        runners[name]()
    results: dict[str, list[T]] = {name: [] for name in names}
    with _collector_off():
        turn = 0
        while any(len(results[name]) < repeats for name in names):
            shift = turn % len(names)
            for name in names[shift:] + names[:shift]:
                for _ in range(min(block, repeats - len(results[name]))):
                    results[name].append(runners[name]())
            turn += 1
    return results


def summary(times_s) -> dict[str, float]:
    """Median, 95th percentile (linear interpolation), min and max of the times, in seconds."""
    t = np.asarray(times_s, dtype=float)
    if t.size == 0:
        raise ValueError("no times to summarise")
    return {"median_s": float(np.median(t)), "p95_s": float(np.percentile(t, 95)),
            "min_s": float(t.min()), "max_s": float(t.max())}
