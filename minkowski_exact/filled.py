"""The sum of two filled shapes: A ⊕ B = {a + b : a ∈ A, b ∈ B} for the regions A, B that
the contours of two shapes bound (issue 19), face by face of the curve sum's arrangement.

A boundary point a + b of A ⊕ B has a on ∂A and b on ∂B, so ∂(A ⊕ B) lies in ∂A ⊕ ∂B,
whose envelope Γ is the curve sum's: every face of its arrangement is inside A ⊕ B or
outside it as a whole. A face of non-zero degree lies in ∂A ⊕ ∂B ⊂ A ⊕ B. At the sample z
of a face of degree 0 no pair (u, v) gives α(u) + β(v) = z, so z − ∂B misses ∂A: each
contour of A lies wholly inside or outside z − B, and each contour of z − B wholly inside or
outside A. Then A ∩ (z − B) is empty unless one of those contours lies in the other region
(otherwise A ∩ (z − B) would have no boundary point: a bounded set open and closed in the
plane). So one exact test per contour decides the face: z ∈ A ⊕ B iff a point p of a
contour of A has z − p ∈ B, or a point q of a contour of B has z − q ∈ A.

Whether a point is in a shape is its winding number under the fill rule
(:mod:`minkowski_exact.regions`).

>>> from minkowski_exact.analysis import minkowski_sum
>>> s = minkowski_sum("cos(t), sin(t)", "cos(t)/2, sin(t)/2", filled=True)
>>> [s.in_region(z) for z in ((0, 0), ("7/5", 0), (2, 0))]  # a disk of radius 3/2
[True, True, False]
"""

from __future__ import annotations

from collections.abc import Sequence

from flint import fmpq

from .convolution import Convolution, MinkowskiSum
from .curves import Curve, Operand, PiecewiseCurve, arc_ends, contours, curve_pieces, to_fmpq
from .degree import Degrees, Membership, degree_at, is_covered
from .envelope import Envelope
from .errors import InputError, UnsupportedError
from .regions import FILL_RULES, is_inside, winding_number

__all__ = ["FilledSum", "check_filled"]

def check_filled(a: Operand, b: Operand, convolution: Convolution, rule: str, *,
                 stroke: bool = False) -> None:
    """Refuse what a sum of filled shapes cannot be: a product, an unknown fill rule, an
    open contour (checked before any computation; with ``stroke`` only the second shape,
    the pen, is filled: the first is a path, open or closed).

    >>> check_filled(Curve.circle(), Curve.circle(2), MinkowskiSum(), "winding")
    Traceback (most recent call last):
    ...
    minkowski_exact.errors.InputError: the fill rule is one of nonzero, evenodd, got 'winding'
    """
    if not isinstance(convolution, MinkowskiSum):
        raise UnsupportedError("filled shapes are summed, not multiplied (Minkowski sums "
                               "only)")
    if rule not in FILL_RULES:
        raise InputError(f"the fill rule is one of {', '.join(FILL_RULES)}, got {rule!r}")
    for name, operand in (("first", a), ("second", b))[stroke:]:
        for k, contour in enumerate(contours(operand)):
            if not _is_closed(contour):
                raise InputError(f"contour {k + 1} of the {name} shape is open: a filled "
                                 "shape is bounded by closed contours")


def _is_closed(contour: Curve | PiecewiseCurve) -> bool:
    if isinstance(contour, PiecewiseCurve):
        return contour.is_closed
    assert contour.domain is not None  # set by Curve.__post_init__
    if contour.domain.kind == "arc":
        lo, hi = arc_ends(contour)
        return contour.point(lo) == contour.point(hi)
    return contour.domain.kind == "closed"


def _point_on(contour: Curve | PiecewiseCurve) -> tuple[fmpq, fmpq]:
    """A rational point of a contour: its first piece's start (or t = 0)."""
    piece = curve_pieces(contour)[0]
    assert piece.domain is not None  # set by Curve.__post_init__
    start = piece.domain.bounds[0] if piece.domain.bounds else fmpq(0)
    return piece.point(start)


class FilledSum:
    """The sum of the filled shapes of an envelope's two operands: which points and which
    faces of the curve sum's arrangement are in it (see the module docstring); ``rule`` is
    one of :data:`~minkowski_exact.regions.FILL_RULES` for both shapes.

    >>> from minkowski_exact.analysis import minkowski_sum
    >>> ring = "cos(t), sin(t) & cos(t)/2, sin(t)/2"  # an annulus, the hole of radius 1/2
    >>> s = minkowski_sum(ring, "cos(t)/5, sin(t)/5", filled=True, fill_rule="evenodd")
    >>> [s.in_region(z) for z in ((0, 0), ("2/5", 0), ("11/10", 0))]  # the hole shrinks
    [False, True, True]
    """

    def __init__(self, envelope: Envelope, rule: str = "nonzero", *,
                 stroke: bool = False) -> None:
        check_filled(envelope.a, envelope.b, envelope.convolution, rule, stroke=stroke)
        self.envelope, self.rule, self.stroke = envelope, rule, stroke

    def _inside(self, operand: Operand, point: tuple[fmpq, fmpq]) -> bool:
        return is_inside(winding_number(operand, point), self.rule)

    def contains(self, z: Sequence[object]) -> bool:
        """Whether a rational point (sweep frame) off Γ is in A ⊕ B (raises
        :class:`~minkowski_exact.errors.OnEnvelopeError` on Γ)."""
        zx, zy = (to_fmpq(c) for c in z)
        return degree_at(self.envelope, (zx, zy)) > 0 or self._meets((zx, zy))

    def contains_sample(self, z: Sequence[object]) -> bool:
        """Whether a rational point (sweep frame) is in A ⊕ B, for the sample of a face
        of the bounding pairs' arrangement (the face is in A ⊕ B or out of it as a
        whole): the image of a pair of ∂A × ∂B, found by the first chart pair that has
        one (:func:`~minkowski_exact.degree.is_covered`; a point of Γ of the dropped
        pairs is one too), or the test of :meth:`_meets`. Faster than :meth:`contains`
        inside the sum, where the count would solve every pair near z."""
        zx, zy = (to_fmpq(c) for c in z)
        return is_covered(self.envelope, (zx, zy)) or self._meets((zx, zy))

    def _meets(self, z: tuple[fmpq, fmpq]) -> bool:
        """For z of degree 0 (so z − ∂B misses ∂A): whether z − B meets A, decided by
        one point per contour (module docstring); for a stroke, whether z − B holds a
        point of the path (A itself: its contours are connected and miss z − ∂B, so
        each lies inside z − B or outside it as a whole)."""
        env, (zx, zy) = self.envelope, z
        return (any(self._inside(env.b, (zx - px, zy - py))
                    for px, py in map(_point_on, contours(env.a)))
                or (not self.stroke and any(self._inside(env.a, (zx - qx, zy - qy))
                                           for qx, qy in map(_point_on, contours(env.b)))))

    def membership(self, degrees: Degrees) -> Membership:
        """The faces of the filled sum among the faces of the envelope's ``degrees`` (the
        outside of the window is not one of them); the faces' own test for the faces of
        a sweep that kept only the bounding pairs (:class:`Degrees` with ``region``)."""
        if degrees.region is not None:
            return degrees.membership
        inside = [not face.unbounded and (bool(face.degree) or self._meets(face.inside_sample))
                  for face in degrees.faces]
        return Membership(degrees, inside)
