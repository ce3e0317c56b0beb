"""Input in any position (issue 18): shapes drawn on the axes, swept in a turned frame.

Rectilinear shapes ⊕ a circle or an ellipse have closed forms: for a simple polygon with
right-angle corners (c convex, k reflex) and a pen radius r below half its narrowest part,
the tube {z : dist(z, ∂P) ≤ r} has area 2rL + (c + k)(π/4 − 1)r² (L the perimeter; for a
w × h rectangle this is 4r(w + h) + (π − 4)r²), and with the ellipse pen of semi-axes
(a, b) a rectangle's {z : z + E meets ∂R} has area 4bw + 4ah + (π − 4)ab. Every face's
degree is checked against an independent count of the pairs: the intersections of the
translated pen z − β with the polygon's edges (SymPy's exact real roots).

Glyph outlines are those of DejaVu Sans as the font gives them (``tests/data``, read once
with fontTools by ``python -m tests.data.make_glyphs``; licence ``tests/data/DejaVu-LICENSE.txt``):
extrema on joints, axis-parallel stems. Their tube is compared with pyclipper's integer
round offset of a dense sampling, and their degrees with an independent count of the t
with |z − α(t)| = r.
"""

from __future__ import annotations

import json
import math
import random
from fractions import Fraction
from pathlib import Path

import networkx as nx
import pyclipper
import pytest
import sympy as sp
from flint import arb, fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from minkowski_exact import OnEnvelopeError, minkowski_sum
from minkowski_exact.curves import Curve, PiecewiseCurve
from minkowski_exact.frame import ROTATIONS

T = sp.symbols("t")
GLYPHS = json.loads((Path(__file__).parent / "data" / "dejavu_sans_glyphs.json").read_text())
TURN = ROTATIONS[1]  # the first rotation the analysis tries: (3/5, 4/5)
R = Fraction(1, 4)
PEN_RADIUS = Fraction(1, 50)  # em


def polygon(points: list[tuple[int, int]]) -> str:
    """A closed polygon as a piecewise spec, one straight piece per edge."""
    edges = []
    for (x0, y0), (x1, y1) in zip(points, points[1:] + points[:1], strict=True):
        edges.append(f"{x0} + ({x1 - x0})*t, {y0} + ({y1 - y0})*t; t in [0, 1]")
    return " | ".join(edges)


SQUARE = [(0, 0), (1, 0), (1, 1), (0, 1)]
RECTANGLE = [(0, 0), (2, 0), (2, 1), (0, 1)]
L_SHAPE = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]


def edge_pen_count(points: list[tuple[int, int]], a: Fraction, b: Fraction,
                   z: tuple[Fraction, Fraction]) -> int:
    """How many (u, v) give α(u) + β(v) = z for the polygon α and the ellipse β with
    semi-axes (a, b) centred at 0: the points of the edges on the ellipse z − β (each
    edge t in [0, 1), so that a vertex counts once), exact real roots from SymPy."""
    zx, zy = (sp.Rational(c.numerator, c.denominator) for c in z)
    a_, b_ = sp.Rational(a.numerator, a.denominator), sp.Rational(b.numerator, b.denominator)
    count = 0
    for (x0, y0), (x1, y1) in zip(points, points[1:] + points[:1], strict=True):
        x, y = x0 + (x1 - x0) * T, y0 + (y1 - y0) * T
        conic = sp.Poly(sp.expand(((x - zx) / a_) ** 2 + ((y - zy) / b_) ** 2 - 1), T)
        count += sum(1 for root in sp.real_roots(conic) if 0 <= root < 1)
    return count


def _as_fraction(c: fmpq) -> Fraction:
    return Fraction(int(c.p), int(c.q))


