"""A number that ends a line, with nothing but the line to say how it is checked: it is
recomputed from the side before it (:mod:`..document.ending` infers it).

The side is read as the line's own check reads it. Each of its symbols takes a value:
the input of the same name in the inputs table or, when there is none, the number the
document quoted for that symbol last before the line (a ``{number}`` with ``:symbol:``,
or a line that starts with the symbol and ends in a number); a symbol with neither takes
its derivations' definition, if it has one. A number written in the side stands for the
interval of its last digit, as any quoted number does; one that repeats a number quoted
before (``4737 \\cdot 0.966``) is that number. The side's range over those
values must then meet the quoted number's interval: the verdict of every quoted number
(:func:`.numbers.judged`). A symbol with no value leaves nothing to compute with: the
number fails, and the verdict says what would give the symbol one.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import sympy as sp

from ..derive.registry import Registry
from ..derive.timelimit import within
from ..document.exam import Exam
from ..document.model import NumberBlock
from ..errors import CheckTimeout, NumberError, ReadingError
from ..latex.normalise import Quantity
from ..latex.reading import Reading, read_equation
from ..latex.text import Math, Text, sentence, text
from ..latex.tokens import split_chain
from ..quantities.evaluate import evaluate_interval, evaluate_point, to_interval, to_point
from . import number_wording, wording
from .bindings import Values, value_of
from .context import Checker
from .judgement import described, judged
from .verdict import Check, Status

__all__ = ("Recipe", "check_ending", "recipe", "repeated_numbers")

#: How many times a symbol without a value may be replaced by its definition.
_DEFINITIONS_DEEP = 4


@dataclass(frozen=True)
class Recipe:
    """How the number that ends a line is recomputed: the side before it, with what each
    of its symbols is bound to."""

    expression: sp.Expr
    """The side, with the derivations' definitions put in for symbols that need them."""
    shown: str
    """The side as the document writes it."""
    bound: tuple[tuple[sp.Symbol, str], ...]
    """Each symbol with what gives it a value, as a ``:with:`` would: an input's name or
    ``@id`` of a quoted number (a number written in the side that repeats one is that one)."""
    written: tuple[tuple[sp.Symbol, Quantity], ...]
    """Each number written in the side that repeats no quoted one: its own interval."""
    missing: tuple[sp.Symbol, ...]
    """The symbols nothing gives a value."""


def recipe(values: Values, exam: Exam, registry: Registry, block: NumberBlock) -> Recipe | None:
    """How ``block``, which ends the line ``block.ends``, is recomputed (``values``: where
    inputs and numbers are looked up, noting what is read); None when the line cannot be
    read as written (its own check says why)."""
    latex = block.ends or ""
    reading = read_equation(latex, exam.symbols)
    if reading.undeclared or reading.dimension_error:
        return None
    side = reading.sides[-2]
    before = _before(exam, block)
    quoted = _quoted(exam, before)
    repeats = _repeats(exam, block, before, reading)
    bound: list[tuple[sp.Symbol, str]] = []
    written: list[tuple[sp.Symbol, Quantity]] = []
    for symbol, quantity in reading.numbers.items():
        if symbol in repeats:
            values.number(repeats[symbol])  # noted as read
            bound.append((symbol, f"@{repeats[symbol]}"))
        elif symbol in side.free_symbols:
            written.append((symbol, quantity))
    held = set(reading.numbers)
    definitions = registry.all_definitions
    expression = side
    missing: list[sp.Symbol] = []
    for _ in range(_DEFINITIONS_DEEP + 1):
        missing = []
        for symbol in _symbols(expression):
            if symbol in held or any(symbol == s for s, _ in bound):
                continue
            if exam.input(str(symbol)) is not None:
                values.input(str(symbol))  # noted as read
                bound.append((symbol, str(symbol)))
            elif symbol in quoted:
                values.number(quoted[symbol])
                bound.append((symbol, f"@{quoted[symbol]}"))
            else:
                missing.append(symbol)
        defined = {s: definitions[s] for s in missing if s in definitions}
        if not defined:
            break
        expression = expression.xreplace(defined)
    used = expression.free_symbols
    return Recipe(
        expression,
        split_chain(latex)[-2].strip(),
        tuple((s, b) for s, b in bound if s in used),
        tuple(written),
        tuple(missing),
    )


