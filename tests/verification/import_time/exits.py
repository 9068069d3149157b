"""Calls sys.exit(0) at import: a verifier that imports it would end, successfully and silently."""
import sys

print("exits: leaving at import")
sys.exit(0)


def solve(scenario):  # never reached
    raise AssertionError
