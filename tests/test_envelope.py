"""Characteristic points of the envelope (paper §5, Examples 2 and 3).

Every expected value below is the paper's (or a closed form derived from first principles
in the test); the library's certified enclosures must contain it. The star (unit circle ⊕
(t, t⁴)) is computed once per module (tests/conftest.py).
"""

from __future__ import annotations

from collections import Counter

import mpmath
import pytest
from flint import arb, fmpq, fmpq_poly, fmpz_poly

from minkowski_exact.algebra.polys import (
    arb_to_fmpq_interval,
    irreducible_factors,
    substitute,
    to_fmpz_poly,
)
from minkowski_exact.algebra.real_algebraic import RealAlgebraic, real_roots
from minkowski_exact.analysis import minkowski_sum
from minkowski_exact.curves import Curve
from minkowski_exact.envelope import KIND_ORDER, Envelope, parse_window
from minkowski_exact.envelope.fibers import Fibers, compose_x
from minkowski_exact.errors import NonGenericError, WindowError
from minkowski_exact.serialize import point_json
from tests.cases import CIRCLE, STAR_A, STAR_B, STAR_WINDOW, q, refined_ball

# Eq. (11) times 256: 256y³ − 256y² − 288y + 283.
EQ11 = fmpz_poly([283, -288, -256, 256])
# On-axis self-intersections: 16t⁶ − 16t⁴ + 1 = 0.
ON_AXIS_T = fmpz_poly([1, 0, 0, 0, -16, 0, 16])
# Cusps: the real factor 4096t¹⁸ + 768t¹² + 48t⁶ − 144t⁴ + 1 of the eliminant.
CUSP_T = fmpz_poly([1, 0, 0, 0, -144, 0, 48] + [0] * 5 + [768] + [0] * 5 + [4096])


# -- helpers ------------------------------------------------------------------------------


def rounds_to(ball: arb, text: str) -> bool:
    """Whether every number in ``ball`` rounds to the decimal ``text`` (at its accuracy)."""
    digits = len(text.split(".")[1]) if "." in text else 0
    half = fmpq(1, 2 * 10**digits)
    value = q(text)
    lo, hi = arb_to_fmpq_interval(ball)
    return value - half <= lo and hi <= value + half


def theta_ball(u: RealAlgebraic) -> arb:
    """θ = 2·atan(s) for the circle's rational parameter s = tan(θ/2)."""
    return 2 * refined_ball(u, 80).atan()


def sorted_t(point) -> list[RealAlgebraic]:
    return sorted((pre.v for pre in point.preimages), key=float)


def of_kind(points, kind: str) -> list:
    return [p for p in points if p.kind == kind]


def near(points, x: str, y: str):
    """The unique record whose x and y round to the given decimals."""
    hits = [p for p in points if rounds_to(p.x, x) and rounds_to(p.y, y)]
    assert len(hits) == 1, f"expected one point at ({x}, {y}), got {hits}"
    return hits[0]


def decimal_interval(pair: list[str]) -> tuple[fmpq, fmpq]:
    lo, hi = (q(s) for s in pair)
    assert lo <= hi
    return lo, hi


# -- fixtures -----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def star_points(star):
    return star.characteristic_points()


@pytest.fixture(scope="module")
def ellipse_sum():
    return minkowski_sum(Curve.ellipse(2, 1), Curve.circle(fmpq(3, 4)))


# -- 1. Paper Example 3 -------------------------------------------------------------------


def test_star_has_thirteen_points_of_the_right_kinds(star_points):
    assert len(star_points) == 13
    kinds = Counter(p.kind for p in star_points)
    assert kinds == {"self_intersection": 6, "cusp": 4, "turning_horizontal": 1, "border": 2}
    for p in star_points:
        assert p.kind in KIND_ORDER
        if p.kind == "turning_horizontal":
            assert p.also == ("inflection",)
        else:
            assert p.also == ()
        assert len(p.preimages) == (2 if p.kind == "self_intersection" else 1)
        for pre in p.preimages:
            assert not pre.chart_a.at_infinity and not pre.chart_b.at_infinity


