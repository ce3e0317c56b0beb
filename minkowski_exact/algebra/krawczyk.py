"""Krawczyk test: prove that a square polynomial system has exactly one root in a box.

For f: R^n -> R^n, a box X, its midpoint m and any real matrix Y (here an approximate inverse
of the Jacobian at m), the Krawczyk operator

    K(X) = m - Y f(m) + (I - Y Df(X)) (X - m)

satisfies: if K(X) lies in the interior of X, then X contains exactly one root of f
(Krawczyk 1969, Moore 1977). Everything is evaluated in arb ball arithmetic, so the test is
a proof; a failed test proves nothing (refine the box or raise the precision).

>>> from flint import fmpq
>>> from minkowski_exact.algebra.polys import mpoly_ring
>>> u, v = mpoly_ring(("u", "v")).gens()
>>> krawczyk_unique([u**2 + v**2 - 2, u - v], ("u", "v"),
...                 {"u": (fmpq(9, 10), fmpq(11, 10)), "v": (fmpq(9, 10), fmpq(11, 10))})
True
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from flint import arb, arb_mat, fmpq, fmpz_mpoly

from .polys import arb_prec, eval_mpoly_arb

__all__ = ["box_to_arb", "krawczyk_unique"]


def box_to_arb(box: Mapping[str, tuple[fmpq, fmpq]]) -> dict[str, arb]:
    """The arb balls enclosing each rational interval of a box (at the current precision).

    >>> box_to_arb({"u": (fmpq(0), fmpq(1))})["u"].contains(fmpq(1, 2))
    True
    """
    out = {}
    for name, (lo, hi) in box.items():
        lo_b, hi_b = arb(lo), arb(hi)
        out[name] = lo_b.union(hi_b)
    return out


def krawczyk_unique(
    polys: Sequence[fmpz_mpoly],
    variables: Sequence[str],
    box: Mapping[str, tuple[fmpq, fmpq]],
    prec: int = 128,
) -> bool:
    """True when the Krawczyk test proves that ``box`` holds exactly one root of ``polys``.

    ``polys`` are as many polynomials as ``variables``; ``box`` maps each variable to a
    rational interval of positive width. False means "not proven" (never "no root").

    >>> from minkowski_exact.algebra.polys import mpoly_ring
    >>> (x,) = mpoly_ring(("x",)).gens()
    >>> krawczyk_unique([x**2 - 2], ("x",), {"x": (fmpq(1), fmpq(2))})
    True
    >>> krawczyk_unique([x**2 - 2], ("x",), {"x": (fmpq(-2), fmpq(2))})
    False
    """
    n = len(variables)
    if len(polys) != n:
        raise ValueError("the Krawczyk test needs a square system")
    if any(box[name][0] >= box[name][1] for name in variables):
        return False
    with arb_prec(prec):
        x_box = box_to_arb(box)
        mid = {name: arb((box[name][0] + box[name][1]) / 2) for name in variables}
        # Evaluation points may carry variables that do not move (none here), so one dict.
        f_mid = [eval_mpoly_arb(p, mid) for p in polys]
        jac_box = [[eval_mpoly_arb(p.derivative(name), x_box) for name in variables] for p in polys]
        jac_mid = arb_mat(
            [[eval_mpoly_arb(p.derivative(name), mid) for name in variables] for p in polys]
        )
        try:
            # Any matrix Y works; the midpoint inverse makes (I - Y Df(X)) small.
            y_mat = jac_mid.mid().inv().mid()
        except ZeroDivisionError:
            return False
        if not all(e.is_finite() for row in y_mat.tolist() for e in row):
            return False
        y = y_mat.tolist()
        for i, name in enumerate(variables):
            k_i = mid[name] - sum((y[i][j] * f_mid[j] for j in range(n)), arb(0))
            for j, name_j in enumerate(variables):
                a_ij = (arb(1) if i == j else arb(0)) - sum(
                    (y[i][k] * jac_box[k][j] for k in range(n)), arb(0)
                )
                k_i += a_ij * (x_box[name_j] - mid[name_j])
            if not x_box[name].contains_interior(k_i):
                return False
    return True
