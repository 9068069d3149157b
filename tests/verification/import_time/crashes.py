"""Kills its own process at import (SIGSEGV), as a crashing extension module would."""
import os
import signal

os.kill(os.getpid(), signal.SIGSEGV)


def solve(scenario):  # never reached
    raise AssertionError
