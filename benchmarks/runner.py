# ruff: noqa: E501
"""``python -m benchmarks [--case NAME ...] [--json OUT.json] [--repeat N] [--timeout S]``.

Per case, in a fresh subprocess with a time limit (``--timeout``, default 120 s, for all
repeats of the case; a slow case is killed and reported, it cannot hang the run):

* ``elimination_s`` = ``s.implicit_equation()`` on a fresh ``minkowski_sum(...)`` object;
* ``points_s`` = ``s.characteristic_points()``; ``sweep_s`` = ``s.sweep.arcs`` + ``s.graph()``;
* ``degrees_s`` = ``s.faces()``; ``approx_s`` = boundary polylines
  ``[approximate_arc(s.sweep, a, 1e-6) for a in s.boundary()]``;
* ``total_s`` = construction → face degrees of the same fresh object (each stage is timed
  after the earlier ones were computed — cached properties — so the stages up to degrees
  add up to about the total; approximation is not in the total); ``total_cpu_s`` the same
  span in CPU time of the worker (``time.process_time``: far less noisy than wall time on
  a shared machine), ``load_average`` the 1/5/15-minute load when the case finished.

Each figure is the median over ``--repeat`` runs (default 5), each run on a fresh object in
the same worker process with the library's caches emptied first (root isolations and
evaluators are cached process-wide; the first run also includes any warm-up,
``first_total_s``).
Peak memory is ``resource.getrusage(RUSAGE_SELF).ru_maxrss`` of the worker process (peak
resident set size, interpreter and imports included; ``rss_after_import_mb`` is the
baseline). Library errors (NonGenericError, WindowError, PrecisionCapError, ...) are
reported by name. Peers: see ``peers.py`` (CGAL), ``sympy_pipeline.py``, ``polygonal.py``.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from fractions import Fraction
from pathlib import Path

from benchmarks import peers
from benchmarks.cases import Case, get_cases
from benchmarks.common import (
    DEFAULT_JSON,
    POLYGON_JSON,
    SHAPES_JSON,
    clear_caches,
    machine,
    rss_mb,
    spawn,
)

STAGES = ("elimination_s", "points_s", "sweep_s", "degrees_s", "approx_s")
#: per group: (runs per case, seconds per case) when --repeat / --timeout are not given
GROUP_DEFAULTS = {"curves": (5, 120.0), "polygons": (5, 120.0), "shapes": (3, 600.0),
                  "strokes": (1, 600.0)}


# ----------------------------------------------------------------- workers (in-process)
class _ApproxTimeout(Exception):
    pass


def _alarm(signum, frame):
    raise _ApproxTimeout


def run_ours(case: Case, repeat: int, poly_out: str | None = None, emit=None,
             approx_tol: float | None = 1e-6, approx_limit: float = 30.0) -> dict:
    """Time our pipeline on ``case`` ``repeat`` times (fresh object each time).

    The approximation stage gets ``approx_limit`` seconds per run (signal.alarm, main
    thread only); past it the stage is reported as timed out and skipped on later runs.
    ``approx_tol=None`` skips it."""
    import signal

    from minkowski_exact import minkowski_sum
    from minkowski_exact.approximate import approximate_arc
    from minkowski_exact.errors import MinkowskiError

    base = rss_mb()
    runs: list[dict] = []
    info: dict = {}
    for k in range(repeat):
        r: dict = {}
        clear_caches()  # every run is cold: no root isolation or evaluator left from the last
        t_start = time.perf_counter()
        cpu_start = time.process_time()
        try:
            s = minkowski_sum(case.a, case.b, case.window)
            t = time.perf_counter()
            F = s.implicit_equation()
            r["elimination_s"] = time.perf_counter() - t
            if k == 0 and poly_out:
                # Written before the rest of the pipeline: CGAL runs on it even if we time out.
                peers.write_poly(F, Path(poly_out), f"{case.name}: implicit envelope of {case.note}")
            t = time.perf_counter()
            pts = s.characteristic_points()
            r["points_s"] = time.perf_counter() - t
            t = time.perf_counter()
            arcs = s.sweep.arcs
            s.graph()
            r["sweep_s"] = time.perf_counter() - t
            t = time.perf_counter()
            faces = s.faces()
            t_end = time.perf_counter()
            r["degrees_s"] = t_end - t
            r["total_s"] = t_end - t_start
            # CPU time of the worker: on a shared machine far less noisy than wall time.
            r["total_cpu_s"] = time.process_time() - cpu_start
            if emit:
                emit({"run": k, **r})
            lines = []
            if approx_tol is not None:
                old = signal.signal(signal.SIGALRM, _alarm)
                signal.alarm(max(1, int(approx_limit)))
                t = time.perf_counter()
                try:
                    lines = [approximate_arc(s.sweep, a, approx_tol) for a in s.boundary()]
                    r["approx_s"] = time.perf_counter() - t
                except _ApproxTimeout:
                    info["approx_timeout_s"] = approx_limit
                    approx_tol = None
                finally:
                    signal.alarm(0)
                    signal.signal(signal.SIGALRM, old)
        except MinkowskiError as exc:
            return {"status": "error", "error": type(exc).__name__, "message": str(exc)[:300],
                    "after_s": time.perf_counter() - t_start, "runs": runs, "peak_rss_mb": rss_mb()}
        runs.append(r)
        if k == 0 and "F_total_degree" not in info:
            inside = [f for f in faces if f.sample is not None and f.degree is not None]
            info.update({
                "F_total_degree": int(F.total_degree()), "F_terms": len(F.to_dict()),
                "points": len(pts), "arcs": len(arcs), "faces": len(faces) - 1,
                "face_degrees": sorted(f.degree for f in inside),
                "boundary_arcs": len(lines),
                "polyline_knots": sum(len(pl.points) for pl in lines),
                "face_samples": [[float(Fraction(str(f.sample[0]))), float(Fraction(str(f.sample[1]))),
                                  f.degree] for f in inside],
                "positive_components": _positive_components(s),
            })
        if emit:
            emit({"run": k, **r})
    out = {"status": "ok", **info, "runs": len(runs), "first_total_s": runs[0]["total_s"]}
    for key in (*STAGES, "total_s", "total_cpu_s"):
        vals = [r[key] for r in runs if key in r]
        out[key] = statistics.median(vals) if vals else None
    out["load_average"] = list(os.getloadavg())
    out["approx_tol"] = approx_tol if "approx_timeout_s" not in info else None
    out["peak_rss_mb"] = rss_mb()
    out["rss_after_import_mb"] = base
    return out


def _positive_components(s) -> int:
    """Components of the union of faces of non-zero degree (joined across internal arcs)."""
    regions = s.degrees.regions()
    return len({regions[f.id] for f in s.faces() if f.degree})


def run_sympy(case: Case, repeat: int, budget: float, emit) -> dict:
    from benchmarks import sympy_pipeline

    runs = []
    t0 = time.perf_counter()
    for _ in range(repeat):
        el, iso, counts = sympy_pipeline.run_once(case.sympy, case.window)
        runs.append((el, iso))
        emit({"elimination_s": el, "isolation_s": iso, "counts": counts})
        if time.perf_counter() - t0 > budget:
            break
    return {"status": "ok", "runs": len(runs), "counts": counts,
            "elimination_s": statistics.median(r[0] for r in runs),
            "isolation_s": statistics.median(r[1] for r in runs)}


def _sympy_worker(name: str, repeat: int, emit) -> dict:
    case = get_cases([name])[0]
    return run_sympy(case, repeat, 60.0, emit)


# ----------------------------------------------------------------- orchestration
def bench_case(case: Case, args, cgal_dir: Path | None, workdir: Path) -> dict:
    rec: dict = {"name": case.name, "a": case.a, "b": case.b, "window": case.window, "note": case.note}
    poly = workdir / f"{case.name}.txt"
    result, partial, note = spawn(["ours", case.name, str(args.repeat), str(poly),
                                    str(args.approx_tol), str(args.approx_timeout)], args.timeout)
    if result is None:
        partial = list({p["run"]: p for p in partial}.values())  # last record of each run
        result = {"status": "timeout" if "timeout" in note else "crash", "error": note,
                  "completed_runs": len(partial)}
        if partial:
            for key in (*STAGES, "total_s"):
                vals = [p[key] for p in partial if key in p]
                if vals:
                    result[key] = statistics.median(vals)
    rec["ours"] = result
    if cgal_dir is not None and poly.exists() and not args.no_cgal:
        rec["cgal"] = peers.run(cgal_dir, poly, args.peer_repeat or args.repeat, args.timeout)
        ca = rec["cgal"].get("ca", {}).get("median_s")
        if ca and result.get("total_s"):
            rec["cgal"]["ratio_total_vs_ca"] = result["total_s"] / ca
            rec["cgal"]["ratio_points_sweep_vs_ca"] = (result["points_s"] + result["sweep_s"]) / ca
    if case.sympy and not args.no_sympy:
        res, part, note = spawn(["sympy", case.name, str(args.repeat)], args.sympy_timeout)
        if res is None:
            res = {"status": "timeout" if "timeout" in note else "crash", "error": note}
            if part:
                res["elimination_s"] = part[0]["elimination_s"]
        elif res.get("elimination_s") and result.get("elimination_s"):
            res["ratio_elimination"] = res["elimination_s"] / result["elimination_s"]
            res["ratio_isolation_vs_points"] = res["isolation_s"] / result["points_s"]
        rec["sympy"] = res
    if case.sample and not args.no_polygonal and result.get("status") == "ok":
        rec["polygonal"] = _polygonal(case, result)
    return rec


def _polygonal(case: Case, ours: dict) -> dict:
    from benchmarks import polygonal

    if polygonal.shapely is None:
        return {"status": "skipped", "note": "shapely not installed (pip install shapely)"}
    window = tuple(float(Fraction(w)) for w in case.window)
    rows = []
    for dt in polygonal.STEPS:
        r = polygonal.run(case.sample, window, dt, ours["face_samples"])
        r["topology_right"] = (r["faces_wrong_degree"] == 0
                               and r["components"] == ours["positive_components"])
        rows.append(r)
    return {"status": "ok", "steps": rows}


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["--worker"]:
        return _worker_main(argv[1:])
    ap = argparse.ArgumentParser(prog="python -m benchmarks", description=__doc__.split("\n")[0])
    ap.add_argument("--group", choices=tuple(GROUP_DEFAULTS), default="curves",
                    help="curves (default): curve pairs beside CGAL's curve analysis; polygons: "
                         "filled polygon sums beside CGAL's minkowski_sum_2; shapes: n-gon ⊕ "
                         "circle beside CGAL's approximated_offset_2, and glyph contours; "
                         "strokes: glyph tubes beside Skia's stroker")
    ap.add_argument("--case", nargs="+", action="extend", help="case names (default: all)")
    ap.add_argument("--json", type=Path, default=DEFAULT_JSON, help=f"output (default {DEFAULT_JSON})")
    ap.add_argument("--repeat", type=int, default=None,
                    help="runs per case (median; default 5, shapes 3)")
    ap.add_argument("--timeout", type=float, default=None,
                    help="seconds per case (default 120, shapes 600)")
    ap.add_argument("--peer-repeat", type=int, default=None,
                    help="runs of the CGAL peer per mode (default: --repeat; its slow cases "
                         "take minutes per run)")
    ap.add_argument("--sympy-timeout", type=float, default=120, help="seconds for the SymPy peer")
    ap.add_argument("--approx-tol", default="1e-6", help="approximation tolerance or 'none'")
    ap.add_argument("--approx-timeout", type=float, default=30,
                    help="seconds per run for the approximation stage (default 30)")
    ap.add_argument("--no-cgal", action="store_true")
    ap.add_argument("--no-sympy", action="store_true")
    ap.add_argument("--no-polygonal", action="store_true")
    ap.add_argument("--list", action="store_true", help="list the cases and exit")
    ap.add_argument("--large", action="store_true",
                    help="shapes: the n-gons 200 and 400 too (minutes each)")
    ap.add_argument("--all-glyphs", action="store_true",
                    help="shapes, strokes: every contour (glyph) of the 62 digits and letters "
                         "(default: o e S 8; strokes o e S 8 a)")
    args = ap.parse_args(argv)
    repeat, timeout = GROUP_DEFAULTS[args.group]
    args.repeat = args.repeat or repeat
    args.timeout = args.timeout or timeout
    if args.group == "polygons":
        return _polygons_main(args)
    if args.group == "strokes":
        from benchmarks import strokes

        if args.json == DEFAULT_JSON:
            args.json = DEFAULT_JSON.parent / "strokes.json"
        return strokes.main(args)
    if args.group == "shapes":
        from benchmarks import shapes

        if args.json == DEFAULT_JSON:  # the curve group's results stay
            args.json = SHAPES_JSON
        return shapes.main(args)
    cases = get_cases(args.case)
    if args.list:
        for c in cases:
            print(f"{c.name:16} {c.note}")
        return 0
    notes = []
    cgal_dir = None
    if not args.no_cgal:
        cgal_dir, note = peers.build()
        notes.append(note)
        print(note, file=sys.stderr)
    workdir = peers.CACHE / "inputs"
    workdir.mkdir(parents=True, exist_ok=True)
    doc = {"machine": machine(), "repeat": args.repeat,
           "peer_repeat": args.peer_repeat or args.repeat, "timeout_s": args.timeout,
           "notes": notes, "cases": []}
    for case in cases:
        print(f"... {case.name}", file=sys.stderr, flush=True)
        doc["cases"].append(bench_case(case, args, cgal_dir, workdir))
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(doc, indent=1) + "\n")
    from benchmarks.report import print_report

    print_report(doc)
    print(f"JSON written to {args.json}")
    return 0


def _polygons_main(args) -> int:
    """The polygon group: ours and CGAL's minkowski_sum_2 per case, in the same run."""
    from benchmarks import polygon_sums

    cases = polygon_sums.get_polygon_cases(args.case)
    if args.list:
        for c in cases:
            print(f"{c.name:16} {c.note}")
        return 0
    cgal_dir, note = (None, "CGAL peer skipped (--no-cgal)") if args.no_cgal else peers.build()
    print(note, file=sys.stderr)
    workdir = peers.CACHE / "inputs"
    workdir.mkdir(parents=True, exist_ok=True)
    doc = {"machine": machine(), "repeat": args.repeat, "timeout_s": args.timeout,
           "notes": [note], "polygon_cases": []}
    if args.json == DEFAULT_JSON:  # the curve group's results stay
        args.json = POLYGON_JSON
    for case in cases:
        print(f"... {case.name}", file=sys.stderr, flush=True)
        result, _, failure = spawn(["polygon", case.name, str(args.repeat)], args.timeout)
        if result is None:
            result = {"status": "timeout" if "timeout" in failure else "crash", "error": failure}
        rec = {"name": case.name, "note": case.note,
               "vertices": [sum(map(len, case.contours)), len(case.b)], "ours": result}
        if cgal_dir is not None:
            rec["cgal"] = polygon_sums.run_cgal(cgal_dir / peers.POLYGON_BINARY, case, workdir,
                                                args.peer_repeat or args.repeat, args.timeout)
            rec["compare"] = polygon_sums.compare(result, rec["cgal"])
        doc["polygon_cases"].append(rec)
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(doc, indent=1) + "\n")
    polygon_sums.print_polygon_report(doc)
    print(f"JSON written to {args.json}")
    return 0


def _worker_main(argv: list[str]) -> int:
    kind, name, repeat = argv[0], argv[1], int(argv[2])

    def emit(obj):
        print("PARTIAL " + json.dumps(obj), flush=True)

    if kind == "ours":
        res = run_ours(get_cases([name])[0], repeat, argv[3], emit,
                       approx_tol=None if argv[4] == "none" else float(argv[4]),
                       approx_limit=float(argv[5]))
    elif kind == "sympy":
        res = _sympy_worker(name, repeat, emit)
    elif kind == "polygon":
        from benchmarks import polygon_sums

        res = polygon_sums.run_ours(polygon_sums.get_polygon_cases([name])[0], repeat, emit)
    elif kind == "shape":
        from benchmarks import shapes

        res = shapes.worker(name, repeat, emit)
    elif kind == "stroke":
        from benchmarks import strokes

        res = strokes.worker(name)
    else:
        raise SystemExit(f"unknown worker {kind}")
    print("RESULT " + json.dumps(res), flush=True)
    return 0
