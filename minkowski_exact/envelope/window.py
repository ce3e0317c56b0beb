"""The window R of an analysis: exact rational bounds, and the default one of two bounded
curves (a box strictly containing the whole convolution, so that Γ has no border points);
:class:`SweepWindow`, the window as the sweep sees it (the user's box turned with the
curves when the sweep runs in a turned frame, :mod:`minkowski_exact.frame`).

>>> from minkowski_exact.curves import Curve
>>> parse_window(["-1/4", "1/4", "0.75", "5/4"])
(-1/4, 1/4, 3/4, 5/4)
>>> curve_box(Curve.parse("t, t**2; t in [-1, 2]"))
(-1, 2, 0, 4)
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cached_property

from flint import arb, fmpq, fmpz_mpoly

from ..algebra.polys import arb_prec, arb_to_fmpq_interval, outward_floats, to_fmpz_poly
from ..algebra.real_algebraic import RealAlgebraic, real_roots
from ..convolution import Convolution
from ..curves import Curve, Operand, PiecewiseCurve, Shape, curve_pieces, to_fmpq
from ..errors import CurveSpecError, NonGenericError, WindowError
from ..frame import IDENTITY, Rotation

__all__ = ["SIDES", "SweepWindow", "Window", "curve_box", "default_window", "float_x_range",
           "image_box", "is_bounded", "parse_window", "range_box"]

#: (xmin, xmax, ymin, ymax), exact rationals with xmin < xmax and ymin < ymax.
Window = tuple[fmpq, fmpq, fmpq, fmpq]

def float_x_range(boxes: list[Window] | None) -> tuple[float, float]:
    """Floats around the x-range of a list of boxes, for "cannot meet" prefilters:
    rounded outward; everything for None (unbounded), an empty range (lo > hi) for [].

    >>> float_x_range(None), float_x_range([])
    ((-inf, inf), (inf, -inf))
    """
    if boxes is None:
        return -math.inf, math.inf
    if not boxes:
        return math.inf, -math.inf
    return outward_floats(min(b[0] for b in boxes), max(b[1] for b in boxes))


#: The sides of a window, named in the frame of its box; each runs from its first corner
#: to its second ("bl": bottom left, ...), the box's other coordinate increasing.
SIDES = {"left": ("bl", "tl"), "right": ("br", "tr"), "bottom": ("bl", "br"),
         "top": ("tl", "tr")}


@dataclass(frozen=True)
class SweepWindow:
    """The window R in the sweep's frame: the axis-parallel ``box`` of a frame that
    ``frame`` turns into the sweep's. With the identity it is the box itself; turned, a
    rectangle with no vertical side, whose sides are general lines: the sweep's critical
    lines then include its four corners, its section by a vertical line is bounded by a
    lower and an upper chain of two sides each, and a point is located by its coordinates
    in the box's frame (exact rationals against the box's rational sides).

    >>> from minkowski_exact.frame import ROTATIONS
    >>> w = SweepWindow((fmpq(0), fmpq(2), fmpq(0), fmpq(1)), ROTATIONS[1])
    >>> w.corners["br"], w.x_range, w.section(fmpq(0))
    ((6/5, 8/5), (-4/5, 6/5), (0, 5/3))
    >>> [w.chain_of(side) for side in SIDES]
    ['lower', 'upper', 'lower', 'upper']
    """

    box: Window
    frame: Rotation = IDENTITY

    @cached_property
    def turned(self) -> bool:
        """Whether the box is turned (its sides are not axis-parallel in the sweep)."""
        return not self.frame.is_identity

    @cached_property
    def corners(self) -> dict[str, tuple[fmpq, fmpq]]:
        """The corners "bl", "br", "tl", "tr" in the sweep's frame, exactly."""
        xmin, xmax, ymin, ymax = self.box
        return {name: self.frame.turn_point((x, y)) for name, (x, y) in
                {"bl": (xmin, ymin), "br": (xmax, ymin), "tl": (xmin, ymax),
                 "tr": (xmax, ymax)}.items()}

    @cached_property
    def x_range(self) -> tuple[fmpq, fmpq]:
        """The least and the greatest x of the window in the sweep's frame."""
        xs = [x for x, _ in self.corners.values()]
        return min(xs), max(xs)

    @cached_property
    def corner_xs(self) -> list[fmpq]:
        """The distinct x of the corners, sorted (critical lines of the sweep); a turned
        window with two corners on one vertical line is special for the sweep's axes."""
        xs = sorted({x for x, _ in self.corners.values()})
        if self.turned and len(xs) < 4:
            raise NonGenericError("two corners of the turned window lie on one vertical line")
        return xs

    def form(self, side: str) -> tuple[fmpq, fmpq, fmpq]:
        """(a, b, value): the side is a·x + b·y = value in the sweep's frame (a·x + b·y is
        the box frame's x on "left"/"right", its y on "bottom"/"top")."""
        xmin, xmax, ymin, ymax = self.box
        c, s = self.frame.c, self.frame.s
        if side in ("left", "right"):  # Rᵀ(x, y) = (c·x + s·y, c·y − s·x)
            return c, s, xmin if side == "left" else xmax
        return -s, c, ymin if side == "bottom" else ymax

    def inward(self, side: str) -> tuple[fmpq, fmpq]:
        """The side's normal pointing into the window, in the sweep's frame."""
        a, b, _ = self.form(side)
        return (a, b) if side in ("left", "bottom") else (-a, -b)

    def clear_of_side(self, side: str, box: Window) -> bool:
        """Whether a rational box of the sweep's frame lies strictly inside the side's
        half-plane (exactly, at its four corners): then nothing in it is on the side's
        line.

        >>> w = SweepWindow((fmpq(0), fmpq(4), fmpq(0), fmpq(4)))
        >>> box = (fmpq(1), fmpq(2), fmpq(0), fmpq(3))
        >>> [w.clear_of_side(side, box) for side in ("left", "bottom", "right", "top")]
        [True, False, True, True]
        """
        a, b, value = self.form(side)
        forms = [a * x + b * y for x in box[:2] for y in box[2:]]
        return min(forms) > value if side in ("left", "bottom") else max(forms) < value

    def chain_of(self, side: str) -> str | None:
        """"lower" if the window lies above the side, "upper" if below, None for a
        vertical side (the left and right sides of an unturned box)."""
        ny = self.inward(side)[1]
        return None if ny == 0 else "lower" if ny > 0 else "upper"

    def angle(self, side: str) -> float:
        """The direction of the side from its first corner to its second, in degrees:
        a placeholder of the graph's rotation system (the orders it encodes are exact:
        the direction's quadrant is that of exact rationals)."""
        (x0, y0), (x1, y1) = (self.corners[c] for c in SIDES[side])
        return math.degrees(math.atan2(float(y1 - y0), float(x1 - x0)))

    def section(self, x: fmpq) -> tuple[fmpq, fmpq]:
        """The window's bottom and top on the vertical line at a rational x of its
        x-range: the highest of its lower chain and the lowest of its upper chain."""
        if not self.turned:
            return self.box[2], self.box[3]
        lows: list[fmpq] = []
        highs: list[fmpq] = []
        for side in SIDES:
            a, b, value = self.form(side)
            y = (value - a * x) / b
            (lows if self.chain_of(side) == "lower" else highs).append(y)
        return max(lows), min(highs)

    def side_equation(self, side: str, nx: fmpz_mpoly, ny: fmpz_mpoly,
                      den: fmpz_mpoly) -> fmpz_mpoly:
        """The side's equation on a piece whose map is (nx/den, ny/den), with integer
        coefficients: a·nx + b·ny − value·den = 0, cleared of denominators."""
        coefficients = self.form(side)
        scale = math.lcm(*(int(q.q) for q in coefficients))
        a, b, value = (int((q * scale).p) for q in coefficients)
        return nx * a + ny * b - den * value

    def user_balls(self, x: arb, y: arb) -> tuple[arb, arb]:
        """Balls of a point's coordinates in the box's frame, from the sweep's."""
        return (x, y) if not self.turned else self.frame.back_ball(x, y)

    @cached_property
    def ball_outside(self) -> Callable[[arb, arb], bool]:
        """Whether a point given by sweep-frame balls is certainly outside the window: a
        function made once (the solvers test every box they exclude with it).

        >>> SweepWindow((fmpq(0), fmpq(1), fmpq(0), fmpq(1))).ball_outside(arb(2), arb(0))
        True
        """
        xmin, xmax, ymin, ymax = (arb(w) for w in self.box)
        if not self.turned:
            return lambda x, y: bool(x < xmin or x > xmax or y < ymin or y > ymax)
        back = self.frame.back_ball

        def outside(x: arb, y: arb) -> bool:
            ux, uy = back(x, y)
            return bool(ux < xmin or ux > xmax or uy < ymin or uy > ymax)

        return outside

    def point_outside(self, point: tuple[fmpq, fmpq]) -> bool:
        """Whether an exact sweep-frame point is outside the closed window, exactly (the
        test :attr:`ball_outside` makes on balls).

        >>> SweepWindow((fmpq(0), fmpq(1), fmpq(0), fmpq(1))).point_outside((fmpq(1), fmpq(2)))
        True
        """
        xmin, xmax, ymin, ymax = self.box
        x, y = self.frame.back_point(point) if self.turned else point
        return x < xmin or x > xmax or y < ymin or y > ymax

    def contains_box(self, box: Window) -> bool:
        """Whether the window strictly contains a sweep-frame box (exactly)."""
        xmin, xmax, ymin, ymax = self.box
        points = [self.frame.back_point((x, y)) for x in box[:2] for y in box[2:]]
        return all(xmin < x < xmax and ymin < y < ymax for x, y in points)

    def user_box(self, frame: Rotation) -> Window:
        """The window's box in the user's frame, for a sweep turned by ``frame``: its own
        box when it was given there, the bounding box of the sweep-frame box otherwise."""
        return self.box if self.frame == frame else frame.back_box(self.box)


