"""The local characteristic points of Γ (paper §5, Definitions 2-5), each from one pair.

* ``turning_horizontal`` / ``turning_vertical``: n·alpha'(u) = n·beta'(v) = 0 (Lemma 7);
* ``cusp``: k(u) + k(v) = 0 with k(u) != 0 (Definition 3 (ii));
* ``inflection``: a curvature vector vanishes at a J = 0 pair (Definition 3 (i));
* ``border``: Γ meets a side of the window;
* ``endpoint``: an arc of J = 0 reaches a range end (paper eq. (4)), and the ends of the
  end copies.

Self-intersections need two pairs; they come from the fibers of the candidate lines
(:mod:`.fibers`).

>>> from flint import fmpq
>>> from minkowski_exact.curves import Curve
>>> from minkowski_exact.convolution import MinkowskiSum
>>> pieces = Pieces(Curve.circle(1), Curve.circle(fmpq(1, 2)), MinkowskiSum())
>>> from minkowski_exact.envelope.window import SweepWindow
>>> window = SweepWindow((fmpq(-3), fmpq(3), fmpq(-3), fmpq(3)))
>>> solver = PieceSolver(LocalGeometry(pieces), window)
>>> sorted(p.kind for p in LocalSearch(solver).points.found)[:2]
['turning_horizontal', 'turning_horizontal']
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from functools import cached_property

from flint import fmpz_mpoly

from ..algebra.polys import irreducible_factors, mpoly_ring, squarefree_part, to_fmpz_poly
from ..algebra.real_algebraic import RealAlgebraic, real_roots
from ..convolution import RING_NAMES, Chart, Normal
from ..errors import NonGenericError, WindowError
from ..frame import Rotation
from .geometry import LocalGeometry
from .pieces import Pieces, end_value, has_bounded_range, is_end_copy
from .records import FoundPoint, Preimage
from .solving import PieceSolver
from .window import SIDES

__all__ = ["CriticalPair", "LocalPoints", "LocalSearch"]

_U, _V = mpoly_ring(RING_NAMES).gens()[2:]


@dataclass
class CriticalPair:
    """A turning or cusp pair of a piece, in the window or not (``kind`` is
    ``turning_horizontal``, ``turning_vertical`` or ``cusp``)."""

    kind: str
    pair: Preimage

    @property
    def vertical(self) -> bool:
        """Whether x restricted to the piece's curve is critical here (a cusp or a
        vertical turning point: a tangent of a vertical line)."""
        return self.kind in ("cusp", "turning_vertical")


@dataclass
class LocalPoints:
    """The points found in the window, and every turning/cusp pair found on the way."""

    found: list[FoundPoint]
    critical: list[CriticalPair]


class LocalSearch:
    """The characteristic points of each piece that one generating pair determines."""

    def __init__(self, solver: PieceSolver,
                 progress: Callable[[str], None] = lambda message: None) -> None:
        self.solver = solver
        self.pieces: Pieces = solver.pieces
        self.geometry: LocalGeometry = solver.geometry
        self.progress = progress

    @cached_property
    def points(self) -> LocalPoints:
        """Turning points, cusps, inflections, border points and endpoints in the window,
        with every turning/cusp pair found, in the window or not."""
        found: list[FoundPoint] = []
        critical: list[CriticalPair] = []
        conv = self.pieces.convolution
        solver = self.solver
        for ca, cb in self.pieces.pieces:
            jac = self.pieces.jacobian(ca, cb)
            found.extend(self._border_points(ca, cb, jac))
            copy = is_end_copy(ca, cb)
            self.progress(f"end copy ({ca.label}, {cb.label})" if copy
                          else f"turning points and cusps ({ca.label}, {cb.label})")
            for kind, normal in (("turning_horizontal", "y"), ("turning_vertical", "x")):
                for pre in self._turning_pairs_of(ca, cb, jac, normal):
                    critical.append(CriticalPair(kind, pre))
                    if solver.in_window(pre):
                        found.append(FoundPoint(kind, [pre]))
            if copy:
                continue
            found.extend(self._endpoints(ca, cb, jac))
            for pre in self.cusp_pairs(ca, cb):
                critical.append(CriticalPair("cusp", pre))
                if solver.in_window(pre):
                    found.append(FoundPoint("cusp", [pre]))
            za, zb = conv.zero_curvature(ca, "u"), conv.zero_curvature(cb, "v")
            for curv in (za, zb):
                if curv.is_constant():
                    continue
                for pre in solver.solve(squarefree_part(curv), jac, ca, cb):
                    if solver.in_window(pre):
                        found.append(FoundPoint("inflection", [pre]))
        found.extend(self._copy_ends())
        return LocalPoints(self._bounding(found), critical)

    def turning_points(self, axes: Rotation) -> list[FoundPoint]:
        """The turning points in the window relative to the user's axes, seen from a sweep
        frame turned by ``axes`` (:mod:`minkowski_exact.frame`): Γ's tangent is normal to
        the user's y-axis (``turning_horizontal``) or x-axis. A straight piece parallel to
        that axis gives a whole segment of such points, none of them isolated: none.

        >>> from flint import fmpq
        >>> from minkowski_exact.convolution import MinkowskiSum
        >>> from minkowski_exact.curves import Curve
        >>> from minkowski_exact.frame import IDENTITY, ROTATIONS
        >>> ellipse = ROTATIONS[1].turn_curve(Curve.ellipse(2, 1))  # x = 2(1 - t²)/(1 + t²)
        >>> tube = Pieces(ellipse, Curve.circle(fmpq(1, 4)), MinkowskiSum())
        >>> from minkowski_exact.envelope.window import SweepWindow
        >>> window = SweepWindow((fmpq(-3), fmpq(3), fmpq(-3), fmpq(3)))
        >>> search = LocalSearch(PieceSolver(LocalGeometry(tube), window))
        >>> def vertical_at(axes):  # the ellipse's parameters of the vertical tangents
        ...     return {str(p.preimages[0].u.as_rational()) for p in
        ...             search.turning_points(axes) if p.kind == "turning_vertical"}
        >>> vertical_at(IDENTITY), vertical_at(ROTATIONS[1])  # the sweep's axes, the user's
        ({'None'}, {'0'})
        """
        found: list[FoundPoint] = []
        for ca, cb in self.pieces.pieces:
            jac = self.pieces.jacobian(ca, cb)
            for kind, axis in (("turning_horizontal", "y"), ("turning_vertical", "x")):
                found += [FoundPoint(kind, [pre])
                          for pre in self._turning_pairs_of(ca, cb, jac, axes.normal(axis))
                          if self.solver.in_window(pre)]
        return self._bounding(found)

    def _bounding(self, found: list[FoundPoint]) -> list[FoundPoint]:
        """The points whose pairs can bound a filled sum (all of them without region
        sides; :meth:`LocalGeometry.can_bound_filled_sum`). ``critical`` keeps every
        pair: the fiber systems need them as known solutions."""
        keep = self.geometry.can_bound_filled_sum
        return [f for f in found if all(keep(p) for p in f.preimages)]

    def _turning_pairs_of(self, ca: Chart, cb: Chart, jac: fmpz_mpoly,
                          normal: Normal) -> list[Preimage]:
        """The turning pairs of a main piece or of an end copy."""
        if is_end_copy(ca, cb):
            return self._copy_turning_pairs(ca, cb, jac, normal)
        return self.turning_pairs(ca, cb, normal)

    def turning_pairs(self, ca: Chart, cb: Chart, normal: Normal,
                      in_window_only: bool = True) -> list[Preimage]:
        """The pairs of a piece where Γ's tangent is horizontal (``normal`` "y") or
        vertical ("x") or normal to a direction (p, q): both curves' tangents are,
        univariate conditions whose squarefree parts have the same zeros, and simple ones
        (t**4 gives a triple root otherwise). A straight piece along the normal's
        perpendicular (a condition that vanishes identically) has none isolated."""
        fa, fb = (squarefree_part(p) for p in self.pieces.convolution.turning(ca, cb, normal))
        if fa.is_zero() or fb.is_zero() or fa.is_constant() or fb.is_constant():
            return []  # (a non-zero constant: a segment's tangent is never along it)
        return self.solver.solve(fa, fb, ca, cb, in_window_only=in_window_only)

    def cusp_pairs(self, ca: Chart, cb: Chart, in_window_only: bool = True) -> list[Preimage]:
        """The cusp pairs of a piece: k(u) + k(v) = 0 with k(u) != 0 (k(u) = k(v) = 0 is
        case (i), an inflection). A straight piece (k = 0 throughout) leaves k(u) + k(v) =
        k(v): zero only with k(v) = 0, case (i), so such a pair has no cusps."""
        za = self.pieces.convolution.zero_curvature(ca, "u")
        zb = self.pieces.convolution.zero_curvature(cb, "v")
        if za.is_zero() or zb.is_zero():
            return []
        return [pre for pre in self.solver.solve(*self._cusp_system(ca, cb), ca, cb,
                                                 in_window_only=in_window_only)
                if _nonzero_at(za, pre.u)]

    def _cusp_system(self, ca: Chart, cb: Chart) -> tuple[fmpz_mpoly, fmpz_mpoly]:
        """The curvature-sum system, refused with the reason when its two equations share
        a curve (k(u) + k(v) = 0 on a whole arc: e.g. two equal circles, paper Example 2,
        whose inner envelope collapses to a point)."""
        kx, ky = self.pieces.convolution.curvature_sum(ca, cb)
        common = kx.gcd(ky)
        if any(sum(1 for d in f.degrees()[2:] if d > 0) == 2
               for f, _ in ([] if common.is_constant() else irreducible_factors(common))):
            raise NonGenericError(
                "the curvatures cancel, k(u) + k(v) = 0, along a whole curve of pairs (e.g. "
                "two equal circles, paper Example 2: the inner envelope collapses to a "
                "point)"
            )
        return kx, ky

    def _copy_turning_pairs(self, ca: Chart, cb: Chart, jac: fmpz_mpoly,
                            normal: Normal) -> list[Preimage]:
        """Turning pairs of an end copy: the moving curve's tangent is normal to ``normal``
        (the copy is a translated, or for products a scaled and rotated, copy of a regular
        curve, so it has no cusps; its inflections are not characteristic)."""
        if (cb if ca.end else ca).curve.is_affine:
            return []  # a segment's copy: a constant tangent, never or always along it
        fu, fv = self.pieces.convolution.turning(ca, cb, normal)
        moving = squarefree_part(fv if ca.end else fu)
        if moving.is_zero() or moving.is_constant():
            return []  # (a non-zero constant: a segment's tangent is never along it)
        chart, var = (cb, "v") if ca.end else (ca, "u")
        alone = all(d == 0 for name, d in zip(RING_NAMES, moving.degrees(), strict=True)
                    if name != var)  # (a product's copy turns with both parameters)
        if (alone and has_bounded_range(chart)
                and not real_roots(to_fmpz_poly(moving), chart.lo, chart.hi)):
            # No turning parameter in the copy's range (a corner's fan mostly has none):
            # the system has no solution there, as the solver would find (exact bounds).
            return []
        return self.solver.solve(moving, jac, ca, cb)

    def _endpoints(self, ca: Chart, cb: Chart, jac: fmpz_mpoly) -> Iterator[FoundPoint]:
        """Where an arc of J = 0 reaches the end of a bounded parameter range: Γ ends
        there, tangent to the end copy through the same parameter pair (kind
        ``endpoint``; the record holds the pair on both pieces)."""
        for chart, var in ((ca, _U), (cb, _V)):
            if not has_bounded_range(chart):
                continue
            for end in chart.rational_ends():
                end_chart = self.pieces.copy_at.get((id(chart.curve), end))
                line = var * int(end.q) - int(end.p)
                for pre in self.solver.solve(line, jac, ca, cb):
                    if not self.solver.in_window(pre):
                        continue
                    if end_chart is None:
                        yield FoundPoint("endpoint", [pre])  # a joint: Γ goes on
                        continue
                    # On the copy the fixed parameter is the copy's own (at a corner: the
                    # end of the previous piece, the same point as this start).
                    fixed = RealAlgebraic.from_rational(end_value(end_chart))
                    twin = (Preimage(end_chart, cb, fixed, pre.v, dict(pre.box)) if var == _U
                            else Preimage(ca, end_chart, pre.u, fixed, dict(pre.box)))
                    yield FoundPoint("endpoint", [pre, twin])

    def _copy_ends(self) -> Iterator[FoundPoint]:
        """The ends of the end copies themselves (kind ``endpoint``): an end copy of one
        curve over a bounded piece of the other stops at that piece's ends, where it
        meets another end copy (two arcs) or goes on over the next piece (a joint)."""
        for fixed_a in (True, False):
            for ca, cb in self.pieces.end_copies:
                if ca.end != fixed_a:
                    continue
                moving = cb if fixed_a else ca
                if moving.end or not has_bounded_range(moving):
                    continue
                assert moving.lo is not None and moving.hi is not None
                fixed = RealAlgebraic.from_rational(end_value(ca if fixed_a else cb))
                for end in (moving.lo, moving.hi):
                    value = (end if isinstance(end, RealAlgebraic)
                             else RealAlgebraic.from_rational(end))
                    u, v = (fixed, value) if fixed_a else (value, fixed)
                    box = {"u": (u.lo - 1, u.lo + 1), "v": (v.lo - 1, v.lo + 1)}
                    pre = Preimage(ca, cb, u, v, box)
                    if self.solver.in_window(pre):
                        yield FoundPoint("endpoint", [pre])

    def _border_points(self, ca: Chart, cb: Chart, jac: fmpz_mpoly) -> Iterator[FoundPoint]:
        """Where Γ meets a side of the window (a transversal crossing, or WindowError).
        A side whose half-plane holds the piece's envelope boxes strictly has none (the
        default window holds every bounded sum with a margin): not solved."""
        window, boxes = self.solver.window, self.pieces.envelope_boxes(ca, cb)
        sides = [side for side in SIDES if boxes is None
                 or not all(window.clear_of_side(side, b) for b in boxes)]
        if not sides:
            return  # (before the map: a polygon sum's many pieces need none)
        nx, ny, den = self.pieces.map(ca, cb)
        for side in sides:
            eq = window.side_equation(side, nx, ny, den)
            try:
                pres = self.solver.solve(eq, jac, ca, cb)
            except NonGenericError as exc:
                # A multiple solution on a side line: the side touches Γ (or passes
                # through a cusp or a turning point): the window is the problem.
                raise WindowError(
                    f"the {side} side of the window touches the envelope (tangent, or through "
                    "a cusp or turning point); move the window slightly"
                ) from exc
            for pre in pres:
                pre.side = side
                exact = "x" if side in ("left", "right") else "y"
                if self.solver.in_window(pre, exact_side=exact):
                    yield FoundPoint("border", [pre])


def _nonzero_at(p: fmpz_mpoly, value: RealAlgebraic) -> bool:
    """Whether a polynomial in u alone is nonzero at an exact real algebraic number."""
    if p.is_constant():
        return not p.is_zero()
    return value.sign_at(to_fmpz_poly(p)) != 0


