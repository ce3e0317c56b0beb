"""The regions that closed contours bound, exactly: winding numbers, and on which side of
each contour piece a shape's region lies (issue 29).

A point is in a region when the winding number of its contours around it is not zero (the
``"nonzero"`` rule of fonts and SVG) or odd (``"evenodd"``). The winding number is the
signed count of the crossings of a ray with the pieces: the crossings are the real roots of
an exact polynomial (FLINT's isolation), their sides and directions exact signs at those
roots; a ray through a joint or tangent to a piece is replaced by another one. Written here
because shapely/GEOS decide point-in-polygon on floats of a sampled outline.

The *side* of a piece tells a sum of filled shapes which of its pairs can bound the sum
(the reduced convolution of Behar and Lien): +1 when the region lies on the left of the
piece as it runs, −1 on its right. It is certified here for a shape of closed contours
whose pieces meet only at their own joints: polygonal ones (straight pieces of degree 1)
by an exact rational test of every pair of edges whose boxes meet, and ones of
polynomial pieces of degree at most 2 (lines and quadratic Béziers: TrueType outlines)
whose tangents vanish nowhere by the certified solutions of α_i(s) = α_j(t) for every pair
whose exact boxes meet, the joints known; and for a single closed conic (an ellipse: its
orientation). Then the winding number is constant on either side of each contour, and
one ray from the middle of a piece tells both values. Other shapes get no sides (every
pair of them is kept): cubic pieces, rational ones, crossing or touching contours.

>>> from minkowski_exact.curves import Shape
>>> ring = Shape.parse("polygon(0 0, 4 0, 4 4, 0 4) & polygon(1 1, 1 3, 3 3, 3 1)")
>>> sides = region_sides(ring, "nonzero")
>>> [sides.of(c.pieces[0]) for c in ring.contours]  # the hole runs clockwise
[1, 1]
>>> sides = region_sides(ring, "evenodd")
>>> [sides.of(c.pieces[0]) for c in ring.contours]
[1, 1]
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from flint import fmpq, fmpq_poly, fmpz_mpoly

from .algebra.polys import mpoly_ring, to_fmpz_poly
from .algebra.real_algebraic import RealAlgebraic, real_roots_with_multiplicity
from .algebra.systems import solve_2d
from .curves import Curve, Operand, PiecewiseCurve, arc_ends, contours, curve_pieces, to_fmpq
from .errors import InternalConsistencyError, NonGenericError, PrecisionCapError

__all__ = ["FILL_RULES", "PolygonEdges", "RegionSides", "is_inside", "is_segment",
           "open_segment_meets", "region_sides", "segments_meet", "winding_beside",
           "winding_number"]

#: How the contours of a shape bound its region.
FILL_RULES = ("nonzero", "evenodd")

#: Rational ray directions, tried in turn until one misses every joint and tangency.
_RAYS = ((1, 0), (0, 1), (-1, 0), (0, -1), (3, 4), (-4, 3), (5, -12), (-12, -5), (8, 15))

Point = tuple[fmpq, fmpq]


class _SpecialRay(Exception):
    """The ray passes through a joint or an arc's end, or is tangent to a piece."""


def is_inside(winding: int, rule: str) -> bool:
    """Whether a winding number is inside the region under a fill rule.

    >>> is_inside(2, "nonzero"), is_inside(2, "evenodd")
    (True, False)
    """
    return winding != 0 if rule == "nonzero" else winding % 2 == 1


def winding_number(operand: Operand, point: Sequence[object]) -> int:
    """How many times the contours of ``operand`` wind around a rational point that is
    on none of them (counter-clockwise positive), exactly.

    >>> square = PiecewiseCurve.parse("t, 0; t in [0, 1] | 1, t; t in [0, 1] | "
    ...                               "1 - t, 1; t in [0, 1] | 0, 1 - t; t in [0, 1]")
    >>> winding_number(square, ("1/2", "1/2")), winding_number(square, (2, 0))
    (1, 0)
    """
    px, py = (to_fmpq(c) for c in point)
    pieces = curve_pieces(operand)
    for direction in _RAYS:
        try:
            return _ray_winding(pieces, (px, py), direction)
        except _SpecialRay:
            continue
    raise NonGenericError(f"every test ray from ({px}, {py}) meets a joint of the contours "
                          "or touches one of them")