def parse_window(window: Sequence[object] | None) -> Window | None:
    """A window (xmin, xmax, ymin, ymax) of exact rationals, or None.

    >>> parse_window(None) is None
    True
    """
    if window is None:
        return None
    if len(window) != 4:
        raise WindowError("a window is four numbers XMIN XMAX YMIN YMAX")
    sides = []
    for name, side in zip(("XMIN", "XMAX", "YMIN", "YMAX"), window, strict=True):
        try:
            sides.append(to_fmpq(side))
        except CurveSpecError as exc:  # what the number reader says, on one line
            raise WindowError(f"the window's {name}: {exc}", hint="") from None
    xmin, xmax, ymin, ymax = sides
    if not (xmin < xmax and ymin < ymax):
        raise WindowError(f"empty window: need XMIN < XMAX and YMIN < YMAX, got {window}")
    return xmin, xmax, ymin, ymax


def is_bounded(curve: Operand) -> bool:
    """Whether the curve is a closed curve or a bounded arc (not on the whole line), or a
    shape of such curves.

    >>> from minkowski_exact.curves import Curve
    >>> is_bounded(Curve.parse("t, t**2; t in [0, 1]")), is_bounded(Curve.parse("t, t**2"))
    (True, False)
    """
    if isinstance(curve, Shape):
        return all(is_bounded(contour) for contour in curve.contours)
    if isinstance(curve, PiecewiseCurve):
        return True
    assert curve.domain is not None  # set when a Curve is constructed
    return curve.domain.kind != "line"


