"""Random shapes for the randomized cross-checks (tests/test_reliability.py, sections 9
and 10) and their references.

* Simple polygons with integer vertices: :func:`simple_polygons` and the pairs of
  :func:`polygon_pairs` (a random point set put in order by 2-opt untangling, or a
  star-shaped polygon), each checked exactly with integer orientation tests by
  :func:`is_simple`.
* :func:`cgal_polygon_sum`: the exact area and the holes of A ⊕ B by CGAL's
  ``minkowski_sum_2`` (the project's polygon peer, where it is built), else
  :func:`clipper_polygon_sum`: the area, outer rings and holes by pyclipper, on
  coordinates scaled by 10^6, with the bound on the area error of Clipper's rounding of
  intersection points to integers.
* :func:`clipper_filled_offset`: the area of the filled contour ⊕ disk of radius r by
  pyclipper's round offset of a dense sampling, with the bound on its error (sampling,
  ArcTolerance, rounding).

The references are floats; their tolerances are bounds on their own errors (see each
function). Nothing here decides a count for the library.
"""

from __future__ import annotations

import math
import subprocess
import tempfile
from collections.abc import Sequence
from fractions import Fraction
from pathlib import Path

import pyclipper
from hypothesis import strategies as st

Point = tuple[int, int]

#: Clipper's coordinates for the polygon sums: the integer vertices times this.
POLYGON_SCALE = 10**6


def orientation(a: Point, b: Point, c: Point) -> int:
    """The sign of the cross product (b − a) × (c − a): 1 left turn, −1 right, 0 collinear."""
    cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return (cross > 0) - (cross < 0)


def _on_segment(a: Point, b: Point, p: Point) -> bool:
    """Whether p, collinear with a and b, lies on the closed segment ab."""
    return (min(a[0], b[0]) <= p[0] <= max(a[0], b[0])
            and min(a[1], b[1]) <= p[1] <= max(a[1], b[1]))


def segments_meet(a: Point, b: Point, c: Point, d: Point) -> bool:
    """Whether the closed segments ab and cd have a common point (exact)."""
    o1, o2, o3, o4 = (orientation(c, d, a), orientation(c, d, b), orientation(a, b, c),
                      orientation(a, b, d))
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True
    return ((o1 == 0 and _on_segment(c, d, a)) or (o2 == 0 and _on_segment(c, d, b))
            or (o3 == 0 and _on_segment(a, b, c)) or (o4 == 0 and _on_segment(a, b, d)))


def _cross_properly(a: Point, b: Point, c: Point, d: Point) -> bool:
    return (orientation(c, d, a) * orientation(c, d, b) < 0
            and orientation(a, b, c) * orientation(a, b, d) < 0)


def is_simple(points: Sequence[Point]) -> bool:
    """Whether the closed polygon through the points is simple, exactly: at least three
    distinct vertices, no straight or spike angle (three consecutive vertices never
    collinear), and no two non-adjacent edges with a common point (crossing, touching or
    overlapping)."""
    n = len(points)
    if n < 3 or len(set(points)) < n:
        return False
    for i in range(n):
        a, b = points[i], points[(i + 1) % n]
        if orientation(a, b, points[(i + 2) % n]) == 0:
            return False
        for j in range(i + 2, n - (i == 0)):
            if segments_meet(a, b, points[j], points[(j + 1) % n]):
                return False
    return True


def untangle(points: Sequence[Point], rounds: int = 100) -> list[Point]:
    """2-opt: while two edges cross properly, reverse the chain between them (each
    reversal shortens the perimeter, so this ends; touching and collinear contacts may
    remain: :func:`is_simple` decides)."""
    ring = list(points)
    n = len(ring)
    for _ in range(rounds):
        changed = False
        for i in range(n):
            for j in range(i + 2, n - (i == 0)):
                if _cross_properly(ring[i], ring[i + 1], ring[j], ring[(j + 1) % n]):
                    ring[i + 1:j + 1] = reversed(ring[i + 1:j + 1])
                    changed = True
        if not changed:
            break
    return ring


