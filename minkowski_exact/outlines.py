"""Outlines read from files, as exact Bézier control points: the contours of a font's glyph
(fontTools: TrueType quadratics, CFF cubics, composite glyphs) and of an SVG drawing's
paths, rectangles, polygons, circles and ellipses (svgelements' path lexer for the syntax,
every number read as the exact rational it spells).

A contour is a list of pieces, each the control points of a Bézier piece (2 for a straight
piece, 3 quadratic, 4 cubic) as exact rationals, or a :class:`ConicPiece` (an SVG arc: a
rational quadratic Bézier, exactly); consecutive pieces share their end points and the
last ends where the first begins. Font units are divided by the em (units per em),
so that the em is 1; fontTools gives integer coordinates (the implied on-curve points of
TrueType halves of integers), which are exact floats, so nothing is rounded.
:meth:`minkowski_exact.curves.Shape.from_glyph` builds the curves.

>>> glyph_outline("/nonexistent.ttf", "o")
Traceback (most recent call last):
...
minkowski_exact.errors.InputError: cannot read the font /nonexistent.ttf: ...
"""

from __future__ import annotations

import functools
import itertools
import math
import os
import re
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from .errors import InputError, MissingExtraError
from .rationals import MAX_DIGITS, exact_number

__all__ = ["ConicPiece", "Contour", "Point", "arc_pieces", "glyph_outline", "svg_outline"]

Point = tuple[Fraction, Fraction]


@dataclass(frozen=True)
class ConicPiece:
    """A rational quadratic Bézier piece with exact weights: an arc of an ellipse."""

    points: tuple[Point, Point, Point]
    weights: tuple[Fraction, Fraction, Fraction]


#: One closed contour: its Bézier pieces' control points (or conic pieces).
Contour = list[list[Point] | ConicPiece]


def glyph_outline(font_path: str, char: str) -> list[Contour]:
    """The contours of the glyph of ``char`` (one character) in a TrueType or OpenType
    font, in em units."""
    try:
        from fontTools.pens.basePen import decomposeQuadraticSegment
        from fontTools.pens.recordingPen import DecomposingRecordingPen
        from fontTools.ttLib import TTFont, TTLibError
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise MissingExtraError("reading fonts needs fontTools (the 'fonts' extra)") from exc
    if len(char) != 1:
        raise InputError(f"a glyph is named by one character, got {char!r}")
    try:
        font = TTFont(font_path)
        em = font["head"].unitsPerEm
        glyph_set = font.getGlyphSet()
        name = (font.getBestCmap() or {}).get(ord(char))
    except (OSError, TTLibError, KeyError) as exc:
        raise InputError(f"cannot read the font {font_path}: {exc}") from None
    except Exception as exc:  # a broken file: fontTools' own checks (struct, assert)
        raise InputError(f"cannot read the font {font_path}: {type(exc).__name__}: "
                         f"{exc}") from None
    if name is None:
        raise InputError(f"the font {font_path} has no glyph for {char!r}")
    if not (isinstance(em, int) and em > 0):  # a broken head table: nothing to scale by
        raise InputError(f"cannot read the font {font_path}: its units per em are {em!r}")
    pen = DecomposingRecordingPen(glyph_set)
    try:
        glyph_set[name].draw(pen)  # the glyph's own tables are decoded only here
    except Exception as exc:  # a broken glyph: fontTools' own checks (struct, assert, ...)
        raise InputError(f"cannot read the glyph of {char!r} in {font_path}: "
                         f"{type(exc).__name__}: {exc}") from None

    def point(p: tuple[float, float]) -> Point:
        return exact_number(p[0]) / em, exact_number(p[1]) / em

    out: list[Contour] = []
    pieces: Contour = []
    current = start = (Fraction(0), Fraction(0))
    for op, args in pen.value:
        if op == "moveTo":
            current = start = point(args[0])
            pieces = []
        elif op == "lineTo":
            following = point(args[0])
            if following != current:
                pieces.append([current, following])
            current = following
        elif op == "qCurveTo":
            if args[-1] is None:
                raise InputError(f"the glyph of {char!r} has a contour without on-curve "
                                 "points, which is not supported")
            for off, on in decomposeQuadraticSegment(args):
                pieces.append([current, point(off), point(on)])
                current = point(on)
        elif op == "curveTo":
            c1, c2, end = (point(p) for p in args)
            pieces.append([current, c1, c2, end])
            current = end
        elif op in ("closePath", "endPath"):
            if current != start:
                pieces.append([current, start])
            if pieces:
                out.append(pieces)
    if not out:
        raise InputError(f"the glyph of {char!r} in {font_path} has no contour")
    return out


