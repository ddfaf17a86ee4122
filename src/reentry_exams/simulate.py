"""The dynamics stage: each simulated case of the derivations, run on an exam's inputs.

A case applies to an exam whose inputs table declares every input it uses (by name); it
reads their values in SI units, as the table writes them, and integrates. The reader has
refused a row of another kind than the case needs (:mod:`.document.drawn_values`), so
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
from .document.drawn_values import case_misfit
from .document.exam import Exam, Input
from .dynamics.simulation import Outcome, Simulation
from .errors import CheckTimeout

__all__ = ("Case", "Simulated", "cases", "run_case", "simulate", "unfinished")


@dataclass(frozen=True)
class Simulated:
    """One case run on one exam: the inputs it took, and what it found."""

    name: str
    """``module.name`` of the case."""
    simulation: Simulation
    inputs: tuple[tuple[str, Input], ...]
    """(symbol as the page writes it, the exam's input) of each value the case used."""
    outcome: Outcome


@dataclass(frozen=True)
class Case:
    """A case that applies to an exam, with the exam's values for it."""

    name: str
    simulation: Simulation
    inputs: tuple[tuple[str, Input], ...]
    values: dict[str, float]
    """Each input's value in SI units, by its name in the inputs table."""
    problem: str | None = None
    """Why the exam's inputs do not fit the case (a row of another dimension), if so."""


def cases(exam: Exam, registry: Registry) -> list[Case]:
    """Every case whose inputs ``exam`` declares."""
    found = []
    for name, simulation in sorted(registry.simulations.items()):
        used = [(i, exam.input(i.name)) for i in simulation.inputs]
        declared = [(wanted, inp) for wanted, inp in used if inp is not None]
        if len(declared) != len(used):
            continue
        values = {i.name: float(i.number.rational() * i.unit.factor) for _, i in declared}
        problems = [p for p in (case_misfit(w, i) for w, i in declared) if p is not None]
        shown = tuple((wanted.symbol, inp) for wanted, inp in declared)
        found.append(Case(name, simulation, shown, values, problems[0] if problems else None))
    return found


def simulate(exam: Exam, registry: Registry, limit: float = DEFAULT_LIMIT) -> list[Simulated]:
    """Every case of ``exam``, run here (the build runs them in the process pool)."""
    return [
        Simulated(c.name, c.simulation, c.inputs, run_case(c, limit)) for c in cases(exam, registry)
    ]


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
