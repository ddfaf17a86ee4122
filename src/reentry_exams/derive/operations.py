"""The closed set of operations a derivation step may name: the algebra (calculus is in
:mod:`.calculus`).

Each operation is applied by the engine itself to the previous result; its
:meth:`Operation.describe` says, for the report, what it did.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import sympy as sp

from ..errors import DerivationError
from ..latex.text import Math, Text, authored, joined, text
from .reasons import Assumption, Definition, Identity, Reason, described
from .solutions import solutions

if TYPE_CHECKING:
    from .derivation import Step

__all__ = (
    "Assumption",
    "Definition",
    "Identity",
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


_NUMBERED = ("on", "numerator", "denominator", "first", "second", "pick")
"""The fields that number lines (or solutions): from 1, as the document numbers them."""


def line_of(equations: Equations, number: int) -> sp.Eq:
    """Line ``number`` (from 1) of ``equations``."""
    if not 1 <= number <= len(equations):
        raise ValueError(f"there is no line {number}: the step has {len(equations)}")
    return equations[number - 1]


class Operation:
    """One operation of the closed set. ``on`` picks one line (from 1) of the previous result."""

    name = "operation"
    on: int | None = None

    def __post_init__(self) -> None:
        for numbered in _NUMBERED:
            value = getattr(self, numbered, None)
            if value is not None and (not isinstance(value, int) or value < 1):
                raise DerivationError(
                    f"{type(self).__name__}({numbered}={value!r}): lines are numbered from 1, "
                    "as in the document"
                )

    def apply(self, previous: Equations) -> Equations:
        lines = previous if self.on is None else (line_of(previous, self.on),)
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
    """Replace expressions by equal ones, because of earlier steps (``using``) or of the
    assumptions, definitions or identities ``because`` names.

    Every replacement must follow from the math of what it rests on: a line of a step it
    uses (which must hold), of an assumption or of a definition solved for what it
    replaces, or an identity the engine proves. A text for ``because`` only captions a
    substitution that uses steps: on its own it proves nothing, and is refused.
    """

    mapping: dict[sp.Expr, sp.Expr]
    because: str | Reason | tuple[Reason, ...] = ""
    on: int | None = None
    using: Step | tuple[Step, ...] = ()
    name = "substitute"

    def __post_init__(self) -> None:
        super().__post_init__()
        if not isinstance(self.using, tuple):
            object.__setattr__(self, "using", (self.using,))
        if isinstance(self.because, Reason):
            object.__setattr__(self, "because", (self.because,))
        if isinstance(self.because, tuple) and not all(isinstance(r, Reason) for r in self.because):
            raise DerivationError(f"Substitute({self._shown()}): because= takes {_REASONS}")
        if not self.because and not self.using:
            raise DerivationError(
                f"Substitute({self._shown()}) needs using= (the steps it follows from) or "
                f"because= ({_REASONS})"
            )
        if isinstance(self.because, str) and not self.using:
            raise DerivationError(
                f"Substitute({self._shown()}, {self.because!r}): a text proves nothing. Name "
                f"the steps it follows from (using=), or what it rests on as {_REASONS}"
            )

    def _shown(self) -> str:
        return "{" + ", ".join(f"{k}: {v}" for k, v in self.mapping.items()) + "}"

    @property
    def uses(self) -> tuple[Step, ...]:
        """The steps the replacements follow from (``using``, made a tuple when made)."""
        assert isinstance(self.using, tuple)
        return self.using

    @property
    def reasons(self) -> tuple[Reason, ...]:
        """The assumptions, definitions and identities it rests on besides steps."""
        if isinstance(self.because, str):
            return ()
        return self.because if isinstance(self.because, tuple) else (self.because,)

    def apply_one(self, eq: sp.Eq) -> sp.Eq:
        return _substituted(eq, self.mapping)

    def describe(self, latex: Printer = sp.latex) -> Text:
        pairs = _pairs(self.mapping, "\\to", latex)
        said: list[Text] = [described(r, latex) for r in self.reasons]
        if isinstance(self.because, str) and self.because:
            said.append(authored(self.because))
        elif self.uses and not said:
            said.append((f"step {', '.join(s.ref for s in self.uses)}",))
        return text("substitute ", pairs, " (", *joined(said, "; "), ")")


_REASONS = "an Assumption, a Definition or an Identity (or a tuple of them), with its math"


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
        top, bottom = line_of(previous, self.numerator), line_of(previous, self.denominator)
        return (equation(top.lhs / bottom.lhs, top.rhs / bottom.rhs),)

    def describe(self, latex: Printer = sp.latex) -> Text:
        return (f"divide equation {self.numerator} by equation {self.denominator}",)


@dataclass(frozen=True)
class SubtractEquations(Operation):
    """Subtract one equation from another, side by side."""

    first: int
    second: int
    name = "subtract equations"

    def apply(self, previous: Equations) -> Equations:
        top, bottom = line_of(previous, self.first), line_of(previous, self.second)
        return (equation(top.lhs - bottom.lhs, top.rhs - bottom.rhs),)

    def describe(self, latex: Printer = sp.latex) -> Text:
        return (f"subtract equation {self.second} from equation {self.first}",)


@dataclass(frozen=True)
class Solve(Operation):
    """Solve for a symbol (the one solution, or the ``pick``-th, from 1)."""

    symbol: sp.Expr
    pick: int = 1
    on: int | None = None
    name = "solve"

    def apply_one(self, eq: sp.Eq) -> sp.Eq:
        found = solutions(eq, self.symbol)
        if not found:
            raise ValueError(f"no solution for {self.symbol}")
        if self.pick > len(found):
            raise ValueError(f"{len(found)} solutions for {self.symbol}, not {self.pick}")
        return equation(self.symbol, found[self.pick - 1])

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