def signed_area2(points: Sequence[Point]) -> int:
    """Twice the signed area (positive counter-clockwise), exactly."""
    return sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1)
               in zip(points, [*points[1:], points[0]], strict=True))


def counter_clockwise(points: Sequence[Point]) -> list[Point]:
    """The polygon oriented counter-clockwise."""
    return list(points) if signed_area2(points) > 0 else list(reversed(points))


def make_simple(points: Sequence[Point]) -> list[Point] | None:
    """A simple polygon on a subset of the points, or None: untangled by 2-opt, then, while
    it is not simple, a vertex on a neighbouring edge's line (a straight or spike angle) or
    on a non-adjacent edge (touching or overlapping) dropped and the rest untangled again."""
    ring = untangle(points)
    while len(ring) >= 3 and not is_simple(ring):
        n = len(ring)
        drop = None
        for i in range(n):
            if orientation(ring[i - 1], ring[i], ring[(i + 1) % n]) == 0:
                drop = i
                break
        for i in range(n) if drop is None else ():
            a, b = ring[i], ring[(i + 1) % n]
            for j in range(i + 2, n - (i == 0)):
                c, d = ring[j], ring[(j + 1) % n]
                if segments_meet(a, b, c, d):
                    on_ab = [k for k, p in ((j, c), ((j + 1) % n, d))
                             if orientation(a, b, p) == 0 and _on_segment(a, b, p)]
                    drop = on_ab[0] if on_ab else (i + 1) % n
                    break
            if drop is not None:
                break
        if drop is None:  # only repeated points can be left (a proper crossing untangles)
            return None
        ring = untangle(ring[:drop] + ring[drop + 1:])
    return ring if len(ring) >= 3 else None


@st.composite
def permuted_polygons(draw, grid: int, sizes: tuple[int, int]) -> list[Point]:
    """Distinct points of the grid {0, …, grid − 1}², in a random order made simple by
    :func:`make_simple` (rejected, a hypothesis filter, if too few points are left)."""
    cells = st.tuples(st.integers(0, grid - 1), st.integers(0, grid - 1))
    points = draw(st.lists(cells, min_size=sizes[0], max_size=sizes[1], unique=True))
    ring = make_simple(draw(st.permutations(points)))
    if ring is None:
        from hypothesis import reject
        reject()
    assert is_simple(ring)
    return ring


