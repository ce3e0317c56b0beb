"""Exact polynomials in FLINT types: conversion from/to SymPy, normal forms, factors,
resultants, exact substitution and arb (ball) evaluation.

Everything here is exact (``fmpz``/``fmpq``) except the ``eval_*_arb`` functions, which
return balls guaranteed to contain the exact value. The python-flint 0.9.0 pitfalls are
wrapped here, each in one place:

* ``fmpz_mpoly.factor`` may raise ``OverflowError`` on big inputs: :func:`irreducible_factors`
  and :func:`squarefree_part` fall back to ``fmpq_mpoly``.
* ``fmpz_mpoly.__call__`` accepts integers only: :func:`eval_mpoly_arb` sums terms in arb.
* ``fmpq_poly.__call__`` rejects arb: :func:`eval_poly_arb` evaluates the integer numerator.

>>> ring = mpoly_ring(("x", "y"))
>>> x, y = ring.gens()
>>> resultant(x**2 + y**2 - 1, y - x**2, "y")
x^4 + x^2 - 1
"""

from __future__ import annotations

import math
from collections import OrderedDict
from collections.abc import Callable, Mapping, Sequence
from functools import cache
from typing import TYPE_CHECKING, overload

import flint
from flint import arb, fmpq, fmpq_mpoly, fmpq_mpoly_ctx, fmpq_poly, fmpz, fmpz_mpoly, fmpz_poly

from .precision import precision_ladder

if TYPE_CHECKING:  # SymPy is imported lazily: only the conversions below need it (~0.4 s).
    import sympy

__all__ = [
    "HomogeneousComposition",
    "MpolyEvaluator",
    "PolynomialIndex",
    "arb_prec",
    "arb_to_fmpq_interval",
    "certified_sign",
    "clear_caches",
    "derivative",
    "eval_mpoly_arb",
    "eval_mpoly_rational",
    "eval_poly_arb",
    "evaluator",
    "fmpq_poly_to_sympy",
    "irreducible_factors",
    "mpoly_ring",
    "mpoly_to_sympy",
    "outward_floats",
    "primitive_part",
    "register_composition",
    "resultant",
    "squarefree_part",
    "substitute",
    "sympy_to_fmpq_poly",
    "sympy_to_mpoly",
    "to_fmpz_poly",
]


def arb_prec(bits: int) -> _WorkingPrecision:
    """Temporarily set the global arb working precision (python-flint keeps it global).

    >>> with arb_prec(200):
    ...     flint.ctx.prec
    200
    """
    return _WorkingPrecision(int(bits))


class _WorkingPrecision:
    """The context manager of :func:`arb_prec`: a class, not ``contextlib``'s generator
    form, whose entry and exit cost several times more (the solvers enter one about a
    hundred thousand times in a sum of 48 pieces)."""

    __slots__ = ("_bits", "_old")

    def __init__(self, bits: int) -> None:
        self._bits = bits
        self._old = 0

    def __enter__(self) -> None:
        self._old = flint.ctx.prec
        flint.ctx.prec = self._bits

    def __exit__(self, *exc_info: object) -> None:
        flint.ctx.prec = self._old


def certified_sign(value_at: Callable[[int], arb], cap: int, error: Exception,
                   start: int = 64) -> int:
    """The sign (+1/-1) of a nonzero quantity from its balls ``value_at(bits)``, evaluated
    at working precision bits + 64 with bits = start, 2·start, ... up to ``cap``; raises
    ``error`` when no ball up to the cap excludes zero.

    >>> certified_sign(lambda bits: arb(2).sqrt() - arb(1), 256, ValueError("zero?"))
    1
    """
    for bits in precision_ladder(cap, start):
        with arb_prec(bits + 64):
            value = value_at(bits)
        if value > 0:
            return 1
        if value < 0:
            return -1
    raise error


def _dyadic_to_fmpq(x: arb) -> fmpq:
    """The exact value of an exact (radius 0) arb, i.e. a dyadic number, as fmpq."""
    m, e = x.man_exp()
    return fmpq(fmpz(m) << int(e)) if e >= 0 else fmpq(fmpz(m), fmpz(1) << int(-e))


