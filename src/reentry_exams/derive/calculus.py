"""The operations of calculus a derivation step may name: separate, integrate, change the
variable, take a limit, take the differential."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..latex.symbols import differential
from ..latex.text import Math, Text, text
from .operations import Operation, Printer, equation
from .solutions import solutions

__all__ = ("ChangeVariable", "Differentiate", "Integrate", "Limit", "Separate")


@dataclass(frozen=True)
class Separate(Operation):
    """Separate variables: ``dX/dY = f(X) g(Y)`` becomes ``dX / f(X) = g(Y) dY``."""

    dependent: sp.Symbol
    independent: sp.Symbol
    on: int | None = None
    name = "separate variables"

    def apply_one(self, eq: sp.Eq) -> sp.Eq:
        dx, dy = differential(self.dependent), differential(self.independent)
        rate = sp.Symbol("rate")
        solved = solutions(equation(eq.lhs, eq.rhs).subs(dx, rate * dy), rate)
        if len(solved) != 1:
            raise ValueError(f"cannot isolate d{self.dependent}/d{self.independent}")
        parts = sp.separatevars(solved[0], symbols=[self.dependent, self.independent], dict=True)
        if not parts:
            raise ValueError(f"{solved[0]} does not separate")
        in_x = parts[self.dependent]
        in_y = parts["coeff"] * parts[self.independent]
        return equation(dx / in_x, in_y * dy)

    def describe(self, latex: Printer = sp.latex) -> Text:
        return text(
            "separate ",
            Math(latex(self.dependent)),
            " and ",
            Math(latex(self.independent)),
        )


@dataclass(frozen=True)
class Integrate(Operation):
    """Integrate ``f(X) dX = g(Y) dY`` from ``(X, a, b)`` and ``(Y, c, d)``."""

    left: tuple[sp.Symbol, sp.Expr, sp.Expr]
    right: tuple[sp.Symbol, sp.Expr, sp.Expr]
    on: int | None = None
    name = "integrate"

    def apply_one(self, eq: sp.Eq) -> sp.Eq:
        sides = []
        for side, (variable, low, high) in ((eq.lhs, self.left), (eq.rhs, self.right)):
            d = differential(variable)
            integrand = side / d
            if integrand.has(d) or (integrand.free_symbols & _differentials(integrand)):
                raise ValueError(f"{side} is not a multiple of d{variable}")
            dummy = sp.Dummy(variable.name, **variable.assumptions0)
            body = integrand.subs(variable, dummy)
            # manualintegrate keeps log(1 - x) real where risch gives log(x - 1).
            value = sp.integrate(body, (dummy, low, high), manual=True)
            if value.has(sp.Integral):
                value = sp.integrate(body, (dummy, low, high))
            sides.append(value)
        return equation(sp.simplify(sides[0]), sp.simplify(sides[1]))

    def describe(self, latex: Printer = sp.latex) -> Text:
        (x, a, b), (y, c, d) = self.left, self.right
        return text(
            *("integrate ", Math(latex(x)), " from ", Math(latex(a))),
            *(" to ", Math(latex(b)), " and ", Math(latex(y))),
            *(" from ", Math(latex(c)), " to ", Math(latex(d))),
        )


def _differentials(expr: sp.Expr) -> set[sp.Symbol]:
    return {s for s in expr.free_symbols if s.name.startswith("d")}


@dataclass(frozen=True)
class ChangeVariable(Operation):
    """Write ``old`` as a function of ``new``; ``d(old)`` follows by differentiation."""

    old: sp.Symbol
    new: sp.Symbol
    old_in_new: sp.Expr
    on: int | None = None
    name = "change of variable"

    def apply_one(self, eq: sp.Eq) -> sp.Eq:
        d_old = sp.diff(self.old_in_new, self.new) * differential(self.new)
        mapping = {differential(self.old): d_old, self.old: self.old_in_new}
        lhs, rhs = (sp.simplify(side.subs(mapping)) for side in (eq.lhs, eq.rhs))
        return equation(lhs, rhs)

    def describe(self, latex: Printer = sp.latex) -> Text:
        shown = f"{latex(self.old)} = {latex(self.old_in_new)}"
        return text("change of variable ", Math(shown))


@dataclass(frozen=True)
class Limit(Operation):
    """Take the limit of both sides as ``symbol`` goes to ``value``."""

    symbol: sp.Symbol
    value: sp.Expr
    direction: str = "+"
    on: int | None = None
    name = "take a limit"

    def apply_one(self, eq: sp.Eq) -> sp.Eq:
        return equation(
            sp.limit(eq.lhs, self.symbol, self.value, self.direction),
            sp.limit(eq.rhs, self.symbol, self.value, self.direction),
        )

    def describe(self, latex: Printer = sp.latex) -> Text:
        return text("limit ", Math(f"{latex(self.symbol)} \\to {latex(self.value)}"))


@dataclass(frozen=True)
class Differentiate(Operation):
    """Take the differential of both sides: ``d f = sum of (df/dv) dv`` over ``variables``;
    every other symbol is a constant."""

    variables: tuple[sp.Symbol, ...]
    on: int | None = None
    name = "take the differential"

    def apply_one(self, eq: sp.Eq) -> sp.Eq:
        def total(side: sp.Expr) -> sp.Expr:
            return sum((sp.diff(side, v) * differential(v) for v in self.variables), sp.Integer(0))

        return equation(total(eq.lhs), total(eq.rhs))

    def describe(self, latex: Printer = sp.latex) -> Text:
        shown = ", ".join(latex(v) for v in self.variables)
        return text("take the differential in ", Math(shown), "; the rest is constant")
