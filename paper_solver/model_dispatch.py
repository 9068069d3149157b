"""How the compiled kernels call the vehicle model's own compiled functions (SPEC §1.1b).

Each model's `CompiledModel` is a set of numba functions in the model's module. The kernels
call them through the five dispatchers below (`model_step`, `model_vjp`, `model_speed`,
`model_speed_vjp`, `model_desired`), whose first argument is the model's `tag`: a value whose
numba type, `ModelTagType`, names the model. At compile time each dispatcher resolves, from the
type alone, to that model's function, so the solver is compiled once per model (and space
dimension), LLVM inlining the model's small functions, and the on-disk cache holds one specialisation per
model. The type's name carries a digest of the model module's source and of the solver's own
source files, so editing a model or a kernel makes a new specialisation instead of loading a
stale one (numba's cache checks only the entry point's own file).

The tag is a separate argument of the compiled entry points (not inside the packed tuple):
numba types an object carrying ``_numba_type_`` in well under a microsecond, but a tuple that
holds one would be typed by the slow generic path on every call.
"""
from __future__ import annotations

import hashlib
import inspect
from functools import lru_cache
from pathlib import Path

import numpy as np
from numba import types
from numba.extending import NativeValue, models, overload, register_model, unbox

from ocp.models import get_model

from .jit_options import ENTRY

# The one-line wrappers below are inlined by numba; the model functions they call are not (LLVM
# inlines those small calls): numba inlining them at every call site made the first compile
# minutes long (issue 15).
_OVERLOAD = dict(jit_options=ENTRY, inline="always")


class ModelTagType(types.Type):
    """The numba type of a model tag: ``ModelTag(name@digest)``."""

    def __init__(self, model: str, digest: str):
        self.model = model
        self.digest = digest
        super().__init__(name=f"ModelTag({model}@{digest})")


register_model(ModelTagType)(models.OpaqueModel)


@unbox(ModelTagType)
def _unbox_tag(typ, obj, c):
    return NativeValue(c.context.get_dummy_value())


class ModelTag:
    """A model's tag: passed to the compiled entry points, typed as `ModelTagType`."""

    __slots__ = ("_numba_type_",)

    def __init__(self, model: str, digest: str):
        self._numba_type_ = ModelTagType(model, digest)

    def __repr__(self) -> str:
        return f"<{self._numba_type_.name}>"


# The solver's own source files: numba's cache checks only the file of the entry point it
# loads, so an edited kernel in another file (kernels.py, fast_search.py, ...) would otherwise
# keep running from the cache in its old form. Every entry point takes the tag, so a digest of
# these files in the tag's type makes any edit a new specialisation.
_SOLVER_SOURCES = tuple(sorted(str(path) for path in Path(__file__).parent.glob("*.py")))


def _source_digest(model) -> str:
    """A digest of what the model's compiled functions compile to: the source of the files they
    and the numba functions they call live in, their code objects (two models of one name whose
    functions share a file got one type, and the second ran with the first one's compiled
    dynamics, audit 21), the values of their closures and of the constants they read (numba
    freezes those), and the solver's own source files."""
    h = hashlib.sha1()
    files = set()
    seen: set[int] = set()
    todo = list(vars(model.compiled).values())
    while todo:
        f = todo.pop()
        py = getattr(f, "py_func", f)
        if id(py) in seen or not hasattr(py, "__code__"):
            continue
        seen.add(id(py))
        files.add(inspect.getsourcefile(py))
        h.update(f"{py.__module__}.{py.__qualname__}".encode())
        h.update(_code_bytes(py.__code__))
        cells = [c.cell_contents for c in (py.__closure__ or ())]
        names = [py.__globals__[name] for name in _names(py.__code__) if name in py.__globals__]
        for value in cells + names:
            if hasattr(value, "py_func"):            # a numba function it calls
                todo.append(value)
            else:
                h.update(_value_bytes(value))
    for path in sorted(filter(None, files)) + list(_SOLVER_SOURCES):
        with open(path, "rb") as fh:
            h.update(fh.read())
    return h.hexdigest()[:12]


