"""minkowski_exact: exact, certified Minkowski sums of planar curves.

>>> import minkowski_exact
>>> minkowski_exact.__version__
'0.1.0'
>>> minkowski_exact.Curve.parse("t, t**4").degree
4
"""

from __future__ import annotations

__version__ = "0.1.0"  # set before the imports: the CLI reads it

from .analysis import (
    MinkowskiSumAnalysis,
    OffsetAnalysis,
    minkowski_product,
    minkowski_sum,
    offset,
    stroke,
)
from .curves import Curve, Domain, PiecewiseCurve, Shape
from .envelope import CharacteristicPoint, Envelope
from .errors import (
    ComplexityLimitError,
    CurveSpecError,
    InputError,
    MinkowskiError,
    NonGenericError,
    OnEnvelopeError,
    PrecisionCapError,
    RegularityError,
    TimeLimitError,
    UnsupportedError,
    WindowError,
)
from .limits import time_limit
from .rationals import exact_number

__all__ = [
    "CharacteristicPoint",
    "ComplexityLimitError",
    "Curve",
    "CurveSpecError",
    "Domain",
    "Envelope",
    "InputError",
    "MinkowskiError",
    "MinkowskiSumAnalysis",
    "NonGenericError",
    "OffsetAnalysis",
    "OnEnvelopeError",
    "PiecewiseCurve",
    "PrecisionCapError",
    "RegularityError",
    "Shape",
    "TimeLimitError",
    "UnsupportedError",
    "WindowError",
    "__version__",
    "exact_number",
    "minkowski_product",
    "minkowski_sum",
    "offset",
    "stroke",
    "time_limit",
]
