"""Reliability (issue 11): degenerate input is refused with a typed error or answered
correctly, never answered wrongly; resource limits hold; and a randomized cross-check
suite checks the paper's invariants on random small curves.

Every degenerate case asserts either the typed error or exact / closed-form values (the
covering degree at exact rational points, counted independently where a closed form is
known). The randomized suite (section 8: random curves ⊕ circles and ellipses; section 9:
filled sums of random simple polygons; section 10: glyph-like contours ⊕ round pens) runs
with the hypothesis profile of tests/conftest.py: ``ci`` (fixed seed, the default, a few
examples each) or ``HYPOTHESIS_PROFILE=long`` (at least 10,040 analyses in all). Random
inputs that the library refuses as non-generic are rejected (``assume(False)``) but
counted by reason (tests/tallies.py prints and writes the counts); any other exception
(``InternalConsistencyError`` above all) fails the test.
"""

from __future__ import annotations

import math
import os
import time
from collections import Counter
from fractions import Fraction

import pytest
import sympy
from flint import arb, fmpq
from hypothesis import HealthCheck, assume, example, given, settings
from hypothesis import strategies as st

from benchmarks import peers
from benchmarks.ngon_scaling import rational_ngon
from benchmarks.peers import POLYGON_BINARY
from minkowski_exact import (
    ComplexityLimitError,
    Curve,
    CurveSpecError,
    MinkowskiSumAnalysis,
    NonGenericError,
    OnEnvelopeError,
    RegularityError,
    TimeLimitError,
    WindowError,
    minkowski_sum,
    time_limit,
)
from minkowski_exact.curves import PiecewiseCurve
from minkowski_exact.envelope.pieces import is_end_copy
from minkowski_exact.limits import check_deadline
from minkowski_exact.options import MAX_CURVE_DEGREE, Options
from tests import tallies
from tests.cases import (
    CIRCLE,
    HALF_CIRCLE,
    STAR_A,
    STAR_B,
    STAR_WINDOW,
    U,
    check_euler,
    check_faces,
    count_around_circle,
    ellipse_count,
    q,
    star_count,
)
from tests.random_shapes import (
    POLYGON_SCALE,
    cgal_polygon_sum,
    clipper_filled_offset,
    clipper_polygon_sum,
    is_simple,
    make_simple,
    polygon_pairs,
)
from tests.test_axes import GLYPHS, extrema_contours, glyph_pieces, pen_count

#: Every single analysis of this file must finish well inside this (a hang fails the test).
HANG = 120


def kinds(s: MinkowskiSumAnalysis) -> Counter[str]:
    """The multiset of characteristic point kinds."""
    return Counter(p.kind for p in s.characteristic_points())


# -- 1. Two equal circles (paper Example 2, δ = d) ----------------------------------------


@pytest.mark.parametrize(
    ("a", "b", "window"),
    [
        (Curve.circle(1), Curve.circle(1), None),
        # The degenerate inner boundary (the origin) outside the window: still refused.
        (Curve.circle(1), Curve.circle(1), ("1", "3", "-1", "1")),
        # Translation does not restore genericity (Lemma 1).
        (Curve.circle(q("2/3"), (q("1/3"), q("-1/5"))), Curve.circle(q("2/3")), None),
        # Nor does an ellipse: its point reflection is itself, so α(u) + β(u + π) is constant.
        (Curve.ellipse(2, 1), Curve.ellipse(2, 1, (q("1/3"), q("1/5"))), None),
    ],
)
def test_equal_centrally_symmetric_curves_are_refused(a: Curve, b: Curve, window) -> None:
    """Equal circles: the branch θ_b = θ_a + π of J = 0 maps to one point (the inner
    boundary of the annulus degenerates to the centre), a whole arc of Γ collapsing; the
    library refuses with NonGenericError (a shared factor of the systems) instead of
    answering."""
    with time_limit(HANG), pytest.raises(NonGenericError, match=r"zero-dimensional|whole"):
        minkowski_sum(a, b, window).characteristic_points()


def test_nearly_equal_circles_are_answered_exactly() -> None:
    """Radii 1 and 999/1000 (generic): the annulus 1/1000 < |z| < 1999/1000 has degree 2,
    the hole and the outside 0, at exact points on both sides of both boundary circles;
    the points on them raise OnEnvelopeError."""
    s = minkowski_sum(Curve.circle(1), Curve.circle(q("999/1000")))
    with time_limit(HANG):
        faces = s.faces()
    assert sorted(f.degree for f in faces) == [0, 0, 0, 2]
    for x, degree in [("0", 0), ("9/10000", 0), ("11/10000", 2), ("1", 2), ("1998/1000", 2),
                      ("2", 0)]:
        assert s.degree_at((q(x), 0)) == degree
        assert s.degree_at((0, -q(x))) == degree
    for x in ("1/1000", "1999/1000"):
        with pytest.raises(OnEnvelopeError):
            s.degree_at((q(x), 0))


def test_doubly_traced_circle_is_refused() -> None:
    """(cos 2t, sin 2t) runs twice around the circle: every arc of Γ has two preimages (a
    whole arc of self-intersection), refused with NonGenericError; the degree count alone
    is still exact (4 pairs at (1, 0): two angles 2t for each of two points v)."""
    double = Curve.parse("cos(2*t), sin(2*t)")
    with time_limit(HANG), pytest.raises(NonGenericError):
        minkowski_sum(double, HALF_CIRCLE).faces()
    assert minkowski_sum(double, HALF_CIRCLE).degree_at((1, 0)) == 4


# -- 2. Straight pieces and whole arcs of parallel tangents -------------------------------


@pytest.mark.parametrize(
    ("a", "b"),
    [
        ("t, 2*t", "t, 2*t + 1"),  # two parallel straight lines
        ("t, 2*t", "3*t, 6*t - 1"),  # the same direction, another speed
        ("t**3 + t, 2*t**3 + 2*t", "t, 2*t"),  # a line traced non-uniformly
        ("t, 1", "t, t**2"),  # a constant coordinate: a horizontal line
        ("1/2, t", CIRCLE),  # a vertical line against a circle
    ],
)
def test_straight_lines_are_refused(a: str, b: str) -> None:
    """A straight line against any curve (a fortiori one of the same direction) gives
    whole arcs of parallel tangents: refused up front with NonGenericError naming the
    straight piece (polynomial and rational curves have no straight piece short of a
    line, so these are all the cases)."""
    assert Curve.parse(a).has_linear_component()
    start = time.perf_counter()
    with pytest.raises(NonGenericError, match="straight"):
        minkowski_sum(a, b, ("-1", "1", "-1", "1"))
    assert time.perf_counter() - start < 2.0


@pytest.mark.parametrize(
    ("a", "b"),
    [
        ("t, t**3", "t, t**3"),  # centrally symmetric: α(u) + α(−u) = 0 on u + v = 0
        ("t, t**2", "t, -t**2"),  # β(v) = −α(−v): k(u) + k(v) = 0 on the arc u + v = 0
        ("t, t**4", "t + 1/3, 1/5 - t**4"),  # the same, translated
        ("t, t**3", "-t, -t**3"),  # the same curve run backwards
    ],
)
def test_point_reflected_copies_are_refused(a: str, b: str) -> None:
    """β a point reflection of α: on the branch u = −v of parallel tangents the curvature
    vectors sum to zero, so a whole arc of J = 0 maps to one point: NonGenericError."""
    with time_limit(HANG), pytest.raises(NonGenericError):
        minkowski_sum(a, b, ("-1", "1", "-1", "1")).faces()


