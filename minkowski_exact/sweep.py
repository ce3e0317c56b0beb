"""Curve description sweep (paper §6, Theorem 1): a planar graph isotopic to Γ in R.

1. Critical lines: the distinct x-coordinates (exact real algebraic numbers) of all
   characteristic points, plus the window's corners (its left and right sides when they
   are vertical; a window turned with the curves, :class:`~minkowski_exact.envelope.
   SweepWindow`, has four corners on four lines and sides in general directions).
2. On each critical line, every point of Γ in R (``Envelope.fiber_at``): the
   characteristic points and the regular crossings, each with its generating pairs. When
   every piece is a segment (a polygon sum), a line inside the window takes them from the
   line before it instead: the arcs arriving and the segments starting there
   (:meth:`Sweep._continued`, exact rationals, no fiber solved).
3. Between two consecutive lines, Γ ∩ R is a union of disjoint x- and y-monotone arcs
   that run from the left line to the right line (no characteristic point inside). Their
   number is the number of points of Γ on a rational line x = c inside the strip, and
   their bottom-to-top order never changes. At a point of a critical line, each
   generating pair contributes one arc to each side (ordered by the slope of Γ) unless it
   is critical for x along J = 0 (a cusp or vertical tangent), which sends two arcs to one
   side (the sign of d²x/ds²). So the k-th arc of a strip leaves the left line at the
   point that owns the k-th right-going arc, and meets the right line likewise — all
   decided exactly or by arb signs, no float comparisons.
4. Each arc becomes two graph edges through its sample point on x = c, so the graph is
   simple and straight-line; its rotation system comes from the same orders and is
   checked (:func:`check_planar`: twin half-edges, and Euler's formula on every
   component). :meth:`Sweep.graph` hands it out as a networkx ``PlanarEmbedding``.

>>> from minkowski_exact.curves import Curve
>>> from minkowski_exact.envelope import Envelope
>>> from flint import fmpq
>>> sw = Sweep(Envelope(Curve.circle(1), Curve.circle(fmpq(1, 2))))
>>> len(sw.arcs), sw.face_count
(12, 3)
"""

from __future__ import annotations

import bisect
import functools
import itertools
from collections.abc import Callable, Hashable, Iterable
from dataclasses import dataclass, replace
from functools import cached_property
from typing import TYPE_CHECKING, Generic, TypeVar

from flint import arb, fmpq

from .algebra.polys import arb_prec, certified_sign
from .algebra.precision import DEFAULT_PREC_CAP, START_BITS, precision_ladder
from .algebra.real_algebraic import RealAlgebraic, rational_between, sorted_exactly
from .envelope import SIDES, CharacteristicPoint, Envelope, Preimage
from .errors import TURN_HINT, InternalConsistencyError, NonGenericError, WindowError
from .frame import Rotation
from .limits import gc_paused

# networkx (about 0.2 s to import) is imported only where a user asks for a networkx
# graph (Sweep.graph, Sweep.framed): the sweep, the degrees and the regions run on the
# rotation system itself.
if TYPE_CHECKING:
    import networkx as nx

__all__ = ["Arc", "Ring", "Sweep", "UnionFind", "Vertex", "check_planar", "left_face_cycles",
           "rotation", "sorted_by_balls"]

#: A rotation system: each vertex's neighbours in counter-clockwise order.
Ring = dict[tuple, list[tuple]]

_Item = TypeVar("_Item")
_Key = TypeVar("_Key", bound=Hashable)


@dataclass
class Vertex:
    """A vertex of the graph: a point of Γ on a critical line, or an arc's sample point.

    ``kind`` is the characteristic kind, ``"regular"`` for other crossings of a critical
    line, or ``"sample"``; ``x``/``y`` are certified balls.
    """

    id: tuple
    kind: str
    x: arb
    y: arb
    preimages: list[Preimage]
    point: CharacteristicPoint | None = None
    also: tuple[str, ...] = ()

    def __repr__(self) -> str:
        # short: the pairs' charts hold whole curves (a REPL printed 10⁵ characters)
        return (f"Vertex({self.id}, {self.kind!r}, x≈{float(self.x.mid()):.6g}, "
                f"y≈{float(self.y.mid()):.6g}, {len(self.preimages)} pairs)")

    def mapped_back(self, frame: Rotation) -> Vertex:
        """The vertex seen from the user's frame when the sweep ran turned by ``frame``
        (:mod:`minkowski_exact.frame`): balls mapped back, and the turning kinds, which
        are the sweep's axes', dropped ("regular"); the user's are in the points table."""
        if frame.is_identity:
            return self
        x, y = frame.back_ball(self.x, self.y)
        kinds = [k for k in (self.kind, *self.also) if not k.startswith("turning_")]
        return replace(self, x=x, y=y, kind=kinds[0] if kinds else "regular",
                       also=tuple(kinds[1:]))


@dataclass
class Arc:
    """A monotone arc of Γ ∩ R between two consecutive critical lines.

    ``left``/``right`` are vertex ids; ``left_pair``/``right_pair`` the generating pairs at
    its ends, ``sample`` its sample vertex on x = ``sample_x`` with ``sample_pair``;
    ``y_direction`` is +1 when y increases with x along the arc, -1 otherwise.
    """

    id: int
    strip: int
    left: tuple
    right: tuple
    sample: tuple
    sample_x: fmpq
    left_pair: Preimage
    right_pair: Preimage
    sample_pair: Preimage
    y_direction: int

    def __repr__(self) -> str:
        # short: the pairs' charts hold whole curves (a REPL printed 10⁵ characters)
        return (f"Arc({self.id}, strip {self.strip}, {self.left} → {self.right}, "
                f"{'rising' if self.y_direction > 0 else 'falling'})")


