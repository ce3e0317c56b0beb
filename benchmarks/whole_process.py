"""The star's ``graph --json`` as a whole process beside CGAL's whole ``ca`` process.

A user who runs the command pays for the interpreter, the imports and the output too, so
this group times whole processes, not the in-process pipeline of :mod:`benchmarks.runner`:
``python -m minkowski_exact.cli graph <the star> --json`` (paper Example 1: the unit
circle ⊕ (t, t⁴) in the window [-1/4, 1/4] × [3/4, 5/4]) against the project's CGAL peer
(:mod:`benchmarks.peers`, ``curve_topology_core <F> ca``: ``Curve_analysis_2`` of the
star's implicit envelope F of degree 14, read from a file). The two are run in turn,
``--repeat`` rounds, so that the machine's load falls on both alike; each run's CPU time
(user + system, from ``os.wait4``) and wall time are kept, and the medians and their
ratio printed and written to ``benchmarks/results/whole_process.json``.

    python -m benchmarks.whole_process --repeat 9
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from benchmarks import peers
from minkowski_exact import minkowski_sum

STAR = ("cos(t), sin(t)", "t, t**4", ("-1/4", "1/4", "3/4", "5/4"))
RESULTS = Path(__file__).resolve().parent / "results" / "whole_process.json"


def timed(argv: list[str]) -> tuple[float, float]:
    """(CPU s of the process and its children, wall s) of one run of ``argv``; a failing
    run raises."""
    start = time.perf_counter()
    proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    proc.returncode = os.waitstatus_to_exitcode(status)
    assert proc.stderr is not None
    err = proc.stderr.read().decode(errors="replace")
    proc.stderr.close()
    if proc.returncode != 0:
        raise RuntimeError(f"{argv[0]} exited {proc.returncode}: {err.strip()[-200:]}")
    return usage.ru_utime + usage.ru_stime, wall


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=9, help="rounds (default 9)")
    args = parser.parse_args(argv)
    bindir, note = peers.build()
    print(note, file=sys.stderr)
    if bindir is None:
        return 1
    a, b, window = STAR
    ours = [sys.executable, "-m", "minkowski_exact.cli", "graph", a, b, "--window", *window,
            "--json"]
    with tempfile.TemporaryDirectory() as tmp:
        poly = Path(tmp) / "star.txt"
        peers.write_poly(minkowski_sum(a, b, window).implicit_equation(), poly,
                         "the star's implicit envelope (degree 14)")
        theirs = [str(bindir / peers.BINARY), str(poly), "ca", "--quiet"]
        runs: dict[str, list[tuple[float, float]]] = {"ours": [], "cgal_ca": []}
        for k in range(args.repeat):
            runs["ours"].append(timed(ours))
            runs["cgal_ca"].append(timed(theirs))
            print(f"round {k + 1} of {args.repeat}: ours {runs['ours'][-1][0]:.3f} s CPU, "
                  f"CGAL {runs['cgal_ca'][-1][0]:.3f} s CPU", file=sys.stderr)
    medians = {name: {"cpu_s": statistics.median(c for c, _ in rs),
                      "wall_s": statistics.median(w for _, w in rs)}
               for name, rs in runs.items()}
    record = {
        "python": platform.python_version(),
        "rounds": args.repeat,
        "load_average": os.getloadavg(),
        "medians": medians,
        "cpu_ratio": medians["ours"]["cpu_s"] / medians["cgal_ca"]["cpu_s"],
        "wall_ratio": medians["ours"]["wall_s"] / medians["cgal_ca"]["wall_s"],
        "runs": runs,
    }
    RESULTS.write_text(json.dumps(record, indent=1) + "\n")
    print(f"star graph --json: ours {medians['ours']['cpu_s']:.3f} s CPU, CGAL ca "
          f"{medians['cgal_ca']['cpu_s']:.3f} s CPU: {record['cpu_ratio']:.2f}× "
          f"(wall {record['wall_ratio']:.2f}×); {RESULTS}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
