"""A plugin whose import needs memory: 64 MiB (a model's tables, say)."""
import numpy as np

TABLE = np.ones(8 << 20)


def solve(scenario):
    raise AssertionError("never reached in the tests")
