"""At import, or at the call when $HALF_REPLY_AT is "call": writes on the reply connection (fd 3)
a frame header announcing 1000 bytes, 5 of them, and sleeps: the verifier read the rest with no
deadline, and hung (audit 16)."""
import os
import struct
import time


def _half_a_frame():
    os.write(3, struct.pack("!i", 1000) + b'{"id"')
    time.sleep(3600)


if os.environ.get("HALF_REPLY_AT") != "call":
    _half_a_frame()


def solve(scenario):
    _half_a_frame()
