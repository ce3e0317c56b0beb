"""Segments of a filled polygon sum that lie inside it, or parts of them, found before the
arrangement.

The reduced convolution (:mod:`.fans`, the support pairs) keeps every piece whose normals
agree locally, and most of a random polygon pair's lie deep inside the sum: of random
40 ⊕ 20's 180 pieces, 147 carry no boundary arc, yet every crossing among them is a
critical line of the sweep. Behar and Lien drop such parts of the convolution before the
arrangement; here with a proof. A segment S of Γ whose open part S° (its ends left out)
has S° − b ⊂ int(A) for a point b of B lies in int(A) + b ⊂ int(A ⊕ B) but perhaps for its
ends (likewise S° − a ⊂ int(B) for a point a of A): it holds no boundary point of the
filled sum but perhaps its ends, and the boundary, which has no isolated point (A ⊕ B is
the closure of its interior), is then carried by the other pieces, ends included. So
without S the arrangement has the same boundary and each of its faces is still wholly
inside or outside (decided by the exact test at its sample, as before). The points tried
are the vertices and the points at a third and two thirds of each edge. Letting S's ends
touch the boundary matters where copies end on it: in a comb ⊕ a bar that closes its
gaps, the copies inside the closed gaps end on the sum's top (comb 8 ⊕ 3 × 1: 304 arcs
with closed segments, 67 with open ones).

The same holds for a part of S: a segment that is not inside as a whole may be inside
from its start up to t₀ and from t₁ to its end (each part in one translate), and then
only [t₀, t₁] is kept (:meth:`Interior.kept`, :func:`~.collinear.trimmed_copy`; nothing
when t₁ <= t₀). Where two blades of a knife ⊕ a 12-gon close their valley, the offset
sides of the two blades cross and run on inside the sum down to the valley: trimmed there,
the benchmark's knife has 2,031 arcs, not 5,394 (random 40 ⊕ 20: 117, not 619).

The proof is exact: S° − b meets no edge of A (exact orientations:
:func:`~minkowski_exact.regions.open_segment_meets`) and its midpoint is inside A by its
exact winding number under the fill rule (:class:`~minkowski_exact.regions.PolygonEdges`,
in integers). Floats only choose what to prove: shapely's containment of the translated
segments or parts, shortened a little at both ends (vectorized over all the pairs of a
segment and a point at once), in the shape's polygons eroded a little. Written here: no
library certifies a segment inside a polygon in exact rationals.

>>> from minkowski_exact.curves import PiecewiseCurve
>>> square = PiecewiseCurve.polygon([(0, 0), (4, 0), (4, 4), (0, 4)])
>>> dot = PiecewiseCurve.polygon([(0, 0), (1, 0), (0, 1)])
>>> inside = Interior(square, dot, "nonzero")
>>> [inside.holds(s) for s in (((fmpq(1), fmpq(2)), (fmpq(3), fmpq(2))),   # deep inside
...                            ((fmpq(0), fmpq(5)), (fmpq(4), fmpq(5))),   # on the top
...                            ((fmpq(2), fmpq(2)), (fmpq(2), fmpq(5))))]  # ends on it
[True, False, True]
>>> inside.kept([((fmpq(2), fmpq(2)), (fmpq(2), fmpq(8)))])  # inside up to y = 5
[Kept(start=1/2, end=1)]
"""

from __future__ import annotations

import functools
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, ClassVar

from flint import fmpq

from ..algebra.polys import outward_floats
from ..curves import Operand, contours, curve_pieces
from ..errors import NonGenericError
from ..regions import PolygonEdges, is_inside, open_segment_meets

if TYPE_CHECKING:
    import numpy as np

__all__ = ["Interior", "Kept"]

Point = tuple[fmpq, fmpq]
Segment = tuple[Point, Point]


