"""The sweep's frame: an exact rational rotation between the user's axes and the axes the
vertical sweep runs in.

Real outlines are drawn on the axes: fonts put on-curve points at horizontal and vertical
extrema, stems and rectangles have axis-parallel straight sides. Such a configuration is
special only for the choice of axes: the vertical sweep (paper §6) needs no vertical line in
Γ and no two branches at one vertical tangent. As CGAL's curve analysis shears a curve into
generic position, the analysis then runs on the curves turned by a rotation

    R(x, y) = (c·x − s·y, s·x + c·y),   c, s rational, c² + s² = 1

(a Pythagorean triple, so that every exact rational stays an exact rational) and maps the
results back with Rᵀ: rational points exactly, balls as balls, float polylines with their
rounding added to the certified bound. The curves' parameters do not change under R, so the
generating pairs (u, v) of every point are the same exact algebraic numbers in both frames.

>>> r = ROTATIONS[1]
>>> r.turn_point((fmpq(1), fmpq(0))), r.back_point(r.turn_point((fmpq(1, 3), fmpq(2))))
((3/5, 4/5), (1/3, 2))
>>> r.turn_curve(Curve.parse("t, 0; t in [0, 1]")).as_sympy()
(3*t/5, 4*t/5)
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from flint import arb, fmpq, fmpz_mpoly

from .algebra.polys import primitive_part
from .curves import Curve, Operand, PiecewiseCurve, Shape

__all__ = ["FRAMES", "IDENTITY", "ROTATIONS", "Rotation"]


@dataclass(frozen=True)
class Rotation:
    """The exact rotation (x, y) -> (c·x − s·y, s·x + c·y) with c² + s² = 1.

    >>> Rotation(fmpq(5, 13), fmpq(12, 13)).is_identity
    False
    """

    c: fmpq
    s: fmpq

    def __post_init__(self) -> None:
        if self.c * self.c + self.s * self.s != 1:
            raise ValueError(f"not a rotation: {self.c}² + {self.s}² != 1")

    @property
    def is_identity(self) -> bool:
        """Whether the sweep runs in the user's own axes."""
        return self.s == 0 and self.c == 1

    def turn_point(self, point: Sequence[fmpq]) -> tuple[fmpq, fmpq]:
        """R of a rational point (user frame -> sweep frame), exactly."""
        x, y = point
        return self.c * x - self.s * y, self.s * x + self.c * y

    def back_point(self, point: Sequence[fmpq]) -> tuple[fmpq, fmpq]:
        """Rᵀ of a rational point (sweep frame -> user frame), exactly."""
        x, y = point
        return self.c * x + self.s * y, self.c * y - self.s * x

    def back_ball(self, x: arb, y: arb) -> tuple[arb, arb]:
        """Rᵀ of a point given by balls: balls that contain the exact user coordinates."""
        c, s = arb(self.c), arb(self.s)
        return c * x + s * y, c * y - s * x

    def back_floats(self, points: Sequence[tuple[float, float]]
                    ) -> tuple[list[tuple[float, float]], float]:
        """Rᵀ of float points, each coordinate rounded once from its exact value (floats
        are exact rationals), and the most any point moved by that rounding."""
        # In integers: c = cp/cq, s = sp/sq, a float is n/d (d a power of two), and Python's
        # int / int is correctly rounded (10 times faster than Fractions).
        cp, cq, sp, sq = int(self.c.p), int(self.c.q), int(self.s.p), int(self.s.q)
        out = []
        moved = 0.0
        identity = self.is_identity
        for px, py in points:
            if identity:  # the points as they are
                rx, ry = px, py
            else:
                (nx, dx), (ny, dy) = px.as_integer_ratio(), py.as_integer_ratio()
                cx, sx, cy, sy = cp * sq * nx * dy, sp * cq * nx * dy, cp * sq * ny * dx, \
                    sp * cq * ny * dx
                common = cq * sq * dx * dy
                rx, ry = (cx + sy) / common, (cy - sx) / common
            out.append((rx, ry))
            # each rounding is within half an ulp; the hypot of two ulps bounds the move
            moved = max(moved, math.hypot(math.ulp(rx), math.ulp(ry)))
        return out, moved

    def back_box(self, box: Sequence[fmpq]) -> tuple[fmpq, fmpq, fmpq, fmpq]:
        """The user-frame bounding box (xmin, xmax, ymin, ymax) of a sweep-frame box.

        >>> ROTATIONS[1].back_box((fmpq(0), fmpq(5), fmpq(0), fmpq(5)))
        (0, 7, -4, 3)
        """
        corners = [self.back_point((x, y)) for x in box[:2] for y in box[2:]]
        xs, ys = [c[0] for c in corners], [c[1] for c in corners]
        return min(xs), max(xs), min(ys), max(ys)

    def back_polynomial(self, f: fmpz_mpoly) -> fmpz_mpoly:
        """F(R(x, y)) as a primitive integer polynomial: the zero set of a sweep-frame F
        in the user's frame (the other variables of F's ring are left alone).

        >>> from flint import fmpz_mpoly_ctx
        >>> x, y = fmpz_mpoly_ctx.get(("x", "y"), "lex").gens()
        >>> ROTATIONS[1].back_polynomial(5 * x - 3)  # x' = (3x - 4y)/5
        3*x - 4*y - 3
        """
        if self.is_identity or f.is_zero():
            return f
        ctx = f.context()
        x, y = ctx.gens()[:2]
        r = self.c.q
        assert self.s.q == r, "c and s over one denominator (a Pythagorean triple)"
        turned_x = x * int(self.c.p) - y * int(self.s.p)  # r·(c·x − s·y)
        turned_y = x * int(self.s.p) + y * int(self.c.p)
        # F(R(x, y)) · r^deg F, term by term: F has rational coordinates substituted.
        top = max(sum(e[:2]) for e in f.monoms())
        out = ctx.from_dict({})
        for exps, coeff in zip(f.monoms(), f.coeffs(), strict=True):
            i, j = exps[:2]
            rest = ctx.from_dict({(0, 0, *exps[2:]): coeff})
            out += rest * turned_x**i * turned_y**j * int(r) ** (top - i - j)
        return primitive_part(out)

    def normal(self, axis: str) -> tuple[fmpq, fmpq]:
        """The user's axis direction ``"x"`` = (1, 0) or ``"y"`` = (0, 1) in the sweep frame:
        a tangent is normal to it in one frame iff it is in the other."""
        return self.turn_point((fmpq(1), fmpq(0)) if axis == "x" else (fmpq(0), fmpq(1)))

    def turn_curve(self, curve: Operand) -> Operand:
        """The curve t -> R(α(t)): the same parameter, domain and angle origin (of every
        contour of a shape)."""
        if isinstance(curve, Shape):
            return Shape(tuple(self._turn_contour(c) for c in curve.contours))
        return self._turn_contour(curve)

    def _turn_contour(self, curve: Curve | PiecewiseCurve) -> Curve | PiecewiseCurve:
        if isinstance(curve, PiecewiseCurve):
            return PiecewiseCurve(tuple(self._turn_piece(p) for p in curve.pieces))
        return self._turn_piece(curve)

    def _turn_piece(self, curve: Curve) -> Curve:
        x, y = curve.X, curve.Y
        return Curve(x * self.c - y * self.s, x * self.s + y * self.c, curve.W, curve.param,
                     curve.domain, curve.trig, curve.theta_offset)


