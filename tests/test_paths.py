"""The boundary as paths (minkowski_exact.paths): chains oriented with the region on the
left, and exact lines and circular arcs where the boundary is exact, each within its
proven bound of the exact boundary, checked against closed forms computed here."""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

import numpy as np
import pytest
import shapely

from minkowski_exact import minkowski_sum
from minkowski_exact.cli import main
from tests.cases import rounded_rectangle

#: A triangle (counter-clockwise) and an L-hexagon with one reflex corner.
TRIANGLE = [(0, 0), (3, 0), (1, 2)]
L_SHAPE = [(0, 0), (4, 0), (4, 1), (1, 1), (1, 3), (0, 3)]
R = Fraction(1, 4)


def _spec(points) -> str:
    return "polygon(" + ", ".join(f"{x} {y}" for x, y in points) + ")"


def _distance_to_segment(p, a, b) -> float:
    (px, py), (ax, ay), (bx, by) = p, a, b
    t = max(0.0, min(1.0, ((px - ax) * (bx - ax) + (py - ay) * (by - ay))
                     / ((bx - ax) ** 2 + (by - ay) ** 2)))
    return math.dist(p, (ax + t * (bx - ax), ay + t * (by - ay)))


def _distance_to_polygon(p, polygon) -> float:
    return min(_distance_to_segment(p, a, b)
               for a, b in zip(polygon, polygon[1:] + polygon[:1], strict=True))


@pytest.mark.parametrize("polygon", [TRIANGLE, L_SHAPE], ids=["triangle", "L"])
def test_offset_curves_are_exact_lines_and_arcs_within_their_bounds(polygon):
    # The filled polygon ⊕ a disk of radius r: its boundary is exactly the points at
    # distance r from the polygon outside it; every line's ends and every arc's points lie
    # at distance r within the segment's bound, every arc is about a convex corner with
    # radius r, and the ring runs counter-clockwise (the region on its left).
    s = minkowski_sum(_spec(polygon), f"cos(t)*{R}, sin(t)*{R}", filled=True)
    (path,) = s.boundary_curves(1e-6)
    assert path.closed
    convex = 3 if polygon is TRIANGLE else 5
    kinds = sorted(segment.kind for segment in path.segments)
    assert kinds == ["arc"] * convex + ["line"] * len(polygon)
    for a, b in zip(path.segments, path.segments[1:] + path.segments[:1], strict=True):
        assert math.dist(a.end, b.start) <= a.bound + b.bound  # a chain
    area = 0.0
    for segment in path.segments:
        assert 0 < segment.bound < 1e-13
        if segment.kind == "line":
            for p in (segment.start, segment.end):
                assert abs(_distance_to_polygon(p, polygon) - float(R)) <= segment.bound
            (x0, y0), (x1, y1) = segment.start, segment.end
            area += (x0 * y1 - x1 * y0) / 2
            continue
        assert segment.center in [tuple(map(float, v)) for v in polygon]
        assert abs(segment.radius - float(R)) <= segment.bound
        a0, a1 = segment.angles
        turn = (a1 - a0) % (2 * math.pi) if segment.ccw else -((a0 - a1) % (2 * math.pi))
        assert segment.ccw and 0 < turn < math.pi
        for k in range(11):
            angle = a0 + turn * k / 10
            p = (segment.center[0] + segment.radius * math.cos(angle),
                 segment.center[1] + segment.radius * math.sin(angle))
            assert abs(_distance_to_polygon(p, polygon) - float(R)) <= segment.bound + 1e-15
        cx, cy = segment.center
        r = segment.radius
        # ½∮(x dy − y dx) along the arc, in closed form
        area += (r * r * turn + r * (cx * (math.sin(a1) - math.sin(a0))
                                     - cy * (math.cos(a1) - math.cos(a0)))) / 2
    # Steiner with the reflex corner's overlap: A + rP + (convex turns)·r²/2 − r² per
    # reflex right angle (its two edge strips overlap in an r × r square)
    shoelace = sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1)
                   in zip(polygon, polygon[1:] + polygon[:1], strict=True)) / 2
    perimeter = sum(math.dist(a, b) for a, b in zip(polygon, polygon[1:] + polygon[:1],
                                                     strict=True))
    r = float(R)
    expected = shoelace + r * perimeter + math.pi * r * r
    if polygon is L_SHAPE:
        expected += math.pi / 2 * r * r / 2 - r * r  # the extra convex quarter, the overlap
    assert area == pytest.approx(expected, abs=1e-12)


