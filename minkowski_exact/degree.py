"""Covering degree of every face and the Minkowski sum boundary (paper §4, §7 steps 2-3).

Two independent routes, which must agree on every face (docs/design.md, rule 6):

* the crossing rule, Lemma 5 / eq. (14): crossing an arc of Γ upwards (n = (0, 1)) changes
  the degree by 2·sign[(k(u0) + k(v0))·n] at the arc's sample pair (u0, v0);
* a direct exact count, :func:`degree_at`: the number of pairs (u, v) in the domains with
  alpha(u) + beta(v) = z, for a rational z, by certified solving of a 2x2 system.

Cells (strip × interval between two arcs) are merged into the faces of the arrangement
G ∪ ∂R. The crossing rule gives each cell's degree relative to the lowest cell of its
strip; the degree is constant on a face, so the faces shared by neighbouring strips tie
the strips' levels together, and two cells of one face with different degrees raise. The
crossing rule only gives differences and the window cuts the plane (the face at the
bottom need not have degree 0), so one exact count anchors it: the count at the sample of
the first face. Every face's degree from the crossing rule is then compared with the exact
count at its own sample (one count per face; for the anchoring face the two coincide by
construction, and its other cells are checked through the strips).

>>> from flint import fmpq
>>> from minkowski_exact.curves import Curve
>>> from minkowski_exact.envelope import Envelope
>>> env = Envelope(Curve.circle(1), Curve.circle(fmpq(1, 2)))
>>> degree_at(env, (0, 0)), degree_at(env, (fmpq(3, 4), 0)), degree_at(env, (2, 0))
(0, 2, 0)
"""

from __future__ import annotations

import bisect
import itertools
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from functools import cached_property

from flint import arb, fmpq

from .algebra.polys import (
    arb_prec,
    arb_to_fmpq_interval,
    certified_sign,
    substitute,
)
from .algebra.precision import precision_ladder
from .algebra.real_algebraic import RealAlgebraic, rational_between, real_roots
from .convolution import Chart
from .curves import to_fmpq
from .envelope import Envelope, Preimage, distinct_pairs, is_bounded, is_end_copy
from .errors import (
    InternalConsistencyError,
    NonGenericError,
    OnEnvelopeError,
    PrecisionCapError,
)
from .frame import Rotation
from .sweep import Arc, Sweep, UnionFind

__all__ = ["Cell", "Degrees", "Face", "Membership", "VerticalLine", "degree_at",
           "is_covered"]



def degree_at(envelope: Envelope, point: Sequence[object]) -> int:
    """The covering degree at a rational point z: how many pairs (u, v) in the domains have
    f(u, v) = z, e.g. alpha(u) + beta(v) = z (parameters at infinity of closed curves
    included).

    Raises :class:`OnEnvelopeError` when z lies on Γ (where the degree is undefined).

    >>> from minkowski_exact.curves import Curve
    >>> env = Envelope(Curve.parse("cos(t), sin(t)"), Curve.parse("t, t**4"),
    ...                window=(fmpq(-1, 4), fmpq(1, 4), fmpq(3, 4), fmpq(5, 4)))
    >>> [degree_at(env, (0, y)) for y in ("-2", "-1/2", "1/2", "0.95", "1.05", "1.2")]
    [0, 2, 2, 6, 4, 0]
    """
    x0, y0 = (to_fmpq(c) for c in point)
    if envelope.on_parallel_sum((x0, y0)):
        raise OnEnvelopeError(f"the point ({x0}, {y0}) lies on the sum of two parallel "
                              "straight pieces (a segment of pairs: no finite degree)")
    on_implicit = _on_implicit(envelope, x0, y0)
    found: list[Preimage] = []
    near = list(envelope.pairs_near((x0, y0)))
    for ca, cb in near:
        try:
            pairs = _pairs_at(envelope, ca, cb, x0, y0)
        except NonGenericError as exc:
            # Off Γ the map f is a local diffeomorphism at every preimage, so the system
            # has simple solutions only; a multiple one means z is a singular value (on
            # F = 0, or on half folds that cancel: no arc of Γ, but a fold of a pair).
            if on_implicit or envelope.on_half_fold((x0, y0)):
                raise OnEnvelopeError(f"the point ({x0}, {y0}) lies on the envelope") from exc
            raise
        # A pair at a corner off its turning fan (a phantom arc) is one preimage, counted
        # once with its twin on the next piece (distinct_pairs below).
        if any(envelope.on_end_copy(p) for p in pairs):
            raise OnEnvelopeError(f"the point ({x0}, {y0}) lies on an end copy of the envelope")
        found += pairs
    if on_implicit and _on_envelope(envelope, x0, y0, near):
        raise OnEnvelopeError(f"the point ({x0}, {y0}) lies on the envelope")
    # A joint of a piecewise curve is the end of one piece and the start of the next: one
    # curve point, counted once.
    return len(distinct_pairs(found, envelope.joints))