def _ray_winding(pieces: Sequence[Curve], point: Point, direction: tuple,
                 on: Mapping[int, fmpq] | None = None) -> int:
    """The winding number just beyond ``point`` along the ray (``on``: the parameters of
    the pieces the point is on, by the pieces' identity, whose own crossings there are
    not counted)."""
    on = on or {}
    return sum(_crossings(piece, point, direction, on.get(id(piece))) for piece in pieces)


def winding_beside(pieces: Sequence[Curve], point: Point, normal: tuple[fmpq, fmpq],
                   on: Mapping[int, fmpq]) -> int | None:
    """The winding number of ``pieces`` just beside a point that lies on some of them
    (``on``: their parameters there, by identity), on the side ``normal`` points to: a
    ray from the point that way, tilted a little when it meets a joint or touches a
    piece, the crossings at its start left out. None when every tilt is special.

    >>> square = PiecewiseCurve.polygon([(0, 0), (1, 0), (1, 1), (0, 1)])
    >>> bottom = square.pieces[0]
    >>> on = {id(bottom): fmpq(1, 2)}
    >>> [winding_beside(square.pieces, (fmpq(1, 2), fmpq(0)), n, on) for n in ((0, 1), (0, -1))]
    [1, 0]
    """
    (nx, ny), tangent = normal, (normal[1], -normal[0])
    for tilt in (0, 1, -1, 2, -2):
        direction = (nx + tangent[0] * fmpq(tilt, 8), ny + tangent[1] * fmpq(tilt, 8))
        try:
            return _ray_winding(pieces, point, direction, on)
        except _SpecialRay:
            continue
    return None


def _crossings(piece: Curve, point: Point, direction: tuple, skip: fmpq | None = None) -> int:
    """The signed crossings of the ray from ``point`` along ``direction`` with a piece:
    +1 where the piece crosses it counter-clockwise about the point, -1 clockwise (the
    piece's parameter ``skip``, the ray's own start on it, left out)."""
    (px, py), (dx, dy) = point, direction
    if piece.is_affine and is_segment(piece):
        return _segment_crossing(piece, point, direction, skip)
    rx, ry = piece.X - piece.W * px, piece.Y - piece.W * py  # W·(α − p)
    across = ry * dx - rx * dy  # W·(d × (α − p)): zero on the ray's line
    along = rx * dx + ry * dy  # W·(d · (α − p)): positive on the ray itself
    if across.is_zero():
        raise _SpecialRay  # a straight piece on the ray's line
    at_infinity = piece.point_at_infinity()
    if at_infinity is not None and (at_infinity[1] - py) * dx == (at_infinity[0] - px) * dy:
        raise _SpecialRay
    assert piece.domain is not None  # set by Curve.__post_init__
    lo, hi = piece.domain.bounds or (None, None)
    if lo is not None and hi is not None and (across(lo) == 0 or across(hi) == 0):
        raise _SpecialRay  # through an end of the piece: a joint of the contour
    if across.degree() == 1:  # a segment: one rational root, simple (most shapes' pieces)
        return _linear_crossing(piece, across, along, lo, hi, skip)
    slope = across.derivative()
    total = 0
    for root, multiplicity in real_roots_with_multiplicity(across, lo, hi):
        if skip is not None and root == skip:
            continue  # the ray's start (it crosses the piece there: the ray is not tangent)
        if multiplicity > 1:
            raise _SpecialRay  # tangent to the piece
        weight = root.sign_at(piece.W)  # W has no root on the curve's domain
        side = root.sign_at(along) * weight
        if side == 0:
            raise InternalConsistencyError("the point of a region test lies on a contour")
        if side > 0:
            total += root.sign_at(slope) * weight  # the sign of d × α' there
    return total


