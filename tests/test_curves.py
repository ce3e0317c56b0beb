"""Tests of minkowski_exact.curves: exact forms, domains, curvature, regularity, parsing."""

from __future__ import annotations

import re
from fractions import Fraction

import pytest
import sympy
from flint import arb, fmpq, fmpq_poly

from minkowski_exact.curves import Curve, Domain, to_fmpq
from minkowski_exact.errors import CurveSpecError, RegularityError
from tests.cases import rational

s, t = sympy.symbols("s t")


def same(expr: sympy.Expr, expected: sympy.Expr) -> bool:
    """Exact equality of rational functions."""
    return sympy.cancel(expr - expected) == 0


def as_expr(p: fmpq_poly, var: sympy.Symbol) -> sympy.Expr:
    return sum(
        (rational(c) * var**i for i, c in enumerate(p.coeffs())),
        sympy.Integer(0),
    )


def rational_function(num: fmpq_poly, den: fmpq_poly, var: sympy.Symbol) -> sympy.Expr:
    return as_expr(num, var) / as_expr(den, var)


# --- parsing and exact forms ---------------------------------------------------------


def test_circle_from_trig_is_exact_and_covers_t_equals_pi() -> None:
    c = Curve.parse("cos(t), sin(t)")
    x, y = c.as_sympy()
    assert same(x, (1 - s**2) / (1 + s**2)) and same(y, 2 * s / (1 + s**2))
    assert (fmpq_poly([1, 0, -1]), fmpq_poly([0, 2]), fmpq_poly([1, 0, 1])) == (c.X, c.Y, c.W)
    assert c.domain == Domain.closed() and c.is_closed and c.has_point_at_infinity
    assert c.trig and c.param == "s"
    assert c == Curve.circle()
    chart = c.chart_at_infinity()
    assert chart.domain.kind == "line"
    assert chart.point(0) == (fmpq(-1), fmpq(0))  # t = pi
    assert c.point_at_infinity() == (-1, 0)


def test_chart_at_infinity_is_the_same_curve() -> None:
    c = Curve.parse("cos(t) + 3/10*cos(2*t), sin(t) - 3/10*sin(2*t)")
    chart = c.chart_at_infinity()
    for value in (fmpq(1, 3), fmpq(-2), fmpq(5, 7)):
        assert chart.point(value) == c.point(-1 / value)
    assert c.point_at_infinity() == (fmpq(-7, 10), 0)  # cos(pi) + 3/10 cos(2 pi)


def test_trig_multiple_angles_match_the_angle_form() -> None:
    c = Curve.parse("cos(t) + 3/10*cos(2*t), sin(t) - 3/10*sin(2*t)")
    x, y = c.as_sympy()
    theta = 2 * sympy.atan(s)
    for value in (sympy.Rational(1, 2), sympy.Integer(3), sympy.Rational(-7, 5)):
        xt = sympy.cos(theta) + sympy.Rational(3, 10) * sympy.cos(2 * theta)
        yt = sympy.sin(theta) - sympy.Rational(3, 10) * sympy.sin(2 * theta)
        assert sympy.simplify(x.subs(s, value) - xt.subs(s, value)) == 0
        assert sympy.simplify(y.subs(s, value) - yt.subs(s, value)) == 0


def test_trig_arcs() -> None:
    quarter = Curve.parse("cos(t), sin(t); t in [0, pi/2]")
    assert quarter.domain == Domain.arc(0, 1)
    assert quarter.point(0) == (1, 0) and quarter.point(1) == (0, 1)
    upper = Curve.parse("cos(t), sin(t); t in [0, pi]")
    assert upper.domain == Domain.arc(-1, 1) and upper.theta_offset == sympy.pi / 2
    assert upper.point(-1) == (1, 0) and upper.point(0) == (0, 1) and upper.point(1) == (-1, 0)
    assert Curve.parse("cos(t), sin(t); t in [-pi, pi]").is_closed
    with pytest.raises(CurveSpecError, match="half-angle"):
        Curve.parse("cos(t), sin(t); t in [0, 1]")


def test_circle_and_ellipse_presets() -> None:
    c = Curve.circle(2, (1, 0))
    x, y = c.as_sympy()
    assert same(x, 1 + 2 * (1 - s**2) / (1 + s**2)) and same(y, 4 * s / (1 + s**2))
    assert c.point_at_infinity() == (-1, 0)
    e = Curve.ellipse("3/2", 1, (0, "1/2"))
    x, y = e.as_sympy()
    assert same(x, sympy.Rational(3, 2) * (1 - s**2) / (1 + s**2))
    assert same(y, sympy.Rational(1, 2) + 2 * s / (1 + s**2))
    with pytest.raises(CurveSpecError):
        Curve.circle(0)