def is_covered(envelope: Envelope, point: Sequence[object]) -> bool:
    """Whether some pair (u, v) in the domains has f(u, v) = z for a rational point z
    (then z is in the sum of the filled shapes: it is a sum of two boundary points):
    :func:`degree_at` > 0 off Γ, decided at the first chart pair with a solution (a
    point inside a filled sum has many; the count needs them all). On Γ the pairs of z
    are multiple solutions, which the solvers refuse; z is covered if another chart pair
    has a simple one.

    When no pair is found and a chart pair's system could not be solved, raises
    :class:`OnEnvelopeError` if z is on the curve F = 0 (another sample is needed), and
    the solver's :class:`NonGenericError` otherwise (as :func:`degree_at`).

    >>> from minkowski_exact.curves import Curve
    >>> env = Envelope(Curve.circle(1), Curve.circle(fmpq(1, 2)))
    >>> [is_covered(env, z) for z in ((0, 0), (fmpq(3, 4), 0), (2, 0))]
    [False, True, False]
    >>> is_covered(env, (fmpq(3, 2), 0))  # on the outer circle of Γ
    Traceback (most recent call last):
    ...
    minkowski_exact.errors.OnEnvelopeError: the point (3/2, 0) lies on the envelope
    """
    x0, y0 = (to_fmpq(c) for c in point)
    if envelope.on_parallel_sum((x0, y0)):
        return True  # the sum of two parallel pieces: pairs all along it
    undecided: NonGenericError | None = None
    for ca, cb in envelope.pairs_near((x0, y0)):
        exact = envelope.maps_to(ca, cb, (x0, y0))  # two segments: Cramer's rule
        if exact is not None:
            if exact:
                return True
            continue
        try:
            if _pairs_at(envelope, ca, cb, x0, y0):
                return True
        except NonGenericError as exc:
            undecided = exc
    if undecided is None:
        return False
    if _on_implicit(envelope, x0, y0) or envelope.on_half_fold((x0, y0)):
        raise OnEnvelopeError(f"the point ({x0}, {y0}) lies on the envelope") from undecided
    raise undecided


def _on_implicit(envelope: Envelope, x0: fmpq, y0: fmpq) -> bool:
    """Whether a rational point is on the curve F = 0 near Γ: a factor of a piece whose
    box holds it vanishes there (F itself, the product of all, is large for shapes of
    many pieces)."""
    return any(substitute(substitute(f, "x", x0), "y", y0).is_zero()
               for f in envelope.factors_near((x0, y0)))


def _pairs_at(envelope: Envelope, ca: Chart, cb: Chart, x0: fmpq, y0: fmpq
              ) -> list[Preimage]:
    """The pairs of one chart pair mapped to the rational point (x0, y0), certified."""
    nx, ny, den = envelope.map(ca, cb)
    fx = nx * x0.q - den * x0.p
    fy = ny * y0.q - den * y0.p
    return envelope.solve(fx, fy, ca, cb, in_window_only=False)


def _on_envelope(envelope: Envelope, x0: fmpq, y0: fmpq, near: list[tuple]) -> bool:
    """Whether a rational point of F = 0 has a real generating pair on J = 0 (on one of
    the chart pairs ``near`` it)."""
    line = VerticalLine(envelope, x0)
    for ca, cb in near:
        nx, _, den = envelope.map(ca, cb)
        fx = nx * x0.q - den * x0.p
        jac = envelope.convolution.jacobian(ca, cb)
        if any(line.at_height(pre, y0)
               for pre in envelope.solve(fx, jac, ca, cb, in_window_only=False)):
            return True
    return False


