"""Offsets (paper §2.2): the parabola (t, t²) at distance 1 has one swallowtail."""

from __future__ import annotations

import collections
import itertools
import json
import math
from fractions import Fraction

import pytest
from flint import fmpq, fmpz_poly

from minkowski_exact import CurveSpecError, minkowski_sum, offset
from minkowski_exact.algebra.real_algebraic import real_roots
from minkowski_exact.cli import main
from minkowski_exact.curves import PiecewiseCurve, Shape
from tests.cases import dxf_rings

WINDOW = ("-2", "2", "-3/2", "3")


@pytest.fixture(scope="module")
def parabola():
    return offset("t, t**2", 1, WINDOW)


def test_swallowtail_cusps_are_the_closed_form(parabola):
    """κ(t) = 2/(1+4t²)^{3/2} = 1 at t² = (2^{2/3} − 1)/4, i.e. (4t² + 1)³ = 4."""
    closed_form = real_roots(fmpz_poly([-3, 0, 12, 0, 48, 0, 64]))  # (4t²+1)³ - 4
    assert len(closed_form) == 2
    cusps = [p for p in parabola.characteristic_points() if p.kind == "cusp"]
    assert len(cusps) == 2
    ts = sorted((p.preimages[0].u for p in cusps), key=float)
    assert all(t == r for t, r in zip(ts, closed_form, strict=True))


def test_self_intersection_on_the_axis(parabola):
    """x = t − 2t/√(1+4t²) = 0 at t² = 3/4, where y = t² + 1/√(1+4t²) = 5/4."""
    (si,) = [p for p in parabola.characteristic_points() if p.kind == "self_intersection"]
    assert si.x.contains(0) and si.y.contains(fmpq(5, 4))
    assert si.x_exact == 0
    t2 = real_roots(fmpz_poly([-3, 0, 4]))  # 4t² = 3
    assert sorted((q.u for q in si.preimages), key=float) == t2


def test_trimming_drops_the_swallowtail(parabola):
    sides = {a.id: parabola.side(a) for a in parabola.edges()}
    inner = [a for a in parabola.edges() if sides[a.id] > 0]
    internal = parabola.internal_edges()
    # The swallowtail is on the concave (left) side and inside the sum; the right offset
    # is all boundary.
    assert internal and all(sides[a.id] > 0 for a in internal)
    assert all(parabola.degrees.is_boundary(a) for a in parabola.edges() if sides[a.id] < 0)
    cusp_vertices = {vid for vid, v in parabola.sweep.vertices.items() if v.kind == "cusp"}
    for arc in parabola.boundary():
        assert arc.left not in cusp_vertices and arc.right not in cusp_vertices
    assert len(inner) > len([a for a in inner if parabola.degrees.is_boundary(a)])
    # trimmed: the boundary chained into two open profiles (the window cuts both offsets),
    # the tube on their left, every boundary arc once
    trimmed = parabola.trimmed(1e-4)
    assert [p.closed for p in trimmed] == [False, False]
    assert sorted(a for p in trimmed for a in p.arcs) == sorted(a.id for a in parabola.boundary())
    assert all(p.bound <= 1e-4 + 1e-12 for p in trimmed)
    assert len(parabola.untrimmed(1e-3)) == len(parabola.edges())


def test_degrees_inside_the_swallowtail(parabola):
    assert parabola.degree_at((0, "1.1")) == 4   # inside the swallowtail's triangle
    assert parabola.degree_at((0, "0.5")) == 2   # in the tube, below it
    assert parabola.degree_at((0, "2")) == 0     # above the trimmed offset


def test_offset_distance_must_be_positive():
    with pytest.raises(CurveSpecError):
        offset("t, t**2", 0, WINDOW)


def test_offset_cli(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["offset", "t, t^2", "1", "--window", *WINDOW]) == 0
    out = capsys.readouterr().out
    assert "2 cusp, 1 self_intersection" in out
    assert "right offset: 6 monotone arcs untrimmed, 6 kept by the trimming" in out


def test_end_caps_of_an_arc_offset_are_on_neither_side():
    """Offsets of a bounded arc: the end circles are caps, side 0; every other arc is a
    left (+1) or right (-1) offset."""
    o = offset("t, t**2; t in [-1, 1]", "1/4")
    sides = {a.id: o.side(a) for a in o.edges()}
    caps = [a for a in o.edges() if a.sample_pair.chart_a.end]
    assert caps and all(sides[a.id] == 0 for a in caps)
    assert all(sides[a.id] in (-1, 1) for a in o.edges() if not a.sample_pair.chart_a.end)