# -- SVG --------------------------------------------------------------------------------------

#: An affine map (a, b, c, d, e, f): (x, y) -> (a·x + c·y + e, b·x + d·y + f), as in SVG.
Affine = tuple[Fraction, Fraction, Fraction, Fraction, Fraction, Fraction]
_IDENTITY: Affine = (Fraction(1), Fraction(0), Fraction(0), Fraction(1), Fraction(0),
                     Fraction(0))
#: SVG's user space (y down) to the plane of the analysis (y up): (x, y) -> (x, -y), so
#: that a drawing is the shape its viewer shows, upright.
_Y_UP: Affine = (Fraction(1), Fraction(0), Fraction(0), Fraction(-1), Fraction(0),
                 Fraction(0))
_DRAWN = ("path", "rect", "circle", "ellipse", "polygon", "polyline")
_UNDRAWN = ("defs", "title", "desc", "metadata", "style")
_SVG_NS = "http://www.w3.org/2000/svg"
#: Path data given directly: a move command followed by a number.
_PATH_DATA = re.compile(r"[Mm]\s*[-+]?(\d|\.\d)")
_IGNORED = ("svg", "g", *_UNDRAWN)


def svg_outline(source: str, element_id: str | None = None) -> list[Contour | str]:
    """The contours of an SVG file's drawn elements (or of the element ``element_id`` and
    what it contains), or of path data given directly (a string starting with a path
    command). A contour is a list of Bézier pieces, or the spec string of a closed
    curve (a circle or an ellipse, exactly). Coordinates are the exact rationals the file
    spells through the ``transform`` attributes (matrix, translate, scale and quarter-turn
    rotations: exact; others are refused), mapped from SVG's y-down axes to the y-up
    plane of the analysis, (x, y) -> (x, -y): the shape is the one a viewer shows,
    upright (and a region written by :func:`~minkowski_exact.export.write_region` reads
    back as it was computed).

    >>> [[tuple(map(str, p)) for p in piece] for piece in svg_outline("M 0 0 h 1 v 1")[0]]
    [[('0', '0'), ('1', '0')], [('1', '0'), ('1', '-1')]]
    """
    stripped = source.strip()
    if _PATH_DATA.match(stripped) and not os.path.exists(source):
        return list(_path_contours(stripped, _Y_UP))
    import xml.etree.ElementTree as ET  # here: a few ms of every start-up otherwise

    try:
        root = ET.fromstring(source) if stripped.startswith("<") else ET.parse(source).getroot()
    except (OSError, ET.ParseError) as exc:
        raise InputError(f"cannot read the SVG {source[:60]!r}: {exc}") from None
    if element_id is not None:
        found = [(e, m) for e, m in _walk(root, _Y_UP) if e.get("id") == element_id]
        if not found:
            raise InputError(f"the SVG has no element with id {element_id!r}")
        element, matrix = found[0]  # its matrix has its own transform already
        items = list(_walk(element, _IDENTITY, own=matrix))
    else:
        items = list(_walk(root, _Y_UP))
    out: list[Contour | str] = []
    for element, matrix in items:
        namespace, tag = _name(element)
        if namespace not in ("", _SVG_NS) or element.get("display") == "none":
            continue  # an editor's own data (Inkscape's namedview, ...), or not drawn
        if tag in _DRAWN:
            out += _element_contours(tag, element, matrix)
        elif tag not in _IGNORED:
            raise InputError(f"the SVG element <{tag}> is not supported (paths, rect, "
                             "circle, ellipse, polygon and polyline are)")
    if not out:
        raise InputError("the SVG draws no path, rect, circle, ellipse or polygon")
    return out