class VerticalLine:
    """Exact height tests on a rational vertical line x = x0: whether a point of Γ on it
    (a pair with x = x0) is at a rational height y0. Its y is a root of F(x0, y), so it is
    y0 exactly when y0 is the root of F(x0, y) that its refined y-ball isolates (the
    roots are found once per line, when first needed).

    >>> from minkowski_exact.curves import Curve
    >>> env = Envelope(Curve.circle(1), Curve.circle(fmpq(1, 2)))
    >>> line = VerticalLine(env, fmpq(3, 10))  # meets the inner circle at y = ±2/5
    >>> [line.at_height(p, fmpq(2, 5)) for p in env.points_on_rational_line(fmpq(3, 10))]
    [False, False, True, False]
    """

    def __init__(self, envelope: Envelope, x0: fmpq) -> None:
        self.envelope, self.x0 = envelope, x0

    @cached_property
    def roots(self) -> list[RealAlgebraic]:
        """The real roots of F(x0, y)."""
        return real_roots(self.envelope.implicit.restricted("x", self.x0))

    def at_height(self, pair: Preimage, y0: fmpq) -> bool:
        """Whether the point of ``pair`` (on this line) has y = y0, exactly."""
        env = self.envelope
        for bits in precision_ladder(env.prec_cap):
            _, yb = env.point_ball(pair, bits)
            with arb_prec(bits + 64):
                # arb(y0) is an enclosure of y0: a ball that misses it misses y0 (the
                # ball's contains(y0) would compare with y0 rounded to the context)
                if not yb.overlaps(arb(y0)):
                    return False
            # the roots near the ball, refined with it (they are this line's own numbers)
            roots = [r for r in self.roots if yb.overlaps(r.to_arb())
                     and yb.overlaps(r.refine_bits(bits).to_arb(bits + 64))]
            if len(roots) == 1:
                return roots[0] == y0
        raise PrecisionCapError(f"cannot decide whether ({self.x0}, {y0}) lies on Γ")


@dataclass
class Cell:
    """The part of a strip between two consecutive arcs (or an arc and the frame); its
    ``degree`` is set once its face's degree is certified (:attr:`Degrees.cells`)."""

    strip: int
    index: int
    #: the strip's sample line x = ``x``
    x: fmpq
    below: Arc | None
    above: Arc | None
    #: the open y-interval of the sample line between ``below`` and ``above``
    gap: tuple[fmpq, fmpq]
    degree: int = 0

    @cached_property
    def sample(self) -> tuple[fmpq, fmpq]:
        """A rational point of the cell: the simplest rational of its gap on the sample
        line (made when asked: a face's tests take its first cell's)."""
        return self.x, rational_between(*self.gap)


@dataclass
class Face:
    """A face of Γ ∪ ∂R: its covering degree, a rational sample point inside, its cells
    (the faces of G ∪ ∂R on the two sides of a phantom arc are one face).

    ``unbounded`` marks the face outside the window; its degree is known (0) only when the
    window contains the whole envelope, else None.
    """

    id: int
    degree: int | None
    sample: tuple[fmpq, fmpq] | None
    unbounded: bool
    cells: list[Cell] = field(default_factory=list, repr=False)

    @property
    def inside_degree(self) -> int:
        """The degree of a face inside the window (always known, unlike the outside's)."""
        assert not self.unbounded and self.degree is not None, "a face inside the window"
        return self.degree

    @property
    def inside_sample(self) -> tuple[fmpq, fmpq]:
        """The sample point of a face inside the window."""
        assert not self.unbounded and self.sample is not None, "a face inside the window"
        return self.sample

    def mapped_back(self, frame: Rotation) -> Face:
        """The face seen from the user's frame when the sweep ran turned by ``frame``: the
        same degree, the sample point mapped back exactly."""
        if frame.is_identity or self.sample is None:
            return self
        return replace(self, sample=frame.back_point(self.sample))


