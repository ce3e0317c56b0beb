"""Tests of minkowski_exact.algebra.systems.solve_2d: certified counts and closed forms."""

from __future__ import annotations

import itertools
import math
import random

import mpmath
import pytest
from flint import arb, fmpq, fmpz_poly
from hypothesis import assume, example, given, settings
from hypothesis import strategies as st

from minkowski_exact.algebra.parametric import solve_on_lines
from minkowski_exact.algebra.polys import arb_prec, eval_mpoly_arb, mpoly_ring, to_fmpz_poly
from minkowski_exact.algebra.real_algebraic import real_roots
from minkowski_exact.algebra.systems import (
    DEFAULT_PREC_CAP,
    PinnedRoots,
    Solution2D,
    _solve_by_slots,
    _solve_triangular,
    solve_2d,
    solve_2d_linear_in,
    solve_above,
    solve_linear_on_lines,
)
from minkowski_exact.errors import NonGenericError, PrecisionCapError

RING = mpoly_ring(("u", "v"))
u, v = RING.gens()
UV = ("u", "v")


def _mp(q: fmpq) -> mpmath.mpf:
    return mpmath.mpf(int(q.p)) / int(q.q)


def _random_poly(rng: random.Random, size: int):
    """Integer coefficients in [-5, 5] on the monomials u^i v^j with i + j < size."""
    return sum((rng.randint(-5, 5) * u**i * v**j for i in range(size) for j in range(size - i)),
               RING.constant(0))


def _assert_same_solutions(direct: list[Solution2D], general: list[Solution2D]) -> None:
    """A direct method's solutions are the reference's, in the same order (exactly), and
    each box has width and holds its solution."""
    assert [(s.values["u"], s.values["v"]) for s in direct] == [
        (s.values["u"], s.values["v"]) for s in general]
    for s in direct:
        for name in ("u", "v"):
            lo, hi = s.box[name]
            assert lo <= s.values[name] <= hi and lo < hi


def _check_inside(sol: Solution2D, name: str, closed: mpmath.mpf) -> None:
    r = sol.values[name].refine(fmpq(1, 10**20))
    assert _mp(r.lo) <= closed <= _mp(r.hi)
    lo, hi = sol.box[name]
    assert _mp(lo) <= closed <= _mp(hi)


def test_circle_and_parabola_closed_forms():
    sols = solve_2d(u**2 + v**2 - 1, v - u**2, UV)
    assert len(sols) == 2
    with mpmath.workdps(40):
        v0 = (mpmath.sqrt(5) - 1) / 2
        u0 = mpmath.sqrt(v0)
        for sol, sign in zip(sols, (-1, 1), strict=True):
            assert sol.multiplicity == 1
            _check_inside(sol, "u", sign * u0)
            _check_inside(sol, "v", v0)
    assert sols[0].values["v"] == sols[1].values["v"]
    assert sols[0].values["u"] == -sols[1].values["u"]


def test_tangential_solution_is_an_error_not_two_solutions():
    with pytest.raises(NonGenericError, match="tangential"):
        solve_2d(v - u**2, v, UV)
    with pytest.raises(NonGenericError, match="tangential"):
        solve_2d(u**2 + v**2 - 2, u + v - 2, UV)  # line tangent to the circle at (1, 1)
    with pytest.raises(NonGenericError, match=r"-1\.414"):
        solve_2d(v - (u**2 - 2) ** 2, v, UV)  # tangency at the irrational u = -sqrt 2
    # The same curve crossed transversally: three simple solutions, none dropped.
    assert len(solve_2d(v - (u**2 - 2) ** 2, v * (u - 5) + u**3, UV)) == 3


def test_no_real_solution():
    assert solve_2d(u**2 + v**2 + 1, v - u**2, UV) == []
    assert solve_2d(u**2 + v**2 - 1, v - 2, UV) == []
    assert solve_2d(RING.constant(3), v - u, UV) == []


def test_common_factor_is_not_zero_dimensional():
    with pytest.raises(NonGenericError, match="u - v"):
        solve_2d((u - v) * (u + 1), (u - v) * (v + 3), UV)
    with pytest.raises(NonGenericError):
        solve_2d(RING.constant(0), RING.constant(0), UV)


