"""What a derivation module offers a document beside its steps: formulas and claims.

A document names them as ``module.name``: a :class:`Formula` recomputes a quoted
number, a :class:`Claim` tests a statement the document argues.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import sympy as sp

from ..errors import DerivationError
from .derivation import Step
from .operations import Assumption, line_of

__all__ = ("Claim", "ClaimResult", "Formula")


@dataclass(frozen=True)
class Formula:
    """An expression the derivations produced, evaluated to check quoted numbers.

    ``result`` is what it computes; ``arguments`` the symbols it takes, each
    bound by a document to an input, a quoted number or a literal value. ``step`` is the
    derivation step it comes from: an object, never a free-text name.
    """

    name: str
    result: sp.Symbol
    expression: sp.Expr
    unit: str
    step: Step
    domain: tuple[tuple[sp.Expr, str], ...] = ()
    """Expressions that must be positive for the formula to mean something, each with why
    in words (``1 - x``: "V_E < V_c ..."); ``solve`` names the one a value breaks."""

    def __post_init__(self) -> None:
        if not isinstance(self.step, Step):
            raise DerivationError(
                f"formula {self.name}: its step is the step object a derivation lists, "
                f"not {self.step!r}"
            )

    @property
    def source(self) -> str:
        """The step it comes from as ``derivation/step``, e.g. ``skipping/velocity-law``."""
        return self.step.ref

    @property
    def arguments(self) -> tuple[sp.Symbol, ...]:
        return tuple(sorted(self.expression.free_symbols, key=str))

    @property
    def derivation(self) -> str:
        """The name of the derivation it comes from."""
        if self.step.owner is None:
            raise DerivationError(f"formula {self.name}: its step belongs to no derivation")
        return self.step.owner.name

    @classmethod
    def from_step(
        cls,
        name: str,
        step: Step,
        unit: str,
        line: int = 1,
        solve_for: sp.Symbol | None = None,
    ) -> Formula:
        """The formula a step states: its line ``line`` (from 1), solved for ``solve_for``."""
        equation = line_of(step.result, line)
        target = solve_for if solve_for is not None else equation.lhs
        solved = _solved(equation, target) if solve_for is not None else equation.rhs
        return cls(name, target, solved, unit, step)


def _solved(equation: sp.Eq, target: sp.Symbol) -> sp.Expr:
    """``equation`` solved for ``target``: directly where it is linear in it (as a stated
    law mostly is), else by ``sp.solve`` (whose first use costs a fifth of a second)."""
    residual = equation.lhs - equation.rhs
    slope = sp.diff(residual, target)
    if slope != 0 and not slope.has(target):
        return -residual.subs(target, 0) / slope
    return sp.solve(equation, target)[0]


@dataclass(frozen=True, slots=True)
class ClaimResult:
    """What a derivation says about a claim: whether it holds, and why.

    ``detail`` is a sentence with its math between ``$``.
    """

    holds: bool
    detail: str


@dataclass(frozen=True)
class Claim:
    """A statement (a true/false reason, a limit the text argues) tested by a computation.

    ``reasons`` are the reasons documents give for their answer, as they write them (in the
    document's notation, compared as statements are), each with whether it says that the
    statement holds: a document's reason is read only when it is one of them.
    """

    name: str
    statement: str
    assumptions: tuple[Assumption, ...]
    test: Callable[[], ClaimResult] = field(repr=False)
    reasons: tuple[tuple[str, bool], ...] = ()