class _Shape:
    """One filled polygonal shape: its edges exactly, points of its contours, and their
    polygons as shapely floats (their even-odd union: only a guide)."""

    def __init__(self, operand: Operand, rule: str) -> None:
        self.rule = rule
        self.edges: list[Segment] = [piece.end_points() for piece in curve_pieces(operand)]
        #: the same edges in integers, for the exact winding numbers
        self.contours = PolygonEdges.of(self.edges)
        #: the points of the contours the other shape is translated by: the vertices,
        #: and the points at a third and two thirds of each edge (more single translates
        #: prove more segments: random 40 ⊕ 20 keeps 54 pieces, not 68)
        self.points = [(p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t)
                       for p, q in self.edges for t in _FRACTIONS]
        #: the vertices alone: the translates that trim a segment (:meth:`Interior.kept`)
        self.vertices = [p for p, _ in self.edges]
        #: each edge's box as floats rounded outward (x0, x1, y0, y1): a cheap "cannot
        #: meet" before the exact test
        self.edge_boxes = [(*outward_floats(min(p[0], q[0]), max(p[0], q[0])),
                            *outward_floats(min(p[1], q[1]), max(p[1], q[1])))
                           for p, q in self.edges]
        rings = [[(float(x), float(y)) for piece in curve_pieces(contour)
                  for x, y in piece.end_points()[:1]]
                 for contour in contours(operand)]
        self.floats = _guide(rings)

    def _edges_near(self, segment: Segment) -> Iterator[Segment]:
        """The edges whose boxes meet the segment's (the others cannot meet it)."""
        (px, py), (qx, qy) = segment
        xlo, xhi = outward_floats(min(px, qx), max(px, qx))
        ylo, yhi = outward_floats(min(py, qy), max(py, qy))
        for edge, (x0, x1, y0, y1) in zip(self.edges, self.edge_boxes, strict=True):
            if not (x1 < xlo or x0 > xhi or y1 < ylo or y0 > yhi):
                yield edge

    def holds(self, segment: Segment) -> bool:
        """Whether a segment but perhaps its ends lies in the interior of the region
        (exactly)."""
        if any(open_segment_meets(segment, edge) for edge in self._edges_near(segment)):
            return False
        (px, py), (qx, qy) = segment
        try:
            winding = self.contours.winding(((px + qx) / 2, (py + qy) / 2))
        except NonGenericError:
            return False  # every ray from the midpoint is special: not proven
        return is_inside(winding, self.rule)

    def exit(self, segment: Segment) -> fmpq:
        """The least t > 0 at which P + t·(Q − P) meets an edge, exactly; 0 when it runs
        along one from P, 1 when it meets none before Q. For a segment starting inside,
        where it leaves the region: a trim cut there ends on that edge — on a crossing
        the sweep has anyway when the edge's copy is a kept piece (the knife's valleys),
        else a new end and perhaps a new critical line.

        >>> from minkowski_exact.curves import PiecewiseCurve
        >>> square = _Shape(PiecewiseCurve.polygon([(0, 0), (4, 0), (4, 4), (0, 4)]), "nonzero")
        >>> square.exit(((fmpq(1), fmpq(1)), (fmpq(1), fmpq(9))))
        3/8
        """
        (px, py), (qx, qy) = segment
        dx, dy = qx - px, qy - py
        first = fmpq(1)
        for (cx, cy), (ex, ey) in self._edges_near(segment):
            ex, ey, wx, wy = ex - cx, ey - cy, cx - px, cy - py
            den = dx * ey - dy * ex
            if den == 0:
                if wx * dy - wy * dx == 0:  # on the segment's line: where it begins
                    ts = [(wx * dx + wy * dy) / (dx * dx + dy * dy),
                          ((wx + ex) * dx + (wy + ey) * dy) / (dx * dx + dy * dy)]
                    if max(ts) > 0:
                        first = min(first, max(min(ts), fmpq(0)))
                continue
            t, u = (wx * ey - wy * ex) / den, (wx * dy - wy * dx) / den
            if 0 <= u <= 1 and t > 0:
                first = min(first, t)
        return first