def test_bezier_presets() -> None:
    b = Curve.bezier([(0, 0), (1, 2), (2, 0)])
    x, y = b.as_sympy()
    assert same(x, 2 * t) and same(y, 4 * t * (1 - t))
    assert b.domain == Domain.arc(0, 1) and b.is_polynomial
    quarter = Curve.rational_bezier([(1, 0), (1, 1), (0, 1)], [1, 1, 2])
    x, y = quarter.as_sympy()
    assert same(x, (1 - t**2) / (1 + t**2)) and same(y, 2 * t / (1 + t**2))
    assert quarter.point("1/2") == (fmpq(3, 5), fmpq(4, 5))


def test_polynomial_preset() -> None:
    a = Curve.polynomial([0, 1], [0, 0, 0, 0, 1])
    b = Curve.polynomial("t", "t^4")
    assert a == b == Curve.parse("t, t**4")
    assert a.domain.kind == "line" and a.degree == 4
    with pytest.raises(CurveSpecError, match="not a polynomial"):
        Curve.polynomial("t", "1/(1+t^2)")


def test_decimals_are_exact() -> None:
    c = Curve.parse("0.3*t, t")
    assert fmpq_poly([0, fmpq(3, 10)]) == c.X
    assert Curve.parse("0.1*t, 1e-2*t^2").as_sympy() == (t / 10, t**2 / 100)
    assert to_fmpq(0.1) == fmpq(1, 10) and to_fmpq(Fraction(3, 10)) == fmpq(3, 10)
    assert to_fmpq(sympy.Rational(3, 10)) == to_fmpq("3/10") == to_fmpq("0.3")


@pytest.mark.parametrize("text", ["-1/4", " 3 / 4 ", "0.75", "-.5", "+7", "1e-3", "2/0.5",
                                  "1/-2", "1_000", "1/2/3", "", "1/", "pi", "0x10", "--1"])
def test_rational_strings_read_as_sympy_reads_them(text: str) -> None:
    # to_fmpq reads strings without SymPy (start-up time); it must accept exactly what
    # sympy.Rational accepts, with the same value.
    try:
        expected = sympy.Rational(text.strip())
    except (TypeError, ValueError):
        with pytest.raises(CurveSpecError, match="not an exact rational"):
            to_fmpq(text)
    else:
        assert to_fmpq(text) == fmpq(int(expected.p), int(expected.q))


def test_domains_of_rational_curves() -> None:
    assert Curve.parse("t, t^4").domain.kind == "line"
    closed = Curve.parse("1/(1+t^2), t/(1+t^2)")
    assert closed.is_closed and closed.point_at_infinity() == (0, 0)
    assert Curve.parse("t, 1/(1+t^2)").domain.kind == "line"
    arc = Curve.parse("t, t^2; t in [-1, 1/2]")
    assert arc.domain.bounds == (fmpq(-1), fmpq(1, 2))
    with pytest.raises(CurveSpecError, match="a < b"):
        Curve.parse("t, t^2; t in [1, 0]")
    with pytest.raises(CurveSpecError, match="closed"):
        Curve.from_sympy(t, t**2, t, Domain.closed())


def test_a_domain_built_with_int_bounds_hashes_as_its_rationals() -> None:
    # Domain.__hash__ reads the bounds as fmpq: built directly with ints, it raised
    direct = Domain("arc", (0, 1))
    assert direct.bounds == (fmpq(0), fmpq(1)) and isinstance(direct.bounds[1], fmpq)
    assert hash(direct) == hash(Domain.arc(0, 1)) and direct == Domain.arc(0, 1)
    assert {direct: 1}[Domain.arc(fmpq(0), "1")] == 1



@pytest.mark.parametrize("bounds, message", [((1, 0), "a < b"), ((0, 0), "a < b"),
                                             ((0,), "two bounds"), ((0, 1, 2), "two bounds")])
def test_regression_a_domain_built_directly_checks_its_bounds(bounds, message) -> None:
    # Domain.arc checked a < b, Domain("arc", ...) did not: a reversed arc went on
    with pytest.raises(CurveSpecError, match=message):
        Domain("arc", bounds)

def test_poles_are_refused() -> None:
    with pytest.raises(CurveSpecError, match="t = 1"):
        Curve.parse("1/(t-1), t")
    with pytest.raises(CurveSpecError, match=r"t ≈ 1\.41421356"):
        Curve.parse("1/(t^2-2), t; t in [0, 3/2]")
    assert Curve.parse("1/(t^2-2), t; t in [0, 1]").point(1) == (-1, 1)
    # Endpoint poles are decided exactly.
    with pytest.raises(CurveSpecError, match="t = 1"):
        Curve.parse("1/(t-1), t; t in [0, 1]")


