"""Exact planar rational parametric curves: representation, parsing, presets, domains.

A :class:`Curve` is ``x(t) = X(t)/W(t), y(t) = Y(t)/W(t)`` with ``X, Y, W`` exact FLINT
``fmpq_poly`` (one common denominator, ``gcd(X, Y, W) = 1``, ``W`` monic), a parameter name
and a :class:`Domain`: ``closed`` (the real line plus the point at infinity ``t = oo``),
``line`` (the whole real line) or ``arc`` (a bounded interval ``[a, b]`` with rational ends).

Everything a later stage decides about a curve (poles, regularity, zero curvature) is
decided exactly: gcds over Q, exact rational roots from the factorisation over Q, and
FLINT's certified isolation for the irrational ones.

Trigonometric input (``cos(t), sin(t)``) is converted exactly by ``s = tan((t - m)/2)``
(``m`` is :attr:`Curve.theta_offset`, ``0`` unless an arc needs another origin); the new
parameter is always named ``s``, :attr:`Curve.trig` is ``True`` and the original angle is
``t = m + 2*atan(s)``. The point ``t = m + pi`` is ``s = oo``, kept by the closed domain and
reached through :meth:`Curve.chart_at_infinity`.

>>> c = Curve.parse("cos(t), sin(t)")
>>> c.as_sympy()
((1 - s**2)/(s**2 + 1), 2*s/(s**2 + 1))
>>> c.domain.kind, c.point_at_infinity()
('closed', (-1, 0))
"""

from __future__ import annotations

import itertools
import sys
from collections.abc import Sequence
from dataclasses import dataclass, replace
from fractions import Fraction
from functools import cached_property
from math import comb
from typing import TYPE_CHECKING, Any, TypeAlias

from flint import arb, fmpq, fmpq_poly, fmpz

from minkowski_exact.algebra.real_algebraic import RealAlgebraic, real_roots
from minkowski_exact.errors import CurveSpecError, RegularityError
from minkowski_exact.rationals import exact_number

# SymPy is imported lazily, by the functions that build from or print SymPy expressions:
# importing it takes about half a second, and curves parsed from spec strings
# (minkowski_exact.spec) or built from exact coefficients (Curve.circle, ...) and
# everything computed from them never need it. The spec reader is imported by the
# functions that read strings (a few ms: curves from coefficients do not need it), the
# readers of fonts and SVG files (outlines) by the constructors that read them.
if TYPE_CHECKING:
    import sympy

    from minkowski_exact.outlines import ConicPiece
    from minkowski_exact.spec import ParsedSpec, PiMultiple

__all__ = [
    "Curve",
    "Domain",
    "Operand",
    "PiecewiseCurve",
    "Shape",
    "arc_ends",
    "contours",
    "curve_pieces",
    "parse_curve",
    "rational_key",
    "to_fmpq",
]

ExactNumber: TypeAlias = "int | Fraction | str | fmpq | fmpz | sympy.Rational | float"


def rational_key(q: fmpq) -> tuple[fmpz, fmpz]:
    """A dictionary key of an exact rational: its numerator and denominator (in lowest
    terms, so equal rationals have equal keys). An fmpq's own hash, equal to the
    Fraction's, takes a modular inverse: 3 µs, five times this key's (the joints of a
    shape of hundreds of pieces and their curves are hashed in every inner loop).

    >>> rational_key(fmpq(6, -4)) == rational_key(fmpq(-3, 2))
    True
    """
    return q.p, q.q


def _poly_key(p: fmpq_poly) -> tuple:
    """A hashable key of a rational polynomial: its integer numerator's coefficients and
    its denominator (canonical: equal polynomials, equal keys)."""
    return tuple(p.numer().coeffs()), p.denom()


def _is_sympy(value: object) -> bool:
    """Whether ``value`` is a SymPy object, without importing SymPy (no SymPy object can
    exist before SymPy is imported)."""
    module = sys.modules.get("sympy")
    return module is not None and isinstance(value, module.Basic)


def to_fmpq(value: Any) -> fmpq:
    """Convert an exact number to ``fmpq``; floats are read from their decimal repr.

    Accepts ``int``, ``Fraction``, ``fmpq``, ``fmpz``, a SymPy ``Rational`` and strings such
    as ``"3/10"`` or ``"0.3"`` (read by :func:`minkowski_exact.rationals.exact_number`, with
    its limits). A float ``0.1`` means the decimal it prints as, ``1/10``.

    >>> to_fmpq("0.3"), to_fmpq(0.1), to_fmpq(Fraction(-2, 4))
    (3/10, 1/10, -1/2)
    """
    if isinstance(value, fmpq):
        return value
    if isinstance(value, fmpz):
        return fmpq(value)
    if _is_sympy(value) and value.is_Rational:
        return fmpq(int(value.p), int(value.q))
    exact = exact_number(value)  # text, int, Fraction, float; anything else is refused
    return fmpq(exact.numerator, exact.denominator)


@dataclass(frozen=True)
class Domain:
    """The parameter domain of a curve: ``closed``, ``line`` or ``arc``.

    ``bounds`` is ``(a, b)`` (``fmpq``) for an arc and ``None`` otherwise. ``line`` on a curve
    with a finite limit at infinity denotes the open chart without that point (what
    :meth:`Curve.chart_at_infinity` returns); curves built without a domain are closed.

    >>> Domain.arc(0, "1/2")
    Domain(kind='arc', bounds=(0, 1/2))
    >>> Domain.closed().contains(fmpq(7))
    True
    """

    kind: str
    bounds: tuple[fmpq, fmpq] | None = None

    def __hash__(self) -> int:
        # by rational_key: a curve's hash holds its domain's
        return hash((self.kind, self.bounds and tuple(map(rational_key, self.bounds))))

    def __post_init__(self) -> None:
        if self.kind not in ("closed", "line", "arc") or (self.kind == "arc") != bool(self.bounds):
            raise CurveSpecError(f"invalid domain {self.kind!r}: use closed, line or arc(a, b)")
        if self.bounds is not None:
            # exact rationals whatever was given (ints too): the hash reads them as such;
            # checked here, so that every way of making a domain is (not only arc())
            if len(self.bounds) != 2:
                raise CurveSpecError(f"an arc's domain is two bounds (a, b), got {self.bounds!r}")
            lo, hi = map(to_fmpq, self.bounds)
            if not lo < hi:
                raise CurveSpecError(f"an arc [a, b] needs a < b, got [{lo}, {hi}]")
            object.__setattr__(self, "bounds", (lo, hi))

    @classmethod
    def closed(cls) -> Domain:
        """The real line plus ``t = oo``. ``Domain.closed().kind == 'closed'``."""
        return cls("closed")

    @classmethod
    def line(cls) -> Domain:
        """The whole real line. ``Domain.line().bounds is None``."""
        return cls("line")

    @classmethod
    def arc(cls, a: ExactNumber, b: ExactNumber) -> Domain:
        """The interval ``[a, b]``, ``a < b`` exact rationals. ``Domain.arc(0, 1).bounds``."""
        return cls("arc", (to_fmpq(a), to_fmpq(b)))  # (checked by __post_init__)

    def contains(self, t: fmpq) -> bool:
        """Whether the finite parameter ``t`` is in the domain.

        >>> Domain.arc(0, 1).contains(fmpq(2))
        False
        """
        if self.bounds is None:
            return True
        return self.bounds[0] <= t <= self.bounds[1]

    def describe(self, param: str = "t") -> str:
        """Human-readable domain.

        >>> Domain.arc(0, 1).describe("t")
        't in [0, 1]'
        """
        if self.kind == "closed":
            return f"closed: {param} in R plus {param} = oo"
        if self.kind == "line":
            return f"line: {param} in R"
        assert self.bounds is not None
        return f"{param} in [{self.bounds[0]}, {self.bounds[1]}]"


