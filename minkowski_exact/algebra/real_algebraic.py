"""Real algebraic numbers with exact comparison, refinement and sign evaluation.

A :class:`RealAlgebraic` is a squarefree primitive integer polynomial together with a
closed rational interval containing exactly one of its real roots. Every decision is exact:
signs of integer polynomials at rational points are computed in ``fmpq``; equality goes
through ``gcd``; arb balls are only used when they exclude zero. Real roots are isolated by
FLINT (``fmpz_poly.complex_roots``, whose real roots have imaginary part exactly zero), never
by a hand-written Sturm sequence.

>>> r = real_roots(fmpz_poly([-2, 0, 1]))
>>> [float(x) for x in r]
[-1.4142135623730951, 1.4142135623730951]
>>> r[1] == RealAlgebraic(fmpz_poly([4, 0, -4, 0, 1]), 1, 2)
True
"""

from __future__ import annotations

from fractions import Fraction
from functools import cmp_to_key

import flint
from flint import arb, fmpq, fmpq_poly, fmpz, fmpz_mpoly, fmpz_poly

from minkowski_exact.algebra.polys import (
    arb_prec,
    arb_to_fmpq_interval,
    eval_poly_arb,
    irreducible_factors,
    squarefree_part,
    to_fmpz_poly,
)

__all__ = [
    "RealAlgebraic",
    "rational_above",
    "rational_below",
    "rational_between",
    "real_roots",
    "real_roots_with_multiplicity",
]


def _sign(q: fmpq | fmpz | int) -> int:
    return (q > 0) - (q < 0)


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
    return _sign(g(lo)) * _sign(g(hi)) <= 0


