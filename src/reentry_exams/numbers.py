"""Quoted numbers: the digits as written, the interval they stand for, and interval arithmetic.

A quoted number stands for the closed interval of its last digit: ``6157`` is
[6156.5, 6157.5], ``0.262`` is [0.2615, 0.2625]. Every written digit counts, so
``6000`` is [5999.5, 6000.5]. Bounds are built from the decimal string and
rounded outward by ``mpmath.iv``, never through a binary float.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from decimal import ROUND_HALF_UP, Decimal
from typing import Any

import mpmath
import sympy as sp
from mpmath import iv

__all__ = ("Number", "NumberError", "evaluate_interval", "evaluate_point", "meets")

iv.prec = 113
_DECIMAL = re.compile(r"^[+-]?(\d+(\.\d*)?|\.\d+)$")


class NumberError(ValueError):
    """A text is not a plain decimal number."""


@dataclass(frozen=True, slots=True)
class Number:
    """A number exactly as a document wrote it."""

    text: str
    """The digits as written, sign included, e.g. ``"-0.262"``."""

    def __post_init__(self) -> None:
        if not _DECIMAL.match(self.text):
            raise NumberError(f"{self.text!r} is not a decimal number")

    @property
    def value(self) -> Decimal:
        return Decimal(self.text)

    @property
    def half_unit(self) -> Decimal:
        """Half a unit in the last written digit."""
        return Decimal(1).scaleb(self.value.as_tuple().exponent) / 2  # type: ignore[arg-type]

    @property
    def significant_digits(self) -> int:
        """How many digits were written, leading zeros aside (``0.0078`` has 2)."""
        return len(self.value.as_tuple().digits)

    def interval(self) -> iv.mpf:
        """The closed interval of the last digit, rounded outward."""
        low, high = self.value - self.half_unit, self.value + self.half_unit
        return iv.mpf([str(low), str(high)])

    def rational(self) -> sp.Rational:
        """The written value, exactly."""
        numerator, denominator = self.value.as_integer_ratio()
        return sp.Rational(numerator, denominator)

    def round_like(self, value: float | mpmath.mpf) -> str:
        """``value`` written with as many decimals as this number was."""
        exponent = Decimal(1).scaleb(self.value.as_tuple().exponent)  # type: ignore[arg-type]
        return str(Decimal(mpmath.nstr(value, 30)).quantize(exponent, rounding=ROUND_HALF_UP))


def meets(a: iv.mpf, b: iv.mpf) -> bool:
    """Whether two closed intervals share at least one point."""
    return bool(a.a <= b.b and b.a <= a.b)


_FUNCTIONS_IV = {sp.exp: iv.exp, sp.log: iv.log, sp.sin: iv.sin, sp.cos: iv.cos, sp.tan: iv.tan}
_FUNCTIONS_MP = {
    sp.exp: mpmath.exp,
    sp.log: mpmath.log,
    sp.sin: mpmath.sin,
    sp.cos: mpmath.cos,
    sp.tan: mpmath.tan,
}


def _evaluate(
    expr: sp.Expr, env: dict[sp.Symbol, object], ctx: object, functions: dict[Any, Any]
) -> object:
    """Evaluate a SymPy tree with the arithmetic of ``ctx`` (mpmath.mp or mpmath.iv)."""
    if expr in env:
        return env[expr]
    if expr.is_Integer:
        return ctx.mpf(int(expr))  # type: ignore[attr-defined]
    if expr.is_Rational:
        return ctx.mpf(int(expr.p)) / ctx.mpf(int(expr.q))  # type: ignore[attr-defined]
    if expr.is_Float:
        return ctx.mpf(mpmath.mpf(expr._mpf_))  # type: ignore[attr-defined]
    if expr is sp.pi:
        return ctx.pi  # type: ignore[attr-defined]
    if expr is sp.E:
        return ctx.e  # type: ignore[attr-defined]
    args = [_evaluate(arg, env, ctx, functions) for arg in expr.args]
    if expr.is_Add:
        total = args[0]
        for arg in args[1:]:
            total = total + arg  # type: ignore[operator]
        return total
    if expr.is_Mul:
        product = args[0]
        for arg in args[1:]:
            product = product * arg  # type: ignore[operator]
        return product
    if expr.is_Pow:
        base, exponent = expr.args
        if exponent.is_Integer:
            return args[0] ** int(exponent)  # type: ignore[operator]
        if exponent == sp.Rational(1, 2):
            return ctx.sqrt(args[0])  # type: ignore[attr-defined]
        return ctx.exp(ctx.log(args[0]) * args[1])  # type: ignore[attr-defined]
    if expr.func in functions:
        return functions[expr.func](args[0])
    raise NumberError(f"cannot evaluate {expr} numerically: {sorted(map(str, expr.free_symbols))}")


def evaluate_interval(expr: sp.Expr, env: dict[sp.Symbol, iv.mpf]) -> iv.mpf:
    """The range of ``expr`` over interval inputs (outward rounded, a sure enclosure)."""
    return _evaluate(expr, dict(env), iv, _FUNCTIONS_IV)


def evaluate_point(expr: sp.Expr, env: dict[sp.Symbol, mpmath.mpf]) -> mpmath.mpf:
    """``expr`` at point inputs, in 50-digit arithmetic."""
    with mpmath.workdps(50):
        return _evaluate(expr, dict(env), mpmath.mp, _FUNCTIONS_MP)
