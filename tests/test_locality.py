"""The indexes that keep the envelope's steps local on shapes of many pieces (issue 20):
each must give exactly what the pass over everything it replaces gave.

The shape is a unit square turned so that its sides have the directions (3, 4)/5 and
(-4, 3)/5 (rational unit normals, no axis-parallel side) ⊕ a circle of radius 1/5: its
envelope holds the sides moved by ±1/5 along their normals, so the midpoints of the sides
moved so are rational points of Γ.
"""

from __future__ import annotations

import itertools

import pytest
from flint import fmpq, fmpz_poly
from hypothesis import given, settings
from hypothesis import strategies as st

from minkowski_exact import minkowski_sum
from minkowski_exact.algebra.polys import outward_floats, substitute, to_fmpz_poly
from minkowski_exact.algebra.real_algebraic import RealAlgebraic, real_roots
from minkowski_exact.convolution import charts
from minkowski_exact.curves import Curve, PiecewiseCurve
from minkowski_exact.degree import degree_at
from minkowski_exact.envelope.lines import _boxes_meet, _pairs_that_may_meet
from minkowski_exact.envelope.pieces import _PointGrid, _XIndex
from minkowski_exact.envelope.records import (
    KIND_ORDER,
    Joints,
    Preimage,
    pair_key,
    same_parameters,
)
from minkowski_exact.errors import OnEnvelopeError
from tests.cases import STAR_A, STAR_B, STAR_WINDOW

R = fmpq(1, 5)
SQUARE = [(fmpq(0), fmpq(0)), (fmpq(3, 5), fmpq(4, 5)), (fmpq(-1, 5), fmpq(7, 5)),
          (fmpq(-4, 5), fmpq(3, 5))]


@pytest.fixture(scope="module")
def square_env():
    s = minkowski_sum(PiecewiseCurve.polygon(SQUARE), Curve.circle(R))
    assert s.frame.is_identity  # no side is axis-parallel: the user's frame is generic
    s.faces()
    return s.envelope


@pytest.fixture(scope="module")
def star_env():
    s = minkowski_sum(STAR_A, STAR_B, STAR_WINDOW)
    s.faces()
    return s.envelope


def _offset_midpoints() -> list[tuple[fmpq, fmpq]]:
    """The midpoints of the square's sides moved by ±R along their unit normals."""
    out = []
    for p, q in zip(SQUARE, SQUARE[1:] + SQUARE[:1], strict=True):
        dx, dy = q[0] - p[0], q[1] - p[1]  # a unit vector
        mx, my = (p[0] + q[0]) / 2, (p[1] + q[1]) / 2
        out += [(mx + sign * R * dy, my - sign * R * dx) for sign in (1, -1)]
    return out


def _found(env):
    return [*env.search.points.found, *env._self_intersections]


@pytest.mark.parametrize("case", ["square_env", "star_env"])
def test_pair_key_is_shared_by_every_two_preimages_of_one_pair(case, request):
    env = request.getfixturevalue(case)
    pres = [p for point in _found(env) for p in point.preimages]
    same = [(p, q) for p, q in itertools.combinations(pres, 2)
            if same_parameters(p, q, env.joints)]
    assert same
    assert all(pair_key(p, env.joints) == pair_key(q, env.joints) for p, q in same)
    if case == "square_env":  # the two sides of a corner: one pair on two pieces
        assert any(p.chart_a.curve is not q.chart_a.curve for p, q in same)


def test_pair_key_of_two_equal_pieces_regression():
    """Two distinct but equal pieces are one curve for same_parameters (a contour given
    twice): the key compared the pieces' identities (found by a review)."""
    circle = charts(Curve.circle(1))[0]
    half = RealAlgebraic.from_rational(fmpq(1, 2))
    one = RealAlgebraic.from_rational(fmpq(1))
    first, second, other = (Curve.parse(spec) for spec in (
        "t, 1 - t; t in [0, 1]", "t, 1 - t; t in [0, 1]", "1 + t, t; t in [0, 1]"))
    assert first == second and first is not second
    joints = Joints([((first, fmpq(1)), (other, fmpq(0)))])  # only `first` has the joint
    for t in (half, one):  # inside the piece, and on the joint of its equal twin
        p, q = (Preimage(charts(c)[0], circle, t, half, {}) for c in (first, second))
        assert same_parameters(p, q, joints)
        assert pair_key(p, joints) == pair_key(q, joints)
    zero = RealAlgebraic.from_rational(fmpq(0))
    across = Preimage(charts(other)[0], circle, zero, half, {})  # the joint's other side
    p = Preimage(charts(second)[0], circle, one, half, {})
    assert pair_key(p, joints) == pair_key(across, joints)


