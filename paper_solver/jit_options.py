"""The numba options of the paper solver's compiled functions, in one place (every kernel module
imports them).

- `ENTRY`: a function called from Python (a compiled entry point), cached on disk.
- `KERNEL`: called only from compiled code: no CPython wrapper (unboxing the data's 31 fields
  cost compile time in every function that takes it).
- Two ways to inline. Numba's own (`IR_INLINE`, ``inline="always"``) copies a function's IR into
  each caller and compiles every copy again; LLVM's (`LLVM_INLINE`, ``forceinline``: the
  alwaysinline attribute) compiles the function once and inlines the machine-level code at each
  call site. The evaluation, the projection and the saturated step are inlined by LLVM into the
  fast search's trial loop and the iteration; the simulation and the cost terms by numba into
  the evaluation (by LLVM there, the solves ran slower); the iteration's small helpers and the
  fast search by numba into the iteration. A call without inlining costs more: the trial
  evaluation as a plain call made the solves 1.75x slower. Measured one by one against numba
  inlining all of them (the fast entry point of one model, compiled in a child, solves
  cache-loaded): compile 13.3 -> 10.1 s, table1-complex-1..5 46.3/72.0/99.3/137.6/83.3 ->
  37.4/57.7/79.9/111.4/68.5 us, fig1 560 -> 474 us, results bit for bit the same on the 208
  solves of the default suite (issue 15; benchmarks/README.md).
"""
ENTRY = dict(cache=True, nogil=True, error_model="numpy")
KERNEL = dict(ENTRY, no_cpython_wrapper=True, no_cfunc_wrapper=True)
IR_INLINE = dict(inline="always", **KERNEL)
LLVM_INLINE = dict(forceinline=True, **KERNEL)
