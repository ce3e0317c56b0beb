"""What a geometrical convolution must provide to the envelope machinery (paper §4, §8).

A convolution of two curves alpha(u), beta(v) is a map f(u, v) into the plane. The envelope
algorithm needs from it only exact polynomial data in the parameters:

* the map itself, f(u, v) = (Nx/D, Ny/D) as polynomials in (u, v);
* the Jacobian (parallel-tangent) condition J(u, v) = 0, numerators cleared;
* the curvature-sum condition k(u) + k(v) = 0 (cusps, Definition 3 (ii));
* the turning conditions n·alpha'(u) = n·beta'(v) = 0 (Lemma 7);
* the zero-curvature condition of each curve (Definition 3 (i)).

:class:`MinkowskiSum` is the Minkowski sum f = alpha + beta. The Minkowski product of paper §8
plugs in by subclassing :class:`Convolution` and overriding these methods.

All polynomials live in the ring ``RING_NAMES = ("x", "y", "u", "v")`` of
:func:`minkowski_exact.algebra.polys.mpoly_ring`; u is the parameter of the first curve and
v the parameter of the second.

>>> from minkowski_exact.curves import Curve
>>> circle, quartic = Curve.parse("cos(t), sin(t)"), Curve.parse("t, t**4")
>>> ca, cb = charts(circle)[0], charts(quartic)[0]
>>> print(MinkowskiSum().jacobian(ca, cb))
u^2 - 8*u*v^3 - 1
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass
from functools import cached_property
from math import lcm

from flint import acb, arb, fmpq, fmpq_mpoly, fmpq_mpoly_ctx, fmpq_poly, fmpz_mpoly

from .algebra.polys import (
    derivative,
    eval_mpoly_arb,
    eval_poly_arb,
    irreducible_factors,
    mpoly_ring,
    primitive_part,
    to_fmpz_poly,
)
from .algebra.real_algebraic import RealAlgebraic, real_roots
from .curves import Curve, Operand, PiecewiseCurve, Shape, arc_ends, curve_pieces
from .errors import TURN_HINT, NonGenericError
from .frame import Rotation

__all__ = [
    "RING_NAMES",
    "Chart",
    "Convolution",
    "MinkowskiProduct",
    "MinkowskiSum",
    "Normal",
    "charts",
    "end_charts",
]

RING_NAMES = ("x", "y", "u", "v")

#: A normal of the turning conditions: an axis, or a rational direction (p, q).
Normal = str | tuple[fmpq, fmpq]
_RING = mpoly_ring(RING_NAMES)
_QRING = fmpq_mpoly_ctx.get(RING_NAMES, "lex")
_INDEX = {name: i for i, name in enumerate(RING_NAMES)}

# Chart at infinity: solve on a neighbourhood of s = 0 (so boxes there have interior, which
# the Krawczyk test needs) and keep only the solutions with s = 0 exactly; s != 0 repeats
# solutions the main chart already has.
INFINITY_CHART_RADIUS = fmpq(1, 2)


@dataclass(frozen=True)
class Chart:
    """One parameter chart of a curve, with the part of its parameter line that counts.

    ``curve`` is the parameterization used in this chart. For the main chart the domain is
    the curve's own (``lo``/``hi`` None when unbounded); a corner copy cut to its turning
    fan (:mod:`minkowski_exact.envelope.fans`) has a part of it, between exact roots. For
    ``at_infinity`` charts (s = -1/t) only s = 0 counts; solving uses s in [-1/2, 1/2].

    >>> [c.label for c in charts(Curve.parse("cos(t), sin(t)"))]
    ['s', 's_inf']
    """

    curve: Curve
    lo: fmpq | RealAlgebraic | None
    hi: fmpq | RealAlgebraic | None
    at_infinity: bool = False
    #: an end chart pins the parameter to lo == hi, an end of a bounded arc: paired with a
    #: chart of the other curve it carries the end copy of paper eq. (4)
    end: bool = False
    #: for the end chart of a corner of a piecewise curve: the next piece and its start
    #: (the corner point is this piece's end and the next piece's start)
    joint: tuple[Curve, fmpq] | None = None

    @property
    def label(self) -> str:
        """The chart's parameter name (``s_inf`` = -1/s for the chart at infinity)."""
        return self.curve.param

    def rational_ends(self) -> tuple[fmpq, fmpq]:
        """The ends of a bounded range known to be rational: those of every chart but a
        fan's (cut at its boundary), which the callers never get (end charts, straight
        pieces, the charts of pieces that are no end copies)."""
        assert isinstance(self.lo, fmpq) and isinstance(self.hi, fmpq), "rational ends"
        return self.lo, self.hi

    def outer_range(self) -> tuple[fmpq | None, fmpq | None]:
        """Rational bounds of the range (None: unbounded): its ends, or for an
        irrational end (a fan's boundary) the outer end of its isolating interval.

        >>> from minkowski_exact.algebra.real_algebraic import real_roots
        >>> sqrt2 = real_roots(fmpq_poly([-2, 0, 1]), 0)[0]
        >>> lo, hi = Chart(Curve.circle(1), fmpq(0), sqrt2).outer_range()
        >>> lo, hi >= sqrt2
        (0, True)
        """
        lo = self.lo.lo if isinstance(self.lo, RealAlgebraic) else self.lo
        hi = self.hi.hi if isinstance(self.hi, RealAlgebraic) else self.hi
        return lo, hi


