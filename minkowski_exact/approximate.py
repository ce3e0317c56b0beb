"""Certified polylines of envelope arcs (paper §7 step 4).

An arc of the sweep is x- and y-monotone between its end vertices, so between two of its
points P and Q it stays in their axis-parallel bounding box; so does the segment PQ. Every
point of that box is within h = |Δx·Δy| / sqrt(Δx² + Δy²) of the diagonal PQ, and every
point of PQ is within h of the arc (the arc crosses each perpendicular to PQ inside the
box). So the Hausdorff distance between the sub-arc and PQ is at most h, plus the radii of
the enclosures of P and Q and the rounding of their midpoints to floats.

Points inside a strip are computed exactly where they belong: the k-th arc of a strip meets
the rational line x = c in the k-th point of Γ ∩ R on that line (bottom to top), a certified
solution of {x(u, v) = c, J(u, v) = 0}. Knots are added at rational midpoints until every
segment's bound is below the tolerance (adaptive: many where the arc bends or turns
vertical, few where it is flat).

>>> from minkowski_exact.analysis import minkowski_sum
>>> s = minkowski_sum("cos(t), sin(t)", "1/2*cos(t), 1/2*sin(t)")
>>> line = approximate_arc(s.sweep, s.edges()[0], 1e-3)
>>> line.bound <= 1e-3
True
"""

from __future__ import annotations

import functools
import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property
from typing import TypeVar

from flint import arb, fmpq

from .algebra.krawczyk import SquareSystem
from .algebra.polys import MpolyEvaluator, arb_prec, eval_poly_arb, mpoly_ring
from .algebra.real_algebraic import RealAlgebraic
from .beziers import ExplicitCurve, pen_ellipse
from .convolution import RING_NAMES, Chart
from .curves import Curve
from .envelope import Preimage
from .errors import InputError, InternalConsistencyError, PrecisionCapError
from .frame import IDENTITY, Rotation
from .sweep import Arc, Sweep

__all__ = ["Polyline", "PolylineCache", "approximate_arc", "exact_circle", "explicit_curve",
           "hausdorff_bound", "is_straight"]

# Relative size of float rounding of a knot's midpoint, added to every bound.
_FLOAT_ROUNDING = 4 * 2.0**-52
_MAX_KNOTS = 200_000
# Precision of the sign that tells a circle ⊕ circle arc's radius (|r ± s|).
_SIGN_BITS = 64
# Precision of the side of a pen's copy along a piece (explicit_curve).
_EXPLICIT_BITS = 128
_X = mpoly_ring(RING_NAMES).gens()[0]


@dataclass
class _Knot:
    """A point of the arc: its x (exact), enclosures, and the generating pair's balls in
    ``charts`` when it is an interior point (None at the end vertices)."""

    x_value: fmpq | RealAlgebraic
    x: arb
    y: arb
    charts: tuple[Chart, Chart] | None = None
    uv: dict[str, arb] | None = None


@dataclass
class Polyline:
    """A certified approximation of one arc, from its left vertex to its right vertex.

    ``points`` are float pairs; ``sample_index`` is where the arc's sample vertex sits (the
    graph splits each arc there); ``bound`` is a proven upper bound on the Hausdorff
    distance between the arc and the polyline.
    """

    arc: Arc
    points: list[tuple[float, float]]
    sample_index: int
    bound: float
    #: the exact points that ``points`` round, when known (a segment between exact
    #: vertices: then the polyline is the arc itself, but for that rounding)
    exact: list[tuple[fmpq, fmpq]] | None = None

    def __repr__(self) -> str:
        return f"Polyline(arc {self.arc.id}, {len(self.points)} points, bound {self.bound:.2g})"


def _rounded(arc: Arc, exact: list[tuple[fmpq, fmpq]], sample_index: int) -> Polyline:
    """The polyline of exact points on a straight arc: their floats, each within its
    rounding (4 ulps of the largest coordinate bound every point's move)."""
    points = [(float(x), float(y)) for x, y in exact]
    bound = max(abs(c) for p in points for c in p) * _FLOAT_ROUNDING * (1 + 1e-15)
    return Polyline(arc, points, sample_index, bound, exact)


def hausdorff_bound(p: tuple[arb, arb], q: tuple[arb, arb]) -> float:
    """Upper bound on the distance between a monotone arc from p to q and the segment pq,
    the enclosures' radii and float rounding included.

    >>> round(hausdorff_bound((arb(0), arb(0)), (arb(1), arb(1))), 12)
    0.707106781187
    """
    dx, dy = abs(q[0] - p[0]), abs(q[1] - p[1])
    h = min(dx.upper(), dy.upper())
    if dx > 0 and dy > 0:
        h = min(h, (dx * dy / (dx * dx + dy * dy).sqrt()).upper())
    slack = sum((c.rad() for c in (*p, *q)), arb(0)) * 2
    scale = max(abs(c).upper() for c in (*p, *q))
    return float((h + slack + scale * _FLOAT_ROUNDING).upper()) * (1 + 1e-15)


