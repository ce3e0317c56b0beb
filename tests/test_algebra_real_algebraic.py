"""Tests of minkowski_exact.algebra.real_algebraic against closed forms and exact facts."""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

import flint
import mpmath
import pytest
from flint import arb, fmpq, fmpq_poly, fmpz_poly
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from minkowski_exact.algebra.polys import (
    arb_to_fmpq_interval,
    eval_poly_arb,
    irreducible_factors,
    mpoly_ring,
)
from minkowski_exact.algebra.real_algebraic import (
    RealAlgebraic,
    affine_over_quadratic,
    quadratic_field_value,
    rational_above,
    rational_below,
    rational_between,
    real_roots,
    real_roots_with_multiplicity,
    sign_at_rational,
    sorted_exactly,
)

X = fmpz_poly([0, 1])
SQRT2 = fmpz_poly([-2, 0, 1])


def _mp(q: fmpq) -> mpmath.mpf:
    return mpmath.mpf(int(q.p)) / int(q.q)


def _inside(r: RealAlgebraic, value: mpmath.mpf) -> bool:
    return _mp(r.lo) <= value <= _mp(r.hi)


def test_eq11_closed_forms():
    # Eq. (11): y^3 - y^2 - (9/8) y + 283/256 = 0, denominators cleared.
    p = fmpz_poly([283, -288, -256, 256])
    roots = real_roots(p)
    assert len(roots) == 3
    assert roots[0] < 0 < roots[1] < roots[2]
    y0, y2 = roots[1], roots[2]
    with mpmath.workdps(50):
        cos3phi = mpmath.mpf(-4537) / (560 * mpmath.sqrt(70))
        phi = mpmath.acos(cos3phi) / 3  # acos in [0, pi]: 0 <= 3 phi < pi
        r = mpmath.sqrt(mpmath.mpf(35) / 18)
        y0_closed = mpmath.mpf(1) / 3 + r * mpmath.cos(phi + 4 * mpmath.pi / 3)
        y2_closed = mpmath.mpf(1) / 3 + r * mpmath.cos(phi)
        for root, closed in ((y0, y0_closed), (y2, y2_closed)):
            root.refine(fmpq(1, 10**35))
            assert root.hi - root.lo <= fmpq(1, 10**35)
            assert _inside(root, closed)
        assert mpmath.nstr(y0_closed, 15) == "0.92665821808115"
        assert mpmath.nstr(y2_closed, 15) == "1.12951466716331"
    assert y0.enclosure(12) == ("0.9266582180811", "0.9266582180812")
    lo, hi = (Fraction(s) for s in y2.enclosure(12))
    assert hi - lo <= Fraction(1, 10**12)
    assert lo <= Fraction(mpmath.nstr(y2_closed, 40)) <= hi


def test_star_cusp_and_axis_polynomials():
    t6 = fmpz_poly([0, 0, 0, 0, 0, 0, 1])
    cusp = (16 * t6 + 1) * fmpz_poly(
        [1, 0, 0, 0, -144, 0, 48, 0, 0, 0, 0, 0, 768] + [0] * 5 + [4096]
    )
    roots = real_roots(cusp)
    assert [f"{float(r):.4f}" for r in roots] == ["-0.7317", "-0.2908", "0.2908", "0.7317"]
    assert roots[0] == -roots[3] and roots[1] == -roots[2]
    axis = real_roots(fmpz_poly([1, 0, 0, 0, -16, 0, 16]))
    assert [f"{float(r):.4f}" for r in axis] == ["-0.9630", "-0.5463", "0.5463", "0.9630"]


def test_equality_across_polynomials_and_hash():
    a = real_roots(SQRT2, 0)[0]
    b = RealAlgebraic(fmpz_poly([4, 0, -4, 0, 1]), 1, 2)
    assert a == b and hash(a) == hash(b)
    assert len({a, b}) == 1
    assert b.minimal_polynomial() == SQRT2


def test_close_numbers_are_ordered():
    q = fmpq(math.isqrt(2 * 10**80) + 10**10, 10**40)  # about 1e-30 above sqrt 2
    above = real_roots(fmpz_poly([-q.p, q.q]))[0]
    fresh = RealAlgebraic(SQRT2, 1, 2)
    assert fresh != above and fresh < above and above > fresh
    assert fresh.compare(above) == -1 and above.compare(fresh) == 1
    assert fresh < q and q > fresh  # against a plain fmpq too
    assert RealAlgebraic(SQRT2, 1, 2).compare(q - fmpq(2, 10**30)) == 1


