"""Certified solutions (u, v) of a system on one piece, and the window test of a point.

:class:`PieceSolver` puts the solvers of :mod:`minkowski_exact.algebra.systems` on the
pieces of the augmented envelope: it solves in the charts' widened domains (so range ends
are interior points), on the line s = 0 for a chart at infinity, drops boxes mapped
certainly outside the window, and keeps the solutions in the exact parameter ranges.

>>> from flint import fmpq
>>> from minkowski_exact.curves import Curve
>>> from minkowski_exact.convolution import MinkowskiSum
>>> pieces = Pieces(Curve.circle(1), Curve.circle(fmpq(1, 2)), MinkowskiSum())
>>> window = SweepWindow((fmpq(-3), fmpq(3), fmpq(-3), fmpq(3)))
>>> solver = PieceSolver(LocalGeometry(pieces), window)
>>> ca, cb = pieces.chart_pairs[0]
>>> nx, ny, den = pieces.map(ca, cb)
>>> [float(solver.geometry.point_ball(p)[0].mid())    # y = 0 on J = 0, s finite
...  for p in solver.solve(ny, pieces.jacobian(ca, cb), ca, cb)]
[1.5]
"""

from __future__ import annotations

import bisect
from collections.abc import Callable, Sequence

from flint import arb, fmpq, fmpq_poly, fmpz_mpoly, fmpz_poly

from ..algebra.polys import (
    arb_to_fmpq_interval,
    eval_mpoly_arb,
    in_variable,
    mpoly_ring,
    resultant,
    squarefree_part,
    substitute,
    to_fmpz_poly,
)
from ..algebra.precision import precision_ladder
from ..algebra.real_algebraic import (
    RealAlgebraic,
    quadratic_field_value,
    real_roots,
    sorted_exactly,
)
from ..algebra.systems import (
    PinnedRoots,
    coefficients_in,
    coprime_in_one_variable,
    solve_2d,
    solve_2d_at,
    solve_2d_linear_in,
)
from ..convolution import RING_NAMES, Chart
from ..errors import PrecisionCapError, WindowError
from ..limits import check_deadline
from .geometry import LocalGeometry
from .pieces import (
    Pieces,
    in_range,
    inside_range,
    outside_range,
    parameters_at_infinity,
    solving_domain,
)
from .records import Preimage
from .window import SIDES, SweepWindow

__all__ = ["PieceSolver", "SortedRoots", "unique_hit", "x_polynomial"]

_RING = mpoly_ring(RING_NAMES)
_X = _RING.gens()[0]


