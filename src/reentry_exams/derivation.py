"""Derivations: a start from the equations of motion and steps from a closed set of operations.

Each step names its operation; the engine applies the operation itself to the
previous result and compares what comes out with the step as written. A step
that says more than its operation gives is a broken step.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import sympy as sp

from .equivalence import equivalent
from .symbols import differential

__all__ = (
    "Assumption",
    "ChangeVariable",
    "Claim",
    "ClaimResult",
    "Derivation",
    "Divide",
    "DivideEquations",
    "Formula",
    "Given",
    "Integrate",
    "Limit",
    "Multiply",
    "Neglect",
    "Operation",
    "Separate",
    "Solve",
    "Step",
    "Substitute",
)

Equations = tuple[sp.Eq, ...]


@dataclass(frozen=True, slots=True)
class Assumption:
    """A named modelling assumption, e.g. ``shallow glide: gamma ~ 0``."""

    name: str
    statement: str


class Operation:
    """One operation of the closed set. ``on`` picks one line of the previous result."""

    name = "operation"
    on: int | None = None

    def apply(self, previous: Equations) -> Equations:
        lines = previous if self.on is None else (previous[self.on],)
        return tuple(self.apply_one(eq) for eq in lines)

    def apply_one(self, equation: sp.Eq) -> sp.Eq:
        raise NotImplementedError

    def describe(self) -> str:
        return self.name


def _eq(lhs: sp.Expr, rhs: sp.Expr) -> sp.Eq:
    return sp.Eq(lhs, rhs, evaluate=False)


def _substituted(equation: sp.Eq, mapping: dict[sp.Expr, sp.Expr]) -> sp.Eq:
    """Both sides with ``mapping`` substituted (a substitution and a neglect alike)."""
    return _eq(equation.lhs.subs(mapping), equation.rhs.subs(mapping))


@dataclass(frozen=True)
class Given(Operation):
    """The start of a derivation: equations taken from a source, not derived."""

    source: str
    name = "given"

    def apply(self, previous: Equations) -> Equations:  # the step's own result is the start
        raise TypeError("Given starts a derivation; it has no input")

    def describe(self) -> str:
        return f"given ({self.source})"


@dataclass(frozen=True)
class Substitute(Operation):
    """Replace expressions by equal ones, because of a definition or an earlier result."""

    mapping: dict[sp.Expr, sp.Expr]
    because: str
    on: int | None = None
    name = "substitute"

    def apply_one(self, equation: sp.Eq) -> sp.Eq:
        return _substituted(equation, self.mapping)

    def describe(self) -> str:
        pairs = ", ".join(f"{sp.latex(k)} \\to {sp.latex(v)}" for k, v in self.mapping.items())
        return f"substitute ${pairs}$ ({self.because})"


@dataclass(frozen=True)
class Neglect(Operation):
    """Set terms to zero (or replace them by their small-argument value) under an assumption."""

    mapping: dict[sp.Expr, sp.Expr]
    assumption: Assumption
    on: int | None = None
    name = "neglect"

    def apply_one(self, equation: sp.Eq) -> sp.Eq:
        return _substituted(equation, self.mapping)

    def describe(self) -> str:
        pairs = ", ".join(f"{sp.latex(k)} \\approx {sp.latex(v)}" for k, v in self.mapping.items())
        return f"neglect: ${pairs}$ ({self.assumption.name})"


@dataclass(frozen=True)
class Multiply(Operation):
    """Multiply both sides by a factor that is not zero."""

    factor: sp.Expr
    on: int | None = None
    name = "multiply both sides"

    def apply_one(self, equation: sp.Eq) -> sp.Eq:
        return _eq(equation.lhs * self.factor, equation.rhs * self.factor)

    def describe(self) -> str:
        return f"multiply both sides by ${sp.latex(self.factor)}$"


@dataclass(frozen=True)
class Divide(Operation):
    """Divide both sides by a factor that is not zero."""

    factor: sp.Expr
    on: int | None = None
    name = "divide both sides"

    def apply_one(self, equation: sp.Eq) -> sp.Eq:
        return _eq(equation.lhs / self.factor, equation.rhs / self.factor)

    def describe(self) -> str:
        return f"divide both sides by ${sp.latex(self.factor)}$"


@dataclass(frozen=True)
class DivideEquations(Operation):
    """Divide one equation by another, side by side (both sides of the divisor are equal)."""

    numerator: int
    denominator: int
    name = "divide equations"

    def apply(self, previous: Equations) -> Equations:
        top, bottom = previous[self.numerator], previous[self.denominator]
        return (_eq(top.lhs / bottom.lhs, top.rhs / bottom.rhs),)

    def describe(self) -> str:
        return f"divide equation {self.numerator + 1} by equation {self.denominator + 1}"


@dataclass(frozen=True)
class Separate(Operation):
    """Separate variables: ``dX/dY = f(X) g(Y)`` becomes ``dX / f(X) = g(Y) dY``."""

    dependent: sp.Symbol
    independent: sp.Symbol
    on: int | None = None
    name = "separate variables"

    def apply_one(self, equation: sp.Eq) -> sp.Eq:
        dx, dy = differential(self.dependent), differential(self.independent)
        rate = sp.Symbol("rate")
        solved = sp.solve(_eq(equation.lhs, equation.rhs).subs(dx, rate * dy), rate)
        if len(solved) != 1:
            raise ValueError(f"cannot isolate d{self.dependent}/d{self.independent}")
        parts = sp.separatevars(solved[0], symbols=[self.dependent, self.independent], dict=True)
        if not parts:
            raise ValueError(f"{solved[0]} does not separate")
        in_x = parts[self.dependent]
        in_y = parts["coeff"] * parts[self.independent]
        return _eq(dx / in_x, in_y * dy)

    def describe(self) -> str:
        return f"separate ${sp.latex(self.dependent)}$ and ${sp.latex(self.independent)}$"


@dataclass(frozen=True)
class Integrate(Operation):
    """Integrate ``f(X) dX = g(Y) dY`` from ``(X, a, b)`` and ``(Y, c, d)``."""

    left: tuple[sp.Symbol, sp.Expr, sp.Expr]
    right: tuple[sp.Symbol, sp.Expr, sp.Expr]
    on: int | None = None
    name = "integrate"

    def apply_one(self, equation: sp.Eq) -> sp.Eq:
        sides = []
        for side, (variable, low, high) in ((equation.lhs, self.left), (equation.rhs, self.right)):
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
        return _eq(sp.simplify(sides[0]), sp.simplify(sides[1]))

    def describe(self) -> str:
        (x, a, b), (y, c, d) = self.left, self.right
        return (
            f"integrate ${sp.latex(x)}$ from ${sp.latex(a)}$ to ${sp.latex(b)}$ and "
            f"${sp.latex(y)}$ from ${sp.latex(c)}$ to ${sp.latex(d)}$"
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

    def apply_one(self, equation: sp.Eq) -> sp.Eq:
        d_old = sp.diff(self.old_in_new, self.new) * differential(self.new)
        mapping = {differential(self.old): d_old, self.old: self.old_in_new}
        lhs, rhs = (sp.simplify(side.subs(mapping)) for side in (equation.lhs, equation.rhs))
        return _eq(lhs, rhs)

    def describe(self) -> str:
        return f"change of variable ${sp.latex(self.old)} = {sp.latex(self.old_in_new)}$"


@dataclass(frozen=True)
class Limit(Operation):
    """Take the limit of both sides as ``symbol`` goes to ``value``."""

    symbol: sp.Symbol
    value: sp.Expr
    direction: str = "+"
    on: int | None = None
    name = "take a limit"

    def apply_one(self, equation: sp.Eq) -> sp.Eq:
        return _eq(
            sp.limit(equation.lhs, self.symbol, self.value, self.direction),
            sp.limit(equation.rhs, self.symbol, self.value, self.direction),
        )

    def describe(self) -> str:
        return f"limit ${sp.latex(self.symbol)} \\to {sp.latex(self.value)}$"


@dataclass(frozen=True)
class Solve(Operation):
    """Solve for a symbol (the one solution, or the one named by ``pick``)."""

    symbol: sp.Expr
    pick: int = 0
    on: int | None = None
    name = "solve"

    def apply_one(self, equation: sp.Eq) -> sp.Eq:
        solutions = sp.solve(equation, self.symbol)
        if not solutions:
            raise ValueError(f"no solution for {self.symbol}")
        return _eq(self.symbol, solutions[self.pick])

    def describe(self) -> str:
        return f"solve for ${sp.latex(self.symbol)}$"


@dataclass(frozen=True)
class Step:
    """One step: its operation, the result as written, and where it comes from."""

    name: str
    operation: Operation
    result: Equations
    source: str | None = None
    """The name of the step whose result this one works on; the previous step if None."""
    note: str = ""

    def __post_init__(self) -> None:
        if not isinstance(self.result, tuple):
            object.__setattr__(self, "result", (self.result,))


@dataclass(frozen=True)
class Derivation:
    """A named sequence of steps under listed assumptions."""

    name: str
    title: str
    assumptions: tuple[Assumption, ...]
    steps: tuple[Step, ...]
    positive: tuple[sp.Expr, ...] = ()
    """Expressions positive on the physical domain (``1 - x`` below circular velocity), which
    lets ``log(a/b)`` split; one of :attr:`assumptions` must say why."""

    def step(self, name: str) -> Step:
        for step in self.steps:
            if step.name == name:
                return step
        raise KeyError(f"derivation {self.name!r} has no step {name!r}")

    def input_of(self, index: int) -> Equations:
        """The equations step ``index`` works on."""
        step = self.steps[index]
        if step.source is not None:
            return self.step(step.source).result
        return self.steps[index - 1].result

    def check_step(self, index: int, limit: float) -> tuple[bool, str]:
        """Apply step ``index``'s operation and compare with its stated result."""
        step = self.steps[index]
        if isinstance(step.operation, Given):
            return True, f"given: {step.operation.source}"
        produced = step.operation.apply(self.input_of(index))
        if len(produced) != len(step.result):
            return (
                False,
                f"the operation gives {len(produced)} equations, "
                f"the step states {len(step.result)}",
            )
        for number, (got, stated) in enumerate(zip(produced, step.result, strict=True), 1):
            if not equivalent(got, stated, limit, self.positive):
                return False, (
                    f"line {number}: the operation gives ${sp.latex(got)}$, "
                    f"the step states ${sp.latex(stated)}$"
                )
        return True, step.operation.describe()