def _pairwise_merge(env, found):
    """The merge as it was before the keys: every record tested against every record."""
    records = []
    for point in found:
        pres = point.preimages
        hit = [r for r in records if any(env.same_pair(p, q) for p in pres for q in r[1])]
        kinds, merged, xe = {point.kind}, list(pres), point.x_exact
        for r in hit:
            kinds |= r[0]
            merged += [q for q in r[1] if not any(q.same_as(p) for p in merged)]
            xe = xe or r[2]
            records.remove(r)
        records.append((kinds, merged, xe))
    return records


@pytest.mark.parametrize("case", ["square_env", "star_env"])
def test_merge_by_keys_is_the_pairwise_merge(case, request):
    env = request.getfixturevalue(case)
    expected = _pairwise_merge(env, _found(env))
    got = env._merge(_found(env))
    assert len(got) == len(expected) > 4
    # Same records (their order is the display order, by the balls), kinds and pairs in
    # the same order, the same exact x.
    by_first = {id(pres[0]): (kinds, pres, xe) for kinds, pres, xe in expected}
    for point in got:
        kinds, pres, xe = by_first[id(point.preimages[0])]
        assert [point.kind, *point.also] == [k for k in KIND_ORDER if k in kinds]
        assert [id(p) for p in point.preimages] == [id(p) for p in pres]
        assert point.x_exact is xe


def test_pieces_over_lines_is_the_exact_box_test(square_env):
    pieces = square_env.pieces
    lines: list = [fmpq(k, 17) for k in range(-30, 30)]
    lines += [RealAlgebraic.isolated(fmpz_poly([-k, 0, 25]), 0, 1) for k in (2, 3)]  # √k/5
    lines += [fmpq(-4, 5) - R, fmpq(3, 5) + R]  # on the ends of the boxes
    lines += [fmpq(10) ** 400, -fmpq(10) ** 400]  # past the float range
    for xs in [[x] for x in lines] + [lines[:3], lines[-4:]]:
        exact = [pc for pc in pieces.pieces
                 if (boxes := pieces.envelope_boxes(*pc)) is None
                 or any(b[0] <= x <= b[1] for b in boxes for x in xs)]
        assert pieces.over_lines(pieces.pieces, xs) == exact
        some = pieces.pieces[::3]  # a list of some of them: checked one by one
        assert pieces.over_lines(some, xs) == [pc for pc in exact if pc in some]
    assert 0 < len(pieces.over_lines(pieces.pieces, [fmpq(0)])) < len(pieces.pieces)


@pytest.mark.parametrize("case", ["square_env", "star_env"])
def test_pairs_holding_a_point_are_the_exact_image_box_test(case, request):
    """Pieces.holding (an x-index of the image boxes, for pairs_near and factors_near)
    gives the pairs, in their order, whose image box holds the point: a scan of all."""
    env = request.getfixturevalue(case)
    pieces = env.pieces
    points = [(fmpq(i, 7), fmpq(j, 5)) for i in range(-20, 21, 3) for j in range(-9, 12, 4)]
    points += [(b[0], b[2]) for pc in pieces.chart_pairs  # the corners of the boxes
               if (b := pieces.image_box(*pc)) is not None]
    for pairs in (pieces.chart_pairs, pieces.pieces):
        for x, y in points:
            exact = [pc for pc in pairs if (b := pieces.image_box(*pc)) is None
                     or (b[0] <= x <= b[1] and b[2] <= y <= b[3])]
            assert list(pieces.holding(pairs, (x, y))) == exact
    if case == "square_env":  # a corner's pieces hold its point, the far ones do not
        assert 0 < len(list(pieces.holding(pieces.pieces, SQUARE[0]))) < len(pieces.pieces)


def test_pairs_holding_a_point_of_a_polygon_sum_are_the_exact_image_box_test():
    """The same on a filled polygon sum, whose chart pairs' images are wide
    parallelograms (most of them over a quarter of any x-index's cells): the face
    samples and a grid of points, against a scan of all."""
    from benchmarks.polygon_sums import random_simple

    a, b = random_simple(12, 7, 40), random_simple(6, 8, 20)
    s = minkowski_sum(PiecewiseCurve.polygon(a), PiecewiseCurve.polygon(b), filled=True)
    pieces = s.counting.pieces
    points = [face.inside_sample for face in s.faces() if not face.unbounded]
    points += [(fmpq(i, 3), fmpq(j, 2)) for i in range(-30, 200, 11) for j in range(-20, 90, 7)]
    for pairs in (pieces.chart_pairs, pieces.pieces):
        for x, y in points:
            exact = [pc for pc in pairs if (b := pieces.image_box(*pc)) is None
                     or (b[0] <= x <= b[1] and b[2] <= y <= b[3])]
            assert list(pieces.holding(pairs, (x, y))) == exact