class PieceSolver:
    """Solves polynomial systems in (u, v) on the pieces, relative to a window."""

    def __init__(self, geometry: LocalGeometry, window: SweepWindow) -> None:
        self.geometry = geometry
        self.pieces: Pieces = geometry.pieces
        self.window = window
        self.prec_cap = geometry.prec_cap
        #: whether a piece's envelope boxes lie strictly inside the window (by the
        #: charts' identity; :meth:`in_window`)
        self._inside: dict[tuple[int, int], bool] = {}
        self._pinned: dict[tuple[int, int], PinnedRoots | None] = {}

    def solve(
        self, f: fmpz_mpoly, g: fmpz_mpoly, ca: Chart, cb: Chart,
        known: Sequence[Preimage] = (),
        *,
        in_window_only: bool = True,
        bounding_only: bool = False,
    ) -> list[Preimage]:
        """Certified real solutions (u, v) of {f = 0, g = 0} in the charts' domains (and
        with their image in the window, unless ``in_window_only`` is False); ``known``
        solutions are accepted as they are (e.g. double ones certified otherwise). With
        ``bounding_only`` (for callers that keep only the pairs that can bound a filled
        sum), solutions that certainly cannot may be left out."""
        check_deadline()
        if coprime_in_one_variable(f, g):
            return []  # (half the endpoints' systems: a piece's end w = e, its J in w alone)
        domain = solving_domain(ca, cb)
        known_values = [{"u": p.u, "v": p.v} for p in known
                        if p.chart_a == ca and p.chart_b == cb]
        own = g is self.pieces.jacobian(ca, cb)  # (the piece's curve: cached, one object)
        outside = self.outside_test(ca, cb, in_window_only, bounding_only=bounding_only,
                                    on_envelope=own)
        # At-infinity charts count only at s = 0 (elsewhere they repeat the main chart):
        # solved on that line, not in the plane.
        fixed: dict[str, fmpq | int] = {name: 0 for name in parameters_at_infinity(ca, cb)}
        straight = None if fixed or known_values else self._straight_parameter(ca, cb)
        sols = None if straight is None else solve_2d_linear_in(
            straight, f, g, ("u", "v"), domain, prec_cap=self.prec_cap, outside=outside)
        if sols is None and fixed:
            sols = solve_2d_at(f, g, ("u", "v"), fixed, domain, prec_cap=self.prec_cap,
                               known=known_values, outside=outside)
        elif sols is None:
            sols = solve_2d(f, g, ("u", "v"), domain, prec_cap=self.prec_cap,
                            known=known_values, outside=outside,
                            pinned=self.pinned(ca, cb) if own else None)
        return [Preimage(ca, cb, s.values["u"], s.values["v"], dict(s.box)) for s in sols
                if in_range(s.values["u"], ca) and in_range(s.values["v"], cb)]

    def pinned(self, ca: Chart, cb: Chart) -> PinnedRoots | None:
        """The roots of a piece's curve J = 0 of the parameter plane when it is in one
        parameter alone (an end copy's w = e; J of an edge ⊕ a curve, in the curve's
        parameter), made once for the piece's solves on every line; None for other
        pieces and those with a chart at infinity (solved on s = 0)."""
        key = (id(ca), id(cb))
        if key not in self._pinned:
            jac, domain = self.pieces.jacobian(ca, cb), solving_domain(ca, cb)
            alone = [name for name, d in zip(RING_NAMES, jac.degrees(), strict=True)
                     if d > 0]
            self._pinned[key] = (
                PinnedRoots(jac, alone[0], *domain[alone[0]])
                if len(alone) == 1 and not parameters_at_infinity(ca, cb) else None)
        return self._pinned[key]

    def exact_x(self, pre: Preimage) -> RealAlgebraic:
        """The x of a pair's point as an exact real algebraic number: a straight piece's
        rational x at a rational parameter, else the root of :func:`x_polynomial` that
        the point's ball singles out (:meth:`x_among`)."""
        exact = self.geometry.exact_point(pre)
        if exact is not None:
            return RealAlgebraic.from_rational(exact[0])
        quadratic = self._x_in_quadratic_field(pre)
        if quadratic is not None:
            return quadratic
        return self.x_among(pre, real_roots(x_polynomial(self.pieces, pre)))

    def _x_in_quadratic_field(self, pre: Preimage) -> RealAlgebraic | None:
        """For a pair with one parameter rational and the other s of degree 2 (a joint of
        an edge's offset and a corner's copy of a conic), x = Nx/D there in closed form
        (:func:`~minkowski_exact.algebra.real_algebraic.quadratic_field_value`), else
        None."""
        for fixed, moving in (("u", "v"), ("v", "u")):
            q, s = getattr(pre, fixed).known_rational(), getattr(pre, moving)
            if (q is None or s.is_implicit or s.known_rational() is not None
                    or s.poly.degree() != 2 or s.minimal_polynomial().degree() != 2):
                continue
            nx, _, den = self.pieces.map(pre.chart_a, pre.chart_b)
            # x·D - Nx = a(s)·x + b(s) once the rational parameter is in (one scaling)
            coefficients = coefficients_in(substitute(_X * den - nx, fixed, q), moving, "x")
            if len(coefficients) != 2:
                return None
            b, a = coefficients
            return quadratic_field_value(-fmpq_poly(b), fmpq_poly(a), s)
        return None

    def x_among(self, pre: Preimage, candidates: Sequence[RealAlgebraic] | SortedRoots
                ) -> RealAlgebraic:
        """The one exact x among ``candidates`` (numbers one of which is the x of the
        pair's point) whose isolating interval the point's ball meets, up the ladder."""
        for bits in precision_ladder(self.prec_cap):
            xb, _ = self.geometry.point_ball(pre, bits)
            hit = unique_hit(xb, candidates, bits)
            if hit is not None:
                return hit
        raise PrecisionCapError("cannot identify the exact x of a characteristic point")

    def _straight_parameter(self, ca: Chart, cb: Chart) -> str | None:
        """The parameter of the straight piece of a pair of pieces (J depends on the other
        only), for :func:`solve_2d_linear_in`; None for other pairs and end copies."""
        if ca.end or cb.end:
            return None
        degrees = self.pieces.jacobian(ca, cb).degrees()
        u_in, v_in = (degrees[RING_NAMES.index(name)] > 0 for name in ("u", "v"))
        return "u" if v_in and not u_in else "v" if u_in and not v_in else None

    def outside_test(self, ca: Chart, cb: Chart, in_window_only: bool = True, *,
                     bounding_only: bool = False, on_envelope: bool = False
                     ) -> Callable[[arb, arb], bool]:
        """For the solvers: whether a box of (u, v) balls certainly holds nothing to report
        (outside the charts' ranges or, if ``in_window_only``, mapped outside the window;
        with ``bounding_only``, or holding no pair that can bound a filled sum:
        :meth:`LocalGeometry.cannot_bound_test`). With ``on_envelope`` (the system's
        solutions are pairs of the piece's J = 0, whose points in range lie in its
        envelope boxes) a box certainly inside the ranges of a piece inside the window
        (:meth:`_inside_window`) needs no window test: it maps into the window (the map's
        balls were more than half of the endpoints' solves on a polygon ⊕ disk). Boxes in
        the solvers' widened domains past a range end keep it."""
        ball_outside = self.window.ball_outside
        hopeless = self.geometry.cannot_bound_test(ca, cb) if bounding_only else None
        inside = on_envelope and self._inside_window(ca, cb)

        def outside(ub: arb, vb: arb) -> bool:
            if outside_range(ub, ca) or outside_range(vb, cb):
                return True
            if hopeless is not None and hopeless(ub, vb):
                return True
            if not in_window_only or (inside and inside_range(ub, ca)
                                      and inside_range(vb, cb)):
                return False
            nx, ny, den = self.pieces.map(ca, cb)
            vals = {"u": ub, "v": vb}
            d = eval_mpoly_arb(den, vals)
            return ball_outside(eval_mpoly_arb(nx, vals) / d, eval_mpoly_arb(ny, vals) / d)

        return outside

    def in_window(self, pre: Preimage, exact_side: str | None = None) -> bool:
        """Whether f(pre) lies in the closed window; the ``exact_side`` coordinate ("x" or
        "y" of the window's box frame) is known to be on a side or inside and is not
        tested. Raises WindowError if it sits on a side."""
        xmin, xmax, ymin, ymax = self.window.box
        exact = None if self.window.turned else self.geometry.exact_point(pre)
        if exact is not None:
            return self._exact_in_window(exact, exact_side)
        if self._inside_window(pre.chart_a, pre.chart_b):
            return True
        for bits in precision_ladder(self.prec_cap):
            xb, yb = self.window.user_balls(*self.geometry.point_ball(pre, bits))
            decided = []
            for name, ball, lo, hi in (("x", xb, xmin, xmax), ("y", yb, ymin, ymax)):
                if name == exact_side:
                    continue
                # Exact rational sides against the ball's exact rational endpoints.
                b_lo, b_hi = arb_to_fmpq_interval(ball)
                if b_hi < lo or b_lo > hi:
                    return False
                decided.append(lo < b_lo and b_hi < hi)
            if all(decided):
                return True
        raise _on_side()

    def _inside_window(self, ca: Chart, cb: Chart) -> bool:
        """Whether every point of a piece lies strictly inside the window: its envelope
        boxes (which hold its part of Γ) are each strictly inside every side's half-plane,
        exact rational tests made once per piece. The default window holds a bounded sum
        with a margin, so its pairs need no balls to be located (a point ball per pair
        was 5 % of a polygon ⊕ disk)."""
        key = (id(ca), id(cb))
        if key not in self._inside:
            boxes = self.pieces.envelope_boxes(ca, cb)
            self._inside[key] = boxes is not None and all(
                self.window.clear_of_side(side, box) for box in boxes for side in SIDES)
        return self._inside[key]

    def _exact_in_window(self, point: tuple[fmpq, fmpq], exact_side: str | None) -> bool:
        """:meth:`in_window` for an exact point of an unturned window."""
        xmin, xmax, ymin, ymax = self.window.box
        (x, y), inside = point, True
        if exact_side != "x":
            if x < xmin or x > xmax:
                return False
            inside = x != xmin and x != xmax
        if exact_side != "y":
            if y < ymin or y > ymax:
                return False
            inside = inside and y != ymin and y != ymax
        if not inside:
            raise _on_side()
        return True


