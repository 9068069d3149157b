"""Plugins in their own process, with limits (issues 8 and 12): the verifier never runs their code.

A plugin (``MODULE:ATTR``) is user code: it may hang, crash the interpreter, leak, print, exit or
patch the verifier. Its module is imported and called only in a process of its own, which the
plugin host (`host_main`, ``python -m solvers.plugin_host``: a fresh interpreter, one per process
tree that runs plugins, shared by the pool workers forked after it) forks for it: so it holds a copy of the host's memory, never the
verifier's (the task, the scenario before it is sent, references, best-known answers; audit 10: a
fork of the worker read them). The verifier's processes never import a plugin, and read only
plain JSON back from it (never a pickle, which could run the plugin's code on unpickling); they
are not dumpable (`protect_process`), and the plugin's process drops every capability
(`drop_privileges`), so it cannot read or write their memory either.

The child

- starts its own session and process group (``os.setsid``); the whole group is killed when the
  child is stopped, so processes the plugin started go with it (unless they left the group);
- dies with the host, and the host with the thread that started it (Linux ``PR_SET_PDEATHSIG``);
- runs under `PluginLimits`: address space (``RLIMIT_AS``), processes (``RLIMIT_NPROC``, which
  root ignores), and a wall time for its import as for each call;
- has stdin from /dev/null and stdout/stderr in a temporary file, whose tail goes into failure
  messages, never onto the verifier's own stdout;
- first reports ``loaded`` or why not; then answers requests, each tagged with a random id that
  its reply must echo (a reply to another request is a failure, not a result).
- is stopped (SIGSTOP, its whole group) whenever it is not answering a request, so no process of
  the plugin's runs while the verifier solves or times another solver.

A call that exceeds its limit gets the child killed and a new one started for the next call; a
child that dies is replaced too. Either way the caller gets a `PluginFailure` with the reason,
never a hang or a crash.
"""
from __future__ import annotations

import atexit
import contextlib
import ctypes
import fcntl
import functools
import importlib
import json
import math
import os
import resource
import secrets
import select
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from multiprocessing import Pipe
from multiprocessing.connection import Connection
from multiprocessing import util as mp_util
from typing import Callable

import numpy as np

from .plugins import SolverSpecError, parse_plugin_spec
from .text import plain_text

# largest reply read from a child (bytes of JSON): far above any (K+1) x n trajectory
MAX_REPLY_BYTES = 64 << 20
# how much of the child's captured output a failure message quotes
OUTPUT_TAIL_CHARS = 300
# set in the plugin's own process only: `load_plugin` refuses to run anywhere else
IN_PLUGIN_CHILD = False


@dataclass(frozen=True)
class PluginLimits:
    """Limits of a plugin's process (the ``[limits]`` table of the config, `tolerances`).

    Attributes
    ----------
    import_time_s : float
        Wall time the import of the plugin's module (and getting its attribute) may take.
    memory_gib : float
        Address space of the child (``RLIMIT_AS``), GiB. Virtual, not resident memory: the
        child starts as a copy of the verifier (about 1 GiB with numba, LLVM and CasADi loaded).
    processes : int
        Processes and threads the child may add (``RLIMIT_NPROC`` is set to the user's current
        count plus this; the kernel counts every process of the user). Root is exempt.
    """

    import_time_s: float = 60.0
    memory_gib: float = 8.0
    processes: int = 256


class PluginFailure(Exception):
    """The plugin did not return a result; `kind` says why, the message says it in words.

    kind : {"load", "raised", "time_limit", "died", "protocol"}
    """

    def __init__(self, message: str, kind: str):
        super().__init__(message)
        self.kind = kind


_LIMITS = PluginLimits()


def configure(limits: PluginLimits) -> None:
    """The limits of the plugin children this process starts from now on (a running child whose
    limits differ is replaced before its next call)."""
    global _LIMITS
    _LIMITS = limits


def current_limits() -> PluginLimits:
    return _LIMITS


# -- the child ----------------------------------------------------------------------------------


@functools.lru_cache(maxsize=1)
def _libc():
    """This process's C library (loaded once: a plugin's start makes some seventy calls to it)."""
    return ctypes.CDLL(None, use_errno=True)


def _die_with_parent(parent_pid: int) -> None:
    """SIGKILL this process when the thread that forked it ends (Linux only; elsewhere a no-op)."""
    if sys.platform.startswith("linux"):
        _prctl(1, signal.SIGKILL, 0, 0, 0)  # 1 = PR_SET_PDEATHSIG
    if os.getppid() != parent_pid:  # the parent died before prctl took effect
        os._exit(1)


def _prctl(*args: int) -> int:
    """libc's prctl (Linux); -1 where it is not there."""
    try:
        return _libc().prctl(*args)
    except (OSError, AttributeError):
        return -1


def protect_process() -> None:
    """Make this verifier process not dumpable (Linux ``PR_SET_DUMPABLE`` 0): a process of the same
    user then cannot open its /proc/PID/mem or ptrace it without CAP_SYS_PTRACE, which the plugin
    host drops (`drop_privileges`). Without it a plugin could write into the memory of the process
    that judges it (a tolerance, a row). Idempotent; a no-op off Linux."""
    if sys.platform.startswith("linux"):
        _prctl(4, 0, 0, 0, 0)   # 4 = PR_SET_DUMPABLE


class _CapHeader(ctypes.Structure):
    _fields_ = [("version", ctypes.c_uint32), ("pid", ctypes.c_int)]


class _CapData(ctypes.Structure):
    _fields_ = [("effective", ctypes.c_uint32), ("permitted", ctypes.c_uint32), ("inheritable", ctypes.c_uint32)]


def drop_privileges() -> None:
    """In the plugin host, before the plugin is imported: no new privileges from set-uid programs
    (``PR_SET_NO_NEW_PRIVS``) and no capabilities at all, the bounding set included, so that a
    plugin run as root regains none on exec either: without CAP_SYS_PTRACE it cannot read or write
    the verifier's (not dumpable) processes. A no-op off Linux."""
    if not sys.platform.startswith("linux"):
        return
    _prctl(38, 1, 0, 0, 0)                  # PR_SET_NO_NEW_PRIVS
    for cap in range(64):
        _prctl(24, cap, 0, 0, 0)            # PR_CAPBSET_DROP (needs CAP_SETPCAP: first)
    _prctl(47, 4, 0, 0, 0)                  # PR_CAP_AMBIENT, PR_CAP_AMBIENT_CLEAR_ALL
    try:
        _libc().capset(ctypes.byref(_CapHeader(0x20080522, 0)), (_CapData * 2)())   # version 3: all sets empty
    except (OSError, AttributeError):
        pass


