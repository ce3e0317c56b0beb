"""The proof that two points of Γ on one candidate line are the same point of the plane.

Two fiber points on a line x = r with overlapping y enclosures are proved equal by a
Krawczyk test on the 4-unknown system f(u1, v1) = f(u2, v2), J(u1, v1) = J(u2, v2) = 0:
its unique solution in the product box maps to a singular point of F, whose x is a root
of D inside the isolating interval of the line, so it is that line, and the two preimages
are the fiber points. Points told apart by their y balls need no system.

>>> from minkowski_exact.curves import Curve
>>> from minkowski_exact.convolution import MinkowskiSum
>>> pieces = Pieces(Curve.circle(1), Curve.circle(fmpq(1, 2)), MinkowskiSum())
>>> from minkowski_exact.envelope.window import SweepWindow
>>> proof = Coincidence(LocalGeometry(pieces), SweepWindow((fmpq(-3), fmpq(3), fmpq(-3), fmpq(3))))
>>> proof.groups([], RealAlgebraic.from_rational(fmpq(0)), SortedRoots([]))
[]
"""

from __future__ import annotations

from flint import arb, fmpq, fmpq_mat, fmpz, fmpz_mpoly

from ..algebra.krawczyk import box_to_arb, krawczyk_unique
from ..algebra.polys import (
    arb_prec,
    eval_mpoly_arb,
    eval_mpoly_rational,
    mpoly_ring,
    substitute,
)
from ..algebra.precision import START_BITS, precision_ladder
from ..algebra.real_algebraic import RealAlgebraic
from ..errors import NonGenericError
from ..limits import check_deadline
from .geometry import LocalGeometry
from .pieces import Pieces, end_value, is_end_copy
from .records import Preimage
from .solving import SortedRoots, unique_hit
from .window import SweepWindow

__all__ = ["Coincidence"]


_PAIR_RING = mpoly_ring(("u1", "v1", "u2", "v2"))