def outward_floats(lo: fmpq, hi: fmpq) -> tuple[float, float]:
    """Floats a ≤ lo and b ≥ hi (round to nearest, then one step outward; ±inf past the
    float range): an enclosure for cheap "cannot meet" tests on many intervals, whose
    positive answers are then tested exactly.

    >>> from fractions import Fraction
    >>> a, b = outward_floats(fmpq(1, 3), fmpq(1, 3))
    >>> Fraction(a) < Fraction(1, 3) < Fraction(b)
    True
    """
    return math.nextafter(_float(lo), -math.inf), math.nextafter(_float(hi), math.inf)


def _float(q: fmpq) -> float:
    try:
        return float(q)
    except OverflowError:
        return math.inf if q > 0 else -math.inf


def arb_to_fmpq_interval(x: arb) -> tuple[fmpq, fmpq]:
    """Exact rational endpoints ``(mid - rad, mid + rad)`` of a finite arb ball.

    >>> arb_to_fmpq_interval(arb(1))
    (1, 1)
    """
    if not x.is_finite():
        raise ValueError(f"arb ball {x} is not finite")
    mid = _dyadic_to_fmpq(x.mid())
    rad = _dyadic_to_fmpq(x.rad())
    return mid - rad, mid + rad


@cache
def mpoly_ring(names: tuple[str, ...]) -> flint.fmpz_mpoly_ctx:
    """The (cached) integer polynomial ring in ``names`` with lex ordering.

    >>> mpoly_ring(("u", "v")).names()
    ('u', 'v')
    """
    return flint.fmpz_mpoly_ctx.get(tuple(names), "lex")


@cache
def _fmpq_ring(names: tuple[str, ...]) -> flint.fmpq_mpoly_ctx:
    return fmpq_mpoly_ctx.get(tuple(names), "lex")


def _to_fmpq(c: sympy.Expr) -> fmpq:
    import sympy

    c = sympy.nsimplify(c) if isinstance(c, sympy.Float) else c
    if not isinstance(c, sympy.Rational):
        raise ValueError(f"coefficient {c} is not rational")
    return fmpq(int(c.p), int(c.q))


def _clear_denominators(coeffs: dict[tuple[int, ...], fmpq]) -> dict[tuple[int, ...], fmpz]:
    den = fmpz(1)
    for c in coeffs.values():
        den = den.lcm(c.q)
    return {k: (c * den).p for k, c in coeffs.items() if c != 0}


def sympy_to_mpoly(expr: sympy.Expr, gens: Sequence[sympy.Symbol],
                   ring: flint.fmpz_mpoly_ctx) -> fmpz_mpoly:
    """Primitive integer polynomial (leading coefficient > 0) proportional to ``expr``.

    A rational function is replaced by its numerator; rational coefficients are cleared.

    >>> import sympy
    >>> u, v = sympy.symbols("u v")
    >>> sympy_to_mpoly(u**2 / 2 - v / 3, [u, v], mpoly_ring(("u", "v")))
    3*u^2 - 2*v
    """
    import sympy

    numer, _ = sympy.fraction(sympy.together(sympy.sympify(expr)))
    names = ring.names()
    try:
        index = [names.index(str(g)) for g in gens]
    except ValueError as err:
        raise ValueError(f"generators {gens} are not all variables of {names}") from err
    try:
        poly = sympy.Poly(sympy.expand(numer), *gens, domain="QQ")
    except (sympy.PolynomialError, sympy.CoercionFailed) as err:
        msg = f"{expr} is not a polynomial with rational coefficients in {gens}"
        raise ValueError(msg) from err
    coeffs: dict[tuple[int, ...], fmpq] = {}
    for monom, c in poly.terms():
        key = [0] * len(names)
        for i, e in zip(index, monom, strict=True):
            key[i] = int(e)
        coeffs[tuple(key)] = _to_fmpq(c)
    return primitive_part(ring.from_dict(_clear_denominators(coeffs)))