def test_domain_restriction_closed_bounds():
    sols = solve_2d(u**2 + v**2 - 1, v - u**2, UV, {"u": (0, None)})
    assert len(sols) == 1 and sols[0].values["u"] > 0
    diag = solve_2d(u - v, u + v - 1, UV, {"u": (fmpq(1, 2), 1)})
    assert len(diag) == 1 and diag[0].values["u"] == fmpq(1, 2)
    assert solve_2d(u - v, u + v - 1, UV, {"v": (0, fmpq(1, 2))})[0].values["v"] == fmpq(1, 2)
    assert solve_2d(u - v, u + v - 1, UV, {"u": (None, fmpq(49, 100))}) == []


def test_several_solutions_above_one_root_and_sorting():
    sols = solve_2d(u**2 + v**2 - 1, u, UV)
    assert [(s.values["u"], s.values["v"]) for s in sols] == [(0, -1), (0, 1)]
    grid = solve_2d((u - 1) * (u - 2) * (u - 3), (v - 1) * (2 * v + 1), UV)
    assert [(s.values["u"].as_rational(), s.values["v"].as_rational()) for s in grid] == [
        (fmpq(a), fmpq(b)) for a in (1, 2, 3) for b in (fmpq(-1, 2), 1)
    ]


def test_ring_with_extra_unused_variable():
    a, b, w = mpoly_ring(("a", "b", "w")).gens()
    assert len(solve_2d(a**2 + b**2 - 1, b - a**2, ("a", "b"))) == 2
    with pytest.raises(ValueError):
        solve_2d(a**2 + b**2 - w, b - a**2, ("a", "b"))


def test_close_solutions_need_precision():
    """The general method (product boxes) needs the precision to part them."""
    f, g = u**2 + v**2 - 1, 10**80 * (v - 1) + 5  # v = 1 - 5e-80, so u = ±1e-40 roughly
    bounds = {"u": (None, None), "v": (None, None)}
    with pytest.raises((PrecisionCapError, NonGenericError)):
        _solve_by_slots(f, g, UV, bounds, 64, (), None)
    sols = _solve_by_slots(f, g, UV, bounds, DEFAULT_PREC_CAP, (), None)
    assert len(sols) == 2
    assert sols[0].values["u"] < 0 < sols[1].values["u"]
    assert DEFAULT_PREC_CAP == 2048


def test_close_solutions_on_a_rational_line_are_exact_at_any_cap():
    """g pins v to a rational: u solves f(u, 1 - 5e-80) = 0 exactly, at any cap."""
    f, g = u**2 + v**2 - 1, 10**80 * (v - 1) + 5
    sols = solve_2d(f, g, UV, prec_cap=64)
    assert [s.values["v"] for s in sols] == [fmpq(10**80 - 5, 10**80)] * 2
    assert sols[0].values["u"] == -sols[1].values["u"] and sols[0].values["u"] < 0
    # u is the root of u² = 1 - v² (v exact): its minimal polynomial says so
    minimal = sols[1].values["u"].minimal_polynomial()
    assert minimal.degree() == 2 and minimal[1] == 0
    assert fmpq(-minimal[0], minimal[2]) == 1 - fmpq(10**80 - 5, 10**80) ** 2


def test_random_systems_solutions_check_out():
    rng = random.Random(7)
    for _ in range(5):
        f, g = _random_poly(rng, 5), _random_poly(rng, 5)
        sols = solve_2d(f, g, UV)
        pairs = [(s.values["u"], s.values["v"]) for s in sols]
        for (ua, va), (ub, vb) in itertools.pairwise(pairs):
            assert ua < ub or (ua == ub and va < vb)  # exact comparisons
        for s in sols:
            # Independent check: f and g vanish on the refined point within arb error.
            with arb_prec(256):
                point = {k: r.refine_bits(200).to_arb() for k, r in s.values.items()}
                assert eval_mpoly_arb(f, point).contains(0)
                assert eval_mpoly_arb(g, point).contains(0)
                assert all(arb(lo) <= point[k] <= arb(hi) for k, (lo, hi) in s.box.items())


