"""Evaluate a SymPy expression over interval inputs (a sure enclosure) or point inputs.

The evaluator walks the expression tree itself with mpmath's arithmetic, so a
result is never rounded through a binary float on the way.
"""

from __future__ import annotations

from typing import Any

import mpmath
import sympy as sp
from mpmath import iv

from ..errors import NumberError

__all__ = ("evaluate_interval", "evaluate_point", "to_interval", "to_point")

_FUNCTIONS_IV = {
    sp.exp: iv.exp,
    sp.log: iv.log,
    sp.sin: iv.sin,
    sp.cos: iv.cos,
    sp.tan: iv.tan,
    sp.Abs: abs,  # [-1, 2] -> [0, 2]: the enclosure of |x| over the interval
}
_FUNCTIONS_MP = {
    sp.exp: mpmath.exp,
    sp.log: mpmath.log,
    sp.sin: mpmath.sin,
    sp.cos: mpmath.cos,
    sp.tan: mpmath.tan,
    sp.Abs: mpmath.fabs,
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


def to_interval(value: sp.Expr) -> iv.mpf:
    """An exact SymPy number (``pi/180``, ``6378137``) as an enclosing interval."""
    return evaluate_interval(sp.Integer(1) * value, {})


def to_point(value: sp.Expr) -> mpmath.mpf:
    """An exact SymPy number as a 50-digit point."""
    return evaluate_point(sp.Integer(1) * value, {})
