"""The closed set of operations a derivation step may name.

Each operation is applied by the engine itself to the previous result; its
:meth:`Operation.describe` says, for the report, what it did.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..latex.symbols import differential
from ..latex.text import Math, Text, text

__all__ = (
    "Assumption",
    "ChangeVariable",
    "Divide",
    "DivideEquations",
    "Equations",
    "Given",
    "Integrate",
    "Limit",
    "Multiply",
    "Neglect",
    "Operation",
    "Separate",
    "Solve",
    "Substitute",
    "equation",
)

Equations = tuple[sp.Eq, ...]


@dataclass(frozen=True, slots=True)
class Assumption:
    """A named modelling assumption, e.g. ``shallow glide: gamma ~ 0``."""

    name: str
    statement: str


def equation(lhs: sp.Expr, rhs: sp.Expr) -> sp.Eq:
    """``lhs = rhs``, unevaluated (SymPy would turn ``V = V`` into ``True``)."""
    return sp.Eq(lhs, rhs, evaluate=False)


def _substituted(eq: sp.Eq, mapping: dict[sp.Expr, sp.Expr]) -> sp.Eq:
    """Both sides with ``mapping`` substituted (a substitution and a neglect alike)."""
    return equation(eq.lhs.subs(mapping), eq.rhs.subs(mapping))


def _pairs(mapping: dict[sp.Expr, sp.Expr], arrow: str) -> Math:
    return Math(", ".join(f"{sp.latex(k)} {arrow} {sp.latex(v)}" for k, v in mapping.items()))


class Operation:
    """One operation of the closed set. ``on`` picks one line of the previous result."""

    name = "operation"
    on: int | None = None

    def apply(self, previous: Equations) -> Equations:
        lines = previous if self.on is None else (previous[self.on],)
        return tuple(self.apply_one(eq) for eq in lines)

    def apply_one(self, eq: sp.Eq) -> sp.Eq:
        raise NotImplementedError

    def describe(self) -> Text:
        return (self.name,)


@dataclass(frozen=True)
class Given(Operation):
    """The start of a derivation: equations taken from a source, not derived."""

    source: str
    name = "given"

    def apply(self, previous: Equations) -> Equations:  # the step's own result is the start
        raise TypeError("Given starts a derivation; it has no input")

    def describe(self) -> Text:
        return (f"given ({self.source})",)


@dataclass(frozen=True)
class Substitute(Operation):
    """Replace expressions by equal ones, because of a definition or an earlier result."""

    mapping: dict[sp.Expr, sp.Expr]
    because: str
    on: int | None = None
    name = "substitute"

    def apply_one(self, eq: sp.Eq) -> sp.Eq:
        return _substituted(eq, self.mapping)

    def describe(self) -> Text:
        return text("substitute ", _pairs(self.mapping, "\\to"), f" ({self.because})")


@dataclass(frozen=True)
class Neglect(Operation):
    """Set terms to zero (or replace them by their small-argument value) under an assumption."""

    mapping: dict[sp.Expr, sp.Expr]
    assumption: Assumption
    on: int | None = None
    name = "neglect"

    def apply_one(self, eq: sp.Eq) -> sp.Eq:
        return _substituted(eq, self.mapping)

    def describe(self) -> Text:
        return text("neglect: ", _pairs(self.mapping, "\\approx"), f" ({self.assumption.name})")


@dataclass(frozen=True)
class Multiply(Operation):
    """Multiply both sides by a factor that is not zero."""

    factor: sp.Expr
    on: int | None = None
    name = "multiply both sides"

    def apply_one(self, eq: sp.Eq) -> sp.Eq:
        return equation(eq.lhs * self.factor, eq.rhs * self.factor)

    def describe(self) -> Text:
        return text("multiply both sides by ", Math(sp.latex(self.factor)))


@dataclass(frozen=True)
class Divide(Operation):
    """Divide both sides by a factor that is not zero."""

    factor: sp.Expr
    on: int | None = None
    name = "divide both sides"

    def apply_one(self, eq: sp.Eq) -> sp.Eq:
        return equation(eq.lhs / self.factor, eq.rhs / self.factor)

    def describe(self) -> Text:
        return text("divide both sides by ", Math(sp.latex(self.factor)))


@dataclass(frozen=True)
class DivideEquations(Operation):
    """Divide one equation by another, side by side (both sides of the divisor are equal)."""

    numerator: int
    denominator: int
    name = "divide equations"

    def apply(self, previous: Equations) -> Equations:
        top, bottom = previous[self.numerator], previous[self.denominator]
        return (equation(top.lhs / bottom.lhs, top.rhs / bottom.rhs),)

    def describe(self) -> Text:
        return (f"divide equation {self.numerator + 1} by equation {self.denominator + 1}",)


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
        solved = sp.solve(equation(eq.lhs, eq.rhs).subs(dx, rate * dy), rate)
        if len(solved) != 1:
            raise ValueError(f"cannot isolate d{self.dependent}/d{self.independent}")
        parts = sp.separatevars(solved[0], symbols=[self.dependent, self.independent], dict=True)
        if not parts:
            raise ValueError(f"{solved[0]} does not separate")
        in_x = parts[self.dependent]
        in_y = parts["coeff"] * parts[self.independent]
        return equation(dx / in_x, in_y * dy)

    def describe(self) -> Text:
        return text(
            "separate ",
            Math(sp.latex(self.dependent)),
            " and ",
            Math(sp.latex(self.independent)),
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

    def describe(self) -> Text:
        (x, a, b), (y, c, d) = self.left, self.right
        return text(
            *("integrate ", Math(sp.latex(x)), " from ", Math(sp.latex(a))),
            *(" to ", Math(sp.latex(b)), " and ", Math(sp.latex(y))),
            *(" from ", Math(sp.latex(c)), " to ", Math(sp.latex(d))),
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

    def describe(self) -> Text:
        latex = f"{sp.latex(self.old)} = {sp.latex(self.old_in_new)}"
        return text("change of variable ", Math(latex))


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

    def describe(self) -> Text:
        return text("limit ", Math(f"{sp.latex(self.symbol)} \\to {sp.latex(self.value)}"))


@dataclass(frozen=True)
class Solve(Operation):
    """Solve for a symbol (the one solution, or the one named by ``pick``)."""

    symbol: sp.Expr
    pick: int = 0
    on: int | None = None
    name = "solve"

    def apply_one(self, eq: sp.Eq) -> sp.Eq:
        solutions = sp.solve(eq, self.symbol)
        if not solutions:
            raise ValueError(f"no solution for {self.symbol}")
        return equation(self.symbol, solutions[self.pick])

    def describe(self) -> Text:
        return text("solve for ", Math(sp.latex(self.symbol)))
