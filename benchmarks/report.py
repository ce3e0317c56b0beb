# ruff: noqa: E501
"""The rich table of a benchmark document (see :mod:`benchmarks.runner`), and
``python -m benchmarks.report [curves|polygons|shapes|strokes] [--json FILE] [--plot PNG]``: the
report of a saved JSON document again; for shapes the README's markdown tables and the
plot ``docs/img/shapes_scaling.png`` (see :mod:`benchmarks.shapes`)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from rich.console import Console
from rich.table import Table


def _f(v, digits=3) -> str:
    return "—" if v is None else f"{v:.{digits}f}"


def print_report(doc: dict, console: Console | None = None) -> None:
    console = console or Console(width=200)
    m = doc["machine"]
    console.print(f"[bold]minkowski_exact benchmarks[/bold]  {m['date']}  {m['platform']}  "
                  f"{m['cpu']} ×{m['cpu_count']}  Python {m['python']}  python-flint "
                  f"{m['python_flint']}  median of {doc['repeat']} runs, timeout {doc['timeout_s']:.0f} s")
    t = Table(title="our pipeline (s, median; peak RSS of the worker, MB)")
    for col in ("case", "status", "deg F", "pts", "arcs", "faces", "elim", "points", "sweep",
                "degrees", "total", "cpu", "approx", "peak MB", "CGAL ca", "CGAL arr", "ours/CGAL"):
        t.add_column(col, justify="right" if col not in ("case", "status") else "left")
    for c in doc["cases"]:
        o = c["ours"]
        status = o["status"] if o["status"] == "ok" else f"{o['status']}: {o.get('error', '')}"
        cg = c.get("cgal", {})
        ca, arr = cg.get("ca", {}), cg.get("arr", {})
        t.add_row(c["name"], status, str(o.get("F_total_degree", "—")), str(o.get("points", "—")),
                  str(o.get("arcs", "—")), str(o.get("faces", "—")),
                  *(_f(o.get(k)) for k in ("elimination_s", "points_s", "sweep_s", "degrees_s",
                                            "total_s", "total_cpu_s", "approx_s")),
                  _f(o.get("peak_rss_mb"), 0),
                  _f(ca.get("median_s"), 4) if "median_s" in ca else ca.get("error", "—"),
                  _f(arr.get("median_s"), 4) if "median_s" in arr else arr.get("error", "—"),
                  _f(cg.get("ratio_total_vs_ca"), 1))
    console.print(t)
    s = Table(title="SymPy-only pipeline (elimination + isolation of candidates)")
    for col in ("case", "status", "elim s", "isolation s", "elim ratio", "iso/points ratio", "counts"):
        s.add_column(col)
    for c in doc["cases"]:
        if "sympy" in c:
            r = c["sympy"]
            s.add_row(c["name"], r["status"] + (f": {r['error']}" if "error" in r else ""),
                      _f(r.get("elimination_s")), _f(r.get("isolation_s")),
                      _f(r.get("ratio_elimination"), 1), _f(r.get("ratio_isolation_vs_points"), 1),
                      str(r.get("counts", "")))
    console.print(s)
    p = Table(title="polygonal approximation (shapely): polygon sum vs our certified faces")
    for col in ("case", "Δt", "vertices", "time s", "components (ours)", "holes",
                "degrees at our face samples (ours)", "wrong", "topology right"):
        p.add_column(col)
    for c in doc["cases"]:
        poly = c.get("polygonal")
        if not poly:
            continue
        if poly["status"] != "ok":
            p.add_row(c["name"], poly.get("note", ""), "", "", "", "", "", "", "")
            continue
        ours = c["ours"]
        for r in poly["steps"]:
            p.add_row(c["name"], str(r["dt"]), "×".join(map(str, r["vertices"])), _f(r["time_s"]),
                      f"{r['components']} ({ours['positive_components']})", str(r["holes"]),
                      f"{r['degrees']} ({[fs[2] for fs in ours['face_samples']]})",
                      str(r["faces_wrong_degree"]), "yes" if r["topology_right"] else "NO")
    console.print(p)
    for n in doc.get("notes", []):
        console.print(f"note: {n}")


def main(argv: list[str] | None = None) -> int:
    from benchmarks import polygon_sums, shapes, strokes
    from benchmarks.common import DEFAULT_JSON, POLYGON_JSON, SHAPES_JSON

    ap = argparse.ArgumentParser(prog="python -m benchmarks.report",
                                 description="the report of a saved benchmark document")
    ap.add_argument("group", nargs="?", choices=("curves", "polygons", "shapes", "strokes"),
                    default="shapes")
    ap.add_argument("--json", type=Path, nargs="+", default=None,
                    help="the document (default: the group's default JSON); shapes: several "
                         "are merged, case by case, later ones first (a --large run beside "
                         "the default one)")
    ap.add_argument("--plot", type=Path, default=shapes.PLOT,
                    help=f"shapes: the plot to write (default {shapes.PLOT})")
    ap.add_argument("--no-plot", action="store_true")
    args = ap.parse_args(argv)
    paths = args.json or [{"curves": DEFAULT_JSON, "polygons": POLYGON_JSON,
                           "shapes": SHAPES_JSON,
                           "strokes": DEFAULT_JSON.parent / "strokes.json"}[args.group]]
    docs = [json.loads(path.read_text()) for path in paths]
    doc = shapes.merged(docs) if args.group == "shapes" else docs[0]
    if args.group == "curves":
        print_report(doc)
    elif args.group == "polygons":
        polygon_sums.print_polygon_report(doc)
    elif args.group == "strokes":
        strokes.print_report(doc)
    else:
        print(shapes.markdown(doc))
        if not args.no_plot and shapes.ngon_rows(doc):
            print(f"plot written to {shapes.plot(doc, args.plot)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