def test_decide_shares_one_evaluation_and_agrees_with_the_parts():
    from minkowski_exact.algebra.krawczyk import SquareSystem, box_to_arb

    system = SquareSystem([u**2 + v**2 - 2, u - v], UV)
    inside = {"u": (fmpq(9, 10), fmpq(11, 10)), "v": (fmpq(9, 10), fmpq(11, 10))}
    away = {"u": (fmpq(2), fmpq(3)), "v": (fmpq(2), fmpq(3))}
    wide = {"u": (fmpq(-2), fmpq(2)), "v": (fmpq(-2), fmpq(2))}
    with arb_prec(128):
        assert system.decide(inside) is True and system.unique_root(inside)
        assert system.decide(away) is False and system.excludes(away)
        assert system.decide(wide) is None and not system.excludes(wide)
        image = system.krawczyk_image(box_to_arb(inside))
        assert image is not None and all(image[n].contains(1) for n in UV)
        # a degenerate box is never accepted (Krawczyk needs interior)
        flat = {"u": (fmpq(1), fmpq(1)), "v": (fmpq(9, 10), fmpq(11, 10))}
        assert system.decide(flat) is not True


def test_known_solutions_match_each_root_once():
    # The doubled root (u, v) = (0, 0) of {v = u^2, v = -u^2} is passed as known.
    from minkowski_exact.algebra.real_algebraic import RealAlgebraic

    zero = RealAlgebraic.from_rational(0)
    sols = solve_2d(v - u**2, v + u**2, UV, known=[{"u": zero, "v": zero}])
    assert len(sols) == 1 and sols[0].multiplicity == 0


# ------------------------------------------- the column method (large second eliminant)
def _solve_both(f, g, **kw):
    """solve_2d by the product-box method and by the column method (forced)."""
    from minkowski_exact.algebra import systems

    old = systems.COLUMN_MIN_DEGREE
    try:
        systems.COLUMN_MIN_DEGREE = 10**9
        product = solve_2d(f, g, UV, **kw)
        systems.COLUMN_MIN_DEGREE = 0
        columns = solve_2d(f, g, UV, **kw)
    finally:
        systems.COLUMN_MIN_DEGREE = old
    return product, columns


def _same_solutions(product, columns):
    assert len(product) == len(columns)
    for a, b in zip(product, columns, strict=True):
        assert a.values["u"] == b.values["u"] and a.values["v"] == b.values["v"]
        assert a.multiplicity == b.multiplicity
        # the column's v is the root of an irreducible factor, in an interval that holds
        # exactly one solution with its box
        r = b.values["v"]
        assert r.is_rational() or (r.poly(r.lo) > 0) != (r.poly(r.hi) > 0)
        lo, hi = b.box["v"]
        assert lo < r.to_arb().mid() < hi or (lo <= r and r <= hi)


def test_column_method_agrees_with_product_boxes_on_random_systems():
    rng = random.Random(11)
    for _ in range(8):
        # bounded columns (lc in v constant)
        f, g = _random_poly(rng, 4) + u**3, _random_poly(rng, 4) + v**2
        _same_solutions(*_solve_both(f, g))


def test_column_method_rational_solutions_on_cut_points():
    # v = 0, 1/2, -1 are rational roots of the second eliminant; midpoints hit them.
    f = (v * (2 * v - 1) * (v + 1)) + (u - 1) * (u + 2)
    g = v * (2 * v - 1) * (v + 1) * 3 + (u - 1) * u
    _same_solutions(*_solve_both(f, g))
    f2, g2 = u**2 + v**2 - 1, v - u  # v = ±1/sqrt(2)
    _same_solutions(*_solve_both(f2, g2))
    _same_solutions(*_solve_both(u * v - 1, 2 * u + 2 * v - 5))  # (2, 1/2), (1/2, 2)


def test_column_method_domain_known_and_outside():
    from minkowski_exact.algebra.real_algebraic import RealAlgebraic

    f, g = u**2 + v**2 - 4, u * v - 1
    _same_solutions(*_solve_both(f, g, domain={"v": (0, None)}))
    _same_solutions(*_solve_both(f, g, domain={"u": (fmpq(-1), fmpq(1))}))
    # outside drops boxes left of u = 0 (with what they contain)
    _same_solutions(*_solve_both(f, g, outside=lambda ub, vb: bool(ub < 0)))
    # a tangential (double) solution passes as known: v = u^2 touches v = -u^2 + v^2
    zero = RealAlgebraic.from_rational(0)
    product, columns = _solve_both(v - u**2, v + u**2 + v**2,
                                   known=[{"u": zero, "v": zero}])
    _same_solutions(product, columns)
    assert [s.multiplicity for s in columns].count(0) == 1


