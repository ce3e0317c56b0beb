"""Curve specification strings, read exactly and without SymPy.

A spec is ``"X(t), Y(t)"`` or ``"X(t), Y(t); t in [a, b]"``: two coordinates in one
parameter of any name, built from exact rational numbers (integers, decimals such as
``0.75`` or ``1e-3``, read as the decimal they spell), the parameter, ``+ - * /``, ``^`` or
``**`` with an integer exponent, parentheses, and ``sin``/``cos`` of an integer multiple
of the parameter (plus a multiple of ``pi/2``, e.g. ``sin(t + pi/2)``); ``pi`` may also
appear in the range of a trigonometric curve and in constant angles such as ``cos(pi/3)``.
A coordinate is a rational function of ``t``, or a rational function of ``sin(k*t)`` and
``cos(k*t)``; the latter is converted exactly by ``s = tan((t - m)/2)`` (see
:mod:`minkowski_exact.curves`).

The text is parsed by Python's :mod:`ast` (``eval`` mode, ``^`` read as ``**``) and the
tree is walked over an allow-list of node types (numbers, names, unary ``+ -``, binary
``+ - * / **``, calls of sin/cos) into exact rational functions: numerator and denominator
FLINT ``fmpq_mpoly`` in ``t`` and ``s = tan((t - m)/2)``, so that what cancels cancels
exactly, then ``fmpq_poly`` in the one variable left. Nothing is evaluated by Python: a
decimal is read from its text, never from the float the parser made of it.

Written here rather than taken from a library: SymPy's ``parse_expr`` reads this grammar
but costs about half a second of import on every command-line call, and python-flint has
no rational-function type (FLINT's ``fmpz_mpoly_q`` is not wrapped), so the few operations
on numerator/denominator pairs below are done with FLINT's gcd.

>>> spec = parse_spec("0.3*t, t^2; t in [0, 1]")
>>> spec.X, spec.Y, spec.W, spec.param, spec.bounds
(3/10*x, x^2, 1, 't', (0, 1))
>>> parse_spec("cos(t), sin(t); t in [0, pi]").theta_offset
pi/2
"""

from __future__ import annotations

import ast
import math
import re
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from flint import arb, ctx, fmpq, fmpq_mpoly, fmpq_mpoly_ctx, fmpq_poly

from minkowski_exact.algebra.precision import precision_ladder
from minkowski_exact.errors import CurveSpecError
from minkowski_exact.rationals import MAX_DIGITS, exact_number

__all__ = ["ParsedSpec", "PiMultiple", "parse_coordinates", "parse_polygon", "parse_spec",
           "split_top_level"]

_ALLOWED = re.compile(r"[\w\s+\-*/^().,\[\];]*")
#: More digits in a row than the number reader takes.
_LONG_NUMERAL = re.compile(rf"[0-9]{{{MAX_DIGITS + 1},}}")
_RANGE = re.compile(r"\s*([A-Za-z_]\w*)\s+in\s*\[(.*)\]\s*")
#: Names with a meaning: never a parameter (SymPy's names, as the SymPy reader had them).
_RESERVED = frozenset({"pi", "E", "I", "sin", "cos", "tan", "sqrt", "exp", "log",
                       "Symbol", "Integer", "Rational", "Float", "Function"})
#: Sizes that refuse input which would take minutes or gigabytes to expand: the degree of
#: any intermediate polynomial, the terms of a power in both t and s, the bits of a
#: power's coefficients (a decimal's exponent and digits: minkowski_exact.rationals). (The
#: analysis takes curves of degree 12 by default; these bounds only keep the reader itself
#: quick.)
_MAX_DEGREE = 1_000
_MAX_POWER_TERMS = 100_000
_MAX_BITS = 1 << 20
_HINT_FUNCTIONS = (
    "a coordinate must be a rational function of {t} or a polynomial in sin/cos of integer "
    "multiples of {t}"
)
_TRIG_HINT = (
    "a trigonometric range [a, b] needs the half-angle tangents tan((a - m)/2), "
    "tan((b - m)/2) rational for m in {0, pi/2, pi, -pi/2}, e.g. [0, pi/2] or [0, pi]"
)