def test_rationals_and_ints():
    half = RealAlgebraic.from_rational(fmpq(1, 2))
    assert half == fmpq(1, 2) and half.is_rational() and hash(half) == hash(fmpq(1, 2))
    assert RealAlgebraic.from_rational(3) == 3 and hash(RealAlgebraic.from_rational(3)) == hash(3)
    r = RealAlgebraic(SQRT2 * fmpz_poly([-1, 3]), 0, 1)  # the root 1/3 of a reducible poly
    assert r.as_rational() == fmpq(1, 3)
    assert RealAlgebraic(SQRT2, 1, 2).as_rational() is None
    assert half <= half and half >= fmpq(1, 2) and not half < fmpq(1, 2)


def test_constructor_rejects_non_isolating_interval():
    with pytest.raises(ValueError):
        RealAlgebraic(SQRT2, -2, 2)
    with pytest.raises(ValueError):
        RealAlgebraic(SQRT2, 2, 3)


def test_sign_at_exact_zero_and_nonzero():
    sqrt2 = RealAlgebraic(SQRT2, 1, 2)
    assert sqrt2.sign_at(fmpz_poly([-4, 0, 0, 0, 1])) == 0  # x^4 - 4
    assert sqrt2.sign_at(fmpq_poly([-3, 2], 7)) == -1
    assert sqrt2.sign_at(fmpz_poly([-1, 1])) == 1
    # x - q with q 1e-40 below sqrt 2: decided by refinement, not by a float.
    q = fmpq(math.isqrt(2 * 10**80), 10**40)
    assert RealAlgebraic(SQRT2, 1, 2).sign_at(fmpz_poly([-q.p, q.q])) == 1
    assert RealAlgebraic.from_rational(2).sign_at(SQRT2) == 1
    assert sqrt2.sign_at(5) == 1


def test_refine_and_to_arb():
    r = RealAlgebraic(SQRT2, 1, 2).refine_bits(500)
    assert r.hi - r.lo <= fmpq(1, 2**500)
    assert r.sign_at(SQRT2) == 0
    ball = r.to_arb()
    assert (ball * ball - 2).contains(0) and ball.rad() < fmpq(1, 2**490)
    assert "root of x^2 + (-2)" in repr(r)



@settings(deadline=None, max_examples=200)
@given(st.integers(-10**6, 10**6).filter(bool), st.integers(-10**6, 10**6),
       st.integers(-10**6, 10**6), st.integers(1, 300), st.booleans())
def test_a_quadratic_root_refines_in_closed_form_to_the_root_bisection_brackets(
        a, b, c, bits, upper):
    """The closed form of a quadratic's root (integer square roots) keeps the root: a
    sign change at the new ends (or the exact rational root), within the width asked
    for and inside the old interval, and the value bisection alone gives."""
    p = fmpz_poly([c, b, a])
    roots = real_roots(p)
    if len({float(r) for r in roots}) < 2:
        return  # one double root or none: not a squarefree quadratic's pair of roots
    r = roots[-1] if upper else roots[0]
    lo, hi, width = r.lo, r.hi, fmpq(1, 2**bits)
    reference = RealAlgebraic.isolated(r.poly, lo, hi)
    r.refine(width)
    assert lo <= r.lo <= r.hi <= hi and r.hi - r.lo <= width
    q = r.as_rational()
    if q is not None:
        assert p(q) == 0
    else:
        assert r.poly.degree() == 2 and r.poly(r.lo) * r.poly(r.hi) < 0
    while reference.as_rational() is None and reference.hi - reference.lo > width:
        reference._bisect()  # the method the closed form replaced
    assert r.compare(reference) == 0 and reference.lo <= r.hi and r.lo <= reference.hi