def test_column_method_unbounded_column_falls_back():
    # Both leading coefficients in v vanish at u = 0, a root of Res_v (a solution at
    # v = infinity): that column has no finite bound, so the product boxes are used.
    from minkowski_exact.algebra import systems
    from minkowski_exact.algebra.krawczyk import SquareSystem
    from minkowski_exact.algebra.polys import resultant, to_fmpz_poly

    f, g = u * v**2 + u - 1, u * v + 2 * u - 3
    slots = systems._slots(to_fmpz_poly(resultant(f, g, "v")), None, None)
    assert any(s.root == 0 for s in slots)
    assert systems._Columns.make(SquareSystem([f, g], UV), f, g, slots,
                                 to_fmpz_poly(resultant(f, g, "u")), (None, None)) is None
    _same_solutions(*_solve_both(f, g))


# ------------------------------------------------------------- solutions on a line
from minkowski_exact.algebra.systems import solve_2d_at  # noqa: E402


def test_solve_on_a_line_agrees_with_the_plane_solver():
    # Random systems through (0, v) for chosen v: the line u = 0 solver finds exactly the
    # plane solver's solutions with u = 0 (same exact values), each with a proven box.
    rng = random.Random(5)
    for _ in range(12):
        r = fmpq(rng.randint(-3, 3), rng.randint(1, 3))
        # both through (0, r); on u = 0, f also vanishes at v = -2 and g at v = ±√2
        f = _random_poly(rng, 4) * u + (v * r.q - r.p) * (v + 2)
        g = _random_poly(rng, 4) * u + (v * r.q - r.p) * (v**2 - 2)
        try:
            plane = [s for s in solve_2d(f, g, UV) if s.values["u"] == 0]
        except NonGenericError:
            with pytest.raises(NonGenericError):
                solve_2d_at(f, g, UV, {"u": 0})
            continue
        line = solve_2d_at(f, g, UV, {"u": 0})
        assert [s.values["v"] for s in line] == [s.values["v"] for s in plane]
        assert any(s.values["v"] == r for s in line)
        for s in line:
            assert s.multiplicity == 1 and s.box["u"][0] < 0 < s.box["u"][1]
            assert s.box["v"][0] <= s.values["v"] <= s.box["v"][1]


def test_solve_on_a_line_multiple_known_outside_and_point():
    f, g = v - u**2, v + u**2  # tangent at the origin: a double solution on u = 0
    with pytest.raises(NonGenericError, match="tangential"):
        solve_2d_at(f, g, UV, {"u": 0})
    zero = solve_2d(u, v, UV)[0].values
    (known,) = solve_2d_at(f, g, UV, {"u": 0}, known=[zero])
    assert known.multiplicity == 0 and known.values["v"] == 0
    # a box certainly outside the region of interest drops the double solution silently
    assert solve_2d_at(f, g, UV, {"u": 0}, outside=lambda ub, vb: True) == []
    # both coordinates fixed: a point, on the curves or not
    assert len(solve_2d_at(u - v, u + v - 2, UV, {"u": 1, "v": 1})) == 1
    assert solve_2d_at(u - v, u + v - 2, UV, {"u": 1, "v": 0}) == []
    with pytest.raises(NonGenericError, match="whole line"):
        solve_2d_at(u * (v - 1), u * (v + 1), UV, {"u": 0})
    # the domain bounds the free coordinate (closed)
    f2, g2 = u + v**2 - 1, u - v**2 + 1  # on u = 0: v = ±1
    assert [s.values["v"] for s in solve_2d_at(f2, g2, UV, {"u": 0}, {"v": (0, 1)})] == [1]


@settings(max_examples=80, deadline=None)
@given(roots=st.lists(st.fractions(-2, 2, max_denominator=5), min_size=1, max_size=3,
                      unique=True),
       coeffs=st.lists(st.integers(-4, 4), min_size=6, max_size=6),
       pinned=st.sampled_from(["u", "v"]))
