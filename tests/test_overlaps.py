"""Filled shapes whose contours overlap along edges (:mod:`minkowski_exact.overlaps`).

A hole sharing an edge with its outer contour, two contours with an edge in common, the
same square twice: the sum was too large where the shared edges cancel (a point of them
is in neither region) and refused with an ``InternalConsistencyError`` where they do not
(found by a hunt against an exact decomposition and CGAL). The reference here is
independent: the region of rectangles on the integer grid is a set of unit cells, each
decided by its exact winding number, and the sum is the union of the cells' sums with
the pen (convex hulls).
"""

from __future__ import annotations

import itertools
import math

import pytest
import shapely.geometry
import shapely.ops
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from minkowski_exact import minkowski_sum
from minkowski_exact.curves import Curve, PiecewiseCurve, Shape
from minkowski_exact.errors import InputError, UnsupportedError
from minkowski_exact.overlaps import resolved_contours
from minkowski_exact.regions import is_inside

TRIANGLE = PiecewiseCurve.polygon([(0, 0), (1, 0), (0, 1)])
SQUARE = PiecewiseCurve.polygon([(0, 0), (1, 0), (1, 1), (0, 1)])


def filled(a, b, rule="nonzero"):
    return minkowski_sum(a, b, filled=True, fill_rule=rule).region(1e-9)


def holes(region) -> list[int]:
    return [len(p.interiors) for p in getattr(region, "geoms", [region])]


@pytest.mark.parametrize("rule", ["nonzero", "evenodd"])
def test_regression_a_hole_along_two_edges_of_its_outer_contour(rule):
    """The triangle (0,0), (2,0), (0,2) less the triangle (0,0), (1,0), (0,1) drawn
    clockwise (nonzero) or either way (evenodd): the region 1 ≤ x + y ≤ 2 in the first
    quadrant, its sum with the unit triangle the hull of (1,0), (3,0), (0,3), (0,1), area
    4. The shared edges cancel; the whole big triangle's sum, 4.5, came before."""
    small = [(0, 1), (1, 0), (0, 0)] if rule == "nonzero" else [(0, 0), (1, 0), (0, 1)]
    shape = Shape((PiecewiseCurve.polygon([(0, 0), (2, 0), (0, 2)]),
                   PiecewiseCurve.polygon(small)))
    region = filled(shape, TRIANGLE, rule)
    assert region.area == pytest.approx(4, abs=1e-12) and holes(region) == [0]
    s = minkowski_sum(shape, TRIANGLE, filled=True, fill_rule=rule)
    assert not s.in_region(("1/4", "1/4"))  # z − triangle misses the region


def test_regression_a_contour_cancelling_another_over_a_square():
    """[0, 2]² counter-clockwise and [0, 3] × [0, 2] clockwise: the region is [2, 3] ×
    [0, 2], its sum with the unit square [2, 4] × [0, 3] (area 6, no hole; 11 with a
    hole came before)."""
    shape = Shape((PiecewiseCurve.polygon([(0, 0), (2, 0), (2, 2), (0, 2)]),
                   PiecewiseCurve.polygon([(0, 2), (3, 2), (3, 0), (0, 0)])))
    region = filled(shape, SQUARE)
    assert region.area == pytest.approx(6, abs=1e-12) and holes(region) == [0]
    assert region.bounds == pytest.approx((2, 0, 4, 3), abs=1e-12)


def test_regression_contours_drawn_twice_were_refused():
    """The same square twice one way, and a triangle inside another sharing two edges,
    both counter-clockwise (nonzero: the larger one): the sums with the unit triangle
    were an ``InternalConsistencyError``; they are the larger shape's, area 3.5."""
    for shape in (Shape((SQUARE, SQUARE)),
                  Shape((TRIANGLE, PiecewiseCurve.polygon([(0, 0), (2, 0), (0, 1)])))):
        region = filled(shape, TRIANGLE)
        assert region.area == pytest.approx(3.5, abs=1e-12) and holes(region) == [0]


def test_contours_that_cancel_everywhere_are_an_empty_region():
    """The unit square twice with opposite orientations bounds nothing: a clear error,
    not the square's sum (which came before)."""
    shape = Shape((SQUARE, PiecewiseCurve.polygon([(0, 0), (0, 1), (1, 1), (1, 0)])))
    with pytest.raises(InputError, match="region is empty"):
        filled(shape, SQUARE)