def _on_side() -> WindowError:
    return WindowError("a characteristic point of the envelope lies on a side of the "
                       "window; move the window slightly")


class SortedRoots:
    """Real algebraic numbers in their exact order, so that the few that can meet a ball
    are found by bisection: :func:`unique_hit` against thousands of candidate lines (a
    shape of many pieces) then costs a logarithm, not a pass over all of them. A few
    more numbers (:meth:`plus`) ride along unsorted, so the sort is made once.

    >>> roots = SortedRoots([RealAlgebraic.from_rational(fmpq(k)) for k in (3, 0, 1)])
    >>> [str(r.as_rational()) for r in roots.near(arb(fmpq(1, 2), fmpq(1, 2)), 64)]
    ['0', '1']
    """

    def __init__(self, roots: Sequence[RealAlgebraic]) -> None:
        self.roots = sorted_exactly(roots)
        self.extra: list[RealAlgebraic] = []

    def plus(self, extra: Sequence[RealAlgebraic]) -> SortedRoots:
        """These numbers and ``extra`` (not sorted: a few)."""
        out = SortedRoots([])
        out.roots, out.extra = self.roots, [*self.extra, *extra]
        return out

    def near(self, ball: arb, bits: int) -> list[RealAlgebraic]:
        """The sorted numbers within 2^(1 - bits) of the ball — every one whose isolating
        interval, once refined to width 2^-bits, can meet it (exact comparisons) — and
        the extra ones (all of them for a ball that is not finite)."""
        if not ball.is_finite():
            return [*self.roots, *self.extra]
        lo, hi = arb_to_fmpq_interval(ball)
        margin = fmpq(1, 2 ** max(bits - 1, 0))
        start = bisect.bisect_left(self.roots, lo - margin)
        end = bisect.bisect_right(self.roots, hi + margin, lo=start)
        return [*self.roots[start:end], *self.extra]


