"""Covering degrees and the boundary subgraph (paper §4 Lemmas 5-6, §7 steps 2-3).

Expected degrees are the paper's (Examples 1 and 3) or are recounted here independently of
the library: when one of the two curves is a circle of radius r centred at the origin, a
point z has exactly one preimage pair (u, v) per parameter u of the other curve with
|z − α(u)|² = r² (the circle point β(v) = z − α(u) is then determined). So the covering
degree at a rational z is the number of distinct real roots of one exact univariate
polynomial, counted with SymPy's ``real_roots`` (plus the parameter at infinity of a
rational closed curve, checked by hand): the counts of tests/cases.py. The star (unit
circle ⊕ (t, t⁴)) and the two circles are computed once per module (tests/conftest.py).
"""

from __future__ import annotations

import json
from collections import Counter
from fractions import Fraction

import pytest
from flint import arb, fmpq
from hypothesis import assume, given
from hypothesis import strategies as st

from minkowski_exact import Curve, OnEnvelopeError, minkowski_sum
from minkowski_exact.cli import main
from minkowski_exact.degree import Degrees, degree_at
from minkowski_exact.envelope import Envelope, Preimage, is_end_copy
from minkowski_exact.errors import InternalConsistencyError, NonGenericError, WindowError
from tests.cases import (
    CIRCLE,
    HALF_CIRCLE,
    STAR_A,
    STAR_B,
    STAR_WINDOW,
    U,
    check_faces,
    count_around_circle,
    ellipse_count,
    fixed_examples,
    q,
    star_count,
)

# -- helpers ------------------------------------------------------------------------------


def y_below(ball: arb, y: fmpq) -> bool:
    """Whether the exact value enclosed by ``ball`` is < y (certified both ways)."""
    d = ball - arb(y.p) / arb(y.q)
    assert d < 0 or d > 0, f"cannot separate {ball} from {y}"
    return bool(d < 0)


def locate(s, x: fmpq, y: fmpq):
    """The face containing (x, y), for x one of the sweep's strip sample abscissae: the
    cell whose lower and upper arcs (or frame sides) have sample points below / above."""
    sw = s.sweep
    assert x in sw.strip_x, "locate() works on a strip's sample line"
    strip = sw.strip_x.index(x)
    hits = []
    for face in s.faces():
        for cell in face.cells:
            if cell.strip != strip:
                continue
            lo_ok = cell.below is None or y_below(sw.vertices[cell.below.sample].y, y)
            hi_ok = cell.above is None or not y_below(sw.vertices[cell.above.sample].y, y)
            if lo_ok and hi_ok:
                hits.append(face)
    assert len(hits) == 1, f"({x}, {y}) lies in {len(hits)} cells"
    return hits[0]


# -- 1. Paper Example 1 / 3: the star -----------------------------------------------------


@pytest.mark.parametrize(
    ("y", "degree"),
    [("-2", 0), ("-1/2", 2), ("1/2", 2), ("0.95", 6), ("1.05", 4), ("1.2", 0)],
)
def test_star_degrees_on_the_axis(star, y, degree):
    # Paper Example 1: 0 below y = −1, 2 up to y0 ≈ 0.9267, 6 up to 1, 4 up to
    # y2 ≈ 1.1295, 0 above; points in and out of the window.
    assert star_count((0, y)) == degree
    assert star.degree_at((0, y)) == degree
    assert degree_at(star.envelope, (0, q(y))) == degree


def test_star_module_function_on_a_plain_envelope():
    env = Envelope(
        Curve.parse(STAR_A), Curve.parse(STAR_B), window=tuple(q(w) for w in STAR_WINDOW)
    )
    assert [degree_at(env, (0, q(y))) for y in ("-2", "-1/2", "0.95", "1.05")] == [0, 2, 6, 4]


