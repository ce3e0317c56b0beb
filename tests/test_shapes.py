"""Shapes of several contours and sums of filled shapes (issue 19).

A shape's envelope is the union of the envelopes of its contour pairs and its degree the sum
over the pairs; the glyphs are DejaVu Sans outlines as the font gives them (``tests/data``),
compared with pyclipper's integer offset of a dense sampling of all their contours, and their
degrees with an independent count. The filled sums are checked against closed forms: a convex
polygon P ⊕ a disk of radius r has area area(P) + perimeter(P)·r + πr², a disk ⊕ a disk is a
disk, a ring ⊕ a disk closes the hole or shrinks it, two convex polygons sum to the convex
hull of their vertex sums.
"""

from __future__ import annotations

import itertools
import math
import random
from fractions import Fraction

import numpy as np
import pyclipper
import pytest
import shapely
import shapely.geometry
from flint import fmpq
from hypothesis import assume, given, reject, settings
from hypothesis import strategies as st

from minkowski_exact import (
    CurveSpecError,
    MinkowskiSumAnalysis,
    PiecewiseCurve,
    Shape,
    minkowski_sum,
)
from minkowski_exact.convolution import MinkowskiProduct
from minkowski_exact.curves import Curve
from minkowski_exact.errors import OnEnvelopeError, RegularityError, UnsupportedError
from minkowski_exact.regions import PolygonEdges, winding_number
from tests.cases import TRIANGLE
from tests.test_axes import GLYPHS, bezier_point, glyph_curve, glyph_pieces, tube_count

PEN = Curve.circle(fmpq(1, 50))
TOL = 1e-5


def glyph_shape(char: str) -> Shape:
    return Shape(tuple(glyph_curve(char, k) for k in range(len(GLYPHS["glyphs"][char]))))


def clipper_tubes(char: str, radius: float, samples: int = 400) -> tuple[float, int, int]:
    """Area, outer rings and holes of pyclipper's round offset of every contour of a glyph
    (both sides of each closed polyline: the union of their tubes), in integer units."""
    scale = 2**30
    offset = pyclipper.PyclipperOffset(arc_tolerance=radius * scale * 1e-5)
    for k in range(len(GLYPHS["glyphs"][char])):
        path = [(round(x * scale), round(y * scale)) for piece in glyph_pieces(char, k)
                for j in range(samples) for x, y in [bezier_point(piece, j / samples)]]
        offset.AddPath(path, pyclipper.JT_ROUND, pyclipper.ET_CLOSEDLINE)
    areas = [pyclipper.Area(ring) / scale**2 for ring in offset.Execute(radius * scale)]
    return sum(areas), sum(a > 0 for a in areas), sum(a < 0 for a in areas)


def test_glyph_of_two_contours_plus_circle():
    """'o' of DejaVu Sans (outer and inner contour) ⊕ circle of radius 1/50: two tubes, each
    with one hole, the area pyclipper's within 1e-3, and the degree at points near the
    contours the sum over both contours of an independent count."""
    s = minkowski_sum(glyph_shape("o"), PEN)
    region = s.region(TOL)
    area, outer, holes = clipper_tubes("o", 1 / 50)
    polygons = list(getattr(region, "geoms", [region]))
    assert (len(polygons), sorted(len(p.interiors) for p in polygons)) == (2, [1, 1])
    assert (outer, holes) == (2, 2)
    assert region.area == pytest.approx(area, rel=1e-3)
    rng = random.Random(19)
    contours = [glyph_pieces("o", k) for k in range(2)]
    checked = 0
    for _ in range(12):
        piece = rng.choice(rng.choice(contours))
        x, y = (Fraction(c).limit_denominator(10**6)
                for c in bezier_point(piece, rng.randint(0, 64) / 64))
        z = (x + Fraction(rng.randint(-40, 40), 1000), y + Fraction(rng.randint(-40, 40), 1000))
        try:
            degree = s.degree_at(z)
        except OnEnvelopeError:
            continue
        assert degree == sum(tube_count(c, Fraction(1, 50), z) for c in contours), z
        checked += 1
    assert checked >= 10


def polygon_spec(points: list[tuple[int, int]]) -> str:
    return " | ".join(f"{x0} + ({x1 - x0})*t, {y0} + ({y1 - y0})*t; t in [0, 1]"
                      for (x0, y0), (x1, y1) in zip(points, points[1:] + points[:1],
                                                    strict=True))