def _walk(element, parent: Affine, own: Affine | None = None):
    """Each element with the product of its and its ancestors' transforms, in document
    order (not what metadata, definitions, titles, styles, hidden elements and other
    namespaces hold: they draw nothing).

    A stack instead of recursion: a file may nest groups deeper than Python's recursion
    limit (5000 ``<g>`` raised RecursionError).

    >>> import xml.etree.ElementTree as ET
    >>> deep = ET.fromstring("<g>" * 5000 + "<path/>" + "</g>" * 5000)
    >>> [_name(e)[1] for e, _ in _walk(deep, _IDENTITY)][-2:]
    ['g', 'path']
    """
    stack = [(element, parent, own)]
    while stack:
        element, parent, own = stack.pop()
        matrix = own if own is not None else _local(element, parent)
        yield element, matrix
        namespace, tag = _name(element)
        if (tag not in _UNDRAWN and namespace in ("", _SVG_NS)
                and element.get("display") != "none"):
            stack.extend((child, matrix, None) for child in reversed(element))


def _name(element) -> tuple[str, str]:
    """(namespace, local name) of an element's tag."""
    if isinstance(element.tag, str) and element.tag.startswith("{"):
        namespace, _, tag = element.tag[1:].partition("}")
        return namespace, tag
    return "", element.tag if isinstance(element.tag, str) else ""


def _local(element, parent: Affine) -> Affine:
    matrix = _compose(parent, _transform(element.get("transform", "")))
    if _name(element)[1] == "svg" and (element.get("x") or element.get("y")):
        # a nested viewport's origin; its own viewBox would scale: not supported
        if element.get("viewBox"):
            raise InputError("a nested <svg> with x, y and a viewBox is not supported")
        zero, one = Fraction(0), Fraction(1)
        shift = (one, zero, zero, one, _number(element.get("x", "0")),
                 _number(element.get("y", "0")))
        matrix = _compose(matrix, shift)
    return matrix


def _compose(m: Affine, n: Affine) -> Affine:
    a, b, c, d, e, f = m
    p, q, r, s, t, u = n
    return (a * p + c * q, b * p + d * q, a * r + c * s, b * r + d * s, a * t + c * u + e,
            b * t + d * u + f)


_SVG_NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?")


def _number(text: str) -> Fraction:
    """An SVG number (a decimal, optionally in px) as the exact rational it spells."""
    value = text.strip().removesuffix("px")
    if not _SVG_NUMBER.fullmatch(value):
        raise InputError(f"not an SVG number (units other than px are not supported): "
                         f"{text.strip()[:40]!r}")
    return exact_number(value)


_TRANSFORM = re.compile(r"([A-Za-z]+)\s*\(([^)]*)\)")
#: A whole transform list: transforms separated by spaces or one comma.
_TRANSFORM_LIST = re.compile(r"\s*(?:[A-Za-z]+\s*\([^)]*\)\s*(?:,\s*)?)*")


