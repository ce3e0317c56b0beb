"""Minkowski products (paper §8): α ⊗ β with complex multiplication.

The unit circle times the circle of radius 1/2 centred at 2 is the annulus
3/2 ≤ |z| ≤ 5/2: multiplying by e^{iθ} rotates, so f(θ, φ) = z has two solutions
(θ, φ) when 3/2 < |z| < 5/2 (two angles φ with |β(φ)| = |z|) and none outside.
"""

from __future__ import annotations

import itertools
from collections import Counter

import pytest
import sympy as sp
from flint import fmpq

from minkowski_exact import NonGenericError, minkowski_product
from minkowski_exact.algebra.polys import irreducible_factors
from tests.cases import CIRCLE, rational

OFF_CENTRE = "2 + cos(t)/2, sin(t)/2"


@pytest.fixture(scope="module")
def annulus():
    return minkowski_product(CIRCLE, OFF_CENTRE)


def _closed_form_degree(x: fmpq, y: fmpq) -> int:
    r2 = x * x + y * y
    return 2 if fmpq(9, 4) < r2 < fmpq(25, 4) else 0


def test_annulus_envelope_is_the_two_circles(annulus):
    """F = (4|z|² − 9)(4|z|² − 25): the circles |z| = 3/2 and |z| = 5/2, nothing else."""
    x, y = sp.symbols("x y")
    expected = sp.expand((4 * (x**2 + y**2) - 9) * (4 * (x**2 + y**2) - 25))
    f = sp.sympify(str(annulus.implicit_equation()).replace("^", "**"))
    assert sp.simplify(f / expected).is_Rational


def test_annulus_characteristic_points_are_the_eight_turning_points(annulus):
    points = annulus.characteristic_points()
    assert Counter(p.kind for p in points) == {"turning_horizontal": 4, "turning_vertical": 4}
    expected = {(0, fmpq(s * r, 2)) for s in (-1, 1) for r in (3, 5)}
    expected |= {(b, a) for a, b in expected}
    found = set()
    for p in points:
        hit = [(ex, ey) for ex, ey in expected if p.x.contains(ex) and p.y.contains(ey)]
        assert len(hit) == 1
        found.add(hit[0])
        assert annulus.envelope.exact_x(p) == hit[0][0]
    assert found == expected


def test_annulus_degrees_both_ways(annulus):
    """Face degrees (crossing rule, logarithmic curvature) = exact counts = closed form."""
    assert sorted(f.degree for f in annulus.faces()) == [0, 0, 0, 2]
    for face in annulus.faces():
        if face.sample is not None:
            assert face.degree == _closed_form_degree(*face.sample)
    grid = [fmpq(k, 4) for k in range(-11, 12, 3)]
    for x, y in itertools.product(grid, grid):
        r2 = x * x + y * y
        if r2 in (fmpq(9, 4), fmpq(25, 4)):
            continue
        assert annulus.degree_at((x, y)) == _closed_form_degree(x, y)


def _independent_count(zx: fmpq, zy: fmpq) -> int:
    """Pairs (θ, φ) with (2 + e^{iθ}/2)·β(φ) = z, β = (1 + cos φ/2, 1 + sin φ/4): z/β(φ)
    must lie on the circle |w − 2| = 1/2, i.e. |z − 2β|² = |β|²/4 (then θ is unique). Real
    roots in s = tan(φ/2) counted by SymPy, plus φ = π checked by hand."""
    s = sp.symbols("s", real=True)
    c, si = (1 - s**2) / (1 + s**2), 2 * s / (1 + s**2)
    zx, zy = rational(zx), rational(zy)

    def condition(bx, by):
        return (zx - 2 * bx) ** 2 + (zy - 2 * by) ** 2 - (bx**2 + by**2) / 4

    numerator = sp.Poly(sp.numer(sp.together(condition(1 + c / 2, 1 + si / 4))), s)
    at_pi = condition(sp.Rational(1, 2), 1) == 0
    return len(sp.real_roots(numerator)) + int(at_pi)