def is_straight(pair: Preimage, translates: bool = True) -> bool:
    """Whether the arc of Γ through a pair is a straight segment, exactly: on an end copy
    the moving curve is straight (the copy is a translate, or for products a similar copy);
    on a main piece of a sum (``translates``: the convolution translates copies) one curve
    is, so J(u, v) = 0 pins the other curve's parameter (J depends on it alone: the
    tangents must be parallel) and the arc is a translate of the straight piece. A product
    does not pin it (its J involves both parameters): no main piece of a product is
    called straight. A straight piece ⊕ a pen makes such arcs."""
    a, b = pair.chart_a, pair.chart_b
    if a.end or b.end:
        return (b if a.end else a).curve.has_linear_component()
    return translates and (a.curve.has_linear_component() or b.curve.has_linear_component())


@functools.lru_cache(maxsize=256)  # a pen's curve, asked again by every arc it copies
def _circle(curve: Curve) -> tuple[tuple[fmpq, fmpq], fmpq] | None:
    """The exact centre and squared radius of a curve of constant curvature (a circle),
    else None: κ² constant, the centre the circumcentre of three of its points."""
    num, den = curve.curvature_squared()
    if not (num.degree() <= 0 and den.degree() <= 0) or num.is_zero():
        return None
    assert curve.domain is not None  # set by Curve.__post_init__
    lo, hi = curve.domain.bounds or (fmpq(-1), fmpq(1))
    (x1, y1), (x2, y2), (x3, y3) = (curve.point(t) for t in (lo, (lo + hi) / 2, hi))
    d = 2 * (x1 * (y2 - y3) + x2 * (y3 - y1) + x3 * (y1 - y2))
    if d == 0:  # three equal points (a circle run twice over, e.g. cos(2t), sin(2t))
        return None
    s1, s2, s3 = x1 * x1 + y1 * y1, x2 * x2 + y2 * y2, x3 * x3 + y3 * y3
    cx = (s1 * (y2 - y3) + s2 * (y3 - y1) + s3 * (y1 - y2)) / d
    cy = (s1 * (x3 - x2) + s2 * (x1 - x3) + s3 * (x2 - x1)) / d
    return (cx, cy), (x1 - cx) ** 2 + (y1 - cy) ** 2


def exact_circle(pair: Preimage) -> tuple[tuple[fmpq, fmpq], fmpq] | None:
    """The exact centre and squared radius of the circle an arc of a sum lies on, else
    None. Two cases:

    * its pair is on an end copy of a circle (a corner's copy of a round pen, a
      translate: the corner plus the pen's centre);
    * both of its pieces are circle arcs, centres a and b, radii r and s (a fillet ⊕ a
      round tool): J = 0 makes their normals parallel, n_b = ±n_a, so the point is
      a + b + (r ± s)·n_a, on the circle about a + b of radius |r ± s|. The sign is that
      of (α − a)·(β − b) = ±r·s at the pair (a certified sign, constant along an arc); a
      radius whose square is irrational (r·s irrational) or zero gives None.

    >>> from minkowski_exact.analysis import minkowski_sum
    >>> s = minkowski_sum("polygon(0 0, 1 0, 1 1, 0 1)", "cos(t)/4, sin(t)/4", filled=True)
    >>> sorted({exact_circle(a.sample_pair)[1] for a in s.boundary()
    ...         if exact_circle(a.sample_pair)})
    [1/16]
    >>> s = minkowski_sum("cos(t), sin(t)", "cos(t)/2, sin(t)/2")
    >>> sorted({exact_circle(a.sample_pair)[1] for a in s.sweep.arcs})
    [1/4, 9/4]
    """
    a, b = pair.chart_a, pair.chart_b
    if not (a.end or b.end):
        return _circle_sum(pair)
    fixed, moving = (a, b) if a.end else (b, a)
    circle = _circle(moving.curve)
    if circle is None:
        return None
    (cx, cy), r2 = circle
    px, py = fixed.curve.point(fixed.rational_ends()[0])
    return (px + cx, py + cy), r2


