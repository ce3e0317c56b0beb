"""Pictures a user can read (issue 28 item 5): plots framed on the shape at a tolerance of
a fraction of their pixels, thin faces refined instead of refused, points marked only when
few or asked, region SVGs upright in any viewer and read back as written.

The glyphs are DejaVu Sans' 'T' and 'l' (em 2048, the font's own integer points), put in
a font built by the test with fontTools' FontBuilder (no font package needed). Their sums
with the disk of radius 1/20 made `plot --filled` fail at its former default tolerance
(1e-4 of the window's diagonal): the inner offsets of the stems overlap in faces too thin
for it to tell their outer boundaries from holes.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from fractions import Fraction

import pytest
import shapely.geometry

from minkowski_exact import PiecewiseCurve, PrecisionCapError, Shape, export, minkowski_sum
from minkowski_exact.cli import main
from tests.cases import CIRCLE, HALF_CIRCLE

EM = 2048
#: DejaVu Sans' outlines (one contour each, clockwise as TrueType outer contours are).
T_POINTS = [(-6, 1493), (1257, 1493), (1257, 1323), (727, 1323), (727, 0), (524, 0),
            (524, 1323), (-6, 1323)]
L_POINTS = [(193, 1556), (377, 1556), (377, 0), (193, 0)]
PEN = "cos(t)/20, sin(t)/20"
R = Fraction(1, 20)
SVG_NS = "{http://www.w3.org/2000/svg}"


@pytest.fixture(scope="module")
def font(tmp_path_factory) -> str:
    from fontTools.fontBuilder import FontBuilder
    from fontTools.pens.ttGlyphPen import TTGlyphPen

    glyphs = {".notdef": TTGlyphPen(None).glyph()}
    for name, points in (("T", T_POINTS), ("l", L_POINTS)):
        pen = TTGlyphPen(None)
        pen.moveTo(points[0])
        for point in points[1:]:
            pen.lineTo(point)
        pen.closePath()
        glyphs[name] = pen.glyph()
    builder = FontBuilder(EM, isTTF=True)
    builder.setupGlyphOrder(list(glyphs))
    builder.setupCharacterMap({ord("T"): "T", ord("l"): "l"})
    builder.setupGlyf(glyphs)
    # the left side bearing is the glyph's xMin, or fontTools draws it shifted
    builder.setupHorizontalMetrics({".notdef": (EM, 0), "T": (EM, -6), "l": (EM, 193)})
    builder.setupHorizontalHeader(ascent=EM, descent=0)
    builder.setupNameTable({"familyName": "Test", "styleName": "Regular"})
    builder.setupOS2()
    builder.setupPost()
    path = tmp_path_factory.mktemp("font") / "pictures.ttf"
    builder.save(str(path))
    return str(path)


@pytest.fixture
def figure(monkeypatch) -> dict:
    """What the plot draws, taken from its figure when it is saved: the axes' limits, the
    number of point markers and the title."""
    import matplotlib.figure

    seen: dict = {}
    save = matplotlib.figure.Figure.savefig

    def spy(fig, *args, **kwargs):
        ax = fig.axes[0]
        seen["xlim"], seen["ylim"] = ax.get_xlim(), ax.get_ylim()
        seen["markers"] = sum(1 for line in ax.get_lines() if line.get_marker() != "None")
        seen["title"] = ax.get_title()
        return save(fig, *args, **kwargs)

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", spy)
    return seen


def framed(xmin: float, xmax: float, ymin: float, ymax: float) -> tuple[tuple, tuple]:
    """The view of a bounding box: grown by export.MARGIN of its longer side."""
    pad = export.MARGIN * max(xmax - xmin, ymax - ymin)
    return (xmin - pad, xmax + pad), (ymin - pad, ymax + pad)


def polygon(points: list[tuple[int, int]]) -> Shape:
    return Shape((PiecewiseCurve.polygon([(Fraction(x, EM), Fraction(y, EM))
                                          for x, y in points]),))


def test_plot_filled_glyph_at_the_default_tolerance(font, figure, tmp_path, capsys):
    """`plot --glyph FONT:T PEN --filled` (exit 4 'a face is too thin' before): the view is
    the filled sum's bounding box (the T grown by the pen's radius, exactly: its extreme
    points are sweep vertices) and its margin, not the analysis window [-2, 14/5]²-ish.
    The curve sum's 60 characteristic points would be too many to mark by default; the
    filled sum's sweep keeps only the pairs that can bound it (a polygonal glyph and a
    conic have region sides), whose 21 points are marked."""
    out = tmp_path / "T.png"
    assert main(["plot", "--glyph", f"{font}:T", PEN, "--filled", "--out", str(out)]) == 0
    assert str(out) in capsys.readouterr().out and out.stat().st_size > 0
    xlim, ylim = framed(-6 / EM - 1 / 20, 1257 / EM + 1 / 20, -1 / 20, 1493 / EM + 1 / 20)
    assert figure["xlim"] == pytest.approx(xlim, abs=1e-9)
    assert figure["ylim"] == pytest.approx(ylim, abs=1e-9)
    analysis = minkowski_sum(Shape.from_glyph(font, "T"), PEN, filled=True)
    assert [float(w) for w in analysis.window] == [-2, 2.8, -2.2, 2.8]  # the window stays
    assert len(analysis.characteristic_points()) == 21 <= export.MAX_MARKED_POINTS
    assert figure["markers"] == 21
    curve_sum = minkowski_sum(Shape.from_glyph(font, "T"), PEN)
    assert len(curve_sum.characteristic_points()) == 60 > export.MAX_MARKED_POINTS
    assert figure["title"] == f"glyph pictures.ttf:T ⊕ ({PEN})"  # the font's name, no path


#: An elliptic pen, semi-axes 1/20 and 1/19: its corner copies are no circles, so their
#: polylines come from the general method (a round pen's are chords of the exact circle,
#: which read the thin face below at once).
ELLIPSE_PEN = "cos(t)/20, sin(t)/19"


def test_a_thin_face_has_its_arcs_refined():
    """The 'l' stem (184/2048 wide) ⊕ the ellipse of semi-axes 1/20, 1/19: its inner
    offsets overlap in a strip of degree 4, 1/10 − 184/2048 wide. At tolerance 1e-2 no
    face's orientation can be read from its polylines; its arcs are refined (16 times
    finer, round after round) and the faces come out with their exact degrees; the strip,
    straight-sided, has its exact area. With no refinement allowed (floor = the
    tolerance) it is refused."""
    s = minkowski_sum(polygon(L_POINTS), ELLIPSE_PEN)
    faces = s.faces_geojson(1e-2)["features"]
    degrees = sorted(f["properties"]["degree"] for f in faces)
    assert degrees == [0, 2] + [4] * 9 + [6] * 2
    strips = [shapely.geometry.shape(f["geometry"]).area for f in faces
              if f["properties"]["degree"] == 4]
    width, height = 2 * R - Fraction(184, EM), Fraction(1556, EM) - 2 * Fraction(1, 19)
    assert max(strips) == pytest.approx(float(width * height), abs=1e-12)
    tolerances = {tol for _, tol in s.polylines._lines}
    assert 1e-2 / export.REFINE_FACTOR in tolerances  # some arcs were refined
    assert min(tolerances) >= 1e-2 * export.REFINE_FLOOR


def test_no_refinement_below_the_floor(monkeypatch):
    monkeypatch.setattr(export, "REFINE_FLOOR", 1.0)
    s = minkowski_sum(polygon(L_POINTS), ELLIPSE_PEN)
    with pytest.raises(PrecisionCapError, match=r"too thin.*refined to 0\.01 \(the floor"):
        s.faces_geojson(1e-2)


def test_plot_frames_the_shape_and_marks_few_points(figure, tmp_path, capsys):
    """The annulus of radii 1/2 and 3/2 in the window [-3, 3]²: the view is ±3/2 and its
    margin; its few points are marked by default, not with --no-points. Cut by the window
    [-1, 1]², it fills it: the view is the window (no margin outside it)."""
    window = ["--window", "-3", "3", "-3", "3"]
    out = str(tmp_path / "annulus.png")
    assert main(["plot", CIRCLE, HALF_CIRCLE, *window, "--out", out]) == 0
    xlim, ylim = framed(-1.5, 1.5, -1.5, 1.5)
    assert [*figure["xlim"], *figure["ylim"]] == pytest.approx([*xlim, *ylim], abs=1e-9)
    points = len(minkowski_sum(CIRCLE, HALF_CIRCLE, window=(-3, 3, -3, 3))
                 .characteristic_points())
    assert 0 < points <= export.MAX_MARKED_POINTS
    assert figure["markers"] == points
    assert main(["plot", CIRCLE, HALF_CIRCLE, *window, "--no-points", "--out", out]) == 0
    assert figure["markers"] == 0
    assert main(["plot", CIRCLE, HALF_CIRCLE, "--window", "-1", "1", "-1", "1", "--tol",
                 "1e-3", "--out", out]) == 0
    assert [*figure["xlim"], *figure["ylim"]] == [-1, 1, -1, 1]
    capsys.readouterr()


def test_plot_api_marks_points_when_asked(figure, tmp_path):
    s = minkowski_sum(CIRCLE, HALF_CIRCLE)
    s.plot(tmp_path / "a.svg", mark_points=False)
    assert figure["markers"] == 0
    s.plot(tmp_path / "a.svg", mark_points=True)
    assert figure["markers"] == len(s.characteristic_points())


def test_region_svg_is_upright_and_reads_back(font, tmp_path, capsys):
    """`region --glyph FONT:l PEN --filled --out x.svg`: the path data are y up inside a
    group scale(1,-1) (so the viewer shows y up), the viewBox frames the region in the
    flipped document (its top edge at −(ymax + pad)); Shape.from_svg reads the region
    back with the coordinates written, vertex for vertex (as polylines: an arc between
    rounded ends has an irrational centre). As curves (the default) it is upright too,
    its viewBox around the region, its corners A commands."""
    curves = tmp_path / "l-curves.svg"
    assert main(["region", "--glyph", f"{font}:l", PEN, "--filled", "--tol", "1e-3",
                 "--out", str(curves)]) == 0
    out = tmp_path / "l.svg"
    assert main(["region", "--glyph", f"{font}:l", PEN, "--filled", "--tol", "1e-3",
                 "--polyline", "--out", str(out)]) == 0
    capsys.readouterr()
    curved = ET.parse(curves).getroot()
    assert curved.find(f"{SVG_NS}g").get("transform") == "scale(1,-1)"
    data = curved.find(f"{SVG_NS}g").find(f"{SVG_NS}path").get("d")
    assert " A " in data and " L " in data
    region = minkowski_sum(polygon(L_POINTS), PEN, filled=True).region(1e-3)
    xmin, ymin, xmax, ymax = region.bounds
    assert (ymin, ymax) == pytest.approx((-1 / 20, 1556 / EM + 1 / 20), abs=1e-3)
    root = ET.parse(out).getroot()
    pad = 0.02 * max(xmax - xmin, ymax - ymin)
    view = [float(v) for v in root.get("viewBox").split()]
    assert view == pytest.approx([xmin - pad, -(ymax + pad), xmax - xmin + 2 * pad,
                                  ymax - ymin + 2 * pad], abs=1e-15)
    cx, cy, cw, ch = (float(v) for v in curved.get("viewBox").split())
    assert cx <= xmin and cy <= -ymax and cx + cw >= xmax and cy + ch >= -ymin
    group = root.find(f"{SVG_NS}g")
    assert group is not None and group.get("transform") == "scale(1,-1)"
    assert group.find(f"{SVG_NS}path").get("id") == "region"
    back = Shape.from_svg(str(out), "region").contours
    assert len(back) == 1
    vertices = [tuple(float(c) for c in p.point(0)) for p in back[0].pieces]
    assert vertices == [tuple(c) for c in region.exterior.coords[:-1]]
    assert max(y for _, y in vertices) == ymax > 0.8  # y up: the stem's top is up


def test_upright_svg_of_a_glyph_reads_as_drawn():
    """An SVG drawn y down (a viewer's 'T': the bar at the top, small y) reads y up: the
    bar is above the stem."""
    shape = Shape.from_svg("M 0 0 H 3 V 1 H 2 V 4 H 1 V 1 H 0 Z")
    ys = [float(p.point(0)[1]) for p in shape.contours[0].pieces]
    assert max(ys) == 0 and min(ys) == -4
    assert math.isclose(sum(ys), -(0 + 0 + 1 + 1 + 4 + 4 + 1 + 1))


@pytest.mark.parametrize("command, tol", [("plot", "-1"), ("plot", "0"), ("region", "nan")])
def test_a_tolerance_not_positive_exits_2(command, tol, tmp_path, capsys):
    """Once a ValueError deep in the approximation (exit 1, 'internal error')."""
    out = tmp_path / ("x.png" if command == "plot" else "x.svg")
    assert main([command, CIRCLE, HALF_CIRCLE, "--tol", tol, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "the tolerance must be a positive number" in err and "internal error" not in err
    assert not out.exists()