def test_systems_pinned_to_rational_lines_match_the_general_method(roots, coeffs, pinned):
    """g in one variable with rational roots (an end copy's J): the direct solutions on
    each line are the general method's, with the same values, count and order."""
    ring = mpoly_ring(("u", "v"))
    u, v = ring.gens()
    w, z = (u, v) if pinned == "u" else (v, u)
    g = ring.from_dict({(0, 0): 1})
    for r in roots:
        g *= w * r.denominator - r.numerator
    a, b, c, d, e, k = coeffs
    f = a * z**3 + b * z**2 * w + c * z + d * w**2 + e * w * z + k
    assume(not f.is_constant() and f.gcd(g).is_constant())
    bounds = {"u": (fmpq(-3), fmpq(3)), "v": (fmpq(-3), fmpq(3))}
    try:
        general = _solve_by_slots(f, g, ("u", "v"), bounds, DEFAULT_PREC_CAP, (), None)
    except NonGenericError:  # a tangential solution: the direct method leaves it too
        assert _solve_triangular(f, g, ("u", "v"), bounds, DEFAULT_PREC_CAP, None) is None
        return
    direct = _solve_triangular(f, g, ("u", "v"), bounds, DEFAULT_PREC_CAP, None)
    assert direct is not None
    _assert_same_solutions(direct, general)


def _irrational_quadratic(g_coeffs: tuple[int, int, int], pinned: str):
    """(ring, w, z, g) with g = p w² + q w + r in the ``pinned`` variable w, p > 0 > r so
    that it has two real roots, assumed irrational (hypothesis draws again otherwise)."""
    ring = mpoly_ring(("u", "v"))
    u, v = ring.gens()
    w, z = (u, v) if pinned == "u" else (v, u)
    p, q, r = g_coeffs
    assume(math.isqrt(q * q - 4 * p * r) ** 2 != q * q - 4 * p * r)
    return ring, w, z, p * w**2 + q * w + r


@settings(max_examples=80, deadline=None)
@given(g_coeffs=st.tuples(st.integers(1, 5), st.integers(-6, 6), st.integers(-9, -1)),
       a_coeffs=st.lists(st.integers(-4, 4), min_size=3, max_size=3),
       b_coeffs=st.lists(st.integers(-6, 6), min_size=3, max_size=3),
       pinned=st.sampled_from(["u", "v"]))
def test_linear_systems_over_irrational_roots_match_the_general_method(
        g_coeffs, a_coeffs, b_coeffs, pinned):
    """g in one variable with irrational roots (a straight piece's J), f linear in the
    other (x along the piece): z = -b(r)/a(r) above each root r, the general method's
    solutions with the same values, count and order, each box holding its solution. Only
    an a that vanishes at a root of g (no solution above it) may leave the system to the
    general method."""
    ring, w, z, g = _irrational_quadratic(g_coeffs, pinned)
    a = sum((c * w**k for k, c in enumerate(a_coeffs)), ring.from_dict({}))
    b = sum((c * w**k for k, c in enumerate(b_coeffs)), ring.from_dict({}))
    f = a * z + b
    assume(not a.is_zero() and f.gcd(g).is_constant())
    bounds = {"u": (fmpq(-20), fmpq(20)), "v": (fmpq(-20), fmpq(20))}
    general = _solve_by_slots(f, g, ("u", "v"), bounds, DEFAULT_PREC_CAP, (), None)
    direct = _solve_triangular(f, g, ("u", "v"), bounds, DEFAULT_PREC_CAP, None)
    assert direct is not None  # a(r) = 0 != b(r) too: no solution above r, decided
    _assert_same_solutions(direct, general)


@settings(max_examples=60, deadline=None)
@given(g_coeffs=st.tuples(st.integers(1, 5), st.integers(-6, 6), st.integers(-9, -1)),
       f_coeffs=st.lists(st.integers(-5, 5), min_size=4, max_size=4),
       pinned=st.sampled_from(["u", "v"]))