def unique_hit(ball: arb, roots: Sequence[RealAlgebraic] | SortedRoots,
               bits: int) -> RealAlgebraic | None:
    """The only root whose isolating interval meets ``ball`` (after refining), or None.

    >>> roots = [RealAlgebraic.from_rational(fmpq(k)) for k in (0, 1)]
    >>> unique_hit(arb(1), roots, 64) is roots[1], unique_hit(arb(fmpq(1, 2), 1), roots, 64)
    (True, None)
    """
    hits = []
    candidates = roots.near(ball, bits) if isinstance(roots, SortedRoots) else roots
    for r in candidates:
        r.refine_bits(bits)
        if ball.overlaps(r.to_arb(bits + 64)):
            hits.append(r)
    return hits[0] if len(hits) == 1 else None


def x_polynomial(pieces: Pieces, pre: Preimage) -> fmpz_poly:
    """An integer polynomial vanishing at x(u0, v0) of a pair, by resultants with the
    minimal polynomials of u0 and v0."""
    nx, _, den = pieces.map(pre.chart_a, pre.chart_b)
    eq = _X * den - nx
    for var, value in (("v", pre.v), ("u", pre.u)):
        q = value.as_rational()
        if q is not None:
            eq = substitute(eq, var, q)
        else:
            gen = _RING.gens()[RING_NAMES.index(var)]
            eq = resultant(eq, in_variable(value.minimal_polynomial(), gen), var)
    return to_fmpz_poly(squarefree_part(eq))

