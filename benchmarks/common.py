"""What the benchmark groups share (the curve runner, the polygon and shapes groups, the
report), in one module below them all, so that none imports another for it: the result
files, a worker's peak memory and cold caches, a worker process with its time limit, the
machine's description."""

from __future__ import annotations

import datetime
import json
import os
import platform
import resource
import subprocess
import sys
from pathlib import Path

__all__ = ["DEFAULT_JSON", "POLYGON_JSON", "SHAPES_JSON", "clear_caches", "machine",
           "rss_mb", "spawn"]

DEFAULT_JSON = Path(__file__).parent / "results" / "latest.json"
POLYGON_JSON = DEFAULT_JSON.with_name("polygons.json")  # the polygon group's default
SHAPES_JSON = DEFAULT_JSON.with_name("shapes.json")  # the shapes group's default


def rss_mb() -> float:
    """Peak resident set size of this process, MB."""
    r = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return r / 1024 if sys.platform != "darwin" else r / 2**20


def clear_caches() -> None:
    """Empty the library's process-wide caches (root isolations, evaluators), so that
    repeated runs of a case measure the work of a fresh process, not cache hits."""
    from minkowski_exact.algebra import polys, real_algebraic

    for module in (polys, real_algebraic):
        clear = getattr(module, "clear_caches", None)
        if clear is not None:
            clear()


def spawn(args: list[str], timeout: float) -> tuple[dict | None, list[dict], str]:
    """Run a worker; (result or None, partial records, note)."""
    cmd = [sys.executable, "-m", "benchmarks", "--worker", *args]
    root = str(Path(__file__).resolve().parent.parent)
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, cwd=root)
        last = (proc.stderr.strip().splitlines() or ["?"])[-1]
        out, note = proc.stdout, "" if proc.returncode == 0 else last
    except subprocess.TimeoutExpired as exc:
        out = exc.stdout.decode() if isinstance(exc.stdout, bytes) else (exc.stdout or "")
        note = f"timeout ({timeout:.0f} s)"
    partial, result = [], None
    for line in out.splitlines():
        if line.startswith("PARTIAL "):
            partial.append(json.loads(line[8:]))
        elif line.startswith("RESULT "):
            result = json.loads(line[7:])
    return result, partial, note


def machine() -> dict:
    """The machine, Python and python-flint of a run."""
    import flint

    try:
        with open("/proc/cpuinfo") as fh:
            cpu = next((ln.split(":", 1)[1].strip() for ln in fh
                        if ln.startswith("model name")), platform.processor())
    except OSError:
        cpu = platform.processor()
    return {"platform": platform.platform(), "cpu": cpu, "cpu_count": os.cpu_count(),
            "python": platform.python_version(), "python_flint": flint.__version__,
            "date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
            "memory_measure": "resource.getrusage(RUSAGE_SELF).ru_maxrss of the worker process"}
