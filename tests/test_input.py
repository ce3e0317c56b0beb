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
from flint import fmpq
from hypothesis import event, given, settings
from hypothesis import strategies as st

from minkowski_exact import Curve, InputError, MinkowskiError, Shape, WindowError, offset
from minkowski_exact.batch import read_jobs_file
from minkowski_exact.cli import main
from minkowski_exact.envelope import parse_window
from minkowski_exact.jobs import JobError, read_jobs
from minkowski_exact.rationals import MAX_DIGITS, MAX_EXPONENT, exact_number
from tests.cases import CIRCLE, HALF_CIRCLE, STAR_A, STAR_B, one_glyph_font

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
    with pytest.raises(InputError, match=f"has 5000 digits, more than {MAX_DIGITS}$") as caught:
        Curve.parse(f"{digits}*t, t")
    assert len(str(caught.value)) < 120


@pytest.mark.parametrize("spec", ["1" * 5000 + "*t, t", "t, t; t in [0, " + "7" * 4100 + "]"])
def test_regression_long_integer_in_a_spec_quoted_all_its_digits(spec: str) -> None:
    """An integer of 5000 digits was "cannot parse '111…(all 5000)…*t, t' as an
    expression" (Python's parser stops at 4300 digits); one of 4100 was read. Both now
    get the number reader's short message, as a decimal does."""
    with pytest.raises(InputError, match=r"digits, more than 4000$") as caught:
        Curve.parse(spec)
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
    (f"1e-{MAX_EXPONENT + 1}", f"^the exponent of 1e-{MAX_EXPONENT + 1} is below -{MAX_EXPONENT}$"),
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


# -- B. deep, huge and hostile SVG files ----------------------------------------------------


def test_regression_deeply_nested_groups_were_a_recursion_error(tmp_path: Path) -> None:
    """5,000 nested ``<g>`` gave ``internal error: RecursionError`` (exit 1): the tree is
    walked with a stack, so the square inside is read, every translate applied."""
    depth = 5000
    svg = ('<svg xmlns="http://www.w3.org/2000/svg">' + '<g transform="translate(1, 0)">' * depth
           + '<rect id="deep" width="1" height="2"/>' + "</g>" * depth + "</svg>")
    start = time.perf_counter()
    for element in (None, "deep"):
        (square,) = Shape.from_svg(svg, element).contours
        # SVG's y axis points down: read y up, the rect of height 2 spans y in [-2, 0]
        assert [p.point(0) for p in square.pieces] == [(depth, 0), (depth + 1, 0),
                                                       (depth + 1, -2), (depth, -2)]
    assert time.perf_counter() - start < FAST
    (tmp_path / "deep.svg").write_text(svg)
    assert main(["degree", "--svg", str(tmp_path / "deep.svg"), "cos(t)/4, sin(t)/4",
                 f"{depth + 2}", "1"]) == 0


#: Nine levels of ten entities each: 10⁹ "lol"s, 3 GB, if expanded.
BILLION_LAUGHS = ('<?xml version="1.0"?><!DOCTYPE lolz [<!ENTITY lol0 "lol">'
                  + "".join(f'<!ENTITY lol{k} "{f"&lol{k - 1};" * 10}">' for k in range(1, 10))
                  + ']><svg xmlns="http://www.w3.org/2000/svg">'
                  '<path id="&lol9;" d="M 0 0 h 1 v 1 z"/></svg>')