@dataclass
class _Branch:
    """One arc leaving a line point to one side, with the pair it comes from."""

    vertex: tuple
    pair: Preimage


class Sweep:
    """The certified curve description of an :class:`Envelope` in its window."""

    def __init__(self, envelope: Envelope, progress: Callable[[str], None] | None = None):
        self.envelope = envelope
        self._progress = progress or envelope.progress
        #: the window's boundary in the framed graph: its "lower" and "upper" chains
        #: (vertex ids from the leftmost corner to the rightmost, x increasing)
        self.frame_chains: dict[str, list[tuple]] = {}
        # Slope balls per (kind, id(pair), bits); an entry keeps its pair alive (ids unique).
        self._balls: dict[tuple[str, int, int], tuple[Preimage, object]] = {}

    # -- critical lines ------------------------------------------------------------------

    @cached_property
    def lines(self) -> list[RealAlgebraic]:
        """Sorted distinct x of the characteristic points, of the window's corners and of
        the envelope's :attr:`~minkowski_exact.envelope.Envelope.hidden_lines`."""
        env = self.envelope
        xs = [RealAlgebraic.from_rational(x) for x in env.window.corner_xs]
        xs += [env.exact_x(p) for p in env.characteristic_points()]
        xs = sorted_exactly([*xs, *env.hidden_lines])
        return [x for k, x in enumerate(xs) if k == 0 or x != xs[k - 1]]

    @cached_property
    def _records_on(self) -> dict[int, list[CharacteristicPoint]]:
        """The characteristic points by the index of their critical line (bisection in
        the exact order of the lines)."""
        env = self.envelope
        out: dict[int, list[CharacteristicPoint]] = {}
        for record in env.characteristic_points():
            out.setdefault(bisect.bisect_left(self.lines, env.exact_x(record)), []).append(record)
        return out

    @cached_property
    def strip_x(self) -> list[fmpq]:
        """A rational x strictly inside each strip: where its arcs are counted and sampled."""
        return [rational_between(a, b) for a, b in itertools.pairwise(self.lines)]

    # -- the graph -----------------------------------------------------------------------

    @cached_property
    def _built(self) -> tuple[dict[tuple, Vertex], list[Arc], Ring]:
        with gc_paused():  # it makes millions of objects, and they all stay alive
            return self._build()

    def _build(self) -> tuple[dict[tuple, Vertex], list[Arc], Ring]:
        env = self.envelope
        vertices: dict[tuple, Vertex] = {}
        right_of: list[list[_Branch]] = []
        left_of: list[list[_Branch]] = []
        critical = env.critical_preimages()
        last = len(self.lines) - 1
        for i, line in enumerate(self.lines):
            self._progress(f"sweep: points on critical line {i + 1} of {len(self.lines)}")
            groups = self._points_on_line(i, line, right_of[i - 1] if 0 < i < last else None)
            rights: list[_Branch] = []
            lefts: list[_Branch] = []
            for k, group in enumerate(groups):
                vid = ("p", i, k)
                point = self._record_of(i, group)
                x, y = self.envelope.point_ball(group[0])
                kind = point.kind if point is not None else "regular"
                vertices[vid] = Vertex(vid, kind, x, y, group, point,
                                       point.also if point is not None else ())
                side = point.side if point is not None else None
                r, left = self._branches(vid, group, line, critical, side)
                rights += r if i < last else []
                lefts += left if i > 0 else []
            right_of.append(rights)
            left_of.append(lefts)
        arcs: list[Arc] = []
        for i in range(last):
            self._progress(f"sweep: connecting strip {i + 1} of {last}")
            arcs += self._connect_strip(i, right_of[i], left_of[i + 1], vertices)
        for k, arc in enumerate(arcs):
            arc.id = k  # strips number their arcs from 0; ids are global
        return vertices, arcs, self._rotation_system(vertices, arcs)

    def _record_of(self, i: int, group: list[Preimage]) -> CharacteristicPoint | None:
        """The characteristic point of the i-th line that a group of pairs is (one pair
        in common), None for a regular crossing. Two exact points that differ are not
        one record (a common pair has one image), which spares the pairs' comparison."""
        env = self.envelope
        here = env.exact_point(group[0])
        for record in self._records_on.get(i, []):
            there = env.exact_point(record.preimages[0])
            if here is not None and there is not None and here != there:
                continue
            if any(p.same_as(q) for p in group for q in record.preimages):
                return record
        return None

    def _points_on_line(self, i: int, line: RealAlgebraic,
                        arriving: list[_Branch] | None) -> list[list[Preimage]]:
        """Groups (points of the plane) of Γ ∩ R on the i-th line, sorted by y exactly:
        the line's fiber, or for a line inside the window with no border point those of
        the arcs ``arriving`` from the strip on its left and of the pieces starting on it
        when every piece is a segment (:meth:`_continued`)."""
        env = self.envelope
        # On the window's own vertical sides x is exact; only y is tested there.
        exact = "x" if not env.window.turned and line in env.window.x_range else None
        # A border point's pairs can only be met on its own line (a pair is one point).
        border = [q for p in self._records_on.get(i, []) if p.side is not None
                  for q in p.preimages if q.side is not None]
        groups = None if border or arriving is None else self._continued(i, line, arriving)
        if groups is None:
            groups = [g for g in env.fiber_at(line).points
                      if self._in_window(g, exact, border)]
        return self._sorted_by_y(groups, lambda g: g[0])

    def _continued(self, i: int, line: RealAlgebraic, arriving: list[_Branch]
                   ) -> list[list[Preimage]] | None:
        """The points of a segment sweep's i-th line (every piece a segment that is not
        vertical, with rational ends; the line rational, inside the window, without
        border points) from the line on its left, with no fiber solved: a segment
        meeting the line either starts on it (:meth:`Envelope.segments_starting_at`) or
        crosses the strip on its left, where it is one of the arcs ``arriving`` (the
        fiber of that line was complete) and ends on this line at its exact point there.
        The pairs are grouped by their exact heights (sorted: hashing an fmpq makes a
        Fraction), bottom to top; every characteristic point of the line must be one of
        them. None where this does not apply."""
        env = self.envelope
        x = line.as_rational()
        starts = None if x is None else env.segments_starting_at(x)
        targets = [env.exact_point(record.preimages[0])
                   for record in self._records_on.get(i, [])]
        if starts is None or x is None or any(t is None for t in targets):
            return None
        found: list[tuple[fmpq, Preimage]] = []
        for pair in (*(env.along_straight_piece(b.pair, x) for b in arriving), *starts):
            point = None if pair is None else env.exact_point(pair)
            if pair is None or point is None:
                return None
            found.append((point[1], pair))
        found.sort(key=lambda item: item[0])
        groups: list[list[Preimage]] = []
        ys: list[fmpq] = []
        for y, pair in found:
            if not ys or y != ys[-1]:
                groups.append([])
                ys.append(y)
            groups[-1].append(pair)
        for target in targets:
            assert target is not None  # (tested above)
            k = bisect.bisect_left(ys, target[1])
            if k == len(ys) or ys[k] != target[1]:
                raise InternalConsistencyError(f"a characteristic point on x = {x} is on no "
                                               "segment arriving or starting there")
        return groups

    def _in_window(self, group: list[Preimage], exact: str | None,
                   border: list[Preimage]) -> bool:
        """Border points (their pairs ``border``) are in the window by construction;
        others are located."""
        if any(b.same_as(g) for g in group for b in border):
            return True
        return self.envelope.in_window(group[0], exact_side=exact)

    def _branches(self, vid: tuple, group: list[Preimage], line: RealAlgebraic,
                  critical: list[Preimage], side: str | None
                  ) -> tuple[list[_Branch], list[_Branch]]:
        """Arcs leaving a line point to the right and to the left, each bottom to top; a
        border point on the window's ``side`` sends only the arcs that enter the window."""
        env = self.envelope
        right: list[_Branch] = []
        left: list[_Branch] = []
        regular_right: list[_Branch] = []
        regular_left: list[_Branch] = []
        for pair in group:
            if any(pair.same_as(c) for c in critical):
                if len(group) > 1:
                    raise NonGenericError(
                        "several branches of the envelope meet at a cusp or vertical tangent "
                        f"(x ≈ {float(line):.6g})", hint=TURN_HINT)
                if side is not None and env.window.chain_of(side) is not None:
                    raise NonGenericError("a cusp or vertical tangent lies on the window side",
                                          hint=WindowError.hint)
                if env.fold_at_cut_end(pair):
                    # The fold sends both arcs to one side, but the piece stops here: the
                    # other arc is the end copy's, which a filled sum's fan may have cut.
                    raise NonGenericError(
                        "a cusp or vertical tangent of the envelope lies at the end of a "
                        f"piece (x ≈ {float(line):.6g})", hint=TURN_HINT)
                to = right if env.fold_side(pair, line) > 0 else left
                to += [_Branch(vid, pair), _Branch(vid, pair)]
            else:
                # A pair at the end of its piece's range (paper eq. (4): Γ ends on an end
                # copy, or an end copy ends) sends one arc, to the side the piece goes on.
                end_side = env.range_end_side(pair)
                if end_side is None or end_side > 0:
                    regular_right.append(_Branch(vid, pair))
                if end_side is None or end_side < 0:
                    regular_left.append(_Branch(vid, pair))
        right += self._ordered([b for b in regular_right if self._enters(b.pair, side, 1)],
                               1)
        left += self._ordered([b for b in regular_left if self._enters(b.pair, side, -1)],
                              -1)
        return right, left

    def _enters(self, pair: Preimage, side: str | None, direction: int) -> bool:
        """Whether the branch of a regular pair leaving to the right (``direction`` 1) or
        left (-1) enters the window from a point on its ``side``: the direction (1, slope)
        times ``direction`` against the side's inward normal, a certified sign (Γ
        crosses a side transversally, or the border points raised)."""
        if side is None:
            return True
        nx, ny = self.envelope.window.inward(side)
        if ny == 0:
            return direction * nx > 0
        sign = certified_sign(lambda bits: arb(nx) + arb(ny) * self._slope(pair, bits),
                              self.envelope.prec_cap,
                              WindowError(f"the envelope is tangent to the window's {side} "
                                          "side"))
        return direction * sign > 0

    def _ordered(self, branches: list[_Branch], direction: int) -> list[_Branch]:
        """Branches leaving one point to the right (``direction`` 1) or left (-1), bottom
        to top: to the right a smaller slope is lower, to the left a larger one. Two
        branches with the same pair of curve points (the end of an arc of J = 0 and the
        end copy through it, or the two sides of a smooth joint) are tangent; there the
        smaller d²y/dx² is lower on both sides. Branches of two pairs with rational
        parameters whose slope balls overlap are compared exactly, by the same rules (a
        segment touching an arc, two offsets of collinear edges meeting end to end)."""
        env = self.envelope
        if len(branches) < 2:  # most points of a sweep line: one branch each way
            return branches

        def cmp(a: _Branch, b: _Branch) -> int:
            if env.tangent_pair(a.pair, b.pair):
                return certified_sign(
                    lambda bits: env.second_derivative(a.pair, bits)
                    - env.second_derivative(b.pair, bits),
                    env.prec_cap,
                    NonGenericError("an end copy osculates the envelope where it ends"))
            if env.exact_point(a.pair) is not None and env.exact_point(b.pair) is not None:
                # two segments (at rational parameters): their slopes are exact
                jets = env.exact_jet(a.pair), env.exact_jet(b.pair)
                if jets[0] is not None and jets[1] is not None:
                    return _exact_order(jets[0], jets[1], direction)
            for bits in precision_ladder(env.prec_cap):
                sa, sb = self._slope(a.pair, bits), self._slope(b.pair, bits)
                if sa < sb:
                    return -direction
                if sa > sb:
                    return direction
                jets = env.exact_jet(a.pair), env.exact_jet(b.pair)
                if jets[0] is not None and jets[1] is not None:
                    return _exact_order(jets[0], jets[1], direction)
            raise NonGenericError("two branches of the envelope leave a point with the same "
                                  "tangent")

        return sorted(branches, key=functools.cmp_to_key(cmp))

    def _slope(self, pair: Preimage, bits: int = START_BITS) -> arb:
        """Ball of the slope dy/dx of Γ at a regular pair from about ``bits`` bits (more
        while dx/ds is not certified nonzero); cached, as the orders of the branches and
        the signs ask for the same slopes."""

        def compute() -> arb:
            for b in precision_ladder(self.envelope.prec_cap, start=bits):
                dx, dy = self.envelope.flow_derivatives(pair, b)
                if not dx.contains(0):
                    with arb_prec(b + 64):
                        return dy / dx
            raise NonGenericError("a vertical tangent of the envelope is not a turning point")

        return self._cached("slope", pair, bits, compute)

    def _cached(self, kind: str, pair: Preimage, bits: int, compute: Callable[[], object]):
        key = (kind, id(pair), bits)
        if key not in self._balls:
            self._balls[key] = (pair, compute())
        return self._balls[key][1]

    def points_across(self, c: fmpq) -> list[Preimage]:
        """The pairs of the points of Γ ∩ R on x = c inside a strip, bottom to top (the
        k-th is on the strip's k-th arc)."""
        return self._sorted_by_y(self.envelope.points_on_rational_line(c), lambda p: p)

    def _sorted_by_y(self, items: list[_Item], pair_of: Callable[[_Item], Preimage]
                     ) -> list[_Item]:
        """Items on one vertical line sorted by the y of their pairs' points (distinct):
        exactly when every point is exact (straight pieces on a rational line), else by
        certified balls (:func:`sorted_by_balls`)."""
        env = self.envelope
        exact = [env.exact_point(pair_of(item)) for item in items]
        if all(p is not None for p in exact):
            ys = [p[1] for p in exact if p is not None]
            order = sorted(range(len(items)), key=ys.__getitem__)
            if any(ys[a] == ys[b] for a, b in itertools.pairwise(order)):
                raise NonGenericError("two points of the envelope cannot be ordered")
            return [items[k] for k in order]
        return sorted_by_balls(items, lambda item, bits: env.point_ball(pair_of(item), bits)[1],
                               env.prec_cap)

    def _connect_strip(self, i: int, rights: list[_Branch], lefts: list[_Branch],
                       vertices: dict[tuple, Vertex]) -> list[Arc]:
        c = self.strip_x[i]
        samples = [[p] for p in self._samples(c, rights)]
        if not (len(samples) == len(rights) == len(lefts)):
            raise InternalConsistencyError(
                f"strip {i}: {len(rights)} arcs leave the left line, {len(samples)} cross "
                f"x = {c}, {len(lefts)} reach the right line"
            )
        arcs: list[Arc] = []
        for k, (start, group, end) in enumerate(zip(rights, samples, lefts, strict=True)):
            sid = ("s", i, k)
            x, y = self.envelope.point_ball(group[0])
            vertices[sid] = Vertex(sid, "sample", x, y, group)
            direction = self._rise_sign(start.pair, group[0])
            arcs.append(Arc(len(arcs), i, start.vertex, end.vertex, sid, c, start.pair,
                            end.pair, group[0], direction))
        return arcs

    def _samples(self, c: fmpq, rights: list[_Branch]) -> list[Preimage]:
        """The pairs of a strip's arcs on its sample line x = c, bottom to top. The arcs
        are the branches leaving its left line (``rights``, bottom to top: the fiber of a
        critical line is complete); one along a piece that tells its point on x = c in
        closed form (a segment, an edge's offset by a curve's point, a corner's copy
        met once: :meth:`Envelope.along_piece`) meets x = c there, so such a strip (a
        polygon sum's, a polygon ⊕ disk's) needs no fiber of x = c, only the check that
        those points are in order (exact for exact points, else certified balls). Other
        strips, and empty ones, take the fiber (:meth:`points_across`), whose count is
        checked against the branches too; every strip checks the arcs leaving its left
        line against those reaching its right line (:meth:`_connect_strip`)."""
        env = self.envelope
        if not rights:
            return self.points_across(c)  # an empty strip keeps its recount
        along: list[Preimage] = []
        for branch in rights:
            pair = env.along_piece(branch.pair, c)
            if pair is None:
                return self.points_across(c)  # (at the first arc its piece cannot follow)
            along.append(pair)
        exact = [env.exact_point(pair) for pair in along]
        if all(point is not None for point in exact):
            ys = [point[1] for point in exact if point is not None]
            in_order = all(a < b for a, b in itertools.pairwise(ys))
        else:  # sorting sorted items compares neighbours only
            ordered = self._sorted_by_y(along, lambda pair: pair)
            in_order = all(a is b for a, b in zip(ordered, along, strict=True))
        if not in_order:
            raise InternalConsistencyError(f"the arcs leaving a critical line are not in "
                                           f"order on x = {c}")
        return along

    def _rise_sign(self, start: Preimage, sample: Preimage) -> int:
        """The sign of y(sample) - y(start) for an arc's left end and its sample: the arc
        is strictly y-monotone in its open strip and continuous at its end, so this is its
        ``y_direction`` (decided on the balls the sorts computed; no slope needed)."""
        exact = [self.envelope.exact_point(pair) for pair in (sample, start)]
        if exact[0] is not None and exact[1] is not None:
            if exact[0][1] == exact[1][1]:
                raise InternalConsistencyError("an arc's sample has the y of its left end")
            return 1 if exact[0][1] > exact[1][1] else -1
        return certified_sign(
            lambda bits: (self.envelope.point_ball(sample, bits)[1]
                          - self.envelope.point_ball(start, bits)[1]),
            self.envelope.prec_cap,
            InternalConsistencyError("an arc's sample has the y of its left end"))

    @staticmethod
    def _rotation_system(vertices: dict[tuple, Vertex], arcs: list[Arc]) -> Ring:
        """The rotation system of G (not checked here: :attr:`framed_rotation` checks G
        with the window's frame, which certifies G too).

        Around a vertex, counter-clockwise from straight down: right-going arcs bottom to
        top, then left-going arcs top to bottom (on a side of the window too: the arcs
        enter the window, all on one side of the side's line; see
        :meth:`_framed_ring`). A sample vertex has its right end at 0°, its left at 180°.
        """
        starts: dict[tuple, list[tuple]] = {}
        ends: dict[tuple, list[tuple]] = {}
        rings: dict[tuple, list[tuple]] = {}
        for arc in arcs:  # strip order within a strip is bottom to top
            starts.setdefault(arc.left, []).append(arc.sample)
            ends.setdefault(arc.right, []).append(arc.sample)
            rings[arc.sample] = [arc.right, arc.left]
        for vid in vertices:
            if vid[0] == "p":
                rings[vid] = starts.get(vid, []) + list(reversed(ends.get(vid, [])))
        return {vid: rings.get(vid, []) for vid in vertices}

    def _framed_ring(self, point: CharacteristicPoint | None, right: list[tuple],
                     left: list[tuple], frame: list[tuple[float, tuple]]) -> list[tuple]:
        """A vertex's ring in G with the window's frame edges at their angles (down -90°,
        right 0°, up 90°, left 180° for an unturned window): the ``right``-going arcs
        (bottom to top) and the ``left``-going ones (top to bottom) at placeholder angles
        that keep their certified orders. Arcs leave a point of a side at angle φ on the
        upper chain downwards (angles in (-90°, φ) and (180° + φ, 270°)), and one on the
        lower chain upwards."""
        (lo_r, hi_r), (lo_l, hi_l) = self._arc_angles(point)
        angles = [(lo_r + (hi_r - lo_r) * (k + 1) / (len(right) + 1), w)
                  for k, w in enumerate(right)]
        angles += [(lo_l + (hi_l - lo_l) * (k + 1) / (len(left) + 1), w)
                   for k, w in enumerate(left)]
        return _counter_clockwise(angles + frame)

    def _arc_angles(self, point: CharacteristicPoint | None
                    ) -> tuple[tuple[float, float], tuple[float, float]]:
        """The placeholder angle ranges of the right- and left-going arcs at a point: all
        of either half-plane, or for a point on a side at angle φ (in (-90°, 90°]) the
        parts inside the window (see :meth:`_framed_ring`)."""
        window = self.envelope.window
        side = point.side if point is not None else None
        chain = window.chain_of(side) if side is not None else None
        if side is None or chain is None:
            return (-90.0, 90.0), (90.0, 270.0)
        phi = window.angle(side)
        phi = phi - 180.0 if phi > 90.0 else phi + 180.0 if phi <= -90.0 else phi
        if chain == "upper":
            return (-90.0, phi), (180.0 + phi, 270.0)
        return (phi, 90.0), (90.0, 180.0 + phi)

    @cached_property
    def corner_lines(self) -> dict[str, int]:
        """The index of the critical line through each corner of the window."""
        return {name: next(i for i, line in enumerate(self.lines) if line == x)
                for name, (x, _) in self.envelope.window.corners.items()}

    def _frame_edges(self, vertices: dict[tuple, Vertex]) -> dict[tuple, list]:
        """The window's sides as graph edges: corners plus the points of Γ on each side,
        consecutive ones joined; returns the (angle, neighbour) entries per vertex, adds
        the corner vertices and sets :attr:`frame_chains`."""
        window = self.envelope.window
        corners = {}
        for name, (x, y) in window.corners.items():
            cid = ("c", name)
            corners[name] = cid
            vertices[cid] = Vertex(cid, "corner", arb(x), arb(y), [])
        on_side: dict[str, list[tuple]] = {side: [] for side in SIDES}
        for vid, vertex in vertices.items():
            if vid[0] == "p" and vertex.point is not None and vertex.point.side is not None:
                on_side[vertex.point.side].append(vid)
        ring: dict[tuple, list] = {}
        parts: dict[str, list[list[tuple]]] = {"lower": [], "upper": []}
        for side, (first, second) in SIDES.items():
            x0, x1 = window.corners[first][0], window.corners[second][0]
            # Along a side, its points are in the order of their lines (of y on a
            # vertical side), reversed when the side runs leftwards.
            points = sorted(on_side[side], key=lambda v: (v[1], v[2]), reverse=x1 < x0)
            chain = [corners[first], *points, corners[second]]
            forward = window.angle(side)
            for a, b in itertools.pairwise(chain):
                ring.setdefault(a, []).append((forward, b))
                ring.setdefault(b, []).append((forward + 180.0, a))
            part = window.chain_of(side)
            if part is not None:
                parts[part].append(chain if x0 < x1 else chain[::-1])
        for part, chains in parts.items():
            chains.sort(key=lambda chain: self.corner_lines[chain[0][1]])
            self.frame_chains[part] = [chains[0][0]] + [v for c in chains for v in c[1:]]
        return ring

    # -- public views --------------------------------------------------------------------

    @property
    def vertices(self) -> dict[tuple, Vertex]:
        """All vertices by id (of the graph :attr:`rotation_system` certifies)."""
        self._framed  # noqa: B018 (certifies the graph)
        return self._built[0]

    @property
    def arcs(self) -> list[Arc]:
        """The monotone arcs (each is two graph edges through its sample vertex; of the
        graph :attr:`rotation_system` certifies)."""
        self._framed  # noqa: B018 (certifies the graph)
        return self._built[1]

    @property
    def rotation_system(self) -> Ring:
        """The rotation system of G: each vertex's neighbours counter-clockwise (vertices
        in the order of :attr:`vertices`), certified planar: :func:`check_planar` checks
        it with the window's frame (:attr:`framed_rotation`), and a rotation system that
        is planar stays planar when edges and vertices are removed."""
        self._framed  # noqa: B018 (certifies the rotation system)
        return self._built[2]

    def graph(self) -> nx.PlanarEmbedding:
        """The graph G with its planar embedding; node attribute ``vertex`` (networkx is
        imported here, for the user: the sweep itself runs on :attr:`rotation_system`)."""
        return self._graph

    @cached_property
    def _graph(self) -> nx.PlanarEmbedding:
        return _planar_embedding(self.vertices, self.rotation_system)

    @property
    def framed_rotation(self) -> tuple[dict[tuple, Vertex], Ring]:
        """G plus the window's frame (corners and side segments): the arrangement whose
        faces inside R carry a covering degree. Returns (vertices, rotation system); the
        window's boundary is then in :attr:`frame_chains`."""
        return self._framed[0], self._framed[1]

    @property
    def framed_face_cycles(self) -> list[list[tuple]]:
        """The face cycles of :attr:`framed_rotation` (:func:`left_face_cycles`), as its
        planarity check counted them."""
        return self._framed[2]

    @cached_property
    def _framed(self) -> tuple[dict[tuple, Vertex], Ring, list[list[tuple]]]:
        with gc_paused():  # a copy of G's millions of entries
            return self._with_frame()

    def _with_frame(self) -> tuple[dict[tuple, Vertex], Ring, list[list[tuple]]]:
        built, arcs, rings = self._built
        vertices = dict(built)
        frame = self._frame_edges(vertices)  # adds the corners to the vertices
        right: dict[tuple, list[tuple]] = {vid: [] for vid in frame}
        left: dict[tuple, list[tuple]] = {vid: [] for vid in frame}
        for arc in arcs:  # bottom to top in each strip
            if arc.left in right:
                right[arc.left].append(arc.sample)
            if arc.right in left:
                left[arc.right].append(arc.sample)
        system = dict(rings)
        for vid, edges in frame.items():
            ring = self._framed_ring(vertices[vid].point, right[vid], left[vid][::-1], edges)
            # Without its frame edges the ring is G's: the check of the framed system
            # then certifies G's too (removing edges keeps a rotation system planar).
            if [w for w in ring if w[0] == "s"] != rings.get(vid, []):
                raise InternalConsistencyError("the window's frame reorders the arcs at a "
                                               "point of its side")
            system[vid] = ring
        system = {vid: system[vid] for vid in vertices}  # in the order of the vertices
        return vertices, system, check_planar(system)

    @cached_property
    def framed(self) -> tuple[dict[tuple, Vertex], nx.PlanarEmbedding]:
        """:attr:`framed_rotation` with its rotation system as a networkx
        ``PlanarEmbedding`` (node attribute ``vertex``)."""
        vertices, system = self.framed_rotation
        return vertices, _planar_embedding(vertices, system)

    @cached_property
    def faces(self) -> list[list[tuple]]:
        """Faces of the embedding (vertex cycles, each face on the right of its walk, as
        networkx's ``PlanarEmbedding.traverse_face``); the outer faces of the components are
        merged into one unbounded face by Euler's formula (see :attr:`face_count`)."""
        return [[v for v, _ in cycle]
                for cycle in left_face_cycles(self.rotation_system, right=True)]

    @property
    def face_count(self) -> int:
        """Faces of G in the plane: V - E + F = 1 + C (C components, isolated points
        included)."""
        system = self.rotation_system
        v, e = len(system), sum(len(ws) for ws in system.values()) // 2
        c = len(set(_HalfEdges.of(system).components()))
        f = 1 + c - v + e
        isolated = sum(1 for ws in system.values() if not ws)
        # Per component with edges, the traversal finds E_i - V_i + 2 faces, one outer each.
        if len(self.faces) - (c - isolated) + 1 != f:
            raise InternalConsistencyError("Euler's formula fails on the sweep graph")
        return f


