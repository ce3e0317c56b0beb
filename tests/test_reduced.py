"""Filled sums whose sweep keeps only the pairs that can bound them (issue 29 item 1, the
reduced convolution; issue 31 item 3): the region sides of shapes, the pieces dropped,
and the answers against pyclipper and closed forms."""

from __future__ import annotations

import json
import math
from fractions import Fraction
from unittest import mock

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon
from shapely.ops import unary_union

from benchmarks.polygon_sums import random_simple
from minkowski_exact import minkowski_sum
from minkowski_exact.approximate import exact_circle
from minkowski_exact.cli import main
from minkowski_exact.curves import Curve, PiecewiseCurve, Shape
from minkowski_exact.envelope.pieces import Pieces
from minkowski_exact.errors import OnEnvelopeError
from minkowski_exact.regions import region_sides
from tests.random_shapes import clipper_filled_offset, counter_clockwise, simple_polygons
from tests.test_polygons import L_SHAPE, SQUARE, Point, region_parts
from tests.test_shapes import polygon_spec

TOL = 1e-6
L_PROFILE = "polygon(0 0, 4 0, 4 1, 1 1, 1 3, 0 3)"


def sides(operand, rule="nonzero"):
    found = region_sides(operand, rule)
    return [found.of(piece) for contour in getattr(operand, "contours", [operand])
            for piece in getattr(contour, "pieces", [contour])]


def test_region_sides_of_polygons_and_conics():
    """The region's side along each piece: left of a counter-clockwise square, right of a
    clockwise one, left of a hole run clockwise (nonzero) and of one run counter-clockwise
    under evenodd; a nonzero hole run the same way as its outer contour is filled, so its
    edges bound nothing (0); crossing or touching contours get no sides at all."""
    assert sides(PiecewiseCurve.polygon(SQUARE)) == [1] * 4
    assert sides(PiecewiseCurve.polygon(SQUARE[::-1])) == [-1] * 4
    ring = Shape.parse("polygon(0 0, 4 0, 4 4, 0 4) & polygon(1 1, 1 3, 3 3, 3 1)")
    assert sides(ring) == [1] * 8
    same_way = Shape.parse("polygon(0 0, 4 0, 4 4, 0 4) & polygon(1 1, 3 1, 3 3, 1 3)")
    assert sides(same_way, "evenodd") == [1] * 4 + [-1] * 4
    assert sides(same_way, "nonzero") == [1] * 4 + [0] * 4
    assert sides(Shape.parse("polygon(0 0, 4 0, 0 4, 4 4)")) == [0] * 4  # a bowtie
    touching = Shape.parse("polygon(0 0, 2 0, 2 2, 0 2) & polygon(2 2, 4 2, 4 4, 2 4)")
    assert sides(touching) == [0] * 8
    assert sides(Curve.parse("cos(t)/2, sin(t)/2")) == [1]
    assert sides(Curve.parse("cos(t)/2, -sin(t)/2")) == [-1]
    assert sides(Curve.parse("t, t**2; t in [-1, 1]")) == [0]  # an open arc bounds nothing


def quadratic_contour(points):
    """A closed contour of quadratic Bézier pieces through on-curve points and the
    control points between them (p0, c0, p1, c1, ...)."""
    ring = points + points[:1]
    return PiecewiseCurve(tuple(Curve.bezier([ring[k], ring[k + 1], ring[k + 2]])
                                for k in range(0, len(points), 2)))


