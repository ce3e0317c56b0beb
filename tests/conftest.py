"""Shared test configuration: the hypothesis profiles and the fixtures of several modules.

* ``ci`` (the default): derandomized (a fixed seed per test, so every run checks the same
  examples), no example database, no deadline (certified steps vary a lot in time), and a
  modest ``max_examples``; this is what ``.ci/run`` and a plain ``pytest`` use.
* ``long``: random examples, ten times as many, for local runs hunting for bugs:
  ``HYPOTHESIS_PROFILE=long pytest -q tests/test_reliability.py``.

An explicit ``@settings(...)`` on a test overrides the profile for the keys it sets (many
tests fix ``max_examples`` and ``derandomize``); the randomized cross-check suite of
tests/test_reliability.py scales its example counts with the profile's ``max_examples``.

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
