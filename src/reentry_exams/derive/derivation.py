"""Derivations: a start from the equations of motion and steps from a closed set of operations.

Each step names its operation; the engine applies the operation itself to the
previous result and compares what comes out with the step as written. A step
that says more than its operation gives is a broken step.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ..errors import DerivationError
from .equivalence import identical, residual, vanishes
from .operations import Assumption, Equations, Given, Operation, equation

__all__ = ("Derivation", "Step", "StepOutcome", "system")


@dataclass(frozen=True)
class Step:
    """One step: its operation, the result as written, and where it comes from.

    A step whose operation determines its result may leave it out (``Step("speed",
    Solve(V))``): the derivation computes it from the step before, and a document's line
    bound to it is checked against what was computed. A given step states its equations.
    """

    name: str
    operation: Operation
    result: Equations = ()
    source: str | None = None
    """The name of the step whose result this one works on; the previous step if None."""
    note: str = ""
    computed: bool = field(default=False, init=False)
    """Whether the derivation computed the result (the step did not write it)."""

    def __post_init__(self) -> None:
        if not isinstance(self.result, tuple):
            object.__setattr__(self, "result", (self.result,))


@dataclass(frozen=True)
class StepOutcome:
    """What applying a step's operation gave, against what the step states."""

    holds: bool
    produced: Equations = ()
    """What the operation gives (empty for a given step)."""
    line: int | None = None
    """The first (1-based) line whose result differs from the step's, if any."""
    identity: bool = False
    """Whether that line states an identity (which a given step may not: it says nothing)."""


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

    def __post_init__(self) -> None:
        names = [step.name for step in self.steps]
        for index, step in enumerate(self.steps):
            if step.source is not None and step.source not in names[:index]:
                raise DerivationError(
                    f"derivation {self.name!r}, step {step.name!r}: source={step.source!r} "
                    f"names no earlier step (earlier: {', '.join(names[:index]) or 'none'})"
                )
            if step.result:
                continue
            if isinstance(step.operation, Given) or index == 0:
                raise DerivationError(
                    f"derivation {self.name!r}, step {step.name!r}: a given step states its "
                    "equations (only an operation's result can be computed)"
                )
            object.__setattr__(step, "result", step.operation.apply(self.input_of(index)))
            object.__setattr__(step, "computed", True)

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

    def check_step(self, index: int, limit: float) -> StepOutcome:
        """Apply step ``index``'s operation and compare with its stated result, exactly (sides
        swapped at most); a given step is checked only for saying something."""
        step = self.steps[index]
        if isinstance(step.operation, Given):
            for number, stated in enumerate(step.result, 1):
                if vanishes(residual(stated), limit, self.positive):
                    return StepOutcome(False, (), number, identity=True)
            return StepOutcome(True)
        produced = step.operation.apply(self.input_of(index))
        if len(produced) != len(step.result):
            return StepOutcome(False, produced)
        for number, (got, stated) in enumerate(zip(produced, step.result, strict=True), 1):
            if not identical(got, stated, limit, self.positive):
                return StepOutcome(False, produced, number)
        return StepOutcome(True, produced)


def system(*equations: sp.Eq | tuple[sp.Expr, sp.Expr]) -> Equations:
    """Build a tuple of unevaluated equations from ``Eq`` or ``(lhs, rhs)`` pairs."""
    out: list[sp.Eq] = []
    for eq in equations:
        lhs, rhs = (eq.lhs, eq.rhs) if isinstance(eq, sp.Eq) else eq
        out.append(equation(lhs, rhs))
    return tuple(out)