class PiMultiple:
    """The exact angle ``q*pi`` (``q`` a nonzero Fraction): :attr:`Curve.theta_offset` of
    a parsed trigonometric curve, made without SymPy.

    It equals the SymPy number it names and prints as SymPy prints it (so a parsed curve
    equals the same curve built by :meth:`Curve.from_sympy`, with the same hash);
    ``float()`` gives its value for display, and SymPy arithmetic (``offset + 2*atan(s)``)
    converts it through ``_sympy_``. (Its own hash differs from SymPy's number's: do not
    mix the two in one set.)

    >>> PiMultiple(Fraction(3, 2)), PiMultiple(Fraction(-1, 2)), PiMultiple(Fraction(2))
    (3*pi/2, -pi/2, 2*pi)
    """

    __slots__ = ("q",)

    def __init__(self, q: Fraction) -> None:
        self.q = Fraction(q)

    def __str__(self) -> str:
        return _pi_text(self.q)

    __repr__ = __str__

    def __float__(self) -> float:
        return float(self.q) * math.pi

    def __hash__(self) -> int:
        return hash(("PiMultiple", self.q))

    def __eq__(self, other: object) -> bool:
        if isinstance(other, PiMultiple):
            return self.q == other.q
        sympy = sys.modules.get("sympy")  # no SymPy object exists before SymPy is imported
        if sympy is not None and isinstance(other, sympy.Basic):
            return bool(other == self._sympy_())
        return NotImplemented

    def _sympy_(self) -> Any:
        import sympy

        return sympy.Rational(self.q.numerator, self.q.denominator) * sympy.pi


def _pi_text(q: Fraction) -> str:
    """``q*pi`` as SymPy prints it: ``pi``, ``-pi/2``, ``3*pi/2``."""
    n = q.numerator
    text = {1: "pi", -1: "-pi"}.get(n, f"{n}*pi")
    return text if q.denominator == 1 else f"{text}/{q.denominator}"


@dataclass(frozen=True)
class ParsedSpec:
    """What a spec says: ``x = X/W``, ``y = Y/W`` in the parameter ``param`` (``"s"`` for a
    trigonometric curve), the range ``bounds`` (in ``s`` for a trigonometric curve; ``None``:
    no range, or the full period of a trigonometric curve), and the angle origin."""

    X: fmpq_poly
    Y: fmpq_poly
    W: fmpq_poly
    param: str
    bounds: tuple[fmpq, fmpq] | None
    trig: bool = False
    theta_offset: PiMultiple | int = 0

    @property
    def kind(self) -> str | None:
        """The domain kind it fixes: ``arc``, ``closed`` (trigonometric) or ``None`` (the
        curve's own choice, closed or the whole line)."""
        if self.bounds is not None:
            return "arc"
        return "closed" if self.trig else None


def split_top_level(text: str) -> list[str]:
    """Split at commas outside parentheses and brackets, each part stripped.

    >>> split_top_level("cos(t), f(1, 2) ")
    ['cos(t)', 'f(1, 2)']
    """
    parts, depth, start = [], 0, 0
    for i, ch in enumerate(text):
        if ch in "([":
            depth += 1
        elif ch in ")]":
            depth -= 1
        elif ch == "," and depth == 0:
            parts.append(text[start:i])
            start = i + 1
    parts.append(text[start:])
    return [p.strip() for p in parts]


_POLYGON = re.compile(r"\s*polygon\s*\((?P<vertices>.*)\)\s*", re.IGNORECASE | re.DOTALL)