def charts(curve: Curve) -> list[Chart]:
    """The charts that together cover ``curve``: the main one, plus s = -1/t if closed.

    >>> len(charts(Curve.parse("t, t**4")))
    1
    """
    assert curve.domain is not None  # set by Curve.__post_init__
    lo, hi = curve.domain.bounds or (None, None)
    out = [Chart(curve, lo, hi)]
    if curve.has_point_at_infinity:
        out.append(
            Chart(curve.chart_at_infinity(), -INFINITY_CHART_RADIUS, INFINITY_CHART_RADIUS, True)
        )
    return out


def end_charts(curve: Operand) -> list[Chart]:
    """The end charts of a bounded arc, or of the free ends and the corners of a
    piecewise curve, or of every contour of a shape (none for other curves; a joint with
    a continuous tangent has no end copy).

    >>> [c.lo for c in end_charts(Curve.parse("t, t**2; t in [0, 1]"))]
    [0, 1]
    """
    if isinstance(curve, Shape):
        return [chart for contour in curve.contours for chart in end_charts(contour)]
    if isinstance(curve, PiecewiseCurve):
        out = []
        if not curve.is_closed:
            first, last = curve.pieces[0], curve.pieces[-1]
            out = [Chart(first, arc_ends(first)[0], arc_ends(first)[0], end=True),
                   Chart(last, arc_ends(last)[1], arc_ends(last)[1], end=True)]
        for piece, following in curve.joints:
            if PiecewiseCurve.is_corner(piece, following):
                end = arc_ends(piece)[1]
                out.append(Chart(piece, end, end, end=True,
                                 joint=(following, arc_ends(following)[0])))
        return out
    assert curve.domain is not None  # set by Curve.__post_init__
    if curve.domain.kind != "arc":
        return []
    return [Chart(curve, end, end, end=True) for end in arc_ends(curve)]


def _lift(p: fmpq_poly, var: str) -> fmpq_mpoly:
    """The univariate ``p`` as a polynomial of the ring in variable ``var``."""
    k = _INDEX[var]
    terms = {}
    for i, c in enumerate(p.coeffs()):
        if c != 0:
            exps = [0] * len(RING_NAMES)
            exps[k] = i
            terms[tuple(exps)] = c
    return _QRING.from_dict(terms)


def _integral(p: fmpq_mpoly) -> fmpz_mpoly:
    """A primitive integer polynomial with the same zero set (denominators cleared)."""
    return primitive_part(_common_integral(p)[0])


