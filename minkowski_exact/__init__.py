"""minkowski_exact: exact, certified Minkowski sums of planar curves.

>>> import minkowski_exact
>>> minkowski_exact.__version__
'0.1.0'
"""

from __future__ import annotations

__version__ = "0.1.0"
