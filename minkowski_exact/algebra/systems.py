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
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from functools import cmp_to_key
from typing import cast

from flint import arb, fmpq, fmpq_poly, fmpz, fmpz_mpoly, fmpz_poly

from minkowski_exact.algebra.krawczyk import SquareSystem, box_to_arb
from minkowski_exact.algebra.polys import (
    arb_prec,
    arb_to_fmpq_interval,
    derivative,
    evaluator,
    in_variable,
    resultant,
    squarefree_part,
    substitute,
    to_fmpz_poly,
)
from minkowski_exact.algebra.precision import DEFAULT_PREC_CAP, precision_ladder
from minkowski_exact.algebra.real_algebraic import (
    RealAlgebraic,
    factors_cached,
    quadratic_field_value,
    real_roots,
    real_roots_with_multiplicity,
    sign_at_rational,
)
from minkowski_exact.errors import InternalConsistencyError, NonGenericError, PrecisionCapError

# DEFAULT_PREC_CAP: the highest arb working precision (bits) tried before giving up on
# deciding a box; at that precision the isolating intervals have width about
# 2**-(DEFAULT_PREC_CAP / 2).
__all__ = [
    "COLUMN_MIN_DEGREE",
    "DEFAULT_PREC_CAP",
    "PinnedRoots",
    "Solution2D",
    "coefficients_in",
    "coprime_in_one_variable",
    "solve_2d",
    "solve_2d_at",
    "solve_2d_linear_in",
    "solve_above",
    "solve_linear_on_lines",
]

#: From this degree of the second eliminant Res_u(f, g) on, its real roots are not isolated
#: up front (FLINT's complex root isolation is the dominant cost there: seconds at degree
#: 500): the solutions above each root of the first eliminant are found in a bounded column
#: (see :class:`_Columns`), and each second coordinate is pinned to one irreducible factor
#: of Res_u(f, g) exactly.
COLUMN_MIN_DEGREE = 48
#: Columns still undecided at this many bits give way to product boxes (a solution that
#: stays next to a cut needs the isolating slots of the product-box method).
_COLUMN_MAX_BITS = 512
_CUT_FRACTIONS = tuple(fmpq(n, 16) for n in (8, 9, 7, 10, 6, 11, 5, 12, 4))
_CONTRACTIONS = 6
#: Pieces the column method may test in one solve before it gives way to product boxes.
_COLUMN_PIECE_BUDGET = 20_000


