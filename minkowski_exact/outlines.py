"""Outlines read from files, as exact Bézier control points: the contours of a font's glyph
(fontTools: TrueType quadratics, CFF cubics, composite glyphs).

A contour is a list of pieces, each the control points of a Bézier piece (2 for a straight
piece, 3 quadratic, 4 cubic) as exact rationals; consecutive pieces share their end points
and the last ends where the first begins. Font units are divided by the em (units per em),
so that the em is 1; fontTools gives integer coordinates (the implied on-curve points of
TrueType halves of integers), which are exact floats, so nothing is rounded.
:meth:`minkowski_exact.curves.Shape.from_glyph` builds the curves.

>>> glyph_outline("/nonexistent.ttf", "o")
Traceback (most recent call last):
...
minkowski_exact.errors.CurveSpecError: cannot read the font /nonexistent.ttf: ...
"""

from __future__ import annotations

from fractions import Fraction

from .errors import CurveSpecError, MissingExtraError

__all__ = ["Contour", "Point", "glyph_outline"]

Point = tuple[Fraction, Fraction]
#: One closed contour: its Bézier pieces' control points.
Contour = list[list[Point]]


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
        raise CurveSpecError(f"a glyph is named by one character, got {char!r}")
    try:
        font = TTFont(font_path)
        em = font["head"].unitsPerEm
        glyph_set = font.getGlyphSet()
        name = font.getBestCmap().get(ord(char))
    except (OSError, TTLibError, KeyError) as exc:
        raise CurveSpecError(f"cannot read the font {font_path}: {exc}") from None
    if name is None:
        raise CurveSpecError(f"the font {font_path} has no glyph for {char!r}")
    pen = DecomposingRecordingPen(glyph_set)
    glyph_set[name].draw(pen)

    def point(p: tuple[float, float]) -> Point:
        return Fraction(p[0]) / em, Fraction(p[1]) / em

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
                raise CurveSpecError(f"the glyph of {char!r} has a contour without on-curve "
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
        raise CurveSpecError(f"the glyph of {char!r} in {font_path} has no contour")
    return out
