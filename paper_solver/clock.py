"""A monotonic clock readable from compiled code, for the wall-time limit of Sec. III-E.

Numba's objmode can call `time.monotonic` but slows the whole enclosing loop about threefold;
this intrinsic calls the C library's ``clock_gettime(CLOCK_MONOTONIC)`` directly, by symbol name,
so the compiled code stays cacheable. It reads the same clock as Python's `time.monotonic` on
Linux (the platform this project targets).
"""
from __future__ import annotations

import sys

from llvmlite import ir
from numba.core import cgutils, types
from numba.extending import intrinsic

_CLOCK_MONOTONIC = {"linux": 1}.get(sys.platform)
if _CLOCK_MONOTONIC is None:
    raise ImportError(f"paper_solver's compiled clock supports Linux only, not {sys.platform!r}")


@intrinsic
def monotonic_seconds(typingctx):
    """Seconds on CLOCK_MONOTONIC, as float64 (compare with `time.monotonic()`)."""
    def codegen(context, builder, signature, args):
        i32, i64 = ir.IntType(32), ir.IntType(64)
        timespec = ir.LiteralStructType([i64, i64])
        fnty = ir.FunctionType(i32, [i32, timespec.as_pointer()])
        clock_gettime = cgutils.get_or_insert_function(builder.module, fnty, "clock_gettime")
        ts = cgutils.alloca_once(builder, timespec)
        builder.call(clock_gettime, [ir.Constant(i32, _CLOCK_MONOTONIC), ts])
        sec = builder.sitofp(builder.load(cgutils.gep_inbounds(builder, ts, 0, 0)), ir.DoubleType())
        nsec = builder.sitofp(builder.load(cgutils.gep_inbounds(builder, ts, 0, 1)), ir.DoubleType())
        return builder.fadd(sec, builder.fmul(nsec, ir.Constant(ir.DoubleType(), 1e-9)))
    return types.float64(), codegen
