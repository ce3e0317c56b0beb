"""Shapes from font files and regions written to SVG, DXF and GeoJSON (issue 19).

The font is made by the test with fontTools' FontBuilder (so no font package is needed): a
glyph 'a' whose outer contour is the unit square (em 1000, drawn clockwise as TrueType
outer contours are) and whose hole is a rounded square of four quadratic pieces about
(1/2, 1/2), counter-clockwise. Its filled sum with a disk that closes the hole is the
rounded square of area 1 + 4r + πr²; with a smaller disk the hole shrinks to pyclipper's
inward offset of it.
"""

from __future__ import annotations

import itertools
import json
import math
import re
import xml.etree.ElementTree as ET
from collections import Counter
from fractions import Fraction

import ezdxf
import pyclipper
import pytest
import shapely.geometry
from flint import fmpq

from minkowski_exact import (
    CurveSpecError,
    OnEnvelopeError,
    RegularityError,
    Shape,
    minkowski_sum,
)
from minkowski_exact.cli import main
from tests.cases import one_glyph_font

HOLE = [((400, 500), (400, 400), (500, 400)), ((500, 400), (600, 400), (600, 500)),
        ((600, 500), (600, 600), (500, 600)), ((500, 600), (400, 600), (400, 500))]


def holed_glyph() -> object:
    """The unit square (em 1000) with the quadratic hole HOLE: a fontTools glyph."""
    from fontTools.pens.ttGlyphPen import TTGlyphPen

    pen = TTGlyphPen(None)
    pen.moveTo((0, 0))
    for corner in ((0, 1000), (1000, 1000), (1000, 0)):
        pen.lineTo(corner)
    pen.closePath()
    pen.moveTo(HOLE[0][0])
    for _, off, on in HOLE:
        pen.qCurveTo(off, on)
    pen.closePath()
    return pen.glyph()


@pytest.fixture(scope="module")
def font(tmp_path_factory) -> str:
    path = tmp_path_factory.mktemp("font") / "test.ttf"
    one_glyph_font(holed_glyph()).save(str(path))
    return str(path)


def test_glyph_contours_are_the_exact_control_points(font):
    shape = Shape.from_glyph(font, "a")
    outer, hole = shape.contours
    assert [p.point(0) for p in outer.pieces] == [
        (0, 0), (0, 1), (1, 1), (1, 0)]  # clockwise, em scaled to 1
    for piece, (start, off, on) in zip(hole.pieces, HOLE, strict=True):
        assert piece.degree == 2
        # B(1/2) = (P0 + 2 P1 + P2) / 4, exactly
        assert piece.point(fmpq(1, 2)) == tuple(
            fmpq(s + 2 * c + e, 4000) for s, c, e in zip(start, off, on, strict=True))
    assert hole.pieces[-1].point(1) == (fmpq(2, 5), fmpq(1, 2))  # closed


def hole_eroded_area(r: float, samples: int = 2000) -> float:
    """pyclipper's inward round offset of a dense sampling of the hole, in em²."""
    scale = 2**30
    path = []
    for start, off, on in HOLE:
        for k in range(samples):
            t = k / samples
            x, y = ((1 - t) ** 2 * s + 2 * t * (1 - t) * c + t * t * e
                    for s, c, e in zip(start, off, on, strict=True))
            path.append((round(x / 1000 * scale), round(y / 1000 * scale)))
    offset = pyclipper.PyclipperOffset(arc_tolerance=r * scale * 1e-5)
    offset.AddPath(path, pyclipper.JT_ROUND, pyclipper.ET_CLOSEDPOLYGON)
    return sum(abs(pyclipper.Area(ring)) for ring in offset.Execute(-r * scale)) / scale**2