def parse_polygon(spec: str) -> list[tuple[Fraction, Fraction]] | None:
    """The vertices of a ``polygon(x0 y0, x1 y1, ...)`` spec, or None for another spec:
    each vertex two exact numbers (:func:`~minkowski_exact.rationals.exact_number`, no
    spaces inside one), at least three distinct vertices; a last vertex equal to the first
    closes the list and is dropped.

    >>> parse_polygon("polygon(0 0, 2 0, 1/2 1.5)")
    [(Fraction(0, 1), Fraction(0, 1)), (Fraction(2, 1), Fraction(0, 1)), \
(Fraction(1, 2), Fraction(3, 2))]
    >>> parse_polygon("t, t**2") is None
    True
    """
    match = _POLYGON.fullmatch(spec)
    if match is None:
        return None
    vertices = []
    for k, item in enumerate(match["vertices"].split(","), 1):
        numbers = item.split()
        if len(numbers) != 2:
            raise CurveSpecError(f"vertex {k} of polygon(...) is two exact numbers 'x y', got "
                                 f"{item.strip()[:40]!r}")
        vertices.append((exact_number(numbers[0]), exact_number(numbers[1])))
    if len(vertices) > 1 and vertices[-1] == vertices[0]:
        vertices.pop()
    if len(vertices) < 3:
        raise CurveSpecError(f"a polygon(...) needs at least three vertices, got {len(vertices)}")
    for k, (p, q) in enumerate(zip(vertices, vertices[1:] + vertices[:1], strict=True), 1):
        if p == q:
            raise CurveSpecError(f"vertices {k} and {k % len(vertices) + 1} of polygon(...) "
                                 f"are the same point ({p[0]}, {p[1]})")
    return vertices


def parse_spec(spec: str) -> ParsedSpec:
    """Read ``"X(t), Y(t)"`` or ``"X(t), Y(t); t in [a, b]"``.

    >>> parse_spec("1/(1+t^2), t/(1+t^2)").W
    x^2 + 1
    """
    if not isinstance(spec, str) or not spec.strip():
        raise CurveSpecError('empty curve specification: expected "X(t), Y(t)"')
    if not _ALLOWED.fullmatch(spec) or "__" in spec:
        raise CurveSpecError(
            f"unexpected characters in {spec!r}: use numbers, one parameter name, "
            "+ - * / ^ ( ) and sin/cos"
        )
    curve_part, _, range_part = spec.partition(";")
    if ";" in range_part:
        raise CurveSpecError("more than one ';' in the curve specification")
    coords = split_top_level(curve_part)
    if len(coords) != 2:
        raise CurveSpecError(
            f'expected two comma-separated coordinates "X(t), Y(t)", got {len(coords)}'
        )
    result = parse_coordinates(coords, range_part)
    if result is None:
        raise CurveSpecError(f"{spec!r} is constant: a curve needs a parameter such as t")
    return result


def parse_coordinates(coords: Sequence[str], range_text: str = "") -> ParsedSpec | None:
    """The curve of two coordinate texts and an optional range ``"t in [a, b]"``; ``None``
    when no parameter is named at all.

    >>> parse_coordinates(["u", "u**2 - 1"]).param
    'u'
    """
    trees = [_parse_tree(text, "coordinate") for text in coords]
    names = {name for tree in trees for name in _names(tree)}
    bounds: tuple[_Number, _Number] | None = None
    bound_texts: list[str] = []
    if range_text.strip():
        name, bounds, bound_texts = _parse_range(range_text)
        names.add(name)
    if len(names) > 1:
        raise CurveSpecError(
            f"more than one parameter ({', '.join(sorted(names))}): a curve has exactly one "
            "parameter"
        )
    if not names:
        return None
    param = names.pop()
    chart = _TrigChart.of(bounds)
    evaluate = _Evaluator(param, chart.quarters)
    x, y = (_finite(evaluate.coordinate(tree, text), text, param)
            for tree, text in zip(trees, coords, strict=True))
    trig = x.uses(_S) or y.uses(_S)
    if trig and (x.uses(_T) or y.uses(_T)):
        raise CurveSpecError(_mixes(f"({coords[0]}, {coords[1]})", param))
    X, Y, W = _common_denominator(*(v.univariate(_S if trig else _T) for v in (x, y)))
    if trig:
        if chart.error is not None:
            raise CurveSpecError(chart.error)
        return ParsedSpec(X, Y, W, "s", chart.s_bounds, True, chart.offset)
    if bounds is None:
        return ParsedSpec(X, Y, W, param, None)
    for number, text in zip(bounds, bound_texts, strict=True):
        if number.pi != 0:
            raise CurveSpecError(f"range bound {text} is not a rational number")
    return ParsedSpec(X, Y, W, param, (bounds[0].rational, bounds[1].rational))


# --- syntax -----------------------------------------------------------------------------