def test_point_and_point_arb() -> None:
    c = Curve.parse("t, t^4")
    assert c.point("1/2") == (fmpq(1, 2), fmpq(1, 16))
    x, y = c.point_arb(arb("0.5"))
    assert x.contains(fmpq(1, 2)) and y.contains(fmpq(1, 16))
    with pytest.raises(ValueError, match="outside"):
        Curve.bezier([(0, 0), (1, 1)]).point(2)


# --- derivatives and curvature -------------------------------------------------------


def test_derivatives_of_a_rational_curve() -> None:
    c = Curve.parse("1/(1+t^2), t/(1+t^2)")
    x, y = c.as_sympy()
    (dX, dY, W2), (ddX, ddY, W3) = c.derivative(), c.second_derivative()
    assert same(rational_function(dX, W2, t), sympy.diff(x, t))
    assert same(rational_function(dY, W2, t), sympy.diff(y, t))
    assert same(rational_function(ddX, W3, t), sympy.diff(x, t, 2))
    assert same(rational_function(ddY, W3, t), sympy.diff(y, t, 2))


def test_curvature_of_t_t4() -> None:
    c = Curve.parse("t, t^4")
    num, den = c.curvature_squared()
    assert same(rational_function(num, den, t), 144 * t**4 / (16 * t**6 + 1) ** 3)
    N, S = c.signed_curvature()
    assert fmpq_poly([0, 0, 12]) == N and fmpq_poly([1, 0, 0, 0, 0, 0, 16]) == S
    assert c.curvature_numerator() == fmpq_poly([0, 0, 12])


@pytest.mark.parametrize("r", [1, fmpq(3, 2)])
def test_curvature_of_circle_is_one_over_r(r: fmpq) -> None:
    num, den = Curve.circle(r, (5, -2)).curvature_squared()
    assert (num, den) == (fmpq_poly([1 / fmpq(r) ** 2]), fmpq_poly([1]))


def test_signed_curvature_sign_and_formula() -> None:
    # kappa = N / S^(3/2): +1/2 counterclockwise, -1/2 clockwise, for radius 2.
    ccw, cw = Curve.circle(2), Curve.parse("2*cos(t), -2*sin(t)")
    for curve, sign in ((ccw, 1), (cw, -1)):
        N, S = curve.signed_curvature()
        assert 4 * N * N == S**3
        assert N(0) * sign > 0 and curve.curvature_numerator()(0) * sign > 0


def test_curvature_vector_of_unit_circle_is_minus_position() -> None:
    c = Curve.circle()
    kx, ky, den = c.curvature_vector()
    assert kx * c.W == -c.X * den and ky * c.W == -c.Y * den


def test_curvature_vector_matches_definition() -> None:
    c = Curve.parse("t, t^3 - t")
    x, y = c.as_sympy()
    d1 = sympy.Matrix([sympy.diff(x, t), sympy.diff(y, t)])
    d2 = sympy.Matrix([sympy.diff(x, t, 2), sympy.diff(y, t, 2)])
    speed2 = d1.dot(d1)
    k = (d2 - d1.dot(d2) / speed2 * d1) / speed2
    kx, ky, den = c.curvature_vector()
    assert same(rational_function(kx, den, t), k[0]) and same(rational_function(ky, den, t), k[1])


def test_has_linear_component() -> None:
    assert Curve.parse("t, 2*t+1").has_linear_component()
    assert Curve.parse("3, t").has_linear_component()
    assert not Curve.parse("t, t**2").has_linear_component()
    assert not Curve.circle().has_linear_component()


# --- regularity ----------------------------------------------------------------------


def test_cusp_is_refused_with_its_parameter() -> None:
    with pytest.raises(RegularityError, match=r"alpha'\(t\) = 0 at t = 0"):
        Curve.parse("t**2, t**3")


def test_regular_curve_passes() -> None:
    Curve.parse("t, t**4").check_regular()


def test_singular_only_in_the_chart_at_infinity_is_refused() -> None:
    # Regular for every finite t, but x~(s) = s^2/(1+s^4), y~(s) = s^3/(1+s^4) at s = 0.
    spec = "t**2/(t**4+1), -t/(t**4+1)"
    with pytest.raises(RegularityError, match="t = oo"):
        Curve.parse(spec)
    # On a bounded arc the point at infinity is not part of the curve.
    Curve.parse(spec + "; t in [-1, 1]")


