"""A line bound to no step in particular (``step``, or no ``:N:`` option at all): the step
of the derivations that it states, found by search.

The candidates are the equations of every step of the project's derivations: those of
the derivations the exam names elsewhere (a binding, a formula, a claim) first. A cheap
fingerprint comes first: a candidate must name the same symbols as the line (after each
derivation's definitions). Then the proof, by the rule an explicit binding is checked by
(:func:`..derive.equivalence.equivalent`, under the derivation's positive expressions),
the candidates most like the line as written first (a side in common; the rule's cheap
stage for all of them before its whole for any), and of those the
ones of the derivations that the line's neighbours in its part name. The first proven
candidate is the line's step: any proven one states the same thing.
None proven, the line may still hold for every value of its symbols (the chain rule
``\\frac{dV}{dt} = \\frac{dV}{ds}\\frac{ds}{dt}``, ``\\rho_0 e^{-\\beta h} =
\\rho_0 e^{-h/H}`` with ``H = 1/\\beta`` defined): it is then checked as an identity, as the
binding ``identity`` would check it, and needs none. Otherwise the line fails, and the
verdict names the candidate nearest to it, the one sharing the most symbols with it.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..derive.derivation import Derivation
from ..derive.equivalence import equivalent, plainly_equivalent, vanishes
from ..document.exam import Exam
from ..document.model import ClaimBlock, EquationBlock, EquationLine, Heading, Prose, Relation
from ..errors import CheckTimeout
from .context import Checker

__all__ = ("SEARCHED", "Found", "nearby", "search_step")

#: The binding that asks for the search.
SEARCHED = "step"
#: What a searched line that no step states but that holds identically is checked as.
IDENTITY = "identity"


@dataclass(frozen=True, slots=True)
class Found:
    """The binding of the step a line states, or None, and the nearest candidate."""

    binding: str | None
    nearest: sp.Eq | None = None


#: The two sides of an equation.
Pair = tuple[sp.Expr, sp.Expr]
#: A candidate: its binding, its two sides with the derivation's definitions put in, and
#: its symbols.
Candidate = tuple[str, tuple[sp.Expr, sp.Expr], frozenset[sp.Symbol]]
#: Per registry (one a process) and derivation, its candidates, prepared the first time a
#: search reaches it: a line's search then substitutes and compares nothing twice.
_PREPARED: dict[tuple[int, str], list[Candidate]] = {}


def _prepared(checker: Checker, derivation: Derivation) -> list[Candidate]:
    key = (id(checker.registry), derivation.name)
    if key not in _PREPARED:
        definitions = checker.registry.definitions.get(derivation.name, {})
        equations = []
        for step in derivation.steps:
            for number, equation in enumerate(step.result, 1):
                goal = (equation.lhs.subs(definitions), equation.rhs.subs(definitions))
                equations.append((f"{derivation.name}/{step.name}[{number}]", goal, _symbols(goal)))
        _PREPARED[key] = equations
    return _PREPARED[key]


def nearby(exam: Exam, line: int) -> tuple[str, ...]:
    """The derivations that explicit bindings of the part holding ``line`` name, nearest
    first: a line most likely states a step of the derivation its neighbours use."""
    part = ""
    found: list[tuple[int, str, str]] = []
    parts: dict[int, str] = {}
    for block in exam.blocks:
        if isinstance(block, Heading):
            part = block.id
        written_lines: list[EquationLine | Relation] = []
        if isinstance(block, EquationBlock):
            written_lines += block.lines
        if isinstance(block, Prose | ClaimBlock):
            written_lines += block.relations
        for written in written_lines:
            parts[written.location.line] = part
            for binding in written.bindings:
                if "/" in binding and not binding.startswith(("@", "unchecked")):
                    found.append((written.location.line, part, binding.split("/")[0]))
    here = parts.get(line, "")
    near = sorted((abs(at - line), name) for at, where, name in found if where == here)
    return tuple(dict.fromkeys(name for _, name in near))


def _symbols(pair: tuple[sp.Expr, sp.Expr]) -> frozenset[sp.Symbol]:
    return frozenset(s for side in pair for s in side.free_symbols if isinstance(s, sp.Symbol))


def _likeness(mine: tuple[sp.Expr, sp.Expr], goal: tuple[sp.Expr, sp.Expr]) -> int:
    """How much of ``goal`` the line writes as it is: a side in common first (most lines
    state a step in its own form), a side's expression in either place next."""
    same = bool(mine[0] == goal[0] or mine[1] == goal[1])
    crossed = bool(mine[0] == goal[1] or mine[1] == goal[0])
    return 2 * same + crossed


