"""The sweep (paper §6, Theorem 1): a certified planar graph isotopic to Γ in the window.

Expected values are the paper's (Example 3) or are recomputed here independently of the
library: the points of Γ on a rational vertical or horizontal line are counted with SymPy
from the parameter system {x(u, v) = c, J(u, v) = 0} (resp. y = h), never with the
library's fibers. The star (unit circle ⊕ (t, t⁴)) is computed once per module
(tests/conftest.py).
"""

from __future__ import annotations

import itertools
from collections import Counter

import networkx as nx
import pytest
import sympy
from flint import arb, fmpq, fmpz_poly
from hypothesis import assume, given
from hypothesis import strategies as st

from minkowski_exact.algebra import polys
from minkowski_exact.algebra.real_algebraic import RealAlgebraic
from minkowski_exact.analysis import minkowski_sum
from minkowski_exact.curves import Curve
from minkowski_exact.envelope import Envelope
from minkowski_exact.errors import InternalConsistencyError, NonGenericError, WindowError
from minkowski_exact.sweep import Sweep, check_planar
from tests.cases import (
    CIRCLE,
    STAR_A,
    STAR_B,
    STAR_WINDOW,
    check_euler,
    fixed_examples,
    q,
    rational,
    refined_ball,
    undirected,
)

SINGULAR = {"cusp", "self_intersection"}
DIGITS = 60  # working precision of the independent SymPy evaluations


# -- helpers ------------------------------------------------------------------------------


def certified_sign(ball_at) -> int:
    """The sign of the exact value enclosed by ``ball_at(bits)`` (the library's loop)."""
    return polys.certified_sign(ball_at, 4096, AssertionError("the sign could not be certified"))


def line_index(sw: Sweep, x: arb) -> int:
    """The unique critical line whose exact value the ball ``x`` can contain."""
    hits = [i for i, line in enumerate(sw.lines) if x.overlaps(refined_ball(line, 128))]
    assert len(hits) == 1, f"x ball {x} meets lines {hits}"
    return hits[0]


def check_arcs(sw: Sweep) -> None:
    """Every arc runs from lines[strip] to lines[strip + 1], through its sample point on
    x = sample_x strictly inside the strip, and is x- and y-monotone (the sample's y lies
    strictly between the ends' y, whose order is ``y_direction``, the sign of the slope
    of Γ at the sample). Arcs of a strip are listed bottom to top and never cross (their
    order at both lines agrees)."""
    env = sw.envelope
    g = undirected(sw)
    arc_edges = set()
    for arc in sw.arcs:
        lo, hi = sw.lines[arc.strip], sw.lines[arc.strip + 1]
        assert lo < RealAlgebraic.from_rational(arc.sample_x) < hi
        left, right, sample = (sw.vertices[k] for k in (arc.left, arc.right, arc.sample))
        assert sample.kind == "sample" and left.kind != "sample" and right.kind != "sample"
        xl = env.point_ball(arc.left_pair, 128)[0]
        xr = env.point_ball(arc.right_pair, 128)[0]
        xs = env.point_ball(arc.sample_pair, 128)[0]
        assert line_index(sw, xl) == arc.strip and line_index(sw, left.x) == arc.strip
        assert line_index(sw, xr) == arc.strip + 1 and line_index(sw, right.x) == arc.strip + 1
        assert xs.overlaps(arb(arc.sample_x)) and sample.x.overlaps(arb(arc.sample_x))
        assert xl < xs < xr  # x-monotone: the ends are on the two sides of the sample
        # The generating pairs belong to the vertices they are attached to.
        assert any(arc.left_pair.same_as(p) for p in left.preimages)
        assert any(arc.right_pair.same_as(p) for p in right.preimages)
        assert any(arc.sample_pair.same_as(p) for p in sample.preimages)

        def dy(a, b):
            return lambda bits: env.point_ball(b, bits)[1] - env.point_ball(a, bits)[1]

        assert arc.y_direction in (1, -1)
        assert certified_sign(dy(arc.left_pair, arc.right_pair)) == arc.y_direction
        assert certified_sign(dy(arc.left_pair, arc.sample_pair)) == arc.y_direction
        assert certified_sign(dy(arc.sample_pair, arc.right_pair)) == arc.y_direction

        def slope(bits, pair=arc.sample_pair):
            dx, dy_ds = env.flow_derivatives(pair, bits)
            return dy_ds / dx

        # A local route: the slope of Γ at the sample has the sign of the ends' order.
        assert certified_sign(slope) == arc.y_direction
        arc_edges |= {frozenset((arc.left, arc.sample)), frozenset((arc.sample, arc.right))}
    # The graph is exactly the arcs' two edges each; every sample has degree 2.
    assert {frozenset(e) for e in g.edges()} == arc_edges
    assert len(arc_edges) == 2 * len(sw.arcs)
    for vid, vertex in sw.vertices.items():
        assert sw.graph().nodes[vid]["vertex"] is vertex
        if vertex.kind == "sample":
            assert g.degree(vid) == 2
    # Bottom-to-top order inside each strip, preserved from line to line (disjoint arcs).
    by_strip: dict[int, list] = {}
    for arc in sw.arcs:
        by_strip.setdefault(arc.strip, []).append(arc)
    for arcs in by_strip.values():
        for a, b in itertools.pairwise(arcs):
            assert (
                certified_sign(
                    lambda bits, a=a, b=b: (
                        env.point_ball(b.sample_pair, bits)[1]
                        - env.point_ball(a.sample_pair, bits)[1]
                    )
                )
                == 1
            )
            for end in ("left", "right"):
                va, vb = getattr(a, end), getattr(b, end)
                if va != vb:
                    pa, pb = getattr(a, end + "_pair"), getattr(b, end + "_pair")
                    assert (
                        certified_sign(
                            lambda bits, pa=pa, pb=pb: (
                                env.point_ball(pb, bits)[1] - env.point_ball(pa, bits)[1]
                            )
                        )
                        == 1
                    )


