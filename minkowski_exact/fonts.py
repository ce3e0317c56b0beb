"""Fonts out: every chosen glyph of a TrueType font offset by a filled pen (glyph ⊕ pen)
or stroked (its contours as paths ⊕ pen), written back as a new font with fontTools.

Each glyph's region boundary comes as :func:`~minkowski_exact.paths.boundary_curves`
(exact lines and circular arcs where the boundary is exact, certified cubic Béziers and
polylines elsewhere; an elliptic arc as its certified cubics) and is drawn in the font's
units with TrueType's pieces: a line as a line, a polyline as lines, a circular arc as
quadratic Béziers of at most an eighth of a turn, each with its control point where the
arc's end tangents meet, a cubic as the quadratic spline of fontTools' cu2qu. A glyph's
bound (in em) is its drawn curves' bound, plus
the quadratics' deviation from their arcs (bounded in arb over 64 parameter intervals
each: a quadratic in the sector of its arc is within that deviation of the arc) or from
their cubics (exactly, :func:`_spline_deviation`), plus the rounding of every point to
integer font units
(√2/2 unit). Outer contours run clockwise, as TrueType fills them. Advance widths are
kept; the pen, the kind of sum and the largest bound go into the name table (ID 10, the
description). A glyph that fails (a refused input, a time limit) is listed in the report
and left as it was. An ``.otf`` output is CFF-flavoured OpenType instead: the cubics go in
as they are (no spline, no cu2qu error), the arcs' quadratics as the cubics they are, the
other glyphs' quadratics likewise (composites decomposed through the offset glyphs);
each control point rounded to units once.
Written here: fontTools writes glyphs but knows nothing of offsets.

>>> from flint import arb
>>> _deviation((1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.0, 0.0), 1.0) < 0.21  # a quarter turn
True
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from flint import arb

from .algebra.polys import arb_prec
from .analysis import minkowski_sum, stroke
from .curves import Shape
from .errors import InputError, MinkowskiError, MissingExtraError, PrecisionCapError
from .paths import CurvePath, Segment

__all__ = ["FontReport", "glyph_paths", "offset_font"]

#: The most an arc's quadratic turns (an eighth of a turn: deviation below r·10⁻³).
_QUADRATIC_TURN = math.pi / 4
#: Parameter intervals over which a quadratic's distance to its centre is bounded.
_PIECES = 64


@dataclass
class FontReport:
    """What :func:`offset_font` wrote: the bound per glyph (em units) and the glyphs
    that failed, each with its one-line reason."""

    path: Path
    bounds: dict[str, float] = field(default_factory=dict)
    failed: dict[str, str] = field(default_factory=dict)

    @property
    def bound(self) -> float:
        """The largest bound of the glyphs written (em units)."""
        return max(self.bounds.values(), default=0.0)


def glyph_paths(font_path: str, char: str, pen: str, filled: bool,
                tol: float) -> list[CurvePath] | str:
    """One glyph's region boundary as curves, or the one-line reason it failed: one task
    of a font, in this process or on a Dask worker."""
    try:
        shape = Shape.from_glyph(font_path, char)
        analysis = minkowski_sum(shape, pen, filled=True) if filled else stroke(shape, pen)
        return analysis.boundary_curves(tol)
    except MinkowskiError as exc:
        return str(exc)


def offset_font(font_path: str | Path, pen: str, out: str | Path, chars: Sequence[str], *,
                filled: bool = True, tol: float = 1e-6,
                progress: Callable[[str], None] | None = None,
                workers: int | None = None, scheduler: str | None = None,
                client: Any = None) -> FontReport:
    """Offset (``filled``: glyph ⊕ filled pen) or stroke (``filled=False``: the glyph's
    contours as paths ⊕ filled pen) the glyphs of ``chars`` and write the font to
    ``out`` (module docstring). The pen is a spec in em units, e.g. ``"cos(t)/50,
    sin(t)/50"``. With ``workers`` (a local Dask cluster of that many processes),
    ``scheduler`` (a running one's address) or ``client``, the glyphs are computed as
    Dask tasks (:class:`~minkowski_exact.batch.DaskClient`); a task that fails (a lost
    worker) lists its glyph as failed."""
    try:
        from fontTools.pens.recordingPen import RecordingPen
        from fontTools.pens.ttGlyphPen import TTGlyphPen
        from fontTools.ttLib import TTFont
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise MissingExtraError("writing fonts needs fontTools (the 'fonts' extra)") from exc
    font = TTFont(str(font_path))
    if "glyf" not in font:
        raise InputError(f"{font_path} has no TrueType outlines (glyf): only TrueType fonts "
                         "are read")
    cubic = Path(out).suffix.lower() == ".otf"
    if cubic and "fvar" in font:
        raise InputError(f"{font_path} is a variable font: its variations (gvar) need its "
                         "TrueType outlines, write a .ttf")
    units = font["head"].unitsPerEm
    cmap = font.getBestCmap() or {}
    report = FontReport(Path(out))
    present = [c for c in chars if cmap.get(ord(c)) is not None]
    report.failed.update({c: f"the font has no glyph for {c!r}" for c in chars
                          if c not in present})
    dask = workers is not None or scheduler is not None or client is not None
    results = (_on_dask(present, str(font_path), pen, filled, tol, progress, client,
                        scheduler, workers) if dask
               else _in_process(present, str(font_path), pen, filled, tol, progress))
    glyph_set = font.getGlyphSet()
    drawn: dict[str, Any] = {}  # glyph name -> a TrueType glyph or a CFF charstring
    for char, paths in results.items():
        if isinstance(paths, str):
            report.failed[char] = paths
            continue
        name = cmap[ord(char)]
        glyph_pen = RecordingPen() if cubic else TTGlyphPen(None)
        try:
            extra = max((_draw(glyph_pen, path, units, tol, cubic) for path in paths),
                        default=0.0)
        except PrecisionCapError as exc:  # listed, like a glyph whose sum failed
            report.failed[char] = str(exc)
            continue
        drawn[name] = glyph_pen if cubic else glyph_pen.glyph()
        # half a unit each way, the products p·units and the raised handles in floats
        rounding = math.sqrt(2) / 2 / units * (1 + 1e-9) + 1e-15
        drawn_bound = max((c.bound for p in paths for s in p.segments
                           for c in (s.cubics or (s,))), default=0.0)  # as drawn
        report.bounds[char] = drawn_bound + extra + rounding if paths else 0.0
    kind = "offset" if filled else "stroke"
    description = (f"{kind} by the pen {pen}, certified within {report.bound:.3g} em "
                   "(minkowski_exact)")
    if cubic:
        _as_cff(font, drawn, glyph_set)
    else:
        for name, glyph in drawn.items():
            glyph.recalcBounds(font["glyf"])
            font["glyf"][name] = glyph
            font["hmtx"][name] = (font["hmtx"][name][0], getattr(glyph, "xMin", 0))
    font["name"].setName(description, 10, 3, 1, 0x409)
    font.save(str(out))
    return report


def _as_cff(font: Any, drawn: dict[str, Any], glyph_set: Any) -> None:
    """Turn a TrueType font into a CFF-flavoured OpenType one in place (fontTools'
    FontBuilder): the ``drawn`` glyphs (recordings of their outlines, TrueType's
    direction) as charstrings, every other glyph's quadratics as the cubics they exactly
    are (rounded to units as TrueType's points are), composites decomposed through the
    drawn glyphs (an accented letter follows its offset base), every contour turned to
    CFF's direction, hinting tables dropped, the left side bearings those of the new
    outlines."""
    from fontTools.fontBuilder import FontBuilder
    from fontTools.pens.recordingPen import DecomposingRecordingPen
    from fontTools.pens.reverseContourPen import ReverseContourPen
    from fontTools.pens.t2CharStringPen import T2CharStringPen

    overlay = {name: drawn.get(name, glyph_set[name]) for name in font.getGlyphOrder()}
    charstrings = {}
    for name in font.getGlyphOrder():
        recording = DecomposingRecordingPen(overlay)
        overlay[name].draw(recording)
        pen = T2CharStringPen(font["hmtx"][name][0], None)
        recording.replay(ReverseContourPen(pen))  # CFF's outer contours turn left
        charstrings[name] = pen.getCharString()
    for tag in ("glyf", "loca", "fpgm", "prep", "cvt ", "gasp", "hdmx", "LTSH", "VDMX"):
        if tag in font:
            del font[tag]
    builder = FontBuilder(font=font)
    names = font["name"]
    ps_name = names.getDebugName(6) or "minkowski-exact"
    builder.setupCFF(ps_name, {"FullName": names.getDebugName(4) or ps_name,
                               "FamilyName": names.getDebugName(1) or ps_name},
                     charstrings, {})
    builder.setupMaxp()
    strings = font["CFF "].cff.topDictIndex[0].CharStrings
    for name in font.getGlyphOrder():
        bounds = strings[name].calcBounds(strings)
        font["hmtx"][name] = (font["hmtx"][name][0], round(bounds[0]) if bounds else 0)


def _in_process(chars: Sequence[str], font_path: str, pen: str, filled: bool, tol: float,
                progress: Callable[[str], None] | None) -> dict[str, list[CurvePath] | str]:
    """The glyphs one after the other, in this process."""
    out: dict[str, list[CurvePath] | str] = {}
    for k, char in enumerate(chars, 1):
        if progress is not None:
            progress(f"font: glyph {k} of {len(chars)} ({char!r})")
        out[char] = glyph_paths(font_path, char, pen, filled, tol)
    return out


def _on_dask(chars: Sequence[str], font_path: str, pen: str, filled: bool, tol: float,
             progress: Callable[[str], None] | None, client: Any, scheduler: str | None,
             workers: int | None) -> dict[str, list[CurvePath] | str]:
    """The glyphs as Dask tasks; the results in the order of ``chars``."""
    from distributed import as_completed

    from .batch import DaskClient

    out: dict[str, list[CurvePath] | str] = {}
    with DaskClient(client, scheduler, workers, "auto") as dask_client:
        futures = {dask_client.submit(glyph_paths, font_path, char, pen, filled, tol,
                                      pure=False): char for char in chars}
        for done, future in enumerate(as_completed(futures), 1):
            char = futures[future]
            try:
                out[char] = future.result()
            except Exception as exc:  # the task itself failed (a lost worker): listed
                out[char] = f"the glyph's task failed: {exc}"
            if progress is not None:
                progress(f"font: glyph {done} of {len(chars)} done ({char!r})")
    return {char: out[char] for char in chars}


def _draw(glyph_pen: Any, path: CurvePath, units: int, tol: float,
          cubic: bool = False) -> float:
    """Draw one closed path in integer font units, clockwise (TrueType's outer direction:
    the path runs counter-clockwise around the region; a CFF font's glyphs are turned
    back as a whole, composites with them, in :func:`_as_cff`), cubics as they are when
    ``cubic`` (for CFF) or as quadratic splines; the most its arcs' quadratics (or the
    splines of its cubics) deviate, in em."""
    if not path.closed:
        raise InputError("an open boundary path cannot be a glyph contour")

    def at(p: tuple[float, float]) -> tuple[int, int]:
        return round(p[0] * units), round(p[1] * units)

    # an elliptic arc as the certified cubics of its copies
    flat = [c for s in path.segments for c in (s.cubics or (s,))]
    segments = [_reversed(s) for s in reversed(flat)]
    glyph_pen.moveTo(at(segments[0].start))
    deviation = 0.0
    for segment in segments:
        if segment.kind == "arc":
            start = segment.start
            for control, end, off in _quadratics(segment, tol):
                if cubic:  # the quadratic as the cubic it is, rounded once
                    glyph_pen.curveTo(*(at(p) for p in _raised(start, control, end)))
                else:
                    glyph_pen.qCurveTo(at(control), at(end))
                start = end
                deviation = max(deviation, off)
        elif segment.kind == "bezier" and cubic:
            glyph_pen.curveTo(*(at(p) for p in segment.points[1:]))
        elif segment.kind == "bezier":
            # much finer than a font unit buys nothing: every point is rounded to units
            *offs, end = _quadratic_spline(segment.points, max(tol, 0.1 / units))
            glyph_pen.qCurveTo(*(at(p) for p in offs), at(end))
            deviation = max(deviation, _spline_deviation(segment.points, [*offs, end]))
        elif segment.kind == "polyline":
            for point in segment.points[1:]:
                glyph_pen.lineTo(at(point))
        else:
            glyph_pen.lineTo(at(segment.end))
    glyph_pen.closePath()
    return deviation


def _raised(p0: Sequence[Any], p1: Sequence[Any], p2: Sequence[Any]
            ) -> tuple[tuple[Any, Any], ...]:
    """The handles and end of the cubic that is the quadratic p0, p1, p2 (floats, or
    exact rationals)."""
    return ((p0[0] + 2 * (p1[0] - p0[0]) / 3, p0[1] + 2 * (p1[1] - p0[1]) / 3),
            (p2[0] + 2 * (p1[0] - p2[0]) / 3, p2[1] + 2 * (p1[1] - p2[1]) / 3),
            (p2[0], p2[1]))


def _reversed(segment: Segment) -> Segment:
    """The same segment run the other way."""
    angles = segment.angles[::-1] if segment.angles is not None else None
    return Segment(segment.kind, segment.end, segment.start, segment.bound, segment.arcs,
                   center=segment.center, radius=segment.radius, angles=angles,
                   ccw=not segment.ccw, points=segment.points[::-1])


def _quadratics(arc: Segment, tol: float) -> list[tuple[tuple[float, float],
                                                       tuple[float, float], float]]:
    """An arc as quadratic Béziers of at most :data:`_QUADRATIC_TURN` each, and fine
    enough to deviate by about ``tol``: (control, end, deviation) with the control point
    where the piece's end tangents meet and a proven bound of the piece's radial
    deviation from its circle."""
    assert arc.center is not None and arc.radius is not None and arc.angles is not None
    (cx, cy), r = arc.center, arc.radius
    a0, a1 = arc.angles
    turn = (a1 - a0) % (2 * math.pi) if arc.ccw else -((a0 - a1) % (2 * math.pi))
    # a piece turning by φ deviates by about r·φ⁴/128: as fine as the tolerance asks
    finest = (128 * tol / r) ** 0.25
    n = max(1, math.ceil(abs(turn) / min(_QUADRATIC_TURN, finest)))
    step = turn / n
    out = []
    for k in range(n):
        t0, t1 = a0 + k * step, a0 + (k + 1) * step
        # the first starts where the arc does, as drawn (its deviation proved for it)
        p0 = arc.start if k == 0 else (cx + r * math.cos(t0), cy + r * math.sin(t0))
        p2 = arc.end if k == n - 1 else (cx + r * math.cos(t1), cy + r * math.sin(t1))
        reach = r / math.cos(step / 2)
        control = (cx + reach * math.cos((t0 + t1) / 2), cy + reach * math.sin((t0 + t1) / 2))
        out.append((control, p2, _deviation(p0, control, p2, arc.center, r)))
    return out


def _quadratic_spline(cubic: Sequence[tuple[float, float]], tol: float
                      ) -> list[tuple[float, float]]:
    """The off-curve points and the end of a TrueType quadratic spline near a cubic
    (fontTools' cu2qu at about ``tol``: the cubic cut at n equal parameter steps, one
    quadratic each, on-curve points implied at the midpoints of the off-curve ones)."""
    from fontTools.cu2qu import curve_to_quadratic
    from fontTools.cu2qu.errors import ApproxNotFoundError

    try:
        return [tuple(p) for p in curve_to_quadratic(list(cubic), tol)[1:]]
    except ApproxNotFoundError as exc:  # more than cu2qu's 100 quadratics
        raise PrecisionCapError("a cubic of the glyph's boundary needs more quadratics than "
                                "cu2qu makes at the font's precision") from exc


def _spline_deviation(cubic: Sequence[tuple[float, float]],
                      spline: Sequence[tuple[float, float]]) -> float:
    """A proven bound of the distance between a cubic and the quadratic spline that
    :func:`_quadratic_spline` made of it (its off-curve points and end): the k-th of the n
    quadratics, raised to degree 3, against the cubic's k-th n-th (de Casteljau, exact
    rationals), one parameter for both; the difference is a cubic, within the convex hull
    of its Bernstein coefficients, so its largest coefficient bounds it (cu2qu's own
    error test is in floats)."""
    from fractions import Fraction

    *offs, end = [tuple(Fraction(c) for c in p) for p in spline]
    start = tuple(Fraction(c) for c in cubic[0])
    n = len(offs)
    ons = [start, *[_mid(offs[k], offs[k + 1]) for k in range(n - 1)], end]
    worst = Fraction(0)
    for k in range(n):
        piece = _cut([tuple(Fraction(c) for c in p) for p in cubic], Fraction(k, n),
                     Fraction(k + 1, n))
        q0, q1, q2 = ons[k], offs[k], ons[k + 1]
        raised = [q0, *_raised(q0, q1, q2)]
        for p, q in zip(piece, raised, strict=True):
            worst = max(worst, (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2)
    with arb_prec(128):
        return float(arb(worst.numerator).sqrt().upper() / arb(worst.denominator).sqrt()
                     .lower()) * (1 + 1e-12) if worst else 0.0


def _mid(p: tuple, q: tuple) -> tuple:
    return tuple((a + b) / 2 for a, b in zip(p, q, strict=True))


def _cut(controls: list[tuple], lo: Any, hi: Any) -> list[tuple]:
    """The control points of a Bézier restricted to [lo, hi] (de Casteljau twice, exact)."""
    def split(points: list[tuple], t: Any) -> tuple[list[tuple], list[tuple]]:
        left, right, row = [points[0]], [points[-1]], points
        while len(row) > 1:
            row = [tuple(a + t * (b - a) for a, b in zip(p, q, strict=True))
                   for p, q in itertools.pairwise(row)]
            left.append(row[0])
            right.append(row[-1])
        return left, right[::-1]

    _, tail = split(controls, lo)
    head, _ = split(tail, (hi - lo) / (1 - lo)) if lo < 1 else (tail, None)
    return head


def _deviation(p0: tuple[float, float], p1: tuple[float, float], p2: tuple[float, float],
               center: tuple[float, float], r: float) -> float:
    """A proven bound of | |B(t) − c| − r | over t in [0, 1] for the quadratic B through
    p0, p1, p2: with B(t) − c = At² + Bt + C and g = |B − c|² − r², the deviation is
    |g| / (|B − c| + r) ≤ |g| / r, and g on each of :data:`_PIECES` intervals
    [t0, t0 + h] lies within g(t0) + g'([t0, t0 + h])·[0, h] (the mean value theorem, in
    arb: a bound of width O(h²))."""
    with arb_prec(128):
        c = [arb(p0[i]) - center[i] for i in (0, 1)]
        b = [2 * (arb(p1[i]) - arb(p0[i])) for i in (0, 1)]
        a = [arb(p0[i]) - 2 * arb(p1[i]) + arb(p2[i]) for i in (0, 1)]
        rr = arb(r)

        def g(t: arb) -> arb:
            x, y = ((a[i] * t + b[i]) * t + c[i] for i in (0, 1))
            return x * x + y * y - rr * rr

        def dg(t: arb) -> arb:
            x, y = ((a[i] * t + b[i]) * t + c[i] for i in (0, 1))
            dx, dy = (2 * a[i] * t + b[i] for i in (0, 1))
            return 2 * (x * dx + y * dy)

        h = arb(1) / _PIECES
        worst = arb(0)
        for k in range(_PIECES):
            t0 = arb(k) / _PIECES
            piece = g(t0).abs_upper() + dg(t0 + arb(0).union(h)).abs_upper() * h
            worst = piece if piece > worst else worst
        return float((worst / rr).upper()) * (1 + 1e-12)