# Landlock (Linux >= 5.13): the plugin's process may write only below its own folder. Every
# write right of the kernel's ABI is handled (read and execute are not: a plugin reads freely).
# From ABI 6 (Linux 6.12) it may also signal only processes of its own domain (itself, what it
# starts): a plugin of the verifier's user could SIGSTOP the verifier, whose time limits then
# never fire (audit 15), or stop the reference's solves until they hit their time limit; and it
# may connect to abstract UNIX sockets of its domain only. From ABI 4 (Linux 6.7) it may not
# connect or bind TCP but on the ports granted ($OCP_VERIFY_PLUGIN_PORTS): under `--executor dask`
# the cluster's scheduler listens on the loopback, and a client of it runs code in the workers,
# outside the sandbox (audit 16, not shown to work).
_SYS_LANDLOCK_CREATE_RULESET, _SYS_LANDLOCK_ADD_RULE, _SYS_LANDLOCK_RESTRICT_SELF = 444, 445, 446
_LANDLOCK_SCOPE, _LANDLOCK_SCOPE_ABI = (1 << 0) | (1 << 1), 6    # ABSTRACT_UNIX_SOCKET, SIGNAL
_LANDLOCK_TCP, _LANDLOCK_NET_ABI = (1 << 0) | (1 << 1), 4        # BIND_TCP, CONNECT_TCP
_LANDLOCK_WRITE = {1: 0b1_1111_1111_0010,      # WRITE_FILE, REMOVE_DIR … MAKE_SYM (bits 1, 4-12)
                   2: 1 << 13, 3: 1 << 14, 5: 1 << 15}   # REFER, TRUNCATE, IOCTL_DEV by ABI version
_LANDLOCK_FILE_RIGHTS = (1 << 1) | (1 << 14) | (1 << 15)   # WRITE_FILE, TRUNCATE, IOCTL_DEV: rights a file rule may hold


class _RulesetAttr(ctypes.Structure):
    """struct landlock_ruleset_attr of ABI 6: what the ruleset handles (file system, network) and scopes."""
    _fields_ = [("handled_access_fs", ctypes.c_uint64), ("handled_access_net", ctypes.c_uint64),
                ("scoped", ctypes.c_uint64)]


class _PathBeneath(ctypes.Structure):
    _pack_ = 1
    _fields_ = [("allowed_access", ctypes.c_uint64), ("parent_fd", ctypes.c_int32)]


class _NetPort(ctypes.Structure):
    """struct landlock_net_port_attr (rule type 2)."""
    _fields_ = [("allowed_access", ctypes.c_uint64), ("port", ctypes.c_uint64)]


# Folders (os.pathsep-separated) a plugin may write besides its own: what the user grants, e.g.
# a plugin's log folder; never the output folder, the project or its caches unless meant.
WRITABLE_ENV = "OCP_VERIFY_PLUGIN_WRITABLE"
# Folders (os.pathsep-separated) searched for plugin modules before the verifier's module path, in
# the plugin's process only (`ocp-verify --plugin-path`): a plugin's folder put on PYTHONPATH is
# searched by the verifier's own interpreter too, so a module beside the plugin (an `xml/`, a
# `json.py`) would run in the verifier before any check.
PLUGIN_PATH_ENV = "OCP_VERIFY_PLUGIN_PATH"
# TCP ports (comma-separated) a plugin may connect to and bind, e.g. a solver server's; none else.
PORTS_ENV = "OCP_VERIFY_PLUGIN_PORTS"
# Set in the plugin's environment: the pid of the verifier process that asked for it (its parent
# is the plugin host, which pool workers share).
CALLER_ENV = "OCP_VERIFY_CALLER_PID"


def landlock_abi() -> int:
    """The Landlock ABI version of this kernel (0: none, or not Linux)."""
    if not sys.platform.startswith("linux"):
        return 0
    return max(0, _libc().syscall(_SYS_LANDLOCK_CREATE_RULESET, None, ctypes.c_size_t(0), ctypes.c_uint32(1)))


def granted_ports(text: str) -> tuple[int, ...]:
    """The TCP ports of $OCP_VERIFY_PLUGIN_PORTS ("" none); a bad one is a ValueError naming it."""
    ports = []
    for item in filter(None, (part.strip() for part in text.split(","))):
        if not (item.isdigit() and 0 < int(item) < 65536):
            raise ValueError(f"{PORTS_ENV}: {item!r} is not a TCP port (1-65535)")
        ports.append(int(item))
    return tuple(ports)


def confine(folder: str, extra=(), ports=()) -> str:
    """Let this process, and every process it starts, create, change or remove files only below
    `folder` and the `extra` folders (and write /dev/null), send signals and connect to abstract
    UNIX sockets only within themselves, and connect or bind TCP only on `ports`, by Landlock,
    as far as the kernel's ABI has each. A plugin that writes the verifier's numba cache
    (whose index numba unpickles), the project or its module path, runs code in the verifier's
    processes (audit 11: a rewritten ``*.nbi`` patched the gap of the CLI process, and an ``xml``
    package written ahead of the standard library on the path did too); the output folder's
    store could be edited as well. A plugin that signals the verifier's processes stops them for
    good (SIGSTOP: no time limit fires, audit 15) or kills them. Returns what is not restricted,
    in words, for the load note ("" when both are)."""
    if not sys.platform.startswith("linux"):
        return "no Landlock off Linux: writes and signals are not restricted"
    abi = landlock_abi()
    if abi < 1:
        return "this kernel has no Landlock: writes and signals are not restricted"
    libc = _libc()
    handled = sum(bits for version, bits in _LANDLOCK_WRITE.items() if abi >= version)
    scoped, networked = abi >= _LANDLOCK_SCOPE_ABI, abi >= _LANDLOCK_NET_ABI
    attr = _RulesetAttr(handled, _LANDLOCK_TCP if networked else 0, _LANDLOCK_SCOPE if scoped else 0)
    size = 24 if scoped else 16 if networked else 8     # an older kernel knows the first fields only
    ruleset = libc.syscall(_SYS_LANDLOCK_CREATE_RULESET, ctypes.byref(attr), ctypes.c_size_t(size), ctypes.c_uint32(0))
    if ruleset < 0:
        raise OSError(ctypes.get_errno(), "landlock_create_ruleset")
    try:
        rules = [(path, handled) for path in (folder, *extra)] + [(os.devnull, handled & _LANDLOCK_FILE_RIGHTS)]
        for path, rights in rules:
            fd = os.open(path, os.O_PATH | os.O_CLOEXEC)
            try:
                rule = _PathBeneath(rights, fd)
                if libc.syscall(_SYS_LANDLOCK_ADD_RULE, ruleset, 1, ctypes.byref(rule), ctypes.c_uint32(0)) != 0:
                    raise OSError(ctypes.get_errno(), f"landlock_add_rule {path}")
            finally:
                os.close(fd)
        for port in ports if networked else ():
            rule = _NetPort(_LANDLOCK_TCP, port)
            if libc.syscall(_SYS_LANDLOCK_ADD_RULE, ruleset, 2, ctypes.byref(rule), ctypes.c_uint32(0)) != 0:
                raise OSError(ctypes.get_errno(), f"landlock_add_rule TCP port {port}")
        _prctl(38, 1, 0, 0, 0)             # PR_SET_NO_NEW_PRIVS, which restrict_self requires
        if libc.syscall(_SYS_LANDLOCK_RESTRICT_SELF, ruleset, ctypes.c_uint32(0)) != 0:
            raise OSError(ctypes.get_errno(), "landlock_restrict_self")
    finally:
        os.close(ruleset)
    if scoped:
        return ""
    return (f"Landlock ABI {abi} (Linux < 6.12): signals are not restricted"
            + ("" if networked else ", nor is TCP"))


