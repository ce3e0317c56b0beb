"""The segments of a filled polygon sum proven inside it, and the parts of others, left
out of the arrangement (:mod:`minkowski_exact.envelope.interior`, issue 29). Against the
sum without the filter: a dropped segment or part meets no boundary arc of it (exactly)
and its points are in the region; the regions are the same; and the filter drops most of
a random pair's pieces and most of a knife's arcs."""

from __future__ import annotations

import contextlib
import sys
from unittest import mock

import pytest
from flint import fmpq
from hypothesis import given, settings

from minkowski_exact import minkowski_sum
from minkowski_exact.curves import PiecewiseCurve, Shape
from minkowski_exact.degree import is_covered
from minkowski_exact.envelope.collinear import copy_ends
from minkowski_exact.envelope.interior import Interior, Kept
from minkowski_exact.errors import OnEnvelopeError
from minkowski_exact.regions import open_segment_meets
from tests.random_shapes import polygon_pairs


def _sum(a, b, filtered: bool, rule: str = "nonzero"):
    """The filled sum with or without the interior filter (whole segments and trimmed
    parts), and its region (computed at once)."""
    with contextlib.ExitStack() as stack:
        if not filtered:
            stack.enter_context(mock.patch.object(
                Interior, "kept", lambda self, segments: [Kept.WHOLE] * len(segments)))
        s = minkowski_sum(a, b, filled=True, fill_rule=rule)
        return s, s.region(1e-9)


def _span(segment, part) -> tuple | None:
    """Where a segment ``part`` lies on ``segment`` from P to Q: (t₀, t₁) of its ends
    P + t·(Q − P), exactly, or None when it is not on it."""
    (px, py), (qx, qy) = segment
    dx, dy = qx - px, qy - py
    if any((x - px) * dy - (y - py) * dx != 0 for x, y in part):
        return None
    ts = sorted(((x - px) * dx + (y - py) * dy) / (dx * dx + dy * dy) for x, y in part)
    return (ts[0], ts[1]) if ts[0] >= 0 and ts[1] <= 1 else None


def _dropped(s) -> list:
    """The parts of the straight copies the filter left out of ``s``'s pieces, whole
    segments and trimmed ends, in the user's frame (the sweep's may be turned): what of
    each copy's segment no kept copy covers."""
    pieces = s.envelope.pieces
    kept = [seg for piece in pieces.end_copies if (seg := copy_ends(piece)) is not None]
    out = []
    for piece in pieces._straight.pieces:
        segment = copy_ends(piece)
        if segment is None:
            continue
        spans = sorted(span for part in kept if (span := _span(segment, part)) is not None)
        at = fmpq(0)
        for lo, hi in [*spans, (fmpq(1), fmpq(1))]:
            if lo > at:
                out.append(Kept(at, lo).of(segment))
            at = max(at, hi)
    return [tuple(s.frame.back_point(p) for p in seg) for seg in out]


def _boundary_segments(s) -> list:
    """The boundary arcs of a polygon sum as exact segments (their end vertices, in the
    user's frame)."""
    env, sw = s.envelope, s.sweep
    out = []
    for arc in s.membership.boundary():
        ends = [env.exact_point(v.preimages[0]) for v in (sw.vertices[arc.left],
                                                           sw.vertices[arc.right])]
        assert all(e is not None for e in ends)
        out.append(tuple(s.frame.back_point(e) for e in ends))
    return out


def _check_dropped(filtered, plain) -> int:
    """Every segment dropped from ``filtered`` meets no boundary arc of ``plain`` (the
    same sum without the filter; exactly) but perhaps at its ends, and its midpoint is in
    the sum (an exact pair of boundary points adds up to it): a connected open segment off
    the boundary with a point in the closed sum lies in its interior. Returns how many
    were dropped."""
    boundary = _boundary_segments(plain)
    dropped = _dropped(filtered)
    for p, q in dropped:
        assert not any(open_segment_meets((p, q), edge) for edge in boundary)
        middle = plain.frame.turn_point(((p[0] + q[0]) / 2, (p[1] + q[1]) / 2))
        assert is_covered(plain.envelope, middle)
    return len(dropped)