def _segment_crossing(piece: Curve, point: Point, direction: tuple,
                      skip: fmpq | None) -> int:
    """:func:`_crossings` for a segment α(t) = a + (t − lo)/(hi − lo)·(b − a) (W constant):
    the exact orientations c = d × (end − p) of its two ends decide, four products each
    and no polynomial (a polygon's winding test runs over every edge)."""
    (px, py), (dx, dy) = point, direction
    lo, hi = arc_ends(piece)
    (ax, ay), (bx, by) = piece.end_points()
    c0, c1 = dx * (ay - py) - dy * (ax - px), dx * (by - py) - dy * (bx - px)
    if c0 == 0 or c1 == 0:
        raise _SpecialRay  # through an end of the piece, or the piece on the ray's line
    if (c0 > 0) == (c1 > 0):
        return 0  # both ends on one side of the ray's line
    s = c0 / (c0 - c1)  # where it crosses the line, 0 < s < 1
    if skip is not None and lo + s * (hi - lo) == skip:
        return 0
    ahead = dx * (ax + s * (bx - ax) - px) + dy * (ay + s * (by - ay) - py)
    if ahead == 0:
        raise InternalConsistencyError("the point of a region test lies on a contour")
    return (1 if c1 > c0 else -1) if ahead > 0 else 0


@dataclass(frozen=True)
class PolygonEdges:
    """Contours of segments (each edge from its start to its end) in integers: the
    edges' coordinates times ``scale``, the least common denominator of them all. Python
    integers are several times faster than rationals here, where a polygon's winding
    test runs over and over (the interior filter's proofs).

    >>> square = PolygonEdges.of([((0, 0), (1, 0)), ((1, 0), (1, 1)), ((1, 1), (0, 1)),
    ...                           ((0, 1), (0, 0))])
    >>> square.winding((fmpq(1, 2), fmpq(1, 3))), square.winding((fmpq(2), fmpq(0)))
    (1, 0)
    """

    scale: int
    edges: tuple[tuple[int, int, int, int], ...]

    @classmethod
    def of(cls, edges: Sequence[tuple[Sequence[object], Sequence[object]]]) -> PolygonEdges:
        """From the edges' rational end points."""
        ends = [(to_fmpq(a[0]), to_fmpq(a[1]), to_fmpq(b[0]), to_fmpq(b[1])) for a, b in edges]
        scale = math.lcm(*(int(c.q) for e in ends for c in e)) if ends else 1
        return cls(scale, tuple(tuple(int(c * scale) for c in e) for e in ends))  # type: ignore[misc]

    def winding(self, point: Point) -> int:
        """:func:`winding_number` of the contours around a rational point on none of them,
        by the same exact rays: for each edge the orientations c = d × (end − p) of its
        ends and the side of the ray's start its crossing is on, all times the common
        denominator of the point and the edges."""
        px, py = point
        d = math.lcm(int(px.q), int(py.q))
        x, y = int(px * d) * self.scale, int(py * d) * self.scale
        edges = [(ax * d - x, ay * d - y, bx * d - x, by * d - y) for ax, ay, bx, by in self.edges]
        for dx, dy in _RAYS:
            total = 0
            for ax, ay, bx, by in edges:
                c0, c1 = dx * ay - dy * ax, dx * by - dy * bx
                if c0 == 0 or c1 == 0:
                    break  # through an end of an edge, or an edge on the ray's line
                if (c0 > 0) == (c1 > 0):
                    continue  # both ends on one side of the ray's line
                # the crossing a + s·(b − a), s = c0/(c0 − c1), ahead of the start when
                # d·(a + s·(b − a)) > 0: times (c0 − c1)
                ahead = (dx * (ax * (c0 - c1) + c0 * (bx - ax))
                         + dy * (ay * (c0 - c1) + c0 * (by - ay)))
                if ahead == 0:
                    raise InternalConsistencyError("the point of a region test lies on a contour")
                if (ahead > 0) == (c0 > c1):
                    total += 1 if c1 > c0 else -1
            else:
                return total
        raise NonGenericError(f"every test ray from ({px}, {py}) meets a vertex of the "
                              "polygon or runs along an edge")


def _linear_crossing(piece: Curve, across: fmpq_poly, along: fmpq_poly, lo: fmpq | None,
                     hi: fmpq | None, skip: fmpq | None) -> int:
    """:func:`_crossings` where ``across`` has degree 1: its root r = −a₀/a₁ is rational
    and simple, and the signs at it are exact rational evaluations (no root isolation)."""
    a0, a1 = across.coeffs()
    root = -a0 / a1
    if (lo is not None and root < lo) or (hi is not None and root > hi) or root == skip:
        return 0
    w = piece.W(root)  # W has no root on the curve's domain
    weight = 1 if w > 0 else -1
    ahead = along(root) * weight
    if ahead == 0 or w == 0:
        raise InternalConsistencyError("the point of a region test lies on a contour")
    return (1 if a1 * weight > 0 else -1) if ahead > 0 else 0


