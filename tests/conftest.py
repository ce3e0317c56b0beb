"""Shared test configuration: the hypothesis profiles and the fixtures of several modules.

* ``ci`` (the default): derandomized (a fixed seed per test, so every run checks the same
  examples), no example database, no deadline (certified steps vary a lot in time), and a
  modest ``max_examples``; this is what ``.ci/run`` and a plain ``pytest`` use.
* ``long``: random examples, ten times as many, for local runs hunting for bugs:
  ``HYPOTHESIS_PROFILE=long pytest -q tests/test_reliability.py``. The randomized
  cross-checks of that file then run at least 10,040 analyses (its section 8 scales with
  ``max_examples``, sections 9 and 10 have their own long counts).

An explicit ``@settings(...)`` on a test overrides the profile for the keys it sets (many
tests fix ``max_examples`` and ``derandomize``); the randomized cross-check suite of
tests/test_reliability.py scales its example counts with the profile's ``max_examples``.

The randomized cross-checks count their cases, analyses and refusals (tests/tallies.py);
the hooks below print the counts at the end of the session and write them to a JSON file.

Fixtures: ``star`` and ``circles``, the analyses of the paper's examples (the specs are in
tests/cases.py), built once per module that uses them (module scope: a module's tests share
one analysis and its caches, other modules build their own); ``slow_clock``, a clock for
the time limits on which every reading is a second later than the one before, so that a
limit below a second expires at the pipeline's first check on any machine.
"""

from __future__ import annotations

import os
import time
from types import SimpleNamespace

import pytest
from hypothesis import HealthCheck, settings

from minkowski_exact import MinkowskiSumAnalysis, limits, minkowski_sum
from tests import tallies
from tests.cases import CIRCLE, HALF_CIRCLE, STAR_A, STAR_B, STAR_WINDOW

settings.register_profile(
    "ci",
    derandomize=True,
    database=None,
    deadline=None,
    max_examples=50,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile(
    "long",
    derandomize=False,
    deadline=None,
    max_examples=500,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


def pytest_runtest_logreport(report: pytest.TestReport) -> None:
    """Record the outcome of a randomized test (its call phase) with its counts."""
    name = tallies.NODES.get(report.nodeid)
    if name is not None and report.when == "call":
        tallies.OUTCOMES[name] = report.outcome
        tallies.flush()


def pytest_terminal_summary(terminalreporter, exitstatus: int, config: pytest.Config) -> None:
    """The counts of the randomized cross-checks run in this session (if any), per test
    and in total, and the JSON file that holds them."""
    if not tallies.TALLIES:
        return
    path = tallies.flush()
    write = terminalreporter.write_line
    terminalreporter.section("randomized cross-checks")
    for name, stats in tallies.TALLIES.items():
        outcome = tallies.OUTCOMES.get(name, "not finished")
        write(f"{name} [{outcome}]: " + ", ".join(f"{k} {v}" for k, v in sorted(stats.items())))
    write("total: " + ", ".join(f"{k} {v}" for k, v in sorted(tallies.totals().items())))
    write(f"counts written to {path}")


@pytest.fixture(scope="module")
def star() -> MinkowskiSumAnalysis:
    """The star (paper Examples 1 and 3): unit circle ⊕ (t, t⁴) in STAR_WINDOW."""
    return minkowski_sum(STAR_A, STAR_B, STAR_WINDOW)


@pytest.fixture(scope="module")
def circles() -> MinkowskiSumAnalysis:
    """Paper Example 2: the unit circle ⊕ the circle of radius 1/2, the annulus
    1/2 < |z| < 3/2 (default window)."""
    return minkowski_sum(CIRCLE, HALF_CIRCLE)


@pytest.fixture
def slow_clock(monkeypatch: pytest.MonkeyPatch) -> None:
    """The time limits read a clock that moves one second per reading (from now).

    A test of a time limit must not race the machine: on a fast one the work may finish
    inside any real limit. Under this clock a limit of less than a second set before the
    work expires at the work's first :func:`~minkowski_exact.limits.check_deadline`, however
    fast the machine, and a limit of a million seconds outlasts a million checks.
    """
    readings = iter(range(1, 1 << 62))
    start = time.monotonic()
    monkeypatch.setattr(limits, "time", SimpleNamespace(
        monotonic=lambda: start + next(readings)))
