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

from dataclasses import dataclass
from functools import cached_property
from math import lcm

from flint import arb, fmpq, fmpq_mpoly, fmpq_mpoly_ctx, fmpq_poly, fmpz_mpoly

from .algebra.polys import eval_poly_arb, mpoly_ring, primitive_part
from .curves import Curve

__all__ = ["RING_NAMES", "Chart", "Convolution", "MinkowskiSum", "charts"]

RING_NAMES = ("x", "y", "u", "v")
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
    the curve's own (``lo``/``hi`` None when unbounded). For ``at_infinity`` charts
    (s = -1/t) only s = 0 counts; solving uses s in [-1/2, 1/2].

    >>> [c.label for c in charts(Curve.parse("cos(t), sin(t)"))]
    ['s', 's_inf']
    """

    curve: Curve
    lo: fmpq | None
    hi: fmpq | None
    at_infinity: bool = False

    @property
    def label(self) -> str:
        """The chart's parameter name (``s_inf`` = -1/s for the chart at infinity)."""
        return self.curve.param


def charts(curve: Curve) -> list[Chart]:
    """The charts that together cover ``curve``: the main one, plus s = -1/t if closed.

    >>> len(charts(Curve.parse("t, t**4")))
    1
    """
    lo, hi = curve.domain.bounds or (None, None)
    out = [Chart(curve, lo, hi)]
    if curve.has_point_at_infinity:
        out.append(
            Chart(curve.chart_at_infinity(), -INFINITY_CHART_RADIUS, INFINITY_CHART_RADIUS, True)
        )
    return out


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

    def sum_map(self, a: Chart, b: Chart) -> tuple[fmpz_mpoly, fmpz_mpoly, fmpz_mpoly]:
        """Integer polynomials (Nx, Ny, D) in (u, v) with f(u, v) = (Nx/D, Ny/D)."""
        raise NotImplementedError

    def jacobian(self, a: Chart, b: Chart) -> fmpz_mpoly:
        """The Jacobian condition J(u, v) (numerators cleared, primitive)."""
        raise NotImplementedError

    def curvature_sum(self, a: Chart, b: Chart) -> tuple[fmpz_mpoly, fmpz_mpoly]:
        """Two polynomials whose common zeros are the pairs with k(u) + k(v) = 0."""
        raise NotImplementedError

    def turning(self, a: Chart, b: Chart, normal: str) -> tuple[fmpz_mpoly, fmpz_mpoly]:
        """(n·alpha'(u), n·beta'(v)) numerators for n = (1, 0) (``"x"``) or (0, 1) (``"y"``)."""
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


class MinkowskiSum(Convolution):
    """The Minkowski sum f(u, v) = alpha(u) + beta(v) (paper §3-§7).

    >>> from minkowski_exact.curves import Curve
    >>> ca = charts(Curve.parse("t, t**2"))[0]
    >>> cb = charts(Curve.parse("cos(t), sin(t)"))[0]
    >>> [str(p) for p in MinkowskiSum().turning(ca, cb, "x")]
    ['1', 'v']
    """

    name = "minkowski_sum"

    def sum_map(self, a: Chart, b: Chart) -> tuple[fmpz_mpoly, fmpz_mpoly, fmpz_mpoly]:
        ca, cb = _Lifted(a.curve, "u"), _Lifted(b.curve, "v")
        nx = ca.x * cb.w + cb.x * ca.w
        ny = ca.y * cb.w + cb.y * ca.w
        den = ca.w * cb.w
        return _common_integral(nx, ny, den)

    def jacobian(self, a: Chart, b: Chart) -> fmpz_mpoly:
        ca, cb = _Lifted(a.curve, "u"), _Lifted(b.curve, "v")
        return _integral(ca.dx * cb.dy - ca.dy * cb.dx)

    def curvature_sum(self, a: Chart, b: Chart) -> tuple[fmpz_mpoly, fmpz_mpoly]:
        ca, cb = _Lifted(a.curve, "u"), _Lifted(b.curve, "v")
        kx = ca.kx * cb.kden + cb.kx * ca.kden
        ky = ca.ky * cb.kden + cb.ky * ca.kden
        return _integral(kx), _integral(ky)

    def turning(self, a: Chart, b: Chart, normal: str) -> tuple[fmpz_mpoly, fmpz_mpoly]:
        ca, cb = _Lifted(a.curve, "u"), _Lifted(b.curve, "v")
        if normal == "x":
            return _integral(ca.dx), _integral(cb.dx)
        if normal == "y":
            return _integral(ca.dy), _integral(cb.dy)
        raise ValueError(f"normal must be 'x' or 'y', not {normal!r}")

    def zero_curvature(self, chart: Chart, var: str) -> fmpz_mpoly:
        return _integral(_lift(chart.curve.curvature_numerator(), var))

    def curvature_sum_ball(self, a: Chart, b: Chart, u: arb, v: arb) -> tuple[arb, arb]:
        ka, kb = a.curve.curvature_vector(), b.curve.curvature_vector()
        out = []
        for i in (0, 1):
            out.append(eval_poly_arb(ka[i], u) / eval_poly_arb(ka[2], u)
                       + eval_poly_arb(kb[i], v) / eval_poly_arb(kb[2], v))
        return out[0], out[1]


def _common_integral(*polys: fmpq_mpoly) -> tuple[fmpz_mpoly, ...]:
    """Integer polynomials proportional to ``polys`` by ONE common rational factor."""
    den = lcm(1, *(int(c.q) for p in polys for c in p.coeffs()))
    return tuple(
        _RING.from_dict({m: (c * den).p for m, c in p.to_dict().items()}) for p in polys
    )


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
    def _d(self):
        return self.curve.derivative()

    @cached_property
    def dx(self) -> fmpq_mpoly:
        return _lift(self._d[0], self.var)

    @cached_property
    def dy(self) -> fmpq_mpoly:
        return _lift(self._d[1], self.var)

    @cached_property
    def _k(self):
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