@settings(max_examples=20, deadline=None)
@given(polygon_pairs())
def test_dropped_segments_are_inside_the_unfiltered_sum(pair):
    """Every segment the filter drops lies off the boundary of the sum computed without
    it but perhaps for its ends (no boundary arc meets the rest, exactly) and its
    midpoint is in the region; the two regions are the same (their symmetric difference
    has no area)."""
    _, a, b = pair
    pa, pb = PiecewiseCurve.polygon(a), PiecewiseCurve.polygon(b)
    filtered, region = _sum(pa, pb, True)
    plain, reference = _sum(pa, pb, False)
    _check_dropped(filtered, plain)
    assert region.symmetric_difference(reference).area <= 1e-9 * max(reference.area, 1)
    assert region.area == pytest.approx(reference.area, rel=1e-12, abs=1e-12)


def test_most_of_a_random_pairs_pieces_are_proven_inside():
    """Random simple 40 ⊕ 20 (the benchmark's): 180 pieces, of which 33 carry the
    boundary; the filter leaves at most 60 (126 proven inside by one translate, each
    checked here against the unfiltered sum) and the region is the unfiltered one."""
    from benchmarks.polygon_sums import random_simple

    a = PiecewiseCurve.polygon(random_simple(40, 3))
    b = PiecewiseCurve.polygon(random_simple(20, 4, 40))
    filtered, region = _sum(a, b, True)
    plain, reference = _sum(a, b, False)
    assert len(plain.envelope.pieces.pieces) == 180
    assert len(filtered.envelope.pieces.pieces) <= 60
    assert _check_dropped(filtered, plain) >= 120
    assert len(filtered.sweep.arcs) < len(plain.sweep.arcs) / 3
    assert region.symmetric_difference(reference).area <= 1e-9 * reference.area


@pytest.mark.parametrize("rule", ["nonzero", "evenodd"])
def test_a_segment_inside_a_hole_is_not_inside(rule):
    """A frame (a square with a square hole) ⊕ a small triangle: a segment across the
    hole's middle is in no translate's interior (the hole is outside the region), one in
    the frame's wall is; the exact proof refuses one in the hole, one crossing the hole's
    edge, one along its edge and one through its corner; one that ends at the corner is
    proven (its ends may be boundary points)."""
    outer = PiecewiseCurve.polygon([(0, 0), (10, 0), (10, 10), (0, 10)])
    hole = PiecewiseCurve.polygon([(2, 2), (2, 8), (8, 8), (8, 2)])
    dot = PiecewiseCurve.polygon([(0, 0), (1, 0), (0, 1)])
    inside = Interior(Shape((outer, hole)), dot, rule)
    across = ((fmpq(4), fmpq(5)), (fmpq(6), fmpq(5)))
    wall = ((fmpq(1, 2), fmpq(3)), (fmpq(1, 2), fmpq(6)))
    assert inside.inside([across, wall]) == [False, True]
    # The exact proof itself (the floats' guess aside): in the hole, across its edge,
    # touching it at a corner, in the wall.
    frame = inside.shapes[0]
    corner = ((fmpq(1), fmpq(1)), (fmpq(2), fmpq(2)))
    through = ((fmpq(1), fmpq(5)), (fmpq(3), fmpq(5)))
    along = ((fmpq(2), fmpq(1)), (fmpq(2), fmpq(3)))  # up the hole's left edge from y = 2
    past = ((fmpq(1), fmpq(1)), (fmpq(3), fmpq(3)))  # through the corner into the hole
    assert [frame.holds(s) for s in (across, through, along, past, corner, wall)] == [
        False, False, False, False, True, True]


