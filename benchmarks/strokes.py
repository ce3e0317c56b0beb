# ruff: noqa: E501
"""The strokes group (``python -m benchmarks --group strokes``): the round-pen tube of
glyph outlines, ours beside Skia's stroker (issue 30).

Each case is one glyph of DejaVu Sans (em = 1) ⊕ the circle of radius r = 1/50 em: the
tube around its outline, i.e. what a round pen strokes along every contour (the curve sum;
its region is the set of points within r of the outline, its boundary the points at
distance exactly r). Default characters ``o e S 8 a``; ``--all-glyphs`` takes the 62
digits and letters.

* Ours, in a fresh worker per case: construction → the boundary arcs (``sum_s``) →
  ``s.boundary_curves(tol)`` (tol = 1e-6 em; ``fit_s``), wall and CPU time of one cold
  run; ``segments`` = the pieces of those curves (a line, an arc or a cubic Bézier one
  each, a polyline its number of segments), ``segments_coarse`` the same at 1e-4 em (the
  tolerance Skia's count is compared at); ``bound`` = the largest certified Hausdorff bound
  of the paths at 1e-6. The deviation is measured on those curves (16 points along a line,
  an arc or a cubic; a polyline's vertices and segment midpoints).
* Ours filled (``filled``): the glyph's filled offset (glyph ⊕ disk, the bolder face)
  the same way, its boundary the outer points at distance r from the outline, measured
  the same way.
* Skia (skia-python, the fast uncertified peer): ``Paint.getFillPath`` with a stroke of
  width 2r, round caps and joins, on a ``skia.Path`` of the same contours (lines and
  quadratics as the font has them); ``time_s`` = median over 200 calls; ``segments`` = the
  drawing verbs of that path (lines, quads, conics, cubics); its boundary is then
  ``skia.Simplify``'d (the union of the overlapping stroke contours) for the deviation.
* Deviation from the true boundary, measured independently of both: for points of each
  output boundary (as above for ours; 16 points per verb for Skia),
  |d(p, outline) − r|, with d the distance to the exact Bézier pieces — the nearest of 200
  samples per piece polished by Newton steps on the piece's parameter (and its ends). The
  largest value is ``deviation``; ``inside`` counts points closer than r − 1e-9 (inside the
  true tube: a boundary drawn too small).

``python -m benchmarks.report strokes --json FILE`` prints the tables again.
"""

from __future__ import annotations

import json
import os
import statistics
import sys
import time
from fractions import Fraction

import numpy as np

FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
RADIUS = Fraction(1, 50)
PEN = "cos(t)/50, sin(t)/50"
TOL = 1e-6
COARSE_TOL = 1e-4  # the tolerance of Skia's segment count (issue 30)
DEFAULT_CHARS = "oeS8a"
ALL_CHARS = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
SKIA_CALLS = 200
SAMPLES = 200  # per Bézier piece, before the Newton polish


def cases(names: list[str] | None, all_glyphs: bool = False) -> list[str]:
    """The characters of the named cases (``stroke_C``), or the default / all set."""
    if names:
        chars = [n.removeprefix("stroke_") for n in names]
        bad = [n for n, c in zip(names, chars, strict=True) if len(c) != 1 or c not in ALL_CHARS]
        if bad:
            raise SystemExit(f"unknown stroke case(s): {', '.join(bad)}; e.g. stroke_o")
        return chars
    return list(ALL_CHARS if all_glyphs else DEFAULT_CHARS)


