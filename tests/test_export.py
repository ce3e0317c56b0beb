"""Certified polylines, shapely regions, GeoJSON faces and plots (paper §7 step 4).

The certified Hausdorff bounds are re-checked independently of the library: for the star
(unit circle ⊕ (t, t⁴)) the envelope Γ is the pair of offset curves
r(t) ± n(t), r = (t, t⁴), n = (−4t³, 1)/√(16t⁶ + 1), so the distance from a polyline vertex
to Γ is found with numpy (dense samples) and mpmath (50 digits, a stationary point of the
squared distance). Areas are checked against exact values (the annulus of two circles has
area 2π) and against each other (region vs. the GeoJSON faces). The star takes several
seconds to build: it is computed once per module (tests/conftest.py), and so are the
polylines per tolerance.
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction
from itertools import combinations

import mpmath
import numpy as np
import pytest
import shapely.geometry
import shapely.ops
from flint import fmpq
from hypothesis import example, given, settings
from hypothesis import strategies as st
from shapely.validation import explain_validity

from minkowski_exact.approximate import approximate_arc
from minkowski_exact.cli import main
from tests.cases import CIRCLE, HALF_CIRCLE

# Total length of the annulus' boundary: circles of radii 3/2 and 1/2.
CIRCLES_PERIMETER = 2 * math.pi * 1.5 + 2 * math.pi * 0.5


# -- fixtures -----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def star_geojson(star):
    return star.faces_geojson(1e-3), 1e-3


@pytest.fixture(scope="module")
def circles_geojson(circles):
    return circles.faces_geojson(1e-3), 1e-3


# -- helpers ------------------------------------------------------------------------------


def window_box(s) -> shapely.geometry.Polygon:
    xmin, xmax, ymin, ymax = (float(w) for w in s.window)
    return shapely.geometry.box(xmin, ymin, xmax, ymax)


def vertex_xy(s, vid) -> tuple[float, float]:
    v = s.sweep.vertices[vid]
    return float(v.x.mid()), float(v.y.mid())


def polygon_of(feature) -> shapely.geometry.Polygon:
    rings = feature["geometry"]["coordinates"]
    return shapely.geometry.Polygon(rings[0], rings[1:])


class StarEnvelope:
    """Γ of unit circle ⊕ (t, t⁴): the offset curves (t, t⁴) + σ·(−4t³, 1)/√(16t⁶ + 1)."""

    T_RANGE = 2.0  # |t| ≤ 2 covers every point of Γ anywhere near the window
    SAMPLES = 40_001

    def __init__(self):
        t = np.linspace(-self.T_RANGE, self.T_RANGE, self.SAMPLES)
        w = np.sqrt(16 * t**6 + 1)
        self.t = t
        self.branches = {
            sigma: (t - sigma * 4 * t**3 / w, t**4 + sigma / w) for sigma in (1, -1)
        }

    @staticmethod
    def point(t, sigma):
        w = mpmath.sqrt(16 * t**6 + 1)
        return t - sigma * 4 * t**3 / w, t**4 + sigma / w

    @staticmethod
    def tangent(t, sigma):
        w = mpmath.sqrt(16 * t**6 + 1)
        dw = 48 * t**5 / w
        return (1 - sigma * (12 * t**2 * w - 4 * t**3 * dw) / w**2,
                4 * t**3 - sigma * dw / w**2)

    def distance(self, x0: float, y0: float, bound: float = 0.0) -> float:
        """An upper bound (exact up to 1e-40) on the distance from (x0, y0) to Γ: the
        distance to a point of Γ, the nearest sample refined by mpmath (50 digits) to a
        stationary point of the squared distance (kept only if it is nearer). Stops early
        once a point of Γ within ``bound`` is found."""
        best = math.inf
        with mpmath.workdps(50):
            px, py = mpmath.mpf(x0), mpmath.mpf(y0)
            for sigma, (xs, ys) in self.branches.items():
                d2 = (xs - x0) ** 2 + (ys - y0) ** 2
                i = int(np.argmin(d2))
                t0 = mpmath.mpf(float(self.t[i]))
                candidates = [t0]

                def slope(t, sigma=sigma):
                    (x, y), (dx, dy) = self.point(t, sigma), self.tangent(t, sigma)
                    return (x - px) * dx + (y - py) * dy

                try:
                    step = mpmath.mpf(self.T_RANGE) / self.SAMPLES
                    candidates.append(mpmath.findroot(
                        slope, (t0 - step, t0 + step), solver="secant",
                        tol=mpmath.mpf(10) ** -40, maxsteps=50))
                except (ValueError, ZeroDivisionError):
                    pass
                for t in candidates:
                    x, y = self.point(t, sigma)
                    best = min(best, float(mpmath.hypot(x - px, y - py)))
                if best <= bound:
                    break
        return best


# -- 1. certified bounds of the star's boundary, checked independently --------------------


@pytest.fixture(scope="module")
def star_curve():
    return StarEnvelope()


@pytest.mark.parametrize("tol", [1e-3, 1e-6, 1e-9])
def test_star_boundary_polylines_are_within_their_certified_bound(star, star_curve, tol):
    lines = star.boundary_polylines(tol)
    assert {line.arc.id for line in lines} == {a.id for a in star.boundary()}
    for line in lines:
        assert 0 < line.bound <= tol
        assert len(line.points) >= 2
        assert 0 <= line.sample_index < len(line.points)
        xs = [p[0] for p in line.points]
        assert xs == sorted(xs), "an arc is x-monotone, its polyline runs left to right"
        for x0, y0 in line.points:
            d = star_curve.distance(x0, y0, line.bound)
            assert d <= line.bound + 1e-12, (
                f"vertex ({x0!r}, {y0!r}) of arc {line.arc.id} is {d:.3e} from Γ, "
                f"certified bound {line.bound:.3e}")


def test_star_region_boundary_polylines_match_vertices(star):
    """Consecutive boundary polylines share end vertices with the graph."""
    for line in star.boundary_polylines(1e-3):
        for end, vid in ((line.points[0], line.arc.left), (line.points[-1], line.arc.right)):
            assert math.dist(end, vertex_xy(star, vid)) <= 1e-3


# -- 2. every arc of the star window ------------------------------------------------------


def test_star_all_arcs_approximated(star, star_curve):
    tol = 1e-4
    assert len(star.edges()) > len(star.boundary())  # internal arcs are included
    for arc in star.edges():
        line = approximate_arc(star.sweep, arc, tol)
        assert line.arc.id == arc.id
        assert 0 < line.bound <= tol
        assert math.dist(line.points[0], vertex_xy(star, arc.left)) <= tol
        assert math.dist(line.points[-1], vertex_xy(star, arc.right)) <= tol
        xs = [p[0] for p in line.points]
        assert xs == sorted(xs)
        # The sample vertex lies where the arc's sample x says.
        assert line.points[line.sample_index][0] == pytest.approx(float(arc.sample_x), abs=tol)
        # Spot check against the independent envelope: first, sample and last vertex.
        for x0, y0 in (line.points[0], line.points[line.sample_index], line.points[-1]):
            assert star_curve.distance(x0, y0) <= line.bound + 1e-12


def test_approximate_arc_rejects_a_non_positive_tolerance(circles):
    with pytest.raises(ValueError):
        approximate_arc(circles.sweep, circles.edges()[0], 0.0)


# -- 3. two circles: the annulus ----------------------------------------------------------


@pytest.mark.parametrize("tol", [1e-3, 1e-5])
def test_circles_region_is_the_annulus(circles, tol):
    r = circles.region(tol)
    assert r.geom_type == "Polygon"
    assert r.is_valid
    assert len(r.interiors) == 1
    assert abs(r.area - 2 * math.pi) <= tol * CIRCLES_PERIMETER + 1e-9
    assert r.contains(shapely.geometry.Point(1, 0))
    assert r.contains(shapely.geometry.Point(0, 1.4))
    assert not r.contains(shapely.geometry.Point(0, 0))
    assert not r.contains(shapely.geometry.Point(2, 0))
    # Boundary vertices are within tol of the true circles.
    for line in circles.boundary_polylines(tol):
        for x, y in line.points:
            rho = math.hypot(x, y)
            assert min(abs(rho - 1.5), abs(rho - 0.5)) <= line.bound + 1e-12


# -- 4. GeoJSON faces tile the window -----------------------------------------------------


@pytest.mark.parametrize("which", ["star", "circles"])
def test_faces_geojson_tiles_the_window(which, request):
    s = request.getfixturevalue(which)
    gj, tol = request.getfixturevalue(f"{which}_geojson")
    assert gj["type"] == "FeatureCollection"
    assert gj["features"]
    degree_of = {f.id: f.degree for f in s.faces()}
    polygons = []
    perimeter = 0.0
    for feature in gj["features"]:
        assert feature["type"] == "Feature"
        geom = feature["geometry"]
        assert geom["type"] == "Polygon"
        for ring in geom["coordinates"]:
            assert len(ring) >= 4
            assert ring[0] == ring[-1], "GeoJSON rings are closed"
        props = feature["properties"]
        assert isinstance(props["degree"], int) and not isinstance(props["degree"], bool)
        assert props["degree"] >= 0
        assert props["degree"] % 2 == 0, "closed curves (or lines) cover with even degree"
        assert props["degree"] == degree_of[props["face"]]
        # Validity is tested separately (below); the tiling checks need valid geometry.
        poly = shapely.make_valid(polygon_of(feature))
        assert poly.area > 0
        sample = shapely.geometry.Point(*(float(Fraction(c)) for c in props["sample"]))
        assert poly.contains(sample) or poly.distance(sample) <= tol
        polygons.append(poly)
        perimeter += poly.length
    assert len({f["properties"]["face"] for f in gj["features"]}) == len(polygons)
    window = window_box(s)
    slack = 1e-9 * window.area + tol * perimeter
    assert abs(sum(p.area for p in polygons) - window.area) <= slack
    for p, q in combinations(polygons, 2):
        assert p.intersection(q).area <= slack
    union = shapely.ops.unary_union(polygons)
    assert window.difference(union).area <= slack
    assert union.difference(window).area <= slack


@pytest.mark.parametrize("which", [
    # Regression: the star's degree-2 face is pinched at (0, 1.1295); it used to be
    # written as one self-touching ring instead of a shell and a hole touching it.
    "star",
    "circles",
])
def test_faces_geojson_polygons_are_valid(which, request):
    gj, _ = request.getfixturevalue(f"{which}_geojson")
    for feature in gj["features"]:
        poly = polygon_of(feature)
        assert poly.is_valid, (feature["properties"], explain_validity(poly))


def test_circles_geojson_degrees(circles_geojson):
    gj, _ = circles_geojson
    by_degree = sorted((f["properties"]["degree"], polygon_of(f).area) for f in gj["features"])
    # Faces inside the window: the annulus (degree 2), the inner disc and the rest (0).
    assert [d for d, _ in by_degree] == [0, 0, 2]
    annulus = by_degree[-1][1]
    assert abs(annulus - 2 * math.pi) <= 1e-3 * CIRCLES_PERIMETER + 1e-9


# -- 5. pictures through the command line -------------------------------------------------


@pytest.mark.parametrize("ext", ["png", "svg"])
def test_plot_cli_writes_picture(ext, tmp_path, capsys):
    out = tmp_path / f"annulus.{ext}"
    code = main(["plot", CIRCLE, HALF_CIRCLE, "--window", "-3", "3", "-3", "3",
                 "--tol", "0.02", "--internal", "--out", str(out)])
    assert code == 0
    assert out.exists() and out.stat().st_size > 0
    assert str(out) in capsys.readouterr().out
    if ext == "png":
        import matplotlib.image

        pixels = matplotlib.image.imread(out)
        height, width = pixels.shape[:2]
        assert width > 300 and height > 300
        assert pixels.std() > 0, "the picture is not blank"
    else:
        text = out.read_text()
        assert "<svg" in text and "</svg>" in text


def test_plot_cli_bad_extension_exits_2(tmp_path, capsys):
    out = tmp_path / "annulus.jpg"
    try:
        code = main(["plot", CIRCLE, HALF_CIRCLE, "--out", str(out)])
    except SystemExit as exc:  # argparse-style exit is acceptable too
        code = exc.code
    assert code == 2
    err = capsys.readouterr().err
    assert err.startswith("error:")
    assert "Traceback" not in err
    assert not out.exists()


def test_plot_api_on_star(star, tmp_path):
    out = star.plot(tmp_path / "star.svg", tol=1e-3, title="star")
    assert out.exists() and out.stat().st_size > 0
    with pytest.raises(ValueError):
        star.plot(tmp_path / "star.jpg", tol=1e-3)


# -- 6. the star's region against its faces -----------------------------------------------


def test_star_region_against_faces(star, star_geojson):
    tol = 1e-6
    r = star.region(tol)
    assert r.is_valid
    window = window_box(star)
    gj, gj_tol = star_geojson
    zero = [f for f in gj["features"] if f["properties"]["degree"] == 0]
    positive = [f for f in gj["features"] if f["properties"]["degree"] > 0]
    assert len(zero) == 1, "the only degree-0 face in the window is the top cap"
    cap = polygon_of(zero[0])
    assert cap.centroid.y > 1.13  # above y2 ≈ 1.1295
    perimeter = sum(polygon_of(f).length for f in gj["features"])
    slack = gj_tol * perimeter + tol * r.length + 1e-9
    assert abs(r.area - (window.area - cap.area)) <= slack
    assert abs(r.area - sum(polygon_of(f).area for f in positive)) <= slack
    assert r.symmetric_difference(window.difference(cap)).area <= slack
    # Points of known degree (docs/design.md): degree 2 at (0, 0.8), 6 at (0, 0.95), 0 at (0, 1.2).
    assert r.contains(shapely.geometry.Point(0, 0.8))
    assert r.contains(shapely.geometry.Point(0, 0.95))
    assert not r.contains(shapely.geometry.Point(0, 1.2))


def test_jupyter_shows_an_analysis_as_its_picture(circles):
    # Issue 30: in Jupyter an analysis shows its picture (_repr_svg_, as shapely does): the
    # plot as SVG text; a refused input falls back to the text repr (None).
    from minkowski_exact import minkowski_sum

    svg = circles._repr_svg_()
    assert svg is not None and "<svg" in svg and "</svg>" in svg
    assert minkowski_sum("cos(t), sin(t)", "cos(t), sin(t)")._repr_svg_() is None  # Example 2


_FLOATS = st.floats(min_value=-1e6, max_value=1e6, allow_nan=False, allow_infinity=False)


#: coordinates of every size, from subnormal to 1e150 (the TwoProduct path's range check
#: sends the extreme ones to the integer sum)
_WIDE_FLOATS = st.floats(min_value=-1e150, max_value=1e150, allow_nan=False,
                         allow_infinity=False)


@settings(max_examples=300, deadline=None)
@given(st.lists(st.tuples(_FLOATS, _FLOATS) | st.tuples(_WIDE_FLOATS, _WIDE_FLOATS),
                min_size=0, max_size=12))
# tiny coordinates, whose products' low parts underflow: TwoProduct is not exact there
@example([(-4.72935826013301e-152, 7.220442168506446e-164),
          (2.697213165703769e-155, -2.2012655822557426e-171),
          (3.4282295073918514e-169, -6.812001204754377e-153),
          (-9.1442194132108e-171, 6.471410224665288e-163)])
def test_exact_shoelace_is_the_rounded_exact_sum(coords):
    """The shoelace of a float ring (TwoProduct and fsum; the integer sum outside its
    range) and the integer sum itself equal the exact sum in Fractions, rounded once (so
    its sign is the exact area's)."""
    from minkowski_exact.export import _exact_shoelace, _integer_shoelace

    exact = sum((Fraction(x0) * Fraction(y1) - Fraction(x1) * Fraction(y0)
                 for (x0, y0), (x1, y1) in zip(coords, coords[1:] + coords[:1], strict=True)),
                Fraction(0))
    assert _exact_shoelace(coords) == float(exact)
    assert _integer_shoelace(coords) == float(exact)


def test_exact_shoelace_of_a_long_ring_with_cancellation():
    """46,000 knots near (10⁸, 10⁸) (each product ~10¹⁶, the area ~10⁴: the float sum of
    the products loses everything): the TwoProduct sum equals the exact one."""
    import random

    from minkowski_exact.export import _exact_shoelace

    rng = random.Random(5)
    coords = [(1e8 + rng.random(), 1e8 + rng.random()) for _ in range(46_000)]
    exact = sum((Fraction(x0) * Fraction(y1) - Fraction(x1) * Fraction(y0)
                 for (x0, y0), (x1, y1) in zip(coords, coords[1:] + coords[:1], strict=True)),
                Fraction(0))
    assert _exact_shoelace(coords) == float(exact)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(_FLOATS, _FLOATS), min_size=1, max_size=8),
       st.sampled_from(range(4)))
