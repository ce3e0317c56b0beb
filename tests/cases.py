"""Inputs and independent checks shared by the test modules (import them from here).

* The paper's examples as curve specs: the star (Examples 1 and 3) is ``STAR_A`` ⊕ ``STAR_B``
  (unit circle ⊕ (t, t⁴)) in ``STAR_WINDOW``, on the command line ``STAR_ARGS``; the two
  circles of Example 2 are ``CIRCLE`` ⊕ ``HALF_CIRCLE``. The analyses built from them once
  per module are the fixtures ``star`` and ``circles`` of tests/conftest.py.
* Exact conversions that do not go through the library: :func:`q` (to fmpq) and
  :func:`rational` (to a SymPy rational), both by way of :class:`fractions.Fraction`.
* Covering degrees counted independently of the library, with SymPy's exact real roots
  (:func:`count_around_circle`, :func:`star_count`, :func:`ellipse_count`).
* Invariants every analysis must satisfy: :func:`check_faces` (face degrees, Lemma 5, the
  boundary split of §7 step 3) and :func:`check_euler` (Euler's formula for the sweep's
  embedding).
* :func:`rounded_rectangle`: a rectangle with corners rounded to quarter circles.
* :func:`fixed_examples`: hypothesis settings for the tests that fix their own examples.
* :func:`one_glyph_font`: a TrueType font of one glyph, made with fontTools' FontBuilder.
* :func:`dxf_rings`: the rings of a DXF region file, its lines and arcs flattened by ezdxf.
"""

from __future__ import annotations

from collections import Counter
from fractions import Fraction
from typing import Any

import networkx as nx
import sympy
from flint import arb, fmpq
from hypothesis import HealthCheck, settings

from minkowski_exact import MinkowskiSumAnalysis
from minkowski_exact.algebra.real_algebraic import RealAlgebraic
from minkowski_exact.curves import PiecewiseCurve
from minkowski_exact.sweep import Sweep, rotation

# -- curve specs and windows ------------------------------------------------------------

#: The unit circle.
CIRCLE = "cos(t), sin(t)"
#: The circle of radius 1/2 about the origin (CIRCLE ⊕ HALF_CIRCLE: paper Example 2).
HALF_CIRCLE = "1/2*cos(t), 1/2*sin(t)"
#: The star (paper Examples 1 and 3): unit circle ⊕ (t, t⁴) in the window
#: [-1/4, 1/4] × [3/4, 5/4].
STAR_A, STAR_B = CIRCLE, "t, t**4"
STAR_WINDOW = ("-1/4", "1/4", "3/4", "5/4")
#: The star's curves and window as command-line arguments (after the subcommand).
STAR_ARGS = [STAR_A, STAR_B, "--window", *STAR_WINDOW]
#: The triangle (0, 0), (2, 1), (1, 3) as three straight pieces (three corners).
TRIANGLE = "2*t, t; t in [0, 1] | 2 - t, 1 + 2*t; t in [0, 1] | 1 - t, 3 - 3*t; t in [0, 1]"

#: The parameter of the independent counts.
U = sympy.Symbol("u")


# -- exact conversions ----------------------------------------------------------------------


def q(value: object) -> fmpq:
    """An exact fmpq from an int, a Fraction, an fmpq or a string such as '-3/4' or '0.95'."""
    f = Fraction(str(value))
    return fmpq(f.numerator, f.denominator)


def rational(value: object) -> sympy.Rational:
    """The same exact value as :func:`q`, as a SymPy rational."""
    f = Fraction(str(value))
    return sympy.Rational(f.numerator, f.denominator)


def refined_ball(value: RealAlgebraic, bits: int) -> arb:
    """A ball around a real algebraic number after refining it to about ``bits`` bits."""
    value.refine_bits(bits)
    return value.to_arb()


# -- covering degrees counted with SymPy -----------------------------------------------------


def distinct_real_roots(expr: sympy.Expr) -> int:
    """The number of distinct real roots of a polynomial in U, asserting they are simple
    (a multiple real root would put the point on Γ, where the degree is undefined)."""
    poly = sympy.Poly(sympy.expand(expr), U)
    roots = sympy.real_roots(poly)
    assert len(set(roots)) == len(roots), f"multiple real root: the test point lies on Γ ({poly})"
    return len(roots)


def count_around_circle(x_of_u: sympy.Expr, y_of_u: sympy.Expr, r: object, z) -> int:
    """Independent degree of (polynomial curve u ↦ (x(u), y(u)), u ∈ ℝ) ⊕ circle(r) at z:
    the real roots u of |z − α(u)|² − r²."""
    zx, zy = (rational(c) for c in z)
    return distinct_real_roots((zx - x_of_u) ** 2 + (zy - y_of_u) ** 2 - rational(r) ** 2)


