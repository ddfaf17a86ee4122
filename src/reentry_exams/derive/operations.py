"""The closed set of operations a derivation step may name: the algebra (calculus is in
:mod:`.calculus`).

Each operation is applied by the engine itself to the previous result; its
:meth:`Operation.describe` says, for the report, what it did.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import sympy as sp

from ..latex.text import Math, Text, authored, text

__all__ = (
    "Assumption",
    "Divide",
    "DivideEquations",
    "Equations",
    "Given",
    "Multiply",
    "Neglect",
    "Operation",
    "Root",
    "Solve",
    "SubtractEquations",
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


Printer = Callable[[sp.Basic], str]
"""How an operation's description prints its math: SymPy's LaTeX, or a document's notation."""


def _pairs(mapping: dict[sp.Expr, sp.Expr], arrow: str, latex: Printer) -> Math:
    return Math(", ".join(f"{latex(k)} {arrow} {latex(v)}" for k, v in mapping.items()))


class Operation:
    """One operation of the closed set. ``on`` picks one line of the previous result."""

    name = "operation"
    on: int | None = None

    def apply(self, previous: Equations) -> Equations:
        lines = previous if self.on is None else (previous[self.on],)
        return tuple(self.apply_one(eq) for eq in lines)

    def apply_one(self, eq: sp.Eq) -> sp.Eq:
        raise NotImplementedError

    def describe(self, latex: Printer = sp.latex) -> Text:
        return (self.name,)


@dataclass(frozen=True)
class Given(Operation):
    """The start of a derivation: equations taken from a source, not derived."""

    source: str
    name = "given"

    def apply(self, previous: Equations) -> Equations:  # the step's own result is the start
        raise TypeError("Given starts a derivation; it has no input")

    def describe(self, latex: Printer = sp.latex) -> Text:
        return text("given (", authored(self.source), ")")


@dataclass(frozen=True)
class Substitute(Operation):
    """Replace expressions by equal ones, because of a definition or an earlier result."""

    mapping: dict[sp.Expr, sp.Expr]
    because: str
    on: int | None = None
    name = "substitute"

    def apply_one(self, eq: sp.Eq) -> sp.Eq:
        return _substituted(eq, self.mapping)

    def describe(self, latex: Printer = sp.latex) -> Text:
        return text(
            "substitute ", _pairs(self.mapping, "\\to", latex), " (", authored(self.because), ")"
        )


@dataclass(frozen=True)
class Neglect(Operation):
    """Set terms to zero (or replace them by their small-argument value) under an assumption."""

    mapping: dict[sp.Expr, sp.Expr]
    assumption: Assumption
    on: int | None = None
    name = "neglect"

    def apply_one(self, eq: sp.Eq) -> sp.Eq:
        return _substituted(eq, self.mapping)

    def describe(self, latex: Printer = sp.latex) -> Text:
        return text(
            "neglect: ",
            _pairs(self.mapping, "\\approx", latex),
            " (",
            authored(self.assumption.name),
            ")",
        )


@dataclass(frozen=True)
class Multiply(Operation):
    """Multiply both sides by a factor that is not zero."""

    factor: sp.Expr
    on: int | None = None
    name = "multiply both sides"

    def apply_one(self, eq: sp.Eq) -> sp.Eq:
        return equation(eq.lhs * self.factor, eq.rhs * self.factor)

    def describe(self, latex: Printer = sp.latex) -> Text:
        return text("multiply both sides by ", Math(latex(self.factor)))


@dataclass(frozen=True)
class Divide(Operation):
    """Divide both sides by a factor that is not zero."""

    factor: sp.Expr
    on: int | None = None
    name = "divide both sides"

    def apply_one(self, eq: sp.Eq) -> sp.Eq:
        return equation(eq.lhs / self.factor, eq.rhs / self.factor)

    def describe(self, latex: Printer = sp.latex) -> Text:
        return text("divide both sides by ", Math(latex(self.factor)))


@dataclass(frozen=True)
class DivideEquations(Operation):
    """Divide one equation by another, side by side (both sides of the divisor are equal)."""

    numerator: int
    denominator: int
    name = "divide equations"

    def apply(self, previous: Equations) -> Equations:
        top, bottom = previous[self.numerator], previous[self.denominator]
        return (equation(top.lhs / bottom.lhs, top.rhs / bottom.rhs),)

    def describe(self, latex: Printer = sp.latex) -> Text:
        return (f"divide equation {self.numerator + 1} by equation {self.denominator + 1}",)


@dataclass(frozen=True)
class SubtractEquations(Operation):
    """Subtract one equation from another, side by side."""

    first: int
    second: int
    name = "subtract equations"

    def apply(self, previous: Equations) -> Equations:
        top, bottom = previous[self.first], previous[self.second]
        return (equation(top.lhs - bottom.lhs, top.rhs - bottom.rhs),)

    def describe(self, latex: Printer = sp.latex) -> Text:
        return (f"subtract equation {self.second + 1} from equation {self.first + 1}",)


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

    def describe(self, latex: Printer = sp.latex) -> Text:
        return text("solve for ", Math(latex(self.symbol)))


@dataclass(frozen=True)
class Root(Operation):
    """Take ``symbol = value``, a root of the equation: checked by substituting it back.

    For a root that :class:`Solve` cannot name simply, such as ``gamma = -gamma_E`` of
    ``cos(gamma) = cos(gamma_E)`` (``acos(cos(gamma_E))`` to SymPy).
    """

    symbol: sp.Symbol
    value: sp.Expr
    because: str
    on: int | None = None
    name = "take a root"

    def apply_one(self, eq: sp.Eq) -> sp.Eq:
        left = sp.simplify((eq.lhs - eq.rhs).subs(self.symbol, self.value))
        if left != 0:
            raise ValueError(f"{self.symbol} = {self.value} is not a root: it leaves {left}")
        return equation(self.symbol, self.value)

    def describe(self, latex: Printer = sp.latex) -> Text:
        root = f"{latex(self.symbol)} = {latex(self.value)}"
        return text("the root ", Math(root), " (", authored(self.because), ")")