def _guide(rings: list[list[tuple[float, float]]]) -> object | None:
    """The even-odd union of the rings, eroded by :data:`_ERODE` of its extent, as a
    prepared shapely geometry; None without shapely (the 'geo' extra) or where it fails:
    then nothing is tried (the filter only saves work). Eroded: a translated copy of an
    edge lies on the boundary, and the floats, rounded, often put it inside (each such
    guess cost an exact proof that failed: 218 of the knife ⊕ 12-gon's trims)."""
    try:
        import shapely
    except ImportError:
        return None
    try:
        polygons = [shapely.make_valid(shapely.Polygon(ring)) for ring in rings]
        floats = functools.reduce(shapely.symmetric_difference, polygons)
        xmin, ymin, xmax, ymax = floats.bounds
        eroded = floats.buffer(-_ERODE * max(xmax - xmin, ymax - ymin), join_style="mitre")
        shapely.prepare(eroded)
    except (shapely.errors.GEOSException, ValueError):
        return None
    return eroded


@dataclass(frozen=True)
class Kept:
    """The part P + t·(Q − P), ``start`` <= t <= ``end``, of a segment from P to Q that
    may carry boundary points of the filled sum (0 <= start < end <= 1): the rest is
    proven inside it but perhaps for its ends.

    >>> Kept.WHOLE.start, Kept.WHOLE.end
    (0, 1)
    """

    start: fmpq
    end: fmpq

    WHOLE: ClassVar[Kept]

    @property
    def is_whole(self) -> bool:
        """Whether nothing of the segment is proven inside."""
        return self.start == 0 and self.end == 1

    def of(self, segment: Segment) -> Segment:
        """The kept part as a segment, exactly."""
        (px, py), (qx, qy) = segment
        return ((px + (qx - px) * self.start, py + (qy - py) * self.start),
                (px + (qx - px) * self.end, py + (qy - py) * self.end))


Kept.WHOLE = Kept(fmpq(0), fmpq(1))


