"""Smoke test of the benchmark runner: one tiny case in-process, no timing asserts."""

import math
from fractions import Fraction

import numpy as np
import pytest

from benchmarks import polygon_sums
from benchmarks.cases import get_cases
from benchmarks.runner import run_ours


def test_tiny_case_runs():
    res = run_ours(get_cases(["circles"])[0], repeat=1, approx_tol=None)
    assert res["status"] == "ok"
    assert res["face_degrees"] == [0, 0, 0, 2]
    stages = ("elimination_s", "points_s", "sweep_s", "degrees_s", "total_s")
    assert all(res[k] is not None for k in stages)


def test_polygon_group_case_and_peer_input(tmp_path):
    """The polygon group's rectangles: our filled sum is the rectangle [0, 3] x [0, 2]
    (area 6, no hole), and the peer's input lists both polygons' vertices."""
    case = polygon_sums.get_polygon_cases(["rectangles"])[0]
    res = polygon_sums.run_ours(case, repeat=1)
    assert (res["status"], res["holes"], res["rings"]) == ("ok", 0, 1)
    assert abs(res["area"] - 6) < 1e-12
    path = tmp_path / "in.txt"
    polygon_sums.write_input(case, path)
    lines = path.read_text().splitlines()
    assert lines[1:7] == ["A", "0 0", "2 0", "2 1", "0 1", "B"]
    cgal = {"median_s": 1e-4, "area": str(Fraction(6)), "holes": 0}
    assert polygon_sums.compare(res, cgal)["holes_agree"]


def test_shapes_group_ngon_glyph_and_peer(tmp_path):
    """The shapes group on a pentagon ⊕ circle (filled: the offset, whose area Steiner's
    formula gives) and on the dot of an 'i'; CGAL's offset when its binary is built."""
    from benchmarks import peers, shapes

    case = shapes.get_shape_cases(["ngon_5"])[0]
    res = shapes.run_ours(case, repeat=1, region_tol=1e-3)
    assert (res["status"], res["holes"], res["rings"]) == ("ok", 0, 1)
    assert abs(res["area"] - res["exact_area"]) < 1e-2
    assert res["total_s"] < res["total_s"] + res["region_s"]
    path = tmp_path / "offset.txt"
    shapes.write_offset_input(case, path)
    lines = path.read_text().splitlines()
    assert (lines[1], len(lines), lines[-1]) == ("A", 8, "radius 1/5")
    bindir = peers.cached()
    if bindir is not None:  # built by an earlier run of the group (a build takes minutes)
        cgal = shapes.run_cgal(bindir / peers.OFFSET_BINARY, path, 1, 60)
        assert abs(cgal["area"] - res["exact_area"]) < 1e-5
        assert cgal["holes"] == 0 and 0 < cgal["inset_area"] < cgal["area"]
        assert shapes.compare(res, cgal)["area_diff"] < 1e-2
    doc = {"shape_cases": [{"kind": "ngon", "n": n, "ours": {"status": "ok", "total_s": n**1.5,
                                                              "total_cpu_s": n**1.5},
                            "cgal": {"median_s": 1e-4 * n}} for n in (10, 20, 40)],
           "cgal_eps": 1e-6}
    g = shapes.growth(doc)
    assert abs(g["ours_total_s"]["exponent"] - 1.5) < 1e-12
    assert abs(g["cgal_offset_s"]["exponent"] - 1) < 1e-12
    assert "n^1.5" in shapes.markdown(doc)
    assert shapes.plot(doc, tmp_path / "plot.png").stat().st_size > 0
    if shapes.font_note() is None:
        dot = shapes.get_shape_cases(["glyph_i_1"])[0]
        res = shapes.run_ours(dot, repeat=1, region_tol=1e-3)
        assert res["status"] == "ok" and res["faces"] >= 2
        assert res["region_s"] > 0 and res["region_tol"] == 1e-3