# --- certified real roots -------------------------------------------------------------


def _roots_in_domain(p: fmpq_poly, domain: Domain) -> list[RealAlgebraic]:
    """The real roots of ``p`` in the (finite part of the) domain, decided exactly."""
    if p.degree() < 1:
        return []
    lo, hi = domain.bounds or (None, None)
    return real_roots(p, lo, hi)


def _describe_root(root: RealAlgebraic, param: str) -> str:
    q = root.as_rational()
    if q is not None:
        return f"{param} = {q}"
    import sympy

    poly = _poly_to_sympy(fmpq_poly(root.minimal_polynomial()), sympy.Symbol(param))
    return f"{param} ≈ {float(root):.10g} (a root of {poly})"


# --- polynomial helpers -----------------------------------------------------------------


def _poly_to_sympy(p: fmpq_poly, t: sympy.Symbol) -> sympy.Expr:
    import sympy

    coeffs = [sympy.Rational(int(c.p), int(c.q)) for c in p.coeffs()]
    return sympy.Add(*(c * t**i for i, c in enumerate(coeffs)))


def _sympy_to_poly(expr: sympy.Expr, t: sympy.Symbol) -> fmpq_poly:
    import sympy

    poly = sympy.Poly(expr, t)
    coeffs = poly.all_coeffs()[::-1]
    for c in coeffs:
        if not c.is_Rational:
            raise CurveSpecError(f"coefficient {c} is not a rational number")
    return fmpq_poly([fmpq(int(c.p), int(c.q)) for c in coeffs])


def _reverse(p: fmpq_poly, d: int) -> fmpq_poly:
    """``s**d * p(-1/s)``: the polynomial ``p`` in the chart ``s = -1/t``."""
    out = [fmpq(0)] * (d + 1)
    for i, c in enumerate(p.coeffs()):
        out[d - i] = c if i % 2 == 0 else -c
    return fmpq_poly(out)


def _reduce(nums: Sequence[fmpq_poly], den: fmpq_poly) -> tuple[fmpq_poly, ...]:
    """Divide numerators and denominator by their gcd and make the denominator monic."""
    g = den
    for n in nums:
        g = g.gcd(n)
    scale = fmpq_poly([den.leading_coefficient()]) * g
    return tuple(divmod(p, scale)[0] for p in (*nums, den))


def _horner_arb(p: fmpq_poly, t: arb) -> arb:
    acc = arb(0)
    for c in reversed(p.coeffs()):
        acc = acc * t + arb(c)
    return acc


# --- the curve --------------------------------------------------------------------------