@dataclass(frozen=True)
class RegionSides:
    """The certified side of the region for pieces of a shape (by the pieces' identity):
    +1 on the left, −1 on the right; :meth:`of` is 0 for a piece without one (a piece
    with the region on both sides or on neither, or an uncertified shape)."""

    by_piece: dict[int, int]

    def of(self, piece: Curve) -> int:
        """The side of the region along ``piece`` (0: not known)."""
        return self.by_piece.get(id(piece), 0)


def region_sides(operand: Operand, rule: str) -> RegionSides:
    """The sides of the region of a filled shape under ``rule`` (module docstring): for
    a polygonal shape whose edges meet only at their joints, or a single closed conic;
    no sides for other shapes."""
    pieces = curve_pieces(operand)
    if len(pieces) == 1 and _is_closed_conic(pieces[0]):
        return RegionSides({id(pieces[0]): _orientation(pieces[0])})
    if not all(isinstance(c, PiecewiseCurve) and c.is_closed for c in contours(operand)):
        return RegionSides({})  # an open path bounds no region
    if all(is_segment(p) for p in pieces):
        simple = _edges_meet_at_joints_only(operand)
    else:
        simple = all(_is_plain_arc(p) for p in pieces) and _arcs_meet_at_joints_only(operand)
    if not simple:
        return RegionSides({})
    sides: dict[int, int] = {}
    for contour in contours(operand):
        assert isinstance(contour, PiecewiseCurve)  # a segment is never closed alone
        side = _contour_side(contour, pieces, rule)
        sides.update((id(p), side) for p in contour.pieces if side)
    return RegionSides(sides)


def is_segment(piece: Curve) -> bool:
    """A straight piece of degree 1 on a bounded range: a segment run once."""
    assert piece.domain is not None
    return piece.domain.kind == "arc" and piece.degree == 1


def _is_plain_arc(piece: Curve) -> bool:
    """A polynomial piece of degree at most 2 on a bounded range whose tangent vanishes
    nowhere there (a segment or a parabola's arc: it never meets itself), exactly."""
    assert piece.domain is not None
    if piece.domain.kind != "arc" or piece.W.degree() != 0 or piece.degree > 2:
        return False
    lo, hi = arc_ends(piece)
    common = piece.X.derivative().gcd(piece.Y.derivative())
    return common.degree() < 1 or not real_roots_with_multiplicity(
        to_fmpz_poly(common), lo, hi)


def _arcs_meet_at_joints_only(operand: Operand) -> bool:
    """Whether no two pieces of a shape of plain arcs meet but consecutive ones at their
    joint: for every pair whose exact bounding boxes meet, the certified solutions of
    α_i(s) = α_j(t) on their ranges (:func:`~minkowski_exact.algebra.systems.solve_2d`,
    the joints given as known solutions: a smooth joint is a multiple one) are the joints
    only. A system that cannot be decided counts as meeting."""
    pieces = curve_pieces(operand)
    joints: dict[tuple[int, int], list[dict[str, RealAlgebraic]]] = {}
    for contour in contours(operand):
        assert isinstance(contour, PiecewiseCurve)
        for first, second in contour.joints:
            s_end = RealAlgebraic.from_rational(arc_ends(first)[1])
            t_start = RealAlgebraic.from_rational(arc_ends(second)[0])
            joints.setdefault((id(first), id(second)), []).append({"s": s_end, "t": t_start})
            joints.setdefault((id(second), id(first)), []).append({"s": t_start, "t": s_end})
    boxes = [_box(p) for p in pieces]
    s_var, t_var = _ARC_RING.gens()
    for i, first in enumerate(pieces):
        for j in range(i + 1, len(pieces)):
            (ax0, ax1, ay0, ay1), (bx0, bx1, by0, by1) = boxes[i], boxes[j]
            if ax1 < bx0 or bx1 < ax0 or ay1 < by0 or by1 < ay0:
                continue
            second = pieces[j]
            scale = math.lcm(*(int(q.denom()) for q in (first.X, first.Y, second.X,
                                                         second.Y)))
            f = _lifted(first.X, s_var, scale) - _lifted(second.X, t_var, scale)
            g = _lifted(first.Y, s_var, scale) - _lifted(second.Y, t_var, scale)
            try:
                found = solve_2d(f, g, ("s", "t"), {"s": arc_ends(first), "t": arc_ends(second)},
                                 known=joints.get((id(first), id(second)), []))
            except (NonGenericError, PrecisionCapError):
                return False
            if any(sol.multiplicity != 0 for sol in found):
                return False
    return True