def mpoly_to_sympy(p: fmpz_mpoly | fmpq_mpoly, gens: Sequence[sympy.Symbol]) -> sympy.Expr:
    """The SymPy expression of ``p``; ``gens`` are the ring's variables in ring order.

    >>> import sympy
    >>> u, v = sympy.symbols("u v")
    >>> mpoly_to_sympy(mpoly_ring(("u", "v")).gens()[0] * 2, [u, v])
    2*u
    """
    import sympy

    out = sympy.Integer(0)
    for monom, c in p.to_dict().items():
        c = fmpq(c)
        term = sympy.Rational(int(c.p), int(c.q))
        for g, e in zip(gens, monom, strict=True):
            term *= g**e
        out += term
    return out


def sympy_to_fmpq_poly(expr: sympy.Expr, t: sympy.Symbol) -> fmpq_poly:
    """Univariate rational polynomial of ``expr`` in ``t`` (exact, not normalised).

    >>> import sympy
    >>> t = sympy.Symbol("t")
    >>> sympy_to_fmpq_poly(t**2 / 2 - 1, t)
    1/2*x^2 + (-1)
    """
    import sympy

    try:
        poly = sympy.Poly(sympy.expand(sympy.sympify(expr)), t, domain="QQ")
    except (sympy.PolynomialError, sympy.CoercionFailed) as err:
        raise ValueError(f"{expr} is not a polynomial with rational coefficients in {t}") from err
    return fmpq_poly([_to_fmpq(c) for c in reversed(poly.all_coeffs())])


def fmpq_poly_to_sympy(p: fmpq_poly | fmpz_poly, t: sympy.Symbol) -> sympy.Expr:
    """SymPy expression of a univariate FLINT polynomial in ``t``.

    >>> import sympy
    >>> fmpq_poly_to_sympy(fmpq_poly([1, 0, 3]), sympy.Symbol("t"))
    3*t**2 + 1
    """
    import sympy

    out = sympy.Integer(0)
    coeffs: Sequence[fmpq | fmpz] = p.coeffs()
    for i, c in enumerate(coeffs):
        c = fmpq(c)
        out += sympy.Rational(int(c.p), int(c.q)) * t**i
    return out


@overload
def primitive_part(p: fmpz_poly) -> fmpz_poly: ...
@overload
def primitive_part(p: fmpz_mpoly) -> fmpz_mpoly: ...
def primitive_part(p: fmpz_poly | fmpz_mpoly) -> fmpz_poly | fmpz_mpoly:
    """``p`` divided by its content, with positive leading coefficient (0 stays 0).

    >>> primitive_part(fmpz_poly([4, -6]))
    3*x + (-2)
    """
    if p.is_zero():
        return p
    q: fmpz_poly | fmpz_mpoly
    if isinstance(p, fmpz_mpoly):
        _, q = p.primitive()
    else:
        content = p.content()
        q = p if content == 1 else p / content  # (most are primitive already: no copy)
    return -q if q.leading_coefficient() < 0 else q


def to_fmpz_poly(p: fmpz_mpoly | fmpq_poly | fmpz_poly) -> fmpz_poly:
    """Primitive univariate integer polynomial of ``p`` (an mpoly may use one variable only).

    >>> x, y = mpoly_ring(("x", "y")).gens()
    >>> to_fmpz_poly(2 * y**2 - 4)
    x^2 + (-2)
    """
    if isinstance(p, fmpz_poly):
        return primitive_part(p)
    if isinstance(p, fmpq_poly):
        return primitive_part(p.numer())
    if isinstance(p, fmpz_mpoly):
        degrees = p.degrees()
        used = [i for i, d in enumerate(degrees) if d > 0]
        if len(used) > 1:
            raise ValueError(f"{p} is not univariate")
        k = used[0] if used else 0
        coeffs: list[int | fmpz] = [0] * (degrees[k] + 1) if degrees else [0]
        for monom, c in p.terms():  # terms() is several times faster than to_dict()
            coeffs[monom[k] if monom else 0] = c
        return primitive_part(fmpz_poly(coeffs))
    raise TypeError(f"cannot convert {type(p).__name__} to fmpz_poly")