def _before(exam: Exam, block: NumberBlock) -> list[NumberBlock]:
    """The quoted numbers before ``block``, in document order."""
    found = []
    for earlier in exam.blocks:
        if earlier is block:
            break
        if isinstance(earlier, NumberBlock):
            found.append(earlier)
    return found


def _quoted(exam: Exam, before: list[NumberBlock]) -> dict[sp.Symbol, str]:
    """The id of the number last quoted for each symbol (its ``:symbol:``)."""
    quoted: dict[sp.Symbol, str] = {}
    for earlier in before:
        entry = exam.symbols.lookup(earlier.symbol) if earlier.symbol else None
        if entry is not None:
            quoted[entry.symbol] = earlier.id
    return quoted


def repeated_numbers(exam: Exam, block: NumberBlock) -> tuple[str, ...]:
    """The ids of the numbers quoted before ``block`` that the side it is recomputed from
    writes again (``4737 \\cdot 0.966 = 4576``: 4737 is the quoted V)."""
    reading = read_equation(block.ends or "", exam.symbols)
    return tuple(dict.fromkeys(_repeats(exam, block, _before(exam, block), reading).values()))


def _repeats(
    exam: Exam, block: NumberBlock, before: list[NumberBlock], reading: Reading | None = None
) -> dict[sp.Symbol, str]:
    """Each number written in the side before ``block`` that repeats an earlier quoted one
    (the same digits, in the same unit or none), with that one's id: the last such."""
    reading = reading or read_equation(block.ends or "", exam.symbols)
    side = reading.sides[-2]
    found = {}
    for symbol, quantity in reading.numbers.items():
        if symbol not in side.free_symbols:
            continue
        for earlier in reversed(before):
            if earlier.number.text.lstrip("+") != quantity.number.text.lstrip("+"):
                continue
            if quantity.unit.text in ("", "1") or quantity.unit.factor == earlier.unit.factor:
                found[symbol] = earlier.id
                break
    return found


def _symbols(expr: sp.Expr) -> list[sp.Symbol]:
    return sorted((s for s in expr.free_symbols if isinstance(s, sp.Symbol)), key=str)


def check_ending(checker: Checker, block: NumberBlock, common: dict[str, Any]) -> Check:
    """The verdict of ``block``, the number that ends the line ``block.ends``."""
    try:
        found = within(
            checker.limit, lambda: recipe(checker, checker.exam, checker.registry, block)
        )
    except (ReadingError, CheckTimeout) as error:
        return _failed(common, wording.unreadable(error))
    if found is None:
        return _failed(common, "the line it ends cannot be read as written: see its check")
    shown = Math(found.shown)
    if found.missing:
        names = number_wording.listed([(Math(checker.notation.name(s)),) for s in found.missing])
        them = "them" if len(found.missing) > 1 else "it"
        return _failed(
            common,
            sentence(
                "it is to be recomputed from ", shown, ", but nothing gives ", names,
                f" a value before it: no input of the same name, no number quoted for {them} above",
            ),
        )  # fmt: skip
    try:
        arguments = [(s, value_of(checker, b)) for s, b in found.bound]
    except (ValueError, NumberError) as error:
        return _failed(common, str(error))
    ranges = {s: v.interval for s, v in arguments}
    points = {s: v.point for s, v in arguments}
    for symbol, quantity in found.written:
        ranges[symbol] = quantity.number.interval() * to_interval(quantity.unit.factor)
        points[symbol] = to_point(quantity.si)
    try:
        computed_range = within(checker.limit, lambda: evaluate_interval(found.expression, ranges))
        computed = within(checker.limit, lambda: evaluate_point(found.expression, points))
    except (ValueError, ZeroDivisionError, TypeError, NumberError, CheckTimeout) as error:
        return _failed(common, f"it cannot be recomputed from the side before it: {error}")
    used, records = described(checker, arguments)
    common.update(inputs=records)
    in_quoted_unit = computed / to_point(block.unit.factor)
    said = text("recomputed from the side before it, ", shown)
    if used:
        said = text(said, " with ", number_wording.listed(used))
    result = Math(number_wording.value_tex(in_quoted_unit, block.unit.text))
    return judged(block, computed, computed_range, sentence(said, ": ", result), common)


def _failed(common: dict[str, Any], said: str | Text) -> Check:
    return Check(status=Status.FAILED, detail=sentence(said), **common)