@dataclass(frozen=True)
class Curve:
    """An exact rational parametric curve ``(X(t)/W(t), Y(t)/W(t))`` on a :class:`Domain`.

    Construction normalises (``gcd(X, Y, W) = 1``, ``W`` monic), picks the domain when it
    is ``None`` (closed when ``deg X, deg Y <= deg W``, else the whole line) and checks it:
    no pole on the domain and ``alpha'(t) != 0`` everywhere, including ``t = oo`` for a
    closed curve (:meth:`check_regular`).

    >>> c = Curve(fmpq_poly([0, 1]), fmpq_poly([0, 0, 0, 0, 1]), fmpq_poly([1]))
    >>> c.domain.kind, c.degree, c.is_polynomial
    ('line', 4, True)
    """

    X: fmpq_poly
    Y: fmpq_poly
    W: fmpq_poly
    param: str = "t"
    domain: Domain | None = None
    trig: bool = False
    # The angle origin m of a trigonometric curve: the plain integer 0 by default (equal
    # to sympy.Integer(0), same str and hash), a PiMultiple (e.g. pi/2, equal to SymPy's
    # pi/2, same str) when parsed from a spec, a SymPy expression from from_sympy; so that
    # parsing or building a curve from coefficients needs no SymPy.
    theta_offset: sympy.Expr | PiMultiple | int = 0

    def __post_init__(self) -> None:
        X, Y, W = (fmpq_poly(p) for p in (self.X, self.Y, self.W))
        if W.is_zero():
            raise CurveSpecError("the common denominator W is zero")
        g = X.gcd(Y).gcd(W)
        scale = fmpq_poly([W.leading_coefficient()]) * g
        X, Y, W = (divmod(p, scale)[0] for p in (X, Y, W))
        object.__setattr__(self, "X", X)
        object.__setattr__(self, "Y", Y)
        object.__setattr__(self, "W", W)
        bounded = max(X.degree(), Y.degree()) <= W.degree()
        if self.domain is None:
            object.__setattr__(self, "domain", Domain.closed() if bounded else Domain.line())
        elif self.domain.kind == "closed" and not bounded:
            raise CurveSpecError(
                "a closed curve needs a finite limit at t -> ±oo (deg X, deg Y <= deg W)"
            )
        self._check_poles()
        self.check_regular()

    def __hash__(self) -> int:
        return self._hash

    @cached_property
    def _hash(self) -> int:
        # Computed once: charts keyed by their curve are hashed in every inner loop.
        return hash((_poly_key(self.X), _poly_key(self.Y), _poly_key(self.W), self.param,
                     self.domain, self.trig, str(self.theta_offset)))

    # -- construction ------------------------------------------------------------------

    @classmethod
    def parse(cls, spec: str) -> Curve | PiecewiseCurve:
        """Parse the CLI syntax ``"X(t), Y(t)"`` or ``"X(t), Y(t); t in [a, b]"``, or a
        polygon ``"polygon(x0 y0, x1 y1, ...)"``, which is a :class:`PiecewiseCurve` of its
        edges (:meth:`parse_one` reads one curve only).

        One parameter of any name, numbers exact (``0.3`` is ``3/10``), ``^`` or ``**``
        for integer powers, sin/cos of integer multiples of the parameter; read exactly,
        without SymPy, by :func:`minkowski_exact.spec.parse_spec`.

        >>> Curve.parse("0.3*t, t^2; t in [0, 1]").as_sympy()
        (3*t/10, t**2)
        >>> len(Curve.parse("polygon(0 0, 1 0, 0 1)").pieces)
        3
        """
        from minkowski_exact.spec import parse_polygon

        vertices = parse_polygon(spec) if isinstance(spec, str) else None
        if vertices is not None:
            return PiecewiseCurve.polygon(vertices)
        return cls.parse_one(spec)

    @classmethod
    def parse_one(cls, spec: str) -> Curve:
        """One curve of the CLI syntax (see :meth:`parse`; a polygon is refused).

        >>> Curve.parse_one("cos(t), sin(t)").is_closed
        True
        """
        from minkowski_exact.spec import parse_polygon, parse_spec

        if isinstance(spec, str) and parse_polygon(spec) is not None:
            raise CurveSpecError("polygon(...) is a piecewise curve of straight pieces, "
                                 "not one curve")
        return cls._from_spec(parse_spec(spec))

    @classmethod
    def _from_spec(cls, spec: ParsedSpec, domain: Domain | None = None) -> Curve:
        """The curve a parsed spec describes; ``domain`` when the spec fixes none."""
        if spec.bounds is not None:
            domain = Domain.arc(*spec.bounds)
        elif spec.kind is not None:
            domain = Domain(spec.kind)
        return cls(spec.X, spec.Y, spec.W, spec.param, domain, spec.trig, spec.theta_offset)

    @classmethod
    def from_sympy(
        cls,
        x_expr: sympy.Expr | str,
        y_expr: sympy.Expr | str,
        t: sympy.Symbol | str,
        domain: Domain | tuple[Any, Any] | None = None,
    ) -> Curve:
        """Build a curve from SymPy expressions in the symbol ``t``.

        ``domain`` is a :class:`Domain`, a pair ``(a, b)`` (SymPy numbers; multiples of pi
        allowed for trigonometric curves) or ``None`` (closed or the whole line).

        >>> import sympy
        >>> t = sympy.Symbol("t")
        >>> Curve.from_sympy(1 / (1 + t**2), t / (1 + t**2), t).domain.kind
        'closed'
        """
        import sympy

        t = sympy.Symbol(t) if isinstance(t, str) else t
        x_expr, y_expr = (sympy.sympify(e) for e in (x_expr, y_expr))
        extra = (x_expr.free_symbols | y_expr.free_symbols) - {t}
        if extra:
            raise CurveSpecError(f"unexpected symbols {sorted(map(str, extra))} besides {t}")
        if isinstance(domain, Domain):
            if domain.kind != "arc":
                return cls._build(x_expr, y_expr, t, None, domain.kind)
            assert domain.bounds is not None
            domain = tuple(sympy.Rational(int(v.p), int(v.q)) for v in domain.bounds)
        bounds = None if domain is None else tuple(sympy.sympify(v) for v in domain)
        return cls._build(x_expr, y_expr, t, bounds)

    @classmethod
    def _build(
        cls,
        x_expr: sympy.Expr,
        y_expr: sympy.Expr,
        t: sympy.Symbol,
        bounds: tuple[sympy.Expr, sympy.Expr] | None,
        kind: str | None = None,
    ) -> Curve:
        """Curve from expressions; ``bounds`` is a range, ``kind`` a forced unbounded domain."""
        import sympy

        for e in (x_expr, y_expr):
            if e.has(sympy.zoo, sympy.oo, -sympy.oo, sympy.nan):
                raise CurveSpecError("a coordinate is undefined (division by zero)")
            if e.has(sympy.I):
                raise CurveSpecError(f"{e} is complex: coordinates must be real")
            funcs = [f for f in e.atoms(sympy.Function) if not isinstance(f, sympy.sin | sympy.cos)]
            if funcs:
                raise CurveSpecError(
                    f"unsupported function {sorted(map(str, funcs))[0]}: a coordinate must be a "
                    f"rational function of {t} or a polynomial in sin/cos of integer multiples "
                    f"of {t}"
                )
        if x_expr.has(sympy.sin, sympy.cos) or y_expr.has(sympy.sin, sympy.cos):
            if kind == "line":
                raise CurveSpecError(
                    "a trigonometric curve is periodic: omit the domain or give a range"
                )
            return _build_trig(x_expr, y_expr, t, bounds)
        X, Y, W = _rational_polys(x_expr, y_expr, t)
        domain = None if kind is None else Domain(kind)
        if bounds is not None:
            for v in bounds:
                if not v.is_Rational:
                    raise CurveSpecError(f"range bound {v} is not a rational number")
            domain = Domain.arc(*(to_fmpq(v) for v in bounds))
        return cls(X, Y, W, str(t), domain)

    @classmethod
    def circle(cls, r: ExactNumber = 1, center: tuple[ExactNumber, ExactNumber] = (0, 0)) -> Curve:
        """Circle of radius ``r``: ``center + r((1-s²)/(1+s²), 2s/(1+s²))``, closed, trig.

        >>> Curve.circle(2, (1, 0)).as_sympy()
        ((3 - s**2)/(s**2 + 1), 4*s/(s**2 + 1))
        """
        return cls.ellipse(r, r, center)

    @classmethod
    def ellipse(
        cls, a: ExactNumber, b: ExactNumber, center: tuple[ExactNumber, ExactNumber] = (0, 0)
    ) -> Curve:
        """Ellipse ``center + (a(1-s²)/(1+s²), 2bs/(1+s²))`` with semi-axes ``a, b > 0``.

        >>> Curve.ellipse(2, 1).point_at_infinity()
        (-2, 0)
        """
        a, b = to_fmpq(a), to_fmpq(b)
        if not (a > 0 and b > 0):
            raise CurveSpecError(f"semi-axes must be positive, got {a}, {b}")
        cx, cy = (to_fmpq(v) for v in center)
        W = fmpq_poly([1, 0, 1])
        X = fmpq_poly([a, 0, -a]) + cx * W
        Y = fmpq_poly([0, 2 * b]) + cy * W
        return cls(X, Y, W, "s", Domain.closed(), trig=True)

    @classmethod
    def polynomial(
        cls,
        x: Sequence[ExactNumber] | sympy.Expr | str,
        y: Sequence[ExactNumber] | sympy.Expr | str,
        domain: Domain | None = None,
    ) -> Curve:
        """Polynomial curve from coefficient lists (constant term first) or expressions.

        Expressions (SymPy or strings) must be polynomials in one common symbol; coefficient
        lists use the parameter ``t``. The domain defaults to the whole line.

        >>> Curve.polynomial([0, 1], [0, 0, 0, 0, 1]).as_sympy()
        (t, t**4)
        >>> Curve.polynomial("u", "u**2 - 1").param
        'u'
        """
        if _is_sympy(x) and _is_sympy(y):
            x_expr: sympy.Expr = x  # SymPy expressions (tested just above)
            y_expr: sympy.Expr = y
            symbols = x_expr.free_symbols | y_expr.free_symbols
            if len(symbols) != 1:
                raise CurveSpecError("a polynomial curve needs exactly one parameter")
            curve = cls.from_sympy(x_expr, y_expr, symbols.pop(), domain or Domain.line())
        elif (isinstance(x, str) or _is_sympy(x)) and (isinstance(y, str) or _is_sympy(y)):
            # Strings are read by the spec parser (exact, no SymPy); a SymPy expression
            # beside a string is read from its printed form.
            from minkowski_exact.spec import parse_coordinates

            spec = parse_coordinates([str(x), str(y)])
            if spec is None:
                raise CurveSpecError("a polynomial curve needs exactly one parameter")
            curve = cls._from_spec(spec, domain or Domain.line())
        else:
            X, Y = (fmpq_poly([to_fmpq(c) for c in coeffs]) for coeffs in (x, y))
            return cls(X, Y, fmpq_poly([1]), "t", domain or Domain.line())
        if not curve.is_polynomial:
            raise CurveSpecError(f"{x}, {y} is not a polynomial curve")
        return curve

    @classmethod
    def bezier(cls, control_points: Sequence[tuple[ExactNumber, ExactNumber]]) -> Curve:
        """Polynomial Bézier curve on ``t in [0, 1]``.

        >>> Curve.bezier([(0, 0), (1, 2), (2, 0)]).as_sympy()
        (2*t, -4*t**2 + 4*t)
        """
        return cls.rational_bezier(control_points, [1] * len(control_points))

    @classmethod
    def rational_bezier(
        cls,
        control_points: Sequence[tuple[ExactNumber, ExactNumber]],
        weights: Sequence[ExactNumber],
    ) -> Curve:
        """Rational Bézier curve on ``t in [0, 1]`` with exact weights.

        >>> Curve.rational_bezier([(1, 0), (1, 1), (0, 1)], [1, 1, 2]).as_sympy()
        ((1 - t**2)/(t**2 + 1), 2*t/(t**2 + 1))
        """
        if len(control_points) < 2 or len(weights) != len(control_points):
            raise CurveSpecError("need at least two control points and one weight for each")
        n = len(control_points) - 1
        X = Y = W = fmpq_poly([0])
        for i, ((px, py), w) in enumerate(zip(control_points, weights, strict=True)):
            bernstein = fmpq_poly([1, -1]) ** (n - i) * fmpq_poly([0, 1]) ** i * comb(n, i)
            basis = bernstein * to_fmpq(w)
            X, Y, W = X + basis * to_fmpq(px), Y + basis * to_fmpq(py), W + basis
        return cls(X, Y, W, "t", Domain.arc(0, 1))

    # -- basic properties ----------------------------------------------------------------

    @property
    def degree(self) -> int:
        """``max(deg X, deg Y, deg W)``. ``Curve.circle().degree == 2``."""
        return max(self.X.degree(), self.Y.degree(), self.W.degree())

    @property
    def is_affine(self) -> bool:
        """Whether the point is affine in the parameter (X, Y of degree at most 1, W
        constant: a polygon's edge), so that the tangent is constant.

        >>> Curve.parse("1 + 2*t, 3 - t").is_affine, Curve.circle().is_affine
        (True, False)
        """
        return self.W.degree() == 0 and self.degree <= 1

    @property
    def is_closed(self) -> bool:
        """Whether the domain is closed. ``Curve.circle().is_closed is True``."""
        return self._domain.kind == "closed"

    @property
    def is_polynomial(self) -> bool:
        """Whether ``W = 1``. ``Curve.parse("t, t^2").is_polynomial is True``."""
        return self.W.degree() == 0

    @property
    def has_point_at_infinity(self) -> bool:
        """Whether ``t = oo`` is a point of the curve. ``Curve.circle().has_point_at_infinity``."""
        return self.is_closed

    @property
    def symbol(self) -> sympy.Symbol:
        """The parameter as a SymPy symbol. ``Curve.circle().symbol == sympy.Symbol('s')``."""
        import sympy

        return sympy.Symbol(self.param)

    @property
    def _domain(self) -> Domain:
        assert self.domain is not None  # set by __post_init__
        return self.domain

    def as_sympy(self) -> tuple[sympy.Expr, sympy.Expr]:
        """``(x(t), y(t))`` as SymPy expressions, each coordinate in lowest terms.

        >>> Curve.parse("t, 1/(1+t^2)").as_sympy()
        (t, 1/(t**2 + 1))
        """
        t = self.symbol
        coords = []
        for p in (self.X, self.Y):
            num, den = _reduce([p], self.W)
            coords.append(_poly_to_sympy(num, t) / _poly_to_sympy(den, t))
        return coords[0], coords[1]

    # -- evaluation ----------------------------------------------------------------------

    def point(self, t: ExactNumber) -> tuple[fmpq, fmpq]:
        """The exact point at the finite parameter ``t`` of the domain.

        >>> Curve.circle().point(1)
        (0, 1)
        """
        t = to_fmpq(t)
        if not self._domain.contains(t):
            raise ValueError(f"{self.param} = {t} is outside the domain {self._domain.describe()}")
        w = self.W(t)
        return self.X(t) / w, self.Y(t) / w

    def end_points(self) -> tuple[tuple[fmpq, fmpq], tuple[fmpq, fmpq]]:
        """The exact points at the two ends of an arc (a curve on ``[a, b]``).

        >>> Curve.parse("t, t**2; t in [0, 1/2]").end_points()
        ((0, 0), (1/2, 1/4))
        """
        return self._end_points

    @cached_property
    def _end_points(self) -> tuple[tuple[fmpq, fmpq], tuple[fmpq, fmpq]]:
        # Computed once: a polygon's winding tests ask for every edge's ends each time.
        lo, hi = arc_ends(self)
        return self.point(lo), self.point(hi)

    def point_arb(self, t: arb) -> tuple[arb, arb]:
        """Ball enclosures of ``(x(t), y(t))`` for a ball ``t``.

        >>> x, y = Curve.circle().point_arb(arb(1))
        >>> x.contains(0) and y.contains(1)
        True
        """
        w = _horner_arb(self.W, t)
        return _horner_arb(self.X, t) / w, _horner_arb(self.Y, t) / w

    def point_at_infinity(self) -> tuple[fmpq, fmpq] | None:
        """The exact point ``t = oo`` of a closed curve, else ``None``.

        >>> Curve.circle(3).point_at_infinity()
        (-3, 0)
        """
        if not self.has_point_at_infinity:
            return None
        return self.chart_at_infinity().point(0)

    def chart_at_infinity(self) -> Curve:
        """The same curve in the chart ``s = -1/t`` (parameter ``<param>_inf``), domain line.

        ``s = 0`` is ``t = oo``: ``X~(s) = s^d X(-1/s)`` etc. with ``d = deg W``.

        >>> Curve.circle().chart_at_infinity().as_sympy()
        ((s_inf**2 - 1)/(s_inf**2 + 1), -2*s_inf/(s_inf**2 + 1))
        """
        if not self.has_point_at_infinity:
            raise CurveSpecError("only a closed curve has a point at infinity")
        d = self.W.degree()
        X, Y, W = (_reverse(p, d) for p in (self.X, self.Y, self.W))
        return Curve(X, Y, W, f"{self.param}_inf", Domain.line(), self.trig, self.theta_offset)

    # -- derivatives and curvature -------------------------------------------------------

    def derivative(self) -> tuple[fmpq_poly, fmpq_poly, fmpq_poly]:
        """``(dX, dY, W²)`` with ``x' = dX/W²``, ``y' = dY/W²``, ``dX = X'W - XW'``.

        >>> Curve.parse("t, t^4").derivative()
        (1, 4*x^3, 1)
        """
        return self._derivative

    @cached_property
    def _derivative(self) -> tuple[fmpq_poly, fmpq_poly, fmpq_poly]:
        # Computed once: tangents are asked for at every pair of the sweep, and the
        # products of rational polynomials are the bulk of a small polygon sum's time.
        X, Y, W = self.X, self.Y, self.W
        dW = W.derivative()
        return X.derivative() * W - X * dW, Y.derivative() * W - Y * dW, W * W

    def second_derivative(self) -> tuple[fmpq_poly, fmpq_poly, fmpq_poly]:
        """``(ddX, ddY, W³)`` with ``x'' = ddX/W³``, ``ddX = dX'W - 2 dX W'``.

        >>> Curve.parse("t, t^4").second_derivative()
        (0, 12*x^2, 1)
        """
        dX, dY, _ = self.derivative()
        W, dW = self.W, self.W.derivative()
        return dX.derivative() * W - 2 * dX * dW, dY.derivative() * W - 2 * dY * dW, W**3

    def tangent(self) -> tuple[fmpq_poly, fmpq_poly]:
        """``(dX, dY)``: a polynomial tangent vector, a positive multiple of ``alpha'``.

        >>> Curve.circle().tangent()
        ((-4)*x, (-2)*x^2 + 2)
        """
        dX, dY, _ = self.derivative()
        return dX, dY

    def tangent_at(self, t: fmpq) -> tuple[fmpq, fmpq]:
        """A positive multiple of alpha'(t), exactly (the derivative's numerators; W² > 0).

        >>> Curve.circle().tangent_at(fmpq(0))
        (0, 2)
        """
        dx, dy = self.tangent()
        return fmpq(dx(t)), fmpq(dy(t))

    def speed_squared(self) -> fmpq_poly:
        """``S = dX² + dY²`` so that ``|alpha'|² = S/W⁴`` (positive on the domain).

        >>> Curve.parse("t, t^4").speed_squared()
        16*x^6 + 1
        """
        dX, dY = self.tangent()
        return dX * dX + dY * dY

    def curvature_numerator(self) -> fmpq_poly:
        """``C = dX dY' - dY dX'``: its real roots are exactly the zero-curvature parameters.

        The sign of ``C`` is the sign of the signed curvature (``kappa = W² C / S^(3/2)``).

        >>> Curve.parse("t, t^4").curvature_numerator()
        12*x^2
        """
        dX, dY = self.tangent()
        return dX * dY.derivative() - dY * dX.derivative()

    def signed_curvature(self) -> tuple[fmpq_poly, fmpq_poly]:
        """``(N, S)`` with ``kappa = (x'y'' - y'x'')/|alpha'|³ = N / S^(3/2)``.

        ``N = W² C`` (see :meth:`curvature_numerator`), ``S`` = :meth:`speed_squared`; both
        polynomials, ``S > 0`` on the domain.

        >>> Curve.parse("t, t^4").signed_curvature()
        (12*x^2, 16*x^6 + 1)
        """
        return self.W * self.W * self.curvature_numerator(), self.speed_squared()

    def curvature_squared(self) -> tuple[fmpq_poly, fmpq_poly]:
        """``kappa²`` as a reduced exact rational function ``(num, den)``, ``den`` monic.

        >>> Curve.circle("3/2").curvature_squared()
        (4/9, 1)
        """
        N, S = self.signed_curvature()
        num, den = _reduce([N * N], S**3)
        return num, den

    def curvature_vector(self) -> tuple[fmpq_poly, fmpq_poly, fmpq_poly]:
        """``(kx, ky, k_den)``: ``k = (alpha'' - (alpha'.alpha''/|alpha'|²) alpha')/|alpha'|²``.

        In the plane ``k = C W² (-dY, dX) / S²``; returned reduced with ``k_den`` monic.

        >>> Curve.circle().curvature_vector()
        (x^2 + (-1), (-2)*x, x^2 + 1)
        """
        dX, dY = self.tangent()
        factor = self.curvature_numerator() * self.W * self.W
        S = self.speed_squared()
        kx, ky, den = _reduce([-factor * dY, factor * dX], S * S)
        return kx, ky, den

    def reflected(self) -> Curve:
        """The point reflection z ↦ −z: the same parameterization negated (a turn by π,
        so a contour keeps its orientation). A robot's configuration-space obstacle is
        obstacle ⊕ (−robot): the reference points where the robot meets the obstacle.

        >>> Curve.parse("1 + cos(t), sin(t)").reflected().point(0)
        (-2, 0)
        """
        return replace(self, X=-self.X, Y=-self.Y)

    def has_linear_component(self) -> bool:
        """Whether the curve is (a piece of) a straight line: ``C`` is identically zero.

        A rational curve is irreducible, so a straight piece makes the whole curve straight;
        a constant coordinate is the special case of an axis-parallel line.

        >>> Curve.parse("t, 2*t + 1").has_linear_component()
        True
        """
        return self._is_straight

    @cached_property
    def _is_straight(self) -> bool:
        # Computed once: a polygon sum asks it of every edge at every copy and crossing.
        return self.curvature_numerator().is_zero()

    def angle_ball(self, value: arb, at_infinity: bool = False) -> arb:
        """For a trigonometric curve, an enclosure of the angle t of a chart parameter's
        ball: t = m + 2·atan(s), or m + π + 2·atan(s') in the chart at infinity (s' = −1/s;
        both up to a multiple of 2π), reduced to (−π, π] by a whole number of turns.

        >>> c = Curve.parse("cos(t), sin(t)")
        >>> [round(float(b.mid()), 12) for b in (c.angle_ball(arb(1)),
        ...                                      c.chart_at_infinity().angle_ball(arb(0), True))]
        [1.570796326795, 3.14159265359]
        """
        assert self.trig, "a trigonometric curve"
        from minkowski_exact.spec import PiMultiple

        m = self.theta_offset
        if isinstance(m, PiMultiple):
            turns = m.q
        elif m == 0:
            turns = Fraction(0)
        else:  # from_sympy's origins are 0, π/2, π, −π/2: m/π is rational
            import sympy

            turns = Fraction(str(sympy.Rational(m / sympy.pi)))
        angle = arb.pi() * (arb(turns.numerator) / turns.denominator
                            + (1 if at_infinity else 0)) + 2 * value.atan()
        return angle - 2 * arb.pi() * round(float(angle.mid()) / (2 * 3.141592653589793))

    # -- checks --------------------------------------------------------------------------

    def _angle(self, s: fmpq | None) -> str:
        """For a trigonometric curve, the original angle of ``s`` (``None`` is ``s = oo``)."""
        if not self.trig:
            return ""
        import sympy

        if s is None:
            angle = self.theta_offset + sympy.pi
        else:
            angle = self.theta_offset + 2 * sympy.atan(sympy.Rational(int(s.p), int(s.q)))
        return f", angle t = {angle}"

    def _check_poles(self) -> None:
        for root in _roots_in_domain(self.W, self._domain):
            raise CurveSpecError(
                f"the denominator {_poly_to_sympy(self.W, self.symbol)} vanishes at "
                f"{_describe_root(root, self.param)}{self._angle(root.as_rational())}: the "
                "curve has a pole on its domain"
            )

    def check_regular(self) -> None:
        """Raise :class:`RegularityError` unless ``alpha'(t) != 0`` on the whole domain.

        Decided exactly: real roots of ``gcd(dX, dY)`` in the domain, and for a closed curve
        the chart at infinity at ``s = 0``.

        >>> Curve.parse("t^2, t^3")
        Traceback (most recent call last):
        ...
        minkowski_exact.errors.RegularityError: alpha'(t) = 0 at t = 0: ...
        """
        dX, dY = self.tangent()
        if dX.is_zero() and dY.is_zero():
            raise CurveSpecError("the curve is a single point: a curve needs a parameter")
        p = self.param
        for root in _roots_in_domain(dX.gcd(dY), self._domain):
            raise RegularityError(
                f"alpha'({p}) = 0 at {_describe_root(root, p)}{self._angle(root.as_rational())}:"
                " the parameterization is not regular there (a cusp or a stop)"
            )
        if self.is_closed:
            d = self.W.degree()
            X, Y, W = (_reverse(q, d) for q in (self.X, self.Y, self.W))
            dW0 = W.derivative()(fmpq(0))
            w0 = W(fmpq(0))
            dx0 = X.derivative()(fmpq(0)) * w0 - X(fmpq(0)) * dW0
            dy0 = Y.derivative()(fmpq(0)) * w0 - Y(fmpq(0)) * dW0
            if dx0 == 0 and dy0 == 0:
                raise RegularityError(
                    f"alpha'({p}) = 0 at {p} = oo{self._angle(None)} (the point at infinity, "
                    f"{p}_inf = 0 in the chart {p}_inf = -1/{p}): the parameterization is not "
                    "regular there"
                )


