"""The candidate vertical lines of Γ: the real roots of D(x) = disc_y F · lc_y F.

A point of Γ with two distinct preimages is a singular point of F, and a cusp or a
vertical tangent of Γ is a point where F_y vanishes, so the x of each is a root of D.
For F = f_1 ⋯ f_k, disc_y F = ∏ disc_y f_i · ∏_{i<j} res_y(f_i, f_j)² up to a constant,
so D's factors come from each factor and each pair: far smaller polynomials than the
discriminant of the product. Each factor m of D remembers the factors of F it comes from
(``sources``): only their pieces can meet on a line x = root of m.

>>> from flint import fmpq
>>> from minkowski_exact.curves import Curve
>>> from minkowski_exact.convolution import MinkowskiSum
>>> from .implicit import implicit_equation
>>> pieces = Pieces(Curve.circle(1), Curve.circle(fmpq(1, 2)), MinkowskiSum())
>>> geometry = LocalGeometry(pieces)
>>> from .window import SweepWindow
>>> lines = CandidateLines(implicit_equation(pieces, geometry), pieces, geometry,
...                        SweepWindow((fmpq(-3), fmpq(3), fmpq(-3), fmpq(3))))
>>> sorted(str(r.as_rational()) for r in lines.line_roots)   # x = ±1/2, ±3/2
['-1/2', '-3/2', '1/2', '3/2']
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from functools import cached_property

from flint import fmpz_mpoly

from ..algebra.polys import (
    PolynomialIndex,
    irreducible_factors,
    resultant,
    to_fmpz_poly,
)
from ..algebra.precision import precision_ladder
from ..algebra.real_algebraic import RealAlgebraic, real_roots
from ..errors import TURN_HINT, NonGenericError
from ..limits import check_deadline
from .geometry import LocalGeometry
from .implicit import ImplicitEquation
from .pieces import ChartPair, Pieces, leading_coefficient
from .records import Preimage
from .solving import SortedRoots, unique_hit
from .window import SweepWindow, Window, float_x_range

__all__ = ["CandidateLines", "LineFactor"]


def _union_of(by_key: dict[tuple, list[list[Window] | None]],
              keys: set[tuple]) -> list[Window] | None:
    """The envelope boxes of the pieces with these keys (the owners of a factor of F), None
    if one is unbounded."""
    lists = [boxes for key in keys for boxes in by_key.get(key, [])]
    return None if any(b is None for b in lists) else [b for bs in lists if bs for b in bs]


def _pairs_that_may_meet(boxes: list[list[Window] | None]) -> list[tuple[int, int]]:
    """The pairs i < j (in order) whose box lists meet: the lists' x-ranges, rounded
    outward to floats, are swept in order of their left ends, so that only pairs whose
    ranges overlap are tested exactly (a shape of many pieces has thousands of factors)."""
    # No list (unbounded): everything; an empty list: nothing but the unbounded ones.
    ranges = [float_x_range(bs) for bs in boxes]
    out = []
    active: list[int] = []
    for k in sorted(range(len(ranges)), key=lambda k: ranges[k][0]):
        lo = ranges[k][0]
        active = [a for a in active if ranges[a][1] >= lo]
        out += [(min(a, k), max(a, k)) for a in active if _boxes_meet(boxes[a], boxes[k])]
        active.append(k)
    return sorted(out)


def _boxes_meet(first: list[Window] | None, second: list[Window] | None) -> bool:
    """Whether a box of one list meets a box of the other (closed boxes; None: any)."""
    if first is None or second is None:
        return True
    return any(a[0] <= b[1] and b[0] <= a[1] and a[2] <= b[3] and b[2] <= a[3]
               for a in first for b in second)


@dataclass
class LineFactor:
    """An irreducible factor m(x) of D with real roots, and the indices of the factors
    of F whose discriminant or pairwise resultant it divides: each such part's own
    (``origins``: {i} or {i, j}) and their union (:attr:`sources`)."""

    polynomial: fmpz_mpoly
    roots: list[RealAlgebraic]
    origins: list[frozenset[int]]

    @property
    def sources(self) -> set[int]:
        """Every factor of F that m comes from."""
        return set().union(*self.origins)


class CandidateLines:
    """The factors of D and their roots, and which line a point of Γ lies on."""

    def __init__(self, implicit: ImplicitEquation | Callable[[], ImplicitEquation],
                 pieces: Pieces, geometry: LocalGeometry, window: SweepWindow,
                 progress: Callable[[str], None] = lambda message: None) -> None:
        # F, or how to make it when first asked (a segment sweep's fibers never ask)
        self._implicit = implicit
        self.pieces = pieces
        self.geometry = geometry
        self.window = window
        self.prec_cap = geometry.prec_cap
        self.progress = progress
        # factor_of per pair (by identity; the entry keeps its pair alive): the fibers ask
        # it for every cusp and vertical tangent once per factor of D.
        self._factor_of: dict[int, tuple[Preimage, int]] = {}
        self._reached_roots: dict[int, list[RealAlgebraic]] = {}

    @cached_property
    def implicit(self) -> ImplicitEquation:
        """The implicit envelope F whose discriminant's roots are the lines."""
        return self._implicit if isinstance(self._implicit, ImplicitEquation) else self._implicit()

    @cached_property
    def factors(self) -> list[LineFactor]:
        """Irreducible factors of D = disc_y F · lc_y F with all their real roots."""
        if not self.implicit.factors:
            return []
        factors = self.implicit.factors
        if any(f.degrees()[1] == 0 for f in factors):
            raise NonGenericError("the envelope contains a vertical line", hint=TURN_HINT)
        self.progress(f"discriminant of the implicit envelope ({len(factors)} factor(s))")
        parts = [({i}, f.discriminant("y") * leading_coefficient(f, 1))
                 for i, f in enumerate(factors)]
        # Locality: two factors can only meet on Γ where pieces of both have points, so
        # a pair whose owners' envelope boxes are apart needs no resultant.
        boxes = self._owner_boxes
        parts += [({i, j}, resultant(factors[i], factors[j], "y"))
                  for i, j in _pairs_that_may_meet(boxes)]
        out: list[fmpz_mpoly] = []
        origins: list[list[frozenset[int]]] = []
        seen = PolynomialIndex()
        for origin, part in parts:
            for m, _ in irreducible_factors(part):
                k = seen.index(m)
                if k is None:
                    k = seen.add(m)
                    out.append(m)
                    origins.append([])
                origins[k].append(frozenset(origin))
        return [LineFactor(m, real_roots(to_fmpz_poly(m)), o)
                for m, o in zip(out, origins, strict=True)]

    @cached_property
    def _owner_boxes(self) -> list[list[Window] | None]:
        """Per factor of F, the envelope boxes of the pieces that own it (None: one is
        unbounded): every point of Γ on the factor is in one of them."""
        by_key: dict[tuple, list[list[Window] | None]] = {}
        for piece in self.pieces.pieces:
            by_key.setdefault(self.pieces.piece_key(*piece), []).append(
                self.pieces.envelope_boxes(*piece))
        return [_union_of(by_key, owners) for owners in self.implicit.owners]

    def _reached(self, root: RealAlgebraic, factor: LineFactor) -> bool:
        """Whether the line x = root can carry a self-intersection of Γ: for one part of
        D the root divides, the owners of each of its factors of F have a box over that
        x (two pairs of one point of Γ lie on pieces of f, or of f and g; exact
        comparisons)."""
        def over(i: int) -> bool:
            boxes = self._owner_boxes[i]
            return boxes is None or any(b[0] <= root <= b[1] for b in boxes)

        return any(all(over(i) for i in origin) for origin in factor.origins)

    @cached_property
    def candidates(self) -> list[LineFactor]:
        """The factors with real roots in the window's x-range, with those roots only:
        the vertical lines that can carry singular points (and that a point's x is told
        apart from)."""
        xmin, xmax = self.window.x_range
        out = []
        for factor in self.factors:
            inside = [r for r in factor.roots if xmin <= r <= xmax]
            if inside:
                out.append(replace(factor, roots=inside))
        return out

    def reached_roots(self, f: int) -> list[RealAlgebraic]:
        """The roots of the candidate factor ``f`` (its index in :attr:`candidates`)
        where a self-intersection of Γ can be: those that the pieces of one of its parts
        reach (:meth:`_reached`); one list per factor, made once. A 96-gon ⊕ disk has
        292 of its 829 candidate lines reached."""
        if f not in self._reached_roots:
            factor = self.candidates[f]
            self._reached_roots[f] = [r for r in factor.roots if self._reached(r, factor)]
        return self._reached_roots[f]

    @cached_property
    def line_roots(self) -> list[RealAlgebraic]:
        """The roots of D in the window's x-range, over all candidate factors."""
        return [r for factor in self.candidates for r in factor.roots]

    @cached_property
    def sorted_line_roots(self) -> SortedRoots:
        """:attr:`line_roots` in exact order (for :func:`unique_hit`)."""
        return SortedRoots(self.line_roots)

    def candidate_place(self, line: RealAlgebraic) -> tuple[int, int] | None:
        """(index in :attr:`candidates`, index among its roots) of the candidate root equal
        to ``line``, or None: the roots near a ball of ``line`` found by bisection, then
        compared exactly."""
        near = self.sorted_line_roots.near(line.to_arb(), 64)
        return next((self._places[id(r)] for r in near if r == line), None)

    @cached_property
    def _places(self) -> dict[int, tuple[int, int]]:
        """(factor, root) indices of each candidate root, by identity."""
        return {id(r): (f, k) for f, factor in enumerate(self.candidates)
                for k, r in enumerate(factor.roots)}

    def index_of(self, m: fmpz_mpoly) -> int | None:
        """Index of m in :attr:`factors` (None if m is not a factor of D)."""
        return self._factor_index.index(m)

    @cached_property
    def _factor_index(self) -> PolynomialIndex:
        index = PolynomialIndex()
        for factor in self.factors:
            index.add(factor.polynomial)
        return index

    def factor_of(self, pair: Preimage) -> int:
        """Index in :attr:`factors` of the factor of D with x(pair) among its roots, for
        a pair whose x is a root of D (a cusp or a vertical tangent of Γ): the first ball
        of x that meets the isolating interval of one root of D only tells which."""
        check_deadline()  # called for every cusp and vertical tangent of every line
        known = self._factor_of.get(id(pair))
        if known is not None:
            return known[1]
        for bits in precision_ladder(self.prec_cap):
            xb, _ = self.geometry.point_ball(pair, bits)
            hit = unique_hit(xb, self._all_roots, bits)
            if hit is not None:
                k = self._factor_of_root[id(hit)]
                self._factor_of[id(pair)] = (pair, k)
                return k
        raise NonGenericError("cannot tell which line of D a cusp lies on")

    @cached_property
    def _all_roots(self) -> SortedRoots:
        """Every real root of every factor of D, in exact order."""
        return SortedRoots([r for f in self.factors for r in f.roots])

    @cached_property
    def _factor_of_root(self) -> dict[int, int]:
        """The index of its factor, by the identity of a root."""
        return {id(r): k for k, f in enumerate(self.factors) for r in f.roots}

    def pieces_meeting_on(self, m: fmpz_mpoly) -> list[ChartPair]:
        """The pieces that can have a self-intersection or a vertical tangent on the
        lines of the factor m of D: two points of Γ at one point of the plane lie on two
        factors f, g of F (then m divides res_y(f, g)) or are a singular point of one
        (m divides disc_y f), so only the pieces on those factors of F matter."""
        k = self.index_of(m)
        assert k is not None, "m is a factor of D"
        keys = set().union(*(self.implicit.owners[i] for i in self.factors[k].sources))
        positions = sorted(p for key in keys for p in self._positions_by_key.get(key, ()))
        return [self.pieces.pieces[p] for p in positions]

    @cached_property
    def _positions_by_key(self) -> dict[tuple, list[int]]:
        """The positions in ``pieces.pieces`` of the pieces of each key."""
        out: dict[tuple, list[int]] = {}
        for p, piece in enumerate(self.pieces.pieces):
            out.setdefault(self.pieces.piece_key(*piece), []).append(p)
        return out

    def line_of(self, pre: Preimage, roots: list[RealAlgebraic],
                all_roots: SortedRoots, outside: list[RealAlgebraic]) -> int | None:
        """Index of the root of m (in the window) that is the x of f(pre), or None when
        that x is a root of m outside the window's x-range (``outside``).

        x(pre) is a root of m; once its ball meets the isolating interval of exactly one
        candidate (roots of D in the window, roots of m outside it), that one is x(pre).
        """
        check_deadline()
        for bits in precision_ladder(self.prec_cap):
            xb, _ = self.geometry.point_ball(pre, bits)
            # Candidates: every root of D in the window and the roots of m outside it.
            hit = unique_hit(xb, all_roots.plus(outside), bits)
            if hit is not None:
                return next((i for i, r in enumerate(roots) if r is hit), None)
        raise NonGenericError("cannot separate two candidate vertical lines")

    def roots_outside(self, m: fmpz_mpoly) -> list[RealAlgebraic]:
        """The real roots of m outside the window's x-range."""
        return [r for r in real_roots(to_fmpz_poly(m))
                if r < self.window.x_range[0] or r > self.window.x_range[1]]

