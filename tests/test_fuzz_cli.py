"""Bad input never gives a traceback: random curve specs and numbers through the CLI."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from minkowski_exact import ComplexityLimitError, minkowski_sum
from minkowski_exact.cli import main

ALPHABET = "t()+-*/^.,;[] 0123456789sincoxpqrtaein"


@settings(max_examples=150, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.text(alphabet=ALPHABET, max_size=30))
def test_random_curve_specs_exit_cleanly(capsys: pytest.CaptureFixture[str], spec: str) -> None:
    status = main(["curve", spec])
    captured = capsys.readouterr()
    assert status in (0, 2)
    assert "Traceback" not in captured.err and "internal error" not in captured.err
    if status == 2:
        # Ours start with "error: "; argparse's usage errors ("-x" looks like an option)
        # say "minkowski-exact curve: error: ..." after the usage line.
        assert captured.err.startswith("error: ") or "minkowski-exact curve: error:" in captured.err


@settings(max_examples=40, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.text(alphabet="0123456789-/.e ", max_size=6), min_size=4, max_size=4))
def test_random_windows_exit_cleanly(capsys: pytest.CaptureFixture[str], window: list[str]):
    status = main(["points", "cos(t), sin(t)", "1/2*cos(t), 1/2*sin(t)", "--window", *window])
    captured = capsys.readouterr()
    assert status in (0, 2, 4)
    assert "Traceback" not in captured.err and "internal error" not in captured.err


def test_degree_beyond_the_limit_is_refused_fast() -> None:
    with pytest.raises(ComplexityLimitError, match="degree 13"):
        minkowski_sum("t, t**13", "cos(t), sin(t)", ("-1", "1", "-1", "1"))
