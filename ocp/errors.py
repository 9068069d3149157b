"""Domain exceptions of the project: bad scenario input is a `ScenarioError`.

Non-convergence of a solver is never an exception; it is a result with a status (see
`ocp.results`). Exceptions are for bad input and for a broken backend only.
"""
from __future__ import annotations


class ScenarioError(ValueError):
    """A scenario is invalid. Names the key (dotted path), the file when known, and the reason.

    Parameters
    ----------
    key : str
        Dotted path of the offending key, e.g. ``"vehicle.u_min"`` or ``"obstacles[1].radii"``.
    message : str
        What is wrong and what was expected, with the bad value.
    file : str or None
        The scenario file, when the scenario came from one.
    """

    def __init__(self, key: str, message: str, file: str | None = None):
        self.key = key
        self.message = message
        self.file = file
        super().__init__(self._text())

    def _text(self) -> str:
        where = f"{self.file}: " if self.file else ""
        return f"{where}key '{self.key}': {self.message}"

    def in_file(self, file: str) -> "ScenarioError":
        """The same error, attributed to `file`."""
        return ScenarioError(self.key, self.message, file)
