"""The pieces of the augmented envelope (paper eq. (4)): charts, joints, maps and J.

A *piece* is a pair of charts (one of each curve) whose parameter-plane curve carries a
part of Γ: J(u, v) = 0 for the pairs of the parameter domain, u = a (or v = c) for the
end copies f(a, v) of a bounded range's ends. :class:`Pieces` builds them, holds each
piece's exact convolution map (Nx, Ny, D) and its curve J, and tells when two generating
pairs are the same pair of curve points (a range end shared by two pieces, the two
sides of a joint). It is the one place that reads the curve kinds of the charts
(``Chart.at_infinity``, ``Chart.end``, ``Chart.joint``); the predicates below
(:func:`has_bounded_range`, :func:`range_end`, ...) answer for the other modules.

>>> from minkowski_exact.curves import Curve
>>> from minkowski_exact.convolution import MinkowskiSum
>>> p = Pieces(Curve.parse("t, t**2; t in [-1, 1]"), Curve.circle(fmpq(1, 4)), MinkowskiSum())
>>> len(p.chart_pairs), len(p.pieces)  # arc x (circle, circle at s = oo); + 2 ends x 2
(2, 6)
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Iterator, Sequence
from dataclasses import replace
from functools import cached_property

from flint import arb, fmpq, fmpq_poly, fmpz_mpoly, fmpz_poly

from ..algebra.polys import (
    arb_prec,
    arb_to_fmpq_interval,
    eval_mpoly_arb,
    irreducible_factors,
    mpoly_ring,
    outward_floats,
    to_fmpz_poly,
)
from ..algebra.real_algebraic import RealAlgebraic, real_roots
from ..algebra.systems import coefficients_in
from ..convolution import RING_NAMES, Chart, Convolution, charts, end_charts
from ..curves import (
    Curve,
    Domain,
    Operand,
    PiecewiseCurve,
    Shape,
    arc_ends,
    contours,
    curve_pieces,
)
from ..errors import ComplexityLimitError, NonGenericError, UnsupportedError
from ..options import MAX_CURVE_DEGREE
from ..regions import RegionSides, is_segment, region_sides
from .collinear import (
    Segment,
    StraightCopies,
    copy_ends,
    cross,
    is_straight,
    parallel,
    parallel_sum,
    side_near_end,
    straight_copies,
    trimmed_copy,
)
from .fans import fan_charts
from .interior import Interior, Kept
from .records import Joints, Preimage, same_parameters
from .window import Window, float_x_range, range_box

__all__ = [
    "Agreement",
    "ChartPair",
    "ParameterLine",
    "Pieces",
    "agreement_ball",
    "content_in",
    "end_value",
    "has_bounded_range",
    "in_range",
    "inside_range",
    "is_end_copy",
    "leading_coefficient",
    "outside_range",
    "parameters_at_infinity",
    "range_end",
    "solving_domain",
]

#: A piece: the chart of the first curve and the chart of the second.
ChartPair = tuple[Chart, Chart]
#: A line ``var`` = const of J = 0: (its chart pair, the chart of ``var``, the value).
ParameterLine = tuple[ChartPair, Chart, RealAlgebraic]

#: σ_a σ_b and a polynomial with the sign of α'·β' at a pair (:meth:`Pieces.agreement`)
Agreement = tuple[int, fmpz_mpoly]

_RING = mpoly_ring(RING_NAMES)
_X, _Y, _U, _V = _RING.gens()


class Pieces:
    """The pieces of the augmented envelope of ``convolution`` of two curves.

    The maps and Jacobians are computed once per piece and kept by the identity of its
    charts: the same polynomial objects each time, so that their arb evaluators are cached
    too (hashing a chart hashes its curve's polynomials, about 80 µs: too slow for the
    hundreds of thousands of lookups of a sweep).
    """

    def __init__(self, a: Operand, b: Operand,
                 convolution: Convolution, max_degree: int = MAX_CURVE_DEGREE,
                 support: str | None = None) -> None:
        # An arc that closes up (alpha(a) = alpha(b)) is a closed curve with one joint.
        a, b = (_closed_arc_as_piecewise(c) for c in (a, b))
        # Refusals first: a straight piece on an axis is refused in most frames tried,
        # before the regions' sides and joints are worked out.
        for curve in (*curve_pieces(a), *curve_pieces(b)):
            if curve.degree > max_degree:
                raise ComplexityLimitError(
                    f"a curve of degree {curve.degree} exceeds the limit {max_degree} "
                    "(the eliminations grow like the product of the degrees); pass "
                    "max_degree=... to try anyway"
                )
        convolution.check_curves(a, b)
        #: with ``support`` (the fill rule of a sum of filled shapes): the sides of each
        #: shape's region (:mod:`minkowski_exact.regions`), and only the pairs that can
        #: bound the filled sum are pieces (:meth:`sides_of`)
        self.sides: tuple[RegionSides, RegionSides] | None = None
        self._rule = support or "nonzero"
        if support is not None:
            side_a, side_b = region_sides(a, support), region_sides(b, support)
            if side_a.by_piece and side_b.by_piece:  # pairs will be dropped
                (a, side_a), (b, side_b) = (_conic_halves(c, sides, o) for c, sides, o in
                                            ((a, side_a, b), (b, side_b, a)))
            self.sides = side_a, side_b
        self.a, self.b = a, b
        self.convolution = convolution
        #: whether pairs are dropped: both shapes have sides
        self.reduces = self.sides is not None and all(s.by_piece for s in self.sides)
        #: the closed curve of each chart at infinity (by the chart's identity)
        self._closed_curve_of: dict[int, Curve] = {}
        self.charts_a = self._charts(a)
        self.charts_b = self._charts(b)
        #: equal points of consecutive pieces: ((piece, end), (next piece, start))
        self.joints = Joints(
            ((first, arc_ends(first)[1]), (second, arc_ends(second)[0]))
            for curve in (*contours(a), *contours(b)) if isinstance(curve, PiecewiseCurve)
            for first, second in curve.joints)
        self._maps: dict[tuple[int, int], tuple[fmpz_mpoly, fmpz_mpoly, fmpz_mpoly]] = {}
        self._jacobians: dict[tuple[int, int], fmpz_mpoly] = {}
        self._parameter_lines: dict[str, list[ParameterLine]] = {}
        self._boxes: dict[tuple[int, int], Window | None] = {}
        self._envelope_boxes: dict[tuple[int, int], list[Window] | None] = {}
        self._agreement: dict[tuple[int, int], Agreement | None] = {}
        self._lines_of_j: dict[tuple[int, int], tuple[str, list[RealAlgebraic]] | None] = {}
        self._signs_of_lines: dict[tuple[int, int], list[int] | None] = {}
        #: chart boxes by the chart's identity (the entry keeps its chart alive: hashing
        #: its range would hash fmpqs, which make Fractions)
        self._chart_boxes: dict[int, tuple[Chart, Window]] = {}
        #: image-box indexes of lists of pairs (by identity; each entry keeps its list)
        self._image_indexes: dict[int, tuple[Sequence[ChartPair], _PointGrid]] = {}

    def _charts(self, operand: Operand) -> list[Chart]:
        out = []
        for piece in curve_pieces(operand):
            for chart in charts(piece):
                if chart.at_infinity:
                    self._closed_curve_of[id(chart)] = piece
                out.append(chart)
        return out

    def _copies_of(self, end: Chart, others: list[Chart], end_is_a: bool) -> list[ChartPair]:
        """The end copies of one end chart over the other curve's charts, a corner's cut
        to its turning fan per piece for sums (:mod:`.fans`)."""
        out: list[ChartPair] = []
        by_piece: dict[int, list[Chart]] = {}
        for chart in others:
            piece = self._closed_curve_of.get(id(chart), chart.curve)
            by_piece.setdefault(id(piece), []).append(chart)
        for group in by_piece.values():
            closed = next((self._closed_curve_of[id(c)] for c in group if c.at_infinity), None)
            cut = (fan_charts(end, group, closed, self._support(end, group[0], end_is_a))
                   if self.convolution.translates_copies else None)
            out += [(end, c) if end_is_a else (c, end) for c in (group if cut is None else cut)]
        return out

    def _support(self, end: Chart, moving: Chart, end_is_a: bool) -> tuple[int, int]:
        """For a sum of filled shapes with sides: (side of the corner's region, side of the
        moving piece's), both non-zero, or (0, 0) when a copy is kept as it is."""
        if self.sides is None or end.joint is None:
            return 0, 0
        corner_sides, moving_sides = self.sides if end_is_a else self.sides[::-1]
        corner = {corner_sides.of(end.curve), corner_sides.of(end.joint[0])}
        side = moving_sides.of(self._closed_curve_of.get(id(moving), moving.curve))
        if len(corner) != 1 or 0 in corner or side == 0:
            return 0, 0
        return corner.pop(), side

    def sides_of(self, ca: Chart, cb: Chart) -> tuple[int, int]:
        """The region sides of the two pieces of a pair (0, 0 without sides): a pair of a
        domain piece with α' and β' pointing against each other (after the sides turn
        both pieces to run with their regions on the left) has opposite outward normals
        and lies inside the filled sum, as does a corner's copy at a reflex corner."""
        if self.sides is None:
            return 0, 0
        pieces = (self._closed_curve_of.get(id(c), c.curve) for c in (ca, cb))
        return self.sides[0].of(next(pieces)), self.sides[1].of(next(pieces))

    # -- the pieces ---------------------------------------------------------------------

    @cached_property
    def parallel_pairs(self) -> list[ChartPair]:
        """The pairs of parallel straight pieces of a sum (J vanishes on the whole pair:
        their sum is a segment, no piece of Γ; :mod:`.collinear`). For other convolutions
        none: :meth:`jacobian` refuses such a pair."""
        if not self.convolution.translates_copies:
            return []
        return [(ca, cb) for ca in self.charts_a for cb in self.charts_b
                if parallel(ca.curve, cb.curve)]

    @cached_property
    def chart_pairs(self) -> list[ChartPair]:
        """The pairs of charts that cover the parameter domain (where J = 0 is Γ), but
        the parallel pairs."""
        skip = {(id(ca), id(cb)) for ca, cb in self.parallel_pairs}
        return [(ca, cb) for ca in self.charts_a for cb in self.charts_b
                if (id(ca), id(cb)) not in skip]

    @cached_property
    def _straight(self) -> StraightCopies:
        """The end copies with the straight ones of shared lines merged (sums only)."""
        ends = [p for ea in end_charts(self.a) for p in self._copies_of(ea, self.charts_b, True)]
        ends += [p for eb in end_charts(self.b) for p in self._copies_of(eb, self.charts_a, False)]
        if not self.convolution.translates_copies:
            return StraightCopies(ends, {}, [])
        for joint, moving, of_a in self.tangent_joints:
            ends += [(joint, c) if of_a else (c, joint) for c in moving]
        # With sides the copies dropped before are no help either: every point of one is
        # inside the filled sum, so where the kept copies' changes cancel along a line no
        # boundary of it can run (there the whole Γ's change is theirs, and a boundary
        # point changes the degree from 0).
        return straight_copies(ends, self.parallel_sums)

    @cached_property
    def end_copies(self) -> list[ChartPair]:
        """For a bounded arc, the end charts of its ends paired with the other curve's
        charts (curve u = end or v = end: the end copies); the straight copies of a line
        that carries several are replaced by disjoint ones (:mod:`.collinear`). For a
        sum of filled polygonal shapes, the copies proven inside it are left out and
        those proven inside at an end trimmed (:mod:`.interior`)."""
        copies = self._straight.pieces
        if not self._filled_polygons:
            return copies
        segments = [copy_ends(piece) for piece in copies]
        parts = iter(Interior(self.a, self.b, self._rule).kept(
            [s for s in segments if s is not None]))
        out = []
        for piece, segment in zip(copies, segments, strict=True):
            part = Kept.WHOLE if segment is None else next(parts)
            if part is None:
                continue
            # a merged copy keeps its whole range: its degree change and its line are
            # known by its charts (StraightCopies.merged)
            merged = (id(piece[0]), id(piece[1])) in self._straight.merged
            out.append(piece if part.is_whole or merged
                       else trimmed_copy(piece, part.start, part.end))
        return out

    @cached_property
    def _filled_polygons(self) -> bool:
        """Whether this is a sum of filled polygonal shapes whose pairs are reduced."""
        return (self.reduces and self.convolution.translates_copies
                and all(is_segment(p) for p in (*curve_pieces(self.a), *curve_pieces(self.b))))

    @cached_property
    def parallel_sums(self) -> list[Segment]:
        """The segments swept by the parallel pairs (without the copies' merge: an exact
        count of a filled sum asks for these on the whole Γ, whose copies it never
        merges)."""
        return [parallel_sum(ca.curve, cb.curve) for ca, cb in self.parallel_pairs]

    @property
    def half_folds(self) -> list[Segment]:
        """The straight copies that a curved side ending on them is tangent to, whether
        arcs of Γ or cancelled (:class:`.collinear.StraightCopies`)."""
        return self._straight.half_folds

    def straight_crossing(self, ca: Chart, cb: Chart) -> int | None:
        """The degree change crossing a merged straight copy upwards (the sum over the
        copies it stands for, exact), None for other pieces."""
        merged = self._straight.merged.get((id(ca), id(cb)))
        return None if merged is None else merged[1]

    def collinear(self, p: Preimage, q: Preimage) -> bool:
        """Whether two pairs lie on merged straight copies of one line (two of them meet
        only end to end: at one x they are one point)."""
        merged = self._straight.merged
        first, second = (merged.get((id(r.chart_a), id(r.chart_b))) for r in (p, q))
        return first is not None and second is not None and first[0] == second[0]

    @cached_property
    def envelope_pairs(self) -> list[ChartPair]:
        """The chart pairs whose curve J = 0 is not empty for a reason known at once: a
        non-zero constant J (two straight pieces in different directions) has no point.
        For the n·m pairs of two polygons' edges it is known without computing J
        (:meth:`_constant_jacobian`; not zero: the parallel pairs are not chart pairs).
        When pairs are dropped (:attr:`reduces`), neither are the pairs proven to hold no
        pair that can bound the filled sum (:meth:`_never_bounds`)."""
        return [(ca, cb) for ca, cb in self.chart_pairs
                if not self._constant_jacobian(ca, cb)
                and not self.jacobian(ca, cb).is_constant()
                and not self._never_bounds(ca, cb)]

    def _never_bounds(self, ca: Chart, cb: Chart) -> bool:
        """Whether a domain pair with region sides is proven to hold no pair that can
        bound the filled sum: its J is in one parameter only and every line of J = 0 has
        opposite normals (:meth:`_line_signs`), or it has no line (an empty piece). Half
        of the domain pairs of a polygon ⊕ disk are such (an edge with the half of the
        circle where its normal points inwards): a quarter of that sum's time went to
        solving them and dropping what they gave."""
        signs = self._line_signs(ca, cb)
        return signs is not None and all(sign < 0 for sign in signs)

    def always_bounds(self, ca: Chart, cb: Chart) -> bool:
        """Whether every pair of a domain pair with region sides can bound the filled sum,
        proven once for the pair (:meth:`_line_signs`, every line positive): its pairs
        then need no test of their own, and the solvers nothing to prune."""
        signs = self._line_signs(ca, cb)
        return signs is not None and bool(signs) and all(sign > 0 for sign in signs)

    def bounding_lines(self, ca: Chart, cb: Chart) -> tuple[str, list[RealAlgebraic]] | None:
        """For a pair whose J is in one parameter w only (:meth:`_j_lines`): w and the
        roots r of the lines w = r of J = 0 whose pairs a filled sum keeps — every line
        for pieces whose pairs are all kept (no region sides, end copies), those of
        positive sign otherwise (:meth:`_line_signs`). None for other pairs and when a
        line's sign is 0 (:meth:`_line_signs` says None)."""
        lines = self._j_lines(ca, cb)
        if lines is None or self.agreement(ca, cb) is None:
            return lines
        signs = self._line_signs(ca, cb)
        if signs is None:
            return None
        w, roots = lines
        return w, [r for r, sign in zip(roots, signs, strict=True) if sign > 0]

    def _line_signs(self, ca: Chart, cb: Chart) -> list[int] | None:
        """For a domain pair with region sides whose J is in one parameter w only (one of
        the pieces is straight: J = 0 is the lines w = r of :meth:`_j_lines`), the sign
        of σ_a σ_b α'·β' (:meth:`agreement`) on each line: along one the straight piece's
        tangent keeps its direction and never vanishes (else J would vanish on the whole
        line of the other parameter), so the sign at one point of the line, exact (a
        polynomial in w at the line's root), is the line's. None for other pairs, and
        where that sign is 0 (no piece with region sides has one). Cached by the charts'
        identity."""
        key = (id(ca), id(cb))
        if key not in self._signs_of_lines:
            self._signs_of_lines[key] = self._find_line_signs(ca, cb)
        return self._signs_of_lines[key]

    def _find_line_signs(self, ca: Chart, cb: Chart) -> list[int] | None:
        agreement = self.agreement(ca, cb)
        lines = None if agreement is None else self._j_lines(ca, cb)
        if agreement is None or lines is None:
            return None
        w, roots = lines
        z, other = ("u", ca) if w == "v" else ("v", cb)
        z0 = _inner_point(other)
        if z0 is None:
            return None
        # σ_a σ_b α'·β' at (z0, w): a polynomial in w, whose exact sign at each root
        sign, dot = agreement
        along = sum((fmpq_poly(c) * z0**k for k, c in enumerate(coefficients_in(dot, w, z))),
                    fmpq_poly())
        signs = [sign * r.sign_at(along) for r in roots]
        return None if 0 in signs else signs

    def agreement(self, ca: Chart, cb: Chart) -> Agreement | None:
        """σ_a σ_b and a polynomial with the sign of α'·β' (the convolution's
        :meth:`~minkowski_exact.convolution.Convolution.tangents_dot`): σ_a σ_b α'·β'
        has the sign of their product (:func:`agreement_ball`). None for pieces whose
        pairs are all kept (no region sides, end copies); cached by the charts'
        identity."""
        key = (id(ca), id(cb))
        if key not in self._agreement:
            side_a, side_b = self.sides_of(ca, cb)
            if is_end_copy(ca, cb) or not (side_a and side_b):
                self._agreement[key] = None
            else:
                self._agreement[key] = (side_a * side_b,
                                        self.convolution.tangents_dot(ca, cb))
        return self._agreement[key]

    @cached_property
    def pieces(self) -> list[ChartPair]:
        """The chart pairs of the augmented envelope, paper eq. (4): the domain's pairs
        (curve J = 0; :attr:`envelope_pairs`), then the end copies."""
        return [*self.envelope_pairs, *self.end_copies]

    @cached_property
    def main_pairs(self) -> list[ChartPair]:
        """One chart pair per pair of curve pieces: the main charts (no chart at s = ∞),
        of the :attr:`envelope_pairs`."""
        return [(ca, cb) for ca, cb in self.envelope_pairs
                if not ca.at_infinity and not cb.at_infinity]

    def image_box(self, ca: Chart, cb: Chart) -> Window | None:
        """Rational bounds of f over the piece's charts (a superset of every image point
        of its pairs), None when a curve is unbounded. Only "cannot meet" is decided with
        it (locality): a point outside has no preimage on the piece."""
        key = (id(ca), id(cb))
        if key not in self._boxes:
            self._boxes[key] = self._sum_box(self._chart_box(ca), self._chart_box(cb))
        return self._boxes[key]

    def envelope_boxes(self, ca: Chart, cb: Chart) -> list[Window] | None:
        """Rational boxes whose union holds the piece's part of Γ (J = 0, or the end
        copy), None when unbounded: the image box, or for a J in one parameter only (a
        straight piece with another: J = 0 is lines v = const) one box per line, none
        without a line. A vertical line outside them has no point of the piece's Γ."""
        key = (id(ca), id(cb))
        if key not in self._envelope_boxes:
            lines = None if ca.end or cb.end else self._line_points(ca, cb)
            if lines is None:
                box = self.image_box(ca, cb)
                self._envelope_boxes[key] = None if box is None else [box]
            else:
                lines_in_v, points = lines
                boxes = [self._sum_box(self._chart_box(ca), p) if lines_in_v
                         else self._sum_box(p, self._chart_box(cb)) for p in points]
                self._envelope_boxes[key] = (None if any(b is None for b in boxes)
                                             else [b for b in boxes if b is not None])
        return self._envelope_boxes[key]

    def over_lines(self, pieces: Sequence[ChartPair],
                   xs: Sequence[RealAlgebraic | fmpq]) -> list[ChartPair]:
        """The pieces (of ``pieces``, in their order) whose envelope boxes meet one of the
        vertical lines x = xs: the others cannot have a point there (locality). A grid of
        the boxes' x-ranges, rounded outward to floats, picks a superset; the exact
        rational test then decides, so the answer is the exact one."""
        index = self._x_index
        hits: set[int] = set()
        # rational lines as rationals: the exact box tests are then fmpq comparisons
        xs = [_rational_or_self(x) for x in xs]
        for x in xs:
            hits |= index.candidates(*outward_floats(*(
                arb_to_fmpq_interval(x.to_arb()) if isinstance(x, RealAlgebraic) else (x, x))))
        if pieces is self.pieces:  # the usual case: only the candidates are looked at
            return [self.pieces[k] for k in sorted(hits) if _meets(index.boxes[k], xs)]
        out = []
        for ca, cb in pieces:
            k = index.position.get((id(ca), id(cb)))
            if (k in hits and _meets(index.boxes[k], xs) if k is not None
                    else _meets(self.envelope_boxes(ca, cb), xs)):
                out.append((ca, cb))
        return out

    def holding(self, pairs: Sequence[ChartPair],
                point: tuple[fmpq, fmpq]) -> Iterator[ChartPair]:
        """The pairs (of ``pairs``, in their order: :attr:`chart_pairs` or :attr:`pieces`)
        whose :meth:`image_box` holds a rational point: the only ones that can have a pair
        mapped to it. A grid of the boxes (:class:`_PointGrid`) picks the candidates, the
        exact test decides (a face sample of a shape of many pieces is near a few of
        them), one by one (a search that stops at the first pair found tests no more)."""
        key = id(pairs)
        if key not in self._image_indexes:
            grid = _PointGrid([self.image_box(ca, cb) for ca, cb in pairs])
            self._image_indexes[key] = (pairs, grid)
        index = self._image_indexes[key][1]
        x, y = point
        return (pairs[k] for k in index.candidates(x, y) if _holds(index.boxes[k], x, y))

    @cached_property
    def _x_index(self) -> _XIndex:
        return _XIndex([(self.envelope_boxes(ca, cb), (id(ca), id(cb)))
                        for ca, cb in self.pieces])

    def _sum_box(self, first: Window | None, second: Window | None) -> Window | None:
        return (None if first is None or second is None
                else self.convolution.image_box(first, second))

    def _line_points(self, ca: Chart, cb: Chart) -> tuple[bool, list[Window]] | None:
        """For a pair whose J depends on one parameter only: whether it is v (the lines
        are v = const), and a box of that curve's point on each line of J = 0
        (:meth:`_j_lines`); None for other pairs."""
        lines = self._j_lines(ca, cb)
        if lines is None:
            return None
        w, roots = lines
        chart = cb if w == "v" else ca
        boxes = []
        with arb_prec(128):
            for r in roots:
                x, y = chart.curve.point_arb(r.refine_bits(64).to_arb(128))
                boxes.append((*arb_to_fmpq_interval(x), *arb_to_fmpq_interval(y)))
        return w == "v", boxes

    def _j_lines(self, ca: Chart, cb: Chart) -> tuple[str, list[RealAlgebraic]] | None:
        """For a pair whose J depends on one parameter w only: w ("u" or "v") and the
        roots r in its chart's range of the lines w = r that make up J = 0 (at s = ∞ only
        s = 0 counts); None for other pairs. Cached by the charts' identity."""
        key = (id(ca), id(cb))
        if key not in self._lines_of_j:
            jac = self.jacobian(ca, cb)
            degrees = jac.degrees()
            found = None
            for k, chart in ((3, cb), (2, ca)):
                if degrees[5 - k] != 0 or degrees[k] == 0:  # J in the other parameter too
                    continue
                line = to_fmpz_poly(content_in(jac, RING_NAMES[k]))
                roots = ([RealAlgebraic.from_rational(fmpq(0))] if line(0) == 0 else []
                         ) if chart.at_infinity else real_roots(line, chart.lo, chart.hi)
                found = RING_NAMES[k], roots
                break
            self._lines_of_j[key] = found
        return self._lines_of_j[key]

    def _chart_box(self, chart: Chart) -> Window | None:
        """Bounds of a chart's curve points: the point of an end chart, the box of the
        closed curve of a chart at infinity, of the chart's range (a restricted chart's is
        its own), None on the whole line."""
        if chart.end:
            x, y = chart.curve.point(end_value(chart))
            return x, x, y, y
        curve = self._closed_curve_of.get(id(chart), chart.curve)
        assert curve.domain is not None
        if curve.domain.kind == "line":
            return None
        own = curve.domain.bounds or (None, None)
        span = own if chart.at_infinity else (chart.lo, chart.hi)
        known = self._chart_boxes.get(id(chart))
        if known is None:
            lo, hi = span
            if curve.is_affine and isinstance(lo, fmpq) and isinstance(hi, fmpq):
                (ax, ay), (bx, by) = curve.point(lo), curve.point(hi)  # a segment's ends
                box = min(ax, bx), max(ax, bx), min(ay, by), max(ay, by)
            else:
                box = range_box(curve, *span)
            known = self._chart_boxes[id(chart)] = (chart, box)
        return known[1]

    @cached_property
    def copy_at(self) -> dict[tuple[int, fmpq], Chart]:
        """The end chart whose copy passes through each (piece, range end) that has one:
        free ends of arcs, and both sides of a corner (the end of one piece and the start
        of the next); joints with a continuous tangent have none, but those of
        :attr:`tangent_joints`. Keyed by the identity of the piece's curve."""
        out = {}
        joints = [joint for joint, _, _ in self.tangent_joints]
        for chart in [*end_charts(self.a), *end_charts(self.b), *joints]:
            out[(id(chart.curve), end_value(chart))] = chart
            if chart.joint is not None:
                following, start = chart.joint
                out[(id(following), start)] = chart
        return out

    @cached_property
    def tangent_joints(self) -> list[tuple[Chart, list[Chart], bool]]:
        """The smooth joints with a curved side whose tangent is parallel to straight
        pieces of the other shape (sums only), each as an end chart (the first piece's end,
        with the joint), those pieces' charts and whether the joint is the first shape's.

        A joint with a continuous tangent has no end copy: its two sides' changes cancel
        (:mod:`.collinear`). Along a straight piece parallel to the tangent they do not:
        a curved side adds half a fold, ±1 to the side it bends to, and a straight one
        nothing (a parallel pair). The joint's copy over those pieces is then a piece of Γ
        (a rounded corner next to an edge parallel to one of the other shape's, a
        glyph's stem running into a bowl ⊕ a square pen).

        >>> from minkowski_exact.convolution import MinkowskiSum
        >>> ramp = PiecewiseCurve.parse("t, t; t in [-1, 0] | t, t + t^2; t in [0, 1]")
        >>> triangle = PiecewiseCurve.polygon([(0, 0), (2, 1), (-1, 3)])
        >>> Pieces(ramp, triangle, MinkowskiSum()).tangent_joints  # no edge along (1, 1)
        []
        >>> triangle = PiecewiseCurve.polygon([(0, 0), (2, 2), (-1, 3)])
        >>> [(joint.lo, len(moving)) for joint, moving, _ in
        ...  Pieces(ramp, triangle, MinkowskiSum()).tangent_joints]
        [(0, 1)]
        """
        if not self.convolution.translates_copies:
            return []
        out = []
        for operand, others, of_a in ((self.a, self.charts_b, True),
                                      (self.b, self.charts_a, False)):
            straight = [c for c in others if has_bounded_range(c) and is_straight(c.curve)]
            for contour in contours(operand):
                if not isinstance(contour, PiecewiseCurve):
                    continue
                for piece, following in contour.joints:
                    if (PiecewiseCurve.is_corner(piece, following)
                            or (is_straight(piece) and is_straight(following))):
                        continue
                    end = arc_ends(piece)[1]
                    tangent = piece.tangent_at(end)
                    parallel_to = [c for c in straight if cross(
                        tangent, c.curve.tangent_at(arc_ends(c.curve)[0])) == 0]
                    if parallel_to:
                        joint = Chart(piece, end, end, end=True,
                                      joint=(following, arc_ends(following)[0]))
                        out.append((joint, parallel_to, of_a))
        return out

    @cached_property
    def smooth_joints(self) -> Joints:
        """The joints where the tangent is continuous (no corner)."""
        return Joints(j for j in self.joints
                      if not PiecewiseCurve.is_corner(j[0][0], j[1][0]))

    def _has_copy_at(self, line: fmpz_poly, chart: Chart) -> bool:
        """Whether an end of the chart's range where ``line`` vanishes has an end copy."""
        return any(line(end) == 0 and (id(chart.curve), end) in self.copy_at
                   for end in chart.rational_ends())

    def piece_key(self, ca: Chart, cb: Chart) -> tuple:
        """Which curve pieces (or end copy) a chart pair parameterizes: the main chart and
        the chart at infinity of one closed curve give the same key."""
        def side(chart: Chart) -> tuple:
            if chart.end:
                return ("end", id(chart.curve), chart.lo)
            if chart.at_infinity:  # only a closed curve has one: its key is the curve's
                return ("piece", id(self._closed_curve_of[id(chart)]))
            return ("piece", id(chart.curve))

        return side(ca), side(cb)

    # -- exact data per piece -------------------------------------------------------------

    def map(self, ca: Chart, cb: Chart) -> tuple[fmpz_mpoly, fmpz_mpoly, fmpz_mpoly]:
        """(Nx, Ny, D) of the convolution map on a chart pair, computed once (the same
        polynomial objects each time, so their evaluators are cached too)."""
        key = (id(ca), id(cb))
        if key not in self._maps:
            self._maps[key] = self.convolution.sum_map(ca, cb)
        return self._maps[key]

    def jacobian(self, ca: Chart, cb: Chart) -> fmpz_mpoly:
        """The piece's curve of the parameter plane: u - end (or v - end) for an end copy;
        J(u, v) otherwise, without its factors in one parameter alone that have no real
        zero in the domain (e.g. the 1 + s² of a trigonometric curve's half-angle form):
        they carry no envelope point but would be shared with other conditions, and for
        sums those vanishing at an end of a range that has an end copy (a curved piece
        ending tangent to a straight piece: the line is the copy). A factor in one
        parameter with a real zero inside is a line of J = 0: kept if the convolution
        allows such lines (sums and products), refused otherwise."""
        key = (id(ca), id(cb))
        if key not in self._jacobians and (ca.end or cb.end):
            gen, value = (_U, end_value(ca)) if ca.end else (_V, end_value(cb))
            self._jacobians[key] = gen * int(value.q) - int(value.p)
        if key not in self._jacobians:
            jac = self.convolution.jacobian(ca, cb)
            if jac.is_zero():
                if ca.curve.has_linear_component() and cb.curve.has_linear_component():
                    # (no coordinates: they may be those of a turned frame). A sum's
                    # parallel pairs are no chart pairs: this is a product's, whose J
                    # vanishes where both lines pass through the origin.
                    raise UnsupportedError(
                        "a straight piece of each curve lies on a line through the origin: "
                        "their product sweeps a segment of one line (J vanishes on their "
                        "whole pair), which is not supported; move a curve off such lines")
                raise NonGenericError("the Jacobian condition vanishes identically")
            for name, chart in (("u", ca), ("v", cb)):
                content = content_in(jac, name)
                if content.is_constant():
                    continue
                for factor, mult in irreducible_factors(content):
                    line = to_fmpz_poly(factor)
                    if not real_roots(line, chart.lo, chart.hi):
                        jac = jac / factor**mult
                    elif has_bounded_range(chart) and _vanishes_at_an_end(line, chart):
                        # Half a fold along the boundary of the domain (a curved piece
                        # ends tangent to the other, straight, piece): the line is that
                        # end's copy, a piece of its own with its ±1 (collinear.
                        # side_near_end), not a part of this pair's J = 0.
                        if not (self.convolution.translates_copies
                                and self._has_copy_at(line, chart)):
                            raise UnsupportedError(
                                "a curved piece ends tangent to a straight piece of the "
                                "other curve where it has no end copy: not supported")
                        jac = jac / factor**mult
                    elif not self.convolution.allows_parameter_lines:
                        raise NonGenericError(
                            f"the parallel-tangent condition holds on a whole line {name} = "
                            "const: a straight piece or a stationary tangent makes the pair "
                            "non-generic"
                        )
            self._jacobians[key] = jac
        return self._jacobians[key]

    def _constant_jacobian(self, ca: Chart, cb: Chart) -> bool:
        """Whether J is known to be constant without computing it: for a sum (J = α' × β')
        of two pieces affine in their parameters (X, Y of degree at most 1, W constant:
        polygons' edges), whose tangents are constant."""
        return self.convolution.translates_copies and ca.curve.is_affine and cb.curve.is_affine

    def parameter_lines(self, var: str) -> list[ParameterLine]:
        """Lines ``var`` = const of J = 0 (products only), at-infinity charts only at
        s = 0, against the main charts of the other curve (found once per variable: the
        witnesses of every pair ask for them)."""
        if var not in self._parameter_lines:
            self._parameter_lines[var] = self._find_parameter_lines(var)
        return self._parameter_lines[var]

    def _find_parameter_lines(self, var: str) -> list[ParameterLine]:
        out = []
        pairs = [(ca, cb) for ca, cb in self.chart_pairs
                 if not (cb.at_infinity if var == "u" else ca.at_infinity)]
        for ca, cb in pairs:
            if self._constant_jacobian(ca, cb):
                continue  # no line
            chart = ca if var == "u" else cb
            content = content_in(self.jacobian(ca, cb), var)
            if content.is_constant():
                continue
            roots = real_roots(to_fmpz_poly(content), chart.lo, chart.hi)
            out += [((ca, cb), chart, r) for r in roots if not chart.at_infinity or r == 0]
        return out

    # -- pairs of curve points ------------------------------------------------------------

    def same_pair(self, p: Preimage, q: Preimage) -> bool:
        """Whether two preimages are the same pair of curve points (exactly): the same
        parameters, possibly on two pieces of the augmented envelope (Γ ending on the end
        copy through it), or the two sides of a joint of a piecewise curve."""
        return same_parameters(p, q, self.joints)

    def tangent_pair(self, p: Preimage, q: Preimage) -> bool:
        """Whether two preimages are the same pair of curve points whose pieces are
        tangent there by construction: an arc of J = 0 and an end copy (J = 0 makes the
        copy's direction the envelope's), or the two sides of a joint with a continuous
        tangent. Two end copies through a corner are not."""
        def fixed(pre: Preimage) -> str | None:
            """The parameter an end copy fixes (None on an arc of J = 0)."""
            return "u" if pre.chart_a.end else "v" if pre.chart_b.end else None

        if (fixed(p) is None) != (fixed(q) is None):
            return self.same_pair(p, q)
        # Both on J = 0, or copies of ends of the same curve: tangent across a smooth
        # joint only. Copies of ends of both curves meet at an angle (a corner point).
        return fixed(p) == fixed(q) and same_parameters(p, q, self.smooth_joints)

    def copied_end(self, pre: Preimage) -> tuple[bool, int]:
        """For a pair on an end copy: whether the copied end is of the first curve's
        parameter u (else v), and +1 if it is the lower end of its piece's range, -1 the
        upper end."""
        end_is_u = pre.chart_a.end
        chart = pre.chart_a if end_is_u else pre.chart_b
        return end_is_u, 1 if end_value(chart) == arc_ends(chart.curve)[0] else -1

    def tangent_end_change(self, pre: Preimage, end_is_u: bool, lower: int) -> int | None:
        """For a pair on an end copy of a sum over a straight piece, where the copied
        piece (the end chart's, or a corner's next piece: the ``lower`` end of its range)
        leaves its end tangent to that piece: the degree change that side makes crossing
        the copy upwards, exactly — the side it bends to (:func:`.collinear.
        side_near_end`) times the sign of the copy's x-direction, where a transversal side
        gives lower·sign(f_m × n)·sign(f_m × f_fixed)
        (:meth:`~minkowski_exact.degree.Degrees._end_copy_crossing`). None for any other
        pair."""
        fixed, value, moving = ((pre.chart_a, pre.u, pre.chart_b) if end_is_u
                                else (pre.chart_b, pre.v, pre.chart_a))
        if (moving.end or not has_bounded_range(moving) or not self.convolution.translates_copies
                or not is_straight(moving.curve)):
            return None
        t = value.as_rational()
        if t is None:
            return None
        direction = moving.curve.tangent_at(arc_ends(moving.curve)[0])  # one direction
        if cross(fixed.curve.tangent_at(t), direction) != 0:
            return None
        if direction[0] == 0:
            raise NonGenericError("an end copy of the envelope is vertical")
        side = side_near_end(fixed.curve, t, lower, direction)
        return side if direction[0] > 0 else -side

    def corner_twin(self, pre: Preimage) -> Preimage | None:
        """For a pair on the end copy of a corner of a piecewise curve (the end of one
        piece): the same pair of points on the main chart of the next piece, which starts
        there; None for other end copies."""
        chart = pre.chart_a if pre.chart_a.end else pre.chart_b
        if chart.joint is None:
            return None
        following, start = chart.joint
        main = next(c for c in self.charts_a + self.charts_b
                    if c.curve is following and not c.at_infinity)
        value = RealAlgebraic.from_rational(start)
        if pre.chart_a.end:
            return Preimage(main, pre.chart_b, value, pre.v, pre.box)
        return Preimage(pre.chart_a, main, pre.u, value, pre.box)

    def on_end_copy(self, pre: Preimage) -> bool:
        """Whether a pair's image lies on an end copy where the degree changes: a
        parameter at a free end of a bounded arc, or at a corner with the other curve's
        tangent inside the corner's turning fan (or on its boundary), or at corners of
        both curves. Smooth joints of pieces do not count, nor does a corner's copy outside
        its fan (a phantom arc: one preimage passes from one piece to the next there).

        The fan test, exactly: near the corner c of α, with the tangents a₋ (end of one
        piece) and a₊ (start of the next) and b = β'(v), the preimages of z + δ are
        u - c = (δ × b)/(a₋ × b) < 0 on the first piece and (δ × b)/(a₊ × b) > 0 on the
        second: one preimage on either side of the copy when a₋ × b and a₊ × b have one
        sign, none on one side and two on the other when their signs differ (the ±2 of
        :meth:`~minkowski_exact.degree.Degrees` crossing an end copy at a corner). The signs
        are exact: a rational vector against the tangent polynomials at the algebraic v.
        """
        ends = [(end, other, other_value)
                for chart, value, other, other_value in ((pre.chart_a, pre.u, pre.chart_b, pre.v),
                                                         (pre.chart_b, pre.v, pre.chart_a, pre.u))
                if range_end(chart, value) != 0 and (at := value.as_rational()) is not None
                and (end := self.copy_at.get((id(chart.curve), at))) is not None]
        if len(ends) != 1:
            return bool(ends)  # no end, or an end of each curve: a corner point of both
        end, other, other_value = ends[0]
        if end.joint is None or other.end or not self.convolution.translates_copies:
            # a free end: one preimage ends there; a product's copies turn with the other
            # factor, so the tangents alone do not tell its fan (refused as on Γ)
            return True
        following, start = end.joint
        dx, dy = other.curve.tangent()
        signs = {other_value.sign_at(ty * dx - tx * dy)  # t × β'(v), up to a common sign
                 for tx, ty in (end.curve.tangent_at(end_value(end)),
                                following.tangent_at(start))}
        return signs not in ({1}, {-1})


# -- predicates on charts ------------------------------------------------------------------


def agreement_ball(agreement: Agreement, vals: dict[str, arb]) -> arb:
    """A ball of σ_a σ_b α'·β' up to a positive factor (:meth:`Pieces.agreement`) on
    balls of (u, v), at the working precision."""
    return agreement[0] * eval_mpoly_arb(agreement[1], vals)


def _inner_point(chart: Chart) -> fmpq | None:
    """A rational parameter of a main chart's piece: 0 at s = ∞ (the point that counts
    there) and on a whole line, the middle of a range with rational ends; None for other
    ranges."""
    if chart.at_infinity or (chart.lo is None and chart.hi is None):
        return fmpq(0)
    if isinstance(chart.lo, fmpq) and isinstance(chart.hi, fmpq):
        return (chart.lo + chart.hi) / 2
    return None


def has_bounded_range(chart: Chart) -> bool:
    """Whether the chart's parameter has a bounded range that counts as such: a bounded
    arc's piece or an end chart (not a whole line, nor the chart at s = ∞, which only
    counts at s = 0)."""
    return chart.lo is not None and not chart.at_infinity


def is_end_copy(ca: Chart, cb: Chart) -> bool:
    """Whether a piece is an end copy (one of its charts pins its parameter to an end)."""
    return ca.end or cb.end


def parameters_at_infinity(ca: Chart, cb: Chart) -> list[str]:
    """The parameters ("u", "v") of a piece whose chart is the one at s = ∞ of a closed
    curve: only s = 0 counts there, so they are solved on that line."""
    return [name for name, chart in (("u", ca), ("v", cb)) if chart.at_infinity]


def end_value(chart: Chart) -> fmpq:
    """The parameter value an end chart pins (the end of a bounded range it copies)."""
    assert chart.end, "an end chart pins its parameter"
    return chart.rational_ends()[0]


def range_end(chart: Chart, value: RealAlgebraic) -> int:
    """+1 if ``value`` is the lower end of a bounded chart's range (the range lies above
    it), -1 if it is the upper end, 0 otherwise (and for unbounded or end charts)."""
    if chart.end or not has_bounded_range(chart):
        return 0
    if value == chart.lo:
        return 1
    return -1 if value == chart.hi else 0


def solving_domain(ca: Chart, cb: Chart) -> dict[str, tuple[fmpq | None, fmpq | None]]:
    """Bounded ranges are solved on a larger interval and filtered exactly, so that
    solutions on a range's end (the ends of arcs, end charts) are interior ones."""
    return {"u": _solving_range(ca), "v": _solving_range(cb)}


def _solving_range(chart: Chart) -> tuple[fmpq | None, fmpq | None]:
    """The interval a chart's parameter is solved on: its own, widened by 1 if bounded."""
    lo, hi = chart.outer_range()
    if not has_bounded_range(chart):
        return lo, hi
    assert lo is not None and hi is not None
    return lo - 1, hi + 1


def outside_range(ball: arb, chart: Chart) -> bool:
    """Whether a ball lies certainly outside a bounded chart's closed range."""
    if not has_bounded_range(chart):
        return False
    lo, hi = chart.outer_range()
    assert lo is not None and hi is not None
    return bool(ball < arb(lo) or ball > arb(hi))


def inside_range(ball: arb, chart: Chart) -> bool:
    """Whether a ball lies certainly inside a chart's closed range (any ball for an
    unbounded one): within the inner ends of its ends' isolating intervals."""
    if not has_bounded_range(chart):
        return True
    assert chart.lo is not None and chart.hi is not None, "a bounded range"
    lo = chart.lo.hi if isinstance(chart.lo, RealAlgebraic) else chart.lo
    hi = chart.hi.lo if isinstance(chart.hi, RealAlgebraic) else chart.hi
    return bool(ball >= arb(lo) and ball <= arb(hi))


def in_range(value: RealAlgebraic | fmpq, chart: Chart) -> bool:
    """Exact test of lo <= value <= hi for a bounded chart (always true otherwise)."""
    if not has_bounded_range(chart):
        return True
    assert chart.lo is not None and chart.hi is not None, "a bounded range"
    return chart.lo <= value <= chart.hi


def content_in(p: fmpz_mpoly, var: str) -> fmpz_mpoly:
    """The largest factor of p in ``var`` alone: the gcd of its coefficients as a
    polynomial in the other parameter.

    >>> str(content_in((_U**2 + 1) * (_U + _V), "u"))
    'u^2 + 1'
    """
    k = RING_NAMES.index(var)
    other = RING_NAMES.index("v" if var == "u" else "u")
    groups: dict[int, dict] = {}
    for monom, c in p.to_dict().items():
        groups.setdefault(monom[other], {})[tuple(e if i == k else 0
                                                  for i, e in enumerate(monom))] = c
    content = None
    for terms in groups.values():
        q = _RING.from_dict(terms)
        content = q if content is None else content.gcd(q)
    return content if content is not None else _RING.from_dict({})


def leading_coefficient(p: fmpz_mpoly, index: int) -> fmpz_mpoly:
    """The leading coefficient of p in the variable number ``index`` of the ring.

    >>> str(leading_coefficient(3 * _X * _Y**2 + _Y, 1))
    '3*x'
    """
    d = p.degrees()[index]
    terms = {m: c for m, c in p.to_dict().items() if m[index] == d}
    return _RING.from_dict({(*m[:index], 0, *m[index + 1:]): c for m, c in terms.items()})


def _vanishes_at_an_end(p: fmpz_poly, chart: Chart) -> bool:
    """Whether a polynomial in the chart's parameter vanishes at an end of its range."""
    return any(p(end) == 0 for end in chart.rational_ends())


def _conic_halves(operand: Operand, sides: RegionSides,
                  other: Operand) -> tuple[Operand, RegionSides]:
    """A closed conic with a side as a closed curve of two arcs of it, t in [c₁, c₂]
    and s = -1/t in [-1/c₂, -1/c₁] (smooth joints: no copies), so that its corner copies
    are cut to their support fans on bounded arcs, where no fan boundary or fan runs
    through t = ∞ (:func:`.fans.fan_charts` keeps a whole copy then). The cuts c₁ < 0 < c₂
    are small rationals where the conic is parallel to no end tangent of the ``other``
    shape's pieces (an arc's end tangent to an edge is not supported, and two ends
    parallel make a corner of a parameter domain a pair of Γ) nor vertical. The same side
    for both arcs. Without corners in the other shape the conic stays whole (two conics
    cut alike would meet parallel at both cuts: a corner of the parameter domain)."""
    if not isinstance(operand, Curve) or not sides.of(operand) or not end_charts(other):
        return operand, sides
    # the other shape's tangents at its pieces' ends: a cut parallel to one would be a
    # pair of Γ at a corner of a parameter domain (both parameters at an end), and a
    # straight piece's is its whole direction
    directions = [piece.tangent_at(end) for piece in curve_pieces(other)
                  if piece.domain is not None and piece.domain.kind == "arc"
                  for end in arc_ends(piece)]

    def cut(sign: int) -> fmpq:  # a vertical tangent at a joint is special for the sweep
        for c in _CUTS:
            tx, ty = operand.tangent_at(sign * c)
            if tx != 0 and all(tx * dy != ty * dx for dx, dy in directions):
                return sign * c
        raise NonGenericError("a conic pen is parallel to the other shape's edges at every "
                              "cut tried")

    lo, hi = cut(-1), cut(1)
    near = replace(operand, domain=Domain.arc(lo, hi))
    far = replace(operand.chart_at_infinity(), domain=Domain.arc(-1 / hi, -1 / lo), trig=False)
    side = sides.of(operand)
    return PiecewiseCurve((near, far)), RegionSides({id(near): side, id(far): side})


#: Where a closed conic with a side is cut in two (:func:`_conic_halves`), tried in turn.
_CUTS = [fmpq(p, q) for p, q in ((1, 1), (2, 1), (1, 2), (3, 1), (1, 3), (3, 2), (2, 3),
                                 (5, 2), (2, 5), (4, 3), (3, 4), (5, 1), (1, 5))]


def _closed_arc_as_piecewise(curve: Operand) -> Operand:
    """A bounded arc with alpha(a) = alpha(b) as a closed one-piece piecewise curve (its
    two end copies would coincide), also as a contour of a shape; other curves unchanged."""
    if isinstance(curve, Shape):
        return Shape(tuple(_closed_arc_contour(c) for c in curve.contours))
    return _closed_arc_contour(curve)


def _closed_arc_contour(curve: Curve | PiecewiseCurve) -> Curve | PiecewiseCurve:
    if isinstance(curve, Curve) and curve.domain is not None and curve.domain.kind == "arc":
        a, b = arc_ends(curve)
        if curve.point(a) == curve.point(b):
            return PiecewiseCurve((curve,))
    return curve


class _XIndex:
    """The x-ranges of the pieces' envelope boxes, for :meth:`Pieces.over_lines`: per
    piece (by position) its exact boxes and its x-range rounded outward (everything for
    an unbounded piece, nothing for one without boxes), registered in the cells of a
    grid of as many equal cells as pieces that the range meets; a range over more than
    :data:`_WIDE` cells is kept apart and tested at every query. The cell of a float
    is monotone in it (found by bisection in the cells' left ends, no arithmetic that
    could overflow), so a range meeting a query range shares a cell with it.
    (A grid, not an interval tree: the pieces of one shape are short and even.)"""

    def __init__(self, pieces: list[tuple[list[Window] | None, tuple[int, int]]]) -> None:
        self.boxes = [boxes for boxes, _ in pieces]
        self.position = {key: k for k, (_, key) in enumerate(pieces)}
        self.ranges = [float_x_range(boxes) for boxes in self.boxes]
        finite = [k for k, (lo, hi) in enumerate(self.ranges)
                  if lo <= hi and math.isfinite(lo) and math.isfinite(hi)]
        bounded = set(finite)
        self.wide = {k for k, (lo, hi) in enumerate(self.ranges)
                     if lo <= hi and k not in bounded}
        self.cells: list[list[int]] = [[] for _ in range(max(len(finite), 1))]
        self.lefts = _lefts([self.ranges[k][0] for k in finite],
                            [self.ranges[k][1] for k in finite], len(self.cells))
        for k in finite:
            first, last = (_cell(self.lefts, x) for x in self.ranges[k])
            if last - first > _WIDE:
                self.wide.add(k)
            else:
                for c in range(first, last + 1):
                    self.cells[c].append(k)

    def candidates(self, lo: float, hi: float) -> set[int]:
        """The pieces whose float range may meet [lo, hi] (a superset of those that do)."""
        ranges = self.ranges
        out = {k for k in self.wide if ranges[k][0] <= hi and lo <= ranges[k][1]}
        for c in range(_cell(self.lefts, lo), _cell(self.lefts, hi) + 1):
            out.update(k for k in self.cells[c] if ranges[k][0] <= hi and lo <= ranges[k][1])
        return out


#: A range over more cells than this is tested at every query (not put in its cells).
_WIDE = 64


class _PointGrid:
    """The image boxes of chart pairs, for the point queries of :meth:`Pieces.holding`:
    a grid of about as many cells as boxes (√n × √n) over their floats rounded outward,
    each box registered in every cell it meets, unless it meets more than a quarter of
    them (then it is tested at every query, as an unbounded one is). The cell of a float
    is found by bisection in the cells' left (bottom) ends, so it is monotone in it and a
    box holding a point shares a cell with it; the exact test then decides. (The x-ranges
    alone, :class:`_XIndex`, leave most image boxes of a polygon sum to every query: its
    parallelograms are wide.)

    >>> unit = [(fmpq(x), fmpq(x + 1), fmpq(y), fmpq(y + 1)) for x in (0, 2) for y in (0, 2)]
    >>> grid = _PointGrid([*unit, None])  # four unit squares in 2 × 2 cells, the plane
    >>> grid.candidates(fmpq(1, 2), fmpq(1, 2)), grid.candidates(fmpq(5, 2), fmpq(1, 2))
    ([0, 4], [2, 4])
    """

    def __init__(self, boxes: list[Window | None]) -> None:
        self.boxes: list[list[Window] | None] = [None if b is None else [b] for b in boxes]
        floats = {k: (*outward_floats(b[0], b[1]), *outward_floats(b[2], b[3]))
                  for k, b in enumerate(boxes) if b is not None}
        floats = {k: f for k, f in floats.items() if all(map(math.isfinite, f))}
        side = max(1, math.isqrt(len(floats)))
        self.xs, self.ys = (_lefts([f[i] for f in floats.values()],
                                   [f[i + 1] for f in floats.values()], side) for i in (0, 2))
        self.cells: list[list[int]] = [[] for _ in range(side * side)]
        everywhere = [k for k in range(len(boxes)) if k not in floats]
        for k, (x0, x1, y0, y1) in floats.items():
            (cx0, cx1), (cy0, cy1) = ((_cell(ends, a), _cell(ends, b))
                                      for ends, a, b in ((self.xs, x0, x1), (self.ys, y0, y1)))
            if (cx1 - cx0 + 1) * (cy1 - cy0 + 1) > max(side * side // 4, 1):
                everywhere.append(k)
                continue
            for cx in range(cx0, cx1 + 1):
                for cy in range(cy0, cy1 + 1):
                    self.cells[cx * side + cy].append(k)
        self.everywhere = sorted(everywhere)
        self.side = side

    def candidates(self, x: fmpq, y: fmpq) -> list[int]:
        """The boxes (by position, increasing) that may hold the point (x, y): a superset
        of those that do."""
        (x0, x1), (y0, y1) = outward_floats(x, x), outward_floats(y, y)
        out = set(self.everywhere)
        for cx in range(_cell(self.xs, x0), _cell(self.xs, x1) + 1):
            for cy in range(_cell(self.ys, y0), _cell(self.ys, y1) + 1):
                out.update(self.cells[cx * self.side + cy])
        return sorted(out)


def _cell(lefts: list[float], value: float) -> int:
    """The cell of a float: a bisection in the cells' left ends, so monotone in it (±inf
    included)."""
    return max(bisect.bisect_right(lefts, value) - 1, 0)


def _lefts(lows: list[float], highs: list[float], count: int) -> list[float]:
    """The left ends of ``count`` equal cells over [min(lows), max(highs)], non-decreasing
    whatever the rounding (an overflow of the span gives inf, never a smaller end)."""
    start = min(lows, default=0.0)
    span = max(highs, default=1.0) - start
    return [start, *(start + span * c / count for c in range(1, count))]


def _rational_or_self(x: RealAlgebraic | fmpq) -> RealAlgebraic | fmpq:
    """A rational real algebraic number as an fmpq (others as they are)."""
    q = x.as_rational() if isinstance(x, RealAlgebraic) else None
    return x if q is None else q


def _holds(boxes: list[Window] | None, x: fmpq, y: fmpq) -> bool:
    """Whether one of the boxes (all the plane for None) holds the point (x, y), exactly."""
    return boxes is None or any(b[0] <= x <= b[1] and b[2] <= y <= b[3] for b in boxes)


def _meets(boxes: list[Window] | None, xs: Sequence[RealAlgebraic | fmpq]) -> bool:
    """Whether one of the boxes (all the plane for None) meets a line x = xs, exactly."""
    return boxes is None or any(b[0] <= x <= b[1] for b in boxes for x in xs)