def _circle_sum(pair: Preimage) -> tuple[tuple[fmpq, fmpq], fmpq] | None:
    """:func:`exact_circle` of a pair of two circle arcs (its second case)."""
    first, second = _circle(pair.chart_a.curve), _circle(pair.chart_b.curve)
    if first is None or second is None:
        return None
    ((ax, ay), r2), ((bx, by), s2) = first, second
    rs = _rational_sqrt(r2 * s2)
    if rs is None:
        return None
    balls = pair.balls(_SIGN_BITS)
    with arb_prec(_SIGN_BITS):
        px, py = pair.chart_a.curve.point_arb(balls["u"])
        qx, qy = pair.chart_b.curve.point_arb(balls["v"])
        dot = (px - arb(ax)) * (qx - arb(bx)) + (py - arb(ay)) * (qy - arb(by))
    if not (dot > 0 or dot < 0):  # ±r·s ≠ 0: only a huge ball leaves it open
        return None
    radius_squared = r2 + s2 + 2 * rs if dot > 0 else r2 + s2 - 2 * rs
    if radius_squared == 0:
        return None
    return (ax + bx, ay + by), radius_squared


def _rational_sqrt(q: fmpq) -> fmpq | None:
    """The exact square root of a non-negative rational, None when it is irrational."""
    p, n = q.p.sqrtrem(), q.q.sqrtrem()
    if p[1] != 0 or n[1] != 0:
        return None
    return fmpq(p[0], n[0])


def explicit_curve(pair: Preimage) -> tuple[ExplicitCurve, str] | None:
    """The arc of a sum through a pair as a curve of one piece's parameter ("u" or "v"),
    when it is one (module docstring of :mod:`~minkowski_exact.beziers`): an end copy is
    a translate of the moving piece; a pair with an ellipse (a circle, an elliptic nib) is
    that ellipse's copy along the other piece, on the side the sample pair's point of the
    ellipse is (the sign of (b − c)·N, ±sqrt(NᵀGN) exactly); else None. Sums only (a
    product's copies turn).

    >>> from minkowski_exact.analysis import minkowski_sum
    >>> s = minkowski_sum("polygon(0 0, 1 0, 1 1, 0 1)", "cos(t)/4, sin(t)/4", filled=True)
    >>> sorted({explicit_curve(a.sample_pair)[1] for a in s.boundary()})
    ['u', 'v']

    (the pen's copies along the edges, in the edges' parameter u; the corners' copies of
    the pen, in its v)
    """
    a, b = pair.chart_a, pair.chart_b
    if a.end or b.end:
        fixed, moving, name = (a, b, "v") if a.end else (b, a, "u")
        return ExplicitCurve(moving.curve, fixed.curve.point(fixed.rational_ends()[0])), name
    balls = pair.balls(_EXPLICIT_BITS)
    for pen, piece, name, other in ((b, a, "u", "v"), (a, b, "v", "u")):
        ellipse = pen_ellipse(pen.curve)
        if ellipse is None:
            continue
        (cx, cy), matrix = ellipse
        with arb_prec(_EXPLICIT_BITS):
            px, py = pen.curve.point_arb(balls[other])
            dx, dy = (eval_poly_arb(q, balls[name]) for q in piece.curve.tangent())
            side = (px - arb(cx)) * -dy + (py - arb(cy)) * dx
        if side > 0 or side < 0:
            return ExplicitCurve(piece.curve, (cx, cy), matrix, 1 if side > 0 else -1), name
    return None


def _chart_at_infinity(charts: list[Chart], main: Chart) -> Chart | None:
    """The chart at s = ∞ of a closed piece whose main chart is ``main``, among a curve's
    ``charts`` (:func:`~minkowski_exact.convolution.charts` puts it right after the main
    one); None for a piece without one. (Not "the second of two charts": a shape of two
    pieces has two main charts, and a knot moved to the other piece's is another point.)"""
    k = next((k for k, chart in enumerate(charts) if chart is main), None)
    if k is None or main.at_infinity or k + 1 == len(charts) or not charts[k + 1].at_infinity:
        return None
    return charts[k + 1]


def _vertex_bound(knots: list[_Knot]) -> float:
    """Hausdorff bound between a straight arc through exact points P_k (in that order) and
    the polyline of their float midpoints: each vertex moves by at most its enclosure's
    radii and its rounding, and so does every point of the piecewise-linear path."""
    slack = max(((kn.x.rad() + kn.y.rad()) * 2 for kn in knots), key=float)
    scale = max(abs(c).upper() for kn in knots for c in (kn.x, kn.y))
    return float((slack + scale * _FLOAT_ROUNDING).upper()) * (1 + 1e-15)