class Convolution:
    """Interface of a geometrical convolution f(u, v) of two curves (see module docstring)."""

    name = "convolution"
    #: how the result is written between the two curves (``α ⊕ β``)
    symbol = "∘"
    #: whether J(u, v) may vanish on a whole line u = const or v = const of the parameter
    #: plane (a legitimate envelope component for products; impossible for the sum of two
    #: regular curves without straight pieces)
    allows_parameter_lines = False
    #: whether the copy of a point of one curve is a translate of the other curve (a
    #: sum): a straight piece's copies are then parallel segments with a constant degree
    #: change, which :mod:`minkowski_exact.envelope.collinear` merges where they overlap
    translates_copies = False

    def check_curves(self, a: Operand, b: Operand) -> None:
        """Raise a :class:`~minkowski_exact.errors.MinkowskiError` if the pair is outside
        what this convolution's envelope algorithm treats."""

    def image_box(self, box_a: Box, box_b: Box) -> Box:
        """Rational bounds of f(u, v) given bounds (xmin, xmax, ymin, ymax) of each curve."""
        raise NotImplementedError

    def sum_map(self, a: Chart, b: Chart) -> tuple[fmpz_mpoly, fmpz_mpoly, fmpz_mpoly]:
        """Integer polynomials (Nx, Ny, D) in (u, v) with f(u, v) = (Nx/D, Ny/D)."""
        raise NotImplementedError

    def jacobian(self, a: Chart, b: Chart) -> fmpz_mpoly:
        """The Jacobian condition J(u, v) (numerators cleared, primitive)."""
        raise NotImplementedError

    def curvature_sum(self, a: Chart, b: Chart) -> tuple[fmpz_mpoly, fmpz_mpoly]:
        """Two polynomials whose common zeros are the pairs with k(u) + k(v) = 0."""
        raise NotImplementedError

    def tangents_dot(self, a: Chart, b: Chart) -> fmpz_mpoly:
        """An integer polynomial in (u, v) with the sign of ∂f/∂u · ∂f/∂v, the dot
        product of the two copies' tangents at a pair (not made primitive: its sign is
        what counts). Here from the map: ∂f/∂w = G_w / D² with G_w = N_w D − N D_w, so
        G_u · G_v (D⁴ > 0)."""
        nx, ny, den = self.sum_map(a, b)
        gux, guy, gvx, gvy = (derivative(num, var) * den - num * derivative(den, var)
                              for var in ("u", "v") for num in (nx, ny))
        return gux * gvx + guy * gvy

    def turning(self, a: Chart, b: Chart, normal: Normal) -> tuple[fmpz_mpoly, fmpz_mpoly]:
        """(n·alpha'(u), n·beta'(v)) numerators for n = (1, 0) (``"x"``), (0, 1) (``"y"``)
        or a rational direction (p, q) (the user's axes seen from a turned frame)."""
        raise NotImplementedError

    def turned(self, a: Operand, b: Operand, rotation: Rotation,
               ) -> tuple[Operand, Operand]:
        """Two curves whose convolution is the rotation of this one's (see
        :mod:`minkowski_exact.frame`)."""
        raise NotImplementedError

    def zero_curvature(self, chart: Chart, var: str) -> fmpz_mpoly:
        """A polynomial in ``var`` whose real roots are the zero-curvature parameters."""
        raise NotImplementedError

    def curvature_sum_ball(self, a: Chart, b: Chart, u: arb, v: arb) -> tuple[arb, arb]:
        """Balls of the curvature term k(u) + k(v) of the degree-change formula (14)."""
        raise NotImplementedError

    def crossing_term(self, a: Chart, b: Chart, u: arb, v: arb,
                      normal: tuple[int, int] = (0, 1)) -> arb:
        """Lemma 5, eq. (14): crossing Γ in the direction ``normal`` at the point generated
        by (u, v) changes the covering degree by 2·sign of this ball's value,
        (k(u) + k(v))·n (decide the sign with refined balls)."""
        kx, ky = self.curvature_sum_ball(a, b, u, v)
        return kx * normal[0] + ky * normal[1]


Box = tuple[fmpq, fmpq, fmpq, fmpq]


