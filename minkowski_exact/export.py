"""Geometry out: certified polylines, shapely polygons, GeoJSON and pictures.

Faces are assembled combinatorially from the framed graph (its face cycles), never by
point-in-polygon tests: each half-edge is replaced by the polyline of its arc (or a straight
window side), so every polygon carries the certified degree of its face. The orientation
of a cycle (outer boundary or hole) is read from the signed area of its polyline, accepted
only when that area exceeds twice the sum of its segments' lengths times their bounds (the
most the approximation can move it); otherwise the arcs of that face alone are approximated
again, :data:`REFINE_FACTOR` times finer, round after round, down to :data:`REFINE_FLOOR`
of the tolerance (then :class:`~minkowski_exact.errors.PrecisionCapError`).

Shapely (extra ``geo``) and matplotlib (extra ``plot``) are imported only when used.

Every function takes the face degrees (:class:`~minkowski_exact.degree.Degrees`, which
hold their sweep and envelope) and optionally a :class:`PolylineCache` shared between
calls, so that an arc is approximated once per tolerance.

>>> from minkowski_exact.analysis import minkowski_sum
>>> s = minkowski_sum("cos(t), sin(t)", "1/2*cos(t), 1/2*sin(t)")
>>> annulus = region(s.degrees, 1e-3)  # area 2π up to tol × boundary length
>>> round(annulus.area, 2), len(annulus.interiors)
(6.28, 1)
"""

from __future__ import annotations

import itertools
import json
import math
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from .approximate import Polyline, PolylineCache, is_straight
from .degree import Degrees, Membership
from .envelope import CharacteristicPoint
from .errors import MissingExtraError, PrecisionCapError
from .frame import IDENTITY, Rotation
from .paths import CurvePath, Segment
from .sweep import Arc, left_face_cycles

__all__ = ["DXF_UNITS", "PolylineCache", "boundary_polylines", "faces_geojson", "plot",
           "region", "view_box", "write_region"]

_MARKERS = {
    "turning_horizontal": ("^", "turning point"),
    "turning_vertical": (">", "turning point"),
    "self_intersection": ("s", "self-intersection"),
    "cusp": ("o", "cusp"),
    "inflection": ("v", "inflection"),
    "endpoint": ("P", "end point"),
    "border": ("D", "border point"),
}


def _shapely():
    try:
        import shapely.geometry
        import shapely.ops
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise MissingExtraError("this needs shapely (the 'geo' extra)") from exc
    return shapely


def _cache(degrees: Degrees, cache: PolylineCache | None) -> PolylineCache:
    return cache if cache is not None else PolylineCache(degrees.sweep)


def boundary_polylines(degrees: Degrees, tol: float = 1e-6, *, internal: bool = False,
                       cache: PolylineCache | None = None,
                       membership: Membership | None = None) -> list[Polyline]:
    """Certified polylines of the boundary arcs (of the curve sum, or of another
    ``membership``'s region; every envelope arc if ``internal``), each within Hausdorff
    distance ``tol`` of its arc; ``Polyline.bound`` is the bound achieved.

    >>> from minkowski_exact.analysis import minkowski_sum
    >>> s = minkowski_sum("cos(t), sin(t)", "1/2*cos(t), 1/2*sin(t)")
    >>> max(p.bound for p in boundary_polylines(s.degrees, 1e-3)) <= 1e-3
    True
    """
    cache = _cache(degrees, cache)
    # Phantom arcs (a corner's copy outside its turning fan) are no envelope arcs.
    arcs = ([a for a in degrees.sweep.arcs if not degrees.phantom(a)] if internal
            else (membership or degrees.membership).boundary())
    return [cache.get(arc, tol) for arc in arcs]


#: A face whose orientation its polylines cannot tell (too thin for the tolerance) has its
#: arcs approximated again this many times finer, round after round, ...
REFINE_FACTOR = 16
#: ... down to this fraction of the tolerance asked for (16⁵ ≈ 10⁶ times finer), below
#: which the face is called degenerate (:class:`~minkowski_exact.errors.PrecisionCapError`).
REFINE_FLOOR = REFINE_FACTOR**-5