# seccomp (Linux >= 3.5), what Landlock does not cover, refused with EPERM:
# - prlimit64 on another process: a process may change the resource limits of any process of its
#   user without a capability; a plugin set the verifier's CPU-time limit to 1 s (the kernel
#   killed it, no verdict) or its memory limit to its size (MemoryError, exit 3) (audit 16). Its
#   own limits (pid 0) and reading another's (no new limit) stay allowed.
# - state that outlives the process: System V shared memory, semaphores and message queues,
#   POSIX message queues and the kernel's key rings. A plugin kept its answers in a System V
#   segment, which stayed after its process and the run, and answered the next run's timed first
#   solves from it: a solver 1.5 T slow on every problem it had not seen passed `timing` from the
#   second CI run on (audit 20). Files it may write only in its own folder, which goes with it.
# - leaving its process group (setsid, setpgid): a process of the plugin's that did (a double
#   fork and setsid) outlived the killpg at stop, and the run, and kept a memo for the next run's
#   plugin in its name (/proc/PID/comm) or behind a UDP port on the loopback (audit 21).
# - internet sockets other than TCP (UDP, raw): Landlock confines TCP to the granted ports only;
#   a UDP server elsewhere would be a memo's keeper too.
# - SIGCONT to any process: the verifier stops the plugin's whole group between its calls
#   (`IsolatedPlugin._hold`), and two of its processes sending each other SIGCONT in a loop would
#   undo that stop (review of audit 23); every other signal stays allowed.
# - every call of another ABI (the i386 int 0x80 calls of an x86-64 process), which would go
#   round the numbers above.
_SHARED_STATE = {   # System V IPC, POSIX message queues, key rings
    "x86_64": (29, 30, 31, 64, 65, 66, 67, 68, 69, 70, 71, 220, 240, 241, 242, 243, 244, 245, 248, 249, 250),
    "aarch64": tuple(range(180, 198)) + (217, 218, 219)}
_ESCAPE = {"x86_64": (109, 112, 41), "aarch64": (154, 157, 198)}   # setpgid, setsid, socket
# (call, the offset of its signal argument in seccomp_data): kill, tkill, rt_sigqueueinfo, pidfd_send_signal
# (args[1] at 24), tgkill, rt_tgsigqueueinfo (args[2] at 32)
_SIGNALLING = {"x86_64": ((62, 24), (200, 24), (129, 24), (424, 24), (234, 32), (297, 32)),
               "aarch64": ((129, 24), (130, 24), (138, 24), (424, 24), (131, 32), (240, 32))}
SIGCONT = 18   # the same number on both machines
_UNFILTERED = ("other processes' resource limits are not protected, and a plugin's state may outlive its process "
               "(System V IPC, its processes leaving its group, UDP), and its processes may continue each other")
_SECCOMP_ARCH = {"x86_64": (0xC000003E, 302), "aarch64": (0xC00000B7, 261)}   # AUDIT_ARCH_*, __NR_prlimit64


class _SockFilter(ctypes.Structure):
    _fields_ = [("code", ctypes.c_uint16), ("jt", ctypes.c_uint8), ("jf", ctypes.c_uint8), ("k", ctypes.c_uint32)]


class _SockFprog(ctypes.Structure):
    _fields_ = [("len", ctypes.c_uint16), ("filter", ctypes.POINTER(_SockFilter))]


def syscall_filter(machine: str) -> list[tuple[int, int, int, int]]:
    """The seccomp program above for `machine` (platform.machine()): (code, jt, jf, k) rows, the
    last two the verdicts (deny, allow); jumps count the rows skipped."""
    arch, prlimit64 = _SECCOMP_ARCH[machine]
    setpgid, setsid, socket = _ESCAPE[machine]
    LD, AND, JEQ, RET = 0x20, 0x54, 0x15, 0x06             # BPF_LD|W|ABS, BPF_ALU|AND|K, BPF_JMP|JEQ|K, BPF_RET|K
    allow, deny = 0x7FFF0000, 0x00050000 | 1                # SECCOMP_RET_ALLOW, SECCOMP_RET_ERRNO | EPERM
    AF_INET, AF_INET6, SOCK_STREAM = 2, 10, 1
    rows: list = [(LD, 0, 0, 4), (JEQ, 0, "deny", arch),     # another ABI: deny
                  (LD, 0, 0, 0), (AND, 0, 0, 0xBFFFFFFF)]    # the call's number, without the x32 bit
    for i, (number, offset) in enumerate(_SIGNALLING[machine]):   # the signal argument: SIGCONT denied
        rows += [(JEQ, 0, f"signal{i}", number), (LD, 0, 0, offset), (JEQ, "deny", "allow", SIGCONT), f"signal{i}"]
    rows += [(JEQ, "deny", 0, number) for number in _SHARED_STATE[machine] + (setpgid, setsid)]
    rows += [(JEQ, 0, "limits", socket),
             (LD, 0, 0, 16), (JEQ, "type", 0, AF_INET), (JEQ, "type", "allow", AF_INET6),  # domain (args[0])
             "type", (LD, 0, 0, 24), (AND, 0, 0, 0xF), (JEQ, "allow", "deny", SOCK_STREAM),  # args[1] & SOCK_TYPE_MASK
             "limits", (JEQ, 0, "allow", prlimit64),
             (LD, 0, 0, 16), (JEQ, "allow", 0, 0),                 # pid (args[0], low word) 0: this process
             (LD, 0, 0, 32), (JEQ, 0, "deny", 0),                  # new_limit (args[2]), low word: a new limit
             (LD, 0, 0, 36), (JEQ, "allow", "deny", 0),            # high word: 0, no new limit, a read
             "deny", (RET, 0, 0, deny), "allow", (RET, 0, 0, allow)]
    program, target = [], {}
    for row in rows:
        if isinstance(row, str):
            target[row] = len(program)
        else:
            program.append(row)
    return [(code, target[jt] - i - 1 if isinstance(jt, str) else jt,
             target[jf] - i - 1 if isinstance(jf, str) else jf, k) for i, (code, jt, jf, k) in enumerate(program)]


def filter_syscalls() -> str:
    """Install the seccomp filter above in this process (and what it starts; after
    PR_SET_NO_NEW_PRIVS). Returns what is not restricted, in words ("" when it is)."""
    import platform
    if not sys.platform.startswith("linux") or platform.machine() not in _SECCOMP_ARCH:
        return f"no seccomp filter here: {_UNFILTERED}"
    program = syscall_filter(platform.machine())
    filters = (_SockFilter * len(program))(*[_SockFilter(*row) for row in program])
    prog = _SockFprog(len(program), filters)
    _prctl(38, 1, 0, 0, 0)                    # PR_SET_NO_NEW_PRIVS, which a filter without CAP_SYS_ADMIN requires
    if _libc().prctl(ctypes.c_int(22), ctypes.c_ulong(2), ctypes.byref(prog), ctypes.c_ulong(0),
                     ctypes.c_ulong(0)) != 0:                 # PR_SET_SECCOMP, SECCOMP_MODE_FILTER
        return f"the seccomp filter was refused (errno {ctypes.get_errno()}): {_UNFILTERED}"
    return ""


