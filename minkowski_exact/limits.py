"""A cooperative time limit for long certified computations, and a pause of the cyclic
garbage collector while they build large structures.

The pipeline calls :func:`check_deadline` between exact steps (each system solve, each
sweep line, each face); a single FLINT call is never interrupted, so a limit is honoured
to within the length of the longest such call.

>>> from minkowski_exact import minkowski_sum
>>> with time_limit(60):
...     len(minkowski_sum("cos(t), sin(t)", "1/2*cos(t), 1/2*sin(t)").faces())
4
"""

from __future__ import annotations

import gc
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar

from .errors import TimeLimitError

__all__ = ["ABANDONED_ALLOCATIONS", "MAX_PAUSE_S", "check_deadline", "collect_abandoned",
           "gc_paused", "time_limit"]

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


class _Pause:
    """The open :func:`gc_paused` blocks of the process, whether the collector was on
    when the first one opened, and when it last collected (time.monotonic())."""

    lock = threading.Lock()
    depth = 0
    was_enabled = False
    collected = 0.0


#: The longest pause without a collection, in seconds: blocks of several threads that
#: overlap one another (a batch of analyses) would otherwise keep the collector off for
#: good, and reference cycles would pile up.
MAX_PAUSE_S = 60.0


@contextmanager
def gc_paused() -> Iterator[None]:
    """Pause Python's cyclic garbage collector inside the block. A sweep of 10⁵ arcs
    allocates millions of objects that all stay alive, and each full collection walks
    every one of them: a third of a 100 ⊕ 50 polygon sum's time went there (9.8 of
    31.6 s). Objects
    are still freed by reference counting; only reference cycles wait for the collector,
    which is on again (if it was) when the outermost block ends, with what the block
    made in its oldest generation (:func:`_to_oldest_generation`). Re-entrant and
    thread-safe: the process counts its open blocks; when blocks of several threads
    overlap for long, one collection runs at a block's end every :data:`MAX_PAUSE_S`.
    The pause is the whole process's (Python has one collector): other threads run
    without automatic collections meanwhile, and a ``gc.disable()`` inside a block is
    undone when the outermost block ends with the collector on before it.

    >>> import gc
    >>> enabled = gc.isenabled()
    >>> with gc_paused():
    ...     gc.isenabled()
    False
    >>> gc.isenabled() == enabled
    True
    """
    entered = False
    try:
        with _Pause.lock:
            if _Pause.depth == 0:
                _Pause.was_enabled = gc.isenabled()
                _Pause.collected = time.monotonic()
                gc.disable()
            _Pause.depth += 1
            entered = True
        yield
    finally:
        collect = False
        with _Pause.lock:
            if entered:
                _Pause.depth -= 1
                if _Pause.depth == 0:
                    if _Pause.was_enabled:
                        _to_oldest_generation()
                        gc.enable()
                elif (_Pause.was_enabled
                      and time.monotonic() - _Pause.collected > MAX_PAUSE_S):
                    collect = True
                    _Pause.collected = time.monotonic()
        if collect:  # outside the lock: the other threads go on meanwhile
            gc.collect()


def _to_oldest_generation() -> None:
    """Move every tracked object to the collector's oldest generation without a
    collection (``gc.freeze`` then ``gc.unfreeze``, two list splices), when nothing is
    frozen already (a caller's own ``gc.freeze`` is left alone). Everything a paused
    block made is then old: the first young collection after the block walked all of
    it, a twelfth of a 64-vertex knife ⊕ 12-gon's time. Reference cycles made in the
    block wait for the next full collection instead."""
    if gc.get_freeze_count() == 0:
        gc.freeze()
        gc.unfreeze()


#: Net allocations since the last collection above which :func:`collect_abandoned` runs
#: one (a small analysis abandons little: a collection would cost more than it frees).
ABANDONED_ALLOCATIONS = 100_000


def collect_abandoned() -> None:
    """Collect now if the collector is paused and much was allocated since it last ran:
    for a caller that has just dropped large structures with reference cycles (an
    analysis that starts again in a turned frame), which the pause would keep until its
    end.

    >>> collect_abandoned()  # nothing paused: nothing to do
    """
    if _Pause.depth and gc.get_count()[0] > ABANDONED_ALLOCATIONS:
        gc.collect()