class _FaceGeometry:
    """Face cycles of the framed graph (optionally without some arcs) as coordinate rings.

    Every arc starts at the tolerance ``tol``; :meth:`cycles` refines the arcs of a face
    too thin for its orientation to be read (see :data:`REFINE_FLOOR`), so an arc's
    polyline (:meth:`line`) may end finer than ``tol``, never coarser, and both faces
    beside an arc always share its polyline.
    """

    def __init__(self, degrees: Degrees, cache: PolylineCache, tol: float,
                 arcs: Sequence[Arc]):
        self.degrees, self.tol, self.frame, self.cache = degrees, tol, cache.frame, cache
        self.lines = {a.id: cache.get(a, tol) for a in arcs}
        self.arc_tol = {a.id: tol for a in arcs}
        vertices, ring = degrees.sweep.framed_rotation
        self.vertices = vertices
        kept_samples = {a.sample for a in arcs}
        # Dropping an arc removes its sample vertex and the two half-edges through it.
        self.ring = {
            v: [w for w in ws if w[0] != "s" or w in kept_samples]
            for v, ws in ring.items() if v[0] != "s" or v in kept_samples
        }
        self.by_sample = {a.sample: a for a in arcs}
        self._straight_arcs: dict[int, bool] = {}

    def line(self, arc: Arc) -> Polyline:
        """The polyline of ``arc`` the rings are made of (at ``tol`` or finer)."""
        return self.lines[arc.id]

    def _half_edge(self, a: tuple, b: tuple) -> tuple[list[tuple[float, float]], Arc | None]:
        """The points of the half-edge a → b and its arc (None: a straight window side)."""
        for sample, forward in ((b, True), (a, False)):
            arc = self.by_sample.get(sample)
            if arc is None:
                continue
            line = self.lines[arc.id]
            other = a if forward else b
            piece = (line.points[: line.sample_index + 1] if other == arc.left
                     else line.points[line.sample_index:])
            towards_sample = forward
            starts_left = other == arc.left
            # piece runs left to right; orient it from a to b.
            if starts_left != towards_sample:
                piece = list(reversed(piece))
            return piece, arc
        va, vb = self.vertices[a], self.vertices[b]
        ends = [(float(va.x.mid()), float(va.y.mid())), (float(vb.x.mid()), float(vb.y.mid()))]
        return self.frame.back_floats(ends)[0], None

    def rings(self) -> list[tuple[list[tuple], list[tuple[float, float]], float]]:
        """(half-edges, closed coordinate ring, area slack) of each simple face loop, the
        slack bounding how far the polylines can move the ring's area from the exact one.

        A face cycle that passes a vertex twice (a face pinched at a self-intersection) is
        split there into simple loops, so every ring is simple: the face's outer boundary
        and its holes may then touch at that point, as OGC polygons allow.
        """
        out = []
        for cycle in left_face_cycles(self.ring):
            for loop in _simple_loops(cycle):
                twins = set(loop)
                if all((b, a) in twins for a, b in loop):
                    continue  # both sides of dangling edges only: no area
                # Points on a segment between its ends are no vertices of the ring: a
                # straight arc's sample, and a vertex where the ring runs straight on
                # (:meth:`_passes`); the ring starts at a vertex that stays.
                passing = {b for (_, b), (_, c) in zip(loop, loop[1:] + loop[:1], strict=True)
                           if self._passes(b, c)}
                first = next((k for k, (a, _) in enumerate(loop)
                              if a[0] != "s" and a not in passing), None)
                if first is not None:
                    loop = loop[first:] + loop[:first]
                coords: list[tuple[float, float]] = []
                slack = 0.0
                for a, b in loop:
                    pts, arc = self._half_edge(a, b)
                    if arc is not None:
                        # a monotone sub-arc and its chord bound at most the box of
                        # their ends, h·|chord| with h ≤ the bound (or a strip of width
                        # ≤ the bound along the chord): 2·bound·length leaves room for
                        # the points' enclosures and rounding
                        slack += 2 * self.lines[arc.id].bound * _length(pts)
                    new = pts if not coords else pts[1:]
                    if first is not None and (b in passing or (
                            arc is not None and b == arc.sample and self._straight(arc))):
                        new = new[:-1]
                    coords += new
                out.append((loop, coords, slack))
        return out

    def _straight(self, arc: Arc) -> bool:
        """Whether an arc is a segment whose polyline is its chord through its sample
        (asked for every half-edge of a ring: kept by arc)."""
        if arc.id not in self._straight_arcs:
            translates = self.degrees.envelope.convolution.translates_copies
            self._straight_arcs[arc.id] = (len(self.lines[arc.id].points) == 3
                                           and is_straight(arc.sample_pair, translates))
        return self._straight_arcs[arc.id]

    def _passes(self, vertex: tuple, sample: tuple) -> bool:
        """Whether a ring runs straight through ``vertex`` into the arc of ``sample``: the
        vertex has two arcs here, both straight, and one segment goes on (a regular
        crossing: one pair) or two collinear ones meet (their directions parallel,
        exactly)."""
        ring = self.ring.get(vertex, ())
        after = self.by_sample.get(sample)
        if vertex[0] != "p" or len(ring) != 2 or after is None:
            return False
        before = self.by_sample.get(ring[0] if ring[1] == sample else ring[1])
        if before is None or not (self._straight(after) and self._straight(before)):
            return False
        if self.vertices[vertex].kind == "regular":
            return True
        geometry = self.degrees.envelope.geometry
        pieces = [geometry.straight(a.sample_pair.chart_a, a.sample_pair.chart_b)
                  for a in (before, after)]
        if pieces[0] is None or pieces[1] is None:
            return False
        (ax, ay), (bx, by) = pieces[0].direction, pieces[1].direction
        return ax * by == ay * bx

    def cycles(self) -> list[tuple[list[tuple], list[tuple[float, float]], int]]:
        """(half-edges, closed coordinate ring, orientation ±1) of each simple face loop
        (:meth:`rings`), refining the arcs of the loops too thin to tell their
        orientation :data:`REFINE_FACTOR` times, round after round, down to ``tol`` ·
        :data:`REFINE_FLOOR`."""
        while True:
            out, thin = [], set()
            for loop, coords, slack in self.rings():
                orientation = _orientation(coords, slack)
                if orientation:
                    out.append((loop, coords, orientation))
                    continue
                arcs = {arc.id for a, b in loop
                        if (arc := self._half_edge(a, b)[1]) is not None}
                if not arcs:  # window sides only: nothing to refine
                    raise self._too_thin()
                thin |= arcs
            if not thin:
                return out
            self._refine(thin)

    def _too_thin(self) -> PrecisionCapError:
        return PrecisionCapError(
            "a face is too thin to tell its outer boundary from a hole, even with its arcs "
            f"refined to {self.tol * REFINE_FLOOR:.3g} (the floor: {REFINE_FLOOR:.3g} of the "
            f"tolerance {self.tol:.3g})")

    def _refine(self, arc_ids: set[int]) -> None:
        finer = {i: self.arc_tol[i] / REFINE_FACTOR for i in arc_ids}
        if min(finer.values()) < self.tol * REFINE_FLOOR * (1 - 1e-9):
            raise self._too_thin()
        arcs = {arc.id: arc for arc in self.by_sample.values()}
        for i, arc_tol in finer.items():
            self.arc_tol[i] = arc_tol
            self.lines[i] = self.cache.get(arcs[i], arc_tol)
            self._straight_arcs.pop(i, None)  # (its polyline changed)


