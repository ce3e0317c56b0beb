"""Smoke test of the benchmark runner: one tiny case in-process, no timing asserts."""

from benchmarks.cases import get_cases
from benchmarks.runner import run_ours


def test_tiny_case_runs():
    res = run_ours(get_cases(["circles"])[0], repeat=1, approx_tol=None)
    assert res["status"] == "ok"
    assert res["face_degrees"] == [0, 0, 0, 2]
    stages = ("elimination_s", "points_s", "sweep_s", "degrees_s", "total_s")
    assert all(res[k] is not None for k in stages)
