"""The envelope's steps through their public surfaces (one test group per module of
minkowski_exact/envelope), on cases whose answers are known in closed form, and the
analysis options passed down from the API.

The two circles of paper Example 2 (radii 1 and 1/2): Γ is the circles of radius 3/2 and
1/2, F = (4x² + 4y² − 9)(4x² + 4y² − 1), the candidate lines are x = ±1/2, ±3/2 (vertical
tangents), and the eight turning points are (±3/2, 0), (0, ±3/2), (±1/2, 0), (0, ±1/2).
"""

from __future__ import annotations

import json
import time

import pytest
from flint import fmpq

from minkowski_exact import TimeLimitError, minkowski_sum, time_limit
from minkowski_exact.algebra.polys import mpoly_ring
from minkowski_exact.algebra.real_algebraic import RealAlgebraic
from minkowski_exact.cli import main
from minkowski_exact.convolution import RING_NAMES, MinkowskiSum
from minkowski_exact.curves import Curve, parse_curve
from minkowski_exact.envelope.characteristic import LocalSearch
from minkowski_exact.envelope.geometry import LocalGeometry
from minkowski_exact.envelope.implicit import implicit_equation
from minkowski_exact.envelope.lines import CandidateLines
from minkowski_exact.envelope.pieces import Pieces
from minkowski_exact.envelope.records import Preimage
from minkowski_exact.envelope.solving import PieceSolver
from minkowski_exact.envelope.window import SweepWindow
from minkowski_exact.options import Options
from minkowski_exact.serialize import graph_document, points_document
from tests.cases import CIRCLE, HALF_CIRCLE, STAR_A, STAR_B, STAR_WINDOW

X, Y = mpoly_ring(RING_NAMES).gens()[:2]
WINDOW = SweepWindow((fmpq(-3), fmpq(3), fmpq(-3), fmpq(3)))


@pytest.fixture(scope="module")
def circle_steps():
    pieces = Pieces(Curve.circle(1), Curve.circle(fmpq(1, 2)), MinkowskiSum())
    geometry = LocalGeometry(pieces)
    return pieces, geometry, PieceSolver(geometry, WINDOW)


def test_pieces_of_two_circles_and_of_an_arc():
    # Two closed curves: a main chart and a chart at s = oo each, no end copies.
    circles = Pieces(Curve.circle(1), Curve.circle(fmpq(1, 2)), MinkowskiSum())
    assert len(circles.chart_pairs) == 4 and circles.end_copies == []
    # An arc on [-1, 1] against a circle: 2 ends x 2 charts of the circle.
    arc = Pieces(parse_curve("t, t**2; t in [-1, 1]"), Curve.circle(fmpq(1, 4)), MinkowskiSum())
    assert len(arc.chart_pairs) == 2 and len(arc.end_copies) == 4
    assert {arc.copied_end(p)[1] for p in _end_pairs(arc)} == {1, -1}  # lower and upper end
    assert all(arc.corner_twin(p) is None for p in _end_pairs(arc))  # free ends, no corner


def _end_pairs(pieces):
    """One pair on each end copy of the first curve (at the circle's s = 0)."""
    zero = RealAlgebraic.from_rational(fmpq(0))
    return [Preimage(ca, cb, RealAlgebraic.from_rational(ca.lo), zero, {})
            for ca, cb in pieces.end_copies if ca.end and not cb.at_infinity]


def test_implicit_equation_of_two_circles_is_the_two_circles(circle_steps):
    pieces, geometry, _ = circle_steps
    implicit = implicit_equation(pieces, geometry)
    expected = [4 * X**2 + 4 * Y**2 - 9, 4 * X**2 + 4 * Y**2 - 1]
    assert sorted(map(str, implicit.factors)) == sorted(map(str, expected))
    assert str(implicit.polynomial) == str((4 * X**2 + 4 * Y**2 - 9) * (4 * X**2 + 4 * Y**2 - 1))
    # One pair of curve pieces owns both circles (closed curves: one piece each).
    assert implicit.owners[0] == implicit.owners[1] and len(implicit.owners[0]) == 1


def test_candidate_lines_of_two_circles_are_the_vertical_tangents(circle_steps):
    pieces, geometry, _ = circle_steps
    lines = CandidateLines(implicit_equation(pieces, geometry), pieces, geometry, WINDOW)
    roots = sorted(r.as_rational() for r in lines.line_roots)
    assert roots == [fmpq(-3, 2), fmpq(-1, 2), fmpq(1, 2), fmpq(3, 2)]
    # The factors of D come from each circle's discriminant (sources are single factors)
    # or from their resultant, which has no real root (the circles are disjoint).
    assert all(len(f.sources) == 1 for f in lines.candidates)


