"""Segments of a filled polygon sum that lie inside it, found before the arrangement.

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

The proof is exact: S° − b meets no edge of A (exact orientations:
:func:`~minkowski_exact.regions.open_segment_meets`) and its midpoint is inside A by its
exact winding number under the fill rule. Floats only choose what to prove: shapely's
containment of the translated segments, shortened a little at both ends (vectorized, one
call per point), in the shape's polygons. Written here: no library certifies a segment
inside a polygon in exact rationals.

>>> from minkowski_exact.curves import PiecewiseCurve
>>> square = PiecewiseCurve.polygon([(0, 0), (4, 0), (4, 4), (0, 4)])
>>> dot = PiecewiseCurve.polygon([(0, 0), (1, 0), (0, 1)])
>>> inside = Interior(square, dot, "nonzero")
>>> [inside.holds(s) for s in (((fmpq(1), fmpq(2)), (fmpq(3), fmpq(2))),   # deep inside
...                            ((fmpq(0), fmpq(5)), (fmpq(4), fmpq(5))),   # on the top
...                            ((fmpq(2), fmpq(2)), (fmpq(2), fmpq(5))))]  # ends on it
[True, False, True]
"""

from __future__ import annotations

import functools
from collections.abc import Sequence

from flint import fmpq

from ..algebra.polys import outward_floats
from ..curves import Operand, contours, curve_pieces
from ..errors import NonGenericError
from ..regions import is_inside, open_segment_meets, winding_number

__all__ = ["Interior"]

Point = tuple[fmpq, fmpq]
Segment = tuple[Point, Point]


class _Shape:
    """One filled polygonal shape: its edges exactly, points of its contours, and their
    polygons as shapely floats (their even-odd union: only a guide)."""

    def __init__(self, operand: Operand, rule: str) -> None:
        self.operand, self.rule = operand, rule
        self.edges: list[Segment] = []
        for piece in curve_pieces(operand):
            self.edges.append(piece.end_points())
        #: the points of the contours the other shape is translated by: the vertices,
        #: and the points at a third and two thirds of each edge (more single translates
        #: prove more segments: random 40 ⊕ 20 keeps 54 pieces, not 68)
        self.points = [(p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t)
                       for p, q in self.edges for t in _FRACTIONS]
        #: each edge's box as floats rounded outward (x0, x1, y0, y1): a cheap "cannot
        #: meet" before the exact test
        self.edge_boxes = [(*outward_floats(min(p[0], q[0]), max(p[0], q[0])),
                            *outward_floats(min(p[1], q[1]), max(p[1], q[1])))
                           for p, q in self.edges]
        rings = [[(float(x), float(y)) for piece in curve_pieces(contour)
                  for x, y in piece.end_points()[:1]]
                 for contour in contours(operand)]
        self.floats = _guide(rings)

    def holds(self, segment: Segment) -> bool:
        """Whether a segment but perhaps its ends lies in the interior of the region
        (exactly)."""
        (px, py), (qx, qy) = segment
        xlo, xhi = outward_floats(min(px, qx), max(px, qx))
        ylo, yhi = outward_floats(min(py, qy), max(py, qy))
        for edge, (x0, x1, y0, y1) in zip(self.edges, self.edge_boxes, strict=True):
            if x1 < xlo or x0 > xhi or y1 < ylo or y0 > yhi:
                continue  # the boxes are apart
            if open_segment_meets(segment, edge):
                return False
        try:
            winding = winding_number(self.operand, ((px + qx) / 2, (py + qy) / 2))
        except NonGenericError:
            return False  # every ray from the midpoint is special: not proven
        return is_inside(winding, self.rule)


def _guide(rings: list[list[tuple[float, float]]]) -> object | None:
    """The even-odd union of the rings as a prepared shapely geometry; None without
    shapely (the 'geo' extra) or where it fails: then nothing is tried (the filter only
    saves work)."""
    try:
        import shapely
    except ImportError:
        return None
    try:
        polygons = [shapely.make_valid(shapely.Polygon(ring)) for ring in rings]
        floats = functools.reduce(shapely.symmetric_difference, polygons)
        shapely.prepare(floats)
    except (shapely.errors.GEOSException, ValueError):
        return None
    return floats


class Interior:
    """The test of a segment against the interior of the sum of two filled polygonal
    shapes, by single translates (module docstring)."""

    def __init__(self, a: Operand, b: Operand, rule: str) -> None:
        self.shapes = (_Shape(a, rule), _Shape(b, rule))

    def holds(self, segment: Segment) -> bool:
        """Whether a segment but perhaps its ends lies in the interior of the filled sum,
        proven by one translate (False: not proven)."""
        return self.inside([segment])[0]

    def inside(self, segments: Sequence[Segment]) -> list[bool]:
        """For each segment, whether a translate by a point of one shape lies in the
        interior of the other but perhaps for its ends (proven exactly; the floats pick
        the translates, and at most :data:`_TRIES` are proven per segment, so a shape
        whose floats mislead costs a bounded number of exact tests)."""
        if not segments or any(shape.floats is None for shape in self.shapes):
            return [False] * len(segments)
        import numpy as np  # (shapely's own dependency: there when the guide is)
        import shapely

        coords = np.array([[[float(x), float(y)] for x, y in s] for s in segments])
        # the guide's segments are shortened a little: their ends may touch the boundary
        coords += (coords[:, ::-1] - coords) * _SHORTEN
        low, high = coords.min(axis=1), coords.max(axis=1)
        proven = np.zeros(len(segments), dtype=bool)
        tries = np.zeros(len(segments), dtype=int)
        for shape, other in ((self.shapes[0], self.shapes[1]), (self.shapes[1], self.shapes[0])):
            xmin, ymin, xmax, ymax = shapely.bounds(shape.floats)
            for point in other.points:
                open_ = ~proven & (tries < _TRIES)
                if not open_.any():
                    return proven.tolist()
                shift = np.array([float(point[0]), float(point[1])])
                # only translates within the shape's box can be inside it (a guide too)
                fits = (((low - shift) > (xmin, ymin)).all(axis=1)
                        & ((high - shift) < (xmax, ymax)).all(axis=1))
                todo = np.flatnonzero(open_ & fits)
                if not todo.size:
                    continue
                guesses = shapely.contains_properly(shape.floats,
                                                    shapely.linestrings(coords[todo] - shift))
                for k in todo[guesses]:
                    tries[k] += 1
                    (p, q) = segments[k]
                    proven[k] = shape.holds(((p[0] - point[0], p[1] - point[1]),
                                             (q[0] - point[0], q[1] - point[1])))
        return proven.tolist()


#: Translates proven per segment at most (the floats' guess is almost always right).
_TRIES = 2
#: Where along each edge a shape's points for the translates are.
_FRACTIONS = (fmpq(0), fmpq(1, 3), fmpq(2, 3))
#: How much of its length the float guide cuts off each end of a segment (the exact
#: proof takes the segment as it is).
_SHORTEN = 1e-7