def _parse_tree(text: str, what: str) -> ast.expr:
    """The syntax tree of one expression (``^`` is ``**``, as in SymPy's reader)."""
    if not text.strip():
        raise CurveSpecError(f'empty {what}: expected "X(t), Y(t)"')
    numeral = _LONG_NUMERAL.search(text)
    if numeral:  # refused by the number reader, like a long decimal (Python's parser stops
        exact_number(numeral.group())  # at 4300 digits with a message quoting all of them)
    try:
        tree = ast.parse(text.strip().replace("^", "**"), mode="eval").body
    except (SyntaxError, ValueError, MemoryError, RecursionError) as exc:
        # MemoryError/RecursionError: the parser's own limit on nesting.
        raise CurveSpecError(f"cannot parse {text.strip()!r} as an expression") from exc
    return tree


def _names(tree: ast.expr) -> set[str]:
    """The parameter names a tree uses (every name but the functions and constants)."""
    functions = {id(node.func) for node in ast.walk(tree) if isinstance(node, ast.Call)}
    return {node.id for node in ast.walk(tree) if isinstance(node, ast.Name)
            and node.id not in _RESERVED and id(node) not in functions}


def _parse_range(text: str) -> tuple[str, tuple[_Number, _Number], list[str]]:
    """The parameter name and the two bounds of ``"t in [a, b]"`` (numbers, pi allowed)."""
    m = _RANGE.fullmatch(text)
    parts = split_top_level(m.group(2)) if m else []
    if not m or len(parts) != 2:
        raise CurveSpecError(f"cannot read the range {text.strip()!r}: expected 't in [a, b]'")
    numbers = []
    for part in parts:
        tree = _parse_tree(part, "range bound")
        if _names(tree):
            raise CurveSpecError(f"range bound {part} is not a real number")
        value = _Evaluator(None, 0).coordinate(tree, part)
        assert value.f.is_constant()  # without names only numbers remain
        numbers.append(_Number(value.f.constant(), value.pi))
    return m.group(1), (numbers[0], numbers[1]), parts


# --- values: rational functions, plus a rational multiple of pi -------------------------

# Values live in Q(t, s): t the parameter, s = tan((t - m)/2) the chart of sin/cos. A
# coordinate must end up in Q(t) or in Q(s); in between anything may cancel (SymPy's reader
# accepted "t + cos(t) - cos(t)" too).
_ZERO = fmpq(0)
_RING = fmpq_mpoly_ctx.get(("t", "s"), "lex")
_T, _S = 0, 1  # the exponent positions of t and s
_CHAINED = (ast.Add, ast.Sub, ast.Mult, ast.Div)
_BINARY = (*_CHAINED, ast.Pow)


