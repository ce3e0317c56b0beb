"""The :class:`Envelope`: the paper's steps composed, behind the one interface that the
sweep, the degrees and the approximation use.

The steps, each in its own module of this package:

=====================  ==================================================================
:mod:`.pieces`          charts, joints, end copies; the map f = (Nx, Ny)/D and J per piece
:mod:`.collinear`       straight copies on one line (parallel edges) merged, exact changes
:mod:`.window`          the window R (given, or the default one of two bounded curves)
:mod:`.geometry`        balls of f and its derivatives at a pair; certified local signs
:mod:`.solving`         certified solutions (u, v) of a system on a piece; the window test
:mod:`.implicit`        F(x, y) and its witnessed factors (paper §4)
:mod:`.characteristic`  turning points, cusps, inflections, border points, endpoints (§5)
:mod:`.lines`           the candidate lines: roots of disc_y F · lc_y F
:mod:`.fibers`          the points of Γ on a vertical line (line by line, or composed)
:mod:`.coincidence`     the proof that two fiber points are one point of the plane
=====================  ==================================================================

Like CGAL's arrangement code, which sees curves only through a traits class, the sweep
(:mod:`minkowski_exact.sweep`), the degrees and the approximation only call the methods
of :class:`Envelope` listed in its docstring.

>>> from minkowski_exact.curves import Curve
>>> env = Envelope(Curve.parse("cos(t), sin(t)"), Curve.parse("t, t**4"),
...                window=(fmpq(-1, 4), fmpq(1, 4), fmpq(3, 4), fmpq(5, 4)))
>>> len(env.characteristic_points())
13
>>> arc = Envelope(Curve.parse("t, t**2; t in [-1, 1]"), Curve.circle(fmpq(1, 4)))
>>> sum(p.kind == "endpoint" for p in arc.characteristic_points())
4
"""

from __future__ import annotations

from collections.abc import Hashable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from functools import cached_property

from flint import arb, fmpq, fmpz_mpoly

from ..algebra.precision import START_BITS
from ..algebra.real_algebraic import RealAlgebraic, real_roots
from ..convolution import Chart, Convolution, MinkowskiSum
from ..curves import Operand
from ..frame import Rotation
from ..limits import check_deadline
from ..options import Options
from .characteristic import LocalSearch
from .fibers import Fiber, Fibers
from .geometry import LocalGeometry
from .implicit import ImplicitEquation, implicit_equation
from .lines import CandidateLines
from .pieces import ChartPair, Pieces, in_range, range_end
from .records import (
    KIND_ORDER,
    CharacteristicPoint,
    FoundPoint,
    Joints,
    Preimage,
    distinct_pairs,
    pair_key,
)
from .solving import PieceSolver, SortedRoots
from .window import SweepWindow, Window, default_window, image_box

__all__ = ["Envelope"]


@dataclass
class _Merged:
    """One point of the plane while the search's records are merged: its kinds, its
    preimages with their :func:`pair_key`, and its exact x when one record knew it."""

    kinds: set[str]
    pairs: list[tuple[Preimage, Hashable]]
    x_exact: RealAlgebraic | None


