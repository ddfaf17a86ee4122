"""Equation lines, display or inline: each ``=`` against what its binding says, and errata."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import sympy as sp

from ..derive.timelimit import within
from ..document.model import ClaimBlock, EquationBlock, EquationLine, Prose, input_named, slug
from ..errors import CheckTimeout, ReadingError
from ..latex.difference import changes, pair_text, replaced, same_changes, shown
from ..latex.misreading import rewrites
from ..latex.reading import Reading, read_equation
from ..latex.suggest import nearest
from ..latex.text import Text
from . import substitution_wording, wording
from .context import Checker
from .numbers import number_verdict
from .relations import Outcome, bound_to, expected_symbols, pair_holds, quotes_input
from .search import SEARCHED, Found, nearby, search_step
from .verdict import Check, Status

__all__ = ("check_equation", "check_relations", "unfinished")


def _written(
    checker_root: Path, block: EquationBlock | Prose | ClaimBlock
) -> Iterator[tuple[str, EquationLine, dict[str, Any]]]:
    """(id base, line, what its checks share) of each display line or inline relation.

    A display line's base is its equation's label and its line in the equation,
    ``equation-28-2``; an inline relation's is its name, ``relation-4b-3f9a2c-1``: the part,
    a digest of its LaTeX, and which repeat of it in the part it is
    (:func:`..document.prose.relation_name`). A check adds which ``=`` of the line it is. No
    base holds a line of the file, so text inserted above leaves every id."""
    if isinstance(block, EquationBlock):
        for number, line in enumerate(block.lines, 1):
            common: dict[str, Any] = dict(
                kind="equation",
                ref=block.label,
                where=line.location.where(checker_root),
                block=block.anchor,
                line=number,
                latex=line.latex,
            )
            yield f"equation-{slug(block.label)}-{number}", line, common
        return
    for number, relation in enumerate(block.relations, 1):
        common = dict(
            kind="relation",
            ref=relation.ref,
            where=relation.location.where(checker_root),
            block=block.anchor,
            line=number,
            latex=relation.latex,
        )
        line = EquationLine(relation.latex, relation.location, relation.bindings)
        yield f"relation-{relation.name}", line, common


def check_equation(checker: Checker, block: EquationBlock) -> list[Check]:
    """The checks of every line of ``block``, one per ``=`` of each line."""
    return [
        c
        for base, line, common in _written(checker.root, block)
        for c in _check_line(checker, base, line, common)
    ]


def check_relations(checker: Checker, block: Prose | ClaimBlock) -> list[Check]:
    """The checks of every inline relation of ``block``'s prose, one per ``=``."""
    return [
        c
        for base, line, common in _written(checker.root, block)
        for c in _check_line(checker, base, line, common)
    ]


def unfinished(root: Path, block: EquationBlock | Prose | ClaimBlock, reason: str) -> list[Check]:
    """The checks of ``block`` when their computation could not finish: each failed, why."""
    return [
        Check(
            id=f"{base}-{pair}",
            pair=pair,
            status=Status.FAILED,
            detail=wording.unfinished(reason),
            **common,
        )
        for base, line, common in _written(root, block)
        for pair in range(1, max(1, len(line.bindings)) + 1)
    ]


def _read(checker: Checker, latex: str) -> tuple[Reading | None, str | None]:
    try:
        return within(checker.limit, lambda: read_equation(latex, checker.exam.symbols)), None
    except (ReadingError, CheckTimeout) as error:
        return None, wording.unreadable(error)


