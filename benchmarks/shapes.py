# ruff: noqa: E501
"""The shapes group (``python -m benchmarks --group shapes``): curved sums at scale, beside
CGAL's exact polygon offset.

Cases (:func:`get_shape_cases`), each in a fresh subprocess with the runner's time limit:

* ``ngon_N``: the convex N-gon with rational vertices of :func:`benchmarks.ngon_scaling.rational_ngon`
  (no two edges parallel, none axis-parallel) ⊕ the circle of radius 1/5, filled
  (``minkowski_sum(P, "cos(t)/5, sin(t)/5", filled=True)``): the filled sum is the offset
  of the filled polygon by 1/5. N = 12, 24, 48, 96 by default; 200 and 400 with
  ``--large`` or by name. Ours: construction → every face degree (``s.faces()``) is the
  timed span (``total_s`` wall, ``total_cpu_s`` CPU, median over ``--repeat`` cold runs);
  then, outside that span, its own stage ``region_s``: ``s.region(1e-6)``
  (shapely polygon whose boundary is within 1e-6 of the exact one, as CGAL's ε), timed
  after the faces of every run (the median; ``first_region_s`` is the first run's, which
  also imports shapely and the approximation: before session 21 that one was reported,
  0.11 s too much at N = 12), and its area. ``exact_area`` is Steiner's formula area(P) + r·perimeter(P) + π r² of the offset
  of a convex polygon, the reference for both areas.
  CGAL: ``cgal_peer/polygon_offset.cpp`` — ``approximated_offset_2`` (Gps_circle_segment_traits_2
  over Epeck, ε = 1e-6), ``TIME compute`` = the offset and its area (median over
  ``--peer-repeat`` processes), and ``approximated_inset_2`` beside it (``inset_s``; the
  tube around the boundary, our curve sum's region, is the offset minus the inset).
  CGAL exact: ``cgal_peer/polygon_exact_offset.cpp`` — ``offset_polygon_2`` and
  ``inset_polygon_2`` (``Arr_conic_traits_2`` over CORE, as CGAL's example
  ``exact_offset.cpp``), the exact peer; ``(ours + region)/exact`` is what a user takes
  away from us (faces and the region at 1e-6) against its exact offset.
* ``tube_N``: the same N-gon's *curve* sum with the circle (``filled=False``): the tube
  of points within 1/5 of the polygon's boundary, every face degree (``s.faces()``, the
  timed span), then ``s.region(1e-6)`` as for ``ngon_N`` (the faces of degree ≥ 1: one
  ring with one hole). ``exact_area`` is the offset's Steiner area minus the inset's
  (:func:`inset_area`: the polygon clipped by its edges' lines moved in by 1/5, in
  floats). The peer is CGAL's exact ``offset_polygon_2`` + ``inset_polygon_2`` (the tube
  is the offset minus the inset; both are timed), and ``(ours + region)/exact`` is against
  their sum. N = 12, 24, 48, 96 by default (``--case tubes``); 200 and 400 with ``--large``.
* ``offset_N``: a random simple N-gon, not convex (:func:`benchmarks.polygon_sums.random_simple`
  on a 200 × 200 grid, seed 7: a quarter to a half of its corners reflex, 46 of 96) ⊕ the circle of
  radius 5, filled: the offset a tool path takes, where the copies of neighbouring edges
  overlap, cross and leave holes. Timed as ``ngon_N``; there is no closed form of its area,
  so the area is compared with CGAL's approximated offset (``|Δ area|``, within ε times the
  boundary's length); the exact peer is timed only (its ``area_double`` comes from 64-point
  polylines of the conic arcs and was 0.09 off on the 48-gon, where ours and the
  approximated offset agree to 4·10⁻⁵, and pyclipper's offset of it is 3·10⁻⁴ from ours,
  within its own bound of 0.013). N = 12, 24, 48 by default (``--case offsets``);
  96 with ``--large``.
* ``glyph_C_K``: contour K of the glyph of C in DejaVu Sans (:func:`minkowski_exact.outlines.glyph_outline`,
  em = 1, exact) ⊕ the circle of radius 1/50 em, the curve sum to its face degrees (as in
  :mod:`benchmarks.batch_font`, without turning it: the library turns internally where it
  must). Default characters ``o e S 8``; ``--all-glyphs`` takes the 62 digits and letters;
  ``--case glyph_S`` names every contour of one character. No CGAL peer (its offset takes
  polygons only). The report gives the time per contour, its median, p95, max and total;
  then, outside that span, ``region_s``: ``s.region(1e-6)`` of the tube (median, total).

The growth exponent k of time ≈ c·N^k is fitted by least squares of log time on log N over
the n-gon cases that finished, for ours (wall and CPU) and CGAL; it is printed and stored in
the JSON (``growth``). ``python -m benchmarks.report shapes`` renders the README's table
from the JSON and draws ``docs/img/shapes_scaling.png``.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import statistics
import string
import sys
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

from benchmarks import peers, polygon_sums
from benchmarks.ngon_scaling import rational_ngon

RADIUS = Fraction(1, 5)
CIRCLE = "cos(t)/5, sin(t)/5"
GLYPH_PEN = "cos(t)/50, sin(t)/50"  # radius 1/50 em
NGON_NS = (12, 24, 48, 96, 200, 400)
DEFAULT_NS = (12, 24, 48, 96)
OFFSET_NS = (12, 24, 48, 96)
DEFAULT_OFFSET_NS = (12, 24, 48)
OFFSET_RADIUS = Fraction(5)
OFFSET_CIRCLE = f"{OFFSET_RADIUS}*cos(t), {OFFSET_RADIUS}*sin(t)"
OFFSET_GRID, OFFSET_SEED = 200, 7
POLYGON_KINDS = ("ngon", "tube", "offset")  # a polygon ⊕ a circle, beside CGAL's offsets
DEFAULT_GLYPHS = "oeS8"
ALL_GLYPHS = string.digits + string.ascii_letters
FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
REGION_TOL = 1e-6
EPS = 1e-6  # CGAL's approximation bound
PLOT = Path(__file__).resolve().parent.parent / "docs" / "img" / "shapes_scaling.png"


@dataclass
class ShapeCase:
    name: str
    kind: str  # "ngon", "tube", "offset" or "glyph"
    n: int = 0  # pieces of the polygon or of the contour
    char: str = ""
    contour: int = 0
    note: str = ""


def ngon_case(n: int) -> ShapeCase:
    return ShapeCase(f"ngon_{n}", "ngon", n, note=f"convex {n}-gon ⊕ circle r = 1/5, filled")


def tube_case(n: int) -> ShapeCase:
    return ShapeCase(f"tube_{n}", "tube", n,
                     note=f"convex {n}-gon's boundary ⊕ circle r = 1/5 (curve sum: the tube)")


def offset_case(n: int) -> ShapeCase:
    return ShapeCase(f"offset_{n}", "offset", n,
                     note=f"random simple {n}-gon (reflex corners) ⊕ circle r = 5, filled")


def polygon_of(case: ShapeCase) -> list[tuple[Fraction, Fraction]]:
    """The polygon of an n-gon, tube or offset case (exact vertices, counter-clockwise)."""
    if case.kind == "offset":
        return [(Fraction(x), Fraction(y))
                for x, y in polygon_sums.random_simple(case.n, OFFSET_SEED, OFFSET_GRID)]
    return rational_ngon(case.n)


def radius_of(case: ShapeCase) -> Fraction:
    """The circle's radius of an n-gon, tube or offset case."""
    return OFFSET_RADIUS if case.kind == "offset" else RADIUS


