"""The exact fast paths of polygon sums (issue 29, items 2 and 3): straight pieces in
closed form (envelope/segments.py), the face test that stops at the first pair
(degree.is_covered), and the collector's pause (limits.gc_paused). Each against the
general certified path or an independent count."""

from __future__ import annotations

import contextlib
import gc
import itertools
import threading
from unittest import mock

import pytest
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from minkowski_exact import minkowski_sum
from minkowski_exact.algebra.real_algebraic import RealAlgebraic
from minkowski_exact.curves import PiecewiseCurve
from minkowski_exact.degree import degree_at, is_covered
from minkowski_exact.envelope.coincidence import Coincidence
from minkowski_exact.errors import OnEnvelopeError
from minkowski_exact.limits import gc_paused
from tests.random_shapes import polygon_pairs
from tests.test_polygons import pair_count


def _filled(a, b):
    return minkowski_sum(PiecewiseCurve.polygon(a), PiecewiseCurve.polygon(b), filled=True)


def _lines(env, count: int) -> list[fmpq]:
    """Rational vertical lines through the window, some through the pieces' ends."""
    x0, x1 = env.window.x_range
    return [x0 + (x1 - x0) * fmpq(k, count + 1) for k in range(1, count + 1)]


@settings(max_examples=15, deadline=None)
@given(polygon_pairs())
def test_straight_pieces_on_rational_lines_are_the_general_solvers_points(pair):
    """On rational lines, a straight piece's closed form gives the very pairs the
    certified solver finds for the piece's system {x(u, v) = c, J = 0}: the same
    parameters, and exact points equal to the map at them."""
    _, a, b = pair
    env = _filled(a, b).envelope
    fibers, pieces = env.fibers, env.pieces
    straight = [(ca, cb) for ca, cb in pieces.pieces if env.geometry.straight(ca, cb)]
    assert straight, "a polygon sum's pieces are straight"
    for c in _lines(env, 7):
        for ca, cb in straight:
            nx, ny, den = pieces.map(ca, cb)
            general = env.solver.solve(nx * c.q - den * c.p, pieces.jacobian(ca, cb), ca, cb)
            fast = fibers.straight_on_line(ca, cb, c)
            assert fast is not None
            assert [(p.u, p.v) for p in fast] == [(p.u, p.v) for p in general]
            for p in fast:
                u, v = p.u.as_rational(), p.v.as_rational()
                x, y, d = (_value(e, u, v) for e in (nx, ny, den))
                assert env.exact_point(p) == (x / d, y / d)


def _value(p, u: fmpq, v: fmpq) -> fmpq:
    """A polynomial of the ring (x, y, u, v) free of x and y at rational u and v."""
    total = fmpq(0)
    for (ex, ey, eu, ev), c in zip(p.monoms(), p.coeffs(), strict=True):
        assert ex == ey == 0
        total += fmpq(int(c)) * u**eu * v**ev
    return total


def test_the_exact_sweep_of_a_polygon_sum_has_the_general_ones_arcs():
    """With the closed forms and the exact orders, the sweep of a random simple pair
    puts on each rational sample line its pieces' points in increasing y: as many arcs
    as the general solver finds points of the kept pieces there, at the same heights
    (the sweep takes them along the segments leaving the strip's left line,
    ``Sweep._samples``, with no fiber of the sample line: this recounts them)."""
    from benchmarks.polygon_sums import random_simple

    s = _filled(random_simple(12, 7, 40), random_simple(6, 8, 20))
    sw, env = s.sweep, s.sweep.envelope
    for i, c in enumerate(sw.strip_x):
        ys = [env.exact_point(a.sample_pair)[1] for a in sw.arcs if a.strip == i]
        general = []
        for ca, cb in env.pieces.pieces:
            nx, ny, den = env.pieces.map(ca, cb)
            for p in env.solver.solve(nx * c.q - den * c.p, env.pieces.jacobian(ca, cb),
                                      ca, cb):
                if env.in_window(p, "x") and env.geometry.can_bound_filled_sum(p):
                    u, v = p.u.as_rational(), p.v.as_rational()
                    general.append(_value(ny, u, v) / _value(den, u, v))
        assert ys == sorted(general) and len(set(ys)) == len(ys)