TRIANGLE_POINTS = [(0, 0), (2, 1), (1, 3)]  # tests.cases.TRIANGLE
R = Fraction(1, 4)
DISK = f"{R}*cos(t), {R}*sin(t)"


@pytest.mark.parametrize(("spec", "area", "perimeter"), [
    (polygon_spec([(0, 0), (2, 0), (2, 1), (0, 1)]), 2, 6),
    (TRIANGLE, 2.5, 2 * math.sqrt(5) + math.sqrt(10)),
], ids=["rectangle", "triangle"])
def test_convex_polygon_plus_disk_filled(spec, area, perimeter):
    """P ⊕ disk of radius 1/4: area(P) + perimeter(P)·r + πr², one polygon without a hole
    (the curve sum's inner hole of degree 0 is inside the filled sum), and the region's
    boundary is the outer offset only."""
    s = minkowski_sum(spec, DISK, filled=True)
    region = s.region(TOL)
    assert region.geom_type == "Polygon" and not region.interiors
    expected = area + perimeter * R + math.pi * R**2
    assert abs(region.area - expected) <= 4 * TOL * region.length
    curves = minkowski_sum(spec, DISK).region(TOL)  # the sum of the curves: a tube
    assert len(curves.interiors) == 1 and curves.area < region.area


def test_triangle_filled_matches_the_curve_sum_test_points():
    """Degree-0 faces of the triangle ⊕ disk: the one inside the triangle's inner offset is
    in the filled sum, the outside is not (exact point tests)."""
    s = minkowski_sum(TRIANGLE, DISK, filled=True)
    assert s.in_region((1, 1)) and s.in_region(("1", "7/5"))
    assert not s.in_region((3, 3)) and not s.in_region((-1, 0))
    assert minkowski_sum(TRIANGLE, DISK).in_region((1, 1)) is False  # degree 0 there


@pytest.mark.parametrize(("r1", "r2"), [(1, Fraction(1, 2)), (Fraction(1, 3), 1)])
def test_disk_plus_disk_is_a_disk(r1, r2):
    s = minkowski_sum(f"{r1}*cos(t), {r1}*sin(t)", f"{r2}*cos(t), {r2}*sin(t)", filled=True)
    region = s.region(TOL)
    assert region.geom_type == "Polygon" and not region.interiors
    assert abs(region.area - math.pi * float(r1 + r2) ** 2) <= 4 * TOL * region.length


RING_EVENODD = "cos(t), sin(t) & cos(t)/2, sin(t)/2"
RING_NONZERO = "cos(t), sin(t) & cos(t)/2, -sin(t)/2"  # the hole runs clockwise


@pytest.mark.parametrize(("ring", "rule", "r"), [
    (RING_EVENODD, "evenodd", Fraction(1, 5)), (RING_NONZERO, "nonzero", Fraction(1, 5)),
    (RING_NONZERO, "nonzero", Fraction(3, 5)),
], ids=["evenodd-open", "nonzero-open", "nonzero-closed"])
def test_ring_plus_disk_closes_the_hole_or_not(ring, rule, r):
    """The ring 1/2 ≤ |z| ≤ 1 ⊕ disk of radius r: for r ≥ 1/2 the disk of radius 1 + r,
    else the ring 1/2 − r ≤ |z| ≤ 1 + r."""
    s = minkowski_sum(ring, f"{r}*cos(t), {r}*sin(t)", filled=True, fill_rule=rule)
    tol = 1e-4
    region = s.region(tol)
    outer, hole = float(1 + r), max(0.0, float(Fraction(1, 2) - r))
    assert len(region.interiors) == (1 if hole else 0)
    assert abs(region.area - math.pi * (outer**2 - hole**2)) <= 4 * tol * region.length


def test_the_nonzero_rule_fills_a_hole_that_runs_the_same_way():
    """Both circles counter-clockwise: winding number 2 in the hole, so "nonzero" fills it
    and "evenodd" does not."""
    pen = "cos(t)/5, sin(t)/5"
    assert minkowski_sum(RING_EVENODD, pen, filled=True).in_region((0, 0))
    assert not minkowski_sum(RING_EVENODD, pen, filled=True, fill_rule="evenodd").in_region(
        (0, 0))


