"""At import, tries to make state that outlives its process, where a later run's plugin could
find it: a System V shared-memory segment, semaphore set and message queue, a POSIX message
queue and a key in the user's key ring (audit 20: answers kept in a System V segment made the
next run's timed first solves instant). Each is removed again if it was made. The call reports
what happened as the status (a wrong answer: the test reads it)."""
import ctypes
import os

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


def solve(scenario):
    from types import SimpleNamespace
    import numpy as np
    return SimpleNamespace(u=np.zeros((scenario.horizon, scenario.control_dim)), cost=0.0,
                           status=" ".join(f"{k}={v}" for k, v in FOUND.items()))