def test_region_sides_of_quadratic_outlines():
    """TrueType-like outlines: a rounded square of quadratic pieces run clockwise has the
    region on its right; with a counter run the other way (a ring) both contours do; a
    figure of eight (its pieces cross) and a contour touching another get no sides."""
    rounded = [(1, 0), (2, 0), (2, 1), (2, 2), (1, 2), (0, 2), (0, 1), (0, 0)]
    outer = quadratic_contour([(x * 4, y * 4) for x, y in rounded[::-1]])  # clockwise
    counter = quadratic_contour([(3 + x, 3 + y) for x, y in rounded])
    assert sides(Shape((outer,))) == [-1] * 4
    assert sides(Shape((outer, counter))) == [-1] * 8
    bow = quadratic_contour([(0, 0), (4, 4), (4, 0), (0, 4)])  # its two pieces cross
    assert sides(Shape((bow,))) == [0, 0]
    touching = quadratic_contour([(4 + x, y) for x, y in rounded])  # (5, 0) on outer's bottom
    assert sides(Shape((outer, touching))) == [0] * 8


def test_reflex_corner_copies_and_opposite_pairs_are_dropped():
    """Random simple polygons: the copies at reflex corners and the copies of edges
    outside their corners' support fans are no pieces of the filled sum's sweep."""
    a, b = random_simple(12, 2, 40), random_simple(6, 102, 12)
    s = minkowski_sum(polygon_spec(a), polygon_spec(b), filled=True)
    s.region(TOL)
    reduced, full = s.envelope, s.counting  # the sweep's and the whole Γ, in one frame
    assert reduced.pieces.reduces and not full.pieces.reduces
    assert len(reduced.pieces.end_copies) < len(full.pieces.end_copies)


def test_l_profile_plus_disk_of_half_the_slot():
    """Issue 31 item 3: the L's legs are 1 wide, the disk's radius 1/2, so the inner
    offsets of a leg meet on its centre line, strictly inside the filled sum — no longer
    refused. Area: the L (6) + perimeter × r (14/2) + five convex corners' quarter disks
    (5πr²/4) − the square r² the reflex corner's two strips share."""
    s = minkowski_sum(L_PROFILE, "cos(t)/2, sin(t)/2", filled=True)
    region = s.region(TOL)
    assert region_parts(region) == (1, 0)
    assert region.area == pytest.approx(6 + 7 + 5 * math.pi / 16 - 1 / 4,
                                        abs=2 * TOL * region.length)
    # on the leg's centre line (where the dropped inner offsets meet), inside a corner's
    # quarter disk, outside it, on either side of the offset's reflex corner (3/2, 3/2)
    assert s.in_region(("1/2", 2)) and s.in_region(("-3/10", "-3/10"))
    assert not s.in_region(("-1/2", "-1/2"))
    assert s.in_region(("7/5", "7/5")) and not s.in_region(("8/5", "8/5"))
    # the exact count is the curve sum's, on the whole Γ: the circle of radius 1/2 about
    # (1/4, 2) meets the left edge twice and misses the right one; the centre line is on Γ
    assert s.degree_at(("1/4", 2)) == 2
    with pytest.raises(OnEnvelopeError):
        s.degree_at(("1/2", 2))


def parallelogram_union(a: list[Point], b: list[Point]):
    """A ⊕ B for simple polygons by shapely, independently of the envelope: the union of
    the parallelograms e ⊕ f of every pair of edges (∂A ⊕ ∂B) with A + b₀ and a₀ + B for
    vertices a₀, b₀ (a point z of A ⊕ B off ∂A ⊕ ∂B has z − ∂B inside A or z − ∂A inside
    B as a whole). Integer vertices: only the union's crossings are rounded."""
    parts = [Polygon([(x + b[0][0], y + b[0][1]) for x, y in a]),
             Polygon([(x + a[0][0], y + a[0][1]) for x, y in b])]
    for p, q in zip(a, a[1:] + a[:1], strict=True):
        for r, t in zip(b, b[1:] + b[:1], strict=True):
            quad = Polygon([(p[0] + r[0], p[1] + r[1]), (q[0] + r[0], q[1] + r[1]),
                            (q[0] + t[0], q[1] + t[1]), (p[0] + t[0], p[1] + t[1])])
            if quad.area > 0:  # parallel edges sweep a segment
                parts.append(quad)
    return unary_union(parts)