class Envelope:
    """The envelope of ``convolution`` (default: Minkowski sum) of two curves in a window.

    The interface of the later stages:

    * the data: :attr:`a`, :attr:`b`, :attr:`window`, :attr:`convolution`,
      :attr:`prec_cap`, :attr:`charts_a`, :attr:`charts_b`, :attr:`chart_pairs`,
      :attr:`joints`, :meth:`map`, :meth:`jacobian`, :meth:`implicit_equation` (its
      factors in :attr:`implicit`),
      :meth:`image_box`;
    * points and lines: :meth:`characteristic_points` (:meth:`points_for_axes` for a
      user in another frame),
      :meth:`critical_preimages`,
      :meth:`exact_x`, :meth:`fiber_at`, :meth:`points_on_rational_line`,
      :meth:`along_straight_piece`, :meth:`along_piece`, :meth:`segments_starting_at`,
      :meth:`solve`,
      :meth:`in_window`;
    * local geometry at a pair: :meth:`point_ball`, :meth:`exact_point` (of a group:
      :meth:`exact_point_of`), :meth:`flow_derivatives`,
      :meth:`map_gradients`, :meth:`second_derivative`, :meth:`exact_jet`,
      :meth:`fold_side`, :meth:`range_end_side`, :meth:`on_end_copy`, :meth:`same_pair`,
      :meth:`tangent_pair`, and on an end copy :meth:`copied_end`, :meth:`corner_twin`,
      :meth:`tangent_end_change`, :meth:`straight_crossing`; :meth:`on_parallel_sum`,
      :meth:`on_half_fold`, :meth:`pairs_near` for a point;
    * :meth:`progress`: report a step (and check the time limit).
    """

    def __init__(
        self,
        a: Operand,
        b: Operand,
        window: Window | SweepWindow | None = None,
        convolution: Convolution | None = None,
        options: Options | None = None,
        support: str | None = None,
    ) -> None:
        self.options = options or Options()
        self.convolution = convolution or MinkowskiSum()
        #: the fill rule of a sum of filled shapes whose Γ keeps only the pairs that can
        #: bound it (Pieces' ``support``), None for the whole Γ
        self.support = support
        self.pieces = Pieces(a, b, self.convolution, self.options.max_degree, support)
        self.a, self.b = self.pieces.a, self.pieces.b
        if window is None:
            window = default_window(self.a, self.b, self.convolution)
        #: the window in the sweep's frame (a box given as a tuple is not turned)
        self.window = window if isinstance(window, SweepWindow) else SweepWindow(window)
        self.geometry = LocalGeometry(self.pieces, self.options.prec_cap)
        self.solver = PieceSolver(self.geometry, self.window)
        self.search = LocalSearch(self.solver, self.progress)
        self._points_by_axes: dict[Rotation, list[CharacteristicPoint]] = {}

    def progress(self, message: str) -> None:
        """Report a step to the user's callback; every step is also a point where the
        time limit of :func:`minkowski_exact.limits.time_limit` is checked."""
        check_deadline()
        self.options.report(message)

    # -- the steps ---------------------------------------------------------------------

    @cached_property
    def implicit(self) -> ImplicitEquation:
        """F(x, y) with its witnessed factors and their pieces (paper §4)."""
        return implicit_equation(self.pieces, self.geometry, self.progress)

    @cached_property
    def lines(self) -> CandidateLines:
        """The candidate vertical lines: the roots of disc_y F · lc_y F."""
        return CandidateLines(lambda: self.implicit, self.pieces, self.geometry, self.window,
                              self.progress)

    @cached_property
    def fibers(self) -> Fibers:
        """The points of Γ on vertical lines."""
        return Fibers(self.solver, self.search, self.lines, self.progress)

    # -- the data ------------------------------------------------------------------------

    @property
    def prec_cap(self) -> int:
        """The highest arb precision (bits) of every certificate."""
        return self.options.prec_cap

    @property
    def charts_a(self) -> list[Chart]:
        """The charts of the first curve (every piece; s = ∞ of a closed one)."""
        return self.pieces.charts_a

    @property
    def charts_b(self) -> list[Chart]:
        """The charts of the second curve."""
        return self.pieces.charts_b

    @property
    def chart_pairs(self) -> list[ChartPair]:
        """The chart pairs that cover the parameter domain (where J = 0 is Γ)."""
        return self.pieces.chart_pairs

    @property
    def joints(self) -> Joints:
        """Equal points of consecutive pieces: ((piece, end), (next piece, start))."""
        return self.pieces.joints

    def map(self, ca: Chart, cb: Chart) -> tuple[fmpz_mpoly, fmpz_mpoly, fmpz_mpoly]:
        """(Nx, Ny, D) of the convolution map on a chart pair (see :meth:`Pieces.map`)."""
        return self.pieces.map(ca, cb)

    def jacobian(self, ca: Chart, cb: Chart) -> fmpz_mpoly:
        """The piece's curve of the parameter plane (see :meth:`Pieces.jacobian`)."""
        return self.pieces.jacobian(ca, cb)

    def implicit_equation(self) -> fmpz_mpoly:
        """F(x, y) as a polynomial of the ring ``RING_NAMES`` (only x and y occur)."""
        return self.implicit.polynomial

    def image_box(self) -> Window:
        """Rational bounds of the whole convolution of two bounded curves (of every point
        f(u, v), so of Γ and of the region it bounds).

        >>> from minkowski_exact.curves import Curve
        >>> Envelope(Curve.circle(1), Curve.circle(fmpq(1, 2))).image_box()[1] >= fmpq(3, 2)
        True
        """
        return image_box(self.a, self.b, self.convolution)

    # -- points and lines ------------------------------------------------------------------

    def characteristic_points(self) -> list[CharacteristicPoint]:
        """All characteristic points of Γ in the window, certified and merged by point."""
        return list(self._points)

    @cached_property
    def _points(self) -> list[CharacteristicPoint]:
        return self._merge([*self.search.points.found, *self._self_intersections])

    @cached_property
    def _self_intersections(self) -> list[FoundPoint]:
        found = []
        crossings = self.fibers.segment_crossings()
        if crossings is not None:  # a segment sweep: exact points, no candidate lines
            for group in crossings:
                point = self.geometry.exact_point(group[0])
                assert point is not None, "a straight piece's pair at a rational parameter"
                if len(distinct_pairs(group, self.joints)) > 1 and self.in_window(group[0]):
                    found.append(FoundPoint("self_intersection", group,
                                            RealAlgebraic.from_rational(point[0])))
            return found
        for k, line_groups in self.fibers.candidate_fibers.items():
            for group in line_groups:
                if len(distinct_pairs(group, self.joints)) > 1 and self.in_window(group[0]):
                    found.append(FoundPoint("self_intersection", group,
                                            self.lines.line_roots[k]))
        return found

    def points_for_axes(self, axes: Rotation) -> list[CharacteristicPoint]:
        """The characteristic points for a user whose axes this frame turned by ``axes``
        (:mod:`minkowski_exact.frame`): the turning points relative to the user's axes,
        coordinates in the user's frame, and no exact x (which is the sweep's).

        The other kinds do not depend on the axes, and the generating pairs (u, v) do not
        change under a rotation, so they are the sweep's own records.
        """
        if axes.is_identity:
            return self.characteristic_points()
        if axes not in self._points_by_axes:
            self._points_by_axes[axes] = self._points_seen_from(axes)
        return list(self._points_by_axes[axes])

    def _points_seen_from(self, axes: Rotation) -> list[CharacteristicPoint]:
        found = [f for f in (*self.search.points.found, *self._self_intersections)
                 if not f.kind.startswith("turning_")]
        points = self._merge([*found, *self.search.turning_points(axes)])
        for p in points:
            p.x, p.y = axes.back_ball(p.x, p.y)
            p.x_exact = None
        points.sort(key=lambda c: (float(c.x.mid()), float(c.y.mid())))  # display order only
        return points

    def _merge(self, found: list[FoundPoint]) -> list[CharacteristicPoint]:
        """One record per point of the plane: records sharing a preimage are merged.

        A record is only tested against the records holding a preimage with the same
        :func:`pair_key` (the others cannot share a pair), so the merge of thousands of
        points is not quadratic; records keep their order of last change."""
        records: dict[int, _Merged] = {}  # by serial: dicts keep the order of insertion
        by_key: dict[Hashable, set[int]] = {}
        for serial, point in enumerate(found):
            keyed: list[tuple[Preimage, Hashable]] = [(p, pair_key(p, self.joints))
                                                      for p in point.preimages]
            near = sorted({i for _, key in keyed for i in by_key.get(key, ()) if i in records})
            hit = [records.pop(i) for i in near if any(
                key == k and self.same_pair(p, q) for p, key in keyed for q, k in records[i].pairs)]
            merged = _Merged({point.kind}, keyed, point.x_exact)
            for r in hit:
                merged.kinds |= r.kinds
                merged.pairs += [(q, k) for q, k in r.pairs
                                 if not any(q.same_as(p) for p, _ in merged.pairs)]
                merged.x_exact = merged.x_exact or r.x_exact
            records[serial] = merged
            for _, key in merged.pairs:
                by_key.setdefault(key, set()).add(serial)
        out = []
        for record in records.values():
            kinds, xe = record.kinds, record.x_exact
            pres = [p for p, _ in record.pairs]
            ordered = [k for k in KIND_ORDER if k in kinds]
            xb, yb = self.point_ball(pres[0], START_BITS)
            out.append(CharacteristicPoint(ordered[0], tuple(ordered[1:]), pres, xb, yb, xe,
                                           set(kinds)))
        out.sort(key=lambda c: (float(c.x.mid()), float(c.y.mid())))  # display order only
        return out

    def critical_preimages(self) -> list[Preimage]:
        """Pairs where x restricted to J = 0 is critical: cusps and vertical turning points.

        These are the only points of Γ with a vertical tangent or a tangent reversal; all
        other points on a vertical line are simple solutions of the fiber system.
        """
        keep = self.geometry.can_bound_filled_sum
        return [c.pair for c in self.search.points.critical if c.vertical and keep(c.pair)]

    def exact_x(self, point: CharacteristicPoint) -> RealAlgebraic:
        """The x-coordinate of a characteristic point as an exact real algebraic number.

        A point with an exact rational point (a straight piece's at a rational parameter)
        has that x. Singular points and vertical tangents lie on the lines of D; border
        points on the top/bottom sides have x a root of F(x, y_side); other points get x
        from their parameters (:meth:`PieceSolver.exact_x`: by resultants with their
        minimal polynomials, in closed form for one rational and one quadratic).
        """
        if point.x_exact is not None:
            return point.x_exact
        pre = point.preimages[0]
        exact = self.exact_point_of(point.preimages)
        if exact is not None:  # a point of a straight piece at a rational parameter
            point.x_exact = RealAlgebraic.from_rational(exact[0])
            return point.x_exact
        xmin, xmax, ymin, ymax = self.window.box
        candidates: list[RealAlgebraic] | SortedRoots
        if point.kinds & {"cusp", "turning_vertical", "self_intersection"}:
            candidates = self.lines.sorted_line_roots
        elif point.side is None or self.window.turned:  # (a turned side is a general line)
            point.x_exact = self.solver.exact_x(pre)
            return point.x_exact
        elif point.side in ("left", "right"):
            return RealAlgebraic.from_rational(xmin if point.side == "left" else xmax)
        else:  # bottom or top
            side = ymin if point.side == "bottom" else ymax
            candidates = real_roots(self.implicit.restricted("y", side))
        point.x_exact = self.solver.x_among(pre, candidates)
        return point.x_exact

    @cached_property
    def hidden_lines(self) -> list[RealAlgebraic]:
        """The x of the cusps and vertical turning points in the window of the pairs a
        filled sum's sweep does not see (:meth:`LocalGeometry.can_bound_filled_sum`):
        critical lines without points of their own, so that no rational line between
        two critical lines meets such a pair, where the fiber system has a double
        solution. Empty without region sides."""
        keep = self.geometry.can_bound_filled_sum
        return [self.solver.x_among(c.pair, self.lines.sorted_line_roots)
                for c in self.search.points.critical
                if c.vertical and not keep(c.pair) and self.in_window(c.pair)]

    def fiber_at(self, line: RealAlgebraic) -> Fiber:
        """The points of Γ in the window on the vertical line x = ``line``, as groups of
        generating pairs (one group per point, exactly: a self-intersection is one group).

        >>> from minkowski_exact.curves import Curve
        >>> env = Envelope(Curve.circle(1), Curve.circle(fmpq(1, 2)))
        >>> len(env.fiber_at(RealAlgebraic.from_rational(fmpq(0))).points)
        4
        """
        return self.fibers.fiber_at(line)

    def points_on_rational_line(self, c: fmpq) -> list[Preimage]:
        """The pairs of the points of Γ in the window on x = c, for a rational c strictly
        between two critical lines (one simple pair each; unsorted, not cached)."""
        return self.fibers.points_on_rational_line(c)

    def segments_starting_at(self, c: fmpq) -> list[Preimage] | None:
        """The pairs at the left ends on x = c of the pieces when all are segments, else
        None (:meth:`Fibers.segments_starting_at`: a segment sweep's new arcs)."""
        return self.fibers.segments_starting_at(c)

    def along_straight_piece(self, pair: Preimage, c: fmpq) -> Preimage | None:
        """The pair of ``pair``'s piece on x = c if it is a non-vertical segment, else
        None (:meth:`Fibers.along_straight_piece`: for an arc inside its strip)."""
        return self.fibers.along_straight_piece(pair, c)

    def along_piece(self, pair: Preimage, c: fmpq) -> Preimage | None:
        """The pair on x = c of the arc leaving a critical line at ``pair``, when its
        piece tells it in closed form, else None (:meth:`Fibers.along_piece`)."""
        return self.fibers.along_piece(pair, c)

    def solve(self, f: fmpz_mpoly, g: fmpz_mpoly, ca: Chart, cb: Chart,
              known: Sequence[Preimage] = (), *, in_window_only: bool = True,
              ) -> list[Preimage]:
        """Certified solutions of {f = 0, g = 0} on a piece (see :meth:`PieceSolver.solve`)."""
        return self.solver.solve(f, g, ca, cb, known, in_window_only=in_window_only)

    def in_window(self, pre: Preimage, exact_side: str | None = None) -> bool:
        """Whether f(pre) lies in the closed window (see :meth:`PieceSolver.in_window`)."""
        return self.solver.in_window(pre, exact_side)

    # -- local geometry at a pair -------------------------------------------------------------

    def point_ball(self, pre: Preimage, bits: int = START_BITS) -> tuple[arb, arb]:
        """Balls containing f(u, v), refined to about ``bits`` bits."""
        return self.geometry.point_ball(pre, bits)

    def exact_point(self, pre: Preimage) -> tuple[fmpq, fmpq] | None:
        """f(u, v) exactly on a straight piece at a rational parameter, else None."""
        return self.geometry.exact_point(pre)

    def exact_point_of(self, pairs: Iterable[Preimage]) -> tuple[fmpq, fmpq] | None:
        """The exact point of a point of Γ from any of its pairs that has one
        (:meth:`exact_point`), else None."""
        return next(filter(None, map(self.geometry.exact_point, pairs)), None)

    def flow_derivatives(self, pre: Preimage, bits: int = START_BITS) -> tuple[arb, arb]:
        """Balls of (dx/ds, dy/ds) along J = 0 (see :class:`LocalGeometry`)."""
        return self.geometry.flow_derivatives(pre, bits)

    def map_gradients(self, pre: Preimage,
                      bits: int = START_BITS) -> dict[str, tuple[arb, arb]]:
        """Balls of ∂f/∂u and ∂f/∂v at a pair."""
        return self.geometry.map_gradients(pre, bits)

    def second_derivative(self, pre: Preimage, bits: int = START_BITS) -> arb:
        """Ball of d²y/dx² of the piece's image at a pair."""
        return self.geometry.second_derivative(pre, bits)

    def exact_jet(self, pre: Preimage) -> tuple[fmpq, fmpq] | None:
        """Exact dy/dx and d²y/dx² at a pair with rational parameters (or None)."""
        return self.geometry.exact_jet(pre)

    def fold_side(self, pre: Preimage, line: RealAlgebraic) -> int:
        """+1 if Γ near a cusp or vertical turning pair lies right of its line, else -1."""
        return self.geometry.fold_side(pre, line)

    def fold_at_cut_end(self, pre: Preimage) -> bool:
        """For a cusp or vertical-turning pair: whether it sits at a range end of a main
        chart that has an end copy (a corner or a free end) in a sweep whose end copies
        are cut to their support fans (a filled sum's). The fold's second arc is then the
        end copy's, which the cut may have dropped."""
        if not self.pieces.reduces:
            return False
        return any(range_end(chart, value) != 0 and value.is_rational()
                   and (id(chart.curve), value.as_rational()) in self.pieces.copy_at
                   for chart, value in ((pre.chart_a, pre.u), (pre.chart_b, pre.v)))

    def range_end_side(self, pre: Preimage) -> int | None:
        """Which side of its vertical line a piece goes on from a range end (or None): at
        an end of a :class:`~.fibers.MonotoneArc` the fibers made (the very pair they hand
        out there) the arc goes right from its left end and left from its right one, with
        no sign to certify; elsewhere :meth:`LocalGeometry.range_end_side`."""
        arc = self.fibers.made_monotone_arc(pre.chart_a, pre.chart_b)
        if arc is not None and (pre is arc.ends[0] or pre is arc.ends[1]):
            return 1 if pre is arc.ends[0] else -1
        return self.geometry.range_end_side(pre)

    def on_end_copy(self, pre: Preimage) -> bool:
        """Whether a pair's image is on an end copy where the degree changes (a free end,
        or a corner's copy over its turning fan: see :meth:`Pieces.on_end_copy`)."""
        return self.pieces.on_end_copy(pre)

    def copied_end(self, pre: Preimage) -> tuple[bool, int]:
        """Which end an end copy copies (see :meth:`Pieces.copied_end`)."""
        return self.pieces.copied_end(pre)

    def tangent_end_change(self, pre: Preimage, end_is_u: bool, lower: int) -> int | None:
        """The exact change of a copied side tangent to a straight copy (or None; see
        :meth:`Pieces.tangent_end_change`)."""
        return self.pieces.tangent_end_change(pre, end_is_u, lower)

    def corner_twin(self, pre: Preimage) -> Preimage | None:
        """The pair on the next piece at a corner (see :meth:`Pieces.corner_twin`)."""
        return self.pieces.corner_twin(pre)

    def straight_crossing(self, pre: Preimage) -> int | None:
        """The exact degree change crossing a merged straight copy upwards, None off one
        (see :mod:`.collinear`)."""
        return self.pieces.straight_crossing(pre.chart_a, pre.chart_b)

    def maps_to(self, ca: Chart, cb: Chart, point: tuple[fmpq, fmpq]) -> bool | None:
        """Whether a pair of a chart pair of two segments (an affine map) is mapped to the
        rational point, decided exactly (its one (u, v) in the charts' closed ranges);
        None for other chart pairs and parallel segments (the solvers decide)."""
        affine = self.geometry.affine(ca, cb)
        at = None if affine is None else affine.parameters_at(point)
        return None if at is None else in_range(at[0], ca) and in_range(at[1], cb)

    def pairs_near(self, point: tuple[fmpq, fmpq]) -> Iterator[ChartPair]:
        """The chart pairs of the domain whose image box contains a rational point: the
        only ones that can have a pair mapped to it (locality for exact counts), one by
        one."""
        return self.pieces.holding(self.chart_pairs, point)

    def factors_near(self, point: tuple[fmpq, fmpq]) -> list[fmpz_mpoly]:
        """The factors of F owned by a piece of Γ (a domain pair or an end copy) whose
        image box contains a rational point: where Γ passes through the point, one of
        them vanishes there (the other factors of a shape of many pieces need no test)."""
        keys = {self.pieces.piece_key(ca, cb)
                for ca, cb in self.pieces.holding(self.pieces.pieces, point)}
        return [f for f, owners in zip(self.implicit.factors, self.implicit.owners,
                                       strict=True) if owners & keys]

    def on_parallel_sum(self, point: tuple[fmpq, fmpq]) -> bool:
        """Whether a rational point lies on the sum of two parallel straight pieces."""
        return any(segment.contains(point) for segment in self.pieces.parallel_sums)

    def on_half_fold(self, point: tuple[fmpq, fmpq]) -> bool:
        """Whether a rational point lies on the copy of an end that a curved piece
        reaches tangent to it (:attr:`Pieces.half_folds`): a multiple solution of that
        piece's pair there, even where such copies cancel."""
        return any(segment.contains(point) for segment in self.pieces.half_folds)

    def same_pair(self, p: Preimage, q: Preimage) -> bool:
        """Whether two preimages are the same pair of curve points (exactly)."""
        return self.pieces.same_pair(p, q)

    def tangent_pair(self, p: Preimage, q: Preimage) -> bool:
        """Whether two preimages are one pair on two pieces tangent there by construction."""
        return self.pieces.tangent_pair(p, q)