def test_parallel_inflections_are_refused() -> None:
    """(t, t³) ⊕ (t, −t³): both curves inflect at t = 0 with parallel tangents, so J = 0 is
    an isolated (tangential) point of the parameter plane: NonGenericError."""
    with time_limit(HANG), pytest.raises(NonGenericError, match="tangential"):
        minkowski_sum("t, t**3", "t, -t**3", ("-1", "1", "-1", "1")).faces()


def test_parabola_plus_itself_is_answered_exactly() -> None:
    """(t, t²) ⊕ (t, t²): parallel tangents hold on the whole diagonal u = v, but that is
    the generic envelope, the parabola y = x²/2 (u + v = x, u² + v² = y has 2 ordered real
    solutions iff 2y > x²). Degrees 2 above, 0 below, at exact points; points of the
    parabola raise OnEnvelopeError; the only turning point is (0, 0)."""
    s = minkowski_sum("t, t**2", "t, t**2", ("-1", "1", "-1", "1"))
    with time_limit(HANG):
        faces = s.faces()
    assert sorted(f.degree for f in faces[:-1]) == [0, 2]
    assert kinds(s) == {"turning_horizontal": 1, "border": 2}
    (turning,) = [p for p in s.characteristic_points() if p.kind == "turning_horizontal"]
    assert turning.x.contains(0) and turning.y.contains(0)
    for x, y in [("0", "1/2"), ("1", "1"), ("-1/2", "1/5"), ("0", "-1/2"), ("1", "1/4"),
                 ("-1/2", "1/9")]:
        expected = 2 if 2 * q(y) > q(x) ** 2 else 0
        assert s.degree_at((q(x), q(y))) == expected
    for x in ("1", "2/3", "-1/3"):
        with pytest.raises(OnEnvelopeError):
            s.degree_at((q(x), q(x) ** 2 / 2))


# -- 3. Coincident cusps and tangential self-contact ---------------------------------------


@pytest.mark.parametrize(
    ("a", "b", "r", "what"),
    [
        (2, 1, "1/2", "tangential"),  # r = b²/a: a cusp pair is born at (±3/2, 0)
        (2, 1, "4", "tangential"),  # r = a²/b: a cusp pair is born at the minor axis ends
        (2, 1, "2", "tangential self-contact"),  # r = a: inner offset touches itself at 0
        ("3/2", "1/2", "1/2", "tangential self-contact"),  # r = b, another ellipse
        ("3/2", "1/2", "3/2", "tangential self-contact"),  # r = a, another ellipse
    ],
)
def test_ellipse_offsets_at_special_radii_are_refused(a: object, b: object, r: str,
                                                      what: str) -> None:
    """Ellipse (a cos θ, b sin θ) ⊕ circle of radius r at the radii where the offset is
    not generic: r = b²/a or a²/b (the extreme radii of curvature: two cusps coincide) and
    r = a or r = b (the inner offset touches itself at the centre with a common tangent).
    (r = b = 1 for the ellipse (2, 1) is in tests/test_envelope.py.)"""
    with time_limit(HANG), pytest.raises(NonGenericError, match=what):
        minkowski_sum(Curve.ellipse(q(a), q(b)), Curve.circle(q(r))).faces()


# -- 4. A window side through a characteristic point ---------------------------------------


@pytest.mark.parametrize(
    ("a", "b", "window"),
    [
        # Left side x = 0 through the turning point (0, 1) and the self-intersections
        # (0, 0.9267...), (0, 1.1295...) of the star.
        (STAR_A, STAR_B, ("0", "1/4", "3/4", "5/4")),
        (STAR_A, STAR_B, ("0", "1/4", "-3/2", "-1/2")),  # left side through (0, -1)
        (CIRCLE, HALF_CIRCLE, ("-2", "2", "0", "2")),  # bottom through 4 vertical tangents
        (CIRCLE, HALF_CIRCLE, ("-2", "9/10", "-2", "6/5")),  # corner (9/10, 6/5) on |z| = 3/2
    ],
)
def test_window_side_through_a_characteristic_point_is_refused(a: str, b: str, window) -> None:
    """The rule: the window is never moved silently. A characteristic point (turning
    point, cusp, inflection, self-intersection) on the closed boundary of the window — a
    side or a corner — or Γ through a corner is refused with WindowError telling the user
    to move the window slightly (exit 2). Here Γ crosses the side at the point."""
    with time_limit(HANG), pytest.raises(WindowError, match="move the window"):
        minkowski_sum(a, b, window).faces()


def test_side_on_the_line_of_a_point_outside_its_extent_is_fine() -> None:
    """Only points on the side itself count: x = 3/2 carries the vertical turning point
    (3/2, 0) of the circles' sum, but the side x = 3/2, 1/4 ≤ y ≤ 1 misses it. The answer
    is the annulus: degree 2 exactly where 1/2 < |z| < 3/2, checked at every face."""
    s = minkowski_sum(CIRCLE, HALF_CIRCLE, ("1/10", "3/2", "1/4", "1"))
    with time_limit(HANG):
        faces = s.faces()
    assert kinds(s) == {"border": 4}
    assert sorted(f.degree for f in faces[:-1]) == [0, 0, 2]
    for f in faces[:-1]:
        x, y = f.sample
        r2 = x * x + y * y
        assert f.degree == (2 if fmpq(1, 4) < r2 < fmpq(9, 4) else 0)
        assert s.degree_at(f.sample) == f.degree


def test_star_window_on_the_axis_above_the_points() -> None:
    """The star's window with its left side on the axis x = 0 (which carries six
    characteristic points) but above all of them, 3/2 ≤ y ≤ 19/10: answered, and every
    face's degree equals the independent count of real v with |z − (v, v⁴)| = 1."""
    s = minkowski_sum(STAR_A, STAR_B, ("0", "1/4", "3/2", "19/10"))
    with time_limit(HANG):
        check_faces(s, star_count)
    assert kinds(s) == {"border": 2}


# -- 5. Huge and tiny coefficients ----------------------------------------------------------

ELLIPSE_POINTS = [  # (x, y) for ellipse(2, 1) ⊕ circle(3/4) and the exact degree there
    ((0, 0), 0), (("6/5", 0), 4), (("-6/5", 0), 4), ((2, 0), 2), ((3, 0), 0), ((0, 1), 2),
    ((0, "1/8"), 0), (("1/2", "-1"), 2), (("5/2", "1/2"), 2), ((3, 1), 0), (("5/2", "3/2"), 0),
]


@pytest.mark.parametrize("scale", [Fraction(1, 10**30), Fraction(1), Fraction(10**30)])
def test_scaled_ellipse_offset(scale: Fraction) -> None:
    """Ellipse(2, 1) ⊕ circle(3/4), all lengths scaled by 10^-30, 1 or 10^30: the same
    characteristic points (4 + 4 turning, 4 cusps, 2 self-intersections), the same face
    degrees, and at the scaled exact points the same degree as the unscaled independent
    count (ellipse_count)."""
    k = q(scale)
    s = minkowski_sum(Curve.ellipse(2 * k, k), Curve.circle(q("3/4") * k))
    with time_limit(HANG):
        faces = s.faces()
    assert kinds(s) == {"turning_horizontal": 4, "turning_vertical": 4, "cusp": 4,
                        "self_intersection": 2}
    assert sorted(f.degree for f in faces) == [0, 0, 0, 2, 4, 4]
    for (x, y), degree in ELLIPSE_POINTS:
        assert ellipse_count(2, 1, "3/4", (x, y)) == degree  # the unscaled closed form
        assert s.degree_at((q(x) * k, q(y) * k)) == degree