def _user_tasks(uid: int) -> int:
    """Processes and threads of user `uid` now (what RLIMIT_NPROC counts), from /proc."""
    count = 0
    try:
        entries = os.listdir("/proc")
    except OSError:
        return 0
    for entry in entries:
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/status") as handle:
                fields = dict(line.split(":", 1) for line in handle if ":" in line)
        except OSError:
            continue  # it ended meanwhile
        if int(fields.get("Uid", "-1").split()[0]) == uid:
            count += int(fields.get("Threads", "1"))
    return count


def _lower(which: int, value: int) -> None:
    """Set soft and hard limit `which` to `value` unless it is already lower."""
    soft, hard = resource.getrlimit(which)
    value = value if hard == resource.RLIM_INFINITY else min(value, hard)
    resource.setrlimit(which, (value, value))


def _memory_note(limits: PluginLimits) -> str | None:
    """Why a failed import may be the address-space limit's fault, not the plugin's: the child,
    a copy of the verifier, is already larger than the limit, so it can allocate nothing new
    (None when it is not, or off Linux)."""
    try:
        with open("/proc/self/status") as handle:
            size_kib = next(int(line.split()[1]) for line in handle if line.startswith("VmSize:"))
    except (OSError, StopIteration, ValueError, IndexError):
        return None   # not Linux: the limit is applied as it is
    if limits.memory_gib * (1 << 20) > size_kib:
        return None
    return (f"the [limits] memory_gib of {limits.memory_gib:g} GiB is below the {size_kib / (1 << 20):.2f} GiB "
            "address space the plugin's process started with (a copy of the verifier), so it could allocate "
            "nothing; raise memory_gib")


def _apply_limits(limits: PluginLimits) -> None:
    _lower(resource.RLIMIT_AS, int(limits.memory_gib * (1 << 30)))
    if hasattr(resource, "RLIMIT_NPROC"):
        _lower(resource.RLIMIT_NPROC, _user_tasks(os.getuid()) + limits.processes)


def _close_fds(keep: set[int]) -> None:
    """Close every inherited descriptor but `keep`: the child must not hold the verifier's files
    (the store's lock among them) or its pipes."""
    try:
        fds = sorted(int(fd) for fd in os.listdir("/proc/self/fd"))
    except OSError:
        fds = range(3, 1024)
    for fd in fds:
        if fd not in keep:
            try:
                os.close(fd)
            except OSError:
                pass


def _real_array(value) -> np.ndarray:
    """`value` as a float array, if it holds real numbers (integers or floats): a complex value
    would lose its imaginary part and a string would be parsed, silently (TypeError otherwise)."""
    array = np.asarray(value)
    if array.dtype.kind not in "iuf":
        raise TypeError(f"not real numbers (dtype {array.dtype})")
    return array.astype(float)


def _plain(returned) -> dict:
    """What crosses back to the verifier, as JSON-ready data: only the fields the suite reads.
    A field that is not what it should be travels as a short repr (for the error message)."""
    out = {}
    for name in ("u", "status", "x", "cost", "nit"):
        value = getattr(returned, name, None)
        try:
            if value is None:
                pass
            elif name in ("u", "x"):
                value = _real_array(value).tolist()
            elif name == "cost":
                value = float(_real_array(value).item())   # one real number: "0.5" and 1j are not costs
            elif name == "status":
                value = str.__str__(str(value))  # a plain str, whatever subclass __str__ returned
            else:
                value = int(value or 0)
        except Exception:  # noqa: BLE001 - anything the plugin made of a field
            value = 0 if name == "nit" else {"repr": repr(value)[:200]}
        out[name] = value
    return out


def load_plugin(spec: str) -> Callable:
    """The callable named by ``MODULE:ATTR`` (SolverSpecError naming what is wrong).

    Runs only in a plugin's own process (`_serve`); anywhere else it raises RuntimeError, as
    importing the module would run the plugin's code inside the verifier.
    """
    if not IN_PLUGIN_CHILD:
        raise RuntimeError(f"load_plugin({spec!r}) outside a plugin process: use get_solver")
    module_name, attr = parse_plugin_spec(spec)
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as exc:   # where it was looked for, and how to add a folder
        if exc.name != module_name.split(".")[0]:
            raise SolverSpecError(f"cannot import module {module_name!r}: {type(exc).__name__}: {exc}") from None
        where = os.environ.get(PLUGIN_PATH_ENV, "").split(os.pathsep)
        raise SolverSpecError(f"cannot import module {module_name!r}: no module named {exc.name!r} on the plugin "
                              f"path {[d for d in where if d]} nor the verifier's module path; give its folder "
                              "with --plugin-path DIR") from None
    except Exception as exc:  # any import failure of user code is a usage error here
        raise SolverSpecError(f"cannot import module {module_name!r}: {type(exc).__name__}: {exc}") from None
    try:
        fn = module
        for part in attr.split("."):
            fn = getattr(fn, part)
    except AttributeError:
        raise SolverSpecError(f"module {module_name!r} has no attribute {attr!r}") from None
    if not callable(fn):
        raise SolverSpecError(f"{attr!r} is not callable")
    return fn


def _serve(spec: str, connection, token: int, load_note: str | None = None) -> None:
    """Load the plugin, report, then answer ``(id, scenario)`` requests until the pipe closes.
    `load_note` is appended to the reason of a failed load."""
    global IN_PLUGIN_CHILD
    IN_PLUGIN_CHILD = True

    def send(message: dict) -> None:
        if message.get("kind") == "load_failed" and load_note:
            message["reason"] += f" ({load_note})"
        connection.send_bytes(json.dumps(message).encode())

    try:
        fn = load_plugin(spec)   # the only place a plugin's module is imported
    except SystemExit as exc:
        send(dict(id=token, kind="load_failed", reason=f"exited during import (sys.exit({exc.code!r}))"))
        return
    except SolverSpecError as exc:  # its message says what is wrong with the name
        send(dict(id=token, kind="load_failed", reason=str(exc)))
        return
    except BaseException as exc:  # noqa: BLE001 - reported to the parent, which decides
        send(dict(id=token, kind="load_failed", reason=f"raised during import: {type(exc).__name__}: {exc}"))
        return
    setup = getattr(fn, "setup", None)
    send(dict(id=token, kind="loaded", setup=callable(setup)))
    while True:
        try:
            request_id, scenario, what = connection.recv()
        except (EOFError, OSError):
            return
        t0 = time.perf_counter()
        try:
            if what == "setup":    # the plugin's untimed preparation (`IsolatedPlugin.call`)
                setup(scenario)
                reply = dict(id=request_id, kind="ok", fields={})
            else:
                returned = fn(scenario)
                reply = dict(id=request_id, kind="ok", fields=_plain(returned))
        except BaseException as exc:  # noqa: BLE001 - a plugin's exception (or exit) is its result
            reply = dict(id=request_id, kind="raised", reason=f"{type(exc).__name__}: {exc}")
        reply["seconds"] = time.perf_counter() - t0
        try:
            send(reply)
        except (TypeError, ValueError) as exc:
            send(dict(id=request_id, kind="raised", seconds=reply["seconds"],
                      reason=f"the result cannot be sent back: {type(exc).__name__}: {exc}"))