_ARC_RING = mpoly_ring(("s", "t"))


def _lifted(p: fmpq_poly, var: fmpz_mpoly, scale: int) -> fmpz_mpoly:
    """A polynomial coordinate in the variable ``var`` of the pair ring, times ``scale``
    (a multiple of its denominator, the same for every coordinate of a system)."""
    out = _ARC_RING.from_dict({})
    power = _ARC_RING.from_dict({(0, 0): 1})
    for c in p.coeffs():
        out += power * int(c * scale)
        power *= var
    return out


def _box(piece: Curve) -> tuple[fmpq, fmpq, fmpq, fmpq]:
    """The exact bounding box of a plain arc: its ends and the coordinates' extremes
    inside (roots of the linear derivatives)."""
    lo, hi = arc_ends(piece)
    xs: list[fmpq] = []
    ys: list[fmpq] = []
    for values, poly in ((xs, piece.X), (ys, piece.Y)):
        values += [poly(lo), poly(hi)]
        d = poly.derivative()
        if d.degree() == 1:
            t = -d.coeffs()[0] / d.coeffs()[1]
            if lo < t < hi:
                values.append(poly(t))
    return min(xs), max(xs), min(ys), max(ys)


def _is_closed_conic(piece: Curve) -> bool:
    """A closed rational curve of degree 2: an ellipse, which never meets itself."""
    assert piece.domain is not None
    return piece.domain.kind == "closed" and piece.degree == 2


def _orientation(conic: Curve) -> int:
    """+1 for an ellipse run counter-clockwise: the sign of α' × α'' at t = 0 (T = X'W −
    XW' is α' times W² > 0, so T × T' = W⁴ α' × α'')."""
    dx, dy = conic.tangent()
    cross = dx(0) * dy.derivative()(0) - dy(0) * dx.derivative()(0)
    return 1 if cross > 0 else -1


def _edges_meet_at_joints_only(operand: Operand) -> bool:
    """Whether no two edges of a polygonal shape meet but consecutive edges of a contour
    at their joint (exact rationals; only edges whose boxes meet are compared). Then
    every contour is a simple polygon and no two contours meet."""
    edges = [(p.end_points(), k) for k, p in enumerate(curve_pieces(operand))]
    joints = set()
    for contour in contours(operand):
        assert isinstance(contour, PiecewiseCurve)
        for first, second in contour.joints:
            joints.add((id(first), id(second)))
    ids = [id(p) for p in curve_pieces(operand)]
    order = sorted(range(len(edges)), key=lambda k: min(edges[k][0][0][0], edges[k][0][1][0]))
    active: list[int] = []
    for k in order:
        (p, q), _ = edges[k]
        xmin = min(p[0], q[0])
        active = [j for j in active if max(edges[j][0][0][0], edges[j][0][1][0]) >= xmin]
        ylo, yhi = min(p[1], q[1]), max(p[1], q[1])
        for j in active:
            (c, d), _ = edges[j]
            if max(c[1], d[1]) < ylo or min(c[1], d[1]) > yhi:
                continue
            joined = (ids[j], ids[k]) in joints or (ids[k], ids[j]) in joints
            if segments_meet(edges[j][0], (p, q), joined):
                return False
        active.append(k)
    return True


