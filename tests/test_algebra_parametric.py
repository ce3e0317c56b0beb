"""Tests of minkowski_exact.algebra.parametric.solve_on_lines: line-by-line solutions agree
exactly with solve_2d on the composed system, and implicit coordinates behave as exact
real algebraic numbers."""

from __future__ import annotations

import random

import pytest
from flint import arb, fmpq, fmpz_poly

from minkowski_exact.algebra.parametric import _LineFamily, _without_nonreal_factors, solve_on_lines
from minkowski_exact.algebra.polys import arb_prec, eval_mpoly_arb, mpoly_ring
from minkowski_exact.algebra.real_algebraic import RealAlgebraic, real_roots
from minkowski_exact.algebra.systems import solve_2d

RING = mpoly_ring(("x", "u", "v"))
x, u, v = RING.gens()
UV = ("u", "v")


def _composed(m: fmpz_poly, num, den):
    d = m.degree()
    return sum((int(c) * num**k * den ** (d - k) for k, c in enumerate(m.coeffs()) if c),
               RING.constant(0))


def _random_poly(rng: random.Random, size: int):
    return sum((rng.randint(-4, 4) * u**i * v**j for i in range(size) for j in range(size - i)),
               RING.constant(0))


def _line_of(sol, num, den, roots) -> int:
    """Index of the root r with x(sol) = r (the roots' intervals are disjoint)."""
    bits = 64
    while True:
        with arb_prec(2 * bits):
            point = {k: r.refine_bits(bits).to_arb() for k, r in sol.values.items()}
            xb = eval_mpoly_arb(num, point) / eval_mpoly_arb(den, point)
            hits = [k for k, r in enumerate(roots) if xb.overlaps(r.refine_bits(bits).to_arb())]
        if len(hits) == 1:
            return hits[0]
        bits *= 2


def test_random_systems_agree_with_the_composed_system():
    rng = random.Random(20261214)
    applied = 0
    for _ in range(30):
        num = _random_poly(rng, 3) + u
        den = RING.constant(1) if rng.random() < 0.5 else 1 + u**2
        g = _random_poly(rng, 4) + v**3
        m = fmpz_poly([rng.choice([-7, -5, -3, -2]), rng.randint(-2, 2), 1])  # two real roots
        if len(m.factor()[1]) > 1:
            continue
        roots = real_roots(m)
        fast = solve_on_lines(num, den, g, UV, "x", m, roots)
        if fast is None:
            continue
        applied += 1
        exact = solve_2d(_composed(m, num, den), g, UV)
        by_line: list[list] = [[] for _ in roots]
        for sol in exact:
            by_line[_line_of(sol, num, den, roots)].append(sol)
        for line, expected in zip(fast, by_line, strict=True):
            assert len(line) == len(expected)
            for sol in line:
                # Exact equality: it asks the implicit coordinates for their polynomials.
                assert sum(1 for e in expected if e.values["u"] == sol.values["u"]
                           and e.values["v"] == sol.values["v"]) == 1
                with arb_prec(256):
                    point = {k: r.refine_bits(200).to_arb() for k, r in sol.values.items()}
                    r_ball = roots[fast.index(line)].refine_bits(200).to_arb()
                    assert eval_mpoly_arb(g, point).contains(0)
                    assert (eval_mpoly_arb(num, point)
                            - r_ball * eval_mpoly_arb(den, point)).contains(0)
    assert applied >= 10


def test_a_tangent_line_makes_the_method_step_aside():
    # u + v = ±2 touches the circle u² + v² = 2: double solutions on both lines.
    m = fmpz_poly([-4, 0, 1])
    assert solve_on_lines(u + v, RING.constant(1), u**2 + v**2 - 2, UV, "x", m,
                          real_roots(m)) is None


def test_domain_and_outside_drop_solutions():
    m = fmpz_poly([-2, 0, 1])
    circle = u**2 + v**2 - 4
    roots = real_roots(m)
    everything = solve_on_lines(u + v, RING.constant(1), circle, UV, "x", m, roots)
    assert [len(line) for line in everything] == [2, 2]
    right = solve_on_lines(u + v, RING.constant(1), circle, UV, "x", m, roots,
                           {"u": (fmpq(0), None)})
    assert [len(line) for line in right] == [1, 1]
    upper = solve_on_lines(u + v, RING.constant(1), circle, UV, "x", m, roots,
                           outside=lambda ub, vb: bool(vb < 0))
    assert all(s.values["v"] > 0 for line in upper for s in line)
    assert [len(line) for line in upper] == [1, 1]