@pytest.mark.parametrize("r", [Fraction(1, 4), Fraction(1, 20)])
def test_glyph_with_a_hole_plus_disk_filled(font, r):
    """r = 1/4 closes the hole (its contour is within 0.11 of the centre): the rounded
    square 1 + 4r + πr²; r = 1/20 leaves the hole shrunk by r, one hole."""
    s = minkowski_sum(Shape.from_glyph(font, "a"), f"{r}*cos(t), {r}*sin(t)", filled=True)
    tol = 1e-5
    region = s.region(tol)
    outer = 1 + 4 * float(r) + math.pi * float(r) ** 2
    assert region.geom_type == "Polygon"
    if r == Fraction(1, 4):
        assert not region.interiors
        assert abs(region.area - outer) <= 4 * tol * region.length
    else:
        assert len(region.interiors) == 1
        assert region.area == pytest.approx(outer - hole_eroded_area(float(r)), abs=1e-5)


def svg_rings(path) -> list[list[tuple[float, float]]]:
    """The rings of the region path of an SVG written by ``region --out x.svg``."""
    root = ET.parse(path).getroot()
    d = next(e for e in root.iter() if e.get("id") == "region").get("d")
    rings = []
    for ring in re.findall(r"M([^MZ]*)Z", d):
        numbers = [float(v) for v in ring.replace("L", " ").split()]
        rings.append(list(zip(numbers[::2], numbers[1::2], strict=True)))
    return rings


def test_region_files_round_trip(font, tmp_path, capsys):
    """The CLI on the glyph ⊕ a disk of radius 1/4, filled, as polylines: the SVG path and
    the DXF polylines are the region's ring (the same area), the bound is in both files."""
    pen = "cos(t)/4, sin(t)/4"
    args = ["--glyph", f"{font}:a", pen, "--filled", "--tol", "1e-5"]
    analysis = minkowski_sum(Shape.from_glyph(font, "a"), pen, filled=True)
    expected = analysis.region(1e-5)
    assert main(["region", *args, "--polyline", "--out", str(tmp_path / "r.svg")]) == 0
    rings = svg_rings(tmp_path / "r.svg")
    assert len(rings) == 1  # the disk closes the hole
    polygons = [shapely.geometry.Polygon(r) for r in rings]
    outer = max(polygons, key=lambda p: p.area)
    area = outer.area - sum(p.area for p in polygons if p is not outer)
    assert area == pytest.approx(expected.area, abs=1e-9)
    metadata = next(e for e in ET.parse(tmp_path / "r.svg").getroot().iter()
                    if e.get("hausdorff-bound") is not None)
    bound = float(metadata.get("hausdorff-bound"))
    assert 0 < bound <= 1e-5
    assert main(["region", *args, "--internal", "--boundary", "polyline", "--out",
                 str(tmp_path / "r.dxf")]) == 0
    doc = ezdxf.readfile(tmp_path / "r.dxf")
    assert {"REGION", "INTERNAL"} <= {layer.dxf.name for layer in doc.layers}
    loops = [shapely.geometry.Polygon(list(p.vertices()))
             for p in doc.modelspace().query('LWPOLYLINE[layer=="REGION"]')]
    assert sorted(round(p.area, 9) for p in loops) == sorted(round(p.area, 9)
                                                              for p in polygons)
    assert doc.modelspace().query('LWPOLYLINE[layer=="INTERNAL"]')  # the arcs inside
    assert float(doc.header.custom_vars.get("HAUSDORFF_BOUND")) == bound
    # unitless unless units are named (issue 31: ezdxf's default, 6, said metres)
    assert doc.header["$INSUNITS"] == 0
    analysis.write_region(tmp_path / "mm.dxf", 1e-5, units="mm", boundary="polyline")
    assert ezdxf.readfile(tmp_path / "mm.dxf").header["$INSUNITS"] == 4
    with pytest.raises(ValueError, match="units are one of"):
        analysis.write_region(tmp_path / "x.dxf", 1e-5, units="parsec")
    analysis.write_region(tmp_path / "r.geojson", 1e-5)
    feature = json.loads((tmp_path / "r.geojson").read_text())["features"][0]
    assert shapely.geometry.shape(feature["geometry"]).area == pytest.approx(expected.area)
    assert feature["properties"]["hausdorff_bound"] == bound
    capsys.readouterr()