# The plugin host (`solvers.plugin_host`): a fresh interpreter, started on first need by a
# verifier process that runs plugins and shared by the processes forked from it afterwards. It never runs a plugin itself; it forks a child for each,
# so a plugin's process holds a copy of the host's memory (numpy, the project's modules), never
# of the verifier's (its task, the scenario before it is sent, references, best-known answers).
HOST_FD = 3              # the host's control socket; a plugin child's connection
# The host's own start (a fresh Python importing numpy, numba and the project) may take this long.
HOST_START_S = 120.0
_CONTROL_BYTES = 1 << 20


def _plugin_child(request: dict, connection_fd: int, capture_fd: int, host_pid: int) -> None:
    """A plugin's process, forked by the host: its own session, death with the host, descriptors
    0-3 only, no privileges, the limits; then the plugin is loaded and served. Never returns."""
    code = 0
    try:
        os.setsid()
        _die_with_parent(host_pid)
        for signum in (signal.SIGINT, signal.SIGTERM):
            signal.signal(signum, signal.SIG_DFL)
        devnull = os.open(os.devnull, os.O_RDONLY)
        os.dup2(devnull, 0)
        os.dup2(capture_fd, 1)
        os.dup2(capture_fd, 2)
        os.dup2(connection_fd, HOST_FD)
        _close_fds({0, 1, 2, HOST_FD})
        sys.stdout = open(1, "w", buffering=1, encoding="utf-8", errors="backslashreplace", closefd=False)
        sys.stderr = open(2, "w", buffering=1, encoding="utf-8", errors="backslashreplace", closefd=False)
        sys.stdin = open(0, "r", closefd=False)
        # the verifier's module path (after the plugin path), working directory and environment at
        # the call, as a fork had them; temporary files (and numba's cache of the plugin's own code) in its own folder
        plugin_path = [d for d in request["env"].get(PLUGIN_PATH_ENV, "").split(os.pathsep) if d]
        sys.path[:] = plugin_path + request["path"]
        os.chdir(request["cwd"])
        os.environ.clear()
        os.environ.update(request["env"])
        folder = request["folder"]
        for name in ("TMPDIR", "TEMP", "TMP", "NUMBA_CACHE_DIR"):
            os.environ[name] = folder
        tempfile.tempdir = folder
        drop_privileges()
        granted = [d for d in request["env"].get(WRITABLE_ENV, "").split(os.pathsep) if d and os.path.isdir(d)]
        ports = granted_ports(request["env"].get(PORTS_ENV, ""))
        unrestricted = "; ".join(filter(None, (confine(folder, granted, ports), filter_syscalls())))
        limits = PluginLimits(*request["limits"])
        note = "; ".join(filter(None, (_memory_note(limits), unrestricted))) or None
        _apply_limits(limits)
        _serve(request["spec"], Connection(HOST_FD), request["token"], note)
    except BaseException:  # noqa: BLE001 - nothing may escape into the host's loop
        code = 70
        try:
            import traceback
            traceback.print_exc()
        except BaseException:  # noqa: BLE001
            pass
    finally:
        try:
            sys.stdout.flush()
            sys.stderr.flush()
        except BaseException:  # noqa: BLE001
            pass
        os._exit(code)


def host_main() -> None:
    """The plugin host's loop, on the control socket at HOST_FD (SOCK_SEQPACKET: one message per
    request). ``start`` (with the child's connection and capture descriptors) forks a plugin
    child and answers its pid; ``status`` answers a child's wait status (None while it runs,
    waiting up to ``wait_s``). The host reaps every child it started and ends with its verifier."""
    import socket
    protect_process()   # a child must not reach the host's memory either (it would reach its siblings)
    signal.signal(signal.SIGINT, signal.SIG_IGN)   # Ctrl-C is the verifier's to handle
    control = socket.socket(fileno=HOST_FD)
    import ocp  # noqa: F401 - what every plugin needs: the scenarios arrive pickled
    import paper_solver  # noqa: F401 - numba and the kernels' modules, imported once for every child
    control.send(json.dumps({"kind": "host_ready"}).encode())
    done: dict[int, int] = {}
    callers: dict[int, int] = {}   # child -> the verifier process it answers

    def orphans() -> None:
        """Kill the process group of every child whose verifier process is gone (a pool worker
        that died): between calls a child is stopped (`IsolatedPlugin._hold`) and would never
        read the end of its connection, and its processes would stay for the rest of the run."""
        for child, caller in list(callers.items()):
            try:
                os.kill(caller, 0)
            except ProcessLookupError:
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(child, signal.SIGKILL)
                del callers[child]
            except PermissionError:   # alive, another user's (not ours to judge)
                pass

    def reap(pid: int = -1) -> None:
        while True:
            try:
                got, status = os.waitpid(pid, os.WNOHANG)
            except ChildProcessError:
                return
            if got == 0:
                return
            done[got] = status
            callers.pop(got, None)
            if pid != -1:
                return

    while True:
        try:
            message, fds, _flags, _address = socket.recv_fds(control, _CONTROL_BYTES, 3)
        except OSError:
            os._exit(0)
        if not message:                      # every verifier process closed the socket: done
            os._exit(0)
        request = json.loads(message)
        answer, fds = socket.socket(fileno=fds[0]), fds[1:]   # each request brings its own reply socket
        reap()
        orphans()
        if request["op"] == "start":
            # the kernels the verifier's process has ready, loaded here once: its plugins' children
            # start with them, as children forked from that process did
            paper_solver.load_cached_kernels(request.get("kernels", []))
            pid = os.fork()
            if pid == 0:
                control.close()
                answer.close()
                _plugin_child(request, fds[0], fds[1], os.getppid())
            for fd in fds:
                os.close(fd)
            with contextlib.suppress(KeyError, ValueError):
                callers[pid] = int(request["env"][CALLER_ENV])
            reply = {"pid": pid}
        else:                                # "status"
            pid, deadline, pause = request["pid"], time.monotonic() + request["wait_s"], 0.0002
            reap(pid)
            while pid not in done and time.monotonic() < deadline:
                time.sleep(pause)
                pause = min(2 * pause, 0.005)
                reap(pid)
            reply = {"status": done.pop(pid, None)}
        try:
            answer.send(json.dumps(reply).encode())
        except OSError:                      # the asking process is gone
            pass
        answer.close()