@dataclass(frozen=True)
class _Frac:
    """``num/den`` in ``Q(t, s)``, in lowest terms with ``den`` monic (python-flint has no
    type for multivariate rational functions; FLINT's gcd does the work). Only the
    arithmetic a spec needs."""

    num: fmpq_mpoly
    den: fmpq_mpoly

    @staticmethod
    def make(num: fmpq_mpoly, den: fmpq_mpoly) -> _Frac:
        g = num.gcd(den)
        num, den = num / g, den / g
        lead = den.leading_coefficient()
        if max(*num.degrees(), *den.degrees()) > _MAX_DEGREE:
            raise CurveSpecError(f"a polynomial of degree above {_MAX_DEGREE}: too large")
        return _Frac(num / lead, den / lead)

    @staticmethod
    def of(c: fmpq) -> _Frac:
        return _Frac(_RING.constant(c), _RING.constant(1))

    @staticmethod
    def gen(var: int) -> _Frac:
        return _Frac(_RING.gens()[var], _RING.constant(1))

    def uses(self, var: int) -> bool:
        """Whether the value depends on ``t`` (``_T``) or on ``s`` (``_S``)."""
        return self.num.degrees()[var] > 0 or self.den.degrees()[var] > 0

    def is_constant(self) -> bool:
        return self.num.is_constant() and self.den.is_constant()

    def constant(self) -> fmpq:
        """The value of a constant."""
        return fmpq(self.num.to_dict().get((0, 0), 0))

    def univariate(self, var: int) -> tuple[fmpq_poly, fmpq_poly]:
        """``(num, den)`` as polynomials in the one variable the value may use."""
        return (_univariate(self.num, var), _univariate(self.den, var))

    def __add__(self, other: _Frac) -> _Frac:
        return _Frac.make(self.num * other.den + other.num * self.den, self.den * other.den)

    def __neg__(self) -> _Frac:
        return _Frac(-self.num, self.den)

    def __mul__(self, other: _Frac) -> _Frac:
        return _Frac.make(self.num * other.num, self.den * other.den)

    def inverse(self) -> _Frac:
        if self.num.is_zero():
            raise CurveSpecError("a coordinate is undefined (division by zero)")
        return _Frac.make(self.den, self.num)

    def power(self, n: int) -> _Frac:
        base = self if n >= 0 else self.inverse()
        n = abs(n)
        if n * max(*base.num.degrees(), *base.den.degrees()) > _MAX_DEGREE:
            raise CurveSpecError(f"a power of degree above {_MAX_DEGREE}: too large")
        # In both t and s the power has up to (n·deg_t + 1)(n·deg_s + 1) terms: refused
        # before expanding ((1 + t + cos(t))^4000 took 6.6 GB).
        for p in (base.num, base.den):
            deg_t, deg_s = p.degrees()
            if (n * deg_t + 1) * (n * deg_s + 1) > _MAX_POWER_TERMS:
                raise CurveSpecError(f"a power with more than {_MAX_POWER_TERMS} terms in t "
                                     "and the angle: too large")
        bits = max(max(int(c.p).bit_length(), int(c.q).bit_length())
                   for p in (base.num, base.den) for c in p.coeffs())
        if n * bits > _MAX_BITS:
            raise CurveSpecError(f"a power with coefficients above {_MAX_BITS} bits: too large")
        return _Frac(base.num**n, base.den**n)


def _univariate(p: fmpq_mpoly, var: int) -> fmpq_poly:
    coeffs = [fmpq(0)] * (p.degrees()[var] + 1)
    for exponents, c in p.to_dict().items():
        coeffs[exponents[var]] = fmpq(c)
    return fmpq_poly(coeffs)


@dataclass(frozen=True)
class _Value:
    """The value ``f + pi*π`` of a subexpression (``pi`` a rational number, nonzero only
    in a range bound or an angle of sin/cos)."""

    f: _Frac
    pi: fmpq


@dataclass(frozen=True)
class _Number:
    """An exact real ``rational + pi*pi``, as a range bound or an angle."""

    rational: fmpq
    pi: fmpq

    def __sub__(self, other: _Number) -> _Number:
        return _Number(self.rational - other.rational, self.pi - other.pi)

    def __str__(self) -> str:
        q = Fraction(int(self.pi.p), int(self.pi.q))
        if q == 0:
            return str(self.rational)
        if self.rational == 0:
            return _pi_text(q)
        sign = "-" if q < 0 else "+"
        return f"{self.rational} {sign} {_pi_text(abs(q))}"

    def is_positive(self) -> bool:
        """Whether ``rational + pi*pi > 0``, certified by balls (it is never 0 unless
        ``pi == 0``: pi is irrational)."""
        if self.pi == 0:
            return self.rational > 0
        for bits in precision_ladder(1 << 16):
            with ctx.workprec(bits):
                value = arb(self.rational) + arb(self.pi) * arb.pi()
                if value > 0 or value < 0:
                    return bool(value > 0)
        raise CurveSpecError(f"cannot decide the sign of {self}")  # pragma: no cover


def _quarter_turns(pi_coefficient: fmpq) -> int | None:
    """``j`` when ``pi_coefficient*pi = j*pi/2`` for an integer ``j``, else None."""
    twice = 2 * pi_coefficient
    return int(twice.p) if twice.q == 1 else None


# cos(n*pi/6) for n mod 12 (None: irrational; by Niven's theorem, cos and sin of a
# rational multiple of pi are rational only at multiples of pi/6 like these).
_COS_SIXTHS: tuple[Fraction | None, ...] = (
    Fraction(1), None, Fraction(1, 2), Fraction(0), Fraction(-1, 2), None,
    Fraction(-1), None, Fraction(-1, 2), Fraction(0), Fraction(1, 2), None,
)


