"""Real algebraic numbers with exact comparison, refinement and sign evaluation.

A :class:`RealAlgebraic` is a squarefree primitive integer polynomial together with a
closed rational interval containing exactly one of its real roots. Every decision is exact:
signs of integer polynomials at rational points are computed in ``fmpq`` (or read off an
arb ball that excludes zero); equality goes through ``gcd``; arb balls are only used when
they exclude zero. Real roots are isolated one irreducible factor at a time by Descartes'
rule of signs in exact integers (Collins-Akritas bisection; FLINT does the Taylor shifts).
python-flint has no real-root isolator, and ``fmpz_poly.complex_roots`` isolates every
complex root: 2-10x slower on eliminants with few real roots. Factors with the symmetry
x -> eps/x go through ``x + eps/x`` (half the degree). Isolations are
cached by polynomial (:func:`clear_caches`), each call getting fresh numbers.

>>> r = real_roots(fmpz_poly([-2, 0, 1]))
>>> [float(x) for x in r]
[-1.4142135623730951, 1.4142135623730951]
>>> r[1] == RealAlgebraic(fmpz_poly([4, 0, -4, 0, 1]), 1, 2)
True
"""

from __future__ import annotations

import itertools
import math
from collections import OrderedDict
from collections.abc import Callable, Iterable, Sequence
from fractions import Fraction
from functools import cmp_to_key
from typing import Protocol, cast

import flint
from flint import arb, fmpq, fmpq_poly, fmpz, fmpz_mpoly, fmpz_poly

from minkowski_exact.algebra.polys import (
    arb_prec,
    arb_to_fmpq_interval,
    eval_poly_arb,
    in_variable,
    irreducible_factors,
    mpoly_ring,
    primitive_part,
    resultant,
    squarefree_part,
    to_fmpz_poly,
)
from minkowski_exact.algebra.precision import DEFAULT_PREC_CAP, START_BITS, precision_ladder
from minkowski_exact.errors import InternalConsistencyError, PrecisionCapError

__all__ = [
    "ImplicitSource",
    "RealAlgebraic",
    "affine_over_quadratic",
    "clear_caches",
    "quadratic_field_coordinates",
    "quadratic_field_number",
    "quadratic_field_value",
    "rational_above",
    "rational_below",
    "rational_between",
    "real_roots",
    "real_roots_with_multiplicity",
    "sign_at_rational",
    "sorted_exactly",
]


def _sign(q: fmpq | fmpz | int) -> int:
    return (q > 0) - (q < 0)


#: From this degree on, signs of polynomials at rationals are tried in arb first.
_ARB_SIGN_MIN_DEGREE = 12


def sign_at_rational(p: fmpz_poly, q: fmpq) -> int:
    """The exact sign (-1, 0 or 1) of p(q) for an integer polynomial p and a rational q.

    High degree: an arb enclosure that excludes zero decides (it contains the exact
    value); otherwise, and for small degree, exact rational evaluation. Exact Horner at a
    rational with a 140-bit denominator costs ~300 µs at degree 180, the ball ~20 µs.

    >>> p = fmpz_poly([-2, 0, 1])                   # x^2 - 2
    >>> [sign_at_rational(p, q) for q in (fmpq(1), fmpq(3, 2), fmpq(3))]
    [-1, 1, 1]
    >>> sign_at_rational(p - 7, fmpq(3))
    0
    """
    if p.degree() >= _ARB_SIGN_MIN_DEGREE:
        old = flint.ctx.prec
        flint.ctx.prec = p.height_bits() + 128
        try:
            value = p(arb(q))
        finally:
            flint.ctx.prec = old
        if value > 0:
            return 1
        if value < 0:
            return -1
    return _sign(p(q))


def _as_fmpq(x: object) -> fmpq | None:
    """Exact rational value of an int/fmpz/fmpq/Fraction, None for anything else."""
    if isinstance(x, fmpq):
        return x
    if isinstance(x, int | fmpz):
        return fmpq(x)
    if isinstance(x, Fraction):
        return fmpq(x.numerator, x.denominator)
    return None


def _bits_of_width(w: fmpq) -> int:
    """An integer b with 2**-b roughly w (exactness not needed: used for precisions)."""
    return max(0, int(w.q).bit_length() - int(w.p).bit_length())


def _has_root_closed(g: fmpz_poly, lo: fmpq, hi: fmpq) -> bool:
    """Whether the squarefree ``g`` vanishes in [lo, hi], given it has at most one root there
    (a simple root changes sign, so exact signs at the endpoints decide)."""
    return sign_at_rational(g, lo) * sign_at_rational(g, hi) <= 0


class ImplicitSource(Protocol):
    """A real number known by a certified enclosure procedure before its polynomial (see
    :meth:`RealAlgebraic.implicit`)."""

    #: proven irrational (so no factoring is needed to say it is not rational)
    irrational: bool

    def narrow(self, width: fmpq) -> tuple[fmpq, fmpq] | None:
        """A rational interval of width <= ``width`` containing the number (None: stalled)."""

    def exact(self) -> tuple[fmpz_poly, fmpq, fmpq]:
        """A squarefree primitive polynomial and an interval isolating the number among
        its real roots."""


#: Interval widths 2**-bits to which implicit numbers are narrowed before an exact test
#: that narrowing cannot decide asks for their polynomial (effort only, never a decision).
_SETTLE_BITS = (64, 128, 256)