@pytest.mark.parametrize("coefficients, lo, hi, value", [
    ([-4, 0, 1], 1, 3, fmpq(2)),          # reducible: the closed form finds the rational root
    ([6, -5, 1], fmpq(5, 2), 4, fmpq(3)),  # (x − 2)(x − 3)
    ([2, 0, -1], 1, 2, None),              # a negative leading coefficient: √2
    ([-2, 0, 4], -1, 0, None),             # not primitive: −1/√2
])
def test_a_quadratic_closed_form_takes_any_quadratic_the_solvers_hand_it(coefficients, lo, hi,
                                                                        value):
    """RealAlgebraic.isolated trusts its caller: the closed form must hold for reducible,
    non-primitive and negatively led quadratics too (the sign rule σ = −sign p(lo))."""
    p = fmpz_poly(coefficients)
    r = RealAlgebraic.isolated(p, fmpq(lo), fmpq(hi)).refine(fmpq(1, 2**80))
    if value is not None:
        assert r.as_rational() == value
    else:
        assert r.as_rational() is None and p(r.lo) * p(r.hi) < 0
        assert r.hi - r.lo <= fmpq(1, 2**80) and fmpq(lo) <= r.lo and r.hi <= fmpq(hi)


def test_bounds_are_exact():
    p = (X - 1) * (X - 2) * SQRT2
    assert [float(r) for r in real_roots(p, 1, 2)] == [1.0, 1.4142135623730951, 2.0]
    assert [float(r) for r in real_roots(p, 1, 2, lo_open=True, hi_open=True)] == [
        1.4142135623730951
    ]
    sqrt2 = RealAlgebraic(SQRT2, 1, 2)
    assert len(real_roots(SQRT2 * (X - 3), sqrt2, None, lo_open=True)) == 1
    assert real_roots(fmpz_poly([1, 0, 1])) == []


def test_multiplicity_and_mpoly_input():
    p = (X - 1) ** 3 * SQRT2**2
    assert [(float(r), m) for r, m in real_roots_with_multiplicity(p)] == [
        (-1.4142135623730951, 2),
        (1.0, 3),
        (1.4142135623730951, 2),
    ]
    _, v = mpoly_ring(("u", "v")).gens()
    assert len(real_roots(v**2 - 2)) == 2


def test_rational_helpers():
    sqrt2 = RealAlgebraic(SQRT2, 1, 2)
    sqrt3 = RealAlgebraic(fmpz_poly([-3, 0, 1]), 1, 2)
    q = rational_between(sqrt2, sqrt3)
    assert sqrt2 < q < sqrt3 and q.q <= 8
    assert rational_between(1, 2) == fmpq(3, 2)
    assert rational_below(sqrt2) < sqrt2 and rational_above(sqrt2) > sqrt2
    assert rational_below(fmpq(1, 2)) < fmpq(1, 2) < rational_above(fmpq(1, 2))
    with pytest.raises(ValueError):
        rational_between(sqrt3, sqrt2)


@settings(deadline=None, max_examples=50)
@given(
    st.lists(
        st.tuples(st.integers(1, 9), st.integers(-20, 20), st.integers(1, 3)),
        min_size=1,
        max_size=5,
    )
)
def test_products_of_linear_factors(factors):
    p = fmpz_poly([1])
    for m, k, e in factors:
        p *= fmpz_poly([-k, m]) ** e
    expected = sorted({fmpq(k, m) for m, k, _ in factors})
    roots = real_roots(p)
    assert len(roots) == len(expected)
    assert all(r == q for r, q in zip(roots, expected, strict=True))
    assert all(a < b for a, b in itertools.pairwise(roots))


# ------------------------------------------------------- fast isolation paths (issue 9)
from minkowski_exact.algebra import real_algebraic as _ra  # noqa: E402


def _flint_real_roots(f: fmpz_poly) -> list[float]:
    """FLINT's certified real roots (imaginary part exactly zero), the reference."""
    return sorted(float(c.real) for c, _ in f.complex_roots() if c.imag.is_zero())


def _check_isolation(f: fmpz_poly) -> None:
    """The intervals of the fast paths: one per real root of the irreducible f, each with
    a sign change at its ends (so a root inside) and containing FLINT's root."""
    intervals = sorted(_ra._factor_root_intervals(f))
    reference = _flint_real_roots(f)
    assert len(intervals) == len(reference)
    for (lo, hi), r in zip(intervals, reference, strict=True):
        assert lo < hi and float(lo) <= r <= float(hi)
        assert (f(lo) > 0) != (f(hi) > 0)
        # narrowed to about 50 significant bits, like FLINT's balls
        assert (hi - lo) <= max(abs(lo), abs(hi)) / 2**40


