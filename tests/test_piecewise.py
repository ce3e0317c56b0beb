"""Piecewise curves: arcs joined with a continuous tangent (G1), straight pieces included.

The stadium (two segments of length 2 and two half circles of radius 1/2), turned by the
rational rotation (3/5, 4/5) so that no segment is axis-parallel, plus a circle of radius
1/4 is the tube of the points at distance at most 1/4 from the stadium curve: degree 2
inside the tube, 0 elsewhere, and area 2·(1/4)·length = (4 + π)/2 (the tube radius is
below the curvature radius 1/2, so the tube does not overlap itself).
"""

from __future__ import annotations

from collections import Counter

import pytest
import sympy as sp

from minkowski_exact import (
    CurveSpecError,
    NonGenericError,
    OnEnvelopeError,
    RegularityError,
    minkowski_sum,
)
from minkowski_exact.curves import PiecewiseCurve
from tests.cases import TRIANGLE, rational

T = sp.symbols("t")
C, S = sp.Rational(3, 5), sp.Rational(4, 5)
HALF = ((1 - T**2) / (1 + T**2), 2 * T / (1 + T**2))  # angles -π/2..π/2 for t in [-1, 1]
RHO = sp.Rational(1, 4)


def _turn(x, y):
    return sp.simplify(C * x - S * y), sp.simplify(S * x + C * y)


def stadium_spec() -> str:
    r = sp.Rational(1, 2)
    pieces = [((T, -r), (-1, 1)),
              ((1 + r * HALF[0], r * HALF[1]), (-1, 1)),
              ((-T, r), (-1, 1)),
              ((-1 - r * HALF[0], -r * HALF[1]), (-1, 1))]
    return " | ".join(f"{x}, {y}; t in [{a}, {b}]"
                      for (x0, y0), (a, b) in pieces for x, y in [_turn(x0, y0)])


@pytest.fixture(scope="module")
def tube():
    return minkowski_sum(stadium_spec(), "cos(t)/4, sin(t)/4")


def _distance2_to_stadium(zx: sp.Rational, zy: sp.Rational) -> sp.Expr:
    """Exact squared distance from z to the stadium curve (in unturned coordinates)."""
    x, y = C * zx + S * zy, -S * zx + C * zy  # turn back by -φ
    if -1 <= x <= 1:
        return (abs(y) - sp.Rational(1, 2)) ** 2
    cx = 1 if x > 1 else -1
    return (sp.sqrt((x - cx) ** 2 + y**2) - sp.Rational(1, 2)) ** 2


def _closed_form_degree(z) -> int:
    zx, zy = (rational(c) for c in z)
    d2 = _distance2_to_stadium(zx, zy)
    assert d2 != RHO**2
    return 2 if d2 < RHO**2 else 0


def test_the_stadium_is_a_closed_g1_curve():
    stadium = PiecewiseCurve.parse(stadium_spec())
    assert stadium.is_closed and len(stadium.joints) == 4
    assert sum(piece.has_linear_component() for piece in stadium.pieces) == 2


def test_tube_degrees_against_the_closed_form(tube):
    """Every face: the crossing rule, the exact count and the distance closed form."""
    faces = tube.faces()
    assert sorted(f.degree for f in faces) == [0, 0, 0, 2]
    for face in faces:
        assert face.degree == _closed_form_degree(face.sample)
    for z in [(0, 0), ("0.6", "0.7"), ("-0.3", "-0.45"), (2, 0), ("1.2", "1.9")]:
        assert tube.degree_at(z) == _closed_form_degree(z)


def test_joints_are_points_of_the_envelope_not_copies(tube):
    """A closed G1 curve has no end copies: no pair on an end chart, and each joint of
    the stadium carries two envelope points (inner and outer), where one piece's arc
    of Γ ends and the next one's begins."""
    points = tube.characteristic_points()
    assert not any(q.chart_a.end or q.chart_b.end for p in points for q in p.preimages)
    joints = [p for p in points if p.kind == "endpoint"]
    assert len(joints) == 8
    assert all(len(p.pairs) == 2 and len({q.chart_a.curve for q in p.pairs}) == 2
               for p in joints)
    assert Counter(p.kind for p in points)["self_intersection"] == 0


def test_tube_area_is_the_closed_form(tube):
    pytest.importorskip("shapely")
    tol = 1e-3
    region = tube.region(tol)
    assert region.geom_type == "Polygon" and len(region.interiors) == 1
    exact = float((4 + sp.pi) / 2)
    assert abs(region.area - exact) < 2 * tol * region.length


