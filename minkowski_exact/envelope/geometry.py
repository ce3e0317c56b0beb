"""Local geometry of Γ at a generating pair, in arb balls: the point, its derivatives
along the piece's curve, and the certified signs the sweep needs (which side of a
vertical line a fold lies on, which way a piece leaves a range end). On a straight
piece (:mod:`.segments`) at rational parameters the point is exact and the signs come
from its closed form.

Every quantity is a ball evaluated at the pair's parameters refined to about ``bits``
bits; a sign is certified by :func:`~minkowski_exact.algebra.polys.certified_sign` up to
the analysis' ``prec_cap``.

>>> from flint import fmpq
>>> from minkowski_exact.curves import Curve
>>> from minkowski_exact.convolution import MinkowskiSum, charts
>>> g = LocalGeometry(Pieces(Curve.circle(1), Curve.circle(fmpq(1, 2)), MinkowskiSum()))
>>> c = charts(Curve.circle(1))[0]
>>> zero = RealAlgebraic.from_rational(fmpq(0))
>>> [float(z.mid()) for z in g.point_ball(Preimage(c, charts(Curve.circle(fmpq(1, 2)))[0],
...                                                zero, zero, {}))]
[1.5, 0.0]
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from flint import arb, fmpq, fmpz_mpoly

from ..algebra.polys import (
    arb_prec,
    certified_sign,
    derivative,
    eval_mpoly_arb,
    eval_mpoly_rational,
    mpoly_ring,
)
from ..algebra.precision import DEFAULT_PREC_CAP, START_BITS
from ..algebra.real_algebraic import RealAlgebraic
from ..convolution import RING_NAMES, Chart
from ..errors import NonGenericError
from .pieces import Pieces, agreement_ball, range_end
from .records import Preimage
from .segments import AffinePair, StraightPiece, affine_pair, straight_piece, translated_segment

__all__ = ["LocalGeometry"]

_X = mpoly_ring(RING_NAMES).gens()[0]


class LocalGeometry:
    """Balls of f and its derivatives at the generating pairs of the pieces."""

    def __init__(self, pieces: Pieces, prec_cap: int = DEFAULT_PREC_CAP) -> None:
        self.pieces = pieces
        self.prec_cap = prec_cap
        self._straight: dict[tuple[int, int], StraightPiece | None] = {}
        self._affine: dict[tuple[int, int], AffinePair | None] = {}

    def straight(self, ca: Chart, cb: Chart) -> StraightPiece | None:
        """The closed form of a straight piece (:func:`.segments.straight_piece`), None
        for other pieces; cached by the charts' identity."""
        key = (id(ca), id(cb))
        if key not in self._straight:
            piece = (translated_segment(ca, cb) if self.pieces.convolution.translates_copies
                     else None)
            self._straight[key] = piece or straight_piece(*self.pieces.map(ca, cb), ca, cb)
        return self._straight[key]

    def affine(self, ca: Chart, cb: Chart) -> AffinePair | None:
        """The closed form of a chart pair of two segments (:func:`.segments.affine_pair`),
        None for other pairs; cached by the charts' identity."""
        key = (id(ca), id(cb))
        if key not in self._affine:
            self._affine[key] = affine_pair(*self.pieces.map(ca, cb), ca, cb)
        return self._affine[key]

    def exact_point(self, pre: Preimage) -> tuple[fmpq, fmpq] | None:
        """f(u, v) exactly for a pair of a straight piece at a rational parameter, None
        otherwise."""
        if pre.exact is None:
            piece = self.straight(pre.chart_a, pre.chart_b)
            w = None if piece is None else (pre.u if piece.moving == "u" else pre.v).as_rational()
            pre.exact = () if piece is None or w is None else piece.point(w)
        return pre.exact or None

    def point_ball(self, pre: Preimage, bits: int = START_BITS) -> tuple[arb, arb]:
        """Balls containing f(u, v) for a preimage, refined to about ``bits`` bits.

        The parameters are refined first, then f is evaluated in arb (an exact point is
        rounded at that precision).
        """
        exact = self.exact_point(pre)
        if exact is not None:
            with arb_prec(bits + 64):
                return arb(exact[0]), arb(exact[1])
        known = pre.point_balls.get(bits)
        if known is not None:  # (the fibers' grouping, the sorts and the records ask again)
            return known
        nx, ny, den = self.pieces.map(pre.chart_a, pre.chart_b)
        with arb_prec(bits + 64):
            vals = pre.balls(bits)
            d = eval_mpoly_arb(den, vals)
            ball = eval_mpoly_arb(nx, vals) / d, eval_mpoly_arb(ny, vals) / d
        pre.point_balls[bits] = ball
        return ball

    def flow_derivatives(self, pre: Preimage, bits: int = START_BITS) -> tuple[arb, arb]:
        """Balls of (dx/ds, dy/ds) along J = 0 at a preimage, for the flow
        V = (J_v, -J_u) of the parameter plane. Their ratio is the slope of Γ there; both
        vanish exactly at cusps and the first at vertical turning points.
        """
        nx, ny, den = self.pieces.map(pre.chart_a, pre.chart_b)
        jac = self.pieces.jacobian(pre.chart_a, pre.chart_b)
        with arb_prec(bits + 64):
            vals = pre.balls(bits)
            ju, jv = (eval_mpoly_arb(derivative(jac, n), vals) for n in ("u", "v"))
            d = eval_mpoly_arb(den, vals)
            d_flow = jv * eval_mpoly_arb(derivative(den, "u"), vals) - ju * eval_mpoly_arb(
                derivative(den, "v"), vals)
            out = []
            for num in (nx, ny):
                n_flow = jv * eval_mpoly_arb(derivative(num, "u"), vals) - ju * eval_mpoly_arb(
                    derivative(num, "v"), vals)
                out.append((n_flow * d - eval_mpoly_arb(num, vals) * d_flow) / (d * d))
            return out[0], out[1]

    def map_gradients(self, pre: Preimage,
                      bits: int = START_BITS) -> dict[str, tuple[arb, arb]]:
        """Balls of the partial derivatives {"u": ∂f/∂u, "v": ∂f/∂v} of the map at a pair."""
        nx, ny, den = self.pieces.map(pre.chart_a, pre.chart_b)
        out = {}
        with arb_prec(bits + 64):
            vals = pre.balls(bits)
            d = eval_mpoly_arb(den, vals)
            for var in ("u", "v"):
                dd = eval_mpoly_arb(derivative(den, var), vals)
                gx, gy = ((eval_mpoly_arb(derivative(num, var), vals) * d
                           - eval_mpoly_arb(num, vals) * dd) / (d * d) for num in (nx, ny))
                out[var] = (gx, gy)
        return out

    def cannot_bound_test(self, ca: Chart, cb: Chart) -> Callable[[arb, arb], bool] | None:
        """For a solver's pruning: whether a box of (u, v) balls certainly holds no pair
        that :meth:`can_bound_filled_sum` keeps (σ_a σ_b α'·β' < 0 on the whole box: an
        interval bound, so a box is only dropped when every pair in it has opposite
        normals). None for the pieces whose pairs are all kept (no region sides, end
        copies, a pair proven to bound everywhere: :meth:`Pieces.always_bounds`). The
        callers drop those pairs after solving anyway; this saves the solving."""
        agreement = self.pieces.agreement(ca, cb)
        if agreement is None or self.pieces.always_bounds(ca, cb):
            return None

        def hopeless(ub: arb, vb: arb) -> bool:
            with arb_prec(START_BITS + 64):
                return bool(agreement_ball(agreement, {"u": ub, "v": vb}) < 0)

        return hopeless

    def can_bound_filled_sum(self, pre: Preimage) -> bool:
        """For pieces with region sides (:meth:`Pieces.sides_of`): whether a pair of a
        domain piece has the two outward normals pointing the same way, σ_a σ_b α'·β' > 0
        (a certified sign: on J = 0 it vanishes only where α' or β' does, which the
        pieces with sides never do). Opposite normals put the pair inside the filled sum:
        the region near a plus a point of B just inside b covers a neighbourhood of
        a + b. End copies (cut to their support fans already), pairs without sides and
        those of a piece proven to bound everywhere (:meth:`Pieces.always_bounds`, one
        sign per line of its J = 0) are kept."""
        agreement = self.pieces.agreement(pre.chart_a, pre.chart_b)
        if agreement is None or self.pieces.always_bounds(pre.chart_a, pre.chart_b):
            return True

        def dot(bits: int) -> arb:
            with arb_prec(bits + 64):
                return agreement_ball(agreement, pre.balls(bits))

        return certified_sign(dot, self.prec_cap, NonGenericError(
            "a tangent of a shape vanishes at a pair of the envelope"), start=16) > 0

    def second_derivative(self, pre: Preimage, bits: int = START_BITS) -> arb:
        """Ball of d²y/dx² of the piece's image at a pair (x and y differentiated twice
        along the flow V = (J_v, -J_u); used to order two tangent branches)."""
        with arb_prec(bits + 64):
            vals = pre.balls(bits)
            x1, y1, x2, y2 = self._flow_jet(pre, lambda p: eval_mpoly_arb(p, vals))
            return (x1 * y2 - y1 * x2) / (x1 * x1 * x1)

    def exact_jet(self, pre: Preimage) -> tuple[fmpq, fmpq] | None:
        """The slope dy/dx and d²y/dx² of the piece's image at a pair with rational
        parameters, exactly: the sweep orders two branches leaving one exact point with
        the same tangent by them. None for other pairs and at a vertical tangent.

        >>> from minkowski_exact.curves import Curve, PiecewiseCurve
        >>> from minkowski_exact.convolution import MinkowskiSum
        >>> triangle = PiecewiseCurve.polygon([(0, 0), (2, 1), (1, 3)])
        >>> g = LocalGeometry(Pieces(triangle, Curve.circle(1), MinkowskiSum()))
        >>> ca, cb = g.pieces.end_copies[0]  # a corner of the triangle ⊕ the unit circle
        >>> one = RealAlgebraic.from_rational(fmpq(1))
        >>> g.exact_jet(Preimage(ca, cb, one, one, {}))  # the top of a copy of the circle
        (0, -1)
        """
        u, v = pre.u.as_rational(), pre.v.as_rational()
        if u is None or v is None:
            return None
        piece = self.straight(pre.chart_a, pre.chart_b)
        if piece is not None:
            dx, dy = piece.direction
            return None if dx == 0 else (dy / dx, fmpq(0))
        at = {"u": u, "v": v}
        x1, y1, x2, y2 = self._flow_jet(pre, lambda p: eval_mpoly_rational(p, at))
        if x1 == 0:
            return None
        return y1 / x1, (x1 * y2 - y1 * x2) / x1**3

    def _flow_jet(self, pre: Preimage, value: Callable[[fmpz_mpoly], Any]) -> tuple:
        """(x', y', x'', y'') along the flow at a pair, with ``value`` evaluating a
        polynomial there (balls or exact rationals: the same arithmetic)."""
        nx, ny, den = self.pieces.map(pre.chart_a, pre.chart_b)
        flow = self._flow(pre)
        d, ld, lld = value(den), value(flow(den)), value(flow(flow(den)))

        def derivatives(num: fmpz_mpoly) -> tuple:
            # (n/d)' = a/d² with a = n'd - nd', and (n/d)'' = (a'd - 2ad')/d³.
            n0, ln, lln = value(num), value(flow(num)), value(flow(flow(num)))
            a = ln * d - n0 * ld
            da = lln * d - n0 * lld
            return a / (d * d), (da * d - 2 * a * ld) / (d * d * d)

        (x1, x2), (y1, y2) = derivatives(nx), derivatives(ny)
        return x1, y1, x2, y2

    def _flow(self, pre: Preimage) -> Callable[[fmpz_mpoly], fmpz_mpoly]:
        """The derivative along the flow V = (J_v, -J_u) of the piece's curve J = 0:
        p -> J_v p_u - J_u p_v (exact polynomials)."""
        jac = self.pieces.jacobian(pre.chart_a, pre.chart_b)
        ju, jv = jac.derivative("u"), jac.derivative("v")
        return lambda p: jv * p.derivative("u") - ju * p.derivative("v")

    def range_end_side(self, pre: Preimage) -> int | None:
        """For a pair at the end of its piece's parameter range (an arc of J = 0 reaching
        an arc's end, or an end copy reaching its own end): +1 if the piece goes on to
        the right of the pair's vertical line, -1 to the left, 0 if it sends no branch (a
        corner of the domain that J = 0 only touches); None inside the range."""
        piece = self.straight(pre.chart_a, pre.chart_b)
        span = None if piece is None else piece.x_span
        exact = None if span is None else self.exact_point(pre)
        if span is not None and exact is not None:
            # The moving parameter is monotone in x: at an end of its range iff x is at an
            # end of the piece's x-span, and the piece goes on inwards from there.
            return 1 if exact[0] == span[0] else -1 if exact[0] == span[1] else None
        ends = [(var, inward) for var, chart, value in (("u", pre.chart_a, pre.u),
                                                        ("v", pre.chart_b, pre.v))
                if not chart.end and (inward := range_end(chart, value)) != 0]
        if not ends:
            return None
        if len(ends) > 1:
            return self._corner_side(pre, ends)
        var, inward = ends[0]
        if piece is not None and piece.direction[0] != 0:
            # x moves with the piece's parameter at the rate direction[0] ≠ 0
            return inward if piece.direction[0] > 0 else -inward
        jac = self.pieces.jacobian(pre.chart_a, pre.chart_b)
        # Along the flow V = (J_v, -J_u) the moving parameter has du/ds = J_v, dv/ds = -J_u.
        speed = jac.derivative("v") if var == "u" else -jac.derivative("u")

        def value_at(bits: int) -> arb:
            dx, _ = self.flow_derivatives(pre, bits)
            with arb_prec(bits + 64):
                return dx * eval_mpoly_arb(speed, pre.balls(bits)) * inward

        return certified_sign(value_at, self.prec_cap, NonGenericError(
            "the envelope has a vertical tangent at the end of a parameter range"))

    def _corner_side(self, pre: Preimage, ends: list[tuple[str, int]]) -> int:
        """:meth:`range_end_side` for a pair at a corner of the parameter domain (both
        parameters at an end of their ranges: two pieces ending at once, as two quarter
        circles over the same angles summed). The branch of J = 0 entering the domain
        goes along the flow V = (J_v, -J_u) or against it, as both parameters must go
        inwards (certified signs); 0 when J = 0 only touches the corner (either way one
        parameter leaves its range: the piece sends no branch), refused when it runs along
        a side of the domain there."""
        jac = self.pieces.jacobian(pre.chart_a, pre.chart_b)
        speeds = {"u": jac.derivative("v"), "v": -jac.derivative("u")}

        def sign_of(value_at: Callable[[int], arb]) -> int:
            return certified_sign(value_at, self.prec_cap, NonGenericError(
                "the envelope meets a corner of the parameter domain tangent to a side of "
                "it, or with a vertical tangent"))

        def inwards(var: str, inward: int) -> int:
            def value_at(bits: int) -> arb:
                with arb_prec(bits + 64):
                    return eval_mpoly_arb(speeds[var], pre.balls(bits)) * inward
            return sign_of(value_at)

        directions = {inwards(var, inward) for var, inward in ends}
        if len(directions) != 1:
            return 0  # J = 0 meets the closed domain at the corner only: no branch
        return directions.pop() * sign_of(lambda bits: self.flow_derivatives(pre, bits)[0])

    def fold_side(self, pre: Preimage, line: RealAlgebraic) -> int:
        """+1 if Γ near a critical pair (cusp or vertical turning point on x = ``line``)
        lies to the right of the line, -1 if to the left (sign of d²x/ds² along J = 0)."""
        nx, _, den = self.pieces.map(pre.chart_a, pre.chart_b)
        flow = self._flow(pre)
        h = nx - _X * den  # D·(x(u, v) - x): vanishes with its first flow derivative here
        h2 = flow(flow(h))

        def value_at(bits: int) -> arb:
            line.refine_bits(bits)
            vals = {**pre.balls(bits), "x": line.to_arb(bits + 64)}
            return eval_mpoly_arb(h2, vals) * eval_mpoly_arb(den, vals)

        return certified_sign(value_at, self.prec_cap, NonGenericError(
            "a cusp or vertical tangent of the envelope is degenerate (higher order contact "
            f"with the vertical line x ≈ {float(line):.6g})"
        ))