def _ready_kernels() -> list:
    """The paper solver's kernels this process has ready (none if it never imported it)."""
    solver = sys.modules.get("paper_solver")
    return solver.ready_kernels() if solver is not None else []


class _Host:
    """The verifier-side end of the plugin host (`host_main`). The process that starts it owns
    it; processes forked from that one (pool workers) share it: each request carries a socket of
    its own for the reply, so the host answers every process on its own line."""

    def __init__(self):
        self.pid, self.control, self.owner = None, None, None

    def _start(self) -> None:
        import socket
        parent_end, child_end = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)
        owner = os.getpid()
        for stream in (sys.stdout, sys.stderr):
            try:
                stream.flush()
            except (AttributeError, OSError, ValueError):
                pass
        pid = os.fork()
        if pid == 0:
            try:
                parent_end.close()
                _die_with_parent(owner)    # PR_SET_PDEATHSIG survives the exec (python is no set-uid program)
                os.dup2(child_end.fileno(), HOST_FD)
                devnull = os.open(os.devnull, os.O_RDWR)
                for fd in (0, 1):
                    os.dup2(devnull, fd)
                _close_fds({0, 1, 2, HOST_FD})
                os.execv(sys.executable, [sys.executable, "-m", "solvers.plugin_host"])
            except BaseException:  # noqa: BLE001
                pass
            os._exit(70)
        child_end.close()
        self.pid, self.control, self.owner = pid, parent_end, owner
        reply = self._read(parent_end, HOST_START_S, "its start")
        if reply.get("kind") != "host_ready":
            self.stop()
            raise PluginFailure(f"the plugin host did not start (it sent {reply!r:.100})", "load")

    def _read(self, channel, wait_s: float, during: str) -> dict:
        import select
        ready, _, _ = select.select([channel], [], [], wait_s)
        data = channel.recv(_CONTROL_BYTES) if ready else b""
        if not data:
            raise PluginFailure(f"the plugin host ended or did not answer during {during}", "load")
        return json.loads(data)

    def _ask(self, request: dict, fds, wait_s: float) -> dict:
        import socket
        answer, theirs = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)
        try:
            try:
                socket.send_fds(self.control, [json.dumps(request).encode()], [theirs.fileno(), *fds])
            except OSError:
                raise PluginFailure("the plugin host ended", "load") from None
            finally:
                theirs.close()
            return self._read(answer, wait_s, request["op"])
        finally:
            answer.close()

    def request(self, request: dict, fds=(), wait_s: float = 30.0) -> dict:
        """Send `request` (with descriptors `fds`) and return the host's answer, starting a host
        first if this process has none (neither its own nor its parent's)."""
        if self.control is None:
            self._start()
        try:
            return self._ask(request, fds, wait_s)
        except PluginFailure:
            if self.owner == os.getpid():
                self.stop()
                raise
            self.pid = self.control = None     # the parent's host is gone: this process starts its own
            self._start()
            return self._ask(request, fds, wait_s)

    def stop(self) -> None:
        """End the host (its owner only; a process that shares it just lets go)."""
        if self.control is not None and self.owner == os.getpid():
            self.control.close()
            try:
                os.kill(self.pid, signal.SIGKILL)
                os.waitpid(self.pid, 0)
            except (ProcessLookupError, ChildProcessError):
                pass
        self.pid = self.control = None


_HOST = _Host()


# -- the parent ---------------------------------------------------------------------------------


def _exit_words(status: int | None) -> str:
    if status is None:
        return "exit status unknown"
    if os.WIFSIGNALED(status):
        signum = os.WTERMSIG(status)
        try:
            name = signal.Signals(signum).name
        except ValueError:
            name = str(signum)
        return f"killed by signal {name}"
    return f"exit code {os.WEXITSTATUS(status)}"


class _Late(Exception):
    """The deadline passed before a whole frame arrived."""


def _read_frame(fd: int, deadline: float, max_bytes: int) -> bytes:
    """One message of `multiprocessing.connection`'s framing (a 4-byte big-endian length, -1 and
    an 8-byte one for long messages, then the bytes) from `fd`, whole by `deadline`
    (time.monotonic; inf: none); raises `_Late` when it passes, EOFError at the end of the
    stream, OSError for a length above `max_bytes` (as ``recv_bytes(max_bytes)`` does)."""
    poller = select.poll()
    poller.register(fd, select.POLLIN | select.POLLHUP | select.POLLERR)

    def exactly(n: int) -> bytes:
        parts, got = [], 0
        while got < n:
            left = deadline - time.monotonic()
            if left <= 0 or not poller.poll(None if math.isinf(left) else max(1, math.ceil(left * 1e3))):
                if time.monotonic() >= deadline:
                    raise _Late
                continue
            chunk = os.read(fd, min(n - got, 1 << 20))
            if not chunk:
                raise EOFError
            parts.append(chunk)
            got += len(chunk)
        return b"".join(parts)
    size = struct.unpack("!i", exactly(4))[0]
    if size == -1:
        size = struct.unpack("!Q", exactly(8))[0]
    if size < 0 or size > max_bytes:
        raise OSError("bad message length")
    return exactly(size)


def remove_folder(folder: str) -> None:
    """Remove a plugin's folder whatever it left there. shutil.rmtree recurses once per level:
    a plugin that nested 3,000 folders made it raise RecursionError (which ignore_errors does
    not cover), so the folder, with a memo in it, outlived the run and the verifier crashed
    (audit 21). Then chmod and rm, which walk without recursion and past PATH_MAX, and restore
    the modes a plugin may have taken away; a folder that still stays is said on stderr."""
    try:
        shutil.rmtree(folder)
        return
    except BaseException:  # noqa: BLE001 - RecursionError, a mode taken away, anything: try harder
        pass
    for command in (["chmod", "-R", "u+rwx", "--", folder], ["rm", "-rf", "--", folder]):
        try:
            subprocess.run(command, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL, timeout=120, check=False)
        except (OSError, subprocess.SubprocessError):
            pass
    if os.path.lexists(folder):
        print(f"ocp-verify: could not remove the plugin's folder {folder}", file=sys.stderr)