def test_degree_on_a_joint_copy_is_counted_once(tube):
    """z = α(joint) + β(v) lies on no envelope arc when the tangent is continuous; its
    pair is both the end of one piece and the start of the next, counted once."""
    # The joint (unturned) (1, -1/2) turned: (3/5 + 2/5, 4/5 - 3/10) = (1, 1/2); plus
    # β at angle 0, (1/4, 0): z = (5/4, 1/2), inside the tube.
    assert tube.degree_at(("5/4", "1/2")) == _closed_form_degree(("5/4", "1/2")) == 2


VERTICES = [(0, 0), (2, 1), (1, 3)]


def _triangle_count(z) -> int:
    """Points of the triangle's boundary at distance exactly 1/4 from z (SymPy roots of
    one quadratic per edge, a shared vertex counted once)."""
    zx, zy = (rational(c) for c in z)
    points = set()
    for (ax, ay), (bx, by) in zip(VERTICES, VERTICES[1:] + VERTICES[:1], strict=True):
        x, y = ax + (bx - ax) * T, ay + (by - ay) * T
        for r in sp.real_roots(sp.Poly((x - zx) ** 2 + (y - zy) ** 2 - RHO**2, T)):
            if 0 <= r <= 1:
                points.add((sp.nsimplify(x.subs(T, r)), sp.nsimplify(y.subs(T, r))))
    return len(points)


def test_triangle_corners_contribute_their_fans():
    """A triangle (three straight pieces, three corners) ⊕ circle of radius 1/4: each
    corner's copy counts over its turning fan only (elsewhere its arcs are phantom: the
    same degree on both sides). Faces against an independent count; the region's area
    against the closed form area(T) + ρ·P + πρ² − area(T)·(1 − ρ/r)² of the tube
    (r the inradius)."""
    s = minkowski_sum(TRIANGLE, "cos(t)/4, sin(t)/4")
    faces = s.faces()
    # The faces a user sees (issue 18): the window around the tube, the hole, the outside
    # of the window (degree 0), the tube (2) and the three corner lenses (4); the phantom
    # arcs split none of them.
    assert sorted(f.degree for f in faces) == [0, 0, 0, 2, 4, 4, 4]
    for face in faces:
        assert face.degree == _triangle_count(face.sample)
    phantom = [a for a in s.edges() if s.degrees.phantom(a)]
    assert phantom and all(a.sample_pair.chart_a.joint is not None for a in phantom)
    assert all(below is above for below, above in map(s.degrees.arc_faces, phantom))
    assert not set(map(id, phantom)) & set(map(id, s.internal_edges()))
    assert Counter(p.kind for p in s.characteristic_points())["self_intersection"] == 3
    pytest.importorskip("shapely")
    tol = 1e-3
    region = s.region(tol)
    assert region.geom_type == "Polygon" and len(region.interiors) == 1
    area, perimeter = sp.Rational(5, 2), 2 * sp.sqrt(5) + sp.sqrt(10)
    inradius = 2 * area / perimeter
    exact = float(area + RHO * perimeter + sp.pi * RHO**2 - area * (1 - RHO / inradius) ** 2)
    assert abs(region.area - exact) < 2 * tol * region.length


def test_cusps_of_a_piecewise_curve_are_refused():
    with pytest.raises(RegularityError, match="turns back"):
        PiecewiseCurve.parse("t, 2*t; t in [0, 1] | 1 - t, 2 - 2*t; t in [0, 1]")


def test_pieces_must_join():
    with pytest.raises(CurveSpecError, match="join"):
        PiecewiseCurve.parse("t, 2*t; t in [0, 1] | 2 + t, 2 + 2*t; t in [0, 1]")


def test_a_horizontal_segment_is_a_stadium_in_a_turned_frame():
    """Issue 18: an axis-parallel straight piece is special only for the axes; the whole
    shape is swept turned and mapped back (the same faces as the slanted segment below)."""
    s = minkowski_sum("t, 1/2; t in [0, 1]", "cos(t)/4, sin(t)/4")
    assert not s.frame.is_identity
    assert sorted(f.degree for f in s.faces()) == [0, 0, 1, 1, 2]
    assert [s.degree_at(z) for z in (("1/2", "1/2"), ("1/2", "5/8"), ("-1/8", "1/2"))] == [
        2, 2, 1]
    with pytest.raises(OnEnvelopeError, match=r"\(1/2, 3/4\)"):  # in the user's frame
        s.degree_at(("1/2", "3/4"))