class _ArcApproximator:
    def __init__(self, sweep: Sweep, arc: Arc, tol: float):
        self.sweep, self.arc, self.tol = sweep, arc, tol
        self.env = sweep.envelope
        # Enclosures a hundred times tighter than the tolerance keep the slack small.
        self.bits = max(64, math.ceil(math.log2(100.0 / tol)) + 8)
        self._systems: dict[tuple[Chart, Chart], SquareSystem] = {}
        self._curvature: dict[tuple[Chart, Chart], tuple] = {}
        self._denominators: dict[tuple[Chart, Chart], MpolyEvaluator] = {}
        self._maps: dict[tuple[Chart, Chart], tuple] = {}

    @cached_property
    def arcs_in_strip(self) -> int:
        return sum(1 for a in self.sweep.arcs if a.strip == self.arc.strip)

    @cached_property
    def index_in_strip(self) -> int:
        return [a.id for a in self.sweep.arcs if a.strip == self.arc.strip].index(self.arc.id)

    def _exact_segment(self) -> Polyline | None:
        """A straight arc whose end vertices and sample point are exact rational points (a
        polygon sum's): its polyline is their floats, each within its rounding (4 ulps of
        the largest coordinate: no enclosures to add). None for other arcs, and where that
        rounding reaches the tolerance (the general path then refuses it)."""
        if not is_straight(self.arc.sample_pair, self.env.convolution.translates_copies):
            return None
        vertices = self.sweep.vertices
        left, right = (self.env.exact_point_of(vertices[v].preimages)
                       for v in (self.arc.left, self.arc.right))
        sample = self.env.exact_point(self.arc.sample_pair)
        if left is None or right is None or sample is None:
            return None
        line = _rounded(self.arc, [left, sample, right], 1)
        return line if line.bound < self.tol else None

    def knot_at_vertex(self, vid: tuple, line: RealAlgebraic) -> _Knot:
        vertex = self.sweep.vertices[vid]
        x, y = self.env.point_ball(vertex.preimages[0], self.bits)
        return _Knot(line, x, y)

    def knot_at(self, c: fmpq, pair: Preimage | None = None) -> _Knot:
        """The arc's point on x = c from a certified solve of the whole line (slow path)."""
        if pair is None:
            pairs = self.sweep.points_across(c)
            if len(pairs) != self.arcs_in_strip:
                raise InternalConsistencyError(
                    f"{len(pairs)} points of Γ on x = {c}, but {self.arcs_in_strip} arcs in its "
                    "strip"
                )
            pair = pairs[self.index_in_strip]
        x, y = self.env.point_ball(pair, self.bits)
        uv = {"u": pair.u.to_arb(self.bits + 64), "v": pair.v.to_arb(self.bits + 64)}
        return _Knot(c, x, y, (pair.chart_a, pair.chart_b), uv)

    def _denominator(self, charts: tuple[Chart, Chart]) -> MpolyEvaluator:
        if charts not in self._denominators:
            self._denominators[charts] = MpolyEvaluator(self.env.map(*charts)[2])
        return self._denominators[charts]

    def _normalized(self, knot: _Knot) -> _Knot:
        """Move a knot whose parameter of a closed curve has |t| > 2 to that curve's chart at
        infinity s = -1/t (|s| < 1/2), where the branch stays bounded and smooth."""
        assert knot.charts is not None and knot.uv is not None, "an interior knot"
        charts = list(knot.charts)
        uv = dict(knot.uv)
        for i, (var, own) in enumerate((("u", self.env.charts_a), ("v", self.env.charts_b))):
            at_infinity = _chart_at_infinity(own, charts[i])
            if at_infinity is not None and abs(uv[var]) > 2:
                charts[i], uv[var] = at_infinity, -1 / uv[var]
        return _Knot(knot.x_value, knot.x, knot.y, (charts[0], charts[1]), uv)

    def _system(self, charts: tuple[Chart, Chart]) -> SquareSystem:
        if charts not in self._systems:
            nx, _, den = self.env.map(*charts)
            jac = self.env.jacobian(*charts)
            self._systems[charts] = SquareSystem([nx - _X * den, jac], ("u", "v"))
        return self._systems[charts]

    def continued(self, start: _Knot, c: fmpq) -> _Knot | None:
        """The arc's point on x = c by certified continuation from ``start``: a Krawczyk
        test with x ranging over the whole interval between them proves one solution per
        x in a box holding start's pair, so the branch through start reaches c inside it.
        None when the test fails (the caller then solves the line)."""
        if start.uv is None or start.charts is None:  # an end vertex
            return None
        system = self._system(start.charts)
        x_range = start.x.union(arb(c))
        # Predictor (heuristic only: the proof below does not depend on it): the tangent
        # step of the branch, from G_u du + G_v dv = D dx and J_u du + J_v dv = 0.
        mid = {k: b.mid() for k, b in start.uv.items()}
        at = {**mid, "x": start.x.mid()}
        a = [[float(e.mid()) for e in row] for row in system.jacobian_at(at)]
        rhs = float(self._denominator(start.charts)(at).mid()) * float(arb(c) - start.x.mid())
        det = a[0][0] * a[1][1] - a[0][1] * a[1][0]
        step = (a[1][1] * rhs / det, -a[1][0] * rhs / det) if det != 0 else (0.0, 0.0)
        for widen in (0.5, 2.0, 8.0):
            box = {}
            for k, d in zip(("u", "v"), step, strict=True):
                lo = min(float(mid[k]), float(mid[k]) + d)
                hi = max(float(mid[k]), float(mid[k]) + d)
                pad = widen * (hi - lo) + 1e-3 * abs(d) + 4 * float(start.uv[k].rad()) + 1e-30
                box[k] = arb(lo).union(arb(hi)).union(start.uv[k]) + arb(0, pad)
            image = system.krawczyk_image(box, {"x": x_range})
            if image is None or not all(box[k].contains_interior(image[k]) for k in box):
                continue
            return self._polish(system, start.charts, c, image)
        return None

    def _polish(self, system: SquareSystem, charts: tuple[Chart, Chart], c: fmpq,
                box: dict[str, arb]) -> _Knot | None:
        """Contract the box at x = c by Krawczyk iterations until the point is tight."""
        target = arb(self.tol) / 1000
        for _ in range(60):
            image = system.krawczyk_image(box, {"x": arb(c)})
            if image is None:
                return None
            box = {k: image[k].intersection(box[k]) for k in box}
            x, y = self._point(charts, box)
            if x.rad() < target and y.rad() < target:
                return _Knot(c, x, y, charts, box)
        return None

    def _second_derivative(self, charts: tuple[Chart, Chart]):
        """Evaluators of (num, P1, D) with y''(x) = num·D² / P1³ along J = 0, where
        P1 = D·V·∇Nx − Nx·V·∇D, Q1 likewise for y, V = (J_v, −J_u) and
        num = P1·V·∇Q1 − Q1·V·∇P1 (implicit differentiation of y as a function of x)."""
        if charts not in self._curvature:
            nx, ny, den = self.env.map(*charts)
            jac = self.env.jacobian(*charts)
            ju, jv = jac.derivative("u"), jac.derivative("v")

            def flow(p):
                return jv * p.derivative("u") - ju * p.derivative("v")

            p1 = den * flow(nx) - nx * flow(den)
            q1 = den * flow(ny) - ny * flow(den)
            num = p1 * flow(q1) - q1 * flow(p1)
            self._curvature[charts] = tuple(MpolyEvaluator(e) for e in (num, p1, den))
        return self._curvature[charts]

    def curvature_bound(self, p: _Knot, q: _Knot) -> float | None:
        """Δx²/8 · max |y''| over the sub-arc from p to q (plus enclosure slack), with the
        branch enclosed by a Krawczyk box valid for every x between them; None if that
        box cannot be proven or y'' is unbounded there (near a vertical tangent)."""
        if p.uv is None or q.uv is None or p.charts is None or p.charts != q.charts:
            return None
        system = self._system(p.charts)
        x_range = p.x.union(q.x)
        hull = {k: p.uv[k].union(q.uv[k]) for k in ("u", "v")}
        box = {k: b + arb(0, float(b.rad()) + 1e-30) for k, b in hull.items()}
        image = system.krawczyk_image(box, {"x": x_range})
        if image is None or not all(box[k].contains_interior(image[k]) for k in box):
            return None
        num, p1, den = (e(box) for e in self._second_derivative(p.charts))
        if p1.contains(0):
            return None
        y2 = abs(num * den * den / (p1 * p1 * p1))
        dx = abs(q.x - p.x)
        slack = sum((c.rad() for c in (p.x, p.y, q.x, q.y)), arb(0)) * 2
        scale = max(abs(c).upper() for c in (p.x, p.y, q.x, q.y))
        value = dx * dx / 8 * y2 + slack + scale * _FLOAT_ROUNDING
        return float(value.upper()) * (1 + 1e-15) if value.is_finite() else None

    def _point(self, charts: tuple[Chart, Chart], uv: dict[str, arb]) -> tuple[arb, arb]:
        if charts not in self._maps:
            self._maps[charts] = tuple(MpolyEvaluator(e) for e in self.env.map(*charts))
        nx, ny, den = self._maps[charts]
        d = den(uv)
        return nx(uv) / d, ny(uv) / d

    def run(self) -> Polyline:
        exact = self._exact_segment()
        if exact is not None:
            return exact
        lines = self.sweep.lines
        left = self.knot_at_vertex(self.arc.left, lines[self.arc.strip])
        right = self.knot_at_vertex(self.arc.right, lines[self.arc.strip + 1])
        # A monotone arc stays in its ends' box: a segment at its larger end carries that
        # end's float rounding, which no subdivision makes smaller.
        scale = max(float(abs(c).upper()) for knot in (left, right) for c in (knot.x, knot.y))
        if scale * _FLOAT_ROUNDING >= self.tol:
            raise InputError(
                f"a tolerance of {self.tol:g} is below the float rounding of coordinates of "
                f"size {scale:.3g} ({scale * _FLOAT_ROUNDING:.2g}): a polyline of floats "
                "cannot be certified closer; ask for more, or move the shapes nearer the "
                "origin", hint="")
        sample = self._normalized(self.knot_at(self.arc.sample_x, self.arc.sample_pair))
        knots = [left, sample, right]
        if is_straight(self.arc.sample_pair, self.env.convolution.translates_copies):
            bound = _vertex_bound(knots)
            if bound <= self.tol:
                points = [(float(kn.x.mid()), float(kn.y.mid())) for kn in knots]
                return Polyline(self.arc, points, 1, bound)
        if self.env.convolution.translates_copies:
            circle = exact_circle(self.arc.sample_pair)
            line = None if circle is None else self._on_circle(left, sample, right, *circle)
            explicit = explicit_curve(self.arc.sample_pair) if line is None else None
            if explicit is not None:
                line = self._along(left, sample, right, *explicit)
            if line is not None:
                return line

        def segment_bound(p: _Knot, q: _Knot) -> float:
            b = hausdorff_bound((p.x, p.y), (q.x, q.y))
            return min(b, self.curvature_bound(p, q) or b) if b > self.tol else b

        def split(p: _Knot, q: _Knot) -> _Knot:
            c = _rational_midpoint(p.x_value, q.x_value)
            return self._normalized(self.continued(p, c) or self.continued(q, c)
                                    or self.knot_at(c))

        largest = _subdivided(knots, self.tol, segment_bound, split)
        assert largest is not None  # this split never gives up
        index = next(i for i, kn in enumerate(knots) if kn is sample)
        points = [(float(kn.x.mid()), float(kn.y.mid())) for kn in knots]
        return Polyline(self.arc, points, index, largest)


    def _on_circle(self, left: _Knot, sample: _Knot, right: _Knot,
                   center: tuple[fmpq, fmpq], r2: fmpq) -> Polyline | None:
        """An arc on a known circle (a corner's copy of a round pen, exactly): knots at
        equal angles between its end vertices and its sample point, computed on the
        circle in arb, no fiber solved. Two points within ε of the circle, closer than its
        diameter, are within sagitta(d) = r − sqrt(r² − d²/4) + ε of the minor arc
        between them (d their distance): the bound of each chord with an end vertex or
        the sample, its enclosures' radii and float rounding included. Between two knots
        of the circle the chord's sagitta is r·(1 − cos(θ/2)) for their angle θ: one
        bound for all of them, at the widest θ and the largest radius and coordinate
        (computed once: a chord at a time was most of a region of offsets). None when the
        angles do not run one way (the general method then decides)."""
        with arb_prec(self.bits + 64):
            cx, cy, r = arb(center[0]), arb(center[1]), arb(r2).sqrt()
            angles = [math.atan2(float((kn.y - cy).mid()), float((kn.x - cx).mid()))
                      for kn in (left, sample, right)]
            turns = [math.remainder(b - a, 2 * math.pi) for a, b in itertools.pairwise(angles)]
            if turns[0] * turns[1] <= 0 or abs(turns[0]) + abs(turns[1]) > math.pi:
                return None
            r_float = float(r.mid())
            step = 2 * math.acos(max(0.0, 1 - self.tol / (2 * r_float)))  # sagitta tol/2
            balls = [(left.x, left.y)]
            chords = []  # the chords from or to a vertex or the sample: bounded one by one
            widest, radius, scale = arb(0), arb(0), arb(0)  # of the knots on the circle
            for start, turn, end in ((angles[0], turns[0], sample), (angles[1], turns[1], right)):
                count = max(1, math.ceil(abs(turn) / step))
                chords.append(len(balls) - 1)
                before = None
                for j in range(1, count):
                    phi = arb(start + turn * j / count)
                    if before is not None:  # the widest angle as a point (a ball
                        gap = abs(phi - before).upper()  # [0, widest] is first order)
                        widest = gap if gap > widest else widest
                    before = phi
                    x, y = cx + r * phi.cos(), cy + r * phi.sin()
                    # (radii and upper ends are exact points: ">" decides, but for ties)
                    for rad, top in ((x.rad(), abs(x).upper()), (y.rad(), abs(y).upper())):
                        radius = rad if rad > radius else radius
                        scale = top if top > scale else scale
                    balls.append((x, y))
                if count > 1:
                    chords.append(len(balls) - 1)
                balls.append((end.x, end.y))
                if end is sample:
                    index = len(balls) - 1
            bound = 0.0
            for k in chords:
                (px, py), (qx, qy) = balls[k], balls[k + 1]
                half = ((qx - px) ** 2 + (qy - py) ** 2).sqrt() / 2
                if not half < r:
                    return None
                sagitta = r - (r * r - half * half).sqrt()
                slack = sum((c.rad() for c in (px, py, qx, qy)), arb(0)) * 2
                top = max(abs(c).upper() for c in (px, py, qx, qy))
                value = sagitta + slack + top * _FLOAT_ROUNDING
                if not value.is_finite():
                    return None
                bound = max(bound, float(value.upper()) * (1 + 1e-15))
            if len(balls) > len(chords) + 1:  # chords between two knots of the circle
                # (sagitta grows with the angle below π: the widest's bounds them all)
                if not widest < arb.pi():
                    return None
                value = r * (1 - (widest / 2).cos()) + 8 * radius + scale * _FLOAT_ROUNDING
                if not value.is_finite():
                    return None
                bound = max(bound, float(value.upper()) * (1 + 1e-15))
        if bound > self.tol:
            return None
        points = [(float(x.mid()), float(y.mid())) for x, y in balls]
        return Polyline(self.arc, points, index, bound)


    def _along(self, left: _Knot, sample: _Knot, right: _Knot, curve: ExplicitCurve,
               name: str) -> Polyline | None:
        """An arc that is an explicit curve P(w) of one piece's parameter ``name``
        (:func:`explicit_curve`): knots at rational w between its pairs' parameters, each
        a ball of P(w), no fiber solved. The chord of P over [a, b] is within
        (b − a)²/8 · sup|P″| of it (|P(w) − L(w)| ≤ (w − a)(b − w)/2 · sup|P″| for the
        interpolation L(w) on the chord, and the other way round), sup|P″| = 2|c₂| from
        P's Taylor series on the ball [a, b], plus its knots' radii and rounding; or the
        bounding box's bound (:func:`hausdorff_bound`), the smaller. The arc is the image
        of the w between its ends (no cusp inside a strip: P′ ≠ 0). None when its end
        pairs are not on the same curve (in the same chart of the piece) or the sample's w
        is not certified between the ends' (the general method then decides)."""
        arc = self.arc
        pairs = (arc.left_pair, arc.sample_pair, arc.right_pair)
        if any(explicit_curve(p) != (curve, name) for p in (pairs[0], pairs[2])):
            return None  # another piece's, another side's, or the piece's other chart
        with arb_prec(self.bits + 64):
            ws = [p.balls(self.bits)[name] for p in pairs]
            way = 1 if ws[0] < ws[1] else -1
            if not (way * ws[0] < way * ws[1] and way * ws[1] < way * ws[2]):
                return None
            knots = [(w, (kn.x, kn.y)) for w, kn in zip(ws, (left, sample, right), strict=True)]

            def segment_bound(a: _Sample, b: _Sample) -> float:
                bound = hausdorff_bound(a[1], b[1])
                return (min(bound, _chord_bound(curve, a[0], b[0], a[1], b[1]))
                        if bound > self.tol else bound)

            def split(a: _Sample, b: _Sample) -> _Sample | None:
                middle = (float(a[0].mid()) + float(b[0].mid())) / 2
                if not math.isfinite(middle):
                    return None
                m = arb(fmpq(*middle.as_integer_ratio()))
                series = curve.series(m, arb(0), 1)
                if not (way * a[0] < way * m and way * m < way * b[0]) or series is None:
                    return None  # the balls are too close for floats to split them
                return m, (series[0].coeffs()[0], series[1].coeffs()[0])

            bound = _subdivided(knots, self.tol, segment_bound, split)
        if bound is None:
            return None
        index = next(i for i, (_, p) in enumerate(knots) if p[0] is sample.x)
        points = [(float(x.mid()), float(y.mid())) for _, (x, y) in knots]
        return Polyline(self.arc, points, index, bound)