def _trig_of_multiple(k: int, quarters: int, sine: bool) -> _Frac:
    """``cos(k*u + quarters*pi/2)`` (or ``sin``) in ``s = tan(u/2)``: from
    ``cos(k u) + i sin(k u) = (1 + i s)^(2k) / (1 + s^2)^k``."""
    n = 2 * abs(k)
    if n > _MAX_DEGREE:  # checked before the expansion (cos(20000*t) took minutes)
        raise CurveSpecError(f"a polynomial of degree above {_MAX_DEGREE}: too large")
    # (1 + i s)^n = sum of comb(n, j) i^j s^j: the even j are real, the odd j imaginary.
    parts = [_RING.from_dict({(0, j): math.comb(n, j) * (-1) ** (j // 2)
                              for j in range(parity, n + 1, 2)}) for parity in (0, 1)]
    cos_x, sin_x = parts[0], parts[1] if k > 0 else -parts[1]
    # cos(x + j pi/2), sin(x + j pi/2) for j = 0, 1, 2, 3.
    j = quarters % 4
    num = ((cos_x, -sin_x, -cos_x, sin_x) if not sine else (sin_x, cos_x, -sin_x, -cos_x))[j]
    s = _RING.gens()[_S]
    return _Frac.make(num, (1 + s**2) ** abs(k))


class _Evaluator:
    """Walks the allowed node types of one expression into a :class:`_Value`.

    ``param`` is the parameter's name (``None`` in a range bound); sin/cos of ``k*t`` are
    expressed in ``s = tan((t - m)/2)`` with ``m = quarters*pi/2``.
    """

    def __init__(self, param: str | None, quarters: int) -> None:
        self.param = param
        self.quarters = quarters
        self.text = ""
        self.source = ""

    def coordinate(self, tree: ast.expr, text: str) -> _Value:
        self.text, self.source = text.strip(), text.strip().replace("^", "**")
        try:
            return self.visit(tree)
        except RecursionError:
            raise CurveSpecError(f"{self.text!r} is nested too deeply") from None

    def _segment(self, node: ast.AST) -> str:
        return ast.get_source_segment(self.source, node) or self.text

    def visit(self, node: ast.AST) -> _Value:
        """The value of an allowed node; any other node type is refused."""
        if isinstance(node, ast.Constant):
            return self._constant(node)
        if isinstance(node, ast.Name):
            return self._name(node)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.UAdd | ast.USub):
            operand = self.visit(node.operand)
            return operand if isinstance(node.op, ast.UAdd) else _Value(-operand.f, -operand.pi)
        if isinstance(node, ast.BinOp) and isinstance(node.op, _BINARY):
            return self._binary(node)
        if isinstance(node, ast.Call):
            return self._call(node)
        raise CurveSpecError(f"cannot parse {self.text!r}: {self._segment(node)!r} is not part "
                             "of a curve's syntax (numbers, the parameter, + - * / ^, "
                             "parentheses, sin, cos)")

    def _constant(self, node: ast.Constant) -> _Value:
        value = node.value
        if isinstance(value, bool) or not isinstance(value, int | float | complex):
            raise CurveSpecError(f"{self.text!r}: {self._segment(node)} is not a number")
        if isinstance(value, complex):
            raise CurveSpecError(f"{self.text} is complex: coordinates must be real")
        if isinstance(value, int):
            return _Value(_Frac.of(fmpq(value)), _ZERO)
        exact = exact_number(self._segment(node))  # the decimal as written, never the float
        return _Value(_Frac.of(fmpq(exact.numerator, exact.denominator)), _ZERO)

    def _name(self, node: ast.Name) -> _Value:
        name = node.id
        if name == "pi":
            return _Value(_Frac.of(fmpq(0)), fmpq(1))
        if name == "I":
            raise CurveSpecError(f"{self.text} is complex: coordinates must be real")
        if name == "E":
            raise CurveSpecError(f"the coefficient E of {self.text} is not a rational number")
        if name in _RESERVED:
            raise CurveSpecError(f"cannot parse {self.text!r}: {name} is a function, "
                                 f"write {name}(...)")
        assert name == self.param  # the names were checked before
        return _Value(_Frac.gen(_T), _ZERO)

    def _binary(self, node: ast.BinOp) -> _Value:
        if isinstance(node.op, ast.Pow):
            return self._power(node)
        # A long sum or product is a left-deep chain ((a + b) + c) + ...: walked along its
        # left spine without recursion, so that only parentheses nest the walk.
        spine = []
        left: ast.expr = node
        while isinstance(left, ast.BinOp) and isinstance(left.op, _CHAINED):
            spine.append(left)
            left = left.left
        value = self.visit(left)
        for step in reversed(spine):
            value = self._apply(step.op, value, self.visit(step.right))
        return value

    def _apply(self, op: ast.operator, a: _Value, b: _Value) -> _Value:
        """``a op b`` for ``+ - * /``."""
        if isinstance(op, ast.Sub):
            b = _Value(-b.f, -b.pi)
        if isinstance(op, ast.Add | ast.Sub):
            return _Value(a.f + b.f, a.pi + b.pi)
        if isinstance(op, ast.Mult):
            return _Value(a.f * b.f, self._pi_times(a, b) + self._pi_times(b, a))
        if b.pi != 0:  # division
            raise self._pi_error()
        inverse = b.f.inverse()
        return _Value(a.f * inverse, self._pi_times(a, _Value(inverse, _ZERO)))

    def _pi_times(self, a: _Value, b: _Value) -> fmpq:
        """The pi coefficient ``a.pi * b`` contributes to a product (pi times a constant)."""
        if a.pi == 0:
            return fmpq(0)
        if b.pi != 0 or not b.f.is_constant():
            raise self._pi_error()
        return a.pi * b.f.constant()

    def _pi_error(self) -> CurveSpecError:
        return CurveSpecError(_not_rational(self.text))

    def _power(self, node: ast.BinOp) -> _Value:
        base, exponent = self.visit(node.left), self.visit(node.right)
        n = exponent.f.constant() if exponent.f.is_constant() and exponent.pi == 0 else None
        if n is None or n.q != 1:
            raise CurveSpecError(
                f"the power {self._segment(node)} is not a rational function of "
                f"{self.param or 't'} (exponents must be integers)"
            )
        if base.pi != 0:
            if n not in (0, 1):
                raise self._pi_error()
            return base if n == 1 else _Value(_Frac.of(fmpq(1)), _ZERO)
        return _Value(base.f.power(int(n.p)), _ZERO)

    def _call(self, node: ast.Call) -> _Value:
        func = node.func.id if isinstance(node.func, ast.Name) else None
        t = self.param or "t"
        if func not in ("sin", "cos"):
            what = self._segment(node)
            if func == "sqrt":
                raise CurveSpecError(f"the power {what} is not a rational function of {t}")
            if func is None:
                raise CurveSpecError(f"cannot parse {self.text!r}: {what!r} is not a function")
            raise CurveSpecError(f"unsupported function {what}: " + _HINT_FUNCTIONS.format(t=t))
        if len(node.args) != 1 or node.keywords or isinstance(node.args[0], ast.Starred):
            raise CurveSpecError(f"cannot parse {self.text!r}: {func} takes one argument")
        arg = self.visit(node.args[0])
        sine = func == "sin"
        f = arg.f
        linear = not f.uses(_S) and f.den.is_constant() and f.num.degrees()[_T] <= 1
        terms = f.num.to_dict() if linear else {}
        k, r = (fmpq(terms.get((i, 0), 0)) for i in (1, 0))
        j = _quarter_turns(arg.pi)
        if linear and f.is_constant():
            value = None
            sixths = 6 * arg.pi
            if r == 0 and sixths.q == 1:
                n = int(sixths.p)
                value = _COS_SIXTHS[(3 - n if sine else n) % 12]
            if value is None:
                raise CurveSpecError(
                    f"{func}({self._segment(node.args[0])}) is not a rational number"
                    if r == 0 else self._not_a_multiple(node)
                )
            return _Value(_Frac.of(fmpq(value.numerator, value.denominator)), _ZERO)
        if not linear or k.q != 1 or r != 0 or j is None:
            raise self._not_a_multiple(node)
        # t = m + u with m = quarters*pi/2: k t + j pi/2 = k u + (k quarters + j) pi/2.
        return _Value(_trig_of_multiple(int(k.p), int(k.p) * self.quarters + j, sine), _ZERO)

    def _not_a_multiple(self, node: ast.Call) -> CurveSpecError:
        t = self.param or "t"
        return CurveSpecError(
            f"trigonometric argument {self._segment(node.args[0])} is not an integer multiple "
            f"of {t} (only sin/cos of k*{t} with integer k are supported)"
        )