class MinkowskiSum(Convolution):
    """The Minkowski sum f(u, v) = alpha(u) + beta(v) (paper §3-§7).

    >>> from minkowski_exact.curves import Curve
    >>> ca = charts(Curve.parse("t, t**2"))[0]
    >>> cb = charts(Curve.parse("cos(t), sin(t)"))[0]
    >>> [str(p) for p in MinkowskiSum().turning(ca, cb, "x")]
    ['1', 'v']
    """

    name = "minkowski_sum"
    symbol = "⊕"
    translates_copies = True

    # J = 0 has lines v = const exactly when the first curve has a straight piece (its
    # tangent direction is constant); they are envelope components like the others.
    allows_parameter_lines = True

    def check_curves(self, a: Operand, b: Operand) -> None:
        for curve in (*curve_pieces(a), *curve_pieces(b)):
            assert curve.domain is not None  # set by Curve.__post_init__
            if not curve.has_linear_component():
                continue
            if curve.domain.kind != "arc":
                # Special in every frame (whole arcs of parallel tangents to the line's
                # ends at infinity): a hint that fits, not the rotation's.
                raise NonGenericError(
                    f"the curve {curve.as_sympy()} is a whole straight line: its parallel "
                    "tangents make whole arcs of J = 0", hint="give a segment of it that "
                    "covers the window (\"...; t in [a, b]\")")
            if any(d.is_zero() for d in curve.derivative()[:2]):
                raise NonGenericError(
                    f"the curve {curve.as_sympy()} is a horizontal or vertical straight piece: "
                    "the vertical sweep needs straight pieces in general directions",
                    hint=TURN_HINT)

    def image_box(self, box_a: Box, box_b: Box) -> Box:
        return (box_a[0] + box_b[0], box_a[1] + box_b[1],
                box_a[2] + box_b[2], box_a[3] + box_b[3])

    def sum_map(self, a: Chart, b: Chart) -> tuple[fmpz_mpoly, fmpz_mpoly, fmpz_mpoly]:
        ca, cb = _lifted(a.curve, "u"), _lifted(b.curve, "v")
        nx = ca.x * cb.w + cb.x * ca.w
        ny = ca.y * cb.w + cb.y * ca.w
        den = ca.w * cb.w
        nx_z, ny_z, den_z = _common_integral(nx, ny, den)
        return nx_z, ny_z, den_z

    def jacobian(self, a: Chart, b: Chart) -> fmpz_mpoly:
        ca, cb = _lifted(a.curve, "u"), _lifted(b.curve, "v")
        return _integral(ca.dx * cb.dy - ca.dy * cb.dx)

    def tangents_dot(self, a: Chart, b: Chart) -> fmpz_mpoly:
        """α'(u) · β'(v) up to a positive factor: ∂f/∂u = α'(u) and ∂f/∂v = β'(v), the
        curves' own tangents (a product of the map's gradients had four times the
        degree, and a polygon ⊕ disk spent a fifth of its pieces' set-up on it).

        >>> from minkowski_exact.curves import Curve
        >>> line, circle = (charts(Curve.parse(c))[0] for c in ("t, 2*t", "cos(t), sin(t)"))
        >>> str(MinkowskiSum().tangents_dot(line, circle))   # (1, 2)·(-4v, 2 - 2v²)
        '-4*v^2 - 4*v + 4'
        """
        ca, cb = _lifted(a.curve, "u"), _lifted(b.curve, "v")
        return _common_integral(ca.dx * cb.dx + ca.dy * cb.dy)[0]

    def curvature_sum(self, a: Chart, b: Chart) -> tuple[fmpz_mpoly, fmpz_mpoly]:
        ca, cb = _lifted(a.curve, "u"), _lifted(b.curve, "v")
        kx = ca.kx * cb.kden + cb.kx * ca.kden
        ky = ca.ky * cb.kden + cb.ky * ca.kden
        return _integral(kx), _integral(ky)

    def turning(self, a: Chart, b: Chart, normal: Normal) -> tuple[fmpz_mpoly, fmpz_mpoly]:
        ca, cb = _lifted(a.curve, "u"), _lifted(b.curve, "v")
        return (_integral(_along(normal, ca.dx, ca.dy)),
                _integral(_along(normal, cb.dx, cb.dy)))

    def turned(self, a: Operand, b: Operand, rotation: Rotation,
               ) -> tuple[Operand, Operand]:
        # R(a) + R(b) = R(a + b)
        return rotation.turn_curve(a), rotation.turn_curve(b)

    def zero_curvature(self, chart: Chart, var: str) -> fmpz_mpoly:
        return _integral(_lift(chart.curve.curvature_numerator(), var))

    def curvature_sum_ball(self, a: Chart, b: Chart, u: arb, v: arb) -> tuple[arb, arb]:
        ka, kb = a.curve.curvature_vector(), b.curve.curvature_vector()
        out = []
        for i in (0, 1):
            out.append(eval_poly_arb(ka[i], u) / eval_poly_arb(ka[2], u)
                       + eval_poly_arb(kb[i], v) / eval_poly_arb(kb[2], v))
        return out[0], out[1]