# -- the star, independently (SymPy on the parameter system) -------------------------------
#
# Unit circle in the library's chart: (cos θ, sin θ) = ((1 − u²)/(1 + u²), 2u/(1 + u²)),
# u = tan(θ/2); β(v) = (v, v⁴). Tangents parallel: cos θ + 4v³ sin θ = 0, i.e.
# J(u, v) = u² − 8uv³ − 1 = 0. The point u = ∞ (θ = π) has a vertical tangent, never
# parallel to (1, 4v³), so it is not on Γ.

U, V = sympy.symbols("u v")
J_STAR = U**2 - 8 * U * V**3 - 1


def _real_params(eq: sympy.Expr, u_of_v) -> list[tuple[sympy.Float, sympy.Float]]:
    """Real solutions (u, v) of {eq = 0, J = 0}: v runs over the real roots of the
    squarefree resultant in u; on J = 0 the first equation is linear in u (u_of_v)."""
    res = sympy.Poly(sympy.resultant(sympy.expand(eq), J_STAR, U), V)
    out = []
    for root in sympy.Poly(res.sqf_part(), V).real_roots():
        v0 = root.evalf(DIGITS)
        u0 = u_of_v(v0)
        assert abs(eq.subs({U: u0, V: v0})) < sympy.Float(10) ** (20 - DIGITS)
        assert abs(J_STAR.subs({U: u0, V: v0})) < sympy.Float(10) ** (20 - DIGITS)
        out.append((u0, v0))
    return out


def star_points_on_vertical(c: fmpq) -> list[sympy.Float]:
    """y of the points of Γ on x = c with ymin < y < ymax."""
    cs = rational(c)
    # x = c: (1 − u²) + (v − c)(1 + u²) = 0; with u² = 8uv³ + 1 it gives
    # u = (v − c) / (4v³(1 + c − v)).
    eq = (1 - U**2) + (V - cs) * (1 + U**2)
    sols = _real_params(eq, lambda v0: (v0 - cs) / (4 * v0**3 * (1 + cs - v0)))
    ys = sorted(2 * u0 / (1 + u0**2) + v0**4 for u0, v0 in sols)
    return _inside(ys, sympy.Rational(3, 4), sympy.Rational(5, 4))


def star_points_on_horizontal(h: fmpq) -> list[sympy.Float]:
    """x of the points of Γ on y = h with xmin < x < xmax."""
    hs = rational(h)
    # y = h: 2u + (v⁴ − h)(1 + u²) = 0; with u² = 8uv³ + 1 it gives
    # u = −(v⁴ − h) / (1 + 4v³(v⁴ − h)).
    eq = 2 * U + (V**4 - hs) * (1 + U**2)
    sols = _real_params(eq, lambda v0: -(v0**4 - hs) / (1 + 4 * v0**3 * (v0**4 - hs)))
    xs = sorted((1 - u0**2) / (1 + u0**2) + v0 for u0, v0 in sols)
    return _inside(xs, sympy.Rational(-1, 4), sympy.Rational(1, 4))


def sym_ball(w: sympy.Float) -> arb:
    """A ball around a SymPy value computed with DIGITS digits (error far below 1e-40)."""
    return arb(sympy.Float(w, DIGITS).__str__(), 1e-40)


def _inside(values, lo, hi) -> list:
    margin = sympy.Float(10) ** -20
    for w in values:
        assert abs(w - lo) > margin and abs(w - hi) > margin, "too close to a side"
    return [w for w in values if lo < w < hi]


# -- fixtures -----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def star_sweep(star):
    return star.sweep


@pytest.fixture(scope="module")
def circles_sweep():
    """The sweep of paper Example 2, built directly on an Envelope."""
    return Sweep(Envelope(Curve.circle(1), Curve.circle(fmpq(1, 2))))


