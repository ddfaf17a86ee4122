"""Derivations: a start from the equations of motion and steps from a closed set of operations.

Each step names its operation; the engine applies the operation itself to the
previous result and compares what comes out with the step as written. A step
that says more than its operation gives is a broken step.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import sympy as sp

from ..errors import DerivationError
from .equivalence import Positive, identical, residual, says_nothing, vanishes
from .grounds import check_reasons, named, rests_on
from .operations import Assumption, Equations, Given, Operation, Substitute, equation
from .reasons import Definition, Identity
from .signs import under_signs
from .solutions import solutions

__all__ = ("Derivation", "Step", "StepOutcome", "system")


@dataclass(frozen=True, eq=False)
class Step:
    """One step: its operation, the result as written, and where it comes from.

    A step whose operation determines its result may leave it out (``Step("speed",
    Solve(V))``): the derivation computes it from the step before, and a document's line
    bound to it is checked against what was computed. A given step states its equations.
    Steps are compared by identity: another module refers to a step by the object, so a
    typo is a ``NameError`` or ``AttributeError`` when the module loads.
    """

    name: str
    operation: Operation
    result: Equations = ()
    source: Step | None = None
    """The earlier step of the same derivation whose result this one works on; the
    previous step if None."""
    note: str = ""
    computed: bool = field(default=False, init=False)
    """Whether the derivation computed the result (the step did not write it)."""
    owner: Derivation | None = field(default=None, init=False, repr=False)
    """The derivation the step belongs to, set when that derivation is made."""
    defined: str = field(default="", init=False, repr=False, compare=False)
    """Where the step is written: ``derivations/<module>.py:<line>`` (empty when made by
    the engine itself)."""

    def __post_init__(self) -> None:
        object.__setattr__(self, "defined", _caller())
        if not isinstance(self.result, tuple):
            object.__setattr__(self, "result", (self.result,))
        if self.source is not None and not isinstance(self.source, Step):
            raise DerivationError(
                f"step {self.name!r}: source= takes the step object, not {self.source!r}"
            )

    @property
    def ref(self) -> str:
        """``derivation/step``, as a document's binding names it."""
        if self.owner is None:
            raise DerivationError(f"step {self.name!r} belongs to no derivation")
        return f"{self.owner.name}/{self.name}"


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
    failing_use: str | None = None
    """The step a substitution uses (``derivation/step``) when that step does not hold."""
    unbacked: tuple[sp.Expr, sp.Expr, str] | None = None
    """A replacement of a substitution that no line of the step it uses (named last) gives."""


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
    _defined: dict[sp.Symbol, Definition] = field(
        default_factory=dict, init=False, repr=False, compare=False
    )
    """The definitions its substitutions give, by the symbol each defines (one each)."""

    def __post_init__(self) -> None:
        names = [step.name for step in self.steps]
        for index, step in enumerate(self.steps):
            if step.name in names[:index]:
                raise DerivationError(f"derivation {self.name!r} has two steps {step.name!r}")
            if step.owner is not None and step.owner.name != self.name:
                raise DerivationError(
                    f"derivation {self.name!r}, step {step.name!r}: the step already belongs "
                    f"to derivation {step.owner.name!r}"
                )
            if step.owner is None:  # a copy under the same name (a test's) keeps the first
                object.__setattr__(step, "owner", self)
            if step.source is not None and not any(s is step.source for s in self.steps[:index]):
                raise DerivationError(
                    f"derivation {self.name!r}, step {step.name!r}: source={step.source.name!r} "
                    f"is no earlier step of it (earlier: {', '.join(names[:index]) or 'none'})"
                )
            if isinstance(step.operation, Substitute):
                check_reasons(self, index)
            if step.result:
                continue
            if isinstance(step.operation, Given) or index == 0:
                raise DerivationError(
                    f"derivation {self.name!r}, step {step.name!r}: a given step states its "
                    "equations (only an operation's result can be computed)"
                )
            object.__setattr__(step, "result", self._apply(index))
            object.__setattr__(step, "computed", True)

    def broken_near(self, step: Step, limit: float) -> Step | None:
        """The first of ``step`` and the steps that work on it (its input, or a step its
        substitution uses) that does not hold: a line that fails against ``step`` may then
        be right, and the derivation wrong."""
        index = self.steps.index(step)
        after = [
            s
            for i, s in enumerate(self.steps[index + 1 :], index + 1)
            if s.source is step
            or (s.source is None and i == index + 1)
            or (isinstance(s.operation, Substitute) and any(u is step for u in s.operation.uses))
        ]
        for near in (step, *after):
            if not _holds(self, self.steps.index(near), limit):
                return near
        return None

    def rests_on(self, step: Step) -> tuple[Assumption, ...]:
        """The assumptions ``step``'s result rests on: those its operation and the steps
        before it (its input, and the steps its substitutions use) name, in order."""
        return rests_on(self, step)

    def step(self, name: str) -> Step:
        for step in self.steps:
            if step.name == name:
                return step
        raise KeyError(f"derivation {self.name!r} has no step {name!r}")

    def input_of(self, index: int) -> Equations:
        """The equations step ``index`` works on."""
        step = self.steps[index]
        if step.source is not None:
            return step.source.result
        return self.steps[index - 1].result

    def check_step(self, index: int, limit: float) -> StepOutcome:
        """Apply step ``index``'s operation and compare with its stated result, exactly (sides
        swapped at most); a given step is checked only for saying something."""
        step = self.steps[index]
        if isinstance(step.operation, Given):
            for number, stated in enumerate(step.result, 1):
                # A given equation is hardly ever an identity: a witness settles it first.
                if says_nothing(residual(stated, self.positive), limit, self.positive):
                    return StepOutcome(False, (), number, identity=True)
            return StepOutcome(True)
        if isinstance(step.operation, Substitute):
            problem = self._use_problem(step.operation, limit)
            if problem is not None:
                return problem
        produced = self._apply(index)
        if len(produced) != len(step.result):
            return StepOutcome(False, produced)
        for number, (got, stated) in enumerate(zip(produced, step.result, strict=True), 1):
            if not identical(got, stated, limit, self.positive):
                return StepOutcome(False, produced, number)
        return StepOutcome(True, produced)

    def _apply(self, index: int) -> Equations:
        """What step ``index``'s operation gives, with what the derivation's signs decide of
        it decided (``|e|``, the branch of a ``Piecewise``: :mod:`.signs`)."""
        produced = self.steps[index].operation.apply(self.input_of(index))
        return tuple(
            equation(under_signs(eq.lhs, self.positive), under_signs(eq.rhs, self.positive))
            for eq in produced
        )

    def _use_problem(self, substitute: Substitute, limit: float) -> StepOutcome | None:
        """Why ``substitute`` may not rest on the steps it uses: one fails, or a replacement
        is no solution of any of their lines for what it replaces; None if it may."""
        for used in substitute.uses:
            if used.owner is None:
                raise DerivationError(f"step {used.name!r} belongs to no derivation")
            if not _holds(used.owner, used.owner.steps.index(used), limit):
                return StepOutcome(False, failing_use=used.ref)
        lines = [line for used in substitute.uses for line in used.result]
        lines += [line for reason in substitute.reasons for line in reason.math]
        proved = any(isinstance(reason, Identity) for reason in substitute.reasons)
        for old, new in substitute.mapping.items():
            if proved and vanishes(old - new, limit, self.positive):
                continue
            if not any(_solves(line, old, new, limit, self.positive) for line in lines):
                return StepOutcome(False, unbacked=(old, new, named(substitute)))
        return None


