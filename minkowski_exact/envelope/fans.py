"""Corner copies cut to their turning fans.

The end copy of a corner P of one curve over a curved piece β of the other changes the
degree only where β's tangent lies strictly between the corner's two tangents, or their
opposites (:meth:`minkowski_exact.degree.Degrees._end_copy_crossing`: ±2 there, 0
elsewhere). The rest is a phantom: no envelope, the same degree on both sides. Whole
phantom copies make the arrangement grow with the square of the corners — each corner's
copy of a pen meets its neighbours' copies, an n-gon ⊕ a circle had n whole circles — so
:func:`fan_charts` keeps, for one corner and one piece, the parameter intervals of the fan
only. They are cut exactly at the fan's boundary, a root of β' × t (irrational in
general: the chart's range end is then a :class:`RealAlgebraic`). There the arc of J = 0
of the corner's side piece with β ends, tangent to the copy, at the same pair of curve
points: the copy's end is that endpoint of Γ, on the same vertical line, and needs no
line of its own. (Rational stubs past the boundary, as cut before, gave a third of the
critical lines of an n-gon ⊕ a circle and half of its arcs.) The dropped parts are no
arcs at all, so a face sample may land on one: :class:`~minkowski_exact.degree.Degrees`
then takes another sample.

For a closed piece the parameter runs over the circle ℝ ∪ {∞}; a copy with a fan
interval through t = ∞ stays whole (of a circle pen, the copies of two corners: the outer
and the inner fan that hold the angle of t = ∞).

>>> from minkowski_exact.curves import Curve, PiecewiseCurve
>>> from minkowski_exact.convolution import charts, end_charts
>>> square = PiecewiseCurve.parse("t, t/3; t in [0, 1] | 1 - t/3, 1/3 + t; t in [0, 1] | "
...                               "2/3 - t, 4/3 - t/3; t in [0, 1] | -1/3 + t/3, 1 - t; "
...                               "t in [0, 1]")
>>> circle = Curve.circle(fmpq(1, 5))
>>> cuts = [fan_charts(c, charts(circle), circle) for c in end_charts(square)]
>>> # two quarter arcs, or the whole copy (a fan holds t = ∞)
>>> [None if cut is None else len(cut) for cut in cuts]
[None, 2, None, 2]
"""

from __future__ import annotations

import itertools

from flint import fmpq, fmpq_poly

from ..algebra.real_algebraic import RealAlgebraic, rational_between, real_roots, sorted_exactly
from ..convolution import Chart
from ..curves import Curve, arc_ends
from .collinear import is_straight

__all__ = ["fan_charts"]


def fan_charts(corner: Chart, moving: list[Chart], closed: Curve | None,
               support: tuple[int, int] = (0, 0)) -> list[Chart] | None:
    """The charts of the moving piece (its main chart, and the one at infinity of a
    closed curve ``closed``) cut to the turning fan of the ``corner`` end chart: new
    charts over the fan intervals (an empty list: the copy is all phantom), or
    None when the copy stays as it is (no corner, a straight or unbounded piece, a fan
    boundary at t = ∞ or a fan interval through it).

    With ``support`` (the region sides of the corner's shape and of the moving piece, for
    a sum of filled shapes) only the support fan is kept, where the copy can bound the
    filled sum: a convex corner of its region, its tangents b₋, b₊ turned to run with the
    region on the left (σ_c b₋ × b₊ > 0), and the moving tangent σ_m a strictly between
    them (b₋ × σ_m a > 0 and σ_m a × b₊ > 0). Elsewhere the half-plane of the moving piece
    plus the corner's sector of its region is a whole neighbourhood: the copy is inside
    the sum. A straight moving piece is then kept whole or dropped."""
    main = next(c for c in moving if not c.at_infinity)
    curve = main.curve
    assert curve.domain is not None
    if corner.joint is None or curve.domain.kind == "line":
        return None
    straight = is_straight(curve)
    if straight and not all(support):
        return None
    following, start = corner.joint
    sides = (corner.curve.tangent_at(corner.rational_ends()[0]), following.tangent_at(start))
    corner_side, moving_side = support
    convex = corner_side * (sides[0][0] * sides[1][1] - sides[0][1] * sides[1][0]) > 0

    def in_fan(before: fmpq, after: fmpq) -> bool:  # a × b₋, a × b₊ at one parameter
        if corner_side:  # the support fan only
            return convex and -moving_side * before > 0 < moving_side * after
        return (before > 0) != (after > 0)  # the two sides' signs differ: Δ = ±2

    if straight:  # a segment: one tangent direction, the crosses are numbers
        ax, ay = curve.tangent_at(arc_ends(curve)[0])
        before, after = (ax * t[1] - ay * t[0] for t in sides)
        if before == 0 or after == 0:
            return None
        return None if in_fan(before, after) else []
    dx, dy = curve.tangent()
    crosses = [dx * t[1] - dy * t[0] for t in sides]  # a × b₋, a × b₊
    if any(g.is_zero() for g in crosses):
        return None

    def in_fan_at(t: fmpq) -> bool:
        return in_fan(crosses[0](t), crosses[1](t))

    if curve.domain.kind == "arc":
        lo, hi = arc_ends(curve)
        return _arc_runs(curve, lo, hi, _roots_of_either(crosses, lo, hi), in_fan_at)
    assert closed is not None
    at_infinity = closed.chart_at_infinity().tangent_at(fmpq(0))
    if any(t[0] * at_infinity[1] - t[1] * at_infinity[0] == 0 for t in sides):
        return None
    return _closed_runs(curve, _roots_of_either(crosses), in_fan_at)


