"""Peer 2: what a Python user without FLINT would write — SymPy only.

Elimination: with α = (xa(u), ya(u)), β = (xb(v), yb(v)) rational, the numerators of
x − xa − xb, y − ya − yb and of the parallel-tangent condition J = α'(u) × β'(v) give
F(x, y) = res_u(res_v(P1, J), res_v(P2, J)), then ``factor_list`` keeps the square-free
part of the factors that involve x or y (extraneous factors are not screened: that needs
real preimages, which is what minkowski_exact certifies).

Isolation (candidates only, no certificates of real preimages, no classification): the
real roots (``real_roots``: exact isolating intervals) of
* turning points: numerators of ya'(u), yb'(v), xa'(u), xb'(v);
* cusps / inflections: res_v(J, K) with K the numerator of
  (α'×α'')²|β'|⁶ − (β'×β'')²|α'|⁶ (the squared curvature condition κ_α = ±κ_β);
* self-intersection lines: the factors of disc_y F · lc_y F;
* border points: F on the four window sides.
SymPy's global cache is cleared before every run.
"""

from __future__ import annotations

import sympy as sp
from sympy.core.cache import clear_cache

x, y, u, v = sp.symbols("x y u v")


def _num(expr) -> sp.Poly:
    n, _ = sp.fraction(sp.together(expr))
    return sp.Poly(sp.expand(n), x, y, u, v)


def eliminate(spec: tuple[str, str, str, str]) -> sp.Poly:
    xa, ya, xb, yb = (sp.sympify(e, locals={"u": u, "v": v}) for e in spec)
    p1 = _num(x - xa - xb)
    p2 = _num(y - ya - yb)
    jac = _num(sp.diff(xa, u) * sp.diff(yb, v) - sp.diff(ya, u) * sp.diff(xb, v))
    r1 = sp.resultant(p1.as_expr(), jac.as_expr(), v)
    r2 = sp.resultant(p2.as_expr(), jac.as_expr(), v)
    res = sp.resultant(r1, r2, u)
    _, factors = sp.factor_list(res, x, y)
    F = sp.Integer(1)
    for f, _ in factors:
        if f.has(x) or f.has(y):
            F *= f
    return sp.Poly(sp.expand(F), x, y)


def isolate(spec: tuple[str, str, str, str], F: sp.Poly, window) -> dict[str, int]:
    xa, ya, xb, yb = (sp.sympify(e, locals={"u": u, "v": v}) for e in spec)
    counts: dict[str, int] = {}

    def roots_of(expr, var) -> int:
        expr = sp.fraction(sp.together(expr))[0]
        if not expr.has(var):
            return 0
        return len(sp.real_roots(sp.Poly(expr, var)))

    counts["turning"] = sum(roots_of(sp.diff(e, w), w)
                            for e, w in ((ya, u), (yb, v), (xa, u), (xb, v)))
    da, db = (sp.diff(xa, u), sp.diff(ya, u)), (sp.diff(xb, v), sp.diff(yb, v))
    cross_a = da[0] * sp.diff(ya, u, 2) - da[1] * sp.diff(xa, u, 2)
    cross_b = db[0] * sp.diff(yb, v, 2) - db[1] * sp.diff(xb, v, 2)
    speed_a, speed_b = da[0] ** 2 + da[1] ** 2, db[0] ** 2 + db[1] ** 2
    K = _num(cross_a ** 2 * speed_b ** 3 - cross_b ** 2 * speed_a ** 3)
    jac = _num(da[0] * db[1] - da[1] * db[0])
    cusp = sp.resultant(jac.as_expr(), K.as_expr(), v)
    n = 0
    for f, _ in sp.factor_list(cusp, u)[1]:
        if f.has(u):
            n += len(sp.real_roots(sp.Poly(f, u)))
    counts["cusp_candidates_u"] = n
    Fy = sp.Poly(F.as_expr(), y)
    disc = sp.discriminant(Fy.as_expr(), y) * Fy.LC()
    n = 0
    for f, _ in sp.factor_list(disc, x)[1]:
        if f.has(x):
            n += len(sp.real_roots(sp.Poly(f, x)))
    counts["self_intersection_lines"] = n
    if window is not None:
        x0, x1, y0, y1 = (sp.Rational(w) for w in window)
        n = 0
        for side, var in ((F.as_expr().subs(x, x0), y), (F.as_expr().subs(x, x1), y),
                          (F.as_expr().subs(y, y0), x), (F.as_expr().subs(y, y1), x)):
            n += roots_of(side, var)
        counts["border_candidates"] = n
    return counts


def run_once(spec, window) -> tuple[float, float, dict]:
    import time

    clear_cache()
    t0 = time.perf_counter()
    F = eliminate(spec)
    t1 = time.perf_counter()
    counts = isolate(spec, F, window)
    t2 = time.perf_counter()
    counts["F_total_degree"] = F.total_degree()
    return t1 - t0, t2 - t1, counts