_ENGINE = Path(__file__).resolve().parent.parent


@lru_cache(maxsize=512)
def _outside_engine(filename: str) -> bool:
    """Whether a frame's file is a module of its own (a derivation), not this package's:
    resolved once a file, since every step of every module asks at import."""
    path = Path(filename)
    return path.suffix == ".py" and not path.resolve().is_relative_to(_ENGINE)


def _caller() -> str:
    """``<folder>/<module>.py:<line>`` of the first frame outside this package: where a
    derivation module makes the step."""
    frame = sys._getframe(2)
    while frame is not None:
        if _outside_engine(frame.f_code.co_filename):
            path = Path(frame.f_code.co_filename)
            return f"{path.parent.name}/{path.name}:{frame.f_lineno}"
        frame = frame.f_back  # type: ignore[assignment]
    return ""


@lru_cache(maxsize=256)
def _holds(derivation: Derivation, index: int, limit: float) -> bool:
    """Whether step ``index`` of ``derivation`` holds: once per process, however many
    substitutions rest on it."""
    return derivation.check_step(index, limit).holds


def _solves(line: sp.Eq, old: sp.Expr, new: sp.Expr, limit: float, positive: Positive) -> bool:
    """Whether ``old = new`` is what ``line`` says of ``old``: ``new`` is one of its solutions
    for ``old`` (so ``V = -\\sqrt{2 g h}`` does not follow from ``V^2 = 2 g h`` with ``V``
    positive). Where ``old``'s own assumptions admit no solution (``dh/dt = 0`` for the
    differential ``dh``, nonzero), the solutions without them count. A line that is an
    identity says nothing, and backs nothing."""
    difference = residual(line, positive)
    if says_nothing(difference, limit, positive):
        return False
    try:
        found = solutions(difference, old)
        if not found:
            free = sp.Dummy()
            found = solutions(difference.subs(old, free), free)
    except (NotImplementedError, ValueError):
        return False
    return any(vanishes(new - solution, limit, positive) for solution in found)


def system(*equations: sp.Eq | tuple[sp.Expr, sp.Expr]) -> Equations:
    """Build a tuple of unevaluated equations from ``Eq`` or ``(lhs, rhs)`` pairs."""
    out: list[sp.Eq] = []
    for eq in equations:
        lhs, rhs = (eq.lhs, eq.rhs) if isinstance(eq, sp.Eq) else eq
        out.append(equation(lhs, rhs))
    return tuple(out)