@pytest.mark.parametrize(("n", "m", "seed"), [(10, 5, 1), (12, 6, 2), (14, 4, 3)])
def test_random_simple_polygon_sums_match_a_parallelogram_union(n, m, seed):
    """Random simple polygons (not star-shaped, untangled by 2-opt): the reduced sweep's
    filled sum has the area, rings and holes of the union of parallelograms. (pyclipper's
    Minkowski sum, :func:`tests.test_polygons.clipper_sum`, is 0.6 to 3.6 off on these.)"""
    a, b = random_simple(n, seed, 40), random_simple(m, seed + 100, 12)
    s = minkowski_sum(polygon_spec(a), polygon_spec(b), filled=True)
    assert s.envelope.pieces.reduces
    region = s.region(1e-9)
    reference = parallelogram_union(a, b)
    assert region_parts(region) == region_parts(reference)
    assert region.area == pytest.approx(reference.area, abs=1e-7)


def test_filled_polygon_faces_have_no_degree_but_counts_stay_exact():
    """The reduced arrangement's faces carry no degree (it is not constant on them); the
    region test decides each, and ``degree_at`` still counts on the whole Γ."""
    s = minkowski_sum(polygon_spec(L_SHAPE), polygon_spec(SQUARE), filled=True)
    faces = [f for f in s.faces() if not f.unbounded]
    assert {f.degree for f in faces} == {None}
    assert sum(s.membership.inside) == 1
    assert s.degree_at(("1/2", "1/2")) == 2


def test_cli_l_profile_offset_gives_the_outer_offset_and_says_what_it_cannot(capsys, tmp_path):
    """`offset L 1/2`: the untrimmed offsets are degenerate (the inner offsets of a leg
    touch on its centre line), so the outer offset of the filled profile comes, with a
    note of what is not given (`not_given` in the JSON); `region ... --filled --out` writes
    it (exit 0, not 4)."""
    assert main(["offset", L_PROFILE, "1/2", "--json"]) == 0
    captured = capsys.readouterr()
    document = json.loads(captured.out)
    assert "touch without crossing" in document["not_given"]
    assert "outer offset" in captured.err
    assert sum(1 for e in document["edges"] if e["boundary"]) > 0
    assert all(f["degree"] is None for f in document["faces"])
    out = tmp_path / "L.geojson"
    assert main(["region", L_PROFILE, "cos(t)/2, sin(t)/2", "--filled", "--out", str(out)]) == 0
    capsys.readouterr()
    assert main(["offset", "t, t**2; t in [-1, 1]", "1/5", "--json"]) == 0  # as before
    assert "not_given" not in json.loads(capsys.readouterr().out)