def star_count(z) -> int:
    """Independent degree of the star: the circle is the unit circle, the other curve
    (v, v⁴), so the count is the real roots v of (x − v)² + (y − v⁴)² − 1 (degree 8)."""
    return count_around_circle(U, U**4, 1, z)


def ellipse_count(a: object, b: object, r: object, z) -> int:
    """Independent degree of ellipse(a, b) ⊕ circle(r) at z: α(u) = (a(1−u²), 2bu)/(1+u²)
    is cleared of its denominator, and u = ∞ (θ = π, α = (−a, 0)) is added by hand."""
    a, b, r = rational(a), rational(b), rational(r)
    zx, zy = (rational(c) for c in z)
    w = 1 + U**2
    poly = (zx * w - a * (1 - U**2)) ** 2 + (zy * w - 2 * b * U) ** 2 - r**2 * w**2
    count = distinct_real_roots(poly)
    if (zx + a) ** 2 + zy**2 == r**2:  # the coefficient of u⁴: a root at u = ∞
        assert sympy.Poly(sympy.expand(poly), U).degree() == 3, "double root at infinity"
        count += 1
    return count


# -- invariants of every analysis --------------------------------------------------------------


def check_faces(s: MinkowskiSumAnalysis, count=None) -> None:
    """Invariants of every analysis: each bounded face's degree equals the exact count at
    its sample (and the independent ``count`` if given), degrees are ≥ 0, the faces on
    the two sides of every arc differ by exactly 2 (Lemma 5), and the boundary /
    internal split is §7 step 3."""
    faces = s.faces()
    assert faces[-1].unbounded and not any(f.unbounded for f in faces[:-1])
    assert [f.id for f in faces] == list(range(len(faces)))
    for f in faces[:-1]:
        assert f.degree is not None and f.degree >= 0
        assert s.degree_at(f.sample) == f.degree
        if count is not None:
            assert count(f.sample) == f.degree, f"face {f.id} at {f.sample}"
        for cell in f.cells:
            assert cell.degree == f.degree
    boundary = {a.id for a in s.boundary()}
    internal = {a.id for a in s.internal_edges()}
    assert boundary.isdisjoint(internal)
    assert boundary | internal == {a.id for a in s.edges()}
    for arc in s.edges():
        below, above = s.degrees.arc_faces(arc)
        assert below.id != above.id
        assert abs(below.degree - above.degree) == 2, f"arc {arc.id}: {below} | {above}"
        assert (arc.id in boundary) == ((below.degree == 0) != (above.degree == 0))


def undirected(sw: Sweep) -> nx.Graph:
    """The sweep's graph without its rotation system."""
    emb = sw.graph()
    g = nx.Graph()
    g.add_nodes_from(emb.nodes)
    g.add_edges_from(emb.edges())
    return g


def check_euler(sw: Sweep) -> tuple[int, int]:
    """Euler's formula for the embedding, recomputed from the rotation system: every
    component with edges is a sphere (E_i − V_i + 2 face cycles), and in the plane
    V − E + F = 1 + C. Returns (F, C)."""
    emb = sw.graph()
    emb.check_structure()
    # The sweep runs on its own rotation system; networkx's embedding is the same one.
    assert rotation(emb) == sw.rotation_system
    assert rotation(sw.framed[1]) == sw.framed_rotation[1]
    sw.framed[1].check_structure()
    for v, w in emb.edges():
        assert emb.has_edge(w, v), "half-edge without twin"
    g = undirected(sw)
    v_count, e_count = g.number_of_nodes(), g.number_of_edges()
    assert 2 * e_count == emb.number_of_edges()
    seen: set[tuple] = set()
    cycles: dict[int, int] = Counter()
    component_of = {}
    components = list(nx.connected_components(g))
    for k, comp in enumerate(components):
        for n in comp:
            component_of[n] = k
    for v, w in emb.edges():
        if (v, w) not in seen:
            emb.traverse_face(v, w, mark_half_edges=seen)
            cycles[component_of[v]] += 1
    with_edges = 0
    for k, comp in enumerate(components):
        sub = g.subgraph(comp)
        if sub.number_of_edges():
            with_edges += 1
            assert cycles[k] == sub.number_of_edges() - sub.number_of_nodes() + 2
    faces = sum(cycles.values()) - with_edges + 1
    c = len(components)
    assert v_count - e_count + faces == 1 + c
    assert sw.face_count == faces
    assert sw.faces == [emb.traverse_face(v, w) for v, w in _first_half_edges(emb)]
    return faces, c