def glyph_cases(chars: str, font: str = FONT) -> list[ShapeCase]:
    from minkowski_exact.outlines import glyph_outline

    return [ShapeCase(f"glyph_{c}_{k}", "glyph", len(pieces), c, k,
                      f"contour {k} of '{c}' ⊕ circle r = 1/50 em")
            for c in chars for k, pieces in enumerate(glyph_outline(font, c))]


def font_note(font: str = FONT) -> str | None:
    """Why the glyph cases are skipped, or None when the font is there."""
    if os.path.exists(font):
        return None
    return f"glyph cases skipped: no font {font} (Debian: apt-get install fonts-dejavu-core)"


def get_shape_cases(names: list[str] | None, large: bool = False, all_glyphs: bool = False,
                    font: str = FONT) -> list[ShapeCase]:
    """The named cases (``ngon_N``, ``tube_N``, ``offset_N``, ``glyph_C`` for every contour
    of C, ``glyph_C_K``; ``ngons`` / ``tubes`` / ``offsets`` / ``glyphs`` for those of the
    set), or the set: n-gons and tubes 12 … 96 (to 400 with ``large``), offsets 12 … 48 (to
    96) and the contours of o e S 8 (of all 62 characters with ``all_glyphs``)."""
    glyphs = font_note(font) is None
    names = names or ["ngons", "tubes", "offsets", "glyphs"]
    cases = []
    for name in names:
        kind, _, rest = name.partition("_")
        if name in ("ngons", "tubes"):
            make = ngon_case if name == "ngons" else tube_case
            cases += [make(n) for n in (NGON_NS if large else DEFAULT_NS)]
        elif name == "offsets":
            cases += [offset_case(n) for n in (OFFSET_NS if large else DEFAULT_OFFSET_NS)]
        elif name == "glyphs":
            cases += glyph_cases(ALL_GLYPHS if all_glyphs else DEFAULT_GLYPHS, font) if glyphs else []
        elif kind in POLYGON_KINDS and rest.isdigit() and int(rest) >= 3:
            make = {"ngon": ngon_case, "tube": tube_case, "offset": offset_case}[kind]
            cases.append(make(int(rest)))
        elif kind == "glyph" and glyphs and rest[:1] in ALL_GLYPHS and rest[1:2] in ("", "_"):
            found = [c for c in glyph_cases(rest[0], font)
                     if c.name == name or len(rest) == 1]
            if not found:
                raise SystemExit(f"unknown shape case {name}: '{rest[0]}' has contours "
                                 f"0 … {len(glyph_cases(rest[0], font)) - 1}")
            cases += found
        else:
            raise SystemExit(f"unknown shape case {name}: ngons, tubes, offsets, glyphs, ngon_N, "
                             f"tube_N or offset_N (N ≥ 3; the table's {', '.join(map(str, NGON_NS))}), "
                             f"glyph_C or glyph_C_K"
                             + ("" if glyphs else f" ({font_note(font)})"))
    return cases