@pytest.mark.parametrize(
    ("y", "t", "theta"),
    [("0.9267", "0.5463", "0.9928"), ("1.1295", "0.9630", "0.2730")],
)
def test_star_on_axis_self_intersections(star_points, y, t, theta):
    p = near(star_points, "0.0000", y)
    assert p.kind == "self_intersection"
    assert p.x.contains(0)
    assert p.x_exact is not None and p.x_exact == 0
    assert len(p.preimages) == 2
    t_neg, t_pos = sorted_t(p)
    assert rounds_to(refined_ball(t_neg, 80), "-" + t)
    assert rounds_to(refined_ball(t_pos, 80), t)
    assert t_neg == -t_pos  # mirror pair, exactly
    for pre in p.preimages:
        assert pre.v.sign_at(ON_AXIS_T) == 0  # exact root of 16t⁶ − 16t⁴ + 1
        # The paper's θ = ∓0.9928 / ∓0.2730 is the circle angle paired with t < 0; the
        # mirror preimage (t > 0) has θ = π − that angle (x = cos θ + t = 0 forces it).
        th = theta_ball(pre.u)
        if float(pre.v) < 0:
            assert rounds_to(th, theta)
        else:
            assert rounds_to(arb.pi() - th, theta)


@pytest.mark.parametrize(
    ("x", "y", "t1", "t2"),
    [
        ("0.0393", "1.0000", "-0.9097", "0.0396"),
        ("-0.0393", "1.0000", "0.9097", "-0.0396"),
        ("0.0540", "0.9575", "-0.8877", "0.4990"),
        ("-0.0540", "0.9575", "0.8877", "-0.4990"),
    ],
)
def test_star_off_axis_self_intersections(star_points, x, y, t1, t2):
    p = near(star_points, x, y)
    assert p.kind == "self_intersection"
    assert len(p.preimages) == 2
    ts = [refined_ball(pre.v, 80) for pre in p.preimages]
    assert sorted(rounds_to(b, t) for b in ts for t in (t1, t2)) == [False, False, True, True]
    assert any(rounds_to(b, t1) for b in ts) and any(rounds_to(b, t2) for b in ts)


def test_star_self_intersection_preimages_map_to_the_point(star, star_points):
    for p in of_kind(star_points, "self_intersection"):
        (x1, y1), (x2, y2) = (star.envelope.point_ball(pre, 128) for pre in p.preimages)
        assert (x1 - x2).contains(0) and (y1 - y2).contains(0)
        assert x1.rad() < 1e-30 and y1.rad() < 1e-30
        assert p.x.overlaps(x1) and p.y.overlaps(y1)
        assert not p.preimages[0].same_as(p.preimages[1])
        assert p.preimages[0].v != p.preimages[1].v


def test_star_cusps(star_points):
    cusps = of_kind(star_points, "cusp")
    assert len(cusps) == 4
    ts = [refined_ball(c.preimages[0].v, 80) for c in cusps]
    for expected in ("0.2908", "-0.2908", "0.7317", "-0.7317"):
        assert sum(rounds_to(b, expected) for b in ts) == 1, expected
    for c in cusps:
        assert c.preimages[0].v.sign_at(CUSP_T) == 0  # exact root of the paper's factor


def test_star_turning_point(star_points):
    (p,) = of_kind(star_points, "turning_horizontal")
    assert p.also == ("inflection",)
    assert p.x.contains(0) and p.y.contains(1)
    assert rounds_to(p.x, "0.0000") and rounds_to(p.y, "1.0000")
    (pre,) = p.preimages
    assert pre.u == 1  # s = tan(π/4): θ = π/2
    assert pre.v == 0  # t = 0, a flat point of (t, t⁴)