#: The sweep in the user's axes.
IDENTITY = Rotation(fmpq(1), fmpq(0))

#: The frames tried in order: the user's axes, then rotations from Pythagorean triples with
#: small denominators and angles far from each other and from multiples of 45°.
ROTATIONS = (
    IDENTITY,
    Rotation(fmpq(3, 5), fmpq(4, 5)),
    Rotation(fmpq(12, 13), fmpq(5, 13)),
    Rotation(fmpq(15, 17), fmpq(-8, 17)),
)


def _axes(rotation: Rotation) -> tuple[fmpq, fmpq]:
    """The pair of axes a rotation sweeps along, as one of the four rotations that differ
    from it by quarter turns (they have the same axes): the one with c > 0, s ≥ 0."""
    c, s = rotation.c, rotation.s
    while not (c > 0 and s >= 0):
        c, s = -s, c
    return c, s


def _pythagorean(count: int) -> list[Rotation]:
    """``count`` rotations ((m² − n²) + 2mn·i)/(m² + n²) and (2mn + (m² − n²)·i)/(m² + n²)
    (m > n ≥ 1 coprime, of opposite parity: every primitive Pythagorean triple) by
    increasing denominator, each with axes of its own and not those of
    :data:`ROTATIONS`.

    >>> [(r.c, r.s) for r in _pythagorean(3)]
    [(4/5, 3/5), (5/13, 12/13), (15/17, 8/17)]
    """
    seen = {_axes(r) for r in ROTATIONS}
    triples = sorted((m * m + n * n, m, n) for m in range(2, 4 * count + 4)
                     for n in range(1, m) if (m - n) % 2 and math.gcd(m, n) == 1)
    out: list[Rotation] = []
    for r, m, n in triples:
        for c, s in ((m * m - n * n, 2 * m * n), (2 * m * n, m * m - n * n)):
            rotation = Rotation(fmpq(c, r), fmpq(s, r))
            if _axes(rotation) not in seen and len(out) < count:
                seen.add(_axes(rotation))
                out.append(rotation)
    return out


#: The frames a configuration special for the axes may be tried in: :data:`ROTATIONS`,
#: then more of them. Only frames that put no straight piece on an axis are tried (an
#: input's straight pieces rule out one frame each per direction), at most
#: ``len(ROTATIONS)`` of them in all (a degenerate input is refused after as many).
FRAMES = ROTATIONS + tuple(_pythagorean(28))
