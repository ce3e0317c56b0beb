"""Bad input is refused fast, on one line, with exit status 2 (issue 28, "Reliability").

Every number read from text goes through :func:`minkowski_exact.rationals.exact_number`
(window sides, points, distances, SVG numbers and transforms, font coordinates, batch
fields, the decimals of curve specs), so they all share its limits. The hangs of the issue
run in a subprocess with a time limit: a regression fails the test instead of hanging the
suite.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from fractions import Fraction
from pathlib import Path

import pytest

from minkowski_exact import Curve, InputError, MinkowskiError, Shape, WindowError, offset
from minkowski_exact.batch import read_jobs_file
from minkowski_exact.envelope import parse_window
from minkowski_exact.jobs import JobError, read_jobs
from minkowski_exact.rationals import MAX_DIGITS, MAX_EXPONENT, exact_number
from tests.cases import CIRCLE, HALF_CIRCLE, STAR_A, STAR_B

#: Seconds a refusal may take, start-up of the interpreter included (the hangs ran 30-60 s).
FAST = 5.0
HUGE = "1e99999999"
HUGE_MESSAGE = f"the exponent of {HUGE} is above {MAX_EXPONENT}"


def _refused_fast(argv: list[str], cwd: Path) -> str:
    """Run the command line in a fresh interpreter; check that it exits 2 within FAST
    seconds with nothing on stdout and one line ``error: ...`` on stderr; that line."""
    start = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "minkowski_exact.cli", *argv], cwd=cwd,
                          capture_output=True, text=True, timeout=FAST)
    assert time.perf_counter() - start < FAST
    assert done.returncode == 2, done.stderr
    assert done.stdout == ""
    lines = done.stderr.splitlines()
    assert len(lines) == 1, done.stderr
    assert lines[0].startswith("error: ")
    return lines[0]


# -- A. numbers with huge exponents, everywhere -------------------------------------------


def test_regression_svg_path_with_a_huge_exponent_hung(tmp_path: Path) -> None:
    """``M 0 0 L 1e99999999 0 L 0 1 Z`` in an SVG file hung (a hundred-million-digit
    integer); now the exponent's own error, fast, from the CLI and from the API."""
    svg = tmp_path / "huge.svg"
    svg.write_text('<svg xmlns="http://www.w3.org/2000/svg">'
                   f'<path d="M 0 0 L {HUGE} 0 L 0 1 Z"/></svg>')
    line = _refused_fast(["points", "--svg", str(svg), "cos(t)/4, sin(t)/4"], tmp_path)
    assert line == f"error: {HUGE_MESSAGE}"
    start = time.perf_counter()
    with pytest.raises(InputError, match=f"^{HUGE_MESSAGE}$"):
        Shape.from_svg(f"M 0 0 L {HUGE} 0 L 0 1 Z")
    with pytest.raises(InputError, match=f"^{HUGE_MESSAGE}$"):
        Shape.from_svg(str(svg))
    assert time.perf_counter() - start < FAST


def test_regression_window_with_a_huge_exponent_hung(tmp_path: Path) -> None:
    """``--window -1/4 1e99999999 3/4 5/4`` hung; now the side is named, on one line."""
    line = _refused_fast(["points", STAR_A, STAR_B, "--window", "-1/4", HUGE, "3/4", "5/4"],
                         tmp_path)
    assert line == f"error: the window's XMAX: {HUGE_MESSAGE}"
    with pytest.raises(WindowError, match=f"^the window's XMAX: {HUGE_MESSAGE}$") as caught:
        parse_window(["-1/4", HUGE, "3/4", "5/4"])
    assert caught.value.hint == ""


def test_regression_degree_at_a_point_with_a_huge_exponent_hung(tmp_path: Path) -> None:
    """``degree A B 1e99999999 0`` hung."""
    line = _refused_fast(["degree", CIRCLE, HALF_CIRCLE, HUGE, "0"], tmp_path)
    assert line == f"error: {HUGE_MESSAGE}"


def test_regression_batch_window_with_a_huge_exponent_never_started(tmp_path: Path) -> None:
    """A job whose window holds "1e99999999": the batch never started (validating the
    line hung); now the line is refused before any cluster or progress bar."""
    jobs = tmp_path / "jobs.jsonl"
    jobs.write_text(json.dumps({"a": STAR_A, "b": STAR_B,
                                "window": ["-1/4", HUGE, "3/4", "5/4"]}) + "\n")
    line = _refused_fast(["batch", str(jobs), "--out", str(tmp_path / "out.jsonl")], tmp_path)
    assert line == f"error: jobs.jsonl:1: the window's XMAX: {HUGE_MESSAGE}"
    assert not (tmp_path / "out.jsonl").exists()


