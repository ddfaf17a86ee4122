"""Every name a document uses, resolved while it is read: a name that resolves to nothing
makes the document malformed, before any check runs.

Resolved here: ids and anchors (each once), inputs, earlier numbers, formulas and
their arguments, claims, derivation steps, plots and their parameters. What the
checks will rest on follows: the derivations the document uses.
"""

from __future__ import annotations

import re
from collections.abc import Iterator

from ..derive.registry import Registry
from ..latex.tokens import canonical, split_chain
from .context import Context
from .drawn_values import check_figure_value
from .model import (
    Block,
    ClaimBlock,
    EquationBlock,
    FigureBlock,
    NumberBlock,
    Prose,
    input_named,
    of_kind,
)

__all__ = ("check_references", "derivations_used")

_STEP = re.compile(r"^(?P<derivation>[\w-]+)/(?P<step>[\w-]+)(?:\[(?P<line>\d+)\])?$")
_LITERAL = re.compile(r"^[+-]?\d")


def _check_anchors(context: Context) -> None:
    """Each heading id, equation number, figure name and claim part at most once, and no two
    that the report would give the same anchor."""
    first: dict[str, tuple[str, int]] = {}
    for block in context.blocks:
        if block.noun is None:
            continue
        line = block.location.line
        if block.anchor in first:
            other, at = first[block.anchor]
            if other == block.called:
                raise context.error(line, f"{block.called} is already used at line {at}")
            raise context.error(
                line,
                f"{block.called} and {other} (line {at}) would share the id "
                f"{block.anchor!r}: name them apart",
            )
        first[block.anchor] = (block.called, line)


_NUMBERED = re.compile(r"^\((\d+)\)$")


def _check_order(context: Context) -> None:
    """Equations numbered ``(N)`` stand in the order of their numbers: two exchanged labels
    would otherwise pass, each equation checked under the other's number."""
    last: tuple[int, str, int] | None = None
    for block in context.blocks:
        if not isinstance(block, EquationBlock) or not (match := _NUMBERED.match(block.label)):
            continue
        number = int(match.group(1))
        if last is not None and number <= last[0]:
            raise context.error(
                block.location.line,
                f"equation {block.label} stands after equation {last[1]} (line {last[2]}): "
                "equations are numbered in the order they stand",
            )
        last = (number, block.label, block.location.line)


def _check_value(context: Context, name: str, bound: str, line: int, seen: dict[str, int]) -> None:
    if bound.startswith("@"):
        if bound[1:] not in seen:
            raise context.error(line, f"{name}={bound}: no earlier number has id {bound[1:]!r}")
    elif not _LITERAL.match(bound) and not any(i.name == bound for i in context.inputs):
        raise context.error(
            line, f"{name}={bound}: undeclared input {bound!r} (declare it in {{inputs}})"
        )


def _check_formula(context: Context, block: NumberBlock) -> None:
    formula = context.registry.formulas.get(block.formula or "")
    line = block.location.line
    if formula is None:
        known = ", ".join(sorted(context.registry.formulas))
        raise context.error(line, f"no formula {block.formula!r} in derivations/ (known: {known})")
    takes = [str(s) for s in formula.arguments]
    given = [name for name, _ in block.arguments]
    unknown = [name for name in given if name not in takes]
    if unknown:
        raise context.error(
            line,
            f"formula {block.formula} takes no argument {unknown[0]!r} "
            f"(it takes {', '.join(takes)})",
        )
    missing = sorted(set(takes) - set(given))
    if missing:
        raise context.error(line, f"formula {block.formula} also needs {', '.join(missing)}")


def _check_numbers(context: Context) -> None:
    seen: dict[str, int] = {}
    for block in context.blocks:
        if isinstance(block, FigureBlock):
            for name, bound in block.arguments:
                check_figure_value(context, block, name, bound, seen)
        if not isinstance(block, NumberBlock):
            continue
        line = block.location.line
        if block.id in seen:
            raise context.error(
                line, f"number id {block.id!r} is already used at line {seen[block.id]}"
            )
        seen[block.id] = line
        if block.input is not None and not any(i.name == block.input for i in context.inputs):
            raise context.error(
                line, f"undeclared input {block.input!r} (declare it in {{inputs}})"
            )
        if block.same_as is not None and block.same_as not in seen:
            raise context.error(line, f":same-as: {block.same_as!r} names no earlier number")
        for name, bound in block.arguments:
            _check_value(context, name, bound, line, seen)
        if block.formula is not None:
            _check_formula(context, block)
        if block.symbol is not None and not any(
            canonical(e.latex) == canonical(block.symbol) for e in context.symbols
        ):
            raise context.error(line, f":symbol: {block.symbol!r} is not declared in {{symbols}}")