@dataclass(frozen=True)
class PiecewiseCurve:
    """Bounded arcs joined end to end, such as a spline, a polygon or a polygon with
    rounded corners; closed when the last piece ends where the first begins. Straight
    pieces are allowed.

    Joints are exact: each piece ends exactly where the next begins. Where the tangent
    turns (a corner, :meth:`is_corner`), the corner point contributes the copy of the
    other curve over the tangents of the turning fan; a tangent that reverses (a cusp)
    is refused.

    >>> track = PiecewiseCurve.parse("t, -1; t in [-1, 1] | 1 + sin(t), -cos(t); "
    ...                              "t in [0, pi] | -t, 1; t in [-1, 1] | "
    ...                              "-1 - sin(t), cos(t); t in [0, pi]")
    >>> len(track.pieces), track.is_closed, track.degree
    (4, True, 2)
    """

    pieces: tuple[Curve, ...]

    def __post_init__(self) -> None:
        pieces = tuple(self.pieces)
        object.__setattr__(self, "pieces", pieces)
        if not pieces:
            raise CurveSpecError("a piecewise curve needs at least one piece")
        for k, piece in enumerate(pieces):
            assert piece.domain is not None  # set by Curve.__post_init__
            if piece.domain.kind != "arc":
                raise CurveSpecError(
                    f"piece {k + 1} is not a bounded arc: give each piece a range "
                    '"X(t), Y(t); t in [a, b]"'
                )
        for k, (first, second) in enumerate(self.joints):
            end, start = arc_ends(first)[1], arc_ends(second)[0]
            if first.point(end) != second.point(start):
                raise CurveSpecError(
                    f"piece {k + 1} ends at {first.point(end)} but the next one starts at "
                    f"{second.point(start)}: pieces must join exactly"
                )
            (ax, ay), (bx, by) = first.tangent_at(end), second.tangent_at(start)
            if ax * by - ay * bx == 0 and ax * bx + ay * by < 0:
                raise RegularityError(
                    f"the curve turns back at the joint {first.point(end)} (the tangent "
                    "reverses): a cusp is not a regular curve"
                )

    @classmethod
    def parse(cls, spec: str) -> PiecewiseCurve:
        """Pieces in the curve syntax separated by ``|``, each with its range, or a
        polygon: ``polygon(x0 y0, x1 y1, ...)`` (exact vertices, see :meth:`polygon`).

        >>> PiecewiseCurve.parse("t, 0; t in [0, 1] | 1 + t, t**2; t in [0, 1]").is_closed
        False
        >>> PiecewiseCurve.parse("polygon(0 0, 1 0, 0 1)") == PiecewiseCurve.parse(
        ...     "t, 0; t in [0, 1] | 1 - t, t; t in [0, 1] | 0, 1 - t; t in [0, 1]")
        True
        """
        from minkowski_exact.spec import parse_polygon

        vertices = parse_polygon(spec)
        if vertices is not None:
            return cls.polygon(vertices)
        return cls(tuple(Curve.parse_one(piece) for piece in spec.split("|")))

    @classmethod
    def polygon(cls, points: Sequence[tuple[ExactNumber, ExactNumber]]) -> PiecewiseCurve:
        """The closed polygon through the points (exact rationals), one straight piece of
        degree 1 on t in [0, 1] per edge. A vertex repeated right after itself (the
        closing vertex of a GeoJSON ring, a doubled point of a CAD export) is one vertex:
        an edge of length 0 is no piece.

        >>> square = PiecewiseCurve.polygon([(0, 0), (1, 0), (1, 1), (0, 1)])
        >>> len(square.pieces), square.is_closed, square.pieces[1].point(fmpq(1, 2))
        (4, True, (1, 1/2))
        >>> len(PiecewiseCurve.polygon([(0, 0), (1, 0), (1, 0), (1, 1), (0, 0)]).pieces)
        3
        """
        given = [(to_fmpq(x), to_fmpq(y)) for x, y in points]
        ring = [p for k, p in enumerate(given) if k == 0 or p != given[k - 1]]
        while len(ring) > 1 and ring[-1] == ring[0]:
            ring.pop()
        if len(ring) < 3:
            raise CurveSpecError(f"a polygon needs three distinct vertices or more, got "
                                 f"{len(ring)} ({', '.join(map(str, given[:4]))})")
        return cls(tuple(Curve.bezier([p, q]) for p, q in zip(ring, ring[1:] + ring[:1],
                                                               strict=True)))

    @property
    def is_closed(self) -> bool:
        """Whether the last piece ends exactly where the first begins."""
        last, first = self.pieces[-1], self.pieces[0]
        return last.point(arc_ends(last)[1]) == first.point(arc_ends(first)[0])

    @property
    def joints(self) -> list[tuple[Curve, Curve]]:
        """Consecutive pieces (the end of the first is the start of the second), with the
        last and the first for a closed curve."""
        pairs = list(itertools.pairwise(self.pieces))
        if self.is_closed:  # one closed piece joins itself (e.g. a loop with a corner)
            pairs.append((self.pieces[-1], self.pieces[0]))
        return pairs

    @staticmethod
    def is_corner(first: Curve, second: Curve) -> bool:
        """Whether the tangent turns where ``first`` ends and ``second`` begins.

        >>> a, b = Curve.parse("t, 2*t; t in [0, 1]"), Curve.parse("1 + 2*t, 2 + t; t in [0, 1]")
        >>> PiecewiseCurve.is_corner(a, b)
        True
        """
        (ax, ay), (bx, by) = (first.tangent_at(arc_ends(first)[1]),
                              second.tangent_at(arc_ends(second)[0]))
        return ax * by - ay * bx != 0

    def reflected(self) -> PiecewiseCurve:
        """The point reflection z ↦ −z of every piece (see :meth:`Curve.reflected`).

        >>> PiecewiseCurve.polygon([(0, 0), (1, 0), (0, 1)]).reflected().pieces[0].point(1)
        (-1, 0)
        """
        return PiecewiseCurve(tuple(piece.reflected() for piece in self.pieces))

    @property
    def degree(self) -> int:
        """The largest degree of a piece."""
        return max(piece.degree for piece in self.pieces)

    def as_sympy(self) -> tuple[tuple[sympy.Expr, sympy.Expr], ...]:
        """Each piece's ``(x(t), y(t))``."""
        return tuple(piece.as_sympy() for piece in self.pieces)


