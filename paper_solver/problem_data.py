"""A `Scenario` packed for the compiled kernels.

The kernels see only numbers (`ProblemData`) and the model's tag (`model_dispatch`), through
which they call the model's own compiled step and Jacobian products: the box (3), mission
codes and parameters, the model parameters, and one row per obstacle. Packing happens once per
solve, outside the hot path, and is kept cheap because it is per-solve overhead in a rolling
horizon: `pack` gathers every number into one Python list and makes one array of it (numpy's
per-call overhead on tiny arrays cost more than the rest of the packing), and the compiled
`unpack` cuts that array into the named fields as borrowed views (`borrow`: no reference
count to update when the kernels pass them on).

The space dimension p, the state dimension n and the control dimension m enter as the lengths
of the tuples `axes`, `states` and `controls`: lengths of tuples are constants of the compiled
type, so the kernels' loops over them unroll, with one compiled specialisation per
(model, p) (see `VARIANTS`).
"""
from __future__ import annotations

import struct
from typing import NamedTuple

import numpy as np
from numba import carray, njit
from numba.core import types
from numba.extending import intrinsic

from ocp import Scenario
from ocp.models import MODELS, get_model
from ocp.models.base import position_state

from .model_dispatch import model_tag

MISSION_CODES = {"move_along_axis": 0, "follow_trajectory": 1, "reach_point": 2}
POLYLINE = 3   # Mission 2 along waypoints (SPEC §1.4 extension): its own code, the axis-1 code 1 untouched
ELLIPSOID, WALL = 0, 1
_ELLIPSOID_CODE, _WALL_CODE = float(ELLIPSOID), float(WALL)  # as `numbers` holds them: one type, a faster np.array
_INF = float("inf")


def variants() -> tuple[tuple[str, int], ...]:
    """The (model, p) pairs of the registered models; each is one compiled specialisation."""
    return tuple((name, p) for name, model in MODELS.items() for p in model.space_dims)


VARIANTS = variants()   # the bundled models' pairs


class ProblemData(NamedTuple):
    """Everything the kernels need, as arrays and scalars (shapes with K, n, m, p, N)."""

    tag: object              # the model's tag (model_dispatch.ModelTag): its compiled functions
    K: int
    dt: float
    axes: tuple              # (0,) * p: len(axes) = p, a compile-time constant
    states: tuple            # (0,) * n: len(states) = n, a compile-time constant
    controls: tuple          # (0,) * m: len(controls) = m, a compile-time constant
    prm: np.ndarray          # the model parameters (e.g. the bicycle's wheelbase)
    x0: np.ndarray           # (n,)
    lower: np.ndarray        # (m,) the box (3), the same at every k
    upper: np.ndarray        # (m,)
    speed_in_control: bool   # planar velocity s from (x(k), u(k)) at k = 0…K-1, or from x(k) at k = 1…K
    mission: int             # MISSION_CODES
    desired_speed: float
    weights: np.ndarray      # Mission 1: a_1…a_p; Mission 2: (a1, a2); Mission 3: (a,)
    start_axis1: float       # x_d(0) on axis 1, for the Mission 2 trajectory
    target: np.ndarray       # (p,), Mission 3
    smoothing: float         # eps of Mission 3
    control_weight: float    # a_u
    effort: np.ndarray       # (m,) 1.0 on the model's effort controls (a_u acts on them), else 0
    speed_slots: np.ndarray  # (n_speed,) int: the model's speed states the limits act on
    speed_lower: np.ndarray  # (n_speed,) speed limits of SPEC §1.1, -inf: none
    speed_upper: np.ndarray  # (n_speed,) +inf: none
    speed_penalty: float     # c of the penalty; 0: no speed limits
    obs_kind: np.ndarray     # (N,) ELLIPSOID | WALL
    obs_center: np.ndarray   # (N, p) c_j(0)
    obs_velocity: np.ndarray  # (N, p) w_j
    obs_inv_radii: np.ndarray  # (N, p) 1/rho_i
    obs_normal: np.ndarray   # (N, p)
    obs_offset: np.ndarray   # (N,)
    obs_inv_scale: np.ndarray  # (N,) 1/l
    wp_times: np.ndarray     # (n_wp,) Mission 2 polyline: waypoint times t_i, strictly increasing
    wp_points: np.ndarray    # (n_wp, p) the waypoints P_i; n_wp = 0 without a polyline


_LAYOUTS: dict[tuple[int, int], tuple] = {}   # (id of a registered model, p) -> `_layout`
_PACKERS: dict[int, struct.Struct] = {}        # length -> the Struct writing that many float64 (`_numbers`)