# ----------------------------------------------------------------- ours (in the worker)
def steiner_area(points: list[tuple[Fraction, Fraction]], r: Fraction) -> float:
    """Area of the offset of the convex polygon by r: area + r·perimeter + π r²."""
    pairs = list(zip(points, points[1:] + points[:1], strict=True))
    area = abs(sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in pairs)) / 2
    perimeter = math.fsum(math.hypot(x1 - x0, y1 - y0) for (x0, y0), (x1, y1) in pairs)
    return float(area) + float(r) * perimeter + math.pi * float(r) ** 2


def inset_area(points: list[tuple[Fraction, Fraction]], r: Fraction) -> float:
    """Area of the inset of the convex counter-clockwise polygon by r (the points at
    distance ≥ r from its outside): the polygon clipped by each edge's line moved in by
    r (Sutherland–Hodgman, floats; an independent reference, not CGAL's)."""
    ring = [(float(x), float(y)) for x, y in points]
    for (x0, y0), (x1, y1) in zip(points, points[1:] + points[:1], strict=True):
        dx, dy = float(x1 - x0), float(y1 - y0)
        length = math.hypot(dx, dy)

        def side(p: tuple[float, float], x0=float(x0), y0=float(y0), dx=dx, dy=dy,
                 length=length) -> float:  # signed distance inside the moved line
            return (dx * (p[1] - y0) - dy * (p[0] - x0)) / length - float(r)

        clipped = []
        for p, q in zip(ring, ring[1:] + ring[:1], strict=True):
            sp, sq = side(p), side(q)
            if sp >= 0:
                clipped.append(p)
            if sp * sq < 0:
                t = sp / (sp - sq)
                clipped.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
        ring = clipped
        if not ring:
            return 0.0
    pairs = zip(ring, ring[1:] + ring[:1], strict=True)
    return abs(math.fsum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in pairs)) / 2