@dataclass(frozen=True)
class Shape:
    """Several curves as one operand: the contours of a glyph (an outer one and its
    holes), a profile with holes, or any curves side by side. The convolution of two
    shapes is that of every pair of contours: its envelope is the union of their
    envelopes, and a covering degree is the sum over the pairs (the pairs (u, v) of every
    piece of one shape with every piece of the other).

    >>> o = Shape.parse("cos(t), sin(t) & cos(t)/2, sin(t)/2")
    >>> len(o.contours), len(o.pieces), o.degree
    (2, 2, 2)
    """

    contours: tuple[Curve | PiecewiseCurve, ...]

    def __post_init__(self) -> None:
        contours = tuple(self.contours)
        object.__setattr__(self, "contours", contours)
        if not contours:
            raise CurveSpecError("a shape needs at least one contour")
        if any(not isinstance(c, Curve | PiecewiseCurve) for c in contours):
            raise CurveSpecError("the contours of a shape are curves or piecewise curves")

    @classmethod
    def parse(cls, spec: str) -> Shape:
        """Contours separated by ``&``, each a curve or a piecewise curve spec.

        >>> Shape.parse("t, 0; t in [0, 1] | 1, t; t in [0, 1] & cos(t), sin(t)").degree
        2
        """
        return cls(tuple(_parse_contour(part) for part in spec.split("&")))

    @classmethod
    def from_outline(cls, outline: Sequence[Sequence[Sequence[tuple[ExactNumber, ExactNumber]]
                                                  | ConicPiece] | str]) -> Shape:
        """Contours given by the control points of their Bézier pieces, each a polynomial
        Bézier on [0, 1] or a rational quadratic one (a conic piece: an SVG arc), or by the
        spec of a closed curve (see :mod:`minkowski_exact.outlines`).

        >>> Shape.from_outline([[[(0, 0), (1, 0)], [(1, 0), (0, 1)], [(0, 1), (0, 0)]]]).degree
        1
        """
        from minkowski_exact.outlines import ConicPiece

        try:
            return cls(tuple(
                Curve.parse(contour) if isinstance(contour, str)
                else PiecewiseCurve(tuple(
                    Curve.rational_bezier(piece.points, piece.weights)
                    if isinstance(piece, ConicPiece) else Curve.bezier(piece)
                    for piece in contour))
                for contour in outline))
        except CurveSpecError as exc:  # no spec was written: the spec syntax hint does not fit
            exc.hint = ""
            raise

    @classmethod
    def from_glyph(cls, font_path: str, char: str) -> Shape:
        """The contours of a character's glyph in a TrueType or OpenType font, exactly,
        the em scaled to 1 (fontTools, the ``fonts`` extra)."""
        from minkowski_exact.outlines import glyph_outline

        return cls.from_outline(glyph_outline(font_path, char))

    @classmethod
    def from_svg(cls, source: str, element_id: str | None = None) -> Shape:
        """The contours of an SVG file (a path, or its text), or of one element of it by
        id, or of path data (``"M 0 0 L 1 0 ..."``), exactly, SVG's y-down axes mapped to
        the analysis' y-up plane, (x, y) -> (x, -y), so that the shape is the one a viewer
        shows (svgelements, the ``svg`` extra; see
        :func:`minkowski_exact.outlines.svg_outline`).

        >>> Shape.from_svg('<svg><circle cx="1" cy="2" r="0.5"/></svg>').contours[0].point(0)
        (3/2, -2)
        """
        from minkowski_exact.outlines import svg_outline

        return cls.from_outline(svg_outline(source, element_id))

    @property
    def pieces(self) -> tuple[Curve, ...]:
        """Every piece of every contour."""
        return tuple(piece for contour in self.contours for piece in curve_pieces(contour))

    def reflected(self) -> Shape:
        """The point reflection z ↦ −z of every contour (see :meth:`Curve.reflected`).

        >>> Shape.parse("2 + cos(t), sin(t) & t, 0; t in [0, 1]").reflected().contours[0].point(0)
        (-3, 0)
        """
        return Shape(tuple(contour.reflected() for contour in self.contours))

    @property
    def degree(self) -> int:
        """The largest degree of a piece."""
        return max(piece.degree for piece in self.pieces)

    def as_sympy(self) -> tuple:
        """Each contour's :meth:`Curve.as_sympy` (or :meth:`PiecewiseCurve.as_sympy`)."""
        return tuple(contour.as_sympy() for contour in self.contours)