def _step_problem(registry: Registry, binding: str) -> str | None:
    """Why ``derivation/step[line]`` names no equation of a step, or None if it does."""
    match = _STEP.match(binding)
    if match is None:
        return (
            f"binding {binding!r}: expected derivation/step[line], identity, "
            "step, @number or unchecked <reason>"
        )
    derivation = registry.derivations.get(match["derivation"])
    if derivation is None:
        return f"no derivation {match['derivation']!r} in derivations/"
    if all(step.name != match["step"] for step in derivation.steps):
        return f"derivation {derivation.name!r} has no step {match['step']!r}"
    count = len(derivation.step(match["step"]).result)
    line = int(match["line"] or 1)
    if line < 1:
        return f"binding {binding!r}: a step's lines are numbered from 1, as the document's are"
    if line > count:
        return f"step {binding} has {count} equations"
    return None


def _bound(context: Context) -> Iterator[tuple[tuple[str, ...], int]]:
    """(bindings, line) of every display line and every inline relation."""
    for block in context.blocks:
        for line in block.lines if isinstance(block, EquationBlock) else ():
            yield line.bindings, line.location.line
        for relation in block.relations if isinstance(block, Prose | ClaimBlock) else ():
            if relation.display:
                raise context.error(
                    relation.location.line,
                    f"the display math $${relation.latex}$$ is a relation: write it as an "
                    "{equation} directive, which says what it is checked against",
                )
            if len(split_chain(relation.latex)) < 2:
                raise context.error(
                    relation.location.line,
                    f"a binding follows ${relation.latex}$, which has no '=' to check",
                )
            yield relation.bindings, relation.location.line


def _check_bindings(context: Context) -> None:
    # A number a line ends in is bound by the reader to its own line (``NumberBlock.ends``).
    formulas = {b.id for b in of_kind(context.blocks, NumberBlock) if b.formula or b.ends}
    inputs = {i.name for i in context.inputs}
    for bindings, line in _bound(context):
        for binding in bindings:
            if binding in ("identity", "step") or binding.startswith("unchecked "):
                continue
            problem: str | None
            if binding == "unchecked":
                problem = "unchecked needs its reason: unchecked <why it is not checked>"
            elif (name := input_named(binding)) is not None:
                known = ", ".join(sorted(inputs)) or "none"
                problem = (
                    None if name in inputs else f"{binding}: no input {name!r} (known: {known})"
                )
            elif not binding.startswith("@"):
                problem = _step_problem(context.registry, binding)
            elif binding[1:] not in formulas:
                problem = f"{binding}: no number with a :formula: has this id"
            else:
                problem = None
            if problem is not None:
                raise context.error(line, problem)


def _check_claims(context: Context) -> None:
    claims = context.registry.claims
    for block in of_kind(context.blocks, ClaimBlock):
        if block.test is not None and block.test not in claims:
            known = ", ".join(sorted(claims))
            raise context.error(
                block.location.line, f"no claim {block.test!r} in derivations/ (known: {known})"
            )


def _check_plots(context: Context) -> None:
    plots = context.registry.plots
    for block in of_kind(context.blocks, FigureBlock):
        line = block.location.line
        if block.plot is None:
            continue
        if block.plot not in plots:
            known = ", ".join(sorted(plots)) or "none"
            raise context.error(line, f"no plot {block.plot!r} in derivations/ (known: {known})")
        plot = plots[block.plot]
        names = [name for name, _ in block.arguments]
        unknown = [n for n in names if n not in plot.units]
        needed = [n for n in plot.required() if n not in names]
        if unknown or needed:
            raise context.error(
                line,
                f"plot {block.plot} takes {', '.join(plot.units)}; "
                f":with: gives {', '.join(names) or 'none'}",
            )


def check_references(context: Context) -> None:
    """Every anchor once, every name resolved; raises the first :class:`DocumentError`."""
    _check_anchors(context)
    _check_order(context)
    _check_numbers(context)
    _check_bindings(context)
    _check_claims(context)
    _check_plots(context)


def _uses(block: Block, registry: Registry) -> Iterator[str]:
    """The derivations one block's checks rest on."""
    if isinstance(block, EquationBlock | Prose | ClaimBlock):
        lines = block.lines if isinstance(block, EquationBlock) else block.relations
        bindings = (b for line in lines for b in line.bindings)
        yield from (b.split("/")[0] for b in bindings if _STEP.match(b))
    if isinstance(block, NumberBlock) and block.formula in registry.formulas:
        yield registry.formulas[block.formula].derivation
    if isinstance(block, ClaimBlock) and block.test is not None:
        yield from registry.owners.get(block.test, ())


def derivations_used(context: Context) -> tuple[str, ...]:
    """The derivations the document's checks rest on, in the order it first uses them."""
    names = (name for block in context.blocks for name in _uses(block, context.registry))
    return tuple(dict.fromkeys(n for n in names if n in context.registry.derivations))
