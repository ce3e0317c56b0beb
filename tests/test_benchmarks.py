"""Smoke test of the benchmark runner: one tiny case in-process, no timing asserts."""

from fractions import Fraction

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