@settings(max_examples=15, deadline=None)
@given(polygon_pairs())
def test_a_segment_sweeps_lines_without_fibers_have_the_fibers_points(pair):
    """On the critical lines a polygon sum's sweep takes from the arcs arriving from the
    left and the segments starting there (``Sweep._continued``, no fiber solved), the
    points and their pairs are the line's fiber's: the same exact points, each with the
    same pairs (the same pieces and parameters). Every interior line without border
    points is taken so."""
    _, a, b = pair
    sw = _filled(a, b).sweep
    env = sw.envelope
    taken = []
    original = sw._continued

    def recorded(i, line, arriving):
        groups = original(i, line, arriving)
        taken.append((i, line, groups))
        return groups

    with mock.patch.object(sw, "_continued", recorded):
        sw.arcs  # noqa: B018 (builds the graph)
    inner = [i for i in range(1, len(sw.lines) - 1)
             if not any(r.side for r in sw._records_on.get(i, []))]
    assert [i for i, _, _ in taken] == inner
    for _, line, groups in taken:
        assert groups is not None, "every piece of a polygon sum is a segment"
        fiber = [g for g in env.fiber_at(line).points if env.in_window(g[0])]

        def key(group):
            return (env.exact_point(group[0]),
                    sorted((id(p.chart_a), id(p.chart_b), str(p.u), str(p.v)) for p in group))

        assert sorted(map(key, groups)) == sorted(map(key, fiber))


@pytest.mark.parametrize("filled", [True, False])
def test_a_window_cutting_a_segment_sweep_gives_the_fibers_graph(filled):
    """A window through a random pair's sum (its sides cut arcs: border points on their
    own lines, which take the fiber) gives the same graph with and without the lines
    taken from their left neighbours: the same vertices and arcs, and the same faces
    (degrees, or the region test of each face)."""
    from benchmarks.polygon_sums import random_simple

    a, b = random_simple(12, 7, 40), random_simple(6, 8, 20)
    window = ("7/3", "101/3", "5/2", "61/2")

    def graph(continued: bool):
        s = minkowski_sum(PiecewiseCurve.polygon(a), PiecewiseCurve.polygon(b),
                          window=window, filled=filled)
        with contextlib.ExitStack() as stack:
            if not continued:
                stack.enter_context(mock.patch.object(type(s.sweep), "_continued",
                                                      lambda *args: None))
            sw, faces = s.sweep, s.faces()
            vertices = sorted((str(v.x.mid()), str(v.y.mid()), v.kind)
                              for v in sw.vertices.values())
            arcs = [(arc.left, arc.right, str(arc.sample_pair.u), str(arc.sample_pair.v))
                    for arc in sw.arcs]
            return vertices, arcs, [(f.degree, f.sample) for f in faces], s.region(1e-9).area

    with_lines, without = graph(True), graph(False)
    assert with_lines == without
    assert any(v[2] == "border" for v in with_lines[0]), "the window cuts arcs"


@settings(max_examples=10, deadline=None)
@given(polygon_pairs())
def test_two_segments_at_one_point_cross_as_the_pair_systems_jacobian_says(pair):
    """The closed form of the coincidence test (two segments at one exact point are a
    regular pair iff their directions cross) decides as the pair system's exact
    Jacobian does, on every pair of pairs at one point of a critical line (joints of
    consecutive pieces, self-intersections), and the partition of an all-exact fiber
    point by point is the general one's."""
    _, a, b = pair
    s = _filled(a, b)
    env = s.sweep.envelope
    proof = env.fibers.coincidence
    at_points = [group for line in s.sweep.lines
                 for group in env.fiber_at(line).points if len(group) > 1]
    assert at_points, "a polygon sum's pieces meet end to end"
    general = Coincidence(_NoClosedForms(env.geometry), env.window)
    for group in at_points:
        for p, q in itertools.combinations(group, 2):
            assert proof._regular_at(p, q) == general._regular_at(p, q)
    for line in s.sweep.lines:
        pres = [pre for group in env.fiber_at(line).points for pre in group]
        roots = env.lines.sorted_line_roots
        assert ([[id(p) for p in g] for g in proof.groups(pres, line, roots)]
                == [[id(p) for p in g] for g in proof._partition(pres, line, roots)])


@settings(max_examples=10, deadline=None)
@given(polygon_pairs())
def test_the_side_a_straight_piece_leaves_its_end_is_the_flows(pair):
    """Where a straight piece's pair is at an end of its range (x at an end of the
    piece's x-span), the side it goes on is the one the general path finds from the
    flow along J = 0 (no closed form of the piece at all), on every pair of every
    critical line; inside the range both say None."""
    _, a, b = pair
    s = _filled(a, b)
    env = s.sweep.envelope
    pres = [p for line in s.sweep.lines for g in env.fiber_at(line).points for p in g]
    geometry = env.geometry
    fast = [geometry.range_end_side(p) for p in pres]
    assert any(side is not None for side in fast), "pieces end on critical lines"
    with mock.patch.object(geometry, "straight", lambda ca, cb: None):
        assert [geometry.range_end_side(p) for p in pres] == fast