_COORD = st.fractions(-50, 50, max_denominator=9).map(lambda q: fmpq(q.numerator,
                                                                     q.denominator))


@settings(max_examples=60, deadline=None)
@given(st.lists(st.one_of(st.none(), st.tuples(_COORD, _COORD, _COORD, _COORD)), max_size=40),
       st.lists(st.tuples(_COORD, _COORD), min_size=1, max_size=10))
def test_point_grid_candidates_hold_every_box_that_holds_the_point(corners, points):
    """_PointGrid's candidates are increasing and a superset of the boxes that hold the
    point (exactly), unbounded ones included, a box whose span overflows a float and
    one whose ends are past the float range (infinite floats)."""
    boxes = [None if c is None else (min(c[0], c[1]), max(c[0], c[1]),
                                     min(c[2], c[3]), max(c[2], c[3])) for c in corners]
    huge = fmpq(17 * 10**307)
    past = fmpq(10) ** 400
    boxes += [(-huge, fmpq(0), fmpq(0), fmpq(1)), (fmpq(0), fmpq(1), -huge, huge),
              (-past, past, fmpq(-1), fmpq(1))]
    grid = _PointGrid(boxes)
    for x, y in points:
        found = grid.candidates(x, y)
        assert found == sorted(set(found))
        holding = {k for k, b in enumerate(boxes)
                   if b is None or (b[0] <= x <= b[1] and b[2] <= y <= b[3])}
        assert holding <= set(found)


def test_restricted_f_has_the_roots_of_f_restricted(square_env):
    implicit = square_env.implicit
    for var, value in (("y", fmpq(1, 3)), ("x", fmpq(-2, 7)), ("x", fmpq(0))):
        whole = real_roots(to_fmpz_poly(substitute(implicit.polynomial, var, value)))
        assert real_roots(implicit.restricted(var, value)) == whole
        assert whole


def test_factors_near_a_point_of_gamma_vanish_there(square_env):
    for z in _offset_midpoints():
        near = square_env.factors_near(z)
        assert len(near) < len(square_env.implicit.factors)
        assert any(substitute(substitute(f, "x", z[0]), "y", z[1]).is_zero() for f in near)
        with pytest.raises(OnEnvelopeError):
            degree_at(square_env, z)


_BOX = st.tuples(*[st.fractions(-3, 3, max_denominator=7)] * 4).map(
    lambda c: (fmpq(min(c[0], c[1]).numerator, min(c[0], c[1]).denominator),
               fmpq(max(c[0], c[1]).numerator, max(c[0], c[1]).denominator),
               fmpq(min(c[2], c[3]).numerator, min(c[2], c[3]).denominator),
               fmpq(max(c[2], c[3]).numerator, max(c[2], c[3]).denominator)))


@settings(max_examples=60, deadline=None)
@given(st.lists(st.one_of(st.none(), st.lists(_BOX, max_size=3)), max_size=12))
def test_factor_pairs_swept_by_x_are_the_pairs_whose_boxes_meet(boxes):
    expected = [(i, j) for i, j in itertools.combinations(range(len(boxes)), 2)
                if _boxes_meet(boxes[i], boxes[j])]
    assert _pairs_that_may_meet(boxes) == expected


def test_x_index_past_the_float_range_regression():
    """Ranges spanning more than the largest float made the cell arithmetic overflow
    (inf step, NaN cell): a query from -inf missed the pieces it meets (found by a
    review)."""
    huge = fmpq(17 * 10**307)
    boxes = [[(-huge, fmpq(0), fmpq(0), fmpq(1))], [(fmpq(0), huge, fmpq(0), fmpq(1))],
             [(fmpq(0), fmpq(1), fmpq(0), fmpq(1))], None, []]
    index = _XIndex([(b, (k, k)) for k, b in enumerate(boxes)])
    assert index.candidates(*outward_floats(-fmpq(2) ** 1100, fmpq(1, 2))) == {0, 1, 2, 3}
    assert index.candidates(*outward_floats(fmpq(2), fmpq(3))) >= {1, 3}
    assert 2 not in index.candidates(*outward_floats(fmpq(2), fmpq(3)))