# ----------------------------------------------------------------- the true distance
class Outline:
    """The glyph's Bézier pieces as float control points, with the exact distance of points
    to them (nearest sample, then Newton on the piece's parameter)."""

    def __init__(self, contours: list[list[list[tuple[Fraction, Fraction]]]]) -> None:
        self.pieces = [np.array([[float(x), float(y)] for x, y in piece])
                       for contour in contours for piece in contour]
        ts = np.linspace(0.0, 1.0, SAMPLES)
        self.samples = np.concatenate([self._at(p, ts) for p in self.pieces])
        self.owner = np.repeat(np.arange(len(self.pieces)), SAMPLES)
        self.ts = np.tile(ts, len(self.pieces))

    @staticmethod
    def _at(ctrl: np.ndarray, t: np.ndarray, derivative: int = 0) -> np.ndarray:
        """Points (or derivatives) of a Bézier of any degree at parameters t (de Casteljau
        on the derivative's control points)."""
        c = ctrl
        for _ in range(derivative):
            c = (len(c) - 1) * (c[1:] - c[:-1]) if len(c) > 1 else np.zeros((1, 2))
        t = t[:, None]
        pts = np.repeat(c[None, :, :], len(t), axis=0)
        while pts.shape[1] > 1:
            pts = (1 - t[:, :, None]) * pts[:, :-1] + t[:, :, None] * pts[:, 1:]
        return pts[:, 0]

    def distance(self, points: np.ndarray) -> np.ndarray:
        """The distance of each point to the outline: on every piece whose nearest sample
        is within one sample spacing of the nearest sample of all, Newton steps on the
        piece's parameter from that sample (clamped to the piece), the least result."""
        out = np.empty(len(points))
        spacing = [float(np.max(np.hypot(*np.diff(self._at(p, np.linspace(0, 1, SAMPLES)),
                                                  axis=0).T))) for p in self.pieces]
        for start in range(0, len(points), 2000):
            chunk = points[start:start + 2000]
            d = np.sqrt(((chunk[:, None, :] - self.samples[None, :, :]) ** 2).sum(axis=2))
            coarse = d.min(axis=1)
            best = coarse.copy()
            for k, piece in enumerate(self.pieces):
                cols = slice(k * SAMPLES, (k + 1) * SAMPLES)
                near = np.argmin(d[:, cols], axis=1)
                rows = np.nonzero(d[np.arange(len(chunk)), k * SAMPLES + near]
                                  <= coarse + spacing[k])[0]
                if len(rows) == 0:
                    continue
                t, p = self.ts[k * SAMPLES + near[rows]].copy(), chunk[rows]
                for _ in range(8):  # Newton on (B(t) − p)·B'(t) = 0
                    b, d1, d2 = (self._at(piece, t, j) for j in (0, 1, 2))
                    f = ((b - p) * d1).sum(axis=1)
                    df = (d1 * d1).sum(axis=1) + ((b - p) * d2).sum(axis=1)
                    t = np.clip(t - f / np.where(df == 0, 1.0, df), 0.0, 1.0)
                polished = np.sqrt(((self._at(piece, t) - p) ** 2).sum(axis=1))
                best[rows] = np.minimum(best[rows], polished)
            out[start:start + len(chunk)] = best
        return out


def deviation(outline: Outline, points: np.ndarray) -> dict:
    d = outline.distance(points)
    r = float(RADIUS)
    return {"deviation": float(np.max(np.abs(d - r))), "inside": int(np.sum(d < r - 1e-9)),
            "points_measured": len(points)}


