"""Curved pieces ending tangent to a straight piece of the other shape.

A rounded rectangle ⊕ a square, a stadium ⊕ a rectangle, a glyph's stem running into a
bowl ⊕ a square pen: a curved piece ends (at a smooth joint, a corner or a free end) with
its tangent along an edge of the other shape. J of that pair vanishes on the end of the
parameter range, half a fold: the end's copy over the edge is a piece of Γ of its own,
with the degree change ±1 to the side the piece bends to (``collinear.side_near_end``),
and a smooth joint gets such a copy (``Pieces.tangent_joints``). These were refused with
``UnsupportedError``; the references are closed forms, convex hulls of dense samplings
and the exact preimage count (``degree_at``).
"""

from __future__ import annotations

import math
from fractions import Fraction

import pytest
import shapely.geometry
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from minkowski_exact import minkowski_sum
from minkowski_exact.curves import PiecewiseCurve, Shape
from minkowski_exact.errors import OnEnvelopeError, UnsupportedError
from tests.cases import rounded_rectangle

STADIUM = ("2*t, -1; t in [0, 1] | 2 + (1 - t**2)/(1 + t**2), 2*t/(1 + t**2); t in [-1, 1] | "
           "2 - 2*t, 1; t in [0, 1] | -(1 - t**2)/(1 + t**2), -2*t/(1 + t**2); t in [-1, 1]")


def rectangle(a: Fraction, b: Fraction) -> PiecewiseCurve:
    return PiecewiseCurve.polygon([(0, 0), (a, 0), (a, b), (0, b)])


def degrees_are_the_preimage_counts(s) -> bool:
    """Every bounded face's degree is the exact count of preimages at its sample."""
    return all(f.degree == s.degree_at(tuple(str(c) for c in f.sample))
               for f in s.faces() if not f.unbounded)


def hull_area(points_a, points_b) -> float:
    """The area of the convex hull of the pairwise sums (the sum of two convex shapes
    sampled by these points)."""
    return shapely.geometry.MultiPoint(
        [(p[0] + q[0], p[1] + q[1]) for p in points_a for q in points_b]).convex_hull.area


def rounded_rectangle_points(w: float, h: float, r: float, n: int) -> list[tuple[float, float]]:
    """n + 1 points on each quarter circle of :func:`rounded_rectangle` (inscribed: the
    hull of a sum with them is short of the truth by at most r(1 − cos(π/4n)) times the
    perimeter)."""
    a, b = w - r, h - r
    angles = [math.pi / 2 * k / n for k in range(n + 1)]
    return [(cx + r * math.cos(t0 + t), cy + r * math.sin(t0 + t))
            for cx, cy, t0 in ((a, b, 0), (-a, b, math.pi / 2), (-a, -b, math.pi),
                               (a, -b, 3 * math.pi / 2))
            for t in angles]


def test_regression_stadium_plus_square_was_refused():
    """A stadium (its sides joined smoothly to half circles) ⊕ the unit square: the half
    circles end tangent to the square's sides. Refused before; the filled sum's area is
    A + B + 2V(A, B) = (4 + π) + 1 + (4 + 2) (V: half the square's sides times the
    stadium's widths), and the curve sum's degrees are the exact preimage counts."""
    filled = minkowski_sum(STADIUM, rectangle(1, 1), filled=True)
    region = filled.region(1e-9)
    assert abs(region.area - (11 + math.pi)) <= 1e-9 * region.length
    assert degrees_are_the_preimage_counts(minkowski_sum(STADIUM, rectangle(1, 1)))


def test_rounded_rectangle_plus_square_is_a_rounded_rectangle():
    """The rounded rectangle 4 × 2 of radius 1/2 ⊕ the unit square: the rounded rectangle
    5 × 3 of radius 1/2 (area 15 − (4 − π)/4), bounded by exact lines and four exact
    arcs; the curve sum's region is that less the hole of the rectangle eroded by the
    square, a rounded rectangle 3 × 1 of radius 1/2: exactly 12."""
    rr = rounded_rectangle(Fraction(2), Fraction(1), Fraction(1, 2))
    filled = minkowski_sum(rr, rectangle(1, 1), filled=True)
    region = filled.region(1e-9)
    assert abs(region.area - (15 - (4 - math.pi) / 4)) <= 1e-9 * region.length
    (path,) = filled.boundary_curves()
    assert str(path).split(", ")[1] == "4 arcs" and path.bound < 1e-12
    curves = minkowski_sum(rr, rectangle(1, 1))
    hollow = curves.region(1e-7)
    assert abs(hollow.area - 12) <= 1e-7 * hollow.length
    assert degrees_are_the_preimage_counts(curves)