class Coincidence:
    """Partitions the points of Γ found on one vertical line into points of the plane."""

    def __init__(self, geometry: LocalGeometry, window: SweepWindow) -> None:
        self.geometry = geometry
        self.pieces: Pieces = geometry.pieces
        self.window = window
        self.prec_cap = geometry.prec_cap

    def groups(self, pres: list[Preimage], line: RealAlgebraic,
               all_roots: SortedRoots) -> list[list[Preimage]]:
        """Partition the fiber points of one line into points of the plane (exactly)."""
        # (known rational: asking would factor the pairs' polynomials, and the
        # partition's exact tests back the shortcut up)
        if not all(p.u.known_rational() is not None and p.v.known_rational() is not None
                   for p in pres):
            return self._partition(pres, line, all_roots)
        # Every point exact (straight pieces on a rational line, the whole fiber of a
        # polygon sum): only pairs at one point of the plane can be one point, so each
        # such bucket is partitioned alone, as the general loop would (it compares an
        # exact point only with the groups at its own point).
        at_point: dict[tuple[fmpz, fmpz, fmpz, fmpz], list[Preimage]] = {}
        for p in pres:
            x, y = self._rational_point(p)
            at_point.setdefault((x.p, x.q, y.p, y.q), []).append(p)
        return [group for bucket in at_point.values()
                for group in (self._partition(bucket, line, all_roots)
                              if len(bucket) > 1 else [bucket])]

    def _partition(self, pres: list[Preimage], line: RealAlgebraic,
                   all_roots: SortedRoots) -> list[list[Preimage]]:
        """The partition, pair by pair: each joins the first group it is proved to share
        a point with, or starts one. Two pairs at one point have y balls that meet (both
        hold its y), so a group is only tried when the ball of its first pair meets the
        new pair's (each ball made once, at the ladder's first precision: a ball made
        before a refinement still holds the value). A line has ~10 points; testing each
        against every group first, the exact tests and the balls' upkeep were a sixth of
        an offset with reflex corners."""
        groups: list[list[Preimage]] = []
        firsts: list[arb] = []
        # Pairs with rational parameters (straight pieces) have exact points: two of
        # them at different points are told apart at once, without the pair tests (an
        # exact point is only compared with the groups of its own point and those
        # without one).
        inexact: list[int] = []
        at_point: dict[tuple[fmpz, fmpz, fmpz, fmpz], list[int]] = {}
        for p in pres:
            y = self.geometry.point_ball(p, START_BITS)[1]
            point = (self._rational_point(p) if p.u.known_rational() is not None
                     and p.v.known_rational() is not None else None)
            home = None
            # keyed by numerators and denominators (an fmpq hashes as a Fraction: slow)
            where = None if point is None else (point[0].p, point[0].q, point[1].p, point[1].q)
            candidates = (range(len(groups)) if where is None
                          else sorted([*inexact, *at_point.get(where, [])]))
            for k in candidates:
                group = groups[k]
                if not firsts[k].overlaps(y):
                    continue  # two points of the plane: every test below says so
                if self.pieces.same_pair(group[0], p):
                    home = group
                    break
                same = self._decided_exactly(group[0], p, line)
                if same is None:
                    same = self._same_by_balls(group[0], p, line, all_roots)
                if same:
                    home = group
                    break
            if home is None:
                (inexact if where is None else at_point.setdefault(where, [])).append(
                    len(groups))
                groups.append([p])
                firsts.append(y)
            else:
                home.append(p)
        return groups

    def _decided_exactly(self, p: Preimage, q: Preimage, line: RealAlgebraic) -> bool | None:
        """Two fiber points on merged straight copies, or with rational parameters only,
        are compared exactly; None for the others."""
        check_deadline()
        if self.pieces.collinear(p, q):  # one non-vertical line: one point at one x
            return True
        # Implicit numbers last: asking one whether it is rational makes it exact (an
        # edge's crossing with the line), and a known irrational one decides first.
        values = sorted((p.u, p.v, q.u, q.v), key=lambda value: value.is_implicit)
        if all(value.is_rational() for value in values):
            return self._same_rational_point(p, q, line)
        return None

    def _same_by_balls(self, p: Preimage, q: Preimage, line: RealAlgebraic,
                       all_roots: SortedRoots) -> bool:
        """Two fiber points told apart by their y balls, or proved one point by the
        Krawczyk test of the pair system, up the precision ladder."""
        system = None
        for bits in precision_ladder(self.prec_cap):
            _, yp = self.geometry.point_ball(p, bits)
            _, yq = self.geometry.point_ball(q, bits)
            if not yp.overlaps(yq):
                return False
            if system is None:  # built only for points not told apart by their y
                system, fixed = self._pair_system(p, q)
                unknowns = [name for name in ("u1", "v1", "u2", "v2") if name not in fixed]
            _separate_charts(p, q)
            box = {"u1": _interval(p.u, p.box["u"], bits),
                   "v1": _interval(p.v, p.box["v"], bits),
                   "u2": _interval(q.u, q.box["u"], bits),
                   "v2": _interval(q.v, q.box["v"], bits)}
            box.update({name: (value, value) for name, value in fixed.items()})
            if self._x_stays_on_line(p, box, line, all_roots, bits) and krawczyk_unique(
                system, unknowns, {name: box[name] for name in unknowns}, bits + 64
            ):
                return True
        raise NonGenericError(
            "two branches of the envelope touch without crossing (tangential self-contact) "
            f"near x ≈ {float(line):.6g}"
        )

    def _same_rational_point(self, p: Preimage, q: Preimage, line: RealAlgebraic) -> bool:
        """Two fiber points whose parameters are all rational (straight pieces with
        rational directions give them): their points compared exactly, and a common
        point accepted if the pair system is regular there, exactly (the branches
        cross), as the Krawczyk test would demand, or if a piece ends there
        (:meth:`_a_piece_ends`). Exact points need no box, which a rational root's
        isolating interval (a single point) could not give."""
        if self._rational_point(p) != self._rational_point(q):
            return False
        if self._regular_at(p, q) or self._a_piece_ends(p, q):
            return True
        raise NonGenericError(
            "two branches of the envelope touch without crossing (tangential self-contact) "
            f"or run over each other near x ≈ {float(line):.6g}"
        )

    def _a_piece_ends(self, p: Preimage, q: Preimage) -> bool:
        """Whether one of two pairs at one exact point is the end of its piece's range.

        Such a point is an end event of Γ (a piece ends there, on an end copy or
        another piece), not the tangential self-contact of two branches through it that
        the paper's genericity excludes; the branches meeting there may share a tangent
        (offsets of two parallel edges 2r apart meeting end to end, an edge's offset
        ending on a corner's copy). Every pair there has an exact point, and the sweep
        orders the branches leaving it to one side exactly, by slope and then curvature
        (:meth:`LocalGeometry.exact_jet`), refusing two that share both (an overlap)."""
        return any(self.geometry.range_end_side(pre) is not None for pre in (p, q))

    def _regular_at(self, p: Preimage, q: Preimage) -> bool:
        """Whether the pair system of two pairs with rational parameters at one point is
        regular there (its Jacobian, exactly). For two straight pieces o + w·d (end
        copies, with constant denominators) the system is o₁ + w₁·d₁ = o₂ + w₂·d₂, whose
        Jacobian is (d₁, −d₂) up to a non-zero factor: regular iff d₁ × d₂ ≠ 0."""
        first, second = (self.geometry.straight(pre.chart_a, pre.chart_b) for pre in (p, q))
        if first is not None and second is not None:
            (ax, ay), (bx, by) = first.direction, second.direction
            return ax * by - ay * bx != 0
        system, fixed = self._pair_system(p, q)
        values = {"u1": p.u, "v1": p.v, "u2": q.u, "v2": q.v}
        at = {name: _rational(value) for name, value in values.items()}
        unknowns = [name for name in values if name not in fixed]
        jacobian = fmpq_mat([[eval_mpoly_rational(e.derivative(name), at) for name in unknowns]
                             for e in system])
        return jacobian.det() != 0

    def _rational_point(self, pre: Preimage) -> tuple[fmpq, fmpq]:
        """f(u, v) exactly, for rational u and v (a straight piece's from its closed
        form)."""
        exact = self.geometry.exact_point(pre)
        if exact is not None:
            return exact
        at = {"u": _rational(pre.u), "v": _rational(pre.v)}
        nx, ny, den = (eval_mpoly_rational(e, at) for e in self.pieces.map(pre.chart_a,
                                                                            pre.chart_b))
        return nx / den, ny / den

    def _x_stays_on_line(self, p: Preimage, box: dict[str, tuple[fmpq, fmpq]],
                         line: RealAlgebraic, all_roots: SortedRoots,
                         bits: int) -> bool:
        """Whether x over the (u1, v1) part of ``box`` can only be the root ``line`` of D:
        its ball meets no other isolating interval of the roots of D in the window."""
        nx, _, den = self.pieces.map(p.chart_a, p.chart_b)
        with arb_prec(bits + 64):
            b = box_to_arb(box)
            vals = {"u": b["u1"], "v": b["v1"]}
            xb = eval_mpoly_arb(nx, vals) / eval_mpoly_arb(den, vals)
        xmin, xmax = self.window.x_range
        if not (xb > arb(xmin) and xb < arb(xmax)):
            return False
        return unique_hit(xb, all_roots, bits) is line

    def _pair_system(self, p: Preimage, q: Preimage
                     ) -> tuple[list[fmpz_mpoly], dict[str, fmpq]]:
        """f(u1, v1) = f(u2, v2) with each pair on its piece's curve. A pair on an end
        copy has its fixed parameter substituted exactly (and its equation u = end
        dropped), so that the Krawczyk box keeps comparable widths; returns the system
        and the fixed values by name."""
        nx1, ny1, d1 = (_rename(e, "u1", "v1") for e in self.pieces.map(p.chart_a, p.chart_b))
        nx2, ny2, d2 = (_rename(e, "u2", "v2") for e in self.pieces.map(q.chart_a, q.chart_b))
        system = [nx1 * d2 - nx2 * d1, ny1 * d2 - ny2 * d1]
        fixed: dict[str, fmpq] = {}
        for pre, u_name, v_name in ((p, "u1", "v1"), (q, "u2", "v2")):
            if is_end_copy(pre.chart_a, pre.chart_b):
                name, chart = (u_name, pre.chart_a) if pre.chart_a.end else (v_name, pre.chart_b)
                fixed[name] = end_value(chart)
            else:
                jac = self.pieces.jacobian(pre.chart_a, pre.chart_b)
                system.append(_rename(jac, u_name, v_name))
        for name, value in fixed.items():
            system = [substitute(e, name, value) for e in system]
        return system, fixed