@pytest.mark.parametrize(("points", "pen", "area"), [
    (SQUARE, (R, R), 4 * R * 2 + (math.pi - 4) * R * R),
    (RECTANGLE, (R, R), 4 * R * 3 + (math.pi - 4) * R * R),
    (RECTANGLE, (R, R / 2), 4 * (R / 2) * 2 + 4 * R * 1 + (math.pi - 4) * R * (R / 2)),
    (L_SHAPE, (R, R), 2 * R * 8 + 6 * (math.pi / 4 - 1) * R * R),
], ids=["square+circle", "rectangle+circle", "rectangle+ellipse", "L+circle"])
def test_rectilinear_shape_plus_pen(points, pen, area):
    """Axis-parallel edges, extrema on every joint: answered without a window, every face
    degree equal to the independent count at its sample, the tube's area the closed form
    and its shape an annulus (one component with one hole)."""
    a, b = pen
    s = minkowski_sum(polygon(points), f"{a}*cos(t), {b}*sin(t)")
    assert s.frame == TURN  # the user's axes are special; the first rotation is not
    faces = s.faces()
    inside = [f for f in faces if not f.unbounded]
    for face in inside:
        z = tuple(_as_fraction(c) for c in face.inside_sample)
        assert face.degree == edge_pen_count(points, a, b, z), face
    corners = len(points)
    assert sorted(f.degree for f in inside) == [0, 0, 2] + [4] * corners
    tol = 1e-5
    region = s.region(tol)
    assert region.geom_type == "Polygon" and len(region.interiors) == 1
    assert abs(region.area - area) <= 4 * tol * region.length


def frame_free_points(analysis) -> list:
    """The characteristic points whose kind does not depend on the axes (all but turning
    points), as their kinds and generating pairs (exact algebraic numbers, as strings)."""
    records = []
    for p in analysis.characteristic_points():
        kinds = sorted(k for k in p.kinds if not k.startswith("turning"))
        if kinds:
            records.append((kinds, sorted((str(q.u), str(q.v)) for q in p.pairs)))
    return sorted(records)


def test_turned_square_gives_the_turned_results():
    """The square turned by the user by (3/5, 4/5) is generic in its own axes; the square
    as drawn is swept in exactly that frame: equal generating pairs (exact algebraic
    numbers) of every point whose kind does not depend on the axes, equal face degrees,
    face samples equal after mapping back, equal degrees at turned points."""
    pen = "cos(t)/4, sin(t)/4"
    square = PiecewiseCurve.parse(polygon(SQUARE))
    drawn = minkowski_sum(square, pen)
    turned = minkowski_sum(TURN.turn_curve(square), TURN.turn_curve(Curve.parse(pen)))
    assert turned.frame.is_identity and drawn.frame == TURN

    assert frame_free_points(drawn) == frame_free_points(turned) != []
    assert [(f.degree, f.sample) for f in drawn.faces()] == [
        (f.degree, None if f.sample is None else TURN.back_point(f.sample))
        for f in turned.faces()]
    rng = random.Random(18)
    for _ in range(10):
        z = (fmpq(rng.randint(-60, 160), 100), fmpq(rng.randint(-60, 160), 100))
        try:
            expected = turned.degree_at(TURN.turn_point(z))
        except OnEnvelopeError:
            continue
        assert drawn.degree_at(z) == expected


STADIUM = ("t, -1/2; t in [-1, 1] | 1 + sin(t)/2, -cos(t)/2; t in [0, pi] | "
           "-t, 1/2; t in [-1, 1] | -1 - sin(t)/2, cos(t)/2; t in [0, pi]")


def test_turning_points_are_relative_to_the_users_axes():
    """A stadium on the axes ⊕ circle of radius 1/4, swept turned: the vertical tangents
    in the user's frame are the four points (±(3/2 ± 1/4), 0) of the offsets' round ends;
    the horizontal straight parts have no isolated turning point."""
    s = minkowski_sum(STADIUM, "cos(t)/4, sin(t)/4")
    assert s.frame == TURN
    vertical = [p for p in s.characteristic_points() if p.kind == "turning_vertical"]
    expected = [fmpq(-7, 4), fmpq(-5, 4), fmpq(5, 4), fmpq(7, 4)]
    assert len(vertical) == 4
    for p, x in zip(sorted(vertical, key=lambda p: float(p.x.mid())), expected, strict=True):
        assert p.x.contains(x) and p.y.contains(0) and p.x.rad() < 1e-15

