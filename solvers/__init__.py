"""The solver registry shared by `verification` and `closed_loop`: every solver by name, with
what it can do (`SolverEntry`), and ``MODULE:ATTR`` plugins run in their own process.

`registry` (the entries, `get_solver`), `plugins` (a plugin's name, loading and result),
`isolation` (the plugin's process and its limits).
"""
from .isolation import load_plugin
from .plugins import SolverSpecError, parse_plugin_spec, plugin_result
from .registry import BUILTIN, PLUGIN, REFERENCES, REGISTRY, SolverEntry, capabilities, get_solver

__all__ = ["BUILTIN", "PLUGIN", "REFERENCES", "REGISTRY", "SolverEntry", "SolverSpecError", "capabilities",
           "get_solver", "load_plugin", "parse_plugin_spec", "plugin_result"]