def _mixes(what: str, t: str) -> str:
    return (f"{what} mixes {t} itself with sin/cos of {t}: a trigonometric curve must be a "
            f"function of sin(k*{t}), cos(k*{t}) only")


def _not_rational(text: str) -> str:
    return (f"{text.strip()} is not a rational function with rational coefficients: pi is "
            "not a rational number (it may stand in a range or an angle of sin/cos)")


def _finite(value: _Value, text: str, param: str) -> _Frac:
    """A coordinate's value: no pi left, in t or in s but not both."""
    if value.pi != 0:
        raise CurveSpecError(_not_rational(text))
    if value.f.uses(_T) and value.f.uses(_S):
        raise CurveSpecError(_mixes(repr(text.strip()), param))
    return value.f


def _common_denominator(
    x: tuple[fmpq_poly, fmpq_poly], y: tuple[fmpq_poly, fmpq_poly]
) -> tuple[fmpq_poly, fmpq_poly, fmpq_poly]:
    """``(X, Y, W)`` over the least common denominator ``W`` of ``x = num/den``, ``y``."""
    (xn, xd), (yn, yd) = x, y
    W = xd * divmod(yd, xd.gcd(yd))[0]
    return xn * divmod(W, xd)[0], yn * divmod(W, yd)[0], W