# -- 1. Paper Example 3 -------------------------------------------------------------------


def test_star_characteristic_points_are_vertices(star, star_sweep):
    points = star.characteristic_points()
    assert len(points) == 13
    with_point = [v for v in star_sweep.vertices.values() if v.point is not None]
    assert len(with_point) == 13
    for p in points:
        (vertex,) = [v for v in with_point if v.point is p]
        assert vertex.kind == p.kind and vertex.also == p.also
        assert vertex.x.overlaps(p.x) and vertex.y.overlaps(p.y)
        assert all(any(a.same_as(b) for b in vertex.preimages) for a in p.preimages)
        # It sits on the critical line of its exact x.
        assert star_sweep.lines[line_index(star_sweep, vertex.x)] == star.envelope.exact_x(p)
    kinds = Counter(v.kind for v in star_sweep.vertices.values())
    assert kinds == {
        "self_intersection": 6,
        "cusp": 4,
        "turning_horizontal": 1,
        "border": 2,
        "regular": 20,
        "sample": 38,
    }
    for v in star_sweep.vertices.values():
        assert (v.point is None) == (v.kind in ("regular", "sample"))


def test_star_critical_lines(star, star_sweep):
    lines = star_sweep.lines
    xs = {star.envelope.exact_x(p) for p in star.characteristic_points()} | {
        RealAlgebraic.from_rational(q("-1/4")),
        RealAlgebraic.from_rational(q("1/4")),
    }
    assert len(lines) == len(xs) == 13  # ±0.0317 border, 0 shared by three points
    assert all(a < b for a, b in itertools.pairwise(lines))
    assert all(any(line == x for x in xs) for line in lines)
    assert [line == -other for line, other in zip(lines, reversed(lines), strict=True)] == [
        True
    ] * 13  # the picture is symmetric in x


def test_star_euler(star_sweep):
    faces, components = check_euler(star_sweep)
    # Γ ∩ R is connected; 6 bounded faces: on x = 0 the degree-6 region (0.9267 < y < 1)
    # and the degree-4 region (1 < y < 1.1295), and two small regions on each side (the
    # loop of the cusp at x ≈ ±0.1929 and the swallowtail of the cusp at x ≈ ±0.1113).
    assert components == 1
    assert faces == 7


def test_star_arcs_are_monotone_between_consecutive_lines(star_sweep):
    check_arcs(star_sweep)
    per_strip = Counter(a.strip for a in star_sweep.arcs)
    assert [per_strip[i] for i in range(12)] == [0, 2, 4, 4, 4, 5, 5, 4, 4, 4, 2, 0]


def test_star_monotone_segments_as_in_the_paper(star_sweep):
    """The paper cuts Γ into 28 monotone segments with vertical lines through the singular
    points only (cusps and self-intersections). The sweep also draws lines through the two
    border points (x ≈ ±0.0317) and the window sides, so an arc that crosses such a line
    is cut at a "regular" vertex. Merging the two arcs at every regular vertex of a line
    through no singular point (one arc on each side) undoes exactly those extra cuts.

    What comes out is 30 segments, not 28: 28 run from a singular line to the next one
    (2 + 4 + 4 + 4 in the four strips on each side of x = 0, as in the paper's Fig. 7),
    and 2 more run from a border point (±0.0317, 5/4) down to the self-intersection
    (0, 1.1295) — they end on the window's top, not on a singular line, and are not among
    the paper's 28. The 38 computed arcs are these 30 segments cut at the 8 regular
    crossings of the lines x ≈ ±0.0317 (the window sides carry no point of Γ).
    """
    sw = star_sweep
    line_of = {vid: line_index(sw, v.x) for vid, v in sw.vertices.items() if v.kind != "sample"}
    singular_lines = {
        line_of[vid]
        for vid, v in sw.vertices.items()
        if v.kind in SINGULAR or SINGULAR & set(v.also)
    }
    assert len(singular_lines) == 9
    non_singular = [i for i in range(len(sw.lines)) if i not in singular_lines]
    assert len(non_singular) == 4  # two window sides, two border lines

    arcs = dict(enumerate(sw.arcs))
    parent = {k: k for k in arcs}

    def find(k):
        while parent[k] != k:
            k = parent[k]
        return k

    merges = 0
    for vid, v in sw.vertices.items():
        if v.kind != "regular" or line_of[vid] in singular_lines:
            continue
        ending = [k for k, a in arcs.items() if a.right == vid]
        starting = [k for k, a in arcs.items() if a.left == vid]
        assert len(ending) == len(starting) == 1
        # Γ is smooth and transversal to the line there: the merged piece stays monotone.
        assert arcs[ending[0]].y_direction == arcs[starting[0]].y_direction
        parent[find(ending[0])] = find(starting[0])
        merges += 1
    segments: dict[int, list] = {}
    for k, a in arcs.items():
        segments.setdefault(find(k), []).append(a)
    assert merges == 8
    assert len(sw.arcs) == 38 == len(segments) + merges
    assert len(segments) == 30

    between_singular = 0
    from_border = 0
    for parts in segments.values():
        first = min(parts, key=lambda a: a.strip)
        last = max(parts, key=lambda a: a.strip)
        ends = (sw.vertices[first.left], sw.vertices[last.right])
        if all(line_of[e.id] in singular_lines for e in ends):
            between_singular += 1
        else:
            assert sorted(e.kind for e in ends) == ["border", "self_intersection"]
            from_border += 1
    assert (between_singular, from_border) == (28, 2)