def test_two_univariate_equations_match_the_general_method(g_coeffs, f_coeffs, pinned):
    """g in one variable with irrational roots and f in the other alone, of any degree
    (a turning pair: both curves' tangents along one direction): every pair of their
    roots, the general method's solutions with the same values, count and order, found
    without it."""
    ring, _, z, g = _irrational_quadratic(g_coeffs, pinned)
    f = sum((c * z**k for k, c in enumerate(f_coeffs)), ring.from_dict({}))
    assume(not f.is_constant())
    bounds = {"u": (fmpq(-20), fmpq(20)), "v": (fmpq(-20), fmpq(20))}
    try:
        general = _solve_by_slots(f, g, ("u", "v"), bounds, DEFAULT_PREC_CAP, (), None)
    except NonGenericError:  # a multiple root of f: the direct method leaves it too
        assert _solve_triangular(f, g, ("u", "v"), bounds, DEFAULT_PREC_CAP, None) is None
        return
    direct = _solve_triangular(f, g, ("u", "v"), bounds, DEFAULT_PREC_CAP, None)
    assert direct is not None
    _assert_same_solutions(direct, general)
    assert len(direct) == len(real_roots(to_fmpz_poly(f), -20, 20)) * 2


def test_two_coprime_equations_in_one_variable_have_no_solution(monkeypatch):
    """A piece's end v = 1/2 against a J in v alone that does not vanish there: no
    solution, known at once (the general method is not asked); with a common root the
    solutions are a whole line, refused."""
    monkeypatch.setattr("minkowski_exact.algebra.systems._solve_by_slots", None)
    assert solve_2d(2 * v - 1, v**2 + 3 * v - 1, UV, {"u": (0, 1), "v": (-1, 1)}) == []
    with pytest.raises(NonGenericError, match="not zero-dimensional"):
        solve_2d(2 * v - 1, (2 * v - 1) * (v + 3), UV)


@settings(max_examples=40, deadline=None)
@given(g_coeffs=st.tuples(st.integers(1, 4), st.integers(-5, 5), st.integers(-7, -1)),
       a_coeffs=st.lists(st.integers(-3, 3), min_size=2, max_size=2),
       b_coeffs=st.lists(st.integers(-4, 4), min_size=3, max_size=3),
       m_coeffs=st.tuples(st.integers(-7, -1), st.integers(-3, 3), st.integers(1, 3)))
def test_linear_fibers_on_lines_match_the_line_method(g_coeffs, a_coeffs, b_coeffs,
                                                      m_coeffs):
    """solve_linear_on_lines (a straight piece's fibers: g in v alone, x = num/den linear
    in u) gives the line method's solutions on every line of m, same values and order."""
    ring = mpoly_ring(("x", "y", "u", "v"))
    _, _, uu, vv = ring.gens()
    p, q, r = g_coeffs
    assume(math.isqrt(q * q - 4 * p * r) ** 2 != q * q - 4 * p * r)
    g = p * vv**2 + q * vv + r
    a = sum((c * vv**k for k, c in enumerate(a_coeffs)), ring.from_dict({}))
    assume(not a.is_zero() and a.gcd(g).is_constant())
    num = a * uu + sum((c * vv**k for k, c in enumerate(b_coeffs)), ring.from_dict({}))
    den = vv**2 + 1
    m = fmpz_poly(list(m_coeffs))  # c0 + c1 x + c2 x² with c0 < 0 < c2: two real roots
    assume(len(m.factor()[1]) == 1 and m.factor()[1][0][1] == 1)
    roots = real_roots(m)
    domain = {"u": (fmpq(-30), fmpq(30)), "v": (fmpq(-30), fmpq(30))}
    direct = solve_linear_on_lines(num, den, g, ("u", "v"), "x", m, roots, domain)
    general = solve_on_lines(num, den, g, ("u", "v"), "x", m, roots, domain)
    assert direct is not None and general is not None
    assert len(direct) == len(general) and any(direct)
    for on_line, expected in zip(direct, general, strict=True):
        _assert_same_solutions(on_line, expected)


def test_regression_rational_fiber_box_has_width():
    """From the review: on a rational line above a rational root, the direct fiber's z
    box was its root's point interval (u in [2, 2]); Krawczyk boxes built from it have no
    interior. Now a slot's width, as the general methods give."""
    ring = mpoly_ring(("x", "y", "u", "v"))
    _, _, uu, vv = ring.gens()
    lines = solve_linear_on_lines(uu + vv, ring.from_dict({(0, 0, 0, 0): 1}), vv - 1,
                                  ("u", "v"), "x", fmpz_poly([-3, 1]),
                                  real_roots(fmpz_poly([-3, 1])),
                                  {"u": (fmpq(-9), fmpq(9)), "v": (fmpq(-9), fmpq(9))})
    assert lines is not None
    ((solution,),) = lines
    assert solution.values["u"] == 2 and solution.values["v"] == 1
    lo, hi = solution.box["u"]
    assert lo < 2 < hi