def test_circle_copies_are_chords_of_the_exact_circle():
    """A round pen's corner copies are approximated by chords of the exact circle
    (`approximate.exact_circle`, no fibers solved): every point of their polylines is on
    the circle about the corner to float rounding, the bound holds, few points suffice,
    and the filled square ⊕ disk has Steiner's area."""
    s = minkowski_sum("polygon(0 0, 1 0, 1 1, 0 1)", "cos(t)/4, sin(t)/4", filled=True)
    tol = 1e-6
    region = s.region(tol)
    assert region.area == pytest.approx(1 + 1 + math.pi / 16, abs=2 * tol * region.length)
    corners = {(0, 0), (1, 0), (1, 1), (0, 1)}
    arcs = [a for a in s.boundary() if exact_circle(a.sample_pair) is not None]
    assert len(arcs) >= 4
    for arc in arcs:
        line = s.polylines.get(arc, tol)
        assert line.bound <= tol and len(line.points) < 400
        # the nearest corner is the centre (the user's frame: the sweep may be turned)
        x, y = line.points[len(line.points) // 2]
        cx, cy = min(corners, key=lambda c: math.hypot(x - c[0], y - c[1]))
        assert all(abs(math.hypot(px - cx, py - cy) - 1 / 4) <= 1e-12 for px, py in line.points)


@pytest.mark.parametrize("polygon", [[(0, 0), (3, 0), (1, 2)],
                                     [(0, 0), (4, 0), (4, 1), (1, 1), (1, 3), (0, 3)]])
def test_pairs_that_cannot_bound_are_pruned_not_lost(polygon):
    """The solvers' pruning of pairs with opposite normals (``bounding_only``) drops
    exactly what the filled sum's bounding test drops afterwards: on rational lines
    through a polygon ⊕ disk, the pruned solve gives the unpruned pairs that can bound,
    the same parameters; and it does prune (the other half of the domain pairs, which
    the sweep does not even have: they are proven to hold no bounding pair)."""
    from flint import fmpq

    s = minkowski_sum(PiecewiseCurve.polygon(polygon), "cos(t)/3, sin(t)/3", filled=True)
    env = s.envelope
    solver, pieces, keep = env.solver, env.pieces, env.geometry.can_bound_filled_sum
    main = [(ca, cb) for ca, cb in pieces.chart_pairs
            if env.geometry.cannot_bound_test(ca, cb) is not None]
    assert main, "the edges ⊕ the circle have region sides"
    x0, x1 = env.window.x_range
    dropped = 0
    for c in (x0 + (x1 - x0) * fmpq(k, 12) for k in range(1, 12)):
        for ca, cb in main:
            nx, _, den = pieces.map(ca, cb)
            system = (nx * c.q - den * c.p, pieces.jacobian(ca, cb), ca, cb)
            every = solver.solve(*system)
            pruned = solver.solve(*system, bounding_only=True)
            kept = [(p.u, p.v) for p in every if keep(p)]
            assert [(p.u, p.v) for p in pruned if keep(p)] == kept
            dropped += len(every) - len(pruned)
    assert dropped > 0


def test_can_bound_filled_sum_agrees_with_the_map_gradients():
    """The bounding test on the convolution's tangents_dot (one polynomial: a sum's
    α'(u)·β'(v)) gives the sign of σ_a σ_b ∂f/∂u·∂f/∂v from the map's gradients."""
    s = minkowski_sum(PiecewiseCurve.polygon(L_SHAPE), "cos(t)/3, sin(t)/3", filled=True)
    env = s.envelope
    seen = set()
    for point in s.characteristic_points():
        for pre in point.preimages:
            agreement = env.pieces.agreement(pre.chart_a, pre.chart_b)
            if agreement is None:
                continue
            g = env.geometry.map_gradients(pre, 128)
            (ux, uy), (vx, vy) = g["u"], g["v"]
            dot = agreement[0] * (ux * vx + uy * vy)
            assert dot > 0 or dot < 0
            assert env.geometry.can_bound_filled_sum(pre) == bool(dot > 0)
            seen.add(bool(dot > 0))
    assert True in seen


@pytest.mark.parametrize("polygon, pen", [
    (L_SHAPE, "cos(t)/3, sin(t)/3"),
    ([(0, 0), (7, 1), (3, 2), (6, 6), (2, 3), (0, 5)], "cos(t)/2 + 1/5, sin(t)/3"),
])
def test_a_lines_exact_sign_is_the_map_gradients_sign(polygon, pen):
    """Pieces._line_signs decides a line w = r of a domain pair with a straight piece by
    the exact sign of tangents_dot at (z₀, r): σ_a σ_b ∂f/∂u·∂f/∂v from the map's
    gradients (balls at 128 bits) has that sign at the same pair, on every line of every
    such pair, both signs met."""
    from minkowski_exact.algebra.real_algebraic import RealAlgebraic
    from minkowski_exact.envelope.pieces import _inner_point
    from minkowski_exact.envelope.records import Preimage

    s = minkowski_sum(PiecewiseCurve.polygon(polygon), pen, filled=True)
    env = s.envelope
    seen = []
    for ca, cb in env.pieces.chart_pairs:
        signs = env.pieces._line_signs(ca, cb)
        if signs is None:
            continue
        w, roots = env.pieces._j_lines(ca, cb)
        z0 = RealAlgebraic.from_rational(_inner_point(ca if w == "v" else cb))
        for root, sign in zip(roots, signs, strict=True):
            pre = Preimage(ca, cb, z0 if w == "v" else root, root if w == "v" else z0, {})
            g = env.geometry.map_gradients(pre, 128)
            (ux, uy), (vx, vy) = g["u"], g["v"]
            dot = env.pieces.agreement(ca, cb)[0] * (ux * vx + uy * vy)
            assert (dot > 0) if sign > 0 else (dot < 0)
            seen.append(sign)
    assert 1 in seen and -1 in seen


@settings(max_examples=60, deadline=None)
@given(st.lists(st.integers(-4, 4), min_size=2, max_size=4).filter(lambda c: c[-1] != 0),
       st.lists(st.integers(-4, 4), min_size=2, max_size=4).filter(lambda c: c[-1] != 0),
       st.sampled_from([(None, None), (-1, 1), (0, 3)]))
def test_a_fans_roots_factor_by_factor_are_the_products(first, second, bounds):
    """fans._roots_of_either (each side's tangency condition isolated alone, merged
    exactly) gives the distinct real roots of their product (strictly inside a range
    when given), in order — common roots once."""
    from flint import fmpq, fmpq_poly

    from minkowski_exact.algebra.real_algebraic import real_roots
    from minkowski_exact.envelope.fans import _roots_of_either

    crosses = [fmpq_poly(first), fmpq_poly(second) * fmpq_poly(first[:2])]  # a common root
    lo, hi = (None if b is None else fmpq(b) for b in bounds)
    merged = _roots_of_either(crosses, lo, hi)
    product = real_roots(crosses[0] * crosses[1], lo, hi, lo_open=True, hi_open=True)
    assert len(merged) == len(product)
    assert all(a == b for a, b in zip(merged, product, strict=True))


_TANGENT_CURVES = ("t, 2*t - 1", "cos(t)/3, sin(t)/2", "t, t**3 - t", "(1 - t**2)/(1 + t**2), t")


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(_TANGENT_CURVES), st.sampled_from(_TANGENT_CURVES),
       st.fractions(-3, 3, max_denominator=50), st.fractions(-3, 3, max_denominator=50))
