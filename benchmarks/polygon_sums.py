# ruff: noqa: E501
"""The polygon group (``python -m benchmarks --group polygons``): filled sums of polygons
beside CGAL's exact ``minkowski_sum_2``.

Cases (:func:`polygon_cases`), integer vertices, modelled on the shapes of CGAL's own
Minkowski_sum_2 test data (generated here, not copied): two rectangles (every edge parallel
to two others), an L and a C (a hole) with a square, combs with k teeth, a knife (thin
spikes), a room plan with a star robot (CGAL's ``rooms_star`` example layout), random
star-shaped polygons, random simple polygons (2-opt, :func:`random_simple`: 40 ⊕ 20 by
default, 100 ⊕ 50 with ``--case random_100_50``), a 64-vertex knife ⊕ a 12-gon, a map of
20 random obstacles ⊕ the star robot (one shape of 20 contours; CGAL sums each obstacle
alone, its times and areas added: the sums are disjoint), and
convex n-gons with vertices on a circle for the scaling (n up to 400 with ``--case``). For each case, in a fresh subprocess with the runner's time limit:

* ours: ``minkowski_sum(A, B, filled=True)``, its face degrees, and the region as shapely
  geometry at tolerance 1e-9 (polygon sums have straight arcs only): ``total_s`` (wall,
  median), ``total_cpu_s`` (CPU of the worker), area, rings and holes;
* CGAL: ``benchmarks/cgal_peer/polygon_sum.cpp`` (reduced convolution, exact rationals):
  its ``TIME compute`` (sum + exact area), exact area, holes.

The report gives both times, their ratio, the area difference |ours − CGAL's exact area|
and the holes of each (which must agree).
"""

from __future__ import annotations

import math
import os
import random
import statistics
import subprocess
import time
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any

Point = tuple[int, int]
TOL = 1e-9


@dataclass
class PolygonCase:
    name: str
    a: list[Point]
    b: list[Point]
    note: str = ""
    #: further contours of A, disjoint from it and from each other and far enough apart
    #: that their sums with B are disjoint too (a map of obstacles): CGAL sums each alone
    more: tuple[list[Point], ...] = ()

    @property
    def contours(self) -> list[list[Point]]:
        """Every contour of A."""
        return [self.a, *self.more]



def _rectangle(w: int, h: int, x: int = 0, y: int = 0) -> list[Point]:
    return [(x, y), (x + w, y), (x + w, y + h), (x, y + h)]


def comb(teeth: int, width: int = 2, gap: int = 2, height: int = 6) -> list[Point]:
    """A comb: a base bar with ``teeth`` rectangular teeth pointing up."""
    pitch = width + gap
    length = teeth * pitch - gap
    points = [(0, 0), (length, 0)]
    for k in reversed(range(teeth)):
        x = k * pitch
        points += [(x + width, 1), (x + width, 1 + height), (x, 1 + height), (x, 1)]
    return _simplified(points)  # the outer teeth's sides run on into the bar's


def knife(spikes: int) -> list[Point]:
    """A handle with ``spikes`` thin triangular blades (sharp reflex corners)."""
    points = [(0, 0), (4, 0)]
    for k in range(spikes):
        points += [(4 + 3 * k + 1, 20), (4 + 3 * k + 3, 0)]
    points += [(4 + 3 * spikes, -2), (0, -2)]
    return _simplified(points)


def _simplified(points: list[Point]) -> list[Point]:
    """Drop repeated and collinear consecutive vertices (a straight angle is no corner)."""
    out: list[Point] = []
    for p in points:
        if out and p == out[-1]:
            continue
        out.append(p)
    changed = True
    while changed:
        changed = False
        for k in range(len(out)):
            (ax, ay), (bx, by), (cx, cy) = out[k - 1], out[k], out[(k + 1) % len(out)]
            if (bx - ax) * (cy - ay) - (by - ay) * (cx - ax) == 0:
                del out[k]
                changed = True
                break
    return out