def test_offset_distance_and_spec_decimals_share_the_limits(tmp_path: Path) -> None:
    """The offset distance and a spec's decimal literal go through the same reader."""
    assert _refused_fast(["offset", CIRCLE, HUGE], tmp_path) == f"error: {HUGE_MESSAGE}"
    with pytest.raises(InputError, match=f"^{HUGE_MESSAGE}$"):
        offset(CIRCLE, HUGE)
    with pytest.raises(InputError, match=f"^{HUGE_MESSAGE}$"):
        Curve.parse(f"{HUGE}*t, t")


def test_regression_long_decimal_in_a_spec_was_an_internal_error() -> None:
    """A decimal of 5000 digits in a spec was ``internal error: ValueError`` (Python's
    4300-digit limit on int(str)): now refused by its length, the message cut short."""
    digits = "0." + "1" * 5000
    with pytest.raises(InputError, match=f"has 5001 digits, more than {MAX_DIGITS}$") as caught:
        Curve.parse(f"{digits}*t, t")
    assert len(str(caught.value)) < 120


def test_batch_distance_and_json_limits_are_refused_before_anything_runs(tmp_path: Path) -> None:
    """A job's distance is read when the line is validated (it was read only when the job
    ran); an integer past Python's digit limit and JSON nested past the recursion limit are
    job errors naming the line, not internal errors."""
    with pytest.raises(JobError, match=f"^jobs:1: 'distance': {HUGE_MESSAGE}$") as caught:
        read_jobs([json.dumps({"a": CIRCLE, "op": "offset", "distance": HUGE})])
    assert caught.value.hint == ""
    with pytest.raises(JobError, match=r"^jobs:1: an integer on the line has more than"):
        read_jobs(['{"a": "t, t", "b": "t, t**2", "prec_cap": ' + "9" * 5000 + "}"])
    with pytest.raises(JobError, match=r"^jobs:1: the JSON is nested too deeply$"):
        read_jobs(["[" * 100_000])
    (tmp_path / "bad.jsonl").write_bytes(b"\xff\xfe")
    with pytest.raises(MinkowskiError, match="cannot read the jobs file"):
        read_jobs_file(tmp_path / "bad.jsonl")


@pytest.mark.parametrize(("text", "value"), [
    ("-1/4", Fraction(-1, 4)), (" 3 / 4 ", Fraction(3, 4)), ("-.5", Fraction(-1, 2)),
    ("+7", Fraction(7)), ("1e-3", Fraction(1, 1000)), ("2/0.5", Fraction(4)),
    ("1/-2", Fraction(-1, 2)), ("1_000", Fraction(1000)), ("1.", Fraction(1)),
    ("1.5E+2", Fraction(150)), (f"1e{MAX_EXPONENT}", Fraction(10) ** MAX_EXPONENT),
    (f"1e-{MAX_EXPONENT}", Fraction(1, 10**MAX_EXPONENT)),
    ("1" * MAX_DIGITS, int("1" * MAX_DIGITS)),
    ("0.30000000000000004", Fraction(30000000000000004, 10**17)),
    ("1e" + "0" * 10_000 + "1", Fraction(10)),  # the exponent's zeros cost nothing
    (0.1, Fraction(1, 10)), (3, Fraction(3)), (Fraction(2, 6), Fraction(1, 3)),
])
def test_exact_number_reads_the_rational_it_spells(text: object, value: Fraction) -> None:
    assert exact_number(text) == value  # type: ignore[arg-type]


@pytest.mark.parametrize(("text", "message"), [
    (f"1e{MAX_EXPONENT + 1}", f"the exponent of 1e{MAX_EXPONENT + 1} is above {MAX_EXPONENT}"),
    (f"1e-{MAX_EXPONENT + 1}", "is above"),
    ("1e" + "9" * 10_000, r"^the exponent of 1e9{38}\.\.\. \(10002 characters\) is above"),
    ("1/1e99999999", HUGE_MESSAGE),
    ("1" * (MAX_DIGITS + 1), f"has {MAX_DIGITS + 1} digits, more than {MAX_DIGITS}"),
    ("0." + "0" * MAX_DIGITS, f"has {MAX_DIGITS + 1} digits"),
    ("1/0", "a zero denominator"), ("3/0.0", "a zero denominator"),
    ("", "not an exact rational"), ("1/2/3", "not an exact rational"),
    ("pi", "not an exact rational"), ("0x10", "not an exact rational"),
    ("--1", "not an exact rational"), ("nan", "not an exact rational"),
    ("inf", "not an exact rational"), ("1e", "not an exact rational"),
    (float("inf"), "not a finite number"), (float("nan"), "not a finite number"),
    (True, "not a number"), (None, "not an exact rational"),
])
def test_exact_number_refuses_with_one_short_line(text: object, message: str) -> None:
    start = time.perf_counter()
    with pytest.raises(InputError, match=message) as caught:
        exact_number(text)  # type: ignore[arg-type]
    assert time.perf_counter() - start < 1.0
    assert "\n" not in str(caught.value) and len(str(caught.value)) < 120
    assert caught.value.exit_code == 2 and caught.value.hint == ""