@pytest.mark.parametrize(("svg", "message"), [
    (BILLION_LAUGHS, "limit on input amplification factor"),  # expat refuses it, fast
    ('<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY xxe SYSTEM "file:///etc/passwd">]>'
     '<svg xmlns="http://www.w3.org/2000/svg"><path d="&xxe;"/></svg>', "external entity"),
    ('<svg><g transform="rotate 30"><circle r="1"/></g></svg>', "cannot read the SVG transform"),
    ('<svg><g transform="translate(1) skewX(30)"><circle r="1"/></g></svg>',
     r"skewX\(30\) is not exact"),
    ('<svg><circle r="1e5000"/></svg>', "more than 4000 digits"),
    ("<svg>\n<circle r='1'\n", "cannot read the SVG"),
])
def test_hostile_svg_is_refused_on_one_line(svg: str, message: str) -> None:
    """Entity expansion, external entities, transforms that were dropped silently (a
    transform list is read whole now), a circle too large for the spec it becomes (was a
    bare ValueError): a one-line InputError, fast."""
    start = time.perf_counter()
    with pytest.raises(InputError, match=message) as caught:
        Shape.from_svg(svg)
    assert time.perf_counter() - start < FAST
    assert "\n" not in str(caught.value) and caught.value.hint == ""


_GOOD_NUMBERS = st.one_of(
    st.integers(-20, 20).map(str),
    st.fractions(min_value=-20, max_value=20, max_denominator=16).map(
        lambda q: f"{float(q):.3g}"),
)
#: Mostly numbers that read, so that shapes come out too; some that must be refused.
_NUMBERS = st.one_of(
    *[_GOOD_NUMBERS] * 12,
    st.sampled_from(["1e99999999", "1e-99999999", "1e400", "-.5", "3.", ".", "-", "1e",
                     "1.2.3", "nan", "inf", "1px", "2cm", "", "1e5000", "0"]),
)
_SEPARATORS = st.sampled_from([" ", ",", "  ", "\n", ""])


@st.composite
def _path_data(draw: st.DrawFn) -> str:
    """Path data: random commands, each with a random count of random numbers."""
    parts = []
    for _ in range(draw(st.integers(0, 6))):
        parts.append(draw(st.sampled_from("MmLlHhVvCcSsQqTtAaZzX")))
        parts += [draw(_NUMBERS) + draw(_SEPARATORS) for _ in range(draw(st.integers(0, 7)))]
    return draw(st.sampled_from(["M 0 0 ", "M1,1", "", "m-1 2"])) + " ".join(parts)


_GOOD_TRANSFORMS = st.one_of(
    st.lists(_GOOD_NUMBERS, min_size=6, max_size=6).map(lambda v: f"matrix({' '.join(v)})"),
    st.lists(_GOOD_NUMBERS, min_size=1, max_size=2).map(lambda v: f"translate({', '.join(v)})"),
    st.lists(_GOOD_NUMBERS, min_size=1, max_size=2).map(lambda v: f"scale({' '.join(v)})"),
    st.sampled_from(["rotate(90)", "rotate(-180 1 2)", "rotate(270, 0.5, 0)"]),
)
_TRANSFORMS = st.lists(st.one_of(
    *[_GOOD_TRANSFORMS] * 8, st.tuples(
        st.sampled_from(["matrix", "translate", "scale", "rotate", "skewX", "foo"]),
        st.lists(_NUMBERS, max_size=6)).map(lambda t: f"{t[0]}({' '.join(t[1])})"),
    st.sampled_from(["rotate 90", ")", "translate(1", ","])),
    max_size=3).map(" ".join)


def _attributes(draw: st.DrawFn, names: list[str], needed: int = 0) -> str:
    """Random values of the ``needed`` first names (missing one time in ten) and of a
    random choice of the others."""
    chosen = [name for name in names[:needed] if draw(st.integers(0, 9))]
    chosen += draw(st.lists(st.sampled_from(names[needed:]), unique=True,
                            max_size=len(names) - needed)) if names[needed:] else []
    return "".join(f' {name}="{draw(_NUMBERS)}"' for name in chosen)