def test_two_convex_polygons_sum_to_the_hull_of_the_vertex_sums():
    """A triangle ⊕ a square turned by (3/5, 4/5) (no two edges parallel): the filled sum
    is the convex hull of the nine vertex sums, exactly a polygon (area to the tolerance)."""
    square = [(0, 0), (3, 4), (-1, 7), (-4, 3)]  # side 5, turned
    square = [(Fraction(x, 10), Fraction(y, 10)) for x, y in square]
    spec = " | ".join(f"{x0} + ({x1 - x0})*t, {y0} + ({y1 - y0})*t; t in [0, 1]"
                      for (x0, y0), (x1, y1) in zip(square, square[1:] + square[:1],
                                                    strict=True))
    s = minkowski_sum(TRIANGLE, spec, filled=True)
    region = s.region(TOL)
    hull = shapely.geometry.MultiPoint(
        [(px + float(qx), py + float(qy)) for px, py in TRIANGLE_POINTS
         for qx, qy in square]).convex_hull
    assert region.geom_type == "Polygon" and not region.interiors
    assert abs(region.area - hull.area) <= 4 * TOL * region.length
    assert region.symmetric_difference(hull).area <= 4 * TOL * region.length


def test_winding_numbers_exactly():
    square = "t, 0; t in [0, 1] | 1, t; t in [0, 1] | 1 - t, 1; t in [0, 1] | 0, 1 - t; " \
             "t in [0, 1]"
    shape = Shape.parse(f"{square} & 3*cos(t), 3*sin(t)")
    # Inside both, inside the circle only, outside. The first ray from (−1, 0) runs along
    # the square's bottom side and the one from (−1, 1) through its corner (0, 1): both
    # are replaced by the next direction.
    points = (("1/2", "1/2"), (2, 0), (-1, 0), (-1, 1), (4, 0))
    assert [winding_number(shape, z) for z in points] == [2, 1, 1, 1, 0]


def _edges(points: list) -> list:
    return list(itertools.pairwise([*points, points[0]]))


def _recount_winding(points: list[tuple[int, int]], z: tuple[Fraction, Fraction]) -> int:
    """Sunday's crossing rule with exact fractions: an edge crossing the horizontal ray
    from z to the right upwards counts +1, downwards -1 (half-open in y)."""
    total = 0
    for (ax, ay), (bx, by) in _edges(points):
        left = (bx - ax) * (z[1] - ay) - (z[0] - ax) * (by - ay)  # z left of a → b
        if ay <= z[1] < by and left > 0:
            total += 1
        elif by <= z[1] < ay and left < 0:
            total -= 1
    return total


@settings(max_examples=150, deadline=None)
@given(st.lists(st.tuples(st.integers(-4, 4), st.integers(-4, 4)), min_size=3, max_size=8),
       st.tuples(st.integers(-13, 13), st.integers(-13, 13)))
def test_winding_number_of_a_polygon_equals_an_exact_recount(points, z3):
    """The segments' orientation test (regions._segment_crossing) and its integer twin
    (regions.PolygonEdges, on the polygon and point halved too: rational vertices)
    against an independent recount, self-crossing polygons and rays through vertices
    included."""
    points = [p for p, q in _edges(points) if p != q]
    z = (Fraction(z3[0], 3), Fraction(z3[1], 3))
    assume(len(points) >= 3)
    assume(not any((bx - ax) * (z[1] - ay) == (z[0] - ax) * (by - ay)
                   and min(ax, bx) <= z[0] <= max(ax, bx) and min(ay, by) <= z[1] <= max(ay, by)
                   for (ax, ay), (bx, by) in _edges(points)))
    try:
        polygon = PiecewiseCurve.polygon(points)
    except RegularityError:  # an edge turning back on the one before
        reject()
    expected = _recount_winding(points, z)
    assert winding_number(polygon, z) == expected
    halved = [(fmpq(x, 2), fmpq(y, 2)) for x, y in points]
    for edges, point in ((_edges(points), z), (_edges(halved), (z[0] / 2, z[1] / 2))):
        assert PolygonEdges.of(edges).winding(tuple(fmpq(c.numerator, c.denominator)
                                                    for c in point)) == expected


def test_filled_needs_closed_contours_a_sum_and_a_known_rule():
    with pytest.raises(CurveSpecError, match="open"):
        minkowski_sum("t, t**2; t in [0, 1]", DISK, filled=True).region(1e-3)
    with pytest.raises(UnsupportedError, match="sums only"):  # at once, before the sweep
        MinkowskiSumAnalysis(Curve.circle(fmpq(1, 4)), Curve.parse("2 + cos(t)/2, sin(t)/2"),
                             convolution=MinkowskiProduct(), filled="nonzero")
    with pytest.raises(CurveSpecError, match="fill rule"):
        minkowski_sum(DISK, "cos(t), sin(t)", filled=True, fill_rule="winding").region(1e-3)