def test_a_window_cutting_a_rectangle_through_its_straight_parts():
    """The 2 × 1 rectangle ⊕ circle of radius 1/4 in a window whose right side x = 1 cuts
    the four horizontal offset lines: the sweep turns curves and window together; the
    border points are the exact (1, ±1/4), (1, 3/4), (1, 5/4) in the user's frame, every
    face degree is the independent count at its sample, and the region is the left half
    of the tube (the rectangle is symmetric about x = 1), one polygon with no hole."""
    s = minkowski_sum(polygon(RECTANGLE), "cos(t)/4, sin(t)/4", (-1, 1, "-1/2", "3/2"))
    assert s.frame == TURN and s.window == (-1, 1, fmpq(-1, 2), fmpq(3, 2))
    border = sorted((p for p in s.characteristic_points() if p.kind == "border"),
                    key=lambda p: float(p.y.mid()))
    assert [p.side for p in border] == ["right"] * 4
    for p, y in zip(border, (fmpq(-1, 4), fmpq(1, 4), fmpq(3, 4), fmpq(5, 4)), strict=True):
        assert p.x.contains(1) and p.y.contains(y) and p.y.rad() < 1e-15
    faces = s.faces()
    inside = [f for f in faces if not f.unbounded]
    for face in inside:
        x, y = face.inside_sample
        assert fmpq(-1) < x < 1 and fmpq(-1, 2) < y < fmpq(3, 2)  # in the user's window
        z = (_as_fraction(x), _as_fraction(y))
        assert face.degree == edge_pen_count(RECTANGLE, R, R, z), face
    assert sorted(f.degree for f in inside) == [0, 0, 2, 4, 4]
    assert faces[-1].unbounded and faces[-1].degree is None  # Γ leaves the window
    tol = 1e-5
    region = s.region(tol)
    half_tube = (4 * R * 3 + (math.pi - 4) * R * R) / 2
    assert region.geom_type == "Polygon" and len(region.interiors) == 0
    assert abs(region.area - half_tube) <= 4 * tol * region.length
    assert region.bounds[2] == pytest.approx(1, abs=1e-12)  # cut by the window's side


def test_a_vertical_tangent_on_a_window_sides_line_outside_the_window():
    """Circles of radii 1 and 1/2: Γ has its vertical tangent (3/2, 0) on the line of the
    window's right side x = 3/2, but below the window [−1, 3/2] × [1, 2]: answered in the
    user's axes, with the two border points of the circle of radius 3/2, (−1, √5/2) on
    the left side and (√5/2, 1) on the bottom, and the degrees of the exact counts."""
    s = minkowski_sum("cos(t), sin(t)", "cos(t)/2, sin(t)/2", (-1, "3/2", 1, 2))
    border = {p.side: p for p in s.characteristic_points() if p.kind == "border"}
    assert s.frame.is_identity and sorted(border) == ["bottom", "left"]
    half_root5 = arb(5).sqrt() / 2
    assert border["left"].x.contains(-1) and border["left"].y.overlaps(half_root5)
    assert border["bottom"].x.overlaps(half_root5) and border["bottom"].y.contains(1)
    assert max(border["left"].y.rad(), border["bottom"].x.rad()) < 1e-15
    assert sorted(f.degree for f in s.faces() if not f.unbounded) == [0, 2]
    assert [s.degree_at(z) for z in (("1", "11/10"), ("-1/2", "3/2"))] == [2, 0]


def test_a_window_containing_the_shape_gives_the_whole_shapes_faces():
    """A horizontal segment ⊕ circle in a window strictly containing the stadium: the same
    faces as without a window (the turned window adds corners and no border point), the
    outside of the window of degree 0."""
    pen, segment = "cos(t)/4, sin(t)/4", "t, 1/2; t in [0, 1]"
    windowed, whole = minkowski_sum(segment, pen, (-1, 2, -1, 2)), minkowski_sum(segment, pen)
    assert windowed.frame == whole.frame == TURN
    assert not any(p.kind == "border" for p in windowed.characteristic_points())
    assert sorted(f.degree for f in windowed.faces()) == sorted(
        f.degree for f in whole.faces()) == [0, 0, 1, 1, 2]
    for z in (("1/2", "1/2"), ("1/2", "5/8"), ("-1/8", "1/2"), ("3/2", "3/2")):
        assert windowed.degree_at(z) == whole.degree_at(z)
    assert abs(windowed.region(1e-5).area - whole.region(1e-5).area) < 1e-9