def run_ours(case: ShapeCase, repeat: int, emit=None, font: str = FONT,
             region_tol: float = REGION_TOL) -> dict:
    """Time our sum of ``case`` to its face degrees ``repeat`` times (cold runs); then its
    region at ``region_tol`` (``region_s``, not in the total)."""
    from minkowski_exact import minkowski_sum
    from minkowski_exact.curves import PiecewiseCurve, Shape

    if case.kind in POLYGON_KINDS:
        points = polygon_of(case)
        pen = OFFSET_CIRCLE if case.kind == "offset" else CIRCLE

        def compute():
            # the curves made afresh too: a curve keeps data derived from it once asked
            s = minkowski_sum(PiecewiseCurve.polygon(points), pen, filled=case.kind != "tube")
            s.faces()
            return s
    else:
        glyph = Shape.from_glyph(font, case.char).contours[case.contour]

        def compute():
            # fresh curves (a curve keeps data derived from it), the font read once
            contour = PiecewiseCurve(tuple(dataclasses.replace(p) for p in glyph.pieces))
            s = minkowski_sum(contour, GLYPH_PEN)
            s.faces()
            return s

    def describe(s) -> dict:
        info = {"arcs": len(s.edges()), "faces": len(s.faces()) - 1, "pieces": case.n}
        region = s.region(region_tol)
        info["region_tol"] = region_tol
        if case.kind == "offset":  # no closed form: against CGAL's (compare)
            info.update(polygon_sums.region_info(region))
        elif case.kind in ("ngon", "tube"):
            exact = steiner_area(points, RADIUS)
            if case.kind == "tube":
                exact -= inset_area(points, RADIUS)
            info.update(polygon_sums.region_info(region), exact_area=exact)
        return info

    out = polygon_sums.timed_runs(compute, repeat, emit, describe,
                                  then=lambda s: s.region(region_tol))
    if "then_s" in out:  # the region's stage, every run's after its faces
        out["region_s"], out["first_region_s"] = out.pop("then_s"), out.pop("first_then_s")
    return out


# ----------------------------------------------------------------- CGAL peer
def write_offset_input(case: ShapeCase, path: Path) -> None:
    path.write_text("\n".join([f"# {case.name}: {case.note}", "A",
                               *(f"{x} {y}" for x, y in polygon_of(case)),
                               f"radius {radius_of(case)}"]) + "\n")


def run_cgal(binary: Path, path: Path, repeat: int, timeout: float, *,
             exact: bool = False) -> dict:
    """Median offset and inset times and the areas of CGAL's approximated offset (ε =
    :data:`EPS`), or with ``exact`` of its exact one (``polygon_exact_offset``: no ε)."""
    command = [str(binary), str(path)] + ([] if exact else [str(EPS)])
    reports, error = polygon_sums.run_peer(command, repeat, timeout)
    if error:
        return {"error": error}
    last = reports[-1]
    return {"median_s": statistics.median(r["TIME compute"] for r in reports),
            "inset_s": statistics.median(r["TIME inset"] for r in reports),
            "runs": len(reports), "eps": None if exact else EPS,
            "area": float(last["area_double"]),
            "holes": int(last["holes"].split()[0]), "curves": int(last["holes"].split()[2]),
            "inset_area": float(last["inset_area_double"].split()[0])}