#: A knot of an explicit arc: its parameter w and the ball of P(w).
_Sample = tuple[arb, tuple[arb, arb]]
_K = TypeVar("_K")


def _subdivided(knots: list[_K], tol: float, bound: Callable[[_K, _K], float],
                split: Callable[[_K, _K], _K | None]) -> float | None:
    """Put knots between consecutive ``knots`` (in place, by ``split``) until every
    segment's ``bound`` is at most ``tol``; the largest bound, or None when ``split``
    gives up."""
    largest, k = 0.0, 0
    while k < len(knots) - 1:
        b = bound(knots[k], knots[k + 1])
        if b <= tol:
            largest, k = max(largest, b), k + 1
            continue
        if len(knots) > _MAX_KNOTS:
            raise PrecisionCapError(f"more than {_MAX_KNOTS} knots on one arc")
        knot = split(knots[k], knots[k + 1])
        if knot is None:
            return None
        knots.insert(k + 1, knot)
    return largest


def _chord_bound(curve: ExplicitCurve, a: arb, b: arb, p: tuple[arb, arb],
                 q: tuple[arb, arb]) -> float:
    """The bound of :meth:`_ArcApproximator._along` for the chord between the float
    midpoints of the balls p = P(a) and q = P(b); infinity when the series on [a, b]
    cannot be made."""
    series = curve.series(a.union(b), arb(1), 3)
    if series is None:
        return math.inf
    c2x, c2y = (c.coeffs()[2] if len(c.coeffs()) > 2 else arb(0) for c in series)
    span = abs(b - a)  # the balls' radii included
    slack = sum((c.rad() for c in (*p, *q)), arb(0)) * 2
    scale = max(abs(c).upper() for c in (*p, *q))
    value = span * span / 4 * (c2x * c2x + c2y * c2y).sqrt() + slack + scale * _FLOAT_ROUNDING
    return float(value.upper()) * (1 + 1e-15) if value.is_finite() else math.inf