def test_points_mapped_back_are_the_exact_images_rounded_once(points, k):
    """``Rotation.back_floats`` in integers: each coordinate is Rᵀ of the float point in
    exact Fractions, rounded once, and the move is within the ulps it reports."""
    from minkowski_exact.frame import ROTATIONS

    frame = ROTATIONS[k]
    c, s = (Fraction(int(q.p), int(q.q)) for q in (frame.c, frame.s))
    out, moved = frame.back_floats(points)
    for (px, py), (rx, ry) in zip(points, out, strict=True):
        x, y = c * Fraction(px) + s * Fraction(py), c * Fraction(py) - s * Fraction(px)
        assert (rx, ry) == (float(x), float(y))
        assert math.hypot(float(x - Fraction(rx)), float(y - Fraction(ry))) <= moved


def test_regression_a_knot_of_a_two_piece_shape_stays_on_its_piece(monkeypatch):
    """A shape of exactly two pieces has two charts per curve, which the polylines' knot
    normalization took for a closed curve and its chart at infinity: a knot with |t| > 2
    moved to the *other* piece at −1/t, and the continuation from it followed that
    piece's arc (0.4 away, with a bound of 4e-4). Here the lens (two arcs with t in
    [1/3, 3]) ⊕ a circle in three arcs, with the exact-circle and explicit shortcuts off so
    that every arc goes through the general method: every point of every arc's polyline
    lies in the box of the arc's end vertices (each arc is x- and y-monotone), within its
    bound."""
    import minkowski_exact.approximate as approximate
    from minkowski_exact import minkowski_sum
    from minkowski_exact.curves import PiecewiseCurve, Shape

    monkeypatch.setattr(approximate, "exact_circle", lambda pair: None)
    monkeypatch.setattr(approximate, "explicit_curve", lambda pair: None)
    split = PiecewiseCurve.parse("cos(t), sin(t); t in [0, pi/2] | cos(t), sin(t); t in "
                                 "[pi/2, pi] | cos(t), sin(t); t in [-pi, 0]")
    lens = PiecewiseCurve.parse(
        "(59/560*t^2 - t/2 + 269/560)/(t^2 + 1), (-29/80*t^2 + 3/8*t + 11/80)/(t^2 + 1); "
        "t in [1/3, 3] | (-109/560*t^2 - t/2 + 101/560)/(t^2 + 1), "
        "(-11/80*t^2 + 3/8*t + 29/80)/(t^2 + 1); t in [-3, -1/3]")
    s = minkowski_sum(Shape((split,)), Shape((lens,)), filled=True)
    s.faces()
    frame = s.frame
    for arc in s.sweep.arcs:
        line = s.polylines.get(arc, 1e-3)
        ends = [s.sweep.vertices[v] for v in (arc.left, arc.right)]
        xs = sorted(float(v.x.mid()) for v in ends)
        ys = sorted(float(v.y.mid()) for v in ends)
        slack = line.bound + 1e-9
        for point in line.points:  # the user's frame: back to the sweep's
            x, y = (float(c) for c in frame.turn_point(
                tuple(fmpq(*p.as_integer_ratio()) for p in point)))
            assert xs[0] - slack <= x <= xs[1] + slack and ys[0] - slack <= y <= ys[1] + slack