def _cross(o: Point, a: Point, b: Point) -> fmpq:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def segments_meet(s: tuple[Point, Point], t: tuple[Point, Point], joined: bool) -> bool:
    """Whether two closed segments meet (exactly); for ``joined`` ones (consecutive
    edges, one's end the other's start), whether they meet anywhere else."""
    (a, b), (c, d) = s, t
    if joined:
        shared = next((p for p in (a, b) if p in (c, d)), None)
        if shared is None:
            return True  # a joint of two edges of different contours: cannot happen
        if _cross(a, b, c) != 0 or _cross(a, b, d) != 0:
            return False  # not collinear: the joint only
        # collinear and sharing an end: they overlap when they run back over each other
        far_s, far_t = (b if a == shared else a), (d if c == shared else c)
        return ((far_s[0] - shared[0]) * (far_t[0] - shared[0])
                + (far_s[1] - shared[1]) * (far_t[1] - shared[1])) > 0
    d1, d2, d3, d4 = _cross(c, d, a), _cross(c, d, b), _cross(a, b, c), _cross(a, b, d)
    if ((d1 > 0) != (d2 > 0) and d1 != 0 and d2 != 0
            and (d3 > 0) != (d4 > 0) and d3 != 0 and d4 != 0):
        return True
    return any(cr == 0 and _within(p, q, r) for cr, (p, q, r) in
               ((d1, (c, d, a)), (d2, (c, d, b)), (d3, (a, b, c)), (d4, (a, b, d))))


def open_segment_meets(s: tuple[Point, Point], t: tuple[Point, Point]) -> bool:
    """Whether the open segment s (its two ends left out) meets the closed segment t,
    exactly: they cross properly, an end of t lies inside s, or they overlap on their
    common line beyond s's ends.

    >>> square_top = ((fmpq(0), fmpq(4)), (fmpq(4), fmpq(4)))
    >>> up = ((fmpq(2), fmpq(2)), (fmpq(2), fmpq(4)))  # ends on the top edge
    >>> open_segment_meets(up, square_top), segments_meet(up, square_top, False)
    (False, True)
    >>> open_segment_meets(((fmpq(2), fmpq(2)), (fmpq(2), fmpq(5))), square_top)
    True
    """
    (a, b), (c, d) = s, t
    d1, d2, d3, d4 = _cross(c, d, a), _cross(c, d, b), _cross(a, b, c), _cross(a, b, d)
    if ((d1 > 0) != (d2 > 0) and d1 != 0 and d2 != 0
            and (d3 > 0) != (d4 > 0) and d3 != 0 and d4 != 0):
        return True
    if d3 == 0 and d4 == 0:  # on one line: t's extent along s, s being [0, 1]
        dx, dy = b[0] - a[0], b[1] - a[1]
        along = [((r[0] - a[0]) * dx + (r[1] - a[1]) * dy) / (dx * dx + dy * dy)
                 for r in (c, d)]
        return min(along) < 1 and max(along) > 0
    # else the lines meet in one point: inside s only if it is an end of t there
    return any(cr == 0 and r != a and r != b and _within(a, b, r)
               for cr, r in ((d3, c), (d4, d)))


def _within(p: Point, q: Point, r: Point) -> bool:
    """For r on the line pq: whether it lies on the closed segment pq."""
    return (min(p[0], q[0]) <= r[0] <= max(p[0], q[0])
            and min(p[1], q[1]) <= r[1] <= max(p[1], q[1]))


def _contour_side(contour: PiecewiseCurve, pieces: Sequence[Curve], rule: str) -> int:
    """The side of the region along a simple contour that meets no other: the winding
    number just left of the middle of a piece, counted over every piece
    (:func:`winding_beside`); across the piece it is one less (the piece crosses a ray
    from its right clockwise)."""
    for piece in contour.pieces:
        side = _piece_side(piece, pieces, rule)
        if side is not None:
            return side
    return 0


def _piece_side(piece: Curve, pieces: Sequence[Curve], rule: str) -> int | None:
    """+1 when the region of ``pieces`` under ``rule`` lies just left of the middle of a
    piece that meets no other piece there, −1 when it lies right, 0 on both sides or
    neither; None when no ray from there decides."""
    lo, hi = arc_ends(piece)
    middle = (lo + hi) / 2
    ex, ey = piece.tangent_at(middle)
    left = winding_beside(pieces, piece.point(middle), (-ey, ex), {id(piece): middle})
    if left is None:
        return None
    inside_left, inside_right = is_inside(left, rule), is_inside(left - 1, rule)
    return 0 if inside_left == inside_right else (1 if inside_left else -1)