def test_star_border_points(star_points):
    borders = of_kind(star_points, "border")
    assert len(borders) == 2
    for x in ("0.0317", "-0.0317"):
        p = near(borders, x, "1.25")
        assert p.y.contains(q("5/4"))
        assert rounds_to(p.y, "1.2500")


def test_star_json_enclosures(star, star_points):
    tiny = fmpq(1, 10**12)
    for p in star_points:
        record = point_json(p, 12)
        assert record["kind"] == p.kind
        assert record.get("also", []) == list(p.also)
        for pre in p.preimages:
            xb, yb = star.envelope.point_ball(pre, 128)
            for key, ball in (("x", xb), ("y", yb)):
                lo, hi = decimal_interval(record[key])
                assert hi - lo < tiny
                blo, bhi = arb_to_fmpq_interval(ball)
                assert lo <= blo and bhi <= hi, (key, record[key], ball)
        assert len(record["params"]) == len(p.preimages)
        for row, pre in zip(record["params"], p.preimages, strict=True):
            assert len(row) == 4
            u_lo, u_hi = decimal_interval(row[:2])
            v_lo, v_hi = decimal_interval(row[2:])
            assert u_hi - u_lo < tiny and v_hi - v_lo < tiny
            assert u_lo <= pre.u <= u_hi
            assert v_lo <= pre.v <= v_hi


# -- 2. Eq. (11) ------------------------------------------------------------------------


def test_on_axis_self_intersections_are_exact_roots_of_eq11(star, star_points):
    f0 = to_fmpz_poly(substitute(star.implicit_equation(), "x", 0))
    f0_roots = real_roots(f0)
    eq11_roots = real_roots(EQ11)
    assert len(eq11_roots) == 3
    assert eq11_roots[0] < 0 < eq11_roots[1] < eq11_roots[2]
    y0, y2 = eq11_roots[1], eq11_roots[2]
    on_axis = sorted(
        (p for p in of_kind(star_points, "self_intersection") if p.x_exact == 0),
        key=lambda p: float(p.y.mid()),
    )
    assert len(on_axis) == 2
    for p, expected in zip(on_axis, (y0, y2), strict=True):
        _, yb = star.envelope.point_ball(p.preimages[0], 128)
        hits = [r for r in f0_roots if r.to_arb().overlaps(yb)]
        bits = 64
        while len(hits) > 1:
            for r in hits:
                r.refine_bits(bits)
            hits = [r for r in hits if r.to_arb().overlaps(yb)]
            bits *= 2
        assert len(hits) == 1
        y_exact = hits[0]
        assert y_exact == expected  # exact equality of algebraic numbers
        assert y_exact.sign_at(EQ11) == 0


def test_eq11_divides_the_implicit_equation_data(star):
    f = star.implicit_equation()
    f0 = to_fmpz_poly(substitute(f, "x", 0))
    # The nodes on x = 0 (and the isolated point) are singular: double roots of F(0, y).
    assert f0 % (EQ11 * EQ11) == 0
    eq11_y = f.context().from_dict(
        {(0, k, 0, 0): int(c) for k, c in enumerate(EQ11.coeffs())}
    )
    factors = [g for g, _ in irreducible_factors(f.discriminant("x"))]
    assert any(g == eq11_y for g in factors)


# -- 3. The isolated point of F is not on Γ ---------------------------------------------