def test_a_single_segment_is_a_stadium():
    """Segment ⊕ circle: degree 2 between the two offset segments, 1 in the end caps."""
    s = minkowski_sum("t, t/2; t in [0, 1]", "cos(t)/4, sin(t)/4")
    assert sorted(f.degree for f in s.faces()) == [0, 0, 1, 1, 2]
    with pytest.raises(OnEnvelopeError):
        s.degree_at(("1/4", 0))  # on the end circle at t = 0


def rounded_square_spec() -> str:
    """The square [-3/2, 3/2]² with corners rounded by radius 1/2 (four segments, four
    quarter circles), turned by (3/5, 4/5)."""
    r = sp.Rational(1, 2)
    q = ((1 - T**2) / (1 + T**2), 2 * T / (1 + T**2))  # angles 0..π/2 for t in [0, 1]
    quarter = [lambda x, y: (y, -x), lambda x, y: (x, y), lambda x, y: (-y, x),
               lambda x, y: (-x, -y)]
    centres = [(1, -1), (1, 1), (-1, 1), (-1, -1)]
    sides = [(T, -1 - r), (1 + r, T), (-T, 1 + r), (-1 - r, -T)]
    pieces = []
    for side, centre, turn in zip(sides, centres, quarter, strict=True):
        pieces.append((side, (-1, 1)))
        qx, qy = turn(*q)
        pieces.append(((centre[0] + r * qx, centre[1] + r * qy), (0, 1)))
    return " | ".join(f"{x}, {y}; t in [{a}, {b}]"
                      for (x0, y0), (a, b) in pieces for x, y in [_turn(x0, y0)])


def test_rounded_square_plus_ellipse():
    """Rounded square ⊕ ellipse (about 20 s since the line-by-line fibers, 6 minutes
    before): faces by both routes (checked inside Degrees), and the region's area against
    an independent value from shapely: the convex hull of sampled sums minus the erosion
    of the square by the ellipse (the degree-0 hole: translates z + E inside the square)."""
    shapely = pytest.importorskip("shapely")
    import math

    s = minkowski_sum(rounded_square_spec(), "cos(t), sin(t)/2")
    assert sorted(f.degree for f in s.faces()) == [0, 0, 0, 2, 4, 4, 4, 4]
    kinds = Counter(p.kind for p in s.characteristic_points())
    assert kinds["cusp"] == 4 and kinds["self_intersection"] == 4
    square = PiecewiseCurve.parse(rounded_square_spec())
    pts = []
    for piece in square.pieces:
        a, b = (float(e) for e in piece.domain.bounds)
        pts += [tuple(float(c) for c in piece.point(fmpq_of(a + (b - a) * k / 200)))
                for k in range(200)]
    ellipse = [(math.cos(2 * math.pi * k / 400), math.sin(2 * math.pi * k / 400) / 2)
               for k in range(400)]
    hull = shapely.MultiPoint([(x + ex, y + ey) for x, y in pts for ex, ey in ellipse]
                              ).convex_hull
    body = shapely.Polygon(pts)
    hole = body
    for ex, ey in ellipse[::4]:
        hole = hole.intersection(shapely.affinity.translate(body, -ex, -ey))
    tol = 1e-3
    region = s.region(tol)
    assert abs(region.area - (hull.area - hole.area)) < 2 * tol * region.length + 0.01


def fmpq_of(x: float):
    """An exact rational near x (sampling for the independent polygon only)."""
    from flint import fmpq

    return fmpq(round(x * 10**6), 10**6)


HOOK = "t/2, t**2/2; t in [-1/2, 1] | 1/2 + t/2, 1/2 + t; t in [0, 1]"