class _NoClosedForms:
    """A geometry whose pieces are none of them straight: the general path."""

    def __init__(self, geometry):
        self._geometry = geometry

    def straight(self, ca, cb):
        return None

    def __getattr__(self, name):
        return getattr(self._geometry, name)


@settings(max_examples=10, deadline=None)
@given(polygon_pairs(), st.lists(st.tuples(st.fractions(-40, 40, max_denominator=7),
                                           st.fractions(-40, 40, max_denominator=7)),
                                 min_size=4, max_size=8))
def test_is_covered_is_an_exact_pair_count_above_zero(pair, points):
    """is_covered(z) (the first chart pair with a pair mapped to z) agrees with an
    independent count of the edge pairs a + b = z (test_polygons.pair_count) and with
    degree_at > 0 wherever that is defined."""
    _, a, b = pair
    s = _filled(a, b)
    env = s.counting  # in the sweep's frame (turned for axis-parallel edges)
    for z in points:
        count = pair_count(a, b, z)
        turned = s.frame.turn_point((fmpq(z[0].numerator, z[0].denominator),
                                     fmpq(z[1].numerator, z[1].denominator)))
        try:
            covered = is_covered(env, turned)
        except OnEnvelopeError:
            continue
        assert covered == (count > 0)
        with contextlib.suppress(OnEnvelopeError):  # on Γ no count, a covering
            assert covered == (degree_at(env, turned) > 0)


@settings(max_examples=10, deadline=None)
@given(polygon_pairs(), st.lists(st.tuples(st.fractions(-40, 40, max_denominator=5),
                                           st.fractions(-40, 40, max_denominator=5)),
                                 min_size=4, max_size=8))
def test_two_segments_map_to_a_point_by_cramers_rule_as_the_solver_finds(pair, points):
    """Envelope.maps_to (a chart pair of two edges: the one (u, v) with a(u) + b(v) = z,
    exactly, in closed ranges) against the certified solver's pairs of the same chart
    pair, at random points and at the parallelograms' corners (both ranges' ends)."""
    from minkowski_exact.degree import _pairs_at
    from minkowski_exact.errors import NonGenericError

    _, a, b = pair
    env = _filled(a, b).counting
    decided = 0
    for ca, cb in env.chart_pairs:
        affine = env.geometry.affine(ca, cb)
        assert affine is not None, "two edges sum to a parallelogram"
        corner = tuple(o + du for o, du in zip(affine.origin, affine.du, strict=True))
        for z in [corner, *((fmpq(x.numerator, x.denominator), fmpq(y.numerator, y.denominator))
                            for x, y in points)]:
            exact = env.maps_to(ca, cb, z)
            if exact is None:  # parallel edges: a segment, the solver's (or refused)
                continue
            try:
                general = bool(_pairs_at(env, ca, cb, *z))
            except NonGenericError:
                continue
            assert exact == general
            decided += exact
    assert decided > 0


def test_gc_paused_nests_and_restores_the_collector_across_threads():
    enabled = gc.isenabled()
    gc.enable()
    try:
        entered, leave = threading.Event(), threading.Event()

        def worker():
            with gc_paused():
                entered.set()
                leave.wait(timeout=60)

        thread = threading.Thread(target=worker)
        with gc_paused():
            thread.start()
            assert entered.wait(timeout=60)
            with gc_paused():
                assert not gc.isenabled()
        assert not gc.isenabled()  # the worker's block is still open
        leave.set()
        thread.join(timeout=60)
        assert gc.isenabled()
        gc.disable()
        with gc_paused():
            pass
        assert not gc.isenabled()  # a collector the caller turned off stays off
    finally:
        (gc.enable if enabled else gc.disable)()


def test_gc_paused_leaves_what_the_block_made_in_the_oldest_generation():
    """At the outermost block's end the objects made inside join the oldest generation
    (a young collection would walk them all), and a caller's own frozen objects stay
    frozen."""
    enabled = gc.isenabled()
    gc.enable()
    try:
        with gc_paused():
            made = [[k] for k in range(1000)]
        young = {id(o) for o in gc.get_objects(generation=0)}
        oldest = {id(o) for o in gc.get_objects(generation=2)}
        assert id(made) not in young and id(made) in oldest
        gc.freeze()  # a caller's own freeze
        try:
            frozen = gc.get_freeze_count()
            with gc_paused():
                pass
            assert gc.get_freeze_count() == frozen > 0
        finally:
            gc.unfreeze()
    finally:
        (gc.enable if enabled else gc.disable)()


