"""acados, where a registry build of it installs; otherwise absent with the reason.

The one registry build is ``comma-deps-acados`` (PyPI): the acados C libraries, ``t_renderer``
and an old ``acados_template``, with a slimmed CasADi vendored as the top-level package
``casadi`` (built for CPython 3.12). Installed beside the project it would replace the
project's CasADi, so it is not part of the ``bench`` extra; this peer looks for an
``acados_template`` importable without touching the project's CasADi and reports it absent
otherwise.
"""
from __future__ import annotations

from . import PeerUnavailable

REASON = ("acados: no registry build installs beside the project: the only one, comma-deps-acados "
          "(PyPI), vendors a slimmed casadi built for CPython 3.12 as the package `casadi`, which "
          "would replace the project's casadi in this venv (Python {python}); acados itself is not on "
          "PyPI (`acados_template` is not published) and its GitHub downloads are unreachable")


def availability() -> tuple[bool, str]:
    """(False, why): see the module docstring."""
    import sys
    try:
        import acados_template  # noqa: F401  (a separate, non-clashing install)
    except ImportError:
        return False, REASON.format(python=".".join(map(str, sys.version_info[:2])))
    return False, "acados_template importable, but this benchmark has no acados formulation yet"


class Runner:
    """Never constructed while `availability` is False."""

    solver = "acados"

    def __init__(self, scenario, u0):
        raise PeerUnavailable(availability()[1])
