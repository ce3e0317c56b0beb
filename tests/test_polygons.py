"""Polygons ⊕ polygons with parallel edges (issue 19): the everyday filled sum.

Two parallel straight pieces sum to a segment on which the corners' copies overlap; they
are merged (:mod:`minkowski_exact.envelope.collinear`). References: pyclipper's Minkowski
sum of integer polygons (Clipper's exact integer arithmetic: the sum of the pattern swept
along the path, united with the path's interior), exact areas of closed forms, and an
independent exact count of the pairs of points with a + b = z (a 2x2 linear system per
pair of edges, in Fractions).
"""

from __future__ import annotations

import functools
import math
from fractions import Fraction

import pyclipper
import pytest
import shapely.geometry
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from benchmarks.ngon_scaling import rational_ngon
from minkowski_exact import minkowski_sum
from minkowski_exact.algebra.real_algebraic import RealAlgebraic
from minkowski_exact.curves import PiecewiseCurve
from minkowski_exact.envelope.pieces import is_end_copy
from minkowski_exact.errors import OnEnvelopeError
from tests.random_shapes import tree_parts
from tests.test_shapes import polygon_spec

TOL = 1e-4
Point = tuple[int, int]

RECTANGLE = [(0, 0), (2, 0), (2, 1), (0, 1)]
SQUARE = [(0, 0), (1, 0), (1, 1), (0, 1)]
L_SHAPE = [(0, 0), (4, 0), (4, 1), (1, 1), (1, 3), (0, 3)]
# A square ring with a slit of width 1 on the right: a square of side 2 closes the slit
# and leaves a hole 4 x 4.
C_SHAPE = [(0, 0), (10, 0), (10, 4), (8, 4), (8, 2), (2, 2), (2, 8), (8, 8), (8, 5), (10, 5),
           (10, 10), (0, 10)]
COMB = [(0, 0), (9, 0), (9, 4), (8, 4), (8, 1), (6, 1), (6, 4), (5, 4), (5, 1), (3, 1), (3, 4),
        (2, 4), (2, 1), (1, 1), (1, 4), (0, 4)]


def clipper_sum(a: list[Point], b: list[Point]) -> tuple[float, int, int]:
    """Area, outer rings and holes of A ⊕ B by pyclipper: B swept along ∂A, united with A
    translated by a vertex of B and B by a vertex of A (either may hold the other's copy:
    the sweep alone misses the inside)."""
    clipper = pyclipper.Pyclipper()
    clipper.AddPaths(pyclipper.MinkowskiSum(b, a, True), pyclipper.PT_SUBJECT, True)
    clipper.AddPath([(x + b[0][0], y + b[0][1]) for x, y in a], pyclipper.PT_SUBJECT, True)
    clipper.AddPath([(x + a[0][0], y + a[0][1]) for x, y in b], pyclipper.PT_SUBJECT, True)
    tree = clipper.Execute2(pyclipper.CT_UNION, pyclipper.PFT_NONZERO, pyclipper.PFT_NONZERO)
    area, outer, holes, _ = tree_parts(tree)
    return area, outer, holes


def pair_count(a: list[Point], b: list[Point], z: tuple[Fraction, Fraction]) -> int:
    """The number of pairs of boundary points with a + b = z, exactly: per pair of edges
    the 2x2 system a0 + s·da + b0 + t·db = z, s and t in [0, 1) (each vertex once), for z
    off Γ and off the parallel sums."""
    count = 0
    for (a0, a1) in zip(a, a[1:] + a[:1], strict=True):
        for (b0, b1) in zip(b, b[1:] + b[:1], strict=True):
            da = (a1[0] - a0[0], a1[1] - a0[1])
            db = (b1[0] - b0[0], b1[1] - b0[1])
            rx, ry = z[0] - a0[0] - b0[0], z[1] - a0[1] - b0[1]
            det = da[0] * db[1] - da[1] * db[0]
            if det == 0:  # parallel: a segment of pairs, none off its line
                continue
            s = Fraction(rx * db[1] - ry * db[0], det)
            t = Fraction(da[0] * ry - da[1] * rx, det)
            count += 0 <= s < 1 and 0 <= t < 1
    return count