@pytest.mark.parametrize("spec", [True, False])
def test_tiny_circle_plus_unit_circle(spec: bool) -> None:
    """A circle of radius 10^-30 ⊕ the unit circle (given as a spec string with the exact
    decimal coefficient, or as a preset): the annulus 1 − 10^-30 < |z| < 1 + 10^-30 has
    degree 2 — e.g. at (1, 0) — and the points 2·10^-30 away from the unit circle 0."""
    e = fmpq(1, 10**30)
    tiny = (f"1/{10**30}*cos(t), 1/{10**30}*sin(t)" if spec else Curve.circle(e))
    s = minkowski_sum(tiny, CIRCLE)
    with time_limit(HANG):
        faces = s.faces()
    assert sorted(f.degree for f in faces) == [0, 0, 0, 2]
    assert kinds(s) == {"turning_horizontal": 4, "turning_vertical": 4}
    for x, degree in [(1, 2), (1 + e / 2, 2), (1 - e / 2, 2), (1 + 2 * e, 0), (1 - 2 * e, 0),
                      (0, 0), (2, 0)]:
        assert s.degree_at((x, 0)) == degree
        assert s.degree_at((0, x)) == degree
    for x in (1 + e, 1 - e):
        with pytest.raises(OnEnvelopeError):
            s.degree_at((x, 0))


def test_huge_circle_plus_unit_circle() -> None:
    """A circle of radius 10^30 ⊕ the unit circle: degree 2 exactly for
    10^30 − 1 < |z| < 10^30 + 1, checked at exact points on the axes."""
    big = fmpq(10**30)
    s = minkowski_sum(Curve.circle(big), CIRCLE)
    with time_limit(HANG):
        faces = s.faces()
    assert sorted(f.degree for f in faces) == [0, 0, 0, 2]
    for x, degree in [(big, 2), (big + fmpq(1, 2), 2), (big - fmpq(99, 100), 2),
                      (big + 2, 0), (big - 2, 0), (0, 0), (-big, 2)]:
        assert s.degree_at((x, 0)) == degree
        assert s.degree_at((0, x)) == degree


# -- 6. Curves of too high a degree, non-regular curves, bad specs -------------------------


@pytest.mark.parametrize(
    ("spec", "degree"),
    [("t, t**13", 13), ("t**13 + t, t**2", 13), ("t, t**13/(1 + t**12)", 13),
     ("cos(t) + 1/10*cos(7*t), sin(t)", 14)],
)
def test_degree_beyond_the_limit_is_refused_fast(spec: str, degree: int) -> None:
    """MAX_CURVE_DEGREE = 12: a curve of higher degree (polynomial, rational or
    trigonometric) is refused with ComplexityLimitError naming its degree, in well under
    2 s (before any elimination); max_degree= raises the limit."""
    assert MAX_CURVE_DEGREE == 12
    start = time.perf_counter()
    with pytest.raises(ComplexityLimitError, match=f"degree {degree} exceeds the limit 12"):
        minkowski_sum(spec, CIRCLE, ("-1", "1", "-1", "1"))
    assert time.perf_counter() - start < 2.0
    # The override is accepted (nothing is computed until asked for).
    curve = Curve.parse(spec)
    assert curve.degree == degree
    minkowski_sum(curve, Curve.circle(1), ("-1", "1", "-1", "1"), max_degree=degree)
    with pytest.raises(ComplexityLimitError, match=f"limit {degree - 1}"):
        MinkowskiSumAnalysis(curve, Curve.circle(1), None, options=Options(max_degree=degree - 1))


@pytest.mark.parametrize(
    ("spec", "where"),
    [("t**2, t**3", "t = 0"), ("t**3, t**2", "t = 0"), ("t**3 - 3*t, t**3 - 3*t**2 + 3*t", "t = 1"),
     ("cos(t)**3, sin(t)**3", "s = -1")],
)
def test_non_regular_curves_are_refused(spec: str, where: str) -> None:
    """α'(t) = 0 somewhere on the domain: RegularityError naming the parameter value, from
    the parser and from minkowski_sum."""
    with pytest.raises(RegularityError, match=f"alpha'.* = 0 at {where}"):
        Curve.parse(spec)
    with pytest.raises(RegularityError):
        minkowski_sum(spec, CIRCLE, ("-1", "1", "-1", "1"))


@pytest.mark.parametrize(
    "spec",
    ["", "t", "t, t, t", "t, t**", "t, u", "t, exp(t)", "sqrt(t), t", "t, I*t", "1/0, t",
     "t, t; t in [1, 0]", "t, t; s in [0, 1]", "x, y", "2, 3", "t, 1/(t - t)"],
)
def test_unparsable_specs_are_refused(spec: str) -> None:
    """Unparsable or unsupported specs raise CurveSpecError (exit 2), also through
    minkowski_sum."""
    with pytest.raises(CurveSpecError):
        Curve.parse(spec)
    with pytest.raises(CurveSpecError):
        minkowski_sum(spec, CIRCLE, ("-1", "1", "-1", "1"))


# -- 7. Time limits -------------------------------------------------------------------------


def test_time_limit_stops_a_long_job_within_a_bounded_overshoot() -> None:
    """A 400-gon ⊕ a circle takes most of a minute here (about 45 s to its faces; the star
    and the 24-gon of earlier versions of this test came to finish inside the limit on fast
    machines): time_limit(0.2) on the real clock stops it with TimeLimitError naming the
    limit, loosely bounded in its overshoot (a single exact step is never interrupted)."""
    s = minkowski_sum(PiecewiseCurve.polygon(rational_ngon(400)), "cos(t)/5, sin(t)/5")
    start = time.perf_counter()
    with pytest.raises(TimeLimitError, match=r"time limit of 0\.2 s"), time_limit(0.2):
        s.faces()
    assert time.perf_counter() - start < 0.2 + 5.0
    check_deadline()  # the limit ends with its block


def test_nested_time_limits_the_earliest_wins(slow_clock: None) -> None:
    """Nested limits: the earliest deadline wins whichever is inside; leaving the inner
    block restores the outer deadline. On ``slow_clock`` (a second per reading) the limit
    of 0.05 s expires at the star's first check and one of 10⁶ s outlasts the circles."""
    with pytest.raises(TimeLimitError, match=r"0\.05 s"), time_limit(0.05), time_limit(1e6):
        minkowski_sum(STAR_A, STAR_B, STAR_WINDOW).faces()
    with time_limit(1e6):
        with pytest.raises(TimeLimitError, match=r"0\.05 s"), time_limit(0.05):
            minkowski_sum(STAR_A, STAR_B, STAR_WINDOW).faces()
        check_deadline()  # the outer limit is far from over
        assert len(minkowski_sum(CIRCLE, HALF_CIRCLE).faces()) == 4
    with time_limit(None):
        check_deadline()


