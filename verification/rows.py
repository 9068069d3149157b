"""The one flat row format every measurement becomes (STYLE habit 7), and its CSV/Parquet files.

Tables, plots, the gate and JUnit XML are all built from these rows, never from logs. One row is
one quantity of one check for one solver on one scenario; a check passes when all its rows pass.
"""
from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

# Column order of results.csv. Timing columns are the only ones that differ between two runs of
# the same suite on the same code (see TIMING_COLUMNS).
COLUMNS = [
    "suite", "family", "scenario", "index", "model", "mission", "p", "K", "n_obstacles",
    "solver", "check", "quantity", "value", "tolerance", "passed", "status", "detail",
    "cost", "nit", "solve_time_s", "setup_time_s",
    "git_rev", "versions", "machine",
]
TIMING_COLUMNS = ["solve_time_s", "setup_time_s"]
# value of timing-check rows is a time as well
TIMING_CHECKS = ["timing", "closed_loop_timing"]

CHECKS = ["consistency", "kkt_paper", "kkt_ipopt", "second_order", "agreement", "global_convex", "best_known",
          "optimality_gap", "timing", "closed_loop_safety", "closed_loop_timing", "closed_loop_agreement",
          "closed_loop_gap", "gap_policy"]
AGREEMENT_CLASSES = ["agree", "distinct_local_minima", "paper_failed", "ipopt_failed", "both_failed"]


def make_row(scenario_info: dict, *, solver: str, check: str, quantity: str, value: float,
             tolerance: float, passed: bool, status: str = "", detail: str = "", cost: float = math.nan,
             nit: int = -1, solve_time_s: float = math.nan, setup_time_s: float = math.nan) -> dict:
    """One row; `scenario_info` carries the scenario and provenance columns."""
    row = dict(scenario_info)
    row.update(solver=solver, check=check, quantity=quantity, value=float(value),
               tolerance=float(tolerance), passed=bool(passed), status=status, detail=detail,
               cost=float(cost), nit=int(nit), solve_time_s=float(solve_time_s),
               setup_time_s=float(setup_time_s))
    return row


def to_frame(rows: list[dict]) -> pd.DataFrame:
    """Rows as a DataFrame with the standard column order."""
    frame = pd.DataFrame(rows, columns=COLUMNS)
    return frame.astype({"passed": bool})


def write_rows(frame: pd.DataFrame, out_dir: Path) -> list[Path]:
    """results.csv (and results.parquet when a Parquet engine is installed) in `out_dir`."""
    out_dir.mkdir(parents=True, exist_ok=True)
    written = [out_dir / "results.csv"]
    frame.to_csv(written[0], index=False)
    try:
        frame.to_parquet(out_dir / "results.parquet", index=False)
        written.append(out_dir / "results.parquet")
    except ImportError:
        pass  # Parquet is optional: pyarrow/fastparquet are not dependencies
    return written


def read_rows(path: Path) -> pd.DataFrame:
    """Rows saved by `write_rows` (a results.csv/.parquet file or the folder holding it)."""
    path = Path(path)
    if path.is_dir():
        path = path / "results.csv"
    if not path.is_file():
        raise FileNotFoundError(f"no saved rows at {path}")
    if path.suffix == ".parquet":
        frame = pd.read_parquet(path)
    else:  # text columns stay text even when every cell is empty
        frame = pd.read_csv(path, keep_default_na=False, na_values=[""],
                            dtype={"status": str, "detail": str, "check": str, "solver": str})
    missing = [c for c in COLUMNS if c not in frame.columns]
    if missing:
        raise ValueError(f"{path}: not a results file, columns missing: {missing}")
    frame["detail"] = frame["detail"].fillna("").astype(str)
    frame["status"] = frame["status"].fillna("").astype(str)
    return frame[COLUMNS].astype({"passed": bool})