def _to_fmpq_mpoly(p: fmpz_mpoly) -> fmpq_mpoly:
    return _fmpq_ring(p.context().names()).from_dict(dict(p.terms()))


def _from_fmpq_mpoly(p: fmpq_mpoly, ring: flint.fmpz_mpoly_ctx) -> fmpz_mpoly:
    return primitive_part(
        ring.from_dict(_clear_denominators({k: fmpq(c) for k, c in p.terms()}))
    )


def _mpoly_factorization(p: fmpz_mpoly, squarefree: bool) -> list[tuple[fmpz_mpoly, int]]:
    """Wraps the python-flint 0.9.0 pitfall: fmpz_mpoly.factor may raise OverflowError
    where fmpq_mpoly.factor works, so fall back to it and convert the factors back."""
    try:
        _, facs = p.factor_squarefree() if squarefree else p.factor()
        return [(primitive_part(f), int(e)) for f, e in facs if not f.is_constant()]
    except OverflowError:
        q = _to_fmpq_mpoly(p)
        _, q_facs = q.factor_squarefree() if squarefree else q.factor()
        ring = p.context()
        return [(_from_fmpq_mpoly(f, ring), int(e)) for f, e in q_facs if not f.is_constant()]


class PolynomialIndex:
    """The positions of distinct polynomials in a list, by their terms (FLINT's
    polynomials are not hashable; a pass of exact comparisons over thousands of factors
    of one shape, e.g. lines, was quadratic).

    >>> x, y = mpoly_ring(("x", "y")).gens()
    >>> index = PolynomialIndex()
    >>> index.add(x + y), index.add(x - y), index.index(y + x), index.index(x)
    (0, 1, 0, None)
    """

    def __init__(self) -> None:
        self._positions: dict[tuple, int] = {}

    def index(self, p: fmpz_mpoly) -> int | None:
        """The position of a polynomial equal to p, or None."""
        return self._positions.get(_terms_key(p))

    def add(self, p: fmpz_mpoly) -> int:
        """Record p (not yet recorded) at the next position; returns that position."""
        self._positions[_terms_key(p)] = len(self._positions)
        return len(self._positions) - 1


def _terms_key(p: fmpz_mpoly) -> tuple:
    """The variables and the (exponents, coefficient) terms: equal iff the polynomials are."""
    return tuple(p.context().names()), tuple(p.terms())


@overload
def irreducible_factors(p: fmpz_poly) -> list[tuple[fmpz_poly, int]]: ...
@overload
def irreducible_factors(p: fmpz_mpoly) -> list[tuple[fmpz_mpoly, int]]: ...
def irreducible_factors(
    p: fmpz_poly | fmpz_mpoly,
) -> list[tuple[fmpz_poly, int]] | list[tuple[fmpz_mpoly, int]]:
    """Non-constant irreducible factors (primitive, leading coefficient > 0) with multiplicity.

    >>> irreducible_factors(fmpz_poly([-2, 0, 1]) * fmpz_poly([3, 1]) ** 2)
    [(x + 3, 2), (x^2 + (-2), 1)]
    """
    if isinstance(p, fmpz_mpoly):
        return _mpoly_factorization(p, squarefree=False)
    _, facs = p.factor()
    return sorted(
        ((primitive_part(f), int(e)) for f, e in facs if f.degree() > 0),
        key=lambda fe: (fe[0].degree(), [int(c) for c in fe[0].coeffs()]),
    )