def curve_box(curve: Operand) -> Window:
    """Rational bounds (xmin, xmax, ymin, ymax) of a closed curve or a bounded arc: the
    extreme values of each coordinate are at its critical parameters, at the point at
    infinity or at the arc's ends.

    >>> from minkowski_exact.curves import Curve
    >>> curve_box(Curve.circle(1))[1] - 1 < fmpq(1, 10**30)
    True
    """
    if isinstance(curve, PiecewiseCurve | Shape):
        boxes = [curve_box(piece) for piece in curve_pieces(curve)]
        return (min(b[0] for b in boxes), max(b[1] for b in boxes),
                min(b[2] for b in boxes), max(b[3] for b in boxes))
    assert curve.domain is not None  # set when a Curve is constructed
    lo, hi = curve.domain.bounds or (None, None)
    return range_box(curve, lo, hi)


def range_box(curve: Curve, lo: fmpq | RealAlgebraic | None,
              hi: fmpq | RealAlgebraic | None) -> Window:
    """Rational bounds of a closed curve (lo, hi None) or of its points with lo <= t <= hi.

    >>> from minkowski_exact.curves import Curve
    >>> range_box(Curve.circle(1), fmpq(0), fmpq(1))[:2]  # the quarter from (1, 0) to (0, 1)
    (0, 1)
    """
    dx, dy, _ = curve.derivative()
    out = []
    for num, coord in ((dx, 0), (dy, 1)):
        critical = [] if num.is_zero() else real_roots(to_fmpz_poly(num), lo, hi)
        with arb_prec(128):  # a constant coordinate (num = 0) has its value at the ends
            if lo is None:
                values = [arb(curve.chart_at_infinity().point(fmpq(0))[coord])]
            else:  # an irrational end (a fan's boundary) by its ball
                values = [curve.point_arb(end.to_arb(128))[coord]
                          if isinstance(end, RealAlgebraic) else arb(curve.point(end)[coord])
                          for end in (lo, hi)]
            values += [curve.point_arb(r.to_arb(128))[coord] for r in critical]
        intervals = [arb_to_fmpq_interval(v) for v in values]
        out += [min(lo for lo, _ in intervals), max(hi for _, hi in intervals)]
    return out[0], out[1], out[2], out[3]


def image_box(a: Operand, b: Operand,
              convolution: Convolution) -> Window:
    """Rational bounds of the whole convolution of two bounded curves (of every point
    f(u, v), so of Γ and of the region it bounds).

    >>> from minkowski_exact.curves import Curve
    >>> from minkowski_exact.convolution import MinkowskiSum
    >>> image_box(Curve.circle(1), Curve.circle(fmpq(1, 2)), MinkowskiSum())[1] >= fmpq(3, 2)
    True
    """
    return convolution.image_box(curve_box(a), curve_box(b))


def default_window(a: Operand, b: Operand,
                   convolution: Convolution) -> Window:
    """For two bounded curves: a box strictly containing f(α, β) (so no border points),
    with integer sides at distance >= 1 from it (simple numbers for the user to read).

    >>> from minkowski_exact.curves import Curve
    >>> from minkowski_exact.convolution import MinkowskiSum
    >>> default_window(Curve.circle(1), Curve.circle(fmpq(1, 2)), MinkowskiSum())
    (-3, 3, -3, 3)
    """
    if not (is_bounded(a) and is_bounded(b)):
        raise WindowError(
            "the envelope of a curve on the whole line is unbounded: give a window "
            "(--window XMIN XMAX YMIN YMAX)"
        )
    xmin, xmax, ymin, ymax = image_box(a, b, convolution)
    return (fmpq(xmin.floor() - 1), fmpq(xmax.ceil() + 1),
            fmpq(ymin.floor() - 1), fmpq(ymax.ceil() + 1))