def _check_line(
    checker: Checker, base: str, line: EquationLine, common: dict[str, Any]
) -> list[Check]:
    reading, error = _read(checker, line.latex)
    pairs = reading.pairs() if reading else []
    if len(line.bindings) == 1 and line.bindings[0].startswith("unchecked"):  # the whole line
        reason = line.bindings[0].removeprefix("unchecked").strip()
        shown = None if len(pairs) != 1 else f"{sp.latex(pairs[0][0])} = {sp.latex(pairs[0][1])}"
        return [
            Check(
                id=f"{base}-1",
                pair=1,
                status=Status.UNCHECKED,
                parsed=shown,
                detail=wording.unchecked(reason),
                **common,
            )
        ]
    if reading and len(pairs) != len(line.bindings):
        return [
            Check(
                id=f"{base}-1",
                pair=1,
                status=Status.FAILED,
                parsed=" = ".join(sp.latex(side) for side in reading.sides),
                detail=wording.count_mismatch(len(pairs), len(line.bindings)),
                **common,
            )
        ]
    checks = []
    for index, binding in enumerate(line.bindings):
        pair = pairs[index] if index < len(pairs) else None
        shown = None if pair is None else f"{sp.latex(pair[0])} = {sp.latex(pair[1])}"
        dimension = reading.dimension if reading else None
        own = dict(common, id=f"{base}-{index + 1}", pair=index + 1, parsed=shown)
        own["dimension"] = dimension
        checks.append(_check_pair(checker, line, index, binding, reading, error, own))
    return checks


def _verdict(
    checker: Checker,
    reading: Reading | None,
    index: int,
    binding: str,
    error: str | None,
    correction: bool = False,
    meant: dict[str, str] | None = None,
) -> Outcome:
    if error is not None or reading is None or index >= len(reading.pairs()):
        return Outcome(False, (error or wording.unreadable(),))
    problem = _misreading(checker, reading, index, binding, meant or {})
    if problem is not None:
        return problem
    try:
        outcome = pair_holds(checker, reading, index, binding, correction)
        if outcome.holds or correction:
            return outcome
        return _misread(checker, reading, index, binding) or outcome
    except CheckTimeout as timeout:
        return Outcome(False, wording.equivalence_timed_out(timeout))


def _misreading(
    checker: Checker, reading: Reading, index: int, binding: str, meant: dict[str, str]
) -> Outcome | None:
    """What keeps a line from being checked as read: a symbol the nomenclature does not
    declare (with the symbols it may be a typo of, or the one its correction writes,
    ``meant``), or sides of different dimensions (with the parentheses that would make them
    agree, if some do); None if nothing does."""
    if reading.undeclared:
        expected = expected_symbols(checker, binding)
        table = checker.exam.symbols
        near = [(name, nearest(name, table, expected, meant=meant)) for name in reading.undeclared]
        return Outcome(False, wording.undeclared(near))
    if reading.dimension_error:
        said = _consistent_if(checker, reading, index, binding)
        return Outcome(False, said or wording.inconsistent(reading.dimension_error))
    return None


def _consistent_if(checker: Checker, reading: Reading, index: int, binding: str) -> Text | None:
    """A line inconsistent as read that is consistent once a function's argument has the
    parentheses perhaps meant (``\\sin\\gamma_E\\frac{dV}{dh}``, read as the sine of the
    product): what the parser took in, the line as meant, and whether it then holds."""
    for rewrite in rewrites(reading.latex):
        other, _ = _read(checker, rewrite.latex)
        if other is None or other.undeclared or other.dimension_error:
            continue
        if len(other.pairs()) != len(reading.pairs()):
            continue
        meant = None
        if input_named(binding) is None and index < len(other.pairs()):
            try:
                outcome = pair_holds(checker, other, index, binding)
            except CheckTimeout:
                outcome = Outcome(False, ())
            meant = _with_number(checker, outcome)[1] if outcome.holds else None
        return wording.misread_dimension(reading.dimension_error or "", rewrite, meant)
    return None


def _misread(checker: Checker, reading: Reading, index: int, binding: str) -> Outcome | None:
    """A line that holds once a function's argument has the parentheses perhaps meant: it
    still fails, since it says something else as written, but the verdict says why."""
    for rewrite in rewrites(reading.latex):
        other, _ = _read(checker, rewrite.latex)
        if other is None or other.undeclared or len(other.pairs()) != len(reading.pairs()):
            continue
        meant = pair_holds(checker, other, index, binding)
        if meant.holds:
            _, detail, _ = _with_number(checker, meant)
            return Outcome(False, wording.misread(rewrite, detail))
    return None