# ----------------------------------------------------------------- ours (in the worker)
def run_ours(char: str, font: str = FONT) -> dict:
    from minkowski_exact import minkowski_sum
    from minkowski_exact.curves import Shape
    from minkowski_exact.errors import MinkowskiError
    from minkowski_exact.outlines import glyph_outline

    start, cpu = time.perf_counter(), time.process_time()
    try:
        s = minkowski_sum(Shape.from_glyph(font, char), PEN)
        s.boundary()
        sum_s = time.perf_counter() - start
        paths = s.boundary_curves(TOL)
        fit_s = time.perf_counter() - start - sum_s
        coarse = s.boundary_curves(COARSE_TOL)
        cpu_s = time.process_time() - cpu
        filled_start = time.perf_counter()
        f = minkowski_sum(Shape.from_glyph(font, char), PEN, filled=True)
        f.boundary()
        filled_sum_s = time.perf_counter() - filled_start
        filled_paths = f.boundary_curves(TOL)
        filled_fit_s = time.perf_counter() - filled_start - filled_sum_s
    except MinkowskiError as exc:
        return {"status": "error", "error": type(exc).__name__, "message": str(exc)[:300]}
    info = {"status": "ok", "total_s": sum_s + fit_s, "sum_s": sum_s, "fit_s": fit_s,
            "total_cpu_s": cpu_s}
    outline = Outline(glyph_outline(font, char))
    kinds, segments = _count(paths)
    info.update(segments=segments, kinds=kinds, bound=_drawn_bound(paths),
                segments_coarse=_count(coarse)[1], bound_coarse=_drawn_bound(coarse),
                **deviation(outline, _curve_points(paths)))
    filled = deviation(outline, _curve_points(filled_paths))
    info["filled"] = {"sum_s": filled_sum_s, "fit_s": filled_fit_s,
                      "segments": _count(filled_paths)[1],
                      "bound": _drawn_bound(filled_paths), **filled}
    return info


def _drawn_bound(paths) -> float:
    """The bound of the curves as measured: an elliptic arc's certified cubics'."""
    return max(c.bound for p in paths for s in p.segments for c in (s.cubics or (s,)))


def _curve_points(paths) -> np.ndarray:
    return np.concatenate([_segment_points(seg) for path in paths for seg in path.segments])


def _count(paths) -> tuple[dict, int]:
    """Segments of boundary curves by kind, and in all (a polyline counts its lines)."""
    kinds = {"line": 0, "arc": 0, "ellipse": 0, "bezier": 0, "polyline": 0}
    segments = 0
    for path in paths:
        for seg in path.segments:
            kinds[seg.kind] += 1
            segments += len(seg.points) - 1 if seg.kind == "polyline" else 1
    return kinds, segments


def _segment_points(seg) -> np.ndarray:
    """Points of one delivered segment: 16 along a line, an arc or a cubic, a polyline's
    vertices and the midpoints of its segments."""
    ts = np.linspace(0.0, 1.0, 16)[:, None]
    if seg.kind == "line":
        start, end = np.array(seg.start), np.array(seg.end)
        return start + ts * (end - start)
    if seg.kind == "arc":
        a0, a1 = seg.angles
        sweep = (a1 - a0) % (2 * np.pi) if seg.ccw else -((a0 - a1) % (2 * np.pi))
        phi = a0 + ts[:, 0] * sweep
        return np.column_stack([seg.center[0] + seg.radius * np.cos(phi),
                                seg.center[1] + seg.radius * np.sin(phi)])
    if seg.kind == "bezier":
        return Outline._at(np.asarray(seg.points), ts[:, 0])
    if seg.kind == "ellipse":
        return np.concatenate([_segment_points(c) for c in seg.cubics])
    xy = np.asarray(seg.points)
    return np.concatenate([xy, (xy[1:] + xy[:-1]) / 2])


# ----------------------------------------------------------------- Skia
def skia_path(contours):
    import skia

    path = skia.Path()
    for contour in contours:
        first = contour[0][0]
        path.moveTo(float(first[0]), float(first[1]))
        for piece in contour:
            pts = [(float(x), float(y)) for x, y in piece[1:]]
            if len(pts) == 1:
                path.lineTo(*pts[0])
            elif len(pts) == 2:
                path.quadTo(*pts[0], *pts[1])
            else:
                path.cubicTo(*pts[0], *pts[1], *pts[2])
        path.close()
    return path