class Degrees:
    """Face degrees of a sweep, certified by both routes, and the boundary subgraph.

    With ``region`` (an exact test of a rational point, raising
    :class:`OnEnvelopeError` on Γ) the sweep is the arrangement of a filled sum's
    bounding pairs only (:class:`~minkowski_exact.envelope.Envelope` with ``support``):
    its faces are the faces of G ∪ ∂R, each wholly inside the filled sum or outside it,
    and the degree is no longer constant on a face (the dropped pairs run through the
    faces). The faces then have no degree (None), and :attr:`membership` is the test at
    each face's sample.
    """

    def __init__(self, sweep: Sweep,
                 region: Callable[[tuple[fmpq, fmpq]], bool] | None = None) -> None:
        self.sweep = sweep
        self.envelope = sweep.envelope
        self.region = region

    @property
    def cells(self) -> list[Cell]:
        """Every cell, strip by strip and bottom to top, with its degree (the crossing
        rule's, checked by the exact count at its face's sample)."""
        return self._faces[3]

    @cached_property
    def _rises(self) -> list[tuple[Cell, int]]:
        """Every cell (strip by strip, bottom to top) with its rise: the sum of the crossing
        rule's degree changes over the arcs below it in its strip, i.e. its degree minus
        that of the strip's lowest cell. The cells' degrees are set in :attr:`_faces`."""
        sw = self.sweep
        by_strip: dict[int, list[Arc]] = {}
        for arc in sw.arcs:
            by_strip.setdefault(arc.strip, []).append(arc)
        out = []
        for i, c in enumerate(sw.strip_x):
            arcs = by_strip.get(i, [])
            rise = 0
            for k, (lo, hi) in enumerate(self._gaps(arcs, *self.envelope.window.section(c))):
                below = arcs[k - 1] if k > 0 else None
                above = arcs[k] if k < len(arcs) else None
                if below is not None and self.region is None:
                    rise += self._crossing(below)
                out.append((Cell(i, k, c, below, above, (lo, hi)), rise))
        return out

    def _gaps(self, arcs: list[Arc], ymin: fmpq, ymax: fmpq) -> list[tuple[fmpq, fmpq]]:
        """Rational open intervals of the sample line between consecutive arcs (and the
        window's bottom and top): the samples' y-enclosures are refined until they are
        pairwise disjoint and inside (ymin, ymax), which terminates as the points are
        distinct and strictly inside the window. Exact points (straight pieces) bound the
        gaps themselves."""
        env = self.envelope
        exact = [env.exact_point(arc.sample_pair) for arc in arcs]
        if all(p is not None for p in exact):
            ys = [ymin, *(p[1] for p in exact if p is not None), ymax]
            if any(a >= b for a, b in itertools.pairwise(ys)):
                raise InternalConsistencyError("the arcs of a strip are not in order on its "
                                               "sample line")
            return list(itertools.pairwise(ys))
        for bits in precision_ladder(env.prec_cap):
            ends = [ymin]
            for arc in arcs:
                ends += arb_to_fmpq_interval(env.point_ball(arc.sample_pair, bits)[1])
            ends.append(ymax)
            gaps = [(ends[2 * k], ends[2 * k + 1]) for k in range(len(arcs) + 1)]
            if all(lo < hi for lo, hi in gaps):
                return gaps
        raise NonGenericError("two arcs of the envelope cannot be separated on a sample line")

    def _crossing(self, arc: Arc) -> int:
        """Degree change crossing ``arc`` upwards, eq. (14), certified in arb; ±1 across
        an end copy (:meth:`_end_copy_crossing`)."""
        env = self.envelope
        pair = arc.sample_pair
        merged = env.straight_crossing(pair)
        if merged is not None:  # straight copies of one line, merged: summed exactly
            return merged
        if is_end_copy(pair.chart_a, pair.chart_b):
            return self._end_copy_crossing(pair)

        def term(bits: int) -> arb:
            balls = pair.balls(bits)
            return env.convolution.crossing_term(pair.chart_a, pair.chart_b, balls["u"],
                                                 balls["v"])

        return 2 * certified_sign(term, env.prec_cap, NonGenericError(
            "k(u) + k(v) is orthogonal to the crossing direction on an arc"))

    def _end_copy_crossing(self, pair: Preimage) -> int:
        """Degree change crossing an end copy upwards at a regular point f(a, v0).

        Derivation: say the copy is u = a, the lower end of u's range [a, b] (v moves).
        Off J = 0, f is a local diffeomorphism near (a, v0), so the preimages near it are
        the pairs with u >= a, whose images fill the side of the copy into which f_u
        points. Crossing the copy in direction n therefore adds one preimage iff n points
        to that side: with the copy's normal N = (-f_v,y, f_v,x), the change is
        sign(N·n)·sign(N·f_u) = sign(f_v × n)·sign(f_v × f_u), and its negative for the
        upper end b (the preimages have u <= b). For n = (0, 1), f_v × n = f_v,x. The same
        holds with u and v exchanged for the end copies of the second curve. Unlike the
        ±2 of eq. (14), only one parameter pair appears or disappears.
        """
        env = self.envelope
        end_is_u, lower = env.copied_end(pair)
        change = self._one_side_change(pair, end_is_u, lower)
        other = env.corner_twin(pair)
        if other is not None:
            # A corner: this piece's upper end and the next piece's lower end (the same
            # point), Δ = sign(f_v × n)(sign(f_v × f_u') − sign(f_v × f_u)): ±2 over the
            # turning fan, 0 elsewhere (there the copy is no envelope: a phantom arc).
            change += self._one_side_change(other, end_is_u, 1)
        return change

    def _one_side_change(self, pair: Preimage, end_is_u: bool, lower: int) -> int:
        """lower·sign(f_m × n)·sign(f_m × f_fixed) at a pair, for n = (0, 1) (see above),
        the pair's copied piece having its ``lower`` end there; where that piece leaves
        tangent to a straight moving piece, the exact change of its bend
        (:meth:`Envelope.tangent_end_change`: half a fold, one preimage)."""
        env = self.envelope
        tangent = env.tangent_end_change(pair, end_is_u, lower)
        if tangent is not None:
            return tangent
        fixed, moving = ("u", "v") if end_is_u else ("v", "u")

        def term(bits: int) -> arb:
            with arb_prec(bits + 64):
                grads = env.map_gradients(pair, bits)
                fm, ff = grads[moving], grads[fixed]
                return fm[0] * (fm[0] * ff[1] - fm[1] * ff[0])

        return lower * certified_sign(term, env.prec_cap, NonGenericError(
            "an end copy of the envelope is vertical or tangent to Γ at a sample point"))

    @cached_property
    def _faces(self) -> tuple[list[Face], dict[int, tuple[int, int]], dict[tuple, int],
                              list[Cell], list[bool] | None]:
        """(faces, the faces below and above each arc, the face of each half-edge, the
        cells, the region test of each face in the region mode or None)."""
        sw, env = self.sweep, self.envelope
        face_of: dict[tuple, int] = {}
        cycles = sw.framed_face_cycles
        for k, cycle in enumerate(cycles):
            for half_edge in cycle:
                face_of[half_edge] = k
        # A face of the plane may be several traversal cycles (nested components): a
        # cell's lower and upper boundary belong to the same face.
        find = UnionFind(range(len(cycles)))
        for cell, _ in self._rises:
            find.union(face_of[self._lower_half_edge(cell)], face_of[self._upper_half_edge(cell)])
        outer = find[face_of[self._outside_half_edge()]]
        groups: dict[int, list[Cell]] = {}
        crossing: list[tuple[int, int, int]] = []
        for cell, rise in self._rises:
            root = find[face_of[self._lower_half_edge(cell)]]
            groups.setdefault(root, []).append(cell)
            crossing.append((cell.strip, root, rise))
        if outer in groups:
            raise InternalConsistencyError("a cell of the window joins the outside face")
        # Rule 6 per face: one exact count at its sample (its first cell's) against the
        # crossing rule, anchored by the count of the first face.
        counted = {}
        for k, (root, cells) in enumerate(groups.items()):
            env.progress(f"{'faces' if self.region else 'degrees'}: face {k + 1} of "
                         f"{len(groups)}")
            counted[root] = self._count(cells)  # (degree or region test, the face's sample)
        if self.region is not None:
            return self._tested_faces(groups, counted, find, face_of, outer)
        anchor = next(iter(groups))
        degrees = _crossing_degrees(crossing, anchor, counted[anchor][0])
        for root, cells in groups.items():
            if degrees[root] != counted[root][0]:
                raise InternalConsistencyError(
                    f"crossing rule gives degree {degrees[root]}, the exact count "
                    f"{counted[root][0]} at {counted[root][1]}"
                )
            for cell in cells:
                cell.degree = degrees[root]
        # A phantom arc (a corner's copy outside its turning fan) has the same degree on
        # both sides — an exact zero of the crossing rule, so never a crossing of Γ — and
        # splits no face of Γ's arrangement: the faces on its two sides are one face.
        for arc in sw.arcs:
            below = find[face_of[(arc.right, arc.sample)]]
            above = find[face_of[(arc.sample, arc.right)]]
            if degrees[below] == degrees[above]:
                find.union(below, above)
        merged: dict[int, list[Cell]] = {}
        for root, cells in groups.items():
            merged.setdefault(find[root], []).extend(cells)
        faces: list[Face] = []
        index: dict[int, int] = {}
        samples: dict[int, tuple[fmpq, fmpq]] = {}
        for root in groups:  # a merged face keeps its first part's sample
            samples.setdefault(find[root], counted[root][1])
        for root, cells in merged.items():
            index[root] = len(faces)
            faces.append(Face(len(faces), cells[0].degree, samples[root], False, cells))
        outer = find[outer]
        index[outer] = len(faces)
        faces.append(Face(len(faces), self._outside_degree(), self._outside_sample(), True))
        arc_faces = {}
        for arc in sw.arcs:
            below = index[find[face_of[(arc.right, arc.sample)]]]
            above = index[find[face_of[(arc.sample, arc.right)]]]
            arc_faces[arc.id] = (below, above)
        half_edge_faces = {he: index[find[k]] for he, k in face_of.items()}
        return faces, arc_faces, half_edge_faces, [cell for cell, _ in self._rises], None

    def _tested_faces(self, groups: dict[int, list[Cell]], counted: dict,
                      find: UnionFind[int], face_of: dict[tuple, int], outer: int) -> tuple:
        """:attr:`_faces` of the region mode: the faces of G ∪ ∂R as they are (every arc
        can bound the region), no degrees, the region test of each."""
        faces: list[Face] = []
        index: dict[int, int] = {}
        inside = []
        for root, cells in groups.items():
            index[root] = len(faces)
            inside.append(bool(counted[root][0]))
            faces.append(Face(len(faces), None, counted[root][1], False, cells))
        index[outer] = len(faces)
        inside.append(False)
        faces.append(Face(len(faces), None, self._outside_sample(), True))
        arc_faces = {arc.id: (index[find[face_of[(arc.right, arc.sample)]]],
                              index[find[face_of[(arc.sample, arc.right)]]])
                     for arc in self.sweep.arcs}
        half_edge_faces = {he: index[find[k]] for he, k in face_of.items()}
        return faces, arc_faces, half_edge_faces, [cell for cell, _ in self._rises], inside

    def _count(self, cells: list[Cell]) -> tuple[int, tuple[fmpq, fmpq]]:
        """The exact count (or the region test) at a sample of a face; the face's first
        cell takes the first sample that lies on no dropped straight copy that cancels (no
        arc, but a segment of pairs: no finite count; a dropped part of a corner copy
        outside its fan is counted, :meth:`Pieces.on_end_copy`), nor in the region mode on
        a dropped pair: points of the cells' gaps in turn."""
        test: Callable[[tuple[fmpq, fmpq]], int | bool] = (
            self.region or (lambda z: degree_at(self.envelope, z)))
        for cell in cells:
            lo, hi = cell.gap
            for z in (cell.sample, *((cell.sample[0], lo + (hi - lo) * fmpq(j, 17))
                                     for j in (8, 5, 11, 3, 13, 7, 10, 2, 15))):
                try:
                    return int(test(z)), z
                except OnEnvelopeError:
                    continue
        raise InternalConsistencyError("every sample of a face lies on a phantom copy")

    def _lower_half_edge(self, cell: Cell) -> tuple:
        if cell.below is not None:
            return (cell.below.sample, cell.below.right)  # its left side is above it
        p, q = self._frame_segment(cell.strip, "lower")
        return (p, q)

    def _upper_half_edge(self, cell: Cell) -> tuple:
        if cell.above is not None:
            return (cell.above.right, cell.above.sample)  # its left side is below it
        p, q = self._frame_segment(cell.strip, "upper")
        return (q, p)

    def _frame_segment(self, strip: int, side: str) -> tuple[tuple, tuple]:
        """The frame edge of the window's "lower" or "upper" chain spanning a strip."""
        sweep = self.sweep

        def line(vid: tuple) -> int:
            return sweep.corner_lines[vid[1]] if vid[0] == "c" else vid[1]

        for p, q in itertools.pairwise(sweep.frame_chains[side]):
            if line(p) <= strip and line(q) >= strip + 1:
                return p, q
        raise InternalConsistencyError("no frame edge below/above a strip")

    def _outside_half_edge(self) -> tuple:
        p, q = self._frame_segment(0, "lower")
        return (q, p)  # leftwards along the lower chain: its left is outside the window

    def _window_contains_envelope(self) -> bool:
        """Whether R strictly contains f(α, β) ⊂ image box (two bounded curves): then
        the outside of R holds no point of Γ, is connected, and has degree 0 far away."""
        env = self.envelope
        if not (is_bounded(env.a) and is_bounded(env.b)):
            return False
        return env.window.contains_box(env.image_box())

    def _outside_sample(self) -> tuple[fmpq, fmpq]:
        window = self.envelope.window
        return (window.x_range[0] - 1, min(y for _, y in window.corners.values()) - 1)

    def _outside_degree(self) -> int | None:
        if not self._window_contains_envelope():
            return None
        return degree_at(self.envelope, self._outside_sample())

    # -- public views --------------------------------------------------------------------

    @property
    def faces(self) -> list[Face]:
        """The faces of Γ ∪ ∂R (the last one is outside the window): the faces of G ∪ ∂R,
        those on the two sides of a phantom arc joined."""
        return self._faces[0]

    @property
    def half_edge_faces(self) -> dict[tuple, int]:
        """Face index (in ``faces``) on the left of each half-edge of ``sweep.framed_rotation``."""
        return self._faces[2]

    def arc_faces(self, arc: Arc) -> tuple[Face, Face]:
        """The faces below and above an arc."""
        below, above = self._faces[1][arc.id]
        return self.faces[below], self.faces[above]

    @cached_property
    def membership(self) -> Membership:
        """The sum of the curves: the faces of non-zero degree (paper §7 step 3); in the
        region mode, the faces whose sample passed the region test."""
        inside = self._faces[4]
        if inside is not None:
            return Membership(self, inside)
        return Membership(self, [bool(f.degree) for f in self.faces])

    def is_boundary(self, arc: Arc) -> bool:
        """Paper §7 step 3: the arc separates a face of degree 0 from a non-zero one."""
        return self.membership.is_boundary(arc)

    def regions(self) -> UnionFind[int]:
        """Faces (by id) joined across internal arcs: each set is one connected region of
        positive degree, or a single face of degree 0 (paper §7 step 3)."""
        return self.membership.regions()

    def boundary(self) -> list[Arc]:
        """The arcs of the boundary subgraph G_b."""
        return self.membership.boundary()

    def internal(self) -> list[Arc]:
        """The arcs of the internal subgraph G_i (between two faces of positive degree);
        phantom arcs (parts of a corner's copy outside its turning fan, where the degree
        does not change) are left out."""
        return self.membership.internal()

    def faces_at(self, z: tuple[fmpq, fmpq]) -> list[Face]:
        """The faces whose closure holds a rational point z of Γ (sweep frame): the two
        beside the arc through z, every face around the vertex at z, or the one face of a
        point of Γ on no arc (a dropped straight copy: parallel pieces or copies that
        cancel).

        Inside a strip, the k-th point of Γ on the line x = z_x from below is on the
        strip's k-th arc (:meth:`Sweep.points_across`); on a critical line the vertices
        are the points of Γ. Their y-balls are refined until at most one meets z_y, and
        that one is z's exactly when :meth:`VerticalLine.at_height` says so; else z lies
        in the cell between two of them. Raises :class:`OnEnvelopeError` outside the
        window and on a critical line off its vertices, where z is not placed here.

        >>> from minkowski_exact.analysis import minkowski_sum
        >>> s = minkowski_sum("cos(t), sin(t)", "1/2*cos(t), 1/2*sin(t)")
        >>> [f.degree for f in s.degrees.faces_at((fmpq(3, 10), fmpq(2, 5)))]  # |z| = 1/2
        [0, 2]
        """
        sw, env = self.sweep, self.envelope
        x0, y0 = z
        lines = sw.lines
        left = bisect.bisect_left(lines, x0)  # the critical lines left of z (exact order)
        on_line = left < len(lines) and lines[left] == x0
        inside = 0 < left < len(lines)  # the window's sides are its first and last lines
        if inside:
            bottom, top = env.window.section(x0)
            inside = bottom < y0 < top
        if not inside or (on_line and left in (0, len(lines) - 1)):
            raise OnEnvelopeError(f"the point ({x0}, {y0}) lies on the envelope outside the "
                                  "window's interior, where its side is not told")
        if on_line:
            vertices = [v for vid, v in sw.vertices.items() if vid[0] == "p" and vid[1] == left]
            pairs = [v.preimages[0] for v in vertices]
        else:
            arcs = [a for a in sw.arcs if a.strip == left - 1]
            pairs = sw.points_across(x0)
            if len(pairs) != len(arcs):
                raise InternalConsistencyError(
                    f"{len(arcs)} arcs cross strip {left - 1}, {len(pairs)} points x = {x0}")
        line = VerticalLine(env, x0)
        decided: dict[int, bool] = {}  # pair index -> whether it is z, exactly
        for bits in precision_ladder(env.prec_cap):
            with arb_prec(bits + 64):
                y0_ball = arb(y0)  # an enclosure of y0: a ball that misses it misses y0
            ys = [env.point_ball(p, bits)[1] for p in pairs]
            holding = [k for k, y in enumerate(ys) if y.overlaps(y0_ball)]
            if len(holding) == 1:
                k = holding[0]
                if k not in decided:
                    decided[k] = line.at_height(pairs[k], y0)
                if decided[k] and on_line:
                    vid, ring = vertices[k].id, sw.framed_rotation[1]
                    if not ring[vid]:  # an isolated point of Γ: no face is beside it
                        raise OnEnvelopeError(f"the point ({x0}, {y0}) is an isolated point "
                                              "of the envelope")
                    return [self.faces[self.half_edge_faces[(vid, w)]] for w in ring[vid]]
                if decided[k]:
                    return list(self.arc_faces(arcs[k]))
            if not holding:
                if on_line:
                    break
                index = sum(1 for y in ys if y < y0_ball)  # the cell above that many arcs
                cell = next(c for c in self.cells if c.strip == left - 1 and c.index == index)
                return [next(f for f in self.faces if cell in f.cells)]
        if on_line:
            raise OnEnvelopeError(f"the point ({x0}, {y0}) lies on the envelope on a "
                                  "critical line between its vertices, where its side is "
                                  "not told")
        raise PrecisionCapError(f"cannot place ({x0}, {y0}) among the arcs of its strip")

    def phantom(self, arc: Arc) -> bool:
        """Whether the degree is the same on both sides of an arc: a part of a corner's
        end copy outside the turning fan (not an envelope arc, kept in the graph only);
        none in the region mode."""
        if self.region is not None:
            return False
        below, above = self.arc_faces(arc)
        return below.degree == above.degree