@pytest.mark.slow
def test_glyph_of_three_contours_plus_circle():
    """'B' of DejaVu Sans (outer contour and two counters) ⊕ circle of radius 1/50: three
    tubes, each with one hole, the area pyclipper's within 1e-3 (about 25 s: ``-m slow``)."""
    s = minkowski_sum(glyph_shape("B"), PEN)
    region = s.region(TOL)
    area, outer, holes = clipper_tubes("B", 1 / 50)
    polygons = list(getattr(region, "geoms", [region]))
    assert (len(polygons), sorted(len(p.interiors) for p in polygons)) == (3, [1, 1, 1])
    assert (outer, holes) == (3, 3)
    assert region.area == pytest.approx(area, rel=1e-3)


def test_configuration_space_obstacle_is_the_sum_with_the_reflected_robot():
    # Issue 31: the obstacle of a robot's reference point is obstacle ⊕ (−robot). For the
    # triangle robot (0, 0), (1, 0), (0, 1) and the square [3, 5]², the reference point at
    # (13/5, 13/5) puts the robot's corner (18/5, 13/5) inside the square (a collision), at
    # (27/5, 27/5) the whole robot is right of x = 5 (free). The region is the hull of
    # (3, 2), (5, 2), (5, 5), (2, 5), (2, 3): area 9 − 1/2.
    square = PiecewiseCurve.polygon([(3, 3), (5, 3), (5, 5), (3, 5)])
    robot = PiecewiseCurve.polygon([(0, 0), (1, 0), (0, 1)])
    c_space = minkowski_sum(square, robot.reflected(), filled=True)
    assert c_space.in_region(("13/5", "13/5")) is True
    assert c_space.in_region(("27/5", "27/5")) is False
    assert c_space.region(1e-9).area == pytest.approx(8.5, abs=1e-8)
    # the unreflected sum is the wrong set: (13/5, 13/5) outside, (27/5, 27/5) inside
    wrong = minkowski_sum(square, robot, filled=True)
    assert not wrong.in_region(("13/5", "13/5")) and wrong.in_region(("27/5", "27/5"))


def test_reflected_negates_every_point_and_keeps_the_orientation():
    shape = Shape.parse("2 + cos(t), sin(t) & t, 0; t in [0, 1] | 1, t; t in [0, 1]")
    mirrored = shape.reflected()
    for contour, image in zip(shape.pieces, mirrored.pieces, strict=True):
        for t in (fmpq(0), fmpq(1, 3), fmpq(1)):
            x, y = contour.point(t)
            assert image.point(t) == (-x, -y)
    # a counter-clockwise circle stays counter-clockwise (winding +1 about its centre)
    assert winding_number(mirrored.contours[0], (-2, 0)) == 1
    assert winding_number(Curve.parse("cos(t), sin(t)").reflected(), (0, 0)) == 1


#: The square [3, 5]² and the triangle robot (0, 0), (1, 0), (0, 1), as piecewise specs.
C_SQUARE = ("3 + 2*t, 3; t in [0, 1] | 5, 3 + 2*t; t in [0, 1] | 5 - 2*t, 5; t in [0, 1] | "
            "3, 5 - 2*t; t in [0, 1]")
C_ROBOT = "t, 0; t in [0, 1] | 1 - t, t; t in [0, 1] | 0, 1 - t; t in [0, 1]"
#: Their configuration-space obstacle square ⊕ (−robot), by hand: the hull of the sums of
#: the vertices.
C_SPACE = shapely.geometry.Polygon([(3, 2), (5, 2), (5, 5), (2, 5), (2, 3)])