class RealAlgebraic:
    """The unique root of ``poly`` in the closed rational interval ``[lo, hi]``.

    ``poly`` is made squarefree, primitive, with positive leading coefficient. The public
    constructor checks (exactly) that the interval isolates one real root.

    >>> RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2).enclosure(5)
    ('1.414213', '1.414214')
    """

    __slots__ = ("_hi", "_implicit", "_irrational", "_lo", "_minimal", "_poly", "_q",
                 "_sign_lo")

    _poly: fmpz_poly | None  # None while implicit (until _exact)
    _lo: fmpq
    _hi: fmpq
    _minimal: bool
    _q: fmpq | None
    _sign_lo: int
    _implicit: ImplicitSource | None
    _irrational: bool

    def __init__(self, poly: fmpz_poly | fmpq_poly | fmpz_mpoly, lo: object, hi: object):
        p = squarefree_part(to_fmpz_poly(poly))
        lo_q, hi_q = _as_fmpq(lo), _as_fmpq(hi)
        if lo_q is None or hi_q is None or lo_q > hi_q:
            raise ValueError(f"[{lo}, {hi}] is not a rational interval")
        if len(real_roots(p, lo_q, hi_q)) != 1:
            raise ValueError(f"[{lo}, {hi}] does not isolate exactly one root of {p}")
        self._set(p, lo_q, hi_q, minimal=False)

    @classmethod
    def isolated(
        cls, poly: fmpz_poly, lo: fmpq, hi: fmpq, *, minimal: bool = False
    ) -> RealAlgebraic:
        """The root of ``poly`` in [lo, hi], for a caller that has proved it: ``poly`` is
        squarefree and primitive, [lo, hi] isolates one root (not checked; ``minimal``
        if ``poly`` is irreducible). The constructor checks all of this; root isolation
        and the solvers, which know it, use this one.

        >>> RealAlgebraic.isolated(fmpz_poly([-2, 0, 1]), fmpq(1), fmpq(2), minimal=True)
        RealAlgebraic(1.4142135623731 root of x^2 + (-2))
        """
        self = object.__new__(cls)
        self._set(poly, lo, hi, minimal=minimal)
        return self

    @classmethod
    def implicit(cls, source: ImplicitSource, lo: fmpq, hi: fmpq) -> RealAlgebraic:
        """A number in [lo, hi] known by ``source`` (an :class:`ImplicitSource`): it is
        refined by ``source.narrow``, and its polynomial is asked for (``source.exact``)
        only when an exact test needs it, e.g. an equality that narrowing cannot refute.

        This is how a coordinate of a solution certified by a Krawczyk box over an
        algebraic parameter is kept: its polynomial, a resultant of high degree, is rarely
        needed.

        >>> class Sqrt2:
        ...     irrational = True
        ...     def narrow(self, width):
        ...         r = RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2).refine(width)
        ...         return r.lo, r.hi
        ...     def exact(self):
        ...         return fmpz_poly([-2, 0, 1]), fmpq(1), fmpq(2)
        >>> r = RealAlgebraic.implicit(Sqrt2(), fmpq(1), fmpq(2))
        >>> r.is_rational(), r > fmpq(14, 10), r == RealAlgebraic(fmpz_poly([-2, 0, 1]), 0, 9)
        (False, True, True)
        """
        self = object.__new__(cls)
        self._poly, self._lo, self._hi, self._minimal = None, lo, hi, False
        self._q, self._sign_lo = None, 0
        self._implicit, self._irrational = source, source.irrational
        return self

    def _exact(self) -> None:
        """Replace an implicit description by the polynomial and isolating interval."""
        source = self._implicit
        if source is None:
            return
        poly, lo, hi = source.exact()
        irrational = self._irrational
        self._set(poly, max(lo, self._lo), min(hi, self._hi), minimal=False)
        if irrational and self._q is not None:
            raise InternalConsistencyError(f"a number proven irrational is {self._q}")
        self._irrational = irrational

    def _settle(self, undecided: Callable[[], bool]) -> None:
        """Narrow an implicit number while ``undecided()``; if that stays true, make it
        exact (the caller then decides with its polynomial)."""
        for bits in _SETTLE_BITS:
            if self._implicit is None or not undecided():
                return
            self.refine_bits(bits)
        if undecided():
            self._exact()

    @classmethod
    def from_rational(cls, q: fmpq | fmpz | int | Fraction) -> RealAlgebraic:
        """The rational number ``q`` (root of the linear ``den*x - num``).

        >>> RealAlgebraic.from_rational(fmpq(3, 4)).as_rational()
        3/4
        """
        value = _as_fmpq(q)
        if value is None:
            raise TypeError(f"{q!r} is not a rational number")
        self = object.__new__(cls)  # what isolated() would set, without its checks
        self._implicit = None
        self._make_rational(value)
        return self

    def _set(self, poly: fmpz_poly, lo: fmpq, hi: fmpq, *, minimal: bool) -> None:
        self._poly, self._lo, self._hi, self._minimal = poly, lo, hi, minimal
        self._q = None
        self._sign_lo = 0
        self._implicit, self._irrational = None, False
        if poly.degree() == 1:
            self._make_rational(fmpq(-poly[0], poly[1]))
            return
        if minimal:
            # Irreducible of degree >= 2: no rational root, so the ends are not roots.
            self._sign_lo = sign_at_rational(poly, lo)
            return
        s_lo, s_hi = sign_at_rational(poly, lo), sign_at_rational(poly, hi)
        if s_lo == 0:
            self._make_rational(lo)
        elif s_hi == 0:
            self._make_rational(hi)
        else:
            self._sign_lo = s_lo

    def _make_rational(self, q: fmpq) -> None:
        # The value turned out rational (e.g. a bisection midpoint hit the root).
        self._q = q
        self._poly = fmpz_poly([-q.p, q.q])
        self._lo = self._hi = q
        self._minimal = True
        self._sign_lo = 0
        self._irrational = False

    # ----------------------------------------------------------------- accessors
    @property
    def poly(self) -> fmpz_poly:
        """The squarefree primitive polynomial whose root this is.

        >>> RealAlgebraic.from_rational(2).poly
        x + (-2)
        """
        self._exact()
        assert self._poly is not None  # _exact() set it
        return self._poly

    @property
    def lo(self) -> fmpq:
        """Lower end of the current isolating interval.

        >>> RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2).lo
        1
        """
        return self._lo

    @property
    def hi(self) -> fmpq:
        """Upper end of the current isolating interval.

        >>> RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2).hi
        2
        """
        return self._hi

    @property
    def is_implicit(self) -> bool:
        """Whether the number is still known only implicitly (:meth:`implicit`: by its
        source's narrowing, its polynomial not computed yet).

        >>> RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2).is_implicit
        False
        """
        return self._implicit is not None

    def is_rational(self) -> bool:
        """Whether the number is known to be rational (exact after ``minimal_polynomial``).

        >>> RealAlgebraic(fmpz_poly([-2, 0, 1]) * fmpz_poly([-1, 2]), 0, 1).is_rational()
        True
        """
        if self._q is None and not self._minimal and not self._irrational:
            self.minimal_polynomial()
        return self._q is not None

    def known_rational(self) -> fmpq | None:
        """The value when it is known to be rational already, else None — without the
        factoring :meth:`as_rational` may need to decide (so None does not mean
        irrational): for shortcuts that other tests back up.

        >>> RealAlgebraic(fmpz_poly([-1, 3]), 0, 1).known_rational()
        1/3
        >>> r = RealAlgebraic(fmpz_poly([-1, 3]) * fmpz_poly([-2, 0, 1]), 0, 1)
        >>> r.known_rational() is None, r.as_rational(), r.known_rational()
        (True, 1/3, 1/3)
        """
        return self._q

    def as_rational(self) -> fmpq | None:
        """The exact rational value, or None if the number is irrational.

        >>> RealAlgebraic(fmpz_poly([-1, 3]), 0, 1).as_rational()
        1/3
        """
        return self._q if self.is_rational() else None

    # ---------------------------------------------------------------- refinement
    def _bisect(self) -> None:
        mid = (self._lo + self._hi) / 2
        assert self._poly is not None  # only exact numbers are bisected
        s = sign_at_rational(self._poly, mid)
        if s == 0:
            self._make_rational(mid)
        elif s == self._sign_lo:
            self._lo = mid
        else:
            self._hi = mid

    def _newton(self, width: fmpq) -> bool:
        """Try to jump to an interval of width <= ``width`` around an arb Newton iterate.

        The float-like iterate only proposes; exact signs at its two ends certify it.
        """
        bits = _bits_of_width(width) + 8
        assert self._poly is not None  # only exact numbers are refined by Newton steps
        p, dp = self._poly, self._poly.derivative()
        with arb_prec(bits + 64):
            x = arb((self._lo + self._hi) / 2)
            for _ in range(max(8, bits.bit_length() + 4)):
                step = p(x) / dp(x)
                if not step.is_finite():
                    return False
                x = (x - step).mid()
            c = _dyadic_exact(x)
        half = width / 4
        a, b = c - half, c + half
        if a < self._lo or b > self._hi:
            return False
        sa, sb = sign_at_rational(p, a), sign_at_rational(p, b)
        if sa == 0 or sb == 0:
            self._make_rational(a if sa == 0 else b)
            return True
        if sa == self._sign_lo and sb == -self._sign_lo:
            self._lo, self._hi = a, b
            return True
        return False

    def _quadratic(self, width: fmpq) -> None:
        """Shrink the interval of a root of a quadratic a·x² + b·x + c to width <=
        ``width`` in closed form: r = (−b + σ·√Δ)/(2a), where σ = sign p'(r) = −(the sign
        of p at lo) (p changes sign once in the interval, at the simple root), and
        integer square roots bracket 2^k·√Δ between s and s + 1 (exact). The sweep's
        pairs are mostly of this kind (an edge ⊕ a conic's point of parallel tangent),
        and refining each from the solvers' 48 bits to the balls' 64 by bisection was
        6 % of a polygon ⊕ disk."""
        assert self._poly is not None  # an exact number
        c, b, a = (int(k) for k in self._poly.coeffs())
        disc, sigma = b * b - 4 * a * c, -self._sign_lo
        root = math.isqrt(disc)
        if root * root == disc:  # reducible: both roots rational
            self._make_rational(fmpq(-b + sigma * root, 2 * a))
            return
        k = max(0, _bits_of_width(width) - (2 * abs(a)).bit_length() + 2)
        while True:
            lo, hi = _quadratic_bracket(a, b, disc, sigma, k)
            if hi - lo <= width:
                break
            k += 1
        self._lo, self._hi = max(self._lo, lo), min(self._hi, hi)

    def refine(self, width: fmpq | int) -> RealAlgebraic:
        """Shrink the interval to width <= ``width`` (exact bisection, Newton-accelerated;
        a root of a quadratic in closed form).

        >>> r = RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2).refine(fmpq(1, 1000))
        >>> r.hi - r.lo <= fmpq(1, 1000)
        True
        """
        width = fmpq(width)
        if width <= 0:
            raise ValueError("refinement width must be positive")
        if self._implicit is not None and self._hi - self._lo > width:
            narrowed = self._implicit.narrow(width)
            if narrowed is not None:
                self._lo, self._hi = max(self._lo, narrowed[0]), min(self._hi, narrowed[1])
            if self._hi - self._lo > width:
                self._exact()  # the source stalled: exact bisection takes over
        if self._q is None and self._hi - self._lo > width and self._poly is not None \
                and self._poly.degree() == 2:
            self._quadratic(width)
        while self._q is None and self._hi - self._lo > width:
            # Newton pays off once more than 8 halvings remain (the sweep's usual step,
            # the solvers' 48 bits to the balls' 64 at degree 4: 16 exact signs against
            # one arb iteration and two signs); it falls back to bisection.
            far = _bits_of_width(width) - _bits_of_width(self._hi - self._lo) > 8
            if far and self._newton(width):
                continue
            for _ in range(8):
                if self._q is not None or self._hi - self._lo <= width:
                    break
                self._bisect()
        return self

    def refine_bits(self, bits: int) -> RealAlgebraic:
        """Shrink the interval to width <= 2**-bits.

        >>> r = RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2).refine_bits(100)
        >>> r.hi - r.lo <= fmpq(1, 2**100)
        True
        """
        return self.refine(fmpq(1, fmpz(2) ** bits) if bits >= 0 else fmpq(fmpz(2) ** -bits))

    def to_arb(self, prec_bits: int | None = None) -> arb:
        """A ball containing the number, about as tight as the interval.

        >>> ball = RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2).refine_bits(60).to_arb()
        >>> (ball**2 - 2).contains(0), ball.rad() < 2**-59
        (True, True)
        """
        if prec_bits is None:
            w = self._hi - self._lo
            prec_bits = max(flint.ctx.prec, (_bits_of_width(w) if w else 0) + 16)
            if self._q is not None:
                prec_bits = max(prec_bits, int(self._q.q).bit_length() + 64)
        with arb_prec(prec_bits):
            if self._q is not None:
                return arb(self._q)
            return arb(self._lo).union(arb(self._hi))

    def enclosure(self, digits: int = 12) -> tuple[str, str]:
        """Decimal strings lo <= value <= hi (rounded outward), hi - lo <= 10**-digits.

        The interval is refined well below the last digit first, so the strings are
        (almost always) the value rounded down and up, whatever interval isolated it.

        >>> RealAlgebraic(fmpz_poly([-2, 0, 1]), -2, -1).enclosure(3)
        ('-1.4143', '-1.4142')
        """
        self.refine(fmpq(1, fmpz(10) ** (digits + 3)))
        scale = fmpz(10) ** (digits + 1)
        return (
            _decimal(fmpz((self._lo * scale).floor()), digits + 1),
            _decimal(fmpz((self._hi * scale).ceil()), digits + 1),
        )

    def __neg__(self) -> RealAlgebraic:
        """The number -self (root of poly(-x), mirrored interval).

        >>> -RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2) < 0
        True
        """
        self._exact()
        if self._q is not None:
            return RealAlgebraic.from_rational(-self._q)
        assert self._poly is not None  # _exact() set it
        mirrored = fmpz_poly([c if i % 2 == 0 else -c for i, c in enumerate(self._poly.coeffs())])
        mirrored = -mirrored if mirrored.leading_coefficient() < 0 else mirrored
        return RealAlgebraic.isolated(mirrored, -self._hi, -self._lo, minimal=self._minimal)

    def __float__(self) -> float:
        """A float near the value, for display only (never decides anything); the interval
        is refined to about 60 significant bits first."""
        if self._q is None:
            scale = max(abs(self._lo), abs(self._hi))
            if scale:
                self.refine(scale / fmpz(2) ** 60)
        return float(self._q) if self._q is not None else float(self.to_arb().mid())

    def __repr__(self) -> str:
        if self._q is not None:
            return f"RealAlgebraic({self._q})"
        if self._implicit is not None:
            return f"RealAlgebraic({float(self):.15g}, implicit)"
        assert self._poly is not None  # not implicit
        # Long polynomials (degree 60 is common here) would drown the value: name the degree.
        poly = str(self._poly) if self._poly.degree() <= 8 else \
            f"a degree-{self._poly.degree()} polynomial (.poly)"
        return f"RealAlgebraic({float(self):.15g} root of {poly})"

    # --------------------------------------------------------------- exact tests
    def minimal_polynomial(self) -> fmpz_poly:
        """The irreducible factor of ``poly`` vanishing at the number (primitive, lc > 0).

        >>> RealAlgebraic(fmpz_poly([4, 0, -4, 0, 1]) * 3, 1, 2).minimal_polynomial()
        x^2 + (-2)
        """
        self._exact()
        assert self._poly is not None  # _exact() set it
        if not self._minimal:
            for f, _ in irreducible_factors(self._poly):
                # f divides the squarefree poly, so it has at most one root in [lo, hi].
                if _has_root_closed(f, self._lo, self._hi):
                    self._set(f, self._lo, self._hi, minimal=True)
                    break
        return self._poly

    def _cmp_rational(self, q: fmpq) -> int:
        if self._q is not None:
            return _sign(self._q - q)
        if self._implicit is not None:
            self._settle(lambda: self._lo <= q <= self._hi)
        if q < self._lo:
            return 1
        if q > self._hi:
            return -1
        assert self._poly is not None  # q in [lo, hi]: _settle() made the number exact
        s = sign_at_rational(self._poly, q)
        if s == 0:
            self._make_rational(q)
            return 0
        # Same sign as at lo: the simple root lies in (q, hi]; shrink the interval for free.
        if s == self._sign_lo:
            self._lo = q
            return 1
        self._hi = q
        return -1

    def compare(self, other: object) -> int:
        """-1, 0 or 1 as self <, ==, > other (a RealAlgebraic or an exact rational).

        >>> sqrt2 = RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2)
        >>> sqrt2.compare(fmpq(141421, 100000)), sqrt2.compare(sqrt2)
        (1, 0)
        """
        if type(other) is fmpq:  # the usual cases first: a rational, or another number
            return ((self._q > other) - (self._q < other) if self._q is not None
                    else self._cmp_rational(other))
        if not isinstance(other, RealAlgebraic):
            q = _as_fmpq(other)
            if q is None:
                raise TypeError(f"cannot compare RealAlgebraic with {type(other).__name__}")
            return self._cmp_rational(q)
        if other is self:
            return 0
        if other._q is not None:
            return self._cmp_rational(other._q)
        if self._q is not None:
            return -other._cmp_rational(self._q)
        if self._implicit is not None or other._implicit is not None:
            # Distinct numbers usually separate by narrowing alone; equal ones need both
            # polynomials (the gcd test below).
            for bits in _SETTLE_BITS:
                if not (self._hi >= other._lo and other._hi >= self._lo):
                    break
                self.refine_bits(bits)
                other.refine_bits(bits)
            if self._hi >= other._lo and other._hi >= self._lo:
                self._exact()
                other._exact()
        if self._hi >= other._lo and other._hi >= self._lo:
            # Overlapping intervals: both numbers are exact now (made so above).
            assert self._poly is not None and other._poly is not None
            g = self._poly.gcd(other._poly)
            lo, hi = max(self._lo, other._lo), min(self._hi, other._hi)
            # A root of g in the common interval is the root of both: then they are equal.
            if g.degree() >= 1 and _has_root_closed(g, lo, hi):
                return 0
            # Distinct numbers: bisecting the wider interval eventually separates them.
            while self._hi >= other._lo and other._hi >= self._lo:
                wider = self if self._hi - self._lo >= other._hi - other._lo else other
                wider._bisect()
                if self._q is not None or other._q is not None:
                    return self.compare(other)
        return -1 if self._hi < other._lo else 1

    def _cmp_or_not_implemented(self, other: object) -> int | None:
        """compare(other) for numbers (the comparisons ask :meth:`compare` directly for
        the exact types in :data:`_NUMBERS`, the usual case), None for other objects."""
        if isinstance(other, RealAlgebraic | fmpq) or _as_fmpq(other) is not None:
            return self.compare(other)
        return None

    def __eq__(self, other: object) -> bool:
        c = (self.compare(other) if type(other) in _NUMBERS
             else self._cmp_or_not_implemented(other))
        return NotImplemented if c is None else c == 0

    def __lt__(self, other: object) -> bool:
        c = (self.compare(other) if type(other) in _NUMBERS
             else self._cmp_or_not_implemented(other))
        return NotImplemented if c is None else c < 0

    def __le__(self, other: object) -> bool:
        c = (self.compare(other) if type(other) in _NUMBERS
             else self._cmp_or_not_implemented(other))
        return NotImplemented if c is None else c <= 0

    def __gt__(self, other: object) -> bool:
        c = (self.compare(other) if type(other) in _NUMBERS
             else self._cmp_or_not_implemented(other))
        return NotImplemented if c is None else c > 0

    def __ge__(self, other: object) -> bool:
        c = (self.compare(other) if type(other) in _NUMBERS
             else self._cmp_or_not_implemented(other))
        return NotImplemented if c is None else c >= 0

    def __hash__(self) -> int:
        # Equal numbers share the minimal polynomial; rationals hash like fmpq / int.
        minpoly = self.minimal_polynomial()
        if self._q is not None:
            return hash(self._q)
        return hash(("RealAlgebraic", tuple(int(c) for c in minpoly.coeffs())))

    def sign_at(self, p: fmpz_poly | fmpq_poly | fmpq | int) -> int:
        """The exact sign of the univariate ``p`` at this number.

        >>> sqrt2 = RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2)
        >>> sqrt2.sign_at(fmpz_poly([-4, 0, 0, 0, 1])), sqrt2.sign_at(fmpz_poly([-3, 2]))
        (0, -1)
        """
        q = _as_fmpq(p)
        if q is not None:
            return _sign(q)
        # FLINT denominators are > 0; p is not a rational here (that returned above).
        pz = p.numer() if isinstance(p, fmpq_poly) else cast(fmpz_poly, p)
        if self._implicit is not None:
            height = pz.height_bits() + pz.degree().bit_length() + 64

            value: list[arb] = []

            def undecided() -> bool:
                bits = _bits_of_width(self._hi - self._lo) + height
                with arb_prec(bits):
                    value[:] = [eval_poly_arb(pz, self.to_arb(bits))]
                return value[0].contains(0)
            self._settle(undecided)
            if self._implicit is not None:  # still implicit: the last ball excludes 0
                return 1 if value[0] > 0 else -1
        if self._q is not None:
            return sign_at_rational(pz, self._q)
        assert self._poly is not None  # not implicit (any more)
        g = pz.gcd(self._poly)
        if g.degree() >= 1 and _has_root_closed(g, self._lo, self._hi):
            return 0
        # p(value) != 0 now: refine until the arb enclosure excludes 0 (always terminates).
        bits = max(32, _bits_of_width(self._hi - self._lo))
        height = pz.height_bits() + pz.degree().bit_length()
        while True:
            with arb_prec(bits + height + 64):
                val = eval_poly_arb(pz, self.to_arb(bits + height + 64))
            if val > 0:
                return 1
            if val < 0:
                return -1
            bits *= 2
            self.refine_bits(bits)
            if self._q is not None:
                return sign_at_rational(pz, self._q)