@pytest.mark.parametrize("seconds", [0, -1, math.nan, -math.inf])
def test_invalid_time_limits(seconds: float) -> None:
    """A time limit must be positive: 0, negatives and NaN raise ValueError at once."""
    with pytest.raises(ValueError, match="positive"), time_limit(seconds):
        pass  # pragma: no cover


def test_time_limit_that_does_not_expire_changes_nothing() -> None:
    """Under a generous limit the circles' sum is the annulus: degrees 0, 2, 0 and the
    window outside 0, with 4 + 4 turning points."""
    with time_limit(HANG):
        s = minkowski_sum(CIRCLE, HALF_CIRCLE)
        assert sorted(f.degree for f in s.faces()) == [0, 0, 0, 2]
        assert kinds(s) == {"turning_horizontal": 4, "turning_vertical": 4}


@pytest.mark.parametrize(
    ("one", "two", "window"),
    [
        # Found by the randomized suite (section 8) against a work-in-progress root isolation
        # (AssertionError "cannot lift a root of the symmetric reduction").
        (Curve.ellipse(q("11/6"), 1, (q("4/5"), q("-4/7"))), Curve.ellipse(q("7/6"), 2),
         ("-9/13", "6/13", "-22/13", "19/13")),
    ],
)
def test_regressions_from_the_randomized_suite(one: Curve, two: Curve, window) -> None:
    """Inputs on which a random run once failed: Euler's formula, crossing rule = exact
    count on every face, even degrees."""
    s = minkowski_sum(one, two, window)
    with time_limit(HANG):
        check_euler(s.sweep)
        check_faces(s)
    assert all(f.degree % 2 == 0 for f in s.faces() if f.degree is not None)


# -- 8. Randomized cross-checks --------------------------------------------------------------
#
# Small random regular curves against a circle (or an ellipse); invariants: Euler's formula
# on the sweep graph, even degrees for closed curves (and for a line-like polynomial curve
# against a circle), crossing rule = direct count on every face (and = an independent SymPy
# count where one is known), Lemma 1 (translation) and the symmetry of ⊕ (swap).

#: Example counts scale with the profile's max_examples (ci: 50, long: 500).
PROFILE_EXAMPLES = settings.default.max_examples
#: One random analysis must finish inside this (they take about a second).
EXAMPLE_LIMIT = 60