def test_star_axis_breakpoints_are_eq11_roots(star):
    # Just below / above y0 and y2 (roots of eq. (11), 256y³ − 256y² − 288y + 283).
    y0 = Fraction(92670, 100000)  # y0 = 0.926709...
    y2 = Fraction(112950, 100000)  # y2 = 1.129545...
    eps = Fraction(1, 10000)
    expected = {y0 - eps: 2, y0 + eps: 6, y2 - eps: 4, y2 + eps: 0}
    for y, d in expected.items():
        assert star_count((0, y)) == d
        assert star.degree_at((0, q(y))) == d


def test_star_faces_have_even_degrees(star):
    faces = star.faces()
    bounded = faces[:-1]
    assert all(f.degree % 2 == 0 for f in bounded)
    # The window cuts Γ (two border points), so the outside degree is not known.
    assert faces[-1].unbounded and faces[-1].degree is None
    assert Counter(f.degree for f in bounded) == Counter({4: 5, 2: 1, 6: 1, 0: 1})


def test_star_faces_against_the_independent_count(star):
    check_faces(star, star_count)
    for f in star.faces()[:-1]:
        for cell in f.cells:
            assert star_count(cell.sample) == f.degree, f"cell {cell.strip}.{cell.index}"


def test_star_one_exact_count_per_face(star, monkeypatch):
    # Rule 6 per face: exactly one exact count at each face's sample, and every cell of a
    # face carries the face's degree (from the crossing rule, propagated through strips).
    counted = []

    def counting(env, point):
        counted.append(point)
        return degree_at(env, point)

    monkeypatch.setattr("minkowski_exact.degree.degree_at", counting)
    fresh = Degrees(star.sweep)
    faces = fresh.faces
    assert counted == [f.sample for f in faces[:-1]]  # the outside degree is unknown here
    assert [f.degree for f in faces] == [f.degree for f in star.faces()]
    in_faces = [c for f in faces[:-1] for c in f.cells]
    assert all(c.degree == f.degree for f in faces[:-1] for c in f.cells)
    assert len(fresh.cells) == len(in_faces) > len(faces)
    assert {id(c) for c in fresh.cells} == {id(c) for c in in_faces}


@pytest.mark.parametrize("face", [0, 3])
def test_star_exact_count_disagreeing_with_the_crossing_rule_raises(star, monkeypatch, face):
    # A wrong exact count at one face's sample must be caught: face 0 anchors the crossing
    # rule (its error then shows on the other faces), face 3 is compared directly.
    sample = star.faces()[face].sample

    def wrong(env, point):
        return degree_at(env, point) + (2 if point == sample else 0)

    monkeypatch.setattr("minkowski_exact.degree.degree_at", wrong)
    with pytest.raises(InternalConsistencyError, match="crossing rule gives degree"):
        _ = Degrees(star.sweep).faces


