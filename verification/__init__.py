"""Verification of the paper solver against the reference: checks, suites, reports, the CLI.

``run_suite`` (SPEC §8) is the Python entry of a run; it is imported lazily, so that a worker
that only evaluates tasks does not load the CLI."""


def run_suite(*args, **kwargs):
    """See `verification.api.run_suite`."""
    from .api import run_suite as run
    return run(*args, **kwargs)


__all__ = ["run_suite"]