def _roots_of_either(crosses: list[fmpq_poly], lo: fmpq | None = None,
                     hi: fmpq | None = None) -> list[RealAlgebraic]:
    """The distinct real roots of a × b₋ · a × b₊ (strictly between ``lo`` and ``hi``
    when given), increasing: each factor's alone, then merged exactly. A side's cross is
    its direction's tangency condition, the same polynomial in the neighbouring corner's
    fan and (up to a constant) in the side's own J with the piece, so its isolation is
    found in the roots' cache; the product's was a new polynomial at every corner.

    >>> t = fmpq_poly([0, 1])
    >>> [str(r.as_rational()) for r in _roots_of_either([t * (t - 1), t - 1], -1, 2)]
    ['0', '1']
    """
    roots = sorted_exactly([r for cross in crosses
                            for r in real_roots(cross, lo, hi, lo_open=True, hi_open=True)])
    return [r for k, r in enumerate(roots) if k == 0 or r != roots[k - 1]]


def _arc_runs(curve: Curve, lo: fmpq, hi: fmpq, roots: list[RealAlgebraic],
              in_fan) -> list[Chart]:
    """The fan runs of a bounded piece: its range cut at the roots."""
    ends: list[RealAlgebraic | fmpq] = [lo, *roots, hi]
    return _runs(curve, ends, [in_fan(rational_between(a, b))
                               for a, b in itertools.pairwise(ends)])


def _closed_runs(curve: Curve, roots: list[RealAlgebraic], in_fan) -> list[Chart] | None:
    """The fan runs of a closed piece, on the circle of parameters ℝ ∪ {∞}: None when the
    interval through t = ∞ (after the last root, before the first) is in the fan — a chart
    s = -1/t would hold it, but its pairs would not be the same pairs as the main chart's
    (where arcs of J = 0 end on the copy). The other intervals lie between two roots."""
    if not roots:  # one sign of each side all round: in the fan everywhere or nowhere
        return None if in_fan(fmpq(0)) else []
    if in_fan(fmpq(roots[-1].hi) + 1):
        return None
    return _runs(curve, list(roots), [in_fan(rational_between(a, b))
                                      for a, b in itertools.pairwise(roots)])


def _runs(curve: Curve, ends: list, fan: list[bool]) -> list[Chart]:
    """Charts over the maximal runs of fan intervals (interval k from ends[k] to
    ends[k + 1]), each from the first interval's lower end to the last one's upper end:
    exact roots, irrational in general (a fan's boundary), or a bounded piece's own ends."""
    out = []
    k = 0
    while k < len(fan):
        if not fan[k]:
            k += 1
            continue
        first = k
        while k + 1 < len(fan) and fan[k + 1]:
            k += 1
        out.append(Chart(curve, ends[first], ends[k + 1]))
        k += 1
    return out
