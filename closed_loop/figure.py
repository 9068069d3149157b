"""Closed-loop figures in the style of the paper's Figs. 1-3: the vehicle's path, the true
obstacle paths, and vehicle and obstacles drawn at marked times with their time labels."""
from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Ellipse, Polygon

from .controller import ClosedLoopRun

COLORS = {"paper": "tab:blue", "ipopt": "tab:orange"}


def draw_wall(ax, normal, offset: float, box: tuple) -> None:
    """The line n·x = b across `box` (x0, x1, y0, y1), its forbidden side (n·x < b) shaded."""
    n = np.asarray(normal[:2], dtype=float)
    n = n / np.linalg.norm(n)
    span = 4.0 * max(box[1] - box[0], box[3] - box[2])
    centre = np.array([(box[0] + box[1]) / 2, (box[2] + box[3]) / 2])
    base = centre - n * (n @ centre - offset)  # the box centre projected onto the line
    along = np.array([-n[1], n[0]]) * span
    a, b = base - along, base + along
    ax.plot(*zip(a, b), color="black", lw=2)
    ax.add_patch(Polygon([a, b, b - n * span, a - n * span], closed=True, facecolor="0.6", alpha=0.4,
                         edgecolor="none", hatch="//"))


def draw_headings(ax, x: np.ndarray, heading_index: int | None, color=None, length: float | None = None) -> None:
    """Short arrows along a path in the direction of the heading θ = x[:, heading_index] (the
    nonlinear models of SPEC §1.1b); nothing for a model without a heading."""
    if heading_index is None or x.ndim != 2 or x.shape[1] <= heading_index:
        return
    good = np.all(np.isfinite(x[:, [0, 1, heading_index]]), axis=1)
    xy, th = x[good, :2], x[good, heading_index]
    if not len(xy):
        return
    if length is None:
        length = 0.04 * max(1.0, float(np.ptp(xy, axis=0).max()))
    ax.quiver(xy[:, 0], xy[:, 1], length * np.cos(th), length * np.sin(th), angles="xy", scale_units="xy",
              scale=1.0, color=color, width=0.003, alpha=0.8)


PATH_STYLES = ("-", "--", ":", "-.")


def path_style(i: int) -> dict:
    """Line style of the i-th of several paths drawn on one figure, so that paths that coincide
    stay visible: the first wide and translucent, each later one thinner and dashed on top."""
    return dict(linestyle=PATH_STYLES[i % len(PATH_STYLES)], lw=max(1.0, 3.5 - 1.0 * i), alpha=0.75, zorder=2 + i)


def marked_times(steps: int, every: int = 5) -> list[int]:
    return sorted(set(range(0, steps + 1, every)) | {steps})


def plot_closed_loop(runs: list[ClosedLoopRun], path, *, every: int | None = None,
                     title: str | None = None) -> Path:
    """One PNG: each run's vehicle path, and the true obstacles at the marked times.

    All runs must share the scenario and world (the obstacles drawn are the first run's). The view
    is the vehicle paths' neighbourhood; only the first two space coordinates are drawn, and for
    a model with a heading an arrow per step shows θ(k).
    `every` is the spacing of the marked times (default: about ten marks per run).
    """
    if not runs:
        raise ValueError("no runs to plot")
    first = runs[0]
    world, scenario = first.world, first.scenario
    ks = marked_times(first.steps, every or max(1, round(first.steps / 10)))
    paths = np.vstack([run.x[:, :2] for run in runs])
    paths = paths[np.all(np.isfinite(paths), axis=1)]
    reach = max([6.0] + [2.5 * max(o.radii[:2]) for o in scenario.obstacles if not o.is_wall])
    view = [paths[:, 0].min() - reach, paths[:, 0].max() + reach,
            paths[:, 1].min() - reach, paths[:, 1].max() + reach]
    short = 0.5 * (view[1] - view[0]) - (view[3] - view[2])  # keep the view at least 2:1
    if short > 0:
        view[2], view[3] = view[2] - short / 2, view[3] + short / 2
    fig = Figure(figsize=(9.0, 6.0), layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    for i, run in enumerate(runs):
        xy = run.x[:, :2]
        color = COLORS.get(run.solver, None)
        # paths that coincide stay visible: each later one thinner, in its own dash, over the earlier
        line, = ax.plot(xy[:, 0], xy[:, 1], **path_style(i), marker=".", ms=4, color=color,
                        label=f"vehicle ({run.solver})")
        draw_headings(ax, run.x, scenario.model.heading_index, line.get_color())
        for k in ks:
            ax.plot(*xy[k], "o", ms=max(3.0, 8.0 - 2.0 * i), color=line.get_color(), mfc="white", alpha=0.8)
            ax.annotate(str(k), xy[k], textcoords="offset points", xytext=(3, 5), fontsize=7,
                        color=line.get_color())
    for j, o in enumerate(scenario.obstacles):
        if o.is_wall:
            continue
        centres = world.positions[:first.steps + 1, j, :2]
        ax.plot(centres[:, 0], centres[:, 1], "--", color="darkred", lw=0.8,
                label="obstacle paths (true)" if j == min(i for i, q in enumerate(scenario.obstacles) if not q.is_wall) else None)
        radii = np.asarray(o.radii[:2])
        for k in ks:
            if np.any(np.isnan(centres[k])):
                continue
            alpha = 0.15 + 0.5 * k / max(ks)
            ax.add_patch(Ellipse(tuple(centres[k]), 2 * radii[0], 2 * radii[1], facecolor="tab:red",
                                 edgecolor="darkred", alpha=alpha))
            ax.text(*centres[k], str(k), ha="center", va="center", fontsize=7, clip_on=True)
    box = view
    for wall in (o for o in scenario.obstacles if o.is_wall):
        draw_wall(ax, wall.normal, wall.offset, box)
    if scenario.mission.type == "reach_point":
        ax.plot(*scenario.mission.target[:2], "k*", ms=12, label="target")
    if scenario.mission.waypoints is not None:   # Mission 2 along a polyline
        points = scenario.mission.polyline()[1]
        ax.plot(points[:, 0], points[:, 1], "k--", lw=1, marker="o", ms=3, label="x_d polyline")
    ax.set_xlim(box[0], box[1])
    ax.set_ylim(box[2], box[3])
    ax.set_aspect("equal")
    ax.set_xlabel("x1")
    ax.set_ylabel("x2")
    ax.set_title(title or f"{scenario.name}: closed loop, kappa = {first.replan_every}, "
                 f"marks at k = {', '.join(map(str, ks))}")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    return path
