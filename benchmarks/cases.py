"""The benchmark cases: curve pairs with a window, and which peers run on them.

Each case carries the two curve specs (``minkowski_exact`` syntax), the window
``(xmin, xmax, ymin, ymax)`` (None: the whole envelope of two closed curves), and optional
data for the peers: ``sympy`` (rational parameterizations for the SymPy-only pipeline) and
``sample`` (float parameterizations and parameter ranges for the polygonal approximation).
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, field

STAR_WINDOW = ("-1/4", "1/4", "3/4", "5/4")
CIRCLE = "cos(t), sin(t)"


@dataclass
class Case:
    name: str
    a: str
    b: str
    window: tuple[str, str, str, str] | None
    note: str = ""
    # SymPy-only peer: (xa(u), ya(u), xb(v), yb(v)) as SymPy strings in rational form
    sympy: tuple[str, str, str, str] | None = None
    # polygonal peer: numpy-evaluable float expressions in t and their parameter ranges
    sample: dict | None = None
    tags: set[str] = field(default_factory=set)


_RAT_CIRCLE = ("(1 - u**2)/(1 + u**2)", "2*u/(1 + u**2)")
_TWO_PI = (0.0, 2 * math.pi)


def _power(n: int, window, tags=()) -> Case:
    return Case(
        f"power_{n}", CIRCLE, f"t, t**{n}", window,
        note=f"unit circle ⊕ (t, t^{n})",
        sympy=(*_RAT_CIRCLE, "v", f"v**{n}") if n <= 4 else None,
        sample={"a": ("cos(t)", "sin(t)", _TWO_PI), "b": ("t", f"t**{n}", (-1.6, 1.6))},
        tags=set(tags),
    )


def _random_poly_curve(rng: random.Random, degree: int) -> str:
    """A regular polynomial curve (t, p(t)): x' = 1 never vanishes, so it is regular.

    Small integer coefficients / 4, leading coefficient non-zero; fixed seed, so the same
    curves every run.
    """
    coeffs = [rng.randint(-4, 4) for _ in range(degree)] + [rng.choice([-4, -3, -2, 2, 3, 4])]
    if degree == 2 and abs(coeffs[2]) == 2:
        # A parabola c t^2 + ... has radius of curvature 1/(2|c|) at its vertex: c = ±2/4
        # equals the unit circle's, a cusp on a turning point (non-generic, refused).
        coeffs[2] = 3 if coeffs[2] > 0 else -3
    terms = [f"{c}/4*t**{k}" for k, c in enumerate(coeffs) if c]
    return "t, " + " + ".join(terms)


def all_cases() -> list[Case]:
    cases = [
        Case("circles", CIRCLE, "1/2*cos(t), 1/2*sin(t)", None,
             note="unit circle ⊕ circle r=1/2 (tiny smoke case)", tags={"tiny"}),
        Case("star", CIRCLE, "t, t**4", STAR_WINDOW,
             note="paper Examples 1 and 3: unit circle ⊕ (t, t^4)",
             sympy=(*_RAT_CIRCLE, "v", "v**4"),
             sample={"a": ("cos(t)", "sin(t)", _TWO_PI), "b": ("t", "t**4", (-1.6, 1.6))}),
        Case("star_whole", CIRCLE, "t, t**4", ("-1", "1", "-1/2", "5/4"),
             note="star, window with the whole bounded structure",
             sample={"a": ("cos(t)", "sin(t)", _TWO_PI), "b": ("t", "t**4", (-1.6, 1.6))}),
    ]
    for n in (2, 3, 4, 5, 6, 7, 8):
        cases.append(_power(n, POWER_WINDOWS.get(n, POWER_WINDOW)))
    cases += [
        Case("ellipses", "2*cos(t), sin(t)", "cos(t), 2/3*sin(t)", None,
             note="ellipse(2,1) ⊕ ellipse(1,2/3), whole envelope"),
        Case("ellipse_trig2", "2*cos(t), sin(t)",
             "cos(t) + 1/10*cos(2*t), sin(t) - 1/10*sin(2*t)", None,
             note="ellipse(2,1) ⊕ trig curve of degree 2"),
        Case("ellipse_trig3", "2*cos(t), sin(t)",
             "cos(t) + 1/10*cos(3*t), sin(t) - 1/10*sin(3*t)", None,
             note="ellipse(2,1) ⊕ non-convex trig curve of degree 3"),
    ]
    rng = random.Random(20240609)
    for d in (2, 3, 4, 5, 6, 7, 8):
        spec = _random_poly_curve(rng, d)
        cases.append(Case(f"random_poly_{d}", CIRCLE, spec, RANDOM_WINDOWS.get(d, RANDOM_WINDOW),
                          note=f"unit circle ⊕ random ({spec}), seed 20240609"))
    return cases


# windows containing the inner structure; a side must not pass through a
# characteristic point (WindowError otherwise)
POWER_WINDOW = ("-7/11", "7/11", "2/7", "13/10")
POWER_WINDOWS: dict[int, tuple[str, str, str, str]] = {}
RANDOM_WINDOW = ("-9/7", "9/7", "-13/11", "11/9")
RANDOM_WINDOWS: dict[int, tuple[str, str, str, str]] = {}


def get_cases(names: list[str] | None) -> list[Case]:
    cases = all_cases()
    if not names:
        return cases
    by_name = {c.name: c for c in cases}
    unknown = [n for n in names if n not in by_name]
    if unknown:
        raise SystemExit(f"unknown case(s): {', '.join(unknown)}; known: {', '.join(by_name)}")
    return [by_name[n] for n in names]