def _numbers(values: list) -> np.ndarray:
    """The floats `values` as a new float64 array, written by `struct` into np.empty: 7,300
    machine instructions for table1-complex-1's 29 values, np.fromiter 8,400 and np.array more
    (both convert value by value through Python's number protocol)."""
    size = len(values)
    packer = _PACKERS.get(size)
    if packer is None:
        packer = _PACKERS[size] = struct.Struct(f"={size}d")
    out = np.empty(size)
    packer.pack_into(out, 0, *values)
    return out


def _layout(spec, p: int) -> tuple:
    """What `pack` needs of a model in p dimensions beside the scenario's numbers, as Python
    values: the dimension tuples (axes, states, controls), speed_in_control, the speed slots and
    the effort mask, whether x(0) is the position, and the padding (zeros, no speed limits, ones)."""
    n, m = spec.state_dim(p), spec.control_dim(p)
    effort = set(spec.effort_controls(p))
    slots = tuple(float(i) for i in spec.speed_states(p))
    return ((0,) * p, (0,) * n, (0,) * m, bool(spec.speed_in_control), slots,
            tuple(1.0 if i in effort else 0.0 for i in range(m)), spec.initial_state is position_state,
            (0.0,) * p, (-_INF,) * len(slots), (_INF,) * len(slots), (1.0,) * p, spec)


def pack(scenario: Scenario) -> tuple:
    """`scenario` as the plain tuple the compiled entry points take (`unpack` names it), to be
    passed with its model's tag (`tag_of`).

    Layout: ``(K, dt, axes, states, controls, speed_in_control, mission, desired_speed,
    start_axis1, smoothing, control_weight, speed_penalty, n_weights, n_obstacles, n_prm,
    n_speed, n_waypoints, numbers)``, where `numbers` (float64) holds, in this order: x0, lower,
    upper, weights, target, the model parameters, the effort mask (m), the speed slots and
    limits (slots, lower, upper; n_speed each, ±inf where none), then per field for all
    obstacles: centres, velocities, 1/radii, normals (N·p each), offsets, 1/scales, kinds
    (N each), then the Mission 2 waypoint times (n_waypoints) and points (n_waypoints·p).
    The types of the tuple's items depend on (model, p) alone (K an int, the flag a bool), so
    that `solver` can call the compiled entry point without numba typing the arguments again.

    It runs once per solve, in Python, where every operation counts (about 100 machine
    instructions each here): the model's part is looked up by the model's id (hashing the frozen
    model spec hashed all its fields: 5,500 instructions), and the list becomes the array by
    `_numbers`.
    """
    v, mission = scenario.vehicle, scenario.mission
    x0 = v.x0
    p = len(x0)
    spec = get_model(v.model)
    layout = _LAYOUTS.get((id(spec), p))     # the spec is kept in the layout: its id stays its own
    if layout is None:
        layout = _LAYOUTS[id(spec), p] = _layout(spec, p)
    axes, states, controls, speed_in_control, slots, effort, x0_is_position, zeros, no_lower, no_upper, ones, _ = layout
    prm = spec.params(v)
    weights = mission.weights
    if mission.type == "move_along_axis" and len(weights) != p:  # [a1, a2]: a2 for every transverse axis
        weights = weights[:1] + weights[1:2] * (p - 1)
    target, v_min, v_max = mission.target, v.v_min, v.v_max
    # x(0) is the position itself for most models: no array made and unmade for it
    numbers = [*(x0 if x0_is_position else spec.initial_state(v).tolist()), *v.u_min, *v.u_max, *weights,
               *(zeros if target is None else target), *prm, *effort, *slots,
               *(no_lower if v_min is None else v_min), *(no_upper if v_max is None else v_max)]
    centers, velocities, inv_radii, normals, offsets, inv_scales, kinds = [], [], [], [], [], [], []
    for o in scenario.obstacles:
        if o.shape == "wall":
            centers += zeros
            velocities += zeros
            inv_radii += ones
            normals += o.normal
            offsets.append(o.offset)
            inv_scales.append(1.0 / o.scale)
            kinds.append(_WALL_CODE)
        else:
            centers += o.center
            velocities += o.velocity
            inv_radii += [1.0 / r for r in o.radii]
            normals += zeros
            offsets.append(0.0)
            inv_scales.append(1.0)
            kinds.append(_ELLIPSOID_CODE)
    numbers += centers
    numbers += velocities
    numbers += inv_radii
    numbers += normals
    numbers += offsets
    numbers += inv_scales
    numbers += kinds
    start = mission.trajectory_start
    code, n_wp = MISSION_CODES[mission.type], 0
    waypoints = mission.waypoints
    if waypoints is not None:
        code, n_wp = POLYLINE, len(waypoints)
        numbers += [row[0] for row in waypoints]
        for row in waypoints:
            numbers += row[1:]
    return (int(scenario.horizon), float(scenario.dt), axes, states, controls, speed_in_control, code,
            float(mission.desired_speed or 0.0), float(x0[0] if start is None else start),
            float(mission.smoothing or 1.0), float(mission.control_weight),
            float(v.speed_penalty) if (v_min is not None or v_max is not None) else 0.0, len(weights),
            len(kinds), len(prm), len(slots), n_wp, _numbers(numbers))