def _irreducible_factors(p: fmpz_poly) -> list[fmpz_poly]:
    return [f for f, _ in p.factor()[1] if f.degree() >= 2]


@settings(max_examples=150, derandomize=True, deadline=None)
@given(st.lists(st.integers(-60, 60), min_size=3, max_size=22), st.integers(1, 60))
def test_descartes_isolation_matches_flint(coeffs, lead):
    for f in _irreducible_factors(fmpz_poly([*coeffs, lead])):
        _check_isolation(f)


def test_descartes_isolation_close_roots():
    # Roots 1/1000 apart and a cluster near 0: many bisections, still exact.
    p = fmpz_poly([-1000, 1]) * fmpz_poly([-1001, 1]) * fmpz_poly([1, 0, -3000, 0, 1]) + 1
    for f in _irreducible_factors(p):
        _check_isolation(f)


@settings(max_examples=15, derandomize=True, deadline=None)
@given(st.lists(st.integers(-10**6, 10**6), min_size=40, max_size=90), st.integers(1, 10**6))
def test_descartes_isolation_matches_flint_high_degree(coeffs, lead):
    for f in _irreducible_factors(fmpz_poly([*coeffs, lead])):
        _check_isolation(f)


@pytest.mark.parametrize("f", [
    fmpz_poly.chebyshev_t(64),  # 64 real roots, all in (-1, 1)
    fmpz_poly([0] * 40 + [1]) - 2 * fmpz_poly([-1, 100]) ** 2,  # Mignotte: 2 roots ~1e-40 apart
], ids=["chebyshev64", "mignotte40"])
def test_descartes_isolation_hard_cases(f):
    _check_isolation(f)


@settings(max_examples=80, derandomize=True, deadline=None)
@given(st.lists(st.integers(-9, 9), min_size=2, max_size=13), st.integers(1, 9),
       st.sampled_from([1, -1]))
def test_symmetric_reduction_lifts_every_real_root(coeffs, lead, eps):
    # f(x) = x^m g(x + eps/x): the palindromic (eps = 1) and x -> -1/x (eps = -1) cases.
    g = fmpz_poly([*coeffs, lead])
    m = g.degree()
    f = sum((int(c) * (X * X + eps) ** k * X ** (m - k) for k, c in enumerate(g.coeffs())),
            fmpz_poly([0]))
    old = _ra._SYMMETRIC_MIN_DEGREE
    _ra._SYMMETRIC_MIN_DEGREE = 4  # force the reduction at every degree
    try:
        for h in _irreducible_factors(f):
            if h.degree() >= 4:
                assert _ra._symmetric_reduction(h) is not None
            _check_isolation(h)
    finally:
        _ra._SYMMETRIC_MIN_DEGREE = old


def test_symmetric_reduction_with_roots_next_to_one():
    # x + 1/x = w with w within 2^-100 of 2 (x within 2^-50 of 1): at the first precision
    # the ball of w² - 4 reaches below zero; the lift must raise the precision, not fail
    # (power_8's fiber eliminant had such a root).
    w = X  # the variable of g
    g = 2**100 * (w - 2) * (w**10 + 7) - 1
    m = g.degree()
    f = sum((int(c) * (X * X + 1) ** k * X ** (m - k) for k, c in enumerate(g.coeffs())),
            fmpz_poly([0]))
    assert f.degree() >= _ra._SYMMETRIC_MIN_DEGREE and len(f.factor()[1]) == 1
    _check_isolation(f)
    roots = real_roots(f, fmpq(999, 1000), fmpq(1001, 1000))
    reversed_poly = fmpz_poly(list(reversed(roots[0].minimal_polynomial().coeffs())))
    assert len(roots) == 2 and roots[1].sign_at(reversed_poly) == 0  # x and 1/x