@settings(max_examples=60, deadline=None)
@given(coeffs=st.lists(st.lists(st.integers(-4, 4), min_size=3, max_size=3), min_size=4,
                       max_size=4),
       z_name=st.sampled_from(["u", "v"]))
def test_systems_linear_in_one_variable_match_the_general_method(coeffs, z_name):
    """f and g of degree 1 in z (a point's preimages on a straight piece: both coordinates
    linear along it): solve_2d_linear_in gives the general method's solutions, same
    values, count and order, each box holding its solution; None only for a multiple
    root of the eliminant or no decision, never a wrong answer."""
    ring = mpoly_ring(("u", "v"))
    u, v = ring.gens()
    z, w = (u, v) if z_name == "u" else (v, u)
    a, b, c, e = (sum((k * w**i for i, k in enumerate(cs)), ring.from_dict({}))
                  for cs in coeffs)
    f, g = a * z + b, c * z + e
    assume(not a.is_zero() and not c.is_zero() and f.gcd(g).is_constant())
    bounds = {"u": (fmpq(-20), fmpq(20)), "v": (fmpq(-20), fmpq(20))}
    try:
        general = _solve_by_slots(f, g, ("u", "v"), bounds, DEFAULT_PREC_CAP, (), None)
    except (NonGenericError, PrecisionCapError):
        general = None
    direct = solve_2d_linear_in(z_name, f, g, ("u", "v"), bounds)
    if direct is None:  # only where the general method refuses, or E has a multiple root
        eliminant = to_fmpz_poly(a * e - c * b)
        assert general is None or not eliminant.gcd(eliminant.derivative()).is_constant()
        return
    assert general is not None
    _assert_same_solutions(direct, general)


@settings(deadline=None, max_examples=60)
@given(st.integers(0, 10**6), st.sampled_from(["u", "v"]))
@example(45, "u")  # g = u³ − 2u² + u: a double root, solved by the general method
def test_pinned_roots_and_solve_above_give_the_solutions_of_solve_2d(seed, w):
    """Systems {f = 0, g(w) = 0} with f linear in the other parameter (a straight piece
    on a line): with the roots of g made once (PinnedRoots) solve_2d returns the same
    solutions, whose w is one of the pinned numbers, and above each root solve_above
    finds the same other coordinate (exactly), in the root's slot."""
    rng = random.Random(seed)
    gen, other = (u, v) if w == "u" else (v, u)
    g = sum((rng.randint(-6, 6) * gen**k for k in range(rng.randint(2, 3))), RING.constant(0))
    g += rng.randint(1, 4) * gen ** rng.randint(2, 3)
    a = sum((rng.randint(-4, 4) * gen**k for k in range(2)), RING.constant(0)) + 3
    f = a * other + sum((rng.randint(-5, 5) * gen**k for k in range(3)), RING.constant(0))
    domain = {"u": (-4, 4), "v": (-5, 6)}
    try:
        general = solve_2d(f, g, UV, domain)
    except NonGenericError:
        return  # a common factor: no pinned solve either
    pinned = PinnedRoots(g, w, *domain[w])
    shared = solve_2d(f, g, UV, domain, pinned=pinned)
    _assert_same_solutions(shared, general)
    if not pinned.multiple:  # (a multiple root of g: the general method's own numbers)
        assert all(any(s.values[w] is r for r in pinned.roots) for s in shared)
    z = "v" if w == "u" else "u"
    for root in pinned.roots:
        above = solve_above(f, UV, w, root, pinned.box_of(root), domain[z])
        if above is None:
            continue  # not decided directly (a(root) = 0): solve_2d's other methods
        expected = [s.values[z] for s in general if s.values[w] == root]
        assert [s.values[z] for s in above] == expected
        assert all(s.box[w] == pinned.box_of(root) for s in above)
