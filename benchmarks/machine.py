"""The machine and software a benchmark ran on: CPU model, cores, Python and library versions."""
from __future__ import annotations

import os
import platform
import re
import sys
from importlib import metadata
from pathlib import Path


def cpu_model(cpuinfo: str | None = None) -> str:
    """The first ``model name`` of /proc/cpuinfo (or of the text given), else platform's guess."""
    if cpuinfo is None:
        try:
            cpuinfo = Path("/proc/cpuinfo").read_text()
        except OSError:
            cpuinfo = ""
    match = re.search(r"^model name\s*:\s*(.+)$", cpuinfo, flags=re.MULTILINE)
    return match.group(1).strip() if match else (platform.processor() or "unknown")


def ipopt_version() -> str:
    """IPOPT's version, from the versioned libipopt shipped inside the casadi package."""
    try:
        import casadi
    except ImportError:
        return "unknown"
    for lib in sorted(Path(casadi.__file__).parent.glob("libipopt*.so.*")):
        match = re.search(r"libipopt[^/]*\.so\.(\d+\.\d+\.\d+)$", lib.name)
        if match:
            return match.group(1)
    return "unknown"


def _version(package: str) -> str:
    try:
        return metadata.version(package)
    except metadata.PackageNotFoundError:
        return "not installed"


def describe() -> dict[str, str]:
    """Key-value description of this machine for the report (all values are strings)."""
    cores = os.cpu_count() or 0
    try:
        usable = len(os.sched_getaffinity(0))
    except AttributeError:
        usable = cores
    info = {
        "cpu": cpu_model(),
        "logical_cores": str(cores),
        "usable_cores": str(usable),
        "os": f"{platform.system()} {platform.release()}",
        "python": sys.version.split()[0],
    }
    for package in ("numpy", "numba", "llvmlite", "scipy", "casadi", "matplotlib"):
        info[package] = _version(package)
    info["ipopt"] = ipopt_version()
    return info