def _counter_clockwise(angles: list[tuple[float, tuple]]) -> list[tuple]:
    """Neighbours at (placeholder) angles in [-90°, 270°), counter-clockwise from
    straight down."""
    return [w for _, w in sorted(angles, key=lambda aw: (aw[0] + 90.0) % 360.0)]


def _exact_order(a: tuple[fmpq, fmpq], b: tuple[fmpq, fmpq], direction: int) -> int:
    """The order of two branches leaving one point to the right (``direction`` 1) or
    left (-1) from their exact (slope, d²y/dx²): see :meth:`Sweep._ordered`."""
    if a[0] != b[0]:
        return -direction if a[0] < b[0] else direction
    if a[1] != b[1]:
        return -1 if a[1] < b[1] else 1
    raise NonGenericError("two branches of the envelope leave a point with the same tangent "
                          "and curvature")


def sorted_by_balls(items: list[_Item], key: Callable[[_Item, int], arb],
                    prec_cap: int = DEFAULT_PREC_CAP) -> list[_Item]:
    """Sort items by certified comparison of the balls ``key(item, bits)`` (the values
    are distinct; precision doubles until each compared pair separates, up to
    ``prec_cap``)."""

    def cmp(a: _Item, b: _Item) -> int:
        for bits in precision_ladder(prec_cap):
            ka, kb = key(a, bits), key(b, bits)
            if ka < kb:
                return -1
            if ka > kb:
                return 1
        raise NonGenericError("two points of the envelope cannot be ordered")

    return sorted(items, key=functools.cmp_to_key(cmp))