def test_implicit_coordinates_are_exact_numbers():
    m = fmpz_poly([-2, 0, 1])
    (lo_line, hi_line) = solve_on_lines(u + v, RING.constant(1), u**2 + v**2 - 4, UV, "x", m,
                                        real_roots(m))
    value = hi_line[1].values["u"]  # (sqrt 2 + sqrt 6) / 2, a root of u⁴ - 4u² + 1
    assert not value.is_rational()  # deg m = deg_v g = 2: decided by its polynomial
    assert value == RealAlgebraic(fmpz_poly([1, 0, -4, 0, 1]), 1, 2)
    assert value.sign_at(fmpz_poly([-37, 0, 10])) == 1  # u² = 2 + sqrt 3 > 3.7
    assert value.minimal_polynomial() == fmpz_poly([1, 0, -4, 0, 1])
    other = lo_line[1].values["u"]  # (sqrt 6 - sqrt 2) / 2
    assert other < value and other > fmpq(51, 100) and other < fmpq(52, 100)


def test_a_rational_coordinate_on_an_irrational_line():
    # On v = ±sqrt 2 the parabola u = 3 - v² has u = 1: rational, found exactly on demand.
    m = fmpz_poly([-2, 0, 1])
    lines = solve_on_lines(v, RING.constant(1), u + v**2 - 3, UV, "x", m, real_roots(m))
    assert [len(line) for line in lines] == [1, 1]
    for line in lines:
        (sol,) = line
        assert sol.values["u"].as_rational() == 1
        assert sol.values["u"] == 1
        assert sol.values["v"].is_rational() is False


def test_irrationality_proven_without_the_polynomial():
    # deg m = 3 exceeds both degrees of g: no coordinate can be rational.
    m = fmpz_poly([-2, 0, 0, 1])  # x³ = 2: one real line
    (line,) = solve_on_lines(u + 2 * v, RING.constant(1), u**2 + v**2 - 5, UV, "x", m,
                             real_roots(m))
    assert len(line) == 2
    for sol in line:
        for value in sol.values.values():
            assert not value.is_rational()
            assert "implicit" in repr(value)  # no polynomial was needed for that
    with arb_prec(128):
        us = [s.values["u"].refine_bits(100).to_arb() for s in line]
        assert us[0] < us[1]
        assert all(b.rad() < arb(2) ** -99 for b in us)


@pytest.mark.parametrize("den", [RING.constant(1), 1 + u**2])
def test_boxes_are_isolating_and_hold_the_solution(den):
    m = fmpz_poly([-3, 0, 1])
    num = u * v + u - v
    g = u**2 + 2 * v**2 - 6 + u * v
    lines = solve_on_lines(num, den, g, UV, "x", m, real_roots(m))
    if lines is None:
        pytest.skip("not simple on these lines")
    for line in lines:
        for sol in line:
            for name, (lo, hi) in sol.box.items():
                assert lo <= sol.values[name] <= hi