@overload
def squarefree_part(p: fmpz_poly) -> fmpz_poly: ...
@overload
def squarefree_part(p: fmpz_mpoly) -> fmpz_mpoly: ...
def squarefree_part(p: fmpz_poly | fmpz_mpoly) -> fmpz_poly | fmpz_mpoly:
    """Primitive squarefree part (product of the distinct non-constant factors).

    >>> squarefree_part(fmpz_poly([-1, 1]) ** 3 * 6)
    x + (-1)
    """
    if isinstance(p, fmpz_mpoly):
        out = p.context().constant(1)
        for f, _ in _mpoly_factorization(p, squarefree=True):
            out *= f
        return primitive_part(out)
    if p.degree() <= 0:
        return fmpz_poly([1]) if not p.is_zero() else p
    _, facs = p.factor_squarefree()
    product = fmpz_poly([1])
    for factor, _ in facs:
        product *= factor
    return primitive_part(product)


def resultant(f: fmpz_mpoly, g: fmpz_mpoly, var: str) -> fmpz_mpoly:
    """The exact resultant of ``f`` and ``g`` with respect to ``var`` (same ring, not
    normalised).

    >>> x, y = mpoly_ring(("x", "y")).gens()
    >>> resultant(x * y - 1, y - x, "y")
    -x^2 + 1
    """
    return f.resultant(g, var)


def in_variable(p: fmpz_poly, gen: fmpz_mpoly) -> fmpz_mpoly:
    """The univariate ``p`` as a polynomial in the ring variable ``gen`` (e.g. a minimal
    polynomial, to eliminate its number by a resultant).

    >>> x, y = mpoly_ring(("x", "y")).gens()
    >>> in_variable(fmpz_poly([-2, 0, 1]), y)
    y^2 - 2
    """
    return sum((int(c) * gen**k for k, c in enumerate(p.coeffs()) if c != 0),
               gen.context().from_dict({}))


def substitute(p: fmpz_mpoly, var: str, value: fmpq | int) -> fmpz_mpoly:
    """Exact ``p`` with ``var = value``, denominators cleared, primitive (same ring).

    >>> x, y = mpoly_ring(("x", "y")).gens()
    >>> substitute(x**2 + y, "x", fmpq(1, 2))
    4*y + 1
    """
    value = fmpq(value)
    ctx = p.context()
    k = ctx.variable_to_index(var)
    d = p.degrees()[k]
    a, b = value.p, value.q
    pa, pb = [fmpz(1)], [fmpz(1)]
    for _ in range(d):
        pa.append(pa[-1] * a)
        pb.append(pb[-1] * b)
    out: dict[tuple[int, ...], fmpz] = {}
    for monom, c in p.terms():  # terms() is several times faster than to_dict()
        e = monom[k]
        key = (*monom[:k], 0, *monom[k + 1 :])
        term = c * pa[e] * pb[d - e]
        prev = out.get(key)
        out[key] = term if prev is None else prev + term
    return primitive_part(ctx.from_dict({m: c for m, c in out.items() if c != 0}))


class MpolyEvaluator:
    """``p`` prepared for repeated evaluation on arb balls (the hot path of the solvers).

    Terms are grouped by the exponents of all occurring variables but the last; each group
    is an fmpz_poly in the last variable, evaluated by FLINT in C, and the groups are
    combined by Horner's rule in the other variables. The result encloses p at the balls.

    >>> x, y = mpoly_ring(("x", "y")).gens()
    >>> MpolyEvaluator(x**2 * y + 3 * y + 1)({"x": arb(2), "y": arb(3)})
    22.0000000000000
    """

    __slots__ = ("_constant", "_dense", "_groups", "_last", "_names", "_outer")

    def __init__(self, p: fmpz_mpoly):
        names = p.context().names()
        occurring = [i for i, d in enumerate(p.degrees()) if d > 0]
        self._names = [names[i] for i in occurring]
        self._constant = None
        self._dense = None
        if not occurring:
            self._constant = arb(p.leading_coefficient()) if not p.is_zero() else arb(0)
            self._groups = {}
            return
        *outer, last = occurring
        self._outer = tuple(names[i] for i in outer)
        self._last = names[last]
        coeffs: dict[tuple[int, ...], dict[int, fmpz]] = {}
        for monom, c in p.terms():
            coeffs.setdefault(tuple(monom[i] for i in outer), {})[monom[last]] = c
        self._groups = {
            key: fmpz_poly([terms.get(k, 0) for k in range(max(terms) + 1)])
            for key, terms in coeffs.items()
        }
        if len(outer) == 1:
            # Horner in the single outer variable over the dense exponent range,
            # highest exponent first.
            top = max(k[0] for k in self._groups)
            self._dense = [self._groups.get((k,)) for k in range(top, -1, -1)]

    def __call__(self, values: Mapping[str, arb]) -> arb:
        if self._constant is not None:
            return self._constant
        try:
            t = values[self._last]
            xs = [values[n] for n in self._outer]
        except KeyError as exc:
            raise KeyError(f"no value for variable {exc}") from None
        if not xs:
            return self._groups[()](t)
        if self._dense is not None:
            x = xs[0]
            acc = None
            for g in self._dense:
                if acc is not None:
                    acc *= x
                if g is not None:
                    acc = g(t) if acc is None else acc + g(t)
            assert acc is not None  # the group of the highest exponent, top, is not None
            return acc
        total = arb(0)
        for key, g in self._groups.items():
            term = g(t)
            for x, e in zip(xs, key, strict=True):
                if e:
                    term *= _ball_power(x, e)
            total += term
        return total