def rotation(emb: nx.PlanarEmbedding) -> Ring:
    """Each vertex's neighbours in counter-clockwise order (the sweep's convention) in a
    networkx embedding: :attr:`Sweep.rotation_system` for :meth:`Sweep.graph`."""
    return {v: list(reversed(list(emb.neighbors_cw_order(v)))) for v in emb.nodes}


def _planar_embedding(vertices: dict[tuple, Vertex], system: Ring) -> nx.PlanarEmbedding:
    """A rotation system as a networkx ``PlanarEmbedding`` (node attribute ``vertex``)."""
    import networkx as nx

    emb = nx.PlanarEmbedding()
    for vid, vertex in vertices.items():
        emb.add_node(vid, vertex=vertex)
    for vid, ws in system.items():
        for k, w in enumerate(ws):  # each one counter-clockwise from the one before
            emb.add_half_edge(vid, w, cw=ws[k - 1] if k else None)
    return emb


class UnionFind(Generic[_Key]):
    """Disjoint sets of hashable items: ``find[x]`` is the representative of x's set (x
    joins as a set of its own when new), ``union(a, b)`` joins two sets (union by size,
    path halving).

    Written here rather than taken from ``networkx.utils.UnionFind`` (the same two
    operations) so that the sweep, the degrees and the regions never import networkx,
    about 0.2 s of every run's start-up.

    >>> find = UnionFind(range(4))
    >>> find.union(0, 2); find.union(3, 2)
    >>> find[3] == find[0], find[1] == find[0]
    (True, False)
    """

    def __init__(self, items: Iterable[_Key] = ()):
        self._parent: dict[_Key, _Key] = {x: x for x in items}
        self._size = dict.fromkeys(self._parent, 1)

    def __getitem__(self, x: _Key) -> _Key:
        parent = self._parent
        if x not in parent:
            parent[x], self._size[x] = x, 1
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    def union(self, a: _Key, b: _Key) -> None:
        ra, rb = self[a], self[b]
        if ra == rb:
            return
        if self._size[ra] < self._size[rb]:
            ra, rb = rb, ra
        self._parent[rb] = ra
        self._size[ra] += self._size[rb]


