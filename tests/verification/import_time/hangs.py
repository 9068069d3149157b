"""Never finishes its import."""
import time

print("hangs: importing forever")
time.sleep(3600)


def solve(scenario):  # never reached
    raise AssertionError