def test_a_sums_tangents_dot_has_the_sign_of_the_map_gradients(first, second, u, v):
    """The sum's α'(u)·β'(v) from the curves' own tangents (MinkowskiSum.tangents_dot)
    has the sign of the generic G_u·G_v of the map's numerators (Convolution's), exactly
    at rational pairs."""
    from flint import fmpq

    from minkowski_exact.convolution import Convolution, MinkowskiSum, charts

    ca, cb = charts(Curve.parse(first))[0], charts(Curve.parse(second))[0]
    at = [fmpq(0), fmpq(0), fmpq(u.numerator, u.denominator), fmpq(v.numerator, v.denominator)]

    def value(p) -> fmpq:  # exactly, at (x, y, u, v) = (0, 0, u, v)
        return sum((c * math.prod(a**e for a, e in zip(at, monom, strict=True))
                    for monom, c in p.terms()), fmpq(0))

    own = value(MinkowskiSum().tangents_dot(ca, cb))
    generic = value(Convolution.tangents_dot(MinkowskiSum(), ca, cb))
    assert (own > 0, own < 0) == (generic > 0, generic < 0)


def _diagonal_polygons(count: int, seed: int) -> list[list[Point]]:
    """Simple counter-clockwise 4- to 6-gons on a 9 × 9 grid with two vertices on one
    vertical line, each at an edge of slope ±1: the roots of D in Q(√2) there come in
    pairs of which the pieces reach one (the review's generator, seeded)."""
    import random

    from tests.random_shapes import counter_clockwise, make_simple

    def diagonal_at_one_x(ring: list[Point]) -> bool:
        xs: dict[int, set[int]] = {}
        for i, (x, y) in enumerate(ring):
            for nx, ny in (ring[i - 1], ring[(i + 1) % len(ring)]):
                if abs(nx - x) == abs(ny - y):
                    xs.setdefault(x, set()).add(i)
        return any(len(ids) >= 2 for ids in xs.values())

    rng, out = random.Random(seed), []
    while len(out) < count:
        points = list({(rng.randrange(9), rng.randrange(9)) for _ in range(rng.choice([4, 5, 6]))})
        ring = make_simple(points)
        if ring is not None and len(ring) >= 4 and diagonal_at_one_x(ring):
            out.append(counter_clockwise(ring))
    return out