@dataclass(frozen=True)
class Formula:
    """An expression the derivations produced, evaluated to check quoted numbers.

    ``result`` is what it computes; ``arguments`` the symbols it takes, each
    bound by a document to an input, a quoted number or a literal value.
    """

    name: str
    result: sp.Symbol
    expression: sp.Expr
    unit: str
    source: str
    """The derivation step this expression comes from, e.g. ``skipping/velocity-law``."""

    @property
    def arguments(self) -> tuple[sp.Symbol, ...]:
        return tuple(sorted(self.expression.free_symbols, key=str))

    @classmethod
    def from_step(
        cls,
        name: str,
        derivation: Derivation,
        step: str,
        unit: str,
        line: int = 0,
        solve_for: sp.Symbol | None = None,
    ) -> Formula:
        """The formula a step states: its line ``line``, solved for ``solve_for``."""
        equation = derivation.step(step).result[line]
        target = solve_for if solve_for is not None else equation.lhs
        solutions = sp.solve(equation, target) if solve_for is not None else [equation.rhs]
        return cls(name, target, solutions[0], unit, f"{derivation.name}/{step}")


@dataclass(frozen=True, slots=True)
class ClaimResult:
    """What a derivation says about a claim: whether it holds, and why."""

    holds: bool
    detail: str


@dataclass(frozen=True)
class Claim:
    """A statement (a true/false reason, a limit the text argues) tested by a computation."""

    name: str
    statement: str
    assumptions: tuple[Assumption, ...]
    test: Callable[[], ClaimResult] = field(repr=False)


def system(*equations: sp.Eq | tuple[sp.Expr, sp.Expr]) -> Equations:
    """Build a tuple of unevaluated equations from ``Eq`` or ``(lhs, rhs)`` pairs."""
    out: list[sp.Eq] = []
    for eq in equations:
        lhs, rhs = (eq.lhs, eq.rhs) if isinstance(eq, sp.Eq) else eq
        out.append(_eq(lhs, rhs))
    return tuple(out)
