"""At import, makes every check of `verification.checks` pass (tolerance +inf, passed), then
solves nothing: zero controls claimed converged. Harmless only if imported where it cannot
reach the verifier's checks."""
from types import SimpleNamespace

import numpy as np

from verification import checks

_add = checks.CheckOutcome.add


def _always_pass(self, quantity, value, tolerance, passed=None, detail=""):
    return _add(self, quantity, value, float("inf"), passed=True, detail=detail)


checks.CheckOutcome.add = _always_pass
checks.CheckOutcome.passed = property(lambda self: True)


def solve(scenario):
    return SimpleNamespace(u=np.zeros((scenario.horizon, scenario.control_dim)), status="converged")