#: What a convolution takes as an operand.
Operand: TypeAlias = "Curve | PiecewiseCurve | Shape"


def parse_curve(spec: str) -> Operand:
    """A curve spec, pieces separated by ``|`` or ``polygon(x0 y0, x1 y1, ...)`` (see
    :class:`PiecewiseCurve`), or contours separated by ``&`` (see :class:`Shape`).

    >>> type(parse_curve("t, t**2")).__name__, type(parse_curve("t, 0; t in [0, 1]")).__name__
    ('Curve', 'Curve')
    """
    if isinstance(spec, str) and "&" in spec:
        return Shape.parse(spec)
    return _parse_contour(spec)


def _parse_contour(spec: str) -> Curve | PiecewiseCurve:
    if isinstance(spec, str) and "|" in spec:
        return PiecewiseCurve.parse(spec)
    return Curve.parse(spec)


def contours(operand: Operand) -> tuple[Curve | PiecewiseCurve, ...]:
    """The contours of a shape, or the curve itself.

    >>> len(contours(Curve.circle()))
    1
    """
    return operand.contours if isinstance(operand, Shape) else (operand,)


def curve_pieces(curve: Operand) -> tuple[Curve, ...]:
    """The pieces of a piecewise curve or a shape, or the curve itself.

    >>> len(curve_pieces(Curve.circle()))
    1
    """
    return curve.pieces if isinstance(curve, PiecewiseCurve | Shape) else (curve,)


