"""Typed errors of minkowski_exact and their command-line exit codes.

Every error a user can provoke is a subclass of :class:`MinkowskiError`; the CLI maps it to
the exit status of docs/design.md (2 bad input, 3 point on the envelope, 4 non-generic or
no certificate below the precision cap, 1 an internal inconsistency) and prints its
one-line message, never a traceback.

>>> from minkowski_exact.errors import CurveSpecError
>>> CurveSpecError("two parameters").exit_code
2
"""

from __future__ import annotations


class MinkowskiError(Exception):
    """Base class of all errors raised on purpose by minkowski_exact.

    ``hint`` is the class's advice for the user; an error raised in a case the class's
    advice does not fit passes its own (``hint=...``; "" for none).

    >>> NonGenericError("a vertical line", hint=TURN_HINT).hint == TURN_HINT
    True
    >>> NonGenericError("two equal circles").hint.startswith("perturb")
    True
    """

    exit_code: int = 2
    hint: str = ""

    def __init__(self, *args: object, hint: str | None = None) -> None:
        super().__init__(*args)
        if hint is not None:
            self.hint = hint


#: The advice for a configuration that is special only relative to the axes (an axis-parallel
#: straight piece, several events on one vertical line) where the analysis cannot turn it
#: itself (a window is given, or a curve is unbounded): the same shape in general position.
TURN_HINT = ("the analysis (minkowski_sum, offset, the CLI) turns curves and window "
             "internally; an Envelope made directly needs them turned by an exact rational "
             "rotation, e.g. (x, y) -> ((3x - 4y)/5, (4x + 3y)/5)")


class CurveSpecError(MinkowskiError, ValueError):
    """A curve specification cannot be parsed or is not of a supported form."""

    hint = ('a curve is "X(t), Y(t)" or "X(t), Y(t); t in [a, b]": numbers, + - * / ^, '
            "parentheses, sin/cos of integer multiples of t")


class InputError(CurveSpecError):
    """Bad input that is not a curve's syntax: a number (a window side, a point, a distance,
    a number of an SVG file, a font or a job), a file that cannot be read or draws what is
    not supported, an unknown name or output format.

    A :class:`CurveSpecError` (what these were before it existed, so ``except
    CurveSpecError`` still catches them), without the curve-syntax hint, which does not fit:
    the one-line message says what to change.

    >>> InputError("'x' is not an exact rational number").hint
    ''
    """

    hint = ""


class RegularityError(MinkowskiError, ValueError):
    """A parameterization is not regular: alpha'(t) = 0 somewhere on its domain."""

    hint = "reparameterize the curve so that its derivative never vanishes"


class WindowError(MinkowskiError, ValueError):
    """A window (xmin, xmax, ymin, ymax) is empty, unbounded where it must not be, or missing,
    or a characteristic point of the envelope lies on one of its sides or corners.

    The window is never moved silently: a turning point, cusp, inflection or
    self-intersection on the closed boundary of the window (or the envelope through a
    corner) is refused, and the user moves that side. A side that only lies on the same
    line as a characteristic point outside the side's extent is fine.
    """

    hint = ("give --window XMIN XMAX YMIN YMAX with XMIN < XMAX and YMIN < YMAX whose sides "
            "miss the characteristic points (move a side slightly)")


class NonGenericError(MinkowskiError):
    """The configuration violates the genericity assumptions (paper Definition 1)."""

    exit_code = 4
    hint = "perturb one curve slightly (e.g. change a radius) to obtain a generic pair"


class OnEnvelopeError(MinkowskiError):
    """The query point lies on the envelope, where the covering degree is undefined."""

    exit_code = 3
    hint = "pick a point off the envelope"


class PrecisionCapError(MinkowskiError):
    """A certificate could not be obtained below the working-precision cap."""

    exit_code = 4
    hint = ("the input is (nearly) degenerate; raise the precision cap (--prec-cap BITS, "
            "prec_cap=... in the API) or perturb the input")


class ComplexityLimitError(MinkowskiError):
    """An elimination would exceed the documented degree limit; refused before starting.

    The limit is ``MAX_CURVE_DEGREE`` (12) on the degree of each curve's rational
    parameterization; ``max_degree=...`` (API) or ``--max-degree N`` (CLI) raises it.
    """

    hint = ("use curves of lower degree or raise the limit explicitly (--max-degree N, "
            "max_degree=... in the API)")


class UnsupportedError(MinkowskiError):
    """Valid input that this version cannot treat yet (e.g. bounded arcs)."""

    hint = "see the README's 'Limits and known gaps'"


class InternalConsistencyError(MinkowskiError, AssertionError):
    """Two independent certified routes disagree. This is a bug: please report it."""

    exit_code = 1


class TimeLimitError(ComplexityLimitError):
    """The computation ran past the time limit set with :func:`minkowski_exact.time_limit`
    (or the CLI's ``--timeout``)."""

    hint = ("raise the time limit (--timeout SECONDS), shrink the window or use curves of "
            "lower degree")


class MissingExtraError(MinkowskiError):
    """An optional dependency (extra) is not installed."""

    hint = "pip install 'minkowski_exact[all]' (every extra), or the extra named above"