def test_star_arc_ids_are_unique(star_sweep):
    ids = [a.id for a in star_sweep.arcs]
    assert len(set(ids)) == len(ids)
    assert ids == list(range(len(ids)))


# -- 3. Isotopy against an independent count -----------------------------------------------


@pytest.mark.parametrize(
    "c",
    [
        "-9/40",
        "-3/20",
        "-1/12",
        "-9/200",
        "-7/200",
        "-1/64",
        "1/50",
        "1/27",
        "1/20",
        "3/20",
        "9/40",
    ],
)
def test_star_vertical_lines_against_sympy(star_sweep, c):
    sw = star_sweep
    cq = q(c)
    strips = [i for i in range(len(sw.lines) - 1) if sw.lines[i] < cq < sw.lines[i + 1]]
    assert len(strips) == 1, "c must not be critical"
    ys = star_points_on_vertical(cq)
    assert len(ys) == sum(1 for a in sw.arcs if a.strip == strips[0])


def test_star_sample_points_against_sympy(star_sweep):
    """On each strip's own sample line the y-values agree one by one (bottom to top)."""
    sw = star_sweep
    for strip in sorted({a.strip for a in sw.arcs}):
        arcs = [a for a in sw.arcs if a.strip == strip]
        c = arcs[0].sample_x
        ys = star_points_on_vertical(c)
        assert len(ys) == len(arcs)
        for arc, y in zip(arcs, ys, strict=True):
            assert arc.sample_x == c
            assert sw.vertices[arc.sample].y.overlaps(sym_ball(y))
            assert sw.envelope.point_ball(arc.sample_pair, 128)[1].overlaps(sym_ball(y))


@pytest.mark.parametrize(
    "h",
    [
        "4/5",
        "17/20",
        "9/10",
        "23/25",
        "47/50",
        "24/25",
        "99/100",
        "201/200",
        "21/20",
        "11/10",
        "6/5",
    ],
)
def test_star_horizontal_lines_against_sympy(star_sweep, h):
    sw = star_sweep
    hq = q(h)
    hb = arb(hq)
    crossing = []
    for arc in sw.arcs:
        yl, yr = sw.vertices[arc.left].y, sw.vertices[arc.right].y
        assert not yl.overlaps(hb) and not yr.overlaps(hb), "h must avoid vertex y's"
        if (yl < hb) != (yr < hb):
            crossing.append(arc.strip)
    xs = star_points_on_horizontal(hq)
    assert len(xs) == len(crossing)
    # And each crossing lies in the strip of a crossing arc (same multiset of strips).
    found = []
    for x in xs:
        xb = sym_ball(x)
        inside = [
            i
            for i in range(len(sw.lines) - 1)
            if refined_ball(sw.lines[i], 128) < xb < refined_ball(sw.lines[i + 1], 128)
        ]
        assert len(inside) == 1
        found.append(inside[0])
    assert Counter(found) == Counter(crossing)


# -- 2. Two concentric circles --------------------------------------------------------------


def test_two_circles(circles_sweep):
    sw = circles_sweep
    assert len(sw.arcs) == 12
    faces, components = check_euler(sw)
    assert components == 2  # the offsets of radius 3/2 and 1/2, two closed curves
    assert faces == 3  # outside, annulus, hole
    check_arcs(sw)
    # Critical lines: x = ±3/2, ±1/2 (vertical turning points), 0 (horizontal ones) and
    # the window's sides; strips hold 0, 2, 4, 4, 2, 0 arcs.
    inner = [float(x) for x in sw.lines[1:-1]]
    assert inner == [-1.5, -0.5, 0.0, 0.5, 1.5]
    per_strip = Counter(a.strip for a in sw.arcs)
    assert [per_strip[i] for i in range(len(sw.lines) - 1)] == [0, 2, 4, 4, 2, 0]
    kinds = Counter(v.kind for v in sw.vertices.values())
    # x = ±1/2 also cross the outer circle twice each: four regular vertices.
    assert kinds == {"turning_vertical": 4, "turning_horizontal": 4, "regular": 4, "sample": 12}
    # The leftmost points (θ = π) are the circles' point at infinity of s = tan(θ/2).
    for x in (-1.5, -0.5):
        (v,) = [
            v
            for v in sw.vertices.values()
            if v.kind == "turning_vertical" and abs(float(v.x.mid()) - x) < 1e-9
        ]
        assert any(p.chart_a.at_infinity for p in v.preimages)
        assert sw.graph().degree(v.id) == 4  # two arcs to the right (two half-edges each)
    # Each closed curve is one cycle: every non-sample vertex has two arcs.
    g = undirected(sw)
    assert all(d == 2 for _, d in g.degree())