def _drawn_points(path) -> list[tuple[float, float]]:
    """Points along every segment of a path: a polyline's, 33 of each cubic, 11 of each
    circular arc."""
    points: list[tuple[float, float]] = []
    for g in path.segments:
        if g.kind == "polyline":
            points += g.points
        elif g.kind == "arc":
            a0, a1 = g.angles
            turn = (a1 - a0) % (2 * math.pi) if g.ccw else -((a0 - a1) % (2 * math.pi))
            points += [(g.center[0] + g.radius * math.cos(a0 + turn * k / 10),
                        g.center[1] + g.radius * math.sin(a0 + turn * k / 10))
                       for k in range(11)]
        else:
            p0, p1, p2, p3 = g.points
            for k in range(33):
                u = k / 32
                points.append(tuple((1 - u) ** 3 * a + 3 * (1 - u) ** 2 * u * b
                                    + 3 * (1 - u) * u * u * c + u**3 * d
                                    for a, b, c, d in zip(p0, p1, p2, p3, strict=True)))
    return points


def _closes(path) -> bool:
    """Consecutive segments join (the same vertex rounded by two maps back: an ulp)."""
    return all(math.dist(first.end, second.start) <= 1e-15
               for first, second in itertools.pairwise([*path.segments, path.segments[0]]))


def test_boundary_curves_of_two_circles_are_exact_arcs():
    # Circles about a and b of radii 1 and 1/2: J = 0 makes their normals parallel, so the
    # boundary is the two circles about a + b of radii 3/2 and 1/2, exactly
    # (`approximate.exact_circle`): each closed path two arcs (a whole turn is past one
    # arc's orientation test) about a + b, every drawn point on its circle.
    s = minkowski_sum("1 + cos(t), 2 + sin(t)", "-3 + cos(t)/2, 1/3 + sin(t)/2")
    paths = s.boundary_curves(1e-6)
    assert len(paths) == 2 and all(p.closed and _closes(p) for p in paths)
    center = (-2.0, 7 / 3)
    radii = []
    for path in paths:
        assert [g.kind for g in path.segments] == ["arc", "arc"]
        assert path.bound <= 1e-12
        for g in path.segments:  # its ends are the sweep's vertices, certified
            assert math.dist(g.center, center) <= 1e-15
            for end in (g.start, g.end):
                assert abs(math.dist(end, center) - g.radius) <= g.bound
        radii.append(path.segments[0].radius)
        assert all(abs(math.dist(p, center) - radii[-1]) <= 1e-12 for p in _drawn_points(path))
    assert sorted(radii) == pytest.approx([0.5, 1.5], abs=1e-15)
    # the polylines of the region are chords of those circles: the annulus' area
    region = s.region(1e-6)
    assert region.area == pytest.approx(2 * math.pi, abs=2e-6 * region.length)