@st.composite
def _element(draw: st.DrawFn, depth: int = 0) -> str:
    """One element: a drawn one with random attributes, or a group (of random nesting) of
    such, with random transforms, display and ids."""
    extra = ""
    if draw(st.booleans()):
        extra += f' transform="{draw(_TRANSFORMS)}"'
    if draw(st.integers(0, 9)) == 0:
        extra += ' display="none"'
    extra += draw(st.sampled_from(["", ' id="a"', ' id="b"']))
    kind = draw(st.sampled_from(["path", "rect", "circle", "ellipse", "polygon", "polyline",
                                 "g", "svg", "defs", "text"] if depth < 4 else ["path"]))
    if kind == "path":
        return f'<path d="{draw(_path_data())}"{extra}/>'
    if kind in ("polygon", "polyline"):
        points = " ".join(draw(st.lists(_NUMBERS, min_size=3, max_size=8)))
        return f'<{kind} points="{points}"{extra}/>'
    if kind in ("rect", "circle", "ellipse"):
        names = {"rect": ["width", "height", "x", "y", "rx", "ry"],
                 "circle": ["r", "cx", "cy"], "ellipse": ["rx", "ry", "cx", "cy"]}[kind]
        needed = {"rect": 2, "circle": 1, "ellipse": 2}[kind]
        return f"<{kind}{_attributes(draw, names, needed)}{extra}/>"
    if kind == "svg":
        extra += _attributes(draw, ["x", "y"] + ["viewBox"] * draw(st.booleans()))
    children = "".join(draw(st.lists(_element(depth + 1), max_size=3)))
    return f"<{kind}{extra}>{children}</{kind}>"


@settings(max_examples=4 * settings.default.max_examples, deadline=None)
@given(st.lists(_element(), min_size=1, max_size=3), st.sampled_from([None, None, None, "a"]),
       st.integers(0, 30))
def test_random_svg_gives_a_shape_or_a_one_line_typed_error(elements: list[str],
                                                            element_id: str | None,
                                                            nesting: int) -> None:
    """Random path data, attributes, transforms and nesting (plus some levels of plain
    groups): Shape.from_svg returns a shape or raises one of the project's errors, exit 2
    with a one-line message; never another exception."""
    body = "<g>" * nesting + "".join(elements) + "</g>" * nesting
    svg = f'<svg xmlns="http://www.w3.org/2000/svg">{body}</svg>'
    try:
        shape = Shape.from_svg(svg, element_id)
    except MinkowskiError as exc:
        event(f"{type(exc).__name__}: {str(exc)[:25]}")  # --hypothesis-show-statistics
        assert exc.exit_code == 2, (type(exc).__name__, str(exc))
        assert str(exc) and "\n" not in str(exc)
    else:
        event("a shape")
        assert shape.contours


# -- C. the curve-syntax hint only where a curve's syntax is the matter --------------------

_CURVE_HINT = "hint: a curve is"


@pytest.mark.parametrize(("argv", "message"), [
    (["points", "--svg", "{bad_svg}", "cos(t)/4, sin(t)/4"], "error: cannot read the SVG"),
    (["points", "--svg", "{unsupported_svg}", "cos(t)/4, sin(t)/4"],
     "error: the SVG element <text> is not supported"),
    (["points", "--svg", "{point_svg}", "cos(t)/4, sin(t)/4"],
     "error: the curve is a single point"),
    (["region", CIRCLE, HALF_CIRCLE, "--out", "x.txt"],
     "error: --out must name a .svg, .dxf or .geojson file"),
    (["plot", CIRCLE, HALF_CIRCLE, "--out", "x.pdf"], "error: --out must name a .png or .svg"),
    (["example", "moon"], "error: unknown example 'moon'; known: star, circles"),
    (["degree", CIRCLE, HALF_CIRCLE, "1/2"], "error: degree takes A B X Y, got 3 values"),
    (["points", CIRCLE], "error: give two curves A and B"),
    (["offset", CIRCLE, "-1"], "error: the offset distance must be positive, got -1"),
])
def test_errors_that_are_not_about_a_curves_syntax_have_no_curve_hint(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], argv: list[str],
        message: str) -> None:
    """A bad SVG file (unreadable, an unsupported element, a degenerate path), an unknown
    --out extension or example name, a wrong count of operands: one line, the message,
    no hint about how to write "X(t), Y(t)" (every error printed it)."""
    files = {"bad_svg": "<svg><circle r='1'", "unsupported_svg": "<svg><text>x</text></svg>",
             "point_svg": '<svg><path d="M 1 1 C 1 1 1 1 1 1 Z"/></svg>'}
    for name, text in files.items():
        (tmp_path / f"{name}.svg").write_text(text)
    argv = [a.format(**{name: str(tmp_path / f"{name}.svg") for name in files}) for a in argv]
    assert main(argv) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.splitlines() == [captured.err.strip()]  # one line
    assert captured.err.startswith(message)
    assert _CURVE_HINT not in captured.err