# --- the trigonometric chart ------------------------------------------------------------


@dataclass(frozen=True)
class _TrigChart:
    """The angle origin ``m = quarters*pi/2`` and the range in ``s = tan((t - m)/2)`` that
    a trigonometric curve on ``bounds`` gets (``s_bounds`` None: the full period), or why
    it gets none (raised only if the curve is trigonometric)."""

    quarters: int
    s_bounds: tuple[fmpq, fmpq] | None
    error: str | None = None

    @property
    def offset(self) -> PiMultiple | int:
        return PiMultiple(Fraction(self.quarters, 2)) if self.quarters else 0

    @classmethod
    def of(cls, bounds: tuple[_Number, _Number] | None) -> _TrigChart:
        if bounds is None:
            return cls(0, None)
        a, b = bounds
        length = b - a
        if length.rational == 0 and length.pi == 2:  # a full period [a, a + 2 pi]
            j = _quarter_turns(a.pi)
            if a.rational != 0 or j is None:
                return cls(0, None, "a full-period range [a, a + 2*pi] needs cos(a), sin(a) "
                                    f"rational, got a = {a}")
            return cls(j + 2, None)  # m = a + pi: the point s = oo is t = a + pi
        if not length.is_positive() or (length - _Number(fmpq(0), fmpq(2))).is_positive():
            return cls(0, None, f"the range [{a}, {b}] must have a < b <= a + 2*pi")
        for quarters in (0, 1, 2, -1):
            m = _Number(fmpq(0), fmpq(quarters, 2))
            lo, hi = a - m, b - m
            pi = _Number(fmpq(0), fmpq(1))
            if not ((lo - _Number(fmpq(0), fmpq(-1))).is_positive()
                    and (pi - hi).is_positive()):
                continue
            tangents = [_half_tangent(v) for v in (lo, hi)]
            if tangents[0] is not None and tangents[1] is not None:
                return cls(quarters, (tangents[0], tangents[1]))
        return cls(0, None, _TRIG_HINT)


def _half_tangent(angle: _Number) -> fmpq | None:
    """``tan(angle/2)`` for ``-pi < angle < pi`` when rational (Niven: only 0 and ±1)."""
    if angle.rational != 0:
        return None
    return {fmpq(0): fmpq(0), fmpq(1, 2): fmpq(1), fmpq(-1, 2): fmpq(-1)}.get(angle.pi)