def approximate_arc(sweep: Sweep, arc: Arc, tol: float = 1e-6) -> Polyline:
    """A polyline within Hausdorff distance ``tol`` of ``arc`` (certified; see module doc).

    The reported ``bound`` (≤ tol) is the one actually achieved.
    """
    if not tol > 0:
        raise ValueError("the tolerance must be positive")
    with arb_prec(max(64, math.ceil(math.log2(100.0 / tol)) + 72)):
        return _ArcApproximator(sweep, arc, tol).run()


def _rational_midpoint(a: fmpq | RealAlgebraic, b: fmpq | RealAlgebraic) -> fmpq:
    """A rational strictly between a < b, near their middle."""
    bits = 8
    while True:
        if isinstance(a, RealAlgebraic):
            a.refine_bits(bits)
        if isinstance(b, RealAlgebraic):
            b.refine_bits(bits)
        upper_a = a if isinstance(a, fmpq) else a.hi
        lower_b = b if isinstance(b, fmpq) else b.lo
        if upper_a < lower_b:
            return (upper_a + lower_b) / 2
        bits *= 2


class PolylineCache:
    """Certified polylines of a sweep's arcs, each computed once per tolerance.

    >>> from minkowski_exact.analysis import minkowski_sum
    >>> s = minkowski_sum("cos(t), sin(t)", "1/2*cos(t), 1/2*sin(t)")
    >>> cache = PolylineCache(s.sweep)
    >>> cache.get(s.edges()[0], 1e-3) is cache.get(s.edges()[0], 1e-3)
    True
    """

    def __init__(self, sweep: Sweep, frame: Rotation = IDENTITY) -> None:
        self.sweep = sweep
        #: the user's frame: the polylines are mapped back from the sweep's
        self.frame = frame
        self._lines: dict[tuple[int, float], Polyline] = {}

    def get(self, arc: Arc, tol: float) -> Polyline:
        """:func:`~minkowski_exact.approximate.approximate_arc` of ``arc`` at ``tol``, in
        the user's frame (the rounding of the map back added to the bound; a polyline of
        exact points is mapped back exactly, then rounded once: a user's integer corner
        stays an integer)."""
        key = (arc.id, tol)
        if key not in self._lines:
            line = approximate_arc(self.sweep, arc, tol)
            if line.exact is not None and not self.frame.is_identity:
                line = _rounded(arc, [self.frame.back_point(p) for p in line.exact],
                                line.sample_index)
            elif not self.frame.is_identity:
                points, moved = self.frame.back_floats(line.points)
                line = Polyline(arc, points, line.sample_index, line.bound + moved)
            self._lines[key] = line
        return self._lines[key]
