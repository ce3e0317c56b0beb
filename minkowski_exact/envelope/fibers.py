"""The fibers of Γ: every point of Γ in the window on a vertical line x = r.

For each irreducible factor m of the line polynomial and each piece, the points of Γ on
the lines of m are the solutions of {m(x(u, v)) = 0, J = 0}. Two strategies solve them:

* **line by line** (:func:`~minkowski_exact.algebra.parametric.solve_on_lines`): for
  each real root r of m, {Nx − r·D = 0, J = 0} from the parametric eliminants; the cusps
  and vertical tangents of the piece on the line are divided out as its known tangent
  solutions. It applies to the main charts of the domain when no other multiple solution
  sits on the lines;
* **composed**: the system {D^d·m(Nx/D) = 0, J = 0} solved in the plane (or on s = 0 for
  a chart at infinity), the cusps and vertical tangents passed as known solutions, each
  solution assigned to its line afterwards. Skipped for a chart at infinity when an exact
  gcd proves that no point of its line s = 0 maps into a line of m.

The points of one line are then grouped into points of the plane (:mod:`.coincidence`):
a :class:`Fiber`. When every piece is a segment with rational ends (a polygon sum), none
of this is needed: a rational line meets each piece in one exact pair, grouped by exact
point, and two segments meet where Cramer's rule says (:meth:`Fibers.segment_crossings`),
so such a sweep never makes the candidate lines. Neither is any solving for a piece
that is one arc with x monotone between two known ends (:class:`MonotoneArc`: an edge's
offset, a corner's copy in its fan) on a line outside its x-range or at one of its ends.

>>> from minkowski_exact.envelope import Envelope
>>> from minkowski_exact.curves import Curve
>>> env = Envelope(Curve.circle(1), Curve.circle(fmpq(1, 2)))
>>> len(env.fiber_at(RealAlgebraic.from_rational(fmpq(0))).points)
4
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cached_property

from flint import fmpq, fmpq_poly, fmpz_mpoly

from ..algebra.parametric import solve_on_lines
from ..algebra.polys import (
    homogeneous_composition,
    mpoly_ring,
    register_composition,
    to_fmpz_poly,
)
from ..algebra.real_algebraic import (
    RealAlgebraic,
    affine_over_quadratic,
    quadratic_field_coordinates,
    real_roots,
)
from ..algebra.systems import (
    PinnedRoots,
    coefficients_in,
    solve_above,
    solve_linear_on_lines,
)
from ..convolution import RING_NAMES, Chart
from ..errors import NonGenericError, PrecisionCapError
from ..limits import check_deadline
from .characteristic import LocalSearch
from .coincidence import Coincidence
from .lines import CandidateLines
from .pieces import (
    ChartPair,
    has_bounded_range,
    in_range,
    is_end_copy,
    parameters_at_infinity,
    solving_domain,
)
from .records import FoundPoint, Preimage, pair_key
from .segments import StraightPiece
from .solving import PieceSolver, SortedRoots

__all__ = ["Fiber", "Fibers", "MonotoneArc", "compose_x"]

_RING = mpoly_ring(RING_NAMES)

#: Fiber solutions of one piece on the lines of one factor: (index of the line, pair).
_LineSolutions = list[tuple[int, Preimage]]
#: (κ, μ), each (c₀, c₁) for c₀ + c₁·s, of an edge's offset along x (Fibers._affine_along)
_Affine = tuple[tuple[fmpq, fmpq], tuple[fmpq, fmpq]]


@dataclass(frozen=True)
class MonotoneArc:
    """A piece whose pairs the sweep sees are one arc along which x is strictly monotone,
    from its end ``ends[0]`` at x = ``xs[0]`` to ``ends[1]`` at x = ``xs[1]`` (xs[0] <
    xs[1], exact): a vertical line meets it once strictly inside that x-range, at an end
    on the end's own line, and not at all outside (:meth:`Fibers.monotone_arc`)."""

    ends: tuple[Preimage, Preimage]
    xs: tuple[RealAlgebraic, RealAlgebraic]
    #: its pair on a line x = r strictly inside (xs[0], xs[1]), where the piece tells it
    #: without solving (:meth:`Fibers._edge_crossing`; None: solved)
    crossing: Callable[[RealAlgebraic], Preimage | None] | None = None

    def on_lines(self, roots: Sequence[RealAlgebraic]) -> _LineSolutions | None:
        """The arc's pairs on the lines x = roots[k] as (k, pair) — an end on its line,
        nothing outside [xs[0], xs[1]], ``crossing(r)`` on a line strictly inside — or
        None when a line crosses it inside and ``crossing`` is None or answers None
        (solved).

        >>> from minkowski_exact import minkowski_sum
        >>> from minkowski_exact.curves import PiecewiseCurve
        >>> triangle = PiecewiseCurve.polygon([(0, 0), (3, 1), (1, 2)])
        >>> fibers = minkowski_sum(triangle, "cos(t), sin(t)", filled=True).envelope.fibers
        >>> arc = next(a for p in fibers.pieces.pieces if (a := fibers.monotone_arc(*p)))
        >>> far = RealAlgebraic.from_rational(fmpq(10))
        >>> arc.on_lines([arc.xs[0], far]) == [(0, arc.ends[0])]
        True
        """
        out: _LineSolutions = []
        for k, r in enumerate(roots):
            low = r.compare(self.xs[0])
            high = r.compare(self.xs[1]) if low > 0 else -1
            if low == 0 or high == 0:
                out.append((k, self.ends[0] if low == 0 else self.ends[1]))
            elif low > 0 > high:
                crossed = None if self.crossing is None else self.crossing(r)
                if crossed is None:
                    return None
                out.append((k, crossed))
        return out