def test_local_points_of_two_circles_are_the_eight_turning_points(circle_steps):
    _, geometry, solver = circle_steps
    points = LocalSearch(solver).points
    found = sorted((p.kind, *(float(c.mid()) for c in geometry.point_ball(p.preimages[0])))
                   for p in points.found)
    assert found == [("turning_horizontal", 0.0, -1.5), ("turning_horizontal", 0.0, -0.5),
                     ("turning_horizontal", 0.0, 0.5), ("turning_horizontal", 0.0, 1.5),
                     ("turning_vertical", -1.5, 0.0), ("turning_vertical", -0.5, 0.0),
                     ("turning_vertical", 0.5, 0.0), ("turning_vertical", 1.5, 0.0)]
    assert sum(c.vertical for c in points.critical) == 4  # no cusps: 4 vertical tangents


def test_fiber_of_two_circles_on_the_axis():
    env = minkowski_sum(CIRCLE, HALF_CIRCLE).envelope
    fiber = env.fiber_at(RealAlgebraic.from_rational(fmpq(0)))
    ys = sorted(float(env.point_ball(group[0], 128)[1].mid()) for group in fiber.points)
    assert ys == [-1.5, -0.5, 0.5, 1.5] and all(len(g) == 1 for g in fiber.points)


def test_star_self_intersections_come_from_the_candidate_fibers():
    # Paper Fig. 7: six self-intersections, each a fiber point with two distinct pairs.
    env = minkowski_sum(STAR_A, STAR_B, STAR_WINDOW).envelope
    multiple = [g for groups in env.fibers.candidate_fibers.values() for g in groups
                if len({(p.u.lo, p.v.lo) for p in g}) > 1]
    points = env.characteristic_points()
    assert len(multiple) == 6 == sum(p.kind == "self_intersection" for p in points)


def test_options_reach_every_stage():
    s = minkowski_sum(CIRCLE, HALF_CIRCLE, prec_cap=256, max_degree=3)
    assert s.options == Options(prec_cap=256, max_degree=3)
    assert s.envelope.prec_cap == s.sweep.envelope.prec_cap == 256
    messages: list[str] = []
    minkowski_sum(STAR_A, STAR_B, STAR_WINDOW, progress=messages.append).faces()
    assert any(m.startswith("eliminating") for m in messages)
    assert any(m.startswith("degrees: face") for m in messages)


def test_timeout_option_stops_a_long_call(slow_clock):
    # slow_clock: the limit expires at the first check, however fast the machine
    s = minkowski_sum(STAR_A, STAR_B, STAR_WINDOW, timeout=1e-6)
    with pytest.raises(TimeLimitError, match="time limit of 1e-06 s"):
        s.faces()


def test_json_documents_are_the_cli_output(capsys):
    s = minkowski_sum(STAR_A, STAR_B, STAR_WINDOW)
    args = [STAR_A, STAR_B, "--window", *STAR_WINDOW, "--json", "--digits", "9"]
    assert main(["graph", *args]) == 0
    assert json.loads(capsys.readouterr().out) == graph_document(s.degrees, 9)
    assert main(["points", *args]) == 0
    expected = points_document(s.window, s.characteristic_points(), 9)
    assert json.loads(capsys.readouterr().out) == expected
    assert len(expected["points"]) == 13 and expected["window"] == ["-1/4", "1/4", "3/4", "5/4"]


def test_regression_time_limit_is_checked_where_fibers_locate_pairs():
    # A glyph contour ⊕ circle ran minutes past its 60 s limit inside the fibers' loops
    # over cusps and vertical tangents (CandidateLines.factor_of), which never checked it.
    env = minkowski_sum(STAR_A, STAR_B, STAR_WINDOW).envelope
    pair = env.critical_preimages()[0]
    assert env.lines.factor_of(pair) >= 0
    with time_limit(1e-9):
        time.sleep(1e-3)
        with pytest.raises(TimeLimitError):
            env.lines.factor_of(pair)
        with pytest.raises(TimeLimitError):
            env.lines.line_of(pair, env.lines.line_roots, env.lines.line_roots, [])