def _separate_charts(p: Preimage, q: Preimage) -> None:
    """Refine an at-infinity parameter until its t-range is disjoint from the other
    chart's bounded interval, so that the two preimages are distinct parameter points."""
    for a, b, name in ((p.chart_a, q.chart_a, "u"), (p.chart_b, q.chart_b, "v")):
        if a.at_infinity != b.at_infinity:
            fin, inf_ = (p, q) if b.at_infinity else (q, p)
            val_fin = getattr(fin, name)
            bound = max(abs(val_fin.lo), abs(val_fin.hi)) + 1
            getattr(inf_, name).refine(fmpq(1) / (2 * bound))


def _rename(p: fmpz_mpoly, u_name: str, v_name: str) -> fmpz_mpoly:
    """p(u, v) of the main ring as a polynomial of the pair ring in (u_name, v_name)."""
    names = _PAIR_RING.names()
    iu, iv = names.index(u_name), names.index(v_name)
    out = {}
    for monom, c in p.to_dict().items():
        exps = [0, 0, 0, 0]
        exps[iu], exps[iv] = monom[2], monom[3]
        out[tuple(exps)] = c
    return _PAIR_RING.from_dict(out)


def _rational(value: RealAlgebraic) -> fmpq:
    """A number known to be rational, as an fmpq."""
    q = value.as_rational()
    assert q is not None, "rational parameters only"
    return q


def _interval(value: RealAlgebraic, isolating: tuple[fmpq, fmpq],
              bits: int) -> tuple[fmpq, fmpq]:
    """The current interval of ``value``, widened inside ``isolating`` to a width of about
    2^-bits when it is narrower: a rational value is a point, and an irrational one may
    carry a far finer refinement from earlier steps; a box much narrower than the working
    precision (or much narrower in one unknown than in the others) defeats the Krawczyk
    test. Inside the isolating box the pair stays the only solution of its own system."""
    lo, hi = value.lo, value.hi
    target = fmpq(1, 2**bits)
    if hi - lo >= target:
        return lo, hi
    a, b = isolating
    margin = min((lo - a) / 2, (b - hi) / 2, (target - (hi - lo)) / 2)
    return lo - margin, hi + margin