def test_star_wrong_crossing_sign_raises(star, monkeypatch):
    # A wrong degree change across one arc breaks the agreement of the two routes (or the
    # constancy of the degree on a face). The crossing rule takes the sign of the
    # convolution's crossing_term at the arc's sample pair: that term is negated for the
    # balls of one arc's sample pair only (recognised by identity as they are handed out).
    target = star.edges()[len(star.edges()) // 2]
    assert not is_end_copy(target.sample_pair.chart_a, target.sample_pair.chart_b)
    balls, term = Preimage.balls, star.envelope.convolution.crossing_term
    handed_out = []

    def recording(self, bits):
        out = balls(self, bits)
        if self is target.sample_pair:
            handed_out.append(out["u"])
        return out

    def flipped(a, b, u, v, *args, **kwargs):
        value = term(a, b, u, v, *args, **kwargs)
        return -value if any(u is ball for ball in handed_out) else value

    monkeypatch.setattr(Preimage, "balls", recording)
    monkeypatch.setattr(star.envelope.convolution, "crossing_term", flipped)
    with pytest.raises(InternalConsistencyError):
        _ = Degrees(star.sweep).faces
    assert handed_out, "the target arc's crossing was not evaluated"


# One point of each region, chosen on strip sample lines and checked by the independent
# count: the five arms (degree 4), the centre (6), the cap between the border points (0)
# and the rest of the window (2).
STAR_REGIONS = {
    "left arm": (("-1/6", "1"), 4),
    "right arm": (("1/6", "1"), 4),
    "top arm": (("-1/32", "101/100"), 4),
    "lower left arm": (("-1/32", "23/25"), 4),
    "lower right arm": (("1/32", "23/25"), 4),
    "centre": (("-1/32", "19/20"), 6),
    "cap": (("1/32", "1249/1000"), 0),
    "rest": (("-1/6", "4/5"), 2),
}


def test_star_regions_are_distinct_faces(star):
    found = {}
    for name, ((x, y), d) in STAR_REGIONS.items():
        assert star_count((x, y)) == d, name
        assert star.degree_at((x, y)) == d, name
        face = locate(star, q(x), q(y))
        assert face.degree == d, name
        found[name] = face.id
    assert len(set(found.values())) == len(found), found
    arms = {found[n] for n in found if "arm" in n}
    assert arms == {f.id for f in star.faces() if f.degree == 4}


def test_star_boundary_is_the_cap(star):
    # In the window, only the cap (degree 0) borders a face of degree 0: two arcs from
    # the border points (±0.0317, 5/4) to the top of the top arm (0, y2).
    cap = locate(star, q("1/32"), q("1249/1000"))
    boundary = star.boundary()
    assert len(boundary) == 2
    for arc in boundary:
        faces = {f.id for f in star.degrees.arc_faces(arc)}
        assert cap.id in faces
        assert sorted(f.degree for f in star.degrees.arc_faces(arc)) == [0, 2]
    assert len(star.internal_edges()) == len(star.edges()) - 2


@pytest.mark.parametrize("point", [(0, 1), (0, -1), ("0", "1")])
def test_star_on_gamma_raises(star, point):
    # (0, 1): the horizontal turning point, u = π/2, v = 0 (inside the window).
    # (0, −1): a point of the outer boundary arc of the sum (u = −π/2, v = 0), outside
    # the window: degree_at is defined in the whole plane.
    with pytest.raises(OnEnvelopeError):
        star.degree_at(point)


def test_star_boundary_neighbours_of_gamma(star):
    # Across the boundary point (0, −1): 0 below, 2 above; across (0, 1): 6 below, 4 above.
    eps = Fraction(1, 1000)
    assert [star.degree_at((0, q(-1 + s * eps))) for s in (-1, 1)] == [0, 2]
    assert [star.degree_at((0, q(1 + s * eps))) for s in (-1, 1)] == [6, 4]


# -- 2. Two circles -----------------------------------------------------------------------


def test_two_circles_degrees(circles):
    half = fmpq(1, 2)
    assert circles.degree_at((q("3/4"), 0)) == 2
    assert circles.degree_at((0, q("-1.2"))) == 2
    assert circles.degree_at((0, 0)) == 0
    assert circles.degree_at((q("1/5"), q("1/5"))) == 0
    assert circles.degree_at((2, 0)) == 0
    assert circles.degree_at((q(-10), q(7))) == 0
    # Preimages at the circles' points at infinity (θ = π): z = (−1, 0) + (3/10, 2/5) has
    # u = ∞; z = (3/5, 4/5) + (−1/2, 0) has v = ∞; both in the annulus.
    assert circles.degree_at((q("-7/10"), q("2/5"))) == 2
    assert circles.degree_at((q("1/10"), q("4/5"))) == 2
    env = Envelope(Curve.circle(1), Curve.circle(half))
    assert degree_at(env, (q("-7/10"), q("2/5"))) == 2


@pytest.mark.parametrize(
    "point",
    [
        ("3/2", "0"),
        ("-3/2", "0"),
        ("-1/2", "0"),
        ("1/2", "0"),
        ("9/10", "6/5"),
        ("3/10", "-2/5"),
        ("0", "3/2"),
        ("0", "-1/2"),
    ],
)
def test_two_circles_on_gamma_raise(circles, point):
    # |z| = 3/2 or 1/2 with rational z, including θ = π on both circles (−3/2, 0), (−1/2, 0).
    with pytest.raises(OnEnvelopeError):
        circles.degree_at(point)


def test_two_circles_faces(circles):
    faces = circles.faces()
    assert sorted(f.degree for f in faces) == [0, 0, 0, 2]
    outside = faces[-1]
    assert outside.unbounded and outside.degree == 0
    xmin, xmax, ymin, ymax = circles.window
    ox, oy = outside.sample
    assert not (xmin < ox < xmax and ymin < oy < ymax)
    assert circles.degree_at(outside.sample) == 0
    by_radius = {}
    for f in faces[:-1]:
        x, y = f.sample
        assert xmin < x < xmax and ymin < y < ymax
        r2 = x * x + y * y
        kind = "hole" if r2 < fmpq(1, 4) else "annulus" if r2 < fmpq(9, 4) else "outer"
        by_radius[kind] = f.degree
    assert by_radius == {"hole": 0, "annulus": 2, "outer": 0}
    check_faces(circles, lambda z: ellipse_count(1, 1, "1/2", z))
    assert len(circles.edges()) == 12
    assert {a.id for a in circles.boundary()} == {a.id for a in circles.edges()}
    assert circles.internal_edges() == []


def test_two_circles_faces_against_the_independent_count(circles):
    # The unit circle as the "other" curve, in the rational form of ellipse_count.
    for f in circles.faces():
        assert ellipse_count(1, 1, "1/2", f.sample) == f.degree


def test_two_circles_window_containing_the_envelope():
    # A window other than the default that still contains Γ: the outside face is 0.
    s = minkowski_sum(Curve.circle(1), Curve.circle(fmpq(1, 2)), ("-2", "2", "-7/4", "5/3"))
    assert sorted(f.degree for f in s.faces()) == [0, 0, 0, 2]
    assert s.faces()[-1].degree == 0
    check_faces(s, lambda z: ellipse_count(1, 1, "1/2", z))


def test_two_circles_window_cutting_the_envelope():
    # The window crosses the outer circle: the outside of the window holds points of
    # degree 2 and of degree 0, so its degree is unknown (None).
    s = minkowski_sum(Curve.circle(1), Curve.circle(fmpq(1, 2)), ("-1", "5/4", "-1", "1"))
    faces = s.faces()
    assert faces[-1].unbounded and faces[-1].degree is None
    check_faces(s, lambda z: ellipse_count(1, 1, "1/2", z))


# Windows that contain no border point, yet not the whole envelope: the outer circle
# (radius 3/2) runs outside the window entirely, or no part of Γ enters the window at
# all. Outside the window there are points of degree 0, e.g. (2, 0), and of degree 2, e.g.
# (0, 5/4) or (1, 0) — the outside face has no single degree and must be None.
ENVELOPE_OUTSIDE_WINDOWS = {
    "window in the hole": ("-1/5", "1/5", "-1/5", "1/5"),
    "window in the annulus": ("9/10", "11/10", "-1/10", "1/10"),
    "window holding the inner circle only": ("-1", "1", "-1", "1"),
}


# Regression: the outside face used to get a degree whenever no arc touched the window's
# sides, even with a closed component of Γ lying wholly outside the window.
@pytest.mark.parametrize("name", sorted(ENVELOPE_OUTSIDE_WINDOWS))
def test_outside_degree_unknown_when_a_component_of_gamma_is_outside(name):
    s = minkowski_sum(Curve.circle(1), Curve.circle(fmpq(1, 2)), ENVELOPE_OUTSIDE_WINDOWS[name])
    xmin, xmax, ymin, ymax = s.window
    outside = [
        z
        for z in [(q(2), q(0)), (q(0), q("5/4")), (q(-1), q("-11/10"))]
        if not (xmin <= z[0] <= xmax and ymin <= z[1] <= ymax)
    ]
    assert {s.degree_at(z) for z in outside} == {0, 2}  # the outside is not of one degree
    assert s.faces()[-1].degree is None


# -- 3. Ellipse ⊕ circle: swallowtails ---------------------------------------------------


@pytest.fixture(scope="module", params=["3/4", "5/4"])
def ellipse_sum(request):
    r = request.param
    s = minkowski_sum(Curve.ellipse(2, 1), Curve.circle(q(r)))
    s.faces()
    return r, s


def test_ellipse_faces_against_the_independent_count(ellipse_sum):
    r, s = ellipse_sum
    check_faces(s, lambda z: ellipse_count(2, 1, r, z))
    faces = s.faces()
    assert faces[-1].degree == 0 and ellipse_count(2, 1, r, faces[-1].sample) == 0
    for f in faces[:-1]:
        assert f.degree % 2 == 0
        for cell in f.cells:
            assert ellipse_count(2, 1, r, cell.sample) == f.degree


def test_ellipse_face_degrees(ellipse_sum):
    r, s = ellipse_sum
    degrees = Counter(f.degree for f in s.faces())
    if r == "3/4":
        # r > b²/a = 1/2: a swallowtail (degree 4) at each end of the major axis, a hole of
        # degree 0 in the middle, the annulus of degree 2, outside 0 (window's and frame's).
        assert degrees == Counter({0: 3, 2: 1, 4: 2})
        assert s.degree_at((0, 0)) == 0 and ellipse_count(2, 1, r, (0, 0)) == 0
        assert ellipse_count(2, 1, r, ("-6/5", "0")) == 4
        assert s.degree_at(("-6/5", "0")) == 4 and s.degree_at(("-13/10", "0")) == 2
        assert s.degree_at(("6/5", "0")) == 4
    else:
        # r > b = 1: the two swallowtails have overlapped into one region of degree 4.
        assert degrees == Counter({0: 2, 2: 1, 4: 1})
        assert s.degree_at((0, 0)) == 4 and ellipse_count(2, 1, r, (0, 0)) == 4


@pytest.mark.parametrize(
    "point",
    # Preimages at the ellipse's point at infinity (−2, 0): (−2, 0) + r(3/5, ±4/5) and
    # + r(−3/5, 4/5); and at the circle's: α(u) + (−r, 0).
    ["inf_a_1", "inf_a_2", "inf_a_3", "inf_b_1", "inf_b_2"],
)
def test_ellipse_points_with_a_parameter_at_infinity(ellipse_sum, point):
    r, s = ellipse_sum
    rr = q(r)
    pts = {
        "inf_a_1": (-2 + rr * q("3/5"), rr * q("4/5")),
        "inf_a_2": (-2 + rr * q("3/5"), -rr * q("4/5")),
        "inf_a_3": (-2 - rr * q("3/5"), rr * q("4/5")),
        "inf_b_1": (0 - rr, q(1)),  # α(1) = (0, 1)
        "inf_b_2": (q("6/5") - rr, q("4/5")),  # α(1/2) = (6/5, 4/5)
    }
    z = pts[point]
    expected = ellipse_count(2, 1, r, z)
    assert s.degree_at(z) == expected


def test_ellipse_on_gamma_raises(ellipse_sum):
    r, s = ellipse_sum
    rr = q(r)
    for z in [(2 + rr, 0), (-2 - rr, 0), (2 - rr, 0), (-2 + rr, 0), (0, 1 + rr), (0, 1 - rr)]:
        with pytest.raises(OnEnvelopeError):
            s.degree_at(z)


# -- 4. Property-based --------------------------------------------------------------------

WINDOWS = [("-1", "1", "-1", "2"), ("-3/2", "3/2", "-3/2", "5/2"), ("-7/8", "7/8", "-5/4", "9/4")]


def test_random_polynomial_curve_plus_circle():
    stats = Counter()

    @fixed_examples(10)
    @given(
        a=st.integers(1, 3),
        b=st.integers(-1, 1),
        r=st.sampled_from(["1/3", "1/2", "1"]),
        window=st.sampled_from(WINDOWS),
        picks=st.lists(
            st.tuples(st.integers(0, 10**6), st.fractions(0, 1, max_denominator=97)),
            min_size=3,
            max_size=3,
        ),
    )
    def check(a, b, r, window, picks):
        stats["total"] += 1
        try:
            s = minkowski_sum(Curve.parse(f"t, {a}*t**2 + {b}*t**3"), Curve.circle(q(r)), window)
            s.faces()
        except (NonGenericError, WindowError):
            stats["refused"] += 1
            assume(False)

        def count(z):
            return count_around_circle(U, a * U**2 + b * U**3, r, z)

        check_faces(s, count)
        # A proper embedding of ℝ whose ends leave every disk crosses a circle an even
        # number of times: every degree is even.
        assert all(f.degree % 2 == 0 for f in s.faces()[:-1])
        # Random points on the strips' sample lines, located in the graph.
        ymin, ymax = s.window[2], s.window[3]
        for k, frac in picks:
            x = s.sweep.strip_x[k % len(s.sweep.strip_x)]
            y = ymin + (ymax - ymin) * q(frac)
            if not (ymin < y < ymax):
                continue
            try:
                d = s.degree_at((x, y))
            except OnEnvelopeError:
                continue
            assert d == count((x, y))
            assert locate(s, x, y).degree == d
            stats["points"] += 1

    check()
    assert stats["total"] >= 5
    assert stats["points"] >= 10, stats
    assert stats["refused"] * 2 <= stats["total"], stats


CLOSED = {
    "ellipse 2, 1": lambda: Curve.ellipse(2, 1),
    "ellipse 3/2, 1/2": lambda: Curve.ellipse(q("3/2"), q("1/2")),
    "ellipse 1, 2, off centre": lambda: Curve.ellipse(1, 2, (q("1/3"), q("-1/5"))),
}


def test_random_closed_pairs():
    stats = Counter()

    @fixed_examples(8)
    # Radii away from the semi-axes b and the extreme radii of curvature b²/a of these
    # ellipses (where the envelope is degenerate and the library rightly refuses).
    @given(other=st.sampled_from(sorted(CLOSED)), r=st.sampled_from(["1/3", "2/3", "3/4", "5/4"]))
    def check(other, r):
        stats["total"] += 1
        try:
            s = minkowski_sum(CLOSED[other](), Curve.circle(q(r)))
            s.faces()
        except (NonGenericError, WindowError):
            stats["refused"] += 1
            assume(False)
        check_faces(s)
        faces = s.faces()
        assert faces[-1].degree == 0
        assert s.degree_at(faces[-1].sample) == 0
        assert all(f.degree % 2 == 0 for f in faces)

    check()
    assert stats["total"] >= 4
    assert stats["refused"] * 2 <= stats["total"], stats


# -- 5. Command line ----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("x", "y", "degree"), [("0", "0.95", 6), ("0", "-1/2", 2), ("0", "1.05", 4), ("0", "-2", 0)]
)
def test_cli_degree_json(x, y, degree, capsys):
    assert main(["degree", STAR_A, STAR_B, x, y, "--json"]) == 0
    captured = capsys.readouterr()
    assert json.loads(captured.out) == {"degree": degree}


