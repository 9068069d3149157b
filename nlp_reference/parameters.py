"""The numbers of a scenario as one flat parameter vector, laid out per problem structure.

Every CasADi function of this package is built once per `Scenario.structure` (model, mission,
K, p, obstacle shape kinds) with all numbers of the OCP as symbolic parameters: x(0), T, the
mission weights, v_d, x_f, ε, a_u and each obstacle's centre, velocity, radii (ellipsoids) or
normal, offset, scale (walls). `ParameterLayout` names the slices of that vector;
`parameter_values` fills it from a scenario, so a family of scenarios of one structure re-solves
without rebuilding anything.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ocp import Scenario
from ocp.models import MODELS, VehicleModel


def vehicle_model(model: str) -> VehicleModel:
    """The registered model `model` (ValueError naming the known ones)."""
    try:
        return MODELS[model]
    except KeyError:
        raise ValueError(f"nlp_reference has no dynamics for vehicle model {model!r}; "
                         f"known: {sorted(MODELS)}") from None


def state_dim(model: str, p: int) -> int:
    """n for `model` in space dimension `p` (SPEC §1.1, §1.1b)."""
    return vehicle_model(model).state_dim(p)


def control_dim(model: str, p: int) -> int:
    """m for `model` in space dimension `p`."""
    return vehicle_model(model).control_dim(p)


def mission_parts(mission) -> tuple[str, int]:
    """(mission type, number of waypoints) of the mission entry of a `Scenario.structure`: a
    type name, or ``("follow_trajectory", n)`` for Mission 2 along a polyline of n waypoints
    (0 waypoints: no polyline)."""
    return (mission, 0) if isinstance(mission, str) else (mission[0], int(mission[1]))


def model_params(par: dict):
    """The model parameters of the named parameter pieces (empty when the model has none)."""
    return par.get("model_params")


@dataclass(frozen=True)
class ParameterLayout:
    """Names and sizes of the parameter vector of one problem structure.

    Attributes
    ----------
    structure : tuple
        `Scenario.structure`: ``(model, mission type, K, p, obstacle shape kinds)``.
    entries : tuple of (str, int)
        ``(name, size)`` in vector order; names are ``x0``, ``dt``, ``weights``,
        ``desired_speed``, ``target``, ``smoothing``, ``trajectory_start`` (axis-1 Mission 2)
        or ``waypoint_times``, ``waypoints`` (n, n·p: a Mission 2 polyline), ``control_weight``,
        ``speed_lower``, ``speed_upper``, ``speed_penalty`` and
        ``obstacles[j].center`` … as applicable.
    """

    structure: tuple
    entries: tuple[tuple[str, int], ...]

    @property
    def size(self) -> int:
        """Length of the parameter vector."""
        return sum(size for _, size in self.entries)

    def slices(self) -> dict[str, slice]:
        """Each entry's slice of the parameter vector."""
        out, start = {}, 0
        for name, size in self.entries:
            out[name] = slice(start, start + size)
            start += size
        return out

    def unpack(self, vector) -> dict:
        """Split `vector` (CasADi symbol or ndarray, length `size`) into named pieces."""
        return {name: vector[sl] for name, sl in self.slices().items()}


def parameter_layout(structure: tuple) -> ParameterLayout:
    """The layout of the parameter vector for `structure` (see `ParameterLayout`)."""
    model, mission, _K, p, shapes = structure
    mission, n_waypoints = mission_parts(mission)
    spec = vehicle_model(model)
    n_params = len(spec.param_names)
    n = spec.state_dim(p)
    entries = [("x0", n), ("dt", 1)]
    entries.append(("weights", {"move_along_axis": p, "follow_trajectory": 2, "reach_point": 1}[mission]))
    entries.append(("desired_speed", 1))
    if mission == "reach_point":
        entries += [("target", p), ("smoothing", 1)]
    if mission == "follow_trajectory" and n_waypoints:
        entries += [("waypoint_times", n_waypoints), ("waypoints", n_waypoints * p)]
    elif mission == "follow_trajectory":
        entries.append(("trajectory_start", 1))
    if spec.effort_controls(p):
        entries.append(("control_weight", 1))
    n_speed = len(spec.speed_states(p))
    if n_speed:
        entries += [("speed_lower", n_speed), ("speed_upper", n_speed), ("speed_penalty", 1)]
    if n_params:
        entries.append(("model_params", n_params))
    for j, kind in enumerate(shapes):
        key = f"obstacles[{j}]"
        if kind == "wall":
            entries += [(f"{key}.normal", p), (f"{key}.offset", 1), (f"{key}.scale", 1)]
        else:
            entries += [(f"{key}.center", p), (f"{key}.velocity", p), (f"{key}.radii", p)]
    return ParameterLayout(structure=structure, entries=tuple(entries))


NO_SPEED_LIMIT = 1e30


def parameter_values(scenario: Scenario) -> np.ndarray:
    """The parameter vector of `scenario`, shape (layout.size,), in `parameter_layout` order."""
    m = scenario.mission
    p = scenario.p
    # a polyline Mission 2 has no v_d (its times fix x_d): the unused entry holds 0
    values = {"x0": scenario.initial_state, "dt": scenario.dt,
              "desired_speed": 0.0 if m.desired_speed is None else m.desired_speed}
    # Mission 1 (10) has one weight per axis; Missions 2 (12) and 3 (14) use theirs as given.
    values["weights"] = m.axis_weights(p) if m.type == "move_along_axis" else m.weights
    if m.type == "reach_point":
        values["target"] = m.target
        values["smoothing"] = m.smoothing
    if m.waypoints is not None:
        times, points = m.polyline()
        values["waypoint_times"], values["waypoints"] = times, points   # points row by row
    elif m.type == "follow_trajectory":
        values["trajectory_start"] = m.trajectory_start
    values["control_weight"] = m.control_weight
    # SPEC §1.1 speed limits; a missing one is a far limit the penalty never reaches (finite, so
    # no inf ever meets AD), and without limits the weight is 0
    lower, upper = scenario.vehicle.speed_limits()
    values["speed_lower"] = np.maximum(lower, -NO_SPEED_LIMIT)
    values["speed_upper"] = np.minimum(upper, NO_SPEED_LIMIT)
    values["speed_penalty"] = scenario.vehicle.speed_penalty if scenario.vehicle.speed_limited else 0.0
    values["model_params"] = scenario.model.params(scenario.vehicle)
    for j, o in enumerate(scenario.obstacles):
        key = f"obstacles[{j}]"
        if o.is_wall:
            values.update({f"{key}.normal": o.normal, f"{key}.offset": o.offset, f"{key}.scale": o.scale})
        else:
            values.update({f"{key}.center": o.center, f"{key}.velocity": o.velocity, f"{key}.radii": o.radii})
    layout = parameter_layout(scenario.structure)
    out = np.empty(layout.size)
    for name, sl in layout.slices().items():
        out[sl] = np.asarray(values[name], dtype=float).reshape(-1)
    return out