class MinkowskiProduct(Convolution):
    """The Minkowski product f(u, v) = alpha(u)·beta(v) of complex numbers (paper §8, (6)).

    In log coordinates the product is the Minkowski sum of log alpha and log beta, so every
    condition is the sum's condition for the logarithmic Gauss map gamma' = alpha'/alpha:

    * J: alpha'/alpha ∥ beta'/beta, i.e. Im(E_a(u) E_b(v)) = 0 with
      E_a = A conj(P) (u only), E_b = P conj(A) (v only), alpha = A/W, alpha' = P/W²;
    * cusps: the logarithmic curvature vectors cancel. On J = 0, gamma_b' = λ gamma_a'
      with λ real, and k_a + k_b = 0 iff c_a λ³ + c_b = 0, where
      c = Im(gamma'' conj gamma') (the signed curvature times |gamma'|³); so the cusp pairs
      are the common zeros of J and that scalar condition;
    * the degree change (14) uses the logarithmic curvature vectors, with the crossing
      direction n carried to log coordinates by d(log f) = df/f.

    Curves through the origin are refused (log alpha is undefined there).

    >>> from minkowski_exact.curves import Curve
    >>> ca = charts(Curve.parse("cos(t), sin(t)"))[0]
    >>> cb = charts(Curve.parse("2 + cos(t)/2, sin(t)/2"))[0]
    >>> from minkowski_exact.algebra.polys import irreducible_factors
    >>> # the unit circle is straight in log coordinates: J = 0 is the line v = 0 (θ = 0)
    >>> irreducible_factors(MinkowskiProduct().jacobian(ca, cb))
    [(v, 1), (v^2 + 1, 1), (u^2 + 1, 2)]
    """

    name = "minkowski_product"
    symbol = "⊗"
    allows_parameter_lines = True

    def check_curves(self, a: Operand, b: Operand) -> None:
        for curve in (*curve_pieces(a), *curve_pieces(b)):
            if _passes_through_origin(curve):
                raise NonGenericError(
                    f"the curve {curve.as_sympy()} passes through the origin, where the "
                    "logarithmic Gauss map of the Minkowski product is undefined"
                )

    def image_box(self, box_a: Box, box_b: Box) -> Box:
        ax, ay, bx, by = ((box_a[0], box_a[1]), (box_a[2], box_a[3]),
                          (box_b[0], box_b[1]), (box_b[2], box_b[3]))
        x = _interval_sub(_interval_mul(ax, bx), _interval_mul(ay, by))
        y = _interval_add(_interval_mul(ax, by), _interval_mul(ay, bx))
        return x[0], x[1], y[0], y[1]

    def sum_map(self, a: Chart, b: Chart) -> tuple[fmpz_mpoly, fmpz_mpoly, fmpz_mpoly]:
        ca, cb = _lifted(a.curve, "u"), _lifted(b.curve, "v")
        nx = ca.x * cb.x - ca.y * cb.y
        ny = ca.x * cb.y + ca.y * cb.x
        nx_z, ny_z, den_z = _common_integral(nx, ny, ca.w * cb.w)
        return nx_z, ny_z, den_z

    def jacobian(self, a: Chart, b: Chart) -> fmpz_mpoly:
        ea, eb = _LogGauss(a.curve).e_conj_p(), _LogGauss(b.curve).p_conj_e()
        return _integral(_lift(ea[0], "u") * _lift(eb[1], "v")
                         + _lift(ea[1], "u") * _lift(eb[0], "v"))

    def curvature_sum(self, a: Chart, b: Chart) -> tuple[fmpz_mpoly, fmpz_mpoly]:
        ga, gb = _LogGauss(a.curve), _LogGauss(b.curve)
        ea, eb = ga.e_conj_p(), gb.p_conj_e()
        # λ = L/M on J = 0 (see the class docstring), c = g/H² for each curve.
        lam_num = _lift(a.curve.W, "u") * (_lift(ea[0], "u") * _lift(eb[0], "v")
                                            - _lift(ea[1], "u") * _lift(eb[1], "v"))
        lam_den = _lift(b.curve.W * gb.abs_a2(), "v") * _lift(ga.abs_p2(), "u")
        scalar = (_lift(ga.c_num(), "u") * lam_num**3 * _lift(gb.h() ** 2, "v")
                  + _lift(gb.c_num(), "v") * lam_den**3 * _lift(ga.h() ** 2, "u"))
        return _without_common_factor(self.jacobian(a, b), _integral(scalar))

    def turning(self, a: Chart, b: Chart, normal: Normal) -> tuple[fmpz_mpoly, fmpz_mpoly]:
        # f_u ∝ P_a A_b and f_v ∝ A_a P_b (positive real factors dropped).
        ga, gb = _LogGauss(a.curve), _LogGauss(b.curve)
        fu = _complex_lift_product(ga.p, "u", gb.a, "v")
        fv = _complex_lift_product(ga.a, "u", gb.p, "v")
        return _integral(_along(normal, *fu)), _integral(_along(normal, *fv))

    def turned(self, a: Operand, b: Operand, rotation: Rotation,
               ) -> tuple[Operand, Operand]:
        # (R a)·b = R(a·b): multiplying by the unit complex number c + i·s turns the product
        return rotation.turn_curve(a), b

    def zero_curvature(self, chart: Chart, var: str) -> fmpz_mpoly:
        return _integral(_lift(_LogGauss(chart.curve).c_num(), var))

    def curvature_sum_ball(self, a: Chart, b: Chart, u: arb, v: arb) -> tuple[arb, arb]:
        total = _LogGauss(a.curve).curvature_ball(u) + _LogGauss(b.curve).curvature_ball(v)
        return total.real, total.imag

    def crossing_term(self, a: Chart, b: Chart, u: arb, v: arb,
                      normal: tuple[int, int] = (0, 1)) -> arb:
        # A direction n at f corresponds to n/f in log coordinates; n·conj(f) has the same
        # direction, and (k_a + k_b)·m = Re((k_a + k_b)·conj(m)).
        kx, ky = self.curvature_sum_ball(a, b, u, v)
        nx, ny, den = self.sum_map(a, b)
        vals = {"u": u, "v": v}
        d = eval_mpoly_arb(den, vals)
        f = acb(eval_mpoly_arb(nx, vals) / d, eval_mpoly_arb(ny, vals) / d)
        return (acb(kx, ky) * acb(normal[0], -normal[1]) * f).real


