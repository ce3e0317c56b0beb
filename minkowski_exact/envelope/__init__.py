"""The envelope Γ of a convolution and its certified characteristic points (paper §4-§5).

Γ is the image under f(u, v) of the curve J(u, v) = 0 of the parameter plane. Every point
reported here is found as a certified solution (u, v) of an exact polynomial system in the
parameters, so it has real generating parameters in the curves' domains by construction;
the implicit equation F(x, y) = 0 is only a container used to list the candidate vertical
lines of self-intersections (the roots of disc_y F · lc_y F) and to certify coincidences.

Bounded arcs (paper eq. (4)): the augmented envelope adds the end copies f(a, v) and
f(u, c) of each end of a bounded parameter range; each is a *piece* (:mod:`.pieces`).

One module per step (see :mod:`.core` for the table); :class:`Envelope` composes them.

>>> from flint import fmpq
>>> from minkowski_exact.curves import Curve
>>> env = Envelope(Curve.circle(1), Curve.circle(fmpq(1, 2)))
>>> sorted({p.kind for p in env.characteristic_points()})
['turning_horizontal', 'turning_vertical']
"""

from .core import Envelope
from .fibers import Fiber
from .pieces import is_end_copy
from .records import (
    KIND_ORDER,
    CharacteristicPoint,
    Preimage,
    distinct_pairs,
    same_parameters,
)
from .window import SIDES, SweepWindow, Window, curve_box, is_bounded, parse_window

__all__ = [
    "KIND_ORDER",
    "SIDES",
    "CharacteristicPoint",
    "Envelope",
    "Fiber",
    "Preimage",
    "SweepWindow",
    "Window",
    "curve_box",
    "distinct_pairs",
    "is_bounded",
    "is_end_copy",
    "parse_window",
    "same_parameters",
]
