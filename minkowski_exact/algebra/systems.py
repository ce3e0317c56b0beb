"""Certified real solutions of zero-dimensional 2x2 polynomial systems in a box.

Completeness comes from elimination: every real solution (u, v) of {f = 0, g = 0} has
``u`` a real root of Res_v(f, g) and ``v`` a real root of Res_u(f, g). Each real root gets an
interval that isolates it among *all* real roots of its resultant, so a product box holds
at most one solution, and that solution's coordinates are exactly the two roots. A box is
then excluded when an arb enclosure of f or g on it excludes zero, or accepted when the
Krawczyk operator maps it into its interior (existence and uniqueness). Intervals are
refined and the arb precision raised until every box is decided, up to ``prec_cap`` bits.

Only FLINT types are used here (no SymPy), for speed.

>>> from minkowski_exact.algebra.polys import mpoly_ring
>>> u, v = mpoly_ring(("u", "v")).gens()
>>> sols = solve_2d(u**2 + v**2 - 1, v - u**2, ("u", "v"))
>>> [(s.values["u"].enclosure(6), s.values["v"].enclosure(6)) for s in sols][0]
(('-0.7861514', '-0.7861513'), ('0.6180339', '0.6180340'))
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from flint import arb, fmpq, fmpz_mpoly, fmpz_poly

from minkowski_exact.algebra.krawczyk import SquareSystem
from minkowski_exact.algebra.polys import (
    arb_prec,
    resultant,
    to_fmpz_poly,
)
from minkowski_exact.algebra.real_algebraic import RealAlgebraic, real_roots_with_multiplicity
from minkowski_exact.errors import InternalConsistencyError, NonGenericError, PrecisionCapError

__all__ = ["DEFAULT_PREC_CAP", "Solution2D", "solve_2d"]

#: Highest arb working precision (bits) tried before giving up on deciding a box; at that
#: precision the isolating intervals have width about 2**-(DEFAULT_PREC_CAP / 2).
DEFAULT_PREC_CAP = 2048


@dataclass
class Solution2D:
    """One certified real solution of a 2x2 system.

    ``values`` holds the exact coordinates (roots of the two resultants), ``box`` an
    isolating box in which the Krawczyk test proved exactly one solution of the system.

    >>> Solution2D({}, {}, 1).multiplicity
    1
    """

    values: dict[str, RealAlgebraic]
    box: dict[str, tuple[fmpq, fmpq]]
    multiplicity: int = 1


class _Slot:
    """A real root of an eliminant with an open-interior interval lo < root < hi that
    contains no other real root of that eliminant (shrinking keeps that true)."""

    __slots__ = ("hi", "lo", "mult", "root")

    def __init__(self, root: RealAlgebraic, mult: int):
        self.root, self.mult = root, mult
        q = root.as_rational()
        self.lo, self.hi = (q - 1, q + 1) if q is not None else (root.lo, root.hi)

    def shrink(self, width: fmpq) -> None:
        if self.hi - self.lo <= width:
            return
        self.root.refine(width)
        q = self.root.as_rational()
        lo, hi = (q - width / 2, q + width / 2) if q is not None else (self.root.lo, self.root.hi)
        self.lo, self.hi = max(self.lo, lo), min(self.hi, hi)

    def ball(self) -> arb:
        return arb(self.lo).union(arb(self.hi))


def _slots(eliminant: fmpz_poly, lo: fmpq | None, hi: fmpq | None) -> list[_Slot]:
    """Slots of all real roots, made pairwise disjoint, then restricted to [lo, hi]."""
    slots = [_Slot(r, m) for r, m in real_roots_with_multiplicity(eliminant)]
    for a, b in itertools.pairwise(slots):
        # Sorted distinct roots: halving the wider interval separates neighbours.
        while a.hi >= b.lo:
            wider = a if a.hi - a.lo >= b.hi - b.lo else b
            wider.shrink((wider.hi - wider.lo) / 2)
    return [
        s
        for s in slots
        if (lo is None or s.root.compare(lo) >= 0) and (hi is None or s.root.compare(hi) <= 0)
    ]


def _check_variables(p: fmpz_mpoly, variables: tuple[str, str]) -> None:
    names = p.context().names()
    extra = [n for n, d in zip(names, p.degrees(), strict=True) if d > 0 and n not in variables]
    if extra:
        raise ValueError(f"{p} involves variables {extra} besides {variables}")


def solve_2d(
    f: fmpz_mpoly,
    g: fmpz_mpoly,
    variables: tuple[str, str],
    domain: dict[str, tuple[fmpq | int | None, fmpq | int | None]] | None = None,
    *,
    prec_cap: int = DEFAULT_PREC_CAP,
    known: Sequence[dict[str, RealAlgebraic]] = (),
    outside: Callable[[arb, arb], bool] | None = None,
) -> list[Solution2D]:
    """All real solutions of {f = 0, g = 0} in the closed ``domain`` box, certified.

    ``known`` lists pairs the caller has proven to solve THIS system (e.g. certified by
    another system plus an argument that they satisfy f and g): a candidate box whose two
    roots equal (exactly) the coordinates of a known pair is accepted as it,
    which is how multiple solutions whose nature is already proven pass (multiplicity 0
    in the result means "not determined").
    ``outside(u_ball, v_ball)`` may prove that a whole box is of no interest to the caller
    (e.g. its image leaves a window): such boxes are dropped with what they contain.

    Sorted by (first variable, second variable). Raises NonGenericError if f and g share
    a factor (not zero-dimensional) or a solution looks tangential at the cap, and
    PrecisionCapError if some box stays undecided at ``prec_cap`` bits.

    >>> from minkowski_exact.algebra.polys import mpoly_ring
    >>> u, v = mpoly_ring(("u", "v")).gens()
    >>> len(solve_2d(u**2 + v**2 - 1, u - v, ("u", "v"), {"u": (0, None)}))
    1
    """
    u, v = variables
    if f.context() != g.context():
        raise ValueError("f and g must belong to the same ring")
    for p in (f, g):
        _check_variables(p, variables)
    common = f.gcd(g)
    if (f.is_zero() and g.is_zero()) or not common.is_constant():
        raise NonGenericError(
            f"the system is not zero-dimensional: f and g share the factor {common}"
        )
    if f.is_constant() or g.is_constant():
        return []  # a nonzero constant never vanishes
    domain = domain or {}
    bounds = {
        name: tuple(None if b is None else fmpq(b) for b in domain.get(name, (None, None)))
        for name in variables
    }
    u_slots = _slots(to_fmpz_poly(resultant(f, g, v)), *bounds[u])
    v_slots = _slots(to_fmpz_poly(resultant(f, g, u)), *bounds[v])
    system = SquareSystem([f, g], (u, v))
    pending = [(i, j) for i in range(len(u_slots)) for j in range(len(v_slots))]
    accepted: list[tuple[int, int]] = []
    given = [
        (i, j)
        for i, j in pending
        if any(k[u] == u_slots[i].root and k[v] == v_slots[j].root for k in known)
    ]
    pending = [pair for pair in pending if pair not in given]
    bits = 8
    while pending:
        prec = min(2 * bits + 64, prec_cap)
        width = fmpq(1, 2**bits)
        for i in {i for i, _ in pending}:
            u_slots[i].shrink(width)
        for j in {j for _, j in pending}:
            v_slots[j].shrink(width)
        undecided = []
        with arb_prec(prec):
            for i, j in pending:
                if outside is not None and outside(u_slots[i].ball(), v_slots[j].ball()):
                    continue
                verdict = system.decide(_box(u, u_slots[i], v, v_slots[j]))
                if verdict is None:
                    undecided.append((i, j))
                elif verdict:
                    accepted.append((i, j))
        pending = undecided
        if pending and prec >= prec_cap:
            with arb_prec(prec_cap):
                _raise_undecided(system, u_slots[pending[0][0]], v_slots[pending[0][1]],
                                 prec_cap)
        bits *= 2
    accepted.sort()
    given_set = set(given)
    accepted = sorted(accepted + given)
    for index, slots in ((0, u_slots), (1, v_slots)):
        # Each solution above a root adds at least one to its multiplicity in the resultant.
        for k, slot in enumerate(slots):
            if sum(1 for pair in accepted if pair[index] == k) > slot.mult:
                raise InternalConsistencyError(f"too many solutions above {slot.root}")
    return [
        Solution2D(
            values={u: u_slots[i].root, v: v_slots[j].root},
            box={u: (u_slots[i].lo, u_slots[i].hi), v: (v_slots[j].lo, v_slots[j].hi)},
            multiplicity=0 if (i, j) in given_set else 1,
        )
        for i, j in accepted
    ]


def _box(u: str, su: _Slot, v: str, sv: _Slot) -> dict[str, tuple[fmpq, fmpq]]:
    return {u: (su.lo, su.hi), v: (sv.lo, sv.hi)}


def _raise_undecided(system: SquareSystem, su: _Slot, sv: _Slot, prec_cap: int) -> None:
    u, v = system.variables
    where = f"({u}, {v}) ≈ ({float(su.root):.12g}, {float(sv.root):.12g})"
    if system.looks_singular(_box(u, su, v, sv)):
        raise NonGenericError(f"tangential/multiple solution of the system near {where}")
    raise PrecisionCapError(
        f"box {u} in [{su.lo}, {su.hi}], {v} in [{sv.lo}, {sv.hi}] near {where} "
        f"undecided at prec_cap={prec_cap} bits"
    )