def _code_bytes(code) -> bytes:
    """A code object's bytecode, constants and names, the same in every process (marshal's bytes
    depend on reference counts)."""
    parts = [code.co_code, repr(code.co_names).encode(), repr(code.co_varnames).encode(),
             repr(code.co_freevars).encode()]
    for const in code.co_consts:
        parts.append(_code_bytes(const) if hasattr(const, "co_code") else repr(const).encode())
    return b"\x00".join(parts)


def _names(code) -> set[str]:
    """The global names `code` and the code nested in it read."""
    names = set(code.co_names)
    for const in code.co_consts:
        if hasattr(const, "co_names"):
            names |= _names(const)
    return names


def _value_bytes(value) -> bytes:
    """What a frozen value contributes to the digest: an array's bytes, a number's or tuple's
    repr; modules, classes and other functions only their name (their code is not compiled in)."""
    if isinstance(value, np.ndarray):
        return str((value.dtype, value.shape)).encode() + value.tobytes()
    if isinstance(value, (bool, int, float, complex, str, bytes, tuple)):
        return repr(value).encode()
    return type(value).__name__.encode()


@lru_cache(maxsize=None)
def _tag(name: str, model_id: int) -> ModelTag:
    return ModelTag(name, _source_digest(get_model(name)))


def model_tag(name: str) -> ModelTag:
    """The tag of registered model `name` (cached; a re-registered model gets a new one)."""
    return _tag(name, id(get_model(name)))


def _compiled(tag_type):
    return get_model(tag_type.model).compiled


# ---- the dispatchers: Python stubs, resolved per model type by the overloads below
def model_step(tag, x, u, k, dt, prm):
    """x[k+1] = f(x[k], u[k]) (2)."""


def model_vjp(tag, x, u, k, dt, prm, lam, g):
    """lam[k] += f_x(k)ᵀ lam[k+1] (17); g[k] += f_u(k)ᵀ lam[k+1] (16)."""


def model_speed(tag, x, u, k, r, prm, i):
    """Component i of the planar velocity s."""


def model_speed_vjp(tag, x, u, k, r, prm, i, ds, gx, gu):
    """ds·∂s_i/∂(x, u) added into gx, gu."""


def model_desired(tag, x, u, k, want, dt, prm):
    """u[k] realising the desired planar velocity `want` (Sec. III-B)."""


@overload(model_step, **_OVERLOAD)
def _ol_step(tag, x, u, k, dt, prm):
    fn = _compiled(tag).step

    def impl(tag, x, u, k, dt, prm):
        fn(x, u, k, dt, prm)
    return impl


@overload(model_vjp, **_OVERLOAD)
def _ol_vjp(tag, x, u, k, dt, prm, lam, g):
    fn = _compiled(tag).vjp

    def impl(tag, x, u, k, dt, prm, lam, g):
        fn(x, u, k, dt, prm, lam, g)
    return impl


@overload(model_speed, **_OVERLOAD)
def _ol_speed(tag, x, u, k, r, prm, i):
    fn = _compiled(tag).speed

    def impl(tag, x, u, k, r, prm, i):
        return fn(x, u, k, r, prm, i)
    return impl


@overload(model_speed_vjp, **_OVERLOAD)
def _ol_speed_vjp(tag, x, u, k, r, prm, i, ds, gx, gu):
    fn = _compiled(tag).speed_vjp

    def impl(tag, x, u, k, r, prm, i, ds, gx, gu):
        fn(x, u, k, r, prm, i, ds, gx, gu)
    return impl


@overload(model_desired, **_OVERLOAD)
def _ol_desired(tag, x, u, k, want, dt, prm):
    fn = _compiled(tag).desired

    def impl(tag, x, u, k, want, dt, prm):
        fn(x, u, k, want, dt, prm)
    return impl