def test_without_shapely_the_filled_polygon_sum_is_answered_without_the_filter(monkeypatch):
    """shapely is an extra ('geo'); the filter only uses it to choose translates, so
    without it a filled polygon sum keeps all its pieces (where importing it raised) and
    answers as with it: the same exact membership on a grid of points off Γ."""
    from benchmarks.polygon_sums import random_simple

    a = PiecewiseCurve.polygon(random_simple(12, 7, 40))
    b = PiecewiseCurve.polygon(random_simple(6, 8, 20))
    grid = [(fmpq(x, 3), fmpq(y, 3)) for x in range(-10, 180, 7) for y in range(-10, 180, 7)]

    def answers(s) -> list:
        out = []
        for z in grid:
            try:
                out.append(s.in_region(z))
            except OnEnvelopeError:
                out.append(None)
        return out

    with_guide = minkowski_sum(a, b, filled=True)
    expected = answers(with_guide)
    monkeypatch.setitem(sys.modules, "shapely", None)  # import shapely raises ImportError
    plain = minkowski_sum(a, b, filled=True)
    assert len(plain.envelope.pieces.end_copies) == len(plain.envelope.pieces._straight.pieces)
    assert len(with_guide.envelope.pieces.end_copies) < len(plain.envelope.pieces.end_copies)
    assert answers(plain) == expected and True in expected and False in expected


def test_copies_that_end_on_the_boundary_are_dropped():
    """Comb 8 ⊕ a 3 × 1 bar (the benchmark's): the bar closes the gaps between the teeth,
    and the copies inside the closed gaps end on the sum's top, so no closed segment of
    theirs is inside it; their open parts are, so they are dropped too: of 96 pieces at
    most 32 are kept (64 when only closed segments were proven), each dropped one checked
    against the unfiltered sum, and the region is the unfiltered one, of area 264."""
    from benchmarks.polygon_sums import comb

    a = PiecewiseCurve.polygon(comb(8))
    b = PiecewiseCurve.polygon([(0, 0), (3, 0), (3, 1), (0, 1)])
    filtered, region = _sum(a, b, True)
    plain, reference = _sum(a, b, False)
    assert len(plain.envelope.pieces.pieces) == 96
    assert len(filtered.envelope.pieces.pieces) <= 32
    assert _check_dropped(filtered, plain) >= 64
    assert region.area == pytest.approx(264, abs=1e-9) == reference.area
    assert region.symmetric_difference(reference).area <= 1e-9


def test_a_segment_half_inside_keeps_its_outer_half():
    """A square [0, 4]² ⊕ a small triangle: the segment from (2, 2) to (2, 9) is inside
    the sum up to y = 5 (the square moved up by the triangle's vertex (0, 1)); the trim
    proves it up to there, t = 3/7 exactly (where it leaves that translate, not a
    float's step), and keeps the rest. A segment along the top y = 5 is proven nowhere
    (it is the boundary)."""
    square = PiecewiseCurve.polygon([(0, 0), (4, 0), (4, 4), (0, 4)])
    dot = PiecewiseCurve.polygon([(0, 0), (1, 0), (0, 1)])
    inside = Interior(square, dot, "nonzero")
    up = ((fmpq(2), fmpq(2)), (fmpq(2), fmpq(9)))
    top = ((fmpq(1), fmpq(5)), (fmpq(3), fmpq(5)))
    assert inside.kept([up, top]) == [Kept(fmpq(3, 7), fmpq(1)), Kept.WHOLE]
    assert Kept(fmpq(3, 7), fmpq(1)).of(up) == ((2, 5), (2, 9))