def test_an_edge_offsets_eliminant_is_its_lines_alone():
    """For a J in one parameter (an edge ⊕ an ellipse: J = 0 is the lines v = r of
    parallel tangent), the eliminant traced along the edge at each root of J is the
    offset lines' polynomial: one of the factors that eliminating v first gives (which
    also pairs one root's x with the other's y), and the one the witnesses keep there."""
    from minkowski_exact import minkowski_sum
    from minkowski_exact.algebra.polys import irreducible_factors, resultant
    from minkowski_exact.curves import PiecewiseCurve
    from minkowski_exact.envelope.implicit import _X, _Y, _eliminant

    s = minkowski_sum(PiecewiseCurve.polygon([(0, 0), (5, 1), (2, 4)]), "2*cos(t), sin(t)",
                      filled=True)
    pieces = s.envelope.pieces
    kept = s.envelope.implicit.factors
    compared = 0
    for ca, cb in pieces.main_pairs:
        nx, ny, den = pieces.map(ca, cb)
        jac = pieces.jacobian(ca, cb)
        if jac.degrees()[2] != 0:
            continue
        both = resultant(resultant(nx - _X * den, jac, "v"), resultant(ny - _Y * den, jac, "v"),
                         "u")
        crossed = [f for f, _ in irreducible_factors(both) if f.degrees()[0] + f.degrees()[1]]
        eliminant = _eliminant(pieces, ca, cb)
        traced = eliminant.factors
        assert eliminant.traced
        assert len(traced) < len(crossed)
        assert all(any(f == g for g in crossed) for f in traced)
        assert all(any(f == g for g in kept) for f in traced)
        compared += 1
    assert compared == 3


@pytest.mark.parametrize("polygon, pen", [
    ([(0, 0), (5, 1), (2, 4)], "2*cos(t), sin(t)"),
    ([(0, 0), (4, 0), (4, 3), (2, 1), (0, 3)], "cos(t)/2 + 1/7, sin(t)/3"),
])
def test_a_traced_eliminant_vanishes_at_every_pair_of_its_lines(polygon, pen):
    """What lets a traced eliminant's single factor own a witness without balls
    (_Witnesses._owning_factor): at each root r of an edge piece's J and at a rational
    u0 along the edge (the witnesses' sample), F(Nx/D, Ny/D)·D^deg F vanishes exactly
    (the sign of that polynomial in v at r is 0) for one of the pair's factors F — its
    only one, when it has one (most pairs here), which the implicit equation then
    keeps."""
    from minkowski_exact import minkowski_sum
    from minkowski_exact.algebra.polys import to_fmpz_poly
    from minkowski_exact.algebra.real_algebraic import real_roots
    from minkowski_exact.curves import PiecewiseCurve
    from minkowski_exact.envelope.fibers import _at_rational
    from minkowski_exact.envelope.implicit import _eliminant

    s = minkowski_sum(PiecewiseCurve.polygon(polygon), pen, filled=True)
    pieces = s.envelope.pieces
    kept = s.envelope.implicit.factors
    checked = single = 0
    for ca, cb in pieces.main_pairs:
        eliminant = _eliminant(pieces, ca, cb)
        jac = pieces.jacobian(ca, cb)
        if not eliminant.traced or jac.degrees()[2] != 0:
            continue
        nx, ny, den = pieces.map(ca, cb)
        u0 = (ca.lo + ca.hi) / 2
        along = []  # each factor on the edge's rational point u0, a polynomial in v
        for factor in eliminant.factors:
            degree = factor.total_degree()
            on_map = sum((int(c) * nx**m[0] * ny**m[1] * den**(degree - m[0] - m[1])
                          for m, c in factor.terms()), 0 * nx)
            along.append(to_fmpz_poly(_at_rational(on_map, "u", u0)))
        for r in real_roots(to_fmpz_poly(jac), cb.lo, cb.hi):
            assert any(r.sign_at(p) == 0 for p in along)
            checked += 1
            if len(along) == 1:
                assert any(f == eliminant.factors[0] for f in kept)
                single += 1
    assert checked >= 3 and single >= 3


