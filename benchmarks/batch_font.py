"""``python -m benchmarks.batch_font [--font FILE] [--chars CHARS] [--workers 1 2]``.

A font's digits and letters as a batch (issue 21): every contour of every character ⊕ a
circle of radius 1/50 em is one job of ``minkowski-exact batch`` (points, graph and
degrees), run on a local Dask cluster of 1, then 2 worker processes; prints jobs per
minute for each and writes the results next to the JSON report.

The contours are read by :func:`minkowski_exact.outlines.glyph_outline` (fontTools:
TrueType quadratic Béziers, em scaled to 1, exact rationals) and turned by the rational
rotation (3/5, 4/5), as before the sweep turned special configurations itself (issue 18),
so that the figures stay comparable. Needs the extras ``batch`` and ``fonts``, and a font
(Debian: ``fonts-dejavu-core``).
"""

from __future__ import annotations

import argparse
import json
import os
import string
import time
from fractions import Fraction
from pathlib import Path

from minkowski_exact.outlines import glyph_outline

DEFAULT_FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
RADIUS = "1/50"
#: The rational rotation (cos, sin) = (3/5, 4/5).
COS, SIN = Fraction(3, 5), Fraction(4, 5)

Point = tuple[Fraction, Fraction]


def piece_spec(controls: list[Point]) -> str:
    """The turned Bézier piece as an exact polynomial spec on t in [0, 1]."""
    turned = [(COS * x - SIN * y, SIN * x + COS * y) for x, y in controls]
    if len(turned) == 2:
        (x0, y0), (x1, y1) = turned
        coeffs = [(x0, x1 - x0), (y0, y1 - y0)]
    else:
        (x0, y0), (x1, y1), (x2, y2) = turned
        coeffs = [(x0, 2 * (x1 - x0), x0 - 2 * x1 + x2), (y0, 2 * (y1 - y0), y0 - 2 * y1 + y2)]
    x, y = (" + ".join(f"({c})*t**{k}" for k, c in enumerate(cs)) for cs in coeffs)
    return f"{x}, {y}; t in [0, 1]"


def font_jobs(font_path: str, chars: str, timeout: float) -> list[dict]:
    """One job per contour: contour ⊕ circle of radius 1/50 em."""
    jobs = []
    for char in chars:
        for k, pieces in enumerate(glyph_outline(font_path, char)):
            jobs.append({"id": f"{char}-{k}", "a": " | ".join(piece_spec(p) for p in pieces),
                         "b": f"{RADIUS}*cos(t), {RADIUS}*sin(t)",
                         "compute": ["points", "graph", "degrees"], "timeout": timeout})
    return jobs


def main(argv: list[str] | None = None) -> int:
    from minkowski_exact.batch import run_batch

    ap = argparse.ArgumentParser(prog="python -m benchmarks.batch_font",
                                 description=__doc__.split("\n")[0])
    ap.add_argument("--font", default=DEFAULT_FONT)
    ap.add_argument("--chars", default=string.digits + string.ascii_letters,
                    help="the characters (default: the digits and letters)")
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--timeout", type=float, default=60.0, help="seconds per job")
    ap.add_argument("--json", type=Path,
                    default=Path(__file__).parent / "results" / "batch_font.json")
    args = ap.parse_args(argv)
    if not os.path.exists(args.font):
        raise SystemExit(f"font not found: {args.font} (Debian: apt-get install "
                         "fonts-dejavu-core)")
    jobs = font_jobs(args.font, args.chars, args.timeout)
    args.json.parent.mkdir(parents=True, exist_ok=True)
    jobs_file = args.json.with_suffix(".jobs.jsonl")
    jobs_file.write_text("".join(json.dumps(job) + "\n" for job in jobs))
    report: dict = {"font": args.font, "chars": args.chars, "jobs": len(jobs),
                    "cpu_count": os.cpu_count(), "load_average": list(os.getloadavg()),
                    "runs": []}
    for workers in args.workers:
        out = args.json.with_suffix(f".results-{workers}.jsonl")
        start = time.perf_counter()
        summary = run_batch(jobs_file, out, workers=workers)
        seconds = time.perf_counter() - start
        row = {"workers": workers, "seconds": seconds,
               "jobs_per_minute": 60 * len(jobs) / seconds,
               "by_status": dict(summary.by_status), "by_error": dict(summary.by_error)}
        report["runs"].append(row)
        print(f"{workers} worker(s): {len(jobs)} jobs in {seconds:.1f} s = "
              f"{row['jobs_per_minute']:.1f} jobs/min; {row['by_status']} {row['by_error']}",
              flush=True)
    args.json.write_text(json.dumps(report, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
