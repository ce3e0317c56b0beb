"""Straight copies on one line: the sums of polygons with parallel edges.

For two parallel straight pieces (a rectangle ⊕ a rectangle: every edge of one is
parallel to two of the other) J vanishes on their whole pair of ranges. Their sum is a
segment swept by a one-parameter family of pairs, which has no preimage off its line: it
changes no degree on either side and is not a piece of Γ; only a point on it has no finite
degree (:func:`parallel_sum`). Its ends are carried by the end copies
through it — a corner of one shape plus the straight piece of the other, a segment on the
same line — and those overlap each other and the copies of other corners that happen to
be collinear (the teeth of a comb), which the sweep cannot take (two arcs on one set of
points). :func:`straight_copies` replaces the straight copies of every line that carries
several (or a parallel sum) by disjoint ones, each a piece of one copy over a sub-range,
with the sum of the degree changes of all the copies over it. Where that sum is zero, and
for a lone straight copy outside its corner's fan (its change is constant along it), there
is no arc at all: a phantom changes no degree, and a face sample that lands on it is
replaced (:class:`~minkowski_exact.degree.Degrees`).

The degree change of one straight copy P + β(v) (P an end of a piece of the other curve,
β straight with tangent m) crossing its line along the normal N is the end-copy rule of
:meth:`minkowski_exact.degree.Degrees._end_copy_crossing`, exactly: for each side of P (the
piece that ends there, and at a corner the one that starts there), lower·sign(m × N)·
sign(m × t) with t the side's tangent at P and lower = +1 if P is the start of its range,
-1 its end. A side parallel to m adds nothing when it is straight: its pairs with β are a
parallel pair, mapped onto the line. A curved side tangent to the line there adds half a
fold along the line (J = 0 on the end of its range): ±1 to the side it bends to
(:func:`side_near_end`); such a point may be a smooth joint, whose copy is then made for
the straight pieces parallel to it only (:attr:`Pieces.tangent_joints`).

No library does this (CGAL's ``minkowski_sum_2`` merges parallel edges of the convolution
cycle by slope, for polygons only); the data here are exact rationals throughout.

>>> from minkowski_exact.curves import PiecewiseCurve
>>> from minkowski_exact.convolution import MinkowskiSum
>>> from minkowski_exact.envelope.pieces import Pieces
>>> square = PiecewiseCurve.parse("t, t/3; t in [0, 1] | 1 - t/3, 1/3 + t; t in [0, 1] | "
...                               "2/3 - t, 4/3 - t/3; t in [0, 1] | -1/3 + t/3, 1 - t; "
...                               "t in [0, 1]")
>>> pieces = Pieces(square, square, MinkowskiSum())
>>> len(pieces.parallel_pairs), len(pieces.parallel_sums)  # each side with two sides
(8, 8)
>>> # the four sides of the sum, each in two halves (±2 upwards); on the two middle
>>> # lines the copies cancel: no arc
>>> sorted(pieces.straight_crossing(*p) for p in pieces.end_copies)
[-2, -2, -2, -2, 2, 2, 2, 2]
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass
from math import gcd, lcm

from flint import fmpq

from ..convolution import Chart
from ..curves import Curve, arc_ends, rational_key
from ..errors import TURN_HINT, NonGenericError, UnsupportedError

__all__ = ["Line", "Segment", "StraightCopies", "copy_ends", "cross", "is_straight",
           "parallel", "parallel_sum", "side_near_end", "straight_copies", "trimmed_copy"]

#: A piece of the augmented envelope: the chart of the first curve and of the second.
ChartPair = tuple[Chart, Chart]


@dataclass(frozen=True)
class Line:
    """A line of the plane, N·z = ``offset`` with N = (-d_y, d_x) for its primitive
    integer ``direction`` d (first non-zero coordinate positive); s = d·z is the
    coordinate along it.

    >>> line = Line.through((fmpq(1), fmpq(2)), (fmpq(-2), fmpq(-4)))
    >>> line, line.coordinate((fmpq(1), fmpq(1)))
    (Line(direction=(1, 2), offset=0), 3)
    """

    direction: tuple[int, int]
    offset: fmpq

    def __hash__(self) -> int:
        # by rational_key: the copies are grouped by their line in a dictionary
        return hash((self.direction, rational_key(self.offset)))

    @classmethod
    def through(cls, point: tuple[fmpq, fmpq], tangent: tuple[fmpq, fmpq]) -> Line:
        """The line through ``point`` along ``tangent`` (a non-zero rational vector)."""
        scale = lcm(int(tangent[0].q), int(tangent[1].q))
        dx, dy = (int(c * scale) for c in tangent)
        g = gcd(dx, dy)
        dx, dy = dx // g, dy // g
        if dx < 0 or (dx == 0 and dy < 0):
            dx, dy = -dx, -dy
        return cls((dx, dy), -dy * point[0] + dx * point[1])

    def coordinate(self, point: tuple[fmpq, fmpq]) -> fmpq:
        """s = d·z, exactly."""
        return self.direction[0] * point[0] + self.direction[1] * point[1]

    def along(self, vector: tuple[fmpq, fmpq]) -> int:
        """+1 if a vector parallel to the line points along its direction, -1 against."""
        return 1 if self.coordinate(vector) > 0 else -1


@dataclass(frozen=True)
class Segment:
    """The points of ``line`` with ``lo`` <= s <= ``hi``."""

    line: Line
    lo: fmpq
    hi: fmpq

    def contains(self, point: tuple[fmpq, fmpq]) -> bool:
        """Exact membership of a rational point."""
        (dx, dy), (x, y) = self.line.direction, point
        return -dy * x + dx * y == self.line.offset and self.lo <= self.line.coordinate(
            point) <= self.hi


@dataclass(frozen=True)
class _Copy:
    """One straight end copy: its piece, its segment, its degree change along N, and
    whether a curved side of the copied point is tangent to it (half a fold)."""

    piece: ChartPair
    segment: Segment
    change: int
    half_fold: bool


@dataclass
class StraightCopies:
    """The end copies after the straight copies of each shared line are merged.

    ``pieces`` are the end copies (the untouched ones, then the merged ones); ``merged``
    gives, by the charts' identities, the line and the exact degree change crossing
    upwards (along N: the lines are not vertical) of each merged copy; ``half_folds``
    the segments of the copies
    that a curved side is tangent to, kept or not (where such copies cancel there is no
    arc, but a point there is a multiple solution of that side's pair).
    """

    pieces: list[ChartPair]
    merged: dict[tuple[int, int], tuple[Line, int]]
    half_folds: list[Segment]


def is_straight(curve: Curve) -> bool:
    """Whether a curve piece is a straight segment (:meth:`Curve.has_linear_component`)."""
    return curve.has_linear_component()


def parallel(a: Curve, b: Curve) -> bool:
    """Whether two pieces are straight and parallel (J vanishes on their whole pair)."""
    if not (is_straight(a) and is_straight(b)):
        return False
    (ax, ay), (bx, by) = a.tangent_at(arc_ends(a)[0]), b.tangent_at(arc_ends(b)[0])
    return ax * by - ay * bx == 0


def straight_copies(end_copies: Sequence[ChartPair],
                    sums: Sequence[Segment]) -> StraightCopies:
    """Merge the straight copies of each line that carries several of them or a parallel
    sum (``sums``: :func:`parallel_sum` of each parallel pair) into disjoint ones (see
    the module docstring); other copies are kept as they are. Raises
    :class:`UnsupportedError` where a parallel sum is not covered by copies (its end is a
    smooth joint) or a curved piece is tangent to a straight copy at its end."""
    by_line: dict[Line, list[_Copy]] = {}
    kept: list[ChartPair] = []
    half_folds: list[Segment] = []
    for piece in end_copies:
        copy = _straight_copy(piece)
        if copy is None:
            kept.append(piece)
        else:
            by_line.setdefault(copy.segment.line, []).append(copy)
            if copy.half_fold:
                half_folds.append(copy.segment)
    sums_on: dict[Line, list[Segment]] = {}
    for segment in sums:
        sums_on.setdefault(segment.line, []).append(segment)
    merged: dict[tuple[int, int], tuple[Line, int]] = {}
    out: list[ChartPair] = []
    # in the order first met (not a set's: its order would follow the lines' hashes)
    for line in [*by_line, *(line for line in sums_on if line not in by_line)]:
        copies = by_line.get(line, [])
        if len(copies) == 1 and line not in sums_on:
            if copies[0].change != 0:  # a straight phantom (outside its fan) is dropped
                kept.append(copies[0].piece)
            continue
        if line.direction[0] == 0:
            raise NonGenericError("straight copies of the envelope are vertical", hint=TURN_HINT)
        for piece, change in _merge_line(line, copies, sums_on.get(line, [])):
            # N = (-d_y, d_x) points upwards (d_x > 0): crossing along N is crossing up.
            merged[(id(piece[0]), id(piece[1]))] = (line, change)
            out.append(piece)
    return StraightCopies(kept + out, merged, half_folds)


@dataclass
class _Run:
    """Consecutive elementary intervals lo <= s <= hi of a line on one copy, with one sum
    of changes."""

    copy: _Copy
    lo: fmpq
    hi: fmpq
    change: int


def _merge_line(line: Line, copies: list[_Copy],
                sums: list[Segment]) -> list[tuple[ChartPair, int]]:
    """Disjoint pieces covering the copies of one line, each with the sum of the changes
    along N of the copies over it: one elementary interval between consecutive ends after
    another, a run kept on one copy while it covers and the sum stays (a new run on the
    copy that reaches farthest)."""
    ends = sorted([e for c in copies for e in (c.segment.lo, c.segment.hi)]
                  + [e for s in sums for e in (s.lo, s.hi)])
    ends = [e for k, e in enumerate(ends) if k == 0 or e != ends[k - 1]]  # (no fmpq hash)
    runs: list[_Run] = []
    for lo, hi in itertools.pairwise(ends):
        over = [c for c in copies if c.segment.lo <= lo and hi <= c.segment.hi]
        if not over:
            if any(s.lo <= lo and hi <= s.hi for s in sums):
                raise UnsupportedError(
                    "two parallel straight pieces meet a smooth joint where their sum ends "
                    "(e.g. a rounded corner next to an edge parallel to the other shape's): "
                    "not supported yet")
            continue
        change = sum(c.change for c in over)
        last = (runs[-1] if runs and runs[-1].hi == lo
                and any(c is runs[-1].copy for c in over) else None)
        if last is not None and last.change == change:
            last.hi = hi
        else:
            # a new carrier reaches farthest: fewest switches (each a vertex of the sweep)
            carrier = max(over, key=lambda c: c.segment.hi) if last is None else last.copy
            runs.append(_Run(carrier, lo, hi, change))
    return [(_restricted(run.copy, line, run.lo, run.hi), run.change) for run in runs
            if run.change != 0]  # where the copies cancel there is no arc


def _restricted(copy: _Copy, line: Line, lo: fmpq, hi: fmpq) -> ChartPair:
    """The copy's piece over the part lo <= s <= hi of its segment (a new chart of the
    moving piece; the copy itself when that is all of it)."""
    if (lo, hi) == (copy.segment.lo, copy.segment.hi):
        return copy.piece
    return _over(copy.piece, line, lo, hi)


def trimmed_copy(piece: ChartPair, start: fmpq, end: fmpq) -> ChartPair:
    """An end copy whose moving piece is straight over the part P + t·(Q − P),
    ``start`` <= t <= ``end``, of its segment from P to Q (:func:`copy_ends`): a new
    chart of the moving piece.

    >>> from minkowski_exact.curves import PiecewiseCurve
    >>> from minkowski_exact.convolution import charts, end_charts
    >>> edge = PiecewiseCurve.polygon([(0, 0), (4, 0), (0, 4)])
    >>> corner, moving = end_charts(edge)[0], charts(edge.pieces[0])[0]
    >>> copy_ends((corner, moving))  # the corner (4, 0) plus the first edge
    ((4, 0), (8, 0))
    >>> copy_ends(trimmed_copy((corner, moving), fmpq(1, 4), fmpq(1, 2)))
    ((5, 0), (6, 0))
    """
    ends = copy_ends(piece)
    assert ends is not None, "an end copy with a straight moving piece"
    p, q = ends
    line = Line.through(p, (q[0] - p[0], q[1] - p[1]))
    s0, s1 = line.coordinate(p), line.coordinate(q)
    return _over(piece, line, s0 + (s1 - s0) * start, s0 + (s1 - s0) * end)


def _over(piece: ChartPair, line: Line, lo: fmpq, hi: fmpq) -> ChartPair:
    """An end copy on ``line`` over its points lo <= s <= hi (a new chart of the moving
    piece)."""
    ca, cb = piece
    fixed, moving = (ca, cb) if ca.end else (cb, ca)
    point = fixed.curve.point(fixed.rational_ends()[0])
    params = sorted(_parameter_at(moving.curve, point, line, s) for s in (lo, hi))
    chart = Chart(moving.curve, params[0], params[1])
    return (ca, chart) if ca.end else (chart, cb)


def _parameter_at(curve: Curve, shift: tuple[fmpq, fmpq], line: Line, s: fmpq) -> fmpq:
    """The parameter of the straight ``curve`` whose point plus ``shift`` has coordinate
    s on ``line`` (a rational root: the piece is a line of degree 1, as polygons' are)."""
    (dx, dy) = line.direction
    equation = (dx * (curve.X + shift[0] * curve.W) + dy * (curve.Y + shift[1] * curve.W)
                - s * curve.W)
    if equation.degree() != 1:
        raise UnsupportedError(
            "a straight piece with a parameterization of degree above 1 has parallel "
            "copies that overlap: give it as a line of degree 1")
    return -equation[0] / equation[1]


def copy_ends(piece: ChartPair) -> tuple[tuple[fmpq, fmpq], tuple[fmpq, fmpq]] | None:
    """The ends of an end copy whose moving piece is straight (the corner plus the
    piece's ends over its chart's range, exactly), None for other pieces."""
    ca, cb = piece
    fixed, moving = (ca, cb) if ca.end else (cb, ca)
    if not fixed.end or moving.end or moving.at_infinity or not is_straight(moving.curve):
        return None
    lo, hi = moving.rational_ends()  # a straight piece is an arc
    point = fixed.curve.point(fixed.rational_ends()[0])
    return _plus(point, moving.curve.point(lo)), _plus(point, moving.curve.point(hi))


def _straight_copy(piece: ChartPair) -> _Copy | None:
    """The copy as a segment with its change along N, if its moving piece is straight."""
    ends = copy_ends(piece)
    if ends is None:
        return None
    ca, cb = piece
    fixed, moving = (ca, cb) if ca.end else (cb, ca)
    tangent = moving.curve.tangent_at(moving.rational_ends()[0])
    line = Line.through(ends[0], tangent)
    s0, s1 = sorted(line.coordinate(e) for e in ends)
    sides = _sides(fixed)
    change = sum(side_near_end(curve, t, lower, tangent) for curve, t, lower in sides)
    half_fold = any(not is_straight(curve) and cross(tangent, curve.tangent_at(t)) == 0
                    for curve, t, _ in sides)
    return _Copy(piece, Segment(line, s0, s1), line.along(tangent) * change, half_fold)


def _sides(fixed: Chart) -> list[tuple[Curve, fmpq, int]]:
    """The sides of the point an end chart copies, each (piece, its parameter there,
    lower: +1 if that is its start, -1 its end): its own piece, and at a joint the next
    one; the copy's change is Σ of the sides they lie on near the point
    (:func:`side_near_end`: lower·sign(m × t), or the bend of a side tangent to m)."""
    pinned = fixed.rational_ends()[0]  # an end chart pins its parameter
    sides = [(fixed.curve, pinned, 1 if pinned == arc_ends(fixed.curve)[0] else -1)]
    if fixed.joint is not None:
        sides.append((*fixed.joint, 1))
    return sides


def cross(a: tuple[fmpq, fmpq], b: tuple[fmpq, fmpq]) -> fmpq:
    """a × b, exactly (zero: parallel)."""
    return a[0] * b[1] - a[1] * b[0]


def side_near_end(curve: Curve, t: fmpq, lower: int, direction: tuple[fmpq, fmpq]) -> int:
    """The side of the line along ``direction`` through α(t) that a piece lies on near
    its range end t (``lower`` +1 if t is its start, -1 its end): sign(m × (α(u) − α(t)))
    for u in the range near t, exactly. It is lower·sign(m × α'(t)) where the tangent
    crosses m; where the piece leaves tangent to m it is sign(m × α''(t)), as
    α(u) − α(t) = α'(t)(u − t) + α''(t)(u − t)²/2 + … with the square positive at either
    end (the piece bends to that side: its pairs with a straight piece along m are half a
    fold on the copy, one preimage); 0 for a straight piece along m (a parallel pair,
    mapped onto the line).

    >>> parabola = Curve.parse("t, t^2; t in [0, 1]")
    >>> side_near_end(parabola, fmpq(0), 1, (fmpq(1), fmpq(0)))  # tangent, bends up
    1
    >>> side_near_end(parabola, fmpq(1), -1, (fmpq(1), fmpq(0)))  # arrives from below
    -1
    """
    turn = cross(direction, curve.tangent_at(t))
    if turn != 0:
        return lower * (1 if turn > 0 else -1)
    if is_straight(curve):
        return 0
    ddx, ddy, w3 = curve.second_derivative()  # α'' = (ddX, ddY)/W³
    bend = cross(direction, (fmpq(ddx(t)), fmpq(ddy(t)))) * fmpq(w3(t))
    if bend == 0:
        raise UnsupportedError(
            "a curved piece ends tangent to a straight piece of the other shape with no "
            "curvature there (a flat point): not supported")
    return 1 if bend > 0 else -1


def parallel_sum(a: Curve, b: Curve) -> Segment:
    """The sum of two parallel straight pieces: a segment on their common line."""
    points = [_plus(p, q) for p in a.end_points() for q in b.end_points()]
    line = Line.through(points[0], a.tangent_at(arc_ends(a)[0]))
    coords = [line.coordinate(p) for p in points]
    return Segment(line, min(coords), max(coords))


def _plus(p: tuple[fmpq, fmpq], q: tuple[fmpq, fmpq]) -> tuple[fmpq, fmpq]:
    return p[0] + q[0], p[1] + q[1]

