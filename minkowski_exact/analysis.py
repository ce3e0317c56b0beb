"""The public entry point: one object per curve pair and window, every stage on demand.

``minkowski_sum(a, b, window)`` returns a :class:`MinkowskiSumAnalysis`. It *has* an
envelope with its characteristic points (:class:`~minkowski_exact.envelope.Envelope`),
the sweep graph (:class:`~minkowski_exact.sweep.Sweep`), the face degrees
(:class:`~minkowski_exact.degree.Degrees`) and a cache of certified polylines
(:class:`~minkowski_exact.approximate.PolylineCache`), each made the first time it is asked
for. The options (``prec_cap``, ``max_degree``, ``progress``, ``timeout``) are keyword
arguments of :func:`minkowski_sum`, :func:`minkowski_product` and :func:`offset`, passed
down as one :class:`~minkowski_exact.options.Options`.

>>> s = minkowski_sum("cos(t), sin(t)", "1/2*cos(t), 1/2*sin(t)")
>>> sorted(f.degree for f in s.faces())
[0, 0, 0, 2]
>>> s.degree_at(("3/4", 0))
2
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Any, ParamSpec, TypeVar

from flint import arb, fmpq, fmpz_mpoly

from .algebra.polys import certified_sign, eval_poly_arb
from .algebra.precision import DEFAULT_PREC_CAP
from .convolution import Convolution, MinkowskiProduct, MinkowskiSum
from .curves import Curve, Operand, PiecewiseCurve, Shape, parse_curve, to_fmpq
from .degree import Degrees, Face, Membership, degree_at
from .envelope import CharacteristicPoint, Envelope, SweepWindow, Window, parse_window
from .errors import (
    TURN_HINT,
    CurveSpecError,
    InputError,
    MinkowskiError,
    NonGenericError,
    OnEnvelopeError,
    PrecisionCapError,
    WindowError,
)
from .filled import FilledSum, check_filled
from .frame import FRAMES, IDENTITY, ROTATIONS, Rotation
from .limits import collect_abandoned, gc_paused, time_limit
from .options import MAX_CURVE_DEGREE, Options
from .overlaps import resolved_contours
from .serialize import faces_document, graph_document, offset_document
from .sweep import Arc, Sweep

if TYPE_CHECKING:  # networkx is imported by the sweep when a user asks for graph()
    import networkx as nx

    from .approximate import Polyline, PolylineCache
    from .paths import CurvePath, Profile

__all__ = ["MinkowskiSumAnalysis", "OffsetAnalysis", "minkowski_product", "minkowski_sum",
           "offset", "stroke"]

def _export():
    """The geometry-out stage (:mod:`~minkowski_exact.export` with
    :mod:`~minkowski_exact.approximate`), imported when first asked for: the points, the
    graph and the degrees need neither (about 8 ms of start-up to compile them)."""
    from . import export

    return export


_P = ParamSpec("_P")
_R = TypeVar("_R")
CurveLike = Curve | PiecewiseCurve | Shape | str
ShapeLike = CurveLike | Sequence[Curve | PiecewiseCurve | str]


def minkowski_sum(
    a: ShapeLike,
    b: ShapeLike,
    window: Sequence[object] | None = None,
    *,
    filled: bool = False,
    fill_rule: str = "nonzero",
    prec_cap: int = DEFAULT_PREC_CAP,
    max_degree: int = MAX_CURVE_DEGREE,
    progress: Callable[[str], None] | None = None,
    timeout: float | None = None,
) -> MinkowskiSumAnalysis:
    """The certified analysis of the Minkowski sum of two curves or shapes.

    ``a``/``b`` are :class:`Curve`, :class:`PiecewiseCurve` or :class:`Shape` objects,
    spec strings (pieces joined by ``|``, contours by ``&``) or sequences of contours;
    ``window`` is ``(xmin, xmax, ymin, ymax)`` of exact rationals (ints, strings, fmpq)
    or None for a window containing the whole envelope of two bounded shapes. With
    ``filled``, the region (:meth:`~MinkowskiSumAnalysis.region`, the boundary) is the
    sum of the regions the contours bound by ``fill_rule`` ("nonzero" or "evenodd", see
    :mod:`minkowski_exact.filled`). Where both shapes have certified region sides
    (:mod:`minkowski_exact.regions`) the sweep keeps only the pairs that can bound the
    filled sum and its faces have no degree (None); otherwise the faces and their degrees
    stay the curve sum's. ``degree_at`` always counts on the whole envelope.
    ``prec_cap`` (bits), ``max_degree``, ``progress`` and ``timeout`` (seconds per call)
    are the :class:`~minkowski_exact.options.Options`.

    >>> s = minkowski_sum("cos(t), sin(t)", "t, t**4", ("-1/4", "1/4", "3/4", "5/4"))
    >>> sorted(p.kind for p in s.characteristic_points()).count("self_intersection")
    6
    """
    options = Options(prec_cap, max_degree, progress, timeout)
    return MinkowskiSumAnalysis(_as_curve(a), _as_curve(b), parse_window(window),
                                options=options, filled=fill_rule if filled else None)


def stroke(
    path: ShapeLike,
    pen: ShapeLike,
    window: Sequence[object] | None = None,
    *,
    fill_rule: str = "nonzero",
    prec_cap: int = DEFAULT_PREC_CAP,
    max_degree: int = MAX_CURVE_DEGREE,
    progress: Callable[[str], None] | None = None,
    timeout: float | None = None,
) -> MinkowskiSumAnalysis:
    """The stroke of a path with a filled pen: path ⊕ pen, every point a + p with a on
    the path (open or closed, any contours) and p in the region the pen's closed contours
    bound (``fill_rule``). A disk gives round joins and caps, an ellipse or a polygon a
    calligraphic nib. The arrangement is that of path ⊕ ∂pen; a face of degree 0 is in
    the stroke exactly when the pen placed at a point of each of the path's contours,
    z − a(t0), holds it (:mod:`minkowski_exact.filled`), so a pen wider than a loop of
    the path is right too. The analysis has ``region``, ``in_region``, ``write_region``.

    >>> s = stroke("t, 0; t in [0, 1/10]", "cos(t), sin(t)")  # a stadium
    >>> region = s.region(1e-7)  # its boundary within 1e-7 of the exact one
    >>> abs(region.area - (2 * 0.1 + 3.141592653589793)) <= 1e-7 * region.length
    True
    >>> s.in_region(("1/20", "1/2")), s.in_region(("1/20", "2"))
    (True, False)
    """
    options = Options(prec_cap, max_degree, progress, timeout)
    return MinkowskiSumAnalysis(_as_curve(path), _as_curve(pen), parse_window(window),
                                options=options, filled=fill_rule, stroke=True)


def minkowski_product(
    a: CurveLike,
    b: CurveLike,
    window: Sequence[object] | None = None,
    *,
    prec_cap: int = DEFAULT_PREC_CAP,
    max_degree: int = MAX_CURVE_DEGREE,
    progress: Callable[[str], None] | None = None,
    timeout: float | None = None,
) -> MinkowskiSumAnalysis:
    """The certified analysis of the Minkowski product α ⊗ β (complex multiplication,
    paper §8): the same stages and options as :func:`minkowski_sum`, with the logarithmic
    Gauss map in the Jacobian condition and logarithmic curvatures in the degree-change
    rule. Curves through the origin are refused with :class:`NonGenericError`.

    >>> p = minkowski_product("cos(t), sin(t)", "2 + cos(t)/2, sin(t)/2")
    >>> [p.degree_at(z) for z in ((0, 0), (2, 0), (3, 0))]  # the annulus 3/2 < |z| < 5/2
    [0, 2, 0]
    """
    options = Options(prec_cap, max_degree, progress, timeout)
    return MinkowskiSumAnalysis(_as_curve(a), _as_curve(b), parse_window(window),
                                MinkowskiProduct(), options=options)


def offset(
    curve: CurveLike,
    d: object,
    window: Sequence[object] | None = None,
    *,
    prec_cap: int = DEFAULT_PREC_CAP,
    max_degree: int = MAX_CURVE_DEGREE,
    progress: Callable[[str], None] | None = None,
    timeout: float | None = None,
) -> OffsetAnalysis:
    """The offsets at distance d of a curve: the Minkowski sum with a circle of radius d
    (paper §2.2, Example 2). The untrimmed offset is the envelope (all arcs), the trimmed
    offset its boundary; :meth:`OffsetAnalysis.side` tells the two sides apart.

    >>> o = offset("t, t**2", 1, ("-2", "2", "-3/2", "3"))
    >>> sorted(p.kind for p in o.characteristic_points()).count("cusp")
    2
    """
    options = Options(prec_cap, max_degree, progress, timeout)
    return OffsetAnalysis(_as_curve(curve), offset_circle(d), parse_window(window),
                          options=options)


def offset_circle(d: object) -> Curve:
    """The circle of radius d (an exact positive rational) of an offset at distance d.

    >>> offset_circle("-1")
    Traceback (most recent call last):
    ...
    minkowski_exact.errors.InputError: the offset distance must be positive, got -1
    """
    radius = to_fmpq(d)
    if not radius > 0:
        raise InputError(f"the offset distance must be positive, got {radius}")
    return Curve.circle(radius)


def _limited(method: Callable[_P, _R]) -> Callable[_P, _R]:
    """Run a public method under the analysis' time limit (``Options.timeout``), in a
    frame where the configuration is generic (:meth:`MinkowskiSumAnalysis.generic`),
    with the cyclic garbage collector paused (:func:`~minkowski_exact.limits.gc_paused`:
    the pipeline's structures all stay alive, and full collections walked them again
    and again)."""
    @functools.wraps(method)
    def run(*args: _P.args, **kwargs: _P.kwargs) -> _R:
        analysis = args[0]
        assert isinstance(analysis, MinkowskiSumAnalysis)
        with time_limit(analysis.options.timeout), gc_paused():
            return analysis.generic(lambda: method(*args, **kwargs))

    return run


class MinkowskiSumAnalysis:
    """Envelope, graph, degrees and boundary of α ⊕ β (or of another convolution, such
    as the product α ⊗ β) in a window (see module docstring).

    The sweep runs in the user's axes when it can. A configuration that is special for
    the axes (axis-parallel straight pieces, vertical tangents at joints, several events
    on one vertical line, a vertical tangent of Γ on a window side's line) is analysed in
    a frame turned by an exact rational rotation (:attr:`frame`, see
    :mod:`minkowski_exact.frame`), the curves and the window together (the window is then
    a turned rectangle, :class:`~minkowski_exact.envelope.SweepWindow`), and every result
    is mapped back to the user's frame.

    >>> square = ("t, 0; t in [0, 1] | 1, t; t in [0, 1] | 1 - t, 1; t in [0, 1] | "
    ...           "0, 1 - t; t in [0, 1]")
    >>> s = minkowski_sum(square, "cos(t)/4, sin(t)/4")
    >>> [s.degree_at(z) for z in (("1/2", "1/2"), ("1/2", "-1/8"), ("1/2", "-1/2"))]
    [0, 2, 0]
    >>> s.frame.is_identity
    False
    """

    def __init__(self, a: Operand, b: Operand,
                 window: Window | None = None, convolution: Convolution | None = None,
                 *, options: Options | None = None, filled: str | None = None,
                 stroke: bool = False) -> None:
        self.options = options or Options()
        #: the fill rule of a sum of filled shapes (None: the sum of the curves)
        self.filled = filled
        #: with ``filled``: only b (a pen) is filled, a is a path (:func:`stroke`)
        self.stroke = stroke
        if filled is not None:
            check_filled(a, b, convolution or MinkowskiSum(), filled, stroke=stroke)
        self._a, self._b, self._window = a, b, window
        self._convolution = convolution or MinkowskiSum()
        #: the rotation from the user's frame to the sweep's (IDENTITY: the user's axes)
        self.frame = IDENTITY
        self._stale = True  # the envelope is to be made in self.frame
        #: the frames this analysis has run in, over all its calls (at most len(ROTATIONS))
        self._frames_run = 1
        with time_limit(self.options.timeout):
            if filled is not None:
                # edges drawn over each other: the boundary of each filled region instead
                self._a = a if stroke else resolved_contours(a, filled)
                self._b = resolved_contours(b, filled)
            self.generic(lambda: None)

    def generic(self, step: Callable[[], _R]) -> _R:
        """Run a step of the analysis; when the configuration is not generic in the
        current frame, start the analysis again in the next frame of
        :data:`~minkowski_exact.frame.ROTATIONS` (curves and window turned). A
        configuration special in every frame raises the error of the user's frame, unless
        that one was special for the axes only and a turned frame found another problem
        (a window side touching Γ, say): then that one."""
        first: MinkowskiError | None = None
        other: MinkowskiError | None = None  # the first failure of another kind, turned
        while True:
            try:
                if self._stale:
                    a, b = self._convolution.turned(self._a, self._b, self.frame)
                    window = (None if self._window is None
                              else SweepWindow(self._window, self.frame))
                    self.envelope = Envelope(a, b, window, self._convolution, self.options,
                                             self._support)
                    #: the envelope of the whole Γ, for exact counts: the sweep's own,
                    #: but for a filled sum whose sweep keeps only its bounding pairs (in
                    #: the sweep's window, made once)
                    self.counting = (Envelope(a, b, self.envelope.window, self._convolution,
                                              self.options)
                                     if self.envelope.pieces.reduces else self.envelope)
                    self._stale = False
                return step()
            except (NonGenericError, WindowError, PrecisionCapError) as exc:
                # A degenerate input may fail otherwise once turned: the window test or
                # the precision cap give up where the user's frame saw the degeneracy.
                if not isinstance(exc, NonGenericError):
                    if first is None:
                        raise  # in the first frame tried, this is the answer
                    other = other or exc
                first = first or exc
                following = (self._next_frame() if self._frames_run < len(ROTATIONS)
                             else None)
                if following is None:
                    if first.hint == TURN_HINT and other is not None:
                        raise other from exc
                    if first.hint == TURN_HINT:
                        first.hint = (f"the sweep also tried {self._frames_run - 1} "
                                      "rotations: perturb the input slightly")
                    raise first from exc
                self._frames_run += 1
                self._turn(following)

    def _next_frame(self) -> Rotation | None:
        """The frame of :data:`~minkowski_exact.frame.FRAMES` after the current one in
        which the convolution's own check of the turned curves does not refuse a straight
        piece on an axis (a refusal at once, before any solving: such frames are passed
        over, so that an input with edges along the axes of several frames, a 3-4-5
        triangle on a grid say, still gets its tries); None when there is none."""
        for frame in FRAMES[FRAMES.index(self.frame) + 1:]:
            try:
                self._convolution.check_curves(*self._convolution.turned(self._a, self._b,
                                                                         frame))
            except NonGenericError as exc:
                if exc.hint == TURN_HINT:
                    continue
            return frame
        return None

    @property
    def _support(self) -> str | None:
        """The fill rule when the sweep may keep only the pairs that can bound the filled
        sum (:class:`~minkowski_exact.envelope.Envelope`'s ``support``): filled shapes,
        not a stroke (its path has no region)."""
        return None if self.stroke else self.filled

    def _turn(self, frame: Rotation) -> None:
        self.options.report(f"special for the axes: the sweep turns by ({frame.c}, {frame.s})")
        self.frame, self._stale = frame, True
        for stage in ("sweep", "degrees", "polylines", "membership"):
            self.__dict__.pop(stage, None)
        # the envelope of the abandoned frame has reference cycles: freed at once if
        # large, not at the end of the collector's pause (a peak of two envelopes)
        self.envelope = self.counting = None  # type: ignore[assignment]
        collect_abandoned()

    # -- what the analysis is of -----------------------------------------------------------

    @property
    def a(self) -> Operand:
        """The first curve, as given."""
        return self._a

    @property
    def b(self) -> Operand:
        """The second curve, as given."""
        return self._b

    @property
    def window(self) -> Window:
        """The window (xmin, xmax, ymin, ymax) of exact rationals: the one given, or a box
        containing the whole envelope of two bounded curves (the user-frame bounding box
        of the sweep's default window when the sweep ran turned)."""
        return self.envelope.window.user_box(self.frame)

    @property
    def convolution(self) -> Convolution:
        """The convolution (:class:`MinkowskiSum` or :class:`MinkowskiProduct`)."""
        return self._convolution

    # -- the stages --------------------------------------------------------------------------

    @cached_property
    def sweep(self) -> Sweep:
        """The curve description (paper §6)."""
        return Sweep(self.envelope)

    @cached_property
    def degrees(self) -> Degrees:
        """The face degrees (paper §7); for a filled sum whose sweep keeps only its
        bounding pairs, the faces with the filled test (no degrees)."""
        if self.envelope.pieces.reduces:
            return Degrees(self.sweep, self._filled_sum().contains_sample)
        return Degrees(self.sweep)

    @cached_property
    def membership(self) -> Membership:
        """The faces of the region: degree > 0 for the curves, the filled sum's faces
        (:class:`~minkowski_exact.filled.FilledSum`) with ``filled``."""
        if self.filled is None:
            return self.degrees.membership
        return self._filled_sum().membership(self.degrees)

    @cached_property
    def polylines(self) -> PolylineCache:
        """Certified polylines computed so far, per arc and tolerance (user's frame)."""
        return _export().PolylineCache(self.sweep, self.frame)

    # -- the envelope ----------------------------------------------------------------------

    @_limited
    def characteristic_points(self) -> list[CharacteristicPoint]:
        """All characteristic points of Γ in the window, certified and merged by point;
        turning points are relative to the user's axes."""
        return self.envelope.points_for_axes(self.frame)

    @_limited
    def implicit_equation(self) -> fmpz_mpoly:
        """F(x, y): the implicit envelope, extraneous factors removed (up to a constant
        factor when the sweep ran turned)."""
        return self.frame.back_polynomial(self.envelope.implicit_equation())

    # -- graph and degrees -------------------------------------------------------------------

    @_limited
    def graph(self) -> nx.PlanarEmbedding:
        """The planar graph G isotopic to Γ in the window (node attribute ``vertex``, in
        the user's frame: see :meth:`Vertex.mapped_back <minkowski_exact.sweep.Vertex.
        mapped_back>`)."""
        graph = self.sweep.graph()
        if self.frame.is_identity:
            return graph
        user = graph.copy()
        for _, data in user.nodes(data=True):
            data["vertex"] = data["vertex"].mapped_back(self.frame)
        return user

    @_limited
    def edges(self) -> list[Arc]:
        """The monotone arcs of Γ in the window (each is two edges of :meth:`graph`); an
        arc's own coordinates are the sweep's (:attr:`frame`)."""
        return self.sweep.arcs

    @_limited
    def faces(self) -> list[Face]:
        """Faces of G plus the window's frame with their covering degrees; the last one is
        the outside of the window."""
        return [f.mapped_back(self.frame) for f in self.degrees.faces]

    @_limited
    def degree_at(self, point: Sequence[object]) -> int:
        """The covering degree at a rational point (exact count of preimages).

        Raises :class:`~minkowski_exact.errors.OnEnvelopeError` on Γ.
        """
        return self._user_point(point, lambda z: degree_at(self.counting, z))

    @_limited
    def boundary(self) -> list[Arc]:
        """The arcs of the region's boundary: between a face of degree 0 and one of
        non-zero degree, or for filled shapes between the filled sum and its outside."""
        return self.membership.boundary()

    @_limited
    def internal_edges(self) -> list[Arc]:
        """The envelope's arcs inside the region (paper §7 step 3, G_i)."""
        return self.membership.internal()

    @_limited
    def in_region(self, point: Sequence[object]) -> bool:
        """Whether a rational point is in the region (the sum of the curves, where the
        degree is positive, or of the filled shapes): any point off the region's own
        boundary, also on Γ (an internal arc, a phantom arc) when it lies inside a strip of
        the sweep. Raises :class:`~minkowski_exact.errors.OnEnvelopeError` on the
        boundary, and on Γ at a critical line's x.

        >>> s = minkowski_sum("t, 0; t in [0, 1] | 1, t; t in [0, 1] | 1 - t, 1; t in [0, 1] | "
        ...                   "0, 1 - t; t in [0, 1]", "cos(t)/4, sin(t)/4", filled=True)
        >>> s.in_region(("17/20", "4/5")), s.in_region(("17/20", "6/5"))  # on Γ, inside
        (True, True)
        """
        return self._user_point(point, self._in_region)

    def _filled_sum(self) -> FilledSum:
        """The sum of the filled shapes (or the stroke) in the sweep's frame."""
        assert self.filled is not None, "a filled sum"
        return FilledSum(self.counting, self.filled, stroke=self.stroke)

    def _in_region(self, z: tuple[fmpq, fmpq]) -> bool:
        """:meth:`in_region` in the sweep's frame: the exact count (with the filled test)
        off Γ; on Γ, the region's faces on the two sides of the arc through z."""
        try:
            return (degree_at(self.counting, z) > 0 if self.filled is None
                    else self._filled_sum().contains(z))
        except OnEnvelopeError:
            return self.membership.contains_on_envelope(z)

    def _user_point(self, point: Sequence[object], test: Callable[[tuple], _R]) -> _R:
        """A test at a user point run at its sweep-frame image, an OnEnvelopeError
        restated in the user's coordinates."""
        x, y = (to_fmpq(c) for c in point)
        if self.frame.is_identity:
            return test((x, y))
        turned = self.frame.turn_point((x, y))
        try:
            return test(turned)
        except OnEnvelopeError as exc:  # its message has the sweep's coordinates
            why = str(exc).removeprefix(f"the point ({turned[0]}, {turned[1]}) ")
            raise OnEnvelopeError(f"the point ({x}, {y}) {why}") from exc

    # -- geometry out ------------------------------------------------------------------------

    @_limited
    def boundary_polylines(self, tol: float = 1e-6, *,
                           internal: bool = False) -> list[Polyline]:
        """Certified polylines of the boundary arcs (see :mod:`minkowski_exact.export`)."""
        return _export().boundary_polylines(self.degrees, tol, internal=internal,
                                            cache=self.polylines, membership=self.membership)

    @_limited
    def profiles(self, tol: float = 1e-6) -> list[Profile]:
        """The region's boundary as chained paths, the region on their left (outer
        boundaries counter-clockwise, holes clockwise; open where the window cuts them),
        each with its certified bound (:func:`~minkowski_exact.paths.boundary_profiles`).

        >>> o = offset("t, 0; t in [0, 2] | 2, t; t in [0, 1] | 2 - 2*t, 1; t in [0, 1] | "
        ...            "0, 1 - t; t in [0, 1]", "1/4")
        >>> def area(p):  # shoelace: > 0 counter-clockwise
        ...     return sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1)
        ...                in zip(p.points, p.points[1:])) / 2
        >>> [(p.closed, round(area(p), 4)) for p in o.profiles(1e-6)]  # 3.5 + π/16, 3/4
        [(True, 3.6963), (True, -0.75)]
        """
        from .paths import boundary_profiles

        return boundary_profiles(self.degrees, tol, cache=self.polylines,
                                 membership=self.membership)

    @_limited
    def boundary_curves(self, tol: float = 1e-6, internal: bool = False) -> list[CurvePath]:
        """The region's boundary as chained, oriented paths of exact lines and circular
        arcs where it is exact (an edge ⊕ a point, a round pen's copies at corners; an
        elliptic nib's: elliptic arcs), certified cubic Béziers along curved pieces
        (their translates, a round or
        elliptic pen's copies along them) and certified polylines at ``tol`` elsewhere,
        each segment with its proven bound (:func:`~minkowski_exact.paths.
        boundary_curves`); with ``internal``, the envelope's arcs inside the region too,
        as open chains (or loops) after the boundary.

        >>> s = minkowski_sum("polygon(0 0, 1 0, 1 1, 0 1)", "cos(t)/4, sin(t)/4", filled=True)
        >>> [(str(p).split(",")[:2], p.bound < 1e-14) for p in s.boundary_curves()]
        [(['CurvePath(closed: 4 lines', ' 4 arcs'], True)]
        """
        from .paths import boundary_curves

        return boundary_curves(self.degrees, tol, cache=self.polylines,
                               membership=self.membership, frame=self.frame,
                               internal=internal)

    @_limited
    def region(self, tol: float = 1e-6) -> Any:
        """The region (the sum of the curves: degree > 0; or of the filled shapes)
        inside the window as a shapely (Multi)Polygon."""
        return _export().region(self.degrees, tol, self.polylines, self.membership)

    @_limited
    def write_region(self, out: str | Path, tol: float = 1e-6, *,
                     internal: bool = False, units: str = "unitless",
                     boundary: str | None = None) -> Path:
        """Write :meth:`region` to a ``.svg``, ``.dxf`` or ``.geojson`` file (see
        :func:`~minkowski_exact.export.write_region`), with the internal arcs if asked
        and the certified Hausdorff bound of its boundary in the metadata; a DXF in
        ``units`` (``"mm"``, ``"in"``, ...; unitless by default). ``boundary`` is
        ``"curves"`` (the default: :meth:`boundary_curves`, exact lines and arcs where the
        boundary is exact and certified cubics along curved pieces; DXF LINE, ARC and
        SPLINE, SVG ``L``, ``A`` and ``C``) or ``"polyline"`` (certified polylines only:
        what :meth:`Shape.from_svg <minkowski_exact.curves.Shape.from_svg>` reads back
        exactly, where an ``A`` between float ends has an irrational centre in general).
        An SVG arc is rebuilt by its reader from its rounded end points and radius: that
        reconstruction is in the bound (an arc whose single command is not within it is
        written as two). GeoJSON is polygons."""
        if boundary not in (None, "curves", "polyline"):
            raise ValueError(f"boundary is 'curves' or 'polyline', not {boundary!r}")
        export = _export()
        suffix = Path(out).suffix.lower()
        curves = self.boundary_curves(tol) if boundary != "polyline" and suffix in (
            ".svg", ".dxf") else None
        if curves is None:
            lines_out = export.boundary_polylines(self.degrees, tol, cache=self.polylines,
                                                  membership=self.membership)
            bound = max((p.bound for p in lines_out), default=0.0)
        else:
            bound = max((c.bound for c in curves), default=0.0)
        lines = [self.polylines.get(a, tol) for a in self.membership.internal()] \
            if internal else []
        # the polygons only where they are written (their polylines cost the curves' time)
        shape = None if curves is not None else export.region(
            self.degrees, tol, self.polylines, self.membership)
        return export.write_region(shape, out, bound, lines, units=units, curves=curves)

    @_limited
    def faces_geojson(self, tol: float = 1e-6) -> dict:
        """GeoJSON FeatureCollection of the faces with their degrees."""
        return _export().faces_geojson(self.degrees, tol, self.polylines)

    @_limited
    def plot(self, out: Any, **options: Any) -> Any:
        """Write a PNG/SVG picture (see :func:`minkowski_exact.export.plot`)."""
        options.setdefault("title", f"{self.a.as_sympy()} {self.convolution.symbol} "
                                    f"{self.b.as_sympy()}")
        # the points in this frame directly: a nested public call could turn the frame
        return _export().plot(self.degrees, out, cache=self.polylines,
                              membership=self.membership,
                              points=self.envelope.points_for_axes(self.frame), **options)

    def _repr_svg_(self) -> str | None:
        """Jupyter shows an analysis as its picture (:meth:`plot` as SVG, computed when it
        is shown, as shapely shows a geometry); None (the text repr instead) when the
        picture cannot be had: no matplotlib, or a refused input."""
        import tempfile

        from .errors import MinkowskiError

        with tempfile.TemporaryDirectory() as folder:
            try:
                return Path(self.plot(Path(folder) / "sum.svg")).read_text()
            except MinkowskiError:
                return None

    @_limited
    def graph_json(self, digits: int = 12) -> dict:
        """The ``graph --json`` document (:func:`~minkowski_exact.serialize.graph_document`)."""
        return graph_document(self.degrees, digits, self.frame,
                              None if self.filled is None else self.membership)

    @_limited
    def faces_json(self) -> list[dict]:
        """The faces of the ``graph --json`` document, alone."""
        faces = faces_document([f.mapped_back(self.frame) for f in self.degrees.faces])
        if self.filled is not None:
            for face in faces:
                face["in_region"] = self.membership.inside[face["id"]]
        return faces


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

        return certified_sign(dot, self.options.prec_cap, NonGenericError(
            "an offset arc lies on neither side (degenerate tangent)"))

    @_limited
    def offset_json(self, digits: int = 12) -> dict:
        """The ``offset --json`` document (:func:`~minkowski_exact.serialize.offset_document`)."""
        degrees = self.degrees
        return offset_document(degrees, [self.side(a) for a in degrees.sweep.arcs],
                               self.envelope.points_for_axes(self.frame), digits, self.frame)

    def untrimmed(self, tol: float = 1e-6) -> list[tuple[int, Polyline]]:
        """Certified polylines of every envelope arc with its side: [(side, Polyline)]."""
        return [(self.side(p.arc), p) for p in self.boundary_polylines(tol, internal=True)]

    def trimmed(self, tol: float = 1e-6) -> list[Profile]:
        """The true offset (the boundary arcs) as chained, oriented profiles, as a CAM
        tool takes them (see :meth:`profiles`; :meth:`untrimmed` has every arc's polyline
        with its side)."""
        return self.profiles(tol)


def _as_curve(curve: ShapeLike) -> Operand:
    """A curve object, one parsed from a spec (pieces separated by ``|``, contours by
    ``&``), or a shape of the contours in a sequence."""
    if isinstance(curve, Curve | PiecewiseCurve | Shape):
        return curve
    if isinstance(curve, str):
        return parse_curve(curve)
    return Shape(tuple(c if isinstance(c, Curve | PiecewiseCurve) else _contour(c)
                       for c in curve))


def _contour(spec: str) -> Curve | PiecewiseCurve:
    """A contour of a shape from its spec (a curve or pieces, no ``&``)."""
    parsed = parse_curve(spec)
    if isinstance(parsed, Shape):
        raise CurveSpecError("a contour of a shape cannot itself be a shape (\"&\")")
    return parsed