def _with_number(checker: Checker, outcome: Outcome) -> tuple[Status, Text, str | None]:
    """The verdict of an equation that holds as written, and rests on the number it quotes."""
    if not outcome.holds:
        return Status.FAILED, outcome.detail, None
    if outcome.quotes is None:
        return Status.VERIFIED, outcome.detail, None
    number = number_verdict(checker, outcome.quotes)
    if number.status is Status.VERIFIED:
        return Status.VERIFIED, outcome.detail, None
    said = substitution_wording.number_is(
        outcome.detail, number.claimed_text, number.ref, str(number.status), number.corrected_text
    )
    if number.status is Status.ERRATUM:
        return Status.ERRATUM, said, number.corrected_text
    if number.status is Status.UNCHECKED:
        return Status.UNCHECKED, said, None
    return Status.FAILED, said, None


def _searched(checker: Checker, line: EquationLine, index: int, reading: Reading | None) -> Found:
    """The step that pair ``index`` of ``line`` states; for an erratum, the step its
    correction states, which the line as written is then checked against."""
    pairs = reading.pairs() if reading is not None else []
    prefer = nearby(checker.exam, line.location.line)
    found = Found(None) if index >= len(pairs) else search_step(checker, pairs[index], prefer)
    correction = line.corrections.get(index)
    if found.binding is None and correction is not None:
        fixed, _ = _read(checker, correction)
        if fixed is not None and len(fixed.pairs()) == 1:
            return search_step(checker, fixed.pairs()[0], prefer)
    return found


def _check_pair(
    checker: Checker,
    line: EquationLine,
    index: int,
    binding: str,
    reading: Reading | None,
    error: str | None,
    common: dict[str, Any],
) -> Check:
    if binding.startswith("unchecked"):
        reason = binding.removeprefix("unchecked").strip()
        return Check(status=Status.UNCHECKED, detail=wording.unchecked(reason), **common)
    name = input_named(binding)
    if name is not None:
        if reading is None:
            return Check(status=Status.FAILED, detail=(error or wording.unreadable(),), **common)
        problem = _misreading(checker, reading, index, binding, {})
        if problem is not None:
            return Check(
                status=Status.FAILED, detail=wording.line(common["kind"], problem.detail), **common
            )
        same, detail = quotes_input(checker, reading, index, name)
        return Check(status=Status.INPUT if same else Status.FAILED, detail=detail, **common)
    searched = binding == SEARCHED
    if searched:
        step = _searched(checker, line, index, reading)
        if step.binding is None:
            near = None if step.nearest is None else checker.notation(step.nearest)
            detail = wording.no_step_states(near)
            return Check(status=Status.FAILED, detail=(error,) if error else detail, **common)
        binding = step.binding
    common = dict(common, **bound_to(checker, binding))
    correction = line.corrections.get(index)
    meant = {} if correction is None else replaced(pair_text(line.latex, index), correction)
    status, detail, corrected = _with_number(
        checker, _verdict(checker, reading, index, binding, error, meant=meant)
    )
    if correction is None:
        said = wording.line(common["kind"], detail)
        return Check(status=status, detail=said, corrected=corrected, **common)
    if status is Status.VERIFIED:
        return Check(
            status=Status.FAILED, detail=wording.equation_erratum_but_verifies(detail), **common
        )
    fixed, fixed_error = _read(checker, correction)
    if fixed is not None and len(fixed.pairs()) != 1:
        fixed, fixed_error = None, wording.correction_not_one_equation()
    verdict = _verdict(checker, fixed, 0, binding, fixed_error, correction=True)
    found = changes(pair_text(line.latex, index), correction)
    own = dict(common, corrected=correction, changes=shown(found))
    if not verdict.holds:
        return Check(
            status=Status.FAILED, detail=wording.correction_fails(detail, verdict.detail), **own
        )
    declared = line.changes.get(index, "")
    if not same_changes(declared, found):
        return Check(status=Status.FAILED, detail=wording.stale(declared, shown(found)), **own)
    return Check(
        status=Status.ERRATUM,
        detail=wording.equation_erratum(line.errata[index], detail, verdict.detail),
        **own,
    )