class Interior:
    """The test of a segment against the interior of the sum of two filled polygonal
    shapes, by single translates (module docstring)."""

    def __init__(self, a: Operand, b: Operand, rule: str) -> None:
        self.shapes = (_Shape(a, rule), _Shape(b, rule))

    def holds(self, segment: Segment) -> bool:
        """Whether a segment but perhaps its ends lies in the interior of the filled sum,
        proven by one translate (False: not proven)."""
        return self.inside([segment])[0]

    def _pairs(self) -> tuple[tuple[_Shape, _Shape], tuple[_Shape, _Shape]]:
        """(shape, other): the shape whose interior holds translates by the other's points."""
        return (self.shapes[0], self.shapes[1]), (self.shapes[1], self.shapes[0])

    def inside(self, segments: Sequence[Segment]) -> list[bool]:
        """For each segment, whether a translate by a point of one shape lies in the
        interior of the other but perhaps for its ends (proven exactly; the floats pick
        the translates, and at most :data:`_TRIES` are proven per segment, so a shape
        whose floats mislead costs a bounded number of exact tests)."""
        if not segments or any(shape.floats is None for shape in self.shapes):
            return [False] * len(segments)
        import numpy as np  # (shapely's own dependency: there when the guide is)
        import shapely

        coords = _shortened(_floats(segments))
        low, high = coords.min(axis=1), coords.max(axis=1)
        proven = np.zeros(len(segments), dtype=bool)
        tries = np.zeros(len(segments), dtype=int)
        for shape, other in self._pairs():
            shifts = np.array([[float(x), float(y)] for x, y in other.points])
            box = shapely.bounds(shape.floats)
            for block in _blocks(len(segments), len(shifts)):
                todo = block[~proven[block] & (tries[block] < _TRIES)]
                # the pairs (segment, point) whose translate is within the shape's box
                # (only those can be inside it), a block of segments at once, each
                # segment's in the order of the points
                fits = (((low[todo, None] - shifts) > box[:2]).all(axis=2)
                        & ((high[todo, None] - shifts) < box[2:]).all(axis=2))
                rows, points = np.nonzero(fits)
                guesses = shapely.contains_properly(shape.floats, shapely.linestrings(
                    coords[todo[rows]] - shifts[points, None]))
                for k, j in zip(todo[rows[guesses]].tolist(), points[guesses].tolist(),
                                strict=True):
                    if not proven[k] and tries[k] < _TRIES:
                        tries[k] += 1
                        proven[k] = shape.holds(_shifted(segments[k], other.points[j]))
        return proven.tolist()

    def kept(self, segments: Sequence[Segment]) -> list[Kept | None]:
        """For each segment, the part of it that may carry boundary points (None: none).
        A segment not proven inside as a whole (:meth:`inside`) may be proven so on a
        part at its start, 0 < t < t₀, and one at its end, t₁ < t < 1, each by one
        translate by a vertex; the rest [t₀, t₁] is kept, and nothing when the two parts
        overlap (t₁ <= t₀: the open segment but perhaps t₀ is inside, and a boundary
        point there would be isolated on it). The floats choose the translate of each
        part (the :data:`_TRIES` whose proper containment of a shortened part reaches
        farthest, in multiples of 1/:data:`_STEPS`, by bisection); t₀ and t₁ are exact,
        the farthest of the points where the segment leaves one of them that is proven
        (:meth:`_Shape.exit`), and so are the proofs."""
        whole = self.inside(segments)
        out: list[Kept | None] = [None if w else Kept.WHOLE for w in whole]
        rest = [segments[k] for k, w in enumerate(whole) if not w]
        if not rest or any(shape.floats is None for shape in self.shapes):
            return out
        starts = self._trim(rest)
        ends = self._trim([(q, p) for p, q in rest])
        remaining = iter(zip(starts, ends, strict=True))
        for k, w in enumerate(whole):
            if w:
                continue
            t0, u1 = next(remaining)
            if t0 or u1:
                out[k] = None if 1 - u1 <= t0 else Kept(t0, 1 - u1)
        return out

    def _trim(self, segments: list[Segment]) -> list[fmpq]:
        """For each segment from P to Q, a t₀ with P + t·(Q − P), 0 < t < t₀, proven
        inside the filled sum by one translate by a vertex (where the segment leaves it),
        or 0: the translates tried are those the floats find holding at least
        :data:`_LEAST_TRIM` steps of it, farthest first, at most :data:`_TRIES`, and t₀
        is the farthest exact exit among those proven (the floats' ranking is not the
        exits': taking the first proven left the knife ⊕ 12-gon 346 more arcs)."""
        import numpy as np
        import shapely

        coords = _floats(segments)
        direction = coords[:, 1] - coords[:, 0]
        options: list[list[tuple[int, _Shape, Point]]] = [[] for _ in segments]
        for shape, other in self._pairs():
            shifts = np.array([[float(x), float(y)] for x, y in other.vertices])
            box = shapely.bounds(shape.floats)
            for block in _blocks(len(segments), len(shifts)):
                starts = coords[block, None, 0] - shifts  # (segment, vertex, xy)
                rows, cols = np.nonzero(((starts > box[:2]) & (starts < box[2:])).all(axis=2))
                # first the least part worth a trim (most pairs fail it), then bisection
                # on the steps: the parts [0, t] proper in the floats shrink with t, so
                # each pair has one largest step
                least = _contained(shape, starts[rows, cols], direction[block[rows]],
                                   np.full(len(rows), _LEAST_TRIM))
                rows, cols = rows[least], cols[least]
                lo, hi = np.full(len(rows), _LEAST_TRIM), np.full(len(rows), _STEPS)
                while (open_ := np.flatnonzero(hi > lo)).size:
                    mid = (lo[open_] + hi[open_] + 1) // 2
                    ok = _contained(shape, starts[rows[open_], cols[open_]],
                                    direction[block[rows[open_]]], mid)
                    lo[open_[ok]] = mid[ok]
                    hi[open_[~ok]] = mid[~ok] - 1
                for k, j, steps in zip(block[rows].tolist(), cols.tolist(), lo.tolist(),
                                       strict=True):
                    options[k].append((steps, shape, other.vertices[j]))
        out = []
        for segment, tried in zip(segments, options, strict=True):
            t0 = fmpq(0)
            for _, shape, point in sorted(tried, key=lambda o: -o[0])[:_TRIES]:
                # cut where the translate's boundary is (the floats' step only chose it)
                shifted = _shifted(segment, point)
                exit_ = shape.exit(shifted)
                if exit_ > t0 and shape.holds(Kept(fmpq(0), exit_).of(shifted)):
                    t0 = exit_
            out.append(t0)
        return out