#: The operand types the comparisons hand to :meth:`RealAlgebraic.compare` at once
_NUMBERS = (fmpq, RealAlgebraic)


def _dyadic_exact(x: arb) -> fmpq:
    lo, _ = arb_to_fmpq_interval(x.mid())
    return lo


def _decimal(n: fmpz, decimals: int) -> str:
    sign = "-" if n < 0 else ""
    whole, frac = divmod(abs(int(n)), 10**decimals)
    return f"{sign}{whole}.{frac:0{decimals}d}"


#: Root records of recently isolated polynomials (see :func:`_isolate`), most recent last.
_ROOT_CACHE: OrderedDict[tuple[int, ...], tuple[_RootRecord, ...]] = OrderedDict()
_ROOT_CACHE_SIZE = 512

# (coefficients of the irreducible factor, lo, hi, sign of the factor at lo, multiplicity);
# sign 0 marks a rational root lo == hi (a linear factor).
_RootRecord = tuple[tuple[int, ...], fmpq, fmpq, int, int]


#: Irreducible factorizations of recently factored polynomials (coefficient tuples).
_FACTOR_CACHE: OrderedDict[tuple[int, ...], tuple[tuple[tuple[int, ...], int], ...]] = \
    OrderedDict()


def clear_caches() -> None:
    """Forget the cached root isolations and factorizations (used by the benchmarks to
    time cold runs).

    >>> clear_caches()
    """
    _ROOT_CACHE.clear()
    _FACTOR_CACHE.clear()


