"""Files of a closed-loop run: the trajectory as CSV, the metrics as JSON, and the figure."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd

from .controller import ClosedLoopRun
from .figure import plot_closed_loop
from .metrics import metrics


def trajectory_frame(run: ClosedLoopRun) -> pd.DataFrame:
    """One row per time k = 0…S: true state, applied control u(k) (empty at k = S), the plan made
    at k (status, iterations, solve time, fallback), and each obstacle's true position and gamma."""
    s, p = run.scenario, run.scenario.p
    n, m = s.state_dim, s.control_dim
    plans = {plan.k: plan for plan in run.plans}
    state_labels = s.model.state_labels(p)
    rows = []
    for k in range(run.steps + 1):
        row = {"k": k, "t": k * s.dt}
        row.update({f"x{i + 1}": run.x[k, i] for i in range(p)})
        row.update({name: run.x[k, i] for i, name in enumerate(state_labels, start=p)})
        row.update({f"u{i + 1}": run.u[k, i] if k < run.steps else math.nan for i in range(m)})
        plan = plans.get(k)
        row.update(replanned=plan is not None, status=plan.status if plan else "",
                   nit=plan.nit if plan else None, solve_time_s=plan.solve_time_s if plan else math.nan,
                   fallback=plan.fallback if plan else None)
        gammas = run.world.gamma(k, run.x[k, :p])
        for j, o in enumerate(s.obstacles):
            if not o.is_wall:
                row.update({f"obs{j}_x{i + 1}": run.world.positions[k, j, i] for i in range(p)})
            row[f"obs{j}_gamma"] = gammas[j]
        rows.append(row)
    frame = pd.DataFrame(rows)
    frame["nit"] = frame["nit"].astype("Int64")  # empty, not NaN, between re-plannings
    return frame


def _json_ready(value):
    """NaN and inf become null (strict JSON); numpy scalars become Python numbers."""
    if isinstance(value, dict):
        return {k: _json_ready(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_ready(v) for v in value]
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else None
    return value


NAME_MAX = 255   # bytes of one file name (Linux, macOS)


def run_stem(scenario_name: str, solver: str) -> str:
    """``<scenario>-<solver>``, the stem of a run's files; ValueError when its longest file name
    (``…-trajectory.csv``) would exceed `NAME_MAX` bytes (a long MODULE:ATTR failed after the
    whole closed-loop run, review of audit 23)."""
    stem = f"{scenario_name}-{solver.replace(':', '_')}"
    if len(f"{stem}-trajectory.csv".encode()) > NAME_MAX:
        raise ValueError(f"--solver {solver[:60]}…: the file names of its run would exceed {NAME_MAX} bytes; "
                         "name the solver shorter")
    return stem


def write_run(runs: list[ClosedLoopRun], out_dir, *, plot: bool = True) -> list[Path]:
    """Write ``<scenario>-<solver>-trajectory.csv`` and ``-metrics.json`` per run, and one figure
    ``<scenario>-closed-loop.png`` with every run's path; return the paths written."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for run in runs:
        stem = run_stem(run.scenario.name, run.solver)
        csv = out / f"{stem}-trajectory.csv"
        trajectory_frame(run).to_csv(csv, index=False)
        js = out / f"{stem}-metrics.json"
        js.write_text(json.dumps(_json_ready(metrics(run)), indent=2) + "\n")
        written += [csv, js]
    if plot and runs:
        written.append(plot_closed_loop(runs, out / f"{runs[0].scenario.name}-closed-loop.png"))
    return written