def _length(points: list[tuple[float, float]]) -> float:
    return sum(math.hypot(x1 - x0, y1 - y0)
               for (x0, y0), (x1, y1) in itertools.pairwise(points))


def _orientation(coords: list[tuple[float, float]], slack: float) -> int:
    """+1 (counter-clockwise), -1 (clockwise) or 0 (undecided) for a closed ring whose
    exact curve's area is within ``slack`` of the polyline's.

    The polyline's own signed area is summed exactly (floats are exact rationals): no
    rounding can flip its sign; only the approximation can move it, by at most ``slack``.

    >>> _orientation([(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)], 0.1)
    1
    >>> _orientation([(0.0, 0.0), (0.0, 1.0), (1.0, 0.0)], 0.6)
    0
    """
    area = _exact_shoelace(coords) / 2
    perimeter = _length([*coords, coords[0]])
    if abs(area) <= slack + 1e-12 * perimeter**2:
        return 0
    return 1 if area > 0 else -1


def _exact_shoelace(coords: list[tuple[float, float]]) -> float:
    """Twice the signed area of a closed float polyline, summed exactly and rounded once:
    each product x0·y1 is the sum of two floats exactly (Dekker's TwoProduct, in numpy,
    exact while every non-zero coordinate lies between 2^-300 and 2^300 in size, which is
    checked) and ``math.fsum`` adds all of them exactly, rounding once. Outside that range
    :func:`_integer_shoelace` decides (three times slower on the 46,000 knots of a round
    offset's ring).

    >>> _exact_shoelace([(0.0, 0.0), (0.1, 0.0), (0.0, 0.3)]) == 0.1 * 0.3
    True
    """
    import numpy as np  # (shapely's dependency: a region needs shapely anyway)

    if not coords:
        return 0.0
    xy = np.asarray(coords, dtype=float)
    size = np.abs(xy[xy != 0])
    if not (np.isfinite(size).all() and (size.size == 0 or (
            size.min() >= 2.0**-300 and size.max() <= 2.0**300))):
        return _integer_shoelace(coords)
    x, y = xy[:, 0], xy[:, 1]
    parts = [*_two_product(x, np.roll(y, -1)), *(-p for p in _two_product(np.roll(x, -1), y))]
    return math.fsum(np.concatenate(parts).tolist())


def _two_product(a: Any, b: Any) -> tuple[Any, Any]:
    """Arrays p, e of floats with p + e = a·b exactly (Dekker: each factor split into
    halves of 26 bits by Veltkamp's constant 2^27 + 1; no overflow nor underflow in the
    range :func:`_exact_shoelace` checks)."""
    def halves(v: Any) -> tuple[Any, Any]:
        c = 134217729.0 * v
        high = c - (c - v)
        return high, v - high

    p = a * b
    (ah, al), (bh, bl) = halves(a), halves(b)
    return p, ((ah * bh - p) + ah * bl + al * bh) + al * bl


