"""Whether one equation of a line holds: against a derivation step, as an identity, or as a
substitution of a quoted number's values into its formula."""

from __future__ import annotations

import re

import sympy as sp

from ..derive.equivalence import equivalent, vanishes
from ..derive.timelimit import within
from ..latex.reading import Reading
from ..latex.text import Text
from . import wording
from .bindings import value_of
from .context import Checker

__all__ = ("pair_holds",)

_STEP = re.compile(r"^(?P<derivation>[\w-]+)/(?P<step>[\w-]+)(?:\[(?P<line>\d+)\])?$")


def pair_holds(checker: Checker, reading: Reading, index: int, binding: str) -> tuple[bool, Text]:
    """Whether equation ``index`` of the line holds, as ``binding`` says to check it."""
    if binding.startswith("@"):
        return _substitution_holds(checker, reading, index, binding[1:])
    pair = reading.pairs()[index]
    if binding == "identity":
        return _identity_holds(checker, pair)
    match = _STEP.match(binding)
    if match is None:
        raise KeyError(binding)
    derivation = checker.registry.derivations[match["derivation"]]
    target = derivation.step(match["step"]).result[int(match["line"] or 0)]
    definitions = checker.registry.definitions.get(derivation.name, {})
    mine = (pair[0].subs(definitions), pair[1].subs(definitions))
    goal = (target.lhs.subs(definitions), target.rhs.subs(definitions))
    holds = equivalent(mine, goal, checker.limit, derivation.positive)
    return holds, wording.equivalent_to(binding, target, holds)


def _identity_holds(checker: Checker, pair: tuple[sp.Expr, sp.Expr]) -> tuple[bool, Text]:
    registry = checker.registry
    difference = (pair[0] - pair[1]).subs(registry.all_definitions).doit()
    if vanishes(difference, checker.limit, registry.all_positive):
        return True, wording.identity(True)
    residual = within(checker.limit, lambda: sp.simplify(difference))
    return False, wording.identity(False, residual)


def _substitution_holds(
    checker: Checker, reading: Reading, index: int, id: str
) -> tuple[bool, Text]:
    """A line that substitutes numbers: with the formula's inputs and result in place, it holds.

    The quoted number and the formula's result symbol become the recomputed
    value, the formula's arguments their values; every other number stays
    as written. What remains must be an identity.
    """
    block = checker.exam.number(id)
    if block is None or block.formula is None:
        raise KeyError(f"@{id}")
    formula = checker.registry.formulas[block.formula]
    by_name = {str(s): s for s in formula.arguments}
    points = {by_name[n]: value_of(checker.exam, bound).point for n, bound in block.arguments}
    value = formula.expression.subs({s: sp.Float(points[s], 40) for s in points})
    mapping: dict[sp.Expr, sp.Expr] = {s: sp.Float(points[s], 40) for s in points}
    mapping[formula.result] = value
    held = {
        symbol: value if str(symbol).split(" ")[0] == block.number.text else number
        for symbol, number in reading.numbers.items()
    }
    definitions = checker.registry.all_definitions
    pair = reading.held_pairs()[index]
    # A side that is one symbol names the result: V_{F,1} = 8000 exp(...).
    sides = [
        value
        if side.is_Symbol and side not in held
        else side.xreplace(held).subs(definitions).subs(mapping)
        for side in pair
    ]
    difference = (sides[0] - sides[1]).doit()
    size = abs(complex(difference.evalf(30))) if not difference.free_symbols else None
    holds = (
        size is not None and size < 1e-20 * max(1.0, abs(complex(value.evalf(30))))
    ) or vanishes(difference, checker.limit, checker.registry.all_positive)
    if holds:
        return True, wording.substitution(block, None)
    difference = within(checker.limit, lambda: sp.simplify(difference))
    return False, wording.substitution(block, difference)
