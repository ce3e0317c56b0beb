"""Fonts out (minkowski_exact.fonts, ``minkowski-exact font``): glyphs offset or stroked
by a pen and written back with fontTools; the new glyphs' areas (fontTools' AreaPen)
against closed forms and the regions' areas, within their bounds."""

from __future__ import annotations

import math

import pytest
from fontTools.pens.areaPen import AreaPen
from fontTools.pens.ttGlyphPen import TTGlyphPen
from fontTools.ttLib import TTFont

from minkowski_exact import Shape, minkowski_sum
from minkowski_exact.cli import main
from minkowski_exact.fonts import offset_font
from tests.cases import one_glyph_font

W, H, R = 0.5, 0.7, 0.05  # the glyph: a 500 × 700 rectangle at em 1000; the pen's radius


@pytest.fixture(scope="module")
def rectangle_font(tmp_path_factory) -> str:
    pen = TTGlyphPen(None)
    pen.moveTo((0, 0))
    for corner in ((0, 700), (500, 700), (500, 0)):  # clockwise, as TrueType draws
        pen.lineTo(corner)
    pen.closePath()
    path = tmp_path_factory.mktemp("font") / "rect.ttf"
    one_glyph_font(pen.glyph()).save(path)
    return str(path)


def _glyph(path, name="a"):
    font = TTFont(path)
    glyphs = font.getGlyphSet()
    area = AreaPen(glyphs)
    glyphs[name].draw(area)
    return font, area.value / font["head"].unitsPerEm ** 2