def _ball_power(x: arb, e: int) -> arb:
    """x^e: python-flint's ``arb ** int`` is a real power, NaN for a ball that contains 0
    (a parameter 0 of a chart at infinity, a symmetric box); that case is squared out.

    >>> _ball_power(arb(0, 1e-3), 3).contains(0), _ball_power(arb(2), 10)
    (True, 1024.00000000000)
    """
    if not x.contains(0):
        return x**e
    out, base = arb(1), x
    while e:
        if e & 1:
            out *= base
        e >>= 1
        if e:
            base *= base
    return out


class HomogeneousComposition:
    """Evaluator of ``sum_k c_k A^k B^(d-k)`` in that form (Horner in A with the powers of
    B), not expanded: the numerator of m(A/B) for a univariate m of degree d. Expanded,
    that polynomial has (deg A)·d times more terms; here an evaluation costs O(d) ball
    operations and two small evaluations, and encloses the same polynomial.

    >>> x, y = mpoly_ring(("x", "y")).gens()
    >>> h = HomogeneousComposition([1, 0, -2], x + y, y)   # y^2 - 2 (x + y)^2
    >>> h({"x": arb(1), "y": arb(2)})
    -14.0000000000000
    """

    __slots__ = ("_a", "_b", "_coeffs")

    def __init__(self, coeffs: Sequence[int], a: fmpz_mpoly, b: fmpz_mpoly):
        self._coeffs = [fmpz(c) for c in coeffs]
        self._a, self._b = evaluator(a), evaluator(b)

    def __call__(self, values: Mapping[str, arb]) -> arb:
        return _homogeneous_horner(self._coeffs, self._a(values), self._b(values))

    def partial(self, a_var: fmpz_mpoly, b_var: fmpz_mpoly) -> _PartialOfComposition:
        """The evaluator of the derivative, given the derivatives of A and B in the same
        variable: H_A(A, B) A' + H_B(A, B) B' (chain rule on the homogeneous form)."""
        return _PartialOfComposition(self, a_var, b_var)


class _PartialOfComposition:
    __slots__ = ("_da", "_db", "_ha", "_hb", "_parent")

    def __init__(self, parent: HomogeneousComposition, a_var: fmpz_mpoly, b_var: fmpz_mpoly):
        c, d = parent._coeffs, len(parent._coeffs) - 1
        self._parent = parent
        self._ha = [k * c[k] for k in range(1, d + 1)]  # d/dA: degree d-1, A^(k-1) B^(d-k)
        self._hb = [(d - k) * c[k] for k in range(d)]   # d/dB: A^k B^(d-1-k)
        self._da, self._db = evaluator(a_var), evaluator(b_var)

    def __call__(self, values: Mapping[str, arb]) -> arb:
        a, b = self._parent._a(values), self._parent._b(values)
        return (_homogeneous_horner(self._ha, a, b) * self._da(values)
                + _homogeneous_horner(self._hb, a, b) * self._db(values))


