"""A line bound to no step in particular (``step``, or no ``:N:`` option at all): the step
of the derivations that it states, found by search.

The candidates are the equations of every step of the project's derivations: those of
the derivations the exam names elsewhere (a binding, a formula, a claim) first. A cheap
fingerprint comes first: a candidate must name the same symbols as the line (after each
derivation's definitions). Then the proof, by the rule an explicit binding is checked by
(:func:`..derive.equivalence.equivalent`, under the derivation's positive expressions),
the candidates most like the line as written first (a side in common). The first proven
candidate is the line's step: any proven one states the same thing.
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


#: Per registry (one a process), each derivation's candidates with their definitions put
#: in and their symbols: a line's search then substitutes and compares nothing twice.
_PREPARED: dict[
    int, list[tuple[Derivation, list[tuple[str, tuple[sp.Expr, sp.Expr], frozenset[sp.Symbol]]]]]
] = {}


def _prepared(
    checker: Checker,
) -> list[tuple[Derivation, list[tuple[str, tuple[sp.Expr, sp.Expr], frozenset[sp.Symbol]]]]]:
    key = id(checker.registry)
    if key not in _PREPARED:
        prepared = []
        for derivation in checker.registry.derivations.values():
            definitions = checker.registry.definitions.get(derivation.name, {})
            equations = []
            for step in derivation.steps:
                for number, equation in enumerate(step.result, 1):
                    goal = (equation.lhs.subs(definitions), equation.rhs.subs(definitions))
                    binding = f"{derivation.name}/{step.name}[{number}]"
                    equations.append((binding, goal, _symbols(goal)))
            prepared.append((derivation, equations))
        _PREPARED[key] = prepared
    return _PREPARED[key]


def _ordered(
    checker: Checker,
) -> Iterator[tuple[Derivation, list[tuple[str, tuple[sp.Expr, sp.Expr], frozenset[sp.Symbol]]]]]:
    """The prepared derivations: those the exam names elsewhere first (a line most likely
    states a step of those), then the others."""
    named = set(checker.exam.derivations)
    prepared = _prepared(checker)
    yield from (p for p in prepared if p[0].name in named)
    yield from (p for p in prepared if p[0].name not in named)


def _symbols(pair: tuple[sp.Expr, sp.Expr]) -> frozenset[sp.Symbol]:
    return frozenset(s for side in pair for s in side.free_symbols if isinstance(s, sp.Symbol))


def _likeness(mine: tuple[sp.Expr, sp.Expr], goal: tuple[sp.Expr, sp.Expr]) -> int:
    """How much of ``goal`` the line writes as it is: a side in common first (most lines
    state a step in its own form), a side's expression in either place next."""
    same = bool(mine[0] == goal[0] or mine[1] == goal[1])
    crossed = bool(mine[0] == goal[1] or mine[1] == goal[0])
    return 2 * same + crossed


def search_step(checker: Checker, pair: tuple[sp.Expr, sp.Expr]) -> Found:
    """The step whose equation ``pair`` (a line's two sides, as read) states."""
    nearest: tuple[int, sp.Eq] | None = None
    alike: list[
        tuple[int, int, Derivation, str, tuple[sp.Expr, sp.Expr], tuple[sp.Expr, sp.Expr]]
    ] = []
    for derivation, equations in _ordered(checker):
        definitions = checker.registry.definitions.get(derivation.name, {})
        mine = (pair[0].subs(definitions), pair[1].subs(definitions))
        symbols = _symbols(mine)
        for binding, goal, theirs in equations:
            if symbols == theirs:  # the fingerprint: the same symbols
                alike.append((-_likeness(mine, goal), len(alike), derivation, binding, mine, goal))
                continue
            shared = len(symbols & theirs)
            if nearest is None or shared > nearest[0]:
                nearest = (shared, sp.Eq(*goal, evaluate=False))
    # The proofs, the candidates most like the line first: the first proven is its step.
    for _, _, derivation, binding, mine, goal in sorted(alike, key=lambda c: c[:2]):
        if equivalent(mine, goal, checker.limit, derivation.positive):
            return Found(binding)
    if alike:  # the same symbols, though no proof: nearer than any other
        return Found(None, sp.Eq(*min(alike, key=lambda c: c[:2])[5], evaluate=False))
    return Found(None, None if nearest is None else nearest[1])
