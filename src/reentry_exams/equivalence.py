"""When two equations say the same thing.

Proofs go from cheap to dear: a rational normal form (``cancel``) settles most
checks in milliseconds, ``simplify`` only the rest. The opposite verdict, *not*
zero, is proven by a witness: the expression evaluated to 40 digits at a point
that satisfies every symbol's assumptions and found clearly nonzero there.
"""

from __future__ import annotations

import random

import sympy as sp

from .timelimit import DEFAULT_LIMIT, within

__all__ = ("equivalent", "residual", "vanishes")

#: Digits of the numeric witness; a zero expression evaluates to ~1e-40 there.
_DIGITS = 40


def carry_out(expr: sp.Expr) -> sp.Expr:
    """``expr`` with its integrals done, by manualintegrate first.

    manualintegrate keeps ``log(1 - x)`` real, where the default algorithm
    returns ``log(x - 1)``, complex for the x < 1 of a glide.
    """

    def integrate(integral: sp.Integral) -> sp.Expr:
        done = integral.doit(manual=True)
        return integral.doit() if done.has(sp.Integral) else done

    return expr.replace(lambda e: isinstance(e, sp.Integral), integrate).doit()


def residual(equation: sp.Eq | tuple[sp.Expr, sp.Expr]) -> sp.Expr:
    """``lhs - rhs`` with integrals carried out."""
    lhs, rhs = (equation.lhs, equation.rhs) if isinstance(equation, sp.Eq) else equation
    return carry_out(lhs - rhs)


def _cheap(expr: sp.Expr) -> sp.Expr:
    """A normal form that costs little: logs split, then a rational function."""
    return sp.cancel(sp.expand_log(expr, force=True))


def _sample(symbol: sp.Symbol, chooser: random.Random) -> sp.Float:
    value = sp.Float(chooser.uniform(0.3, 0.9), _DIGITS)
    if symbol.is_integer:
        value = sp.Integer(chooser.randint(1, 5))
    return -value if symbol.is_negative or symbol.is_nonpositive else value


def _witness(expr: sp.Expr, seed: int = 0) -> bool:
    """Whether ``expr`` is provably nonzero at some admissible point.

    The point is a fixed pseudo-random one (seeded, so runs agree); values lie
    in (0.3, 0.9) so that ``1 - x`` and ``cos(x)`` stay positive.
    """
    chooser = random.Random(seed)
    point = {s: _sample(s, chooser) for s in sorted(expr.free_symbols, key=str)}
    terms = sp.Add.make_args(sp.expand(expr)) if len(sp.Add.make_args(expr)) < 64 else (expr,)
    try:
        value = complex(expr.evalf(_DIGITS, subs=point))
        scale = max(abs(complex(t.evalf(_DIGITS, subs=point))) for t in terms)
    except (TypeError, ValueError, ZeroDivisionError):
        return False
    if not all(map(_finite, (value, scale))):
        return False
    return abs(value) > 1e-25 * max(scale, 1.0)


def _finite(number: complex) -> bool:
    return all(abs(part) < float("inf") and part == part for part in (number.real, number.imag))


def vanishes(expr: sp.Expr, limit: float = DEFAULT_LIMIT) -> bool:
    """Whether ``expr`` is identically zero: cheap form, then witness, then simplify."""

    def compute() -> bool:
        if _cheap(expr) == 0:
            return True
        if _witness(expr):
            return False
        return bool(sp.simplify(expr) == 0)

    return within(limit, compute)


def _never_zero(factor: sp.Expr) -> bool:
    return bool(factor.is_zero is False and factor.is_finite)


def equivalent(
    a: sp.Eq | tuple[sp.Expr, sp.Expr],
    b: sp.Eq | tuple[sp.Expr, sp.Expr],
    limit: float = DEFAULT_LIMIT,
) -> bool:
    """Whether equation ``a`` is equation ``b`` times a factor that is never zero.

    ``m dV/dt = -D`` and ``dV/dt = -D/m`` are equivalent (factor m > 0); so are
    ``dV/dgamma = -V D/L`` and ``dV/V = -(D/L) dgamma`` (factor dgamma/V).
    Two identities are equivalent; an identity and an equation are not.
    """

    def compute() -> bool:
        first, second = residual(a), residual(b)
        first_zero, second_zero = vanishes(first, limit), vanishes(second, limit)
        if first_zero or second_zero:
            return first_zero and second_zero
        if _never_zero(_cheap(first / second)):
            return True
        ratio = sp.simplify(sp.logcombine(sp.expand_log(first / second, force=True)))
        return _never_zero(ratio)

    return within(limit, compute)