class IsolatedPlugin:
    """Call a plugin in a child process: ``call(scenario, limit_s, fresh=False) -> (fields, seconds)``.

    `fields` holds the plugin's ``u``, ``x`` (ndarray or None), ``cost``, ``status``, ``nit``; a field
    that was not numeric (or not a string) in the plugin's process arrives as a string (its repr).
    Every failure is a `PluginFailure`; a load failure is remembered, so that a plugin that cannot
    be imported is not imported again by every call of a sweep.
    """

    def __init__(self, spec: str):
        self.spec = spec
        self._reset()

    def _reset(self) -> None:
        self.pid = None          # the child's pid, also its process group id
        self._connection = None
        self._capture = None     # fd of the child's stdout/stderr file
        self._limits = None
        self._status = None      # the child's wait status once reaped
        self._ended = False      # the child has ended (its status may be unknown)
        self._folder = None      # the child's own folder, the only one it may write
        self._owner = os.getpid()
        self.load_error: PluginFailure | None = None
        self._load_error_limits = None   # the limits it failed under: other limits may load it
        self.has_setup = False   # the plugin's function has a callable `setup` (its child said so)
        self.setup_seconds = 0.0  # the untimed setup before the last call (0: none)

    def _mine(self) -> bool:
        if self._owner != os.getpid():  # a forked copy (pool worker): its parent's child is not ours
            for fd in (self._capture, self._connection.fileno() if self._connection else None):
                if fd is not None:
                    try:
                        os.close(fd)
                    except OSError:
                        pass
            self._reset()
        return True

    # -- start, stop ---------------------------------------------------------------------------

    def start(self) -> None:
        """Make sure a child has loaded the plugin; PluginFailure (kind ``load``) when it cannot,
        naming the plugin, the reason and the tail of the child's output."""
        self._mine()
        if self.load_error is not None and self._load_error_limits == current_limits():
            raise self.load_error
        self.load_error = None
        if self.pid is not None and self._limits == current_limits() and self._poll_alive():
            return
        self.stop()
        limits = current_limits()
        try:
            granted_ports(os.environ.get(PORTS_ENV, ""))   # the child confines itself by them
        except ValueError as exc:
            raise PluginFailure(f"plugin {self.spec!r}: {exc}", "load") from None
        _register_cleanup()
        try:
            fd, path = tempfile.mkstemp(prefix="ocp-verify-plugin-", suffix=".out")
            os.unlink(path)  # nameless: gone with its last descriptor
            fcntl.fcntl(fd, fcntl.F_SETFL, fcntl.fcntl(fd, fcntl.F_GETFL) | os.O_APPEND)
            parent_end, child_end = Pipe(duplex=True)
        except OSError as exc:  # no disk space, no descriptors: not the plugin's fault, not a result
            raise PluginFailure(f"plugin {self.spec!r}: cannot start its process: {exc}", "load") from None
        token = secrets.randbits(62)
        protect_process()
        self._folder = tempfile.mkdtemp(prefix="ocp-verify-plugin-")   # the only place it may write
        request = {"op": "start", "spec": self.spec, "token": token, "path": sys.path, "cwd": os.getcwd(),
                   "folder": self._folder,
                   "env": {**os.environ, CALLER_ENV: str(os.getpid())}, "kernels": _ready_kernels(),
                   "limits": [limits.import_time_s, limits.memory_gib, limits.processes]}
        try:
            # the host loads the kernels first (a few seconds at its first start, under load more)
            pid = _HOST.request(request, fds=(child_end.fileno(), fd), wait_s=HOST_START_S)["pid"]
        except PluginFailure as exc:
            for closing in (parent_end, child_end):
                closing.close()
            os.close(fd)
            raise PluginFailure(f"plugin {self.spec!r}: cannot start its process: {exc}", "load") from None
        child_end.close()
        self.pid, self._connection, self._capture, self._limits = pid, parent_end, fd, limits
        self._status, self._ended = None, False
        try:
            message = self._receive(token, limits.import_time_s, during="import")
        except PluginFailure as exc:
            self.stop()
            self.load_error, self._load_error_limits = PluginFailure(f"plugin {self.spec!r}: {exc}", "load"), limits
            raise self.load_error from None
        self.has_setup = message.get("setup") is True
        if message.get("kind") != "loaded":
            reason = plain_text(message["reason"]) if isinstance(message.get("reason"), str) else repr(message)[:200]
            tail = self._tail()
            self.stop()
            self.load_error, self._load_error_limits = PluginFailure(f"plugin {self.spec!r}: {reason}{tail}", "load"), limits
            raise self.load_error
        self._hold(True)   # loaded: nothing of the plugin's runs until it is asked

    def _hold(self, paused: bool) -> None:
        """Stop (SIGSTOP) or continue (SIGCONT) the child's whole process group, which none of its
        processes may leave (the filter denies setsid, setpgid). Between its calls a plugin runs
        nothing, so no process of its can load the machine while the verifier solves or times
        another solver (audit 23: 16 busy processes, paused by the plugin during its own solves,
        slowed the reference's timed solves twofold and hid a 4.8x slower solver in the
        baseline's timing ratio)."""
        if self.pid is None:   # no child (stopped, or never started)
            return
        try:
            os.killpg(self.pid, signal.SIGSTOP if paused else signal.SIGCONT)
        except (ProcessLookupError, PermissionError):   # gone
            pass

    def stop(self) -> None:
        """Kill the child's whole process group and reap the child (a no-op without one)."""
        if self._owner != os.getpid():
            self._mine()
            return
        if self.pid is not None:
            try:
                os.killpg(self.pid, signal.SIGKILL)
            except ProcessLookupError:  # not yet its own group leader, or the group is gone
                try:
                    os.kill(self.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
            self._wait(5.0)
        # forget the child's descriptors first: a removal that fails must not leave this object
        # holding closed descriptor numbers, which every later stop() closed again (audit 21:
        # EBADF, exit 1 with no rows; once a number is reused, another file of the verifier's)
        connection, capture, folder = self._connection, self._capture, self._folder
        load_error = self.load_error, self._load_error_limits
        self._reset()
        self.load_error, self._load_error_limits = load_error
        if connection is not None:
            connection.close()
        if capture is not None:
            os.close(capture)
        if folder is not None:
            remove_folder(folder)

    def _ask(self, wait_s: float) -> None:
        """Ask the host whether the child has ended (waiting up to `wait_s`); record it if so."""
        if self._ended or self.pid is None:
            return
        try:
            status = _HOST.request({"op": "status", "pid": self.pid, "wait_s": wait_s}, wait_s=wait_s + 30.0)["status"]
        except PluginFailure:   # the host is gone, and its children with it (status unknown)
            self._ended = True
            return
        if status is not None:
            self._status, self._ended = status, True

    def _poll_alive(self) -> bool:
        self._ask(0.0)
        return not self._ended

    def _wait(self, timeout: float) -> int | None:
        """The child's wait status, reaped by the host (None if it still runs after `timeout`,
        or if the host ended with it)."""
        self._ask(timeout)
        return self._status

    # -- talking to the child ------------------------------------------------------------------

    def _tail(self) -> str:
        """'; output: "…"' with the end of what the child printed (one line), or ''."""
        if self._capture is None:
            return ""
        size = os.fstat(self._capture).st_size
        start = max(0, size - 4 * OUTPUT_TAIL_CHARS)
        text = os.pread(self._capture, size - start, start).decode("utf-8", "replace")
        text = plain_text(" | ".join(line.strip() for line in text.splitlines() if line.strip()))
        if not text:
            return ""
        if len(text) > OUTPUT_TAIL_CHARS or start > 0:
            text = "…" + text[-OUTPUT_TAIL_CHARS:]
        return f"; its output ends: {text}"

    def _receive(self, expected_id: int, wait_s: float, during: str) -> dict:
        """The child's next message, which must answer `expected_id` within `wait_s` seconds:
        all of it, not only its first byte (a child that sent part of a frame and slept kept the
        verifier in a read with no deadline, audit 16)."""
        t0 = time.perf_counter()
        try:
            data = _read_frame(self._connection.fileno(), time.monotonic() + wait_s, MAX_REPLY_BYTES)
        except _Late:
            tail = self._tail()
            self.stop()
            what = (f"its import exceeded the import time limit of {wait_s:g} s ([limits] import_time_s)"
                    if during == "import" else f"exceeded its time limit of {wait_s:g} s")
            raise PluginFailure(f"{what} and was stopped{tail}", "time_limit") from None
        except (EOFError, OSError) as exc:
            status = self._wait(1.0)
            tail = self._tail()
            self.stop()
            if isinstance(exc, OSError) and status is None:
                raise PluginFailure(f"unreadable reply during {during} ({exc})", "protocol") from None
            raise PluginFailure(f"the plugin process died during {during} ({_exit_words(status)}) "
                                f"after {time.perf_counter() - t0:.3g} s{tail}", "died") from None
        try:
            message = json.loads(data)
        except (UnicodeDecodeError, ValueError, RecursionError):  # RecursionError: absurdly nested JSON
            message = None
        if not isinstance(message, dict) or message.get("id") != expected_id:
            got = message.get("id") if isinstance(message, dict) else "no id"
            self.stop()  # the stream is out of step: nothing more from this child is believed
            raise PluginFailure(f"a reply with id {got!r} arrived for request {expected_id} during {during}; "
                                "a mismatched reply is not a result", "protocol")
        return message

    def _exchange(self, scenario, what: str, limit_s: float, during: str) -> tuple[dict, float]:
        """Send one request and read its reply (PluginFailure: died, late, raised, malformed):
        (the reply, its wall seconds here from sending to the whole reply). Each exchange's
        output tail is its own."""
        if self._capture is not None:
            os.ftruncate(self._capture, 0)
        request_id = secrets.randbits(62)
        self._hold(False)
        try:
            t0 = time.perf_counter()
            try:
                self._connection.send((request_id, scenario, what))
            except (BrokenPipeError, OSError):
                status = self._wait(1.0)
                self.stop()
                raise PluginFailure(f"the plugin process died before {'the call' if what == 'solve' else during} "
                                    f"({_exit_words(status)})",
                                    "died") from None
            reply = self._receive(request_id, limit_s, during=during)
            seconds = time.perf_counter() - t0
        finally:   # whatever ended the exchange (a reply, an unpicklable request, Ctrl-C)
            self._hold(True)
        where = "" if what == "solve" else f" during {during}"
        if reply.get("kind") == "raised":
            raise PluginFailure(f"the plugin raised {plain_text(str(reply.get('reason'))[:500])}{where}{self._tail()}",
                                "raised")
        if reply.get("kind") != "ok" or not isinstance(reply.get("fields"), dict):
            self.stop()
            raise PluginFailure(f"a malformed reply of kind {reply.get('kind')!r}{where}", "protocol")
        return reply, seconds

    def call(self, scenario, limit_s: float = math.inf, fresh: bool = False, setup_on=None) -> tuple[dict, float]:
        """Solve `scenario` in the child within `limit_s` seconds of wall time.

        Parameters
        ----------
        fresh : bool
            Run this call in a newly started child (which then serves the following calls), so
            that nothing the plugin kept from earlier calls (a memo of answers) survives.
        setup_on : Scenario, optional
            With `fresh`, when the plugin's function has a callable attribute ``setup``: first
            ``setup(setup_on)`` in the new child, untimed, within `limit_s` (its seconds in
            `setup_seconds`). A solver that builds per problem structure prepares there; the
            caller gives another problem of the same structure (a perturbed copy), so that the
            setup cannot hold the answer of `scenario` (audit 20: the per-structure build of
            IPOPT as a plugin was timed in its first solve, a false FAIL of `timing`).

        Returns
        -------
        fields : dict
            ``u``, ``x`` (ndarray or None), ``cost`` (float or None), ``status`` (str or None),
            ``nit`` (int); a field that was not what it should be is a string.
        seconds : float
            The call's wall time measured here, in the verifier, from sending the request to
            receiving the reply: the plugin runs in the child's process and could alter any clock
            read there. It includes the round trip to the child (pickling, the pipe, JSON: for a
            plugin that returns at once 0.34-0.50 ms median on the 2-core machine, 0.7 ms in a
            sweep's timing rows, audit 23).
        """
        self._mine()
        if fresh:
            self.stop()
        self.start()
        self.setup_seconds = 0.0
        if fresh and setup_on is not None and self.has_setup:
            self.setup_seconds = self._exchange(setup_on, "setup", limit_s, "its setup")[1]
        reply, seconds = self._exchange(scenario, "solve", limit_s, "the solve")
        return _fields(reply["fields"]), seconds


def _fields(raw: dict) -> dict:
    """The reply's fields as the types `IsolatedPlugin.call` promises (parsed JSON in, never code)."""
    out = {}
    for name in ("u", "x"):
        value = raw.get(name)
        if value is None:
            out[name] = None
        elif isinstance(value, (list, int, float)):
            try:
                out[name] = np.asarray(value, dtype=float)
            except (TypeError, ValueError, OverflowError):   # OverflowError: an integer beyond float64
                out[name] = "not a numeric array"
        else:
            out[name] = plain_text(str(value)[:200])
    cost = raw.get("cost")
    try:
        out["cost"] = float(cost) if isinstance(cost, (int, float)) and not isinstance(cost, bool) else (
            None if cost is None else plain_text(str(cost)[:200]))
    except OverflowError:
        out["cost"] = "an integer beyond float64"
    status = raw.get("status")
    out["status"] = None if status is None else plain_text(str(status)[:200])   # a status is a word: longer is not one
    nit = raw.get("nit")
    out["nit"] = nit if nit is None or isinstance(nit, int) and not isinstance(nit, bool) else plain_text(str(nit)[:200])
    return out


_PLUGINS: dict[str, IsolatedPlugin] = {}
_CLEANUP_PID = None


def isolated(spec: str) -> IsolatedPlugin:
    """The (per-process) isolated runner of plugin `spec`."""
    if spec not in _PLUGINS:
        _PLUGINS[spec] = IsolatedPlugin(spec)
    return _PLUGINS[spec]


def stop_all() -> None:
    """Stop every plugin child this process started (their process groups with them)."""
    for plugin in list(_PLUGINS.values()):
        plugin.stop()


def _register_cleanup() -> None:
    """Stop the children when this process ends: atexit for a normal exit, a multiprocessing
    finalizer for a pool worker (which leaves by os._exit); PR_SET_PDEATHSIG for the rest."""
    global _CLEANUP_PID
    if _CLEANUP_PID != os.getpid():
        _CLEANUP_PID = os.getpid()
        atexit.register(stop_all)
        atexit.register(_HOST.stop)
        mp_util.Finalize(None, stop_all, exitpriority=10)
        mp_util.Finalize(None, _HOST.stop, exitpriority=9)