def _transform(text: str) -> Affine:
    """An SVG transform list, exactly.

    >>> [str(v) for v in _transform("translate(1, 2) scale(3)")]
    ['3', '0', '0', '3', '1', '2']
    >>> _transform("rotate 30")
    Traceback (most recent call last):
    ...
    minkowski_exact.errors.InputError: cannot read the SVG transform 'rotate 30'
    """
    if not _TRANSFORM_LIST.fullmatch(text):  # text outside name(args) was dropped silently
        raise InputError(f"cannot read the SVG transform {' '.join(text.split())[:40]!r}")
    matrix = _IDENTITY
    for name, args in _TRANSFORM.findall(text):
        values = [_number(v) for v in re.split(r"[\s,]+", args.strip()) if v]
        one = Fraction(1)
        zero = Fraction(0)
        if name == "matrix" and len(values) == 6:
            step = tuple(values)
        elif name == "translate" and len(values) in (1, 2):
            step = (one, zero, zero, one, values[0], values[1] if len(values) == 2 else zero)
        elif name == "scale" and len(values) in (1, 2):
            sy = values[1] if len(values) == 2 else values[0]
            step = (values[0], zero, zero, sy, zero, zero)
        elif name == "rotate" and len(values) in (1, 3) and values[0] % 90 == 0:
            c, s = {0: (1, 0), 1: (0, 1), 2: (-1, 0), 3: (0, -1)}[int(values[0] // 90) % 4]
            step = (Fraction(c), Fraction(s), Fraction(-s), Fraction(c), zero, zero)
            if len(values) == 3:  # about (cx, cy): translate(c) rotate translate(-c)
                cx, cy = values[1], values[2]
                step = _compose(_compose((one, zero, zero, one, cx, cy), step),
                                (one, zero, zero, one, -cx, -cy))
        else:
            shown = " ".join(args.split())[:40]  # one line, however the file wraps it
            raise InputError(f"the SVG transform {name}({shown}) is not exact (matrix, "
                             "translate, scale and quarter-turn rotate are)")
        matrix = _compose(matrix, step)  # type: ignore[arg-type]
    return matrix


def _apply(m: Affine, point: Point) -> Point:
    a, b, c, d, e, f = m
    x, y = point
    return a * x + c * y + e, b * x + d * y + f


def _element_contours(tag: str, element, m: Affine) -> list[Contour | str]:
    def attribute(name: str, default: str | None = None) -> Fraction:
        value = element.get(name, default)
        if value is None:
            raise InputError(f"the SVG <{tag}> has no {name}")
        return _number(value)

    if tag == "path":
        return list(_path_contours(element.get("d", ""), m))
    if tag in ("polygon", "polyline"):
        numbers = [_number(v) for v in re.split(r"[\s,]+", element.get("points", "").strip())
                   if v]
        if len(numbers) % 2 or len(numbers) < 4:
            raise InputError(f"the SVG <{tag}> needs pairs of coordinates")
        points = list(zip(numbers[::2], numbers[1::2], strict=True))
        return [_polyline(points, tag == "polygon", m)]
    if tag == "rect":
        x, y = attribute("x", "0"), attribute("y", "0")
        w, h = attribute("width"), attribute("height")
        return [_rounded_rectangle(x, y, w, h, element.get("rx"), element.get("ry"), m)]
    cx, cy = attribute("cx", "0"), attribute("cy", "0")
    rx = attribute("r") if tag == "circle" else attribute("rx")
    ry = rx if tag == "circle" else attribute("ry")
    a, b, c, d = m[:4]
    # (cx + rx cos t, cy + ry sin t) through m: a closed rational curve, exactly
    x0, y0 = (_spelled(v) for v in _apply(m, (cx, cy)))
    xc, xs, yc, ys = (_spelled(v) for v in (a * rx, c * ry, b * rx, d * ry))
    return [f"{x0} + ({xc})*cos(t) + ({xs})*sin(t), {y0} + ({yc})*cos(t) + ({ys})*sin(t)"]


def _spelled(q: Fraction) -> str:
    """A rational as the text of a spec or a message; one too long for that is refused
    (Python's str() of an integer stops at 4300 digits, and so does the spec's parser).

    >>> _spelled(Fraction(-3, 4))
    '-3/4'
    """
    if max(abs(q.numerator), q.denominator).bit_length() > MAX_DIGITS * 10 // 3:
        raise InputError(f"a number of the SVG has more than {MAX_DIGITS} digits")
    return str(q)


def _rounded_rectangle(x: Fraction, y: Fraction, w: Fraction, h: Fraction, rx_text: str | None,
                       ry_text: str | None, m: Affine) -> Contour:
    """An SVG rect, its corners rounded by quarter ellipses when rx or ry is given (one
    stands for both; each at most half the side, SVG 1.1 §9.2)."""
    given_x = _number(rx_text) if rx_text else None
    given_y = _number(ry_text) if ry_text else None
    rx = min(given_x if given_x is not None else given_y or Fraction(0), w / 2)
    ry = min(given_y if given_y is not None else given_x or Fraction(0), h / 2)
    if rx == 0 or ry == 0:
        return _polyline([(x, y), (x + w, y), (x + w, y + h), (x, y + h)], True, m)
    path = _PathBuilder(m)
    path.move((x + rx, y), False)
    for line_end, arc_end in (((x + w - rx, y), (x + w, y + ry)),
                              ((x + w, y + h - ry), (x + w - rx, y + h)),
                              ((x + rx, y + h), (x, y + h - ry)),
                              ((x, y + ry), (x + rx, y))):
        path.line(line_end, False)  # (none where the corners meet: rx = w/2)
        path.arc(rx, ry, 0, False, True, arc_end, False)
    path.closed(False)
    return path.contours[0]


def _polyline(points: list[Point], closed: bool, m: Affine) -> Contour:
    """Straight pieces through the points (back to the first one if ``closed``)."""
    ends = [*points, points[0]] if closed else points
    return [[_apply(m, p), _apply(m, q)] for p, q in itertools.pairwise(ends)
            if p != q]


def _path_contours(data: str, m: Affine) -> list[Contour]:
    builder = _PathBuilder(m)
    try:
        _exact_lexer()().parse(builder, data)
        builder.end()  # the lexer does not call it: the last subpath, closed or not
    except InputError:
        raise
    except (ValueError, TypeError, IndexError) as exc:
        raise InputError(f"bad SVG path data {data[:60]!r}: "
                         f"{str(exc) or 'a command lacks numbers'}") from None
    return builder.contours


@functools.cache
def _exact_lexer() -> Any:
    """svgelements' path lexer class, reading each number as the exact rational it spells
    (its own reads floats, and adds relative coordinates in floats); made once."""
    try:
        import svgelements
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise MissingExtraError("reading SVG needs svgelements (the 'svg' extra)") from exc

    class ExactLexer(svgelements.SVGLexicalParser):
        pos: int
        limit: int
        pathd: str

        def _number(self) -> Fraction | None:
            while self.pos < self.limit:
                match = svgelements.num_re.match(self.pathd, self.pos)
                if match is None:
                    return None
                if match.lastgroup == "CLOSE":
                    self.inline_close = match.group()
                    return None
                self.pos = match.end()
                if match.lastgroup != "SKIP":
                    return exact_number(match.group())
            return None

    return ExactLexer


def arc_pieces(start: Point, radii: tuple[Fraction, Fraction], rotation: Fraction,
               large_arc: bool, sweep: bool, end: Point) -> list[list[Point] | ConicPiece]:
    """An SVG elliptical arc (endpoint parameterization) as exact pieces: conic pieces of
    at most a quarter turn each, or a straight piece when a radius is 0 (SVG 1.1, F.6.2).

    The centre follows the SVG implementation notes (F.6.5) in exact rationals; it is
    rational only when the square roots there are, and the ellipse's axes only for a
    rotation by a multiple of 90°: other arcs raise :class:`InputError` (draw them as
    Bézier curves). No SVG library computes the centre exactly, hence this function.

    >>> half = arc_pieces((Fraction(1), Fraction(0)), (Fraction(1), Fraction(1)), Fraction(0),
    ...                   False, True, (Fraction(-1), Fraction(0)))
    >>> [p.points[2] for p in half]  # a half turn through (0, 1): two quarter pieces
    [(Fraction(0, 1), Fraction(1, 1)), (Fraction(-1, 1), Fraction(0, 1))]
    """
    if start == end:
        return []  # SVG: an arc to its own start is not drawn
    rx, ry = abs(radii[0]), abs(radii[1])
    if rx == 0 or ry == 0:
        return [[start, end]]
    if rotation % 90 != 0:
        raise InputError(f"the SVG arc's rotation {_spelled(rotation)}° is not a multiple of 90°: "
                         "its ellipse is not exactly rational (use Bézier curves)")
    c, s = {0: (1, 0), 1: (0, 1), 2: (-1, 0), 3: (0, -1)}[int(rotation // 90) % 4]

    def turned(x: Fraction, y: Fraction, sign: int) -> Point:  # by ±rotation
        return c * x - sign * s * y, sign * s * x + c * y

    # F.6.5.1: the half chord in the ellipse's axes
    x1, y1 = turned((start[0] - end[0]) / 2, (start[1] - end[1]) / 2, -1)
    scale = x1**2 / rx**2 + y1**2 / ry**2
    if scale > 1:  # F.6.6: radii too small, scaled up to reach: the centre is the midpoint
        root = _rational_sqrt(scale)
        if root is None:
            raise InputError("the SVG arc's radii are too small and their scaled value "
                             f"sqrt({_spelled(scale)}) is irrational: draw it as Bézier curves")
        rx, ry = rx * root, ry * root
    radicand = (rx**2 * ry**2 - rx**2 * y1**2 - ry**2 * x1**2) / (rx**2 * y1**2 + ry**2 * x1**2)
    root = _rational_sqrt(max(radicand, Fraction(0)))
    if root is None:
        raise InputError(f"the SVG arc's centre is irrational (sqrt({_spelled(radicand)})): "
                         "draw it as Bézier curves (a region written by minkowski-exact: "
                         "write it with --polyline to read it back)")
    if large_arc == sweep:
        root = -root
    cx, cy = root * rx * y1 / ry, -root * ry * x1 / rx
    # the ends on the unit circle of the ellipse's frame (rational points)
    u = ((x1 - cx) / rx, (y1 - cy) / ry)
    v = ((-x1 - cx) / rx, (-y1 - cy) / ry)
    mx, my = (start[0] + end[0]) / 2, (start[1] + end[1]) / 2
    ox, oy = turned(cx, cy, 1)

    def to_plane(p: Point) -> Point:  # a point of the unit circle's frame -> the drawing
        x, y = turned(rx * p[0], ry * p[1], 1)
        return x + ox + mx, y + oy + my

    if sweep:  # the angle increases from u to v
        return [_conic(to_plane, a, b) for a, b in _quarters(u, v)]
    pieces = [_conic(to_plane, a, b) for a, b in reversed(_quarters(v, u))]
    return [ConicPiece(p.points[::-1], p.weights[::-1]) for p in pieces]


def _quarters(u: Point, v: Point) -> list[tuple[Point, Point]]:
    """The arc of the unit circle from u counter-clockwise to v, cut at the axes: pairs
    of consecutive points, each pair within one closed quadrant."""
    axes = [(Fraction(1), Fraction(0)), (Fraction(0), Fraction(1)), (Fraction(-1), Fraction(0)),
            (Fraction(0), Fraction(-1))]
    k = _quadrant(u)
    out, here = [], u
    for _ in range(5):
        if _quadrant(v) == k and (_half_tangent(v, k) > _half_tangent(here, k)):
            out.append((here, v))
            return out
        ahead = axes[(k + 1) % 4]
        out.append((here, ahead))
        if ahead == v:
            return out
        here, k = ahead, (k + 1) % 4
    raise AssertionError("an arc of the unit circle spans at most four quadrants")


def _quadrant(p: Point) -> int:
    """k with p at an angle in [k·90°, (k + 1)·90°)."""
    x, y = p
    return 0 if x > 0 and y >= 0 else 1 if x <= 0 < y else 2 if x < 0 and y <= 0 else 3


def _half_tangent(p: Point, k: int) -> Fraction:
    """tan(σ/2) for the angle σ of p past k·90° (in [0, 1) within quadrant k)."""
    x, y = p
    for _ in range(k):
        x, y = y, -x  # turn back by 90°
    return y / (1 + x)


def _conic(to_plane, a: Point, b: Point) -> ConicPiece:
    """The quarter-circle arc from a to b (counter-clockwise, one quadrant) as a rational
    quadratic Bézier: with t = tan(σ/2) the circle is ((1 - t²), 2t)/(1 + t²); on
    t in [ta, tb] its Bernstein weights are 1 + ta², 1 + ta·tb, 1 + tb² and the middle
    control point the intersection of the end tangents."""
    k = _quadrant(a)
    ta, tb = _half_tangent(a, k), _half_tangent(b, k)  # (b may be the next axis: 1)
    weights = (1 + ta**2, 1 + ta * tb, 1 + tb**2)
    mid = ((1 - ta * tb) / weights[1], (ta + tb) / weights[1])  # in the quadrant's frame
    x, y = mid
    for _ in range(k):
        x, y = -y, x  # turn forward by 90°
    return ConicPiece((to_plane(a), to_plane((x, y)), to_plane(b)), weights)


def _rational_sqrt(q: Fraction) -> Fraction | None:
    """The exact square root of a non-negative rational, or None if irrational."""
    p, r = math.isqrt(q.numerator), math.isqrt(q.denominator)
    return Fraction(p, r) if p * p == q.numerator and r * r == q.denominator else None


class _Position:
    def __init__(self, x: Fraction, y: Fraction) -> None:
        self.x, self.y = x, y


class _PathBuilder:
    """The callbacks of svgelements' lexer: Bézier pieces in exact rationals (the lexer
    makes relative coordinates absolute with :attr:`current_point`), through ``m``."""

    def __init__(self, m: Affine) -> None:
        self.m = m
        self.contours: list[Contour] = []
        self.current_point: _Position | None = None
        self._start: Point | None = None
        self._pieces: Contour = []
        self._last_control: tuple[str, Point] | None = None

    def _here(self) -> Point:
        if self.current_point is None:
            raise ValueError("a path must start with a move")
        return self.current_point.x, self.current_point.y

    def _to(self, point: Point, piece: list[Point], kind: str | None = None,
            control: Point | None = None) -> None:
        if len(piece) > 2 or piece[0] != point:
            self._pieces.append([_apply(self.m, p) for p in piece])
        self.current_point = _Position(*point)
        self._last_control = (kind, control) if kind and control else None

    def start(self) -> None:
        pass

    def end(self) -> None:
        self._finish()  # idempotent: the lexer may call it, and we do

    def _finish(self) -> None:
        if self._pieces:
            self.contours.append(self._pieces)
        self._pieces = []

    def move(self, coord, relative: bool) -> None:
        self._finish()
        self._start = (Fraction(coord[0]), Fraction(coord[1]))
        self.current_point = _Position(*self._start)
        self._last_control = None

    def line(self, coord, relative: bool) -> None:
        self._to(coord, [self._here(), coord])

    def horizontal(self, value, relative: bool) -> None:
        x, y = self._here()
        self.line((x + value if relative else value, y), relative)

    def vertical(self, value, relative: bool) -> None:
        x, y = self._here()
        self.line((x, y + value if relative else value), relative)

    def quad(self, control, end, relative: bool) -> None:
        self._to(end, [self._here(), control, end], "q", control)

    def smooth_quad(self, end, relative: bool) -> None:
        self.quad(self._reflected("q"), end, relative)

    def cubic(self, c1, c2, end, relative: bool) -> None:
        self._to(end, [self._here(), c1, c2, end], "c", c2)

    def smooth_cubic(self, c2, end, relative: bool) -> None:
        self.cubic(self._reflected("c"), c2, end, relative)

    def _reflected(self, kind: str) -> Point:
        x, y = self._here()
        if self._last_control is None or self._last_control[0] != kind:
            return x, y
        cx, cy = self._last_control[1]
        return 2 * x - cx, 2 * y - cy

    def arc(self, rx, ry, rotation, large_arc: bool, sweep: bool, end,
            relative: bool) -> None:
        start = self._here()
        for piece in arc_pieces(start, (Fraction(rx), Fraction(ry)), Fraction(rotation),
                                large_arc, sweep, end):
            if isinstance(piece, ConicPiece):
                points = tuple(_apply(self.m, p) for p in piece.points)
                self._pieces.append(ConicPiece(points, piece.weights))  # type: ignore[arg-type]
            else:
                self._pieces.append([_apply(self.m, p) for p in piece])
        self.current_point = _Position(*end)
        self._last_control = None

    def closed(self, relative: bool) -> None:
        if self._start is not None and self._here() != self._start:
            self.line(self._start, relative)
        self._finish()
        self._last_control = None  # a following S or T reflects nothing (SVG 1.1, 8.3.6)
        if self._start is not None:
            self.current_point = _Position(*self._start)