def test_tall_window_has_lower_turning_point_but_not_the_isolated_point():
    s = minkowski_sum(STAR_A, STAR_B, ("-1/4", "1/4", "-5/4", "5/4"))
    pts = s.characteristic_points()
    lower = [p for p in pts if p.kind == "turning_horizontal" and p.y.contains(-1)]
    assert len(lower) == 1
    assert lower[0].x.contains(0)
    assert lower[0].preimages[0].u == -1 and lower[0].preimages[0].v == 0
    # F vanishes at (0, y*) with y* the negative root of eq. (11) ...
    y_star = real_roots(EQ11)[0]
    assert rounds_to(refined_ball(y_star, 80), "-1.056173")
    f0 = to_fmpz_poly(substitute(s.implicit_equation(), "x", 0))
    assert y_star.sign_at(f0) == 0
    # ... but it has no real preimage, so no characteristic point is reported near it.
    for p in pts:
        assert not (abs(float(p.x.mid())) < 0.01 and abs(float(p.y.mid()) + 1.056173) < 0.01)
    # The upper window's thirteen points are all still there.
    kinds = Counter(p.kind for p in pts if p.y > arb(q("3/4")))
    assert kinds == {"self_intersection": 6, "cusp": 4, "turning_horizontal": 1, "border": 2}


# -- 4. Paper Example 2: two circles ------------------------------------------------------


def test_two_circles_example2():
    env = Envelope(Curve.circle(1), Curve.circle(fmpq(1, 2)))
    pts = env.characteristic_points()
    assert len(pts) == 8
    kinds = Counter(p.kind for p in pts)
    assert kinds == {"turning_horizontal": 4, "turning_vertical": 4}
    expected = {
        "turning_horizontal": [(0, q("3/2")), (0, q("-3/2")), (0, q("1/2")), (0, q("-1/2"))],
        "turning_vertical": [(q("3/2"), 0), (q("-3/2"), 0), (q("1/2"), 0), (q("-1/2"), 0)],
    }
    for kind, coords in expected.items():
        for x, y in coords:
            hits = [p for p in pts if p.kind == kind and p.x.contains(x) and p.y.contains(y)]
            assert len(hits) == 1, (kind, x, y)
            if x < 0:  # the unit circle's θ = π is its chart's point at infinity
                assert any(
                    pre.chart_a.at_infinity or pre.chart_b.at_infinity
                    for pre in hits[0].preimages
                )
    for p in pts:
        assert p.also == ()
        assert len(p.preimages) == 1


# -- 5. Ellipse ⊕ circle: cusps of the inner offset ------------------------------------


def test_ellipse_circle_cusps_lie_on_the_evolute(ellipse_sum):
    """Ellipse (2cos θ, sin θ) ⊕ circle of radius r = 3/4, with b²/a = 1/2 < r < a²/b = 4.

    The inner offset has a cusp where ρ(θ) = (4 sin²θ + cos²θ)^{3/2}/2 = r, at the centre
    of curvature α(θ) + r·n_inner(θ), i.e. on the evolute (3/2 cos³θ, −3 sin³θ).
    (r = 1 = b would be non-generic, see below.)
    """
    pts = ellipse_sum.characteristic_points()
    cusps = of_kind(pts, "cusp")
    assert len(cusps) == 4
    tol = mpmath.mpf(10) ** -40
    with mpmath.workdps(50):
        rm = mpmath.mpf(3) / 4
        theta0 = mpmath.findroot(
            lambda th: (4 * mpmath.sin(th) ** 2 + mpmath.cos(th) ** 2) ** 3 - (2 * rm) ** 2,
            0.3,
        )
        expected = []
        for th in (theta0, -theta0, mpmath.pi - theta0, mpmath.pi + theta0):
            c, sn = mpmath.cos(th), mpmath.sin(th)
            speed = mpmath.sqrt(c**2 + 4 * sn**2)
            px, py = 2 * c - rm * c / speed, sn - rm * 2 * sn / speed  # α + r·n_inner
            assert abs(px - mpmath.mpf(3) / 2 * c**3) < tol
            assert abs(py + 3 * sn**3) < tol
            expected.append((px, py))

        def inside(ball: arb, value) -> bool:
            lo, hi = arb_to_fmpq_interval(ball)
            lo_m, hi_m = (mpmath.mpf(int(e.p)) / int(e.q) for e in (lo, hi))
            return lo_m - tol <= value <= hi_m + tol

        # ρ(θ) = r exactly, in the ellipse chart s = tan(θ/2) (the ellipse is the first
        # argument, so its parameter is u): (16s² + (1 − s²)²)³ = (2r)²(1 + s²)⁶.
        s = fmpz_poly([0, 1])
        rho_eq = 4 * (16 * s**2 + (1 - s**2) ** 2) ** 3 - 9 * (1 + s**2) ** 6
        matched = set()
        for cusp in cusps:
            (pre,) = cusp.preimages
            assert pre.u.sign_at(rho_eq) == 0
            xb, yb = ellipse_sum.envelope.point_ball(pre, 160)
            assert xb.rad() < 1e-42 and yb.rad() < 1e-42
            hits = [i for i, (px, py) in enumerate(expected) if inside(xb, px) and inside(yb, py)]
            assert len(hits) == 1, (cusp, hits)
            matched.add(hits[0])
    assert matched == {0, 1, 2, 3}