def region_parts(region) -> tuple[int, int]:
    polygons = list(getattr(region, "geoms", [region]))
    return len(polygons), sum(len(p.interiors) for p in polygons)


def test_two_rectangles_sum_to_a_rectangle():
    """[0, 2] x [0, 1] ⊕ [0, 1]²: the rectangle [0, 3] x [0, 2], every edge of one parallel
    to two of the other."""
    region = minkowski_sum(polygon_spec(RECTANGLE), polygon_spec(SQUARE), filled=True).region(
        TOL)
    assert region.geom_type == "Polygon" and not region.interiors
    assert region.bounds == pytest.approx((0, 0, 3, 2), abs=1e-12)
    assert region.area == pytest.approx(6, abs=1e-12)


def test_rectangles_curve_sum_degrees_against_an_exact_count():
    """The curve sum: degree 2 inside (4 on the middle cross where the copies of the four
    sides overlap as segments only), 0 outside; every face's degree is the independent
    count at its sample, and a point on the sum of two parallel sides has no degree."""
    s = minkowski_sum(polygon_spec(RECTANGLE), polygon_spec(SQUARE))
    faces = [f for f in s.faces() if not f.unbounded]
    assert sorted(f.degree for f in faces) == [0, 2]
    for face in faces:
        z = tuple(Fraction(int(c.p), int(c.q)) for c in face.sample)
        assert face.degree == pair_count(RECTANGLE, SQUARE, z)
    with pytest.raises(OnEnvelopeError, match="lies on"):
        s.degree_at(("1/2", 1))  # on (bottom side of A) + (top side of B)
    assert s.degree_at(("1/2", "1/2")) == pair_count(RECTANGLE, SQUARE,
                                                     (Fraction(1, 2), Fraction(1, 2))) == 2


@pytest.mark.parametrize(("a", "b", "parts"), [
    (L_SHAPE, SQUARE, (1, 0)),
    (L_SHAPE, [(0, 0), (2, 0), (0, 1)], (1, 0)),
    (C_SHAPE, [(0, 0), (2, 0), (2, 2), (0, 2)], (1, 1)),
    (COMB, SQUARE, (1, 0)),
    (COMB, [(0, 0), (1, 0), (1, 2), (0, 2)], (1, 0)),
], ids=["L+square", "L+triangle", "C+square-hole", "comb+square", "comb+tall"])
def test_polygon_sums_match_pyclipper(a, b, parts):
    """Filled sums of polygons with parallel (and collinear) edges: the area is Clipper's
    exact one, with the same rings and holes (the C's slit closes into a hole)."""
    region = minkowski_sum(polygon_spec(a), polygon_spec(b), filled=True).region(TOL)
    area, outer, holes = clipper_sum(a, b)
    assert (outer, holes) == parts
    assert region_parts(region) == parts
    assert region.area == pytest.approx(area, abs=1e-9)


@st.composite
def staircases(draw) -> list[Point]:
    """An orthogonal polygon: a staircase of 1-3 steps over the x-axis (every edge
    axis-parallel, many collinear)."""
    steps = draw(st.integers(1, 3))
    widths = draw(st.lists(st.integers(1, 3), min_size=steps, max_size=steps))
    heights = sorted(draw(st.lists(st.integers(1, 4), min_size=steps, max_size=steps,
                                   unique=True)), reverse=True)
    points = [(0, 0), (sum(widths), 0)]
    x = sum(widths)
    for w, h in zip(reversed(widths), reversed(heights), strict=True):
        points += [(x, h), (x - w, h)]
        x -= w
    return [p for k, p in enumerate(points) if p != points[k - 1]]


@settings(max_examples=6, deadline=None)
@given(staircases(), st.integers(1, 3), st.integers(1, 3))
def test_staircase_plus_rectangle_matches_pyclipper(stairs, w, h):
    """Random orthogonal polygons ⊕ rectangles: the area is Clipper's, one ring, no hole."""
    rectangle = [(0, 0), (w, 0), (w, h), (0, h)]
    region = minkowski_sum(polygon_spec(stairs), polygon_spec(rectangle), filled=True).region(
        TOL)
    area, outer, holes = clipper_sum(stairs, rectangle)
    assert region_parts(region) == (outer, holes) == (1, 0)
    assert region.area == pytest.approx(area, abs=1e-9)