def test_boundary_curves_of_a_circle_and_an_ellipse_are_cubics():
    # A unit circle ⊕ the ellipse of semi-axes 1/2, 1/3 (no corner, no straight piece, not
    # two circles): certified cubics, the arcs through a chart's point at infinity fitted
    # in the other chart, each path closing on itself. The outer boundary is where the
    # distance to the filled ellipse E is 1, the inner one where the farthest point of E
    # is at distance 1: checked on 200,000 points of E (a spacing of 1.3e-5: the
    # sampling's error below 1e-9).
    s = minkowski_sum("cos(t), sin(t)", "cos(t)/2, sin(t)/3")
    tol = 1e-4
    paths = s.boundary_curves(tol)
    assert len(paths) == 2 and all(p.closed and _closes(p) for p in paths)
    theta = np.linspace(0, 2 * np.pi, 200_000, endpoint=False)
    ellipse = np.column_stack([np.cos(theta) / 2, np.sin(theta) / 3])
    kinds = []
    for path in paths:
        assert {g.kind for g in path.segments} == {"bezier"}
        assert path.bound <= tol + 1e-12
        points = np.array(_drawn_points(path))
        outer = bool(np.hypot(*points[0]) > 1)
        kinds.append(outer)
        for z in points:
            d = np.linalg.norm(ellipse - z, axis=1)
            value = d.min() if outer else d.max()
            assert abs(value - 1) <= path.bound + 1e-9
    assert sorted(kinds) == [False, True]


def test_regression_svg_arcs_carry_the_readers_reconstruction_in_their_bound(tmp_path):
    # An SVG arc is rebuilt by its reader from its rounded end points and radius: near a
    # half turn (a cap) its centre moves by about sqrt(ε)·r, which the recorded bound
    # (~1e-15) did not cover, so SVG curves were refused. Now the writer rebuilds each
    # command's centre in arb, a reader's own rounding allowed for, and writes an arc
    # past about a quarter turn as two commands (each well conditioned). Read back
    # by svgelements (its own reconstruction, in floats), every point of every arc and
    # line is within the file's bound (plus float noise) of the exact stroke boundary:
    # at distance 1/10 from the segment from (0, 0) to (1, 1/3).
    import re

    from svgelements import Arc, Line, Path

    out = tmp_path / "stroke.svg"
    assert main(["stroke", "t, t/3; t in [0, 1]", "cos(t)/10, sin(t)/10", "--out",
                 str(out), "--boundary", "curves"]) == 0
    text = out.read_text()
    data = re.search(r'id="region"[^>]* d="([^"]+)"', text).group(1)
    bound = float(re.search(r'hausdorff-bound="([^"]+)"', text).group(1))
    assert data.count(" A ") == 4 and bound < 1e-12  # two caps, each as two halves
    worst = 0.0
    for segment in Path(data):
        if isinstance(segment, (Arc, Line)):
            for k in range(33):
                p = segment.point(k / 32)
                t = min(1.0, max(0.0, (p.x + p.y / 3) / (1 + 1 / 9)))
                worst = max(worst, abs(math.hypot(p.x - t, p.y - t / 3) - 0.1))
    assert worst <= bound + 1e-14


def test_regression_a_products_curved_arcs_are_no_lines():
    # Review: a straight piece ⊗ a circle has curved arcs of Γ on its main pair (J
    # involves both parameters), which were written as LINEs between their ends. Now every
    # line's arcs pass through their sample points within the line's bound.
    from minkowski_exact import minkowski_product

    s = minkowski_product("t, 1; t in [0, 1]", "2 + cos(t)/2, sin(t)/2")
    vertices = s.sweep.vertices
    for path in s.boundary_curves(1e-4):
        for segment in path.segments:
            if segment.kind != "line":
                continue
            for arc in (a for a in s.sweep.arcs if a.id in segment.arcs):
                sample = vertices[arc.sample].mapped_back(s.frame)
                p = (float(sample.x.mid()), float(sample.y.mid()))
                assert _distance_to_segment(p, segment.start, segment.end) <= \
                    segment.bound + 1e-12