def test_ellipse_circle_other_points(ellipse_sum):
    pts = ellipse_sum.characteristic_points()
    assert Counter(p.kind for p in pts) == {
        "cusp": 4, "self_intersection": 2, "turning_horizontal": 4, "turning_vertical": 4,
    }
    # Turning points: (0, ±(1 ± 3/4)) and (±(2 ± 3/4), 0).
    for y in ("7/4", "1/4", "-1/4", "-7/4"):
        (p,) = [p for p in pts if p.kind == "turning_horizontal" and p.y.contains(q(y))]
        assert p.x.contains(0)
    at_inf = {}
    for x in ("11/4", "5/4", "-5/4", "-11/4"):
        (p,) = [p for p in pts if p.kind == "turning_vertical" and p.x.contains(q(x))]
        assert p.y.contains(0)
        (pre,) = p.preimages
        at_inf[x] = (pre.chart_a.at_infinity, pre.chart_b.at_infinity)
    # θ = π (leftmost points) is each closed curve's chart point at infinity.
    assert at_inf == {
        "11/4": (False, False), "5/4": (False, True),
        "-5/4": (True, False), "-11/4": (True, True),
    }
    # Swallowtail self-intersections on y = 0: 1 + 3 sin²θ = (2r)², x = (3/2) cos θ = ±√21/4.
    sqrt21_4 = RealAlgebraic(fmpz_poly([-21, 0, 16]), 1, 2)
    sis = sorted(of_kind(pts, "self_intersection"), key=lambda p: float(p.x.mid()))
    for p, sign in zip(sis, (-1, 1), strict=True):
        assert p.y.contains(0)
        assert len(p.preimages) == 2
        assert p.x_exact is not None
        assert p.x_exact == (sqrt21_4 if sign > 0 else -sqrt21_4)


def test_ellipse_with_circle_of_radius_b_is_non_generic():
    # r = b = 1: the inner offset's top and bottom points both sit at the origin with
    # horizontal tangents — a tangential self-contact, which must be refused.
    with pytest.raises(NonGenericError):
        minkowski_sum(Curve.ellipse(2, 1), Curve.circle(1)).characteristic_points()


# -- 6. Bad windows -----------------------------------------------------------------------


def test_bad_windows():
    with pytest.raises(WindowError):
        parse_window(("1", "0", "0", "1"))
    with pytest.raises(WindowError):
        parse_window(("0", "1", "0"))
    with pytest.raises(WindowError):
        parse_window(("0", "1", "one", "2"))
    assert parse_window(["-1/4", "1/4", "0.75", "5/4"]) == (
        q("-1/4"), q("1/4"), q("3/4"), q("5/4"),
    )
    assert parse_window(None) is None


def test_unbounded_envelope_needs_a_window():
    with pytest.raises(WindowError):
        minkowski_sum("t, t**2", CIRCLE)


# -- 7. Lemma 1: translation invariance -------------------------------------------------


