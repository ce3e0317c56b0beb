"""Strokes of paths with filled pens (minkowski_exact.stroke, ``minkowski-exact stroke``):
areas against closed forms, in/out answers where the pen covers the path's loops, the
boundary as exact lines and arcs."""

from __future__ import annotations

import math

import ezdxf
import pytest

from minkowski_exact import InputError, stroke
from minkowski_exact.cli import main

L_PATH = "t, 0; t in [0, 2] | 2, t; t in [0, 1]"  # (0, 0) → (2, 0) → (2, 1), open
PEN = "cos(t)/10, sin(t)/10"


def _area_and_length(region):
    return region.area, region.length


def test_an_l_shaped_path_stroked_with_a_disk():
    # Issue 30: area 6r − r² + 5πr²/4 for r = 1/10: two strips (3 · 2r, the inner corner's
    # r × r square counted twice), two half-disk caps and the outer corner's quarter disk.
    r = 0.1
    s = stroke(L_PATH, PEN)
    region = s.region(1e-6)
    area, length = _area_and_length(region)
    assert abs(area - (6 * r - r * r + 5 * math.pi * r * r / 4)) <= 1e-6 * length
    assert round(6 * r - r * r + 5 * math.pi * r * r / 4, 6) == 0.629270
    assert s.in_region(("1", "0")) and s.in_region(("2", "1.05"))
    assert not s.in_region(("1", "1/2")) and not s.in_region(("2.2", "0"))
    (path,) = s.boundary_curves()
    assert sorted(g.kind for g in path.segments) == ["arc"] * 3 + ["line"] * 4
    arcs = sorted((g.center, round(g.radius, 12)) for g in path.segments if g.kind == "arc")
    assert arcs == [((0.0, 0.0), 0.1), ((2.0, 0.0), 0.1), ((2.0, 1.0), 0.1)]


def test_a_short_segment_with_a_wide_pen_is_a_stadium():
    s = stroke("t, 0; t in [0, 1/10]", "cos(t), sin(t)")
    region = s.region(1e-5)
    assert abs(region.area - (2 * 0.1 * 1 + math.pi)) <= 1e-5 * region.length
    assert s.in_region(("1/20", "0")) and s.in_region(("-0.9", "0"))
    assert not s.in_region(("1/20", "1.01"))


def test_a_pen_wider_than_a_loop_fills_it():
    # A closed square path of side 1/2 with a disk of radius 1: the pen placed on the path
    # covers the square's inside (a face of degree 0 of path ⊕ circle): the stroke is the
    # filled square ⊕ disk, area 1/4 + 4 · (1/2) · 1 + π; the centre is in it.
    s = stroke("polygon(0 0, 1/2 0, 1/2 1/2, 0 1/2)", "cos(t), sin(t)")
    assert s.in_region(("1/4", "1/4"))
    assert s.degree_at(("1/4", "1/4")) == 0
    region = s.region(1e-5)
    assert abs(region.area - (0.25 + 2 + math.pi)) <= 1e-5 * region.length
    assert len(region.interiors) == 0
    # a small pen leaves the hole: the centre is out
    thin = stroke("polygon(0 0, 1/2 0, 1/2 1/2, 0 1/2)", PEN)
    assert not thin.in_region(("1/4", "1/4"))
    assert len(thin.region(1e-4).interiors) == 1


def test_a_square_nib_strokes_a_rectangle():
    # A calligraphic nib: the filled square [-1/10, 1/10]² along (0, 0) → (1, 0) is the
    # rectangle [-1/10, 11/10] × [-1/10, 1/10], exactly four lines.
    nib = "polygon(-1/10 -1/10, 1/10 -1/10, 1/10 1/10, -1/10 1/10)"
    s = stroke("t, 0; t in [0, 1]", nib)
    (path,) = s.boundary_curves()
    assert [g.kind for g in path.segments] == ["line"] * 4
    assert s.region(1e-9).area == pytest.approx(1.2 * 0.2, abs=1e-9)


def test_the_pen_must_be_closed():
    with pytest.raises(InputError, match="contour 1 of the second shape is open"):
        stroke(L_PATH, "t, 0; t in [0, 1]")


def test_cli_stroke_writes_lines_and_arcs(tmp_path, capsys):
    out = tmp_path / "l.dxf"
    assert main(["stroke", L_PATH, PEN, "--out", str(out), "--units", "mm"]) == 0
    assert capsys.readouterr().out == f"wrote {out}\n"
    doc = ezdxf.readfile(out)
    assert doc.header["$INSUNITS"] == 4
    kinds = sorted(e.dxftype() for e in doc.modelspace() if e.dxf.layer == "REGION")
    assert kinds == ["ARC"] * 3 + ["LINE"] * 4
    assert main(["stroke", L_PATH, "t, 0; t in [0, 1]", "--out", str(out)]) == 2


def test_cli_stroke_and_offset_refuse_options_that_do_nothing(tmp_path, capsys):
    assert main(["stroke", L_PATH, PEN, "--filled", "--out", str(tmp_path / "x.dxf")]) == 2
    assert "leave out --filled" in capsys.readouterr().err
    assert main(["offset", "t, t^2", "1", "--units", "mm"]) == 2
    assert "are for the file of --out" in capsys.readouterr().err
