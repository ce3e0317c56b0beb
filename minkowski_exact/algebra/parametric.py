"""Certified real solutions of {num - r·den = 0, g = 0} for each real root r of m(x).

The points of a curve {g(u, v) = 0} on the lines x = r of the map x = num/den, for all
real roots r of one irreducible m at once, are the solutions of the composed system
{den^d · m(num/den) = 0, g = 0} (:func:`~minkowski_exact.algebra.systems.solve_2d`). Its
eliminants have deg(m) times the degree of one line's: 1200 for a degree-100 m, whose
exact isolation and factoring take seconds. Here each line is solved on its own instead:

* S_u(x, u) = Res_v(num - x·den, g) and S_v(x, v) = Res_u(num - x·den, g) are computed
  once (small: they do not involve m). When m divides neither leading coefficient (exact
  remainders), S_u(r, .) and S_v(r, .) keep their degree on every line x = r: no
  solution escapes to infinity; else :func:`solve_on_lines` returns None and the caller
  uses the composed system.
* For a real root r, the complex roots of S_u(r, .) are isolated by arb's
  ``acb_poly.roots`` from ball coefficients (each returned disk holds a root of every
  polynomial in the ball, the exact one included, and the disks are disjoint: so the
  roots are simple); a root is real when its ball meets its own mirror image and no
  other root's ball. Every real solution (u, v) has u a real root of S_u(r, .) and v one
  of S_v(r, .), and a product box of two such isolating intervals holds at most one
  solution: it is excluded (an equation's enclosure excludes 0), dropped (``outside``) or
  accepted by the Krawczyk test with x ranging over the ball of r. Each root being
  simple, every real solution is simple and every box is decided at some precision.
* Factors of S_u (or S_v) in u (v) alone that have no real root are divided out first
  (:func:`_without_nonreal_factors`, exact): on every line they add the same non-real
  roots, often multiple ones — (1 + u²)² for a circle's points at infinity u = ±i of
  u = tan(θ/2) — that the isolation could never separate; the real roots stay.
* Known tangent solutions (cusps and vertical tangents of an envelope: double roots of
  both eliminants) are divided out of S_u(r, .) and S_v(r, .) first. Where a multiple
  root is not explained so (isolation never succeeds), or a box stays undecided, up to
  the precision cap, None is returned as above (a detour, never a wrong answer).
* The coordinates are returned as implicit :class:`RealAlgebraic` numbers: refined by
  Krawczyk contraction of their box, with a polynomial (the squarefree part of the
  composed system's eliminant, computed once per call) only when an exact test asks for
  it. A coordinate is proven irrational, without that polynomial, when deg m exceeds the
  other coordinate's degree in g: a rational u would make v, hence r = num/den, algebraic
  of degree at most deg_v g.

>>> from flint import fmpz_poly
>>> from minkowski_exact.algebra.polys import mpoly_ring
>>> from minkowski_exact.algebra.real_algebraic import real_roots
>>> x, u, v = mpoly_ring(("x", "u", "v")).gens()
>>> m = fmpz_poly([-2, 0, 1])          # the lines u + v = ±sqrt(2) on the circle of radius 2
>>> sols = solve_on_lines(u + v, u**0, u**2 + v**2 - 4, ("u", "v"), "x", m, real_roots(m))
>>> for line in sols:                   # u = (±sqrt(2) ± sqrt(6))/2
...     print([s.values["u"].enclosure(4) for s in line])
[('-1.93186', '-1.93185'), ('0.51763', '0.51764')]
[('-0.51764', '-0.51763'), ('1.93185', '1.93186')]
>>> sols[1][1].values["u"] == RealAlgebraic(fmpz_poly([1, 0, -4, 0, 1]), 1, 2)  # 2 + sqrt(3) = u²
True
"""

from __future__ import annotations

import functools
import itertools
from collections.abc import Callable, Sequence
from functools import cached_property

from flint import acb, acb_poly, arb, fmpq, fmpq_poly, fmpz_mpoly, fmpz_poly