def test_a_glyph_offset_by_a_round_pen(rectangle_font, tmp_path, capsys):
    # Issue 30: the font opens in fontTools; the glyph is the rectangle ⊕ disk, area
    # WH + 2R(W + H) + πR², drawn clockwise (AreaPen's sign: negative) within the bound ×
    # its perimeter; the advance width is kept; the pen and the bound are in the name table.
    out = tmp_path / "bold.ttf"
    assert main(["font", rectangle_font, "--pen", "cos(t)/20, sin(t)/20", "--chars", "ab",
                 "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "'b': not written (the font has no glyph for 'b')" in text
    font, area = _glyph(out)
    bound = float(text.split("'a': within ")[1].split(" em")[0])
    perimeter = 2 * (W + H) + 2 * math.pi * R
    assert area < 0
    assert abs(-area - (W * H + 2 * R * (W + H) + math.pi * R * R)) <= bound * perimeter
    assert bound < 1e-3  # the rounding to font units dominates (√2/2 of 1/1000)
    assert font["hmtx"]["a"] == (1000, -50)
    assert "offset by the pen cos(t)/20, sin(t)/20" in font["name"].getDebugName(10)


def test_a_glyph_stroked_by_a_round_pen(rectangle_font, tmp_path):
    # The rectangle's contour as a path ⊕ the disk: the outer offset less the inner one,
    # (W + 2R)(H + 2R) − (4 − π)R² − (W − 2R)(H − 2R).
    out = tmp_path / "stroke.ttf"
    report = offset_font(rectangle_font, "cos(t)/20, sin(t)/20", out, ["a"], filled=False)
    _, area = _glyph(out)
    expected = (W + 2 * R) * (H + 2 * R) - (4 - math.pi) * R * R - (W - 2 * R) * (H - 2 * R)
    perimeter = 2 * (W + H) + 2 * math.pi * R + 2 * (W + H - 4 * R)
    assert abs(-area - expected) <= report.bound * perimeter


def test_a_curved_glyph_keeps_its_region_area(tmp_path):
    # A glyph with a curved hole (quadratic pieces): the hole's offset as certified cubic
    # Béziers, written as cu2qu's quadratic splines (a few points each, where polylines
    # took thousands); the written glyph's area is the filled region's within the bound.
    from tests.test_files import holed_glyph

    source = tmp_path / "holed.ttf"
    one_glyph_font(holed_glyph()).save(source)
    out = tmp_path / "holed-bold.ttf"
    report = offset_font(str(source), "cos(t)/50, sin(t)/50", out, ["a"], tol=1e-5)
    region = minkowski_sum(Shape.from_glyph(str(source), "a"), "cos(t)/50, sin(t)/50",
                           filled=True).region(1e-5)
    font, area = _glyph(out)
    assert abs(-area - region.area) <= (report.bound + 1e-5) * region.length
    glyph = font["glyf"]["a"]
    coordinates, _, flags = glyph.getCoordinates(font["glyf"])
    assert len(coordinates) <= 80 and not all(f & 1 for f in flags)  # off-curve points


def test_font_refusals(rectangle_font, tmp_path, capsys):
    assert main(["font", str(tmp_path / "missing.ttf"), "--pen", "cos(t), sin(t)",
                 "--out", str(tmp_path / "x.ttf")]) == 2
    assert "no such file" in capsys.readouterr().err
    assert main(["font", rectangle_font, "--pen", "cos(t), sin(t)", "--out",
                 str(tmp_path / "x.woff")]) == 2
    assert "--out must name a .ttf or .otf file" in capsys.readouterr().err


DEJAVU = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"


def _bold_dejavu(out, capsys, sign: int) -> tuple[TTFont, dict[str, float]]:
    """`font DejaVuSans.ttf --pen "cos(t)/50, sin(t)/50" --filled --chars ao --out OUT`:
    the font written and each glyph's bound, asserting each glyph's area (AreaPen, its
    sign that of the format's outer direction) the filled region's within its bound × the
    perimeter."""
    assert main(["font", DEJAVU, "--pen", "cos(t)/50, sin(t)/50", "--filled", "--chars",
                 "ao", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    font = TTFont(out)
    glyphs, units = font.getGlyphSet(), font["head"].unitsPerEm
    bounds = {}
    for char in "ao":
        bounds[char] = float(text.split(f"'{char}': within ")[1].split(" em")[0])
        area_pen = AreaPen(glyphs)
        glyphs[font.getBestCmap()[ord(char)]].draw(area_pen)
        region = minkowski_sum(Shape.from_glyph(DEJAVU, char), "cos(t)/50, sin(t)/50",
                               filled=True).region(1e-5)
        assert abs(sign * area_pen.value / units**2 - region.area) <= (
            bounds[char] + 1e-5) * region.length
    return font, bounds


@pytest.mark.skipif(not __import__("os").path.exists(DEJAVU), reason="no DejaVu Sans")
def test_dejavu_a_and_o_offset_keep_their_regions_areas(tmp_path, capsys):
    # Issue 30: `font ... --filled --chars ao --out x.ttf`: a font fontTools opens, each
    # glyph's area the filled region's within its bound × the perimeter (TrueType's outer
    # contours clockwise: negative areas).
    _bold_dejavu(tmp_path / "bold.ttf", capsys, -1)


def test_glyphs_on_a_dask_cluster_are_the_same_font(rectangle_font, tmp_path, capsys):
    # Issue 30: the glyphs run as Dask tasks (--workers N): the same glyphs and bounds as
    # in one process; a character without a glyph is listed, not fatal.
    serial = offset_font(rectangle_font, "cos(t)/20, sin(t)/20", tmp_path / "one.ttf", ["a"])
    out = tmp_path / "dask.ttf"
    assert main(["font", rectangle_font, "--pen", "cos(t)/20, sin(t)/20", "--chars", "az",
                 "--workers", "1", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert f"'a': within {serial.bound:.3g} em" in text
    assert "'z': not written (the font has no glyph for 'z')" in text
    assert TTFont(out)["glyf"]["a"].coordinates == TTFont(tmp_path / "one.ttf")["glyf"][
        "a"].coordinates


@pytest.mark.skipif(not __import__("os").path.exists(DEJAVU), reason="no DejaVu Sans")
def test_dejavu_a_and_o_offset_as_cff_cubics(tmp_path, capsys):
    # Issue 30: `--out x.otf` is OpenType with CFF outlines: the offset glyphs' cubics go
    # in as they are (curveTo, no cu2qu), the other glyphs' quadratics as exact cubics; the
    # areas are the filled regions' within the bound × the perimeter, the outer contours
    # counter-clockwise (CFF's direction: positive areas), advance widths kept.
    font, bounds = _bold_dejavu(tmp_path / "bold.otf", capsys, 1)
    source = TTFont(DEJAVU)
    assert font.sfntVersion == "OTTO" and "CFF " in font and "glyf" not in font
    glyphs, cmap = font.getGlyphSet(), font.getBestCmap()
    for char in "ao":
        assert bounds[char] < 4e-4  # rounding to units (√2/2 unit) and the curves' 1e-6
        assert font["hmtx"][cmap[ord(char)]][0] == source["hmtx"][cmap[ord(char)]][0]
    # a composite follows its offset base: á is a + the accent, its foot the offset a's
    strings = font["CFF "].cff.topDictIndex[0].CharStrings
    a_box = strings[cmap[ord("a")]].calcBounds(strings)
    accented = strings[cmap[ord("á")]].calcBounds(strings)
    assert accented[1] == a_box[1] < 0 and accented[0] == a_box[0]
    assert font["hmtx"][cmap[ord("á")]][1] == accented[0]  # its side bearing, the outline's
    charstring = font["CFF "].cff.topDictIndex[0].CharStrings[cmap[ord("o")]]
    charstring.decompile()
    operators = {op for op in charstring.program if isinstance(op, str)}
    assert any(op.endswith("curveto") for op in operators) and "rlineto" not in operators
    # a glyph not asked for: its quadratics as cubics, the handles rounded to units, its
    # contours turned to CFF's direction (the area's sign)
    untouched = AreaPen(glyphs)
    glyphs[cmap[ord("b")]].draw(untouched)
    expected = AreaPen(source.getGlyphSet())
    source.getGlyphSet()[cmap[ord("b")]].draw(expected)
    assert untouched.value == pytest.approx(-expected.value, rel=2e-3)