@dataclass(frozen=True)
class _LogGauss:
    """The logarithmic Gauss map gamma' = alpha'/alpha of one curve, as complex
    polynomials (pairs (re, im) of fmpq_poly) in its parameter: alpha = A/W, alpha' = P/W²,
    gamma' = G/H with G = P conj(A), H = W |A|²."""

    curve: Curve

    @property
    def a(self) -> tuple[fmpq_poly, fmpq_poly]:
        return self.curve.X, self.curve.Y

    @property
    def p(self) -> tuple[fmpq_poly, fmpq_poly]:
        dx, dy, _ = self.curve.derivative()
        return dx, dy

    def e_conj_p(self) -> tuple[fmpq_poly, fmpq_poly]:
        """A·conj(P) = W |A|² conj(gamma')."""
        return _cmul(self.a, _conj(self.p))

    def p_conj_e(self) -> tuple[fmpq_poly, fmpq_poly]:
        """P·conj(A) = G = W |A|² gamma'."""
        return _cmul(self.p, _conj(self.a))

    def abs_a2(self) -> fmpq_poly:
        return self.curve.X**2 + self.curve.Y**2

    def abs_p2(self) -> fmpq_poly:
        px, py = self.p
        return px**2 + py**2

    def h(self) -> fmpq_poly:
        return self.curve.W * self.abs_a2()

    def c_num(self) -> fmpq_poly:
        """Im(G' conj G): Im(gamma'' conj gamma') = c_num / H², zero exactly where the
        logarithmic curvature vanishes."""
        g = self.p_conj_e()
        dg = (g[0].derivative(), g[1].derivative())
        return _cmul(dg, _conj(g))[1]

    def curvature_ball(self, t: arb) -> acb:
        """Ball of the logarithmic curvature vector i gamma' c / |gamma'|⁴ (as a complex
        number), c = Im(gamma'' conj gamma')."""
        g = acb(*(eval_poly_arb(q, t) for q in self.p_conj_e()))
        g_re, g_im = self.p_conj_e()
        dg = acb(eval_poly_arb(g_re.derivative(), t), eval_poly_arb(g_im.derivative(), t))
        h, dh = eval_poly_arb(self.h(), t), eval_poly_arb(self.h().derivative(), t)
        gamma1 = g / h
        gamma2 = (dg * h - g * dh) / (h * h)
        c = (gamma2 * gamma1.conjugate()).imag
        return acb(0, 1) * gamma1 * c / abs(gamma1) ** 4


