"""Straight pieces of Γ in closed form: the sweep's exact fast path (issue 29, item 2).

An end copy of a straight piece with rational data — an edge of one shape translated to
a corner (or an end) of the other, α(u) + β(e) with β's parameter pinned to the end e,
whatever β's piece — is a segment of the plane, affine in its one moving parameter w:

    f(w) = origin + w · direction    (rational origin and direction).

Its point on a rational vertical line x = c is one rational parameter, and every point
it has there is a rational point, so the sweep's fibers, window tests, orders and
signs on rational lines are exact rational arithmetic: no resultant, root isolation,
Krawczyk box or precision ladder (CGAL's ``Arr_segment_traits_2`` likewise lets the
kind of a curve pick its predicates). Everything else — curved pieces, pieces on the
line at infinity, vertical segments (a whole segment on one line), algebraic lines —
keeps the general certified path.

Written here rather than taken from a library: the pieces are polynomials of the
envelope's own ring, and what is needed is the closed form of one of them.

>>> from flint import fmpq
>>> from minkowski_exact.curves import PiecewiseCurve
>>> from minkowski_exact.envelope.pieces import Pieces
>>> from minkowski_exact.convolution import MinkowskiSum
>>> a = PiecewiseCurve.polygon([(0, 0), (3, 1), (1, 2)])
>>> b = PiecewiseCurve.polygon([(0, 0), (2, -1), (1, 3)])
>>> pieces = Pieces(a, b, MinkowskiSum())
>>> ca, cb = next(p for p in pieces.end_copies if p[1].end)  # an edge of a ⊕ a corner of b
>>> piece = straight_piece(*pieces.map(ca, cb), ca, cb)
>>> piece.moving, piece.origin, piece.direction  # (0, 0) → (3, 1) at (2, -1)
('u', (2, -1), (3, 1))
>>> piece.point(piece.parameter_at_x(fmpq(3)))
(3, -2/3)

Two edges summed, a chart pair of the face test, are an affine map of (u, v): a point
of their parallelogram has one pair, by Cramer's rule.

>>> ca, cb = pieces.chart_pairs[0]  # (3u, u) + (2v, -v), u and v in [0, 1]
>>> pair = affine_pair(*pieces.map(ca, cb), ca, cb)
>>> pair.du, pair.dv, pair.parameters_at((fmpq(2), fmpq(0)))
((3, 1), (2, -1), (2/5, 2/5))
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

from flint import fmpq, fmpz_mpoly

from ..algebra.real_algebraic import RealAlgebraic
from ..convolution import RING_NAMES, Chart

__all__ = ["AffinePair", "StraightPiece", "affine_pair", "straight_piece", "translated_segment"]

Point = tuple[fmpq, fmpq]


@dataclass(frozen=True)
class StraightPiece:
    """A piece of Γ that is a segment: f(w) = ``origin`` + w · ``direction`` for its
    ``moving`` parameter w ("u" or "v"), the other one pinned to ``fixed``."""

    moving: str
    fixed: fmpq
    origin: Point
    direction: Point
    #: the moving parameter's range when it is rational (None: unbounded, or a turning
    #: fan's part between algebraic ends)
    span: tuple[fmpq, fmpq] | None = None

    def point(self, w: fmpq) -> Point:
        """The exact point at parameter w."""
        (x0, y0), (dx, dy) = self.origin, self.direction
        return x0 + w * dx, y0 + w * dy

    def parameter_at_x(self, c: fmpq) -> fmpq | None:
        """The parameter of the piece's point on the line x = c (None for a vertical
        segment, which meets its line in a whole segment: left to the general path)."""
        dx = self.direction[0]
        return None if dx == 0 else (c - self.origin[0]) / dx

    @cached_property
    def x_span(self) -> tuple[fmpq, fmpq] | None:
        """The least and greatest x of the piece (a non-vertical one with a rational
        :attr:`span`; None otherwise): the lines x = c it meets are those with c in it."""
        if self.span is None or self.direction[0] == 0:
            return None
        ends = [self.origin[0] + w * self.direction[0] for w in self.span]
        return min(ends), max(ends)

    @cached_property
    def fixed_number(self) -> RealAlgebraic:
        """The pinned parameter as a number (made once: a rational one never changes, so
        the piece's pairs share it)."""
        return RealAlgebraic.from_rational(self.fixed)

    @cached_property
    def fixed_box(self) -> tuple[fmpq, fmpq]:
        """An isolating interval of the pinned parameter (the solvers' (q − 1, q + 1) of
        a rational solution)."""
        return self.fixed - 1, self.fixed + 1


def straight_piece(nx: fmpz_mpoly, ny: fmpz_mpoly, den: fmpz_mpoly,
                   ca: Chart, cb: Chart) -> StraightPiece | None:
    """The closed form of a piece with map (nx/den, ny/den) in the ring (x, y, u, v) when
    it is an end copy of a straight piece: one chart pinned to a rational end (of any
    piece: a corner between a curve and a segment too), the other a main chart (not at
    infinity), and with the pinned value put in, den a non-zero constant and nx, ny of
    degree at most 1 in the moving parameter; None for any other piece."""
    if ca.end == cb.end or ca.at_infinity or cb.at_infinity:
        return None
    end, moving = (ca, "v") if ca.end else (cb, "u")
    fixed = end.lo
    if not isinstance(fixed, fmpq):
        return None
    w, pinned = RING_NAMES.index(moving), RING_NAMES.index("v" if moving == "u" else "u")
    # Each polynomial at the pinned value, as its coefficients of w^0 and w^1.
    rows: list[list[fmpq]] = []
    for p in (nx, ny, den):
        row = [fmpq(0), fmpq(0)]
        for monomial, c in p.terms():
            if monomial[w] > 1 or any(e for k, e in enumerate(monomial) if k not in (w, pinned)):
                return None  # curved in w, or x or y in the map: not a parametric segment
            row[monomial[w]] += c * fixed ** monomial[pinned]
        rows.append(row)
    (x0, dx), (y0, dy), (scale, den_w) = rows
    if den_w != 0 or scale == 0:
        return None
    chart = cb if moving == "v" else ca
    span = ((chart.lo, chart.hi) if isinstance(chart.lo, fmpq) and isinstance(chart.hi, fmpq)
            else None)
    return StraightPiece(moving, fixed, (x0 / scale, y0 / scale), (dx / scale, dy / scale),
                         span)


def translated_segment(ca: Chart, cb: Chart) -> StraightPiece | None:
    """:func:`straight_piece` for a Minkowski sum (f(u, v) = α(u) + β(v)) without the
    map: the pinned chart's point plus the moving chart's curve, when that curve is
    affine in its parameter (a polygon's edge); None for any other piece, whose map
    decides (a polygon sum's hundreds of copies each built the map's polynomials only
    to read these four numbers off it).

    >>> from minkowski_exact.curves import PiecewiseCurve
    >>> from minkowski_exact.envelope.pieces import Pieces
    >>> from minkowski_exact.convolution import MinkowskiSum
    >>> a = PiecewiseCurve.polygon([(0, 0), (3, 1), (1, 2)])
    >>> pieces = Pieces(a, PiecewiseCurve.polygon([(0, 0), (2, -1), (1, 3)]), MinkowskiSum())
    >>> all(translated_segment(ca, cb) == straight_piece(*pieces.map(ca, cb), ca, cb)
    ...     for ca, cb in pieces.end_copies)
    True
    """
    if ca.end == cb.end or ca.at_infinity or cb.at_infinity:
        return None
    (end, chart, moving) = (ca, cb, "v") if ca.end else (cb, ca, "u")
    fixed, curve = end.lo, chart.curve
    if not isinstance(fixed, fmpq) or not curve.is_affine:
        return None
    (px, py), scale = end.curve.point(fixed), curve.W[0]
    span = ((chart.lo, chart.hi) if isinstance(chart.lo, fmpq) and isinstance(chart.hi, fmpq)
            else None)
    return StraightPiece(moving, fixed, (px + curve.X[0] / scale, py + curve.Y[0] / scale),
                         (curve.X[1] / scale, curve.Y[1] / scale), span)


@dataclass(frozen=True)
class AffinePair:
    """A chart pair whose map is affine in both parameters (two segments summed):
    f(u, v) = ``origin`` + u · ``du`` + v · ``dv``, its image a parallelogram."""

    origin: Point
    du: Point
    dv: Point

    def parameters_at(self, point: Point) -> tuple[fmpq, fmpq] | None:
        """The one (u, v) with f(u, v) = ``point`` (Cramer's rule, exactly); None when
        du and dv are parallel (the image is a segment: left to the general path)."""
        det = self.du[0] * self.dv[1] - self.du[1] * self.dv[0]
        if det == 0:
            return None
        rx, ry = point[0] - self.origin[0], point[1] - self.origin[1]
        return ((rx * self.dv[1] - ry * self.dv[0]) / det,
                (self.du[0] * ry - self.du[1] * rx) / det)


def affine_pair(nx: fmpz_mpoly, ny: fmpz_mpoly, den: fmpz_mpoly,
                ca: Chart, cb: Chart) -> AffinePair | None:
    """The closed form of a chart pair of two main charts (neither an end nor at
    infinity) whose map (nx/den, ny/den) is affine: den a non-zero constant, nx and ny of
    degree at most 1 in u and in v with no uv term; None for any other pair (the
    module's example)."""
    if ca.end or cb.end or ca.at_infinity or cb.at_infinity:
        return None
    u, v = RING_NAMES.index("u"), RING_NAMES.index("v")
    rows: list[list[fmpq]] = []
    for p in (nx, ny, den):
        row = [fmpq(0), fmpq(0), fmpq(0)]  # constant, u and v coefficients
        for monomial, c in p.terms():
            degree = sum(monomial)
            if degree > 1 or (degree == 1 and monomial[u] + monomial[v] != 1):
                return None  # curved, a uv term, or x or y in the map
            row[0 if degree == 0 else 1 if monomial[u] else 2] += c
        rows.append(row)
    (x0, xu, xv), (y0, yu, yv), (scale, den_u, den_v) = rows
    if den_u != 0 or den_v != 0 or scale == 0:
        return None
    return AffinePair((x0 / scale, y0 / scale), (xu / scale, yu / scale),
                      (xv / scale, yv / scale))
