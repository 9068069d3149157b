"""Log-log plots of the scaling sweeps (matplotlib, Agg backend), from the scaling rows only."""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COLORS = {"paper": "tab:blue", "ipopt": "tab:orange", "lbfgsb": "tab:green"}
LABELS = {"paper": "paper solver", "ipopt": "IPOPT", "lbfgsb": "L-BFGS-B"}
PANELS = (("time", "median_s", 1e3, "median solve time (ms)"), ("iterations", "nit", 1.0, "iterations"))


def scaling_plot(rows: list[dict], fits: list[dict], sweep: str, path: Path) -> Path:
    """Median over seeds (markers), the seeds' range (bars) and the fitted power law (line) of
    time and iterations against K or N (`sweep`), per solver."""
    mine = [r for r in rows if r["sweep"] == sweep]
    solvers = sorted({r["solver"] for r in mine}, key=list(COLORS).index)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, (quantity, column, scale, ylabel) in zip(axes, PANELS):
        for solver in solvers:
            pts = sorted({r[sweep] for r in mine if r["solver"] == solver})
            vals = [np.array([r[column] for r in mine if r["solver"] == solver and r[sweep] == x], dtype=float) * scale
                    for x in pts]
            med = np.array([np.median(v) for v in vals])
            lo = med - np.array([v.min() for v in vals])
            hi = np.array([v.max() for v in vals]) - med
            fit = next((f for f in fits if f["sweep"] == sweep and f["solver"] == solver
                        and f["quantity"] == quantity), None)
            label = LABELS.get(solver, solver)
            if fit is not None and np.isfinite(fit["exponent"]):
                label += f" (exponent {fit['exponent']:.2f})"
                xx = np.geomspace(min(pts), max(pts), 50)
                ax.plot(xx, fit["prefactor"] * xx ** fit["exponent"] * scale, color=COLORS.get(solver), lw=1, alpha=0.6)
            ax.errorbar(pts, med, yerr=[lo, hi], fmt="o", color=COLORS.get(solver), capsize=3, label=label)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("horizon K" if sweep == "K" else "obstacles N")
        ax.set_ylabel(ylabel)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fixed = next((f["fixed"] for f in fits if f["sweep"] == sweep), "")
    fig.suptitle(f"Scaling with {'K' if sweep == 'K' else 'N'} ({fixed}; median and range over seeds)")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path
