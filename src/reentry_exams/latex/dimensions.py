"""The dimension of an expression, from the dimension of each of its symbols.

Zero has every dimension, so it is returned as None, which agrees with any; a
clash (a length added to a speed, a dimensioned exponent) raises ValueError
naming the offending part.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import cast

import sympy as sp

from ..quantities.dimension import Dimension
from ..quantities.named import dimension_name
from ..quantities.units import same_dimension

__all__ = ("agree", "dimension_of", "name_of")

Dimensions = dict[sp.Symbol, object]


def agree(a: object, b: object) -> bool:
    """Whether two dimensions agree; None (zero, a bare number) agrees with any."""
    return a is None or b is None or same_dimension(a, b)


def name_of(dimension: object) -> str:
    """``"a density (kg/m³)"``, ``"dimensionless"``: what a student calls it."""
    return dimension_name(dimension)


def dimension_of(expr: sp.Expr, dims: Dimensions, show: Callable[[sp.Expr], object]) -> object:
    """Dimension of ``expr`` given the dimension of each symbol; raises ValueError on a clash."""
    one = Dimension()
    # A sum, a product or a power is zero only where its terms, a factor or its base are,
    # which the recursion meets: for them SymPy is not asked first (its assumptions would
    # be most of the cost of a line).
    if not (expr.is_Add or expr.is_Mul or expr.is_Pow) and expr.is_zero:
        return None
    if expr.is_Symbol:
        if expr not in dims or dims[expr] is None:
            return one
        return dims[expr]
    if expr.is_Number or expr in (sp.pi, sp.E):
        return one
    if expr.is_Add:
        first = dimension_of(expr.args[0], dims, show)
        for term in expr.args[1:]:
            other = dimension_of(term, dims, show)
            if not agree(first, other):
                raise ValueError(
                    f"{show(expr)} adds a term that is {name_of(other)} to one that is "
                    f"{name_of(first)}"
                )
            first = other if first is None else first
        return first
    if expr.is_Mul:
        total = one
        for factor in expr.args:
            dimension = dimension_of(factor, dims, show)
            if dimension is None:
                return None
            total = total * cast(Dimension, dimension)
        return total
    if expr.is_Pow:
        return _power(expr, dims, show)
    if isinstance(expr, sp.Integral):
        return _integral(expr, dims, show)
    if isinstance(expr, sp.Function):
        for argument in expr.args:
            if not agree(dimension_of(argument, dims, show), one):
                raise ValueError(f"{expr.func} of {show(argument)}, which has a dimension")
        return one
    raise ValueError(f"cannot tell the dimension of {show(expr)}")


def _power(expr: sp.Pow, dims: Dimensions, show: Callable[[sp.Expr], object]) -> object:
    one = Dimension()
    base, exponent = expr.args
    if not agree(dimension_of(exponent, dims, show), one):
        raise ValueError(f"the exponent of {show(expr)} has a dimension")
    base_dim = dimension_of(base, dims, show)
    if base_dim is None or same_dimension(base_dim, one):
        return base_dim
    if not exponent.is_Rational:
        raise ValueError(f"{show(expr)} raises a dimensioned base to a symbol")
    return base_dim**exponent


#: The limits that have the dimension of whatever they bound: an integral to infinity runs
#: to an infinite density, time or altitude, as ``d\rho`` says.
_UNBOUNDED = (sp.oo, -sp.oo)


def _limit_dimension(bound: sp.Expr, dims: Dimensions, show: Callable[[sp.Expr], object]) -> object:
    """The dimension of a limit of integration: None (any, so the variable's) for ``±∞``."""
    return None if bound in _UNBOUNDED else dimension_of(bound, dims, show)


def _integral(expr: sp.Integral, dims: Dimensions, show: Callable[[sp.Expr], object]) -> object:
    total = dimension_of(expr.function, dims, show)
    for limits in expr.limits:
        variable_dim = dimension_of(limits[0], dims, show)
        for bound in limits[1:]:
            if not agree(_limit_dimension(bound, dims, show), variable_dim):
                raise ValueError(f"a limit of {show(limits[0])} has another dimension")
        if total is None or variable_dim is None:
            return None
        total = total * variable_dim  # type: ignore[operator]
    return total