def test_translating_the_circle_translates_the_points(star_points):
    shift = fmpq(1, 3)
    xmin, xmax, ymin, ymax = (q(w) for w in STAR_WINDOW)
    moved = minkowski_sum(Curve.circle(1, (shift, 0)), STAR_B,
                          (xmin + shift, xmax + shift, ymin, ymax))
    pts = moved.characteristic_points()
    assert len(pts) == 13
    assert Counter(p.kind for p in pts) == Counter(p.kind for p in star_points)
    assert Counter(p.also for p in pts) == Counter(p.also for p in star_points)
    unmatched = list(pts)
    for p in star_points:
        hits = [
            m for m in unmatched
            if m.kind == p.kind
            and (m.x - p.x - arb(shift)).contains(0)
            and (m.y - p.y).contains(0)
        ]
        assert len(hits) == 1, p
        m = hits[0]
        unmatched.remove(m)
        # J(u, v) is translation invariant: the generating parameters are the same numbers.
        assert len(m.preimages) == len(p.preimages)
        for pre in p.preimages:
            assert any(pre.u == n.u and pre.v == n.v for n in m.preimages)
        # Candidate lines move too: x_exact' is a root of m(x − 1/3), m the original's poly.
        assert (p.x_exact is None) == (m.x_exact is None)
        if p.x_exact is not None:
            moved_poly = fmpq_poly(p.x_exact.poly.coeffs())(fmpq_poly([-shift, 1]))
            assert m.x_exact.sign_at(moved_poly) == 0
            assert (m.x_exact.to_arb() - p.x_exact.to_arb() - arb(shift)).contains(0)
            if p.x_exact == 0:
                assert m.x_exact == shift
    assert not unmatched


def test_implicit_equation_is_the_same_squarefree_curve_in_both_orders(star):
    """Regression: two witnesses of one factor were both kept, so F came out squared in the
    order (t, t⁴) ⊕ circle and its discriminant vanished identically."""
    other = minkowski_sum(STAR_B, STAR_A, STAR_WINDOW)
    f = star.implicit_equation()
    assert other.implicit_equation() == f
    assert f.gcd(f.derivative("y")).is_constant()
    assert f.degrees()[:2] == (14, 8)


def test_trig_curve_whose_jacobian_carries_the_half_angle_denominator():
    """Regression: for trig curves J(u, v) has the factor 1 + u² (no real zero), which the
    zero-curvature condition shares; the pair was refused as 'not zero-dimensional'."""
    s = minkowski_sum("cos(t) + 1/5*cos(2*t), sin(t) - 1/5*sin(2*t)", Curve.circle(fmpq(1, 4)))
    kinds = Counter(p.kind for p in s.characteristic_points())
    # Three-fold symmetric: the inner offset has three swallowtails (two cusps and one
    # self-intersection each); two horizontal and two vertical turning points per side.
    assert kinds == {"cusp": 6, "self_intersection": 3, "turning_horizontal": 4,
                     "turning_vertical": 4}
    degrees = sorted(f.degree for f in s.faces())
    assert degrees == [0, 0, 0, 2, 4, 4, 4]


@pytest.mark.parametrize(("a", "b", "window"), [
    (STAR_A, STAR_B, STAR_WINDOW),                                      # the star
    (CIRCLE, "t, t**5", ("-1/2", "1/2", "-3/2", "3/2")),                # power_5
    (CIRCLE, "t, t**3 - t/2", ("-3/2", "3/2", "-2", "2")),
    ("2*cos(t), sin(t)", "cos(t)/2 + cos(2*t)/5, sin(t)/2 - sin(2*t)/5", None),
])
def test_line_by_line_fibers_equal_the_composed_systems(monkeypatch, a, b, window):
    # Independent recount: the fibers of every candidate line, solved line by line
    # (algebra.parametric) and by the composed systems {D^d m(Nx/D), J} (solve_2d), hold
    # exactly the same generating pairs, point by point.
    def fibers(s):
        env = s.envelope
        return [[sorted(group, key=lambda p: p.u.lo) for group in
                 sorted(env.fiber_at(r).points, key=lambda g: env.point_ball(g[0])[1].mid())]
                for factor in env.lines.candidates for r in factor.roots]

    fast = minkowski_sum(a, b, window=window)
    assert any(pre.u.is_implicit for line in fibers(fast) for g in line
               for pre in g), "the line-by-line solver was not used"
    monkeypatch.setattr(Fibers, "line_by_line", lambda self, *args: None)
    exact = minkowski_sum(a, b, window=window)
    for line_fast, line_exact in zip(fibers(fast), fibers(exact), strict=True):
        assert len(line_fast) == len(line_exact)
        for g_fast, g_exact in zip(line_fast, line_exact, strict=True):
            assert len(g_fast) == len(g_exact)
            for pair_fast, pair_exact in zip(g_fast, g_exact, strict=True):
                assert pair_fast.same_as(pair_exact)  # exact equality of both parameters