def factors_cached(p: fmpz_poly) -> list[tuple[fmpz_poly, int]]:
    """:func:`irreducible_factors` of the univariate p, cached by coefficients (fresh
    polynomials on every call).

    >>> factors_cached(fmpz_poly([-2, 0, 1]) * fmpz_poly([1, 1]))
    [(x + 1, 1), (x^2 + (-2), 1)]
    """
    key = tuple(int(c) for c in p.coeffs())
    hit = _FACTOR_CACHE.get(key)
    if hit is None:
        hit = tuple((tuple(int(c) for c in f.coeffs()), e) for f, e in irreducible_factors(p))
        _FACTOR_CACHE[key] = hit
        if len(_FACTOR_CACHE) > _ROOT_CACHE_SIZE:
            _FACTOR_CACHE.popitem(last=False)
    else:
        _FACTOR_CACHE.move_to_end(key)
    return [(fmpz_poly(list(c)), e) for c, e in hit]


def _record(r: RealAlgebraic, e: int) -> _RootRecord:
    if r._q is not None:
        return ((int(-r._q.p), int(r._q.q)), r._q, r._q, 0, e)
    assert r._poly is not None  # records are made of fresh, exact numbers
    return (tuple(int(c) for c in r._poly.coeffs()), r._lo, r._hi, r._sign_lo, e)


def _from_record(rec: _RootRecord, polys: dict | None = None) -> tuple[RealAlgebraic, int]:
    """A fresh number from a record; ``polys`` shares one fresh fmpz_poly per factor among
    the numbers of one call (the cache's data is never handed out)."""
    coeffs, lo, hi, sign_lo, e = rec
    if sign_lo == 0:
        return RealAlgebraic.from_rational(lo), e
    poly = None if polys is None else polys.get(coeffs)
    if poly is None:
        poly = fmpz_poly(list(coeffs))
        if polys is not None:
            polys[coeffs] = poly
    self = object.__new__(RealAlgebraic)
    self._poly, self._lo, self._hi, self._minimal = poly, lo, hi, True
    self._q, self._sign_lo = None, sign_lo
    self._implicit, self._irrational = None, False
    return self, e