def test_tangent_solutions_are_divided_out():
    # The lines u + v = r, 27 r² = 500, touch the cubic v = u³ - 6u where 3u² = 5 and
    # cross it once more, at u = -2·(the tangency's u).
    m = fmpz_poly([-500, 0, 27])
    cubic = v - u**3 + 6 * u
    roots = real_roots(m)
    sqrt53 = [RealAlgebraic(fmpz_poly([-5, 0, 3]), lo, hi) for lo, hi in ((-2, -1), (1, 2))]
    tangent_v = [RealAlgebraic(fmpz_poly([-845, 0, 27]), lo, hi) for lo, hi in ((-6, -5), (5, 6))]
    # r < 0 is touched at u = +sqrt(5/3), v = -(13/3) sqrt(5/3); r > 0 symmetrically.
    tangent = [[{"u": sqrt53[1], "v": tangent_v[0]}], [{"u": sqrt53[0], "v": tangent_v[1]}]]
    assert solve_on_lines(u + v, RING.constant(1), cubic, UV, "x", m, roots) is None
    lines = solve_on_lines(u + v, RING.constant(1), cubic, UV, "x", m, roots, tangent=tangent)
    for line, known, sign in zip(lines, tangent, (-1, 1), strict=True):
        assert len(line) == 2
        (touch,) = [s for s in line if s.multiplicity == 0]
        (cross,) = [s for s in line if s.multiplicity == 1]
        assert touch.values["u"] is known[0]["u"] and touch.values["v"] is known[0]["v"]
        # The crossing: u = 2·sqrt(5/3)·sign, a root of 3u² - 20.
        ends = sorted((2 * sign, 3 * sign))
        assert cross.values["u"] == RealAlgebraic(fmpz_poly([-20, 0, 3]), *ends)
        for name, (lo, hi) in touch.box.items():
            assert lo < touch.values[name] < hi
    # A tangent solution whose box is of no interest is dropped like the others.
    far = solve_on_lines(u + v, RING.constant(1), cubic, UV, "x", m, roots, tangent=tangent,
                         outside=lambda ub, vb: bool(vb > 3))
    assert [len(line) for line in far] == [2, 1]
    assert far[1][0].multiplicity == 1


# Two concentric circles of radii 1 and 1/2 in their half-angle parameters u, v: x is the
# sum of their x, and g = 0 where their tangents are parallel (u = v, or uv = -1: opposite
# points).
CIRCLES_NUM = 2 * (1 - u**2) * (1 + v**2) + (1 - v**2) * (1 + u**2)
CIRCLES_DEN = 2 * (1 + u**2) * (1 + v**2)
CIRCLES_G = (u - v) * (1 + u * v)


def test_the_circles_points_at_infinity_are_divided_out():
    # Both eliminants have the factor 1 + t² (the points t = ±i at infinity of the
    # circles) on every line, doubled: without it the line x = 3/2, through the vertical
    # tangent (u, v) = (0, 0) (a known double solution) and no other, is solved line by line.
    m = fmpz_poly([-3, 2])
    zero = RealAlgebraic.from_rational(0)
    (line,) = solve_on_lines(CIRCLES_NUM, CIRCLES_DEN, CIRCLES_G, UV, "x", m, real_roots(m),
                             tangent=[[{"u": zero, "v": zero}]])
    assert [(s.values["u"], s.values["v"], s.multiplicity) for s in line] == [(0, 0, 0)]


def test_only_factors_without_real_roots_are_divided_out():
    # (t² - 2)(1 + t²)(t - x): 1 + t² goes, t² - 2 (real roots on every line) stays.
    t2 = fmpz_poly([-2, 0, 1]) * fmpz_poly([1, 0, 1])
    product = [fmpz_poly([0, -c]) + fmpz_poly([b]) for c, b in zip(
        [*t2.coeffs(), 0], [0, *t2.coeffs()], strict=True)]
    assert _without_nonreal_factors(product) == [fmpz_poly([0, 2]), fmpz_poly([-2]),
                                                 fmpz_poly([0, -1]), fmpz_poly([1])]


def test_two_solutions_with_one_coordinate_step_aside_at_once():
    # On x = 0 the solutions (1, ±1) share u = 1 and (-1, ±1) u = -1: double roots of the
    # eliminant that no tangent explains, seen exactly (m divides its discriminant); the
    # composed system finds the four.
    m = fmpz_poly([0, 1])
    family = _LineFamily(CIRCLES_NUM, CIRCLES_DEN, CIRCLES_G, UV, "x", m, 4096)
    assert family.keeps_degree and family.multiple_on_lines
    assert solve_on_lines(CIRCLES_NUM, CIRCLES_DEN, CIRCLES_G, UV, "x", m,
                          real_roots(m)) is None
    exact = solve_2d(_composed(m, CIRCLES_NUM, CIRCLES_DEN), CIRCLES_G, UV)
    assert sorted((s.values["u"], s.values["v"]) for s in exact) == [
        (-1, -1), (-1, 1), (1, -1), (1, 1)]
    # Off those lines the roots are simple.
    other = fmpz_poly([-1, 4])
    assert not _LineFamily(CIRCLES_NUM, CIRCLES_DEN, CIRCLES_G, UV, "x", other,
                           4096).multiple_on_lines
