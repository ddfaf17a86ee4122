"""What a derivation's steps rest on besides the engine's own algebra: the assumptions,
definitions and identities its substitutions cite (:mod:`.reasons`), refused when the
module loads if they cannot carry a substitution, named when a replacement follows from
none of them, and collected along a step's chain for the verdicts that rest on it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..errors import DerivationError
from .operations import Given, Neglect, Substitute
from .reasons import Assumption, Definition

if TYPE_CHECKING:
    from .derivation import Derivation, Step

__all__ = ("check_reasons", "named", "rests_on")


def check_reasons(derivation: Derivation, index: int) -> None:
    """Refuse, when the module loads, a substitution resting on an assumption this
    derivation does not list or that states no math, or on a definition of a symbol
    that already means something where it is used (in the equations it works on, a step
    it uses, a given equation before it: a definition there would be a claim, not a
    name) or that the derivation defines otherwise elsewhere."""
    step = derivation.steps[index]
    assert isinstance(step.operation, Substitute)
    where = f"derivation {derivation.name!r}, step {step.name!r}"
    for reason in step.operation.reasons:
        if isinstance(reason, Assumption) and reason not in derivation.assumptions:
            raise DerivationError(
                f"{where}: the assumption {reason.name!r} is not among the derivation's "
                "assumptions; list it there, so that the report shows it"
            )
        if isinstance(reason, Assumption) and not reason.math:
            raise DerivationError(
                f"{where}: the assumption {reason.name!r} states no math (math=...), so "
                "no substitution can follow from it"
            )
        if isinstance(reason, Definition):
            before = [s for s in derivation.steps[:index] if isinstance(s.operation, Given)]
            used = [eq for s in step.operation.uses for eq in s.result]
            meaning = [*derivation.input_of(index), *used, *(eq for s in before for eq in s.result)]
            other = derivation._defined.setdefault(reason.symbol, reason)
            if other.value != reason.value:
                raise DerivationError(
                    f"{where}: {reason.symbol} is defined twice, as {other.value} and as "
                    f"{reason.value}: a symbol is defined once"
                )
            if any(reason.symbol in eq.free_symbols for eq in meaning):
                raise DerivationError(
                    f"{where}: {reason.symbol} already stands in the equations before "
                    "this step, so a definition cannot name it; say what the "
                    "substitution rests on as an Assumption, or cite a step with using="
                )


def named(substitute: Substitute) -> str:
    """What a substitution says it rests on, for a replacement that follows from none of it."""
    named = [f"step {used.ref}" for used in substitute.uses]
    for reason in substitute.reasons:
        if isinstance(reason, Assumption):
            named.append(f"the assumption {reason.name!r}")
        elif isinstance(reason, Definition):
            named.append(f"the definition of {reason.symbol}")
        else:
            named.append("an identity, which this replacement is not")
    return ", ".join(named)


def rests_on(derivation: Derivation, step: Step) -> tuple[Assumption, ...]:
    """The assumptions ``step``'s result rests on: those its operation and the steps
    before it (its input, and the steps its substitutions use) name, in the order the
    derivation lists them."""
    found: dict[Assumption, None] = {}
    seen: set[int] = set()
    todo = [(derivation, step)]
    while todo:
        owner, current = todo.pop()
        if id(current) in seen:
            continue
        seen.add(id(current))
        operation = current.operation
        if isinstance(operation, Neglect):
            found[operation.assumption] = None
        if isinstance(operation, Substitute):
            found.update((r, None) for r in operation.reasons if isinstance(r, Assumption))
            todo.extend((u.owner, u) for u in operation.uses if u.owner is not None)
        index = owner.steps.index(current)
        if not isinstance(operation, Given) and index > 0:
            before = current.source or owner.steps[index - 1]
            todo.append((owner, before))
    listed = derivation.assumptions
    return tuple(sorted(found, key=lambda a: listed.index(a) if a in listed else len(listed)))
