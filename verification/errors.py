"""Exceptions the CLI maps to exit codes, in a module of their own so that importing the CLI
does not import what raises them (the store and pandas)."""


class StoreTampered(Exception):
    """A part this process wrote was changed on disk before it was read back: by another
    process of the same user, such as a plugin that escaped its process group. The run's
    rows cannot be trusted; the verdict is a failure (exit 1)."""