def test_a_segment_covered_by_two_translates_is_dropped():
    """A square [0, 4]² ⊕ a triangle (0, 0), (1, −5), (2, 0): the segment y = 2,
    1 <= x <= 5 lies in no single translate's interior by the points tried (the whole
    test refuses it), but its start is inside the square itself up to x = 4 (t < 3/4)
    and its end inside the square moved by (2, 0) from x = 2 (t > 1/4): the two open
    parts overlap and cover it, so nothing of it is kept."""
    square = PiecewiseCurve.polygon([(0, 0), (4, 0), (4, 4), (0, 4)])
    tall = PiecewiseCurve.polygon([(0, 0), (1, -5), (2, 0)])
    inside = Interior(square, tall, "nonzero")
    across = ((fmpq(1), fmpq(2)), (fmpq(5), fmpq(2)))
    assert inside.inside([across]) == [False]
    assert inside.kept([across]) == [None]


def test_blades_inside_past_their_crossing_are_trimmed():
    """A knife of 8 thin blades ⊕ a 12-gon (the benchmark's knife, smaller): the offset
    sides of two neighbouring blades cross, and below the crossing both run inside the
    sum down to the valley; no whole side is inside, but their lower parts are, each in
    one translate of the knife. Trimmed, the arrangement has 518 arcs, not 929 (the
    benchmark's 30 blades: 2,031, not 5,394); each dropped part is checked against the
    unfiltered sum, and the regions agree."""
    from benchmarks.polygon_sums import circle_gon, knife

    a = PiecewiseCurve.polygon([(100 * x, 100 * y) for x, y in knife(8)])
    b = PiecewiseCurve.polygon(circle_gon(12, 100))
    filtered, region = _sum(a, b, True)
    plain, reference = _sum(a, b, False)
    assert len(filtered.sweep.arcs) < 0.75 * len(plain.sweep.arcs)
    assert _check_dropped(filtered, plain) >= 14  # the two lower sides of each valley
    assert region.symmetric_difference(reference).area <= 1e-9 * reference.area


def test_the_guide_in_blocks_of_one_segment_proves_what_it_proves_at_once(monkeypatch):
    """The float guide handles its (segment, point) pairs in blocks (its memory is
    bounded: all at once, random 100 ⊕ 50 took 17 MB): with blocks of one segment, the
    whole and trimmed parts proven are the same as in one block, on segments between
    sums of vertices of random 40 ⊕ 20 (inside, across and along the boundary)."""
    import minkowski_exact.envelope.interior as interior
    from benchmarks.polygon_sums import random_simple

    a, b = random_simple(40, 3), random_simple(20, 4, 40)
    sums = [(fmpq(p[0] + q[0]), fmpq(p[1] + q[1])) for p in a[::3] for q in b[::4]]
    segments = [(p, q) for p, q in zip(sums, sums[11:] + sums[:11], strict=True) if p != q]
    shape = Interior(PiecewiseCurve.polygon(a), PiecewiseCurve.polygon(b), "nonzero")
    at_once = shape.kept(segments)
    assert sum(k is None for k in at_once) >= 30  # some proven inside, some trimmed,
    assert sum(k is not None and not k.is_whole for k in at_once) >= 20
    assert sum(k == Kept.WHOLE for k in at_once) >= 1  # some not at all
    monkeypatch.setattr(interior, "_PAIRS", 1)
    assert shape.kept(segments) == at_once


def test_regression_a_trim_takes_the_farthest_exit_its_translates_prove():
    """The trims of a knife of 8 blades ⊕ a 12-gon: each part is cut at the farthest exact
    exit among the translates tried that prove it. Cut at the first proven one (the
    floats' ranking, not the exits'), 31 of its 599 arcs ran on inside the sum; now
    what the sweep keeps is all but a few boundary arcs (516 of 518), by the exact
    membership of the faces on each side."""
    from benchmarks.polygon_sums import circle_gon, knife

    a = PiecewiseCurve.polygon([(100 * x, 100 * y) for x, y in knife(8)])
    s = minkowski_sum(a, PiecewiseCurve.polygon(circle_gon(12, 100)), filled=True)
    boundary = len(s.membership.boundary())
    assert boundary >= 0.99 * len(s.sweep.arcs)
