"""Straight pieces of Γ in closed form: the sweep's exact fast path (issue 29, item 2).

An end copy of a straight piece with rational data — an edge of one polygon translated
to a corner of the other, α(u) + β(e) with β's parameter pinned to the end e — is a
segment of the plane, affine in its one moving parameter w:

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
>>> ca, cb = pieces.end_copies[0]  # an edge of a ⊕ a corner of b
>>> piece = straight_piece(*pieces.map(ca, cb), ca, cb)
>>> piece.moving, piece.origin, piece.direction
('u', (4, 4), (-2, 1))
>>> piece.point(piece.parameter_at_x(fmpq(3)))
(3, 9/2)
"""

from __future__ import annotations

from dataclasses import dataclass

from flint import fmpq, fmpz_mpoly

from ..convolution import RING_NAMES, Chart

__all__ = ["StraightPiece", "straight_piece"]

Point = tuple[fmpq, fmpq]


@dataclass(frozen=True)
class StraightPiece:
    """A piece of Γ that is a segment: f(w) = ``origin`` + w · ``direction`` for its
    ``moving`` parameter w ("u" or "v"), the other one pinned to ``fixed``."""

    moving: str
    fixed: fmpq
    origin: Point
    direction: Point

    def point(self, w: fmpq) -> Point:
        """The exact point at parameter w."""
        (x0, y0), (dx, dy) = self.origin, self.direction
        return x0 + w * dx, y0 + w * dy

    def parameter_at_x(self, c: fmpq) -> fmpq | None:
        """The parameter of the piece's point on the line x = c (None for a vertical
        segment, which meets its line in a whole segment: left to the general path)."""
        dx = self.direction[0]
        return None if dx == 0 else (c - self.origin[0]) / dx

    @property
    def slope(self) -> fmpq | None:
        """dy/dx, exact (None when vertical)."""
        dx, dy = self.direction
        return None if dx == 0 else dy / dx


def straight_piece(nx: fmpz_mpoly, ny: fmpz_mpoly, den: fmpz_mpoly,
                   ca: Chart, cb: Chart) -> StraightPiece | None:
    """The closed form of a piece with map (nx/den, ny/den) in the ring (x, y, u, v) when
    it is an end copy of a straight piece: one chart pinned to a rational end, the other a
    main chart (not at infinity), den a constant and nx, ny of degree at most 1; None for
    any other piece."""
    if ca.end == cb.end or ca.at_infinity or cb.at_infinity:
        return None
    end, moving = (ca, "v") if ca.end else (cb, "u")
    fixed = end.lo
    if not isinstance(fixed, fmpq) or not den.is_constant() or den.is_zero():
        return None
    if any(p.total_degree() > 1 for p in (nx, ny)):
        return None
    scale = fmpq(int(den.leading_coefficient()))
    w, pinned = RING_NAMES.index(moving), RING_NAMES.index("v" if moving == "u" else "u")
    origin: list[fmpq] = []
    direction: list[fmpq] = []
    for p in (nx, ny):
        constant, slope = fmpq(0), fmpq(0)
        for monomial, c in p.terms():
            if monomial[w]:
                slope += c
            elif monomial[pinned]:
                constant += c * fixed
            elif any(monomial):
                return None  # x or y in the map: not a parametric piece
            else:
                constant += c
        origin.append(constant / scale)
        direction.append(slope / scale)
    return StraightPiece(moving, fixed, (origin[0], origin[1]), (direction[0], direction[1]))
