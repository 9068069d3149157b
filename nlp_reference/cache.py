"""A small LRU cache for what is built once per problem structure (issue 16, item 6).

CasADi functions and IPOPT solvers are built per structure (model, mission, K, p, obstacle
shapes) and reused for every solve of that structure. A worker of the ``full`` suite meets ~190
structures; kept forever, the four caches keyed by structure (`nlp_reference.ipopt`,
`nlp_reference.guess`, `nlp_reference.symbolic`, `verification.checks`) grew each worker to
2.6–3.1 GB. Each is now a `StructureCache` of at most `STRUCTURE_CACHE_SIZE` entries.

The reuse that pays is within one scenario's evaluation (first solve, timed repeats of perturbed
copies, best-known starts, cross warm starts: all one structure) and across the chunks a worker
runs, where the same structures come back. The price of the bound is rebuilding: with 2 workers
(LRU replayed over the chunk plan) a worker builds 157 structures in the first 16 chunks of
``full`` with this bound of 64, 149 without it, 338 with a bound of 16; 321 against 222 in 48
chunks; 1262 against 341 over the whole suite (227 chunks), whose families recur at long
distances. Peak RSS per worker, 48 chunks of ``full``: 1171 and 1535 MiB unbounded, 1082 and
863 MiB with this bound; 785 and 725 MiB once the second-order check's Hessian was built from
Hessian-vector products instead of a dense symbolic Hessian (`symbolic._ShootingFunctions`;
``python -m benchmarks.bench_memory --suite full --max-chunks 48 --jobs 2``). A structure
evicted and met again is rebuilt (its build counts as setup time, as on first use).
"""
from __future__ import annotations

from collections import OrderedDict

STRUCTURE_CACHE_SIZE = 64


class StructureCache(OrderedDict):
    """A dict that keeps at most `maxsize` entries, dropping the least recently used.

    Reading an entry (``cache[key]``, `get`) makes it the most recent; ``key in cache`` does not.
    """

    def __init__(self, maxsize: int = STRUCTURE_CACHE_SIZE):
        if maxsize < 1:
            raise ValueError(f"maxsize must be >= 1, got {maxsize}")
        super().__init__()
        self.maxsize = maxsize

    def __getitem__(self, key):
        value = super().__getitem__(key)
        self.move_to_end(key)
        return value

    def get(self, key, default=None):
        return self[key] if key in self else default

    def __setitem__(self, key, value) -> None:
        super().__setitem__(key, value)
        self.move_to_end(key)
        while len(self) > self.maxsize:
            self.popitem(last=False)
