"""Tests of the minkowski-exact command line (in-process, plus one installed-script run)."""

from __future__ import annotations

import json
import subprocess
import sys
import time
from fractions import Fraction
from pathlib import Path

import pytest
from _pytest.capture import CaptureResult

from minkowski_exact import Curve, __version__
from minkowski_exact.cli import main
from minkowski_exact.examples import EXAMPLES
from tests.cases import CIRCLE, STAR_A, STAR_ARGS, STAR_B, TRIANGLE


def test_version(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"minkowski-exact {__version__}"


def test_installed_script_version() -> None:
    # The console script installed next to this interpreter (pip install -e).
    script = str(Path(sys.executable).with_name("minkowski-exact"))
    done = subprocess.run([script, "--version"], capture_output=True, text=True, check=False)
    assert done.returncode == 0
    assert done.stdout.strip() == "minkowski-exact 0.1.0"


#: Modules too slow to import for a command that does not need them.
SLOW_IMPORTS = ("sympy", "networkx", "shapely", "matplotlib")
#: The code that prints which of ``modules`` a fresh interpreter has loaded.
LOADED = "print(sorted(m for m in {modules!r} if m in sys.modules))\n"


def fresh_run(code: str) -> list[str]:
    """The output lines of ``code`` run in a fresh interpreter (nothing imported yet)."""
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=False)
    assert done.returncode == 0, done.stderr
    return done.stdout.splitlines()


def test_example_star_needs_neither_sympy_nor_networkx() -> None:
    # Start-up time of the main job (issue 9): the example builds its curves from exact
    # coefficients and its points need no graph, so the slow imports stay out.
    code = (
        "import contextlib, io, sys\n"
        "from minkowski_exact.cli import main\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        "    assert main(['example', 'star']) == 0\n"
        + LOADED.format(modules=SLOW_IMPORTS)
    )
    assert fresh_run(code) == ["[]"]


def test_graph_json_and_faces_do_not_import_networkx() -> None:
    # The sweep certifies its rotation system itself (issue 20): networkx (about 0.2 s to
    # import) is loaded only when a user asks for the PlanarEmbedding; the geometry-out
    # stage (export) and the SVG reader's XML parser only when asked for too.
    code = (
        "import contextlib, io, sys\n"
        "from minkowski_exact import minkowski_sum\n"
        "from minkowski_exact.cli import main\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        f"    assert main(['graph', *{STAR_ARGS!r}, '--json']) == 0\n"
        "s = minkowski_sum('cos(t), sin(t)', '1/2*cos(t), 1/2*sin(t)')\n"
        "assert sorted(f.degree for f in s.faces()) == [0, 0, 0, 2]\n"
        "assert len(set(map(s.degrees.regions().__getitem__, range(4)))) == 4\n"
        + LOADED.format(modules=(*SLOW_IMPORTS, "minkowski_exact.export",
                                 "xml.etree.ElementTree"))
        + "s.graph()\n"
        "print('networkx' in sys.modules)\n"
    )
    assert fresh_run(code) == ["[]", "True"]


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_example_curves_are_the_parsed_specs(name: str) -> None:
    built, example = EXAMPLES[name].curves(), EXAMPLES[name]
    assert built == (Curve.parse(example.a), Curve.parse(example.b))


