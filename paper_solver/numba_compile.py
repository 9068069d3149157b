"""Two fixes to numba's compiler machinery that the kernels' compile time needs (issues 15, 16),
applied once, when `paper_solver` is imported. Each changes how numba works, never what it
compiles, and each applies only to the numba source it was written against: if numba's code
differs, numba is left as it is (the kernels then compile as before, only slower or serially).
`PAPER_SOLVER_NUMBA_FIXES=0` turns both off, for an audit that wants numba untouched.

1. **One scope per inlined copy.** Numba inlines a function (``inline="always"``) by copying the
   callee's IR block by block, each block with a fresh ``copy.deepcopy`` memo. All blocks share
   one `Scope` holding every variable of the function, so each block copies the whole scope
   again: quadratic in the callee's size (numba issue #8989; numba-cuda #688). Copying the blocks
   with one memo copies the scope once, and the copied blocks share it as the original blocks
   do. Measured on the fast entry point of one model: 20.0 s -> 14.8 s of compile.

2. **Cache writes under a lock.** Numba's on-disk cache keeps one index per function, mapping
   each compiled signature to a data file, and saves a new entry by reading the index, choosing a
   free data-file number and writing both back. Two processes compiling different specialisations
   of one function at once can pick the same number and overwrite each other's entry. Holding
   an exclusive file lock (next to the index) across that read-modify-write makes processes that
   compile different models in parallel safe (`solver.compile_kernels(jobs=...)`).
"""
from __future__ import annotations

import contextlib
import copy
import inspect
import os
import textwrap

_OFF = os.environ.get("PAPER_SOLVER_NUMBA_FIXES", "1").strip() == "0"

# The lines of numba's InlineWorker.inline_ir (numba 0.58-0.68) that fix 1 replaces.
_PER_BLOCK_MEMO = """        for block_label, block in the_ir.blocks.items():
            new_block = copy.deepcopy(the_ir.blocks[block_label])"""
_ONE_MEMO = """        memo = {}   # paper_solver.numba_compile: the shared Scope copied once, not per block
        for block_label, block in the_ir.blocks.items():
            new_block = copy.deepcopy(the_ir.blocks[block_label], memo)"""

applied: dict[str, bool] = {"one_scope_per_inline": False, "locked_cache_writes": False}


def _share_scope_in_inline_copies() -> bool:
    from numba.core import inline_closurecall as icc
    worker = icc.InlineWorker
    if getattr(worker.inline_ir, "_paper_solver_fix", False):
        return True
    source = textwrap.dedent(inspect.getsource(worker.inline_ir))
    if source.count(_PER_BLOCK_MEMO) != 1 or getattr(icc, "copy", None) is not copy:
        return False  # another numba: leave it alone
    namespace: dict = {}
    exec(compile(source.replace(_PER_BLOCK_MEMO, _ONE_MEMO), icc.__file__, "exec"), icc.__dict__, namespace)
    fixed = namespace["inline_ir"]
    fixed._paper_solver_fix = True
    worker.inline_ir = fixed
    return True


@contextlib.contextmanager
def _exclusive(path: str):
    import fcntl
    with open(path, "a+b") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def _lock_cache_writes() -> bool:
    try:
        import fcntl  # noqa: F401  (POSIX only; elsewhere compile in one process)
    except ImportError:
        return False
    from numba.core import caching
    index_file = caching.IndexDataCacheFile
    save = index_file.save
    if getattr(save, "_paper_solver_fix", False):
        return True
    if not (hasattr(index_file, "_load_index") and "_load_index" in inspect.getsource(save)):
        return False  # a save that does not re-read the index: a lock would not make it safe

    def locked_save(self, key, data):
        with _exclusive(self._index_path + ".lock"):
            save(self, key, data)   # re-reads the index inside the lock

    locked_save._paper_solver_fix = True
    index_file.save = locked_save
    return True


def apply() -> dict[str, bool]:
    """Apply both fixes (once; idempotent); which of them are in force."""
    if not _OFF:
        applied["one_scope_per_inline"] = _share_scope_in_inline_copies()
        applied["locked_cache_writes"] = _lock_cache_writes()
    return dict(applied)