def test_reciprocal_isolation_from_cache():
    # x^n p(-1/x) is isolated from the cached isolation of p (a closed curve's chart at
    # infinity gives exactly that eliminant): same roots -1/r, with multiplicities.
    p = fmpz_poly([-2, 0, 1]) * fmpz_poly([3, -7, 0, 2]) * fmpz_poly([-5, 2]) ** 2
    coeffs = [int(c) for c in p.coeffs()]
    n = len(coeffs) - 1
    flipped = fmpz_poly([(-1) ** (n - j) * coeffs[n - j] for j in range(n + 1)])
    _ra.clear_caches()
    direct = real_roots_with_multiplicity(flipped)
    _ra.clear_caches()
    real_roots_with_multiplicity(p)  # now in the cache
    derived = real_roots_with_multiplicity(flipped)
    assert len(derived) == len(direct)
    for (a, ea), (b, eb) in zip(derived, direct, strict=True):
        assert a == b and ea == eb
        assert a.poly.degree() == 1 or (a.poly(a.lo) > 0) != (a.poly(a.hi) > 0)


def test_cache_hands_out_fresh_numbers():
    _ra.clear_caches()
    first = real_roots(SQRT2 * fmpz_poly([-3, 0, 1]))
    for r in first:
        r.refine_bits(200)
    second = real_roots(SQRT2 * fmpz_poly([-3, 0, 1]))
    assert all(a is not b and a == b for a, b in zip(first, second, strict=True))
    assert all(b.hi - b.lo > fmpq(1, 2**100) for b in second)


def test_zero_roots_and_multiplicities():
    p = X**3 * fmpz_poly([-2, 0, 1]) ** 2 * fmpz_poly([1, 1])
    roots = real_roots_with_multiplicity(p)
    assert [e for _, e in roots] == [2, 1, 3, 2]
    assert roots[2][0] == 0 and roots[1][0] == -1


def test_enclosure_is_canonical():
    # The decimal strings are the value rounded down and up, whatever isolated it.
    a = RealAlgebraic(SQRT2, 1, 2)
    b = real_roots(SQRT2)[1]
    assert a.enclosure(12) == b.enclosure(12) == ("1.4142135623730", "1.4142135623731")


@given(st.lists(st.tuples(st.integers(-6, 6), st.integers(-6, 6)), min_size=1, max_size=12),
       st.booleans())
@settings(max_examples=60, deadline=None)
def test_sorted_exactly_is_the_exact_order(quadratics, widen):
    """sorted_exactly puts roots of x² + b·x + c (many equal, some rational, intervals
    overlapping when ``widen`` keeps them coarse) in the exact order: each is ≤ the
    next, and it holds the same numbers as the list given."""
    numbers = [r for b, c in quadratics for r in real_roots(fmpz_poly([c, b, 1]))]
    if not widen:
        for r in numbers:
            r.refine_bits(40)
    ordered = sorted_exactly(numbers)
    assert all(a.compare(b) <= 0 for a, b in itertools.pairwise(ordered))
    assert sorted(map(id, ordered)) == sorted(map(id, numbers))


def test_sorted_exactly_sorts_numbers_whose_intervals_mislead():
    """A number whose isolating interval starts left of a smaller one (a wide interval)
    comes first by the lower ends; the check of adjacent pairs catches it."""
    wide = RealAlgebraic(fmpz_poly([-2, 0, 1]), 0, 2)      # √2 in [0, 2]
    small = RealAlgebraic.from_rational(fmpq(1, 2))
    assert sorted([small, wide], key=lambda r: r.lo) == [wide, small]  # by the ends alone
    assert [float(r) for r in sorted_exactly([small, wide])] == [0.5, math.sqrt(2)]


@given(st.tuples(st.integers(1, 4), st.integers(-5, 5), st.integers(-9, -1)),
       st.lists(st.integers(-6, 6), min_size=1, max_size=4),
       st.lists(st.integers(-6, 6), min_size=1, max_size=4))
@settings(max_examples=80, deadline=None)
def test_a_quadratic_field_value_is_the_number_num_over_den(quadratic, num, den):
    """quadratic_field_value(num, den, s) for s a root of a x² + b x + c (c < 0: real
    roots; irrational ones only) is num(s)/den(s): its ball holds the value computed in
    arb at 300 bits, and its interval isolates one root of its polynomial, which is
    irreducible (or it is rational); None exactly when den(s) = 0."""
    a, b, c = quadratic
    for s in real_roots(fmpz_poly([c, b, a])):
        if s.as_rational() is not None:
            continue
        value = quadratic_field_value(fmpq_poly(num), fmpq_poly(den), s)
        with flint.ctx.workprec(300):
            sb = s.to_arb(300)
            den_ball = eval_poly_arb(fmpq_poly(den), sb)
            if value is None:
                assert (fmpq_poly(den) % fmpq_poly(s.minimal_polynomial())).is_zero()
                continue
            assert not den_ball.contains(0)
            assert value.to_arb(300).overlaps(eval_poly_arb(fmpq_poly(num), sb) / den_ball)
        if value.as_rational() is None:
            assert len(irreducible_factors(value.poly)) == 1
            assert len(real_roots(value.poly, value.lo, value.hi)) == 1