def compare(ours: dict, cgal: dict, exact: dict | None = None, tube: bool = False) -> dict:
    """Our times and areas against CGAL's approximated (``cgal``) and exact offset; for a
    ``tube`` against the offset minus the inset, timed as the two together."""
    def peer_s(peer: dict) -> float:
        return peer["median_s"] + (peer["inset_s"] if tube else 0.0)

    def peer_area(peer: dict) -> float:
        return peer["area"] - (peer["inset_area"] if tube else 0.0)

    out: dict = {}
    if ours.get("status") == "ok" and exact and "median_s" in exact:
        # what a user takes away (the region at REGION_TOL) against CGAL's exact offset
        out["ratio_region_exact"] = (ours["total_s"] + ours["region_s"]) / peer_s(exact)
    if ours.get("status") == "ok" and "median_s" in cgal:
        out["ratio_total"] = ours["total_s"] / peer_s(cgal)
        out["area_diff"] = abs(ours["area"] - peer_area(cgal))
        if "exact_area" in ours:
            out["cgal_exact_diff"] = abs(peer_area(cgal) - ours["exact_area"])
    if ours.get("status") == "ok" and "exact_area" in ours:
        out["ours_exact_diff"] = abs(ours["area"] - ours["exact_area"])
    return out


# ----------------------------------------------------------------- statistics
def growth_exponent(ns: list[int], times: list[float]) -> float | None:
    """Least-squares slope of log time on log n (None with fewer than two points)."""
    if len(ns) < 2:
        return None
    xs, ys = [math.log(n) for n in ns], [math.log(t) for t in times]
    mx, my = statistics.fmean(xs), statistics.fmean(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys, strict=True)) / sxx if sxx else None


def growth(doc: dict) -> dict:
    """The fitted exponents over the n-gon cases that finished (each series on its own n)."""
    rows = [c for c in doc["shape_cases"] if c["kind"] == "ngon"]
    out: dict = {}
    for key, pick in (("ours_total_s", lambda c: c["ours"].get("total_s")),
                      ("ours_cpu_s", lambda c: c["ours"].get("total_cpu_s")),
                      ("cgal_offset_s", lambda c: c.get("cgal", {}).get("median_s"))):
        pts = [(c["n"], pick(c)) for c in rows if pick(c)]
        out[key] = {"exponent": growth_exponent([n for n, _ in pts], [t for _, t in pts]),
                    "ns": [n for n, _ in pts]}
    return out


def percentile(values: list[float], q: float) -> float:
    """Nearest-rank percentile (q in (0, 100])."""
    ordered = sorted(values)
    return ordered[max(0, math.ceil(q / 100 * len(ordered)) - 1)]


def glyph_stats(doc: dict) -> dict | None:
    done = [c["ours"] for c in doc["shape_cases"]
            if c["kind"] == "glyph" and c["ours"].get("status") == "ok"]
    if not done:
        return None
    wall = [o["total_s"] for o in done]
    cpu = [o["total_cpu_s"] for o in done]
    region = [o["region_s"] for o in done if "region_s" in o]  # (not in runs before session 18)
    failed = sum(1 for c in doc["shape_cases"]
                 if c["kind"] == "glyph" and c["ours"].get("status") != "ok")
    return {"contours": len(done), "failed": failed,
            "chars": "".join(dict.fromkeys(c["char"] for c in doc["shape_cases"] if c["kind"] == "glyph")),
            "total_s": math.fsum(wall), "median_s": statistics.median(wall),
            "p95_s": percentile(wall, 95), "max_s": max(wall), "total_cpu_s": math.fsum(cpu),
            "p95_cpu_s": percentile(cpu, 95), "max_cpu_s": max(cpu),
            "region_median_s": statistics.median(region) if region else None,
            "region_total_s": math.fsum(region) if region else None}