def _along(normal: Normal, x: fmpq_mpoly, y: fmpq_mpoly) -> fmpq_mpoly:
    """n·(x, y) for the normal ``"x"``, ``"y"`` or a rational direction (p, q)."""
    if normal == "x":
        return x
    if normal == "y":
        return y
    if isinstance(normal, str):
        raise ValueError(f"normal must be 'x', 'y' or a direction (p, q), not {normal!r}")
    p, q = normal
    return x * p + y * q


def _conj(z: tuple[fmpq_poly, fmpq_poly]) -> tuple[fmpq_poly, fmpq_poly]:
    return z[0], -z[1]


def _cmul(z: tuple[fmpq_poly, fmpq_poly],
          w: tuple[fmpq_poly, fmpq_poly]) -> tuple[fmpq_poly, fmpq_poly]:
    return z[0] * w[0] - z[1] * w[1], z[0] * w[1] + z[1] * w[0]


def _complex_lift_product(z: tuple[fmpq_poly, fmpq_poly], zvar: str,
                          w: tuple[fmpq_poly, fmpq_poly], wvar: str) -> tuple[fmpq_mpoly, ...]:
    """(re, im) of z(zvar)·w(wvar) in the ring."""
    zr, zi = _lift(z[0], zvar), _lift(z[1], zvar)
    wr, wi = _lift(w[0], wvar), _lift(w[1], wvar)
    return zr * wr - zi * wi, zr * wi + zi * wr


def _interval_mul(p: tuple[fmpq, fmpq], q: tuple[fmpq, fmpq]) -> tuple[fmpq, fmpq]:
    products = [x * y for x in p for y in q]
    return min(products), max(products)


def _interval_add(p: tuple[fmpq, fmpq], q: tuple[fmpq, fmpq]) -> tuple[fmpq, fmpq]:
    return p[0] + q[0], p[1] + q[1]


