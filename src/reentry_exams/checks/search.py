"""A line bound to no step in particular (``step``, or no ``:N:`` option at all): the step
of the derivations that it states, found by search.

The candidates are the equations of every step of the project's derivations: those of
the derivations the exam names elsewhere (a binding, a formula, a claim) first. A cheap
fingerprint comes first: a candidate must name the same symbols as the line (after each
derivation's definitions). Then the proof, by the rule an explicit binding is checked by
(:func:`..derive.equivalence.equivalent`, under the derivation's positive expressions).
The first proven candidate is the line's step: any proven one states the same thing.
None proven: the line fails, and the verdict names the candidate nearest to it, the one
sharing the most symbols with it.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import sympy as sp

from ..derive.derivation import Derivation
from ..derive.equivalence import equivalent
from .context import Checker

__all__ = ("SEARCHED", "Found", "search_step")

#: The binding that asks for the search.
SEARCHED = "step"


@dataclass(frozen=True, slots=True)
class Found:
    """The binding of the step a line states, or None, and the nearest candidate."""

    binding: str | None
    nearest: sp.Eq | None = None


def _candidates(checker: Checker) -> Iterator[tuple[Derivation, str, sp.Eq]]:
    """Every step's equations: of the derivations the exam names elsewhere first (a line
    most likely states a step of those), then of the others."""
    registry = checker.registry.derivations
    named = [n for n in checker.exam.derivations if n in registry]
    ordered = [*named, *(n for n in registry if n not in named)]
    for derivation in (registry[n] for n in ordered):
        for step in derivation.steps:
            for number, equation in enumerate(step.result, 1):
                yield derivation, f"{derivation.name}/{step.name}[{number}]", equation


def _symbols(pair: tuple[sp.Expr, sp.Expr]) -> frozenset[sp.Symbol]:
    return frozenset(s for side in pair for s in side.free_symbols if isinstance(s, sp.Symbol))


def search_step(checker: Checker, pair: tuple[sp.Expr, sp.Expr]) -> Found:
    """The step whose equation ``pair`` (a line's two sides, as read) states."""
    nearest: tuple[int, sp.Eq] | None = None
    for derivation, binding, equation in _candidates(checker):
        definitions = checker.registry.definitions.get(derivation.name, {})
        mine = (pair[0].subs(definitions), pair[1].subs(definitions))
        goal = (equation.lhs.subs(definitions), equation.rhs.subs(definitions))
        if _symbols(mine) != _symbols(goal):
            shared = len(_symbols(mine) & _symbols(goal))
            if nearest is None or shared > nearest[0]:
                nearest = (shared, equation)
            continue
        if equivalent(mine, goal, checker.limit, derivation.positive):
            return Found(binding)
        if nearest is None or len(_symbols(mine)) + 1 > nearest[0]:
            nearest = (len(_symbols(mine)) + 1, equation)  # the same symbols: nearest of all
    return Found(None, None if nearest is None else nearest[1])