from minkowski_exact.algebra.krawczyk import SquareSystem, box_to_arb
from minkowski_exact.algebra.polys import (
    arb_prec,
    arb_to_fmpq_interval,
    homogeneous_composition,
    resultant,
    squarefree_part,
    to_fmpz_poly,
)
from minkowski_exact.algebra.real_algebraic import RealAlgebraic, real_roots, sign_at_rational
from minkowski_exact.algebra.systems import DEFAULT_PREC_CAP, Solution2D, coefficients_in
from minkowski_exact.errors import InternalConsistencyError, PrecisionCapError

__all__ = ["solve_on_lines"]

#: Krawczyk contraction steps tried per narrowing before the precision is doubled.
_NARROW_STEPS = 60


def solve_on_lines(
    num: fmpz_mpoly,
    den: fmpz_mpoly,
    g: fmpz_mpoly,
    variables: tuple[str, str],
    parameter: str,
    m: fmpz_poly,
    roots: Sequence[RealAlgebraic],
    domain: dict[str, tuple[fmpq | None, fmpq | None]] | None = None,
    *,
    prec_cap: int = DEFAULT_PREC_CAP,
    outside: Callable[[arb, arb], bool] | None = None,
    tangent: Sequence[Sequence[dict[str, RealAlgebraic]]] | None = None,
) -> list[list[Solution2D]] | None:
    """For each r in ``roots`` (real roots of the irreducible ``m``), the real solutions
    (u, v) of {num - r·den = 0, g = 0}, certified (see the module docstring): all those in
    the closed ``domain`` box (and possibly some just outside it, which the caller filters
    exactly), except boxes that ``outside(u_ball, v_ball)`` proves of no interest. ``den``
    must not vanish at a real solution (x = num/den is defined there).

    ``tangent[k]`` lists distinct solutions on the line of ``roots[k]`` that the caller
    has proven to be points of tangency of the line and g = 0 (e.g. cusps and vertical
    tangents of an envelope): each is a root of multiplicity at least 2 of both
    eliminants at its coordinates, which are divided out of them (the quotients must have
    no root there, so the multiplicities are exactly 2 and no other solution shares a
    coordinate). They are returned as they are, with multiplicity 0 (not determined here),
    unless ``outside`` drops their box.

    Returns one list per root, sorted by u, or None when the method does not apply (an
    unexplained multiple solution, or one at infinity, on the lines of m) or does not
    decide every box by ``prec_cap`` bits: then
    :func:`~minkowski_exact.algebra.systems.solve_2d` on the composed system decides (or
    raises the right error). ``num``, ``den`` and ``g`` belong to one ring whose
    variables include ``parameter`` (in ``num - x·den`` only).
    """
    family = _LineFamily(num, den, g, variables, parameter, m, prec_cap)
    tangent = tangent or [[] for _ in roots]
    if not family.keeps_degree:
        return None
    if any(not known for known in tangent) and family.multiple_on_lines:
        return None  # a multiple root that no tangent solution explains: never isolated
    domain = domain or {}
    out = []
    for r, known in zip(roots, tangent, strict=True):
        found = family.solve_at(r, known, domain, outside)
        if found is None:
            return None
        out.append(found)
    return out


