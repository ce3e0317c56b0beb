"""Krawczyk test: prove that a square polynomial system has exactly one root in a box.

For f: R^n -> R^n, a box X, a point m of X and any real matrix Y (here an approximate
inverse of the Jacobian at m), the Krawczyk operator

    K(X) = m - Y f(m) + (I - Y Df(X)) (X - m)

satisfies: if K(X) lies in the interior of X, then X contains exactly one root of f, and
that root lies in K(X) (Krawczyk 1969, Moore 1977). Everything is evaluated in arb ball
arithmetic, so the test is a proof; a failed test proves nothing (refine the box or raise
the precision). The same class also proves that a box holds no root (an enclosure of some
f_i, direct or mean-value form, excludes zero).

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

from .polys import MpolyEvaluator, arb_prec, arb_to_fmpq_interval

__all__ = ["SquareSystem", "box_to_arb", "krawczyk_unique"]

Box = Mapping[str, tuple[fmpq, fmpq]]


def box_to_arb(box: Box) -> dict[str, arb]:
    """Arb balls enclosing each rational interval of a box (at the current precision).

    >>> box_to_arb({"u": (fmpq(0), fmpq(1))})["u"].contains(fmpq(1, 2))
    True
    """
    return {name: arb(lo).union(arb(hi)) for name, (lo, hi) in box.items()}


class SquareSystem:
    """n polynomials in n variables, prepared for repeated tests on boxes.

    >>> from minkowski_exact.algebra.polys import mpoly_ring
    >>> (x,) = mpoly_ring(("x",)).gens()
    >>> system = SquareSystem([x**2 - 2], ("x",))
    >>> system.decide({"x": (fmpq(1), fmpq(2))}), system.decide({"x": (fmpq(2), fmpq(3))})
    (True, False)
    """

    def __init__(self, polys: Sequence[fmpz_mpoly], variables: Sequence[str]):
        if len(polys) != len(variables):
            raise ValueError("the Krawczyk test needs a square system")
        self.variables = tuple(variables)
        self._f = [MpolyEvaluator(p) for p in polys]
        self._jac = [[MpolyEvaluator(p.derivative(v)) for v in self.variables] for p in polys]

    def _at_mid(self, balls: dict[str, arb],
                params: Mapping[str, arb]) -> tuple[dict[str, arb], list[arb]]:
        # Dyadic midpoints are exact, so f(m) is as tight as the precision allows.
        mid = {name: b.mid() for name, b in balls.items()}
        return mid, [f({**params, **mid}) for f in self._f]

    def excludes(self, box: Box, params: Mapping[str, arb] | None = None) -> bool:
        """True when some equation provably has no zero on the box (at the current
        precision); ``params`` gives balls for variables that are not unknowns."""
        params = params or {}
        balls = box_to_arb(box)
        at_box = {**params, **balls}
        if any(not f(at_box).contains(0) for f in self._f):
            return True
        mid, f_mid = self._at_mid(balls, params)
        # Mean-value form f(m) + Df(X)(X - m): much tighter than the direct one on small boxes.
        for value, row in zip(f_mid, self._jac, strict=True):
            mean = value
            for d, name in zip(row, self.variables, strict=True):
                mean += d(at_box) * (balls[name] - mid[name])
            if not mean.contains(0):
                return True
        return False

    def krawczyk_image(self, balls: Mapping[str, arb],
                       params: Mapping[str, arb] | None = None) -> dict[str, arb] | None:
        """The Krawczyk operator K(X) of the box of balls ``balls`` (None if the midpoint
        Jacobian is not invertible). K(X) inside X proves one root in X for every value of
        the ``params`` balls; the root then lies in K(X)."""
        params = params or {}
        n = len(self.variables)
        mid, f_mid = self._at_mid(dict(balls), params)
        at_box = {**params, **balls}
        at_mid = {**params, **mid}
        jac_box = [[d(at_box) for d in row] for row in self._jac]
        jac_mid = arb_mat([[d(at_mid).mid() for d in row] for row in self._jac])
        try:
            y_mat = jac_mid.inv().mid()  # any Y is valid; J(m)^-1 makes I - Y J small
        except ZeroDivisionError:
            return None
        y = y_mat.tolist()
        if not all(e.is_finite() for row in y for e in row):
            return None
        out = {}
        for i, name in enumerate(self.variables):
            k_i = mid[name] - sum((y[i][j] * f_mid[j] for j in range(n)), arb(0))
            for j, name_j in enumerate(self.variables):
                a_ij = (1 if i == j else 0) - sum((y[i][k] * jac_box[k][j] for k in range(n)),
                                                  arb(0))
                k_i += a_ij * (balls[name_j] - mid[name_j])
            if not k_i.is_finite():
                return None
            out[name] = k_i
        return out

    def jacobian_at(self, values: Mapping[str, arb]) -> list[list[arb]]:
        """Balls of the Jacobian matrix at ``values`` (unknowns and parameters)."""
        return [[d(values) for d in row] for row in self._jac]

    def unique_root(self, box: Box, params: Mapping[str, arb] | None = None) -> bool:
        """True when the Krawczyk test proves exactly one root in the box."""
        if any(box[name][0] >= box[name][1] for name in self.variables):
            return False
        image = self.krawczyk_image(box_to_arb(box), params)
        if image is None:
            return False
        # Compare with the exact box: K(X) inside it means the root is in the box itself.
        for name, k_i in image.items():
            lo, hi = arb_to_fmpq_interval(k_i)
            if not (box[name][0] < lo and hi < box[name][1]):
                return False
        return True

    def decide(self, box: Box) -> bool | None:
        """False: no root in the box; True: exactly one (Krawczyk); None: undecided."""
        if self.excludes(box):
            return False
        return True if self.unique_root(box) else None

    def looks_singular(self, box: Box) -> bool:
        """Whether the enclosure of the Jacobian determinant over the box contains 0 (the
        box may hold a multiple root; used to word errors, never to decide a result)."""
        balls = box_to_arb(box)
        return arb_mat([[d(balls) for d in row] for row in self._jac]).det().contains(0)


def krawczyk_unique(
    polys: Sequence[fmpz_mpoly],
    variables: Sequence[str],
    box: Box,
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
    with arb_prec(prec):
        return SquareSystem(polys, variables).unique_root(box)