def _steiner_within(region, area: float, perimeter: float, tol: float) -> None:
    """The region of a convex sum, polylines within ``tol`` of the exact boundary: its
    area within tol × perimeter of Steiner's (the shape's area + perimeter·r + πr²)."""
    assert area - 2 * tol * perimeter <= region.area <= area + 2 * tol * perimeter


def test_regression_a_circle_drawn_twice_was_refused_as_a_cusp():
    """The unit circle twice one way ⊕ the circle of radius 1/2 was a misleading
    ``NonGenericError`` ("several branches … meet at a cusp or vertical tangent"): under
    the nonzero rule it is the disk of radius 3/2 (π·9/4), under even-odd the copies
    cancel (an empty region, a clear error)."""
    circle, pen = Curve.circle(1), Curve.circle(fmpq(1, 2))
    _steiner_within(filled(Shape((circle, circle)), pen), math.pi * 9 / 4, 3 * math.pi, 1e-9)
    with pytest.raises(InputError, match="region is empty"):
        filled(Shape((circle, circle)), pen, "evenodd")


def test_a_curved_contour_drawn_three_times_from_other_pieces_is_one_under_evenodd():
    """A half disk (its diameter, then its arc) drawn three times, twice starting at the
    arc: one copy under even-odd; ⊕ the disk of radius 1/4 its area is Steiner's,
    π/2 + (π + 2)/4 + π/16 (the shape is convex)."""
    half_disk = PiecewiseCurve.parse("t, 0; t in [-1, 1] | cos(t), sin(t); t in [0, pi]")
    diameter, arc = half_disk.pieces
    d, turned = PiecewiseCurve((diameter, arc)), PiecewiseCurve((arc, diameter))
    assert len(resolved_contours(Shape((d, turned, turned)), "evenodd").contours) == 1
    region = filled(Shape((d, turned, turned)), Curve.circle(fmpq(1, 4)), "evenodd")
    _steiner_within(region, math.pi / 2 + (math.pi + 2) / 4 + math.pi / 16,
                    math.pi + 2 + math.pi / 2, 1e-9)


def test_a_hole_drawn_twice_cancels_under_evenodd_and_is_refused_under_nonzero():
    """A ring (radii 2 and 1) with its hole drawn twice: under even-odd the two copies
    cancel (the disk of radius 2, ⊕ the unit circle π·9); under the nonzero rule the
    region depends on how often the hole counts, which one copy of Γ cannot carry: a
    clear refusal."""
    outer, hole = Curve.circle(2), Curve.circle(1)
    _steiner_within(filled(Shape((outer, hole, hole)), Curve.circle(1), "evenodd"),
                    math.pi * 9, 6 * math.pi, 1e-9)
    with pytest.raises(UnsupportedError, match="drawn 2 times the same way"):
        filled(Shape((outer, hole, hole)), Curve.circle(1))


def test_regression_a_circle_drawn_both_ways_was_refused_as_a_cusp():
    """The unit circle drawn once each way (cos t, ±sin t) was the misleading
    ``NonGenericError`` of a cusp: its windings cancel under the nonzero rule and its two
    copies under even-odd (an empty region, a clear error); three copies, two one way,
    are one under both rules (⊕ the circle of radius 1/2: π·9/4)."""
    ccw, cw, pen = Curve.circle(1), Curve.parse("cos(t), -sin(t)"), Curve.circle(fmpq(1, 2))
    for rule in ("nonzero", "evenodd"):
        with pytest.raises(InputError, match="region is empty"):
            filled(Shape((ccw, cw)), pen, rule)
        _steiner_within(filled(Shape((cw, ccw, cw)), pen, rule), math.pi * 9 / 4, 3 * math.pi,
                        1e-9)


def test_a_hole_drawn_once_each_way_is_no_hole_under_nonzero_and_a_hole_under_evenodd():
    """A disk of radius 2 with the unit circle drawn once each way inside: under the
    nonzero rule the two windings cancel (the disk, ⊕ the circle of radius 1/4:
    π·(9/4)²); under even-odd they are two copies of one contour, none left either.
    Drawn three times (twice clockwise), it is one clockwise hole under the nonzero rule:
    a ring of radii 2 and 1, ⊕ the circle of radius 1/4 (hole radius 3/4); four times
    (three clockwise) it counts twice against the disk: refused."""
    outer, pen = Curve.circle(2), Curve.circle(fmpq(1, 4))
    ccw, cw = Curve.circle(1), Curve.parse("cos(t), -sin(t)")
    for rule in ("nonzero", "evenodd"):
        _steiner_within(filled(Shape((outer, ccw, cw)), pen, rule), math.pi * 81 / 16,
                        math.pi * 9 / 2, 1e-9)
    ring = filled(Shape((outer, cw, ccw, cw)), pen)
    assert holes(ring) == [1]
    _steiner_within(ring, math.pi * (81 / 16 - 9 / 16), math.pi * (9 / 2 + 3 / 2), 1e-9)
    with pytest.raises(UnsupportedError, match="drawn 4 times in both directions"):
        filled(Shape((outer, cw, ccw, cw, cw)), pen)