def random_settings(per_fifty: int, long: int | None = None) -> settings:
    """``per_fifty`` examples under the ci profile; under long ten times as many, or
    ``long`` if given (scaled likewise by any other profile's max_examples)."""
    examples = per_fifty * PROFILE_EXAMPLES // 50
    if long is not None and PROFILE_EXAMPLES > 50:
        examples = long * PROFILE_EXAMPLES // 500
    return settings(max_examples=max(1, examples), deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


def fractions(denominator: int, lo: int, hi: int) -> st.SearchStrategy[Fraction]:
    """n/denominator for lo ≤ n ≤ hi."""
    return st.integers(lo, hi).map(lambda n: Fraction(n, denominator))


#: Semi-axes and radii k/6 (1/3 ≤ · ≤ 2); centres and translations in fifths and sevenths.
LENGTH = fractions(6, 2, 12)
SHIFT = st.tuples(fractions(5, -4, 4), fractions(7, -4, 4))
#: Polynomial curves (t, c t² + d t³).
COEFF_C = fractions(4, -8, 8)
COEFF_D = fractions(4, -4, 4)


def windows(lo: int = -32, hi: int = 32) -> st.SearchStrategy[tuple[Fraction, ...]]:
    """Random windows with sides k/13 (k not a multiple of 13), at least 4/13 wide and high.

    The rational characteristic points of the families below — turning points of
    ellipse ⊕ circle at (cx ± (a ± r), cy), (cx, cy ± (b ± r)); of (t, ct² + dt³) ⊕ circle
    at t = 0 and t = −2c/(3d) — have denominators prime to 13, so no side passes through
    one of them (a WindowError would need an irrational point on a rational side).
    """
    side = st.integers(lo, hi).filter(lambda k: k % 13 != 0)
    interval = st.tuples(side, side).filter(lambda k: abs(k[0] - k[1]) >= 4).map(sorted)

    def build(xs: list[int], ys: list[int]) -> tuple[Fraction, ...]:
        return tuple(Fraction(k, 13) for k in (*xs, *ys))

    return st.builds(build, interval, interval)


def special_pair(a: Fraction, b: Fraction, a2: Fraction, b2: Fraction) -> bool:
    """Whether ellipse(a, b) ⊕ ellipse(a2, b2) (axes parallel) can be non-generic: at the
    ends of an axis the tangents of both are parallel, and there the sum is degenerate when
    the semi-axes along it agree (a = a2 or b = b2: two branches touch with a common
    tangent at the centre) or the radii of curvature agree (b²/a = b2²/a2 or
    a²/b = a2²/b2: k(u) + k(v) = 0 with a zero derivative, two cusps coincide). For a
    circle a2 = b2 = r these are the radii r = a, b, b²/a, a²/b."""
    return a == a2 or b == b2 or b * b / a == b2 * b2 / a2 or a * a / b == a2 * a2 / b2


def even_degrees(s: MinkowskiSumAnalysis) -> None:
    """Every face of known degree has an even degree (two closed curves, or a proper line
    whose ends leave every disk against a circle: both cross generically an even number
    of times)."""
    assert all(f.degree % 2 == 0 for f in s.faces() if f.degree is not None)


def tally(stats: Counter[str], s: MinkowskiSumAnalysis) -> None:
    """Count what a checked analysis contained (to see the suite is not vacuous)."""
    stats["points"] += len(s.characteristic_points())
    stats["arcs"] += len(s.edges())
    stats["faces"] += len(s.faces())


def report(name: str, stats: Counter[str], started: float) -> None:
    """One summary line per randomized test (shown with ``pytest -s``)."""
    print(f"\n[reliability] {name}: {dict(stats)} in {time.perf_counter() - started:.1f} s")


def check_counts(name: str, stats: Counter[str], started: float, examples: int,
                 runs_per_case: int = 1, long: int | None = None) -> None:
    """Report a randomized test, then check that hypothesis ran its examples and that
    at most half of the cases were refused (``runs_per_case`` analyses per case)."""
    report(name, stats, started)
    refused = sum(v for k, v in stats.items() if k.startswith("refused")) // runs_per_case
    assert stats["cases"] >= random_settings(examples, long).max_examples
    assert 2 * refused <= stats["cases"], stats


def face_degrees(s: MinkowskiSumAnalysis) -> Counter[int | None]:
    """The multiset of face degrees (None: the outside of a window that cuts Γ)."""
    return Counter(f.degree for f in s.faces())


def point_key(p) -> tuple:
    return (p.kind, p.also, p.side)


def match_points(first: list, second: list, dx: fmpq, dy: fmpq, *, swapped: bool) -> None:
    """A bijection between two lists of characteristic points: same kind, same extra
    kinds, same window side; the first's x/y balls shifted by (dx, dy) overlap the
    second's; and the generating parameters are exactly the same numbers (J is invariant
    under translation), or the same with u and v exchanged when the curves are swapped."""
    assert Counter(map(point_key, first)) == Counter(map(point_key, second))
    unmatched = list(second)
    for p in first:
        px, py = p.x + arb(dx), p.y + arb(dy)
        hits = [m for m in unmatched
                if point_key(m) == point_key(p) and px.overlaps(m.x) and py.overlaps(m.y)]
        assert len(hits) == 1, f"{p.kind} at ({p.x}, {p.y}) matches {len(hits)} points"
        m = hits[0]
        unmatched.remove(m)
        assert len(m.preimages) == len(p.preimages)
        for pre in p.preimages:
            u, v = (pre.v, pre.u) if swapped else (pre.u, pre.v)
            inf_u, inf_v = pre.chart_a.at_infinity, pre.chart_b.at_infinity
            if swapped:
                inf_u, inf_v = inf_v, inf_u
            assert any(n.u == u and n.v == v and n.chart_a.at_infinity == inf_u
                       and n.chart_b.at_infinity == inf_v for n in m.preimages)
    assert not unmatched


def analyse(a: Curve | PiecewiseCurve, b: Curve | PiecewiseCurve, window,
            stats: Counter[str], *, graph: bool = True,
            refusals: tuple[type[Exception], ...] = (NonGenericError,), filled: bool = False):
    """The analysis (points, and the faces if ``graph``; of the filled shapes if
    ``filled``), or the exception if it is refused with one of ``refusals`` (counted by
    type). Anything else propagates and fails the test."""
    stats["analyses"] += 1
    try:
        with time_limit(EXAMPLE_LIMIT):
            s = minkowski_sum(a, b, window, filled=filled)
            s.characteristic_points()
            if graph:
                s.faces()
    except refusals as exc:
        stats[f"refused: {type(exc).__name__}"] += 1
        return exc
    finally:
        tallies.flush()
    return s


def test_random_ellipse_plus_circle() -> None:
    """Ellipse(a, b) centred at (cx, cy) ⊕ circle(r), whole envelope: Euler's formula, even
    degrees (the outside 0), each face's degree = the exact count at its sample = the
    independent SymPy count of ellipse_count; refused (NonGenericError) only at the four
    special radii r = a, b, b²/a, a²/b."""
    stats = tallies.tally("ellipse ⊕ circle")
    started = time.perf_counter()

    @random_settings(20)
    @given(a=LENGTH, b=LENGTH, r=LENGTH, centre=SHIFT)
    def check(a: Fraction, b: Fraction, r: Fraction, centre: tuple[Fraction, Fraction]) -> None:
        stats["cases"] += 1
        cx, cy = (q(c) for c in centre)
        s = analyse(Curve.ellipse(q(a), q(b), (cx, cy)), Curve.circle(q(r)), None, stats)
        if isinstance(s, Exception):
            assert special_pair(a, b, r, r), f"refused at a generic radius: {s}"
            assume(False)
        check_euler(s.sweep)
        check_faces(s, lambda z: ellipse_count(a, b, r, (z[0] - cx, z[1] - cy)))
        assert s.faces()[-1].degree == 0
        even_degrees(s)
        tally(stats, s)

    check()
    check_counts("ellipse ⊕ circle", stats, started, 20)


def test_random_polynomial_plus_circle_in_a_random_window() -> None:
    """(t, c t² + d t³) ⊕ circle(r) in a random window: Euler's formula, even degrees,
    every face's degree = the exact count = the independent count of real roots of
    |z − α(u)|² = r²."""
    stats = tallies.tally("polynomial ⊕ circle")
    started = time.perf_counter()

    @random_settings(25)
    @given(c=COEFF_C, d=COEFF_D, r=LENGTH, window=windows())
    def check(c: Fraction, d: Fraction, r: Fraction, window: tuple[Fraction, ...]) -> None:
        assume(c != 0 or d != 0)  # (t, 0) is a straight line, refused up front
        stats["cases"] += 1
        curve = Curve.parse(f"t, ({c})*t**2 + ({d})*t**3")
        s = analyse(curve, Curve.circle(q(r)), window, stats)
        if isinstance(s, Exception):
            assume(False)
        check_euler(s.sweep)
        cc, dd = sympy.Rational(c.numerator, c.denominator), \
            sympy.Rational(d.numerator, d.denominator)
        check_faces(s, lambda z: count_around_circle(U, cc * U**2 + dd * U**3, r, z))
        even_degrees(s)
        tally(stats, s)

    check()
    check_counts("polynomial ⊕ circle", stats, started, 25)


def test_random_closed_pairs_in_a_random_window() -> None:
    """Ellipse ⊕ ellipse (or circle) cut by a random window (part of Γ may leave it, so the
    outside's degree may be unknown): Euler's formula, even degrees, crossing rule = exact
    count on every face (Degrees re-checks every cell, check_faces every face); a
    NonGenericError only for a special pair (equal semi-axes or radii of curvature at
    the ends of an axis)."""
    stats = tallies.tally("ellipse ⊕ ellipse, random window")
    started = time.perf_counter()

    @random_settings(15)
    @given(a=LENGTH, b=LENGTH, a2=LENGTH, b2=LENGTH, centre=SHIFT,
           window=windows(-26, 26))
    def check(a: Fraction, b: Fraction, a2: Fraction, b2: Fraction,
              centre: tuple[Fraction, Fraction], window: tuple[Fraction, ...]) -> None:
        stats["cases"] += 1
        one = Curve.ellipse(q(a), q(b), tuple(q(c) for c in centre))
        s = analyse(one, Curve.ellipse(q(a2), q(b2)), window, stats,
                    refusals=(NonGenericError, WindowError))
        if isinstance(s, Exception):
            if isinstance(s, NonGenericError):
                assert special_pair(a, b, a2, b2), f"refused a generic pair: {s}"
            assume(False)
        check_euler(s.sweep)
        check_faces(s)
        even_degrees(s)
        tally(stats, s)

    check()
    check_counts("ellipse ⊕ ellipse, random window", stats, started, 15)


def _random_pair(kind: str, a: Fraction, b: Fraction) -> Curve:
    """An ellipse(a, b) or the polynomial curve (t, (a − 1) t² + (b − 1) t³)."""
    if kind == "ellipse":
        return Curve.ellipse(q(a), q(b))
    return Curve.parse(f"t, ({a - 1})*t**2 + ({b - 1})*t**3")


def test_random_translation_keeps_the_characteristic_points() -> None:
    """Lemma 1: translating the circle by a rational (dx, dy) (and the window with it)
    translates Γ: the same refusal, or the same characteristic points — kinds, extra
    kinds, sides — with balls overlapping after the shift, generated by exactly the same
    parameter pairs, and the same face degrees."""
    stats = tallies.tally("translation (Lemma 1)")
    started = time.perf_counter()

    @random_settings(15)
    @given(kind=st.sampled_from(["ellipse", "polynomial"]), a=LENGTH, b=LENGTH, r=LENGTH,
           shift=SHIFT, window=windows())
    def check(kind: str, a: Fraction, b: Fraction, r: Fraction,
              shift: tuple[Fraction, Fraction], window: tuple[Fraction, ...]) -> None:
        assume(kind == "ellipse" or a != 1 or b != 1)
        stats["cases"] += 1
        dx, dy = (q(c) for c in shift)
        moved = (window[0] + shift[0], window[1] + shift[0],
                 window[2] + shift[1], window[3] + shift[1])
        refusals = (NonGenericError, WindowError)
        base = analyse(_random_pair(kind, a, b), Curve.circle(q(r)), window, stats,
                       refusals=refusals)
        other = analyse(_random_pair(kind, a, b), Curve.circle(q(r), (dx, dy)), moved, stats,
                        refusals=refusals)
        if isinstance(base, Exception) or isinstance(other, Exception):
            assert type(base) is type(other), f"{base!r} but translated {other!r}"
            assume(False)
        match_points(base.characteristic_points(), other.characteristic_points(), dx, dy,
                     swapped=False)
        assert face_degrees(base) == face_degrees(other)
        assert len(base.edges()) == len(other.edges())
        tally(stats, base)

    check()
    check_counts("translation (Lemma 1)", stats, started, 15, runs_per_case=2)


def test_random_swap_keeps_the_characteristic_points() -> None:
    """α ⊕ β = β ⊕ α: the same refusal, or the same characteristic points (balls
    overlapping, parameters exactly exchanged) and the same face degrees."""
    stats = tallies.tally("swap")
    started = time.perf_counter()

    @random_settings(15)
    @given(kind=st.sampled_from(["ellipse", "polynomial"]), a=LENGTH, b=LENGTH, r=LENGTH,
           window=windows())
    def check(kind: str, a: Fraction, b: Fraction, r: Fraction,
              window: tuple[Fraction, ...]) -> None:
        assume(kind == "ellipse" or a != 1 or b != 1)
        stats["cases"] += 1
        refusals = (NonGenericError, WindowError)
        one = analyse(_random_pair(kind, a, b), Curve.circle(q(r)), window, stats,
                      refusals=refusals)
        two = analyse(Curve.circle(q(r)), _random_pair(kind, a, b), window, stats,
                      refusals=refusals)
        if isinstance(one, Exception) or isinstance(two, Exception):
            assert type(one) is type(two), f"{one!r} but swapped {two!r}"
            assume(False)
        match_points(one.characteristic_points(), two.characteristic_points(), fmpq(0),
                     fmpq(0), swapped=True)
        assert face_degrees(one) == face_degrees(two)
        assert len(one.edges()) == len(two.edges())
        tally(stats, one)

    check()
    check_counts("swap", stats, started, 15, runs_per_case=2)


def test_random_trigonometric_curve_plus_circle() -> None:
    """(cos t + c cos 2t, sin t + d sin 2t) ⊕ circle(r) (degree 4, several seconds each):
    Euler's formula, even degrees, crossing rule = exact count on every face."""
    stats = tallies.tally("trigonometric ⊕ circle")
    started = time.perf_counter()

    @random_settings(4)
    @given(c=fractions(10, -2, 2), d=fractions(10, -2, 2), r=LENGTH)
    def check(c: Fraction, d: Fraction, r: Fraction) -> None:
        stats["cases"] += 1
        curve = Curve.parse(f"cos(t) + ({c})*cos(2*t), sin(t) + ({d})*sin(2*t)")
        s = analyse(curve, Curve.circle(q(r)), None, stats)
        if isinstance(s, Exception):
            assume(False)
        check_euler(s.sweep)
        check_faces(s)
        assert s.faces()[-1].degree == 0
        even_degrees(s)
        tally(stats, s)

    check()
    report("trigonometric ⊕ circle", stats, started)
    assert stats["cases"] >= 2


@pytest.mark.parametrize("window", [("-1/4", "1/4", "3/4", "1"), ("-1/4", "1/4", "1", "5/4")])
def test_window_side_tangent_to_gamma_is_a_window_error(window):
    """y = 1 is tangent to Γ at the star's horizontal turning point (0, 1): the window
    is the problem, so the error says to move it (exit 2), not "non-generic"."""
    with pytest.raises(WindowError, match="move the window"):
        minkowski_sum(STAR_A, STAR_B, window).faces()


# -- 9. Random filled polygon sums ------------------------------------------------------------
#
# Random simple polygons with integer vertices (tests/random_shapes.py), half of the pairs
# on small grids so that the sums have collinear edges and touching vertices: the filled sum
# A ⊕ B. Two routes for every face degree (the crossing rule and the exact count of the
# preimages at the face's sample) and a third, independent one (the pairs of edge points
# with a + b = z, a 2 x 2 rational system per pair of edges); the filled sum's faces
# against an exact point-in-polygon test; its area, rings and holes against pyclipper.

#: Long-profile cases of section 9 (one analysis each; about 0.15 s with the checks).
POLYGON_CASES_LONG = 8000
#: Long-profile cases of section 10 (one analysis each; 1 to 5 s with the checks).
CONTOUR_CASES_LONG = 800
#: The directory of the CGAL peer's binaries if they are built (never built here).
CGAL_PEER = peers.cached()
#: The region's tolerance for polygon sums (its arcs are straight: their polylines are the
#: certified ends and a sample, whatever the tolerance).
POLYGON_TOL = 1e-9


def edge_pair_count(a: list[tuple[int, int]], b: list[tuple[int, int]],
                    z: tuple[Fraction, Fraction]) -> int:
    """The pairs of boundary points with a + b = z, exactly: per pair of edges the 2 x 2
    system a0 + s·da + b0 + t·db = z with s, t in [0, 1) (each vertex once); parallel edges
    contribute nothing off the line of their sum (z is off Γ)."""
    count = 0
    for a0, a1 in zip(a, [*a[1:], a[0]], strict=True):
        for b0, b1 in zip(b, [*b[1:], b[0]], strict=True):
            da, db = (a1[0] - a0[0], a1[1] - a0[1]), (b1[0] - b0[0], b1[1] - b0[1])
            rx, ry = z[0] - a0[0] - b0[0], z[1] - a0[1] - b0[1]
            det = da[0] * db[1] - da[1] * db[0]
            if det == 0:
                continue
            s = Fraction(rx * db[1] - ry * db[0], det)
            t = Fraction(da[0] * ry - da[1] * rx, det)
            count += 0 <= s < 1 and 0 <= t < 1
    return count


def in_polygon(points: list[tuple[int, int]], z: tuple[Fraction, Fraction]) -> bool:
    """Whether a rational point off the boundary is inside the polygon, exactly (the parity
    of the crossings of the rightward ray, each edge half-open in y)."""
    inside = False
    for (x0, y0), (x1, y1) in zip(points, [*points[1:], points[0]], strict=True):
        if (y0 > z[1]) != (y1 > z[1]):
            x = x0 + (z[1] - y0) * Fraction(x1 - x0, y1 - y0)
            inside ^= x > z[0]
    return inside


def _fraction(c: fmpq) -> Fraction:
    return Fraction(int(c.p), int(c.q))


def region_rings(region) -> tuple[int, int]:
    """Outer rings and holes of a shapely (Multi)Polygon."""
    polygons = list(getattr(region, "geoms", [region]))
    return len(polygons), sum(len(p.interiors) for p in polygons)


def check_two_routes(s: MinkowskiSumAnalysis, count, *, lemma5: bool) -> None:
    """The face degrees two ways (the crossing rule, and degree_at: the exact count of the
    preimages at the face's sample) and a third, independent ``count``; every cell of a
    face has its degree; the faces on the two sides of an arc differ, by exactly 2
    (Lemma 5) if ``lemma5``, else by a non-zero even number (copies of parallel edges
    overlap on a merged segment: each one adds 2), except on the phantom arcs (the same
    degree on both sides), which must be parts of a corner's copy of the pen outside its
    turning fan; the boundary arcs are those between the region and its outside (the
    filled sum's membership)."""
    faces = s.faces()
    assert faces[-1].unbounded and not any(f.unbounded for f in faces[:-1])
    for f in faces[:-1]:
        assert f.degree is not None and f.degree >= 0
        assert s.degree_at(f.sample) == f.degree
        z = (_fraction(f.sample[0]), _fraction(f.sample[1]))
        assert count(z) == f.degree, f"face {f.id} at {f.sample}"
        assert all(cell.degree == f.degree for cell in f.cells)
    inside = s.membership.inside
    boundary = {a.id for a in s.boundary()}
    for arc in s.edges():
        below, above = s.degrees.arc_faces(arc)
        gap = abs(below.degree - above.degree)
        if gap == 0:  # a phantom arc: only a corner's copy of the pen outside its fan
            pair = arc.sample_pair
            assert is_end_copy(pair.chart_a, pair.chart_b), f"arc {arc.id} inside {below}"
        else:
            assert (gap == 2) if lemma5 else gap % 2 == 0, f"arc {arc.id}: {below} | {above}"
        assert (arc.id in boundary) == (inside[below.id] != inside[above.id])


def test_random_filled_polygon_sums() -> None:
    """Random simple polygons A, B (integer vertices, either orientation; half of the pairs
    on small grids: tests/random_shapes.py) ⊕ filled: Euler's formula of both sweeps (the
    filled sum's keeps only the pairs that can bound it: issue 29); every face degree of
    the curve sum by the crossing rule = the exact count at its sample = the independent
    count of edge pairs; a face of the filled sum's sweep is in it iff the independent
    count at its sample is positive or z − b0 ∈ A or z − a0 ∈ B (exact
    point-in-polygon; the module docstring of minkowski_exact.filled); the region's area
    the exact one of CGAL's minkowski_sum_2 where the peer is built (benchmarks/peers.py),
    else within the bound of Clipper's rounding of its sum at scale 10^6; one outer ring
    (A ⊕ B is connected) and the reference's holes. Refusals: NonGenericError
    (counted)."""
    stats = tallies.tally("filled polygon ⊕ polygon")
    started = time.perf_counter()

    @random_settings(6, long=POLYGON_CASES_LONG)
    @given(pair=polygon_pairs())
    def check(pair: tuple[bool, list[tuple[int, int]], list[tuple[int, int]]]) -> None:
        on_grid, a, b = pair
        stats["cases"] += 1
        stats["small grids"] += on_grid
        s = analyse(PiecewiseCurve.polygon(a), PiecewiseCurve.polygon(b), None, stats,
                    filled=True)
        curves = analyse(PiecewiseCurve.polygon(a), PiecewiseCurve.polygon(b), None, stats)
        if isinstance(s, Exception) or isinstance(curves, Exception):
            assume(False)
        assert s.envelope.pieces.reduces  # simple polygons have region sides
        stats["bounding pairs only"] += 1
        check_euler(s.sweep)
        check_euler(curves.sweep)
        check_two_routes(curves, lambda z: edge_pair_count(a, b, z), lemma5=False)
        inside = s.membership.inside
        for f in s.faces()[:-1]:
            z = (_fraction(f.sample[0]), _fraction(f.sample[1]))
            count = edge_pair_count(a, b, z)
            expected = count > 0 or in_polygon(a, (z[0] - b[0][0], z[1] - b[0][1])) \
                or in_polygon(b, (z[0] - a[0][0], z[1] - a[0][1]))
            assert inside[f.id] == expected, f"face {f.id} at {f.sample}"
            stats["count-0 faces inside"] += count == 0 and expected
        region = s.region(POLYGON_TOL)
        if CGAL_PEER is not None:  # the exact area; only the region's own bound
            exact, holes = cgal_polygon_sum(CGAL_PEER / POLYGON_BINARY, a, b)
            area, bound = float(exact), 0.0
            stats["against CGAL"] += 1
        else:
            area, _, holes, bound = clipper_polygon_sum(a, b)
            stats["against pyclipper"] += 1
        ours = region.area
        assert abs(ours - area) <= bound + 2 * POLYGON_TOL * region.length, (ours, area, bound)
        # A ⊕ B is connected (A and B are); Clipper's strictly simple rings split it where
        # its boundary touches itself, so only the holes are compared
        assert region_rings(region) == (1, holes), (region_rings(region), holes)
        stats["with holes"] += holes > 0
        tally(stats, s)

    check()
    check_counts("filled polygon ⊕ polygon", stats, started, 6, long=POLYGON_CASES_LONG)


# -- 10. Random glyph-like contours ⊕ round pens --------------------------------------------
#
# Closed contours as fonts draw them (lines, quadratic and cubic Béziers): random ones with
# extrema on the joints (tests/test_axes.py's strategy) and the DejaVu Sans contours of
# tests/data, ⊕ a circle of random radius. Face degrees by two routes and the independent
# count of the t with |z − α(t)| = r (SymPy); the filled offset's area against pyclipper's
# round offset of a dense sampling, within the bound of its sampling, ArcTolerance and
# rounding (tests/random_shapes.py).

#: The radii of the random contours' pens: denominators 7, 11, 13, 17, which no curvature
#: radius at a joint of the contours has (those have powers of 2 and 3), so no cusp of Γ
#: falls on a joint's image (special in every frame, see test_axes).
CONTOUR_RADII = [Fraction(1, 7), Fraction(2, 11), Fraction(3, 13), Fraction(3, 17),
                 Fraction(4, 13)]
#: The glyphs' pens, in em (the glyphs' denominators are powers of 2).
GLYPH_RADII = [Fraction(k, 97) for k in (1, 2, 3, 4)]
#: The region's tolerance for the contours' offsets.
CONTOUR_TOL = 1e-5


def glyph_contours() -> list[list[list[tuple[Fraction, Fraction]]]]:
    """Every contour of the glyphs in tests/data (control points as Fractions)."""
    return [glyph_pieces(char, k) for char, contours in sorted(GLYPHS["glyphs"].items())
            for k in range(len(contours))]


def test_random_contours_plus_round_pens() -> None:
    """A glyph-like closed contour (random, extrema on the joints, or a DejaVu Sans contour)
    ⊕ a circle of random radius r: Euler's formula; every face degree by the crossing rule
    = the exact count at its sample = the independent count of the t with |z − α(t)| = r,
    the faces on the two sides of every arc differing by 2; the filled sum (the contour's
    region ⊕ the disk, its outer offset) with the area of pyclipper's round offset within
    the bound on that one's error plus the region's tolerance, one outer ring and
    Clipper's holes. Refusals: NonGenericError (counted)."""
    stats = tallies.tally("contour ⊕ round pen")
    started = time.perf_counter()
    glyphs = glyph_contours()
    shapes = st.one_of(
        st.tuples(extrema_contours(), st.sampled_from(CONTOUR_RADII)),
        st.tuples(st.sampled_from(glyphs), st.sampled_from(GLYPH_RADII)))

    @random_settings(2, long=CONTOUR_CASES_LONG)
    @given(shape=shapes)
    @example(shape=(min(glyphs, key=len), GLYPH_RADII[0]))  # a glyph's corners: phantom arcs
    def check(shape: tuple[list[list[tuple[Fraction, Fraction]]], Fraction]) -> None:
        pieces, r = shape
        stats["cases"] += 1
        stats["DejaVu glyph" if r in GLYPH_RADII else "random contour"] += 1
        stats["cubic" if any(len(p) == 4 for p in pieces) else "quadratic"] += 1
        contour = PiecewiseCurve(tuple(
            Curve.bezier([(q(x), q(y)) for x, y in piece]) for piece in pieces))
        s = analyse(contour, Curve.circle(q(r)), None, stats, filled=True)
        # a polygonal contour has region sides: the filled sum's sweep keeps only the
        # pairs that can bound it (issue 29), and the two routes run on the curve sum
        curves = (analyse(contour, Curve.circle(q(r)), None, stats)
                  if not isinstance(s, Exception) and s.envelope.pieces.reduces else s)
        if isinstance(s, Exception) or isinstance(curves, Exception):
            assume(False)
        check_euler(s.sweep)
        check_two_routes(curves, lambda z: pen_count(pieces, r, r, z), lemma5=True)
        region = s.region(CONTOUR_TOL)
        area, outer, holes, bound = clipper_filled_offset(pieces, r)
        assert abs(region.area - area) <= bound + 2 * CONTOUR_TOL * region.length, \
            (region.area, area, bound)
        assert region_rings(region) == (1, holes), (region_rings(region), outer, holes)
        stats["with holes"] += holes > 0
        tally(stats, s)

    check()
    check_counts("contour ⊕ round pen", stats, started, 2, long=CONTOUR_CASES_LONG)


# -- 11. The random shapes and their references -------------------------------------------


@pytest.mark.parametrize(("points", "simple"), [
    ([(0, 0), (2, 0), (1, 2)], True),
    ([(0, 0), (2, 0), (2, 2), (1, 1), (0, 2)], True),  # a reflex vertex
    ([(0, 0), (2, 2), (2, 0), (0, 2)], False),  # a bow tie
    ([(0, 0), (4, 0), (4, 2), (2, 0), (0, 2)], False),  # a vertex on another edge
    ([(0, 0), (2, 0), (4, 0), (2, 2)], False),  # a straight angle
    ([(0, 0), (3, 0), (1, 0), (1, 2)], False),  # a spike back along an edge
    ([(0, 0), (4, 0), (4, 4), (2, 4), (2, 0), (0, 4)], False),  # collinear overlap
    ([(0, 0), (1, 0), (0, 0), (0, 1)], False),  # a repeated vertex
])
def test_simple_polygon_check(points, simple):
    """is_simple decides exactly, on crossing, touching, straight and spike cases; the
    repair of make_simple returns simple polygons only, the polygon itself if simple."""
    assert is_simple(points) is simple
    repaired = make_simple(points)
    assert repaired is None or is_simple(repaired)
    if simple:
        assert repaired == points


def test_clipper_polygon_reference_on_closed_forms():
    """The pyclipper reference: [0, 2] x [0, 1] ⊕ [0, 1]² has area 6; the L of area 6
    ⊕ the unit square is [0, 5] x [0, 2] ∪ [0, 2] x [0, 4], area 14; a room (walls of
    width 1 about a 4 x 4 cavity) with a doorway of width 1 ⊕ a 2 x 2 square closes into
    one hole; each with its error bound
    below 10^-4 (scale 10^6, perimeters below 40), clockwise input alike."""
    rectangle, square = [(0, 0), (2, 0), (2, 1), (0, 1)], [(0, 0), (1, 0), (1, 1), (0, 1)]
    l_shape = [(0, 0), (4, 0), (4, 1), (1, 1), (1, 3), (0, 3)]
    for a, b, expected in [(rectangle, square, 6), (l_shape, square, 14),
                           (l_shape[::-1], square, 14)]:
        area, outer, holes, bound = clipper_polygon_sum(a, b)
        assert abs(area - expected) <= bound < 1e-4 and (outer, holes) == (1, 0)
    room = [(0, 0), (6, 0), (6, 6), (0, 6), (0, 2), (1, 2), (1, 5), (5, 5), (5, 1), (0, 1)]
    assert is_simple(room)
    _, outer, holes, _ = clipper_polygon_sum(room, [(0, 0), (2, 0), (2, 2), (0, 2)])
    assert (outer, holes) == (1, 1)
    assert POLYGON_SCALE == 10**6


def test_clipper_offset_reference_on_closed_forms():
    """The offset reference: the unit square ⊕ a disk of radius 1/4 has area
    1 + 4r + πr² (straight pieces are not sampled: only ArcTolerance and rounding); for a
    contour with a quadratic piece the sampling bound falls as 1/samples² and the areas at
    64 and 256 samples agree within the sum of their bounds."""
    r = Fraction(1, 4)

    def piece(*points):
        return [(Fraction(x), Fraction(y)) for x, y in points]

    square = [piece((0, 0), (1, 0)), piece((1, 0), (1, 1)), piece((1, 1), (0, 1)),
              piece((0, 1), (0, 0))]
    area, outer, holes, bound = clipper_filled_offset(square, r)
    expected = 1 + 4 * float(r) + math.pi * float(r) ** 2
    assert abs(area - expected) <= bound < 1e-5 and (outer, holes) == (1, 0)
    bulge = [piece((1, 0), (1, 1), (0, 1)), piece((0, 1), (0, 0)), piece((0, 0), (1, 0))]
    coarse, fine = (clipper_filled_offset(bulge, r, samples=n) for n in (64, 256))
    assert fine[3] < coarse[3] / 8
    assert abs(fine[0] - coarse[0]) <= fine[3] + coarse[3]
    assert coarse[1:3] == fine[1:3] == (1, 0)


def test_counts_are_written_and_summed(tmp_path, monkeypatch):
    """The counts mechanism: a test's tally is registered under its name and the node id
    running it, summed over the tests (cases, analyses, refusals only), and written as
    JSON to $MINKOWSKI_RANDOM_COUNTS with the outcomes (the session's tallies restored)."""
    import json

    saved = dict(tallies.TALLIES), dict(tallies.OUTCOMES), dict(tallies.NODES)
    monkeypatch.setenv("MINKOWSKI_RANDOM_COUNTS", str(tmp_path / "counts.json"))
    try:
        tallies.TALLIES.clear()
        one, two = tallies.tally("one"), tallies.tally("two")
        one.update({"cases": 3, "analyses": 4, "refused: NonGenericError": 1, "faces": 9})
        two.update({"cases": 2, "analyses": 2})
        tallies.OUTCOMES["one"] = "passed"
        assert tallies.NODES[os.environ["PYTEST_CURRENT_TEST"].rsplit(" ", 1)[0]] == "two"
        written = json.loads(tallies.flush().read_text())
        assert written["total"] == {"cases": 5, "analyses": 6, "refused: NonGenericError": 1}
        assert written["tests"]["one"] == {"outcome": "passed", "cases": 3, "analyses": 4,
                                           "refused: NonGenericError": 1, "faces": 9}
        assert written["tests"]["two"]["outcome"] == "running" and written["failed"] == []
    finally:
        for registry, old in zip((tallies.TALLIES, tallies.OUTCOMES, tallies.NODES), saved,
                                 strict=True):
            registry.clear()
            registry.update(old)