def _reciprocal_coeffs(coeffs: Sequence[int]) -> tuple[int, ...]:
    """Coefficients of x^d f(-1/x), sign-normalised (lc > 0), for f(0) != 0: its roots are
    the -1/r, r the roots of f (irreducible and primitive when f is)."""
    d = len(coeffs) - 1
    out = [-c if (d - j) % 2 else c for j, c in enumerate(reversed(coeffs))]
    return tuple(out) if out[-1] > 0 else tuple(-c for c in out)


def _reciprocal_records(records: Sequence[_RootRecord]) -> tuple[_RootRecord, ...]:
    """Root records of x^n p(-1/x) from those of p (p(0) != 0), sorted: t -> -1/t is an
    increasing bijection of each half-line, so an interval [lo, hi] not containing 0
    isolates r exactly when [-1/lo, -1/hi] isolates -1/r among the roots of the
    transformed (still irreducible) factor."""
    negative: list[_RootRecord] = []
    positive: list[_RootRecord] = []
    for rec in records:
        coeffs, lo, _, sign_lo, e = rec
        out: _RootRecord
        if sign_lo == 0:
            image = -1 / lo
            out = ((int(-image.p), int(image.q)), image, image, 0, e)
        else:
            r, _ = _from_record(rec)
            while r._q is None and r._lo <= 0 <= r._hi:  # the root is not 0: separate
                r._bisect()
            if r._q is not None:  # impossible for an irreducible factor of degree >= 2
                raise AssertionError("a root of an irreducible polynomial is rational")
            new_lo, new_hi = -1 / r._lo, -1 / r._hi
            # f*(x) = sgn(f(0)) x^d f(-1/x), so f*(new_lo) = sgn(f(0)) new_lo^d f(lo).
            d = len(coeffs) - 1
            sign = _sign(coeffs[0]) * r._sign_lo * (-1 if new_lo < 0 and d % 2 else 1)
            out = (_reciprocal_coeffs(coeffs), new_lo, new_hi, sign, e)
        (negative if out[2] < 0 else positive).append(out)
    # Roots r > 0 map to negative images (in the same order), r < 0 to positive ones.
    return (*negative, *positive)


#: Factors of at least this degree with the x -> eps/x symmetry are isolated through
#: g(x + eps/x), of half the degree (below it the lift costs more than it saves).
_SYMMETRIC_MIN_DEGREE = 22


def _sign_variations(coeffs: Sequence[int | fmpz]) -> int:
    n, last = 0, 0
    for c in coeffs:
        if c > 0:
            n += last < 0
            last = 1
        elif c < 0:
            n += last > 0
            last = -1
    return n


#: Composing with x + 1 is a Taylor shift, done by FLINT (the hot loop of Descartes).
_X_PLUS_1 = fmpz_poly([1, 1])


def _roots_in_unit_interval(a: Sequence[int]) -> list[tuple[int, int]]:
    """(k, c) for open intervals (c/2^k, (c+1)/2^k) that each contain exactly one root of
    the squarefree a (no rational roots), covering all its roots in (0, 1).

    Descartes' rule of signs on (x+1)^n a(1/(x+1)), whose positive roots are the roots of
    a in (0, 1): 0 sign variations prove no root, 1 proves exactly one; otherwise bisect
    (Collins-Akritas). Exact integers throughout; the shifts are FLINT polynomial
    compositions.
    """
    n = len(a) - 1
    out = []
    stack = [(0, 0, fmpz_poly(a))]
    while stack:
        k, c, p = stack.pop()
        content = p.content()  # the scalings leave large common factors (thousands of
        if content > 1:        # bits deep in the tree); dividing them out keeps the roots
            p = p // content
        coeffs = p.coeffs()  # length n + 1: no node polynomial vanishes at 0 (a root is
        # never rational), so no coefficient list is shortened
        v = _sign_variations(fmpz_poly(coeffs[::-1])(_X_PLUS_1).coeffs())
        if v == 0:
            continue
        if v == 1:
            out.append((k, c))
            continue
        left = fmpz_poly([x << (n - i) for i, x in enumerate(coeffs)])  # 2^n p(x/2): (0, 1/2)
        stack.append((k + 1, 2 * c + 1, left(_X_PLUS_1)))  # (1/2, 1)
        stack.append((k + 1, 2 * c, left))
    return out