def test_internal_curves_cover_the_envelope_inside_the_region():
    # The unit square's tube (square ⊕ circle of radius 1/4, the curve sum): with
    # internal=True the inside of the envelope comes too, after the boundary: every arc of
    # Γ (phantoms aside) in exactly one path, the internal ones inside the region, and as
    # curves (the corner circles' inner parts are arcs, the edges' inner copies lines).
    s = minkowski_sum("polygon(0 0, 1 0, 1 1, 0 1)", "cos(t)/4, sin(t)/4")
    outline = s.boundary_curves(1e-6)
    paths = s.boundary_curves(1e-6, internal=True)
    assert paths[:len(outline)] == outline
    ids = [i for path in paths for seg in path.segments for i in seg.arcs]
    degrees = s.degrees
    assert sorted(ids) == sorted(a.id for a in degrees.sweep.arcs if not degrees.phantom(a))
    inner = paths[len(outline):]
    assert inner and {seg.kind for p in inner for seg in p.segments} == {"line", "arc"}
    region = s.region(1e-6).buffer(1e-9)
    for path in inner:
        for seg in path.segments:
            assert region.contains(shapely.geometry.Point(seg.start))
            assert region.contains(shapely.geometry.Point(seg.end))


def test_offsets_of_fillets_are_exact_arcs_about_their_centres():
    # A rounded rectangle (corner radius 1/2 about (±3/2, ±1/2)) ⊕ a disk of radius 1/4:
    # the fillet ⊕ the pen is the circle about the fillet's centre of radius 3/4 (two
    # circles' pair, `approximate.exact_circle`): the boundary is 4 lines and 4 arcs, each
    # arc about a fillet's centre with radius 3/4, and the area by Green's formula over
    # the exact segments is Steiner's A + rP + πr² (A = 8 − (4 − π)/4, P = 8 + π).
    s = minkowski_sum(rounded_rectangle(Fraction(2), Fraction(1), Fraction(1, 2)),
                      "cos(t)/4, sin(t)/4", filled=True)
    (path,) = s.boundary_curves(1e-6)
    assert path.closed and _closes(path)
    assert sorted(g.kind for g in path.segments) == ["arc"] * 4 + ["line"] * 4
    centres = {(1.5, 0.5), (-1.5, 0.5), (-1.5, -0.5), (1.5, -0.5)}
    area = 0.0
    for g in path.segments:
        assert 0 < g.bound < 1e-13
        (x0, y0), (x1, y1) = g.start, g.end
        if g.kind == "line":
            area += (x0 * y1 - x1 * y0) / 2
            continue
        assert g.center in centres and abs(g.radius - 0.75) <= g.bound
        centres.remove(g.center)
        a0, a1 = g.angles
        assert g.ccw and (a1 - a0) % (2 * math.pi) == pytest.approx(math.pi / 2, abs=1e-12)
        cx, cy, r = *g.center, g.radius
        area += (r * r * math.pi / 2 + r * (cx * (math.sin(a1) - math.sin(a0))
                                           - cy * (math.cos(a1) - math.cos(a0)))) / 2
    steiner = 8 - (4 - math.pi) / 4 + (8 + math.pi) / 4 + math.pi / 16
    assert area == pytest.approx(steiner, abs=1e-12)
    # the region's polylines are chords of those arcs: inside, within the tolerance
    region = s.region(1e-9)
    assert steiner - 1e-9 * region.length <= region.area <= steiner


def test_two_circles_with_an_irrational_radius_of_their_sum_are_cubics():
    # Radii √2 and 1: the sum's circles have radii √2 ± 1, whose squares are irrational,
    # so no exact circle (`exact_circle` gives None) and the boundary is cubics within
    # their bound of those circles.
    from minkowski_exact.approximate import exact_circle

    s = minkowski_sum("cos(t) + sin(t), sin(t) - cos(t)", "cos(t), sin(t)")
    assert all(exact_circle(arc.sample_pair) is None for arc in s.sweep.arcs)
    paths = s.boundary_curves(1e-5)
    radii = []
    for path in paths:
        assert {g.kind for g in path.segments} == {"bezier"}
        points = _drawn_points(path)
        radii.append(math.sqrt(2) + (1 if math.hypot(*points[0]) > 1.5 else -1))
        assert all(abs(math.hypot(*p) - radii[-1]) <= path.bound + 1e-15 for p in points)
    assert sorted(radii) == [math.sqrt(2) - 1, math.sqrt(2) + 1]