@given(st.tuples(st.integers(1, 4), st.integers(-5, 5), st.integers(-9, -1)),
       st.lists(st.integers(-3, 3), min_size=2, max_size=3).filter(lambda c: c[-1] != 0),
       st.tuples(*[st.fractions(-5, 5, max_denominator=7)] * 4))
@settings(max_examples=60, deadline=None)
def test_affine_over_quadratic_is_r_kappa_minus_mu(quadratic, line, coordinates):
    """affine_over_quadratic(r, κ, μ, s) is r·(κ₀ + κ₁ s) − (μ₀ + μ₁ s): implicit for an
    irrational r, its interval meets the ball of the value computed in arb at 300 bits
    (compared as rationals: the ball is 2⁻²⁹⁰ wide); narrowed to 2⁻¹⁰⁰, it still does;
    made exact, its polynomial vanishes there (an arb ball of it at 300 bits holds 0),
    its interval still meets the ball and isolates one root of the polynomial; in
    closed form when r is rational."""
    a, b, c = quadratic
    k0, k1, m0, m1 = (fmpq(q.numerator, q.denominator) for q in coordinates)
    for s in real_roots(fmpz_poly([c, b, a])):
        if s.as_rational() is not None:
            continue
        for r in real_roots(fmpz_poly(line)):
            z = affine_over_quadratic(r, (k0, k1), (m0, m1), s)
            with flint.ctx.workprec(300):
                sb, rb = s.refine_bits(300).to_arb(300), r.refine_bits(300).to_arb(300)
                value = rb * (arb(k0) + arb(k1) * sb) - arb(m0) - arb(m1) * sb
            lo, hi = arb_to_fmpq_interval(value)
            assert z.is_implicit == (r.as_rational() is None)
            assert z.lo <= hi and lo <= z.hi
            z.refine_bits(100)
            assert z.hi - z.lo <= fmpq(1, 2**100) and z.lo <= hi and lo <= z.hi
            poly = z.minimal_polynomial()  # (exact now)
            assert not z.is_implicit and z.lo <= hi and lo <= z.hi
            with flint.ctx.workprec(300):
                assert eval_poly_arb(poly, value).contains(0)
            assert len(real_roots(poly, z.lo, z.hi)) == 1


@given(st.integers(1, 10**6), st.integers(-10**9, 10**9), st.integers(-10**9, 10**9))
@settings(max_examples=150, deadline=None)
def test_a_quadratics_roots_are_isolated_in_closed_form(a, b, c):
    """The fresh isolating intervals of an irreducible quadratic's roots (integer square
    roots of its discriminant, no Descartes bisection) hold its roots, increasing, one
    each, with rational ends that are no roots, and about 50 significant bits."""
    f = fmpz_poly([c, b, a])
    factors = irreducible_factors(f)
    assume(len(factors) == 1 and factors[0][0].degree() == 2 and factors[0][1] == 1)
    f = factors[0][0]
    intervals = _ra._quadratic_root_intervals(f)
    disc = b * b - 4 * a * c
    assert len(intervals) == (2 if disc > 0 else 0)
    with mpmath.workdps(60):
        roots = (sorted((-b + s * mpmath.sqrt(disc)) / (2 * a) for s in (-1, 1))
                 if disc > 0 else [])
        for (lo, hi), root in zip(intervals, roots, strict=True):
            assert _mp(lo) < root < _mp(hi)
            assert sign_at_rational(f, lo) * sign_at_rational(f, hi) < 0
            assert (hi - lo) * 2**50 <= max(abs(lo), abs(hi))
    if len(intervals) == 2:
        assert intervals[0][1] < intervals[1][0]
