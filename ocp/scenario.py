"""The frozen, validated `Scenario`: one whole OCP of SPEC §1 (plus closed-loop obstacle motion).

All validation happens here, at construction, and raises `ScenarioError` naming the key as it is
written in a scenario file (``vehicle.u_min``, ``obstacles[2].radii``). The loader only maps TOML
onto these classes and checks key names and types.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from .errors import ScenarioError
from .models import MODELS, VEHICLE_KEYS, VehicleModel, get_model
from .trajectory import validated_waypoints

MISSIONS = ("move_along_axis", "follow_trajectory", "reach_point")
SHAPES = ("ellipse", "disc", "ellipsoid", "sphere", "wall")
_SHAPE_DIM = {"ellipse": 2, "disc": 2, "ellipsoid": 3, "sphere": 3}
MAX_CLOSED_LOOP_STEPS = 1_000_000


def _finite_vector(key: str, value, length: int | None = None, what: str = "the space dimension") -> tuple[float, ...]:
    vec = tuple(float(v) for v in value)
    if length is not None and len(vec) != length:
        raise ScenarioError(key, f"expected {length} numbers ({what}), got {len(vec)}: {list(vec)}")
    for i, v in enumerate(vec):
        if not math.isfinite(v):
            raise ScenarioError(key, f"element {i} is {v}; every number must be finite")
    return vec


def _finite_scalar(key: str, value) -> float:
    v = float(value)
    if not math.isfinite(v):
        raise ScenarioError(key, f"is {v}; must be finite")
    return v


@dataclass(frozen=True)
class Vehicle:
    """Vehicle model, initial state and control box.

    Attributes
    ----------
    model : str
        A name in `ocp.models.MODELS`.
    x0 : tuple of float, length p
        Initial position x(0); its length sets the space dimension p (2 or 3; the nonlinear
        models of SPEC §1.1b are 2-D).
    u_min, u_max : tuple of float, length m
        Componentwise control bounds (speed for the single, acceleration for the double
        integrator; (v, ω), (a, ω), (v, δ) for the unicycle, unicycle_acc, bicycle).
    v0 : tuple of float or None
        Initial speed, double integrator only (default rest).
    heading0 : float or None
        θ(0) in rad, models with a heading only (default 0).
    speed0 : float or None
        Initial scalar speed v(0), unicycle_acc only (default 0).
    wheelbase : float or None
        L > 0, bicycle only (required there).
    v_min, v_max : tuple of float or None
        Limits on the model's speed states (double integrator: v, p numbers; unicycle_acc: v,
        one number). They are not constraints: they enter the cost as the smooth penalty of
        SPEC §1.1 (see `speed_penalty`). None: no limit on that side.
    speed_penalty : float
        c > 0 of the penalty c Σ_i (max(0, v_i − v_max,i)² + max(0, v_min,i − v_i)²) at k = 1…K
        (default 10).
    """

    model: str
    x0: tuple[float, ...]
    u_min: tuple[float, ...]
    u_max: tuple[float, ...]
    v0: tuple[float, ...] | None = None
    v_min: tuple[float, ...] | None = None
    v_max: tuple[float, ...] | None = None
    speed_penalty: float = 10.0
    heading0: float | None = None
    speed0: float | None = None
    wheelbase: float | None = None

    def __post_init__(self):
        if self.model not in MODELS:
            raise ScenarioError("vehicle.model", f"unknown model {self.model!r}; expected one of {sorted(MODELS)}")
        spec = get_model(self.model)
        x0 = _finite_vector("vehicle.x0", self.x0)
        if len(x0) not in (2, 3):
            raise ScenarioError("vehicle.x0", f"must have 2 or 3 numbers (space dimension p), got {len(x0)}")
        p = len(x0)
        if p not in spec.space_dims:
            raise ScenarioError("vehicle.x0", f"{self.model!r} is defined for p in {list(spec.space_dims)}, got p = {p}")
        m = spec.control_dim(p)
        what = "the space dimension" if m == p and spec.is_linear else f"the control dimension of {self.model!r}"
        u_min = _finite_vector("vehicle.u_min", self.u_min, m, what)
        u_max = _finite_vector("vehicle.u_max", self.u_max, m, what)
        for i, (lo, hi) in enumerate(zip(u_min, u_max)):
            if lo > hi:
                raise ScenarioError("vehicle.u_min", f"u_min[{i}] = {lo} > u_max[{i}] = {hi}")
        values = {}
        for key in VEHICLE_KEYS:
            value = getattr(self, key)
            if key not in spec.vehicle_keys:
                if value is not None:
                    takers = sorted(n for n, mod in MODELS.items() if key in mod.vehicle_keys)
                    what_for = {"v0": "a speed state", "heading0": "a heading", "speed0": "a scalar speed state",
                                "wheelbase": "a wheelbase"}[key]
                    raise ScenarioError(f"vehicle.{key}", f"is only for models with {what_for} ({', '.join(takers)}), "
                                                          f"not {self.model!r}")
                values[key] = None
            elif key == "v0":
                values[key] = _finite_vector("vehicle.v0", value if value is not None else (0.0,) * p, p)
            elif key == "wheelbase":
                values[key] = None if value is None else _finite_scalar("vehicle.wheelbase", value)
            else:
                values[key] = _finite_scalar(f"vehicle.{key}", value if value is not None else 0.0)
        n_speed = len(spec.speed_states(p))
        limits = {}
        for name in ("v_min", "v_max"):
            value = getattr(self, name)
            if value is not None and not n_speed:
                raise ScenarioError(f"vehicle.{name}", f"speed limits are for models with a speed state, not {self.model!r}")
            limits[name] = None if value is None else _finite_vector(
                f"vehicle.{name}", value, n_speed, "the space dimension" if n_speed == p else "the speed states")
        if limits["v_min"] is not None and limits["v_max"] is not None:
            for i, (lo, hi) in enumerate(zip(limits["v_min"], limits["v_max"])):
                if lo > hi:
                    raise ScenarioError("vehicle.v_min", f"v_min[{i}] = {lo} > v_max[{i}] = {hi}")
        penalty = _finite_scalar("vehicle.speed_penalty", self.speed_penalty)
        if penalty <= 0:
            raise ScenarioError("vehicle.speed_penalty", f"is {penalty}; must be > 0")
        for name, val in (("x0", x0), ("u_min", u_min), ("u_max", u_max), *values.items(),
                          ("v_min", limits["v_min"]), ("v_max", limits["v_max"]), ("speed_penalty", penalty)):
            object.__setattr__(self, name, val)
        spec.validate(self)

    @property
    def p(self) -> int:
        """Space dimension."""
        return len(self.x0)

    @property
    def spec(self) -> VehicleModel:
        return get_model(self.model)

    @property
    def speed_limited(self) -> bool:
        return self.v_min is not None or self.v_max is not None

    def speed_limits(self) -> tuple[np.ndarray, np.ndarray]:
        """(lower, upper) limits of the model's speed states, shape (len(speed_states),) each,
        ±inf where none is given."""
        p = len(self.spec.speed_states(self.p))
        lower = np.full(p, -np.inf) if self.v_min is None else np.asarray(self.v_min, dtype=float)
        upper = np.full(p, np.inf) if self.v_max is None else np.asarray(self.v_max, dtype=float)
        return lower, upper


@dataclass(frozen=True)
class Mission:
    """The vehicle mission (SPEC §1.4): Mission 1 (10), 2 (12) or 3 (13)-(14).

    Attributes
    ----------
    type : str
        ``move_along_axis`` | ``follow_trajectory`` | ``reach_point``.
    desired_speed : float or None
        v_d: along axis 1 (Missions 1-2) or scalar speed towards the target (Mission 3). None
        (omitted) exactly when Mission 2 follows `waypoints`, whose times fix the speed.
    weights : tuple of float
        Mission 1: ``[a1, a2]`` (a2 for every transverse axis) or one per axis; Mission 2:
        ``[a1, a2]`` of (12); Mission 3: ``[a]`` of (14). All > 0.
    target : tuple of float or None
        x_f of Mission 3.
    smoothing : float or None
        ε of SPEC §1.4 (Mission 3); default ``desired_speed * dt`` (set by `Scenario`).
    control_weight : float
        a_u ≥ 0, models with effort controls only: ``a_u Σ_{i effort} u_i(k)²`` at k = 0…K-1.
    trajectory_start : float or None
        Mission 2 only: the axis-1 coordinate of x_d(0), so that x_d(k) = [start + v_d k T, 0, …];
        default x_1(0) (set by `Scenario`). The rolling horizon sets it to keep the reference a
        function of absolute time when it re-plans from a later state.
    waypoints : tuple of tuple of float or None
        Mission 2 only, the general x_d of SPEC §1.4 (see `ocp.trajectory`): rows
        ``(t_i, P_i,1, …, P_i,p)``, at least 2, times t_i (s, from k = 0) strictly increasing.
        x_d(k) is the point of the polyline at time kT (linear interpolation; P_0 before t_0,
        P_{n-1} after t_{n-1}); d[x] the distance to the polyline through the P_i. None: the
        default axis-1 trajectory. The rolling horizon shifts the times to keep x_d a
        function of absolute time.
    """

    type: str
    desired_speed: float
    weights: tuple[float, ...]
    target: tuple[float, ...] | None = None
    smoothing: float | None = None
    control_weight: float = 0.0
    trajectory_start: float | None = None
    waypoints: tuple[tuple[float, ...], ...] | None = None

    def __post_init__(self):
        if self.type not in MISSIONS:
            raise ScenarioError("mission.type", f"unknown mission {self.type!r}; expected one of {list(MISSIONS)}")
        if self.waypoints is not None:
            self._validate_waypoints()
        elif self.desired_speed is None:
            raise ScenarioError("mission.desired_speed", "is required")
        if self.desired_speed is not None:
            object.__setattr__(self, "desired_speed", _finite_scalar("mission.desired_speed", self.desired_speed))
        weights = _finite_vector("mission.weights", self.weights)
        for i, w in enumerate(weights):
            if w <= 0:
                raise ScenarioError("mission.weights", f"weights[{i}] = {w}; every weight must be > 0")
        object.__setattr__(self, "weights", weights)
        if self.smoothing is not None:
            eps = _finite_scalar("mission.smoothing", self.smoothing)
            if eps <= 0:
                raise ScenarioError("mission.smoothing", f"is {eps}; must be > 0")
            object.__setattr__(self, "smoothing", eps)
        a_u = _finite_scalar("mission.control_weight", self.control_weight)
        if a_u < 0:
            raise ScenarioError("mission.control_weight", f"is {a_u}; must be >= 0")
        object.__setattr__(self, "control_weight", a_u)
        if self.target is not None:
            object.__setattr__(self, "target", _finite_vector("mission.target", self.target))
        if self.trajectory_start is not None:
            object.__setattr__(self, "trajectory_start",
                               _finite_scalar("mission.trajectory_start", self.trajectory_start))

    def _validate_waypoints(self) -> None:
        if self.type != "follow_trajectory":
            raise ScenarioError("mission.waypoints", f"is only for follow_trajectory, not {self.type}")
        for name in ("desired_speed", "trajectory_start"):
            if getattr(self, name) is not None:
                raise ScenarioError(f"mission.{name}", "is not used with mission.waypoints (x_d follows the "
                                                       "waypoint times); remove it")
        rows = validated_waypoints(self.waypoints)
        object.__setattr__(self, "waypoints", rows)

    def polyline(self) -> tuple[np.ndarray, np.ndarray]:
        """Mission 2 waypoints as (times (n,), points (n, p)); only when `waypoints` is set."""
        rows = np.asarray(self.waypoints, dtype=float)
        return rows[:, 0].copy(), rows[:, 1:].copy()

    def axis_weights(self, p: int) -> np.ndarray:
        """Mission 1 weights a_1 … a_p of (10)."""
        w = np.asarray(self.weights)
        return w if len(w) == p else np.concatenate([w[:1], np.full(p - 1, w[1])])


@dataclass(frozen=True)
class MotionChange:
    """From step `step` on, the true obstacle moves with `velocity` (closed loop only)."""

    step: int
    velocity: tuple[float, ...]


@dataclass(frozen=True)
class Obstacle:
    """One obstacle (SPEC §1.3), its size already augmented by the vehicle's.

    Attributes
    ----------
    shape : str
        ``ellipse`` | ``disc`` | ``ellipsoid`` | ``sphere`` | ``wall``.
    center : tuple of float or None
        Measured reference position c_j(0) (not for walls).
    velocity : tuple of float
        Measured speed w_j, extrapolated as constant by (15); zero for walls.
    radii : tuple of float or None
        Axis-aligned radii rho_i > 0 (a disc/sphere has them all equal).
    normal, offset, scale
        Wall only: unit normal n into the free side, offset b, length scale l > 0.
    motion : tuple of MotionChange
        How the true obstacle's speed changes, unknown to the controller (closed loop only).
    appear : int
        Closed loop only: the step at which the obstacle shows up, at `center` with `velocity`;
        before it, it is neither measured nor there to collide with (default 0). The open-loop
        OCP of a file sees every obstacle as written.
    """

    shape: str
    center: tuple[float, ...] | None = None
    velocity: tuple[float, ...] | None = None
    radii: tuple[float, ...] | None = None
    normal: tuple[float, ...] | None = None
    offset: float | None = None
    scale: float = 1.0
    motion: tuple[MotionChange, ...] = ()
    appear: int = 0

    @property
    def is_wall(self) -> bool:
        return self.shape == "wall"

    def validated(self, key: str, p: int) -> "Obstacle":
        """This obstacle checked against space dimension `p`; `key` is e.g. ``obstacles[0]``."""
        if self.shape not in SHAPES:
            raise ScenarioError(f"{key}.shape", f"unknown shape {self.shape!r}; expected one of {list(SHAPES)}")
        if self.shape in _SHAPE_DIM and _SHAPE_DIM[self.shape] != p:
            raise ScenarioError(f"{key}.shape", f"{self.shape!r} is for p = {_SHAPE_DIM[self.shape]}, but vehicle.x0 has p = {p}")
        motion = tuple(
            MotionChange(int(m.step), _finite_vector(f"{key}.motion[{i}].velocity", m.velocity, p))
            for i, m in enumerate(self.motion)
        )
        first = {}
        for i, m in enumerate(motion):
            if m.step < 0:
                raise ScenarioError(f"{key}.motion[{i}].step", f"is {m.step}; must be >= 0")
            if m.step in first:   # two velocities from one step: which holds would be an accident of order
                raise ScenarioError(f"{key}.motion[{i}].step",
                                    f"is {m.step}, the step of motion[{first[m.step]}] too; one change per step")
            first[m.step] = i
        if isinstance(self.appear, bool) or int(self.appear) != self.appear or self.appear < 0:
            raise ScenarioError(f"{key}.appear", f"is {self.appear!r}; must be an integer step >= 0")
        if self.is_wall:
            return self._validated_wall(key, p, motion)
        for name in ("normal", "offset"):
            if getattr(self, name) is not None:
                raise ScenarioError(f"{key}.{name}", f"is only for walls, not {self.shape!r}")
        if self.center is None:
            raise ScenarioError(f"{key}.center", "is required")
        if self.radii is None:
            raise ScenarioError(f"{key}.radii", "is required (disc/sphere: radius)")
        center = _finite_vector(f"{key}.center", self.center, p)
        velocity = _finite_vector(f"{key}.velocity", self.velocity if self.velocity is not None else (0.0,) * p, p)
        radii = _finite_vector(f"{key}.radii", self.radii, p)
        for i, r in enumerate(radii):
            if r <= 0:
                raise ScenarioError(f"{key}.radii", f"radii[{i}] = {r}; every radius must be > 0")
        return replace(self, center=center, velocity=velocity, radii=radii, motion=motion,
                       appear=int(self.appear))

    def _validated_wall(self, key: str, p: int, motion) -> "Obstacle":
        for name in ("center", "radii"):
            if getattr(self, name) is not None:
                raise ScenarioError(f"{key}.{name}", "is not a wall parameter (walls take normal, offset, scale)")
        if self.velocity is not None and any(v != 0 for v in self.velocity):
            raise ScenarioError(f"{key}.velocity", "walls are immobile; velocity must be absent or zero")
        if motion:
            raise ScenarioError(f"{key}.motion", "walls are immobile")
        if self.normal is None:
            raise ScenarioError(f"{key}.normal", "is required for a wall")
        if self.offset is None:
            raise ScenarioError(f"{key}.offset", "is required for a wall")
        normal = np.asarray(_finite_vector(f"{key}.normal", self.normal, p))
        norm = float(np.linalg.norm(normal))
        if abs(norm - 1.0) > 1e-6:
            raise ScenarioError(f"{key}.normal", f"must be a unit vector; its norm is {norm}")
        offset = _finite_scalar(f"{key}.offset", self.offset)
        scale = _finite_scalar(f"{key}.scale", self.scale)
        if scale <= 0:
            raise ScenarioError(f"{key}.scale", f"is {scale}; must be > 0")
        return replace(self, normal=tuple(normal / norm), offset=offset, scale=scale,
                       velocity=(0.0,) * p, motion=(), appear=int(self.appear))


@dataclass(frozen=True)
class ClosedLoop:
    """How a scenario runs in closed loop (Sec. IV); the OCP itself does not use it.

    Attributes
    ----------
    steps : int or None
        Sample steps to simulate; default the horizon K (set by `Scenario`).
    replan_every : int
        kappa of Sec. IV: re-plan every kappa steps and apply u(0…kappa-1) (default 1).
    """

    steps: int | None = None
    replan_every: int = 1

    def validated(self, horizon: int) -> "ClosedLoop":
        steps = horizon if self.steps is None else self.steps
        for key, value in (("closed_loop.steps", steps), ("closed_loop.replan_every", self.replan_every)):
            if isinstance(value, bool) or int(value) != value or value < 1:
                raise ScenarioError(key, f"is {value!r}; must be an integer >= 1")
        if steps > MAX_CLOSED_LOOP_STEPS:
            raise ScenarioError("closed_loop.steps", f"is {steps}; at most {MAX_CLOSED_LOOP_STEPS} are supported")
        if self.replan_every > horizon:
            raise ScenarioError("closed_loop.replan_every",
                                f"is {self.replan_every}; kappa cannot exceed the horizon K = {horizon}")
        return ClosedLoop(steps=int(steps), replan_every=int(self.replan_every))


@dataclass(frozen=True)
class Scenario:
    """One whole OCP of SPEC §1: J(u) over horizon K with sample time T.

    Attributes
    ----------
    name : str
    horizon : int
        K >= 1.
    dt : float
        Sample time T > 0.
    vehicle : Vehicle
    mission : Mission
    obstacles : tuple of Obstacle
    closed_loop : ClosedLoop
        Closed-loop run settings (steps, kappa); not part of the OCP.
    """

    name: str
    horizon: int
    dt: float
    vehicle: Vehicle
    mission: Mission
    obstacles: tuple[Obstacle, ...] = field(default_factory=tuple)
    closed_loop: ClosedLoop = field(default_factory=ClosedLoop)

    def __post_init__(self):
        if isinstance(self.horizon, bool) or int(self.horizon) != self.horizon:
            raise ScenarioError("horizon", f"is {self.horizon!r}; must be an integer")
        if self.horizon < 1:
            raise ScenarioError("horizon", f"is {self.horizon}; K must be >= 1")
        object.__setattr__(self, "horizon", int(self.horizon))
        dt = _finite_scalar("dt", self.dt)
        if dt <= 0:
            raise ScenarioError("dt", f"is {dt}; T must be > 0")
        object.__setattr__(self, "dt", dt)
        p = self.vehicle.p
        obstacles = tuple(o.validated(f"obstacles[{j}]", p) for j, o in enumerate(self.obstacles))
        object.__setattr__(self, "obstacles", obstacles)
        object.__setattr__(self, "mission", self._validated_mission(p))
        object.__setattr__(self, "closed_loop", self.closed_loop.validated(self.horizon))

    def _validated_mission(self, p: int) -> Mission:
        m = self.mission
        n_weights = {"move_along_axis": (2, p), "follow_trajectory": (2,), "reach_point": (1,)}[m.type]
        if len(m.weights) not in n_weights:
            expected = " or ".join(str(n) for n in sorted(set(n_weights)))
            raise ScenarioError("mission.weights", f"{m.type} takes {expected} weights, got {len(m.weights)}")
        if m.type == "reach_point":
            if m.target is None:
                raise ScenarioError("mission.target", "is required for reach_point")
            if len(m.target) != p:
                raise ScenarioError("mission.target", f"expected {p} numbers (the space dimension), got {len(m.target)}")
            if m.desired_speed <= 0:
                raise ScenarioError("mission.desired_speed", f"is {m.desired_speed}; reach_point needs a speed > 0")
            if m.smoothing is None:
                m = replace(m, smoothing=m.desired_speed * self.dt)
        else:
            for name in ("target", "smoothing"):
                if getattr(m, name) is not None:
                    raise ScenarioError(f"mission.{name}", f"is only for reach_point, not {m.type}")
        if m.waypoints is not None:
            if len(m.waypoints[0]) != p + 1:
                raise ScenarioError("mission.waypoints", f"points are [t, x1, …, xp]: expected {p + 1} numbers "
                                                         f"each (p = {p}), got {len(m.waypoints[0])}")
        elif m.type == "follow_trajectory":
            if m.trajectory_start is None:
                m = replace(m, trajectory_start=float(self.vehicle.x0[0]))
        elif m.trajectory_start is not None:
            raise ScenarioError("mission.trajectory_start", f"is only for follow_trajectory, not {m.type}")
        if m.control_weight != 0 and not self.vehicle.spec.effort_controls(p):
            raise ScenarioError("mission.control_weight", f"is only for models with effort controls (SPEC §1.1b), "
                                                          f"not {self.vehicle.model!r}")
        return m

    # Derived quantities, all computed from the fields above.
    @property
    def p(self) -> int:
        """Space dimension."""
        return self.vehicle.p

    @property
    def model(self) -> VehicleModel:
        return self.vehicle.spec

    @property
    def state_dim(self) -> int:
        """n: dimension of x(k)."""
        return self.model.state_dim(self.p)

    @property
    def control_dim(self) -> int:
        """m: dimension of u(k)."""
        return self.model.control_dim(self.p)

    @property
    def initial_state(self) -> np.ndarray:
        """x(0), shape (n,): the position first, then the model's other states."""
        return self.model.initial_state(self.vehicle)

    @property
    def u_lower(self) -> np.ndarray:
        """Lower control bounds broadcast over the horizon, shape (K, m)."""
        return np.tile(np.array(self.vehicle.u_min), (self.horizon, 1))

    @property
    def u_upper(self) -> np.ndarray:
        """Upper control bounds broadcast over the horizon, shape (K, m)."""
        return np.tile(np.array(self.vehicle.u_max), (self.horizon, 1))

    @property
    def structure(self) -> tuple:
        """What fixes the shape of the OCP: model, mission, K, p and the obstacle shapes. The
        mission is its type, or ``("follow_trajectory", n)`` for Mission 2 along a polyline of
        n waypoints (their number is structure, their times and coordinates are numbers)."""
        shapes = tuple("wall" if o.is_wall else "ellipsoid" for o in self.obstacles)
        m = self.mission
        mission = m.type if m.waypoints is None else (m.type, len(m.waypoints))
        return (self.vehicle.model, mission, self.horizon, self.p, shapes)

    @property
    def is_convex(self) -> bool:
        """The OCP is a convex QP: a linear model, no obstacles and a Mission 1 or 2 (SPEC §3)
        along axis 1 (the distance to a bent polyline is not convex)."""
        return (self.model.is_linear and not self.obstacles and self.mission.waypoints is None
                and self.mission.type in ("move_along_axis", "follow_trajectory"))

    def replace(self, **changes) -> "Scenario":
        """A copy with `changes` applied (re-validated)."""
        return replace(self, **changes)