def test_regression_a_tolerance_below_the_float_rounding_ground_through_knots(tmp_path, capsys):
    """A triangle at (10⁸, 10⁸) ⊕ a unit triangle (hunt of session 19): at tol 1e-9 the
    float rounding of the coordinates (≈ 1.2e-7) alone exceeds the tolerance, so no
    subdivision can meet it; the polylines split each segment 200,000 times for tens of
    seconds and then raised "more than 200000 knots on one arc". Now a clear InputError at
    once, and a tolerance above the rounding is met (area 4.5 up to the floats' area)."""
    from minkowski_exact import minkowski_sum
    from minkowski_exact.curves import PiecewiseCurve
    from minkowski_exact.errors import InputError

    m = 10**8
    s = minkowski_sum(PiecewiseCurve.polygon([(m, m), (m + 2, m), (m, m + 2)]),
                      PiecewiseCurve.polygon([(0, 0), (1, 0), (0, 1)]), filled=True)
    with pytest.raises(InputError, match="below the float rounding of coordinates"):
        s.region(1e-9)
    assert s.region(1e-6).area == pytest.approx(4.5, abs=1e-5)
    assert main(["region", "polygon(100000000 100000000, 100000002 100000000, "
                 "100000000 100000002)", "polygon(0 0, 1 0, 0 1)", "--filled", "--tol",
                 "1e-9", "--out", str(tmp_path / "sum.geojson")]) == 2
    assert "below the float rounding" in capsys.readouterr().err