@dataclass
class Fiber:
    """The points of Γ in the window on the vertical line x = ``x``: one group of
    generating pairs per point of the plane (a self-intersection is one group with two
    or more distinct pairs), in no particular order (the sweep orders them by y)."""

    x: RealAlgebraic
    points: list[list[Preimage]]


class Fibers:
    """Fibers of the candidate lines (self-intersections) and of any other line asked for."""

    def __init__(self, solver: PieceSolver, search: LocalSearch, lines: CandidateLines,
                 progress: Callable[[str], None] = lambda message: None) -> None:
        self.solver = solver
        self.pieces = solver.pieces
        self.search = search
        self.lines = lines
        self.coincidence = Coincidence(solver.geometry, solver.window)
        self.progress = progress
        #: whether a pair is part of Γ: all are, but for a filled sum with region sides
        #: only those that can bound it (the others are not seen by the sweep)
        self.bounding = solver.geometry.can_bound_filled_sum
        # Solutions by (line polynomial, identity of its roots in question, identity of
        # the piece's charts), the pairs that can bound a filled sum only: a sweep line's
        # full fiber reuses the pieces its candidate-line search solved. The roots are in
        # the key because a solution's index is its root's among them, and one
        # polynomial comes with several lists: a candidate factor's reached roots, one of
        # its other roots alone (a sweep line there), or every root in the window of a
        # line's minimal polynomial.
        self._solutions: dict[tuple[tuple[int, ...], tuple[int, ...], int, int],
                              _LineSolutions] = {}
        #: every cusp and vertical-turning pair of a piece (None: not certified everywhere)
        self._tangents: dict[tuple[int, int], list[Preimage] | None] = {}
        #: complete fibers (every piece) on candidate lines, by factor index and the
        #: first of the roots solved together (its reached roots, or one alone)
        self._full: dict[tuple[int, int], dict[int, list[list[Preimage]]]] = {}
        #: fibers of other lines, by the coefficients of their minimal polynomial
        self._other: dict[tuple[int, ...], tuple[list[RealAlgebraic], dict]] = {}
        #: :meth:`monotone_arc` by the charts' identity
        self._arcs: dict[tuple[int, int], MonotoneArc | None] = {}
        #: the exact x of the arcs' ends, by :func:`pair_key` (:meth:`_end_x`)
        self._end_xs: dict[tuple, list[tuple[Preimage, RealAlgebraic]]] = {}
        #: :meth:`_affine_along` by the charts' and the root's identity (the entry keeps
        #: its root alive)
        self._affine: dict[tuple[int, int, int], tuple[RealAlgebraic, _Affine | None]] = {}

    @cached_property
    def candidate_fibers(self) -> dict[int, list[list[Preimage]]]:
        """The points of Γ in the window on each candidate line where a self-intersection
        can be (:meth:`CandidateLines.reached_roots`; keyed by its index in
        ``lines.line_roots``), as groups of preimages: one group per point of the plane.
        Only the pieces that can meet on a factor's lines are solved."""
        out: dict[int, list[list[Preimage]]] = {}
        offset = 0
        for f, factor in enumerate(self.lines.candidates):
            m, roots = factor.polynomial, self.lines.reached_roots(f)
            if roots:
                self.progress(f"points of the envelope on {len(roots)} candidate line(s)")
                groups = self.groups(m, roots, self.lines.sorted_line_roots,
                                     self.lines.pieces_meeting_on(m))
                # by the index among every candidate line (lines.line_roots)
                place = {id(r): k for k, r in enumerate(factor.roots)}
                out.update({offset + place[id(roots[k])]: g for k, g in groups.items()})
            offset += len(factor.roots)
        return out

    def fiber_at(self, line: RealAlgebraic) -> Fiber:
        """The fiber of the vertical line x = ``line`` over every piece."""
        c = line.as_rational()
        points = None if c is None else self._segment_fiber(c)
        if points is not None:
            return Fiber(line, points)
        place = self.lines.candidate_place(line)
        if place is not None:
            f, k = place
            factor = self.lines.candidates[f]
            root = factor.roots[k]
            # With the other reached roots (whose pieces the self-intersection search
            # solved already), or alone.
            reached = self.lines.reached_roots(f)
            roots = reached if any(r is root for r in reached) else [root]
            solved = (f, id(roots[0]))
            if solved not in self._full:
                self._full[solved] = self.groups(factor.polynomial, roots,
                                                 self.lines.sorted_line_roots)
            j = next(i for i, r in enumerate(roots) if r is root)
            return Fiber(line, self._full[solved].get(j, []))
        minimal = line.minimal_polynomial()
        key = tuple(int(c) for c in minimal.coeffs())
        if key not in self._other:
            # All real roots of the minimal polynomial in the window: the fiber system
            # finds the points on every one of them, and each must be told apart.
            roots = real_roots(minimal, *self.solver.window.x_range)
            m = _RING.from_dict({(i, 0, 0, 0): c for i, c in enumerate(minimal.coeffs())
                                 if c != 0})
            groups = self.groups(m, roots, self.lines.sorted_line_roots.plus(roots))
            self._other[key] = (roots, groups)
        roots, groups = self._other[key]
        k = next(i for i, r in enumerate(roots) if r == line)
        return Fiber(line, groups.get(k, []))

    def _segment_fiber(self, c: fmpq) -> list[list[Preimage]] | None:
        """When every piece is a segment that is not vertical with rational ends, the
        fiber of the rational line x = c in closed form, grouped by exact point: each
        piece over the line has one exact pair there (:meth:`straight_on_line`), and
        pairs at one point are a group — no candidate lines, so the implicit envelope
        of a segment sweep is never made. None for other sweeps."""
        if self._segments is None:
            return None
        at: dict[tuple[int, int], list[Preimage]] = {}
        for ca, cb in self.pieces.over_lines(self.pieces.pieces, [c]):
            for pair in self.straight_on_line(ca, cb, c) or ():
                point = self.solver.geometry.exact_point(pair)
                assert point is not None, "a straight piece's pair at a rational parameter"
                if self.bounding(pair):
                    at.setdefault((int(point[1].p), int(point[1].q)), []).append(pair)
        return list(at.values())

    def points_on_rational_line(self, c: fmpq) -> list[Preimage]:
        """The pairs generating the points of Γ in the window on x = c, for a rational c
        strictly between two critical lines (there every point is simple and has one
        generating pair; unsorted, not cached)."""
        out = []
        # c is inside the x-range: with the user's axes, the point's x needs no test
        exact = None if self.solver.window.turned else "x"
        for ca, cb in self.pieces.over_lines(self.pieces.pieces, [c]):
            found = self.straight_on_line(ca, cb, c)
            if found is None:
                nx, _, den = self.pieces.map(ca, cb)
                line = nx * c.q - den * c.p
                found = self.solver.solve(line, self.pieces.jacobian(ca, cb), ca, cb,
                                          bounding_only=True)
            out += [p for p in found
                    if self.solver.in_window(p, exact_side=exact) and self.bounding(p)]
        return out

    def straight_on_line(self, ca: Chart, cb: Chart, c: fmpq) -> list[Preimage] | None:
        """The pair of a straight piece (:mod:`.segments`) on the rational line x = c in
        closed form: one exact parameter, kept when in the piece's range and its point
        is not outside the closed window (exactly; the solvers prune what their balls
        put outside); None for other pieces (solved in general)."""
        piece = self.solver.geometry.straight(ca, cb)
        if piece is None or piece.direction[0] == 0:
            return None
        span = piece.x_span  # the parameter is monotone in x: its range is an x-range
        if span is not None and not span[0] <= c <= span[1]:
            return []
        w = piece.parameter_at_x(c)
        assert w is not None, "not vertical"
        if span is None and not in_range(w, ca if piece.moving == "u" else cb):
            return []
        point = piece.point(w)
        if self.solver.window.point_outside(point):
            return []
        return [_straight_pair(piece, ca, cb, w, point)]

    def segments_starting_at(self, c: fmpq) -> list[Preimage] | None:
        """When every piece is a segment that is not vertical with rational ends (a
        polygon sum's), the pairs at the left ends on the line x = c of those in the
        window and able to bound the sum (the filters of a fiber); None otherwise."""
        starts = self._segment_starts
        if starts is None:
            return None
        return [p for p in starts.get(c, []) if self.solver.in_window(p) and self.bounding(p)]

    @cached_property
    def _segment_starts(self) -> dict[fmpq, list[Preimage]] | None:
        """Every piece's pair at its left end, by its x, when all are segments that are
        not vertical with rational ranges; None otherwise."""
        segments = self._segments
        if segments is None:
            return None
        out: dict[fmpq, list[Preimage]] = {}
        for ca, cb, piece in segments:
            assert piece.span is not None and piece.x_span is not None  # (_segments)
            w = piece.span[0] if piece.direction[0] > 0 else piece.span[1]
            out.setdefault(piece.x_span[0], []).append(_straight_pair(piece, ca, cb, w,
                                                                      piece.point(w)))
        return out

    @cached_property
    def _segments(self) -> list[tuple[Chart, Chart, StraightPiece]] | None:
        """Every piece with its closed form when all are segments that are not vertical
        with rational ranges (a polygon sum's); None otherwise."""
        out = []
        for ca, cb in self.pieces.pieces:
            piece = self.solver.geometry.straight(ca, cb)
            if piece is None or piece.span is None or piece.x_span is None:
                return None
            out.append((ca, cb, piece))
        return out

    def segment_crossings(self) -> list[list[Preimage]] | None:
        """When every piece is a segment that is not vertical with rational ends (a
        polygon sum's), the points where two of them on different lines meet (crossing,
        touching or sharing an end), each as the group of the pairs of every piece through
        it that can bound the sum: Cramer's rule on the pieces' closed forms, exact
        rationals (two on one line are copies merged to meet end to end only, one
        implicit factor: left to the endpoints, as the candidate lines do). Pairs whose
        boxes do not meet are not solved. None for other sweeps (:attr:`candidate_fibers`
        finds theirs)."""
        segments = self._segments
        if segments is None:
            return None
        boxes = [_box(piece) for _, _, piece in segments]
        order = sorted(range(len(segments)), key=lambda k: boxes[k][0])
        # by the point's exact coordinates as integers (hashing an fmpq makes a Fraction)
        at: dict[tuple[int, ...], dict[tuple[int, int], Preimage]] = {}
        active: list[int] = []
        for k in order:
            x0, _, y0, y1 = boxes[k]
            active = [a for a in active if boxes[a][1] >= x0]
            for a in active:
                if boxes[a][2] > y1 or boxes[a][3] < y0:
                    continue
                for index, w, point in _crossing(segments[a][2], segments[k][2]):
                    ca, cb, piece = segments[(a, k)[index]]
                    key = tuple(int(n) for c in point for n in (c.p, c.q))
                    at.setdefault(key, {})[id(ca), id(cb)] = _straight_pair(
                        piece, ca, cb, w, point)
            active.append(k)
        groups = [[p for p in pairs.values() if self.bounding(p)] for pairs in at.values()]
        return [g for g in groups if g]

    def along_straight_piece(self, pair: Preimage, c: fmpq) -> Preimage | None:
        """The pair of ``pair``'s piece on the line x = c when that piece is a segment
        that is not vertical (None otherwise), with no range or window test: for a
        sweep arc leaving a point along such a piece, its one point on a line x = c of
        its strip (between two critical lines the arc neither ends nor leaves the
        window: those are characteristic points)."""
        ca, cb = pair.chart_a, pair.chart_b
        piece = self.solver.geometry.straight(ca, cb)
        w = None if piece is None else piece.parameter_at_x(c)
        if piece is None or w is None:
            return None
        return _straight_pair(piece, ca, cb, w, piece.point(w))

    def along_piece(self, pair: Preimage, c: fmpq) -> Preimage | None:
        """The pair of the arc leaving a critical line at ``pair`` on the rational line
        x = c inside its strip, when the piece tells it in closed form (None otherwise:
        the sweep solves the line's fiber). Inside the strip the arc neither ends,
        turns nor leaves the window (those are characteristic points), so it is the
        piece's one point on x = c where the piece has only one there:

        * a non-vertical segment: :meth:`along_straight_piece`;
        * a piece whose curve J = 0 of the parameter plane is in one parameter w alone
          (an edge ⊕ a curve at one of the curve's points of parallel tangent: a
          segment too, at an algebraic w), at ``pair``'s own w: the root of x = c
          linear in the other parameter, in closed form in the field of a w of degree 2
          (:meth:`_affine_along`), else by :func:`~minkowski_exact.algebra.systems.
          solve_above` (w's number is shared, and so is its refinement);
        * an end copy (w = e: a corner's copy of the other curve), when x = c has one
          root in its range, a bounded one (a filled sum's fan: the main chart of a
          closed curve leaves out its point at infinity, which x = c may pass through).

        On such a piece the pairs keep the one that can bound a filled sum (an end
        copy's are all kept; a segment's normals are constant along it), so no test."""
        straight = self.along_straight_piece(pair, c)
        if straight is not None:
            return straight
        ca, cb = pair.chart_a, pair.chart_b
        pinned = self.solver.pinned(ca, cb)
        if pinned is None:
            return None
        w = pinned.variable
        z = "v" if w == "u" else "u"
        if not has_bounded_range(cb if z == "v" else ca):
            # A closed curve's main chart leaves out its point at s = ∞, which the line may
            # meet (a corner's whole copy of a circle): not the one root it seems.
            return None
        own = getattr(pair, w)
        box = pinned.box_of(own)  # (isolating among the roots of J, as a solver's box)
        if box is None:
            return None
        edge = self._on_edge(ca, cb, w, own, RealAlgebraic.from_rational(c))
        if edge is not None:  # (an edge's offset: in closed form)
            return edge if in_range(getattr(edge, z), cb if z == "v" else ca) else None
        nx, _, den = self.pieces.map(ca, cb)
        found = solve_above(nx * c.q - den * c.p, ("u", "v"), w, own, box,
                            solving_domain(ca, cb)[z], prec_cap=self.solver.prec_cap)
        inside = [] if found is None else [
            s for s in found if in_range(s.values[z], cb if z == "v" else ca)]
        if len(inside) != 1:
            return None
        s = inside[0]
        return Preimage(ca, cb, s.values["u"], s.values["v"], dict(s.box))

    def _edge_crossing(self, ca: Chart, cb: Chart, root: RealAlgebraic
                       ) -> Callable[[RealAlgebraic], Preimage | None] | None:
        """For a monotone arc of a piece whose J is in one parameter w, at its line w = s
        (``root``, the number its ends share): the function that gives its pair on a
        line x = r strictly inside its x-range (where it is one point, in range and in
        the window as all the arc's points are) along an edge's offset
        (:meth:`_on_edge`), and None on other pieces (the line is then solved). None for
        a piece with a J in both parameters."""
        pinned = self.solver.pinned(ca, cb)
        if pinned is None:
            return None
        w = pinned.variable
        return lambda r: self._on_edge(ca, cb, w, root, r)

    def _on_edge(self, ca: Chart, cb: Chart, w: str, root: RealAlgebraic,
                 line: RealAlgebraic) -> Preimage | None:
        """The pair of an edge's offset above the root s of its J in w on the line
        x = ``line``: z = r·κ − μ (:meth:`_affine_along`), in closed form for a rational
        r, else implicit (:func:`~minkowski_exact.algebra.real_algebraic.
        affine_over_quadratic`: no resultant until an exact test needs one); its box is
        s's isolating interval among the roots of J times one about z (above s the line
        meets the edge once). Not tested against the piece's range. None for other
        pieces and roots."""
        affine = self._affine_along(ca, cb, w, root)
        pinned = self.solver.pinned(ca, cb)
        box = None if pinned is None else pinned.box_of(root)
        if affine is None or box is None:
            return None
        value = affine_over_quadratic(line, *affine, root)
        z = "v" if w == "u" else "u"
        q = value.known_rational()
        values = {w: root, z: value}
        return Preimage(ca, cb, values["u"], values["v"], {
            w: box, z: (value.lo, value.hi) if q is None else (q - 1, q + 1)})

    def _affine_along(self, ca: Chart, cb: Chart, w: str, root: RealAlgebraic
                      ) -> _Affine | None:
        """For a piece whose x is (A(w)·z + B(w))/E(w) (an edge ⊕ a curve: the map is
        linear along the edge, with the curve's denominator) and a root s of degree 2 of
        its J in w: (κ, μ) with E(s)/A(s) = κ₀ + κ₁·s and B(s)/A(s) = μ₀ + μ₁·s
        (:func:`~minkowski_exact.algebra.real_algebraic.quadratic_field_coordinates`),
        so that on x = r the piece is at z = r·κ − μ. None for other pieces and roots,
        and where A(s) = 0 (x does not move along z). Made once per piece and root: the
        sweep asks at every strip and at every line that crosses the edge."""
        key = (id(ca), id(cb), id(root))
        if key not in self._affine:
            self._affine[key] = (root, self._find_affine_along(ca, cb, w, root))
        return self._affine[key][1]

    def _find_affine_along(self, ca: Chart, cb: Chart, w: str, root: RealAlgebraic
                           ) -> _Affine | None:
        if root.known_rational() is not None or root.minimal_polynomial().degree() != 2:
            return None
        z = "v" if w == "u" else "u"
        nx, _, den = self.pieces.map(ca, cb)
        if nx.degrees()[RING_NAMES.index(z)] != 1 or den.degrees()[RING_NAMES.index(z)] != 0:
            return None
        (b, a), (e,) = coefficients_in(nx, w, z), coefficients_in(den, w, z)
        kappa = quadratic_field_coordinates(fmpq_poly(e), fmpq_poly(a), root)
        mu = quadratic_field_coordinates(fmpq_poly(b), fmpq_poly(a), root)
        return None if kappa is None or mu is None else (kappa, mu)

    def monotone_arc(self, ca: Chart, cb: Chart) -> MonotoneArc | None:
        """The piece as a :class:`MonotoneArc`, when it is one: its J is in one parameter
        w and a filled sum keeps the pairs of one line w = s of J = 0 only
        (:meth:`Pieces.bounding_lines`; an end copy's is its end), the other parameter's
        range is bounded and both its ends are endpoints found in the window, its
        envelope boxes lie inside the window (so its cusp and vertical turning pairs
        were all found: the solvers prune none) and it has none, and its two ends have
        different exact x. On such an arc x is strictly monotone: it is critical only
        at those pairs (:meth:`Envelope.critical_preimages`). None otherwise; made once
        per piece. The exact x of each end is kept on its found point for the sweep."""
        key = (id(ca), id(cb))
        if key not in self._arcs:
            self._arcs[key] = self._find_monotone_arc(ca, cb)
        return self._arcs[key]

    def made_monotone_arc(self, ca: Chart, cb: Chart) -> MonotoneArc | None:
        """:meth:`monotone_arc` if the fibers made it already (solving a line over the
        piece), else None without making it: a polygon sum's pieces never need it."""
        return self._arcs.get((id(ca), id(cb)))

    def _find_monotone_arc(self, ca: Chart, cb: Chart) -> MonotoneArc | None:
        key = (id(ca), id(cb))
        lines = None if parameters_at_infinity(ca, cb) else self.pieces.bounding_lines(ca, cb)
        boxes = self.pieces.envelope_boxes(ca, cb)
        if (lines is None or len(lines[1]) != 1 or boxes is None or key in self._bent
                or not all(self.solver.window.contains_box(b) for b in boxes)):
            return None
        w, (line,) = lines
        z, chart = ("v", cb) if w == "u" else ("u", ca)
        if not has_bounded_range(chart):
            return None
        ends = [(p, point) for p, point in self._ends_of.get(key, [])
                if getattr(p, w) == line]
        low, high = (next(((p, point) for p, point in ends if getattr(p, z) == bound), None)
                     for bound in (chart.lo, chart.hi))
        if low is None or high is None:
            return None
        xs = []
        for p, point in (low, high):
            x = self._end_x(p)
            point.x_exact = point.x_exact or x  # (the sweep's exact_x of its record)
            xs.append(x)
        order = xs[0].compare(xs[1])
        if order == 0:
            return None
        crossing = self._edge_crossing(ca, cb, getattr(low[0], w))
        if order < 0:
            return MonotoneArc((low[0], high[0]), (xs[0], xs[1]), crossing)
        return MonotoneArc((high[0], low[0]), (xs[1], xs[0]), crossing)

    def _end_x(self, p: Preimage) -> RealAlgebraic:
        """The exact x of an arc's end, made once per pair of curve points: the two
        pieces meeting at a joint end at the same pair (an edge's offset and the
        corner's copy), which maps to one point."""
        key = pair_key(p, self.pieces.joints)
        known = self._end_xs.setdefault(key, [])
        x = next((x for q, x in known if self.pieces.same_pair(p, q)), None)
        if x is None:
            x = self.solver.exact_x(p)
            known.append((p, x))
        return x

    @cached_property
    def _bent(self) -> set[tuple[int, int]]:
        """The pieces with a cusp or a vertical turning pair (by the charts' identity)."""
        return {(id(c.pair.chart_a), id(c.pair.chart_b)) for c in self.search.points.critical
                if c.vertical}

    @cached_property
    def _ends_of(self) -> dict[tuple[int, int], list[tuple[Preimage, FoundPoint]]]:
        """The pairs of the endpoints found (in the window, able to bound), by their
        charts' identity, each with its found point."""
        out: dict[tuple[int, int], list[tuple[Preimage, FoundPoint]]] = {}
        for point in self.search.points.found:
            if point.kind == "endpoint":
                for p in point.preimages:
                    out.setdefault((id(p.chart_a), id(p.chart_b)), []).append((p, point))
        return out

    def groups(self, m: fmpz_mpoly, roots: list[RealAlgebraic], all_roots: SortedRoots,
               pieces: Sequence[ChartPair] | None = None) -> dict[int, list[list[Preimage]]]:
        """The points of Γ on the lines x = roots[k] (the real roots of m in the window),
        by k, grouped into points of the plane; ``all_roots`` are every line a point may
        have to be told from."""
        fiber: dict[int, list[Preimage]] = {}
        # Cusps and vertical turning points on these lines are double solutions of the
        # fiber system; they are certified already, so they are passed as known solutions.
        known = self.critical_pairs_on(m)
        outside = self.lines.roots_outside(m)
        key = tuple(_coefficients(m))
        lines = tuple(id(r) for r in roots)  # alive: the factors and _other hold them
        # One rational line (m of degree 1): every solution of {m(x) = 0, J = 0} is on it,
        # and a straight piece's is its closed form.
        rational = roots[0].as_rational() if len(roots) == 1 and len(key) == 2 else None
        for ca, cb in self.pieces.over_lines(self.pieces.pieces if pieces is None else pieces,
                                        roots):
            slot = (key, lines, id(ca), id(cb))
            if slot not in self._solutions:
                straight = None if rational is None else self.straight_on_line(ca, cb, rational)
                found = None if straight is None else [(0, pre) for pre in straight]
                if found is None:
                    arc = self.monotone_arc(ca, cb)
                    found = None if arc is None else arc.on_lines(roots)
                if found is None:
                    found = self.copy_on_lines(m, roots, all_roots, outside, ca, cb)
                if found is None:
                    found = self.line_by_line(m, roots, all_roots, outside, ca, cb, known)
                if found is None and self.empty_at_infinity(m, ca, cb):
                    found = []
                if found is None:
                    found = self.composed(m, roots, all_roots, outside, ca, cb, known)
                # only the pairs the sweep sees are kept (each tested once)
                self._solutions[slot] = [(k, pre) for k, pre in found if self.bounding(pre)]
            for k, pre in self._solutions[slot]:
                fiber.setdefault(k, []).append(pre)
        return {k: self.coincidence.groups(pres, roots[k], all_roots)
                for k, pres in fiber.items()}

    def critical_pairs_on(self, m: fmpz_mpoly) -> list[Preimage]:
        """The cusp and vertical-turning pairs whose x is a root of the factor m of D.

        On those lines they are (double) solutions of the fiber system {m(x) = 0, J = 0}.
        """
        target = self.lines.index_of(m)
        if target is None:
            return []
        return [c.pair for c in self.search.points.critical
                if c.vertical and self.lines.factor_of(c.pair) == target]

    def copy_on_lines(self, m: fmpz_mpoly, roots: list[RealAlgebraic],
                      all_roots: SortedRoots, outside: list[RealAlgebraic],
                      ca: Chart, cb: Chart) -> _LineSolutions | None:
        """The fiber of an end copy pinned to a rational end e (a corner's copy of the
        other curve) on the lines of m: the copy is a curve of one parameter w, so its
        points there are the real roots of D(e, w)^d·m(Nx(e, w)/D(e, w)) in its range —
        one polynomial in w, with no system, Jacobian or box — each assigned to its line
        (:meth:`CandidateLines.line_of`) and dropped when its ball is certainly outside
        the window (the solvers' pruning). None for other pieces, a chart at infinity, an
        irrational end, and a multiple root (a vertical tangent of the copy on a line:
        :meth:`composed` takes those as known)."""
        pinned = self.solver.pinned(ca, cb)
        if pinned is None or not is_end_copy(ca, cb):
            return None
        e = pinned.roots[0].known_rational()
        if e is None:
            return None
        w, chart = ("v", cb) if ca.end else ("u", ca)
        pin = "u" if w == "v" else "v"
        nx, _, den = self.pieces.map(ca, cb)
        scale = max(p.degrees()[RING_NAMES.index(pin)] for p in (nx, den))
        on_copy = [_at_rational(p, pin, e, scale) for p in (nx, den)]
        polynomial = homogeneous_composition(_coefficients(m), *on_copy)
        if polynomial.is_zero():
            return None
        slots = PinnedRoots(polynomial, w, *solving_domain(ca, cb)[w])
        if slots.multiple:
            return None
        fixed = pinned.roots[0]
        prune = self.solver.outside_test(ca, cb, on_envelope=True)
        out: _LineSolutions = []
        for root, isolating in slots.boxes():
            if not in_range(root, chart):
                continue
            u, v = (fixed, root) if w == "v" else (root, fixed)
            box = {w: isolating, "u" if w == "v" else "v": (e - 1, e + 1)}
            pre = Preimage(ca, cb, u, v, box)
            balls = pre.balls(16)
            if prune(balls["u"], balls["v"]):
                continue
            line = self.lines.line_of(pre, roots, all_roots, outside)
            if line is not None:
                out.append((line, pre))
        return out

    def composed(self, m: fmpz_mpoly, roots: list[RealAlgebraic],
                  all_roots: SortedRoots, outside: list[RealAlgebraic],
                  ca: Chart, cb: Chart, known: Sequence[Preimage]) -> _LineSolutions:
        """The fiber of one piece from the composed system {D^d·m(Nx/D) = 0, J = 0}."""
        nx, _, den = self.pieces.map(ca, cb)
        g = compose_x(m, nx, den)
        pres = self.solver.solve(g, self.pieces.jacobian(ca, cb), ca, cb, known=known)
        return [(k, pre) for pre in pres
                if (k := self.lines.line_of(pre, roots, all_roots, outside)) is not None]

    def line_by_line(self, m: fmpz_mpoly, roots: list[RealAlgebraic],
                      all_roots: SortedRoots, outside: list[RealAlgebraic],
                      ca: Chart, cb: Chart, known: Sequence[Preimage],
                      ) -> _LineSolutions | None:
        """The fiber of one piece on each line x = roots[k], solved line by line, as
        (k, pair); the cusps and vertical tangents (``known``) are the tangent solutions
        of their lines. None where that does not apply: at-infinity and end charts, or
        other multiple solutions on the lines of m."""
        if parameters_at_infinity(ca, cb) or is_end_copy(ca, cb):
            return None
        check_deadline()
        tangent: list[list[dict[str, RealAlgebraic]]] = [[] for _ in roots]
        # Only the lines of a factor of D can be tangent to Γ (other lines need none).
        target = self.lines.index_of(m)
        if target is not None:
            mine = [p for p in known if p.chart_a == ca and p.chart_b == cb]
            everywhere = self._tangent_pairs(ca, cb)
            if everywhere is None:
                return None
            seen: list[Preimage] = []
            try:
                for p in everywhere:
                    # A pair both cusp and vertical turning point is divided out once.
                    if (any(self.pieces.same_pair(q, p) for q in seen)
                            or self.lines.factor_of(p) != target):
                        continue  # a repeat, or on the line of another factor of D
                    seen.append(p)
                    # The same pair as a known one keeps the known objects.
                    p = next((q for q in mine if self.pieces.same_pair(q, p)), p)
                    k = self.lines.line_of(p, roots, all_roots, outside)
                    if k is not None:
                        tangent[k].append({"u": p.u, "v": p.v})
            except NonGenericError:
                return None  # far outside the window: the composed systems prune there
        nx, _, den = self.pieces.map(ca, cb)
        jac, line = self.pieces.jacobian(ca, cb), to_fmpz_poly(m)
        domain, prune = solving_domain(ca, cb), self.solver.outside_test(ca, cb, on_envelope=True)
        cap = self.solver.prec_cap
        # A straight piece's line of J = 0 (no tangent solutions): solved directly, its
        # lines of pairs that cannot bound a filled sum skipped (dropped below anyway).
        found = (None if any(tangent) else solve_linear_on_lines(
            nx, den, jac, ("u", "v"), "x", line, roots, domain, prec_cap=cap,
            outside=self.solver.outside_test(ca, cb, bounding_only=True, on_envelope=True),
            pinned=self.solver.pinned(ca, cb)))
        if found is None:
            found = solve_on_lines(nx, den, jac, ("u", "v"), "x", line, roots, domain,
                                   prec_cap=cap, outside=prune, tangent=tangent)
        if found is None:
            return None
        return [(k, Preimage(ca, cb, s.values["u"], s.values["v"], dict(s.box)))
                for k, sols in enumerate(found) for s in sols
                if in_range(s.values["u"], ca) and in_range(s.values["v"], cb)]

    def empty_at_infinity(self, m: fmpz_mpoly, ca: Chart, cb: Chart) -> bool:
        """For a piece with a chart at s = ∞ (solved on its line s = 0 only): whether no
        point (s = 0, v) of J = 0 maps into a line of m, proven exactly when
        D^d·m(Nx/D) and J restricted to s = 0 have no common root (complex ones included).
        Composing after the substitution is cheap; the composed system of the whole plane
        (degree 217 for random_poly_8: 1.8 s) is then not needed."""
        fixed = parameters_at_infinity(ca, cb)
        if not fixed:
            return False
        nx, _, den = self.pieces.map(ca, cb)
        jac = self.pieces.jacobian(ca, cb)
        for name in fixed:
            # Not `substitute`: it makes the result primitive, and x = Nx/D needs both
            # with their common scale.
            nx, den, jac = (_at_rational(p, name, fmpq(0)) for p in (nx, den, jac))
        on_lines = homogeneous_composition(_coefficients(m), nx, den)
        if jac.is_zero() or on_lines.is_zero():
            return False
        return bool(jac.gcd(on_lines).is_constant())

    def _tangent_pairs(self, ca: Chart, cb: Chart) -> list[Preimage] | None:
        """Every cusp and vertical-turning pair of a main piece, in the window or not (the
        characteristic points only need those in the window; a line through the window
        is also tangent to Γ outside it, and line-by-line fibers divide all of them out).
        None if that cannot be certified outside the window (e.g. a degenerate pair there):
        the fibers are then solved by the composed systems, which drop outside boxes."""
        key = (id(ca), id(cb))
        if key not in self._tangents:
            try:
                found: list[Preimage] | None = [
                    *self.search.turning_pairs(ca, cb, "x", in_window_only=False),
                    *self.search.cusp_pairs(ca, cb, in_window_only=False)]
            except (NonGenericError, PrecisionCapError):
                found = None
            self._tangents[key] = found
        return self._tangents[key]


