"""Tests of the minkowski-exact command line (in-process, plus one installed-script run)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from minkowski_exact import __version__
from minkowski_exact.cli import main


def test_version(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"minkowski-exact {__version__}"


def test_installed_script_version() -> None:
    # The console script installed next to this interpreter (pip install -e).
    script = str(Path(sys.executable).with_name("minkowski-exact"))
    done = subprocess.run([script, "--version"], capture_output=True, text=True, check=False)
    assert done.returncode == 0
    assert done.stdout.strip() == "minkowski-exact 0.1.0"


def test_help_lists_curve(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--help"]) == 0
    assert "curve" in capsys.readouterr().out


def test_curve_circle(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["curve", "cos(t), sin(t)"]) == 0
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
