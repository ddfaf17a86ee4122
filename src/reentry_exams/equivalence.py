"""When two equations say the same thing."""

from __future__ import annotations

import sympy as sp

from .timelimit import DEFAULT_LIMIT, within

__all__ = ("equivalent", "residual")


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
        first_zero = sp.simplify(first) == 0
        second_zero = sp.simplify(second) == 0
        if first_zero or second_zero:
            return first_zero and second_zero
        ratio = sp.simplify(sp.logcombine(sp.expand_log(first / second, force=True)))
        return bool(ratio.is_zero is False and ratio.is_finite)

    return within(limit, compute)