@pytest.mark.parametrize(("a", "b"), [(CIRCLE, "cos(t)/2, sin(t)/2"),
                                      ("2*cos(t), sin(t)", "cos(t)/3, sin(t)/2 + sin(2*t)/5")])
def test_fibers_at_infinity_skipped_only_when_empty(a, b):
    # The gcd test at s = 0 against the composed system it replaces, on every candidate
    # line and chart at infinity (two closed curves have points there on candidate lines).
    env = minkowski_sum(a, b).envelope
    skipped = kept = 0
    for factor in env.lines.candidates:
        m = factor.polynomial
        for ca, cb in env.pieces.pieces:
            if not (ca.at_infinity or cb.at_infinity):
                continue
            nx, _, den = env.map(ca, cb)
            found = env.solve(compose_x(m, nx, den), env.jacobian(ca, cb), ca, cb,
                              known=env.fibers.critical_pairs_on(m))
            if env.fibers.empty_at_infinity(m, ca, cb):
                skipped += 1
                assert found == []
            else:
                kept += 1
    assert skipped > 0 and kept > 0


@pytest.mark.parametrize("a, b, window, skips", [
    (STAR_A, STAR_B, STAR_WINDOW, False),  # through the star: unbounded pieces, no boxes
    ("polygon(0 0, 3 0, 1 2)", "cos(t)/3, sin(t)/3", None, True),  # the default window
    ("polygon(0 0, 3 0, 1 2)", "cos(t)/3, sin(t)/3", ("-1", "1", "-1", "1"), True),
])
def test_sides_clear_of_a_piece_are_not_solved_and_lose_no_border_point(
        monkeypatch, a, b, window, skips):
    """A window side whose half-plane holds a piece's envelope boxes strictly is not
    solved for the piece's border points (SweepWindow.clear_of_side): the points are
    those of solving every side, with a window through the sum as with the default
    one, and sides are skipped where the pieces have boxes."""
    from minkowski_exact.envelope.window import SweepWindow

    def points(skip: bool):
        if not skip:
            monkeypatch.setattr(SweepWindow, "clear_of_side", lambda self, side, box: False)
        s = minkowski_sum(a, b, window=parse_window(window) if window else None)
        found = [(p.kind, str(p.x), str(p.y)) for p in s.characteristic_points()]
        monkeypatch.undo()
        return sorted(found), s.envelope

    skipped, env = points(skip=True)
    assert skipped == points(skip=False)[0]
    sides = [(side, box) for ca, cb in env.pieces.pieces
             for side in ("left", "right", "bottom", "top")
             for box in (env.pieces.envelope_boxes(ca, cb) or [])]
    assert any(env.window.clear_of_side(side, box) for side, box in sides) == skips
    assert any(p[0] == "border" for p in skipped) == (window is not None)