def test_irrational_singular_parameter_is_located() -> None:
    # x' = y' = 0 where t^2 = 2, only inside [0, 2].
    with pytest.raises(RegularityError, match=r"≈ 1\.414"):
        Curve.parse("t^3/3 - 2*t, t^3/3 - 2*t + t^5/5 - 4*t^3/3 + 4*t; t in [0, 2]")
    Curve.parse("t^3/3 - 2*t, t^3/3 - 2*t + t^5/5 - 4*t^3/3 + 4*t; t in [0, 7/5]")


def test_trig_singularity_names_the_angle() -> None:
    # x = 1 is constant and y' = cos t vanishes at ±pi/2; the lowest root is named first.
    with pytest.raises(RegularityError, match="angle t = -pi/2"):
        Curve.parse("cos(t)^2 + sin(t)^2, sin(t)")


# --- bad specifications --------------------------------------------------------------


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("sin(t**2), t", "integer multiple"),
        ("x, y", "more than one parameter"),
        ("1/0, t", "division by zero"),
        ("", "empty"),
        ("t", "two comma-separated"),
        ("sqrt(t), t", "not a rational function"),
        ("exp(t), t", "unsupported function exp"),
        ("pi*t, t", "not a rational number"),
        ("2, 3", "constant"),
        ("t, t + cos(t)", "mixes"),
        ("t, t; u in [0, 1]", "more than one parameter"),
        ("t, t; t in [0, pi]", "not a rational number"),
        ("t, (t", "cannot parse"),
        ("__import__('os'), t", "unexpected characters"),
        ("t, t; t in [0, 1]; t in [1, 2]", "more than one ';'"),
    ],
)
def test_bad_specs(spec: str, message: str) -> None:
    with pytest.raises(CurveSpecError, match=message):
        Curve.parse(spec)


def test_curve_is_hashable_and_canonical() -> None:
    a = Curve(fmpq_poly([0, 2]), fmpq_poly([2]), fmpq_poly([2]))
    b = Curve.parse("t, 1")
    assert a == b and hash(a) == hash(b) and fmpq_poly([1]) == a.W


@pytest.mark.parametrize("text", ["1/0", "0/0", "3/0.0"])
def test_rational_strings_with_a_zero_denominator_are_spec_errors(text: str) -> None:
    with pytest.raises(CurveSpecError, match="not an exact rational"):
        to_fmpq(text)


def test_polygon_specs_equal_their_piecewise_spelling():
    # Issue 31: a polygon needed one "|"-joined piece per edge on the command line.
    from minkowski_exact import PiecewiseCurve, Shape
    from minkowski_exact.curves import parse_curve

    pieces = ("t, 0; t in [0, 1] | 1, t; t in [0, 1] | 1 - t, 1; t in [0, 1] | "
              "0, 1 - t; t in [0, 1]")
    square = PiecewiseCurve.parse(pieces)
    for spec in ("polygon(0 0, 1 0, 1 1, 0 1)", " POLYGON( 0 0 ,1 0,1 1 ,0 1, 0 0 ) ",
                 "polygon(0.0 0, 1 0, 1 1, 0/3 1)"):
        assert PiecewiseCurve.parse(spec) == square
        assert parse_curve(spec) == square
        assert Shape.parse(f"{spec} & cos(t)/4 + 1/2, sin(t)/4 + 1/2").contours[0] == square
    triangle = parse_curve("polygon(-1/4 0, 1.5 0, 0 1e-1)")
    assert [p.point(0) for p in triangle.pieces] == [(fmpq(-1, 4), 0), (fmpq(3, 2), 0),
                                                      (0, fmpq(1, 10))]


@pytest.mark.parametrize("spec, message", [
    ("polygon(0 0, 1 0)", "at least three vertices"),
    ("polygon(0 0, 1, 0 1)", "vertex 2 of polygon(...) is two exact numbers"),
    ("polygon(0 0, 1 0, 1 0, 0 1)", "vertices 2 and 3 of polygon(...) are the same point"),
    ("polygon(0 0, 1e99999999 0, 0 1)", "the exponent of 1e99999999 is above 100000"),
    ("polygon(0 0, x 0, 0 1)", "x"),
])
def test_bad_polygon_specs_are_refused(spec, message):
    from minkowski_exact.curves import parse_curve

    with pytest.raises(CurveSpecError, match=re.escape(message)):
        parse_curve(spec)


def test_curve_parse_reads_a_polygon_as_its_piecewise_curve():
    from minkowski_exact import PiecewiseCurve

    triangle = PiecewiseCurve.parse("t, 0; t in [0, 1] | 1 - t, t; t in [0, 1] | "
                                    "0, 1 - t; t in [0, 1]")
    assert Curve.parse("polygon(0 0, 1 0, 0 1)") == triangle
    with pytest.raises(CurveSpecError, match="not one curve"):
        Curve.parse_one("polygon(0 0, 1 0, 0 1)")
