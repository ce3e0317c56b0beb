"""Write ``dejavu_sans_glyphs.json``: the TrueType outlines of a few DejaVu Sans characters
as the font gives them (quadratic Bézier pieces, em scaled to 1, exact rationals), so that
the tests need neither the font package nor fontTools.

``python tests/data/make_glyphs.py [FONT]`` (default: Debian's fonts-dejavu-core file).
The font's licence is ``DejaVu-LICENSE.txt`` next to this file.
"""

from __future__ import annotations

import json
import sys
from fractions import Fraction
from pathlib import Path

from fontTools.pens.basePen import decomposeQuadraticSegment
from fontTools.pens.recordingPen import RecordingPen
from fontTools.ttLib import TTFont

FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
CHARS = "OoelHBS8a1"


def contours(font: TTFont, char: str) -> list[list[list[list[str]]]]:
    """Each contour of ``char`` as its pieces, each piece its control points [x, y]."""
    em = font["head"].unitsPerEm
    pen = RecordingPen()
    font.getGlyphSet()[font.getBestCmap()[ord(char)]].draw(pen)

    def point(p: tuple[float, float]) -> tuple[Fraction, Fraction]:
        return Fraction(p[0]) / em, Fraction(p[1]) / em

    out: list[list[list[list[str]]]] = []
    pieces: list[list[tuple[Fraction, Fraction]]] = []
    current = start = (Fraction(0), Fraction(0))
    for op, args in pen.value:
        if op == "moveTo":
            current = start = point(args[0])
            pieces = []
        elif op == "lineTo":
            nxt = point(args[0])
            if nxt != current:
                pieces.append([current, nxt])
            current = nxt
        elif op == "qCurveTo":
            for off, on in decomposeQuadraticSegment(args):
                pieces.append([current, point(off), point(on)])
                current = point(on)
        elif op in ("closePath", "endPath"):
            if current != start:
                pieces.append([current, start])
            out.append([[[str(x), str(y)] for x, y in piece] for piece in pieces])
    return out


def main() -> None:
    font = TTFont(sys.argv[1] if len(sys.argv) > 1 else FONT)
    data = {"font": "DejaVu Sans 2.37 (fonts-dejavu-core)", "em": 1,
            "glyphs": {c: contours(font, c) for c in CHARS}}
    Path(__file__).with_name("dejavu_sans_glyphs.json").write_text(
        json.dumps(data, indent=None, separators=(",", ":")) + "\n")


if __name__ == "__main__":
    main()