@pytest.mark.parametrize("polygon", _diagonal_polygons(12, seed=3))
def test_regression_filled_polygons_with_diagonals_at_one_x_match_pyclipper(polygon):
    """Filled polygon ⊕ disk of radius 1/2 where a sweep line falls on a candidate root no
    piece reaches (9 of 250 such polygons once failed with InternalConsistencyError or
    IndexError): the region's area is pyclipper's round offset's within its error bound,
    with the same rings and holes."""
    from fractions import Fraction

    from tests.random_shapes import clipper_filled_offset

    s = minkowski_sum(polygon_spec(polygon), "cos(t)/2, sin(t)/2", filled=True)
    region = s.region(TOL)
    edges = [[(Fraction(x0), Fraction(y0)), (Fraction(x1), Fraction(y1))]
             for (x0, y0), (x1, y1) in zip(polygon, polygon[1:] + polygon[:1], strict=True)]
    area, outer, holes, bound = clipper_filled_offset(edges, Fraction(1, 2))
    assert abs(region.area - area) <= bound + 2 * TOL * region.length
    assert region_parts(region) == (outer, holes)


@pytest.mark.parametrize("points", [
    [(6, 12), (2, 2), (10, 0), (16, 0), (16, 4), (18, 8)],
    [(12, 14), (2, 16), (0, 4), (10, 4), (10, 10), (18, 8)],
])
def test_regression_vertical_tangent_at_a_pieces_end_turns_the_frame(points):
    """A quadratic contour whose piece ends with a vertical tangent (at (16, 4): the
    pen's point (1/2, 0) puts a vertical tangent of Γ at the piece's end): the sweep's
    fold sent two arcs to one side where the piece stops, and the filled sum's fan had
    cut the end copy's (InternalConsistencyError "strip 13: 3 arcs leave the left line,
    4 reach the right line"). Such a point is special for the axes: the analysis turns
    its frame, and the filled sum has pyclipper's area within its error bound."""
    from fractions import Fraction

    from tests.random_shapes import clipper_filled_offset

    s = minkowski_sum(quadratic_contour(points), "cos(t)/2, sin(t)/2", filled=True)
    region = s.region(TOL)
    assert not s.frame.is_identity
    ring = [(Fraction(x), Fraction(y)) for x, y in points + points[:1]]
    pieces = [ring[k:k + 3] for k in range(0, len(points), 2)]
    area, outer, holes, bound = clipper_filled_offset(pieces, Fraction(1, 2))
    assert abs(region.area - area) <= bound + 2 * TOL * region.length
    assert region_parts(region) == (outer, holes)


def _pairs_with_inward_normals_kept():
    """The sweep keeping every domain pair (no pair proven never to bound the sum)."""
    return mock.patch.object(Pieces, "_never_bounds", lambda self, ca, cb: False)