def test_quartered_ellipse_plus_square_counts_half_folds_at_its_joints():
    """An ellipse (2 cos t, sin t) given as four quarter arcs ⊕ the unit square: each
    joint's tangent is along two sides of the square, and no straight piece of the
    ellipse is parallel to them, so the joints' copies are lone straight copies whose
    changes are the two curved sides' bends (``Pieces.tangent_end_change``). The filled
    sum's area is πab + 1 + 2V = 2π + 1 + (4 + 2); the curve sum's degrees are the
    exact preimage counts."""
    quarters = " | ".join(f"2*cos(t), sin(t); t in [{lo}, {hi}]" for lo, hi in
                          (("0", "pi/2"), ("pi/2", "pi"), ("pi", "3*pi/2"), ("-pi/2", "0")))
    ellipse = PiecewiseCurve.parse(quarters)
    s = minkowski_sum(ellipse, rectangle(1, 1), filled=True)
    assert len(s.envelope.pieces.tangent_joints) == 4
    region = s.region(1e-6)
    assert abs(region.area - (7 + 2 * math.pi)) <= 1e-6 * region.length
    curves = minkowski_sum(ellipse, rectangle(1, 1))
    assert sorted(f.degree for f in curves.faces()) == [0, 0, 0, 2, 4, 4, 4, 4]
    assert degrees_are_the_preimage_counts(curves)


def test_rounded_rectangle_plus_rounded_rectangle_is_a_rounded_rectangle():
    """Two rounded rectangles (4 × 2 of radius 1/2, 2 × 1 of radius 1/4): their quarter
    circles span the same angles, so J = 0 of two of them runs from corner to corner of
    their parameter domain (both pieces end at once), and two others' only touches a
    corner (no branch). Refused before ("a corner of the parameter domain"); the filled
    sum is the rounded rectangle 6 × 3 of radius 3/4, and the curve sum's hole the
    rounded rectangle 2 × 1 of radius 1/4 (the first eroded by the second)."""
    a = rounded_rectangle(Fraction(2), Fraction(1), Fraction(1, 2))
    b = rounded_rectangle(Fraction(1), Fraction(1, 2), Fraction(1, 4))
    region = minkowski_sum(a, b, filled=True).region(1e-6)
    outer = 18 - (4 - math.pi) * (3 / 4) ** 2
    assert abs(region.area - outer) <= 1e-6 * region.length
    curves = minkowski_sum(a, b)
    assert sorted(f.degree for f in curves.faces()) == [0, 0, 0, 2]  # out, window, hole
    assert degrees_are_the_preimage_counts(curves)
    hollow = curves.region(1e-6)
    assert abs(hollow.area - (outer - (2 - (4 - math.pi) / 16))) <= 1e-6 * hollow.length


@pytest.mark.parametrize("pen_first", [False, True], ids=["shape ⊕ pen", "pen ⊕ shape"])
def test_rounded_rectangle_and_a_triangle_with_a_parallel_edge(pen_first):
    """A triangle with a horizontal edge and the rounded rectangle 2 × 1 of radius 1/4,
    in both orders (the tangent joints are the first shape's or the second's): the
    filled sum is the convex hull of the sampled sum, within the sampling's bound."""
    triangle = [(0, 0), (3, 0), (1, 2)]
    rr = rounded_rectangle(Fraction(1), Fraction(1, 2), Fraction(1, 4))
    a, b = (rr, PiecewiseCurve.polygon(triangle)) if pen_first else (
        PiecewiseCurve.polygon(triangle), rr)
    s = minkowski_sum(a, b, filled=True)
    region = s.region(1e-9)
    n = 2000
    expected = hull_area(triangle, rounded_rectangle_points(1, 0.5, 0.25, n))
    sagitta = 0.25 * (1 - math.cos(math.pi / (4 * n)))
    assert expected - 1e-9 <= region.area <= expected + (sagitta + 1e-9) * region.length
    assert degrees_are_the_preimage_counts(minkowski_sum(a, b))


