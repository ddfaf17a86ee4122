"""What the declared signs decide: an absolute value, and the branch of a piecewise result.

SymPy knows the sign of a symbol only from the symbol's own assumptions: with ``gamma_E``
real and the derivation saying ``positive=assuming(gamma_E < 0)``, it leaves
``|gamma_E|`` as it is, and an integral in ``sin|gamma_E|`` comes out as a ``Piecewise``
with one branch for ``gamma_E >= 0`` and another for the rest. Neither equals the result
a derivation states, so a correct step would fail.

Here the signs a derivation declares decide both, before two expressions are compared:
``|e|`` is ``e`` where ``e`` is known positive (by SymPy, or as one of the declared
positive expressions) and ``-e`` where ``-e`` is; a ``Piecewise`` keeps the first branch
whose condition holds under the declared signs, after dropping those whose condition
cannot. Nothing is decided that the signs do not decide: the expression is left as it is.
"""

from __future__ import annotations

from collections.abc import Sequence

import sympy as sp

__all__ = ("under_signs",)


def _known_positive(expr: sp.Expr, positive: Sequence[sp.Expr]) -> bool:
    """Whether ``expr`` is positive: by SymPy's assumptions, or as a declared expression."""
    return bool(expr.is_positive) or any(sp.expand(expr - p) == 0 for p in positive)


def _absolute(value: sp.Abs, positive: Sequence[sp.Expr]) -> sp.Expr:
    """``|e|`` as ``e`` or ``-e`` when the declared signs say which; itself otherwise."""
    (inner,) = value.args
    if inner.is_nonnegative or _known_positive(inner, positive):
        return inner
    if inner.is_nonpositive or _known_positive(-inner, positive):
        return -inner
    return value


def _stand_ins(positive: Sequence[sp.Expr]) -> dict[sp.Expr, sp.Expr]:
    """For each declared positive expression ``c * e`` (``c`` a number), ``e`` written as
    ``sigma / c`` with ``sigma`` a positive symbol: what a condition is decided with."""
    out: dict[sp.Expr, sp.Expr] = {}
    for index, expression in enumerate(positive):
        coefficient, core = expression.as_coeff_Mul()
        if coefficient.is_zero or core.is_number:
            continue
        out[core] = sp.Dummy(f"sigma_{index}", positive=True) / coefficient
    return out


def _decided(condition: sp.Basic, stand_ins: dict[sp.Expr, sp.Expr]) -> sp.Basic:
    """``condition`` where the declared signs decide it (``sp.true`` or ``sp.false``)."""
    if condition in (sp.true, sp.false):
        return condition
    try:
        found = condition.xreplace(stand_ins)
    except (TypeError, ValueError):
        return condition
    return found if found in (sp.true, sp.false) else condition


def _branch(piecewise: sp.Piecewise, stand_ins: dict[sp.Expr, sp.Expr]) -> sp.Expr:
    """The branch of ``piecewise`` the declared signs choose; the rest of it, when they do
    not choose one (branches they rule out are dropped)."""
    kept: list[tuple[sp.Expr, sp.Basic]] = []
    for expression, condition in piecewise.args:
        decided = _decided(condition, stand_ins)
        if decided is sp.false:
            continue
        if decided is sp.true and not kept:
            return expression
        kept.append((expression, decided))
        if decided is sp.true:
            break
    if len(kept) == len(piecewise.args):
        return piecewise
    return sp.Piecewise(*kept) if kept else piecewise


def under_signs(expr: sp.Expr, positive: Sequence[sp.Expr] = ()) -> sp.Expr:
    """``expr`` with every ``|e|`` and ``Piecewise`` the declared signs decide, decided:
    the symbols' own assumptions and the derivation's ``positive`` expressions."""
    if not expr.has(sp.Abs, sp.Piecewise):
        return expr
    done = expr.replace(lambda e: isinstance(e, sp.Abs), lambda e: _absolute(e, positive))
    if not done.has(sp.Piecewise):
        return done
    # Absolute values first, so that a condition on |gamma_E| meets gamma_E's stand-in.
    stand_ins = _stand_ins(positive)
    folded = sp.piecewise_fold(done)
    decided = folded.replace(lambda e: isinstance(e, sp.Piecewise), lambda e: _branch(e, stand_ins))
    return decided.replace(lambda e: isinstance(e, sp.Abs), lambda e: _absolute(e, positive))
