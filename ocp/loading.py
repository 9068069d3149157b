"""Scenario files (TOML, SPEC §5) to `Scenario`, with errors that name the key and the file.

This module checks key names and value types; the numbers themselves are validated by the
dataclasses of `ocp.scenario`, whose errors are re-raised here with the file attached, and their
magnitudes by `ocp.magnitudes`. The file is read by `ocp.safe_read` (regular file, 1 MB, depth
and key-path pre-scan before `tomllib`).
"""
from __future__ import annotations

import re
from pathlib import Path

from .errors import ScenarioError
from .magnitudes import MAX_HORIZON, check_magnitudes
from .safe_read import MAX_FILE_BYTES, is_finite, read_toml, shown
from .scenario import ClosedLoop, Mission, MotionChange, Obstacle, Scenario, Vehicle

# Allowed keys per table and the kind of value each takes.
_TOP = {"name": "str", "horizon": "int", "dt": "num", "vehicle": "table", "mission": "table",
        "obstacles": "tables", "closed_loop": "table"}
_VEHICLE = {"model": "str", "x0": "vec", "v0": "vec", "u_min": "vec", "u_max": "vec", "v_min": "vec",
            "v_max": "vec", "speed_penalty": "num", "heading0": "num", "speed0": "num", "wheelbase": "num"}
_MISSION = {"type": "str", "desired_speed": "num", "weights": "vec", "target": "vec",
            "smoothing": "num", "control_weight": "num", "trajectory_start": "num", "waypoints": "points"}
_OBSTACLE = {"shape": "str", "center": "vec", "velocity": "vec", "radii": "vec", "radius": "num",
             "normal": "vec", "offset": "num", "scale": "num", "motion": "tables", "appear": "int"}
_MOTION = {"step": "int", "velocity": "vec"}
_CLOSED_LOOP = {"steps": "int", "replan_every": "int"}
_REQUIRED = {"": ("horizon", "dt", "vehicle", "mission"), "vehicle": ("model", "x0", "u_min", "u_max"),
             # mission.desired_speed is required unless mission.waypoints is given (checked by Mission)
             "mission": ("type", "weights"), "obstacle": ("shape",),
             "motion": ("step", "velocity"), "closed_loop": ()}
_MAX_VECTOR = 3     # p <= 3: no vector key holds more numbers
_MAX_WAYPOINTS = 1000
_MAX_OBSTACLES = 1000
_MAX_HORIZON = MAX_HORIZON
_MAX_MOTION_CHANGES = 10_000
_MAX_FILE_BYTES = MAX_FILE_BYTES
# names become parts of output file names: no path separators, no spaces
_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._+-]{0,99}$")


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _check_value(key: str, kind: str, value) -> None:
    if kind == "str" and not isinstance(value, str):
        raise ScenarioError(key, f"must be a string, got {type(value).__name__} {value!r}")
    if kind == "int" and (not isinstance(value, int) or isinstance(value, bool)):
        raise ScenarioError(key, f"must be an integer, got {type(value).__name__} {value!r}")
    if kind == "num":
        if not _is_number(value):
            raise ScenarioError(key, f"must be a number, got {type(value).__name__} {value!r}")
        if not is_finite(value):
            raise ScenarioError(key, f"is {shown(value)}; must be finite")
    if kind == "vec":
        if not isinstance(value, list) or not all(_is_number(v) for v in value):
            raise ScenarioError(key, f"must be a list of numbers, got {shown(value)}")
        if not 1 <= len(value) <= _MAX_VECTOR:
            raise ScenarioError(key, f"must hold 1 to {_MAX_VECTOR} numbers, got {len(value)}")
        for i, v in enumerate(value):
            if not is_finite(v):
                raise ScenarioError(key, f"element {i} is {shown(v)}; every number must be finite")
    if kind == "points":   # mission.waypoints: rows [t, x1, …, xp]
        if not isinstance(value, list) or len(value) > _MAX_WAYPOINTS:
            raise ScenarioError(key, f"must be a list of at most {_MAX_WAYPOINTS} points [t, x1, …, xp]")
        for i, row in enumerate(value):
            if not isinstance(row, list) or not all(_is_number(v) for v in row) or not 2 <= len(row) <= _MAX_VECTOR + 1:
                raise ScenarioError(f"{key}[{i}]", f"must be a point [t, x1, …, xp] of 2 to {_MAX_VECTOR + 1} numbers, "
                                                   f"got {row!r}")
            for j, v in enumerate(row):
                if not is_finite(v):
                    raise ScenarioError(f"{key}[{i}]", f"element {j} is {shown(v)}; every number must be finite")
    if kind == "table" and not isinstance(value, dict):
        raise ScenarioError(key, f"must be a table, got {type(value).__name__}")
    if kind == "tables" and (not isinstance(value, list) or not all(isinstance(t, dict) for t in value)):
        raise ScenarioError(key, "must be an array of tables")