def test_shapes_group_tube_area_is_offset_minus_inset():
    """The tube case: a pentagon's curve sum with the circle is one ring with one hole,
    of area Steiner's offset minus the inset; the inset of a square by r is the square
    of side 2 − 2r, and the ratio is taken against CGAL's offset + inset."""
    from benchmarks import shapes

    F = Fraction
    square = [(F(0), F(0)), (F(2), F(0)), (F(2), F(2)), (F(0), F(2))]
    assert abs(shapes.inset_area(square, F(1, 5)) - F(8, 5) ** 2) < 1e-12
    assert shapes.inset_area(square, F(3, 2)) == 0.0
    case = shapes.get_shape_cases(["tube_5"])[0]
    assert case.kind == "tube"
    res = shapes.run_ours(case, repeat=1, region_tol=1e-3)
    assert (res["status"], res["holes"], res["rings"]) == ("ok", 1, 1)
    assert abs(res["area"] - res["exact_area"]) < 1e-2
    points = shapes.rational_ngon(5)
    assert res["exact_area"] < shapes.steiner_area(points, shapes.RADIUS) - 0.5
    peer = {"median_s": 1.0, "inset_s": 3.0, "area": res["exact_area"] + 2.0, "inset_area": 2.0}
    cmp = shapes.compare(res, peer, peer, tube=True)
    assert cmp["ratio_region_exact"] == (res["total_s"] + res["region_s"]) / 4.0
    assert abs(cmp["cgal_exact_diff"]) < 1e-12
    doc = {"shape_cases": [{"kind": "tube", "n": 5, "ours": res, "cgal": peer,
                            "cgal_exact": peer, "compare": cmp}]}
    md = shapes.markdown(doc)  # no n-gon table without n-gon cases
    assert md.lstrip().startswith("The tube") and "| 5 | ok |" in md


def test_shapes_group_offset_of_a_polygon_with_reflex_corners(tmp_path):
    """An offset case (a random simple 10-gon with reflex corners ⊕ the circle of radius
    5): the area and holes against pyclipper's round offset of the same polygon (its own
    error bound plus the region's), the peer's input with the radius 5, and the compare
    without a closed-form area."""
    from benchmarks import shapes
    from tests.random_shapes import clipper_filled_offset

    case = shapes.get_shape_cases(["offset_10"])[0]
    points = shapes.polygon_of(case)
    assert sum(1 for k in range(10) if polygon_sums._cross(
        points[k - 1], points[k], points[(k + 1) % 10]) < 0) >= 2  # reflex corners
    res = shapes.run_ours(case, repeat=1, region_tol=1e-3)
    edges = [[p, q] for p, q in zip(points, points[1:] + points[:1], strict=True)]
    area, outer, holes, bound = clipper_filled_offset(edges, shapes.OFFSET_RADIUS)
    assert (res["status"], res["rings"], res["holes"]) == ("ok", outer, holes)
    # the region's boundary: edges' copies (at most the perimeter) and arcs of radius 5
    # turning less than π at each of the 10 corners
    length = sum(math.dist(p, q) for p, q in edges) + 10 * math.pi * 5
    assert abs(res["area"] - area) <= bound + 2e-3 * length
    assert "exact_area" not in res
    path = tmp_path / "offset.txt"
    shapes.write_offset_input(case, path)
    assert path.read_text().splitlines()[-1] == "radius 5"
    cgal = {"median_s": 1.0, "inset_s": 1.0, "area": area, "inset_area": 0.0}
    assert set(shapes.compare(res, cgal)) == {"ratio_total", "area_diff"}


def test_strokes_distance_to_the_outline_is_exact():
    """The strokes group's independent measure: the distance of points to Bézier pieces
    (nearest sample, Newton on the parameter) against closed forms — a segment's, and a
    parabola's near its vertex (radius of curvature 1 there)."""
    from benchmarks.strokes import Outline

    F = Fraction
    square = [[[(F(0), F(0)), (F(1), F(0))], [(F(1), F(0)), (F(1), F(1))],
               [(F(1), F(1)), (F(0), F(1))], [(F(0), F(1)), (F(0), F(0))]]]
    d = Outline(square).distance(np.array([[0.5, -0.25], [1.5, 1.5], [0.3, 0.5]]))
    assert d == pytest.approx([0.25, 2**-0.5, 0.3], abs=1e-15)
    parabola = [[[(F(0), F(0)), (F(1), F(1)), (F(2), F(0))]]]  # y = x − x²/2, vertex (1, 1/2)
    delta = 1e-4
    d = Outline(parabola).distance(np.array([[1.0, 0.5 + delta], [1.0, 0.5 - delta]]))
    assert d == pytest.approx([delta, delta], abs=1e-13)