class RealAlgebraic:
    """The unique root of ``poly`` in the closed rational interval ``[lo, hi]``.

    ``poly`` is made squarefree, primitive, with positive leading coefficient. The public
    constructor checks (exactly) that the interval isolates one real root.

    >>> RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2).enclosure(5)
    ('1.414213', '1.414215')
    """

    __slots__ = ("_hi", "_lo", "_minimal", "_poly", "_q", "_sign_lo")

    def __init__(self, poly: fmpz_poly | fmpq_poly | fmpz_mpoly, lo: object, hi: object):
        p = squarefree_part(to_fmpz_poly(poly))
        lo_q, hi_q = _as_fmpq(lo), _as_fmpq(hi)
        if lo_q is None or hi_q is None or lo_q > hi_q:
            raise ValueError(f"[{lo}, {hi}] is not a rational interval")
        if len(real_roots(p, lo_q, hi_q)) != 1:
            raise ValueError(f"[{lo}, {hi}] does not isolate exactly one root of {p}")
        self._set(p, lo_q, hi_q, minimal=False)

    @classmethod
    def _trusted(
        cls, poly: fmpz_poly, lo: fmpq, hi: fmpq, *, minimal: bool = False
    ) -> RealAlgebraic:
        """No check: ``poly`` is squarefree primitive and [lo, hi] isolates one root."""
        self = object.__new__(cls)
        self._set(poly, lo, hi, minimal=minimal)
        return self

    @classmethod
    def from_rational(cls, q: fmpq | fmpz | int | Fraction) -> RealAlgebraic:
        """The rational number ``q`` (root of the linear ``den*x - num``).

        >>> RealAlgebraic.from_rational(fmpq(3, 4)).as_rational()
        3/4
        """
        value = _as_fmpq(q)
        if value is None:
            raise TypeError(f"{q!r} is not a rational number")
        return cls._trusted(fmpz_poly([-value.p, value.q]), value, value, minimal=True)

    def _set(self, poly: fmpz_poly, lo: fmpq, hi: fmpq, *, minimal: bool) -> None:
        self._poly, self._lo, self._hi, self._minimal = poly, lo, hi, minimal
        self._q: fmpq | None = None
        self._sign_lo = 0
        if poly.degree() == 1:
            self._make_rational(fmpq(-poly[0], poly[1]))
            return
        s_lo, s_hi = _sign(poly(lo)), _sign(poly(hi))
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

    # ----------------------------------------------------------------- accessors
    @property
    def poly(self) -> fmpz_poly:
        """The squarefree primitive polynomial whose root this is.

        >>> RealAlgebraic.from_rational(2).poly
        x + (-2)
        """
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

    def is_rational(self) -> bool:
        """Whether the number is known to be rational (exact after ``minimal_polynomial``).

        >>> RealAlgebraic(fmpz_poly([-2, 0, 1]) * fmpz_poly([-1, 2]), 0, 1).is_rational()
        True
        """
        if self._q is None and not self._minimal:
            self.minimal_polynomial()
        return self._q is not None

    def as_rational(self) -> fmpq | None:
        """The exact rational value, or None if the number is irrational.

        >>> RealAlgebraic(fmpz_poly([-1, 3]), 0, 1).as_rational()
        1/3
        """
        return self._q if self.is_rational() else None

    # ---------------------------------------------------------------- refinement
    def _bisect(self) -> None:
        mid = (self._lo + self._hi) / 2
        s = _sign(self._poly(mid))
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
        sa, sb = _sign(p(a)), _sign(p(b))
        if sa == 0 or sb == 0:
            self._make_rational(a if sa == 0 else b)
            return True
        if sa == self._sign_lo and sb == -self._sign_lo:
            self._lo, self._hi = a, b
            return True
        return False

    def refine(self, width: fmpq | int) -> RealAlgebraic:
        """Shrink the interval to width <= ``width`` (exact bisection, Newton-accelerated).

        >>> r = RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2).refine(fmpq(1, 1000))
        >>> r.hi - r.lo <= fmpq(1, 1000)
        True
        """
        width = fmpq(width)
        if width <= 0:
            raise ValueError("refinement width must be positive")
        while self._q is None and self._hi - self._lo > width:
            # Newton only pays off when many halvings remain; it falls back to bisection.
            far = _bits_of_width(width) - _bits_of_width(self._hi - self._lo) > 24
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

        >>> RealAlgebraic(fmpz_poly([-2, 0, 1]), -2, -1).enclosure(3)
        ('-1.4143', '-1.4141')
        """
        self.refine(fmpq(1, fmpz(10) ** (digits + 1)))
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
        if self._q is not None:
            return RealAlgebraic.from_rational(-self._q)
        mirrored = fmpz_poly([c if i % 2 == 0 else -c for i, c in enumerate(self._poly.coeffs())])
        mirrored = -mirrored if mirrored.leading_coefficient() < 0 else mirrored
        return RealAlgebraic._trusted(mirrored, -self._hi, -self._lo, minimal=self._minimal)

    def __float__(self) -> float:
        """A float near the value, for display only (never decides anything)."""
        return float(self._q) if self._q is not None else float(self.to_arb().mid())

    def __repr__(self) -> str:
        if self._q is not None:
            return f"RealAlgebraic({self._q})"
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
        if q < self._lo:
            return 1
        if q > self._hi:
            return -1
        s = _sign(self._poly(q))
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
        q = _as_fmpq(other)
        if q is not None:
            return self._cmp_rational(q)
        if not isinstance(other, RealAlgebraic):
            raise TypeError(f"cannot compare RealAlgebraic with {type(other).__name__}")
        if other._q is not None:
            return self._cmp_rational(other._q)
        if self._q is not None:
            return -other._cmp_rational(self._q)
        if self._hi >= other._lo and other._hi >= self._lo:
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
        if isinstance(other, RealAlgebraic) or _as_fmpq(other) is not None:
            return self.compare(other)
        return None

    def __eq__(self, other: object) -> bool:
        c = self._cmp_or_not_implemented(other)
        return NotImplemented if c is None else c == 0

    def __lt__(self, other: object) -> bool:
        c = self._cmp_or_not_implemented(other)
        return NotImplemented if c is None else c < 0

    def __le__(self, other: object) -> bool:
        c = self._cmp_or_not_implemented(other)
        return NotImplemented if c is None else c <= 0

    def __gt__(self, other: object) -> bool:
        c = self._cmp_or_not_implemented(other)
        return NotImplemented if c is None else c > 0

    def __ge__(self, other: object) -> bool:
        c = self._cmp_or_not_implemented(other)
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
        pz = p.numer() if isinstance(p, fmpq_poly) else p  # FLINT denominators are > 0
        if self._q is not None:
            return _sign(pz(self._q))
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
                return _sign(pz(self._q))


def _dyadic_exact(x: arb) -> fmpq:
    lo, _ = arb_to_fmpq_interval(x.mid())
    return lo


def _decimal(n: fmpz, decimals: int) -> str:
    sign = "-" if n < 0 else ""
    whole, frac = divmod(abs(int(n)), 10**decimals)
    return f"{sign}{whole}.{frac:0{decimals}d}"


def _isolate(p: fmpz_poly) -> list[tuple[RealAlgebraic, int]]:
    """All real roots of p with multiplicity, unsorted, one irreducible factor at a time."""
    out: list[tuple[RealAlgebraic, int]] = []
    for f, e in irreducible_factors(p):
        if f.degree() == 1:
            out.append((RealAlgebraic.from_rational(fmpq(-f[0], f[1])), e))
            continue
        for c, _ in f.complex_roots():
            # FLINT certifies real roots by setting the imaginary part exactly to zero, and
            # the balls are disjoint: the real part's interval isolates the root.
            if c.imag.is_zero():
                lo, hi = arb_to_fmpq_interval(c.real)
                out.append((RealAlgebraic._trusted(f, lo, hi, minimal=True), e))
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
    found = [(r, e) for r, e in _isolate(pz) if _in_range(r, lo, hi, lo_open, hi_open)]
    return sorted(found, key=cmp_to_key(lambda a, b: a[0].compare(b[0])))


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
    x = a.lo if x is None else x
    return -_simplest_between(-x, -x + 1)


def rational_above(a: object) -> fmpq:
    """A simple rational strictly above ``a``.

    >>> rational_above(RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2))
    5/2
    """
    x = _as_fmpq(a)
    x = a.hi if x is None else x
    return _simplest_between(x, x + 1)