def _homogeneous_horner(coeffs: Sequence[fmpz], a: arb, b: arb) -> arb:
    """sum_k coeffs[k] a^k b^(n-k), n = len(coeffs) - 1, by Horner in a."""
    n = len(coeffs) - 1
    if n < 0:
        return arb(0)
    acc = arb(coeffs[n])
    b_power = arb(1)
    for k in range(n - 1, -1, -1):
        b_power *= b
        acc = acc * a + coeffs[k] * b_power
    return acc


def homogeneous_composition(coeffs: Sequence[int], a: fmpz_mpoly, b: fmpz_mpoly) -> fmpz_mpoly:
    """The polynomial sum_k coeffs[k] a^k b^(d-k), d = len(coeffs) - 1 (the numerator of
    m(a/b)), expanded. Split in halves, H[lo..hi] = H[lo..mid]·b^(hi-mid) +
    a^(mid+1-lo)·H[mid+1..hi], so that FLINT multiplies polynomials of similar sizes:
    nine times faster than adding up the d + 1 terms at degree 156.

    >>> x, y = mpoly_ring(("x", "y")).gens()
    >>> homogeneous_composition([1, 0, -2], x + y, y) == y**2 - 2 * (x + y) ** 2
    True
    """
    zero = a.context().from_dict({})
    powers: dict[tuple[int, int], fmpz_mpoly] = {}

    def power(which: int, k: int) -> fmpz_mpoly:
        if (which, k) not in powers:
            powers[(which, k)] = (a, b)[which] ** k
        return powers[(which, k)]

    def part(lo: int, hi: int) -> fmpz_mpoly:
        if lo == hi:
            return zero + int(coeffs[lo])
        mid = (lo + hi) // 2
        return part(lo, mid) * power(1, hi - mid) + power(0, mid + 1 - lo) * part(mid + 1, hi)

    return part(0, len(coeffs) - 1) if coeffs else zero


def register_composition(p: fmpz_mpoly, coeffs: Sequence[int], a: fmpz_mpoly,
                         b: fmpz_mpoly, variables: Sequence[str]) -> None:
    """Declare that ``p`` equals sum_k coeffs[k] a^k b^(d-k) (as polynomials): from now on
    :func:`evaluator` of ``p`` and of its cached :func:`derivative` in ``variables`` use
    that form. Only the speed changes: both forms enclose the same polynomial (an evicted
    cache entry falls back to the expanded form).

    >>> x, y = mpoly_ring(("x", "y")).gens()
    >>> p = (x + y) ** 2 - 2 * y**2                # coefficients [-2, 0, 1] in A = x + y, B = y
    >>> register_composition(p, [-2, 0, 1], x + y, y, ("x", "y"))
    >>> at = {"x": arb(1), "y": arb(2)}
    >>> evaluator(p)(at), evaluator(derivative(p, "x"))(at)
    (1.00000000000000, 6.00000000000000)
    """
    composed = HomogeneousComposition(coeffs, a, b)
    _derived(p)["evaluator"] = composed
    for var in variables:
        _derived(derivative(p, var))["evaluator"] = composed.partial(
            derivative(a, var), derivative(b, var))


def eval_mpoly_arb(p: fmpz_mpoly, values: dict[str, arb] | Sequence[arb]) -> arb:
    """Ball enclosing ``p`` at arb values (a dict by variable name or a sequence in ring
    order); every variable occurring in ``p`` needs a value. For repeated evaluation of
    one polynomial, build a :class:`MpolyEvaluator` once.

    >>> x, y = mpoly_ring(("x", "y")).gens()
    >>> eval_mpoly_arb(x * y + 1, {"x": arb(2), "y": arb(3)})
    7.00000000000000
    """
    if not isinstance(values, dict):
        seq = list(values)
        names = p.context().names()
        if len(seq) != len(names):
            raise ValueError(f"expected {len(names)} values, got {len(seq)}")
        values = dict(zip(names, seq, strict=True))
    return evaluator(p)(values)