def _contained(shape: _Shape, starts: np.ndarray, directions: np.ndarray,
               steps: np.ndarray) -> np.ndarray:
    """Whether the float parts from ``starts`` along ``directions`` over ``steps`` of
    1/:data:`_STEPS`, shortened, lie in the shape's guide properly (arrays, one row each)."""
    import numpy as np
    import shapely

    parts = np.stack([starts, starts + directions * (steps / _STEPS)[:, None]], axis=1)
    return shapely.contains_properly(shape.floats, shapely.linestrings(_shortened(parts)))


def _blocks(rows: int, per_row: int) -> Iterator[np.ndarray]:
    """The indices 0 … rows − 1 in consecutive blocks of at most :data:`_PAIRS` //
    ``per_row`` (at least one): the guide's arrays of (segment, point) pairs stay that
    small whatever the shapes' sizes (all at once, random 100 ⊕ 50 took 17 MB).

    >>> [b.tolist() for b in _blocks(5, _PAIRS // 2)]
    [[0, 1], [2, 3], [4]]
    """
    import numpy as np

    size = max(1, _PAIRS // max(per_row, 1))
    for start in range(0, rows, size):
        yield np.arange(start, min(start + size, rows))


def _floats(segments: Sequence[Segment]) -> np.ndarray:
    """The segments as a float array of shape (n, 2, 2)."""
    import numpy as np

    return np.array([[[float(x), float(y)] for x, y in s] for s in segments], dtype=float)


def _shortened(coords: np.ndarray) -> np.ndarray:
    """Float segments (an array of shape (n, 2, 2)) shortened a little at both ends: the
    guide's containment is proper, and the ends of the exact segments may touch the
    boundary."""
    return coords + (coords[:, ::-1] - coords) * _SHORTEN


def _shifted(segment: Segment, point: Point) -> Segment:
    """The segment translated by −point, exactly."""
    (p, q) = segment
    return (p[0] - point[0], p[1] - point[1]), (q[0] - point[0], q[1] - point[1])


#: Translates proven per segment (or per part of one) at most (the floats' guess is
#: almost always right).
_TRIES = 2
#: Where along each edge a shape's points for the translates are.
_FRACTIONS = (fmpq(0), fmpq(1, 3), fmpq(2, 3))
#: How much of its length the float guide cuts off each end of a segment (the exact
#: proof takes the segment as it is).
_SHORTEN = 1e-7
#: How far the float guide's shapes are eroded, in parts of their extent.
_ERODE = 1e-12
#: The steps of the float guide's bisection (multiples of 1/_STEPS of a segment): they
#: rank the translates of a trim; its cut is the exact exit.
_STEPS = 16
#: The least part, in steps, worth a trim (a trim's end may be a new critical line).
_LEAST_TRIM = 3
#: (segment, point) pairs the float guide handles at once, at most (about 100 bytes each).
_PAIRS = 50_000
