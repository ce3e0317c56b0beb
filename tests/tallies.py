"""The counts of the randomized cross-checks (tests/test_reliability.py): cases, analyses,
refusals by reason, per test, summed over a pytest session.

Each randomized test takes its counter from :func:`tally`; the counts are written to a
JSON file after every case (so that a run stopped early still leaves what it checked) and
printed at the end of the session by the hook in tests/conftest.py. The file is
``$MINKOWSKI_RANDOM_COUNTS`` if set, else ``minkowski_exact-random-counts-<pid>.json`` in
the temporary directory.
"""

from __future__ import annotations

import json
import os
import tempfile
from collections import Counter
from pathlib import Path

#: name of the randomized test -> its counts (cases, analyses, refused: <Error>, ...)
TALLIES: dict[str, Counter[str]] = {}
#: name -> "passed" / "failed", set by the conftest hook when the test's call ends
OUTCOMES: dict[str, str] = {}
#: the pytest node id of the running test -> its tally's name
NODES: dict[str, str] = {}


def counts_path() -> Path:
    """Where the counts are written."""
    default = Path(tempfile.gettempdir()) / f"minkowski_exact-random-counts-{os.getpid()}.json"
    return Path(os.environ.get("MINKOWSKI_RANDOM_COUNTS", default))


def tally(name: str) -> Counter[str]:
    """A fresh counter for the randomized test ``name`` (replacing an earlier one of the
    same name), registered for the session's summary."""
    TALLIES[name] = Counter()
    node = os.environ.get("PYTEST_CURRENT_TEST", "").rsplit(" ", 1)[0]
    if node:
        NODES[node] = name
    return TALLIES[name]


def totals() -> Counter[str]:
    """The counts summed over every randomized test of the session."""
    total: Counter[str] = Counter()
    for stats in TALLIES.values():
        total.update({k: v for k, v in stats.items() if k in ("cases", "analyses")
                      or k.startswith("refused")})
    return total


def summary() -> dict:
    """The session's counts: per test and in total, with each test's outcome."""
    return {"tests": {name: {"outcome": OUTCOMES.get(name, "running"), **stats}
                      for name, stats in TALLIES.items()},
            "total": dict(totals()),
            "failed": sorted(name for name, outcome in OUTCOMES.items() if outcome == "failed")}


def flush() -> Path:
    """Write :func:`summary` to :func:`counts_path` (atomically: a reader never sees half
    a file)."""
    path = counts_path()
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(summary(), indent=1, sort_keys=True, ensure_ascii=False) + "\n")
    tmp.replace(path)
    return path
