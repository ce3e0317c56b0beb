"""Shared test configuration: the hypothesis profiles.

* ``ci`` (the default): derandomized (a fixed seed per test, so every run checks the same
  examples), no example database, no deadline (certified steps vary a lot in time), and a
  modest ``max_examples``; this is what ``.ci/run`` and a plain ``pytest`` use.
* ``long``: random examples, ten times as many, for local runs hunting for bugs:
  ``HYPOTHESIS_PROFILE=long pytest -q tests/test_reliability.py``.

An explicit ``@settings(...)`` on a test overrides the profile for the keys it sets (many
tests fix ``max_examples`` and ``derandomize``); the randomized cross-check suite of
tests/test_reliability.py scales its example counts with the profile's ``max_examples``.
"""

from __future__ import annotations

import os

from hypothesis import HealthCheck, settings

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
