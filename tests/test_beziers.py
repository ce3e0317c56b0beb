"""Certified cubic Béziers of explicit runs (:mod:`minkowski_exact.beziers`) and the boundary
curves made of them, checked against independent distances: the exact curve sampled densely
(shapely's exact point-to-polyline distance, the chords' sagitta bounded from the samples),
closed forms (a circle's offset is a circle) and degree elevation (a translated quadratic is
a cubic)."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
import shapely
import shapely.geometry
from flint import fmpq
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from minkowski_exact.analysis import minkowski_sum
from minkowski_exact.beziers import Cubic, ExplicitCurve, fit_cubics
from minkowski_exact.curves import Curve, Shape

DEJAVU = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"


def _cubic_points(cubics: list[Cubic], n: int) -> np.ndarray:
    s = np.linspace(0.0, 1.0, n)[:, None]
    out = []
    for cubic in cubics:
        p0, p1, p2, p3 = (np.array(c) for c in cubic.controls)
        out.append((1 - s) ** 3 * p0 + 3 * (1 - s) ** 2 * s * p1 + 3 * (1 - s) * s * s * p2
                   + s**3 * p3)
    return np.concatenate(out)


def _sagitta(points: np.ndarray) -> float:
    """An estimate of the most a dense polyline's chords stray from the smooth curve
    through its points: chord² · κ / 8, κ from the turn between consecutive chords."""
    chords = np.diff(points, axis=0)
    lengths = np.hypot(*chords.T)
    cross = chords[:-1, 0] * chords[1:, 1] - chords[:-1, 1] * chords[1:, 0]
    turn = np.abs(np.arctan2(cross,
                             np.sum(chords[:-1] * chords[1:], 1)))
    curvature = turn / np.maximum(lengths[1:], 1e-300)
    return float(np.max(lengths[1:] ** 2 * curvature / 8, initial=0.0))


def _distances(points: np.ndarray, polyline: np.ndarray) -> np.ndarray:
    """The exact distance of each point to a polyline (shapely's nearest segment in an
    STRtree of its segments)."""
    segments = shapely.linestrings(np.stack([polyline[:-1], polyline[1:]], 1))
    _, distances = shapely.STRtree(segments).query_nearest(shapely.points(points),
                                                          return_distance=True,
                                                          all_matches=False)
    return distances


def assert_within(exact: np.ndarray, cubics: list[Cubic], bound: float) -> None:
    """Every point of either within ``bound`` of the other (the allowance: both
    polylines' sagittas, each asserted negligible)."""
    drawn = _cubic_points(cubics, 20_000)
    allowance = _sagitta(exact) + _sagitta(drawn)
    assert allowance < 1e-8
    to_exact = _distances(drawn[::37], exact)
    to_drawn = _distances(exact[::50], drawn)
    assert to_exact.max() <= bound + allowance
    assert to_drawn.max() <= bound + allowance
    for first, second in itertools.pairwise(cubics):
        assert first.controls[3] == second.controls[0]


def test_translate_of_a_quadratic_is_its_degree_elevation():
    quadratic = Curve.bezier([(1, 0), (1, 1), (0, 1)])
    copy = ExplicitCurve(quadratic, (fmpq(3), fmpq(-2)))  # a translate
    (cubic,) = fit_cubics(copy, 0.0, 1.0, 1e-9)
    expected = [(4, -2), (4, -2 + 2 / 3), (3 + 2 / 3, -1), (3, -1)]
    assert np.allclose(cubic.controls, expected, atol=1e-14, rtol=0)
    assert cubic.bound < 1e-14


@pytest.mark.parametrize("side", [1, -1])
def test_offset_of_a_quarter_circle_is_a_circle(side):
    """The unit circle's quarter t ∈ [0, 1] ((1 − t², 2t)/(1 + t²)) offset by r = 1/10
    along N = (−y′, x′) (inwards for a counter-clockwise circle): the circle of radius
    1 − side·r, every drawn point within the bound of it, from (R, 0) to (0, R)."""
    r, tol = 0.1, 1e-6
    offset = ExplicitCurve.round_pen(Curve.circle(), (0, 0), fmpq(1, 100), side)
    cubics = fit_cubics(offset, 0.0, 1.0, tol)
    assert cubics is not None and len(cubics) <= 3
    bound = max(c.bound for c in cubics)
    assert bound <= tol
    radius = 1 - side * r
    drawn = _cubic_points(cubics, 2000)
    assert np.max(np.abs(np.hypot(*drawn.T) - radius)) <= bound + 1e-15
    assert np.allclose(cubics[0].controls[0], (radius, 0), atol=1e-15, rtol=0)
    assert np.allclose(cubics[-1].controls[3], (0, radius), atol=1e-15, rtol=0)
    phi = np.linspace(0, math.pi / 2, 200_000)
    assert_within(radius * np.column_stack([np.cos(phi), np.sin(phi)]), cubics, bound)


def test_taylor_remainder_is_not_cut_by_the_series_cap():
    """Regression: python-flint cuts every arb_series result to flint.ctx.cap terms (10),
    so the order-10 remainder came back missing and counted as 0: the line cubic from
    (−1, 0) to (1, 0) against the translate of t ↦ (t, t¹⁰/1000) was "proved" within
    3e-17 of it, where the true distance is 1/1000 (at t = ±1)."""
    import flint

    from minkowski_exact.beziers import _proven_bound

    piece = Curve.parse("t, t^10/1000")
    line = ((-1.0, 0.0), (-1 / 3, 0.0), (1 / 3, 0.0), (1.0, 0.0))
    cap = flint.ctx.cap
    bound = _proven_bound(ExplicitCurve(piece, (fmpq(0), fmpq(0))), -1.0, 1.0, line,
                          (0.0,) * 7, 1.0)
    assert bound is not None and 1e-3 <= bound <= 1.001e-3
    assert flint.ctx.cap == cap  # restored


def test_fit_of_a_run_with_decreasing_parameter():
    """Regression: a run from w0 = 1 down to 0 (the boundary runs a piece backwards) was
    never cut, its halves' test asked a < middle < b."""
    offset = ExplicitCurve.round_pen(Curve.bezier([(1, 0), (1, 1), (0, 1)]), (0, 0),
                                     fmpq(1, 2500), 1)
    cubics = fit_cubics(offset, 1.0, 0.0, 1e-7)
    assert cubics is not None and len(cubics) >= 2
    assert np.allclose(cubics[0].controls[0], (0, 0.98), atol=1e-15, rtol=0)
    assert_within(offset.points(np.linspace(1.0, 0.0, 200_000)), cubics,
                  max(c.bound for c in cubics))


_coordinate = st.integers(-40, 40).map(lambda n: fmpq(n, 20))


@settings(max_examples=20, deadline=None)
@given(controls=st.lists(st.tuples(_coordinate, _coordinate), min_size=3, max_size=4),
       radius=st.integers(1, 20).map(lambda n: fmpq(n, 200)), side=st.sampled_from([1, -1]),
       tol=st.sampled_from([1e-4, 1e-6]))
def test_fitted_offsets_are_within_their_bounds(controls, radius, side, tol):
    """Random quadratic and cubic pieces ⊕ circles, either side: whatever is fitted is
    within its bound of the exact offset, both ways; where the offset is smooth and
    regular (the piece's radius of curvature stays above 2r) a fit is found."""
    assume(len(set(controls)) == len(controls))
    try:
        piece = Curve.bezier(controls)
    except Exception:  # a piece with a vanishing tangent: not a regular curve
        assume(False)
    offset = ExplicitCurve.round_pen(piece, (0, 0), radius * radius, side)
    w = np.linspace(0.0, 1.0, 100_000)
    exact = offset.points(w)
    bend, speed = (np.polynomial.polynomial.polyval(w, [float(c) for c in p.coeffs()] or [0.0])
                   for p in (piece.curvature_numerator(), piece.speed_squared()))
    gentle = np.all(np.abs(bend) / speed**1.5 * 2 * float(radius) < 1)  # κ·2r < 1
    cubics = fit_cubics(offset, 0.0, 1.0, tol)
    if gentle:
        assert cubics is not None
    if cubics is not None:
        bound = max(c.bound for c in cubics)
        assert bound <= tol
        assume(_sagitta(exact) < 1e-8)  # a piece too bent for the dense check's chords
        assert_within(exact, cubics, bound)


@pytest.mark.skipif(not __import__("os").path.exists(DEJAVU), reason="no DejaVu Sans")
def test_glyph_tube_is_cubics_at_distance_r_from_the_outline():
    """The o of DejaVu Sans ⊕ the circle of radius 1/50 em (the tube): its boundary is
    the points at distance exactly r from the outline; as curves at 1e-6 em it is cubic
    Béziers only, at most two per offset piece (kurbo's count, 64 at that tolerance, is
    the anchor: ≤ 2 × 64), every drawn point within the bound of distance r."""
    from minkowski_exact.outlines import glyph_outline

    s = minkowski_sum(Shape.from_glyph(DEJAVU, "o"), "cos(t)/50, sin(t)/50")
    paths = s.boundary_curves(1e-6)
    segments = [seg for path in paths for seg in path.segments]
    assert {seg.kind for seg in segments} == {"bezier"}
    assert len(paths) == 4 and len(segments) <= 128
    bound = max(p.bound for p in paths)
    assert bound <= 1e-6
    pieces = []
    t = np.linspace(0.0, 1.0, 20_000)[:, None]
    for contour in glyph_outline(DEJAVU, "o"):
        for p0, p1, p2 in contour:
            p0, p1, p2 = (np.array([float(c) for c in p]) for p in (p0, p1, p2))
            pieces.append((1 - t) ** 2 * p0 + 2 * (1 - t) * t * p1 + t * t * p2)
    allowance = max(_sagitta(p) for p in pieces)
    assert allowance < 1e-9
    drawn = _cubic_points([Cubic(tuple(seg.points), seg.bound) for seg in segments], 64)
    distance = np.min([_distances(drawn, piece) for piece in pieces], axis=0)
    assert np.max(np.abs(distance - 1 / 50)) <= bound + allowance


def test_elliptic_pen_offset_is_the_affine_image_of_the_round_one():
    """The pen v = M·(cos t, sin t) (an ellipse turned by M): its point with outward
    normal n is M·Mᵀn/|Mᵀn| (the unit circle's point in the direction Mᵀn, mapped by M),
    an independent form of pen_ellipse's G·n/sqrt(nᵀGn); the piece's copies are within
    their bounds of it."""
    from minkowski_exact.beziers import pen_ellipse

    pen = Curve.parse("cos(t)/20 + sin(t)/40, cos(t)/20 - sin(t)/40")
    centre, matrix = pen_ellipse(pen)
    assert centre == (0, 0) and matrix == (fmpq(5, 1600), fmpq(3, 1600), fmpq(5, 1600))
    piece = Curve.bezier([(0, 0), (1, 1), (2, 0)])
    m = np.array([[1 / 20, 1 / 40], [1 / 20, -1 / 40]])
    w = np.linspace(0.0, 1.0, 200_000)
    base = np.column_stack([2 * w, 2 * w * (1 - w)])
    for side in (1, -1):
        normal = side * np.column_stack([-(2 - 4 * w), np.full_like(w, 2.0)])  # (−y′, x′)
        image = normal @ m  # rows: (Mᵀn)ᵀ
        exact = base + (image / np.hypot(*image.T)[:, None]) @ m.T
        cubics = fit_cubics(ExplicitCurve(piece, centre, matrix, side), 0.0, 1.0, 1e-6)
        assert cubics is not None
        bound = max(c.bound for c in cubics)
        assert bound <= 1e-6
        assert_within(exact, cubics, bound)


def _path_area(path) -> float:
    """(1/2)∮(x dy − y dx) over a closed boundary path of lines, cubics and polylines (a
    cubic's part integrated in the power basis)."""
    from numpy.polynomial import polynomial as poly

    total = 0.0
    for seg in (c for s in path.segments for c in (s.cubics or (s,))):  # an ellipse's cubics
        if seg.kind == "bezier":
            (x0, y0), (x1, y1), (x2, y2), (x3, y3) = seg.points
            x = [x0, 3 * (x1 - x0), 3 * (x2 - 2 * x1 + x0), x3 - 3 * x2 + 3 * x1 - x0]
            y = [y0, 3 * (y1 - y0), 3 * (y2 - 2 * y1 + y0), y3 - 3 * y2 + 3 * y1 - y0]
            integrand = poly.polysub(poly.polymul(x, poly.polyder(y)),
                                     poly.polymul(y, poly.polyder(x)))
            total += poly.polyval(1.0, poly.polyint(integrand)) / 2
        else:
            pts = seg.points if seg.kind == "polyline" else (seg.start, seg.end)
            total += sum(p[0] * q[1] - q[0] * p[1] for p, q in itertools.pairwise(pts)) / 2
    return total


def test_square_with_an_elliptic_nib_has_the_mixed_area():
    """The unit square ⊕ the filled ellipse of semi-axes 1/4, 1/8 (a nib): area
    1 + 2·(1/4) + 2·(1/8) + π/32 (the square, four strips of the ellipse's widths, the
    ellipse), from the boundary curves by Green's formula (on the elliptic arcs' certified
    cubics); its corners' copies are the ellipse's quarters, exactly."""
    s = minkowski_sum("polygon(0 0, 1 0, 1 1, 0 1)", "cos(t)/4, sin(t)/8", filled=True)
    (path,) = s.boundary_curves(1e-6)
    kinds = [seg.kind for seg in path.segments]
    assert kinds.count("line") == kinds.count("ellipse") == 4 and len(kinds) == 8
    assert all({c.kind for c in seg.cubics} == {"bezier"} for seg in path.segments
               if seg.kind == "ellipse")
    perimeter = 2 * (1 + 1) + math.pi * (3 * (1 / 4 + 1 / 8) - math.sqrt(
        (3 / 4 + 1 / 8) * (1 / 4 + 3 / 8)))  # Ramanujan's, well within the slack
    expected = 1 + 1 / 2 + 1 / 4 + math.pi / 32
    cubics = max(c.bound for seg in path.segments for c in seg.cubics)
    assert abs(_path_area(path) - expected) <= cubics * perimeter * 1.01 + 1e-12


def test_glyph_with_an_elliptic_nib_is_cubics():
    """DejaVu's o ⊕ a turned elliptic nib, filled: every boundary run is a copy of the
    nib along a piece (or a corner's copy of the nib), so cubics only, within 1e-6."""
    if not __import__("os").path.exists(DEJAVU):
        pytest.skip("no DejaVu Sans")
    s = minkowski_sum(Shape.from_glyph(DEJAVU, "o"),
                      "cos(t)/40 + sin(t)/80, cos(t)/40 - sin(t)/80", filled=True)
    paths = s.boundary_curves(1e-6)
    assert len(paths) == 2
    assert {seg.kind for path in paths for seg in path.segments} == {"bezier"}
    assert max(p.bound for p in paths) <= 1e-6
    area = sum(_path_area(p) for p in paths)
    region = s.region(1e-6)
    assert abs(area - region.area) <= 2e-6 * region.length


def test_pen_ellipse_of_half_a_split_pen():
    """Regression: a filled sum cuts a conic pen into two arcs (t in [−2, 1/2] and the
    rest); pen_ellipse took its points inside the domain only, found too few on that half
    and left the glyph's offsets as polylines."""
    from minkowski_exact.beziers import pen_ellipse
    from minkowski_exact.curves import Domain

    pen = Curve.parse("cos(t)/50, sin(t)/50")
    half = Curve(pen.X, pen.Y, pen.W, pen.param, Domain.arc(-2, fmpq(1, 2)))
    assert pen_ellipse(half) == pen_ellipse(pen) == ((0, 0), (fmpq(1, 2500), 0, fmpq(1, 2500)))
    assert pen_ellipse(Curve.parse("t, t^2")) is None  # a parabola
    assert pen_ellipse(Curve.parse("(1 + t^2)/(1 - t^2), 2*t/(1 - t^2); t in [-1/2, 1/2]")) \
        is None  # a hyperbola's arc


def test_square_with_an_elliptic_nib_in_dxf_is_lines_and_ellipses(tmp_path):
    """The unit square ⊕ the filled ellipse of semi-axes 1/4, 1/8 as a DXF: exactly 4
    LINE and 4 ELLIPSE entities (centres at the corners, major axis (1/4, 0), ratio 1/2,
    a quarter turn each), their area the mixed area within the bound; an SVG writes the
    elliptic arcs as their certified cubics."""
    import ezdxf

    from tests.cases import dxf_rings

    s = minkowski_sum("polygon(0 0, 1 0, 1 1, 0 1)", "cos(t)/4, sin(t)/8", filled=True)
    out = s.write_region(tmp_path / "nib.dxf", 1e-6)
    doc = ezdxf.readfile(out)
    region = [e for e in doc.modelspace() if e.dxf.layer == "REGION"]
    assert sorted(e.dxftype() for e in region) == ["ELLIPSE"] * 4 + ["LINE"] * 4
    bound = float(doc.header.custom_vars.get("HAUSDORFF_BOUND"))
    assert 0 < bound < 1e-13
    ellipses = [e for e in region if e.dxftype() == "ELLIPSE"]
    assert sorted((round(e.dxf.center.x, 12), round(e.dxf.center.y, 12)) for e in ellipses) \
        == [(0, 0), (0, 1), (1, 0), (1, 1)]
    for e in ellipses:
        assert abs(e.dxf.major_axis.x - 0.25) <= bound and abs(e.dxf.major_axis.y) <= bound
        assert abs(e.dxf.ratio - 0.5) <= 1e-15
        turn = (e.dxf.end_param - e.dxf.start_param) % (2 * math.pi)
        assert turn == pytest.approx(math.pi / 2, abs=1e-12)
    (ring,) = dxf_rings(doc, 1e-9)
    polygon = shapely.geometry.Polygon(ring)
    expected = 1 + 1 / 2 + 1 / 4 + math.pi / 32
    assert abs(polygon.area - expected) <= (bound + 1e-9) * polygon.length
    data = s.write_region(tmp_path / "nib.svg", 1e-6).read_text()
    assert " C " in data and " A " not in data


def test_svg_frame_holds_the_elliptic_arcs_bulge(tmp_path):
    """Regression: the SVG viewBox of curves took an elliptic arc's ends only, and cut off
    its bulge: the triangle (0 0, 1 0, 0 1) ⊕ the nib of semi-axes 1/4, 1/8 reaches
    y = 1 + 1/8 on the arc at its top corner."""
    import xml.etree.ElementTree as ET

    s = minkowski_sum("polygon(0 0, 1 0, 0 1)", "cos(t)/4, sin(t)/8", filled=True)
    x, y, w, h = (float(v) for v in ET.parse(s.write_region(tmp_path / "t.svg", 1e-6))
                  .getroot().get("viewBox").split())
    # the flipped document: y runs from −(ymax + pad) down to −(ymin − pad)
    assert y <= -1.125 and y + h >= 0.125 and x <= -0.25 and x + w >= 1.25


def test_ellipse_offset_is_cubics_at_distance_r():
    """Regression: a long run of the ellipse (2 cos t, sin t) ⊕ the circle of radius 1/10
    (t from −4.68 to 4.68) found no first part in the length search's five tries and was
    left as polylines; the search now goes on halving until a part fits. Every drawn point
    of both offsets is at distance 1/10 from the ellipse, within the bound."""
    s = minkowski_sum("2*cos(t), sin(t)", "cos(t)/10, sin(t)/10")
    paths = s.boundary_curves(1e-6)
    assert len(paths) == 2
    assert {seg.kind for p in paths for seg in p.segments} == {"bezier"}
    bound = max(p.bound for p in paths)
    assert bound <= 1e-6
    phi = np.linspace(0, 2 * math.pi, 400_001)
    ellipse = np.column_stack([2 * np.cos(phi), np.sin(phi)])
    drawn = _cubic_points([Cubic(tuple(seg.points), seg.bound) for p in paths
                           for seg in p.segments], 200)
    allowance = _sagitta(ellipse)
    assert allowance < 1e-9
    assert np.max(np.abs(_distances(drawn, ellipse) - 0.1)) <= bound + allowance