def _positive_root_bound_exp(a: Sequence[int]) -> int:
    """k with all positive roots of a (lc > 0, some negative coefficient) below 2^k: for
    x >= 2^k each negative term has n |a_i| x^i < lc x^n, so a(x) > 0."""
    n = len(a) - 1
    lc_bits = a[-1].bit_length()
    k = None
    for i, c in enumerate(a[:-1]):
        if c < 0:
            num = (n * -c).bit_length() - lc_bits + 1  # 2^num >= n|a_i| / lc
            k_i = -(-num // (n - i))
            k = k_i if k is None else max(k, k_i)
    assert k is not None  # a has a negative coefficient
    return k


def _descartes_intervals(coeffs: Sequence[int]) -> list[tuple[fmpq, fmpq]]:
    """Isolating closed rational intervals of all real roots of an irreducible integer
    polynomial of degree >= 2 (coefficients low to high); it has no rational root, so no
    end of an interval is a root."""
    n = len(coeffs) - 1
    out = []
    for side in (-1, 1):
        a = list(coeffs) if side > 0 else [c if i % 2 == 0 else -c for i, c in enumerate(coeffs)]
        if a[-1] < 0:
            a = [-c for c in a]
        v = _sign_variations(a)  # Descartes on (0, oo): a bound on the positive roots
        if v == 0:
            continue
        kb = _positive_root_bound_exp(a)
        if v == 1:
            found = [(0, 0)]  # exactly one positive root, in (0, 2^kb)
        else:
            # a(2^kb y) up to a positive power of two: its roots in (0, 1).
            b = ([c << (kb * i) for i, c in enumerate(a)] if kb >= 0
                 else [c << (-kb * (n - i)) for i, c in enumerate(a)])
            found = _roots_in_unit_interval(b)
        for k, c in found:
            e = kb - k
            lo = fmpq(fmpz(c) << e) if e >= 0 else fmpq(c, fmpz(1) << -e)
            hi = fmpq(fmpz(c + 1) << e) if e >= 0 else fmpq(c + 1, fmpz(1) << -e)
            out.append((-hi, -lo) if side < 0 else (lo, hi))
    return out


def _symmetric_reduction(f: fmpz_poly) -> tuple[int, fmpz_poly] | None:
    """(eps, g) with f(x) = x^m g(x + eps/x), eps = ±1, deg f = 2m, when f has that
    symmetry (c_{m-k} = eps^k c_{m+k}: f(eps/x) x^n = f(x)); None otherwise.

    Eliminants of symmetric pairs have it (the star: x -> 1/x on the circle's half-angle
    parameter); g has half the degree and is irreducible when f is.
    """
    c = [int(x) for x in f.coeffs()]
    n = len(c) - 1
    if n < 4 or n % 2:
        return None
    m = n // 2
    for eps in (1, -1):
        if all(c[m - k] == (eps**k) * c[m + k] for k in range(1, m + 1)):
            break
    else:
        return None
    # e_k = x^k + (eps/x)^k is a polynomial in w = x + eps/x: e_k = w e_{k-1} - eps e_{k-2}.
    w = fmpz_poly([0, 1])
    e_prev, e_cur = fmpz_poly([2]), w
    g = fmpz_poly([c[m]]) + c[m + 1] * w
    for k in range(2, m + 1):
        e_prev, e_cur = e_cur, w * e_cur - eps * e_prev
        g += c[m + k] * e_cur
    return eps, g


def _lift_interval(g: fmpz_poly, w: RealAlgebraic, eps: int, side: int) -> tuple[fmpq, fmpq]:
    """An isolating interval [a, b] of the root x of f (f(x) = x^m g(x + eps/x)) with
    x + eps/x = w on the branch where x·side > 0 and |x| > 1 (eps = 1), resp. x·side > 0
    (eps = -1).

    x = side·phi(side·w), phi(t) = (t + sqrt(t^2 - 4 eps)) / 2 increasing; psi(x) = x +
    eps/x is increasing on that branch and maps roots of f to roots of g. Candidate ends
    come from arb enclosures of phi at w's interval ends (so psi(a), psi(b) lie in it);
    exact signs of g at psi(a) and psi(b) then prove psi(a) < w < psi(b): [a, b] holds
    exactly one root of f.
    """
    for bits in precision_ladder(1 << 16, 64):
        with arb_prec(bits):
            ends = []
            for end in (w.lo, w.hi) if side > 0 else (-w.hi, -w.lo):
                t = arb(end)
                ends.append((t + (t * t - 4 * eps).sqrt()) / 2)
        # Near w = 2 the ball of t² - 4 can reach below 0 (its sqrt is nan): more bits.
        finite = all(e.is_finite() for e in ends)
        lo, hi = ((arb_to_fmpq_interval(ends[0])[1], arb_to_fmpq_interval(ends[1])[0])
                  if finite else (fmpq(0), fmpq(0)))
        if lo < hi and (eps < 0 or lo > 1):
            a, b = (lo, hi) if side > 0 else (-hi, -lo)
            psi_a, psi_b = a + eps / a, b + eps / b
            if (w.lo <= psi_a < psi_b <= w.hi and sign_at_rational(g, psi_a) == w._sign_lo
                    and sign_at_rational(g, psi_b) == -w._sign_lo):
                return a, b
    raise AssertionError("cannot lift a root of the symmetric reduction")


#: Fresh isolating intervals are narrowed to about this many significant bits, the width
#: of FLINT's complex root balls at 53 bits (callers may take such numbers as points).
_FRESH_BITS = 50


def _horner_float(coeffs: Sequence[float], x: float) -> tuple[float, float]:
    p, dp = 0.0, 0.0
    for c in reversed(coeffs):
        dp = dp * x + p
        p = p * x + c
    return p, dp


def _float_root(coeffs: Sequence[float], a: float, b: float, sign_a: int) -> float:
    """A float near the root in [a, b] (safeguarded Newton; it only proposes)."""
    x = (a + b) / 2
    for _ in range(200):
        p, dp = _horner_float(coeffs, x)
        if p == 0:
            return x
        if (p > 0) == (sign_a > 0):
            a = x
        else:
            b = x
        step = p / dp if dp else math.inf
        x_new = x - step
        if not a < x_new < b:
            x_new = (a + b) / 2
        if x_new == x or b - a <= abs(x) * 2.0**-60:
            return x_new
        x = x_new
    return x


def _narrowed(f: fmpz_poly, lo: fmpq, hi: fmpq) -> tuple[fmpq, fmpq]:
    """[lo, hi] (ends not roots) isolates a root of f: an isolating sub-interval of about
    _FRESH_BITS significant bits. A float Newton iterate proposes the ends; exact signs of
    f at them certify the result (else exact refinement)."""
    scale = max(abs(lo), abs(hi))
    target = scale / fmpz(2) ** _FRESH_BITS
    if hi - lo <= target:
        return lo, hi
    s_lo = sign_at_rational(f, lo)
    try:
        coeffs = [float(c) for c in f.coeffs()]
        x = _float_root(coeffs, float(lo), float(hi), s_lo)
        ok = math.isfinite(x) and all(math.isfinite(c) for c in coeffs)
    except OverflowError:
        ok = False
    if ok:
        delta = abs(x) * 2.0 ** -(_FRESH_BITS + 1) or 2.0**-1000
        for _ in range(3):
            a = max(lo, fmpq(*(x - delta).as_integer_ratio()))
            b = min(hi, fmpq(*(x + delta).as_integer_ratio()))
            if a < b and sign_at_rational(f, a) == s_lo and sign_at_rational(f, b) == -s_lo:
                lo, hi = a, b  # certified: a sub-interval with a sign change
                break
            delta *= 64
        if hi - lo <= target:
            return lo, hi
    # The floats could not resolve the root (cancellation): exact refinement from there.
    r = RealAlgebraic.isolated(f, lo, hi, minimal=True)
    r.refine(target)
    return r.lo, r.hi


def _factor_root_intervals(f: fmpz_poly) -> list[tuple[fmpq, fmpq]]:
    """Isolating intervals of the real roots of the irreducible f (degree >= 2), each
    narrowed to about _FRESH_BITS significant bits (a quadratic's in closed form)."""
    if f.degree() == 2:
        return _quadratic_root_intervals(f)
    return [_narrowed(f, lo, hi) for lo, hi in _coarse_root_intervals(f)]


def _quadratic_bracket(a: int, b: int, disc: int, sigma: int, k: int) -> tuple[fmpq, fmpq]:
    """The interval of the root (−b + σ·√Δ)/(2a) of a·x² + b·x + c (Δ = b² − 4ac > 0 no
    square) from the integer square root s < 2^k·√Δ < s + 1: its ends are rational, the
    root is strictly inside, and a larger k gives a sub-interval."""
    s = math.isqrt(disc << (2 * k))
    ends = [fmpq(-(b << k) + sigma * t, (2 * a) << k) for t in (s, s + 1)]
    return min(ends), max(ends)


def _quadratic_root_intervals(f: fmpz_poly) -> list[tuple[fmpq, fmpq]]:
    """The isolating intervals of the two real roots of an irreducible quadratic (none
    for a negative discriminant), increasing, each of about _FRESH_BITS significant bits
    (:func:`_quadratic_bracket`: no sign test, no Descartes bisection). The two are
    apart: at k = 0 their brackets are (−b ∓ (s + 1), −b ∓ s)/(2a) with s ≥ 1 (Δ ≥ 2), and
    each later one lies inside its first."""
    c, b, a = (int(k) for k in f.coeffs())
    disc = b * b - 4 * a * c
    if disc < 0:
        return []
    out = []
    for sigma in ((-1, 1) if a > 0 else (1, -1)):
        k = max(0, _FRESH_BITS - (2 * abs(a)).bit_length())
        while True:
            lo, hi = _quadratic_bracket(a, b, disc, sigma, k)
            if (hi - lo) * 2**_FRESH_BITS <= max(abs(lo), abs(hi)):
                break
            k += 16
        out.append((lo, hi))
    return out


def _coarse_root_intervals(f: fmpz_poly) -> list[tuple[fmpq, fmpq]]:
    reduced = _symmetric_reduction(f) if f.degree() >= _SYMMETRIC_MIN_DEGREE else None
    if reduced is not None:
        eps, g = reduced
        out = []
        for lo, hi in _factor_root_intervals(g):
            w = RealAlgebraic.isolated(g, lo, hi, minimal=True)
            if eps > 0:
                # Real x needs |w| >= 2 (|w| = 2 would be x = ±1, rational).
                if -2 < w < 2:
                    continue
                side = 1 if w > 0 else -1
                while (side > 0 and w.lo <= 2) or (side < 0 and w.hi >= -2):
                    w._bisect()
            else:
                side = 1
            a, b = _lift_interval(g, w, eps, side)
            out.append((a, b))
            # The partner root eps/x: x -> eps/x maps roots of f to roots of f.
            out.append((eps / a, eps / b) if eps / a < eps / b else (eps / b, eps / a))
        return out
    return _descartes_intervals([int(c) for c in f.coeffs()])


def _isolate_fresh(p: fmpz_poly) -> tuple[_RootRecord, ...]:
    """Root records of all real roots of p (p(0) != 0), sorted, one irreducible factor at a
    time."""
    out: list[tuple[RealAlgebraic, int]] = []
    for f, e in factors_cached(p):
        if f.degree() == 1:
            out.append((RealAlgebraic.from_rational(fmpq(-f[0], f[1])), e))
            continue
        for lo, hi in _factor_root_intervals(f):
            out.append((RealAlgebraic.isolated(f, lo, hi, minimal=True), e))

    def by_root(a: tuple[RealAlgebraic, int], b: tuple[RealAlgebraic, int]) -> int:
        return a[0].compare(b[0])

    out.sort(key=cmp_to_key(by_root))
    return tuple(_record(r, e) for r, e in out)


def _isolate(p: fmpz_poly) -> list[tuple[RealAlgebraic, int]]:
    """All real roots of the primitive p (lc > 0) with multiplicity, increasing.

    Isolations are cached by polynomial, and found for x^n p(-1/x) from those of p: a
    closed curve's chart at infinity (s -> -1/s) gives exactly that eliminant. The cache
    holds exact data only (factor coefficients, rational isolating intervals, signs);
    every call gets fresh numbers.
    """
    coeffs = [int(c) for c in p.coeffs()]
    zeros = next(k for k, c in enumerate(coeffs) if c != 0)
    coeffs = coeffs[zeros:]
    out: list[tuple[RealAlgebraic, int]] = []
    if len(coeffs) > 1:
        key = tuple(coeffs)
        records = _ROOT_CACHE.get(key)
        if records is None:
            flipped = _ROOT_CACHE.get(_reciprocal_coeffs(coeffs))
            if flipped is not None:
                records = _reciprocal_records(flipped)
            else:
                records = _isolate_fresh(fmpz_poly(coeffs) if zeros else p)
            _ROOT_CACHE[key] = records
            if len(_ROOT_CACHE) > _ROOT_CACHE_SIZE:
                _ROOT_CACHE.popitem(last=False)
        else:
            _ROOT_CACHE.move_to_end(key)
        polys: dict = {}
        out = [_from_record(rec, polys) for rec in records]
    if zeros:
        zero = (RealAlgebraic.from_rational(0), zeros)
        k = next((i for i, (r, _) in enumerate(out) if r.compare(0) > 0), len(out))
        out.insert(k, zero)
    return out


def _in_range(r: RealAlgebraic, lo: object, hi: object, lo_open: bool, hi_open: bool) -> bool:
    if lo is not None:
        c = r.compare(lo)
        if c < 0 or (c == 0 and lo_open):
            return False
    if hi is not None:
        c = r.compare(hi)
        if c > 0 or (c == 0 and hi_open):
            return False
    return True


def sorted_exactly(numbers: Iterable[RealAlgebraic]) -> list[RealAlgebraic]:
    """``numbers`` in exact increasing order. They are sorted by the lower ends of their
    isolating intervals (rationals: no exact test), then each adjacent pair is compared
    exactly: all in order means the list is sorted (the order is transitive), n − 1
    exact comparisons instead of n log n — thousands of roots of distinct factors have
    disjoint intervals. An adjacent pair out of order (overlapping intervals) has the
    list sorted by exact comparisons. Equal numbers may come in any order.

    >>> roots = real_roots(fmpz_poly([-2, 0, 1])) + [RealAlgebraic.from_rational(fmpq(0))]
    >>> [float(r) for r in sorted_exactly(roots)] == sorted(float(r) for r in roots)
    True
    """
    out = sorted(numbers, key=lambda r: r.lo)
    if all(a.compare(b) <= 0 for a, b in itertools.pairwise(out)):
        return out
    return sorted(out, key=cmp_to_key(RealAlgebraic.compare))


def real_roots_with_multiplicity(
    p: fmpz_poly | fmpq_poly | fmpz_mpoly,
    lo: object = None,
    hi: object = None,
    *,
    lo_open: bool = False,
    hi_open: bool = False,
) -> list[tuple[RealAlgebraic, int]]:
    """Distinct real roots of ``p`` in the interval (None = unbounded), increasing, with
    multiplicity; each root holds its minimal polynomial.

    >>> real_roots_with_multiplicity(fmpz_poly([-1, 1]) ** 2 * fmpz_poly([-2, 0, 1]), 0)
    [(RealAlgebraic(1), 2), (RealAlgebraic(1.4142135623731 root of x^2 + (-2)), 1)]
    """
    pz = to_fmpz_poly(p)
    if pz.is_zero():
        raise ValueError("the zero polynomial has infinitely many roots")
    return [(r, e) for r, e in _isolate(pz) if _in_range(r, lo, hi, lo_open, hi_open)]


def real_roots(
    p: fmpz_poly | fmpq_poly | fmpz_mpoly,
    lo: object = None,
    hi: object = None,
    *,
    lo_open: bool = False,
    hi_open: bool = False,
) -> list[RealAlgebraic]:
    """Distinct real roots of ``p`` in the interval (None = unbounded), increasing.

    Bounds may be exact rationals or RealAlgebraic; a root on a bound is decided exactly.

    >>> real_roots(fmpz_poly([0, -1, 0, 1]), 0, 1, lo_open=True)
    [RealAlgebraic(1)]
    """
    found = real_roots_with_multiplicity(p, lo, hi, lo_open=lo_open, hi_open=hi_open)
    return [r for r, _ in found]


def _simplest_between(x: fmpq, y: fmpq | None) -> fmpq:
    """The rational with the smallest denominator (then smallest |.|) in the open (x, y);
    y None means +infinity. Continued-fraction descent of the Stern-Brocot tree."""
    if x < 0 and (y is None or y > 0):
        return fmpq(0)
    if y is not None and y <= 0:
        return -_simplest_between(-y, -x)
    n = fmpq(fmpz(x.floor()) + 1)
    if y is None or n < y:
        return n
    m = fmpq(fmpz(x.floor()))
    upper = None if x == m else 1 / (x - m)
    return m + 1 / _simplest_between(1 / (y - m), upper)


def _upper_rational(a: RealAlgebraic | fmpq) -> fmpq:
    return a if isinstance(a, fmpq) else a.hi


def _lower_rational(a: RealAlgebraic | fmpq) -> fmpq:
    return a if isinstance(a, fmpq) else a.lo


def quadratic_field_value(num: fmpq_poly, den: fmpq_poly, s: RealAlgebraic
                          ) -> RealAlgebraic | None:
    """The number num(s)/den(s) for an s of degree 2 (its minimal polynomial m), in closed
    form: α + β·s by :func:`quadratic_field_coordinates`, made a number by
    :func:`quadratic_field_number`. No resultant, root isolation or ball. None when
    den(s) = 0.

    >>> s = RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2)                 # √2
    >>> quadratic_field_value(fmpq_poly([1, 1]), fmpq_poly([0, 1]), s)  # (1 + √2)/√2
    RealAlgebraic(1.70710678118655 root of 2*x^2 + (-4)*x + 1)
    """
    coordinates = quadratic_field_coordinates(num, den, s)
    return None if coordinates is None else quadratic_field_number(*coordinates, s)


def quadratic_field_coordinates(num: fmpq_poly, den: fmpq_poly, s: RealAlgebraic
                                ) -> tuple[fmpq, fmpq] | None:
    """(α, β) with num(s)/den(s) = α + β·s, for an s of degree 2 (its minimal polynomial
    m): num and den reduced modulo m, den inverted by FLINT's extended gcd (m is
    irreducible). None when den(s) = 0.

    >>> s = RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2)                        # √2
    >>> quadratic_field_coordinates(fmpq_poly([1, 1]), fmpq_poly([0, 1]), s)  # 1 + √2/2
    (1, 1/2)
    """
    m = fmpq_poly(s.minimal_polynomial())
    if m.degree() != 2:
        raise ValueError("s is not of degree 2")
    num_s, den_s = num % m, den % m
    if den_s.is_zero():
        return None
    _, inverse, _ = den_s.xgcd(m)  # inverse·den + _·m = 1 (monic gcd: m irreducible)
    value = (num_s * inverse) % m
    alpha, beta = [*value.coeffs(), fmpq(0), fmpq(0)][:2]
    return alpha, beta


def quadratic_field_number(alpha: fmpq, beta: fmpq, s: RealAlgebraic) -> RealAlgebraic:
    """α + β·s exactly, for an s of degree 2 (its minimal polynomial m): for β ≠ 0 its
    minimal polynomial is m((x − α)/β), and the image of s's isolating interval under the
    affine bijection s ↦ α + β·s isolates it (the interval holds no other root of m).

    >>> s = RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2)                        # √2
    >>> quadratic_field_number(fmpq(1), fmpq(-1), s)                          # 1 − √2
    RealAlgebraic(-0.414213562373095 root of x^2 + (-2)*x + (-1))
    """
    if beta == 0:
        return RealAlgebraic.from_rational(alpha)
    m = fmpq_poly(s.minimal_polynomial())
    lo, hi = sorted((alpha + beta * s.lo, alpha + beta * s.hi))
    poly = m(fmpq_poly([-alpha / beta, 1 / beta])).numer()
    return RealAlgebraic.isolated(primitive_part(poly), lo, hi, minimal=True)


def affine_over_quadratic(r: RealAlgebraic, kappa: tuple[fmpq, fmpq],
                          mu: tuple[fmpq, fmpq], s: RealAlgebraic) -> RealAlgebraic:
    """The number r·κ − μ for κ = κ₀ + κ₁·s and μ = μ₀ + μ₁·s in the field of an s of
    degree 2: in closed form for a rational r (:func:`quadratic_field_number`), else
    implicitly (:meth:`RealAlgebraic.implicit`): narrowed by balls of r and s, and its
    polynomial, Res_s(Res_r(κ(s)·r − μ(s) − x, m_r), m_s) of degree 2·deg r, made only
    when an exact test needs it. For the crossings of an edge's offset with the sweep's
    lines (the edge's parameter is affine in the line's x, over the root s of its J):
    most are only ever sorted by their balls.

    >>> sqrt2 = RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2)
    >>> sqrt3 = RealAlgebraic(fmpz_poly([-3, 0, 1]), 1, 2)
    >>> z = affine_over_quadratic(sqrt3, (fmpq(0), fmpq(1)), (fmpq(1), fmpq(0)), sqrt2)
    >>> z.is_implicit, z.enclosure(6)                         # √3·√2 − 1
    (True, ('1.4494897', '1.4494898'))
    >>> z.minimal_polynomial(), z.is_implicit
    (x^2 + 2*x + (-5), False)
    """
    q = r.known_rational()
    if q is not None:
        return quadratic_field_number(q * kappa[0] - mu[0], q * kappa[1] - mu[1], s)
    source = _AffineOverQuadratic(r, kappa, mu, s)
    lo, hi = source.interval(START_BITS)
    return RealAlgebraic.implicit(source, lo, hi)


class _AffineOverQuadratic:
    """The :class:`ImplicitSource` of :func:`affine_over_quadratic`."""

    irrational = False  # (not known)

    def __init__(self, r: RealAlgebraic, kappa: tuple[fmpq, fmpq], mu: tuple[fmpq, fmpq],
                 s: RealAlgebraic) -> None:
        self.r, self.kappa, self.mu, self.s = r, kappa, mu, s

    def interval(self, bits: int) -> tuple[fmpq, fmpq]:
        """A rational interval holding r·κ − μ, from r and s refined to ``bits`` bits."""
        (k0, k1), (m0, m1) = self.kappa, self.mu
        with arb_prec(2 * bits + 64):
            r, s = self.r.refine_bits(bits).to_arb(2 * bits + 64), \
                self.s.refine_bits(bits).to_arb(2 * bits + 64)
            return arb_to_fmpq_interval(r * (arb(k0) + arb(k1) * s) - arb(m0) - arb(m1) * s)

    def narrow(self, width: fmpq) -> tuple[fmpq, fmpq] | None:
        start = max(START_BITS, _bits_of_width(width) + 8)
        for bits in precision_ladder(max(DEFAULT_PREC_CAP, start), start=start):
            lo, hi = self.interval(bits)
            if hi - lo <= width:
                return lo, hi
        return None

    def exact(self) -> tuple[fmpz_poly, fmpq, fmpq]:
        z, r, s = mpoly_ring(("z", "r", "s")).gens()
        (k0, k1), (m0, m1) = self.kappa, self.mu
        scale = math.lcm(*(int(c.q) for c in (k0, k1, m0, m1)))  # (integer coefficients)
        line = (int(k0 * scale) * r + int(k1 * scale) * r * s - int(m0 * scale)
                - int(m1 * scale) * s - scale * z)
        for gen, name, number in ((r, "r", self.r), (s, "s", self.s)):
            line = resultant(line, in_variable(number.minimal_polynomial(), gen), name)
        # The number is a root of it in its first interval; a narrower one singles it out.
        candidates = real_roots(line, *self.interval(START_BITS))
        for bits in precision_ladder(DEFAULT_PREC_CAP):
            lo, hi = self.interval(bits)
            hits = [c for c in candidates if c.refine_bits(bits).lo <= hi and lo <= c.hi]
            if len(hits) == 1:
                return hits[0].minimal_polynomial(), hits[0].lo, hits[0].hi
        raise PrecisionCapError("an edge's crossing with a line is not told from the other "
                                f"roots of its polynomial at {DEFAULT_PREC_CAP} bits")


def rational_between(a: object, b: object) -> fmpq:
    """A simple rational strictly between a < b (RealAlgebraic or exact rationals).

    >>> rational_between(RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2), 2)
    5/3
    """
    ra = _as_fmpq(a) if not isinstance(a, RealAlgebraic) else a
    rb = _as_fmpq(b) if not isinstance(b, RealAlgebraic) else b
    if ra is None or rb is None:
        raise TypeError("rational_between takes RealAlgebraic or exact rationals")
    first = ra if isinstance(ra, RealAlgebraic) else RealAlgebraic.from_rational(ra)
    if first.compare(rb) >= 0:
        raise ValueError(f"{a} is not smaller than {b}")
    # Separate the closed intervals strictly; then any rational between them works.
    while _upper_rational(ra) >= _lower_rational(rb):
        movable = [x for x in (ra, rb) if isinstance(x, RealAlgebraic) and x.lo < x.hi]
        max(movable, key=lambda x: x.hi - x.lo)._bisect()
    return _simplest_between(_upper_rational(ra), _lower_rational(rb))


def rational_below(a: object) -> fmpq:
    """A simple rational strictly below ``a``.

    >>> rational_below(RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2))
    1/2
    """
    x = _as_fmpq(a)
    x = cast(RealAlgebraic, a).lo if x is None else x  # not rational: a RealAlgebraic
    return -_simplest_between(-x, -x + 1)


def rational_above(a: object) -> fmpq:
    """A simple rational strictly above ``a``.

    >>> rational_above(RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2))
    5/2
    """
    x = _as_fmpq(a)
    x = cast(RealAlgebraic, a).hi if x is None else x  # not rational: a RealAlgebraic
    return _simplest_between(x, x + 1)
