"""The Python API of a verification run (SPEC §8): `run_suite` for a notebook or a script.

It runs exactly what ``ocp-verify gate`` runs — the same tasks, executor, store, best-known
cache and gap policy — and returns the rows as a DataFrame with the verdict::

    from verification import run_suite
    result = run_suite("paper", solvers=["paper"], reference="ipopt", jobs=2)
    result.passed, result.rows.query("check == 'optimality_gap'"), print(result.summary())
"""
from __future__ import annotations

import argparse
import contextlib
import re
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd


@dataclass
class SuiteResult:
    """The rows of one run and its verdict.

    Attributes
    ----------
    rows : DataFrame
        Every row (`verification.rows.COLUMNS`), of every audited solver, in task order.
    missing_chunks : int
        Chunks not run (``max_chunks``): an incomplete run passes nothing.
    folders : dict
        Audited solver -> its output folder (rows, reports, store), when `out` was given.
    settings : list of str
        The judging settings of the run's ``config`` that are not the defaults (empty without
        one): `passed` is the verdict under them, and `summary` says so (audit 24).
    """

    rows: pd.DataFrame
    missing_chunks: int = 0
    folders: dict = field(default_factory=dict)
    settings: list = field(default_factory=list)

    @property
    def passed(self) -> bool:
        """The gate's verdict: no row fails it (`policy.gate_failures`) and nothing is missing."""
        from .policy import gate_failures
        return not gate_failures(self.rows).any() and not self.missing_chunks

    def summary(self) -> str:
        """The verdict lines the reports start with (with the line on non-default settings)."""
        from .report import settings_line, verdict_lines
        return "\n".join(verdict_lines(self.rows, self.missing_chunks)
                         + ([settings_line(self.settings)] if self.settings else []))


NAME_MAX = 255   # bytes of one file or folder name (Linux, macOS)


def slug(solver: str) -> str:
    """A folder name for a solver name (``pkg.mod:fn`` -> ``pkg.mod_fn``); UsageError when it is
    longer than a file system allows (audit 23: found after the first solver's whole sweep, it
    was an internal error)."""
    name = re.sub(r"[^A-Za-z0-9_.-]+", "_", solver)
    if len(name) > NAME_MAX:
        from .validate import UsageError
        raise UsageError(f"--solver {solver[:60]}…: its folder name would be {len(name)} bytes, more than a file "
                         f"system allows ({NAME_MAX}); name the solver shorter (MODULE:ATTR)")
    return name


def namespace(suite: str = "default", out=None, jobs: int = 1, reference: str = "ipopt", families=None,
              seed: int = 0, config=None, executor: str = "local", scheduler=None, chunk_size: int | None = None,
              max_chunks=None, resume: bool = False, connect_timeout: float = 10.0,
              plots: bool = True) -> argparse.Namespace:
    """The argument namespace of a suite command, as the CLI's parser builds it."""
    from .executors import DEFAULT_CHUNK_SIZE
    chunk_size = DEFAULT_CHUNK_SIZE if chunk_size is None else chunk_size
    return argparse.Namespace(suite=suite, out=str(out), jobs=jobs, reference=reference, family=families, seed=seed,
                              config=None if config is None else str(config), executor=executor,
                              scheduler=scheduler, chunk_size=chunk_size, max_chunks=max_chunks, resume=resume,
                              connect_timeout=connect_timeout, junit=None, no_plots=not plots)


def run_suite(suite: str = "default", solvers=("paper",), reference: str = "ipopt", jobs: int = 1,
              out=None, **options) -> SuiteResult:
    """Verify each of `solvers` (built-in names or ``MODULE:ATTR`` plugins) on `suite` against
    `reference`, as ``ocp-verify gate``/``audit`` would.

    Parameters
    ----------
    out : path or None
        Where the runs are written: with one solver, `out` itself; with several,
        ``out/<solver>/``. None: a temporary folder, removed afterwards.
    options
        ``families``, ``seed``, ``config`` (a TOML path), ``executor``, ``scheduler``,
        ``chunk_size``, ``max_chunks``, ``resume`` — the CLI's options of the same names —
        and ``plots`` (default: whether `out` is given; the PNGs of a temporary folder are
        never seen).

    Raises
    ------
    verification.validate.UsageError, ocp.ScenarioError
        A bad argument (unknown suite, family or reference, bad config), with the CLI's message.
    """
    from .rows import read_rows
    from .sweep import judging_settings, sweep
    from .validate import UsageError
    solvers = [solvers] if isinstance(solvers, str) else list(solvers)
    with contextlib.ExitStack() as stack:
        base = Path(out) if out is not None else Path(stack.enter_context(tempfile.TemporaryDirectory()))
        frames, folders, missing = [], {}, 0
        options.setdefault("plots", out is not None)
        named = {solver: base if len(solvers) == 1 else base / slug(solver) for solver in solvers}   # before any sweep
        folders_of = list(named.values())
        if len(set(folders_of)) < len(solvers):   # a repeated name, or two names of one folder: one run overwritten
            raise UsageError(f"solvers {solvers} would share a folder in {base} ({[f.name for f in folders_of]}); "
                             "name each solver once, and so that their folders differ")
        settings = []
        for solver, folder in named.items():
            args = namespace(suite, folder, jobs, reference, **options)
            _, _, gone = sweep(args, solver)
            settings = judging_settings(args)   # the config the sweep judged with (`loaded_config`)
            frames.append(read_rows(folder))   # the rows as saved: what the CLI's results.csv holds
            missing += gone
            if out is not None:
                folders[solver] = folder
        rows = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()
    return SuiteResult(rows=rows, missing_chunks=missing, folders=folders, settings=settings)