@dataclass(frozen=True)
class _HalfEdges:
    """A rotation system's half-edges numbered vertex by vertex (the k-th neighbour of the
    i-th vertex is half-edge ``start[i] + k``), with each one's head and twin: the face
    walks and the twin check run on integers, not on the vertices' tuple ids (a sweep
    graph has millions of half-edges)."""

    vertices: list[tuple]
    start: list[int]
    head: list[int]
    twin: list[int]

    @classmethod
    def of(cls, ring: Ring) -> _HalfEdges:
        """Raises KeyError for a neighbour that is not a vertex and ValueError for a
        half-edge without its twin (:func:`check_planar` names them)."""
        vertices = list(ring)
        number = {v: i for i, v in enumerate(vertices)}
        start: list[int] = []
        head: list[int] = []
        for ws in ring.values():
            start.append(len(head))
            head += [number[w] for w in ws]
        start.append(len(head))
        neighbours = [head[start[i]:start[i + 1]] for i in range(len(vertices))]
        twin = [start[b] + neighbours[b].index(a)
                for a in range(len(vertices)) for b in neighbours[a]]
        return cls(vertices, start, head, twin)

    def tail(self, h: int) -> int:
        return self.head[self.twin[h]]

    def pair(self, h: int) -> tuple[tuple, tuple]:
        """Half-edge h as (tail, head) vertex ids."""
        return self.vertices[self.tail(h)], self.vertices[self.head[h]]

    def components(self) -> list[int]:
        """Each vertex's connected component, as the number of its first vertex."""
        start, head = self.start, self.head
        label = [-1] * len(self.vertices)
        for first in range(len(label)):
            if label[first] >= 0:
                continue
            label[first], stack = first, [first]
            while stack:
                a = stack.pop()
                for b in head[start[a]:start[a + 1]]:
                    if label[b] < 0:
                        label[b] = first
                        stack.append(b)
        return label

    def face_cycles(self, right: bool = False) -> list[list[int]]:
        """The face cycles as half-edge numbers (see :func:`left_face_cycles`)."""
        step = 1 if right else -1
        start, head, twin = self.start, self.head, self.twin
        seen = bytearray(len(head))
        cycles = []
        for first in range(len(head)):
            if seen[first]:
                continue
            cycle = []
            h = first
            while not seen[h]:
                seen[h] = 1
                cycle.append(h)
                b = head[h]
                lo, degree = start[b], start[b + 1] - start[b]
                h = lo + (twin[h] - lo + step) % degree
            cycles.append(cycle)
        return cycles


