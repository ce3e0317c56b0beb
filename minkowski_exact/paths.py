"""The boundary of a region as paths: its arcs chained and oriented, as polylines or as
exact curves.

A region's boundary arcs (:meth:`~minkowski_exact.degree.Membership.boundary`) meet at
vertices of the sweep's graph; :func:`boundary_chains` runs each so that the region is on
its left (left to right in the sweep's frame when the region is above it) and joins them
into closed rings (outer boundaries counter-clockwise, holes clockwise) or open paths that
end on the window. :func:`boundary_profiles` gives each chain as one certified polyline
(:class:`Profile`), :func:`boundary_curves` as the curves a CAD or font tool takes
(:class:`CurvePath`): where the boundary is exact, exactly —

* a **line** where the arc is a translate of a straight piece (an edge ⊕ a point of the
  other shape, an end copy of an edge: ``approximate.is_straight``);
* a **circular arc** where it is an end copy of a circle (a corner's copy of a round pen):
  the copy of a circle about the fixed point plus the circle's centre, whose curvature is
  constant (decided exactly on the curve's polynomials);
* an **elliptic arc** where it is an end copy of an ellipse (a corner's copy of an elliptic
  nib: :func:`~minkowski_exact.beziers.pen_ellipse`), carrying the certified cubics of
  the same run for writers without elliptic arcs (SVG, fonts);

* **cubic Béziers** where a run is an explicit curve of one piece's parameter (a
  translate of a curved piece, a round or elliptic pen's copy along it:
  :mod:`~minkowski_exact.beziers`
  fits and proves them), cut where that parameter jumps;

consecutive arcs of one line or one circle merged into one segment; elsewhere the arcs'
certified polylines, consecutive ones joined into one. Every segment carries a proven
Hausdorff bound to the exact boundary: a line's or an arc's is the float rounding of its
ends, centre, radius and angles, bounded with arb (written here: no library draws
certified circular arcs).

>>> from minkowski_exact.analysis import minkowski_sum
>>> s = minkowski_sum("polygon(0 0, 1 0, 1 1, 0 1)", "cos(t)/4, sin(t)/4", filled=True)
>>> (path,) = boundary_curves(s.degrees, 1e-6, membership=s.membership, frame=s.frame)
>>> sorted(segment.kind for segment in path.segments), path.closed, path.bound < 1e-14
(['arc', 'arc', 'arc', 'arc', 'line', 'line', 'line', 'line'], True, True)
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, replace

from flint import arb, fmpq

from .algebra.polys import arb_prec, certified_sign
from .approximate import PolylineCache, exact_circle, explicit_curve, is_straight
from .beziers import Cubic, ExplicitCurve, fit_cubics, pen_ellipse
from .convolution import Chart
from .curves import Curve
from .degree import Degrees, Membership
from .envelope import Preimage
from .errors import PrecisionCapError
from .frame import IDENTITY, Rotation
from .sweep import Arc, Vertex

__all__ = ["CurvePath", "Profile", "Segment", "boundary_chains", "boundary_curves",
           "boundary_profiles", "internal_chains"]

#: One chain of boundary arcs: each arc with whether it runs left to right, and whether
#: the chain closes.
Chain = tuple[list[tuple[Arc, bool]], bool]

#: Bits of the balls that bound a segment's rounding (far below a float's 53).
_BITS = 128


def boundary_chains(degrees: Degrees, membership: Membership | None = None) -> list[Chain]:
    """The boundary arcs of a region (the curve sum's, or another ``membership``'s)
    joined at their common vertices, each run with the region on its left; open chains
    (cut by the window) first.

    >>> from minkowski_exact.analysis import minkowski_sum
    >>> s = minkowski_sum("cos(t), sin(t)", "1/2*cos(t), 1/2*sin(t)")
    >>> [closed for _, closed in boundary_chains(s.degrees)]
    [True, True]
    """
    membership = membership or degrees.membership
    leaving: dict[tuple, list[tuple[Arc, bool]]] = {}  # vertex -> (arc, run forward)
    for arc in membership.boundary():
        forward = membership.inside[degrees.arc_faces(arc)[1].id]
        leaving.setdefault(arc.left if forward else arc.right, []).append((arc, forward))
    reached = {arc.right if forward else arc.left
               for steps in leaving.values() for arc, forward in steps}
    starts = [v for v in leaving if v not in reached] + list(leaving)
    chains: list[Chain] = []
    for start in starts:
        while leaving.get(start):
            steps: list[tuple[Arc, bool]] = []
            vertex = start
            while leaving.get(vertex):
                arc, forward = leaving[vertex].pop()
                steps.append((arc, forward))
                vertex = arc.right if forward else arc.left
                if vertex == start:
                    break
            chains.append((steps, vertex == start))
    return chains


@dataclass(frozen=True, repr=False)
class Profile:
    """One chained path of a region's boundary, oriented with the region on its left (an
    outer boundary runs counter-clockwise, a hole clockwise), as a CAM tool or a font
    takes it: ``points`` from start to end (a ``closed`` profile ends where it starts; an
    open one ends on the window), ``arcs`` the ids of its arcs in order, ``bound`` a proven
    Hausdorff bound to the exact boundary (its polylines' largest, plus the float gaps
    between consecutive arcs' end points, which the chain closes).
    """

    points: list[tuple[float, float]]
    closed: bool
    arcs: tuple[int, ...]
    bound: float

    def __repr__(self) -> str:
        return (f"Profile({'closed' if self.closed else 'open'}, {len(self.arcs)} arcs, "
                f"{len(self.points)} points, bound {self.bound:.2g})")


def boundary_profiles(degrees: Degrees, tol: float = 1e-6, *,
                      cache: PolylineCache | None = None,
                      membership: Membership | None = None) -> list[Profile]:
    """Each of :func:`boundary_chains` as one certified polyline.

    >>> from minkowski_exact.analysis import minkowski_sum
    >>> s = minkowski_sum("cos(t), sin(t)", "1/2*cos(t), 1/2*sin(t)")
    >>> [(p.closed, p.points[0] == p.points[-1]) for p in boundary_profiles(s.degrees, 1e-3)]
    [(True, True), (True, True)]
    """
    cache = cache if cache is not None else PolylineCache(degrees.sweep)
    profiles = []
    for steps, closed in boundary_chains(degrees, membership):
        points, bound = _joined(steps, cache, tol, closed)
        profiles.append(Profile(points, closed, tuple(a.id for a, _ in steps), bound))
    return profiles


def _joined(steps: list[tuple[Arc, bool]], cache: PolylineCache, tol: float,
            closed: bool = False) -> tuple[list[tuple[float, float]], float]:
    """The polylines of consecutive arcs joined into one (each run its way), and their
    bound: the largest polyline's, plus the float gaps closed at the joins (and between
    the last point and the first, made one, when ``closed``)."""
    points: list[tuple[float, float]] = []
    gap = 0.0
    for arc, forward in steps:
        line = cache.get(arc, tol).points
        line = line if forward else line[::-1]
        if points:
            gap = max(gap, math.dist(points[-1], line[0]))
            line = line[1:]
        points += line
    if closed:  # the last arc's end is the first one's start: one point
        gap = max(gap, math.dist(points[-1], points[0]))
        points[-1] = points[0]
    return points, max(cache.get(a, tol).bound for a, _ in steps) + gap * (1 + 1e-15)


@dataclass(frozen=True, repr=False)
class Segment:
    """One piece of a :class:`CurvePath`, from ``start`` to ``end`` (floats, the user's
    frame): a ``"line"``; an ``"arc"`` of the circle about ``center`` of ``radius``, from
    angle ``angles[0]`` to ``angles[1]`` (radians, counter-clockwise when ``ccw``); or a
    an elliptic arc, ``"ellipse"`` (``center``, ``axes``, ``angles``: see :attr:`axes`);
    ``"bezier"``, the cubic of the four ``points`` (start, two handles, end); or a
    ``"polyline"`` through ``points``. ``bound`` is a proven Hausdorff bound between the
    segment and its part of the exact boundary; ``arcs`` the graph arcs it covers.

    An arc's ``svg`` is how an SVG writes it: the commands ``A r r 0 0 sweep x y`` from
    ``start`` through the float points given (its end alone, or a float midpoint first
    past about a quarter turn, where one command's centre is ill-conditioned) and their proven
    bound. A reader rebuilds each command's centre from its float ends and radius (SVG
    1.1, F.6.5): that centre is computed here in arb from the same numbers (a reader's
    own rounding allowed for) and compared with the exact one
    (:func:`_svg_arc`). None when no such bound is below the tolerance asked.
    """

    kind: str
    start: tuple[float, float]
    end: tuple[float, float]
    bound: float
    arcs: tuple[int, ...]
    center: tuple[float, float] | None = None
    radius: float | None = None
    angles: tuple[float, float] | None = None
    ccw: bool = True
    points: tuple[tuple[float, float], ...] = ()
    svg: tuple[tuple[tuple[float, float], ...], float] | None = None
    #: an ``"ellipse"``'s major semi-axis vector and the ratio of its axes (DXF's
    #: ELLIPSE: the point at parameter θ is centre + cos θ·major + sin θ·ratio·(−major_y,
    #: major_x); ``angles`` are its end parameters), and the same run as certified cubics
    #: (or polylines) for a writer without elliptic arcs
    axes: tuple[tuple[float, float], float] | None = None
    cubics: tuple[Segment, ...] = ()

    def __repr__(self) -> str:
        if self.kind == "arc":
            assert self.center is not None and self.radius is not None
            return (f"Segment(arc about ({self.center[0]:.6g}, {self.center[1]:.6g}) of "
                    f"radius {self.radius:.6g}, bound {self.bound:.2g})")
        if self.kind == "polyline":
            return f"Segment(polyline of {len(self.points)} points, bound {self.bound:.2g})"
        if self.kind == "ellipse":
            assert self.center is not None and self.axes is not None
            return (f"Segment(elliptic arc about ({self.center[0]:.6g}, {self.center[1]:.6g})"
                    f", axes ratio {self.axes[1]:.6g}, bound {self.bound:.2g})")
        if self.kind == "bezier":
            return (f"Segment(bezier ({self.start[0]:.6g}, {self.start[1]:.6g}) → "
                    f"({self.end[0]:.6g}, {self.end[1]:.6g}), bound {self.bound:.2g})")
        return (f"Segment(line ({self.start[0]:.6g}, {self.start[1]:.6g}) → "
                f"({self.end[0]:.6g}, {self.end[1]:.6g}), bound {self.bound:.2g})")


@dataclass(frozen=True, repr=False)
class CurvePath:
    """One chain of a region's boundary (see :func:`boundary_chains`) as segments; its
    ``bound`` is the largest of theirs."""

    segments: tuple[Segment, ...]
    closed: bool

    @property
    def bound(self) -> float:
        """A proven Hausdorff bound of the whole path to its part of the boundary."""
        return max(s.bound for s in self.segments)

    def __repr__(self) -> str:
        kinds = {k: sum(s.kind == k for s in self.segments)
                 for k in ("line", "arc", "ellipse", "bezier", "polyline")}
        told = ", ".join(f"{n} {k}s" for k, n in kinds.items() if n)
        return (f"CurvePath({'closed' if self.closed else 'open'}: {told}, "
                f"bound {self.bound:.2g})")


@dataclass(frozen=True)
class _Geometry:
    """What an arc exactly is: a ``line`` of a ``direction`` (two consecutive arcs of one
    direction share a vertex, so they are on one line), a ``circle`` about an exact
    ``center`` (sweep frame) with an exact squared radius, an ``explicit`` curve of one
    piece's parameter (a translate, or a round or elliptic pen's copy along it: ``curve``, whose
    parameter is the pair's ``parameter`` "u" or "v"), an ``ellipse`` (an end copy of an
    elliptic pen: exact ``center`` and ``matrix`` G of {c + v : vᵀ·G⁻¹·v = 1}), or
    ``other``."""

    kind: str
    direction: tuple[fmpq, fmpq] | int | None = None
    center: tuple[fmpq, fmpq] | None = None
    radius_squared: fmpq | None = None
    curve: ExplicitCurve | None = None
    parameter: str = "u"
    matrix: tuple[fmpq, fmpq, fmpq] | None = None


def boundary_curves(degrees: Degrees, tol: float = 1e-6, *,
                    cache: PolylineCache | None = None,
                    membership: Membership | None = None,
                    frame: Rotation = IDENTITY, internal: bool = False) -> list[CurvePath]:
    """Each of :func:`boundary_chains` as lines, circular arcs (exactly, where the
    boundary is one), certified cubic Béziers and certified polylines at ``tol`` elsewhere
    (module docstring), in the user's ``frame``; with ``internal``, the envelope's arcs
    inside the region too, after the boundary (:func:`internal_chains`).

    >>> from minkowski_exact.analysis import minkowski_sum
    >>> s = minkowski_sum("cos(t), sin(t)", "1/2*cos(t), 1/2*sin(t)")  # an annulus
    >>> sorted((g.kind, round(g.radius, 3)) for p in boundary_curves(s.degrees, 1e-3)
    ...        for g in p.segments)
    [('arc', 0.5), ('arc', 0.5), ('arc', 1.5), ('arc', 1.5)]
    """
    cache = cache if cache is not None else PolylineCache(degrees.sweep, frame)
    chains = boundary_chains(degrees, membership)
    if internal:
        chains += internal_chains(degrees, membership)
    return [_curve_path(degrees, steps, closed, cache, tol, frame) for steps, closed in chains]


def internal_chains(degrees: Degrees, membership: Membership | None = None) -> list[Chain]:
    """The envelope's arcs that are not on the region's boundary (nor phantoms: parts of
    corner copies with the same degree on both sides), joined through the vertices where
    exactly two of them meet; open chains first, then loops. They have no side of the
    region to run by: each chain starts at its left end.

    >>> from minkowski_exact.analysis import minkowski_sum
    >>> s = minkowski_sum("cos(t), sin(t)", "cos(t)/2, sin(t)/2")  # the curve sum: an annulus
    >>> internal_chains(s.degrees)
    []
    """
    membership = membership or degrees.membership
    arcs = [a for a in degrees.sweep.arcs
            if not degrees.phantom(a) and not membership.is_boundary(a)]
    at: dict[tuple, list[Arc]] = {}
    for arc in arcs:
        at.setdefault(arc.left, []).append(arc)
        at.setdefault(arc.right, []).append(arc)
    ends = [v for v, incident in at.items() if len(incident) != 2]
    done: set[int] = set()
    chains: list[Chain] = []
    starts = [(v, a) for v in ends for a in at[v]] + [(a.left, a) for a in arcs]
    for start, first in starts:
        if first.id in done:
            continue
        steps: list[tuple[Arc, bool]] = []
        vertex, arc = start, first
        while arc.id not in done:
            done.add(arc.id)
            forward = arc.left == vertex
            steps.append((arc, forward))
            vertex = arc.right if forward else arc.left
            if len(at[vertex]) != 2:
                break
            arc = next(a for a in at[vertex] if a is not arc)
        chains.append((steps, vertex == start and len(at[start]) == 2))
    return chains


def _curve_path(degrees: Degrees, steps: list[tuple[Arc, bool]], closed: bool,
                cache: PolylineCache, tol: float, frame: Rotation) -> CurvePath:
    """One chain of arcs as a :class:`CurvePath`: runs of one geometry, each as its
    segments."""
    sums = degrees.envelope.convolution.translates_copies
    runs: list[tuple[_Geometry, list[tuple[Arc, bool]]]] = []
    for arc, forward in steps:
        geometry = _geometry(arc, sums)
        if runs and runs[-1][0] == geometry:  # one line, one circle, or polylines
            runs[-1][1].append((arc, forward))
        else:
            runs.append((geometry, [(arc, forward)]))
    if closed and len(runs) > 1 and runs[0][0] == runs[-1][0]:
        geometry, last = runs.pop()
        runs[0] = (geometry, last + runs[0][1])  # the ring starts inside a run
    if closed and len(runs) == 1 and runs[0][0].kind in ("line", "circle"):
        # a ring of one circle (a circle ⊕ a circle): a whole turn, past what one arc's
        # orientation test takes, so two arcs, each of its own sweep arcs (a ring has at
        # least two); else its polylines
        geometry, ring = runs[0]
        half = len(ring) // 2
        runs = ([(geometry, ring[:half]), (geometry, ring[half:])] if half else
                [(_Geometry("other"), ring)])
    whole = closed and len(runs) == 1  # one polyline around: it closes on itself
    segments = [segment for geometry, run in runs
                for segment in _segments(degrees, geometry, run, cache, tol, frame, whole)]
    return CurvePath(tuple(segments), closed)


def _geometry(arc: Arc, sums: bool) -> _Geometry:
    """Exactly what an arc is (a line, a circle or other), from its sample pair."""
    pair = arc.sample_pair
    a, b = pair.chart_a, pair.chart_b
    if is_straight(pair, sums):
        if not sums:  # a similar copy turns with the other factor: its own line
            return _Geometry("line", direction=arc.id)
        straight = (b if a.end else a) if a.end or b.end else (
            a if a.curve.has_linear_component() else b)
        return _Geometry("line", direction=_direction(straight.curve))
    circle = exact_circle(pair) if sums else None
    if circle is not None:
        center, r2 = circle
        return _Geometry("circle", center=center, radius_squared=r2)
    explicit = explicit_curve(pair) if sums else None
    if explicit is None:
        return _Geometry("other")
    curve, name = explicit
    if curve.side == 0 and (ellipse := pen_ellipse(curve.piece)) is not None:
        # an end copy of an elliptic pen (a circle's is caught above): an elliptic arc,
        # whichever piece of the pen (a filled sum cuts it in two) its arcs copy
        (cx, cy), matrix = ellipse
        return _Geometry("ellipse", center=(cx + curve.shift[0], cy + curve.shift[1]),
                         matrix=matrix)
    return _Geometry("explicit", curve=curve, parameter=name)


def _direction(curve: Curve) -> tuple[fmpq, fmpq]:
    """The exact direction of a straight piece, scaled to a canonical representative
    (first non-zero coordinate 1): equal for parallel pieces, either way round."""
    assert curve.domain is not None  # set by Curve.__post_init__
    lo, hi = curve.domain.bounds or (fmpq(0), fmpq(0))
    dx, dy = curve.tangent_at((lo + hi) / 2)
    return (fmpq(1), dy / dx) if dx != 0 else (fmpq(0), fmpq(1))


def _segments(degrees: Degrees, geometry: _Geometry, run: list[tuple[Arc, bool]],
              cache: PolylineCache, tol: float, frame: Rotation, whole: bool
              ) -> list[Segment]:
    """One run of arcs of one geometry as segments: an explicit curve's cubics (its parts
    where the piece's parameter runs on without a jump), an elliptic arc (with the cubics
    of its copies), else one segment."""
    if geometry.kind == "ellipse":  # its arcs' copies as cubics, for writers without it
        copies = [segment for group, (curve, name) in _by_copy(run)
                  for segment in _segments(degrees, _Geometry("explicit", curve=curve,
                                                              parameter=name),
                                           group, cache, tol, frame, False)]
        arc = _elliptic_arc(degrees, geometry, run, frame, tol)
        return copies if arc is None else [replace(arc, cubics=tuple(copies))]
    if geometry.kind != "explicit":
        return [_segment(degrees, geometry, run, cache, tol, frame, whole)]
    assert geometry.curve is not None
    out: list[Segment] = []
    for part, ends in _continuous_parts(run, geometry.parameter):
        found: tuple[list[arb], ExplicitCurve] | None = (
            ([p.balls(_BITS)[geometry.parameter] for p in ends], geometry.curve)
            if ends is not None
            else _other_chart(part[0], geometry.parameter))  # through the piece's infinity
        cubics = None if found is None else _cubics(degrees, found[1], part, found[0], tol,
                                                    frame)
        out += cubics or [_segment(degrees, _Geometry("other"), part, cache, tol, frame,
                                   whole and part == run)]
    return out


def _other_chart(step: tuple[Arc, bool], parameter: str
                 ) -> tuple[list[arb], ExplicitCurve] | None:
    """An arc of a closed piece whose end pairs are (one or both) in the piece's other
    chart (s = −1/t: the arc runs through the sample chart's point at infinity) as a curve
    of that chart's parameter: the parameters of its ends there (balls; t ↦ −1/t for an end
    in the sample's chart) and the copy in that chart
    (:func:`~minkowski_exact.approximate.explicit_curve` of such an end's pair, the same
    branch). None when the charts are not one curve's two, or the sample's
    parameter is not certified strictly between the ends' (the arc would pass that chart's
    own infinity)."""
    arc, forward = step

    def chart(pair: Preimage) -> Chart:
        return _piece_chart(pair, parameter)

    def ball(pair: Preimage) -> arb:
        return pair.balls(_BITS)[parameter]

    first, last = (arc.left_pair, arc.right_pair) if forward else (arc.right_pair,
                                                                   arc.left_pair)
    mine = chart(arc.sample_pair)
    other = next((chart(p) for p in (first, last) if chart(p) != mine), None)
    if other is None or any(chart(p) not in (mine, other) for p in (first, last)):
        return None
    main, infinity = (mine, other) if other.at_infinity else (other, mine)
    if not (infinity.at_infinity and not main.at_infinity and main.curve.is_closed
            and main.curve.chart_at_infinity() == infinity.curve):
        return None
    with arb_prec(_BITS):
        def there(pair: Preimage) -> arb | None:
            value = ball(pair)
            if chart(pair) == other:
                return value
            return -1 / value if value > 0 or value < 0 else None

        ends, sample = [there(first), there(last)], there(arc.sample_pair)
        if any(v is None for v in (*ends, sample)):
            return None
        lo, hi = sorted(ends, key=lambda v: float(v.mid()))  # type: ignore[union-attr]
        if not (lo < sample and sample < hi):  # type: ignore[operator]
            return None
    explicit = explicit_curve(first if chart(first) == other else last)
    if explicit is None:
        return None
    return [e for e in ends if e is not None], explicit[0]


def _by_copy(run: list[tuple[Arc, bool]]
             ) -> list[tuple[list[tuple[Arc, bool]], tuple[ExplicitCurve, str]]]:
    """An elliptic run cut where its arcs pass from one piece of the pen to the other:
    runs of one explicit translate each, with it."""
    groups: list[tuple[list[tuple[Arc, bool]], tuple[ExplicitCurve, str]]] = []
    for step in run:
        explicit = explicit_curve(step[0].sample_pair)
        assert explicit is not None  # an end copy
        if groups and groups[-1][1] == explicit:
            groups[-1][0].append(step)
        else:
            groups.append(([step], explicit))
    return groups


def _piece_chart(pair: Preimage, parameter: str) -> Chart:
    """The chart of the piece whose parameter is ``parameter`` ("u": the pair's first)."""
    return pair.chart_a if parameter == "u" else pair.chart_b


def _continuous_parts(run: list[tuple[Arc, bool]], parameter: str
                      ) -> list[tuple[list[tuple[Arc, bool]], tuple[Preimage, Preimage] | None]]:
    """The run cut where the piece's parameter jumps (a vertex where the boundary leaves
    the copy for another part of it) or turns back, each part with the pairs at its two
    ends; None for an arc whose end pairs are not in the sample pair's chart of the
    piece."""
    def chart(pair: Preimage) -> Chart:
        return _piece_chart(pair, parameter)

    def value(pair: Preimage):
        return pair.u if parameter == "u" else pair.v

    parts: list[tuple[list[tuple[Arc, bool]], tuple[Preimage, Preimage] | None]] = []
    for arc, forward in run:
        first, last = (arc.left_pair, arc.right_pair) if forward else (arc.right_pair,
                                                                       arc.left_pair)
        if chart(first) != chart(arc.sample_pair) or chart(last) != chart(arc.sample_pair):
            parts.append(([(arc, forward)], None))
            continue
        rising = value(first) < value(last)
        if parts and (ends := parts[-1][1]) is not None and value(ends[1]) == value(first) \
                and (value(ends[0]) < value(ends[1])) == rising:
            parts[-1] = (parts[-1][0] + [(arc, forward)], (ends[0], last))
        else:
            parts.append(([(arc, forward)], (first, last)))
    return parts


def _cubics(degrees: Degrees, curve: ExplicitCurve, run: list[tuple[Arc, bool]],
            exact: list[arb], tol: float, frame: Rotation) -> list[Segment] | None:
    """Certified cubic Béziers of a continuous part of an explicit run (see
    :mod:`~minkowski_exact.beziers`), from and to its end vertices' float points, in the
    user's frame; None when they cannot be proved within ``tol``. ``exact`` are balls
    of the piece's parameter at the part's two ends.

    The fit runs on float ends of the piece's parameter; the exact run differs from that
    by the copy of the parameters between each float and its exact value (enclosed: the
    ``slack``). A rotation back to the user's frame moves each control point by its
    rounding, the ends onto the user-frame vertex points: a Bézier moves by at most its
    control points' largest move (its points are convex combinations of them)."""
    vertices = _end_vertices(degrees, run)
    floats = [float(w.mid()) for w in exact]
    with arb_prec(_BITS):
        spreads = [curve.spread(w.union(arb(f))) for w, f in zip(exact, floats, strict=True)]
    if None in spreads:
        return None
    slack = max(s for s in spreads if s is not None)
    if not slack < tol / 4:
        return None
    sweep_ends = [_rounded((v.x, v.y)) for v in vertices]
    user_ends = [_rounded(frame.back_ball(v.x, v.y)) for v in vertices]
    cubics = fit_cubics(curve, floats[0], floats[1], (tol - slack) * (1 - 1e-9),
                        ends=(sweep_ends[0], sweep_ends[1]))
    if cubics is None:
        return None
    ids = tuple(arc.id for arc, _ in run)
    out = []
    for k, cubic in enumerate(cubics):
        controls, moved = _back(cubic, frame, user_ends[0] if k == 0 else None,
                                user_ends[1] if k == len(cubics) - 1 else None)
        bound = (cubic.bound + slack + moved) * (1 + 1e-12)
        if not bound <= tol:
            return None
        out.append(Segment("bezier", controls[0], controls[3], bound, ids,
                           points=tuple(controls)))
    return out


def _back(cubic: Cubic, frame: Rotation, start: tuple[float, float] | None,
          end: tuple[float, float] | None) -> tuple[list[tuple[float, float]], float]:
    """A sweep-frame cubic's control points in the user's frame (rounded; the first and
    last set to ``start`` and ``end`` when given) and the most any of them moved from the
    exact map of the sweep-frame ones."""
    points = []
    moved = 0.0
    with arb_prec(_BITS):
        for k, (x, y) in enumerate(cubic.controls):
            ball = frame.back_ball(arb(x), arb(y))
            target = start if k == 0 else end if k == 3 else None
            point = target if target is not None else _rounded(ball)
            moved = max(moved, _distance_bound(point, ball))
            points.append(point)
    return points, moved


def _elliptic_arc(degrees: Degrees, geometry: _Geometry, run: list[tuple[Arc, bool]],
                  frame: Rotation, tol: float) -> Segment | None:
    """A run on an end copy of an elliptic pen as one elliptic arc (DXF ELLIPSE), with its
    bound, None when it is not within ``tol`` or its turn cannot be told.

    The ellipse is c + A·(cos θ, sin θ), A = R(φ)·diag(a, b) from the eigenvalues a² ≥ b²
    of G (in the user's frame: Rᵀ·G·R, exact) and φ its major axis' angle, in arb. The
    file holds the float centre c′, major axis m′ and ratio ρ′, so a reader draws
    c′ + A′·(cos θ, sin θ) with A′ = [m′, ρ′·(−m′_y, m′_x)]; with the float end
    parameters θ′ within g of the exact ones (the angles of A⁻¹·(P − c) for the exact end
    points P), every point of either arc is within |c − c′| + ‖A − A′‖_F + a·g (+ a
    reader's rounding of ρ′·m′) of the other. The exact turn must keep clear of 0 and a
    whole turn by the gaps, as for a circle's arc (:func:`_segment`)."""
    assert geometry.center is not None and geometry.matrix is not None
    g11, g12, g22 = geometry.matrix
    c, s = frame.c, frame.s  # G in the user's frame: Rᵀ·G·R, R = [[c, −s], [s, c]]
    u11 = c * (c * g11 + s * g12) + s * (c * g12 + s * g22)
    u12 = c * (-s * g11 + c * g12) + s * (-s * g12 + c * g22)
    u22 = -s * (-s * g11 + c * g12) + c * (-s * g12 + c * g22)
    center_exact = frame.back_point(geometry.center)
    center = (float(center_exact[0]), float(center_exact[1]))
    balls = [frame.back_ball(v.x, v.y) for v in _end_vertices(degrees, run)]
    start, end = (_rounded(b) for b in balls)
    with arb_prec(_BITS):
        half = (arb(u11) - arb(u22)) / 2
        spread = (half * half + arb(u12) * arb(u12)).sqrt()
        middle = (arb(u11) + arb(u22)) / 2
        a, b = (middle + spread).sqrt(), (middle - spread).sqrt()
        phi = arb.atan2(arb(u12), half) / 2
        axes = [[a * phi.cos(), -b * phi.sin()], [a * phi.sin(), b * phi.cos()]]
        det = a * b
        inverse = [[axes[1][1] / det, -axes[0][1] / det], [-axes[1][0] / det, axes[0][0] / det]]
        c_ball = (arb(center_exact[0]), arb(center_exact[1]))

        def unit(point: tuple[arb, arb]) -> tuple[arb, arb]:
            dx, dy = point[0] - c_ball[0], point[1] - c_ball[1]
            return (inverse[0][0] * dx + inverse[0][1] * dy,
                    inverse[1][0] * dx + inverse[1][1] * dy)

        units = [unit(ball) for ball in balls]
        angles = tuple(math.atan2(float(uy.mid()), float(ux.mid())) for ux, uy in units)
        origin = (arb(0), arb(0))
        turn = [_angle_gap(angle, u, origin) for angle, u in zip(angles, units, strict=True)]
        gaps = turn[0] + turn[1]
        dx, dy = units[1][0] - units[0][0], units[1][1] - units[0][1]
        least = 2 * (gaps / 2).sin()
        if not (gaps < arb.pi() and dx * dx + dy * dy > least * least):
            return None
        major = (float((axes[0][0]).mid()), float((axes[1][0]).mid()))
        ratio = float((b / a).mid())
        written = [[arb(major[0]), -arb(ratio) * arb(major[1])],
                   [arb(major[1]), arb(ratio) * arb(major[0])]]
        frobenius = sum(((x - y) * (x - y) for row, other in zip(axes, written, strict=True)
                         for x, y in zip(row, other, strict=True)), arb(0))
        moved = _length(arb(center[0]) - c_ball[0], arb(center[1]) - c_ball[1])
        reader = 8 * arb(2) ** -52 * (abs(arb(major[0])) + abs(arb(major[1])))
        value = moved + frobenius.abs_upper().sqrt() + a * (max(turn[0], turn[1])
                                                            + arb(2) ** -48) + reader
        if not value.is_finite():
            return None
        bound = float(value.upper()) * (1 + 1e-12)
        if not bound <= tol:
            return None
        try:
            ccw = _counter_clockwise(degrees, run[0], balls[0], c_ball, frame)
        except PrecisionCapError:
            return None  # its turn cannot be told: the cubics instead
    return Segment("ellipse", start, end, bound, tuple(arc.id for arc, _ in run),
                   center=center, angles=(angles[0], angles[1]), ccw=ccw,
                   axes=(major, ratio))


def _segment(degrees: Degrees, geometry: _Geometry, run: list[tuple[Arc, bool]],
             cache: PolylineCache, tol: float, frame: Rotation, whole: bool) -> Segment:
    """One run of arcs of one geometry (a line, a circle or other) as its segment, with
    its bound (``whole``: the run is a closed path by itself)."""
    ids = tuple(arc.id for arc, _ in run)
    if geometry.kind == "other":
        points, bound = _joined(run, cache, tol, whole)
        return Segment("polyline", points[0], points[-1], bound, ids, points=tuple(points))
    balls = [frame.back_ball(v.x, v.y) for v in _end_vertices(degrees, run)]
    start, end = (_rounded(p) for p in balls)
    if geometry.kind == "line":
        bound = max(_distance_bound(start, balls[0]), _distance_bound(end, balls[1]))
        return Segment("line", start, end, bound, ids)
    assert geometry.center is not None and geometry.radius_squared is not None
    center_exact = frame.back_point(geometry.center)
    center = (float(center_exact[0]), float(center_exact[1]))
    with arb_prec(_BITS):
        c_ball = (arb(center_exact[0]), arb(center_exact[1]))
        r_ball = arb(geometry.radius_squared).sqrt()
        radius = float(r_ball.mid())
        angles = (math.atan2(start[1] - center[1], start[0] - center[0]),
                  math.atan2(end[1] - center[1], end[0] - center[0]))
        # the exact ends' angles about the exact centre, against the float ones
        turn = [_angle_gap(angle, p, c_ball) for angle, p in zip(angles, balls, strict=True)]
        # (products, not **: arb's power of a ball reaching below 0 is NaN)
        ox, oy = arb(center[0]) - c_ball[0], arb(center[1]) - c_ball[1]
        off_center = ox * ox + oy * oy
        # plus the rounding of the angles into any other unit (DXF's degrees)
        bound = float((off_center.sqrt() + (arb(radius) - r_ball).abs_upper()
                       + r_ball * (max(turn[0], turn[1]) + arb(2) ** -48)).upper())
        # The exact turn T from the start to the end must keep clear of 0 and a whole
        # turn by the angles' gaps g, or the float angles could pass each other and draw
        # the rest of the circle: the chord 2r·sin(T/2) exceeds 2r·sin(g/2).
        gaps = turn[0] + turn[1]
        dx, dy = balls[1][0] - balls[0][0], balls[1][1] - balls[0][1]
        least = 2 * r_ball * (gaps / 2).sin()
        if not (gaps < arb.pi() and dx * dx + dy * dy > least * least):
            return _segment(degrees, _Geometry("other"), run, cache, tol, frame, whole)
        ccw = _counter_clockwise(degrees, run[0], balls[0], c_ball, frame)
        svg = _svg_arc(start, end, balls, radius, ccw, c_ball, r_ball, angles, tol)
    return Segment("arc", start, end, bound * (1 + 1e-12), ids, center=center,
                   radius=radius, angles=angles, ccw=ccw, svg=svg)


def _end_vertices(degrees: Degrees, run: list[tuple[Arc, bool]]) -> list[Vertex]:
    """The vertices a run of arcs starts and ends at."""
    first, forward = run[0]
    last, last_forward = run[-1]
    return [degrees.sweep.vertices[first.left if forward else first.right],
            degrees.sweep.vertices[last.right if last_forward else last.left]]


def _svg_arc(start: tuple[float, float], end: tuple[float, float],
             balls: list[tuple[arb, arb]], radius: float, ccw: bool,
             c_ball: tuple[arb, arb], r_ball: arb, angles: tuple[float, float],
             tol: float) -> tuple[tuple[tuple[float, float], ...], float] | None:
    """The SVG commands of an arc (see :class:`Segment`) and their bound: one from start
    to end up to a little past a quarter turn, else (or when one is not within ``tol``) two through
    the float point at the middle angle. For a command from p to q (floats; exact
    points P, Q of the arc within the balls) a reader's centre c' follows from p, q, r
    and the flags: with the exact centre c and radius R, each point of one arc is within
    (1 + π/2)(|c' − c| + |r − R|) + (π/2)·max(|p − P|, |q − Q|) of the other (the arcs
    agree angle by angle where both run, and an end mismatch of δ radians costs
    Rδ ≤ (π/2)·chord)."""
    sweep_angle = ((angles[1] - angles[0]) % (2 * math.pi) if ccw
                   else -((angles[0] - angles[1]) % (2 * math.pi)))
    middle_angle = angles[0] + sweep_angle / 2
    mid = (float(c_ball[0].mid()) + radius * math.cos(middle_angle),
           float(c_ball[1].mid()) + radius * math.sin(middle_angle))
    with arb_prec(_BITS):
        exact_mid = (c_ball[0] + r_ball * arb(middle_angle).cos(),
                     c_ball[1] + r_ball * arb(middle_angle).sin())
        # one command up to a little past a quarter turn (a reader's centre is well
        # conditioned there: see the rounding of _svg_command_bound), else two through
        # the middle (the runs turn by less than a half turn)
        options: list[tuple[tuple[tuple[float, float], ...], list[tuple[arb, arb]]]] = [
            ((mid, end), [exact_mid, balls[1]])]
        if abs(sweep_angle) <= 0.6 * math.pi:
            options.insert(0, ((end,), [balls[1]]))
        for through, exact in options:
            ends = [start, *through]
            exacts = [balls[0], *exact]
            bounds = [_svg_command_bound(p, q, exacts[k], exacts[k + 1], radius, ccw,
                                         c_ball, r_ball)
                      for k, (p, q) in enumerate(itertools.pairwise(ends))]
            if all(b is not None for b in bounds):
                bound = max(b for b in bounds if b is not None)
                if bound <= tol:
                    return tuple(through), bound
    return None


def _svg_command_bound(p: tuple[float, float], q: tuple[float, float],
                       exact_p: tuple[arb, arb], exact_q: tuple[arb, arb], radius: float,
                       ccw: bool, c_ball: tuple[arb, arb], r_ball: arb) -> float | None:
    """The bound of one ``A r r 0 0 sweep q`` from p (see :func:`_svg_arc`), None when the
    reader would have to grow the radius (the ends a diameter apart, or farther)."""
    x1, y1, x2, y2, r = (arb(v) for v in (*p, *q, radius))
    hx, hy = (x1 - x2) / 2, (y1 - y2) / 2
    half2 = hx * hx + hy * hy
    if not (half2 > 0 and half2 < r * r):
        return None
    # SVG F.6.5 with rx = ry = r, no rotation, large-arc 0: the sign is + iff the flags
    # differ (large-arc 0 against sweep 1 for counter-clockwise)
    coefficient = ((r * r - half2) / half2).sqrt() * (1 if ccw else -1)
    cx = coefficient * hy + (x1 + x2) / 2
    cy = -coefficient * hx + (y1 + y2) / 2
    off = _length(cx - c_ball[0], cy - c_ball[1]) + (r - r_ball).abs_upper()
    ends = max((_length(arb(a[0]) - b[0], arb(a[1]) - b[1])
                for a, b in ((p, exact_p), (q, exact_q))), key=lambda d: float(d.upper()))
    # a reader's own float arithmetic: a few roundings of the magnitudes, times the
    # conditioning of its centre, 1 + h/sqrt(r² − h²) (at most 2 up to a quarter turn)
    conditioning = 1 + (half2 / (r * r - half2)).sqrt()
    rounding = 16 * arb(2) ** -52 * (abs(x1) + abs(y1) + abs(x2) + abs(y2) + r) * conditioning
    value = (1 + arb.pi() / 2) * (off + rounding) + arb.pi() / 2 * ends
    if not value.is_finite():
        return None
    return float(value.upper()) * (1 + 1e-12)


def _length(dx: arb, dy: arb) -> arb:
    """An upper bound of |(dx, dy)| for balls, from their coordinates' upper bounds (a
    ball about 0 squared reaches below 0, whose root is NaN)."""
    ux, uy = dx.abs_upper(), dy.abs_upper()
    return (ux * ux + uy * uy).sqrt()


def _rounded(point: tuple[arb, arb]) -> tuple[float, float]:
    return float(point[0].mid()), float(point[1].mid())


def _distance_bound(rounded: tuple[float, float], ball: tuple[arb, arb]) -> float:
    """An upper bound of the distance between a float point and the point a ball pair
    holds."""
    with arb_prec(_BITS):
        dx, dy = ((arb(r) - b).abs_upper() for r, b in zip(rounded, ball, strict=True))
        return float((dx * dx + dy * dy).sqrt().upper()) * (1 + 1e-15)


def _angle_gap(angle: float, point: tuple[arb, arb], center: tuple[arb, arb]) -> arb:
    """An upper bound of the angle between the direction ``angle`` and the exact
    direction from ``center`` to ``point``: the atan2 of the point turned back by the
    angle, near 0 (far from atan2's cut at ±π, wherever the angle is)."""
    c, s = arb(angle).cos(), arb(angle).sin()
    dx, dy = point[0] - center[0], point[1] - center[1]
    return arb.atan2(c * dy - s * dx, c * dx + s * dy).abs_upper()


def _counter_clockwise(degrees: Degrees, step: tuple[Arc, bool], start: tuple[arb, arb],
                       center: tuple[arb, arb], frame: Rotation) -> bool:
    """Whether the run turns counter-clockwise about the centre: the sign of
    (start − c) × (sample − c) for its first arc's sample point, certified (a run of one
    corner's copy turns by less than a half turn)."""
    arc, _ = step
    sample = degrees.sweep.vertices[arc.sample]

    def cross(bits: int) -> arb:
        with arb_prec(bits + 64):
            sx, sy = frame.back_ball(*degrees.envelope.point_ball(sample.preimages[0], bits))
            return ((start[0] - center[0]) * (sy - center[1])
                    - (start[1] - center[1]) * (sx - center[0]))

    return certified_sign(cross, degrees.envelope.prec_cap, PrecisionCapError(
        "the turn of a circular arc of the boundary cannot be told")) > 0