def test_shapes_without_overlapping_edges_are_kept_as_they_are():
    ring = Shape((PiecewiseCurve.polygon([(0, 0), (4, 0), (4, 4), (0, 4)]),
                  PiecewiseCurve.polygon([(1, 1), (1, 3), (3, 3), (3, 1)])))
    assert resolved_contours(ring, "nonzero") is ring


def _cells(rectangles: list[tuple[int, int, int, int, int]], rule: str) -> list[tuple[int, int]]:
    """The unit cells of the grid inside the region of oriented rectangles (x0, y0, x1,
    y1, orientation ±1): a cell's winding number is the sum of the orientations of the
    rectangles holding it."""
    return [(x, y) for x, y in itertools.product(range(6), repeat=2)
            if is_inside(sum(o for x0, y0, x1, y1, o in rectangles
                             if x0 <= x < x1 and y0 <= y < y1), rule)]


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(st.integers(0, 3), st.integers(0, 3), st.integers(1, 3),
                          st.integers(1, 3), st.sampled_from([1, -1])), min_size=2, max_size=3),
       st.sampled_from(["nonzero", "evenodd"]),
       st.sampled_from([[(0, 0), (1, 0), (0, 1)], [(0, 0), (2, 1), (1, 2)],
                        [(0, 0), (1, 0), (1, 1), (0, 1)]]))
def test_filled_sums_of_rectangles_on_a_grid_are_the_cells_sums(boxes, rule, pen):
    """Two or three rectangles on a grid, each either way round (their edges overlap
    often), under either fill rule, ⊕ a small polygon: the area and holes of the union of
    the region's unit cells each summed with the pen (exact hulls, shapely's union)."""
    rectangles = [(x, y, x + w, y + h, o) for x, y, w, h, o in boxes]
    cells = _cells(rectangles, rule)
    contours = []
    for x0, y0, x1, y1, o in rectangles:
        ring = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
        contours.append(PiecewiseCurve.polygon(ring if o > 0 else ring[::-1]))
    shape = Shape(tuple(contours))
    if not cells:
        with pytest.raises(InputError):
            filled(shape, PiecewiseCurve.polygon(pen), rule)
        return
    reference = shapely.ops.unary_union([
        shapely.geometry.MultiPoint([(x + dx + px, y + dy + py) for dx, dy in
                                     ((0, 0), (1, 0), (1, 1), (0, 1)) for px, py in pen]
                                    ).convex_hull for x, y in cells])
    region = filled(shape, PiecewiseCurve.polygon(pen), rule)
    assert region.area == pytest.approx(reference.area, abs=1e-9)
    assert sorted(holes(region)) == sorted(holes(reference))


def test_the_time_limit_covers_the_resolution_of_overlapping_edges(monkeypatch):
    """The resolution takes a winding number per elementary piece (quadratic in the
    edges: 7.8 s for a comb of 150 teeth sharing its base with a triangle) and ran in
    the constructor before the time limit began. It checks the deadline per piece, inside
    the limit: the check is made with the caller's deadline set, and its
    ``TimeLimitError`` ends the constructor (the check is the event; no clock raced)."""
    from minkowski_exact import limits, overlaps
    from minkowski_exact.errors import TimeLimitError

    seen = []

    def deadline_reached() -> None:
        seen.append(limits._DEADLINE.get())
        raise TimeLimitError("the time limit was reached")

    monkeypatch.setattr(overlaps, "check_deadline", deadline_reached)
    shape = Shape((PiecewiseCurve.polygon([(0, 0), (2, 0), (0, 2)]),
                   PiecewiseCurve.polygon([(0, 1), (1, 0), (0, 0)])))
    with pytest.raises(TimeLimitError):
        minkowski_sum(shape, TRIANGLE, filled=True, timeout=60)
    assert seen and seen[0] is not None
