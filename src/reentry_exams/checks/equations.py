"""Equation lines: each ``=`` of a line against what its binding says, and recorded errata."""

from __future__ import annotations

from typing import Any

import sympy as sp

from ..derive.timelimit import within
from ..document.model import EquationBlock, EquationLine, slug
from ..errors import CheckTimeout, ReadingError
from ..latex.reading import Reading, read_equation
from ..latex.text import Text
from . import wording
from .context import Checker
from .relations import pair_holds
from .verdict import Check, Status

__all__ = ("check_equation",)


def check_equation(checker: Checker, block: EquationBlock) -> list[Check]:
    """The checks of every line of ``block``, one per ``=`` of each line."""
    return [
        c for n, line in enumerate(block.lines, 1) for c in _check_line(checker, block, n, line)
    ]


def _read(checker: Checker, latex: str) -> tuple[Reading | None, str | None]:
    try:
        return within(checker.limit, lambda: read_equation(latex, checker.exam.symbols)), None
    except (ReadingError, CheckTimeout) as error:
        return None, wording.unreadable(error)


def _check_line(
    checker: Checker, block: EquationBlock, number: int, line: EquationLine
) -> list[Check]:
    base = f"equation-{slug(block.label)}-{number}"
    common: dict[str, Any] = dict(
        kind="equation",
        ref=block.label,
        where=line.location.where(checker.root),
        block=block.anchor,
        line=number,
        latex=line.latex,
    )
    reading, error = _read(checker, line.latex)
    pairs = reading.pairs() if reading else []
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
        own = dict(common, id=f"{base}-{index + 1}", pair=index + 1, parsed=shown)
        checks.append(_check_pair(checker, line, index, binding, reading, error, own))
    return checks


def _verdict(
    checker: Checker, reading: Reading | None, index: int, binding: str, error: str | None
) -> tuple[bool, Text]:
    if error is not None or reading is None or index >= len(reading.pairs()):
        return False, (error or wording.unreadable(),)
    if reading.undeclared:
        return False, wording.undeclared(reading.undeclared)
    if reading.dimension_error:
        return False, wording.inconsistent(reading.dimension_error)
    try:
        return pair_holds(checker, reading, index, binding)
    except CheckTimeout as timeout:
        return False, wording.equivalence_timed_out(timeout)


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
    holds, detail = _verdict(checker, reading, index, binding, error)
    number = checker.numbers.get(binding[1:]) if binding.startswith("@") else None
    correction = line.corrections.get(index)
    if correction is None:
        if holds and number is not None and number.status is Status.ERRATUM:
            return Check(
                status=Status.ERRATUM,
                corrected=number.corrected,
                detail=wording.number_is_erratum(detail, number.claimed_text, number.id),
                **common,
            )
        status = Status.VERIFIED if holds else Status.FAILED
        return Check(status=status, detail=detail, **common)
    if holds:
        return Check(
            status=Status.FAILED, detail=wording.equation_erratum_but_verifies(detail), **common
        )
    fixed, fixed_error = _read(checker, correction)
    if fixed is not None and len(fixed.pairs()) != 1:
        fixed, fixed_error = None, wording.correction_not_one_equation()
    fixed_holds, fixed_detail = _verdict(checker, fixed, 0, binding, fixed_error)
    if not fixed_holds:
        return Check(
            status=Status.FAILED,
            corrected=correction,
            detail=wording.correction_fails(detail, fixed_detail),
            **common,
        )
    return Check(
        status=Status.ERRATUM,
        corrected=correction,
        detail=wording.equation_erratum(line.errata[index], detail, fixed_detail),
        **common,
    )