def test_generic_product_degrees_against_an_independent_count():
    """Two circles off the origin (J is a genuine curve here, with cusps): every face's
    degree equals a SymPy count of the preimages of its sample point."""
    prod = minkowski_product("2 + cos(t)/2, sin(t)/2", "1 + cos(t)/2, 1 + sin(t)/4")
    faces = prod.faces()
    assert sorted(f.degree for f in faces) == [0, 0, 2, 4]
    for face in faces:
        assert face.sample is not None
        assert face.degree == _independent_count(*face.sample)
    kinds = Counter(p.kind for p in prod.characteristic_points())
    assert kinds["cusp"] == 4 and kinds["self_intersection"] == 0
    # The product is commutative: the same envelope with the curves swapped.
    swapped = minkowski_product("1 + cos(t)/2, 1 + sin(t)/4", "2 + cos(t)/2, sin(t)/2")
    assert irreducible_factors(swapped.implicit_equation()) == irreducible_factors(
        prod.implicit_equation())
    assert sorted(f.degree for f in swapped.faces()) == [0, 0, 2, 4]


@pytest.mark.parametrize("curve", [
    "cos(t), 1 + sin(t)",    # through 0 at t = -π/2
    "1 + cos(t), sin(t)",    # through 0 at t = π, the chart at infinity
    "t, t**2",               # through 0 at t = 0
])
def test_curves_through_the_origin_are_refused(curve):
    with pytest.raises(NonGenericError, match="origin"):
        minkowski_product(curve, OFF_CENTRE, ("-5", "5", "-5", "5"))


def test_two_circles_about_the_origin_are_degenerate():
    """Both logarithmic Gauss maps are constant (i): J vanishes identically."""
    with pytest.raises(NonGenericError, match="identically"):
        minkowski_product(CIRCLE, "cos(t)/2, sin(t)/2").characteristic_points()


def test_product_of_two_arcs_against_an_independent_count():
    """Half circle α = 2 + e^{iθ}/2, θ ∈ [0, π], times the arc β = (1 + t, t²/2),
    t ∈ [-1, 1]: the end copies are scaled-rotated copies. z = αβ iff w = z/β(t) is on
    |w − 2| = 1/2 with Im w ≥ 0, i.e. |z − 2β|² = |β|²/4 and Im(z·conj β) ≥ 0."""
    prod = minkowski_product("2 + cos(t)/2, sin(t)/2; t in [0, pi]",
                             "1 + t, t**2/2; t in [-1, 1]")
    assert sum(p.kind == "endpoint" for p in prod.characteristic_points()) >= 4
    t = sp.symbols("t", real=True)
    bx, by = 1 + t, t**2 / 2
    faces = prod.faces()
    assert sorted(f.degree for f in faces) == [0, 0, 1, 1, 2, 2]
    for face in faces:
        zx, zy = (rational(c) for c in face.sample)
        poly = sp.Poly((zx - 2 * bx) ** 2 + (zy - 2 * by) ** 2 - (bx**2 + by**2) / 4, t)
        count = 0
        for r in sp.real_roots(poly):
            if -1 <= r <= 1 and (zy * bx - zx * by).subs(t, r) >= 0:
                count += 1
        assert face.degree == count


def test_product_of_two_polygons_keeps_the_pairs_of_their_edges():
    """Regression: the shortcut for two polygons' edges (J = α' × β' constant, sums only)
    was taken for a product too, whose J = α'β × αβ' is not constant: every pair of
    edges was dropped. Here J is computed for each pair (its factors in one parameter
    without a zero in the range divided out, as the pieces do)."""
    from minkowski_exact.convolution import MinkowskiProduct
    from minkowski_exact.curves import PiecewiseCurve
    from minkowski_exact.envelope.pieces import Pieces

    a = PiecewiseCurve.polygon([(2, 0), (3, 0), (3, 1)])
    b = PiecewiseCurve.polygon([(1, 1), (2, 1), (2, 3), (1, 2)])
    pieces = Pieces(a, b, MinkowskiProduct())
    varying = [(ca, cb) for ca, cb in pieces.chart_pairs
               if not pieces.jacobian(ca, cb).is_constant()]
    assert len(varying) == 8
    assert pieces.envelope_pairs == varying


def test_regression_edges_on_lines_through_the_origin_were_called_parallel():
    """A product's J vanishes on a pair of edges that both lie on lines through the
    origin (their product is a segment of one line), not on parallel ones: the refusal
    named parallel pieces and sums. (1, 0)-(2, 0) and (1, 1)-(2, 2) are such edges."""
    from minkowski_exact.curves import PiecewiseCurve
    from minkowski_exact.errors import UnsupportedError

    a = PiecewiseCurve.polygon([(1, 0), (2, 0), (2, 1)])
    b = PiecewiseCurve.polygon([(1, 1), (2, 2), (1, 2)])
    with pytest.raises(UnsupportedError, match="line through the origin"):
        minkowski_product(a, b).edges()