def _normal_agreements(s, pairs) -> list[float]:
    """For pairs of a polygon's edge (first) with a half of a circle about the origin
    (second): the float α'·β' at the pair's line of J = 0 (a rotation of the outward
    normals' product: the polygon runs counter-clockwise, the circle too), one per line."""
    out = []
    for ca, cb in pairs:
        lines = s.envelope.pieces._j_lines(ca, cb)
        assert lines is not None and lines[0] == "v"
        (dx, dy) = (float(c) for c in ca.curve.tangent_at(ca.lo))
        for root in lines[1]:
            x, y = (float(c.mid()) for c in cb.curve.point_arb(root.to_arb(64)))
            out.append(dx * -y + dy * x)  # the circle's tangent at (x, y) is (−y, x)
    return out


def test_edge_and_circle_half_with_inward_normals_are_no_pieces():
    """A counter-clockwise 12-gon ⊕ the circle of radius 3, filled: the circle is cut in
    two halves, and of an edge's two pairs with them, the one whose parallel tangent
    runs the other way (its point is c − r·n/|n|, inside the sum) is proven to hold no
    pair that bounds it: no piece of the sweep, one per edge (their tangents checked in
    floats, far from 0); the other pairs all run the same way, and are proven to bound
    everywhere. The region is the one computed with every pair, and pyclipper's offset
    of the polygon."""
    points = counter_clockwise(random_simple(12, 5, 40))
    s = minkowski_sum(PiecewiseCurve.polygon(points), "3*cos(t), 3*sin(t)", filled=True)
    region = s.region(TOL)
    pieces = s.envelope.pieces
    kept = {(id(ca), id(cb)) for ca, cb in pieces.envelope_pairs}
    dropped = [p for p in pieces.chart_pairs if (id(p[0]), id(p[1])) not in kept]
    assert len(pieces.chart_pairs) == 24 and len(dropped) == 12
    assert all(d < -1 for d in _normal_agreements(s, dropped))
    assert all(d > 1 for d in _normal_agreements(s, pieces.envelope_pairs))
    # and those are proven to bound everywhere, once per pair: no test per point
    assert all(pieces.always_bounds(ca, cb) for ca, cb in pieces.envelope_pairs)
    with _pairs_with_inward_normals_kept():
        every = minkowski_sum(PiecewiseCurve.polygon(points), "3*cos(t), 3*sin(t)",
                              filled=True)
        reference = every.region(TOL)
        assert len(every.envelope.pieces.envelope_pairs) == 24
    assert region_parts(region) == region_parts(reference)
    assert region.symmetric_difference(reference).area <= 1e-9 * reference.area
    edges = [((Fraction(x0), Fraction(y0)), (Fraction(x1), Fraction(y1)))
             for (x0, y0), (x1, y1) in zip(points, points[1:] + points[:1], strict=True)]
    area, outer, holes, bound = clipper_filled_offset(edges, Fraction(3))
    assert (outer, holes) == (1, 0) == region_parts(region)
    assert region.area == pytest.approx(area, abs=bound + 2 * TOL * region.length)


@settings(max_examples=8, deadline=None)
@given(simple_polygons((3, 6)), st.sampled_from(["1", "5/2"]), st.booleans())
def test_dropping_pairs_that_never_bound_keeps_the_region(points, radius, disk_first):
    """Random simple polygons (either orientation) ⊕ a circle, filled, the circle first
    or second (J in u or in v alone): the region with the pairs proven never to bound
    dropped is the region computed with every pair."""
    polygon, circle = PiecewiseCurve.polygon(points), f"{radius}*cos(t), {radius}*sin(t)"
    first, second = (circle, polygon) if disk_first else (polygon, circle)
    region = minkowski_sum(first, second, filled=True).region(TOL)
    with _pairs_with_inward_normals_kept():
        reference = minkowski_sum(first, second, filled=True).region(TOL)
    assert region_parts(region) == region_parts(reference)
    assert region.symmetric_difference(reference).area <= 1e-9 * reference.area