def test_gc_paused_collects_at_an_inner_end_once_the_pause_lasted_max_pause_s(monkeypatch):
    """Overlapping blocks (of a batch's threads) may keep the collector off for good: an
    inner block's end collects once the pause has lasted MAX_PAUSE_S (here −1 s: at
    once, whatever the clock's resolution), and the outermost end turns the collector on
    again."""
    import minkowski_exact.limits as limits

    monkeypatch.setattr(limits, "MAX_PAUSE_S", -1.0)
    collections = []
    monkeypatch.setattr(gc, "collect", lambda *args: collections.append(args) or 0)
    enabled = gc.isenabled()
    gc.enable()
    try:
        with gc_paused():
            with gc_paused():
                pass
            assert collections and not gc.isenabled()
        assert gc.isenabled()
    finally:
        (gc.enable if enabled else gc.disable)()


@settings(max_examples=15, deadline=None)
@given(polygon_pairs())
def test_a_polygon_sums_straight_arcs_are_the_floats_of_their_exact_points(pair):
    """The polyline of a straight arc between exact rational vertices is the floats of its
    two ends and its sample point (approximate._ArcApproximator._exact_segment): the same
    points as the general path's float midpoints of their enclosures, within a bound no
    larger than that path's, and the float rounding of those exact points."""
    from minkowski_exact.approximate import _ArcApproximator, approximate_arc

    _, a, b = pair
    s = _filled(a, b)
    sweep = s.sweep
    tol = 1e-9
    for arc in s.boundary():
        fast = approximate_arc(sweep, arc, tol)
        with mock.patch.object(_ArcApproximator, "_exact_segment", lambda self: None):
            general = approximate_arc(sweep, arc, tol)
        assert fast.points == general.points and fast.sample_index == general.sample_index
        assert fast.bound <= general.bound <= tol
        scale = max(abs(c) for p in fast.points for c in p)
        assert fast.bound <= scale * 2.0**-49


def _crossing_records(env) -> set:
    """The self-intersections found, as (exact points, pairs) each, a pair as its piece's
    place among the pieces and its parameters."""
    place = {(id(ca), id(cb)): k for k, (ca, cb) in enumerate(env.pieces.pieces)}
    return {(frozenset(env.geometry.exact_point(p) for p in f.preimages),
             frozenset((place[id(p.chart_a), id(p.chart_b)], p.u.as_rational(),
                        p.v.as_rational()) for p in f.preimages))
            for f in env._self_intersections}


@settings(max_examples=25, deadline=None)
@given(polygon_pairs())
def test_a_segment_sweeps_crossings_are_the_candidate_lines_self_intersections(pair):
    """The self-intersections of a polygon sum by Cramer's rule on its segments
    (Fibers.segment_crossings) are those the candidate lines' fibers find: the same points
    with the same pairs, and the same merged characteristic points."""
    from minkowski_exact.envelope.fibers import Fibers

    _, a, b = pair
    fast = _filled(a, b).envelope
    general = _filled(a, b).envelope
    with mock.patch.object(Fibers, "segment_crossings", lambda self: None):
        expected = _crossing_records(general)
        expected_points = [(p.kind, p.also, p.x_exact, len(p.preimages))
                           for p in general.characteristic_points()]
    assert _crossing_records(fast) == expected
    assert [(p.kind, p.also, p.x_exact, len(p.preimages))
            for p in fast.characteristic_points()] == expected_points


@settings(max_examples=15, deadline=None)
@given(polygon_pairs())
def test_a_segment_sweeps_fibers_are_the_general_ones(pair):
    """On the sweep's critical lines and on rational lines between them, a segment
    sweep's fiber in closed form (Fibers._segment_fiber) groups the very pairs the
    general method finds into the same points (its candidate lines never made)."""
    from minkowski_exact.envelope.fibers import Fibers

    def points(fiber) -> set:
        place = {(id(ca), id(cb)): k for k, (ca, cb) in enumerate(env.pieces.pieces)}
        return {frozenset((place[id(p.chart_a), id(p.chart_b)], p.u.as_rational(),
                           p.v.as_rational()) for p in group) for group in fiber.points}

    _, a, b = pair
    s = _filled(a, b)
    env = s.envelope
    lines = s.sweep.lines
    xs = [*lines, *(RealAlgebraic.from_rational(c) for c in s.sweep.strip_x)]
    fast = [points(env.fiber_at(x)) for x in xs]
    assert "factors" not in env.lines.__dict__, "no candidate lines made"
    with mock.patch.object(Fibers, "_segment_fiber", lambda self, c: None):
        assert fast == [points(env.fiber_at(x)) for x in xs]