@st.composite
def star_polygons(draw, radius: int, sizes: tuple[int, int]) -> list[Point]:
    """A polygon star-shaped about the origin: integer points at increasing angles (the
    angle's sector is drawn, the point rounded from polar coordinates), kept only if
    simple (rounding can break the order)."""
    n = draw(st.integers(*sizes))
    sectors = sorted(draw(st.lists(st.integers(0, 359), min_size=n, max_size=n, unique=True)))
    ring = []
    for degrees in sectors:
        r = draw(st.integers(max(1, radius // 4), radius))
        angle = math.radians(degrees)
        ring.append((round(r * math.cos(angle)), round(r * math.sin(angle))))
    if not is_simple(ring):
        from hypothesis import reject
        reject()
    return ring


def polyomino_boundary(cells: set[Point]) -> list[Point] | None:
    """The boundary of a union of unit grid cells (lower-left corners), counter-clockwise
    with collinear runs merged, or None if it is not one simple closed curve (cells that
    touch only at a corner, a hole, or several pieces)."""
    step: dict[Point, Point] = {}
    for x, y in cells:
        for start, end, neighbour in (((x, y), (x + 1, y), (x, y - 1)),
                                      ((x + 1, y), (x + 1, y + 1), (x + 1, y)),
                                      ((x + 1, y + 1), (x, y + 1), (x, y + 1)),
                                      ((x, y + 1), (x, y), (x - 1, y))):
            if neighbour not in cells:
                if start in step:  # two boundary edges leave one corner: a pinch
                    return None
                step[start] = end
    ring = [min(step)]
    while step[ring[-1]] != ring[0]:
        ring.append(step[ring[-1]])
    if len(ring) != len(step):  # more than one boundary curve
        return None
    corners = [p for k, p in enumerate(ring)
               if orientation(ring[k - 1], p, ring[(k + 1) % len(ring)]) != 0]
    return corners if is_simple(corners) else None


@st.composite
def polyominoes(draw, grid: int, sizes: tuple[int, int]) -> list[Point]:
    """A polygon bounding random unit cells of a grid x grid square, grown cell by cell
    from a neighbour of the cells so far (overhangs make pockets that a sum can close into
    holes); rejected unless its boundary is one simple curve."""
    n = draw(st.integers(*sizes))
    cells = {(draw(st.integers(0, grid - 1)), draw(st.integers(0, grid - 1)))}
    while len(cells) < n:
        frontier = sorted({(x + dx, y + dy) for x, y in cells
                           for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))
                           if 0 <= x + dx < grid and 0 <= y + dy < grid} - cells)
        cells.add(draw(st.sampled_from(frontier)))
    ring = polyomino_boundary(cells)
    if ring is None:
        from hypothesis import reject
        reject()
    return ring


@st.composite
def rooms(draw) -> list[Point]:
    """A room: the unit cells around a w x h rectangle (w, h from 2 to 4) with a doorway
    of one or two cells cut out of its wall and up to three cells added outside; a pen
    wider than the doorway closes it, leaving a hole (or, as wide, touching it)."""
    w, h = draw(st.integers(2, 4)), draw(st.integers(2, 4))
    wall = [(x, 0) for x in range(w + 2)] + [(w + 1, y) for y in range(1, h + 2)] + \
        [(x, h + 1) for x in range(w, -1, -1)] + [(0, y) for y in range(h, 0, -1)]
    door, width = draw(st.integers(0, len(wall) - 1)), draw(st.integers(1, 2))
    cut = {wall[(door + k) % len(wall)] for k in range(width)}
    cells = set(wall) - cut
    outside = [(x, y) for x in range(-1, w + 3) for y in range(-1, h + 3)
               if x in (-1, w + 2) or y in (-1, h + 2)]
    cells |= set(draw(st.lists(st.sampled_from(outside), max_size=3)))
    ring = polyomino_boundary(cells)
    if ring is None:
        from hypothesis import reject
        reject()
    return ring


def simple_polygons(sizes: tuple[int, int] = (3, 7)) -> st.SearchStrategy[list[Point]]:
    """Random simple polygons with integer vertices, either orientation: on a wide grid
    (coordinates 0 … 40) or star-shaped about the origin (radius up to 30)."""
    return st.one_of(permuted_polygons(41, sizes), star_polygons(30, sizes))


def polygon_pairs() -> st.SearchStrategy[tuple[bool, list[Point], list[Point]]]:
    """(on the grid, A, B), on the grid for half of the pairs: A with up to 12 vertices of a
    6 x 6 grid, bounding up to 12 cells of a 5 x 5 one (a polyomino) or a room with a
    doorway (:func:`rooms`), and B with up to 5
    vertices of a 3 x 3 grid, so that their sums have collinear edges, touching vertices
    and pockets that close into holes; the others :func:`simple_polygons` of up to 7 and
    5 vertices."""
    grid = st.tuples(st.just(True),
                     st.one_of(permuted_polygons(6, (5, 12)), polyominoes(5, (4, 12)),
                               rooms()),
                     permuted_polygons(3, (3, 5)))
    wide = st.tuples(st.just(False), simple_polygons((3, 7)), simple_polygons((3, 5)))
    return st.booleans().flatmap(lambda on_grid: grid if on_grid else wide)


def tree_parts(tree) -> tuple[float, int, int, float]:
    """Area, outer rings, holes and total perimeter of a Clipper PolyTree (integer units)."""
    area, outer, holes, length = 0.0, 0, 0, 0.0
    todo = list(tree.Childs)
    while todo:
        node = todo.pop()
        ring = abs(pyclipper.Area(node.Contour))
        area, outer, holes = ((area - ring, outer, holes + 1) if node.IsHole
                              else (area + ring, outer + 1, holes))
        contour = node.Contour
        length += sum(math.dist(p, q) for p, q in zip(contour, [*contour[1:], contour[0]],
                                                      strict=True))
        todo += node.Childs
    return area, outer, holes, length


def clipper_polygon_sum(a: Sequence[Point], b: Sequence[Point]) -> tuple[float, int, int, float]:
    """(area, outer rings, holes, area error bound) of A ⊕ B for filled simple polygons,
    by one pyclipper union on the vertices times :data:`POLYGON_SCALE`.

    A ⊕ B = (∂A ⊕ ∂B) ∪ (A + b0) ∪ (a0 + B) for vertices a0 of A and b0 of B (if z − ∂B
    misses ∂A, one of the connected regions A, z − B contains the other), and ∂A ⊕ ∂B is
    the union of the parallelograms edge ⊕ edge (those of parallel edges are segments,
    without area, left out; a sum of two regular closed sets has no such spikes). All of
    them have exact integer vertices and are oriented counter-clockwise, so one union
    under the non-zero rule is A ⊕ B. (pyclipper's MinkowskiSum unites the parallelograms
    first, rounding their intersections, and a second union with A + b0 then leaves
    slivers of about 10^-6 units: false holes.) The output is strictly simple: a ring
    touching itself at a vertex is split there, so a hole pinched against the outer ring
    at one point (a bounded component of the complement, as in shapely's valid polygons)
    counts as a hole.

    The union rounds every intersection point to the nearest integer, a move of at most
    √2/2 units: the boundary it returns lies within δ = √2/2 / scale of the exact one, so
    the areas differ by at most the area of the δ-band about the boundary,
    2δ·L + 2πδ²·(rings) with L its length (the band's level curves are at most 2πδ longer
    than the boundary per ring).
    """
    k = POLYGON_SCALE
    a = [(x * k, y * k) for x, y in counter_clockwise(a)]
    b = [(x * k, y * k) for x, y in counter_clockwise(b)]
    paths = [[(x + b[0][0], y + b[0][1]) for x, y in a],
             [(x + a[0][0], y + a[0][1]) for x, y in b]]
    for a0, a1 in zip(a, [*a[1:], a[0]], strict=True):
        for b0, b1 in zip(b, [*b[1:], b[0]], strict=True):
            quad = [(a0[0] + b0[0], a0[1] + b0[1]), (a1[0] + b0[0], a1[1] + b0[1]),
                    (a1[0] + b1[0], a1[1] + b1[1]), (a0[0] + b1[0], a0[1] + b1[1])]
            twice = signed_area2(quad)
            if twice != 0:
                paths.append(quad if twice > 0 else quad[::-1])
    clipper = pyclipper.Pyclipper()
    clipper.StrictlySimple = True  # a hole touching the outer ring at a point stays a hole
    clipper.AddPaths(paths, pyclipper.PT_SUBJECT, True)
    tree = clipper.Execute2(pyclipper.CT_UNION, pyclipper.PFT_NONZERO, pyclipper.PFT_NONZERO)
    area, outer, holes, length = tree_parts(tree)
    delta = math.sqrt(2) / 2
    bound = 2 * delta * length + 2 * math.pi * delta**2 * (outer + holes)
    return area / k**2, outer, holes, bound / k**2


def cgal_polygon_sum(binary: Path, a: Sequence[Point],
                     b: Sequence[Point]) -> tuple[Fraction, int]:
    """(exact area, holes) of A ⊕ B by CGAL's ``minkowski_sum_2`` through the project's
    polygon peer (benchmarks/cgal_peer/polygon_sum.cpp, input format of its
    polygon_input.h; the peer orients the polygons itself)."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "pair.txt"
        path.write_text("\n".join(["A", *(f"{x} {y}" for x, y in a),
                                    "B", *(f"{x} {y}" for x, y in b)]) + "\n")
        proc = subprocess.run([str(binary), str(path)], capture_output=True, text=True,
                              timeout=60, check=True)
    report = dict(line.split(" ", 1) for line in proc.stdout.splitlines() if " " in line)
    return Fraction(report["area"].strip()), int(report["holes"].split()[0])


def bezier_points(piece: Sequence[tuple[Fraction, Fraction]], samples: int) -> list[
        tuple[float, float]]:
    """``samples`` points of a Bézier piece at t = k / samples, k = 0 … samples − 1 (a
    straight piece: its start only; the next piece starts at its end)."""
    if len(piece) == 2:
        return [(float(piece[0][0]), float(piece[0][1]))]
    n = len(piece) - 1
    out = []
    for k in range(samples):
        t = Fraction(k, samples)
        x = y = Fraction(0)
        for i, (px, py) in enumerate(piece):
            w = math.comb(n, i) * (1 - t) ** (n - i) * t**i
            x, y = x + w * px, y + w * py
        out.append((float(x), float(y)))
    return out


def chord_error(piece: Sequence[tuple[Fraction, Fraction]], samples: int) -> float:
    """A bound on the distance between a Bézier piece and its chords at t = k / samples:
    |B − chord| ≤ max|B''| / 8 · (1/samples)² (linear interpolation), with |B''| at most
    n(n − 1) times the largest second difference of the control points."""
    n = len(piece) - 1
    if n < 2:
        return 0.0
    second = max(math.hypot(float(piece[i][0] - 2 * piece[i + 1][0] + piece[i + 2][0]),
                            float(piece[i][1] - 2 * piece[i + 1][1] + piece[i + 2][1]))
                 for i in range(n - 1))
    return n * (n - 1) * second / (8 * samples**2)


def clipper_filled_offset(pieces: Sequence[Sequence[tuple[Fraction, Fraction]]],
                          radius: Fraction, samples: int = 256,
                          scale: int = 2**30) -> tuple[float, int, int, float]:
    """(area, outer rings, holes, area error bound) of the filled closed contour ⊕ the disk
    of ``radius``: pyclipper's round offset (JT_ROUND, ET_CLOSEDPOLYGON, outward) of the
    polygon through ``samples`` points of every curved piece, in units of 1/scale.

    The boundary Clipper returns lies within ε of the exact one: the sampled polygon is
    within h = max :func:`chord_error` of the contour (Hausdorff), so its offset within h
    of the contour's; Clipper's round joins are chords of the exact arcs at most
    ArcTolerance inside them; the input and the output are rounded to integers (√2/2
    units each). So the areas differ by at most the area of the ε-band about the
    boundary, 2ε·L + 2πε²·(rings), L the boundary's length.
    """
    path = [(round(x * scale), round(y * scale))
            for piece in pieces for x, y in bezier_points(piece, samples)]
    h = max(chord_error(piece, samples) for piece in pieces)
    arc_tolerance = float(radius) * 1e-6
    offset = pyclipper.PyclipperOffset(arc_tolerance=arc_tolerance * scale)
    offset.AddPath(path, pyclipper.JT_ROUND, pyclipper.ET_CLOSEDPOLYGON)
    tree = offset.Execute2(float(radius) * scale)
    area, outer, holes, length = tree_parts(tree)
    epsilon = h + arc_tolerance + math.sqrt(2) / scale
    length /= scale
    bound = 2 * epsilon * length + 2 * math.pi * epsilon**2 * (outer + holes)
    return area / scale**2, outer, holes, bound