def _points_and_lines(monkeypatch, a, b, filled: bool, window, every_root: bool):
    """The characteristic points (kind, x, y), the faces' sizes and the number of
    candidate lines searched for self-intersections, with the candidate roots that no
    piece reaches left out or (``every_root``) searched as before."""
    from minkowski_exact.envelope.lines import CandidateLines

    if every_root:
        monkeypatch.setattr(CandidateLines, "_reached", lambda self, root, factor: True)
    s = minkowski_sum(a, b, filled=filled, window=parse_window(window) if window else None)
    found = sorted((p.kind, str(p.x), str(p.y)) for p in s.characteristic_points())
    faces = sorted(len(f) for f in s.sweep.faces)
    monkeypatch.undo()
    lines = s.envelope.lines
    return found, faces, sum(len(lines.reached_roots(f)) for f in range(len(lines.candidates)))


@pytest.mark.parametrize("a, b, filled, window, fewer", [
    ("polygon(0 0, 4 0, 4 1, 1 1, 1 3, 0 3)", "cos(t)/2, sin(t)/2", True, None, True),
    ("polygon(0 0, 5 1, 2 2, 4 5, 0 3)", "polygon(0 0, 2 1, 1 2)", True, None, False),
    ("polygon(0 0, 5 1, 2 2, 4 5, 0 3)", "cos(t)/3, sin(t)/3", False, None, True),
    (STAR_A, STAR_B, False, STAR_WINDOW, False),  # unbounded pieces: every root kept
    ("2*cos(t), sin(t)", "cos(t)/2, sin(t)/3", False, None, False),
])
def test_candidate_roots_no_piece_reaches_are_left_out_and_nothing_is_lost(
        monkeypatch, a, b, filled, window, fewer):
    """A root of D is searched for self-intersections only where the pieces of one of
    its parts (the factor's discriminant, or the resultant of two factors) all have a
    box over it (CandidateLines.reached_roots): the characteristic points and the faces
    are those of searching every root, and sums of many pieces search fewer lines."""
    lean = _points_and_lines(monkeypatch, a, b, filled, window, every_root=False)
    every = _points_and_lines(monkeypatch, a, b, filled, window, every_root=True)
    assert lean[:2] == every[:2]
    assert lean[2] < every[2] if fewer else lean[2] == every[2]


@pytest.mark.parametrize("polygon, radius", [
    ([(4, 6), (6, 8), (0, 9), (5, 2), (4, 1), (11, 3)], "1/2"),
    ([(0, 0), (1, 1), (8, 0), (3, 4), (1, 2)], "1/2"),
    ([(3, 1), (8, 6), (4, 8), (3, 4), (1, 2)], "1/2"),
])
def test_regression_sweep_line_on_an_unreached_root_of_a_candidate_factor(polygon, radius):
    """A sweep line (the x of a joint) on a root of a candidate factor of D that no
    piece of the factor's origin reaches: once read the factor's solutions indexed among
    its reached roots (InternalConsistencyError "strip 10: 5 arcs leave the left line,
    2 reach the right one", or an IndexError), and a fresh fiber there could not tell
    the root from its twin (NonGenericError, a turned frame). Now the filled polygon ⊕
    disk stays in the user's frame, every critical line's fiber is found again, and the
    area is pyclipper's within its error bound."""
    from fractions import Fraction

    from tests.random_shapes import clipper_filled_offset
    from tests.test_shapes import polygon_spec

    s = minkowski_sum(polygon_spec(polygon), f"{radius}*cos(t), {radius}*sin(t)",
                      filled=True)
    region = s.region(1e-7)
    assert s.frame.is_identity
    for line in s.sweep.lines:
        s.envelope.fiber_at(line)
    edges = [[(Fraction(x0), Fraction(y0)), (Fraction(x1), Fraction(y1))]
             for (x0, y0), (x1, y1) in zip(polygon, polygon[1:] + polygon[:1], strict=True)]
    area, outer, holes, bound = clipper_filled_offset(edges, Fraction(radius))
    assert abs(region.area - area) <= bound + 1e-5
    assert (outer, holes) == (1, len(region.interiors))