def eval_mpoly_rational(p: fmpz_mpoly, values: Mapping[str, fmpq]) -> fmpq:
    """The exact value of ``p`` at rational values of its variables (by name; every
    variable occurring in ``p`` needs one). Written term by term: python-flint's
    ``fmpz_mpoly`` is called with integers only.

    >>> x, y = mpoly_ring(("x", "y")).gens()
    >>> eval_mpoly_rational(x * y + 1, {"x": fmpq(1, 2), "y": fmpq(3)})
    5/2
    """
    names = p.context().names()
    total = fmpq(0)
    for monomial, c in p.terms():
        term = fmpq(c)
        for name, e in zip(names, monomial, strict=True):
            if e:
                term *= values[name] ** e
        total += term
    return total


#: Data derived from recently used polynomials (evaluators, derivatives), by id:
#: (the polynomial, a copy, the data).
_EVALUATORS: OrderedDict[int, tuple[fmpz_mpoly, fmpz_mpoly, dict]] = OrderedDict()
# A shape of a hundred pieces uses a few thousand polynomials again and again (maps,
# Jacobians, their derivatives): 512 entries missed half the evaluators of a 96-gon ⊕
# disk (11,820 made against 6,048 with 4,096 entries; 5% of its time).
_EVALUATORS_SIZE = 4096


def _derived(p: fmpz_mpoly) -> dict:
    """The cache entry (a dict of data derived from ``p``) of the polynomial ``p``.

    The cache is keyed by identity; it keeps ``p`` alive (so its id is not reused) and a
    copy that must equal ``p`` exactly on a hit, so a polynomial changed in place
    (``iadd``) starts a new entry.
    """
    key = id(p)
    hit = _EVALUATORS.get(key)
    if hit is not None and hit[0] is p and hit[1] == p:
        _EVALUATORS.move_to_end(key)
        return hit[2]
    entry: dict = {}
    _EVALUATORS[key] = (p, p * 1, entry)
    _EVALUATORS.move_to_end(key)
    if len(_EVALUATORS) > _EVALUATORS_SIZE:
        _EVALUATORS.popitem(last=False)
    return entry


def evaluator(p: fmpz_mpoly) -> Callable[[Mapping[str, arb]], arb]:
    """The :class:`MpolyEvaluator` of ``p``, cached (by identity, see :func:`_derived`), or
    the :class:`HomogeneousComposition` form :func:`register_composition` gave it.

    >>> x, y = mpoly_ring(("x", "y")).gens()
    >>> p = x * y + 1
    >>> evaluator(p) is evaluator(p)
    True
    """
    entry = _derived(p)
    ev = entry.get("evaluator")
    if ev is None:
        ev = entry["evaluator"] = MpolyEvaluator(p)
    return ev


def derivative(p: fmpz_mpoly, var: str) -> fmpz_mpoly:
    """The partial derivative of ``p`` in ``var``, cached (the same object on every call,
    so its evaluator is cached too).

    >>> x, y = mpoly_ring(("x", "y")).gens()
    >>> derivative(x**2 * y, "x")
    2*x*y
    """
    entry = _derived(p)
    d = entry.get(("d", var))
    if d is None:
        d = entry[("d", var)] = p.derivative(var)
    return d


def clear_caches() -> None:
    """Forget the cached evaluators.

    >>> clear_caches()
    """
    _EVALUATORS.clear()


def eval_poly_arb(p: fmpz_poly | fmpq_poly, x: arb) -> arb:
    """Ball enclosing the univariate ``p`` at the ball ``x`` (Horner in arb).

    >>> eval_poly_arb(fmpq_poly([1, 1], 2), arb(3))
    2.00000000000000
    """
    if isinstance(p, fmpq_poly):
        # fmpq_poly.__call__ rejects arb: evaluate the integer numerator instead.
        return p.numer()(x) / arb(p.denom())
    return p(x)