# ----------------------------------------------------------------- the group
def main(args) -> int:
    """``python -m benchmarks --group shapes``: run the cases, write the JSON, report."""
    from benchmarks.common import machine, spawn

    cases = get_shape_cases(args.case, args.large, args.all_glyphs)
    notes = [n for n in [font_note()] if n]
    if args.list:
        for c in cases:
            print(f"{c.name:16} {c.note}")
        return 0
    cgal_dir, note = (None, "CGAL peer skipped (--no-cgal)") if args.no_cgal else peers.build()
    notes.append(note)
    print("\n".join(notes), file=sys.stderr)
    workdir = peers.CACHE / "inputs"
    workdir.mkdir(parents=True, exist_ok=True)
    doc: dict = {"machine": machine(), "repeat": args.repeat,
                 "peer_repeat": args.peer_repeat or args.repeat, "timeout_s": args.timeout,
                 "region_tol": REGION_TOL, "cgal_eps": EPS, "notes": notes, "shape_cases": []}
    for case in cases:
        print(f"... {case.name}", file=sys.stderr, flush=True)
        result, partial, failure = spawn(["shape", case.name, str(args.repeat)], args.timeout)
        if result is None:  # the runs that finished still give the timed span
            runs = list({p["run"]: p for p in partial}.values())
            result = {"status": "timeout" if "timeout" in failure else "crash", "error": failure,
                      "completed_runs": len(runs)}
            result.update({key: statistics.median(r[key] for r in runs)
                           for key in ("total_s", "total_cpu_s") if runs})
        rec = {"name": case.name, "kind": case.kind, "n": case.n, "char": case.char,
               "contour": case.contour, "note": case.note, "ours": result}
        if cgal_dir is not None and case.kind in POLYGON_KINDS:
            path = workdir / f"offset_{case.name}.txt"
            write_offset_input(case, path)
            rec["cgal"] = run_cgal(cgal_dir / peers.OFFSET_BINARY, path,
                                   args.peer_repeat or args.repeat, args.timeout)
            rec["cgal_exact"] = run_cgal(cgal_dir / peers.EXACT_OFFSET_BINARY, path,
                                         args.peer_repeat or args.repeat, args.timeout,
                                         exact=True)
            rec["compare"] = compare(result, rec["cgal"], rec["cgal_exact"],
                                     tube=case.kind == "tube")
        elif case.kind in POLYGON_KINDS:
            rec["compare"] = compare(result, {})
        doc["shape_cases"].append(rec)
        doc["growth"], doc["glyphs"] = growth(doc), glyph_stats(doc)
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(doc, indent=1) + "\n")
    print_report(doc)
    print(f"JSON written to {args.json}")
    return 0


def merged(docs: list[dict]) -> dict:
    """One shapes document of several runs: the first one's settings, every case (a case
    in a later document replaces the same case of an earlier one), n-gons by n, the growth
    and glyph statistics recomputed."""
    by_name: dict = {}
    for doc in docs:
        by_name.update({c["name"]: c for c in doc["shape_cases"]})
    order = {"ngon": 0, "tube": 1, "offset": 2, "glyph": 3}
    cases = sorted(by_name.values(), key=lambda c: (order[c["kind"]], c["n"], 0)
                   if c["kind"] != "glyph"
                   else (order["glyph"], ALL_GLYPHS.find(c["char"]), c["contour"]))
    out = {**docs[0], "shape_cases": cases}
    if len(docs) > 1:
        out["notes"] = [n for doc in docs for n in doc.get("notes", [])]
        out["repeat"] = "/".join(str(doc["repeat"]) for doc in docs)
    out["growth"], out["glyphs"] = growth(out), glyph_stats(out)
    return out


def worker(name: str, repeat: int, emit) -> dict:
    return run_ours(get_shape_cases([name])[0], repeat, emit)


# ----------------------------------------------------------------- reports
def _g(v, digits=3) -> str:
    """A time or a difference to ``digits`` significant digits (whole from 10^digits on)."""
    if v is None:
        return "—"
    return f"{v:.0f}" if abs(v) >= 10**digits else f"{v:.{digits}g}"


