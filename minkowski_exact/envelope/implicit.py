"""The implicit equation F(x, y) = 0 of Γ, with the pieces that own each of its factors.

Eliminating (u, v) from {x·D = Nx, y·D = Ny, J = 0} also produces extraneous factors
(pairs with different u for x and y, or complex parameters); a factor is kept only when
a point f(u0, v0) of Γ with rational u0 lies on it and on no other factor. Sampling one
u0 in every interval between the critical u-values of J = 0 meets every real branch, so
no envelope component is missed; lines u = const of J = 0 (products only) are sampled
along their own length. F is only a container: it lists the candidate vertical lines of
self-intersections (:mod:`.lines`) and certifies that a point is off Γ.

>>> from minkowski_exact.curves import Curve
>>> from minkowski_exact.convolution import MinkowskiSum
>>> pieces = Pieces(Curve.circle(1), Curve.circle(fmpq(1, 2)), MinkowskiSum())
>>> F = implicit_equation(pieces, LocalGeometry(pieces))
>>> sorted(f.total_degree() for f in F.factors)   # the circles of radius 3/2 and 1/2
[2, 2]
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from functools import cached_property

from flint import fmpq, fmpz_mpoly, fmpz_poly

from ..algebra.polys import (
    PolynomialIndex,
    arb_prec,
    eval_mpoly_arb,
    irreducible_factors,
    mpoly_ring,
    resultant,
    squarefree_part,
    substitute,
    to_fmpz_poly,
)
from ..algebra.precision import precision_ladder
from ..algebra.real_algebraic import (
    RealAlgebraic,
    rational_above,
    rational_below,
    rational_between,
    real_roots,
)
from ..convolution import RING_NAMES, Chart
from ..errors import NonGenericError
from .geometry import LocalGeometry
from .pieces import Pieces, end_value, leading_coefficient
from .records import Preimage

__all__ = ["ImplicitEquation", "implicit_equation", "rationals_inside"]

_RING = mpoly_ring(RING_NAMES)
_X, _Y, _U, _V = _RING.gens()
_WITNESS_TRIES = 12
#: The witness of a factor is told from the other factors at most at this precision; a
#: sample on two components is replaced by another sample.
_WITNESS_PREC = 1024


@dataclass
class ImplicitEquation:
    """F(x, y) (a polynomial of the ring ``RING_NAMES`` in x and y only), its witnessed
    irreducible factors, and for each factor the pieces (by :meth:`Pieces.piece_key`)
    whose image lies on it."""

    factors: list[fmpz_mpoly]
    owners: list[set[tuple]]

    @cached_property
    def polynomial(self) -> fmpz_mpoly:
        """F, the product of the factors: made only when asked for (for a shape of many
        pieces it is large, and the steps work factor by factor)."""
        out = _RING.from_dict({(0, 0, 0, 0): 1})
        for f in self.factors:
            out = out * f
        return out

    def restricted(self, var: str, value: fmpq) -> fmpz_poly:
        """F with ``var`` = ``value``, a polynomial in the other variable, made factor by
        factor; the same roots as ``substitute(F, var, value)``."""
        out = fmpz_poly([1])
        for f in self.factors:
            out *= to_fmpz_poly(substitute(f, var, value))
        return out


def implicit_equation(pieces: Pieces, geometry: LocalGeometry,
                      progress: Callable[[str], None] = lambda message: None,
                      ) -> ImplicitEquation:
    """F(x, y): the product of the irreducible factors of the eliminant that contain arcs
    of the real envelope (each certified by a witness point of Γ on it)."""
    progress("eliminating the parameters (implicit envelope)")
    factors: list[fmpz_mpoly] = []
    # A line of J = 0 at a parameter's infinity has no point in the main charts, so its
    # component needs the eliminant of the chart pair that holds it.
    at_infinity = [pair for var in ("u", "v") for pair, chart, _ in pieces.parameter_lines(var)
                   if chart.at_infinity]
    seen = PolynomialIndex()
    of_pair: dict[tuple[int, int], list[fmpz_mpoly]] = {}
    traced: set[tuple[int, int]] = set()  # the pairs whose eliminant holds all their points
    for ca, cb in [*pieces.main_pairs, *at_infinity]:
        own = of_pair.setdefault((id(ca), id(cb)), [])
        eliminant = _eliminant(pieces, ca, cb)
        if eliminant.traced:
            traced.add((id(ca), id(cb)))
        for f in eliminant.factors:
            k = seen.index(f)
            if k is None:
                k = seen.add(f)
                factors.append(f)
            own.append(factors[k])
    kept: list[fmpz_mpoly] = []
    owners: list[set[tuple]] = []
    kept_index = PolynomialIndex()

    def keep(f: fmpz_mpoly, ca: Chart, cb: Chart) -> None:
        k = kept_index.index(f)
        if k is None:
            k = kept_index.add(f)
            kept.append(f)
            owners.append(set())
        owners[k].add(pieces.piece_key(ca, cb))

    witnesses = _Witnesses(pieces, geometry, factors, of_pair, traced)
    for ca, cb in pieces.main_pairs:
        for f in witnesses.witnessed_factors(ca, cb):
            keep(f, ca, cb)
    for piece in pieces.end_copies:
        for f in _copy_factors(pieces, *piece):
            keep(f, *piece)
    return ImplicitEquation(kept, owners)


@dataclass(frozen=True)
class _Eliminant:
    """The irreducible factors in (x, y) of one chart pair's eliminant of (u, v), and
    whether it is :func:`_lines_eliminant` (``traced``): that one vanishes at the image
    of every pair of J = 0 (nothing divided out), so a single factor holds them all."""

    factors: list[fmpz_mpoly]
    traced: bool


def _eliminant(pieces: Pieces, ca: Chart, cb: Chart) -> _Eliminant:
    """The eliminant of (u, v) in one chart pair, as its factors in (x, y)."""
    nx, ny, den = pieces.map(ca, cb)
    jac = pieces.jacobian(ca, cb)
    deg_u, deg_v = jac.degrees()[2], jac.degrees()[3]
    eliminant = _lines_eliminant(nx, ny, den, jac, deg_u, deg_v)
    traced = eliminant is not None
    if eliminant is None:
        # Eliminate first a parameter that J contains, the one of lower degree.
        first, second = ("u", "v") if 0 < deg_u <= deg_v or deg_v == 0 else ("v", "u")
        ex = resultant(nx - _X * den, jac, first)
        ey = resultant(ny - _Y * den, jac, first)
        # ex, ey have no y resp. no x, so a common factor depends on the remaining
        # parameter alone (e.g. a common denominator): it carries no arc of Γ and would
        # make the resultant vanish identically.
        common = ex.gcd(ey)
        if not common.is_constant():
            ex, ey = ex / common, ey / common
        eliminant = resultant(ex, ey, second)
    return _Eliminant([f for f, _ in irreducible_factors(eliminant)
                       if f.degrees()[0] + f.degrees()[1] > 0], traced)


def _lines_eliminant(nx: fmpz_mpoly, ny: fmpz_mpoly, den: fmpz_mpoly, jac: fmpz_mpoly,
                     deg_u: int, deg_v: int) -> fmpz_mpoly | None:
    """For a J in one parameter w only (J = 0 is the lines w = r: an edge ⊕ a curve at
    the curve's points of parallel tangent), Res_w(Res_z(Nx - x·D, Ny - y·D), J): the
    curve traced by the other parameter z at each root of J, with no factor pairing the
    x of one root's branch with the y of another's (which eliminating w first makes,
    and the witnesses then discard): a 96-gon ⊕ disk's eliminants were twice the degree
    and ten times the time. None for other pairs, and when the map does not move with z
    (the first resultant vanishes). It vanishes at f(z, r) for every root r of J (and z
    where D ≠ 0): Nx − x·D and Ny − y·D share the root z there, and J's leading
    coefficient is a constant."""
    if (deg_u == 0) == (deg_v == 0):
        return None
    w, z = ("v", "u") if deg_u == 0 else ("u", "v")
    traced = resultant(nx - _X * den, ny - _Y * den, z)
    if traced.is_zero():
        return None
    eliminant = resultant(traced, jac, w)
    return None if eliminant.is_zero() else eliminant


def _copy_factors(pieces: Pieces, ca: Chart, cb: Chart) -> list[fmpz_mpoly]:
    """The implicit equation of an end copy (its parameterization is proper, so the
    resultant is a power of it, up to factors in the parameter's denominator)."""
    nx, ny, den = pieces.map(ca, cb)
    fixed, value, moving = ("u", end_value(ca), "v") if ca.end else ("v", end_value(cb), "u")
    ex = substitute(nx - _X * den, fixed, value)
    ey = substitute(ny - _Y * den, fixed, value)
    common = ex.gcd(ey)
    if not common.is_constant():
        ex, ey = ex / common, ey / common
    return [f for f, _ in irreducible_factors(resultant(ex, ey, moving))
            if f.degrees()[0] + f.degrees()[1] > 0]


class _Witnesses:
    """Finds, for one main chart pair, the factors of the eliminant that carry Γ."""

    def __init__(self, pieces: Pieces, geometry: LocalGeometry, factors: list[fmpz_mpoly],
                 of_pair: dict[tuple[int, int], list[fmpz_mpoly]],
                 traced: set[tuple[int, int]]) -> None:
        self.pieces = pieces
        self.geometry = geometry
        self.factors = factors
        #: the factors of each chart pair's own eliminant (by the charts' identities)
        self.of_pair = of_pair
        #: the pairs whose eliminant vanishes at all their points (:class:`_Eliminant`)
        self.traced = traced

    def witnessed_factors(self, ca: Chart, cb: Chart) -> list[fmpz_mpoly]:
        kept: list[fmpz_mpoly] = []
        jac = self.pieces.jacobian(ca, cb)

        def owned(points: list[Preimage]) -> bool:
            """Keep the owners of ``points`` if each lies on exactly one factor."""
            owners = [self._owning_factor(p) for p in points]
            if any(o is None for o in owners):
                return False
            kept.extend(o for i, o in enumerate(owners)
                        if o is not None and not any(o == k for k in [*kept, *owners[:i]]))
            return True

        for a, b in self._witness_intervals(ca, cb, jac):
            # Over an open interval between critical values every branch of J = 0 crosses
            # each vertical line; a sample where two factors meet is replaced by another.
            if not any(owned(self._points_over(u0, ca, cb, jac))
                       for u0 in itertools.islice(rationals_inside(a, b), _WITNESS_TRIES)):
                raise NonGenericError(
                    "two components of the implicit envelope meet on every sampled line: "
                    "cannot tell which one carries the envelope"
                )
        # Lines u = const of this pair (or of the chart at infinity of the same curve).
        for (chart, pair_b), _, u_line in self.pieces.parameter_lines("u"):
            if pair_b is not cb or not (chart is ca or chart.at_infinity):
                continue
            samples = itertools.islice(rationals_inside(cb.lo, cb.hi), _WITNESS_TRIES)
            if not any(owned([Preimage(chart, cb, u_line, RealAlgebraic.from_rational(v0), {})])
                       for v0 in samples):
                raise NonGenericError("two components of the implicit envelope meet along a "
                                      "whole line of the parameter plane")
        return kept

    @staticmethod
    def _witness_intervals(ca: Chart, cb: Chart, jac: fmpz_mpoly) -> list[tuple]:
        """Open u-intervals between the critical values of J = 0 (where a branch turns,
        goes to infinity or meets the v-domain's ends); none if J = 0 is only lines
        u = const."""
        if jac.degrees()[3] == 0:
            return []
        critical = resultant(jac, jac.derivative("v"), "v") * leading_coefficient(jac, 3)
        if critical.is_zero():
            raise NonGenericError("J(u, v) has a repeated factor: the envelope is degenerate")
        critical = squarefree_part(critical)
        if cb.lo is not None and cb.hi is not None:
            for end in cb.rational_ends():
                critical = critical * substitute(jac, "v", end)
        crit_poly = to_fmpz_poly(squarefree_part(critical)) if not critical.is_constant() \
            else None
        roots = real_roots(crit_poly, ca.lo, ca.hi) if crit_poly is not None else []
        ends: list = [ca.lo, *roots, ca.hi]
        # A root on the domain's end leaves no open interval there.
        return [(a, b) for a, b in itertools.pairwise(ends)
                if a is None or b is None or a < b]

    def _points_over(self, u0: fmpq, ca: Chart, cb: Chart,
                     jac: fmpz_mpoly) -> list[Preimage]:
        """The pairs (u0, v) of J = 0, including v = oo of a closed second curve."""
        u = RealAlgebraic.from_rational(u0)
        points = [Preimage(ca, cb, u, v0, {})
                  for v0 in real_roots(to_fmpz_poly(substitute(jac, "u", u0)), cb.lo, cb.hi)]
        # The chart at infinity (only a closed curve has one, and it is a single piece).
        for cb_inf in [c for c in self.pieces.charts_b if c.at_infinity]:
            at_inf = substitute(substitute(self.pieces.jacobian(ca, cb_inf), "u", u0), "v", 0)
            if at_inf.is_zero():
                points.append(Preimage(ca, cb_inf, u, RealAlgebraic.from_rational(fmpq(0)), {}))
        return points

    def _owning_factor(self, pre: Preimage) -> fmpz_mpoly | None:
        """The only factor of its pair's eliminant vanishing at f(pre), or None if the point
        is on several. (The pair's branch through the point lies on one of those; the
        factors of other pairs need no test: a shape of many pieces has thousands. All
        are tested only where none of the pair's own vanishes; a pair whose eliminant is
        traced and irreducible needs no test: its one factor holds every point.)"""
        key = (id(pre.chart_a), id(pre.chart_b))
        own = self.of_pair.get(key, self.factors)
        if key in self.traced and len(own) == 1:
            return own[0]
        for bits in precision_ladder(_WITNESS_PREC):
            xb, yb = self.geometry.point_ball(pre, bits)
            with arb_prec(bits + 64):
                live = [f for f in own if eval_mpoly_arb(f, {"x": xb, "y": yb}).contains(0)]
                if not live:  # a line of J = 0 whose image a common factor took out
                    live = [f for f in self.factors
                            if eval_mpoly_arb(f, {"x": xb, "y": yb}).contains(0)]
            if len(live) == 1:
                return live[0]
            if not live:
                raise NonGenericError("no eliminant factor vanishes at an envelope point (bug?)")
        return None  # the sample sits on two components; another sample covers its branch


def rationals_inside(a: object, b: object) -> Iterator[fmpq]:
    """Rationals strictly inside (a, b) (bounds rational, real algebraic or None for
    infinite), simplest first, then spreading out: an endless generator.

    >>> list(itertools.islice(rationals_inside(fmpq(0), fmpq(1)), 3))
    [1/2, 1/3, 2/3]
    """
    if a is None and b is None:
        a, b = fmpq(-1), fmpq(1)
        yield fmpq(0)
    if a is None:
        start = rational_below(b)
        yield start
        step = 1
        while True:
            yield start - step
            step += 1
    if b is None:
        start = rational_above(a)
        yield start
        step = 1
        while True:
            yield start + step
            step += 1
    frontier = [(a, b)]
    while True:
        nxt = []
        for lo, hi in frontier:
            q = rational_between(lo, hi)
            yield q
            nxt += [(lo, q), (q, hi)]
        frontier = nxt
