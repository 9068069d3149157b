"""PNG figures of the verification report (issue 4, item 4), drawn on matplotlib's Agg canvas.

The data behind each figure is a pure function of the rows (`time_vs_obstacles`,
`performance_ratios`, `profile_curve`) so it can be tested without looking at pixels; the
``plot_*`` functions only draw. The path figures also take the solvers' state trajectories and
the bundled scenario, and draw the predicted obstacles at a few times like the paper's figures.
A figure without data says "no data" instead of failing.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Ellipse

from closed_loop.figure import PATH_STYLES, draw_headings, draw_wall, path_style

from .tables import NO_DATA, SCENARIO_KEY, normalize, roles, scenario_timing

PROFILE_SOLVERS = ("paper", "ipopt")
# The check whose rows must all pass for a solver to count as having solved a scenario; a
# plugin's u is audited by the single-shooting projected-gradient check.
KKT_CHECK = {"paper": "kkt_paper", "ipopt": "kkt_ipopt"}
_COLORS = {"paper": "tab:blue", "ipopt": "tab:orange", "clarabel": "tab:green"}
_OTHER_COLORS = ["tab:red", "tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan"]


def _solver_order(solvers) -> list[str]:
    """paper, ipopt, clarabel first, then the others (plugins) by name."""
    known = [s for s in _COLORS if s in set(solvers)]
    return known + sorted(set(solvers) - set(known))


def _color(solver: str, order: list[str]) -> str:
    if solver in _COLORS:
        return _COLORS[solver]
    others = [s for s in order if s not in _COLORS]
    return _OTHER_COLORS[others.index(solver) % len(_OTHER_COLORS)]


def time_vs_obstacles(frame: pd.DataFrame) -> pd.DataFrame:
    """Median over scenarios of the per-scenario median solve time, per solver, horizon K and N:
    scenarios of different horizons are different problems, never pooled.

    Returns
    -------
    DataFrame
        Columns ``solver, K, n_obstacles, median_s, n_scenarios``, sorted by solver (paper, ipopt
        first), K and N. Empty without timing rows.
    """
    times = scenario_timing(frame).dropna(subset=["n_obstacles", "K"])
    table = times.groupby(["solver", "K", "n_obstacles"]).agg(
        median_s=("seconds", "median"), n_scenarios=("seconds", "size")).reset_index()
    table[["K", "n_obstacles"]] = table[["K", "n_obstacles"]].astype(int)
    rank = {s: i for i, s in enumerate(_solver_order(table["solver"]))}
    table = table.assign(_r=table["solver"].map(rank)).sort_values(["_r", "K", "n_obstacles"], kind="mergesort")
    columns = ["solver", "K", "n_obstacles", "median_s", "n_scenarios"]
    return table.drop(columns="_r").reset_index(drop=True)[columns]


def solved(frame: pd.DataFrame, solver: str) -> pd.DataFrame:
    """Scenarios `solver` solved: all rows of its KKT check pass (``kkt_ipopt`` for a solver
    judged by its multipliers, the reference; ``kkt_paper`` for any other).

    Returns
    -------
    DataFrame
        Columns ``family, scenario, solved`` for the scenarios with rows of that check.
    """
    f = normalize(frame)
    mine = f[f["solver"] == solver]
    check = "kkt_ipopt" if (mine["check"] == "kkt_ipopt").any() else KKT_CHECK.get(solver, "kkt_paper")
    rows = mine[mine["check"] == check]
    return rows.groupby(SCENARIO_KEY, sort=False)["passed"].all().rename("solved").reset_index()


def performance_ratios(frame: pd.DataFrame, solvers=PROFILE_SOLVERS) -> pd.DataFrame:
    """Dolan–Moré performance ratios r_s = t_s / min over solvers of t, per scenario.

    The scenarios are those with a ``median_s`` timing row of any of `solvers`. A solver's time
    counts only where it solved the scenario (`solved`); elsewhere, and where it has no timing
    row, its ratio is inf (also when no solver solved the scenario).

    Returns
    -------
    DataFrame
        Columns ``family, scenario`` and one column of ratios per solver.
    """
    times = scenario_timing(frame)
    times = times[times["solver"].isin(solvers)]
    table = times.drop_duplicates(SCENARIO_KEY)[SCENARIO_KEY].reset_index(drop=True)
    for solver in solvers:
        mine = times[times["solver"] == solver][SCENARIO_KEY + ["seconds"]]
        ok = solved(frame, solver)
        merged = table.merge(mine, on=SCENARIO_KEY, how="left").merge(ok, on=SCENARIO_KEY, how="left")
        good = merged["solved"].fillna(False).astype(bool) & (merged["seconds"] > 0)
        table[solver] = np.where(good, merged["seconds"], np.inf)
    if table.empty:
        return table.assign(**{s: pd.Series(dtype=float) for s in solvers})
    best = table[list(solvers)].min(axis=1)
    for solver in solvers:
        # a scenario nobody solved gives every solver inf (inf / inf would be NaN)
        table[solver] = np.where(np.isfinite(best), table[solver] / best.where(np.isfinite(best), 1.0), np.inf)
    return table


def profile_curve(ratios: pd.DataFrame, solvers=PROFILE_SOLVERS) -> pd.DataFrame:
    """Fraction of scenarios with r_s ≤ tau, at tau = 1 and every finite ratio.

    Returns
    -------
    DataFrame
        Columns ``tau`` (increasing) and one fraction in [0, 1] per solver.
    """
    values = ratios[list(solvers)].to_numpy(dtype=float)
    taus = np.unique(np.concatenate([[1.0], values[np.isfinite(values)]]))
    curve = pd.DataFrame({"tau": taus})
    for solver in solvers:
        r = ratios[solver].to_numpy(dtype=float)
        curve[solver] = [float(np.mean(r <= tau)) if len(r) else math.nan for tau in taus]
    return curve


def _figure(size=(7.0, 4.5)):
    fig = Figure(figsize=size)
    FigureCanvasAgg(fig)  # the Agg canvas: no display, no pyplot state
    return fig, fig.add_subplot()


def _save(fig: Figure, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100, bbox_inches="tight", metadata={"Software": None})
    return path


def _no_data(ax, title: str) -> None:
    ax.set_title(title)
    ax.text(0.5, 0.5, NO_DATA, ha="center", va="center", transform=ax.transAxes, fontsize=14)
    ax.set_xticks([])
    ax.set_yticks([])


def plot_solve_time_vs_obstacles(frame: pd.DataFrame, path: Path) -> Path:
    """Median solve time per number of obstacles N, one line per solver and horizon K (colour:
    the solver, line style and marker: K), log y axis."""
    table = time_vs_obstacles(frame)
    table = table[table["median_s"] > 0]  # a log axis cannot show zero times
    fig, ax = _figure()
    title = "Median solve time vs number of obstacles, per horizon K"
    if table.empty:
        _no_data(ax, title)
        return _save(fig, path)
    order = _solver_order(table["solver"])
    horizons = sorted(table["K"].unique())
    markers = "osD^v<>"
    for solver in order:
        for j, K in enumerate(horizons):
            mine = table[(table["solver"] == solver) & (table["K"] == K)]
            if len(mine):
                ax.plot(mine["n_obstacles"], mine["median_s"], linestyle=PATH_STYLES[j % len(PATH_STYLES)],
                        marker=markers[j % len(markers)], color=_color(solver, order), label=f"{solver}, K = {K}")
    ax.set_yscale("log")
    ax.set_xlabel("number of obstacles N")
    ax.set_ylabel("median solve time (s)")
    ax.set_xticks(sorted(table["n_obstacles"].unique()))
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    return _save(fig, path)


def plot_performance_profile(frame: pd.DataFrame, path: Path, solvers=PROFILE_SOLVERS) -> Path:
    """Dolan–Moré performance profile (fraction with r_s ≤ tau vs tau, log2 x axis)."""
    ratios = performance_ratios(frame, solvers)
    fig, ax = _figure()
    title = "Performance profile (median solve time; solved = KKT check passed)"
    if ratios.empty:
        _no_data(ax, title)
        return _save(fig, path)
    curve = profile_curve(ratios, solvers)
    right = max(2.0, float(curve["tau"].max()) * 1.5)  # show where the last step ends
    for solver in solvers:
        taus = np.append(curve["tau"].to_numpy(), right)
        fractions = np.append(curve[solver].to_numpy(), curve[solver].iloc[-1])
        ax.step(taus, fractions, where="post", color=_color(solver, list(solvers)), label=solver)
    ax.set_xscale("log", base=2)
    ax.set_xlim(1.0, right)
    ax.set_ylim(0.0, 1.02)
    ax.set_xlabel("tau (time / best time)")
    ax.set_ylabel(f"fraction of {len(ratios)} scenarios with r_s ≤ tau")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right")
    return _save(fig, path)


def _positions(entry) -> np.ndarray | None:
    """The (K+1, n) states of one solver's ``{"x": rows}`` entry (positions first), or None if
    unusable or not finite."""
    try:
        x = np.asarray(entry["x"], dtype=float)
    except (KeyError, TypeError, ValueError):
        return None
    usable = x.ndim == 2 and x.shape[1] >= 2 and len(x) and np.all(np.isfinite(x[:, :2]))
    return x if usable else None  # a failed solve (NaN states) draws no path


def plot_trajectories(scenario, paths: dict[str, np.ndarray], path: Path) -> Path:
    """The vehicle path of each solver and the obstacles at k = 0, K/3, 2K/3, K.

    Parameters
    ----------
    scenario : ocp.Scenario
        The scenario solved; its obstacles are drawn as the solver predicts them (15):
        centre c(0) + w·k·T.
    paths : dict
        Solver name -> states, ndarray shape (K+1, n) (positions first; for a model with a
        heading, arrows show θ(k)).
    path : Path
        The PNG to write.
    """
    K, dt = scenario.horizon, scenario.dt
    ks = sorted({0, round(K / 3), round(2 * K / 3), K})
    alphas = np.linspace(0.2, 0.8, len(ks))  # earlier times fainter, as in the paper's figures
    fig, ax = _figure((8.0, 5.5))
    order = _solver_order(paths)
    points = [np.vstack([xy[:, :2] for xy in paths.values()])]
    for i, solver in enumerate(order):
        states, color = paths[solver], _color(solver, order)
        xy = states[:, :2]
        ax.plot(xy[:, 0], xy[:, 1], **path_style(i), marker=".", ms=4, color=color, label=solver)
        draw_headings(ax, states, scenario.model.heading_index, color)
        for k, alpha in zip(ks, alphas):
            if k < len(xy):
                ax.plot(xy[k, 0], xy[k, 1], "o", ms=max(4.0, 10.0 - 3.0 * i), color=color, alpha=alpha)
                if solver == order[0]:
                    ax.annotate(f"k={k}", xy[k], textcoords="offset points", xytext=(4, 6), fontsize=8)
    for obstacle in (o for o in scenario.obstacles if not o.is_wall):
        for k, alpha in zip(ks, alphas):
            centre = np.asarray(obstacle.center[:2]) + np.asarray(obstacle.velocity[:2]) * k * dt
            radii = np.asarray(obstacle.radii[:2])
            ax.add_patch(Ellipse(tuple(centre), 2 * radii[0], 2 * radii[1], facecolor="tab:red",
                                 edgecolor="darkred", alpha=alpha * 0.6))
            ax.text(*centre, str(k), ha="center", va="center", fontsize=7)
            points.append(np.array([centre - radii, centre + radii]))
    allp = np.vstack(points)
    margin = 1.0 + 0.05 * float(np.ptp(allp, axis=0).max())
    box = (allp[:, 0].min() - margin, allp[:, 0].max() + margin, allp[:, 1].min() - margin,
           allp[:, 1].max() + margin)
    for wall in (o for o in scenario.obstacles if o.is_wall):
        draw_wall(ax, wall.normal, wall.offset, box)
    ax.set_xlim(box[0], box[1])
    ax.set_ylim(box[2], box[3])
    ax.set_aspect("equal")
    ax.set_xlabel("x1")
    ax.set_ylabel("x2")
    ax.set_title(f"{scenario.name}: vehicle paths; obstacles (predicted) at k = {', '.join(map(str, ks))}")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    return _save(fig, path)


def _paper_scenario(name: str):
    """The bundled (paper) scenario `name`, or None when there is none of that name."""
    from ocp import load_bundled

    try:
        return load_bundled(name)
    except KeyError:
        return None


def plot_closed_loop_entry(name: str, entry: dict, plot_dir: Path) -> Path | None:
    """``closed_loop_<fig>.png`` for a closed-loop paper scenario ``cl-<fig>``: the true world is
    rebuilt from the bundled scenario (it is deterministic), the paths come from `entry`."""
    from closed_loop import ClosedLoopRun, World
    from closed_loop.figure import plot_closed_loop
    scenario = _paper_scenario(name.removeprefix("cl-"))
    if scenario is None:
        return None
    runs = []
    for solver, data in entry.get("runs", {}).items():
        x, u = np.asarray(data.get("x"), dtype=float), np.asarray(data.get("u"), dtype=float)
        if x.ndim != 2 or len(u) < 1 or len(x) != len(u) + 1 or not np.all(np.isfinite(x)):
            continue
        runs.append(ClosedLoopRun(scenario, solver, World(scenario, len(u)),
                                  scenario.closed_loop.replan_every, math.inf, x, u))
    if not runs:
        return None
    fig = {"fig1": "Fig. 1", "fig2a": "Fig. 2(a)", "fig2b": "Fig. 2(b)", "fig3": "Fig. 3"}.get(scenario.name, scenario.name)
    return plot_closed_loop(runs, plot_dir / f"closed_loop_{scenario.name}.png",
                            title=f"{fig} in closed loop ({scenario.name}): paths of both controllers, "
                                  f"true obstacles at the marked times")


def write_plots(frame: pd.DataFrame, plot_dir: Path, trajectories: dict | None = None) -> list[Path]:
    """Write every figure of the report into `plot_dir`.

    Parameters
    ----------
    frame : DataFrame
        The run's rows.
    plot_dir : Path
        Folder of the PNGs; created if missing.
    trajectories : dict, optional
        ``{scenario: {solver: {"x": K+1 state rows}}}``; scenarios that are not bundled paper
        scenarios, and entries without usable ``x``, are skipped.

    Returns
    -------
    list of Path
        ``trajectories_<scenario>.png`` (sorted by scenario), then ``solve_time_vs_obstacles.png``
        and ``performance_profile.png``.
    """
    plot_dir = Path(plot_dir)
    written = []
    for name in sorted(trajectories or {}):
        if isinstance(trajectories[name], dict) and trajectories[name].get("closed_loop"):
            path = plot_closed_loop_entry(name, trajectories[name], plot_dir)
            written += [path] if path is not None else []
            continue
        scenario = _paper_scenario(name)
        entries = trajectories[name] if isinstance(trajectories[name], dict) else {}
        paths = {solver: xy for solver, xy in ((s, _positions(e)) for s, e in entries.items()) if xy is not None}
        if scenario is not None and paths:
            written.append(plot_trajectories(scenario, paths, plot_dir / f"trajectories_{name}.png"))
    written.append(plot_solve_time_vs_obstacles(frame, plot_dir / "solve_time_vs_obstacles.png"))
    written.append(plot_performance_profile(frame, plot_dir / "performance_profile.png", solvers=roles(frame)))
    return written