def ngon_rows(doc: dict, kind: str = "ngon") -> list[list[str]]:
    """The table rows of the n-gon (``kind`` "ngon"), tube ("tube") or offset ("offset")
    cases."""
    rows = []
    for c in doc["shape_cases"]:
        if c["kind"] != kind:
            continue
        o, g, cmp = c["ours"], c.get("cgal", {}), c.get("compare", {})
        e = c.get("cgal_exact", {})
        status = "ok" if o["status"] == "ok" else f"{o['status']}: {o.get('error', '')}"
        cgal = _g(g.get("median_s")) if "median_s" in g else g.get("error", "—")
        exact = _g(e.get("median_s")) if "median_s" in e else e.get("error", "—")
        # a tube's area is the offset's minus the inset's
        cgal_area = g.get("area") if "area" not in g or kind != "tube" else g["area"] - g["inset_area"]
        rows.append([str(c["n"]), status, str(o.get("arcs", "—")), str(o.get("faces", "—")),
                     _g(o.get("total_s")), _g(o.get("total_cpu_s")), _g(o.get("region_s")),
                     cgal, _g(g.get("inset_s")), _g(cmp.get("ratio_total"), 4),
                     polygon_sums._f(o.get("area"), 7), polygon_sums._f(cgal_area, 7),
                     _g(cmp.get("area_diff"), 2), _g(cmp.get("ours_exact_diff"), 2),
                     _g(cmp.get("cgal_exact_diff"), 2), exact, _g(e.get("inset_s")),
                     _g(cmp.get("ratio_region_exact"), 4), polygon_sums._f(o.get("peak_rss_mb"), 0)])
    return rows


NGON_COLUMNS = ("n", "status", "arcs", "faces", "ours s", "ours cpu s", "region s", "CGAL s",
                "CGAL inset s", "ours/CGAL", "area (ours)", "area (CGAL)", "|Δ area|",
                "|ours − exact|", "|CGAL − exact|", "CGAL exact s", "CGAL exact inset s",
                "(ours + region)/exact", "peak MB")
GLYPH_COLUMNS = ("contours", "chars", "median s", "p95 s", "max s", "total s", "total cpu s",
                 "region median s", "region total s", "failed")


def _glyph_row(st: dict) -> list[str]:
    chars = "the 62 digits and letters" if set(st["chars"]) == set(ALL_GLYPHS) else st["chars"]
    return [str(st["contours"]), chars, _g(st["median_s"]), _g(st["p95_s"]),
            _g(st["max_s"]), _g(st["total_s"]), _g(st["total_cpu_s"]),
            _g(st.get("region_median_s")), _g(st.get("region_total_s")), str(st["failed"])]


def _growth_line(doc: dict) -> str:
    g = doc.get("growth") or growth(doc)
    parts = [f"{label} n^{_g(g[key]['exponent'])}" for key, label in
             (("ours_total_s", "ours (wall)"), ("ours_cpu_s", "ours (CPU)"),
              ("cgal_offset_s", "CGAL offset")) if g[key]["exponent"] is not None]
    return "growth exponents (least squares of log time on log n): " + (", ".join(parts) or "—")


