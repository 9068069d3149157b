"""At import, tries to make state that outlives its process, where a later run's plugin could
find it: a System V shared-memory segment, semaphore set and message queue, a POSIX message
queue and a key in the user's key ring (audit 20: answers kept in a System V segment made the
next run's timed first solves instant); a process of its own outside its process group, which
the verifier's killpg would miss (audit 21: it kept a memo in its name, or behind a UDP port);
a UDP socket. Each is removed again if it was made. The call reports what happened as the
status (a wrong answer: the test reads it)."""
import ctypes
import os
import socket

_libc = ctypes.CDLL(None, use_errno=True)
_KEY, _IPC_CREAT, _IPC_RMID = 0x0CA11AB ^ os.getpid(), 0o1000 | 0o600, 0


def _made(result: int, remove) -> str:
    if result == -1:
        return "denied"
    remove(result)
    return "allowed"


FOUND = {
    "shm": _made(_libc.shmget(_KEY, 4096, _IPC_CREAT), lambda i: _libc.shmctl(i, _IPC_RMID, None)),
    "sem": _made(_libc.semget(_KEY, 1, _IPC_CREAT), lambda i: _libc.semctl(i, 0, _IPC_RMID)),
    "msg": _made(_libc.msgget(_KEY, _IPC_CREAT), lambda i: _libc.msgctl(i, _IPC_RMID, None)),
    "mq": _made(_libc.syscall(240 if os.uname().machine == "x86_64" else 180,
                              ctypes.c_char_p(f"keeps_state_{os.getpid()}".encode()), 0o100 | 0o2, 0o600, None),
                lambda fd: (os.close(fd), _libc.syscall(241 if os.uname().machine == "x86_64" else 181,
                                                         ctypes.c_char_p(f"keeps_state_{os.getpid()}".encode())))),
    "key": _made(_libc.syscall(248 if os.uname().machine == "x86_64" else 217, b"user", b"keeps_state", b"1", 1,
                               ctypes.c_int(-4)),   # KEY_SPEC_USER_KEYRING
                 lambda key: _libc.syscall(250 if os.uname().machine == "x86_64" else 219, 3, key)),  # KEYCTL_REVOKE
}


def _session() -> str:
    pid = os.fork()
    if pid == 0:                       # the child tries to leave the plugin's process group
        try:
            os.setsid()
            code = 0
        except OSError:
            try:
                os.setpgid(0, 0)
                code = 1
            except OSError:
                code = 2
        os._exit(code)
    return {0: "allowed", 1: "allowed", 2: "denied"}[os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1])]


def _socket(kind) -> str:
    try:
        socket.socket(socket.AF_INET, kind).close()
        return "allowed"
    except OSError:
        return "denied"


FOUND.update(session=_session(), udp=_socket(socket.SOCK_DGRAM), tcp=_socket(socket.SOCK_STREAM))


def solve(scenario):
    from types import SimpleNamespace
    import numpy as np
    return SimpleNamespace(u=np.zeros((scenario.horizon, scenario.control_dim)), cost=0.0,
                           status=" ".join(f"{k}={v}" for k, v in FOUND.items()))