# -- 3. The planarity certificate of the rotation system ----------------------------------


def test_check_planar_agrees_with_networkx_on_every_rotation_of_k4_and_k33():
    # K4 is planar, K3,3 is not: every rotation system of either (each vertex's neighbours
    # in some cyclic order) is certified exactly when networkx's check_structure accepts
    # it, i.e. when Euler's formula holds (genus 0).
    k4 = {v: [w for w in range(4) if w != v] for v in range(4)}
    k33 = {v: [w for w in range(6) if (w < 3) != (v < 3)] for v in range(6)}
    for graph, planar_count in ((k4, 2), (k33, 0)):
        accepted = 0
        # Fixing each ring's first neighbour, the permutations of the rest are its cyclic
        # orders.
        for orders in itertools.product(*(itertools.permutations(ws[1:])
                                          for ws in graph.values())):
            system = {v: [ws[0], *rest] for (v, ws), rest in zip(graph.items(), orders,
                                                                  strict=True)}
            emb = nx.PlanarEmbedding()
            for v, ws in system.items():
                for k, w in enumerate(ws):
                    emb.add_half_edge(v, w, cw=ws[k - 1] if k else None)
            try:
                emb.check_structure()
                theirs = True
            except nx.NetworkXException:
                theirs = False
            try:
                check_planar(system)
                ours = True
            except InternalConsistencyError:
                ours = False
            assert ours == theirs, system
            accepted += ours
        assert accepted == planar_count  # the mirror images of K4's one embedding


def test_check_planar_refuses_a_half_edge_without_twin_or_a_double_neighbour():
    with pytest.raises(InternalConsistencyError, match="has no twin"):
        check_planar({0: [1, 2], 1: [0], 2: []})
    with pytest.raises(InternalConsistencyError, match="appears twice"):
        check_planar({0: [1, 1], 1: [0, 0]})


# -- Minkowski sum is commutative: the same Γ whichever curve comes first ----------------

@pytest.mark.parametrize(
    ("a", "b", "window"),
    [
        ("t, 2*t**2", CIRCLE, ("-1", "1", "-9/10", "2")),
        # Regression: a duplicated witness made F = F_true² (D = 0, no lines) in one order.
        ("t, 2*t**2 + t**3", CIRCLE, ("-1", "1", "-9/10", "2")),
        (STAR_B, STAR_A, STAR_WINDOW),
    ],
)
def test_sweep_does_not_depend_on_the_order_of_the_curves(a, b, window):
    one = minkowski_sum(a, b, window).sweep
    other = minkowski_sum(b, a, window).sweep
    assert [x == y for x, y in zip(one.lines, other.lines, strict=True)] == [True] * len(one.lines)
    assert Counter(a.strip for a in one.arcs) == Counter(a.strip for a in other.arcs)
    assert one.face_count == other.face_count
    kinds = Counter(v.kind for v in one.vertices.values())
    assert kinds == Counter(v.kind for v in other.vertices.values())


# -- 4. Property-based: polynomial curve ⊕ circle or ellipse -------------------------------

WINDOWS = [("-1", "1", "-1", "2"), ("-1", "1", "-9/10", "2"), ("-3/4", "5/4", "-7/8", "3/2")]
OTHERS = {
    "circle 1/3": lambda: Curve.circle(fmpq(1, 3)),
    "circle 1/2": lambda: Curve.circle(fmpq(1, 2)),
    "circle 1": lambda: Curve.circle(1),
    "ellipse 1/2, 1/3": lambda: Curve.ellipse(fmpq(1, 2), fmpq(1, 3)),
}


def test_random_sums_satisfy_the_invariants():
    stats = Counter()

    @fixed_examples(8)
    @given(
        a=st.integers(1, 3),
        b=st.integers(-1, 1),
        other=st.sampled_from(sorted(OTHERS)),
        window=st.sampled_from(WINDOWS),
    )
    def check(a, b, other, window):
        stats["total"] += 1
        curve = Curve.parse(f"t, {a}*t**2 + {b}*t**3")
        try:
            sw = minkowski_sum(curve, OTHERS[other](), window).sweep
            sw.arcs  # noqa: B018 - builds the graph
        except (NonGenericError, WindowError):
            stats["refused"] += 1
            assume(False)
        check_euler(sw)
        check_arcs(sw)
        assert sw.lines[0] == q(window[0]) and sw.lines[-1] == q(window[1])

    check()
    assert stats["total"] >= 4
    assert stats["refused"] * 2 <= stats["total"], stats


