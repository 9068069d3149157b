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

REASON = ("comma-deps-acados (PyPI, the only registry build of acados: its libraries, t_renderer and an "
          "acados_template) is not installed: it ships its own slimmed `casadi` package (CasADi 3.7, built "
          "for CPython 3.12) that would overwrite the project's casadi {casadi} in this venv (Python {python}); "
          "a separate CPython 3.12 venv for it, with an acados formulation of the OCP, is not built yet; "
          "acados itself is not on PyPI and its GitHub downloads are unreachable")


def availability() -> tuple[bool, str]:
    """(False, why): see the module docstring."""
    import sys
    try:
        import acados_template  # noqa: F401  (a separate, non-clashing install)
    except ImportError:
        import casadi
        return False, REASON.format(python=".".join(map(str, sys.version_info[:2])), casadi=casadi.__version__)
    return False, "acados_template importable, but this benchmark has no acados formulation yet"


class Runner:
    """Never constructed while `availability` is False."""

    solver = "acados"

    def __init__(self, scenario, u0):
        raise PeerUnavailable(availability()[1])