def tag_of(scenario: Scenario):
    """The tag of the scenario's model, the first argument of every compiled entry point."""
    return model_tag(scenario.vehicle.model)


@intrinsic
def _float64_pointer(typingctx, address):
    """The integer `address` as a float64 pointer, for `carray`."""
    if not isinstance(address, types.Integer):
        return None

    def codegen(context, builder, signature, args):
        return builder.inttoptr(args[0], context.get_value_type(signature.return_type))
    return types.CPointer(types.float64)(address), codegen


@njit(cache=True, nogil=True, no_cpython_wrapper=True, no_cfunc_wrapper=True, inline="always")
def borrow(array, offset, shape):
    """The float64 elements offset, offset + 1, … of the C-contiguous `array`, in `shape`, as an
    array that borrows their memory without a reference to `array` (numba.carray: no meminfo),
    valid only while the caller holds `array`. Passing an array with a meminfo to a compiled
    function costs a locked (atomic) increment and decrement of its reference count; the kernels
    received the data's 19 arrays in every evaluation, which measured 11-13 % of a solve's time
    (perf, table1-complex-2) in those instructions alone."""
    if not array.flags.c_contiguous:     # the offsets count elements in C order
        raise ValueError("borrow: the array is not C-contiguous")
    return carray(_float64_pointer(array.ctypes.data + 8 * offset), shape)


@njit(cache=True, nogil=True, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def unpack(tag, packed) -> ProblemData:
    """The `ProblemData` of a `pack`ed tuple. Its float arrays borrow the memory of the one
    `numbers` array (`borrow`): valid while the caller holds `packed`, i.e. for the compiled
    call that unpacked it; nothing that outlives the call may keep them."""
    (K, dt, axes, states, controls, speed_in_control, mission, desired_speed, start_axis1, smoothing,
     control_weight, speed_penalty, n_weights, n_obs, n_prm, n_speed, n_wp, numbers) = packed
    p, n, m = len(axes), len(states), len(controls)
    o = 0
    x0 = borrow(numbers, o, (n,))
    o += n
    lower = borrow(numbers, o, (m,))
    o += m
    upper = borrow(numbers, o, (m,))
    o += m
    weights = borrow(numbers, o, (n_weights,))
    o += n_weights
    target = borrow(numbers, o, (p,))
    o += p
    prm = borrow(numbers, o, (n_prm,))
    o += n_prm
    effort = borrow(numbers, o, (m,))
    o += m
    speed_slots = numbers[o:o + n_speed].astype(np.int64)
    o += n_speed
    speed_lower = borrow(numbers, o, (n_speed,))
    o += n_speed
    speed_upper = borrow(numbers, o, (n_speed,))
    o += n_speed
    center = borrow(numbers, o, (n_obs, p))
    o += n_obs * p
    velocity = borrow(numbers, o, (n_obs, p))
    o += n_obs * p
    inv_radii = borrow(numbers, o, (n_obs, p))
    o += n_obs * p
    normal = borrow(numbers, o, (n_obs, p))
    o += n_obs * p
    offset = borrow(numbers, o, (n_obs,))
    o += n_obs
    inv_scale = borrow(numbers, o, (n_obs,))
    o += n_obs
    kind = numbers[o:o + n_obs].astype(np.int64)
    o += n_obs
    wp_times = borrow(numbers, o, (n_wp,))
    o += n_wp
    wp_points = borrow(numbers, o, (n_wp, p))
    if o + n_wp * p > numbers.shape[0]:   # the views would reach past the numbers `pack` made
        raise ValueError("unpack: the packed numbers are shorter than their layout")
    return ProblemData(tag, K, dt, axes, states, controls, prm, x0, lower, upper, speed_in_control, mission,
                       desired_speed, weights, start_axis1, target, smoothing, control_weight,
                       effort, speed_slots, speed_lower, speed_upper, speed_penalty,
                       kind, center, velocity, inv_radii, normal, offset, inv_scale, wp_times, wp_points)