def test_cli_degree_with_window(capsys):
    assert main(["degree", STAR_A, STAR_B, "0", "0.95", "--window", *STAR_WINDOW, "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == {"degree": 6}


@pytest.mark.parametrize(
    ("a", "b", "x", "y"),
    [
        (STAR_A, STAR_B, "0", "1"),
        (STAR_A, STAR_B, "0", "-1"),
        (CIRCLE, HALF_CIRCLE, "-3/2", "0"),
    ],
)
def test_cli_degree_on_gamma_exits_3(a, b, x, y, capsys):
    assert main(["degree", a, b, x, y, "--json"]) == 3
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.startswith("error: ")
    assert "envelope" in captured.err
    assert "Traceback" not in captured.err


@pytest.mark.parametrize("window", [None, ("-2", "2", "-2", "2")])
def test_cli_graph_json_two_circles(window, capsys):
    argv = ["graph", CIRCLE, HALF_CIRCLE]
    if window is not None:
        argv += ["--window", *window]
    assert main([*argv, "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    faces = {f["id"]: f for f in doc["faces"]}
    assert sorted(f["degree"] for f in doc["faces"]) == [0, 0, 0, 2]
    assert [f["unbounded"] for f in doc["faces"]].count(True) == 1
    assert all(f["degree"] == 0 for f in doc["faces"] if f["unbounded"])
    assert len(doc["edges"]) == 12
    for e in doc["edges"]:
        below, above = faces[e["face_below"]], faces[e["face_above"]]
        assert (e["degree_below"], e["degree_above"]) == (below["degree"], above["degree"])
        assert abs(e["degree_below"] - e["degree_above"]) == 2
        assert e["boundary"] == ((e["degree_below"] == 0) != (e["degree_above"] == 0))
        assert e["boundary"] is True
        assert sorted([e["degree_below"], e["degree_above"]]) == [0, 2]
    for f in doc["faces"]:
        x, y = (Fraction(c) for c in f["sample"])
        assert ellipse_count(1, 1, "1/2", (x, y)) == f["degree"]


# -- points on corner copies: phantom arcs and the turning fan (issue 28) -----------------

#: An L-shaped hexagon (counter-clockwise): five convex corners and one reflex, at (1, 1).
L_SHAPE = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]
PEN_RADIUS = Fraction(1, 4)
#: Rational unit directions (Pythagorean triples), every sign and order.
DIRECTIONS = sorted({(Fraction(sx * p, h), Fraction(sy * q, h))
                     for p, q, h in ((3, 4, 5), (5, 12, 13))
                     for p, q in ((p, q), (q, p)) for sx in (1, -1) for sy in (1, -1)})


def _polygon_recount(polygon, z, r: Fraction) -> int | None:
    """The points of the polygon's boundary at distance r from z, by SymPy (each edge
    P + t(Q − P), t in [0, 1]: the real roots of |P + t(Q − P) − z|² = r², a vertex once):
    the covering degree of polygon ⊕ circle(r) at z, independently of the library; None
    where an edge touches the circle (a double root: z on an offset line, on Γ)."""
    import sympy

    t = sympy.Symbol("t")
    points = set()
    for k, (p, nxt) in enumerate(zip(polygon, polygon[1:] + polygon[:1], strict=True)):
        dx, dy = sympy.Rational(nxt[0] - p[0]), sympy.Rational(nxt[1] - p[1])
        ex = sympy.Rational(p[0]) - sympy.Rational(z[0])
        ey = sympy.Rational(p[1]) - sympy.Rational(z[1])
        poly = sympy.Poly((ex + t * dx) ** 2 + (ey + t * dy) ** 2 - sympy.Rational(r) ** 2, t)
        roots = poly.real_roots()
        if len(set(roots)) < len(roots):
            return None
        for root in roots:
            if 0 <= root <= 1:
                # a vertex is the end of one edge and the start of the next: once
                points.add((k + 1) % len(polygon) if root == 1 else (k, root) if root else k)
    return len(points)


@pytest.fixture(scope="module")
def l_shape_sum():
    from minkowski_exact import PiecewiseCurve

    return minkowski_sum(PiecewiseCurve.polygon(L_SHAPE), Curve.circle(PEN_RADIUS))


def _on_corner_copies():
    """(vertex, direction, z) for z = vertex + r·direction on every corner's copy, with
    whether the copy is inside the corner's turning fan there: the pen's tangent b ⊥ d has
    a₋ × b = a₋ · d and a₊ × b = a₊ · d (a± the edge directions), opposite signs inside."""
    out = []
    n = len(L_SHAPE)
    for k, v in enumerate(L_SHAPE):
        before, after = L_SHAPE[k - 1], L_SHAPE[(k + 1) % n]
        a_in = (v[0] - before[0], v[1] - before[1])
        a_out = (after[0] - v[0], after[1] - v[1])
        for d in DIRECTIONS:
            z = (v[0] + PEN_RADIUS * d[0], v[1] + PEN_RADIUS * d[1])
            dots = [a[0] * d[0] + a[1] * d[1] for a in (a_in, a_out)]
            out.append((v, d, z, dots[0] * dots[1] < 0))
    return out


@pytest.mark.parametrize("vertex, direction, z, in_fan", _on_corner_copies(),
                         ids=lambda value: str(value))
def test_points_on_corner_copies_get_their_degree_unless_in_the_fan(
        l_shape_sum, vertex, direction, z, in_fan):
    # Regression (issue 28): every point of a corner's copy was refused, also outside the
    # turning fan (a phantom arc, where the degree does not change). Now such a point has
    # the count of SymPy's recount (the corner once) and of its neighbours 10⁻⁶ across the
    # copy; inside the fan (a real arc: the degree jumps by 2) it is refused.
    eps = Fraction(1, 10**6)
    near = [(z[0] + s * eps * direction[0], z[1] + s * eps * direction[1]) for s in (1, -1)]
    recount = _polygon_recount(L_SHAPE, z, PEN_RADIUS)
    if in_fan or recount is None:
        with pytest.raises(OnEnvelopeError):
            l_shape_sum.degree_at(z)
        if in_fan and recount is not None:
            outside, inside = (l_shape_sum.degree_at(p) for p in near)
            assert abs(outside - inside) == 2
        return
    assert l_shape_sum.degree_at(z) == recount
    assert [l_shape_sum.degree_at(p) for p in near] == [recount, recount]


def test_phantom_and_internal_points_of_a_square_sum():
    # The cases of issue 28: unit square ⊕ circle of radius 1/4. (17/20, 6/5) is on the
    # copy of the corner (1, 1) outside its fan: degree 2, as its four neighbours 10⁻⁶ away;
    # (17/20, 4/5) is on the copy's inner arc (in the fan): on Γ, refused by degree_at, but
    # strictly inside the filled sum (and inside the curve sum: degrees 2 and 4 beside it).
    from minkowski_exact import PiecewiseCurve

    square = PiecewiseCurve.polygon([(0, 0), (1, 0), (1, 1), (0, 1)])
    curves = minkowski_sum(square, "cos(t)/4, sin(t)/4")
    filled = minkowski_sum(square, "cos(t)/4, sin(t)/4", filled=True)
    phantom, internal = (q("17/20"), q("6/5")), (q("17/20"), q("4/5"))
    assert curves.degree_at(phantom) == 2
    e = q("1/1000000")
    assert [curves.degree_at((phantom[0] + dx, phantom[1] + dy))
            for dx, dy in ((e, 0), (-e, 0), (0, e), (0, -e))] == [2, 2, 2, 2]
    with pytest.raises(OnEnvelopeError):
        curves.degree_at(internal)
    assert filled.in_region(phantom) is True and filled.in_region(internal) is True
    assert curves.in_region(internal) is True
    # the inner offset line y = 3/4: inside the filled square, the curve sum's boundary
    assert filled.in_region((q("1/2"), q("3/4"))) is True
    for s in (curves, filled):  # on the outer boundary: refused
        with pytest.raises(OnEnvelopeError):
            s.in_region((q("1/2"), q("5/4")))
    with pytest.raises(OnEnvelopeError):
        curves.in_region((q("1/2"), q("3/4")))



def test_regression_in_region_of_a_point_of_gamma_outside_a_cutting_window():
    # A point of Γ above or below the window was placed in the strip's top or bottom cell
    # (points_across holds only the window's points): (9/10, 6/5) on |z| = 3/2 came out
    # True, (3/10, 2/5) on |z| = 1/2 False. Now refused; inside the window answered.
    s = minkowski_sum(CIRCLE, HALF_CIRCLE, ("-2", "2", "-1/4", "1/4"))
    for point in (("9/10", "6/5"), ("3/10", "2/5")):
        with pytest.raises(OnEnvelopeError, match="outside the window"):
            s.in_region(point)
    assert s.in_region(("1", "0")) is True
    with pytest.raises(OnEnvelopeError, match="boundary of the region"):
        s.in_region(("1/2", "0"))