@dataclass
class Membership:
    """Which faces of the arrangement make up a region, with the arcs that bound it and
    its connected parts: the sum of the curves (the faces of non-zero degree,
    :attr:`Degrees.membership`) or the sum of the filled shapes
    (:mod:`minkowski_exact.filled`). ``inside`` is indexed by face id.

    >>> from minkowski_exact.analysis import minkowski_sum
    >>> s = minkowski_sum("cos(t), sin(t)", "1/2*cos(t), 1/2*sin(t)")
    >>> s.degrees.membership.inside, len(s.degrees.membership.boundary())
    ([False, True, False, False], 12)
    """

    degrees: Degrees
    inside: list[bool]

    def is_boundary(self, arc: Arc) -> bool:
        """Whether the arc has the region on exactly one side."""
        below, above = self.degrees.arc_faces(arc)
        return self.inside[below.id] != self.inside[above.id]

    def boundary(self) -> list[Arc]:
        """The arcs that bound the region."""
        return [a for a in self.degrees.sweep.arcs if self.is_boundary(a)]

    def internal(self) -> list[Arc]:
        """The envelope's arcs inside the region (phantom arcs left out)."""
        return [a for a in self.degrees.sweep.arcs
                if not self.degrees.phantom(a) and all(
                    self.inside[f.id] for f in self.degrees.arc_faces(a))]

    def contains_on_envelope(self, z: tuple[fmpq, fmpq]) -> bool:
        """Whether a rational point of Γ (sweep frame) is inside the region: the faces
        around it (:meth:`Degrees.faces_at`) all in it (an internal arc or vertex, or a
        dropped straight copy inside) or all outside; :class:`OnEnvelopeError` on the
        region's own boundary, or where the faces around it are not told."""
        sides = {self.inside[face.id] for face in self.degrees.faces_at(z)}
        if len(sides) > 1:
            raise OnEnvelopeError(f"the point ({z[0]}, {z[1]}) lies on the boundary of the "
                                  "region")
        return sides.pop()

    def regions(self) -> UnionFind[int]:
        """Faces (by id) joined across internal arcs: each set is one connected part of
        the region, or a single face outside it."""
        regions = UnionFind(range(len(self.inside)))
        for arc in self.internal():
            below, above = self.degrees.arc_faces(arc)
            regions.union(below.id, above.id)
        return regions