def _interval_sub(p: tuple[fmpq, fmpq], q: tuple[fmpq, fmpq]) -> tuple[fmpq, fmpq]:
    return p[0] - q[1], p[1] - q[0]


def _without_common_factor(f: fmpz_mpoly, g: fmpz_mpoly) -> tuple[fmpz_mpoly, fmpz_mpoly]:
    """``f``, ``g`` divided by their gcd, when the gcd has no real zero (a product of
    one-parameter factors without real roots, such as 1 + u²); a common factor with real
    zeros means a whole curve of solutions, which is refused."""
    common = f.gcd(g)
    if common.is_constant():
        return f, g
    for factor, _ in irreducible_factors(common):
        used = [i for i, d in enumerate(factor.degrees()) if d > 0]
        if len(used) > 1 or real_roots(to_fmpz_poly(factor)):
            raise NonGenericError(
                "the logarithmic curvatures cancel along a whole arc of the envelope"
            )
    return f / common, g / common


def _passes_through_origin(curve: Curve) -> bool:
    """Whether alpha(t) = 0 for a real t of the domain (or at t = oo of a closed curve)."""
    common = curve.X.gcd(curve.Y)
    assert curve.domain is not None  # set by Curve.__post_init__
    lo, hi = curve.domain.bounds or (None, None)
    if common.degree() > 0 and real_roots(common, lo, hi):
        return True
    return curve.has_point_at_infinity and curve.chart_at_infinity().point(0) == (0, 0)


def _common_integral(*polys: fmpq_mpoly) -> tuple[fmpz_mpoly, ...]:
    """Integer polynomials proportional to ``polys`` by ONE common rational factor."""
    den = lcm(1, *(int(c.q) for p in polys for c in p.coeffs()))
    return tuple(
        _RING.from_dict({m: (c * den).p for m, c in p.to_dict().items()}) for p in polys
    )


#: the curves' lifts by identity, most recent last (an entry keeps its curve alive, so
#: ids stay unique): the maps, Jacobians and turning conditions of a shape's pieces ask
#: for them again and again (a 96-gon ⊕ disk lifted 5,000 polynomials)
_LIFTS: OrderedDict[tuple[int, str], _Lifted] = OrderedDict()
_LIFTS_SIZE = 1024


def _lifted(curve: Curve, var: str) -> _Lifted:
    """The curve's :class:`_Lifted` data in ``var``, made once (while cached)."""
    key = (id(curve), var)
    hit = _LIFTS.get(key)
    if hit is None or hit.curve is not curve:
        hit = _LIFTS[key] = _Lifted(curve, var)
        if len(_LIFTS) > _LIFTS_SIZE:
            _LIFTS.popitem(last=False)
    _LIFTS.move_to_end(key)
    return hit


@dataclass(frozen=True)
class _Lifted:
    """A curve's exact data lifted into the ring in one parameter variable."""

    curve: Curve
    var: str

    @cached_property
    def x(self) -> fmpq_mpoly:
        return _lift(self.curve.X, self.var)

    @cached_property
    def y(self) -> fmpq_mpoly:
        return _lift(self.curve.Y, self.var)

    @cached_property
    def w(self) -> fmpq_mpoly:
        return _lift(self.curve.W, self.var)

    @cached_property
    def _d(self) -> tuple[fmpq_poly, fmpq_poly, fmpq_poly]:
        return self.curve.derivative()

    @cached_property
    def dx(self) -> fmpq_mpoly:
        return _lift(self._d[0], self.var)

    @cached_property
    def dy(self) -> fmpq_mpoly:
        return _lift(self._d[1], self.var)

    @cached_property
    def _k(self) -> tuple[fmpq_poly, fmpq_poly, fmpq_poly]:
        return self.curve.curvature_vector()

    @cached_property
    def kx(self) -> fmpq_mpoly:
        return _lift(self._k[0], self.var)

    @cached_property
    def ky(self) -> fmpq_mpoly:
        return _lift(self._k[1], self.var)

    @cached_property
    def kden(self) -> fmpq_mpoly:
        return _lift(self._k[2], self.var)