def test_solves_on_a_pieces_envelope_without_the_window_test_find_the_same_pairs():
    """PieceSolver.solve prunes the boxes of a system on a piece's own J = 0 by the
    charts' ranges alone where the piece lies inside the window (outside_test with
    on_envelope): on every main piece of a filled reflex hexagon ⊕ disk (in its default
    window and in one that cuts some pieces) and a curve sum of an ellipse ⊕ a
    triangle, the end lines u = e, v = e and a turning condition give the same pairs as
    solve_2d with the window test on every box."""
    from minkowski_exact import minkowski_sum
    from minkowski_exact.algebra.systems import solve_2d
    from minkowski_exact.curves import PiecewiseCurve
    from minkowski_exact.envelope.pieces import in_range, solving_domain

    u, v = mpoly_ring(RING_NAMES).gens()[2:]
    compared = skipped = found = 0
    hexagon = PiecewiseCurve.polygon([(0, 0), (7, 1), (3, 2), (6, 6), (2, 3), (0, 5)])
    for s in (minkowski_sum(hexagon, "cos(t)/2, sin(t)/2", filled=True),
              minkowski_sum(hexagon, "cos(t)/2, sin(t)/2", filled=True,
                            window=("-7/3", "53/10", "-9/7", "41/6")),  # some pieces cut
              minkowski_sum("2*cos(t), sin(t)", PiecewiseCurve.polygon([(0, 0), (1, 0), (0, 1)]))):
        env = s.envelope
        solver = env.solver
        for ca, cb in env.pieces.pieces:
            if ca.end or cb.end or ca.at_infinity or cb.at_infinity:
                continue  # (an end copy's J is its end line; a chart at ∞ counts at s = 0)
            skipped += solver._inside_window(ca, cb)
            jac = env.pieces.jacobian(ca, cb)
            systems = [gen * int(end.q) - int(end.p) for chart, gen in ((ca, u), (cb, v))
                       for end in (chart.lo, chart.hi) if isinstance(end, fmpq)]
            systems += [f for f in env.pieces.convolution.turning(ca, cb, "y")
                        if not f.is_constant()][:1]
            for f in systems:
                fast = solver.solve(f, jac, ca, cb)
                full = [p for p in solve_2d(f, jac, ("u", "v"), solving_domain(ca, cb),
                                            outside=solver.outside_test(ca, cb))
                        if in_range(p.values["u"], ca) and in_range(p.values["v"], cb)]
                assert [(p.u, p.v) for p in fast] == [(p.values["u"], p.values["v"])
                                                      for p in full]
                compared += 1
                found += bool(full)
    assert compared >= 30 and found >= 10 and skipped >= 5


def _copy_turning_pairs_against_the_solver(envelope) -> tuple[int, int]:
    """Asserts that every end copy's turning pairs are those the solver finds for its
    system; returns (how many were none, how many pairs)."""
    from minkowski_exact.algebra.polys import squarefree_part

    empty = found = 0
    for ca, cb in envelope.pieces.end_copies:
        jac = envelope.pieces.jacobian(ca, cb)
        for normal in ("x", "y"):
            fast = envelope.search._copy_turning_pairs(ca, cb, jac, normal)
            fu, fv = envelope.pieces.convolution.turning(ca, cb, normal)
            moving = squarefree_part(fv if ca.end else fu)
            solved = [] if moving.is_constant() else envelope.solver.solve(moving, jac, ca, cb)
            assert [(p.u, p.v) for p in fast] == [(p.u, p.v) for p in solved]
            empty += not fast
            found += len(fast)
    return empty, found


def test_a_copys_turning_pairs_without_a_root_in_its_fan_are_none():
    """A corner's copy whose fan holds no parameter of a vertical or horizontal tangent
    is not solved (its range is tested exactly): the same turning pairs as the solver
    gives for every copy of a filled reflex hexagon ⊕ ellipse, most of them none."""
    from minkowski_exact import minkowski_sum
    from minkowski_exact.curves import PiecewiseCurve

    s = minkowski_sum(PiecewiseCurve.polygon([(0, 0), (7, 1), (3, 2), (6, 6), (2, 3), (0, 5)]),
                      "cos(t), sin(t)/2", filled=True)
    empty, found = _copy_turning_pairs_against_the_solver(s.envelope)
    assert empty >= 6 and found >= 2


def test_regression_a_products_copy_turns_with_both_parameters():
    """A product's end copy is a scaled, rotated copy: its turning condition holds both
    parameters, so the range test of a condition in one (a sum's copy) does not apply
    (it raised "not univariate"); its pairs are the solver's."""
    from minkowski_exact import minkowski_product

    prod = minkowski_product("2 + cos(t)/2, sin(t)/2; t in [0, pi]",
                             "1 + t, t**2/2; t in [-1, 1]")
    _, found = _copy_turning_pairs_against_the_solver(prod.envelope)
    assert found >= 1