def test_help_lists_curve(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--help"]) == 0
    assert "curve" in capsys.readouterr().out


def test_curve_circle(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["curve", CIRCLE]) == 0
    out = capsys.readouterr().out
    assert "x(s) = (1 - s**2)/(s**2 + 1)" in out
    assert "y(s) = 2*s/(s**2 + 1)" in out
    assert "closed: yes" in out
    assert "point at infinity: s = oo -> (-1, 0)" in out
    assert "degree: 2" in out
    assert "linear component: no" in out
    assert "angle t = 2*atan(s)" in out


def test_curve_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["curve", "t, 2*t + 1; t in [0, 0.5]", "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["x"] == "t" and info["y"] == "2*t + 1"
    assert info["domain"] == {"kind": "arc", "bounds": ["0", "1/2"]}
    assert info["closed"] is False and info["point_at_infinity"] is None
    assert info["linear_component"] is True and info["degree"] == 1


@pytest.mark.parametrize("spec", ["x, y", "sin(t**2), t", "1/0, t", "", "t^2, t^3"])
def test_bad_spec_exits_2_without_traceback(spec: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["curve", spec]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.startswith("error: ")
    assert "hint: " in captured.err
    assert "Traceback" not in captured.err


def test_regularity_message_names_parameter(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["curve", "t^2, t^3"]) == 2
    assert "alpha'(t) = 0 at t = 0" in capsys.readouterr().err


def test_debug_reraises() -> None:
    from minkowski_exact.errors import CurveSpecError

    with pytest.raises(CurveSpecError):
        main(["--debug", "curve", "x, y"])
    with pytest.raises(CurveSpecError):
        main(["curve", "x, y", "--debug"])


def test_usage_error_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["curve"]) == 2
    assert main([]) == 2
    assert "Traceback" not in capsys.readouterr().err


# -- resource limits: --timeout, --prec-cap, --max-degree ---------------------------------


def _clean_error(captured: CaptureResult[str]) -> str:
    """The stderr of a refused command, checked to be our one-line error plus hint."""
    err = captured.err
    assert captured.out == ""
    assert err.startswith("error: ") and "\nhint: " in err
    assert "Traceback" not in err and "internal error" not in err
    assert len(err.strip().splitlines()) == 2
    return err


@pytest.mark.parametrize("where", ["after", "before"])
def test_timeout_stops_the_star(where: str, slow_clock: None,
                                capsys: pytest.CaptureFixture[str]) -> None:
    """--timeout 0.05 on the star exits with TimeLimitError's code (2) and its message
    naming the limit, before or after the subcommand name. The limits' clock moves a second
    per reading (``slow_clock``), so the limit expires at the first check on any machine
    (regression: the star's points now finish inside 0.05 s of real time on a fast one);
    the real time it took is asserted only loosely."""
    from minkowski_exact.errors import TimeLimitError

    argv = ["points", *STAR_ARGS, "--timeout", "0.05"] if where == "after" else \
        ["--timeout", "0.05", "points", *STAR_ARGS]
    start = time.perf_counter()
    assert main(argv) == TimeLimitError.exit_code == 2
    assert time.perf_counter() - start < 5.0
    err = _clean_error(capsys.readouterr())
    assert err.startswith("error: the time limit of 0.05 s was reached")
    assert "--timeout" in err.splitlines()[1]


def test_timeout_with_debug_raises_time_limit_error(slow_clock: None) -> None:
    """--debug re-raises the typed TimeLimitError instead of mapping it to an exit code."""
    from minkowski_exact.errors import TimeLimitError

    with pytest.raises(TimeLimitError, match=r"0\.05 s"):
        main(["--debug", "example", "star", "--timeout", "0.05"])


def test_generous_limits_keep_the_answer(capsys: pytest.CaptureFixture[str]) -> None:
    """Paper Example 2 (circles of radii 1 and 1/2) under --timeout 60 --prec-cap 256
    --max-degree 2 still has its 8 turning points: 4 horizontal at x = 0, y = ±1/2, ±3/2
    and 4 vertical."""
    argv = ["example", "circles", "--json", "--timeout", "60", "--prec-cap", "256",
            "--max-degree", "2"]
    assert main(argv) == 0
    points = json.loads(capsys.readouterr().out)["points"]
    kinds = sorted(p["kind"] for p in points)
    assert kinds == ["turning_horizontal"] * 4 + ["turning_vertical"] * 4
    ys = sorted(Fraction(p["y"][0]) for p in points if p["kind"] == "turning_horizontal")
    for lo, exact in zip(ys, (Fraction(-3, 2), Fraction(-1, 2), Fraction(1, 2), Fraction(3, 2)),
                         strict=True):
        assert abs(lo - exact) <= Fraction(1, 10**12)


def test_max_degree_refuses_the_quartic_fast(capsys: pytest.CaptureFixture[str]) -> None:
    """--max-degree 3 refuses (t, t**4) before any elimination: exit 2 in well under 2 s,
    with the degree and the limit in the message."""
    start = time.perf_counter()
    assert main(["points", *STAR_ARGS, "--max-degree", "3"]) == 2
    assert time.perf_counter() - start < 2.0
    err = _clean_error(capsys.readouterr())
    assert "degree 4 exceeds the limit 3" in err
    assert "--max-degree" in err.splitlines()[1]


def test_max_degree_raises_the_limit(capsys: pytest.CaptureFixture[str]) -> None:
    """(t, t⁵) ⊕ unit circle at the origin: v² + v¹⁰ = 1 has exactly two real roots (even,
    increasing for v > 0 from -1 to +1 on [0, 1]), so the degree is 2 with --max-degree 5;
    --max-degree 4 refuses the quintic with exit 2."""
    spec = ["t, t**5", CIRCLE, "0", "0"]
    assert main(["degree", *spec, "--max-degree", "5", "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == {"degree": 2}
    assert main(["degree", *spec, "--max-degree", "4"]) == 2
    assert "degree 5 exceeds the limit 4" in _clean_error(capsys.readouterr())


def test_max_degree_applies_to_offset(capsys: pytest.CaptureFixture[str]) -> None:
    """offset builds its analysis with the limits too: --max-degree 3 refuses (t, t⁴)."""
    argv = ["offset", "t, t**4", "1", "--window", "-1", "1", "-1", "2", "--max-degree", "3"]
    assert main(argv) == 2
    assert "degree 4 exceeds the limit 3" in _clean_error(capsys.readouterr())


def test_prec_cap_reaches_the_analysis(capsys: pytest.CaptureFixture[str]) -> None:
    """--prec-cap 64 is too low for the star perturbed by 10^-12 t (a solution near the
    quartic's flat point v = 0 is left undecided at 64 bits): exit 4 (PrecisionCapError)
    with the cap in the message and the --prec-cap hint; the default cap answers (14
    points). The plain star is certified at 64 bits since fibers are evaluated in composed
    form."""
    from minkowski_exact.errors import PrecisionCapError

    perturbed = [STAR_A, "t, t**4 + 1/10**12*t", *STAR_ARGS[2:]]
    assert main(["points", *perturbed, "--json"]) == 0
    assert len(json.loads(capsys.readouterr().out)["points"]) == 14
    assert main(["points", *perturbed, "--prec-cap", "64"]) == PrecisionCapError.exit_code == 4
    err = _clean_error(capsys.readouterr())
    assert "prec_cap=64" in err
    assert "--prec-cap" in err.splitlines()[1]


@pytest.mark.parametrize(
    ("option", "value"),
    [("--timeout", "0"), ("--timeout", "-1"), ("--timeout", "nan"), ("--timeout", "inf"),
     ("--timeout", "soon"), ("--prec-cap", "63"), ("--prec-cap", "-64"), ("--prec-cap", "1.5"),
     ("--prec-cap", "many"), ("--max-degree", "0"), ("--max-degree", "-3"),
     ("--max-degree", "2.5")],
)
@pytest.mark.parametrize("where", ["after", "before"])
def test_invalid_limits_exit_2(option: str, value: str, where: str,
                               capsys: pytest.CaptureFixture[str]) -> None:
    """An invalid limit is a usage error: exit 2 naming the option, no traceback, nothing
    computed (nothing on stdout)."""
    argv = ["points", *STAR_ARGS, option, value] if where == "after" else \
        [option, value, "points", *STAR_ARGS]
    assert main(argv) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert f"error: argument {option}: " in captured.err
    assert "Traceback" not in captured.err


def test_equal_circles_exit_4(capsys: pytest.CaptureFixture[str]) -> None:
    """Two equal circles (paper Example 2 with δ = d) are non-generic: exit 4, one line."""
    assert main(["points", CIRCLE, CIRCLE]) == 4
    assert "perturb" in _clean_error(capsys.readouterr())


UNIT_SQUARE = "t, 0; t in [0,1] | 1, t; t in [0,1] | 1-t, 1; t in [0,1] | 0, 1-t; t in [0,1]"


def test_regression_axis_parallel_edges_in_a_window_are_answered(
        capsys: pytest.CaptureFixture[str]) -> None:
    """Regression (issue 18): the unit square's horizontal and vertical edges are special
    only relative to the axes; in a window they were refused (exit 4), now curves and
    window are turned together. The offset's inner square has its four corners
    (1/4, 1/4), ... as self-intersections, in the user's frame."""
    assert main(["offset", UNIT_SQUARE, "1/4", "--window", "-1", "2", "-1", "2", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)

    def middle(ends: list[str]) -> float:
        return round(sum(float(e) for e in ends) / 2, 9)

    crossings = sorted((middle(p["x"]), middle(p["y"])) for p in doc["points"]
                       if p["kind"] == "self_intersection")
    assert crossings == [(0.25, 0.25), (0.25, 0.75), (0.75, 0.25), (0.75, 0.75)]
    assert main(["points", UNIT_SQUARE, CIRCLE, "--window", "-3", "3", "-3", "3"]) == 0


def test_unit_square_offset_is_answered_without_a_window(
        capsys: pytest.CaptureFixture[str]) -> None:
    """Issue 18: the whole shape is swept in a turned frame; the trimmed offset of the unit
    square at 1/4 is its rounded outer square and the inner square (two boundary loops)."""
    assert main(["offset", UNIT_SQUARE, "1/4", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["frame"] == ["3/5", "4/5"]
    assert sorted(f["degree"] for f in doc["faces"]) == [0, 0, 0, 2, 4, 4, 4, 4]
    turning = [p for p in doc["points"] if p["kind"].startswith("turning")]
    # the quarter circles' axis points, on the copies at the corners (user axes)
    assert len(turning) == 16


def test_window_side_through_a_turning_point_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    """The star with the window's left side on x = 0, through the turning point (0, 1)
    and two self-intersections: exit 2 telling the user to move the window."""
    argv = ["points", STAR_A, STAR_B, "--window", "0", "1/4", "3/4", "5/4"]
    assert main(argv) == 2
    assert "move the window" in _clean_error(capsys.readouterr())


def test_product_option_gives_the_annulus(capsys: pytest.CaptureFixture[str]) -> None:
    """--product: unit circle ⊗ circle of radius 1/2 about 2 is the annulus 3/2..5/2."""
    args = [CIRCLE, "2 + cos(t)/2, sin(t)/2", "--product"]
    for point, expected in ((("2", "0"), 2), (("0", "0"), 0), (("0", "3"), 0)):
        assert main(["degree", *args, *point, "--json"]) == 0
        assert json.loads(capsys.readouterr().out) == {"degree": expected}
    assert main(["points", *args, "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert sorted(p["kind"] for p in doc["points"]) == ["turning_horizontal"] * 4 + [
        "turning_vertical"] * 4


def test_piecewise_spec_on_the_command_line(capsys: pytest.CaptureFixture[str]) -> None:
    """Pieces joined by "|": a triangle ⊕ circle of radius 1/4; (1, 1) is inside the
    triangle farther than 1/4 from every side (degree 0), (1, 1/2) is near one side."""
    assert main(["degree", TRIANGLE, "cos(t)/4, sin(t)/4", "1", "1", "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == {"degree": 0}
    assert main(["degree", TRIANGLE, "cos(t)/4, sin(t)/4", "1", "1/2", "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == {"degree": 2}
    # A horizontal straight piece (swept turned): |z − α(t)| = 1 once, on t ↦ (t, 0)
    assert main(["degree", "t, 0; t in [0, 1] | 1 + t, t; t in [0, 1]", CIRCLE,
                 "0", "1/2", "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == {"degree": 1}


def test_degree_filled_says_in_or_out_of_the_reflected_robots_obstacle(
        capsys: pytest.CaptureFixture[str]) -> None:
    # Issue 31: `degree SQUARE NEGTRI 39/10 39/10 --filled` printed degree 0 for a point
    # inside the filled sum, which a user read as "no collision". With --filled the answer
    # is in or out (a point of Γ inside has no degree: null); --reflect-b gives the
    # obstacle of the robot's reference point, square ⊕ (−robot).
    from tests.test_shapes import C_ROBOT, C_SQUARE

    expected = {("13/5", "13/5"): {"degree": 2, "in_region": True},
                ("27/5", "27/5"): {"degree": 0, "in_region": False},
                ("39/10", "39/10"): {"degree": 0, "in_region": True},
                ("4", "4"): {"degree": None, "in_region": True}}
    for (x, y), answer in expected.items():
        assert main(["degree", C_SQUARE, C_ROBOT, x, y, "--filled", "--reflect-b",
                     "--json"]) == 0
        assert json.loads(capsys.readouterr().out) == answer
    assert main(["degree", C_SQUARE, C_ROBOT, "39/10", "39/10", "--filled",
                 "--reflect-b"]) == 0
    assert capsys.readouterr().out == "(39/10, 39/10) is inside the filled sum (degree 0)\n"
    # the robot itself (not reflected) collides at (27/5, 27/5), and not at (13/5, 13/5)
    assert main(["degree", C_SQUARE, C_ROBOT, "27/5", "27/5", "--filled", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["in_region"] is True
    assert main(["degree", C_SQUARE, C_ROBOT, "2", "4", "--filled", "--reflect-b"]) == 3
    err = capsys.readouterr().err
    assert err.startswith("error: the point (2, 4) lies on the boundary of the region")


@pytest.mark.parametrize("argv, message", [
    (["plot", "cos(t), sin(t)", "cos(t)/2, sin(t)/2", "--out", "{tmp}/no/such/x.png"],
     "the folder {tmp}/no/such does not exist"),
    (["region", "cos(t), sin(t)", "cos(t)/2, sin(t)/2", "--out", "{tmp}/no/x.svg"],
     "the folder {tmp}/no does not exist"),
    (["region", "cos(t), sin(t)", "cos(t)/2, sin(t)/2", "--out", "{tmp}/dir.svg"],
     "{tmp}/dir.svg: it is a folder"),
    (["region", "cos(t), sin(t)", "cos(t)/2, sin(t)/2", "--out", "{tmp}/x.svg", "--units",
      "mm"], "--units is for a .dxf file"),
    (["region", "cos(t), sin(t)", "cos(t)/2, sin(t)/2", "--out", "{tmp}/x.dxf", "--units",
      "parsec"], "--units is one of unitless"),
])
def test_regression_unwritable_outputs_are_bad_input(argv, message, tmp_path,
                                                     capsys: pytest.CaptureFixture[str]):
    # Issue 31: `plot ... --out docs/star.png` without a docs/ folder was "internal error:
    # FileNotFoundError" (exit 1), after the whole computation. Now exit 2, one line, at once.
    (tmp_path / "dir.svg").mkdir()
    argv = [a.format(tmp=tmp_path) for a in argv]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and message.format(tmp=tmp_path) in err
    assert len(err.strip().splitlines()) == 1
    assert "internal error" not in err and "Traceback" not in err


def test_regression_batch_out_in_a_missing_folder_is_bad_input(tmp_path,
                                                               capsys: pytest.CaptureFixture[str]):
    jobs = tmp_path / "jobs.jsonl"
    jobs.write_text('{"a": "cos(t), sin(t)", "b": "cos(t)/2, sin(t)/2"}\n')
    assert main(["batch", str(jobs), "--out", str(tmp_path / "no" / "r.jsonl")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: cannot write ") and len(err.strip().splitlines()) == 1


def test_region_dxf_units_named_on_the_command_line(tmp_path):
    import ezdxf

    out = tmp_path / "r.dxf"
    assert main(["region", "cos(t), sin(t)", "cos(t)/2, sin(t)/2", "--out", str(out),
                 "--units", "mm"]) == 0
    assert ezdxf.readfile(out).header["$INSUNITS"] == 4
    assert main(["region", "cos(t), sin(t)", "cos(t)/2, sin(t)/2", "--out", str(out)]) == 0
    assert ezdxf.readfile(out).header["$INSUNITS"] == 0


def test_regression_a_closed_pipe_is_no_internal_error():
    # `minkowski-exact example star | head -1` printed "internal error: BrokenPipeError".
    proc = subprocess.run(f"{sys.executable} -m minkowski_exact.cli example star | head -1",
                          shell=True, capture_output=True, text=True, timeout=120,
                          cwd=Path(__file__).resolve().parent.parent)
    assert proc.stdout.startswith("Paper Examples 1 and 3")
    assert "internal error" not in proc.stderr and "Traceback" not in proc.stderr


def test_regression_progress_repeats_of_a_stage_with_numbers_are_throttled(monkeypatch, capsys):
    # A glyph sum printed about a hundred "points of the envelope on N candidate line(s)"
    # lines: each N made a new stage. On a clock that the test moves (no race), repeats
    # of one stage are shown at most once a second, a new stage at once.
    from types import SimpleNamespace

    from minkowski_exact import cli

    now = [100.0]
    monkeypatch.setattr(cli, "time", SimpleNamespace(monotonic=lambda: now[0]))
    report = cli._progress_printer()
    now[0] += 2  # past the first second
    for k in range(50):
        report(f"points of the envelope on {k} candidate line(s)")
        now[0] += 0.1
    report("sweep: points on critical line 1 of 9")
    lines = capsys.readouterr().err.splitlines()
    assert len(lines) == 6  # at 2.0, 3.0, ..., 6.0 s, and the new stage
    assert lines[-1].endswith("sweep: points on critical line 1 of 9 ...")