def test_regression_reprs_of_arcs_polylines_and_pairs_are_short(star):
    # Issue 31: s.boundary(), s.internal_edges() printed 94,000 characters in a REPL (every
    # arc's pairs printed their charts' whole curves); an arc, a vertex, a polyline and a
    # pair now say what they are in one short line.
    text = repr((star.boundary(), star.internal_edges()))
    assert len(text) < 5000
    arc = star.boundary()[0]
    assert repr(arc) == (f"Arc({arc.id}, strip {arc.strip}, {arc.left} → {arc.right}, "
                         f"{'rising' if arc.y_direction > 0 else 'falling'})")
    line = star.boundary_polylines(1e-6)[0]
    assert repr(line) == (f"Polyline(arc {line.arc.id}, {len(line.points)} points, "
                          f"bound {line.bound:.2g})")
    cusp = next(p for p in star.characteristic_points() if p.kind == "cusp")
    assert repr(cusp.preimages[0]).startswith("Preimage(u: θ=")
    assert all(len(repr(v)) < 120 for v in star.sweep.vertices.values())


@pytest.mark.parametrize("polygon, pen", [
    ([(0, 0), (7, 1), (3, 2), (6, 6), (2, 3), (0, 5)], "cos(t)/2, sin(t)/2"),  # reflex corners
    ([(0, 0), (4, 0), (4, 3), (0, 3)], "cos(t), sin(t)/2"),  # an ellipse pen
])
def test_samples_along_pieces_are_the_points_of_the_strip_fibers(polygon, pen):
    """A filled polygon ⊕ conic's strips take their samples along the pieces (closed
    forms: edges' offsets and the corners' copies, Sweep._samples): on every strip they
    are exactly the pairs of the fiber of its sample line, bottom to top, and every
    strip was sampled so but those where a corner's copy has two arcs (around its
    vertical tangent: two roots in its range), which take the fiber."""
    from minkowski_exact.curves import PiecewiseCurve

    s = minkowski_sum(PiecewiseCurve.polygon(polygon), pen, filled=True)
    sw = s.sweep
    sw.arcs  # noqa: B018 (builds the graph)
    env, followed = sw.envelope, 0
    for i, c in enumerate(sw.strip_x):
        arcs = sorted((a for a in sw.arcs if a.strip == i),
                      key=lambda a: sw.vertices[a.sample].y.mid())
        fiber = sw.points_across(c)
        assert len(fiber) == len(arcs)
        for arc, pair in zip(arcs, fiber, strict=True):
            assert arc.sample_pair.same_as(pair)
        pieces = Counter((id(a.left_pair.chart_a), id(a.left_pair.chart_b)) for a in arcs)
        along = all(env.along_piece(a.left_pair, c) is not None for a in arcs)
        assert along == all(n == 1 for n in pieces.values())
        followed += along
    assert followed >= len(sw.strip_x) - 4


def test_regression_a_sample_line_through_a_whole_copys_point_at_infinity():
    """The curve sum of a pentagon and a circle of radius 1/3 samples a strip on x = 2,
    which meets the copy of the circle at the corner (11/5, 23/5) at its parameter's
    point at infinity (θ = π) and at v = 3/4: the copy's main chart has one root there,
    but its two arcs are two points. A sample taken along such a piece gave both arcs
    the one root (\"two points of the envelope cannot be ordered\"); whole copies are
    sampled by the fiber."""
    from minkowski_exact.curves import PiecewiseCurve

    s = minkowski_sum(PiecewiseCurve.polygon([(0, 0), (5, 1), (2, 2), (4, 5), (0, 3)]),
                      "cos(t)/3, sin(t)/3")
    assert fmpq(2) in s.sweep.strip_x
    assert (len(s.sweep.arcs), len(s.faces())) == (218, 9)  # (the fiber-sampled sweep)


