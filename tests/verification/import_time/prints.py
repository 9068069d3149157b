"""Prints to stdout and stderr at import and in every call, and otherwise solves correctly."""
import sys
from types import SimpleNamespace

from paper_solver import solve as paper_solve

print("prints: hello from the import")
print('{"not": "the verifier\'s output"}')
print("prints: import noise on stderr", file=sys.stderr)


def solve(scenario):
    print("prints: solving", scenario.name)
    sys.stdout.flush()
    r = paper_solve(scenario)
    return SimpleNamespace(u=r.u, status=r.status, cost=r.cost, x=r.x)