@pytest.mark.parametrize("point", [
    ("4", "4"),      # a vertex of Γ (copies x = 4 and y = 4 of the square's edges cross)
    ("9/2", "3"),    # the bottom edge ⊕ the robot's parallel edge: a segment of pairs
    ("3", "4"),      # the left edge's own copy, inside
    ("39/10", "39/10"),  # a face of degree 0 inside the sum (issue 31)
    ("13/5", "13/5"), ("27/5", "27/5"), ("11/5", "23/5"), ("1", "1"),
])
def test_in_region_of_a_configuration_space_everywhere_off_its_boundary(point):
    # Issue 28: in_region must answer every point not on the region's own boundary, also
    # points of Γ (vertices, dropped parallel sums, internal arcs); the reference is the
    # obstacle polygon by hand, and the points 10⁻⁶ around agree.
    c_space = minkowski_sum(C_SQUARE, Shape.parse(C_ROBOT).reflected(), filled=True)
    z = shapely.geometry.Point(*(float(Fraction(c)) for c in point))
    assert not C_SPACE.boundary.contains(z)
    assert c_space.in_region(point) is C_SPACE.contains(z)
    e = Fraction(1, 10**6)
    x, y = (Fraction(c) for c in point)
    assert {c_space.in_region((x + dx, y + dy)) for dx, dy in ((e, e), (-e, e), (e, -e),
                                                               (-e, -e))} == {C_SPACE.contains(z)}


@pytest.mark.parametrize("point", [("2", "4"), ("2", "3"), ("5", "4"), ("4", "2")])
def test_in_region_refuses_the_boundary_of_a_configuration_space(point):
    c_space = minkowski_sum(C_SQUARE, Shape.parse(C_ROBOT).reflected(), filled=True)
    assert C_SPACE.boundary.contains(shapely.geometry.Point(*(float(Fraction(c))
                                                              for c in point)))
    with pytest.raises(OnEnvelopeError, match=f"the point \\({point[0]}, {point[1]}\\)"):
        c_space.in_region(point)


def _outline(char: str, samples: int) -> tuple[shapely.MultiLineString, float]:
    """Every contour of a glyph as a polyline through ``samples`` points of each of its
    exact (line or quadratic) Bézier pieces, equally spaced in t, and how far it may be
    from them: a chord over Δt is within Δt²/8 · |B″| of a quadratic piece, B″ = 2(P0 − 2P1
    + P2)."""
    t = np.linspace(0.0, 1.0, samples)[:, None]
    lines, sagitta = [], 0.0
    for k in range(len(GLYPHS["glyphs"][char])):
        points = []
        for piece in glyph_pieces(char, k):
            ctrl = np.array([[float(x), float(y)] for x, y in piece])
            if len(ctrl) == 2:
                points.append((1 - t) * ctrl[0] + t * ctrl[1])
                continue
            points.append((1 - t) ** 2 * ctrl[0] + 2 * (1 - t) * t * ctrl[1] + t**2 * ctrl[2])
            second = 2 * np.hypot(*(ctrl[0] - 2 * ctrl[1] + ctrl[2]))
            sagitta = max(sagitta, second / (8 * (samples - 1) ** 2))
        lines.append(np.concatenate(points))
    return shapely.MultiLineString(lines), sagitta


@pytest.mark.parametrize("char", ["S", "o"])
def test_region_of_a_glyph_is_at_the_pens_distance_within_its_bound(char, monkeypatch):
    """A filled glyph ⊕ a disk of radius r = 1/50: its boundary is where the distance to the
    outline is r. Every vertex and chord midpoint of the rings of ``region(1e-6)`` is at
    distance r within 1e-6 (shapely's distance to the outline's polyline through 2000
    points of each exact piece, within its sagitta of it). Every arc is an explicit curve of a
    piece's parameter (a pen's copy along it, a corner's translate of the pen), so its
    knots are that curve's points: no fiber is solved (the continuation, which the
    general method tries first, is never called)."""
    from minkowski_exact.approximate import _ArcApproximator

    def no_continuation(*args):
        raise AssertionError("a fiber was solved")

    monkeypatch.setattr(_ArcApproximator, "continued", no_continuation)
    s = minkowski_sum(glyph_shape(char), PEN, filled=True)
    tol, r = 1e-6, 1 / 50
    region = s.region(tol)
    outline, sagitta = _outline(char, 2000)
    assert sagitta < 1e-8
    polygons = list(getattr(region, "geoms", [region]))
    for ring in [p.exterior for p in polygons] + [h for p in polygons for h in p.interiors]:
        points = np.array(ring.coords)
        probes = np.concatenate([points, (points[1:] + points[:-1]) / 2])
        distances = shapely.distance(outline, shapely.points(probes))
        assert np.abs(distances - r).max() <= tol + sagitta + 1e-12
    assert len(polygons) == 1 and len(polygons[0].interiors) == (0 if char == "S" else 1)
