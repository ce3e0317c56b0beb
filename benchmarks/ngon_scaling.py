"""``python -m benchmarks.ngon_scaling N [N ...]``: the growth of the curve sum with the
number of pieces — a convex n-gon with rational vertices on the unit circle ⊕ a circle of
radius 1/5, in-process from construction to every face degree (CPU seconds, arcs, faces).

The vertices are the rational points ((1 - t²), 2t)/(1 + t²) of the circle for t the
best rational approximation with denominator ≤ max(50, n) of tan(π(k + 0.37)/n): a
convex polygon without an axis-parallel edge (a fixed bound of 50 made two vertices equal
from n = 200 on).
"""

from __future__ import annotations

import math
import sys
import time
from fractions import Fraction


def rational_ngon(n: int) -> list[tuple[Fraction, Fraction]]:
    points = []
    for k in range(n):
        t = Fraction(math.tan(math.pi * (k + 0.37) / n)).limit_denominator(max(50, n))
        points.append(((1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)))
    return points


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