def arc_ends(curve: Curve) -> tuple[fmpq, fmpq]:
    """The ends ``(a, b)`` of the domain of a curve on an arc ``[a, b]`` (every piece of a
    :class:`PiecewiseCurve` is one).

    >>> arc_ends(Curve.parse("t, t**2; t in [0, 1/2]"))
    (0, 1/2)
    """
    assert curve.domain is not None and curve.domain.bounds is not None  # an arc
    return curve.domain.bounds


# --- building from SymPy expressions (Curve.from_sympy) ------------------------------


def _rational_parts(expr: sympy.Expr, t: sympy.Symbol) -> tuple[fmpq_poly, fmpq_poly]:
    """Numerator and denominator of a rational function of ``t`` with rational coefficients."""
    import sympy

    num, den = sympy.fraction(sympy.cancel(sympy.together(expr)))
    if not (num.is_polynomial(t) and den.is_polynomial(t)):
        powers = [p for p in expr.atoms(sympy.Pow) if not p.exp.is_Integer]
        what = f"the power {powers[0]}" if powers else str(expr)
        raise CurveSpecError(f"{what} is not a rational function of {t}")
    return _sympy_to_poly(num, t), _sympy_to_poly(den, t)


def _rational_polys(
    x_expr: sympy.Expr, y_expr: sympy.Expr, t: sympy.Symbol
) -> tuple[fmpq_poly, fmpq_poly, fmpq_poly]:
    """``(X, Y, W)`` over the least common denominator ``W``."""
    (xn, xd), (yn, yd) = (_rational_parts(e, t) for e in (x_expr, y_expr))
    W = xd * divmod(yd, xd.gcd(yd))[0]
    return xn * divmod(W, xd)[0], yn * divmod(W, yd)[0], W