def test_a_polygon_sums_region_has_its_corners_only():
    """A filled polygon sum's region rings had every sample of a straight arc and every
    regular crossing of a critical line as vertices (545 points for random 40 ⊕ 20,
    helper-18's hunt): now only the corners — as many as shapely's simplify(0) leaves,
    which drops collinear points — and the same region. [0, 2] × [0, 1] ⊕ the unit square
    is the rectangle [0, 3] × [0, 2] with its four corners."""
    from benchmarks.polygon_sums import random_simple
    from minkowski_exact import minkowski_sum
    from minkowski_exact.curves import PiecewiseCurve

    def region(a, b):
        return minkowski_sum(PiecewiseCurve.polygon(a), PiecewiseCurve.polygon(b),
                             filled=True).region(1e-9)

    box = region([(0, 0), (2, 0), (2, 1), (0, 1)], [(0, 0), (1, 0), (1, 1), (0, 1)])
    corners = sorted((round(x, 12) + 0.0, round(y, 12) + 0.0) for x, y in box.exterior.coords[:-1])
    assert corners == [(0, 0), (0, 2), (3, 0), (3, 2)]  # (the map back rounds: 1e-16)
    r = region(random_simple(40, 3), random_simple(20, 4, 40))
    rings = [p.exterior for p in getattr(r, "geoms", [r])]
    simple = r.simplify(0)
    assert sum(len(g.coords) for g in rings) == sum(
        len(p.exterior.coords) for p in getattr(simple, "geoms", [simple]))
    assert r.symmetric_difference(simple).area < 1e-9
    assert r.area == pytest.approx(14452.8277110, rel=1e-12)