def _first_half_edges(emb: nx.PlanarEmbedding) -> list[tuple]:
    """One half-edge per face, the first of each face in ``emb.edges()`` order."""
    seen: set[tuple] = set()
    firsts = []
    for v, w in emb.edges():
        if (v, w) not in seen:
            firsts.append((v, w))
            emb.traverse_face(v, w, mark_half_edges=seen)
    return firsts


# -- hypothesis ------------------------------------------------------------------------------


def fixed_examples(max_examples: int) -> settings:
    """Settings of a property test that fixes its examples whatever the profile:
    ``max_examples`` derandomized examples, no database, no deadline, and filtering and
    slow examples allowed."""
    return settings(
        max_examples=max_examples,
        deadline=None,
        derandomize=True,
        database=None,
        suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow],
    )


def one_glyph_font(glyph: Any) -> Any:
    """A TrueType font (em 1000) whose character 'a' is ``glyph`` (a fontTools
    ``TTGlyphPen(None).glyph()``): the FontBuilder, to change or ``save(path)``."""
    from fontTools.fontBuilder import FontBuilder
    from fontTools.pens.ttGlyphPen import TTGlyphPen

    builder = FontBuilder(1000, isTTF=True)
    builder.setupGlyphOrder([".notdef", "a"])
    builder.setupCharacterMap({ord("a"): "a"})
    builder.setupGlyf({".notdef": TTGlyphPen(None).glyph(), "a": glyph})
    builder.setupHorizontalMetrics({".notdef": (1000, 0), "a": (1000, 0)})
    builder.setupHorizontalHeader(ascent=1000, descent=0)
    builder.setupNameTable({"familyName": "Test", "styleName": "Regular"})
    builder.setupOS2()
    builder.setupPost()
    return builder


def dxf_rings(doc: Any, distance: float = 1e-9) -> list[list[tuple[float, float]]]:
    """The closed rings of a DXF's REGION layer, its entities (LINE, ARC, ELLIPSE, SPLINE,
    LWPOLYLINE) in the file's order joined end to end: a curve's points on it, within
    ``distance`` of it (ezdxf's ``flattening``; not its paths, whose cubic Béziers are
    off a circle by about 3·10⁻⁴ of the radius), reversed where the path runs clockwise
    (DXF arcs run counter-clockwise)."""
    import math

    def points_of(entity: Any) -> list[tuple[float, float]]:
        if entity.dxftype() == "LINE":
            return [(entity.dxf.start.x, entity.dxf.start.y), (entity.dxf.end.x, entity.dxf.end.y)]
        if entity.dxftype() in ("ARC", "ELLIPSE", "SPLINE"):
            return [(v.x, v.y) for v in entity.flattening(distance)]
        return [(x, y) for x, y, *_ in entity.get_points()]

    rings: list[list[tuple[float, float]]] = []
    ring: list[tuple[float, float]] = []
    for entity in doc.modelspace().query('*[layer=="REGION"]'):
        points = points_of(entity)
        if ring and math.dist(ring[-1], points[0]) > 1e-9 >= math.dist(ring[-1], points[-1]):
            points.reverse()
        if ring and math.dist(ring[-1], points[0]) > 1e-9:
            rings.append(ring)
            ring = []
        ring += points[1:] if ring else points
    return [*rings, ring] if ring else rings


def rounded_rectangle(w: Fraction, h: Fraction, r: Fraction) -> PiecewiseCurve:
    """The rectangle [-w, w] × [-h, h] with corners rounded to radius r < min(w, h),
    counter-clockwise: four sides joined smoothly to four quarter circles."""
    a, b = w - r, h - r
    return PiecewiseCurve.parse(
        f"{w}, {-b} + {2 * b}*t; t in [0, 1] | "
        f"{a} + {r}*cos(t), {b} + {r}*sin(t); t in [0, pi/2] | "
        f"{a} - {2 * a}*t, {h}; t in [0, 1] | "
        f"{-a} + {r}*cos(t), {b} + {r}*sin(t); t in [pi/2, pi] | "
        f"{-w}, {b} - {2 * b}*t; t in [0, 1] | "
        f"{-a} + {r}*cos(t), {-b} + {r}*sin(t); t in [pi, 3*pi/2] | "
        f"{-a} + {2 * a}*t, {-h}; t in [0, 1] | "
        f"{a} + {r}*cos(t), {-b} + {r}*sin(t); t in [-pi/2, 0]")
