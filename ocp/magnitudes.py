"""Magnitude bounds of a scenario file: the numbers must stay where float64 arithmetic means something.

The dataclasses of `ocp.scenario` check signs, dimensions and finiteness; a file could still ask
for ``dt = 1e300`` (every state becomes inf·0 and the solver "converges" with cost 0) or for an
obstacle of radius 1e-300 (its penalty overflows). `check_magnitudes` bounds every number of a
scenario file (`ocp.loading` calls it; programmatic scenarios, such as the rolling horizon's
re-planned copies and the closed-loop metrics, are not limited by it). The rule (issue 16):

- horizon ``1 <= K <= MAX_HORIZON`` (10 000) and sample time ``MIN_DT <= dt <= MAX_DT``
  (1e-6 … 1e4 s);
- every **length** within ``LENGTH`` (1e6) in absolute value: positions (``vehicle.x0``,
  ``mission.target``, ``mission.trajectory_start``, ``obstacles[j].center``, wall ``offset``) and
  sizes (``radii``, wall ``scale``, ``wheelbase``), the sizes also at least ``MIN_SIZE`` (1e-6);
- every **reach** within ``LENGTH``: how far a speed carries over the horizon, ``dt·K·|s|`` for
  each speed-like bound s (``u_min``, ``u_max``, ``mission.desired_speed``, obstacle
  ``velocity`` and ``motion`` velocities, ``v0``, ``speed0``, ``v_min``, ``v_max``), and for the
  models whose speed is a state (the control is an acceleration) also ``(dt·K)²·|u|/2``;
- ``mission.smoothing`` (ε of (13), a length; by default desired_speed·dt) a size as above;
- every **weight** (``mission.weights``, ``mission.control_weight``, ``vehicle.speed_penalty``)
  and ``vehicle.heading0`` within ``WEIGHT`` (1e6) in absolute value;

A start deep inside a wall (its penalty ``exp(−γ)`` overflows) is not refused: it is a legal,
if hopeless, OCP, and the ``hard`` family keeps two such cases on purpose.

Every bundled scenario and every family of `verification.families` is far inside these bounds
(largest reach about 340, largest |position| 1e4, in the `hard` family;
`tests/ocp/test_hostile_input.py` checks them all).
"""
from __future__ import annotations

import math

from .errors import ScenarioError

MAX_HORIZON = 10_000
MIN_DT, MAX_DT = 1e-6, 1e4
LENGTH = 1e6
MIN_SIZE = 1e-6
WEIGHT = 1e6


def _largest(values) -> float:
    return max((abs(float(v)) for v in values), default=0.0)


def _within(key: str, values, limit: float, what: str) -> None:
    for i, v in enumerate(values if isinstance(values, (tuple, list)) else (values,)):
        if v is not None and abs(float(v)) > limit:
            where = f"element {i} = {v}" if isinstance(values, (tuple, list)) else f"is {v}"
            raise ScenarioError(key, f"{where}; {what} must be within ±{limit:g} (ocp.magnitudes)")


def _reach(key: str, horizon_time: float, values, what: str = "a speed") -> None:
    speed = _largest(values)
    if horizon_time * speed > LENGTH:
        raise ScenarioError(key, f"reach dt·K·|{what}| = {horizon_time:g}·{speed:g} = {horizon_time * speed:g} "
                                 f"exceeds {LENGTH:g}; shorten dt·K or bound the speed (ocp.magnitudes)")


def _size(key: str, values) -> None:
    for i, v in enumerate(values if isinstance(values, (tuple, list)) else (values,)):
        if not MIN_SIZE <= abs(float(v)) <= LENGTH:
            raise ScenarioError(key, f"{'element %d = ' % i if isinstance(values, (tuple, list)) else 'is '}{v}; "
                                     f"a size must be within [{MIN_SIZE:g}, {LENGTH:g}] (ocp.magnitudes)")


def check_magnitudes(scenario) -> None:
    """Raise `ScenarioError` naming the key when a number of `scenario` is outside the bounds of
    the module docstring."""
    K, dt = scenario.horizon, scenario.dt
    if K > MAX_HORIZON:
        raise ScenarioError("horizon", f"is {K}; at most {MAX_HORIZON} is supported (ocp.magnitudes)")
    if not MIN_DT <= dt <= MAX_DT:
        raise ScenarioError("dt", f"is {dt}; the sample time must be within [{MIN_DT:g}, {MAX_DT:g}] s (ocp.magnitudes)")
    T = dt * K
    v, m = scenario.vehicle, scenario.mission
    _within("vehicle.x0", v.x0, LENGTH, "a position")
    _within("vehicle.heading0", v.heading0, WEIGHT, "an angle")
    for name in ("u_min", "u_max"):
        _reach(f"vehicle.{name}", T, getattr(v, name), "u")
    accelerated = bool(scenario.model.speed_states(scenario.p))
    if accelerated:
        for name in ("u_min", "u_max"):
            a = _largest(getattr(v, name))
            if T * T * a / 2 > LENGTH:
                raise ScenarioError(f"vehicle.{name}", f"reach (dt·K)²·|u|/2 = {T * T * a / 2:g} exceeds {LENGTH:g}; "
                                                       "shorten dt·K or bound the acceleration (ocp.magnitudes)")
    for name in ("v0", "speed0", "v_min", "v_max"):
        value = getattr(v, name)
        if value is not None:
            _reach(f"vehicle.{name}", T, value if isinstance(value, tuple) else (value,))
    if v.wheelbase is not None:
        _size("vehicle.wheelbase", v.wheelbase)
    _within("vehicle.speed_penalty", v.speed_penalty, WEIGHT, "a weight")
    if m.desired_speed is not None:   # a polyline Mission 2 has its pace in its waypoints instead
        _reach("mission.desired_speed", T, (m.desired_speed,), "desired_speed")
    for i, point in enumerate(getattr(m, "waypoints", None) or ()):
        _within(f"mission.waypoints[{i}]", tuple(point), LENGTH, "a waypoint's time and position")
    _within("mission.weights", m.weights, WEIGHT, "a weight")
    _within("mission.control_weight", m.control_weight, WEIGHT, "a weight")
    if m.smoothing is not None:   # a length: eps of (13); below ~1e-154 its square underflows, J = 0/0
        _size("mission.smoothing", m.smoothing)
    if m.target is not None:
        _within("mission.target", m.target, LENGTH, "a position")
    _within("mission.trajectory_start", m.trajectory_start, LENGTH, "a position")
    for j, o in enumerate(scenario.obstacles):
        key = f"obstacles[{j}]"
        if o.is_wall:
            _within(f"{key}.offset", o.offset, LENGTH, "a position")
            _size(f"{key}.scale", o.scale)
            continue
        _within(f"{key}.center", o.center, LENGTH, "a position")
        _size(f"{key}.radii", o.radii)
        _reach(f"{key}.velocity", T, o.velocity, "velocity")
        for i, change in enumerate(o.motion):
            _reach(f"{key}.motion[{i}].velocity", T, change.velocity, "velocity")
    if not math.isfinite(T):  # unreachable with the bounds above; kept as the invariant they serve
        raise ScenarioError("dt", f"dt·K = {T} is not finite")