def test_a_round_corners_polyline_has_every_chord_within_its_bound():
    """The offset of a polygon with reflex corners by r = 5 at 1e-6: the arcs on exact
    circles (corner copies, `approximate.exact_circle`) have thousands of knots on their
    circle, whose chords share one bound (their widest angle's sagitta); every knot lies
    within the bound of its circle and so does every chord's midpoint (its sagitta), and
    the bound is at most the tolerance."""
    from minkowski_exact import minkowski_sum
    from minkowski_exact.approximate import exact_circle
    from minkowski_exact.curves import PiecewiseCurve

    polygon = [(0, 0), (60, 0), (60, 40), (35, 12), (20, 45), (0, 30)]
    s = minkowski_sum(PiecewiseCurve.polygon(polygon), "5*cos(t), 5*sin(t)", filled=True)
    tol, knots = 1e-6, 0
    for line in s.boundary_polylines(tol):
        circle = exact_circle(line.arc.sample_pair)
        if circle is None:
            continue
        # (the sweep's frame may be turned: the polylines are the user's)
        (cx, cy), r = map(float, s.frame.back_point(circle[0])), math.sqrt(float(circle[1]))
        assert line.bound <= tol
        knots += len(line.points)
        for (x0, y0), (x1, y1) in itertools.pairwise(line.points):
            for x, y in ((x0, y0), ((x0 + x1) / 2, (y0 + y1) / 2)):
                assert abs(math.hypot(x - cx, y - cy) - r) <= line.bound + 1e-12
    assert knots > 5_000  # the region's cost: why the chords share one bound


def test_regression_the_circle_shortcut_serves_a_tight_tolerance(monkeypatch):
    """At 1e-9 every arc on a known circle (a disk with the unit circle drawn once each
    way inside, ⊕ the circle of radius 1/4) gets its polyline from the circle's knots:
    the shared bound of their chords was once taken on a ball of angles [0, widest]
    (first order in its radius), over the tolerance, and each arc fell to the general
    method (93 s instead of 2.6 s)."""
    import minkowski_exact.approximate as approximate
    from minkowski_exact import minkowski_sum
    from minkowski_exact.curves import Curve, Shape

    served = []
    on_circle = approximate._ArcApproximator._on_circle

    def recording(self, *args):
        line = on_circle(self, *args)
        served.append(line is not None)
        return line

    monkeypatch.setattr(approximate._ArcApproximator, "_on_circle", recording)
    shape = Shape((Curve.circle(2), Curve.circle(1), Curve.parse("cos(t), -sin(t)")))
    region = minkowski_sum(shape, Curve.circle(fmpq(1, 4)), filled=True).region(1e-9)
    assert served and all(served)
    assert abs(region.area - math.pi * 81 / 16) <= 1e-9 * math.pi * 9 / 2 + 1e-12