ROOMS = [(0, 8), (0, 0), (17, 0), (17, 18), (0, 18), (0, 9), (6, 9), (6, 10), (1, 10), (1, 17),
         (8, 17), (8, 14), (9, 14), (9, 17), (16, 17), (16, 10), (9, 10), (8, 9), (16, 9),
         (16, 1), (9, 1), (9, 8), (8, 8), (8, 1), (1, 1), (1, 8)]  # a room plan (one wall)
STAR_ROBOT = [(0, -3), (1, -1), (3, 0), (1, 1), (0, 3), (-1, 1), (-3, 0), (-1, -1)]


def random_star(n: int, seed: int, radius: int = 100) -> list[Point]:
    """A random star-shaped polygon: n integer vertices at increasing angles, random radii
    (fixed seed: the same polygon every run)."""
    rng = random.Random(seed)
    angles = sorted(rng.uniform(0, 2 * math.pi) for _ in range(n))
    points = [(round(r * math.cos(t)), round(r * math.sin(t)))
              for t in angles for r in [rng.uniform(0.3, 1.0) * radius]]
    return _simplified(points)


def random_simple(n: int, seed: int, size: int = 100) -> list[Point]:
    """A random simple polygon (not star-shaped in general) on n integer points of a
    size × size grid, no three of them collinear: a random order untangled by 2-opt moves
    (reverse the chain between two crossing edges, which shortens the tour, until no two
    edges cross; the approach of CGAL's ``random_polygon_2``), counter-clockwise. Fixed
    seed: the same polygon every run. A grid too small for n such points (at most 2 per
    row: 2·size in all) is refused, as is one where random draws stop finding them."""
    if n > 2 * size:
        raise ValueError(f"no {n} points of a {size} × {size} grid avoid three on a line "
                         f"(at most {2 * size})")
    rng = random.Random(seed)
    points: list[Point] = []
    for _ in range(1000 * n):
        p = (rng.randrange(size), rng.randrange(size))
        if p not in points and not any(_cross(q, r, p) == 0 for i, q in enumerate(points)
                                       for r in points[i + 1:]):
            points.append(p)
        if len(points) == n:
            break
    else:
        raise ValueError(f"{1000 * n} random points of a {size} × {size} grid gave only "
                         f"{len(points)} of {n} with no three on a line")
    rng.shuffle(points)
    untangled = False
    while not untangled:
        untangled = True
        for i in range(n):
            for j in range(i + 2, n - (i == 0)):
                a, b, c, d = points[i], points[i + 1], points[j], points[(j + 1) % n]
                if (_cross(a, b, c) > 0) != (_cross(a, b, d) > 0) and \
                        (_cross(c, d, a) > 0) != (_cross(c, d, b) > 0):
                    points[i + 1:j + 1] = reversed(points[i + 1:j + 1])
                    untangled = False
    area2 = sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(points, points[1:] + points[:1], strict=True))
    return points if area2 > 0 else points[::-1]