def test_offset_json_names_end_caps_neither_side(capsys):
    """Regression: the end caps of a bounded arc (side 0) were printed as "right". The
    segment from (0, 0) to (1, 1/2) offset by 1/4: an edge is "neither" exactly when its
    sample lies on the circle around an end, "left"/"right" on the two parallel sides."""
    assert main(["offset", "t, t/2; t in [0, 1]", "1/4", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    sides = collections.Counter(e["side"] for e in doc["edges"])
    assert set(sides) == {"left", "right", "neither"}
    for edge in doc["edges"]:
        x = float(Fraction(edge["sample"]["x"]))
        y = sum(float(c) for c in edge["sample"]["y"]) / 2
        # a whole circle around each end is copied (its inner half a phantom arc)
        on_cap = any(abs(math.hypot(x - ex, y - ey) - 0.25) < 1e-9
                     for ex, ey in ((0, 0), (1, 0.5)))
        assert (edge["side"] == "neither") == on_cap, edge


def test_trimmed_profiles_of_a_rectangle_are_two_closed_oriented_rings():
    # Issue 31: trimmed() returned 140 separate (side, Polyline) pieces for a simple profile.
    # A 2 × 1 rectangle offset by 1/4: the outer offset (counter-clockwise, area
    # 2 + 1/4·2·3 + π/16) and the inner one (a hole, clockwise, area (3/2)·(1/2)); every
    # point of both at distance 1/4 from the rectangle's boundary within the bound.
    import shapely.geometry

    rectangle = [(0, 0), (2, 0), (2, 1), (0, 1)]
    spec = " | ".join(f"{x0} + {x1 - x0}*t, {y0} + {y1 - y0}*t; t in [0, 1]"
                      for (x0, y0), (x1, y1) in zip(rectangle, rectangle[1:] + rectangle[:1],
                                                    strict=True))
    profiles = offset(spec, "1/4").trimmed(1e-6)
    assert [p.closed for p in profiles] == [True, True]

    def area(points):
        return sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in itertools.pairwise(points)) / 2

    outer, inner = sorted(profiles, key=lambda p: -area(p.points))
    for p, exact in ((outer, 3.5 + math.pi / 16), (inner, -0.75)):
        length = sum(math.dist(a, b) for a, b in itertools.pairwise(p.points))
        assert p.points[0] == p.points[-1]
        assert abs(area(p.points) - exact) <= p.bound * length + 1e-12
    edges = shapely.geometry.LinearRing(rectangle)
    for p in profiles:
        assert p.bound <= 1e-6 + 1e-12
        assert all(abs(edges.distance(shapely.geometry.Point(q)) - 0.25) <= p.bound + 1e-12
                   for q in p.points)


def test_offset_cli_writes_the_grown_profile_to_dxf(tmp_path, capsys):
    # Issue 31: offset had no --out, --svg or --glyph. A 4 × 1 plate with a 1 × 2 leg
    # (an L, legs 1 wide, area 6, perimeter 14) grown by r = 1/4 (--filled): the strips
    # along the edges (r·14), five convex corners' quarter disks (5πr²/4), less the r × r
    # square where the two strips at the reflex corner overlap; and Clipper's offset of
    # the integer polygon scaled by 10⁶ within its arc tolerance.
    import ezdxf
    import pyclipper
    import shapely.geometry

    out = tmp_path / "plate.dxf"
    spec = "polygon(0 0, 4 0, 4 1, 1 1, 1 3, 0 3)"
    assert main(["offset", spec, "1/4", "--filled", "--out", str(out), "--units", "mm"]) == 0
    assert f"wrote {out}" in capsys.readouterr().out
    doc = ezdxf.readfile(out)
    assert doc.header["$INSUNITS"] == 4
    # exact lines along the six edges (the two at the reflex corner meet in a point) and
    # arcs of radius 1/4 at the five convex corners
    assert sorted(e.dxftype() for e in doc.modelspace().query('*[layer=="REGION"]')) == \
        ["ARC"] * 5 + ["LINE"] * 6
    (ring,) = [shapely.geometry.Polygon(r) for r in dxf_rings(doc, 1e-9)]
    scale = 10**6
    clipper = pyclipper.PyclipperOffset(arc_tolerance=1)  # 10⁻⁶ of the unit
    clipper.AddPath([(x * scale, y * scale) for x, y in
                     ((0, 0), (4, 0), (4, 1), (1, 1), (1, 3), (0, 3))],
                    pyclipper.JT_ROUND, pyclipper.ET_CLOSEDPOLYGON)
    (reference,) = clipper.Execute(scale // 4)
    expected = shapely.geometry.Polygon(reference).area / scale**2
    bound = float(doc.header.custom_vars.get("HAUSDORFF_BOUND"))
    # both within their bounds (ours certified, Clipper's arc tolerance 1e-6) of the truth
    assert abs(ring.area - expected) <= (bound + 1e-9 + 2e-6) * ring.length
    assert abs(ring.area - (6 + 14 / 4 + 5 * math.pi / 64 - 1 / 16)) <= (bound + 1e-9) * ring.length


def test_offset_cli_takes_a_glyph_or_svg_curve(tmp_path, capsys):
    svg = tmp_path / "square.svg"
    svg.write_text('<svg xmlns="http://www.w3.org/2000/svg"><rect width="2" height="1"/></svg>')
    assert main(["offset", "--svg", str(svg), "1/4", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert {e["side"] for e in doc["edges"]} >= {"left", "right", "neither"}
    assert main(["offset", "1/4"]) == 2
    assert "give the curve and D, or --glyph/--svg and D" in capsys.readouterr().err
    assert main(["offset", "t, t^2", "1", "--svg", str(svg)]) == 2
    capsys.readouterr()
    assert main(["offset", "t, t^2", "1", "--out", str(tmp_path / "x.txt")]) == 2
    assert "--out must name a .svg, .dxf, .geojson or .png file" in capsys.readouterr().err


def _rectangle(x0: int, y0: int, x1: int, y1: int) -> PiecewiseCurve:
    return PiecewiseCurve.polygon([(x0, y0), (x1, y0), (x1, y1), (x0, y1)])


def _distance2_to_box(p: tuple[Fraction, Fraction], box: tuple[int, int, int, int]) -> Fraction:
    """The squared distance of a point to a closed axis-parallel box, exactly."""
    (x, y), (x0, y0, x1, y1) = p, box
    dx = max(x0 - x, Fraction(0), x - x1)
    dy = max(y0 - y, Fraction(0), y - y1)
    return dx * dx + dy * dy


def _arcs_stay_on_their_pieces(s) -> bool:
    """Whether every arc of the sweep has its end pairs on its sample's piece: the
    branches leaving each point were ordered as the arcs of the next strip are (a branch
    is its own pair's piece)."""
    pieces = s.sweep.envelope.pieces

    def key(pair):
        return pieces.piece_key(pair.chart_a, pair.chart_b)

    return all(key(a.left_pair) == key(a.sample_pair) == key(a.right_pair)
               for a in s.sweep.arcs)


def test_regression_offsets_touching_where_edges_end_are_one_point():
    """Two rectangles whose offsets by 1/2 touch at one point, (2, 3/2): the offset of
    one's top edge ends where the offset of the other's bottom edge starts, on one line,
    and the two corner copies there are tangent to both. The sweep refused it
    ("tangential self-contact"): the two pairs' system is singular. A piece ends there,
    and the branches leaving the point are ordered exactly by slope and curvature. The
    region is two Steiner areas touching at the point, and membership near it is the
    exact distance test."""
    boxes = [(0, 0, 2, 1), (2, 2, 4, 3)]
    s = minkowski_sum(Shape(tuple(_rectangle(*b) for b in boxes)), "cos(t)/2, sin(t)/2",
                      filled=True)
    region = s.region(1e-9)
    assert _arcs_stay_on_their_pieces(s)
    assert [str(p).split(",")[:2] for p in s.boundary_curves()] == \
        [["CurvePath(closed: 4 lines", " 4 arcs"]] * 2
    assert region.geom_type == "MultiPolygon" and len(region.geoms) == 2
    steiner = 2 * (2 + 6 / 2 + math.pi / 4)  # area + perimeter·r + πr², twice
    assert abs(region.area - steiner) <= 1e-9 * region.length + 1e-12
    quarter = Fraction(1, 4)
    for i, j in itertools.product(range(-5, 6), repeat=2):
        z = (2 + Fraction(i, 20), Fraction(3, 2) + Fraction(j, 20))
        distance2 = min(_distance2_to_box(z, b) for b in boxes)
        if distance2 != quarter:  # off the boundary
            assert s.in_region(tuple(str(c) for c in z)) == (distance2 < quarter), z


def test_regression_evenodd_offsets_of_parallel_edges_meeting_end_to_end():
    """Two overlapping quadrilaterals under the even-odd rule ⊕ a disk of radius 1/2
    (from the offsets hunt): the offsets of two parallel edges 1 apart meet end to end
    at (8, -3/2), and an edge's offset ends on a corner's copy, tangent to it, at
    (6, -1/2). Refused as a tangential self-contact before; the area is Clipper's
    offset of the even-odd region, within both bounds."""
    import pyclipper

    a = [(8, -2), (6, 0), (8, 1), (10, -2)]
    b = [(6, -1), (7, 2), (9, 3), (10, 1), (8, -1)]
    s = minkowski_sum(Shape((PiecewiseCurve.polygon(a), PiecewiseCurve.polygon(b))),
                      "cos(t)/2, sin(t)/2", filled=True, fill_rule="evenodd")
    region = s.region(1e-9)
    assert _arcs_stay_on_their_pieces(s)
    scale = 10**6
    union = pyclipper.Pyclipper()
    union.AddPaths([[(x * scale, y * scale) for x, y in ring] for ring in (a, b)],
                   pyclipper.PT_SUBJECT, True)
    evenodd = union.Execute(pyclipper.CT_UNION, pyclipper.PFT_EVENODD, pyclipper.PFT_EVENODD)
    clipper = pyclipper.PyclipperOffset(arc_tolerance=1)  # 10⁻⁶ of the unit
    clipper.AddPaths(evenodd, pyclipper.JT_ROUND, pyclipper.ET_CLOSEDPOLYGON)
    expected = sum(pyclipper.Area(ring) for ring in clipper.Execute(scale // 2)) / scale**2
    # ours within 1e-9 of the truth, Clipper's arcs within 1e-6 inside it
    assert abs(region.area - expected) <= (1e-9 + 2e-6) * region.length
