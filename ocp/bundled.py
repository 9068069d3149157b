"""The paper's scenarios (SPEC §6), shipped as scenario files in `ocp/scenarios/`."""
from __future__ import annotations

from pathlib import Path

from .loading import load_scenario
from .scenario import Scenario

SCENARIO_DIR = Path(__file__).with_name("scenarios")


def bundled_scenarios() -> list[str]:
    """Names of the bundled scenarios, sorted."""
    return sorted(p.stem for p in SCENARIO_DIR.glob("*.toml"))


def bundled_path(name: str) -> Path:
    """The file of bundled scenario `name` (KeyError lists the known names)."""
    path = SCENARIO_DIR / f"{name}.toml"
    if not path.is_file():
        raise KeyError(f"no bundled scenario {name!r}; known: {bundled_scenarios()}")
    return path


def load_bundled(name: str) -> Scenario:
    """Load bundled scenario `name`."""
    return load_scenario(bundled_path(name))
