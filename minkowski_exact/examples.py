"""The paper's examples, ready to run (``minkowski-exact example NAME``).

>>> EXAMPLES["star"].window
('-1/4', '1/4', '3/4', '5/4')
>>> EXAMPLES["star"].curves() == (Curve.parse("cos(t), sin(t)"), Curve.parse("t, t**4"))
True
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from .curves import Curve

__all__ = ["EXAMPLES", "Example"]


@dataclass(frozen=True)
class Example:
    """Two curve specs, a window (or None for the whole envelope) and what it shows.

    ``curves`` builds the same two curves from exact coefficients (equal to parsing ``a``
    and ``b``; the tests check it), so that running an example needs no SymPy.
    """

    a: str
    b: str
    window: tuple[str, str, str, str] | None
    title: str
    curves: Callable[[], tuple[Curve, Curve]]


EXAMPLES: dict[str, Example] = {
    "star": Example(
        "cos(t), sin(t)",
        "t, t**4",
        ("-1/4", "1/4", "3/4", "5/4"),
        "Paper Examples 1 and 3: unit circle ⊕ (t, t⁴), the five-point star "
        "(13 characteristic points)",
        lambda: (Curve.circle(), Curve.polynomial([0, 1], [0, 0, 0, 0, 1])),
    ),
    "circles": Example(
        "cos(t), sin(t)",
        "1/2*cos(t), 1/2*sin(t)",
        None,
        "Paper Example 2: circles of radii 1 and 1/2, an annulus (8 turning points)",
        lambda: (Curve.circle(), Curve.circle("1/2")),
    ),
}