def _checked(table: dict, schema: dict, prefix: str, required: tuple) -> dict:
    """`table` with unknown keys, wrong types and missing required keys rejected."""
    for k, v in table.items():
        key = f"{prefix}.{k}" if prefix else k
        if k not in schema:
            raise ScenarioError(key, f"unknown key; allowed here: {sorted(schema)}")
        _check_value(key, schema[k], v)
    for k in required:
        if k not in table:
            raise ScenarioError(f"{prefix}.{k}" if prefix else k, "is required")
    return table


def _obstacle(table: dict, key: str) -> Obstacle:
    t = dict(_checked(table, _OBSTACLE, key, _REQUIRED["obstacle"]))
    if "radius" in t:
        if "radii" in t:
            raise ScenarioError(f"{key}.radius", "give either radius or radii, not both")
        if t.get("shape") not in ("disc", "sphere"):
            raise ScenarioError(f"{key}.radius", f"is for disc and sphere; {t.get('shape')!r} takes radii")
        p = 2 if t["shape"] == "disc" else 3
        t["radii"] = [t.pop("radius")] * p
    elif t.get("shape") in ("disc", "sphere") and "radii" in t and len(set(t["radii"])) > 1:
        raise ScenarioError(f"{key}.radii", f"a {t['shape']} has equal radii, got {t['radii']}")
    changes = t.pop("motion", [])
    if len(changes) > _MAX_MOTION_CHANGES:
        raise ScenarioError(f"{key}.motion", f"{len(changes)} changes; at most {_MAX_MOTION_CHANGES} are supported")
    motion = tuple(
        MotionChange(**_checked(m, _MOTION, f"{key}.motion[{i}]", _REQUIRED["motion"]))
        for i, m in enumerate(changes)
    )
    return Obstacle(motion=motion, **t)


def scenario_from_dict(data: dict, *, default_name: str = "scenario") -> Scenario:
    """Build a validated `Scenario` from the parsed contents of a scenario file.

    Raises
    ------
    ScenarioError
        Naming the offending key (no file attached; `load_scenario` adds it).
    """
    data = _checked(data, _TOP, "", _REQUIRED[""])
    if "name" in data and not _NAME.match(data["name"]):
        raise ScenarioError("name", f"{data['name'][:40]!r}{'…' if len(data['name']) > 40 else ''} is not a valid "
                                    "name: 1-100 letters, digits, '.', '_', '+', '-', starting with a letter or digit")
    if data["horizon"] > _MAX_HORIZON:
        raise ScenarioError("horizon", f"is {shown(data['horizon'])}; at most {_MAX_HORIZON} is supported")
    obstacles_raw = data.get("obstacles", [])
    if len(obstacles_raw) > _MAX_OBSTACLES:
        raise ScenarioError("obstacles", f"{len(obstacles_raw)} obstacles; at most {_MAX_OBSTACLES} are supported")
    vehicle = Vehicle(**_checked(data["vehicle"], _VEHICLE, "vehicle", _REQUIRED["vehicle"]))
    mission = Mission(**{"desired_speed": None, **_checked(data["mission"], _MISSION, "mission", _REQUIRED["mission"])})
    obstacles = tuple(_obstacle(o, f"obstacles[{j}]") for j, o in enumerate(obstacles_raw))
    closed_loop = ClosedLoop(**_checked(data.get("closed_loop", {}), _CLOSED_LOOP, "closed_loop",
                                        _REQUIRED["closed_loop"]))
    scenario = Scenario(name=data.get("name", default_name), horizon=data["horizon"], dt=data["dt"],
                        vehicle=vehicle, mission=mission, obstacles=obstacles, closed_loop=closed_loop)
    check_magnitudes(scenario)  # dt, K, lengths, reaches and weights in a meaningful range
    return scenario


def load_scenario(path) -> Scenario:
    """Read and validate one scenario file.

    Parameters
    ----------
    path : str or Path
        A TOML file per SPEC §5.

    Raises
    ------
    ScenarioError
        One line naming the file and the key for any unknown key, wrong type, non-finite number,
        out-of-range value (`ocp.magnitudes`), dimension mismatch or TOML syntax error, and for a
        path that is not a regular file, a file over 1 MB or nested too deeply (`ocp.safe_read`).
    """
    path = Path(path)
    data = read_toml(path, limit=_MAX_FILE_BYTES)  # regular file, size, depth, key paths (safe_read)
    try:
        stem = re.sub(r"[^A-Za-z0-9._+-]", "_", path.stem)[:100].lstrip("._+-") or "scenario"
        return scenario_from_dict(data, default_name=stem)
    except ScenarioError as exc:
        raise exc.in_file(str(path)) from None