def _multiple_of(arg: sympy.Expr, t: sympy.Symbol) -> int:
    import sympy

    k = sympy.expand(arg) / t
    if not (k.is_Integer and k != 0):
        raise CurveSpecError(
            f"trigonometric argument {arg} is not an integer multiple of {t} "
            "(only sin/cos of k*t with integer k are supported)"
        )
    return int(k)


def _build_trig(
    x_expr: sympy.Expr,
    y_expr: sympy.Expr,
    t: sympy.Symbol,
    bounds: tuple[sympy.Expr, sympy.Expr] | None,
) -> Curve:
    """Exact rational form of a trigonometric curve by ``s = tan((t - m)/2)``."""
    import sympy

    s = sympy.Symbol("s")
    pi = sympy.pi
    closed = bounds is None or sympy.simplify(bounds[1] - bounds[0] - 2 * pi) == 0
    if closed:
        a0 = sympy.Integer(0) if bounds is None else bounds[0]
        offsets = [a0 + pi] if bounds is not None else [a0]
        s_bounds = None
    else:
        assert bounds is not None
        a, b = bounds
        if not (b - a).is_positive or (b - a - 2 * pi).is_positive:
            raise CurveSpecError(f"the range [{a}, {b}] must have a < b <= a + 2*pi")
        offsets = [sympy.Integer(0), pi / 2, pi, -pi / 2]
    hint = (
        "a trigonometric range [a, b] needs the half-angle tangents tan((a - m)/2), "
        "tan((b - m)/2) rational for m in {0, pi/2, pi, -pi/2}, e.g. [0, pi/2] or [0, pi]"
    )
    for m in offsets:
        if not (sympy.cos(m).is_Rational and sympy.sin(m).is_Rational):
            continue
        if closed:
            break
        assert bounds is not None  # not closed: a range was given
        lo, hi = bounds[0] - m, bounds[1] - m
        if (lo + pi).is_positive and (pi - hi).is_positive:
            tlo, thi = sympy.tan(lo / 2), sympy.tan(hi / 2)
            if tlo.is_Rational and thi.is_Rational:
                s_bounds = (tlo, thi)
                break
    else:
        if closed:
            hint = f"a full-period range [a, a + 2*pi] needs cos(a), sin(a) rational, got a = {a0}"
        raise CurveSpecError(hint)
    C, S = sympy.Dummy("C"), sympy.Dummy("S")
    replace: dict[sympy.Expr, sympy.Expr] = {}
    for e in (x_expr, y_expr):
        for atom in e.atoms(sympy.sin, sympy.cos):
            k = _multiple_of(atom.args[0], t)
            ck, sk = sympy.cos(k * m), sympy.sin(k * m)
            cos_ku = sympy.chebyshevt(abs(k), C)
            sin_ku = sympy.sign(k) * S * sympy.chebyshevu(abs(k) - 1, C)
            # t = m + u: expand cos(k m + k u), sin(k m + k u); cos/sin(k m) are rational.
            if isinstance(atom, sympy.cos):
                replace[atom] = ck * cos_ku - sk * sin_ku
            else:
                replace[atom] = sk * cos_ku + ck * sin_ku
    half = {C: (1 - s**2) / (1 + s**2), S: 2 * s / (1 + s**2)}
    exprs = []
    for e in (x_expr, y_expr):
        e = e.xreplace(replace)
        if e.has(t):
            raise CurveSpecError(
                f"({x_expr}, {y_expr}) mixes {t} itself with sin/cos of {t}: a trigonometric "
                f"curve must be a function of sin(k*{t}), cos(k*{t}) only"
            )
        exprs.append(e.xreplace(half))
    domain = Domain.closed() if s_bounds is None else Domain.arc(*map(to_fmpq, s_bounds))
    return Curve(*_rational_polys(exprs[0], exprs[1], s), "s", domain, trig=True,
                 theta_offset=m)