def test_cli_glyph_graph_marks_the_faces_of_the_filled_sum(font, capsys):
    assert main(["graph", "--glyph", f"{font}:a", "cos(t)/4, sin(t)/4", "--filled",
                 "--json"]) == 0
    faces = json.loads(capsys.readouterr().out)["faces"]
    # the glyph's pieces have region sides: the sweep keeps only the pairs that can bound
    # the filled sum, whose faces have no degree; some are in it, the outside is not
    assert all(f["degree"] is None for f in faces)
    assert any(f["in_region"] for f in faces)
    assert not any(f["in_region"] for f in faces if f["unbounded"])
    # the pen of radius 1/4 closes the counter of the 'a': the filled sum has no hole
    region = minkowski_sum(Shape.from_glyph(font, "a"), "cos(t)/4, sin(t)/4",
                           filled=True).region(1e-3)
    assert region.geom_type == "Polygon" and not region.interiors


@pytest.mark.parametrize("argv, message", [
    (["graph", "--glyph", "/nonexistent.ttf:a", "cos(t), sin(t)"], "cannot read the font"),
    (["graph", "--glyph", "{font}:z", "cos(t), sin(t)"], "has no glyph"),
    (["graph", "--glyph", "{font}", "cos(t), sin(t)"], "FONT:CHAR"),
    (["graph", "--glyph", "{font}:a", "cos(t), sin(t)", "t, t^2"], "only the curve B"),
    (["region", "cos(t), sin(t)", "cos(t)/2, sin(t)/2", "--out", "x.txt"], ".svg, .dxf"),
    (["graph", "t, t^2; t in [0, 1]", "cos(t), sin(t)", "--filled"], "open"),
])
def test_bad_files_and_arguments_exit_2_with_one_line(font, capsys, argv, message):
    assert main([a.replace("{font}", font) for a in argv]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert err.splitlines()[0].startswith("error: ")


def test_polygons_with_parallel_edges_were_refused():
    """Unit square ⊕ a square of side 1/4 (J vanishes on the pairs of parallel edges, once
    refused as not supported): the square of side 5/4."""
    square = "t, 0; t in [0,1] | 1, t; t in [0,1] | 1-t, 1; t in [0,1] | 0, 1-t; t in [0,1]"
    small = square.replace("t, 0;", "t/4, 0;").replace("1, t;", "1/4, t/4;").replace(
        "1-t, 1;", "(1-t)/4, 1/4;").replace("0, 1-t;", "0, (1-t)/4;")
    region = minkowski_sum(square, small, filled=True).region(1e-3)
    assert region.bounds == pytest.approx((0, 0, 1.25, 1.25), abs=1e-12)
    assert region.area == pytest.approx(25 / 16, abs=1e-12)


# -- SVG --------------------------------------------------------------------------------------

DRAWING = """<svg xmlns="http://www.w3.org/2000/svg">
  <title>test</title>
  <path id="mixed" d="M 0 0 L 1 0 2 0 Q 3 0 3 1 T 4 3 C 4 4 2 4 1 4 S 0 3 0 2 Z"/>
  <path id="relative" d="m 0.1 0.2 l 0.3 0.4 h 0.5 v -0.6 z"/>
  <g transform="translate(10, 0.5)">
    <rect id="rect" x="1" y="2" width="3" height="0.25" transform="scale(2 3)"/>
  </g>
  <circle id="disk" cx="-2" cy="0.5" r="0.75"/>
</svg>"""


@pytest.fixture(scope="module")
def drawing(tmp_path_factory) -> str:
    path = tmp_path_factory.mktemp("svg") / "drawing.svg"
    path.write_text(DRAWING)
    return str(path)


def y_up(*points: tuple) -> list[tuple]:
    """Points of an SVG file (y down) in the analysis' plane (y up): (x, -y)."""
    return [(x, -y) for x, y in points]


def test_svg_elements_parse_to_the_exact_curves(drawing):
    """Lines with an implicit repeat, a quadratic and its smooth continuation (T), a cubic
    and its smooth continuation (S), Z; relative commands whose decimals add up exactly
    (floats would give 0.4000000000000001); a rect through two transforms; a circle; all
    of them mapped from the file's y-down axes to y up."""
    mixed = Shape.from_svg(drawing, "mixed").contours[0]
    starts = [p.point(0) for p in mixed.pieces]
    assert starts == y_up((0, 0), (1, 0), (2, 0), (3, 1), (4, 3), (1, 4), (0, 2))
    assert [p.degree for p in mixed.pieces] == [1, 1, 2, 2, 3, 3, 1]
    # T reflects the control point (3, 0) about (3, 1): (3, 2); B(1/2) = (P0 + 2P1 + P2)/4
    assert [mixed.pieces[3].point(fmpq(1, 2))] == y_up((fmpq(13, 4), 2))
    # S reflects (2, 4) about (1, 4): (0, 4); B(1/2) = (P0 + 3P1 + 3P2 + P3)/8
    assert [mixed.pieces[5].point(fmpq(1, 2))] == y_up((fmpq(1, 8), fmpq(27, 8)))
    relative = Shape.from_svg(drawing, "relative").contours[0]
    assert [p.point(0) for p in relative.pieces] == y_up(
        (fmpq(1, 10), fmpq(1, 5)), (fmpq(2, 5), fmpq(3, 5)), (fmpq(9, 10), fmpq(3, 5)),
        (fmpq(9, 10), 0))
    rect = Shape.from_svg(drawing, "rect").contours[0]
    assert [p.point(0) for p in rect.pieces] == y_up(  # translate(10, 1/2) · scale(2, 3)
        (12, fmpq(13, 2)), (18, fmpq(13, 2)), (18, fmpq(29, 4)), (12, fmpq(29, 4)))
    disk = Shape.from_svg(drawing, "disk").contours[0]
    assert [disk.point(0)] == y_up((fmpq(-5, 4), fmpq(1, 2))) and disk.is_closed
    assert len(Shape.from_svg(drawing).contours) == 4  # every drawn element


def test_svg_region_round_trip(drawing, tmp_path):
    """The disk and the rect of the drawing ⊕ a disk of radius 1/4, filled; the written
    SVG reads back with the same parser to the region's rings, vertex for vertex."""
    shape = Shape((Shape.from_svg(drawing, "disk").contours[0],))
    s = minkowski_sum(shape, "cos(t)/4, sin(t)/4", filled=True)
    region = s.region(1e-4)
    assert abs(region.area - math.pi) <= 4e-4 * region.length  # radius 3/4 + 1/4
    s.write_region(tmp_path / "out.svg", 1e-4, boundary="polyline")
    back = Shape.from_svg(str(tmp_path / "out.svg"), "region").contours
    assert len(back) == 1
    vertices = [tuple(float(c) for c in p.point(0)) for p in back[0].pieces]
    assert vertices == [tuple(c) for c in region.exterior.coords[:-1]]
    # as curves (the default): the pen's copies along the disk are on the circle of
    # radius 1 about the disk's centre (a pair of two circles: exact arcs, SVG A), which
    # the parser reads back as exact rational arcs of that very circle
    s.write_region(tmp_path / "curves.svg", 1e-4)
    (path,) = s.boundary_curves(1e-4)
    (contour,) = Shape.from_svg(str(tmp_path / "curves.svg"), "region").contours
    assert {seg.kind for seg in path.segments} == {"arc"}
    assert {(seg.center, seg.radius) for seg in path.segments} == {((-2.0, -0.5), 1.0)}
    assert contour.pieces and {p.degree for p in contour.pieces} == {2}
    for piece in contour.pieces:
        lo, hi = piece.domain.bounds
        for k in range(5):
            x, y = piece.point(lo + (hi - lo) * k / 4)
            assert (x + 2) ** 2 + (y + fmpq(1, 2)) ** 2 == 1


@pytest.mark.parametrize("svg, message", [
    ('<svg><text>x</text></svg>', "<text> is not supported"),
    ('<svg><path d="M 0 0 A 1 1 0 0 1 1 0 z"/></svg>', "centre is irrational"),
    ('<svg><path d="M 0 0 A 1 2 30 0 1 1 1 z"/></svg>', "not a multiple of 90"),
    ('<svg><g transform="rotate(30)"><circle r="1"/></g></svg>', "rotate(30) is not exact"),
    ('<svg><circle r="1cm"/></svg>', "units other than px"),
    ('<svg><path d="M 0 0 L 1"/></svg>', "bad SVG path data"),
    ('<svg><circle r="1"/', "cannot read the SVG"),
])
def test_bad_svg_exits_2_with_one_line(tmp_path, capsys, svg, message):
    path = tmp_path / "bad.svg"
    path.write_text(svg)
    assert main(["points", "--svg", str(path), "cos(t)/4, sin(t)/4"]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


ARC_FLAGS = [  # (large, sweep): the centre and the angle swept, from (1, 0) to (0, 1), in
    # the file's y-down axes (read y up: the centre (x, -y), the angle of opposite sign)
    (0, 1, (0, 0), 90), (1, 1, (1, 1), 270), (0, 0, (1, 1), -90), (1, 0, (0, 0), -270)]


@pytest.mark.parametrize(("large", "sweep", "centre", "turn"), ARC_FLAGS)
def test_svg_arc_is_the_exact_circle_arc_its_flags_choose(large, sweep, centre, turn):
    """A 1 1 0 large sweep 0 1 from (1, 0): each flag pair picks its centre and direction
    (SVG 1.1, F.6.5); every piece is a rational conic on the unit circle about it, exactly
    (points at rational parameters), the pieces join and turn by the expected angle (all
    read in the y-up plane: the mirror image)."""
    pieces = Shape.from_svg(f"M 1 0 A 1 1 0 {large} {sweep} 0 1 Z").contours[0].pieces
    arcs = [p for p in pieces if not p.has_linear_component()]
    [centre] = y_up(centre)
    turn = -turn
    assert arcs[0].point(0) == (1, 0) and arcs[-1].point(1) == (0, -1)
    for piece in arcs:
        for t in (0, fmpq(1, 3), fmpq(1, 2), 1):
            x, y = piece.point(t)
            assert (x - centre[0]) ** 2 + (y - centre[1]) ** 2 == 1
    for first, second in itertools.pairwise(arcs):
        assert first.point(1) == second.point(0)
    angles = [math.atan2(float(y) - centre[1], float(x) - centre[0]) for piece in arcs
              for t in range(9) for x, y in [piece.point(fmpq(t, 8))]]
    swept = sum(math.remainder(b - a, 2 * math.pi) for a, b in itertools.pairwise(angles))
    assert math.degrees(swept) == pytest.approx(turn)


def test_svg_arcs_rounded_rect_and_scaled_radii():
    """A rect with rx is the rounded rectangle (area 12 − (4 − π) for 4 x 3, r = 1, by its
    exact curves' ⊕ with a small disk: the closed form area + perimeter·r + πr²); radii too
    small for their chord are scaled up (a half circle about the midpoint); a zero radius
    draws a line."""
    rect = Shape.from_svg('<svg xmlns="http://www.w3.org/2000/svg"><rect width="4" height="3" '
                          'rx="1"/></svg>')
    assert [p.point(0) for p in rect.pieces] == y_up((1, 0), (3, 0), (4, 1), (4, 2), (3, 3),
                                                     (1, 3), (0, 2), (0, 1))
    region = minkowski_sum(rect, "cos(t)/4, sin(t)/4", filled=True).region(1e-6)
    area, perimeter = 12 - (4 - math.pi), 6 + 2 * math.pi
    assert region.area == pytest.approx(area + perimeter / 4 + math.pi / 16, abs=4e-6 * 20)
    half = Shape.from_svg("M 0 0 A 1 1 0 0 1 4 0 Z").contours[0].pieces
    assert half[0].point(1) == (2, 2) or half[0].point(1) == (2, -2)  # radius 2 about (2, 0)
    assert all((x - 2) ** 2 + y**2 == 4 for p in half[:-1] for x, y in [p.point(fmpq(1, 3))])
    line = Shape.from_svg("M 0 0 A 0 1 0 0 1 1 1 L 0 1 Z").contours[0].pieces
    assert all(p.has_linear_component() for p in line)


def test_cli_svg_with_an_element_id(drawing, capsys):
    assert main(["graph", "--svg", f"{drawing}#disk", "cos(t)/4, sin(t)/4", "--filled",
                 "--json"]) == 0
    faces = json.loads(capsys.readouterr().out)["faces"]
    # the disk of radius 3/4 ⊕ 1/4: two conics with sides, so the sweep keeps only the
    # pairs that can bound the filled sum (the outer circle of radius 1): the disk inside
    # it and the rest of the window, no degrees (they are not constant on those faces)
    assert sorted((f["degree"], f["in_region"]) for f in faces if not f["unbounded"]) == [
        (None, False), (None, True)]
    assert main(["graph", "--svg", f"{drawing}#nothing", "cos(t)/4, sin(t)/4"]) == 2
    assert "no element with id 'nothing'" in capsys.readouterr().err


def test_cli_degree_with_an_svg_operand(drawing, capsys):
    """``degree --svg FILE#ID B X Y``: on the disk's circle (radius 3/4 about (−2, 1/2)
    in the file, (−2, −1/2) read y up) the pen of radius 1/4 meets it twice; at its centre
    never; an option between the operands and the point is fine."""
    for x, expected in (("-1.25", 2), ("-2", 0)):
        assert main(["degree", "--svg", f"{drawing}#disk", "cos(t)/4, sin(t)/4", "--json",
                     x, "-0.5"]) == 0
        assert json.loads(capsys.readouterr().out) == {"degree": expected}
    assert main(["degree", "--svg", f"{drawing}#disk", "cos(t)/4, sin(t)/4", "1"]) == 2
    assert "degree takes B X Y" in capsys.readouterr().err


def test_regression_svg_file_names_and_subpaths(tmp_path):
    """From the review: a file named like path data ('star.svg') was read as path data; the
    last subpath without Z was dropped (the lexer never calls end()); an S right after Z
    reflected the previous curve's control point; a nested <svg x=...> lost its offset;
    Inkscape's own elements and hidden ones were refused or drawn."""
    star = tmp_path / "star.svg"
    star.write_text('<svg xmlns="http://www.w3.org/2000/svg" '
                    'xmlns:sodipodi="http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd">'
                    '<sodipodi:namedview id="view"/>'
                    '<path d="M 0 0 L 1 0 L 1 1"/>'
                    '<rect width="1" height="1" display="none"/>'
                    '<svg x="10" y="0"><rect x="1" y="0" width="1" height="1"/></svg>'
                    '</svg>')
    open_path, nested = Shape.from_svg(str(star)).contours
    assert [p.point(0) for p in open_path.pieces] == [(0, 0), (1, 0)]
    assert not open_path.is_closed
    assert nested.pieces[0].point(0) == (11, 0)
    # S after Z: its first control is the current point (SVG 1.1, 8.3.6), so the cubic
    # stops there (α'(0) = 0), which a regular curve refuses; reflecting the previous
    # curve's control (−2, −1) gave a regular, wrong curve
    with pytest.raises(RegularityError, match="not regular"):
        Shape.from_svg("M0 0 C 1 1 2 1 0 0 Z S 1 -1 2 0")


def test_regression_filled_checks_and_user_coordinates():
    """From the review: a bad fill rule or an open contour was refused only after the
    sweep; in_region restated no point in the user's frame."""
    with pytest.raises(CurveSpecError, match="fill rule"):
        minkowski_sum("cos(t), sin(t)", "cos(t)/3, sin(t)/3", filled=True, fill_rule="x")
    square = "t, 0; t in [0,1] | 1, t; t in [0,1] | 1-t, 1; t in [0,1] | 0, 1-t; t in [0,1]"
    s = minkowski_sum(square, "cos(t)/4, sin(t)/4", filled=True)
    assert s.in_region(("1/2", "1/2")) and not s.in_region((2, 2))
    assert not s.frame.is_identity
    with pytest.raises(OnEnvelopeError, match=r"\(5/4, 1/3\)"):
        s.in_region(("5/4", "1/3"))  # on the offset line x = 5/4


def test_region_dxf_of_a_square_sum_is_four_lines_and_four_arcs(tmp_path):
    # Issue 30's target: the unit square ⊕ circle of radius 1/4, filled, as a DXF is
    # exactly 4 LINE and 4 ARC entities (radius 1/4, centres at the corners) outside the
    # INTERNAL layer, within a proven bound of float rounding; its area 1 + 1 + π/16.
    from tests.cases import dxf_rings

    out = tmp_path / "square.dxf"
    assert main(["region", "polygon(0 0, 1 0, 1 1, 0 1)", "cos(t)/4, sin(t)/4", "--filled",
                 "--out", str(out)]) == 0
    doc = ezdxf.readfile(out)
    region = [e for e in doc.modelspace() if e.dxf.layer != "INTERNAL"]
    assert sorted(e.dxftype() for e in region) == ["ARC"] * 4 + ["LINE"] * 4
    bound = float(doc.header.custom_vars.get("HAUSDORFF_BOUND"))
    assert 0 < bound < 1e-14
    arcs = [e for e in region if e.dxftype() == "ARC"]
    assert sorted((round(e.dxf.center.x, 12), round(e.dxf.center.y, 12)) for e in arcs) == [
        (0, 0), (0, 1), (1, 0), (1, 1)]
    assert all(abs(e.dxf.radius - 0.25) <= bound for e in arcs)
    for e in arcs:  # each a quarter turn, outwards of its corner
        assert (e.dxf.end_angle - e.dxf.start_angle) % 360 == pytest.approx(90, abs=1e-9)
    exact = [((0, -0.25), (1, -0.25)), ((1.25, 0), (1.25, 1)), ((0, 1.25), (1, 1.25)),
             ((-0.25, 0), (-0.25, 1))]
    for e in region:
        if e.dxftype() == "LINE":  # within the bound of one exact edge offset, either way
            p, q = (e.dxf.start.x, e.dxf.start.y), (e.dxf.end.x, e.dxf.end.y)
            assert any(max(math.dist(p, a), math.dist(q, b)) <= bound
                       for a, b in (*exact, *((b, a) for a, b in exact)))
    (ring,) = dxf_rings(doc, 1e-9)
    polygon = shapely.geometry.Polygon(ring)
    assert abs(polygon.area - (2 + math.pi / 16)) <= (bound + 1e-9) * polygon.length
    # the polyline form on request: one closed polyline, the same region
    assert main(["region", "polygon(0 0, 1 0, 1 1, 0 1)", "cos(t)/4, sin(t)/4", "--filled",
                 "--boundary", "polyline", "--out", str(out)]) == 0
    assert [e.dxftype() for e in ezdxf.readfile(out).modelspace()
            if e.dxf.layer == "REGION"] == ["LWPOLYLINE"]
    assert main(["region", "polygon(0 0, 1 0, 1 1, 0 1)", "cos(t)/4, sin(t)/4", "--filled",
                 "--polyline", "--out", str(out)]) == 0  # the spelling of it
    assert [e.dxftype() for e in ezdxf.readfile(out).modelspace()
            if e.dxf.layer == "REGION"] == ["LWPOLYLINE"]


def test_region_dxf_curves_of_a_glyph_keep_its_area(font, tmp_path):
    """The test glyph (a square with a curved hole) ⊕ a disk of radius 1/50 as curves:
    4 lines along the square's edges and 4 arcs at its corners, certified cubic Béziers
    (SPLINE) around the hole (offsets of its quadratic pieces) and no polyline; the rings
    have the region's area within the bounds."""
    from tests.cases import dxf_rings

    pen = "cos(t)/50, sin(t)/50"
    analysis = minkowski_sum(Shape.from_glyph(font, "a"), pen, filled=True)
    expected = analysis.region(1e-5)
    out = analysis.write_region(tmp_path / "a.dxf", 1e-5)
    doc = ezdxf.readfile(out)
    kinds = Counter(e.dxftype() for e in doc.modelspace() if e.dxf.layer == "REGION")
    assert kinds["LINE"] == kinds["ARC"] == 4 and kinds["SPLINE"] >= 4
    assert kinds["LWPOLYLINE"] == 0
    bound = float(doc.header.custom_vars.get("HAUSDORFF_BOUND"))
    assert 0 < bound <= 1e-5
    rings = [shapely.geometry.Polygon(r) for r in dxf_rings(doc, 1e-9)]
    outer = max(rings, key=lambda p: p.area)
    area = outer.area - sum(p.area for p in rings if p is not outer)
    assert abs(area - expected.area) <= 2 * (bound + 1e-9) * expected.length