# -- glyphs -----------------------------------------------------------------------------------


def glyph_pieces(char: str, contour: int) -> list[list[tuple[Fraction, Fraction]]]:
    return [[(Fraction(x), Fraction(y)) for x, y in piece]
            for piece in GLYPHS["glyphs"][char][contour]]


def glyph_curve(char: str, contour: int) -> PiecewiseCurve:
    return PiecewiseCurve(tuple(
        Curve.bezier([(fmpq(x.numerator, x.denominator), fmpq(y.numerator, y.denominator))
                      for x, y in piece]) for piece in glyph_pieces(char, contour)))


def bezier_point(piece: list[tuple[Fraction, Fraction]], t: float) -> tuple[float, float]:
    if len(piece) == 2:
        (x0, y0), (x1, y1) = piece
        return float(x0 + (x1 - x0) * Fraction(t)), float(y0 + (y1 - y0) * Fraction(t))
    (x0, y0), (x1, y1), (x2, y2) = piece
    s = 1 - t
    return (float(s * s * x0 + 2 * s * t * x1 + t * t * x2),
            float(s * s * y0 + 2 * s * t * y1 + t * t * y2))


def clipper_tube(pieces, radius: float, samples: int = 400) -> tuple[float, int, int]:
    """Area, outer rings and holes of pyclipper's round offset of the closed polyline
    (both sides: the tube of the contour) of a dense sampling, in integer units."""
    scale = 2**30
    path = [(round(x * scale), round(y * scale))
            for piece in pieces for k in range(samples)
            for x, y in [bezier_point(piece, k / samples)]]
    offset = pyclipper.PyclipperOffset(arc_tolerance=radius * scale * 1e-5)
    offset.AddPath(path, pyclipper.JT_ROUND, pyclipper.ET_CLOSEDLINE)
    rings = offset.Execute(radius * scale)
    areas = [pyclipper.Area(ring) / scale**2 for ring in rings]
    return sum(areas), sum(a > 0 for a in areas), sum(a < 0 for a in areas)


def tube_count(pieces, radius: Fraction, z: tuple[Fraction, Fraction]) -> int:
    """How many t (each piece on [0, 1)) have |z − α(t)| = radius, exactly (SymPy)."""
    count = 0
    zx, zy = (sp.Rational(c.numerator, c.denominator) for c in z)
    r = sp.Rational(radius.numerator, radius.denominator)
    for piece in pieces:
        ctrl = [(sp.Rational(x.numerator, x.denominator), sp.Rational(y.numerator,
                                                                       y.denominator))
                for x, y in piece]
        n = len(ctrl) - 1
        x = sum(sp.binomial(n, i) * (1 - T) ** (n - i) * T**i * c[0]
                for i, c in enumerate(ctrl))
        y = sum(sp.binomial(n, i) * (1 - T) ** (n - i) * T**i * c[1]
                for i, c in enumerate(ctrl))
        poly = sp.Poly(sp.expand((x - zx) ** 2 + (y - zy) ** 2 - r**2), T)
        count += sum(1 for root in sp.real_roots(poly) if 0 <= root < 1)
    return count


@pytest.mark.parametrize(("char", "contour"), [("O", 0), ("o", 1), ("e", 0), ("l", 0),
                                               ("H", 0)])
def test_glyph_contour_as_the_font_gives_it(char, contour):
    """A DejaVu Sans contour ⊕ circle of radius 1/50 em, not turned by the test: the
    region's area within 1e-3 of pyclipper's, the same rings and holes, and the degree
    at points near the contour equal to the independent count."""
    pieces = glyph_pieces(char, contour)
    s = minkowski_sum(glyph_curve(char, contour), Curve.circle(fmpq(1, 50)))
    region = s.region(1e-5)
    area, outer, holes = clipper_tube(pieces, float(PEN_RADIUS))
    assert region.area == pytest.approx(area, rel=1e-3)
    polygons = list(getattr(region, "geoms", [region]))
    assert (len(polygons), sum(len(p.interiors) for p in polygons)) == (outer, holes)
    rng = random.Random(ord(char))
    checked = 0
    for _ in range(12):
        piece = rng.choice(pieces)
        t = Fraction(rng.randint(0, 64), 64)
        x, y = (Fraction(c).limit_denominator(10**6) for c in bezier_point(piece, float(t)))
        z = (x + Fraction(rng.randint(-40, 40), 1000), y + Fraction(rng.randint(-40, 40), 1000))
        try:
            degree = s.degree_at(z)
        except OnEnvelopeError:
            continue
        assert degree == tube_count(pieces, PEN_RADIUS, z), z
        checked += 1
    assert checked >= 10