def circle_pairs(polygon, r: Fraction, z) -> int:
    """The pairs (edge point, circle point) with a + b = z, exactly: per edge the roots
    u in [0, 1) of |z − a(u)|² = r² (SymPy counts the real roots of the quadratic)."""
    u = sympy.Symbol("u")
    count = 0
    for (x0, y0), (x1, y1) in zip(polygon, polygon[1:] + polygon[:1], strict=True):
        px = sympy.Rational(z[0]) - (x0 + (x1 - x0) * u)
        py = sympy.Rational(z[1]) - (y0 + (y1 - y0) * u)
        poly = sympy.Poly(sympy.expand(px**2 + py**2 - r**2), u)
        count += poly.count_roots(0, 1) - (poly.eval(1) == 0)
    return count


@settings(max_examples=12, deadline=None)
@given(st.fractions(-3, 3, max_denominator=64), st.fractions(-3, 3, max_denominator=64))
def test_ngon_plus_circle_degrees_with_corner_copies_cut_to_their_fans(x, y):
    """A 12-gon ⊕ a circle of radius 1/5: the corners' copies of the circle keep only
    their turning fans (cut exactly at their boundaries); the degree at any point off Γ
    is still the exact count of the pairs a + b = z (SymPy), and the filled sum is
    area + perimeter·r + πr²."""
    polygon = rational_ngon(12)
    s = ngon_sum()  # one analysis for every example
    try:
        degree = s.degree_at((x, y))
    except OnEnvelopeError:
        return
    assert degree == circle_pairs(polygon, Fraction(1, 5), (x, y))


@functools.cache
def ngon_sum():
    return minkowski_sum(polygon_spec(rational_ngon(12)), "cos(t)/5, sin(t)/5")


def test_ngon_plus_disk_filled_area_closed_form():
    polygon = rational_ngon(12)
    region = minkowski_sum(polygon_spec(polygon), "cos(t)/5, sin(t)/5", filled=True).region(
        TOL)
    area = shapely.geometry.Polygon([(float(x), float(y)) for x, y in polygon])
    expected = area.area + area.length / 5 + math.pi / 25
    assert region.geom_type == "Polygon" and not region.interiors
    assert abs(region.area - expected) <= 4 * TOL * region.length


def test_regression_plot_and_offset_json_with_cut_corner_copies(tmp_path):
    """From the review: the free ends of the phantom stubs of cut corner copies (then kind
    ``cut``, sweep vertices only) reached the plot (no marker for them: KeyError) and the
    offset JSON. The copies are now cut exactly at their fans' boundaries (no stubs):
    plot and JSON show only kinds of Γ's characteristic points."""
    from minkowski_exact import offset
    from minkowski_exact.envelope.records import KIND_ORDER
    from minkowski_exact.export import _MARKERS

    square = PiecewiseCurve.polygon([(0, 0), (3, 1), (2, 4), (-1, 3)])
    s = minkowski_sum(square, "cos(t)/5, sin(t)/5")
    assert _fan_ends(s)  # the corners' copies are cut
    s.plot(tmp_path / "cut.png")
    assert (tmp_path / "cut.png").stat().st_size > 0
    assert set(KIND_ORDER) <= set(_MARKERS)  # every kind a record can take has a marker
    points = offset(square, "1/5").offset_json()["points"]
    assert points and {p["kind"] for p in points} <= set(KIND_ORDER)


def _fan_ends(s) -> list:
    """(end chart, moving chart, irrational range end) of the corner copies cut to fans."""
    return [(ca if ca.end else cb, cb if ca.end else ca, end)
            for ca, cb in s.envelope.pieces.end_copies
            for end in ((cb if ca.end else ca).lo, (cb if ca.end else ca).hi)
            if isinstance(end, RealAlgebraic)]