def test_a_corners_copy_on_lines_is_its_composed_fiber():
    """Fibers.copy_on_lines (a corner's copy of a circle pinned to a rational end: one
    polynomial in its parameter) finds on every candidate line of a filled polygon ⊕
    disk the pairs the composed system finds, on the same lines."""
    from minkowski_exact.curves import PiecewiseCurve
    from minkowski_exact.envelope.pieces import is_end_copy

    s = minkowski_sum(PiecewiseCurve.polygon([(0, 0), (7, 1), (3, 2), (6, 6), (2, 3), (0, 5)]),
                      "cos(t)/2, sin(t)/2", filled=True)
    from minkowski_exact.algebra.polys import mpoly_ring
    from minkowski_exact.algebra.real_algebraic import real_roots
    from minkowski_exact.convolution import RING_NAMES

    fibers = s.sweep.envelope.fibers
    lines, compared = fibers.lines, 0
    ring, x_range = mpoly_ring(RING_NAMES), s.sweep.envelope.window.x_range
    # the candidate lines, and the sweep's lines by their minimal polynomials (fiber_at)
    systems = [(f.polynomial, f.roots, lines.sorted_line_roots) for f in lines.candidates]
    for line in s.sweep.lines:
        if lines.candidate_place(line) is not None:
            continue  # solved with its candidate factor
        minimal = line.minimal_polynomial()
        roots = real_roots(minimal, *x_range)
        systems.append((ring.from_dict({(i, 0, 0, 0): c for i, c in enumerate(minimal.coeffs())
                                        if c != 0}), roots, lines.sorted_line_roots.plus(roots)))
    for m, roots, all_roots in systems:
        outside = lines.roots_outside(m)
        for ca, cb in fibers.pieces.over_lines(fibers.pieces.pieces, roots):
            if not is_end_copy(ca, cb):
                continue
            direct = fibers.copy_on_lines(m, roots, all_roots, outside, ca, cb)
            general = fibers.composed(m, roots, all_roots, outside, ca, cb,
                                      fibers.critical_pairs_on(m))
            if direct is None:
                continue  # a vertical tangent on a line: left to the composed system
            assert [k for k, _ in direct] == [k for k, _ in general]
            assert all(p.same_as(q) for (_, p), (_, q) in zip(direct, general, strict=True))
            compared += 1
    assert compared >= 20


def _line_systems(s):
    """(m, roots, all_roots) of every candidate factor (its roots together and each
    alone) and of every other sweep line (its minimal polynomial's roots in the window)."""
    from minkowski_exact.algebra.polys import mpoly_ring
    from minkowski_exact.algebra.real_algebraic import real_roots
    from minkowski_exact.convolution import RING_NAMES

    lines = s.sweep.envelope.fibers.lines
    ring, x_range = mpoly_ring(RING_NAMES), s.sweep.envelope.window.x_range
    systems = [(f.polynomial, roots, lines.sorted_line_roots) for f in lines.candidates
               for roots in (f.roots, *([r] for r in f.roots))]
    for line in s.sweep.lines:
        if lines.candidate_place(line) is None:
            minimal = line.minimal_polynomial()
            roots = real_roots(minimal, *x_range)
            m = ring.from_dict({(i, 0, 0, 0): c for i, c in enumerate(minimal.coeffs()) if c})
            systems.append((m, roots, lines.sorted_line_roots.plus(roots)))
    return systems


def test_a_monotone_arc_on_lines_is_its_solved_fiber():
    """Fibers.monotone_arc (an edge's offset, a corner's copy without a vertical tangent:
    one arc, x monotone between two found ends) answers on a line outside its x-range
    with nothing, on an end's line with that end and, for an edge's offset, on a line
    crossing it inside with its crossing (an implicit number), as the composed system
    does on every candidate and sweep line of a filled reflex hexagon ⊕ disk; lines
    crossing a corner's copy inside are left to the solvers, and the copies that turn
    are not arcs."""
    from minkowski_exact.curves import PiecewiseCurve

    s = minkowski_sum(PiecewiseCurve.polygon([(0, 0), (7, 1), (3, 2), (6, 6), (2, 3), (0, 5)]),
                      "cos(t)/2, sin(t)/2", filled=True)
    fibers = s.sweep.envelope.fibers
    pieces = fibers.pieces.pieces
    arcs = {id(p): fibers.monotone_arc(*p) for p in pieces}
    bent = [p for p in pieces if (id(p[0]), id(p[1])) in fibers._bent]
    assert bent and all(arcs[id(p)] is None for p in bent)
    ends = outside = inside = crossings = implicit = 0
    for m, roots, all_roots in _line_systems(s):
        lines_out = fibers.lines.roots_outside(m)
        for piece in fibers.pieces.over_lines(pieces, roots):
            arc = arcs[id(piece)]
            found = None if arc is None else arc.on_lines(roots)
            if found is None:
                inside += arc is not None
                continue
            general = sorted(((k, p) for k, p in fibers.composed(
                m, roots, all_roots, lines_out, *piece, fibers.critical_pairs_on(m))
                if fibers.bounding(p)), key=lambda item: item[0])
            found = sorted(found, key=lambda item: item[0])
            # (counted first: the exact comparison makes an implicit number exact)
            implicit += sum(p.u.is_implicit or p.v.is_implicit for _, p in found)
            assert [k for k, _ in found] == [k for k, _ in general]
            assert all(p.same_as(q) for (_, p), (_, q) in zip(found, general, strict=True))
            at_ends = sum(any(p is e for e in arc.ends) for _, p in found)
            ends += at_ends
            crossings += len(found) - at_ends
            outside += len(roots) - len(found)
    assert ends >= 20 and outside >= 3 and inside >= 5 and crossings >= implicit >= 5
    # the side each end sends its arc to, without a sign: the certified sign's; the
    # ends' x in closed form (a rational parameter and a quadratic one): the x polynomial's
    from minkowski_exact.algebra.real_algebraic import real_roots
    from minkowski_exact.envelope.solving import x_polynomial

    env = s.sweep.envelope
    closed = 0
    for arc in filter(None, arcs.values()):
        assert [env.range_end_side(e) for e in arc.ends] == [1, -1]
        assert [env.geometry.range_end_side(e) for e in arc.ends] == [1, -1]
        for end, x in zip(arc.ends, arc.xs, strict=True):
            general = env.solver.x_among(end, real_roots(x_polynomial(env.pieces, end)))
            assert x == general
            closed += env.solver._x_in_quadratic_field(end) is not None
    assert closed >= 6  # (8: the other ends have both parameters rational)