@settings(max_examples=4, deadline=None)
@given(st.integers(2, 6), st.integers(2, 6), st.integers(1, 3), st.integers(1, 6),
       st.integers(1, 6))
def test_rounded_rectangle_plus_rectangle_is_the_closed_form(w4, h4, r4, a4, b4):
    """Rounded rectangle (2w × 2h, radius r) ⊕ rectangle a × b, both axis-parallel: the
    rounded rectangle (2w + a) × (2h + b) of radius r, area (2w + a)(2h + b) − (4 − π)r²
    (quarters of units: every side of one is parallel to two of the other)."""
    w, h, r = Fraction(w4, 4), Fraction(h4, 4), Fraction(min(r4, w4 - 1, h4 - 1), 4)
    a, b = Fraction(a4, 4), Fraction(b4, 4)
    s = minkowski_sum(rounded_rectangle(w, h, r), rectangle(a, b), filled=True)
    region = s.region(1e-9)
    expected = float((2 * w + a) * (2 * h + b)) - (4 - math.pi) * float(r) ** 2
    assert abs(region.area - expected) <= 1e-9 * region.length


def test_a_flat_point_tangent_to_an_edge_is_refused():
    """A piece ending tangent to an edge of the other shape with no curvature there (an
    inflection of (t, t³) at t = 0, joined to a segment along the same line) stays a
    clear ``UnsupportedError``: the side it lies on needs a third derivative."""
    curve = "t, 0; t in [-1, 0] | t, t**3; t in [0, 1]"
    with pytest.raises(UnsupportedError, match="flat point"):
        minkowski_sum(curve, "t, 0; t in [0, 1]").faces()


def test_side_near_end_is_the_side_of_nearby_points():
    """The exact side a piece lies on near its end against points of it close by."""
    from minkowski_exact.curves import Curve
    from minkowski_exact.envelope.collinear import side_near_end

    cubic = Curve.parse("t, t**2 - t**3; t in [-1, 1]")
    for t, lower in ((fmpq(-1), 1), (fmpq(1), -1), (fmpq(0), 1), (fmpq(0), -1)):
        for direction in ((fmpq(1), fmpq(0)), (fmpq(1), fmpq(2)), (fmpq(-3), fmpq(1))):
            near = t + lower * fmpq(1, 10**6)
            (x0, y0), (x1, y1) = cubic.point(t), cubic.point(near)
            cross = direction[0] * (y1 - y0) - direction[1] * (x1 - x0)
            assert side_near_end(cubic, t, lower, direction) == (1 if cross > 0 else -1)


def test_glyph_with_stems_plus_square_pen_is_clippers_sum():
    """DejaVu Sans 'B' (stems joined smoothly to bowls, two counters) ⊕ a square pen of
    side 1/20 em: the filled sum's area is Clipper's Minkowski sum of the outline sampled
    at 400 points a piece, within the sampling's chord bound and ours, with the same two
    holes."""
    import pyclipper

    from tests.test_axes import GLYPHS, glyph_curve

    contours = GLYPHS["glyphs"]["B"]
    shape = Shape(tuple(glyph_curve("B", k) for k in range(len(contours))))
    side = Fraction(1, 20)
    pen = [(0, 0), (side, 0), (side, side), (0, side)]
    region = minkowski_sum(shape, PiecewiseCurve.polygon(pen), filled=True).region(1e-6)
    n, scale = 400, 10**12
    rings, chord = [], 0.0
    for contour in contours:
        ring = []
        for piece in contour:
            points = [(Fraction(x), Fraction(y)) for x, y in piece]
            if len(points) == 3:  # a quadratic: chords within |P0 − 2P1 + P2|/(4n²)
                (x0, y0), (x1, y1), (x2, y2) = points
                chord = max(chord, math.hypot(x0 - 2 * x1 + x2, y0 - 2 * y1 + y2) / (4 * n * n))
            for k in range(n if len(points) == 3 else 1):
                t = Fraction(k, n)
                x, y = (sum(math.comb(len(points) - 1, i) * (1 - t) ** (len(points) - 1 - i)
                            * t**i * p[c] for i, p in enumerate(points)) for c in (0, 1))
                ring.append((round(x * scale), round(y * scale)))
        rings.append(ring)
    union = pyclipper.Pyclipper()
    union.AddPaths(rings, pyclipper.PT_SUBJECT, True)
    glyph = union.Execute(pyclipper.CT_UNION, pyclipper.PFT_NONZERO, pyclipper.PFT_NONZERO)
    square = [(round(x * scale), round(y * scale)) for x, y in pen]
    total = pyclipper.Pyclipper()
    total.AddPaths(glyph, pyclipper.PT_SUBJECT, True)  # the glyph + the pen's corner (0, 0)
    for ring in glyph:
        total.AddPaths(pyclipper.MinkowskiSum(square, ring, True), pyclipper.PT_SUBJECT, True)
    tree = total.Execute2(pyclipper.CT_UNION, pyclipper.PFT_NONZERO, pyclipper.PFT_NONZERO)
    (outer,) = tree.Childs
    expected = (abs(pyclipper.Area(outer.Contour))
                - sum(abs(pyclipper.Area(h.Contour)) for h in outer.Childs)) / scale**2
    assert len(outer.Childs) == 2 and all(not h.Childs for h in outer.Childs)
    assert [len(p.interiors) for p in getattr(region, "geoms", [region])] == [2]
    assert abs(region.area - expected) <= (1e-6 + chord + 1e-9) * region.length