def _straight_pair(piece: StraightPiece, ca: Chart, cb: Chart, w: fmpq,
                   point: tuple[fmpq, fmpq]) -> Preimage:
    """The pair of a straight piece at its rational parameter w, with its exact point."""
    moving, fixed = RealAlgebraic.from_rational(w), piece.fixed_number
    u, v = (moving, fixed) if piece.moving == "u" else (fixed, moving)
    box = {piece.moving: (w - 1, w + 1), "v" if piece.moving == "u" else "u": piece.fixed_box}
    return Preimage(ca, cb, u, v, box, exact=point)


def _box(piece: StraightPiece) -> tuple[fmpq, fmpq, fmpq, fmpq]:
    """(xmin, xmax, ymin, ymax) of a segment with a rational range."""
    assert piece.span is not None
    (ax, ay), (bx, by) = (piece.point(w) for w in piece.span)
    return min(ax, bx), max(ax, bx), min(ay, by), max(ay, by)


def _crossing(first: StraightPiece, second: StraightPiece
              ) -> list[tuple[int, fmpq, tuple[fmpq, fmpq]]]:
    """Where two segments on different lines meet: (0 or 1 for the piece, its parameter,
    the point) for each, or nothing (parallel lines, or the point outside a range)."""
    (ox, oy), (dx, dy) = first.origin, first.direction
    (px, py), (ex, ey) = second.origin, second.direction
    cross = dx * ey - dy * ex
    if cross == 0:
        return []
    rx, ry = px - ox, py - oy
    s, t = (rx * ey - ry * ex) / cross, (rx * dy - ry * dx) / cross
    assert first.span is not None and second.span is not None  # segments
    if not (first.span[0] <= s <= first.span[1] and second.span[0] <= t <= second.span[1]):
        return []
    point = first.point(s)
    return [(0, s, point), (1, t, point)]