def test_turned_glyph_gives_the_turned_results():
    """DejaVu Sans 'o' (inner contour) ⊕ circle of radius 1/50 as the font gives it, and
    turned by the user by the rotation the sweep chose: the same frame-free points (equal
    generating pairs), the same faces (samples mapped back), the same degrees."""
    contour, pen = glyph_curve("o", 1), Curve.circle(fmpq(1, 50))
    drawn = minkowski_sum(contour, pen)
    drawn_faces = drawn.faces()  # the frame turns when a step finds the axes special
    assert not drawn.frame.is_identity
    turned = minkowski_sum(drawn.frame.turn_curve(contour), drawn.frame.turn_curve(pen))
    assert turned.frame.is_identity
    assert frame_free_points(drawn) == frame_free_points(turned)
    assert [(f.degree, f.sample) for f in drawn_faces] == [
        (f.degree, None if f.sample is None else drawn.frame.back_point(f.sample))
        for f in turned.faces()]


# -- randomized ------------------------------------------------------------------------------


def histogram_polygon(heights: list[int]) -> list[tuple[int, int]]:
    """The rectilinear polygon under a staircase: unit columns of the given heights on
    y = 0 (equal neighbours merged, so no two consecutive edges are collinear)."""
    top: list[tuple[int, int]] = []
    for k in range(len(heights) - 1, -1, -1):
        h = heights[k]
        if top and top[-1][1] == h:
            top[-1] = (k, h)
        else:
            top += [(k + 1, h), (k, h)]
    return [(0, 0), (len(heights), 0), *top]