def test_a_piece_the_window_cuts_is_no_monotone_arc():
    """A piece leaving the window may turn outside it, where no vertical tangent was
    looked for: such a piece is never taken as a monotone arc (its fibers are solved),
    while the same pieces inside a window holding the whole sum are."""
    from minkowski_exact.curves import PiecewiseCurve

    hexagon = PiecewiseCurve.polygon([(0, 0), (7, 1), (3, 2), (6, 6), (2, 3), (0, 5)])
    for window, cut in ((None, False), ((-1, 4, -1, 7), True)):
        s = minkowski_sum(hexagon, "cos(t)/2, sin(t)/2", filled=True, window=window)
        fibers, box = s.sweep.envelope.fibers, s.sweep.envelope.window
        leaving = [p for p in fibers.pieces.pieces
                   if not all(box.contains_box(b) for b in fibers.pieces.envelope_boxes(*p))]
        assert bool(leaving) is cut
        assert all(fibers.monotone_arc(*p) is None for p in leaving)
        assert sum(fibers.monotone_arc(*p) is not None for p in fibers.pieces.pieces) >= 4


@pytest.mark.parametrize("seed, pen", [(7, "cos(t)/2, sin(t)/3"), (11, "3*cos(t)/4, 3*sin(t)/4"),
                                       (19, "cos(t)/3 + 1/5, sin(t)/2")])
def test_monotone_arcs_leave_the_answer_as_the_solvers_give_it(seed, pen, monkeypatch):
    """The fibers taken from monotone arcs (ends and empty lines, no solving) give the same
    planar graph as solving every piece on every line: random simple polygons with reflex
    corners ⊕ ellipses and an off-centre circle, filled — faces, arcs and each face's
    degree, the boundary, and the vertices' balls at 12 digits."""
    from benchmarks.polygon_sums import random_simple
    from minkowski_exact.curves import PiecewiseCurve
    from minkowski_exact.envelope.fibers import Fibers
    from minkowski_exact.serialize import graph_document

    polygon = random_simple(9, seed, 24)

    def document():
        s = minkowski_sum(PiecewiseCurve.polygon(polygon), pen, filled=True)
        return graph_document(s.degrees, 12), sorted(arc.id for arc in s.boundary()), s

    with_arcs, boundary, s = document()
    arcs = [a for p in s.envelope.pieces.pieces if (a := s.envelope.fibers.made_monotone_arc(*p))]
    assert arcs  # the shortcut ran
    monkeypatch.setattr(Fibers, "monotone_arc", lambda self, ca, cb: None)
    monkeypatch.setattr(Fibers, "made_monotone_arc", lambda self, ca, cb: None)
    solved, solved_boundary, _ = document()
    assert with_arcs == solved and boundary == solved_boundary


def test_regression_telling_points_apart_leaves_an_edges_crossing_implicit():
    """Coincidence._decided_exactly asked every parameter of two pairs whether it is
    rational, an edge's crossing with a line (an implicit number) first: that made it
    exact (two resultants and a root isolation, 24 times on an offset of 48 corners)
    though the other parameter, known irrational, decides. Known numbers go first now."""
    from minkowski_exact.algebra.real_algebraic import RealAlgebraic, affine_over_quadratic
    from minkowski_exact.curves import PiecewiseCurve
    from minkowski_exact.envelope.records import Preimage

    s = minkowski_sum(PiecewiseCurve.polygon([(0, 0), (5, 1), (2, 4)]), "cos(t)/2, sin(t)/3",
                      filled=True)
    env = s.envelope
    ca, cb = next(p for p in env.pieces.pieces if env.solver.pinned(*p) is not None)
    root = env.solver.pinned(ca, cb).roots[0]
    line = RealAlgebraic(fmpz_poly([-3, 0, 1]), 1, 2)  # x = √3
    crossing = affine_over_quadratic(line, (fmpq(1), fmpq(0)), (fmpq(0), fmpq(1)), root)
    p = Preimage(ca, cb, crossing, root, {})
    assert root.as_rational() is None and crossing.is_implicit
    assert env.fibers.coincidence._decided_exactly(p, p, line) is None
    assert crossing.is_implicit