def test_stroke_of_a_path_with_smooth_joints_and_a_square_pen():
    """An open path (a segment, a quarter circle, a segment, joined smoothly) stroked with
    a square pen whose sides are along the segments: the joints' copies are half folds.
    Refused before; the area is Clipper's sum of the sampled path with the square."""
    import pyclipper

    from minkowski_exact import stroke

    path = PiecewiseCurve.parse("t, 0; t in [0, 1] | 1 + sin(t), 1 - cos(t); t in [0, pi/2] "
                                "| 2, 1 + t; t in [0, 1]")
    q = Fraction(1, 4)
    region = stroke(path, PiecewiseCurve.polygon([(-q, -q), (q, -q), (q, q), (-q, q)])
                    ).region(1e-6)
    n, scale = 4000, 10**9
    points = ([(k / 1000, 0) for k in range(1000)]
              + [(1 + math.sin(math.pi / 2 * k / n), 1 - math.cos(math.pi / 2 * k / n))
                 for k in range(n)] + [(2, 1 + k / 1000) for k in range(1001)])
    square = [(-scale // 4, -scale // 4), (scale // 4, -scale // 4), (scale // 4, scale // 4),
              (-scale // 4, scale // 4)]
    union = pyclipper.Pyclipper()
    union.AddPaths(pyclipper.MinkowskiSum(
        square, [(round(x * scale), round(y * scale)) for x, y in points], False),
        pyclipper.PT_SUBJECT, True)
    expected = sum(pyclipper.Area(ring) for ring in union.Execute(
        pyclipper.CT_UNION, pyclipper.PFT_NONZERO, pyclipper.PFT_NONZERO)) / scale**2
    sagitta = 1 - math.cos(math.pi / (4 * n))  # the quarter circle's chords
    assert abs(region.area - expected) <= (1e-6 + sagitta + 1e-9) * region.length


def test_regression_cancelling_half_folds_under_a_face_sample():
    """The unit circle as four quarter arcs ⊕ the rectangle 2 × 1/2 (from the tangent
    joints' hunt): the joints (±1, 0) copied over the rectangle's vertical sides give two
    half folds on the line x = 1 that cancel (no arc), and a face sample there was a
    multiple solution of the arcs' pairs, refused as ``NonGenericError``. A point on
    them is on the envelope now (``Envelope.on_half_fold``), so another sample is taken:
    the filled sum's area is π + 1 + 2·2 + (1/2)·2."""
    quarters = " | ".join(f"cos(t), sin(t); t in [{lo}, {hi}]" for lo, hi in
                          (("0", "pi/2"), ("pi/2", "pi"), ("pi", "3*pi/2"), ("-pi/2", "0")))
    circle = PiecewiseCurve.parse(quarters)
    thin = rectangle(2, Fraction(1, 2))
    region = minkowski_sum(circle, thin, filled=True).region(1e-6)
    assert abs(region.area - (math.pi + 6)) <= 1e-6 * region.length
    assert degrees_are_the_preimage_counts(minkowski_sum(circle, thin))
    with pytest.raises(OnEnvelopeError):
        minkowski_sum(circle, rectangle(2, 1)).degree_at(("1", "1/2"))
