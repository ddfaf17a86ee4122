"""The solutions of an equation for one symbol: ``sympy.solve``'s, cheaply where it is linear.

Most equations a step solves are linear in the symbol or in one power of it
(``L - m g (1 - x) = 0``, ``D + m dV/dt = 0`` in ``1/dt``, ``pi R_p^2 = A``). There the
solution is ``-b/a``, in the normal form that ``sympy.solve`` gives it (its ``simplify``
starts with ``cancel`` and ``factor_terms``), for a tenth of the cost: ``solve`` tries
``simplify`` in full on each solution. Anything else goes to ``sympy.solve`` itself.
``tests/derive/test_solutions.py`` asserts, for every equation the derivations solve,
that both give the same expressions in the same order.
"""

from __future__ import annotations

import sympy as sp
from sympy.core.assumptions import check_assumptions
from sympy.core.function import AppliedUndef
from sympy.core.sorting import default_sort_key

__all__ = ("solutions",)

#: What ``sympy.solve`` rewrites before it solves (floats to rationals, ``Abs`` and ``arg``
#: by cases, real and imaginary parts apart): an equation with any of them goes to it.
_REWRITTEN = (
    sp.Float,
    sp.I,
    sp.Abs,
    sp.arg,
    sp.re,
    sp.im,
    sp.sign,
    sp.Piecewise,
    sp.Derivative,
    sp.Integral,
    AppliedUndef,
)

#: The powers ``k`` of ``x`` whose ``x^k = u`` inverts without a choice: ``x = u``,
#: ``1/u``, ``±sqrt(u)``, ``u^2`` (when ``u`` is the principal root of it).
_POWERS = (sp.Integer(1), sp.Integer(-1), sp.Integer(2), sp.Rational(1, 2))


def solutions(equation: sp.Eq | sp.Expr, symbol: sp.Expr) -> list[sp.Expr]:
    """``sympy.solve(equation, symbol)``: the same expressions, in the same order."""
    if isinstance(equation, sp.Eq):
        expr = equation.lhs - equation.rhs
    elif isinstance(equation, sp.Expr):
        expr = equation
    else:  # an equation that evaluated to True or False: SymPy says what that means
        return sp.solve(equation, symbol)  # type: ignore[no-any-return]
    fast = _linear(expr, symbol)
    # Whatever SymPy answers, as it answers it (a dict, once in a while).
    return fast if fast is not None else sp.solve(equation, symbol)


def _linear(expr: sp.Expr, symbol: sp.Expr) -> list[sp.Expr] | None:
    """The solutions where ``expr`` is ``a symbol^k + b`` for one power ``k`` of
    :data:`_POWERS` (``b`` and ``a`` free of it), else None."""
    if not expr.is_commutative or expr.has(*_REWRITTEN):
        return None
    if symbol.is_Symbol:
        if symbol not in expr.free_symbols:
            return []  # sympy.solve asks first whether expr is a constant, and says []
        power = _power(expr, symbol)
        if power is None:
            return None
        generator = symbol if power == 1 else symbol**power
    elif symbol.is_Pow and symbol.base.is_Symbol:  # solve for V^2 itself: it is the unknown
        power, generator = None, symbol
    else:
        return None
    unknown = sp.Dummy()
    line = expr.xreplace({generator: unknown})
    if line.free_symbols & symbol.free_symbols:
        return None
    # a and b term by term (cheaper than a derivative): a term of the unknown over it is
    # free of it, or the equation is not linear as written and goes to sympy.solve.
    constant, varying = line.as_independent(unknown, as_Add=True)
    slope = sp.Add(*(term / unknown for term in sp.Add.make_args(varying)))
    if slope == 0 or slope.has(unknown):
        return None
    value = -constant / slope
    candidates = _inverted(value, power)
    if candidates is None:
        return None
    found = [_normal(c) for c in candidates]
    if symbol.is_Symbol:  # as sympy.solve: a solution its assumptions rule out is none
        found = [f for f in found if check_assumptions(f, **symbol.assumptions0) is not False]
    return sorted(dict.fromkeys(found), key=default_sort_key)


def _power(expr: sp.Expr, symbol: sp.Symbol) -> sp.Expr | None:
    """The one power of ``symbol`` that ``expr`` contains (1 for the bare symbol), if it
    contains one only and that one is in :data:`_POWERS`."""
    powers = {p for p in expr.atoms(sp.Pow) if p.base == symbol}
    bare = symbol in expr.xreplace({p: sp.Dummy() for p in powers}).free_symbols
    exponents = {p.exp for p in powers} | ({sp.Integer(1)} if bare else set())
    if len(exponents) != 1:
        return None
    (power,) = exponents
    return power if power in _POWERS else None


def _inverted(value: sp.Expr, power: sp.Expr | None) -> list[sp.Expr] | None:
    """The ``x`` with ``x^power = value`` (``value`` itself for the unknown ``V^2``);
    None where that takes more than an inversion."""
    if power is None or power == 1:
        return [value]
    if power == -1:  # a/x + b = 0 with b = 0 has no solution: sympy.solve says so cheaply
        return None if value.is_zero else [1 / value]
    if power == 2:
        return [-sp.sqrt(value), sp.sqrt(value)]
    square = value**2  # sqrt(x) = value: x = value^2 if value is the root SymPy takes
    return [square] if sp.sqrt(square) == value else None


def _normal(value: sp.Expr) -> sp.Expr:
    """The form ``sympy.solve`` gives a solution: its ``simplify`` begins with this."""
    return sp.factor_terms(sp.cancel(value), sign=False)