def _integer_shoelace(coords: list[tuple[float, float]]) -> float:
    """:func:`_exact_shoelace` in integers: each float is n/2^k, so each product x0·y1 is
    an integer over a power of two; the terms are brought to the largest of those powers
    and added as integers (Python's int / int is correctly rounded).

    >>> _integer_shoelace([(0.0, 0.0), (1e-320, 0.0), (0.0, 3.0)]) == 3 * 1e-320
    True
    """
    ratios = [(x.as_integer_ratio(), y.as_integer_ratio()) for x, y in coords]
    terms: list[tuple[int, int]] = []  # (numerator, denominator: a power of two)
    for ((nx0, dx0), (ny0, dy0)), ((nx1, dx1), (ny1, dy1)) in zip(
            ratios, ratios[1:] + ratios[:1], strict=True):
        terms += [(nx0 * ny1, dx0 * dy1), (-nx1 * ny0, dx1 * dy0)]
    if not terms:
        return 0.0
    common = max(d for _, d in terms)
    return sum(n * (common // d) for n, d in terms) / common


def _polygons(geometry: _FaceGeometry, group_of: Callable[[int], int]) -> dict[int, Any]:
    """Shapely polygons per face group: shell = the counter-clockwise cycle, holes = the
    clockwise ones (the face lies on the left of every cycle)."""
    shapely = _shapely()
    faces = geometry.degrees.half_edge_faces
    outside = len(geometry.degrees.faces) - 1
    shells: dict[int, list] = {}
    holes: dict[int, list] = {}
    for cycle, coords, orientation in geometry.cycles():
        face = faces[cycle[0]]
        if face == outside:
            continue
        key = group_of(face)
        (shells if orientation > 0 else holes).setdefault(key, []).append(coords)
    out = {}
    for key, rings in shells.items():
        # A face may be pinched into several lobes (several outer loops); the holes are
        # cut from their union, which keeps every hole with the lobe around it.
        body = shapely.ops.unary_union([shapely.geometry.Polygon(r) for r in rings])
        cut = [shapely.geometry.Polygon(r) for r in holes.get(key, [])]
        out[key] = body.difference(shapely.ops.unary_union(cut)) if cut else body
    return out


def _simple_loops(cycle: list[tuple]) -> list[list[tuple]]:
    """Split a closed walk of half-edges into loops that visit each vertex once.

    >>> _simple_loops([(0, 1), (1, 2), (2, 1), (1, 0)])
    [[(1, 2), (2, 1)], [(0, 1), (1, 0)]]
    """
    loops = []
    stack: list[tuple] = []
    seen_at: dict = {}
    for a, b in cycle:
        seen_at.setdefault(a, len(stack))
        stack.append((a, b))
        if b in seen_at:
            start = seen_at[b]
            loop = stack[start:]
            del stack[start:]
            for v, _ in loop:
                seen_at.pop(v, None)
            loops.append(loop)
    if stack:
        loops.append(stack)
    return loops


def region(degrees: Degrees, tol: float = 1e-6, cache: PolylineCache | None = None,
           membership: Membership | None = None) -> Any:
    """The Minkowski sum (faces of degree > 0, or the faces of another ``membership``
    such as a filled sum's) inside the window as a shapely (Multi)Polygon with holes;
    only the boundary arcs are approximated (paper §7 step 4)."""
    shapely = _shapely()
    membership = membership or degrees.membership
    # Faces joined across internal arcs (both sides inside) form one region.
    regions = membership.regions()
    geometry = _FaceGeometry(degrees, _cache(degrees, cache), tol, membership.boundary())
    polygons = _polygons(geometry, regions.__getitem__)
    inside = [p for key, p in polygons.items() if membership.inside[key]]
    return shapely.ops.unary_union(inside) if inside else shapely.geometry.Polygon()


def faces_geojson(degrees: Degrees, tol: float = 1e-6,
                  cache: PolylineCache | None = None) -> dict:
    """A GeoJSON FeatureCollection: one Polygon per face inside the window, with its
    covering degree (and sample point) as properties; the faces tile the window."""
    shapely = _shapely()
    cache = _cache(degrees, cache)
    geometry = _FaceGeometry(degrees, cache, tol, degrees.sweep.arcs)
    polygons = _polygons(geometry, lambda face: face)
    features = []
    for key, poly in sorted(polygons.items()):
        face = degrees.faces[key].mapped_back(cache.frame)
        geometry = shapely.geometry.mapping(poly)
        features.append({
            "type": "Feature",
            "geometry": {"type": geometry["type"],
                         "coordinates": _lists(geometry["coordinates"])},
            "properties": {"face": face.id, "degree": face.degree,
                           "sample": [str(c) for c in face.inside_sample]},
        })
    window = degrees.envelope.window.user_box(cache.frame)
    return {"type": "FeatureCollection", "features": features,
            "properties": {"window": [str(w) for w in window], "tolerance": tol}}


def _lists(coords):
    """Shapely's nested coordinate tuples as JSON lists."""
    return [_lists(c) for c in coords] if isinstance(coords[0], tuple | list) and \
        not isinstance(coords[0][0], float | int) else [list(c) for c in coords]


#: The picture: its longer side is FIGURE_INCHES long at DPI dots per inch ...
FIGURE_INCHES, DPI = 7.0, 150
#: ... and its default tolerance this fraction of one of its pixels (of the framed view).
PIXEL_FRACTION = 0.25
#: The view: the bounding box of what is drawn, grown by this fraction of its longer side.
MARGIN = 0.04
#: Characteristic points are marked by default only when there are at most this many.
MAX_MARKED_POINTS = 40


def plot(degrees: Degrees, out: str | Path, *, tol: float | None = None,
         internal: bool = True, title: str | None = None,
         cache: PolylineCache | None = None,
         points: Sequence[CharacteristicPoint] | None = None,
         membership: Membership | None = None,
         mark_points: bool | None = None) -> Path:
    """Draw faces filled by degree (with a legend), the boundary solid, internal envelope
    arcs thin and dashed, and the characteristic ``points`` (default: the envelope's)
    marked as in the paper's Fig. 7; write a PNG or SVG by the file's extension. The
    picture is in the cache's frame (:attr:`PolylineCache.frame`). With a ``membership``
    (a filled sum's), its boundary is drawn solid and its faces of degree 0 are shaded
    as "in the region".

    The view frames what is drawn (the faces of non-zero degree or in the region, the
    arcs drawn, the characteristic points; :func:`view_box`), not the analysis window. The
    tolerance ``tol`` defaults to :data:`PIXEL_FRACTION` of a pixel of that view (the
    longer side :data:`FIGURE_INCHES` at :data:`DPI`); a face too thin for it has its
    arcs refined (:data:`REFINE_FLOOR`). The points are marked if ``mark_points``, or by
    default when there are at most :data:`MAX_MARKED_POINTS`.

    >>> import tempfile, pathlib
    >>> from minkowski_exact.analysis import minkowski_sum
    >>> s = minkowski_sum("cos(t), sin(t)", "1/2*cos(t), 1/2*sin(t)")
    >>> plot(s.degrees, pathlib.Path(tempfile.mkdtemp()) / "a.png").suffix
    '.png'
    """
    membership = membership or degrees.membership
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.patches import Patch
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise MissingExtraError("plotting needs matplotlib (the 'plot' extra)") from exc
    out = Path(out)
    if out.suffix.lower() not in (".png", ".svg"):
        raise ValueError("the picture must be a .png or .svg file")
    env, faces, cache = degrees.envelope, degrees.faces, _cache(degrees, cache)
    points = list(env.characteristic_points() if points is None else points)
    marked = points if (len(points) <= MAX_MARKED_POINTS if mark_points is None
                        else mark_points) else []
    drawn = [a for a in degrees.sweep.arcs if internal or membership.is_boundary(a)]
    xmin, xmax, ymin, ymax = view_box(degrees, cache.frame, membership=membership,
                                      arcs=drawn, points=points)
    side = max(xmax - xmin, ymax - ymin)
    tol = tol or PIXEL_FRACTION * side / (FIGURE_INCHES * DPI)
    geometry = _FaceGeometry(degrees, cache, tol, degrees.sweep.arcs)
    polygons = _polygons(geometry, lambda face: face)
    # the faces of a filled sum's sweep of its bounding pairs only have no degree
    # (Degrees' region mode): they are shaded in or out
    values = sorted({d for k in polygons if (d := faces[k].degree) is not None})
    cmap = plt.get_cmap("Blues", max(len(values), 2) + 1)
    colour: dict[int | None, tuple] = {
        d: cmap(i + 1) if d else (1.0, 1.0, 1.0, 1.0) for i, d in enumerate(values)}
    colour[None] = (1.0, 1.0, 1.0, 1.0)
    fig, ax = plt.subplots(figsize=(FIGURE_INCHES * (xmax - xmin) / side,
                                    FIGURE_INCHES * (ymax - ymin) / side))
    filled_zero = (0.85, 0.85, 0.85, 1.0)  # a face of degree 0 (or none) in a filled sum
    for key, shape in polygons.items():
        degree = faces[key].degree
        shade = filled_zero if membership.inside[key] and not degree else colour[degree]
        # one patch per polygon with its holes cut out (painting the holes white would
        # cover the faces inside them when they are drawn first)
        for polygon in getattr(shape, "geoms", [shape]):
            ax.add_patch(_patch(polygon, shade))
    for arc in drawn:
        boundary = membership.is_boundary(arc)
        xs, ys = zip(*geometry.line(arc).points, strict=True)
        ax.plot(xs, ys, ls="-" if boundary else "--", color="black" if boundary else "0.35",
                lw=1.6 if boundary else 0.7)
    seen = set()
    for p in marked:
        marker, label = _MARKERS[p.kind]
        ax.plot(float(p.x.mid()), float(p.y.mid()), marker, color="crimson", ms=6,
                mfc="none" if p.kind == "cusp" else "crimson",
                label=None if label in seen else label, ls="none")
        seen.add(label)
    handles, _ = ax.get_legend_handles_labels()
    handles += [Patch(facecolor=colour[d], edgecolor="0.5", label=f"degree {d}")
                for d in values]
    if any(membership.inside[k] and not faces[k].degree for k in polygons):
        handles.append(Patch(facecolor=filled_zero, edgecolor="0.5",
                             label="in the filled sum" if degrees.region else
                             "degree 0, in the filled sum"))
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=8)
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("equal")
    ax.set_title(title or f"{env.a.as_sympy()} {env.convolution.symbol} {env.b.as_sympy()}",
                 fontsize=9)
    fig.savefig(out, bbox_inches="tight", dpi=DPI)
    plt.close(fig)
    return out


def view_box(degrees: Degrees, frame: Rotation = IDENTITY, *,
             membership: Membership | None = None, arcs: Sequence[Arc] | None = None,
             points: Sequence[CharacteristicPoint] | None = None
             ) -> tuple[float, float, float, float]:
    """(xmin, xmax, ymin, ymax) of a picture's view in the user's ``frame``: the bounding
    box of the faces of non-zero degree or in the ``membership``'s region and of the
    ``arcs`` (default: all), grown by a :data:`MARGIN` but not beyond the window (a sum
    cut by the window fills it); the window when nothing is drawn.

    Every half-edge of the framed graph is x- and y-monotone in the sweep's frame, so its
    extremes are its end vertices, or, when the sweep ran turned, the turning points
    relative to the user's axes among the characteristic ``points`` (default: the
    envelope's, in the sweep's frame; all lie on arcs beside the faces drawn, and so in
    the box): their midpoints give the box, no polyline is needed. A drawing matter:
    nothing certified depends on it.

    >>> from minkowski_exact.analysis import minkowski_sum
    >>> s = minkowski_sum("cos(t), sin(t)", "1/2*cos(t), 1/2*sin(t)")
    >>> [round(c, 2) for c in view_box(s.degrees)]  # the annulus of radius 3/2, not the window
    [-1.62, 1.62, -1.62, 1.62]
    """
    membership = membership or degrees.membership
    arcs = degrees.sweep.arcs if arcs is None else arcs
    points = degrees.envelope.characteristic_points() if points is None else points
    faces, vertices = degrees.faces, degrees.sweep.framed_rotation[0]
    outside = len(faces) - 1
    ends = {v for arc in arcs for v in (arc.left, arc.right)}
    ends |= {v for edge, face in degrees.half_edge_faces.items() if face != outside
             and (faces[face].degree or membership.inside[face]) for v in edge}
    xy = frame.back_floats([(float(vertices[v].x.mid()), float(vertices[v].y.mid()))
                            for v in ends])[0]
    wx0, wx1, wy0, wy1 = (float(w) for w in degrees.envelope.window.user_box(frame))
    if not xy:
        return wx0, wx1, wy0, wy1
    xy += [(float(p.x.mid()), float(p.y.mid())) for p in points]
    xs, ys = [x for x, _ in xy], [y for _, y in xy]
    pad = MARGIN * max(max(xs) - min(xs), max(ys) - min(ys))
    if not pad:  # a single point: nothing to frame
        return wx0, wx1, wy0, wy1
    # nothing is known outside the window: a margin there would look like degree 0
    return (max(min(xs) - pad, wx0), min(max(xs) + pad, wx1), max(min(ys) - pad, wy0),
            min(max(ys) + pad, wy1))


def _patch(polygon: Any, colour: Any) -> Any:
    """A matplotlib patch of a shapely polygon with holes (oriented for the nonzero
    rule: the shell counter-clockwise, the holes clockwise)."""
    from matplotlib.patches import PathPatch
    from matplotlib.path import Path as MplPath
    from shapely.geometry.polygon import orient

    vertices: list[tuple[float, float]] = []
    codes: list[Any] = []
    for ring in (orient(polygon, 1.0).exterior, *orient(polygon, 1.0).interiors):
        points = list(ring.coords)
        vertices += points
        codes += [MplPath.MOVETO] + [MplPath.LINETO] * (len(points) - 2) + [MplPath.CLOSEPOLY]
    return PathPatch(MplPath(vertices, codes), facecolor=colour, edgecolor="none", lw=0)


#: DXF drawing units by name ($INSUNITS codes): a file is unitless unless units are named.
DXF_UNITS = {"unitless": 0, "in": 1, "ft": 2, "mm": 4, "cm": 5, "m": 6, "um": 13}


def write_region(region_shape: Any | None, out: str | Path, bound: float,
                 internal: Sequence[Polyline] = (), *, units: str = "unitless",
                 curves: Sequence[CurvePath] | None = None) -> Path:
    """Write a region (a shapely (Multi)Polygon, e.g. :func:`region`'s, or None when its
    ``curves`` are written to an SVG or a DXF) to ``.svg`` (one
    path, even-odd filled, in the analysis' coordinates inside a ``scale(1,-1)`` group, so
    that it shows upright and reads back as written: :func:`_region_svg`), ``.dxf``
    (closed polylines on the layer ``REGION``, ezdxf: the ``dxf`` extra) or ``.geojson``;
    ``internal`` polylines go to a group or layer ``INTERNAL``. ``bound`` (the certified
    Hausdorff distance of the boundary to the exact one) goes into the file's metadata.
    A DXF's ``$INSUNITS`` is ``units`` (a key of :data:`DXF_UNITS`; unitless by default:
    the coordinates are the analysis' numbers, in no unit of their own). With ``curves``
    (:func:`~minkowski_exact.paths.boundary_curves` of the region) a DXF's entities are
    its lines, arcs, elliptic arcs, cubics and polylines (LINE, ARC, ELLIPSE, SPLINE,
    LWPOLYLINE) and an SVG's path its ``L``, ``A`` and ``C`` commands (:func:`svg_curves_data`,
    the reader's reconstruction of each arc in the bound; an elliptic arc as its cubics);
    GeoJSON takes the polygons.

    >>> import shapely.geometry, tempfile, pathlib
    >>> square = shapely.geometry.box(0, 0, 1, 1)
    >>> path = write_region(square, pathlib.Path(tempfile.mkdtemp()) / "r.svg", 1e-6)
    >>> "hausdorff-bound" in path.read_text()
    True
    """
    out = Path(out)
    if units not in DXF_UNITS:
        raise ValueError(f"the units are one of {', '.join(DXF_UNITS)}, not {units!r}")
    if region_shape is None and (curves is None or out.suffix.lower() == ".geojson"):
        raise ValueError("a region without its polygons is written from its curves, to "
                         "an SVG or a DXF")
    rings = [] if region_shape is None else [
        list(ring.coords) for polygon in getattr(region_shape, "geoms", [region_shape])
        if not polygon.is_empty for ring in (polygon.exterior, *polygon.interiors)]
    lines = [list(p.points) for p in internal]
    suffix = out.suffix.lower()
    if suffix == ".svg":
        if curves is None:
            region_data = " ".join(_svg_polyline_data(r[:-1], True) for r in rings)
            box = region_shape.bounds if rings and region_shape is not None else None
        else:
            region_data, bound = svg_curves_data(curves)
            box = _curves_box(curves)
        out.write_text(_region_svg(box, region_data, lines, bound))
    elif suffix == ".dxf":
        _region_dxf(out, rings, lines, bound, DXF_UNITS[units], curves)
    elif suffix == ".geojson":
        shapely = _shapely()
        feature = {"type": "Feature", "geometry": shapely.geometry.mapping(region_shape),
                   "properties": {"hausdorff_bound": bound}}
        out.write_text(json.dumps({"type": "FeatureCollection", "features": [feature]},
                                  default=list))
    else:
        raise ValueError("the region is written to a .svg, .dxf or .geojson file")
    return out


def _curves_box(curves: Sequence[CurvePath]) -> tuple[float, float, float, float] | None:
    """A box (xmin, ymin, xmax, ymax) holding boundary curves, for a picture's frame: the
    points of lines and polylines, a cubic's control points (its convex hull holds it), an
    arc's whole circle, an elliptic arc's whole ellipse (half-widths sqrt(mx² + ρ²my²) and
    sqrt(my² + ρ²mx²) for the major axis m and the ratio ρ)."""
    points = []
    for path in curves:
        for s in path.segments:
            points += [s.start, s.end, *s.points]
            if s.kind == "arc" and s.center is not None and s.radius is not None:
                (cx, cy), r = s.center, s.radius
                points += [(cx - r, cy - r), (cx + r, cy + r)]
            if s.kind == "ellipse" and s.center is not None and s.axes is not None:
                (cx, cy), ((mx, my), ratio) = s.center, s.axes
                w, h = math.hypot(mx, ratio * my), math.hypot(my, ratio * mx)
                points += [(cx - w, cy - h), (cx + w, cy + h)]
    if not points:
        return None
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    return min(xs), min(ys), max(xs), max(ys)


def svg_curves_data(curves: Sequence[CurvePath]) -> tuple[str, float]:
    """SVG path data of boundary curves (``L`` for lines and polylines, ``A`` for arcs as
    :attr:`~minkowski_exact.paths.Segment.svg` gives them, ``C`` for cubic Béziers, ``Z``
    closing a path) and the
    proven Hausdorff bound of what a reader draws from them. An arc whose commands have
    no bound within the tolerance asked raises :class:`PrecisionCapError`.

    >>> from minkowski_exact.analysis import minkowski_sum
    >>> s = minkowski_sum("polygon(0 0, 1 0, 1 1, 0 1)", "cos(t)/4, sin(t)/4", filled=True)
    >>> data, bound = svg_curves_data(s.boundary_curves(1e-6))
    >>> data.count(" A "), data.count(" L "), bound < 1e-12
    (4, 4, True)
    """
    parts, bound = [], 0.0
    for path in curves:
        current = path.segments[0].start
        text = [f"M {current[0]!r} {current[1]!r}"]
        # an elliptic arc as its certified cubics (SVG's A of an ellipse is rebuilt by the
        # reader from rounded ends, a bound not computed here)
        for segment in (c for s in path.segments for c in (s.cubics or (s,))):
            # a command starts at the last point written: its gap to the segment's own
            # start (the rounding of one vertex two ways) moves the command that far
            gap = math.dist(current, segment.start) * (1 + 1e-15)
            current = segment.end
            if segment.kind == "arc":
                if segment.svg is None:
                    raise PrecisionCapError(
                        "an arc of the boundary cannot be written as SVG arcs within the "
                        "tolerance (a reader rebuilds them from rounded ends)",
                        hint="write the boundary as polylines (--boundary polyline)")
                through, arc_bound = segment.svg
                r = segment.radius
                text += [f"A {r!r} {r!r} 0 0 {int(segment.ccw)} {x!r} {y!r}"
                         for x, y in through]
                bound = max(bound, arc_bound + gap)
                continue
            if segment.kind == "bezier":  # a reader draws the very cubic proved
                text.append("C " + " ".join(f"{x!r} {y!r}" for x, y in segment.points[1:]))
            else:
                points = segment.points[1:] if segment.kind == "polyline" else (segment.end,)
                text += [f"L {x!r} {y!r}" for x, y in points]
            bound = max(bound, segment.bound + gap)
        parts.append(" ".join(text) + (" Z" if path.closed else ""))
    return " ".join(parts), bound


def _svg_polyline_data(points: Sequence[tuple], close: bool) -> str:
    """SVG path data through float points (``repr``: the exact floats)."""
    text = "M " + " L ".join(f"{x!r} {y!r}" for x, y in points)
    return text + " Z" if close else text


def _region_svg(bounds: tuple[float, float, float, float] | None, region_data: str,
                lines: list[list[tuple]], bound: float) -> str:
    """The SVG document of a region: the path data are the analysis' coordinates (y up)
    as they are, in a group ``y-up`` with ``transform="scale(1,-1)"`` (SVG's y axis
    points down), so that every viewer shows the shape upright and
    :func:`~minkowski_exact.outlines.svg_outline` (which maps SVG's y-down to y-up)
    reads back the coordinates written; the viewBox frames the region, in the flipped
    document's coordinates.

    >>> text = _region_svg((0.0, 1.0, 2.0, 3.0), "M 0.0 1.0 L 2.0 1.0 L 2.0 3.0 Z", [], 1e-6)
    >>> 'viewBox="-0.04 -3.04 2.08 2.08"' in text, 'transform="scale(1,-1)"' in text
    (True, True)
    """
    xmin, ymin, xmax, ymax = bounds if bounds is not None else (0.0, 0.0, 1.0, 1.0)
    pad = 0.02 * max(xmax - xmin, ymax - ymin)
    view = (f"{xmin - pad!r} {-(ymax + pad)!r} {xmax - xmin + 2 * pad!r} "
            f"{ymax - ymin + 2 * pad!r}")
    region_path = region_data
    internal = "".join(f'<path d="{_svg_polyline_data(points, False)}"/>' for points in lines)
    return (f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="{view}">'
            f'<metadata><minkowski-exact hausdorff-bound="{bound!r}"/></metadata>'
            f'<g id="y-up" transform="scale(1,-1)">'
            f'<path id="region" fill="#4a7ab5" fill-rule="evenodd" stroke="none" '
            f'd="{region_path}"/>'
            f'<g id="internal" fill="none" stroke="black" stroke-width="{pad / 20!r}">'
            f"{internal}</g></g></svg>\n")


def _dxf_segments(space: Any, segments: Sequence[Segment], attributes: dict) -> None:
    """A path's segments as DXF entities: LINE, ARC (counter-clockwise, in degrees: a
    clockwise arc from its end to its start), ELLIPSE (centre, major axis, ratio and end
    parameters, counter-clockwise likewise), SPLINE (a cubic Bézier: degree 3, its four
    control points, knots 0 0 0 0 1 1 1 1, the very cubic), LWPOLYLINE."""
    for segment in segments:
        if segment.kind == "line":
            space.add_line(segment.start, segment.end, dxfattribs=attributes)
        elif segment.kind == "arc":
            assert segment.center is not None and segment.radius is not None
            assert segment.angles is not None
            a0, a1 = (math.degrees(a) for a in segment.angles)
            space.add_arc(segment.center, segment.radius,
                          *((a0, a1) if segment.ccw else (a1, a0)), dxfattribs=attributes)
        elif segment.kind == "ellipse":
            assert segment.center is not None and segment.axes is not None
            assert segment.angles is not None
            (mx, my), ratio = segment.axes
            a0, a1 = segment.angles
            space.add_ellipse(segment.center, (mx, my, 0), ratio,
                              *((a0, a1) if segment.ccw else (a1, a0)), dxfattribs=attributes)
        elif segment.kind == "bezier":
            space.add_open_spline(segment.points, degree=3, dxfattribs=attributes)
        else:
            space.add_lwpolyline(segment.points, dxfattribs=attributes)


def _region_dxf(out: Path, rings: list[list[tuple]], lines: list[list[tuple]],
                bound: float, units: int, curves: Sequence[CurvePath] | None = None) -> None:
    try:
        import ezdxf
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise MissingExtraError("writing DXF needs ezdxf (the 'dxf' extra)") from exc
    doc = ezdxf.new(units=units)  # ezdxf's default is 6, metres
    doc.header.custom_vars.append("HAUSDORFF_BOUND", repr(bound))
    for name in ("REGION", "INTERNAL"):
        doc.layers.add(name)
    space = doc.modelspace()
    region = {"layer": "REGION"}
    for ring in rings if curves is None else ():
        space.add_lwpolyline(ring[:-1], close=True, dxfattribs=region)
    for path in curves or ():
        if len(path.segments) == 1 and path.segments[0].kind == "polyline" and path.closed:
            # a ring of polylines only (a smooth curve's offset): one closed polyline
            space.add_lwpolyline(path.segments[0].points[:-1], close=True, dxfattribs=region)
        else:
            _dxf_segments(space, path.segments, region)
    for points in lines:
        space.add_lwpolyline(points, dxfattribs={"layer": "INTERNAL"})
    doc.saveas(out)