@settings(max_examples=max(1, settings.default.max_examples // 10), deadline=None)
@given(heights=st.lists(st.integers(1, 3), min_size=1, max_size=4),
       pen=st.sampled_from([(R, R), (R, R / 2), (Fraction(1, 5), Fraction(1, 3))]))
def test_random_rectilinear_polygons(heights, pen):
    """Random staircase polygons (axis-parallel edges only, extrema on every joint) ⊕ a
    circle or an ellipse: answered in a turned frame, every face degree even and equal to
    the independent count at its sample, the embedding's faces satisfying Euler's formula,
    and the same faces as for the polygon turned by the user (samples mapped back)."""
    a, b = pen
    points = histogram_polygon(heights)
    spec = polygon(points)
    s = minkowski_sum(spec, f"{a}*cos(t), {b}*sin(t)")
    assert not s.frame.is_identity
    for face in s.faces():
        if face.unbounded:
            continue
        z = tuple(_as_fraction(c) for c in face.inside_sample)
        assert face.degree % 2 == 0
        assert face.degree == edge_pen_count(points, a, b, z)
    graph = s.graph()
    seen: set = set()
    cycles = 0
    for v, w in graph.edges():
        if (v, w) not in seen:
            graph.traverse_face(v, w, mark_half_edges=seen)
            cycles += 1
    skeleton = nx.Graph(list(graph.edges()))
    skeleton.add_nodes_from(graph.nodes())  # the attributes (balls) are not copied
    components = nx.number_connected_components(skeleton)
    assert graph.number_of_nodes() - graph.number_of_edges() // 2 + cycles == 2 * components
    turned = minkowski_sum(s.frame.turn_curve(PiecewiseCurve.parse(spec)),
                           s.frame.turn_curve(Curve.parse(f"{a}*cos(t), {b}*sin(t)")))
    assert [(f.degree, f.sample) for f in s.faces()] == [
        (f.degree, None if f.sample is None else s.frame.back_point(f.sample))
        for f in turned.faces()]


def pen_count(pieces, a: Fraction, b: Fraction, z: tuple[Fraction, Fraction]) -> int:
    """How many t (each Bézier piece on [0, 1)) put α(t) on the ellipse z − β of
    semi-axes (a, b): the pairs (u, v) with α(u) + β(v) = z, exactly (SymPy)."""
    zx, zy, a_, b_ = (sp.Rational(c.numerator, c.denominator) for c in (*z, a, b))
    count = 0
    for piece in pieces:
        n = len(piece) - 1
        x, y = (sum(sp.binomial(n, i) * (1 - T) ** (n - i) * T**i
                    * sp.Rational(c[k].numerator, c[k].denominator)
                    for i, c in enumerate(piece)) for k in (0, 1))
        poly = sp.Poly(sp.expand(((x - zx) / a_) ** 2 + ((y - zy) / b_) ** 2 - 1), T)
        count += sum(1 for root in sp.real_roots(poly) if 0 <= root < 1)
    return count


@st.composite
def extrema_contours(draw) -> list[list[tuple[Fraction, Fraction]]]:
    """A closed contour as fonts draw them: on-curve points at its four axis extrema (the
    tangent there horizontal or vertical), joined by quadratic or cubic Bézier quarters
    whose control points lie on those tangents, with an optional axis-parallel straight
    piece at each extremum (a stem). Counter-clockwise from the bottom."""
    width, height = draw(st.integers(2, 4)), draw(st.integers(2, 4))
    fractions = st.integers(1, 3).map(lambda k: Fraction(k, 4))
    stems = [draw(st.sampled_from([Fraction(0), Fraction(1, 4)])) for _ in range(4)]
    # the extremum (middle of the stem) on each side: bottom, right, top, left
    bx, ry, tx, ly = (draw(fractions) * (width if k % 2 == 0 else height) for k in range(4))
    ends = [((bx - stems[0], Fraction(0)), (bx + stems[0], Fraction(0))),
            ((Fraction(width), ry - stems[1]), (Fraction(width), ry + stems[1])),
            ((tx + stems[2], Fraction(height)), (tx - stems[2], Fraction(height))),
            ((Fraction(0), ly + stems[3]), (Fraction(0), ly - stems[3]))]
    cubic = draw(st.booleans())
    pieces = []
    for k in range(4):
        start, end = ends[k][1], ends[(k + 1) % 4][0]
        corner = (end[0], start[1]) if k % 2 == 0 else (start[0], end[1])
        if cubic:  # controls on the two tangents, a fraction of the way to the corner
            f, g = draw(fractions), draw(fractions)
            near_start = tuple(s + f * (c - s) for s, c in zip(start, corner, strict=True))
            near_end = tuple(e + g * (c - e) for e, c in zip(end, corner, strict=True))
            pieces.append([start, near_start, near_end, end])
        else:
            pieces.append([start, corner, end])
        following = ends[(k + 1) % 4]
        if following[0] != following[1]:
            pieces.append(list(following))
    return pieces


@settings(max_examples=max(1, settings.default.max_examples // 20), deadline=None)
@given(pieces=extrema_contours(),
       pen=st.sampled_from([(Fraction(3, 13), Fraction(3, 13)), (Fraction(2, 11), Fraction(2, 11)),
                            (Fraction(3, 13), Fraction(2, 11))]))
def test_random_contours_with_extrema_on_joints(pieces, pen):
    """Random font-like contours (quadratic or cubic quarters joined at horizontal and
    vertical extrema, stems on the axes) ⊕ a circle or an ellipse: answered (turned or
    not), every face degree even and equal to the independent count at its sample, and
    the same degrees for the contour turned by the user. The pens' curvature radii (r;
    a²/b and b²/a) have denominators that no joint of the contours has: with small ones
    a contour's curvature at a joint can equal the pen's, a cusp of Γ exactly at the
    joint's image where the next piece's branch ends, special in every frame (found so:
    (1/4, 1/6) against a quadratic quarter of curvature radius 3/8)."""
    a, b = pen
    contour = PiecewiseCurve(tuple(
        Curve.bezier([(fmpq(x.numerator, x.denominator), fmpq(y.numerator, y.denominator))
                      for x, y in piece]) for piece in pieces))
    ellipse = Curve.parse(f"{a}*cos(t), {b}*sin(t)")
    s = minkowski_sum(contour, ellipse)
    inside = [f for f in s.faces() if not f.unbounded]
    for face in inside:
        z = tuple(_as_fraction(c) for c in face.inside_sample)
        assert face.degree % 2 == 0 and face.degree == pen_count(pieces, a, b, z), face
    # The contour turned by the user: by the sweep's own frame if it turned (then the
    # very same faces), else by the first rotation (the same degrees at the same points).
    frame = TURN if s.frame.is_identity else s.frame
    turned = minkowski_sum(frame.turn_curve(contour), frame.turn_curve(ellipse))
    for face in inside:
        assert turned.degree_at(frame.turn_point(face.inside_sample)) == face.degree
    if not s.frame.is_identity:
        assert [(f.degree, f.sample) for f in s.faces()] == [
            (f.degree, None if f.sample is None else frame.back_point(f.sample))
            for f in turned.faces()]


def test_straight_arcs_are_one_segment_on_the_exact_offset_line():
    """A straight piece ⊕ a pen gives straight arcs of Γ (J = 0 pins the pen's parameter):
    their polyline is their two ends and the sample, all three on one of the square's
    offset lines x, y ∈ {−1/4, 1/4, 3/4, 5/4} within the certified bound."""
    s = minkowski_sum(polygon(SQUARE), "cos(t)/4, sin(t)/4")
    lines = [-0.25, 0.25, 0.75, 1.25]
    straight = [p for p in s.boundary_polylines(1e-6, internal=True) if len(p.points) == 3]
    assert len(straight) >= 8  # at least the four outer and four inner sides
    for line in straight:
        assert line.bound <= 1e-6
        on_x = [c for c in lines if all(abs(x - c) <= line.bound for x, _ in line.points)]
        on_y = [c for c in lines if all(abs(y - c) <= line.bound for _, y in line.points)]
        assert len(on_x) + len(on_y) == 1, line.points


@pytest.mark.parametrize(("a", "b", "area"), [
    # edges along (1, 0), (4, 3)·(3, −4) and (12, −5)·(5, 12): reflex corners in both
    ([(0, 0), (4, 0), (4, 2), (8, 5), (0, 5)], [(0, 0), (12, -5), (4, 10), (3, 3)], 267),
    ([(0, 0), (20, 15), (-16, 30)], [(0, 0), (1, 0), (0, 1)], Fraction(943, 2)),
    ([(7, 0), (-8, -8), (-3, 4), (0, 0)], [(0, 0), (3, 1), (1, 3)], Fraction(215, 2)),
], ids=["both-reflex", "two-triangles", "one-quad"])
def test_regression_edges_along_the_axes_of_every_fixed_frame(a, b, area):
    """Edges along an axis of each frame of ROTATIONS (the user's, (3/5, 4/5), (12/13,
    5/13), (15/17, −8/17)) put a straight piece on an axis in every one of them: the sum
    was refused (NonGenericError, "perturb the input slightly"). Such frames are passed
    over for the next of frame.FRAMES; the areas are CGAL's exact minkowski_sum_2."""
    s = minkowski_sum(PiecewiseCurve.polygon(a), PiecewiseCurve.polygon(b), filled=True)
    assert s.frame not in ROTATIONS
    region = s.region(1e-9)
    assert region.geom_type == "Polygon" and not region.interiors
    assert region.area == pytest.approx(float(area), rel=1e-12)


def test_regression_an_analysis_runs_in_at_most_four_frames_over_all_its_calls():
    """A configuration special in every frame: each later call of the analysis ran it in
    up to three more frames of frame.FRAMES (the count was per call), and one object
    could raise on one call and answer on another. The count is the analysis's: later
    calls stay in the last of ROTATIONS and raise as the first did."""
    from minkowski_exact.errors import NonGenericError

    s = minkowski_sum("t, t**3", "t, -t**3", ("-1", "1", "-1", "1"))
    frames, messages = [], []
    for _ in range(3):
        with pytest.raises(NonGenericError) as caught:
            s.faces()
        frames.append(s.frame)
        messages.append(str(caught.value))
    assert frames == [ROTATIONS[-1]] * 3
    assert len(set(messages)) == 1