def _coefficients(m: fmpz_mpoly) -> list[int]:
    """The coefficients of a polynomial in x alone, from degree 0 up."""
    return [int(c) for c in to_fmpz_poly(m).coeffs()]


def compose_x(m: fmpz_mpoly, nx: fmpz_mpoly, den: fmpz_mpoly) -> fmpz_mpoly:
    """Numerator of m(Nx/D): sum of c_k Nx^k D^(d-k). It is evaluated on boxes in that
    form (``register_composition``): expanded it has deg(m) times more terms."""
    coeffs = _coefficients(m)
    total = homogeneous_composition(coeffs, nx, den)
    register_composition(total, coeffs, nx, den, ("u", "v"))
    return total


def _at_rational(p: fmpz_mpoly, var: str, q: fmpq, scale: int | None = None) -> fmpz_mpoly:
    """q.q^scale · p with ``var`` = q, exactly (no normalization). ``scale``, at least the
    degree of p in var (that degree by default), is one for the polynomials of one map:
    they keep their common factor, as x = Nx/D needs. At q = 0: the terms free of var.

    >>> _, _, u, v = _RING.gens()
    >>> _at_rational(u**2 * v + u, "u", fmpq(1, 2)) == v + 2   # 4 · (v/4 + 1/2)
    True
    >>> _at_rational(u**2 * v + u + v, "u", fmpq(0)) == v
    True
    """
    k = RING_NAMES.index(var)
    scale = p.degrees()[k] if scale is None else scale
    out: dict[tuple[int, ...], int] = {}
    for monom, c in p.terms():
        rest = tuple(0 if i == k else d for i, d in enumerate(monom))
        out[rest] = out.get(rest, 0) + int(c) * int(q.p) ** monom[k] * int(q.q) ** (
            scale - monom[k])
    return _RING.from_dict(out)