def _verb_points(path) -> tuple[int, np.ndarray]:
    """The drawing verbs of a path and 16 points along each (a conic as the rational
    quadratic of its weight)."""
    import skia

    points, verbs = [], 0
    ts = np.linspace(0.0, 1.0, 16)[:, None]
    it = skia.Path.Iter(path, False)
    while True:
        verb, pts = it.next()
        if verb == skia.Path.kDone_Verb:
            break
        if verb in (skia.Path.kMove_Verb, skia.Path.kClose_Verb):
            continue
        verbs += 1
        xy = np.array([[p.x(), p.y()] for p in pts])
        if verb == skia.Path.kConic_Verb:
            w = it.conicWeight()
            a, b, c = (1 - ts) ** 2, 2 * w * ts * (1 - ts), ts**2
            points.append((a * xy[0] + b * xy[1] + c * xy[2]) / (a + b + c))
        else:
            points.append(Outline._at(xy, ts[:, 0]))
    return verbs, np.concatenate(points) if points else np.zeros((0, 2))


def run_skia(char: str, font: str = FONT) -> dict:
    try:
        import skia
    except ImportError:
        return {"status": "skipped", "error": "skia-python is not installed (pip install skia-python)"}
    from minkowski_exact.outlines import glyph_outline

    contours = glyph_outline(font, char)
    source = skia_path(contours)
    paint = skia.Paint(Style=skia.Paint.kStroke_Style, StrokeWidth=2 * float(RADIUS),
                       StrokeCap=skia.Paint.kRound_Cap, StrokeJoin=skia.Paint.kRound_Join)
    times = []
    for _ in range(SKIA_CALLS):
        out = skia.Path()
        start = time.perf_counter()
        paint.getFillPath(source, out)
        times.append(time.perf_counter() - start)
    verbs, _ = _verb_points(out)
    _, points = _verb_points(skia.Simplify(out))
    return {"status": "ok", "time_s": statistics.median(times), "segments": verbs,
            **deviation(Outline(contours), points)}


def worker(char: str) -> dict:
    """One case in the worker: ours, then Skia's (same process, after ours)."""
    return {"char": char, "ours": run_ours(char), "skia": run_skia(char)}


# ----------------------------------------------------------------- the group
COLUMNS = ("glyph", "ours s", "fit s", "ours segments", "lines/arcs/ellipses/béziers/polylines",
           "segments at 1e-4", "ours bound", "filled s", "filled segments", "filled bound",
           "filled deviation",
           "ours deviation", "ours inside", "Skia µs", "Skia segments", "Skia deviation",
           "Skia inside")


def rows(doc: dict) -> list[list[str]]:
    out = []
    for case in doc["stroke_cases"]:
        o, k = case["ours"], case["skia"]
        ours = ([f"{o['total_s']:.3g}", f"{o['fit_s']:.3g}", str(o["segments"]),
                 "/".join(str(o["kinds"].get(n, 0))
                          for n in ("line", "arc", "ellipse", "bezier", "polyline")),
                 str(o["segments_coarse"]), f"{o['bound']:.2g}",
                 f"{o['filled']['sum_s'] + o['filled']['fit_s']:.3g}",
                 str(o["filled"]["segments"]), f"{o['filled']['bound']:.2g}",
                 f"{o['filled']['deviation']:.2g}", f"{o['deviation']:.2g}", str(o["inside"])]
                if o.get("status") == "ok" else [o.get("status", "?") + ": " + o.get("error", "")] + [""] * 11)
        skia = ([f"{k['time_s'] * 1e6:.3g}", str(k["segments"]), f"{k['deviation']:.2g}",
                 str(k["inside"])] if k.get("status") == "ok" else [k.get("error", "—"), "", "", ""])
        out.append([case["char"], *ours, *skia])
    return out


