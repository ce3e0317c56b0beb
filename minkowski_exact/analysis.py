"""The public entry point: one object per curve pair and window, every stage on demand.

``minkowski_sum(a, b, window)`` returns a :class:`MinkowskiSumAnalysis`: the envelope
and its characteristic points (:class:`~minkowski_exact.envelope.Envelope`), the sweep
graph (:class:`~minkowski_exact.sweep.Sweep`) and the face degrees
(:class:`~minkowski_exact.degree.Degrees`), each computed the first time it is asked for.

>>> s = minkowski_sum("cos(t), sin(t)", "1/2*cos(t), 1/2*sin(t)")
>>> sorted(f.degree for f in s.faces())
[0, 0, 0, 2]
>>> s.degree_at(("3/4", 0))
2
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from functools import cached_property
from typing import TYPE_CHECKING

from flint import arb

from .algebra.polys import certified_sign, eval_poly_arb
from .convolution import MinkowskiProduct
from .curves import Curve, PiecewiseCurve, parse_curve
from .degree import Degrees, Face, degree_at
from .envelope import Envelope, ball_strings, distinct_pairs, pairs_json, parse_window
from .errors import NonGenericError
from .sweep import Arc, Sweep, Vertex

if TYPE_CHECKING:  # networkx is imported by the sweep, when a graph is built
    import networkx as nx

__all__ = ["MinkowskiSumAnalysis", "OffsetAnalysis", "minkowski_product", "minkowski_sum", "offset"]


def minkowski_sum(
    a: Curve | PiecewiseCurve | str,
    b: Curve | PiecewiseCurve | str,
    window: Sequence[object] | None = None,
    *,
    progress: Callable[[str], None] | None = None,
) -> MinkowskiSumAnalysis:
    """The certified analysis of the Minkowski sum of two curves.

    ``a``/``b`` are :class:`Curve` objects or spec strings; ``window`` is
    ``(xmin, xmax, ymin, ymax)`` of exact rationals (ints, strings, fmpq) or None for a
    window containing the whole envelope of two closed curves.

    >>> s = minkowski_sum("cos(t), sin(t)", "t, t**4", ("-1/4", "1/4", "3/4", "5/4"))
    >>> sorted(p.kind for p in s.characteristic_points()).count("self_intersection")
    6
    """
    ca, cb = _as_curve(a), _as_curve(b)
    return MinkowskiSumAnalysis(ca, cb, parse_window(window), progress=progress)


def minkowski_product(
    a: Curve | PiecewiseCurve | str,
    b: Curve | PiecewiseCurve | str,
    window: Sequence[object] | None = None,
    *,
    progress: Callable[[str], None] | None = None,
) -> MinkowskiSumAnalysis:
    """The certified analysis of the Minkowski product α ⊗ β (complex multiplication,
    paper §8): the same stages as :func:`minkowski_sum`, with the logarithmic Gauss map
    in the Jacobian condition and logarithmic curvatures in the degree-change rule.
    Curves through the origin are refused with :class:`NonGenericError`.

    >>> p = minkowski_product("cos(t), sin(t)", "2 + cos(t)/2, sin(t)/2")
    >>> [p.degree_at(z) for z in ((0, 0), (2, 0), (3, 0))]  # the annulus 3/2 < |z| < 5/2
    [0, 2, 0]
    """
    ca, cb = _as_curve(a), _as_curve(b)
    return MinkowskiSumAnalysis(ca, cb, parse_window(window), MinkowskiProduct(),
                                progress=progress)


class MinkowskiSumAnalysis(Envelope):
    """Envelope, graph, degrees and boundary of α ⊕ β (or of another convolution, such
    as the product α ⊗ β) in a window (see module docstring)."""

    @cached_property
    def polylines(self) -> dict:
        """Certified polylines computed so far, by (arc id, tolerance)."""
        return {}

    @cached_property
    def sweep(self) -> Sweep:
        """The curve description (paper §6)."""
        return Sweep(self)

    @cached_property
    def degrees(self) -> Degrees:
        """The face degrees (paper §7)."""
        return Degrees(self.sweep)

    def graph(self) -> nx.PlanarEmbedding:
        """The planar graph G isotopic to Γ in the window (node attribute ``vertex``)."""
        return self.sweep.graph()

    def edges(self) -> list[Arc]:
        """The monotone arcs of Γ in the window (each is two edges of :meth:`graph`)."""
        return self.sweep.arcs

    def faces(self) -> list[Face]:
        """Faces of G plus the window's frame with their covering degrees; the last one is
        the outside of the window."""
        return self.degrees.faces

    def degree_at(self, point: Sequence[object]) -> int:
        """The covering degree at a rational point (exact count of preimages).

        Raises :class:`~minkowski_exact.errors.OnEnvelopeError` on Γ.
        """
        return degree_at(self, point)

    def boundary(self) -> list[Arc]:
        """The arcs separating a face of degree 0 from a face of non-zero degree."""
        return self.degrees.boundary()

    def internal_edges(self) -> list[Arc]:
        """The arcs between two faces of positive degree (paper §7 step 3, G_i)."""
        return self.degrees.internal()

    def boundary_polylines(self, tol: float = 1e-6):
        """Certified polylines of the boundary arcs (see :mod:`minkowski_exact.export`)."""
        from .export import boundary_polylines

        return boundary_polylines(self, tol)

    def region(self, tol: float = 1e-6):
        """The sum (degree > 0) inside the window as a shapely (Multi)Polygon."""
        from .export import region

        return region(self, tol)

    def faces_geojson(self, tol: float = 1e-6) -> dict:
        """GeoJSON FeatureCollection of the faces with their degrees."""
        from .export import faces_geojson

        return faces_geojson(self, tol)

    def plot(self, out, **options):
        """Write a PNG/SVG picture (see :func:`minkowski_exact.export.plot`)."""
        from .export import plot

        return plot(self, out, **options)

    def graph_json(self, digits: int = 12) -> dict:
        """The ``graph --json`` document of DESIGN.md: vertices, edges, faces."""
        names = {vid: _vertex_name(vid) for vid in self.sweep.vertices}
        vertices = [
            _vertex_json(names[vid], v, digits)
            for vid, v in self.sweep.vertices.items() if vid[0] == "p"
        ]
        edges = []
        for arc in self.edges():
            below, above = self.degrees.arc_faces(arc)
            sample = self.sweep.vertices[arc.sample]
            edges.append({
                "id": arc.id,
                "source": names[arc.left],
                "target": names[arc.right],
                "sample": {"x": str(arc.sample_x), "y": list(ball_strings(sample.y, digits)),
                           "params": pairs_json(distinct_pairs(sample.preimages), digits)},
                "y_direction": arc.y_direction,
                "degree_below": below.degree,
                "degree_above": above.degree,
                "face_below": below.id,
                "face_above": above.id,
                "boundary": self.degrees.is_boundary(arc),
            })
        faces = [
            {"id": f.id, "degree": f.degree, "unbounded": f.unbounded,
             "sample": None if f.sample is None else [str(c) for c in f.sample]}
            for f in self.faces()
        ]
        return {"window": [str(w) for w in self.window], "vertices": vertices,
                "edges": edges, "faces": faces}


def _vertex_name(vid: tuple) -> str:
    return f"{vid[0]}{vid[1]}" if vid[0] == "c" else f"{vid[0]}{vid[1]}.{vid[2]}"


def _vertex_json(name: str, v: Vertex, digits: int) -> dict:
    out = {"id": name, "kind": v.kind, "x": list(ball_strings(v.x, digits)),
           "y": list(ball_strings(v.y, digits)),
           "params": pairs_json(distinct_pairs(v.preimages), digits)}
    if v.also:
        out["also"] = list(v.also)
    return out


def offset(
    curve: Curve | PiecewiseCurve | str,
    d: object,
    window: Sequence[object] | None = None,
    *,
    progress: Callable[[str], None] | None = None,
) -> OffsetAnalysis:
    """The offsets at distance d of a curve: the Minkowski sum with a circle of radius d
    (paper §2.2, Example 2). The untrimmed offset is the envelope (all arcs), the trimmed
    offset its boundary; :meth:`OffsetAnalysis.side` tells the two sides apart.

    >>> o = offset("t, t**2", 1, ("-2", "2", "-3/2", "3"))
    >>> sorted(p.kind for p in o.characteristic_points()).count("cusp")
    2
    """
    from .curves import to_fmpq

    base = _as_curve(curve)
    radius = to_fmpq(d)
    if not radius > 0:
        from .errors import CurveSpecError

        raise CurveSpecError(f"the offset distance must be positive, got {radius}")
    return OffsetAnalysis(base, Curve.circle(radius), parse_window(window), progress=progress)


class OffsetAnalysis(MinkowskiSumAnalysis):
    """A curve ⊕ circle of radius d: the offsets r(t) ± d·n(t) of the curve."""

    def side(self, arc: Arc) -> int:
        """+1 if the arc is the offset on the left of the curve's direction (r + d·n with
        n the tangent turned by +90°), -1 on the right; certified by an arb sign.

        For a closed curve run counter-clockwise, the left side is the inner offset. The
        end caps of a bounded arc and the copies at corners are on neither side: 0.
        """
        pair = arc.sample_pair
        if pair.chart_a.end:
            return 0
        dx, dy, _ = pair.chart_a.curve.derivative()

        def dot(bits: int) -> arb:
            balls = pair.balls(bits)
            tx, ty = eval_poly_arb(dx, balls["u"]), eval_poly_arb(dy, balls["u"])
            cx, cy = pair.chart_b.curve.point_arb(balls["v"])
            return cx * (-ty) + cy * tx

        return certified_sign(dot, self.prec_cap, NonGenericError(
            "an offset arc lies on neither side (degenerate tangent)"))

    def untrimmed(self, tol: float = 1e-6):
        """Certified polylines of every envelope arc with its side: [(side, Polyline)]."""
        from .export import boundary_polylines

        return [(self.side(p.arc), p) for p in boundary_polylines(self, tol, internal=True)]

    def trimmed(self, tol: float = 1e-6):
        """Certified polylines of the true offset (the boundary arcs): [(side, Polyline)]."""
        from .export import boundary_polylines

        return [(self.side(p.arc), p) for p in boundary_polylines(self, tol)]


def _as_curve(curve: Curve | PiecewiseCurve | str) -> Curve | PiecewiseCurve:
    """A curve object, or one parsed from a spec (pieces separated by ``|``)."""
    return curve if isinstance(curve, Curve | PiecewiseCurve) else parse_curve(curve)
