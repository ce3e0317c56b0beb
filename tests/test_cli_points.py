"""CLI `points` and `example`: the JSON contract of docs/design.md and clean errors."""

from __future__ import annotations

import json
import math
from fractions import Fraction

import pytest

from minkowski_exact.cli import main
from tests.cases import CIRCLE, STAR_A, STAR_ARGS, STAR_B

KINDS = {"self_intersection", "cusp", "turning_horizontal", "turning_vertical", "inflection",
         "endpoint", "border"}


def _interval(pair: list[str]) -> tuple[Fraction, Fraction]:
    assert isinstance(pair, list) and len(pair) == 2
    lo, hi = (Fraction(s) for s in pair)
    assert lo <= hi
    return lo, hi


def test_points_json_follows_the_contract(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["points", *STAR_ARGS, "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert [Fraction(w) for w in data["window"]] == [Fraction(-1, 4), Fraction(1, 4),
                                                     Fraction(3, 4), Fraction(5, 4)]
    points = data["points"]
    assert len(points) == 13
    for p in points:
        assert set(p) <= {"kind", "x", "y", "params", "pairs", "also"}
        assert p["kind"] in KINDS and set(p.get("also", [])) <= KINDS
        for key in ("x", "y"):
            lo, hi = _interval(p[key])
            assert hi - lo <= Fraction(1, 10**12)
        for quad in p["params"]:
            assert len(quad) == 4
            _interval(quad[:2]), _interval(quad[2:])
        assert len(p["params"]) == (2 if p["kind"] == "self_intersection" else 1)
        # the same pairs named: u on the circle's chart s = tan(t/2) with its angle t
        # (2·atan of the enclosure, so both ends agree with the params' u to rounding),
        # v on the quartic's own t
        assert len(p["pairs"]) == len(p["params"])
        for quad, pair in zip(p["params"], p["pairs"], strict=True):
            u, v = pair["u"], pair["v"]
            assert u["chart"] in ("s", "s_inf") and v == {"chart": "t", "value": quad[2:]}
            if u["chart"] == "s":
                assert u["value"] == quad[:2]
                s_lo = float(quad[0])
                a_lo, a_hi = _interval(u["angle"])
                assert a_lo <= a_hi and float(a_hi - a_lo) < 1e-11
                assert abs(float(a_lo) - 2 * math.atan(s_lo)) < 1e-9
    turning = [p for p in points if p["kind"] == "turning_horizontal"]
    assert len(turning) == 1 and turning[0]["also"] == ["inflection"]
    lo, hi = _interval(turning[0]["y"])
    assert lo <= 1 <= hi
    # Every point lies in the closed window.
    for p in points:
        xlo, xhi = _interval(p["x"])
        ylo, yhi = _interval(p["y"])
        assert Fraction(-1, 4) <= xhi and xlo <= Fraction(1, 4)
        assert Fraction(3, 4) <= yhi and ylo <= Fraction(5, 4)


def test_example_star_prints_the_table(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["example", "star"]) == 0
    out = capsys.readouterr().out
    assert "13 points: 2 border, 4 cusp, 6 self_intersection, 1 turning_horizontal" in out


@pytest.mark.parametrize(
    "window",
    [["1/4", "-1/4", "3/4", "5/4"], ["0", "1", "2", "2"], ["a", "1", "0", "1"]],
)
def test_bad_window_exits_2_cleanly(window: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["points", STAR_A, STAR_B, "--window", *window]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "Traceback" not in err


def test_unbounded_envelope_asks_for_a_window(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["points", STAR_A, STAR_B]) == 2
    assert "window" in capsys.readouterr().err


def test_unknown_example_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["example", "nope"]) == 2
    assert "star" in capsys.readouterr().err


def test_non_generic_pair_exits_4(capsys: pytest.CaptureFixture[str]) -> None:
    # Two equal circles (paper Example 2, delta = d): the inner boundary degenerates.
    assert main(["points", CIRCLE, CIRCLE]) == 4
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "Traceback" not in err