def obstacle_map() -> list[list[Point]]:
    """A 5 × 4 grid of random simple obstacles (6 to 9 vertices within 10 × 10, 30 apart:
    their sums with the star robot, 6 wide, stay apart)."""
    return [[(x + 30 * (k % 5), y + 30 * (k // 5)) for x, y in
             random_simple(6 + k % 4, 40 + k, 10)] for k in range(20)]


def _cross(a: Point, b: Point, c: Point) -> int:
    """(b − a) × (c − a): positive when a, b, c turn left."""
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def circle_gon(n: int, radius: int = 10**4) -> list[Point]:
    """A convex n-gon with integer vertices near a circle (rounded, then simplified)."""
    return _simplified([(round(radius * math.cos(2 * math.pi * k / n)),
                         round(radius * math.sin(2 * math.pi * k / n))) for k in range(n)])


def polygon_cases() -> list[PolygonCase]:
    square = _rectangle(1, 1)
    cases = [
        PolygonCase("rectangles", _rectangle(2, 1), square, "[0,2]x[0,1] ⊕ unit square: all edges parallel"),
        PolygonCase("l_square", [(0, 0), (4, 0), (4, 1), (1, 1), (1, 3), (0, 3)], square, "L ⊕ unit square"),
        PolygonCase("c_hole", [(0, 0), (10, 0), (10, 4), (8, 4), (8, 2), (2, 2), (2, 8), (8, 8),
                                (8, 5), (10, 5), (10, 10), (0, 10)], _rectangle(2, 2),
                    "C ⊕ 2x2 square: the slit closes, a hole"),
        PolygonCase("comb_4", comb(4), square, "comb of 4 teeth ⊕ unit square"),
        PolygonCase("comb_8", comb(8), _rectangle(3, 1), "comb of 8 teeth ⊕ 3x1 (gaps close)"),
        PolygonCase("knife_4", knife(4), [(0, 0), (2, 0), (1, 1)], "knife of 4 blades ⊕ triangle"),
        PolygonCase("rooms_star", ROOMS, STAR_ROBOT, "room plan ⊕ star robot (CGAL's rooms_star layout)"),
        PolygonCase("random_16", random_star(16, 1), random_star(8, 2, 20), "random star 16 ⊕ random star 8"),
    ]
    obstacles = obstacle_map()
    cases += [
        PolygonCase("map_20", obstacles[0], STAR_ROBOT, "a map of 20 random obstacles ⊕ a "
                    "star robot (CGAL: each obstacle alone, the times added)",
                    tuple(obstacles[1:])),
        PolygonCase("random_40_20", random_simple(40, 3), random_simple(20, 4, 40),
                    "random simple 40 ⊕ 20 (2-opt, integer grid)"),
        PolygonCase("random_100_50", random_simple(100, 5, 200), random_simple(50, 6, 60),
                    "random simple 100 ⊕ 50 (2-opt, integer grid)"),
        PolygonCase("knife_30_12gon", [(100 * x, 100 * y) for x, y in knife(30)], circle_gon(12, 100),
                    "64-vertex knife ⊕ 12-gon (holes between the blades)"),
    ]
    for n in (8, 16, 32, 64, 128, 256, 400):
        cases.append(PolygonCase(f"ngon_{n}", circle_gon(n), square, f"convex {n}-gon ⊕ unit square (scaling)"))
    return cases


DEFAULT_CASES = ("rectangles", "l_square", "c_hole", "comb_4", "comb_8", "knife_4",
                 "rooms_star", "random_16", "ngon_8", "ngon_16", "ngon_32", "random_40_20",
                 "knife_30_12gon", "map_20")


def get_polygon_cases(names: list[str] | None) -> list[PolygonCase]:
    by_name = {c.name: c for c in polygon_cases()}
    names = list(names or DEFAULT_CASES)
    unknown = [n for n in names if n not in by_name]
    if unknown:
        raise SystemExit(f"unknown polygon case(s): {', '.join(unknown)}; known: {', '.join(by_name)}")
    return [by_name[n] for n in names]


# ----------------------------------------------------------------- ours (in the worker)
def timed_runs(compute: Callable[[], Any], repeat: int, emit=None,
               describe: Callable[[Any], dict] | None = None,
               then: Callable[[Any], object] | None = None) -> dict:
    """Time ``compute()`` ``repeat`` times after a first run, each run cold (the library's
    caches emptied): the medians of ``total_s`` (wall) and ``total_cpu_s`` (CPU of this
    process), the first run's apart (``first_s``, ``first_cpu_s``: it also pays the
    process's one-time costs — lazy imports, FLINT's first calls — which a user pays once
    per process, and CGAL's peer times its sum inside a running process), the peak RSS,
    and ``describe(result)`` of the first run (outside the timed span). ``then(result)``,
    when given, is a further stage timed apart on every run (the shapes group's region):
    its median ``then_s``, the first run's ``first_then_s`` (which pays that stage's own
    imports: shapely's, the approximation's). A library error ends it as
    ``{"status": "error", ...}``. Shared by the polygon and shapes groups."""
    from benchmarks.common import clear_caches, rss_mb
    from minkowski_exact.errors import MinkowskiError

    runs = []
    info: dict = {}
    for k in range(repeat + 1):
        clear_caches()
        start, cpu = time.perf_counter(), time.process_time()
        try:
            result = compute()
            runs.append({"total_s": time.perf_counter() - start,
                         "total_cpu_s": time.process_time() - cpu})
            if then is not None:
                start = time.perf_counter()
                then(result)
                runs[-1]["then_s"] = time.perf_counter() - start
            if emit:
                emit({"run": k, **runs[-1]})
            if k == 0 and describe is not None:
                info = describe(result)
        except MinkowskiError as exc:
            return {"status": "error", "error": type(exc).__name__, "message": str(exc)[:300],
                    "peak_rss_mb": rss_mb()}
    first, timed = runs[0], runs[1:]
    keys = ("total_s", "total_cpu_s", *(("then_s",) if then is not None else ()))
    return {"status": "ok", **info, "runs": len(timed), "peak_rss_mb": rss_mb(),
            "load_average": list(os.getloadavg()),
            "first_s": first["total_s"], "first_cpu_s": first["total_cpu_s"],
            **({"first_then_s": first["then_s"]} if then is not None else {}),
            **{key: statistics.median(r[key] for r in timed) for key in keys}}


def run_ours(case: PolygonCase, repeat: int, emit=None) -> dict:
    """Time the filled sum on ``case`` ``repeat`` times (fresh object, caches emptied)."""
    from minkowski_exact import minkowski_sum
    from minkowski_exact.curves import PiecewiseCurve, Shape

    def compute():
        # the shapes made afresh too: a curve keeps data derived from it once asked
        a = Shape(tuple(PiecewiseCurve.polygon(c) for c in case.contours))
        s = minkowski_sum(a, PiecewiseCurve.polygon(case.b), filled=True)
        return s, s.region(TOL)

    def describe(result) -> dict:
        s, region = result
        return {**region_info(region), "arcs": len(s.edges()), "faces": len(s.faces()) - 1}

    return timed_runs(compute, repeat, emit, describe)


def region_info(region) -> dict:
    """Area, rings and holes of a shapely (Multi)Polygon. The holes are counted as CGAL
    counts them, the bounded parts of the complement: an island touching a hole's ring at
    two points splits the hole in two, where OGC's valid form keeps one interior ring
    and makes the island a polygon of its own (helper-18's hunt, session 19)."""
    import shapely

    polygons = list(getattr(region, "geoms", [region]))
    if region.is_empty:
        return {"area": 0.0, "rings": 0, "holes": 0}
    xmin, ymin, xmax, ymax = region.bounds
    frame = shapely.box(xmin - 1, ymin - 1, xmax + 1, ymax + 1)
    rest = frame.difference(region)
    parts = list(getattr(rest, "geoms", [rest]))
    holes = sum(1 for part in parts if not part.intersects(frame.exterior))
    return {"area": region.area, "rings": len(polygons), "holes": holes}


# ----------------------------------------------------------------- CGAL peer
def write_input(case: PolygonCase, path: Path, contour: int = 0) -> None:
    """The peer's input: contour ``contour`` of A, and B."""
    lines = [f"# {case.name}: {case.note}", "A",
             *(f"{x} {y}" for x, y in case.contours[contour]),
             "B", *(f"{x} {y}" for x, y in case.b)]
    path.write_text("\n".join(lines) + "\n")


def run_peer(command: list[str], repeat: int, timeout: float) -> tuple[list[dict], str | None]:
    """Run a polygon peer ``repeat`` times, one process each: (the reports, error or None).

    A report maps the first word of each output line to the rest ("area" -> "6", ...),
    except ``TIME <what> <seconds> s`` lines, which give ``"TIME <what>"`` -> seconds."""
    reports = []
    try:
        for _ in range(repeat):
            proc = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
            if proc.returncode != 0:
                return reports, f"exit {proc.returncode}: {proc.stderr.strip()[-200:]}"
            report: dict = {}
            for line in proc.stdout.splitlines():
                words = line.split()
                if len(words) >= 3 and words[0] == "TIME":
                    report[f"TIME {words[1]}"] = float(words[2])
                elif words:
                    report[words[0]] = line.split(" ", 1)[1].strip() if len(words) > 1 else ""
            reports.append(report)
    except subprocess.TimeoutExpired:
        return reports, f"timeout ({timeout:.0f} s)"
    return reports, None


def run_cgal(binary: Path, case: PolygonCase, workdir: Path, repeat: int,
             timeout: float) -> dict:
    """Median compute time, exact area and holes of CGAL's sum, one process per run; for
    a map of several contours, each contour ⊕ B alone, the times, areas and holes added
    (the sums are disjoint)."""
    total: dict = {"median_s": 0.0, "runs": repeat, "area": Fraction(0), "holes": 0}
    for k in range(len(case.contours)):
        path = workdir / f"polygon_{case.name}_{k}.txt"
        write_input(case, path, k)
        reports, error = run_peer([str(binary), str(path)], repeat, timeout)
        if error:
            return {"error": error}
        total["median_s"] += statistics.median(r["TIME compute"] for r in reports)
        total["area"] += Fraction(reports[-1]["area"])
        total["holes"] += int(reports[-1]["holes"].split()[0])
    return {**total, "area": str(total["area"])}


def compare(ours: dict, cgal: dict) -> dict:
    """The ratio of the times and the agreement of the results."""
    out: dict = {}
    if ours.get("status") == "ok" and "median_s" in cgal:
        out["ratio_total"] = ours["total_s"] / cgal["median_s"]
        out["area_error"] = abs(ours["area"] - float(Fraction(cgal["area"])))
        out["holes_agree"] = ours["holes"] == cgal["holes"]
    return out


def print_polygon_report(doc: dict, console=None) -> None:
    from rich.console import Console
    from rich.table import Table

    console = console or Console(width=200)
    t = Table(title="polygon sums, filled (s: median wall; cpu: median CPU of our worker)")
    for col in ("case", "|A|", "|B|", "status", "arcs", "faces", "ours s", "cpu s", "CGAL s",
                "ours/CGAL", "area", "|Δarea|", "holes (CGAL)"):
        t.add_column(col, justify="left" if col in ("case", "status") else "right")
    for c in doc["polygon_cases"]:
        o, g, cmp = c["ours"], c.get("cgal", {}), c.get("compare", {})
        status = o["status"] if o["status"] == "ok" else f"{o['status']}: {o.get('error', '')}"
        t.add_row(c["name"], str(c["vertices"][0]), str(c["vertices"][1]), status,
                  str(o.get("arcs", "—")), str(o.get("faces", "—")),
                  _f(o.get("total_s")), _f(o.get("total_cpu_s")),
                  _f(g.get("median_s"), 5) if "median_s" in g else g.get("error", "—"),
                  _f(cmp.get("ratio_total"), 0), _f(o.get("area"), 4),
                  _f(cmp.get("area_error"), 12) if "area_error" in cmp else "—",
                  f"{o.get('holes', '—')} ({g.get('holes', '—')})")
    console.print(t)


def _f(v, digits=3) -> str:  # (used by the shapes group's report too)
    return "—" if v is None else f"{v:.{digits}f}"