def check_planar(system: Ring) -> list[list[tuple]]:
    """Certify a rotation system as a planar embedding, exactly (what networkx's
    ``PlanarEmbedding.check_structure`` checks, written here as the sweep needs no other
    part of networkx): no neighbour twice around a vertex, every half-edge with its twin,
    and Euler's formula V − E + F = 2 for the face cycles of every connected component with
    edges (a rotation system of genus 0). Returns the face cycles it counted
    (:func:`left_face_cycles`); raises :class:`InternalConsistencyError`.

    >>> len(check_planar({0: [1, 3], 1: [2, 0], 2: [3, 1], 3: [0, 2]}))
    2
    >>> try:
    ...     check_planar({0: [1], 1: []})
    ... except InternalConsistencyError as exc:
    ...     print(exc)
    the sweep's rotation system is not planar: the half-edge (0, 1) has no twin
    """

    def fail(why: str) -> InternalConsistencyError:
        return InternalConsistencyError(f"the sweep's rotation system is not planar: {why}")

    try:
        edges = _HalfEdges.of(system)
    except (KeyError, ValueError):
        v, w = next((v, w) for v, ws in system.items() for w in ws
                    if v not in system.get(w, ()))
        raise fail(f"the half-edge {(v, w)} has no twin") from None
    start, head, component = edges.start, edges.head, edges.components()
    twice: dict[int, int] = {}  # 2(V - E + F) per component with edges
    for i in range(len(edges.vertices)):
        around = head[start[i]:start[i + 1]]
        if len(set(around)) != len(around):
            raise fail(f"a neighbour appears twice around {edges.vertices[i]}")
        if around:  # a vertex, half its half-edges
            twice[component[i]] = twice.get(component[i], 0) + 2 - len(around)
    faces = edges.face_cycles()
    for cycle in faces:
        twice[component[edges.head[cycle[0]]]] += 2
    if any(count != 4 for count in twice.values()):
        raise fail("Euler's formula fails on a component")
    return [[edges.pair(h) for h in cycle] for cycle in faces]


def left_face_cycles(ring: Ring, right: bool = False) -> list[list[tuple]]:
    """The face cycles of a rotation system, each as its half-edges (v, w) with the face on
    their left: at w the walk goes on to the neighbour clockwise from v (with ``right``,
    the faces on their right: counter-clockwise from v). The cycles start at the
    half-edges in the order of ``ring``.

    >>> square = {0: [1, 3], 1: [2, 0], 2: [3, 1], 3: [0, 2]}  # counter-clockwise rings
    >>> sorted(len(c) for c in left_face_cycles(square))
    [4, 4]
    """
    edges = _HalfEdges.of(ring)
    return [[edges.pair(h) for h in cycle] for cycle in edges.face_cycles(right)]
