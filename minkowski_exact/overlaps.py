"""The boundary of a filled polygonal shape whose contours overlap along segments.

The sum of filled shapes (:mod:`minkowski_exact.filled`) is built from the contours of
each shape, and it needs every contour point in the closed region and the region's
boundary on the contours. Edges that run over each other break the first: a hole sharing
an edge with its outer contour, two contours with an edge in common, the same square drawn
twice with opposite orientations — where the overlapping edges cancel, their points have
the region on neither side and are not in it, and the sum came out too large. Overlapping
edges that do not cancel (the same square twice, one way) made Γ two arcs on one set of
points.

:func:`resolved_contours` cuts the segments of every line that carries overlapping ones at
all their ends, keeps each elementary piece that separates the region from its outside —
one winding number beside it (:func:`~minkowski_exact.regions.winding_beside`) and the
covering segments' orientations give both sides, exactly — turned to run with the region
on its left, and chains the kept edges into closed contours (at every vertex as many run
in as out). The winding number of the result is 1 in the region and 0 outside, under
either fill rule. Shapes whose segments do not overlap are returned as they are; curved
pieces are not cut, so a shape with curved pieces and overlapping segments is refused. A
curved contour drawn several times, either way, is counted first (:func:`_without_repeats`).
Written here because shapely's polygon union is in floats.

>>> from minkowski_exact.curves import PiecewiseCurve, Shape
>>> big = PiecewiseCurve.polygon([(0, 0), (2, 0), (0, 2)])
>>> notch = PiecewiseCurve.polygon([(0, 1), (1, 0), (0, 0)])  # a hole along two edges
>>> shape = resolved_contours(Shape((big, notch)), "nonzero")
>>> [[c.pieces[k].point(fmpq(0)) for k in range(len(c.pieces))] for c in shape.contours]
[[(1, 0), (2, 0), (0, 2), (0, 1)]]
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import replace

from flint import fmpq, fmpq_poly

from .curves import Curve, Operand, PiecewiseCurve, Shape, arc_ends, curve_pieces
from .envelope.collinear import Line
from .errors import InputError, NonGenericError, UnsupportedError
from .limits import check_deadline
from .regions import is_inside, is_segment, winding_beside

__all__ = ["resolved_contours"]

Point = tuple[fmpq, fmpq]


def resolved_contours(operand: Operand, rule: str) -> Operand:
    """The operand with the overlapping segments of its contours resolved (module
    docstring): closed contours whose winding number is 1 in the region and 0 outside;
    the operand itself when no two segments overlap."""
    operand = _without_repeats(operand, rule)
    pieces = curve_pieces(operand)
    by_line: dict[Line, list[Curve]] = {}
    for piece in pieces:
        if is_segment(piece):
            start, end = piece.end_points()
            by_line.setdefault(Line.through(start, _minus(end, start)), []).append(piece)
    if not any(_overlap(line, segments) for line, segments in by_line.items()):
        return operand
    if not all(is_segment(p) for p in pieces):
        raise UnsupportedError("contours of a shape with curved pieces overlap along a "
                               "segment: draw the overlapping edges once")
    edges = [edge for line, segments in by_line.items()
             for edge in _boundary_on(line, segments, pieces, rule)]
    if not edges:
        raise InputError("the contours of a filled shape cancel each other: its region is "
                         "empty")
    return Shape(tuple(PiecewiseCurve(tuple(Curve.bezier([p, q]) for p, q in _merged(ring)))
                       for ring in _rings(edges)))


def _without_repeats(operand: Operand, rule: str) -> Operand:
    """The operand with each curved contour drawn several times (the same pieces from any
    of them on, run the same way or backwards: :func:`_copy_sign`) counted as its copies
    add up, exactly. Under the even-odd rule an odd number of copies is one, an even
    number none, whatever their directions; under the nonzero rule the copies' windings
    add up to a net n (+1 per copy one way, -1 the other): n = 0 is no contour, and a
    nonzero n is one copy run the way of its sign when the shape has no other contour,
    or when |n| = 1. Otherwise (|n| ≥ 2 against other contours: a hole drawn twice
    against its outer contour drawn once fills) the region depends on n, which the
    sum's one copy of Γ cannot carry: refused. Repeated polygons are left to the
    segments' resolution (which counts them exactly).

    >>> circle = Curve.circle(1)
    >>> len(_without_repeats(Shape((circle, circle, circle)), "evenodd").contours)
    1
    """
    if not isinstance(operand, Shape):
        return operand
    # per class of copies: (its contours' indices, each one's direction against the first)
    classes: list[tuple[list[int], list[int]]] = []
    for k, contour in enumerate(operand.contours):
        curved = not all(is_segment(p) for p in curve_pieces(contour))
        copy = next(((members, signs, sign) for members, signs in classes if curved
                     and (sign := _copy_sign(operand.contours[members[0]], contour))), None)
        if copy is None:
            classes.append(([k], [1]))
        else:
            copy[0].append(k)
            copy[1].append(copy[2])
    if all(len(members) == 1 for members, _ in classes):
        return operand
    kept = []
    for members, signs in classes:
        net = sum(signs)
        if rule == "evenodd" or net == 0:
            keep = len(members) % 2 == 1 if rule == "evenodd" else False
        elif abs(net) >= 2 and len(classes) > 1:
            how = "the same way" if len(set(signs)) == 1 else "in both directions"
            raise UnsupportedError(
                f"contour {members[0] + 1} of a filled shape is drawn {len(members)} times "
                f"{how}: under the nonzero rule its winding number counts {abs(net)} times "
                "against the other contours; draw it once, or use the evenodd rule")
        else:
            keep = True
        if keep:  # a copy run the way of the net (any one under even-odd)
            kept.append(operand.contours[next(m for m, sign in zip(members, signs, strict=True)
                                              if net == 0 or sign * net > 0)])
    if not kept:
        raise InputError("the contours of a filled shape cancel each other: its region is "
                         "empty")
    return Shape(tuple(kept))


def _copy_sign(first: Curve | PiecewiseCurve, second: Curve | PiecewiseCurve) -> int:
    """+1 when two contours are the same pieces in the same order from some piece on,
    -1 when the second runs them backwards (each piece reversed, :func:`_reversed`), 0
    otherwise (exact equality of the curves and their ranges: a copy parametrized
    otherwise is not recognized)."""
    a, b = curve_pieces(first), curve_pieces(second)
    if len(a) != len(b):
        return 0
    back = [_reversed(p) for p in reversed(b)]
    for candidate, sign in ((list(b), 1), (back, -1)):
        if any(candidate[k:] + candidate[:k] == list(a) for k in range(len(b))):
            return sign
    return 0


def _reversed(piece: Curve) -> Curve:
    """The piece's points run backwards: t ↦ lo + hi − t on an arc [lo, hi], t ↦ −t on a
    closed curve (a trigonometric one's half-angle parameter: θ ↦ 2·offset − θ). Only for
    comparing contours (the parameter's display angle is not the reversed curve's)."""
    assert piece.domain is not None
    lo, hi = piece.domain.bounds or (fmpq(0), fmpq(0))
    back = fmpq_poly([lo + hi, -1])
    return replace(piece, X=piece.X(back), Y=piece.Y(back), W=piece.W(back))


def _minus(p: Point, q: Point) -> Point:
    return p[0] - q[0], p[1] - q[1]


def _span(line: Line, segment: Curve) -> tuple[fmpq, fmpq]:
    """The segment's coordinates along its line, low end first."""
    a, b = (line.coordinate(p) for p in segment.end_points())
    return (a, b) if a < b else (b, a)


def _overlap(line: Line, segments: list[Curve]) -> bool:
    """Whether two segments of one line share more than a point: in the spans sorted by
    their low ends, one starts before an earlier one ends."""
    reach: fmpq | None = None
    for lo, hi in sorted(_span(line, s) for s in segments):
        if reach is not None and lo < reach:
            return True
        reach = hi if reach is None else max(reach, hi)
    return False


#: Where an elementary piece is sampled, in turn, until a ray from there decides.
_FRACTIONS = (fmpq(1, 2), fmpq(1, 3), fmpq(2, 3), fmpq(1, 5), fmpq(4, 5), fmpq(3, 7))


def _boundary_on(line: Line, segments: list[Curve], pieces: Sequence[Curve],
                 rule: str) -> list[tuple[Point, Point]]:
    """The elementary pieces of the segments of one line (cut at all their ends) that
    separate the region from its outside, each as an edge with the region on its left.
    Beside an elementary piece the winding number changes by the covering segments'
    orientations along the line's direction d (one running along d has the inside on its
    left), so one winding number on its left tells both sides."""
    dx, dy = (fmpq(c) for c in line.direction)
    normal = (-dy, dx)
    spans = [(s, _span(line, s)) for s in segments]
    # The region may change sides where another edge meets the line, too.
    crossings = {line.coordinate(point) for segment in segments for other in pieces
                 if (point := _meeting(segment, other)) is not None}
    cuts = sorted({c for _, span in spans for c in span} | crossings)
    out = []
    for lo, hi in itertools.pairwise(cuts):
        check_deadline()  # a winding number per elementary piece: quadratic in the edges
        covering = [s for s, (a, b) in spans if a <= lo and hi <= b]
        if not covering:
            continue
        left = _winding_left(line, lo, hi, covering, pieces, normal)
        right = left - sum(line.along(_minus(*reversed(s.end_points()))) for s in covering)
        inside_left, inside_right = is_inside(left, rule), is_inside(right, rule)
        if inside_left != inside_right:
            a, b = _point(line, lo), _point(line, hi)
            out.append((a, b) if inside_left else (b, a))
    return out


def _winding_left(line: Line, lo: fmpq, hi: fmpq, covering: list[Curve],
                  pieces: Sequence[Curve], normal: Point) -> int:
    """The winding number just left of the elementary piece lo <= s <= hi of a line,
    from a point inside it (no other edge passes there: the pieces are cut wherever one
    meets the line), moved along it when every ray from there is special."""
    for fraction in _FRACTIONS:
        s = lo + (hi - lo) * fraction
        left = winding_beside(pieces, _point(line, s), normal,
                              {id(c): _parameter(line, c, s) for c in covering})
        if left is not None:
            return left
    raise NonGenericError("every test ray from an edge of a shape meets a joint")


def _meeting(segment: Curve, other: Curve) -> Point | None:
    """The point where two segments that are not parallel meet, exactly (None when
    they are parallel or do not meet)."""
    (a, b), (c, d) = segment.end_points(), other.end_points()
    r, q = _minus(b, a), _minus(d, c)
    det = r[0] * q[1] - r[1] * q[0]
    if det == 0:
        return None
    w = _minus(c, a)
    t = (w[0] * q[1] - w[1] * q[0]) / det
    u = (w[0] * r[1] - w[1] * r[0]) / det
    if not (0 <= t <= 1 and 0 <= u <= 1):
        return None
    return a[0] + t * r[0], a[1] + t * r[1]


def _point(line: Line, s: fmpq) -> Point:
    """The point of the line with coordinate s: N·z = offset and d·z = s."""
    (dx, dy), c = line.direction, line.offset
    norm = dx * dx + dy * dy
    return (dx * s - dy * c) / norm, (dy * s + dx * c) / norm


def _parameter(line: Line, segment: Curve, s: fmpq) -> fmpq:
    """The segment's parameter at the point of coordinate s (it is affine in it)."""
    lo, hi = arc_ends(segment)
    a, b = (line.coordinate(p) for p in segment.end_points())
    return lo + (hi - lo) * (s - a) / (b - a)


def _rings(edges: list[tuple[Point, Point]]) -> list[list[tuple[Point, Point]]]:
    """The oriented edges of a region's boundary (at every vertex as many run in as out)
    as closed chains that pass no vertex twice: a walk along unused edges, a loop cut off
    whenever it comes back to a vertex it left."""
    leaving: dict[Point, list[int]] = {}
    for k, (start, _) in enumerate(edges):
        leaving.setdefault(start, []).append(k)
    used = [False] * len(edges)
    rings = []
    for first in range(len(edges)):
        if used[first]:
            continue
        used[first] = True
        path, left_from = [first], {edges[first][0]: 0}
        while path:
            here = edges[path[-1]][1]
            if here in left_from:
                cut = left_from[here]
                rings.append([edges[k] for k in path[cut:]])
                for k in path[cut:]:
                    del left_from[edges[k][0]]
                del path[cut:]
                continue
            following = next((j for j in leaving.get(here, []) if not used[j]), None)
            if following is None:
                raise NonGenericError("the boundary of a shape's region does not close")
            used[following] = True
            left_from[here] = len(path)
            path.append(following)
    return rings


def _merged(ring: list[tuple[Point, Point]]) -> list[tuple[Point, Point]]:
    """A closed chain with each run of consecutive edges along one direction made one
    edge (from corner to corner)."""
    def straight_on(e: tuple[Point, Point], f: tuple[Point, Point]) -> bool:
        (ax, ay), (bx, by) = _minus(e[1], e[0]), _minus(f[1], f[0])
        return ax * by == ay * bx and ax * bx + ay * by > 0

    corners = [k for k in range(len(ring)) if not straight_on(ring[k - 1], ring[k])]
    if not corners:
        return ring
    return [(ring[k][0], ring[corners[(i + 1) % len(corners)] - 1][1])
            for i, k in enumerate(corners)]