class _LineFamily:
    """The system {num - x·den, g} with its two parametric eliminants S_u, S_v."""

    def __init__(self, num: fmpz_mpoly, den: fmpz_mpoly, g: fmpz_mpoly,
                 variables: tuple[str, str], parameter: str, m: fmpz_poly, prec_cap: int):
        self.num, self.den, self.g, self.m = num, den, g, m
        self.variables, self.parameter, self.prec_cap = variables, parameter, prec_cap
        names = num.context().names()
        x = num.context().gens()[names.index(parameter)]
        line = num - x * den
        self.system = SquareSystem([line, g], variables)
        u, v = variables
        self._parametric = {u: resultant(line, g, v), v: resultant(line, g, u)}
        # Coefficients in u (resp. v) of S_u (resp. S_v), as polynomials in x.
        self.eliminants = {name: _without_nonreal_factors(coefficients_in(s, parameter, name))
                           for name, s in self._parametric.items()}
        self.height = max(c.height_bits() for cs in self.eliminants.values() for c in cs)
        self.irrational = {}
        for name, other in ((u, v), (v, u)):
            # A rational `name` makes `other` a root of g(name, .) (of degree deg_other g,
            # nonzero: g has no factor in `name` alone), and r = num/den (den != 0 at a
            # solution) then as well.
            coefficients = coefficients_in(g, name, other)
            content = coefficients[0]
            for c in coefficients[1:]:
                content = content.gcd(c)
            self.irrational[name] = (content.degree() < 1
                                     and m.degree() > len(coefficients) - 1)

    @cached_property
    def keeps_degree(self) -> bool:
        """Whether S_u and S_v keep their degree on the lines x = root of m (m divides
        neither leading coefficient): no solution escapes to infinity there."""
        return all(cs[-1] % self.m != 0 for cs in self.eliminants.values())

    @cached_property
    def multiple_on_lines(self) -> bool:
        """Whether, on the line x = r of a linear m (r rational), S_u(r, .) or S_v(r, .)
        has a multiple root, complex ones included: a nonconstant gcd with its derivative,
        exactly (with :attr:`keeps_degree`, the degree does not drop there). Unless it is
        a known tangent solution, no precision isolates such a root: :meth:`solve_at`
        would climb to the precision cap for nothing (e.g. two solutions with the same
        u, (±1, ±1) on the circles' line x = 0). Not tried for m of higher degree: the
        discriminant in x takes seconds for large eliminants."""
        if self.m.degree() != 1 or any(len(cs) < 2 for cs in self.eliminants.values()):
            return False  # (no root at all on a constant eliminant: solve_at says so)
        r = fmpq(-self.m[0], self.m[1])
        for cs in self.eliminants.values():
            s = fmpq_poly([c(r) for c in cs])
            if s.gcd(s.derivative()).degree() > 0:
                return True
        return False

    def solve_at(self, r: RealAlgebraic, known: Sequence[dict[str, RealAlgebraic]],
                 domain: dict[str, tuple[fmpq | None, fmpq | None]],
                 outside: Callable[[arb, arb], bool] | None) -> list[Solution2D] | None:
        u, v = self.variables
        if any(len(cs) < 2 for cs in self.eliminants.values()):
            return []  # an eliminant is a nonzero constant on the line: no solution
        bits = 32
        while True:
            prec = 2 * bits + 64 + self.height
            if prec > self.prec_cap:
                return None
            # r far narrower than the boxes: the Krawczyk image, about as wide as the
            # spread that r's ball causes, then fits inside them.
            r.refine_bits(2 * bits + 32 + self.height // 2)
            with arb_prec(prec):
                r_ball = r.to_arb(prec)
                params = {self.parameter: r_ball}
                roots = {name: _real_roots(coefficients, r_ball, bits, prec, domain.get(name),
                                           [k[name] for k in known])
                         for name, coefficients in self.eliminants.items()}
                if None not in roots.values():
                    u_roots, v_roots = roots[u], roots[v]
                    assert u_roots is not None and v_roots is not None  # checked just above
                    accepted = []
                    for box_u, box_v in itertools.product(u_roots, v_roots):
                        box = {u: box_u, v: box_v}
                        if outside is not None and outside(*box_to_arb(box).values()):
                            continue
                        verdict = self.system.decide(box, params)
                        if verdict is None:
                            break
                        if verdict:
                            accepted.append(box)
                    else:
                        tangents = [self._known(k, bits) for k in known]
                        # Like the other boxes, tangent solutions of no interest are dropped
                        # (they were divided out all the same).
                        tangents = [t for t in tangents if outside is None
                                    or not outside(*box_to_arb(t.box).values())]
                        return sorted([*(self._solution(r, box) for box in accepted),
                                       *tangents], key=lambda s: s.box[u][0])
            bits *= 2

    def _known(self, values: dict[str, RealAlgebraic], bits: int) -> Solution2D:
        """A tangent solution as given, in a box of width about 2**-bits around it (the
        margins that :func:`_real_roots` checked)."""
        margin = fmpq(1, 2**bits)
        box = {name: (value.lo - margin, value.hi + margin) for name, value in values.items()}
        return Solution2D(values=dict(values), box=box, multiplicity=0)

    def _solution(self, r: RealAlgebraic, box: dict[str, tuple[fmpq, fmpq]]) -> Solution2D:
        shared = _FiberBox(self, r, box)
        values = {name: RealAlgebraic.implicit(_Coordinate(shared, name), *box[name])
                  for name in self.variables}
        return Solution2D(values=values, box=dict(box))

    @cached_property
    def _composed(self) -> fmpz_mpoly:
        """den^d · m(num/den): its eliminants vanish at the solutions on every line."""
        return homogeneous_composition([int(c) for c in self.m.coeffs()], self.num, self.den)

    def exact_eliminant(self, name: str) -> fmpz_poly:
        """The squarefree part of the composed system's eliminant in ``name``."""
        cache = self.__dict__.setdefault("_exact_eliminants", {})
        if name not in cache:
            other = self.variables[1 - self.variables.index(name)]
            eliminant = to_fmpz_poly(resultant(self._composed, self.g, other))
            if eliminant.is_zero():
                raise InternalConsistencyError("the composed fiber system is not 0-dimensional")
            cache[name] = squarefree_part(eliminant)
        return cache[name]


def _without_nonreal_factors(coefficients: list[fmpz_poly]) -> list[fmpz_poly]:
    """S = sum c_k(x) t^k (the coefficients c_k) divided by its irreducible factors in t
    alone that have no real root (exactly: FLINT's factoring, exact real root isolation).
    On every line x = r the quotient has the real roots of S, none lost, and S's degree
    less the same constant (its leading coefficient is S's over an integer).

    >>> # (1 + t²)² (t - x): the double roots ±i on every line go, the real root x stays
    >>> _without_nonreal_factors([fmpz_poly([0, -1]), fmpz_poly([1]), fmpz_poly([0, -2]),
    ...                           fmpz_poly([2]), fmpz_poly([0, -1]), fmpz_poly([1])])
    [(-1)*x, 1]
    """
    # S as a polynomial in x: coefficients d_j(t); the factors in t alone divide them all.
    top = max(c.degree() for c in coefficients)
    in_x = [fmpz_poly([c[j] for c in coefficients]) for j in range(top + 1)]
    common = functools.reduce(fmpz_poly.gcd, in_x)
    dropped = fmpz_poly([1])
    for factor, power in common.factor()[1]:
        if not real_roots(factor):
            dropped *= factor**power
    if dropped.degree() < 1:
        return coefficients
    quotients = [d // dropped for d in in_x]  # exact: ``dropped`` divides every d_j
    return [fmpz_poly([q[k] for q in quotients])
            for k in range(max(q.degree() for q in quotients) + 1)]


def _real_roots(coefficients: list[fmpz_poly], r_ball: arb, bits: int, prec: int,
                bounds: tuple[fmpq | None, fmpq | None] | None,
                double: Sequence[RealAlgebraic] = (),
                ) -> list[tuple[fmpq, fmpq]] | None:
    """Rational intervals, of width about 2**-bits, each holding exactly one real root of
    S = sum c_k(r) t^k (full degree) and no other root, for the real roots that are not
    certainly outside the closed ``bounds``, except the ``double`` ones: roots of
    multiplicity at least 2 that the caller knows (each counted once per entry). These
    are divided out; the quotient must have simple roots, none at a ``double`` one, and
    its roots' intervals widened by 2**-bits must miss them. None when this precision does
    not tell which roots are real or does not separate them as required."""
    poly = acb_poly([c(r_ball) for c in coefficients])
    margin = fmpq(1, 2**bits)
    known = []
    for value in double:
        value.refine_bits(2 * bits + 32)  # as r: the quotient's roots need the tolerance
        c = value.to_arb(prec)
        known.append(arb(value.lo - margin).union(arb(value.hi + margin)))
        for _ in range(2):  # (t - c)² divides S exactly; its ball division encloses S/(t - c)²
            poly, rest = divmod(poly, acb_poly([-c, 1]))
            if not all(e.contains(0) for e in rest.coeffs()):
                raise InternalConsistencyError("a tangent solution is not a double root")
    try:
        found = poly.roots(tol=arb(margin) / 16, maxprec=prec) if poly.degree() > 0 else []
    except ValueError:
        return None
    if any(z.overlaps(acb(c)) for z in found for c in known):
        return None  # the quotient may vanish at a known root: undecided here
    on_axis = [i for i, z in enumerate(found) if z.imag.contains(0)]
    out = []
    for i in on_axis:
        z = found[i]
        mirror = z.conjugate()
        if any(mirror.overlaps(w) for j, w in enumerate(found) if j != i):
            return None  # its conjugate may be another root: undecided here
        # The conjugate root lies in the mirror ball, which meets only this one: z is real.
        lo, hi = arb_to_fmpq_interval(z.real)
        lo, hi = lo - margin, hi + margin
        # Widened for the Krawczyk test; no other real root may enter (the balls off the
        # real axis hold none).
        widened = arb(lo).union(arb(hi))
        if (any(found[j].real.overlaps(widened) for j in on_axis if j != i)
                or any(c.overlaps(widened) for c in known)):
            return None
        low, high = bounds or (None, None)
        if (low is not None and hi < low) or (high is not None and lo > high):
            continue
        out.append((lo, hi))
    return out


class _FiberBox:
    """The Krawczyk-accepted box of one solution, narrowed on demand (shared by the two
    coordinates): every contraction K(X) ∩ X keeps the solution, for every x in the ball
    of r."""

    def __init__(self, family: _LineFamily, r: RealAlgebraic,
                 box: dict[str, tuple[fmpq, fmpq]]):
        self.family, self.r, self.box = family, r, dict(box)

    def narrow(self, name: str, width: fmpq) -> tuple[fmpq, fmpq] | None:
        family = self.family
        bits = max(32, int(width.q).bit_length() - int(width.p).bit_length() + 8)
        prec = 2 * bits + 64 + family.height
        steps = 0
        while self.box[name][1] - self.box[name][0] > width:
            if prec > family.prec_cap:
                return None  # the caller then asks for the exact polynomial
            self.r.refine_bits(bits + family.height // 2)
            with arb_prec(prec):
                balls = box_to_arb(self.box)
                image = family.system.krawczyk_image(
                    balls, {family.parameter: self.r.to_arb(prec)})
            before = self.box[name][1] - self.box[name][0]
            if image is not None:
                new = {}
                for n, (lo, hi) in self.box.items():
                    k_lo, k_hi = arb_to_fmpq_interval(image[n])
                    new[n] = (max(lo, k_lo), min(hi, k_hi))
                    if new[n][0] > new[n][1]:
                        raise InternalConsistencyError("a Krawczyk image left its box")
                self.box = new
            steps += 1
            if image is None or (self.box[name][1] - self.box[name][0]) * 2 > before \
                    or steps > _NARROW_STEPS:
                bits, prec, steps = 2 * bits, 2 * prec, 0
        return self.box[name]


class _Coordinate:
    """One coordinate of a :class:`_FiberBox` solution, as an ImplicitSource."""

    def __init__(self, shared: _FiberBox, name: str):
        self.shared, self.name = shared, name
        self.irrational = shared.family.irrational[name]

    def narrow(self, width: fmpq) -> tuple[fmpq, fmpq] | None:
        """About width/2 wide, as exact refinement gives: a Krawczyk step overshoots by
        many bits, and callers size their boxes and precision on the width they asked
        for (a box far narrower than its working precision decides nothing)."""
        tight = self.shared.narrow(self.name, width)
        if tight is None:
            return None
        lo, hi = tight
        pad = (width / 2 - (hi - lo)) / 2
        return (lo - pad, hi + pad) if pad > 0 else (lo, hi)

    def exact(self) -> tuple[fmpz_poly, fmpq, fmpq]:
        """The eliminant's squarefree part P and an interval on which P' excludes 0 and
        P changes sign (so it holds exactly one root of P: this number)."""
        poly = self.shared.family.exact_eliminant(self.name)
        slope = poly.derivative()
        lo, hi = self.shared.box[self.name]
        width = hi - lo
        while True:
            narrowed = self.shared.narrow(self.name, width)
            if narrowed is None:
                raise PrecisionCapError("a certified solution cannot be narrowed enough to "
                                        "tell its exact polynomial within the precision cap")
            lo, hi = narrowed
            s_lo, s_hi = sign_at_rational(poly, lo), sign_at_rational(poly, hi)
            bits = poly.height_bits() + 64 + int(width.q).bit_length()
            with arb_prec(bits):
                monotone = not slope(arb(lo).union(arb(hi))).contains(0)
            if monotone and s_lo * s_hi <= 0:
                if s_lo == 0 or s_hi == 0:
                    end = lo if s_lo == 0 else hi
                    return poly, end, end
                return poly, lo, hi
            width = (hi - lo) / 4