def test_regression_a_hole_split_by_an_island_counts_twice_as_cgal_counts_it():
    """A frame [0, 10]² with the hole [1, 9]² and an island triangle in it ⊕ a triangle
    (helper-18's hunt): the island's sum touches the frame's hole at (4, 3) and (5, 9),
    splitting it into two bounded parts of the complement (areas 10 and 49/2). CGAL counts
    2 holes; the OGC region has one interior ring and the island as a polygon of its own,
    and the benchmark's count said 1 (a false disagreement). Area 193/2."""
    from minkowski_exact import minkowski_sum
    from minkowski_exact.curves import PiecewiseCurve, Shape

    rings = [[(0, 0), (10, 0), (10, 10), (0, 10)], [(1, 1), (1, 9), (9, 9), (9, 1)],
             [(3, 3), (4, 4), (4, 7)]]
    s = minkowski_sum(Shape(tuple(PiecewiseCurve.polygon(r) for r in rings)),
                      PiecewiseCurve.polygon([(1, 2), (0, 1), (1, 0)]), filled=True)
    info = polygon_sums.region_info(s.region(1e-9))
    assert info["holes"] == 2 and info["area"] == pytest.approx(96.5, abs=1e-9)
    assert not s.in_region((3, 6)) and not s.in_region((7, 6)) and s.in_region(("9/2", 6))


def test_regression_random_simple_refuses_a_grid_too_small_for_its_points():
    """``random_simple`` drew points until n of them had no three on a line, for ever on
    a grid with room for fewer (at most two per row); now such a grid is refused, and the
    benchmark's polygons are those of before (the same draws)."""
    with pytest.raises(ValueError, match="at most 24"):
        polygon_sums.random_simple(45, 1, 12)
    assert polygon_sums.random_simple(6, 3, 12) == polygon_sums.random_simple(6, 3, 12)
    points = polygon_sums.random_simple(48, 7, 200)
    assert len(points) == 48 and points[:2] == [(48, 95), (31, 57)]  # as drawn before


def test_fingerprint_compare_tells_refinement_from_a_different_result(tmp_path):
    """--compare: byte-equal files are identical; balls' last digits and the order of
    a list (a refinement changed) are equal at 12 digits; another value is different."""
    import json

    from benchmarks.fingerprint import compare, main

    before, after = tmp_path / "before", tmp_path / "after"
    before.mkdir()
    after.mkdir()
    doc = {"points": [{"x": ["0.125000000000000000031", "0.125000000000000000093"]},
                      {"x": ["1.000000000000000000000", "1.000000000000000000000"]}]}
    moved = {"points": [{"x": ["1.000000000000000000000", "1.000000000000000000000"]},
                        {"x": ["0.125000000000000000012", "0.125000000000000000051"]}]}
    wrong = {"points": [{"x": ["0.125000000100000000000", "0.125000000100000000000"]},
                        {"x": ["1.000000000000000000000", "1.000000000000000000000"]}]}
    for name, new in (("same", doc), ("moved", moved), ("wrong", wrong)):
        (before / f"{name}.json").write_text(json.dumps(doc))
        (after / f"{name}.json").write_text(json.dumps(new))
    (before / "gone.json").write_text("{}")
    assert compare(before, after) == {"gone": "missing", "moved": "equal at 12 digits",
                                      "same": "identical", "wrong": "different"}
    assert main([str(after), "--compare", str(before)]) == 1
    (before / "gone.json").unlink()
    (before / "wrong.json").unlink()
    assert main([str(after), "--compare", str(before)]) == 0
