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

from .polys import arb_prec, arb_to_fmpq_interval, derivative, evaluator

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
        # Cached per polynomial: systems are rebuilt often from the same polynomials.
        self._f = [evaluator(p) for p in polys]
        # The direct exclusion test tries the polynomial with fewest terms first.
        order = sorted(range(len(polys)), key=lambda i: len(polys[i]))
        self._cheap_first = [self._f[i] for i in order]
        self._jac = [[evaluator(derivative(p, v)) for v in self.variables] for p in polys]

    def _at_mid(self, balls: dict[str, arb],
                params: Mapping[str, arb]) -> tuple[dict[str, arb], list[arb]]:
        # Dyadic midpoints are exact, so f(m) is as tight as the precision allows.
        mid = {name: b.mid() for name, b in balls.items()}
        return mid, [f({**params, **mid}) for f in self._f]

    def excludes(self, box: Box, params: Mapping[str, arb] | None = None) -> bool:
        """True when some equation provably has no zero on the box (at the current
        precision); ``params`` gives balls for variables that are not unknowns."""
        return self._test(box, params or {}, krawczyk=False) is False

    def _mean_value_excludes(self, balls: dict[str, arb], mid: dict[str, arb],
                             f_mid: list[arb], jac_box: list[list[arb]]) -> bool:
        # Mean-value form f(m) + Df(X)(X - m): much tighter than the direct one on small boxes.
        delta = [balls[name] - mid[name] for name in self.variables]
        for value, row in zip(f_mid, jac_box, strict=True):
            mean = value
            for d, dx in zip(row, delta, strict=True):
                mean += d * dx
            if not mean.contains(0):
                return True
        return False

    def _image(self, balls: Mapping[str, arb], mid: Mapping[str, arb], f_mid: list[arb],
               jac_box: list[list[arb]], y: list[list[arb]]) -> dict[str, arb] | None:
        """K(X) = m - Y f(m) + (I - Y Df(X)) (X - m) for the exact real matrix Y."""
        n = len(self.variables)
        delta = [balls[name] - mid[name] for name in self.variables]
        out = {}
        for i, name in enumerate(self.variables):
            row = y[i]
            k_i = mid[name]
            for j in range(n):
                k_i -= row[j] * f_mid[j]
            for j in range(n):
                a_ij = arb(1) if i == j else arb(0)
                for k in range(n):
                    a_ij -= row[k] * jac_box[k][j]
                k_i += a_ij * delta[j]
            if not k_i.is_finite():
                return None
            out[name] = k_i
        return out

    @staticmethod
    def _preconditioner(matrix: list[list[arb]]) -> list[list[arb]] | None:
        """An exact (dyadic) approximate inverse of the midpoint of ``matrix``, or None if
        it is not invertible. Any real Y is valid in the Krawczyk operator; Y ≈ J^-1 makes
        I - Y J small."""
        if len(matrix) == 2:
            (a, b), (c, d) = matrix
            a, b, c, d = a.mid(), b.mid(), c.mid(), d.mid()
            det = a * d - b * c
            if det.contains(0):
                return None
            inv = 1 / det
            y = [[(d * inv).mid(), -(b * inv).mid()], [-(c * inv).mid(), (a * inv).mid()]]
        else:
            try:
                y = arb_mat([[e.mid() for e in row] for row in matrix]).inv().mid().tolist()
            except ZeroDivisionError:
                return None
        return y if all(e.is_finite() for row in y for e in row) else None

    def krawczyk_image(self, balls: Mapping[str, arb],
                       params: Mapping[str, arb] | None = None) -> dict[str, arb] | None:
        """The Krawczyk operator K(X) of the box of balls ``balls`` (None if the midpoint
        Jacobian is not invertible). K(X) inside X proves one root in X for every value of
        the ``params`` balls; the root then lies in K(X)."""
        params = params or {}
        mid, f_mid = self._at_mid(dict(balls), params)
        at_box = {**params, **balls}
        at_mid = {**params, **mid}
        jac_box = [[d(at_box) for d in row] for row in self._jac]
        y = self._preconditioner([[d(at_mid) for d in row] for row in self._jac])
        if y is None:
            return None
        return self._image(balls, mid, f_mid, jac_box, y)

    def jacobian_at(self, values: Mapping[str, arb]) -> list[list[arb]]:
        """Balls of the Jacobian matrix at ``values`` (unknowns and parameters)."""
        return [[d(values) for d in row] for row in self._jac]

    def _test(self, box: Box, params: Mapping[str, arb], *,
              krawczyk: bool = True) -> bool | None:
        """False: some equation excludes zero on the box (direct or mean-value enclosure);
        True: the Krawczyk operator maps the box into its interior (exactly one root);
        None: undecided. Every enclosure is computed once and shared by the tests."""
        return self._test_contract(box, params, krawczyk=krawczyk)[0]

    def decide_contract(self, box: Box) -> tuple[bool | None, Box]:
        """Like :meth:`decide`, and when undecided also a sub-box K(X) ∩ X that holds
        every root of the box (Krawczyk: all zeros in X lie in K(X)); False when that
        intersection is empty."""
        return self._test_contract(box, {}, krawczyk=True)

    def _test_contract(self, box: Box, params: Mapping[str, arb], *,
                       krawczyk: bool = True) -> tuple[bool | None, Box]:
        ends = {name: (arb(lo), arb(hi)) for name, (lo, hi) in box.items()}
        balls = {name: lo.union(hi) for name, (lo, hi) in ends.items()}
        at_box = {**params, **balls} if params else balls
        if any(not f(at_box).contains(0) for f in self._cheap_first):
            return False, box
        mid = {name: b.mid() for name, b in balls.items()}
        at_mid = {**params, **mid} if params else mid
        f_mid = [f(at_mid) for f in self._f]
        jac_box = [[d(at_box) for d in row] for row in self._jac]
        if self._mean_value_excludes(balls, mid, f_mid, jac_box):
            return False, box
        if not krawczyk or any(box[name][0] >= box[name][1] for name in self.variables):
            return None, box
        # Y from the midpoint of Df(X) (no extra evaluation; any Y is valid).
        y = self._preconditioner(jac_box)
        image = None if y is None else self._image(balls, mid, f_mid, jac_box, y)
        if image is None:
            return None, box
        inside = True
        contracted = {}
        for name, k_i in image.items():
            lo_ball, hi_ball = ends[name]
            lo, hi = box[name]
            if k_i > lo_ball and k_i < hi_ball:  # certified strict inequalities in arb
                contracted[name] = (lo, hi)
                continue
            # The balls of rational ends may be wider than needed: decide exactly.
            k_lo, k_hi = arb_to_fmpq_interval(k_i)
            if not (lo < k_lo and k_hi < hi):
                inside = False
            contracted[name] = (max(lo, k_lo), min(hi, k_hi))
        if inside:
            return True, box
        if any(lo > hi for lo, hi in contracted.values()):
            return False, box  # K(X) ∩ X is empty: no root in X
        return None, contracted

    def unique_root(self, box: Box, params: Mapping[str, arb] | None = None) -> bool:
        """True when the Krawczyk test proves exactly one root in the box."""
        if any(box[name][0] >= box[name][1] for name in self.variables):
            return False
        params = params or {}
        balls = box_to_arb(box)
        image = self.krawczyk_image(balls, params)
        if image is None:
            return False
        # Compare with the exact box: K(X) inside it means the root is in the box itself.
        for name, k_i in image.items():
            lo, hi = arb_to_fmpq_interval(k_i)
            if not (box[name][0] < lo and hi < box[name][1]):
                return False
        return True

    def decide(self, box: Box, params: Mapping[str, arb] | None = None) -> bool | None:
        """False: no root in the box; True: exactly one (Krawczyk); None: undecided."""
        return self._test(box, params or {})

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