def _crossing_degrees(cells: list[tuple[int, int, int]], face: int,
                      degree: int) -> dict[int, int]:
    """The degree of every face by the crossing rule, from the cells as (strip, face,
    rise) and the ``degree`` of one ``face``.

    A cell's degree is its strip's level (the degree of the strip's lowest cell) plus its
    rise. The degree is constant on a face, so a face of known degree gives the level of
    every strip it meets, and a strip's level the degree of every face it meets: the
    degrees spread through the strips (neighbouring strips share the faces along the
    critical line between them). Two degrees for one face, or a strip never reached,
    raise :class:`InternalConsistencyError`.

    >>> _crossing_degrees([(0, 0, 0), (0, 1, 2), (0, 0, 0), (1, 0, 0), (1, 2, -2),
    ...                    (1, 0, 0)], 0, 2)
    {0: 2, 1: 4, 2: 0}
    """
    by_strip: dict[int, list[tuple[int, int]]] = {}
    meets: dict[int, list[tuple[int, int]]] = {}
    for strip, f, rise in cells:
        by_strip.setdefault(strip, []).append((f, rise))
        meets.setdefault(f, []).append((strip, rise))
    degrees = {face: degree}
    levels: dict[int, int] = {}
    todo = [face]
    while todo:
        f = todo.pop()
        for strip, rise in meets[f]:
            if strip in levels:
                continue
            levels[strip] = degrees[f] - rise
            for g, r in by_strip[strip]:
                d = levels[strip] + r
                if g not in degrees:
                    degrees[g] = d
                    todo.append(g)
                elif degrees[g] != d:
                    raise InternalConsistencyError(
                        f"the crossing rule gives one face the degrees {degrees[g]} and {d}")
    if len(levels) != len(by_strip):
        raise InternalConsistencyError("a strip of the window shares no face with the others")
    return degrees