@pytest.mark.parametrize("spec", ["x, y", "t, t +", "sin(t**2), t", f"{HUGE}*t +, t"])
def test_a_curve_syntax_error_keeps_its_hint(capsys: pytest.CaptureFixture[str],
                                             spec: str) -> None:
    """A spec that cannot be read is still told how a curve is written."""
    assert main(["points", spec, CIRCLE]) == 2
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 2 and err[0].startswith("error: ")
    assert err[1].startswith(_CURVE_HINT) and "sin/cos of integer multiples" in err[1]


def test_font_with_zero_units_per_em_is_refused(tmp_path: Path) -> None:
    """A font whose head table says 0 units per em: a one-line InputError (dividing by it
    was a bare ZeroDivisionError); its glyph's coordinates go through the number reader."""
    from fontTools.pens.ttGlyphPen import TTGlyphPen

    pen = TTGlyphPen(None)
    pen.moveTo((0, 0))
    pen.lineTo((0, 500))
    pen.lineTo((500, 0))
    pen.closePath()
    builder = one_glyph_font(pen.glyph())
    good, broken = tmp_path / "good.ttf", tmp_path / "broken.ttf"
    builder.save(str(good))
    (triangle,) = Shape.from_glyph(str(good), "a").contours
    assert [p.point(0) for p in triangle.pieces] == [(0, 0), (0, fmpq(1, 2)), (fmpq(1, 2), 0)]
    builder.font["head"].unitsPerEm = 0
    builder.save(str(broken))
    with pytest.raises(InputError, match=r"its units per em are 0$") as caught:
        Shape.from_glyph(str(broken), "a")
    assert caught.value.hint == ""


@pytest.mark.parametrize(("argv", "message"), [
    (["region", CIRCLE, HALF_CIRCLE, "--out", "r.svg", "--tol", "nan"],
     "argument --tol: the tolerance must be a positive number, not 'nan'"),
    (["region", CIRCLE, HALF_CIRCLE, "--out", "r.svg", "--tol", HUGE],
     f"argument --tol: the tolerance must be a positive number, not '{HUGE}'"),
    (["plot", CIRCLE, HALF_CIRCLE, "--out", "p.png", "--tol", "0"],
     "argument --tol: the tolerance must be a positive number, not '0'"),
    (["example", "circles", "--digits", "-5"], "argument --digits: the digits must be at least 0"),
    (["example", "circles", "--digits", "100000000"],
     "argument --digits: the digits must be at most 1000, not 100000000"),
    (["example", "circles", "--digits", "9" * 5000], "argument --digits: not an integer: '999"),
])
def test_regression_float_and_integer_options_reached_the_computation(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], argv: list[str],
        message: str) -> None:
    """--tol nan, inf, 0 or -1 was ``internal error: ValueError`` (exit 1), --digits -5 too,
    --digits 100000000 ran for minutes and 10000 passed Python's digit limit: usage errors
    (exit 2) now, before anything is computed."""
    start = time.perf_counter()
    assert main([a.replace("r.svg", str(tmp_path / "r.svg")) for a in argv]) == 2
    assert time.perf_counter() - start < FAST
    err = capsys.readouterr().err
    assert message in err.splitlines()[-1] and "Traceback" not in err
    assert not (tmp_path / "r.svg").exists()


def test_job_digits_above_the_limit_are_refused() -> None:
    with pytest.raises(JobError, match=r"^jobs:1: 'digits' must be an integer <= 1000$"):
        read_jobs([json.dumps({"a": CIRCLE, "b": HALF_CIRCLE, "digits": 100_000_000})])
