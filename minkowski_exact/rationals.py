"""The one reader of exact numbers from text: window sides, points, distances, the numbers
of SVG files, fonts and batch jobs, and the decimal literals of curve specs.

A number is an integer or a decimal (``0.75``, ``-.5``, ``1.5e-3``, ``1_000``), optionally
over another one (``-1/4``, ``1.5e-1 / 3``), read as the exact rational it spells, never
through a float. Sizes that would take minutes or gigabytes to expand are refused before
any arithmetic: an exponent above :data:`MAX_EXPONENT` in magnitude (``1e99999999`` is a
hundred-million-digit integer) and a numeral of more than :data:`MAX_DIGITS` digits
(Python refuses to convert such a string to an integer anyway). Every refusal is an
:class:`~minkowski_exact.errors.InputError` (exit status 2) with a one-line message.

>>> exact_number("-1/4"), exact_number("0.75"), exact_number(" 1.5e-1 / 3 ")
(Fraction(-1, 4), Fraction(3, 4), Fraction(1, 20))
>>> exact_number("1e99999999")
Traceback (most recent call last):
...
minkowski_exact.errors.InputError: the exponent of 1e99999999 is above 100000
"""

from __future__ import annotations

import math
import re
from fractions import Fraction

from .errors import InputError

__all__ = ["MAX_DIGITS", "MAX_EXPONENT", "exact_number"]

#: The largest |exponent| of a decimal: 10**100000 takes milliseconds, 10**99999999 minutes.
MAX_EXPONENT = 100_000
#: The most digits of one numeral (its integer and fraction parts together), below Python's
#: own limit of 4300 digits on int(str) (which is quadratic in the length).
MAX_DIGITS = 4_000

_DIGITS = r"[0-9]+(?:_[0-9]+)*"
# one side of a fraction, as sympy.Rational and fractions.Fraction read it (ASCII digits)
_DECIMAL = re.compile(rf"(?P<sign>[-+]?)(?:(?P<int>{_DIGITS})(?:\.(?P<frac>{_DIGITS})?)?"
                      rf"|\.(?P<only>{_DIGITS}))(?:[eE](?P<exp>[-+]?{_DIGITS}))?")
#: How much of a refused text a message quotes (a message stays one short line).
_QUOTED = 40


def exact_number(value: str | int | float | Fraction) -> Fraction:
    """The exact rational a number spells: a string as in the module docstring (spaces are
    ignored, as SymPy's ``Rational`` ignores them), an ``int`` or ``Fraction`` as it is, a
    finite float as the decimal it prints as (``0.1`` is 1/10, as :func:`repr` shows it).

    >>> exact_number("1_000"), exact_number(0.1), exact_number("2/0.5")
    (Fraction(1000, 1), Fraction(1, 10), Fraction(4, 1))
    >>> exact_number("1/0")
    Traceback (most recent call last):
    ...
    minkowski_exact.errors.InputError: '1/0' is not an exact rational number (a zero denominator)
    """
    if isinstance(value, bool):  # True is an int, but never meant as one
        raise InputError(f"{value!r} is not a number")
    if isinstance(value, Fraction):
        return value
    if isinstance(value, int):
        return Fraction(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise InputError(f"{value!r} is not a finite number")
        return exact_number(repr(value))
    if not isinstance(value, str):
        raise InputError(f"{_quote(repr(value))} is not an exact rational number "
                         "(give e.g. 3/10 or '0.3')")
    text = value.strip().replace(" ", "")
    numerator, slash, denominator = text.partition("/")
    num = _decimal(numerator, value)
    den = _decimal(denominator, value) if slash else Fraction(1)
    if den == 0:
        raise InputError(f"{_quote(repr(value.strip()))} is not an exact rational number "
                         "(a zero denominator)")
    return num / den


def _decimal(text: str, whole: str) -> Fraction:
    """One side of a fraction, its sizes checked before anything is converted."""
    match = _DECIMAL.fullmatch(text)
    if match is None:
        raise InputError(f"{_quote(repr(whole.strip()))} is not an exact rational number "
                         "(give e.g. 3/10 or '0.3')")
    whole_part = (match["int"] or "").replace("_", "")
    fraction = (match["frac"] or match["only"] or "").replace("_", "")
    exponent_text = (match["exp"] or "0").replace("_", "")
    # the exponent's significant digits are counted first: int() of them must stay cheap
    significant = exponent_text.lstrip("+-").lstrip("0") or "0"
    if len(significant) > len(str(MAX_EXPONENT)) or int(significant) > MAX_EXPONENT:
        bound = f"below -{MAX_EXPONENT}" if exponent_text.startswith("-") else \
            f"above {MAX_EXPONENT}"
        raise InputError(f"the exponent of {_quote(text)} is {bound}")
    if len(whole_part) + len(fraction) > MAX_DIGITS:
        raise InputError(f"the number {_quote(text)} has {len(whole_part) + len(fraction)} "
                         f"digits, more than {MAX_DIGITS}")
    mantissa = int(whole_part + fraction or "0")
    exponent = (-1 if exponent_text.startswith("-") else 1) * int(significant) - len(fraction)
    exact = mantissa * Fraction(10) ** exponent
    return -exact if match["sign"] == "-" else exact


def _quote(text: str) -> str:
    """``text``, cut to a short prefix when long (a message stays one short line)."""
    return text if len(text) <= _QUOTED else f"{text[:_QUOTED]}... ({len(text)} characters)"
