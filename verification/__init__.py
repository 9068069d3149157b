"""Verification of the paper solver against the reference: checks, suites, reports, the CLI."""