@dataclass
class Solution2D:
    """One certified real solution of a 2x2 system.

    ``values`` holds the exact coordinates (roots of the two resultants, or implicit
    numbers from :func:`~minkowski_exact.algebra.parametric.solve_on_lines`), ``box`` a
    box holding this solution and no other: the Krawczyk test proved it for
    ``multiplicity`` 1; 0 means a solution the caller gave as known (not determined here).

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

    def tight(self) -> tuple[fmpq, fmpq]:
        """The narrowest known interval of the root: a rational root's point (its slot
        is widened to an interval about it), else the slot."""
        q = self.root.as_rational()
        return (q, q) if q is not None else (self.lo, self.hi)


def _slots(eliminant: fmpz_poly, lo: fmpq | None, hi: fmpq | None) -> list[_Slot]:
    """Slots of all real roots, made pairwise disjoint, then restricted to [lo, hi]."""
    slots = [_Slot(r, m) for r, m in real_roots_with_multiplicity(eliminant)]
    for a, b in itertools.pairwise(slots):
        # Sorted distinct roots: halving the wider interval separates neighbours.
        while a.hi >= b.lo:
            wider = a if a.hi - a.lo >= b.hi - b.lo else b
            wider.shrink((wider.hi - wider.lo) / 2)
    return _inside(slots, (lo, hi))



class PinnedRoots:
    """The slots of the real roots of a polynomial g in one variable w inside [lo, hi]
    (each isolating, pairwise disjoint), made once for many systems with that g: a
    piece's J in one parameter (a polygon's edge ⊕ a curve: the curve's points of
    parallel tangent), or its end w = e, against the vertical lines of a sweep. Each
    solve took them afresh (isolation and separation), and each solution refined its
    own copy of the same root; with these, every solution above a root shares its
    number (:func:`solve_2d` and :func:`solve_linear_on_lines` take them as ``pinned``).

    >>> from minkowski_exact.algebra.polys import mpoly_ring
    >>> u, v = mpoly_ring(("u", "v")).gens()
    >>> pinned = PinnedRoots(v**2 - 2, "v", 0, None)
    >>> [s.values["v"] is pinned.roots[0] for c in (1, 2)
    ...  for s in solve_2d(u - c * v, v**2 - 2, ("u", "v"), {"v": (0, None)}, pinned=pinned)]
    [True, True]
    """

    __slots__ = ("bounds", "polynomial", "slots", "variable")

    def __init__(self, g: fmpz_mpoly, variable: str, lo: fmpq | int | None,
                 hi: fmpq | int | None) -> None:
        self.variable, self.polynomial = variable, to_fmpz_poly(g)
        self.bounds = tuple(None if b is None else fmpq(b) for b in (lo, hi))
        self.slots = _slots(self.polynomial, *self.bounds)

    @property
    def roots(self) -> list[RealAlgebraic]:
        """The roots, increasing."""
        return [slot.root for slot in self.slots]

    @property
    def multiple(self) -> bool:
        """Whether one of the roots is multiple."""
        return any(slot.mult > 1 for slot in self.slots)

    def boxes(self) -> list[tuple[RealAlgebraic, tuple[fmpq, fmpq]]]:
        """Each root, increasing, with its isolating interval (among all the roots)."""
        return [(slot.root, (slot.lo, slot.hi)) for slot in self.slots]

    def box_of(self, root: RealAlgebraic) -> tuple[fmpq, fmpq] | None:
        """The isolating interval of one of the roots (the same number or an equal one),
        None for a number that is none of them."""
        return next((box for r, box in self.boxes() if r is root or r == root), None)

    def slots_for(self, eliminant: fmpz_poly, w: str, bounds: tuple[fmpq | None, ...]
                  ) -> list[_Slot]:
        """These slots when they are the roots of ``eliminant`` in ``w`` within ``bounds``
        (the caller's system has this g), else slots made afresh."""
        if w == self.variable and tuple(bounds) == self.bounds and eliminant == self.polynomial:
            return self.slots
        return _slots(eliminant, *bounds)


def _check_variables(p: fmpz_mpoly, variables: tuple[str, str]) -> None:
    names = p.context().names()
    extra = [n for n, d in zip(names, p.degrees(), strict=True) if d > 0 and n not in variables]
    if extra:
        raise ValueError(f"{p} involves variables {extra} besides {variables}")


def coprime_in_one_variable(f: fmpz_mpoly, g: fmpz_mpoly) -> bool:
    """Whether f and g are in one and the same variable (or constant) with no common root,
    by the exact gcd of the univariate polynomials: then {f = 0, g = 0} has no solution
    (a piece's end w = e against its J in w alone, where J(e) ≠ 0; a common root would be
    a whole line of solutions, which :func:`solve_2d` refuses).

    >>> from minkowski_exact.algebra.polys import mpoly_ring
    >>> u, v = mpoly_ring(("u", "v")).gens()
    >>> coprime_in_one_variable(2 * v - 1, v**2 + v - 1), coprime_in_one_variable(v, u)
    (True, False)
    """
    used = {k for p in (f, g) for k, d in enumerate(p.degrees()) if d > 0}
    return len(used) == 1 and not any(p.is_zero() for p in (f, g)) and to_fmpz_poly(
        f).gcd(to_fmpz_poly(g)).degree() < 1


def solve_2d(
    f: fmpz_mpoly,
    g: fmpz_mpoly,
    variables: tuple[str, str],
    domain: Mapping[str, tuple[fmpq | int | None, fmpq | int | None]] | None = None,
    *,
    prec_cap: int = DEFAULT_PREC_CAP,
    known: Sequence[dict[str, RealAlgebraic]] = (),
    outside: Callable[[arb, arb], bool] | None = None,
    pinned: PinnedRoots | None = None,
) -> list[Solution2D]:
    """All real solutions of {f = 0, g = 0} in the closed ``domain`` box, certified.

    ``known`` lists pairs the caller has proven to solve THIS system (e.g. certified by
    another system plus an argument that they satisfy f and g): a candidate box whose two
    roots equal (exactly) the coordinates of a known pair is accepted as it,
    which is how multiple solutions whose nature is already proven pass (multiplicity 0
    in the result means "not determined").
    ``outside(u_ball, v_ball)`` may prove that a whole box is of no interest to the caller
    (e.g. its image leaves a window): such boxes are dropped with what they contain.
    ``pinned``, the roots of a g in one variable made once (:class:`PinnedRoots`), are
    used when g is theirs.

    Sorted by (first variable, second variable). Raises NonGenericError if f and g share
    a factor (not zero-dimensional) or a solution looks tangential at the cap, and
    PrecisionCapError if some box stays undecided at ``prec_cap`` bits.

    >>> from minkowski_exact.algebra.polys import mpoly_ring
    >>> u, v = mpoly_ring(("u", "v")).gens()
    >>> len(solve_2d(u**2 + v**2 - 1, u - v, ("u", "v"), {"u": (0, None)}))
    1
    """
    if f.context() != g.context():
        raise ValueError("f and g must belong to the same ring")
    for p in (f, g):
        _check_variables(p, variables)
    if coprime_in_one_variable(f, g):
        return []
    bounds = _rational_bounds(domain or {}, variables)
    affine = None if known else _solve_affine(f, g, variables, bounds, outside)
    if affine is not None:
        return affine
    common = f.gcd(g)
    if (f.is_zero() and g.is_zero()) or not common.is_constant():
        raise NonGenericError(
            f"the system is not zero-dimensional: f and g share the factor {common}"
        )
    if f.is_constant() or g.is_constant():
        return []  # a nonzero constant never vanishes
    if not known:
        triangular = _solve_triangular(f, g, variables, bounds, prec_cap, outside, pinned)
        if triangular is not None:
            return triangular
    return _solve_by_slots(f, g, variables, bounds, prec_cap, known, outside)


def _solve_affine(
    f: fmpz_mpoly, g: fmpz_mpoly, variables: tuple[str, str],
    bounds: Mapping[str, tuple[fmpq | None, ...]], outside: Callable[[arb, arb], bool] | None,
) -> list[Solution2D] | None:
    """{f = 0, g = 0} for f and g of degree at most 1 in the two variables together (two
    segments of polygons, a segment's parameter against a rational line, an end copy's
    u = end): the one solution by Cramer's rule in exact rationals, kept when it lies in
    the closed domain and ``outside`` does not drop its point, with the slots (q - 1,
    q + 1) of :class:`_Slot` as its box (it is the system's only solution); None when
    the determinant vanishes (parallel or equal lines: left to the general method,
    which refuses a common factor). No resultant, root isolation or Krawczyk test
    (issue 29: the fibers of a polygon sum are such systems)."""
    u, v = variables
    if f.total_degree() > 1 or g.total_degree() > 1:
        return None
    rows = []
    for p in (f, g):
        coefficients = {name: fmpz(0) for name in (u, v, "1")}
        names = p.context().names()
        for monomial, c in p.terms():
            used = [name for name, e in zip(names, monomial, strict=True) if e]
            coefficients[used[0] if used else "1"] += c
        rows.append(coefficients)
    (a, b, c), (d, e, k) = ((r[u], r[v], r["1"]) for r in rows)
    det = a * e - b * d
    if det == 0:
        return None
    su, sv = fmpq(b * k - c * e, det), fmpq(c * d - a * k, det)
    (ulo, uhi), (vlo, vhi) = bounds[u], bounds[v]
    if any(lo is not None and x < lo for x, lo in ((su, ulo), (sv, vlo))) or any(
            hi is not None and x > hi for x, hi in ((su, uhi), (sv, vhi))):
        return []
    if outside is not None and outside(arb(su), arb(sv)):
        return []
    values = {u: RealAlgebraic.from_rational(su), v: RealAlgebraic.from_rational(sv)}
    return [Solution2D(values, {u: (su - 1, su + 1), v: (sv - 1, sv + 1)})]


def _solve_by_slots(
    f: fmpz_mpoly, g: fmpz_mpoly, variables: tuple[str, str],
    bounds: Mapping[str, tuple[fmpq | None, ...]], prec_cap: int,
    known: Sequence[dict[str, RealAlgebraic]], outside: Callable[[arb, arb], bool] | None,
) -> list[Solution2D]:
    """The general method of :func:`solve_2d`: product boxes of the slots of the roots of
    both eliminants, excluded or accepted by Krawczyk (or columns, for a large second
    eliminant)."""
    u, v = variables
    u_slots = _slots(to_fmpz_poly(resultant(f, g, v)), *bounds[u])
    system = SquareSystem([f, g], (u, v))
    v_eliminant = to_fmpz_poly(resultant(f, g, u))
    if v_eliminant.degree() >= COLUMN_MIN_DEGREE:
        columns = _Columns.make(system, f, g, u_slots, v_eliminant, bounds[v])
        solutions = None if columns is None else columns.solve(prec_cap, known, outside)
        if solutions is not None:
            return solutions
    v_slots = _slots(v_eliminant, *bounds[v])
    pending = [(i, j) for i in range(len(u_slots)) for j in range(len(v_slots))]
    accepted: list[tuple[int, int]] = []
    # Pairs whose two roots are exactly those of a known solution (each root compared
    # once per known pair, not once per box).
    given_set: set[tuple[int, int]] = set()
    for known_pair in known:
        iu = [i for i, slot in enumerate(u_slots) if known_pair[u] == slot.root]
        iv = ([j for j, slot in enumerate(v_slots) if known_pair[v] == slot.root]
              if iu else [])
        given_set.update((i, j) for i in iu for j in iv)
    given = sorted(given_set)
    pending = [pair for pair in pending if pair not in given_set]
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
            if outside is not None:
                u_balls = {i: u_slots[i].ball() for i in {i for i, _ in pending}}
                v_balls = {j: v_slots[j].ball() for j in {j for _, j in pending}}
            for i, j in pending:
                if outside is not None and outside(u_balls[i], v_balls[j]):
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


def _solve_triangular(
    f: fmpz_mpoly, g: fmpz_mpoly, variables: tuple[str, str],
    bounds: Mapping[str, tuple[fmpq | None, ...]], prec_cap: int,
    outside: Callable[[arb, arb], bool] | None, pinned: PinnedRoots | None = None,
) -> list[Solution2D] | None:
    """The solutions of a system whose g is in one variable w only (an end copy gives
    one: J = w - end; a straight piece of one curve: J in the other's parameter), or None
    when the general method is needed. Above each simple rational root r of g the
    solutions are the simple roots z of f(r, z), exactly (f(r, z) ≢ 0: f and g have no
    common factor); above an irrational one, the value z = -b(r)/a(r) of an f linear in z
    (:func:`_linear_solution`). A multiple root, or an irrational one under another f, is
    left to the general method (which certifies or refuses it). Each box is a slot of r
    among the roots of g times a slot of z: no other solution lies in it, as in
    :func:`solve_2d`; sorted the same way. (Irrational roots under any f, through the
    roots of Res_w(f, m_r) told apart by balls, were slower than the general method: the
    isolation of that resultant cost as much as the general method's boxes.)"""
    degrees = dict(zip(f.context().names(), g.degrees(), strict=True))
    alone = [name for name in variables if degrees[name] > 0]
    if len(alone) != 1:
        return None
    w = alone[0]
    z = variables[1] if w == variables[0] else variables[0]
    return _solve_over_roots(to_fmpz_poly(g), [f], w, z, variables, bounds, prec_cap, outside,
                             pinned)


def solve_2d_linear_in(
    z: str, f: fmpz_mpoly, g: fmpz_mpoly, variables: tuple[str, str],
    domain: Mapping[str, tuple[fmpq | None, fmpq | None]], *,
    prec_cap: int = DEFAULT_PREC_CAP, outside: Callable[[arb, arb], bool] | None = None,
) -> list[Solution2D] | None:
    """:func:`solve_2d` for f and g both of degree 1 in ``z`` (the parameter of a straight
    piece: both coordinates are linear along it), or None when they are not or the
    direct method does not decide. With f = a z + b and g = c z + e, the solutions lie
    above the roots w of E = a·e - c·b = a·g - c·f (their resultant in z), at most one
    each: z is the root of f(w, z), or of g where f vanishes on the whole line (where
    a(w) != 0, E(w) = a(w)·g(w, z)). E' = a·g_w - c·f_w is minus the Jacobian determinant
    at a solution, so a simple root of E is a simple solution; a multiple one is left to
    the general method, as everything :func:`_solve_triangular` leaves. Same boxes,
    order and certification. (Unlike :func:`solve_2d` it does not test gcd(f, g): a
    common factor in z makes E = 0, one in w a multiple root of E, both None.)"""
    names = f.context().names()
    if f.degrees()[names.index(z)] != 1 or g.degrees()[names.index(z)] != 1:
        return None
    w = variables[1] if z == variables[0] else variables[0]
    (b, a), (e, c) = (coefficients_in(p, w, z) for p in (f, g))
    eliminant = a * e - c * b
    if eliminant.degree() < 1:
        return None
    return _solve_over_roots(eliminant, [f, g], w, z, variables,
                             _rational_bounds(domain, variables), prec_cap, outside)


def _solve_over_roots(
    eliminant: fmpz_poly, equations: list[fmpz_mpoly], w: str, z: str,
    variables: tuple[str, str], bounds: Mapping[str, tuple[fmpq | None, ...]],
    prec_cap: int, outside: Callable[[arb, arb], bool] | None,
    pinned: PinnedRoots | None = None,
) -> list[Solution2D] | None:
    """The solutions above the simple roots r of ``eliminant`` (in w): the roots z of the
    first of ``equations`` not identically 0 on w = r, exactly for a rational r or when
    that equation is free of w (the system is then two univariate ones: a turning pair,
    an end's pair on lines of J in the other parameter; simple roots only), by
    :func:`_linear_solution` of the first equation that decides for another irrational
    one; None when a root is multiple or no equation decides."""
    out = []
    free = equations[0].degrees()[equations[0].context().names().index(w)] == 0
    slots = (_slots(eliminant, *bounds[w]) if pinned is None
             else pinned.slots_for(eliminant, w, bounds[w]))
    shared = None  # an equation free of w has the same roots above every root: found once
    for ws in slots:
        if ws.mult > 1:
            return None
        z_slots = (shared if shared is not None
                   else _above(ws, equations, w, z, bounds[z], prec_cap, free))
        if z_slots is None:
            return None
        shared = z_slots if free else None
        for zs in z_slots:
            box = {w: (ws.lo, ws.hi), z: (zs.lo, zs.hi)}
            # the pruning asks about the solution itself: the narrowest intervals
            if not _pruned(outside, variables, {w: ws.tight(), z: zs.tight()}):
                out.append(Solution2D({w: ws.root, z: zs.root}, box))
    return _sorted_by_values(out, variables)



def _above(ws: _Slot, equations: list[fmpz_mpoly], w: str, z: str,
           z_bounds: tuple[fmpq | None, ...], prec_cap: int, free: bool) -> list[_Slot] | None:
    """The slots of the roots z above the simple root of ``ws`` (see
    :func:`_solve_over_roots`; ``free``: the first equation is free of w), or None when
    no equation decides or a root is multiple."""
    r = ws.root.as_rational()
    if r is None and not free:
        # the first equation that decides (one vanishing on the whole line does not)
        return next((found for eq in equations if (found := _linear_solution(
            eq, w, z, ws, z_bounds, prec_cap)) is not None), None)
    on_line = (to_fmpz_poly(equations[0]) if r is None else next(
        (q for q in (to_fmpz_poly(substitute(eq, w, r)) for eq in equations)
         if not q.is_zero()), None))
    if on_line is None:
        return None
    z_slots = _slots(on_line, *z_bounds)
    return None if any(zs.mult > 1 for zs in z_slots) else z_slots


def solve_above(f: fmpz_mpoly, variables: tuple[str, str], w: str, root: RealAlgebraic,
                w_box: tuple[fmpq, fmpq], z_bounds: tuple[fmpq | int | None, ...], *,
                prec_cap: int = DEFAULT_PREC_CAP) -> list[Solution2D] | None:
    """The solutions of f = 0 above w = ``root``, a simple root of the caller's g(w)
    isolated among its roots by ``w_box`` (the other coordinate z within ``z_bounds``):
    the simple roots of f(root, z) for a rational root, z = −b(root)/a(root) for an f =
    a·z + b linear in z above an irrational one, as :func:`solve_2d` finds them for {f,
    g} (each box is ``w_box`` times a slot of z). For a caller that knows the root of g
    already (the sweep's next point along a piece); None when this does not decide (a
    multiple root, f vanishing on the line, f not linear above an irrational root). No
    pruning: all solutions are returned.

    >>> from minkowski_exact.algebra.polys import mpoly_ring
    >>> u, v = mpoly_ring(("u", "v")).gens()
    >>> root = RealAlgebraic(fmpz_poly([-2, 0, 1]), 1, 2)     # v = √2
    >>> [s.values["u"].enclosure(4) for s in solve_above(u - 3 * v, ("u", "v"), "v", root,
    ...                                                 (fmpq(1), fmpq(2)), (None, None))]
    [('4.24264', '4.24265')]
    """
    z = variables[1] if w == variables[0] else variables[0]
    ws = _Slot(root, 1)
    ws.lo, ws.hi = max(ws.lo, w_box[0]), min(ws.hi, w_box[1])
    bounds = tuple(None if b is None else fmpq(b) for b in z_bounds)
    free = f.degrees()[f.context().names().index(w)] == 0
    z_slots = _above(ws, [f], w, z, bounds, prec_cap, free)
    if z_slots is None:
        return None
    return [Solution2D({w: root, z: zs.root}, {w: w_box, z: (zs.lo, zs.hi)}) for zs in z_slots]


def _linear_solution(f: fmpz_mpoly, w: str, z: str, ws: _Slot,
                     z_bounds: tuple[fmpq | None, ...], prec_cap: int) -> list[_Slot] | None:
    """Above an irrational simple root r of g (the slot ``ws``), the solution of a system
    whose f is linear in z, f = a(w) z + b(w) with a(r) != 0: z = -b(r)/a(r), a root of
    h(z) = Res_w(f, m_r) (m_r the minimal polynomial of r; h vanishes at the values at r
    and at its conjugates). For a quadratic h, a double root is z (one value for r and its
    conjugate: rational); else the interval of the ball of -b(r)/a(r) at whose ends h
    changes sign holds exactly one root of h, so that one is z; the slot of z
    is then any interval about it: above w = r, f has no other zero, so the box holds
    one solution, a simple one (r is a simple root of the eliminant: see its callers). A
    list of that slot, empty if z is outside ``z_bounds`` or f is a non-zero constant on
    the line (a(r) = 0 != b(r)); None for an f not linear in z or vanishing on the whole
    line (h = 0), or no decision at the precision cap (the general method decides).
    An h of higher degree (r of higher degree) is made squarefree and its root needs h'
    without a zero on the hull too (:func:`_root_in_hull`).
    A straight piece's line of J = 0 on a line x = c is such a system (x is linear along
    the piece, J depends on the other parameter only)."""
    names = f.context().names()
    if f.degrees()[names.index(z)] != 1:
        return None
    b, a = coefficients_in(f, w, z)
    if ws.root.minimal_polynomial().degree() == 2:
        found = _in_quadratic_field(a, b, ws)
        return None if found is None else _inside(found, z_bounds)
    m_w = in_variable(ws.root.minimal_polynomial(), f.context().gens()[names.index(w)])
    h = to_fmpz_poly(resultant(f, m_w, w))
    if h.is_zero():  # f vanishes on the whole line w = r
        return None
    if h.degree() < 1:  # a(r) = 0 != b(r): f is a non-zero constant on the line
        return []
    irreducible = False
    if h.degree() == 2:  # primitive, positive leading coefficient (the minimal polynomial)
        h = fmpz_poly([c // h.content() for c in h.coeffs()])
        h = -h if h.coeffs()[-1] < 0 else h
        c0, c1, c2 = (int(c) for c in h.coeffs())
        disc = c1 * c1 - 4 * c0 * c2
        if disc == 0:  # r and its conjugate give one value: z = -c1 / 2c2
            return _inside([_Slot(RealAlgebraic.from_rational(fmpq(-c1, 2 * c2)), 1)],
                           z_bounds)
        irreducible = disc < 0 or math.isqrt(disc) ** 2 != disc
    else:  # a root of g of higher degree: h' excludes a second root from the hull
        h = squarefree_part(h)
    for bits in precision_ladder(prec_cap, start=16):
        ws.shrink(fmpq(1, 2**bits))
        with arb_prec(2 * bits + 64):
            rb = ws.ball()
            ar = a(rb)
            if ar.contains(0):
                continue
            ball = -b(rb) / ar
        root = _root_in_hull(h, ball, minimal=irreducible)
        if root is not None:
            return _inside([_Slot(root, 1)], z_bounds)
    return None


def _in_quadratic_field(a: fmpz_poly, b: fmpz_poly, ws: _Slot) -> list[_Slot] | None:
    """:func:`_linear_solution` above a root s of degree 2, in closed form: z = -b(s)/a(s)
    (:func:`~minkowski_exact.algebra.real_algebraic.quadratic_field_value`: no resultant,
    ball or sign test). A list of z's slot, [] when a(s) = 0 != b(s), None when f
    vanishes on the whole line (a(s) = b(s) = 0)."""
    z = quadratic_field_value(-fmpq_poly(b), fmpq_poly(a), ws.root)
    if z is None:
        m = fmpq_poly(ws.root.minimal_polynomial())
        return None if (fmpq_poly(b) % m).is_zero() else []
    return [_Slot(z, 1)]


def _root_in_hull(h: fmpz_poly, ball: arb, *, minimal: bool = False) -> RealAlgebraic | None:
    """The root of the squarefree primitive ``h`` in the rational hull [lo, hi] of a ball
    that holds a root of h, when h changes sign at lo and hi and h' has no zero on
    [lo, hi] (h is monotone there: exactly one root); None when this ball cannot tell."""
    lo, hi = arb_to_fmpq_interval(ball)
    if lo == hi:  # an exact ball (e.g. b = 0): its point is the root if h vanishes there
        return RealAlgebraic.from_rational(lo) if sign_at_rational(h, lo) == 0 else None
    if sign_at_rational(h, lo) * sign_at_rational(h, hi) >= 0:
        return None
    if h.degree() > 2:  # a quadratic has one root between two signs; others need h'
        with arb_prec(max(64, 2 * h.height_bits())):
            if h.derivative()(arb(lo).union(arb(hi))).contains(0):
                return None
    return RealAlgebraic.isolated(h, lo, hi, minimal=minimal)


def solve_linear_on_lines(
    num: fmpz_mpoly, den: fmpz_mpoly, g: fmpz_mpoly, variables: tuple[str, str],
    parameter: str, m: fmpz_poly, roots: Sequence[RealAlgebraic],
    domain: Mapping[str, tuple[fmpq | None, fmpq | None]], *, prec_cap: int = DEFAULT_PREC_CAP,
    outside: Callable[[arb, arb], bool] | None = None, pinned: PinnedRoots | None = None,
) -> list[list[Solution2D]] | None:
    """:func:`~minkowski_exact.algebra.parametric.solve_on_lines` for a g in one variable w
    with simple roots and num, den of degree at most 1 in the other, z (a straight piece's
    J, x linear along the piece): on the line x = r the solution above a root s of g is
    z = -(B(s) - r E(s))/(A(s) - r C(s)) for num = A z + B, den = C z + E. It is the root
    of h(z) = Res_w(Res_x(num - x·den, m), m_s) (values at every pair of conjugates of r
    and s) in the hull of its ball where h changes sign and is monotone
    (:func:`_root_in_hull`): no Krawczyk boxes, one h per root of g for all the lines of
    m. The box of a solution is the slot of s times that hull: above w = s on the line,
    num - r·den has one zero. One list per root of m, sorted by (u, v); None when the
    method does not apply (a multiple root of g) or does not decide by ``prec_cap`` bits
    (A(s) - r C(s) = 0: a vertical segment on the line): the general methods decide.
    As for the line method, den must not vanish at a solution (the caller's map).
    ``pinned``: the roots of g made once (:class:`PinnedRoots`)."""
    names = num.context().names()
    alone = [name for name in variables if g.degrees()[names.index(name)] > 0]
    if len(alone) != 1:
        return None
    w = alone[0]
    z = variables[1] if w == variables[0] else variables[0]
    if num.degrees()[names.index(z)] > 1 or den.degrees()[names.index(z)] > 1:
        return None
    (b_, a_), (e_, c_) = (_padded(coefficients_in(p, w, z)) for p in (num, den))
    ring = num.context()
    x = ring.gens()[names.index(parameter)]
    on_lines = None  # made at the first root of g not pruned (often there is none)
    out: list[list[Solution2D]] = [[] for _ in roots]
    z_lo, z_hi = domain[z]
    w_bounds = _rational_bounds(domain, variables)[w]
    slots = (_slots(to_fmpz_poly(g), *w_bounds) if pinned is None
             else pinned.slots_for(to_fmpz_poly(g), w, w_bounds))
    for ws in slots:
        if ws.mult > 1:
            return None
        if z_lo is not None and z_hi is not None:
            # The whole line above s pruned (e.g. mapped outside the window): no lines to solve.
            ws.shrink(fmpq(1, 2**16))
            if _pruned(outside, variables, {w: ws.tight(), z: (fmpq(z_lo), fmpq(z_hi))}):
                continue
        if on_lines is None:
            on_lines = resultant(num - x * den, in_variable(m, x), parameter)
        h = to_fmpz_poly(resultant(on_lines, in_variable(ws.root.minimal_polynomial(),
                                                          ring.gens()[names.index(w)]), w))
        if h.is_zero():
            return None
        if h.degree() < 1:  # num - x·den has no zero above s on any line of m
            continue
        h = squarefree_part(h)
        for k, r in enumerate(roots):
            root = None
            for bits in precision_ladder(prec_cap, start=16):
                ws.shrink(fmpq(1, 2**bits))
                r.refine_bits(bits)
                with arb_prec(2 * bits + 64):
                    sb, rb = ws.ball(), r.to_arb(2 * bits + 64)
                    below = a_(sb) - rb * c_(sb)
                    if below.contains(0):
                        continue
                    ball = -(b_(sb) - rb * e_(sb)) / below
                root = _root_in_hull(h, ball)
                if root is not None:
                    break
            if root is None:
                return None
            if not _in_bounds(root, domain[z]):
                continue
            if _pruned(outside, variables, {w: ws.tight(), z: (root.lo, root.hi)}):
                continue
            # Above s on the line, num - r·den has one zero: any interval about it is a
            # box (a rational root's own interval is a point: widened, as slots are).
            q = root.as_rational() if root.lo == root.hi else None
            z_box = (root.lo, root.hi) if q is None else (q - 1, q + 1)
            out[k].append(Solution2D({w: ws.root, z: root}, {w: (ws.lo, ws.hi), z: z_box}))
    return [_sorted_by_values(sols, variables) for sols in out]


def _rational_bounds(domain: Mapping[str, tuple[fmpq | int | None, fmpq | int | None]],
                     variables: tuple[str, str]) -> dict[str, tuple[fmpq | None, ...]]:
    """The domain's bounds per variable as exact rationals (None: unbounded)."""
    return {name: tuple(None if b is None else fmpq(b) for b in domain.get(name, (None, None)))
            for name in variables}


def _pruned(outside: Callable[[arb, arb], bool] | None, variables: tuple[str, str],
            box: Mapping[str, tuple[fmpq, fmpq]]) -> bool:
    """Whether the caller's ``outside`` test proves a solution's box of no interest."""
    if outside is None:
        return False
    with arb_prec(128):
        balls = {name: arb(lo).union(arb(hi)) for name, (lo, hi) in box.items()}
        return bool(outside(balls[variables[0]], balls[variables[1]]))


def _sorted_by_values(solutions: list[Solution2D],
                      variables: tuple[str, str]) -> list[Solution2D]:
    """Solutions in the exact order of their values (first variable, then second)."""
    first, second = variables

    def order(a: Solution2D, b: Solution2D) -> int:
        return a.values[first].compare(b.values[first]) or a.values[second].compare(
            b.values[second])

    return sorted(solutions, key=cmp_to_key(order))


def _padded(coefficients: list[fmpz_poly]) -> tuple[fmpz_poly, fmpz_poly]:
    """(degree 0, degree 1) coefficients of a polynomial of degree at most 1."""
    return coefficients[0], coefficients[1] if len(coefficients) > 1 else fmpz_poly([])


def _inside(slots: list[_Slot], bounds: tuple[fmpq | None, ...]) -> list[_Slot]:
    """The slots whose root lies in the closed ``bounds`` (None: unbounded), exactly."""
    return [s for s in slots if _in_bounds(s.root, bounds)]


def _in_bounds(value: RealAlgebraic, bounds: tuple[fmpq | None, ...]) -> bool:
    low, high = bounds
    return (low is None or value.compare(low) >= 0) and (high is None or value.compare(high) <= 0)


def _box(u: str, su: _Slot, v: str, sv: _Slot) -> dict[str, tuple[fmpq, fmpq]]:
    return {u: (su.lo, su.hi), v: (sv.lo, sv.hi)}


def solve_2d_at(
    f: fmpz_mpoly,
    g: fmpz_mpoly,
    variables: tuple[str, str],
    fixed: dict[str, fmpq | int],
    domain: Mapping[str, tuple[fmpq | int | None, fmpq | int | None]] | None = None,
    *,
    prec_cap: int = DEFAULT_PREC_CAP,
    known: Sequence[dict[str, RealAlgebraic]] = (),
    outside: Callable[[arb, arb], bool] | None = None,
) -> list[Solution2D]:
    """The solutions of :func:`solve_2d` whose ``fixed`` coordinates take the given
    rational values (a line of the plane, or a point if both are fixed), certified the
    same way but found on the line: the roots of gcd(f, g) restricted to it.

    Each solution is simple (the Jacobian determinant is exactly non-zero there; its box
    is Krawczyk-certified) or one of ``known`` (multiplicity 0); any other multiple
    solution raises NonGenericError, as do f and g both vanishing on the whole line.

    >>> from minkowski_exact.algebra.polys import mpoly_ring
    >>> u, v = mpoly_ring(("u", "v")).gens()
    >>> [s.values["v"] for s in solve_2d_at(u**2 + v**2 - 1, u - v + 1, ("u", "v"), {"u": 0})]
    [RealAlgebraic(1)]
    """
    u, v = variables
    for p in (f, g):
        _check_variables(p, variables)
    f0, g0 = f, g
    for name, value in fixed.items():
        f0, g0 = (substitute(p, name, fmpq(value)) for p in (f0, g0))
    free = [name for name in variables if name not in fixed]
    if f0.is_zero() and g0.is_zero():
        if free:
            raise NonGenericError(f"the system vanishes on the whole line {fixed}")
        candidates: list[dict[str, RealAlgebraic]] = [{}]
    elif not free:
        candidates = []  # a nonzero constant
    else:
        lo, hi = (domain or {}).get(free[0], (None, None))
        common = to_fmpz_poly(f0.gcd(g0))
        candidates = ([] if common.degree() < 1 else
                      [{free[0]: r} for r in real_roots(common, lo, hi)])
    if not candidates:
        return []
    # The Jacobian determinant on the line (built only when there is a candidate: the
    # product of a fiber system's large derivatives is costly).
    det0 = derivative(f, u) * derivative(g, v) - derivative(f, v) * derivative(g, u)
    for name, value in fixed.items():
        det0 = substitute(det0, name, fmpq(value))
    system = SquareSystem([f, g], variables)
    out = []
    for candidate in candidates:
        values = {**{n: RealAlgebraic.from_rational(fmpq(q)) for n, q in fixed.items()},
                  **candidate}
        is_known = any(k[u] == values[u] and k[v] == values[v] for k in known)
        singular = (det0.is_zero() if not free
                    else values[free[0]].sign_at(to_fmpz_poly(det0)) == 0)
        bits, box = 16, None
        while box is None:
            width = fmpq(1, 2**bits)
            trial = {}
            for name in variables:
                values[name].refine(width)
                q = values[name].as_rational()
                trial[name] = ((q - width, q + width) if q is not None
                               else (values[name].lo, values[name].hi))
            prec = min(2 * bits + 64, prec_cap)
            with arb_prec(prec):
                if outside is not None and outside(*box_to_arb(trial).values()):
                    break  # of no interest to the caller, like solve_2d's dropped boxes
                if is_known or (not singular and system.decide(trial)):
                    box = trial  # a known solution needs no proof; a simple one has it now
            if box is None and prec >= prec_cap:
                where = f"({u}, {v}) ≈ ({float(values[u]):.12g}, {float(values[v]):.12g})"
                if singular:
                    raise NonGenericError(
                        f"tangential/multiple solution of the system near {where}")
                raise PrecisionCapError(f"the simple solution near {where} is not certified "
                                        f"at prec_cap={prec_cap} bits")
            bits *= 2
        if box is None:
            continue
        out.append(Solution2D(values=values, box=box, multiplicity=0 if is_known else 1))
    return out


def _raise_undecided(system: SquareSystem, su: _Slot, sv: _Slot, prec_cap: int) -> None:
    u, v = system.variables
    where = f"({u}, {v}) ≈ ({float(su.root):.12g}, {float(sv.root):.12g})"
    if system.looks_singular(_box(u, su, v, sv)):
        # The Jacobian's enclosure holds 0: a multiple solution, or simple ones closer than
        # this precision separates (a higher cap tells them apart).
        raise NonGenericError(f"tangential/multiple solution of the system near {where} (or "
                              f"solutions closer than prec_cap={prec_cap} bits can separate)")
    raise PrecisionCapError(
        f"box {u} in [{su.lo}, {su.hi}], {v} in [{sv.lo}, {sv.hi}] near {where} "
        f"undecided at prec_cap={prec_cap} bits"
    )


#: A solution found by the column method: (index of its u slot, its v, its u interval, its
#: v interval, its multiplicity as in :class:`Solution2D`).
_Found = tuple[int, RealAlgebraic, tuple[fmpq, fmpq], tuple[fmpq, fmpq], int]


class _Columns:
    """Solutions of {f = 0, g = 0} column by column: above each root u_i of Res_v(f, g).

    Completeness: a solution (u_i, v) has |v| < B_i, a Cauchy bound of the roots of f(u, .)
    or g(u, .) for all u in the slot of u_i (its leading coefficient in v excludes 0 there).
    The column slot × [-B_i, B_i] is cut into pieces at rationals that are not roots of
    R = Res_u(f, g) (so no solution lies on a cut); each piece is excluded (an enclosure of
    f or g excludes 0), dropped (``outside``), accepted (Krawczyk: exactly one solution in
    slot × piece) or bisected, and undecided pieces are retried with narrower slots and
    more precision, as in the product-box method. The v of an accepted solution is a root
    of R; a tight enclosure of it (the Krawczyk image) on which every other irreducible
    factor of R excludes 0, and on which the remaining factor h is monotone with a sign
    change, makes it the root of h there, exactly.
    """

    cutter: Callable[[Mapping[str, arb]], arb]
    poly_height: int
    ranges: list[fmpq]

    def __init__(self, system: SquareSystem, u_slots: list[_Slot],
                 factors: list[tuple[fmpz_poly, int]], vbounds: tuple[fmpq | None, ...]):
        self.system, self.u_slots, self.factors = system, u_slots, factors
        self.eliminant_factors = [h for h, _ in factors]
        self.height = max((h.height_bits() for h in self.eliminant_factors), default=0)
        # Its only rational roots are those of its linear factors (irreducible factors of
        # higher degree have none): cut points just avoid these.
        self.rational_roots = [fmpq(-h[0], h[1]) for h in self.eliminant_factors
                               if h.degree() == 1]
        self.vbounds = vbounds

    @classmethod
    def make(cls, system: SquareSystem, f: fmpz_mpoly, g: fmpz_mpoly, u_slots: list[_Slot],
             eliminant: fmpz_poly, vbounds: tuple[fmpq | None, ...]) -> _Columns | None:
        """The column solver, or None when some column has no finite bound."""
        u, v = system.variables
        coefficients = [coefficients_in(p, u, v) for p in (f, g)]
        # The polynomial that cuts the columns: the one with fewer terms among those that
        # involve v (one free of v could never exclude a piece of a column).
        in_v = [p for p in (f, g) if p.degrees()[p.context().names().index(v)] > 0]
        if not in_v:
            return None
        self = cls(system, u_slots, factors_cached(eliminant), vbounds)
        self.cutter = evaluator(min(in_v, key=len))
        # Working precision floor: the coefficients' size (a 200-bit coefficient evaluated
        # at 80 bits decides nothing).
        self.poly_height = max(int(abs(c)).bit_length() for p in (f, g) for _, c in p.terms())
        self.ranges = []
        with arb_prec(128):
            for slot in u_slots:
                bound = _root_bound(coefficients, slot.ball())
                if bound is None:  # a wide slot may reach a zero of the leading coefficient
                    slot.shrink(fmpq(1, 2**32))
                    bound = _root_bound(coefficients, slot.ball())
                if bound is None:
                    return None
                self.ranges.append(bound)
        return self

    def _cut(self, lo: fmpq, hi: fmpq) -> fmpq:
        """A rational in (lo, hi), near the middle, that is not a root of the eliminant and
        keeps its rational roots away from the ends of the pieces (a solution near an end
        leaves a thin piece beside it that neither test decides)."""
        width = hi - lo
        near = [q for q in self.rational_roots if lo < q < hi]
        for frac in _CUT_FRACTIONS:
            c = lo + width * frac
            if all(abs(c - q) * 8 > width for q in near):
                return c
        for k in range(2, 64):  # the roots are finitely many: one of these avoids them
            c = lo + width * fmpq(2**k + 1, 2 ** (k + 1))
            if c not in near:
                return c
        raise InternalConsistencyError("no cut point avoids the eliminant's roots")

    def _clear_end(self, c: fmpq, step: fmpq, direction: int) -> fmpq:
        while c in self.rational_roots:
            c += direction * step
        return c

    def solve(self, prec_cap: int, known: Sequence[dict[str, RealAlgebraic]],
              outside: Callable[[arb, arb], bool] | None) -> list[Solution2D] | None:
        """The solutions, or None if the columns take too many pieces or stay undecided
        at _COLUMN_MAX_BITS (then the caller uses the product boxes; the slots stay valid,
        only narrower)."""
        system, slots = self.system, self.u_slots
        u, v = system.variables
        found: list[_Found] = []
        carved: dict[int, list[tuple[fmpq, fmpq]]] = {}
        for k in known:
            for i, slot in enumerate(slots):
                if k[u] == slot.root:
                    if any(rec[0] == i and rec[1] == k[v] for rec in found):
                        continue  # the same known pair twice
                    pinned = self._pin_known(k[v], prec_cap)
                    if pinned is None:
                        return None
                    h, lo, hi = pinned
                    pinned_value = RealAlgebraic.isolated(h, lo, hi, minimal=True)
                    found.append((i, pinned_value, (slot.lo, slot.hi), (lo, hi), 0))
                    carved.setdefault(i, []).append((lo, hi))
        pending: list[tuple[int, fmpq, fmpq]] = []
        for i, bound in enumerate(self.ranges):
            ends = [self._clear_end(-bound, fmpq(1, 8), -1)]
            for lo, hi in sorted(carved.get(i, [])):
                ends += [lo, hi]
            ends.append(self._clear_end(bound, fmpq(1, 8), 1))
            # Pieces between the column's ends and the carved known pairs (sorted, disjoint:
            # each carved interval isolates its root among all roots of the eliminant).
            pending += [(i, a, b) for a, b in zip(ends[::2], ends[1::2], strict=True) if a < b]
        cheapest = self.cutter
        budget = _COLUMN_PIECE_BUDGET
        count = [sum(1 for rec in found if rec[0] == i) for i in range(len(slots))]
        bits = 8
        while pending:
            prec = min(2 * bits + 64 + self.poly_height, prec_cap)
            width = fmpq(1, 2**bits)
            for i in {i for i, _, _ in pending}:
                slots[i].shrink(width)
            undecided = []
            with arb_prec(prec):
                u_balls = {i: slots[i].ball() for i in {i for i, _, _ in pending}}
                stack = pending
                while stack:
                    budget -= 1
                    if budget < 0:
                        # The cutting polynomial does not thin the columns out (e.g. it
                        # vanishes on a whole column): the product boxes will do.
                        return None
                    i, a, b = stack.pop()
                    if count[i] >= slots[i].mult:
                        # Every solution above u_i adds at least one to its multiplicity
                        # as a root of Res_v(f, g): the column holds no further solution.
                        continue
                    v_ball = arb(a).union(arb(b))
                    # The cheapest polynomial alone first (g = J here: a few terms), down
                    # to pieces as narrow as the slot; then the window and the full test.
                    if not cheapest({u: u_balls[i], v: v_ball}).contains(0):
                        continue
                    if b - a > width:
                        c = self._cut(a, b)
                        stack += [(i, a, c), (i, c, b)]
                        continue
                    if outside is not None and outside(u_balls[i], v_ball):
                        continue
                    box: Mapping[str, tuple[fmpq, fmpq]] = {u: (slots[i].lo, slots[i].hi),
                                                            v: (a, b)}
                    # Krawczyk contraction: every solution in X lies in K(X) ∩ X, so the
                    # rest of the piece is discarded; near a solution this converges fast.
                    for _ in range(_CONTRACTIONS):
                        verdict, smaller = system.decide_contract(box)
                        if verdict is not None:
                            break
                        (a2, b2) = smaller[v]
                        progress = (b2 - a2) * 2 <= box[v][1] - box[v][0]
                        box = smaller
                        if not progress:
                            break
                    if verdict is False:
                        continue
                    if verdict:
                        value = self._pin(box, prec_cap)
                        if value is None:
                            return None
                        found.append((i, value, box[u], box[v], 1))
                        count[i] += 1
                    else:
                        undecided.append((i, *box[v]))
            pending = [p for p in undecided if count[p[0]] < slots[p[0]].mult]
            if pending and (bits >= _COLUMN_MAX_BITS or prec >= prec_cap):
                return None  # the product boxes decide (or raise the right error)
            bits *= 2
        return self._finish(found)

    def _pin(self, box: Mapping[str, tuple[fmpq, fmpq]],
             prec_cap: int) -> RealAlgebraic | None:
        """The v of the unique solution in ``box`` (Krawczyk-accepted), as the root of one
        irreducible factor of the eliminant: contract the box by Krawczyk steps (the
        solution stays in K(X) ∩ X) until one factor owns the v-interval."""
        system = self.system
        v = system.variables[1]
        balls = {name: arb(lo).union(arb(hi)) for name, (lo, hi) in box.items()}
        lo, hi = box[v]
        prec = 128
        while prec <= 2 * prec_cap:
            with arb_prec(self.height + 64 + _bits_of(hi - lo)):
                owner = self._owner(lo, hi)
            if owner is not None:
                return RealAlgebraic.isolated(owner, lo, hi, minimal=True)
            with arb_prec(prec):
                image = system.krawczyk_image(balls)
            if image is None:
                prec *= 2
                continue
            # The solution lies in K(X) ∩ X.
            intersected = {n: _intersect(balls[n], image[n]) for n in balls}
            if any(b is None for b in intersected.values()):
                raise InternalConsistencyError("the Krawczyk image left an accepted box")
            balls = cast(dict[str, arb], intersected)  # no None: checked just above
            new_lo, new_hi = arb_to_fmpq_interval(balls[v])
            new_lo, new_hi = max(new_lo, lo), min(new_hi, hi)
            if (new_hi - new_lo) * 4 > hi - lo:
                prec *= 2  # stalled: the precision limits the contraction
            lo, hi = new_lo, new_hi
        return None  # cannot tell the factor (not expected): the product boxes decide

    def _owner(self, lo: fmpq, hi: fmpq) -> fmpz_poly | None:
        """The irreducible factor h of the eliminant with exactly one root in [lo, hi] while
        all other factors have none there (decided in arb and by exact end signs), or
        None. The interval contains a root of the eliminant (the v of a solution)."""
        ball = arb(lo).union(arb(hi))
        candidates = [h for h in self.eliminant_factors if h(ball).contains(0)]
        if len(candidates) != 1:
            return None
        h = candidates[0]
        if h.degree() == 1:
            root = fmpq(-h[0], h[1])
            return h if lo <= root <= hi else None
        s_lo, s_hi = sign_at_rational(h, lo), sign_at_rational(h, hi)
        if s_lo * s_hi < 0 and not h.derivative()(ball).contains(0):
            return h  # monotone with a sign change: exactly one root inside
        return None

    def _pin_known(self, value: RealAlgebraic,
                   prec_cap: int) -> tuple[fmpz_poly, fmpq, fmpq] | None:
        """An interval around the known ``value`` (a root of the eliminant) holding no other
        root of the eliminant, and its factor; the ends are not roots."""
        for bits in precision_ladder(prec_cap, 16):
            value.refine_bits(bits)
            q = value.as_rational()
            lo, hi = (q - fmpq(1, 2**bits), q + fmpq(1, 2**bits)) if q is not None \
                else (value.lo, value.hi)
            with arb_prec(2 * bits + 64 + self.height):
                owner = self._owner(lo, hi)
            if owner is not None:
                return owner, lo, hi
        return None  # the product boxes decide

    def _finish(self, found: list[_Found]) -> list[Solution2D]:
        system, slots = self.system, self.u_slots
        u, v = system.variables
        vlo, vhi = self.vbounds
        kept = [rec for rec in found
                if (vlo is None or rec[1].compare(vlo) >= 0)
                and (vhi is None or rec[1].compare(vhi) <= 0)]

        def by_column_then_v(a: _Found, b: _Found) -> int:
            return (a[0] > b[0]) - (a[0] < b[0]) or a[1].compare(b[1])

        kept.sort(key=cmp_to_key(by_column_then_v))
        # Each solution above a root adds at least one to its multiplicity in the resultant.
        for k, slot in enumerate(slots):
            if sum(1 for rec in kept if rec[0] == k) > slot.mult:
                raise InternalConsistencyError(f"too many solutions above {slot.root}")
        mult = {tuple(int(c) for c in h.coeffs()): e for h, e in self.factors}
        groups: list[list] = []
        for rec in kept:
            group = next((g for g in groups if g[0][1] == rec[1]), None)
            if group is None:
                groups.append([rec])
            else:
                group.append(rec)
        for group in groups:
            value = group[0][1]
            if len(group) > mult[tuple(int(c) for c in value.poly.coeffs())]:
                raise InternalConsistencyError(f"too many solutions with {v} = {value}")
        return [
            Solution2D(values={u: slots[i].root, v: value}, box={u: ubox, v: vbox},
                       multiplicity=m)
            for i, value, ubox, vbox, m in kept
        ]


def _bits_of(width: fmpq) -> int:
    """About -log2(width) for a positive rational (a precision, not a decision)."""
    return max(0, int(width.q).bit_length() - int(width.p).bit_length())


def _intersect(a: arb, b: arb) -> arb | None:
    """A ball containing the intersection of two balls (None when disjoint)."""
    if not a.overlaps(b):
        return None
    alo, ahi = arb_to_fmpq_interval(a)
    blo, bhi = arb_to_fmpq_interval(b)
    lo, hi = max(alo, blo), min(ahi, bhi)
    return arb(lo).union(arb(hi))


def coefficients_in(p: fmpz_mpoly, u: str, v: str) -> list[fmpz_poly]:
    """``p`` as a polynomial in ``v``: its coefficients, each an fmpz_poly in ``u`` (from
    degree 0 in ``v`` up to the highest). ``p`` must not involve other variables (their
    exponents are ignored).

    >>> from minkowski_exact.algebra.polys import mpoly_ring
    >>> u, v = mpoly_ring(("u", "v")).gens()
    >>> coefficients_in(3 * u**2 * v**2 + u - 1, "u", "v")
    [x + (-1), 0, 3*x^2]
    """
    names = p.context().names()
    iu, iv = names.index(u), names.index(v)
    groups: dict[int, dict[int, fmpz]] = {}
    for monom, c in p.terms():
        groups.setdefault(monom[iv], {})[monom[iu]] = c
    out = []
    for k in range(max(groups) + 1):
        terms = groups.get(k, {})
        out.append(fmpz_poly([terms.get(e, 0) for e in range(max(terms, default=0) + 1)]))
    return out


def _root_bound(coefficient_lists: list[list[fmpz_poly]], u_ball: arb) -> fmpq | None:
    """A rational B > |v| for every root v of f(u, .) (or of g(u, .)) and every u in
    ``u_ball`` (Cauchy: |v| < 1 + max |a_k| / |a_d| when the leading coefficient a_d
    excludes 0); the smallest of the two, None if neither applies."""
    best = None
    for coeffs in coefficient_lists:
        if len(coeffs) < 2:
            continue
        values = [c(u_ball) for c in coeffs]
        lead = values[-1]
        if lead.contains(0):
            continue
        ratio = max((abs(a) for a in values[:-1]), key=lambda b: b.upper()) / abs(lead)
        if not ratio.is_finite():
            continue
        bound = arb_to_fmpq_interval(1 + ratio)[1]
        bound = fmpq(int(bound.floor()) + 1)
        best = bound if best is None else min(best, bound)
    return best
