"""The value types of the envelope's results: generating pairs and characteristic points.

A :class:`Preimage` is one generating parameter pair (u, v) of a point of Γ on one piece
of the augmented envelope; a :class:`CharacteristicPoint` is a certified point of Γ in
the window with every pair found for it; a :class:`FoundPoint` is what one search step
reports before the records of one point of the plane are merged.

>>> from flint import fmpq
>>> from minkowski_exact.curves import Curve
>>> from minkowski_exact.convolution import charts
>>> c = charts(Curve.circle(1))[0]
>>> half = RealAlgebraic.from_rational(fmpq(1, 2))
>>> p = Preimage(c, c, half, half, {})
>>> same_parameters(p, Preimage(c, c, half, half, {})), len(distinct_pairs([p, p]))
(True, 1)
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field

from flint import arb, fmpq

from ..algebra.real_algebraic import RealAlgebraic
from ..convolution import Chart
from ..curves import Curve, rational_key

__all__ = [
    "KIND_ORDER",
    "CharacteristicPoint",
    "FoundPoint",
    "Joint",
    "Joints",
    "Preimage",
    "distinct_pairs",
    "pair_key",
    "same_parameters",
]

#: The kinds of characteristic points, most significant first: a merged record takes the
#: first of its kinds as ``kind`` and the others as ``also``.
KIND_ORDER = (
    "self_intersection",
    "cusp",
    "turning_horizontal",
    "turning_vertical",
    "inflection",
    "endpoint",
    "border",
)

#: Equal points of consecutive pieces of a piecewise curve: ((piece, end), (next, start)).
Joint = tuple[tuple[Curve, fmpq], tuple[Curve, fmpq]]


@dataclass
class Preimage:
    """One generating parameter pair (u, v) of an envelope point, in charts (a, b).

    ``u`` and ``v`` are exact real algebraic numbers (roots of eliminants); ``box`` is an
    isolating box of the system that found them (positive width in each variable).
    """

    chart_a: Chart
    chart_b: Chart
    u: RealAlgebraic
    v: RealAlgebraic
    box: dict[str, tuple[fmpq, fmpq]]
    #: for a border point: the window side it solves exactly ("left", "right", ...)
    side: str | None = None
    #: the exact point f(u, v) once known (a straight piece at a rational parameter), ()
    #: once known not to be (:meth:`LocalGeometry.exact_point` fills it in)
    exact: tuple[fmpq, fmpq] | tuple[()] | None = field(default=None, compare=False)
    #: balls of the point f(u, v) by precision (:meth:`LocalGeometry.point_ball`): a ball
    #: made before a refinement still holds the point
    point_balls: dict[int, tuple[arb, arb]] = field(default_factory=dict, compare=False,
                                                    repr=False)

    def __repr__(self) -> str:
        # short: the charts hold whole curves; the parameters as the points table shows them
        u, v = self.parameter_text()
        return f"Preimage(u: {u}, v: {v})"

    def balls(self, bits: int) -> dict[str, arb]:
        """{"u": ball, "v": ball} after refining both to about ``bits`` bits."""
        self.u.refine_bits(bits)
        self.v.refine_bits(bits)
        return {"u": self.u.to_arb(bits + 64), "v": self.v.to_arb(bits + 64)}

    def same_as(self, other: Preimage) -> bool:
        """Exact equality of the parameter pairs (same charts, equal algebraic numbers)."""
        # identity first: a chart is compared field by field otherwise (its curve too)
        return (
            (self.chart_a is other.chart_a or self.chart_a == other.chart_a)
            and (self.chart_b is other.chart_b or self.chart_b == other.chart_b)
            and self.u == other.u
            and self.v == other.v
        )

    def parameter_text(self, digits: int = 6) -> tuple[str, str]:
        """Human-readable u and v (``inf`` for the point at infinity of a closed curve)."""
        return _param_text(self.chart_a, self.u, digits), _param_text(self.chart_b, self.v, digits)


def _param_text(chart: Chart, value: RealAlgebraic, digits: int) -> str:
    """For display: the parameter, or the angle θ = offset + 2·atan(s) of a trig curve."""
    curve = chart.curve
    if curve.trig:
        offset = float(curve.theta_offset)
        theta = offset + (math.pi if chart.at_infinity else 2 * math.atan(float(value)))
        theta = math.remainder(theta, 2 * math.pi)
        return f"θ={theta:.{digits}f}"
    if chart.at_infinity:
        return f"{curve.param}=inf"
    return f"{float(value):.{digits}f}"


@dataclass
class FoundPoint:
    """One characteristic point as a search step reports it: its kind, the pairs found
    for it, and its exact x when it lies on a candidate line (self-intersections)."""

    kind: str
    preimages: list[Preimage]
    x_exact: RealAlgebraic | None = None


@dataclass
class CharacteristicPoint:
    """A certified characteristic point of Γ.

    ``x``/``y`` are arb balls that provably contain the exact coordinates; ``preimages``
    lists every generating pair found (two or more for a self-intersection). ``x_exact``
    is the exact x-coordinate when the point lies on a candidate line of D (a root of an
    irreducible factor of disc_y F · lc_y F).
    """

    kind: str
    also: tuple[str, ...]
    preimages: list[Preimage]
    x: arb
    y: arb
    x_exact: RealAlgebraic | None = None
    kinds: set[str] = field(default_factory=set, repr=False)

    @property
    def pairs(self) -> list[Preimage]:
        """The distinct generating parameter pairs (an endpoint's pair is listed once,
        though ``preimages`` holds it on both pieces: the end of Γ and the end copy; at a
        joint of a piecewise curve both sides are listed, one per piece)."""
        return distinct_pairs(self.preimages)

    @property
    def side(self) -> str | None:
        """The window side a border point lies on (``left``/``right``/``bottom``/``top``)."""
        return next((p.side for p in self.preimages if p.side is not None), None)


class Joints:
    """The joints of the pieces, indexed by piece: a piece has at most two (its start and
    its end), so whether two curve points are the two sides of a joint is decided without
    a pass over all of them (shapes of hundreds of pieces).

    >>> len(Joints([])), list(Joints([]))
    (0, [])
    """

    def __init__(self, joints: Iterable[Joint] = ()) -> None:
        self.pairs: list[Joint] = list(joints)
        #: per piece (by identity): (its parameter there, the other piece's id, its parameter)
        self.by_piece: dict[int, list[tuple[fmpq, int, fmpq]]] = {}
        for (curve_end, end), (curve_start, start) in self.pairs:
            self.by_piece.setdefault(id(curve_end), []).append((end, id(curve_start), start))
            self.by_piece.setdefault(id(curve_start), []).append((start, id(curve_end), end))
        # For pair_key: the joint sides as (piece by value, parameter's rational_key) —
        # equal pieces are one curve for same_parameters — grouped into the components
        # of the joints.
        neighbours: dict[tuple[Curve, tuple], list[tuple[Curve, tuple]]] = {}
        for (curve_a, ta), (curve_b, tb) in self.pairs:
            a, b = (curve_a, rational_key(ta)), (curve_b, rational_key(tb))
            neighbours.setdefault(a, []).append(b)
            neighbours.setdefault(b, []).append(a)
        #: per joint side (piece, rational_key of its parameter): its component's number
        self.component: dict[tuple[Curve, tuple], int] = {}
        #: per piece (by value): the parameters of its joint sides
        self.sides_of: dict[Curve, list[fmpq]] = {}
        for number, first in enumerate(neighbours):
            self.sides_of.setdefault(first[0], []).append(fmpq(*first[1]))
            todo = [first]
            while todo:  # numbered by the first side reached: components are disjoint
                side = todo.pop()
                if side not in self.component:
                    self.component[side] = number
                    todo += neighbours[side]

    def __iter__(self) -> Iterator[Joint]:
        return iter(self.pairs)

    def __len__(self) -> int:
        return len(self.pairs)


def same_parameters(p: Preimage, q: Preimage, joints: Joints | Sequence[Joint] = ()) -> bool:
    """Whether two preimages are the same pair of curve points: equal parameters of the
    same curve piece (possibly on two pieces of the augmented envelope, an arc of J = 0
    ending on the end copy through it), or the two sides of a joint in ``joints``."""
    index = joints if isinstance(joints, Joints) else Joints(joints)
    return (_same_curve_point(p.chart_a, p.u, q.chart_a, q.u, index)
            and _same_curve_point(p.chart_b, p.v, q.chart_b, q.v, index))


def _same_curve_point(c1: Chart, t1: RealAlgebraic, c2: Chart, t2: RealAlgebraic,
                      joints: Joints) -> bool:
    if c1.at_infinity == c2.at_infinity and c1.curve == c2.curve and t1 == t2:
        return True
    if c1.at_infinity or c2.at_infinity:
        return False
    return any(other == id(c2.curve) and t1 == here and t2 == there
               for here, other, there in joints.by_piece.get(id(c1.curve), ()))


def pair_key(p: Preimage, joints: Joints) -> tuple[Hashable, Hashable]:
    """A hashable key shared by any two preimages that :func:`same_parameters` calls one
    pair: per curve point its piece (by value, as :func:`same_parameters` compares
    pieces), or at a joint the component of the joints through it. Equal keys decide
    nothing; different keys prove "not the same pair", so that finding the equal pairs
    among thousands is a dictionary lookup followed by exact tests.

    >>> from flint import fmpq
    >>> from minkowski_exact.convolution import charts
    >>> c = charts(Curve.circle(1))[0]
    >>> half = RealAlgebraic.from_rational(fmpq(1, 2))
    >>> pair_key(Preimage(c, c, half, half, {}), Joints()) == pair_key(
    ...     Preimage(c, c, half, half, {}), Joints())
    True
    """
    return _point_key(p.chart_a, p.u, joints), _point_key(p.chart_b, p.v, joints)


def _point_key(chart: Chart, t: RealAlgebraic, joints: Joints) -> Hashable:
    """The key of one curve point (see :func:`_same_curve_point`)."""
    if chart.at_infinity:
        return "at infinity", chart.curve
    here = next((q for q in joints.sides_of.get(chart.curve, ()) if t == q), None)
    if here is None:
        return "piece", chart.curve
    return "joint", joints.component[(chart.curve, rational_key(here))]


def distinct_pairs(group: list[Preimage],
                   joints: Joints | Sequence[Joint] = ()) -> list[Preimage]:
    """The preimages of one point with repeated pairs dropped (a pair can lie on two
    pieces of the augmented envelope, or on both sides of a joint)."""
    joints = joints if isinstance(joints, Joints) else Joints(joints)
    distinct: list[Preimage] = []
    for p in group:
        if not any(same_parameters(p, q, joints) for q in distinct):
            distinct.append(p)
    return distinct