@pytest.mark.parametrize("vertices", [
    rational_ngon(7),
    [(0, 0), (4, 1), (3, 3), (1, 2), (-1, 3)],  # a reflex corner
])
def test_fan_copies_end_on_endpoints_of_gamma(vertices):
    """A corner copy is cut exactly where the pen's tangent turns parallel to a side of
    the corner: there the side piece's arc of J = 0 ends on the copy, so the record of
    each irrational end of a fan chart is an ``endpoint`` of Γ that also holds a pair of
    a side piece (not an end copy) with the same pen parameter: one point, one critical
    line (a copy end of its own would be a vertex with one arc)."""
    s = minkowski_sum(PiecewiseCurve.polygon(vertices), "cos(t)/5, sin(t)/5")
    ends = _fan_ends(s)
    assert ends
    points = s.envelope.characteristic_points()
    for fixed, moving, end in ends:
        holding = [p for p in points if any(
            q.chart_a == fixed and q.chart_b == moving and q.v == end for q in p.preimages)]
        assert len(holding) == 1 and holding[0].kind == "endpoint"
        assert any(not is_end_copy(q.chart_a, q.chart_b) and q.v == end
                   for q in holding[0].preimages)


def test_convex_ngon_sum_has_only_points_of_gamma():
    """A convex n-gon ⊕ a small circle: 4n endpoints (the ends of the two offset
    segments of every edge), n self-intersections (the inner offsets of adjacent edges),
    turning points; no vertex of the sweep's own (the rational stubs of the fans made
    one per fan boundary, a third of the critical lines)."""
    n = 9
    s = minkowski_sum(PiecewiseCurve.polygon(rational_ngon(n)), "cos(t)/5, sin(t)/5")
    kinds = [p.kind for p in s.characteristic_points()]
    assert kinds.count("endpoint") == 4 * n and kinds.count("self_intersection") == n
    assert set(kinds) == {"endpoint", "self_intersection", "turning_horizontal",
                          "turning_vertical"}


def test_regression_a_turned_frames_region_corners_carried_float_noise():
    """Axis-parallel edges turn the sweep's frame (3/5, 4/5); the region's corners were
    the sweep's floats rotated back, -8.9e-17 where the exact coordinate is 0. A
    segment's exact points are now mapped back exactly and rounded once: the sum of the
    rectangle [0, 2] × [0, 1] and the unit square is [0, 3] × [0, 2] exactly, and the L
    ⊕ the unit square has its six integer corners."""
    square = PiecewiseCurve.polygon([(0, 0), (1, 0), (1, 1), (0, 1)])
    rectangle = PiecewiseCurve.polygon([(0, 0), (2, 0), (2, 1), (0, 1)])
    s = minkowski_sum(rectangle, square, filled=True)
    assert not s.frame.is_identity
    corners = set(s.region(1e-9).exterior.coords)
    assert corners == {(0.0, 0.0), (3.0, 0.0), (3.0, 2.0), (0.0, 2.0)}
    ell = PiecewiseCurve.polygon([(0, 0), (3, 0), (3, 1), (1, 1), (1, 3), (0, 3)])
    corners = set(minkowski_sum(ell, square, filled=True).region(1e-9).exterior.coords)
    assert corners == {(0.0, 0.0), (4.0, 0.0), (4.0, 2.0), (2.0, 2.0), (2.0, 4.0),
                       (0.0, 4.0)}


def test_a_pocket_closed_by_the_pen_is_a_hole():
    """The simple 8-gon (0,0),(8,0),(8,8),(5,6),(0,8),(2,7),(3,1),(1,6) ⊕ the triangle
    (1,-2),(2,-4),(2,-3) (helper-19's hunt): the pen closes the pocket between (2,7),
    (3,1) and (1,6) into a hole. Area 5843/77 — CGAL's minkowski_sum_2 by decomposition
    and a shapely union agree, its default reduced convolution says 153/2 with no hole —
    and a point of the hole is outside: p − B misses A (the pair count is exact)."""
    a = [(0, 0), (8, 0), (8, 8), (5, 6), (0, 8), (2, 7), (3, 1), (1, 6)]
    b = [(1, -2), (2, -4), (2, -3)]
    s = minkowski_sum(PiecewiseCurve.polygon(a), PiecewiseCurve.polygon(b), filled=True)
    region = s.region(1e-9)
    assert region.area == pytest.approx(5843 / 77, rel=1e-12)
    assert region.geom_type == "Polygon" and len(region.interiors) == 1
    assert not s.in_region(("3479/1000", "2065/1000"))
    assert s.in_region((7, 0)) and not s.in_region((-1, -1))  # (6, 2) + (1, -2); x < 1
