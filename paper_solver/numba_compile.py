"""Three fixes to numba's compiler machinery that the kernels' cold start needs (issues 15, 16),
applied once, when `paper_solver` is imported. Each changes how numba works, never what it
compiles, and each applies only to the numba source it was written against: if numba's code
differs, numba is left as it is (the kernels then compile or load as before, only slower or
serially). `PAPER_SOLVER_NUMBA_FIXES=0` turns all three off, for an audit that wants numba
untouched.

1. **One scope per inlined copy.** Numba inlines a function (``inline="always"``) by copying the
   callee's IR block by block, each block with a fresh ``copy.deepcopy`` memo. All blocks share
   one `Scope` holding every variable of the function, so each block copies the whole scope
   again: quadratic in the callee's size (numba issue #8989; numba-cuda #688). Copying the blocks
   with one memo copies the scope once, and the copied blocks share it as the original blocks
   do. Measured on the fast entry point of one model: 20.0 s -> 14.8 s of compile. Applied when
   this process first compiles (numba's ``numba:compile`` event): importing the inliner costs a
   start that only loads cached kernels 40-80 ms.

2. **Cache writes under a lock.** Numba's on-disk cache keeps one index per function, mapping
   each compiled signature to a data file, and saves a new entry by reading the index, choosing a
   free data-file number and writing both back. Two processes compiling different specialisations
   of one function at once can pick the same number and overwrite each other's entry. Holding
   an exclusive file lock (next to the index) across that read-modify-write makes processes that
   compile different models in parallel safe (`solver.compile_kernels(jobs=...)`).

3. **A cached function loads without the compiler's registries.** Before it reads a cached
   function from disk, numba readies its CPU target for compiling (``BaseContext.refresh``):
   it imports and installs every lowering of Python and NumPy (numba.np.arraymath, linalg,
   random, typed containers, ...) and the typing templates. Loading machine code needs none of
   that, only numba's runtime (NRT), whose functions the loaded code calls. So a load from the
   cache starts the runtime alone; anything compiled later still readies the target first
   (numba's ``CompilerBase`` refreshes both contexts before every compile). Measured on a
   cached ``ocp-verify solve fig1``: 1.43 s -> 0.66-0.77 s, the refresh alone 0.5 s.
"""
from __future__ import annotations

import contextlib
import copy
import inspect
import os
import textwrap

from numba.core import event

_OFF = os.environ.get("PAPER_SOLVER_NUMBA_FIXES", "1").strip() == "0"

# The lines of numba's InlineWorker.inline_ir (numba 0.58-0.68) that fix 1 replaces.
_PER_BLOCK_MEMO = """        for block_label, block in the_ir.blocks.items():
            new_block = copy.deepcopy(the_ir.blocks[block_label])"""
_ONE_MEMO = """        memo = {}   # paper_solver.numba_compile: the shared Scope copied once, not per block
        for block_label, block in the_ir.blocks.items():
            new_block = copy.deepcopy(the_ir.blocks[block_label], memo)"""

applied: dict[str, bool] = {"one_scope_per_inline": False, "locked_cache_writes": False,
                            "load_without_refresh": False}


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


class _OnFirstCompile(event.Listener):
    """Fix 1, applied as the first compile of this process starts (before any inlining)."""

    def on_start(self, event) -> None:
        if not applied["one_scope_per_inline"]:
            applied["one_scope_per_inline"] = _share_scope_in_inline_copies()

    def on_end(self, event) -> None:
        pass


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


# numba's Cache.load_overload (numba 0.58-0.68), which fix 3 replaces: the refresh, then the load
_LOAD_OVERLOAD = """target_context.refresh()
        with self._guard_against_spurious_io_errors():
            return self._load_overload(sig, target_context)"""


def _load_cached_without_refresh() -> bool:
    from numba.core import caching
    from numba.core.cpu import CPUContext
    from numba.core.runtime import rtsys
    cache = caching.Cache
    load = cache.load_overload
    if getattr(load, "_paper_solver_fix", False):
        return True
    if (_LOAD_OVERLOAD not in inspect.getsource(load) or not hasattr(cache, "_load_overload")
            or not hasattr(rtsys, "initialize")):
        return False  # another numba: leave it alone

    def load_overload(self, sig, target_context):
        if not isinstance(target_context, CPUContext):   # another target: as numba does it
            return load(self, sig, target_context)
        rtsys.initialize(target_context)   # the runtime the loaded code calls (refresh's first step)
        with self._guard_against_spurious_io_errors():
            return self._load_overload(sig, target_context)

    load_overload._paper_solver_fix = True
    cache.load_overload = load_overload
    return True


_on_first_compile = _OnFirstCompile()
_listening: list[bool] = []   # registered already (apply is idempotent)


def apply() -> dict[str, bool]:
    """Apply the three fixes (once; idempotent; fix 1 at this process's first compile); which of
    them are in force."""
    if not _OFF:
        if not _listening:
            event.register("numba:compile", _on_first_compile)
            _listening.append(True)
        applied["locked_cache_writes"] = _lock_cache_writes()
        applied["load_without_refresh"] = _load_cached_without_refresh()
    return dict(applied)