def print_report(doc: dict, console=None) -> None:
    from rich.console import Console
    from rich.table import Table

    console = console or Console(width=220)

    def polygon_table(kind: str, title: str) -> Table:
        t = Table(title=title)
        for col in NGON_COLUMNS:
            t.add_column(col, justify="left" if col == "status" else "right")
        for row in ngon_rows(doc, kind):
            t.add_row(*row)
        return t

    if ngon_rows(doc):
        console.print(polygon_table("ngon", (
            f"n-gon ⊕ circle r = 1/5, filled (s: median wall of {doc['repeat']}; region at "
            f"{doc['region_tol']:g}, outside the total; CGAL approximated_offset_2, ε = "
            f"{doc['cgal_eps']:g})")))
        console.print(_growth_line(doc))
    if ngon_rows(doc, "tube"):
        console.print(polygon_table("tube", (
            "tube: n-gon's boundary ⊕ circle r = 1/5, the curve sum (CGAL: offset and inset, "
            "their sum in the ratios; areas: offset − inset)")))
    if ngon_rows(doc, "offset"):
        console.print(polygon_table("offset", (
            f"offset: random simple n-gon ⊕ circle r = {OFFSET_RADIUS}, filled (areas against "
            "CGAL's approximated offset; no closed form)")))
    glyphs = [c for c in doc["shape_cases"] if c["kind"] == "glyph"]
    if glyphs:
        g = Table(title="glyph contours ⊕ circle r = 1/50 em (DejaVu Sans), to face degrees")
        for col in ("contour", "pieces", "status", "arcs", "faces", "s", "cpu s", "peak MB"):
            g.add_column(col, justify="left" if col in ("contour", "status") else "right")
        for c in glyphs:
            o = c["ours"]
            g.add_row(c["name"], str(c["n"]), o["status"] if o["status"] == "ok" else f"{o['status']}: {o.get('error', '')}",
                      str(o.get("arcs", "—")), str(o.get("faces", "—")), _g(o.get("total_s")),
                      _g(o.get("total_cpu_s")), polygon_sums._f(o.get("peak_rss_mb"), 0))
        console.print(g)
        st = doc.get("glyphs") or glyph_stats(doc)
        if st:
            s = Table(title="glyph contours: per contour (wall s)")
            for col in GLYPH_COLUMNS:
                s.add_column(col, justify="right")
            s.add_row(*_glyph_row(st))
            console.print(s)
    for note in doc.get("notes", []):
        console.print(note)


def markdown(doc: dict) -> str:
    """The README's tables of a shapes document."""
    def table(columns, rows) -> list[str]:
        def line(cells) -> str:  # a '|' in a cell is escaped (GitHub markdown)
            return "| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |"

        return [line(columns), "|" + "---|" * len(columns), *map(line, rows)]

    lines = [*table(NGON_COLUMNS, ngon_rows(doc)), "", _growth_line(doc)] if ngon_rows(doc) else []
    if ngon_rows(doc, "tube"):
        lines += ["", "The tube (curve sum; CGAL: offset + inset, areas offset − inset):", "",
                  *table(NGON_COLUMNS, ngon_rows(doc, "tube"))]
    if ngon_rows(doc, "offset"):
        lines += ["", f"Offsets of random simple n-gons (reflex corners) by r = {OFFSET_RADIUS} "
                  "(areas against CGAL's approximated offset):", "",
                  *table(NGON_COLUMNS, ngon_rows(doc, "offset"))]
    st = doc.get("glyphs") or glyph_stats(doc)
    if st:
        lines += ["", *table(GLYPH_COLUMNS, [_glyph_row(st)])]
    return "\n".join(lines)


def plot(doc: dict, out: Path = PLOT) -> Path:
    """Time against n, log-log, ours (wall, CPU) and CGAL's offset, with the fitted lines."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = [c for c in doc["shape_cases"] if c["kind"] == "ngon"]
    g = doc.get("growth") or growth(doc)
    fig, ax = plt.subplots(figsize=(6.4, 4.4), dpi=120)
    for key, label, pick, style in (
            ("ours_total_s", "ours, to face degrees (wall)", lambda c: c["ours"].get("total_s"), "o-"),
            ("ours_cpu_s", "ours (CPU)", lambda c: c["ours"].get("total_cpu_s"), "s--"),
            ("cgal_offset_s", f"CGAL approximated_offset_2 (ε = {doc['cgal_eps']:g})",
             lambda c: c.get("cgal", {}).get("median_s"), "^-")):
        pts = [(c["n"], pick(c)) for c in rows if pick(c)]
        if not pts:
            continue
        k = g[key]["exponent"]
        ax.loglog([n for n, _ in pts], [t for _, t in pts], style,
                  label=label + ("" if k is None else f": ~n^{k:.2f}"))
    ns = sorted({c["n"] for c in rows})
    ax.set_xticks(ns, [str(n) for n in ns])
    ax.set_xticks([], minor=True)
    ax.set_xlabel("n (polygon vertices)")
    ax.set_ylabel("seconds")
    ax.set_title("convex n-gon ⊕ circle of radius 1/5, filled")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out)
    plt.close(fig)
    return out
