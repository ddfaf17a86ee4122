"""The dynamics stage: each simulated case an exam names, run on its inputs.

An exam runs the cases its ``{simulation}`` directives name, and no other: each takes the
values of the inputs its roles are bound to, in SI units, and integrates. The reader has
refused a binding of another kind than the role needs (:mod:`.document.cases`), so
``verify`` fails on it as ``build`` does; the same rule stands here for an exam that was
not read from a document.
"""

from __future__ import annotations

import functools
import traceback
from dataclasses import dataclass
from pathlib import Path

from .defaults import DEFAULT_LIMIT
from .derive.registry import Registry
from .derive.timelimit import within
from .document.cases import case_misfit
from .document.exam import CaseUse, Exam, Input
from .dynamics.simulation import Outcome, Simulation
from .errors import CheckTimeout

__all__ = ("Case", "Simulated", "cases", "run_case", "simulate", "unfinished")


@dataclass(frozen=True)
class Case:
    """A case an exam runs, with the exam's values for it."""

    use: CaseUse
    simulation: Simulation
    inputs: tuple[tuple[str, Input], ...]
    """(symbol as the page writes it, the exam's input) of each value the case takes."""
    values: dict[str, float]
    """Each value in SI units, by the role it is bound to."""
    problem: str | None = None
    """Why the exam's inputs do not fit the case (one of another dimension), if so."""

    @property
    def name(self) -> str:
        """``module.name`` of the case."""
        return self.use.case

    @property
    def id(self) -> str:
        """The exam's name for the run: its box and its figure on the page."""
        return self.use.name

    @property
    def ref(self) -> str:
        """The part whose answers it tests, where its directive stands."""
        return self.use.ref

    @property
    def title(self) -> str:
        return self.use.title or self.simulation.title


@dataclass(frozen=True)
class Simulated:
    """One case run on one exam: the case with its inputs, and what it found."""

    case: Case
    outcome: Outcome

    @property
    def name(self) -> str:
        return self.case.name

    @property
    def simulation(self) -> Simulation:
        return self.case.simulation

    @property
    def inputs(self) -> tuple[tuple[str, Input], ...]:
        return self.case.inputs

    @property
    def id(self) -> str:
        return self.case.id

    @property
    def ref(self) -> str:
        return self.case.ref

    @property
    def title(self) -> str:
        return self.case.title


def _case(exam: Exam, use: CaseUse, simulation: Simulation) -> Case:
    bound = dict(use.bindings)
    used = [(role, exam.input(bound.get(role.name, ""))) for role in simulation.roles]
    declared = [(role, inp) for role, inp in used if inp is not None]
    values = {role.name: float(i.number.rational() * i.unit.factor) for role, i in declared}
    problems = [p for p in (case_misfit(r, i) for r, i in declared) if p is not None]
    problems += [f"the role {r.name} is bound to no input of the exam" for r, i in used if not i]
    shown = tuple((role.symbol, inp) for role, inp in declared)
    return Case(use, simulation, shown, values, problems[0] if problems else None)


def cases(exam: Exam, registry: Registry) -> list[Case]:
    """The cases ``exam`` names, in its order, with its bindings; none if it names none."""
    return [_case(exam, use, registry.simulations[use.case]) for use in exam.cases]


def simulate(exam: Exam, registry: Registry, limit: float = DEFAULT_LIMIT) -> list[Simulated]:
    """Every case of ``exam``, run here (the build runs them in the process pool)."""
    return [Simulated(c, run_case(c, limit)) for c in cases(exam, registry)]


def unfinished(reason: str) -> Outcome:
    """The outcome of a case whose integration could not finish, and why."""
    return Outcome((), (), f"the integration {reason}")


def run_case(case: Case, limit: float) -> Outcome:
    """The case integrated with its exam's values. One that cannot be with them (or not
    within ``limit`` seconds) is a failed outcome, not a crashed build."""
    if case.problem is not None:
        return Outcome((), (), case.problem)
    try:
        outcome: Outcome = within(limit, functools.partial(case.simulation.run, case.values))
    except CheckTimeout as timeout:
        return unfinished(str(timeout))
    except OverflowError as error:  # 'math range error' alone says neither what nor where
        return Outcome((), (), f"the case cannot be integrated with these values: {_where(error)}")
    except Exception as error:  # a case is an author's code: whatever it raises is its failure
        return Outcome((), (), f"the case cannot be integrated with these values: {error}")
    return outcome


def _where(error: OverflowError) -> str:
    """An overflow in a case's own code, said with the line that overflowed."""
    frames = traceback.extract_tb(error.__traceback__)
    last = frames[-1] if frames else None
    at = f" in {Path(last.filename).name}, line {last.lineno} ({last.name})" if last else ""
    return f"a number grew past the largest a float holds, about 1.8e308 ({error}){at}"
