"""A cooperative time limit for long certified computations.

The pipeline calls :func:`check_deadline` between exact steps (each system solve, each
sweep line, each face); a single FLINT call is never interrupted, so a limit is honoured
to within the length of the longest such call.

>>> from minkowski_exact import minkowski_sum
>>> with time_limit(60):
...     len(minkowski_sum("cos(t), sin(t)", "1/2*cos(t), 1/2*sin(t)").faces())
4
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar

from .errors import TimeLimitError

__all__ = ["check_deadline", "time_limit"]

#: The innermost effective limit: (deadline on the time.monotonic() clock, its length in s).
_DEADLINE: ContextVar[tuple[float, float] | None] = ContextVar(
    "minkowski_exact_deadline", default=None
)


@contextmanager
def time_limit(seconds: float | None) -> Iterator[None]:
    """Raise :class:`~minkowski_exact.errors.TimeLimitError` from the pipeline once
    ``seconds`` have passed inside this block (None: no limit; nested limits: the
    earliest deadline wins).

    >>> with time_limit(None):
    ...     check_deadline()
    """
    if seconds is not None and not seconds > 0:
        raise ValueError(f"a time limit must be positive, not {seconds!r}")
    outer = _DEADLINE.get()
    deadline = outer
    if seconds is not None:
        mine = (time.monotonic() + seconds, float(seconds))
        deadline = mine if outer is None or mine[0] < outer[0] else outer
    token = _DEADLINE.set(deadline)
    try:
        yield
    finally:
        _DEADLINE.reset(token)


def check_deadline() -> None:
    """Raise TimeLimitError if the innermost :func:`time_limit` has expired.

    >>> check_deadline()  # no limit set: returns
    """
    deadline = _DEADLINE.get()
    if deadline is not None and time.monotonic() > deadline[0]:
        raise TimeLimitError(
            f"the time limit of {deadline[1]:g} s was reached before the computation finished"
        )
