"""``python -m benchmarks.ngon_scaling N [N ...]``: the growth of the curve sum with the
number of pieces — a convex n-gon with rational vertices on the unit circle ⊕ a circle of
radius 1/5, in-process from construction to every face degree (CPU seconds, arcs, faces).

The vertices are the rational points ((1 - t²), 2t)/(1 + t²) of the circle for t the
best rational approximation with denominator ≤ 50 of tan(π(k + 0.37)/n): distinct, in
strictly convex position, no edge axis-parallel (some opposite edges come out exactly
parallel, as for n = 12, 48, 96: no matter for a sum with a circle). Where denominators
≤ 50 cannot give that (n = 200: repeated vertices), the bound is doubled until they do
(100, 200, 400, ...); n ≤ 96 keeps the README table's polygons.
"""

from __future__ import annotations

import math
import sys
import time
from fractions import Fraction


def rational_ngon(n: int) -> list[tuple[Fraction, Fraction]]:
    denominator = 50
    while True:
        points = []
        for k in range(n):
            t = Fraction(math.tan(math.pi * (k + 0.37) / n)).limit_denominator(denominator)
            points.append(((1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)))
        if _proper(points):
            return points
        denominator *= 2


def _proper(points: list[tuple[Fraction, Fraction]]) -> bool:
    """Distinct vertices in strictly convex (counter-clockwise) position, no edge
    axis-parallel."""
    n = len(points)
    for k in range(n):
        (ax, ay), (bx, by), (cx, cy) = points[k - 1], points[k], points[(k + 1) % n]
        if bx == cx or by == cy or (bx - ax) * (cy - ay) - (by - ay) * (cx - ax) <= 0:
            return False
    return True


def main(argv: list[str]) -> int:
    from minkowski_exact import minkowski_sum
    from minkowski_exact.curves import PiecewiseCurve

    for n in map(int, argv or ["8", "16", "32"]):
        start = time.process_time()
        s = minkowski_sum(PiecewiseCurve.polygon(rational_ngon(n)), "cos(t)/5, sin(t)/5")
        faces = s.faces()
        print(f"n = {n:4}: {time.process_time() - start:8.2f} s CPU, {len(s.edges())} arcs, "
              f"{len(faces)} faces", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
