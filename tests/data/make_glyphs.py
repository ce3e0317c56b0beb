"""Write ``dejavu_sans_glyphs.json``: the TrueType outlines of a few DejaVu Sans characters
as the font gives them (quadratic Bézier pieces, em scaled to 1, exact rationals), so that
the tests need neither the font package nor fontTools.

``python -m tests.data.make_glyphs [FONT]`` from the repository's root (default: Debian's
fonts-dejavu-core file); the outlines are read by :func:`minkowski_exact.outlines.glyph_outline`.
The font's licence is ``DejaVu-LICENSE.txt`` next to this file.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from benchmarks.batch_font import DEFAULT_FONT
from minkowski_exact.outlines import glyph_outline

CHARS = "OoelHBS8a1"


def main() -> None:
    font = sys.argv[1] if len(sys.argv) > 1 else DEFAULT_FONT
    glyphs = {c: [[[[str(x), str(y)] for x, y in piece] for piece in contour]
                  for contour in glyph_outline(font, c)] for c in CHARS}
    data = {"font": "DejaVu Sans 2.37 (fonts-dejavu-core)", "em": 1, "glyphs": glyphs}
    Path(__file__).with_name("dejavu_sans_glyphs.json").write_text(
        json.dumps(data, indent=None, separators=(",", ":")) + "\n")


if __name__ == "__main__":
    main()