def _round(
    checker: Checker, pair: tuple[sp.Expr, sp.Expr], derivations: list[Derivation]
) -> tuple[Found, tuple[int, sp.Eq] | None]:
    """The first proven candidate of ``derivations``, those most like the line first; or
    none, with the nearest candidate and how near it is."""
    nearest: tuple[int, sp.Eq] | None = None
    alike: list[tuple[int, int, int, Derivation, str, Pair, Pair]] = []
    for rank, derivation in enumerate(derivations):
        definitions = checker.registry.definitions.get(derivation.name, {})
        mine = (pair[0].subs(definitions), pair[1].subs(definitions))
        symbols = _symbols(mine)
        for binding, goal, theirs in _prepared(checker, derivation):
            if symbols == theirs:  # the fingerprint: the same symbols
                alike.append(
                    (-_likeness(mine, goal), rank, len(alike), derivation, binding, mine, goal)
                )
                continue
            shared = len(symbols & theirs)
            if nearest is None or shared > nearest[0]:
                nearest = (shared, sp.Eq(*goal, evaluate=False))
    alike.sort(key=lambda c: c[:3])
    # The cheap stage of the rule for every candidate first (a line usually states its
    # step in a form that differs by a plain factor), then the whole rule.
    for proof in (plainly_equivalent, equivalent):
        for _, _, _, derivation, binding, mine, goal in alike:
            if proof(mine, goal, checker.limit, derivation.positive):
                return Found(binding), None
    if alike:  # the same symbols, though no proof: nearer than any other
        return Found(None), (
            len(pair[0].free_symbols | pair[1].free_symbols) + 1,
            sp.Eq(*alike[0][6], evaluate=False),
        )
    return Found(None), nearest


def search_step(
    checker: Checker, pair: tuple[sp.Expr, sp.Expr], prefer: tuple[str, ...] = ()
) -> Found:
    """The step whose equation ``pair`` (a line's two sides, as read) states: among the
    derivations ``prefer`` names first (the line's neighbours'), then the exam's, then
    the others; in each round the candidates most like the line first."""
    registry = checker.registry.derivations
    first = [n for n in dict.fromkeys((*prefer, *checker.exam.derivations)) if n in registry]
    rest = [n for n in registry if n not in first]
    nearest: tuple[int, sp.Eq] | None = None
    for names in (first, rest):
        found, near = _round(checker, pair, [registry[n] for n in names])
        if found.binding is not None:
            return found
        if near is not None and (nearest is None or near[0] > nearest[0]):
            nearest = near
    if _identically(checker, pair):  # no step states it, and it needs none
        return Found(IDENTITY)
    return Found(None, None if nearest is None else nearest[1])


def _identically(checker: Checker, pair: Pair) -> bool:
    """Whether the two sides are equal for every value of their symbols, as the binding
    ``identity`` proves it (every derivation's definitions put in); a proof that runs out
    of time proves nothing."""
    registry = checker.registry
    difference = (pair[0] - pair[1]).subs(registry.all_definitions).doit()
    try:
        return vanishes(difference, checker.limit, registry.all_positive)
    except CheckTimeout:
        return False