def summary(doc: dict) -> dict:
    """Medians and maxima over the glyphs both answered."""
    done = [c for c in doc["stroke_cases"]
            if c["ours"].get("status") == "ok" and c["skia"].get("status") == "ok"]
    if not done:
        return {}
    out: dict = {"glyphs": len(done)}
    for side, keys in (("ours", ("total_s", "sum_s", "fit_s", "segments", "segments_coarse",
                                 "deviation", "bound")),
                       ("skia", ("time_s", "segments", "deviation"))):
        for key in keys:
            values = [c[side][key] for c in done]
            out[f"{side}_{key}_median"] = statistics.median(values)
            out[f"{side}_{key}_max"] = max(values)
        out[f"{side}_glyphs_inside"] = sum(1 for c in done if c[side]["inside"] > 0)
    for key in ("segments", "bound", "deviation", "fit_s", "sum_s"):
        values = [c["ours"]["filled"][key] for c in done]
        out[f"filled_{key}_median"] = statistics.median(values)
        out[f"filled_{key}_max"] = max(values)
    fits = [c["ours"]["fit_s"] / c["ours"]["sum_s"] for c in done]
    out["ours_fit_share_median"], out["ours_fit_share_max"] = statistics.median(fits), max(fits)
    return out


def print_report(doc: dict, console=None) -> None:
    from rich.console import Console
    from rich.table import Table

    console = console or Console(width=200)
    t = Table(title=f"glyph ⊕ round pen r = 1/50 em (the tube), ours at tol {TOL:g} em beside "
                    "Skia's stroker; deviation = max |d(p, outline) − r| over each output boundary")
    for col in COLUMNS:
        t.add_column(col, justify="left" if col == "glyph" else "right")
    for row in rows(doc):
        t.add_row(*row)
    console.print(t)
    st = doc.get("summary") or summary(doc)
    if st:
        console.print(
            f"{st['glyphs']} glyphs: ours median {st['ours_total_s_median']:.3g} s (fitting "
            f"{st['ours_fit_s_median']:.3g} s), segments "
            f"median {st['ours_segments_median']:.0f} / max {st['ours_segments_max']} (at 1e-4: "
            f"{st['ours_segments_coarse_median']:.0f} / {st['ours_segments_coarse_max']}), deviation max "
            f"{st['ours_deviation_max']:.2g} (bound max {st['ours_bound_max']:.2g}); Skia median "
            f"{st['skia_time_s_median'] * 1e6:.3g} µs, segments median {st['skia_segments_median']:.0f}"
            f" / max {st['skia_segments_max']}, deviation max {st['skia_deviation_max']:.2g}, "
            f"{st['skia_glyphs_inside']} glyphs with points inside the true tube")
        console.print(
            f"fitting / sum: median {st['ours_fit_share_median']:.0%}, max "
            f"{st['ours_fit_share_max']:.0%}; filled offsets: segments median "
            f"{st['filled_segments_median']:.0f} / max {st['filled_segments_max']}, bound max "
            f"{st['filled_bound_max']:.2g}, deviation max {st['filled_deviation_max']:.2g}")
    for note in doc.get("notes", []):
        console.print(note)


def main(args) -> int:
    """``python -m benchmarks --group strokes [--case stroke_o ...] [--all-glyphs]``."""
    from benchmarks.common import machine, spawn

    if not os.path.exists(FONT):
        print(f"strokes group skipped: no font {FONT} (Debian: apt-get install "
              "fonts-dejavu-core)", file=sys.stderr)
        return 0
    chars = cases(args.case, args.all_glyphs)
    if args.list:
        print("\n".join(f"stroke_{c}" for c in chars))
        return 0
    doc: dict = {"machine": machine(), "timeout_s": args.timeout, "tol": TOL,
                 "radius": str(RADIUS), "skia_calls": SKIA_CALLS, "notes": [],
                 "stroke_cases": []}
    for char in chars:
        print(f"... stroke_{char}", file=sys.stderr, flush=True)
        result, _, failure = spawn(["stroke", char, "1"], args.timeout)
        doc["stroke_cases"].append(result or {"char": char, "ours": {
            "status": "timeout" if "timeout" in failure else "crash", "error": failure},
            "skia": {"status": "skipped", "error": "not run"}})
        doc["summary"] = summary(doc)
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(doc, indent=1) + "\n")
    print_report(doc)
    print(f"JSON written to {args.json}")
    return 0