def test_two_piecewise_curves_with_straight_pieces_and_corners():
    """Hook (parabola arc, then its tangent segment) ⊕ triangle: end copies at the hook's
    free ends, corner copies at the triangle's vertices, straight pieces on both sides.
    Each face's degree equals an independent count: for each hook piece α and edge
    P + s·d, the pairs solve cross(z − α(u) − P, d) = 0 (SymPy roots in u) with u and
    s = (z − α(u) − P)·d/|d|² in range; shared joint points counted once."""
    s = minkowski_sum(HOOK, TRIANGLE)
    faces = s.faces()
    assert sorted(f.degree for f in faces) == [0, 0, 0, 1, 1, 2, 2]  # no phantom splits
    hook = [((T / 2, T**2 / 2), (-sp.Rational(1, 2), 1)),
            ((sp.Rational(1, 2) + T / 2, sp.Rational(1, 2) + T), (0, 1))]
    for face in faces:
        zx, zy = (rational(c) for c in face.sample)
        pairs = set()
        for (ax, ay), (lo, hi) in hook:
            for (px, py), (qx, qy) in zip(VERTICES, VERTICES[1:] + VERTICES[:1], strict=True):
                dx, dy = qx - px, qy - py
                wx, wy = zx - ax - px, zy - ay - py
                for r in sp.real_roots(sp.Poly(wx * dy - wy * dx, T)):
                    along = ((wx * dx + wy * dy) / (dx**2 + dy**2)).subs(T, r)
                    if lo <= r <= hi and 0 <= along <= 1:
                        pairs.add((sp.nsimplify(ax.subs(T, r)), sp.nsimplify(ay.subs(T, r)),
                                   sp.nsimplify(px + along * dx), sp.nsimplify(py + along * dy)))
        assert face.degree == len(pairs)


def test_a_closed_loop_with_one_corner():
    """The nodal cubic loop (t², t³ − t), t ∈ [−1, 1], closes with a corner at (1, 0):
    one piece joined to itself (its end copy is the corner's). Faces against the exact
    count of t ∈ [−1, 1] with |z − α(t)| = 1/8, the corner point counted once."""
    s = minkowski_sum("t**2, t**3 - t; t in [-1, 1]", "cos(t)/8, sin(t)/8")
    faces = s.faces()
    assert sorted(f.degree for f in faces) == [0, 0, 0, 2, 4]  # one tube, one corner lens
    for face in faces:
        zx, zy = (rational(c) for c in face.sample)
        roots = sp.real_roots(sp.Poly((zx - T**2) ** 2 + (zy - T**3 + T) ** 2
                                      - sp.Rational(1, 64), T))
        points = {(r**2, r**3 - r) for r in roots if -1 <= r <= 1}
        assert face.degree == len({(sp.nsimplify(x), sp.nsimplify(y)) for x, y in points})


@pytest.mark.parametrize("spec, expected", [
    ("(1-t^2)/(1+t^2), 2*t/(1+t^2); t in [-1, 1] | "
     "-(1-t^2)/(1+t^2), -2*t/(1+t^2); t in [-1, 1]", [0, 0, 0, 2]),   # circle in halves
    ("t, t**2; t in [-1, 1/3] | t, t**2; t in [1/3, 1]", [0, 0, 1, 1, 2]),  # split arc
])
def test_smooth_joints_on_one_factor_change_nothing(spec, expected):
    """A curve cut in two pieces at a smooth joint gives the same faces as uncut: the
    joint is a regular point of one factor of F (not on a line of D), located exactly."""
    s = minkowski_sum(spec, "cos(t)/4, sin(t)/4")
    assert sorted(f.degree for f in s.faces()) == expected


def test_a_whole_straight_line_is_refused_with_a_hint_that_fits():
    """No frame makes a whole straight line generic: refused with a hint that fits (a
    segment covering the window), no rotation hint."""
    with pytest.raises(NonGenericError, match="whole straight line") as refused:
        minkowski_sum("t, 0", "cos(t)/4, sin(t)/4", (-1, 1, -1, 1))
    assert "segment" in refused.value.hint and "rotat" not in refused.value.hint


def test_regression_a_repeated_polygon_vertex_was_a_single_point_error():
    """A vertex given twice in a row (hunt of session 19; a GeoJSON ring's closing
    vertex, a doubled point of an export) made an edge of length 0, refused as "the
    curve is a single point" without saying where; it is one vertex, and fewer than three
    distinct vertices are refused by name."""
    plain = PiecewiseCurve.polygon([(0, 0), (4, 0), (4, 3), (0, 3)])
    for doubled in ([(0, 0), (4, 0), (4, 0), (4, 3), (0, 3)],
                    [(0, 0), (4, 0), (4, 3), (0, 3), (0, 0)]):
        assert PiecewiseCurve.polygon(doubled).pieces == plain.pieces
    with pytest.raises(CurveSpecError, match="three distinct vertices"):
        PiecewiseCurve.polygon([(0, 0), (1, 0), (1, 0), (0, 0)])
