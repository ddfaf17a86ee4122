"""How a number that ends a line is recomputed: the side before it (:mod:`.ending` infers
the number).

Each symbol of the side takes a value: the input of the same name in the inputs table
or, when there is none, the number the document quoted for that symbol last before the
line (a ``{number}`` with ``:symbol:``, or a line that starts with the symbol and ends in
a number); a symbol with neither takes its derivations' definition, if it has one. A
number written in the side that repeats a number quoted before (``4737 \\cdot 0.966``)
is that number; any other stands for itself, with the interval of its last digit.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..derive.registry import Registry
from ..latex.normalise import Quantity
from ..latex.reading import Reading, read_equation
from ..latex.tokens import split_chain
from .exam import Exam
from .model import NumberBlock

__all__ = ("Computation", "Recipe", "computation", "recipe", "repeated_numbers")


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
    repeats: frozenset[sp.Symbol] = frozenset()
    """The symbols of ``bound`` that hold a number the side writes, repeating a quoted one."""


def recipe(exam: Exam, registry: Registry, block: NumberBlock) -> Recipe | None:
    """How ``block``, which ends the line ``block.ends``, is recomputed; None when the line
    cannot be read as written (its own check says why)."""
    latex = block.ends or ""
    reading = read_equation(latex, exam.symbols)
    if reading.undeclared or reading.dimension_error:
        return None
    side = reading.sides[-2]
    before = _before(exam, block)
    quoted = _quoted(exam, before)
    repeats = _repeats(before, reading)
    bound: list[tuple[sp.Symbol, str]] = []
    written: list[tuple[sp.Symbol, Quantity]] = []
    for symbol, quantity in reading.numbers.items():
        if symbol in repeats:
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
                bound.append((symbol, str(symbol)))
            elif symbol in quoted:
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
        frozenset(repeats),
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
    return tuple(dict.fromkeys(_repeats(_before(exam, block), reading).values()))


def _repeats(before: list[NumberBlock], reading: Reading) -> dict[sp.Symbol, str]:
    """Each number written in the side before the last of ``reading`` that repeats one
    quoted ``before`` (the same digits, in the same unit or none), with that one's id: the
    last such."""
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


@dataclass(frozen=True)
class Computation:
    """How a quoted number is recomputed, whichever way the document says: a formula of
    the derivations with its ``:with:`` values, or the side before it in its line."""

    expression: sp.Expr
    """Over the symbols ``bound`` names; a number the side writes is in it, exactly."""
    bound: tuple[tuple[sp.Symbol, str], ...]
    """Each symbol with an input's name, ``@id`` of a quoted number or a literal."""
    result: sp.Symbol | str | None
    """What it computes: the formula's result, or the symbol the line names (its TeX)."""
    unit: str
    """The unit the computation gives, when the number is quoted without one."""
    domain: tuple[tuple[sp.Expr, str], ...] = ()
    shown: str | None = None
    """The side as the document writes it, for a number that ends its line."""


def computation(exam: Exam, registry: Registry, block: NumberBlock) -> Computation | None:
    """How ``block`` is recomputed; None for a number quoted, repeated or unchecked, or one
    whose line nothing gives a value to (its check fails, and says why)."""
    if block.formula is not None:
        formula = registry.formulas[block.formula]
        by_name = {str(s): s for s in formula.arguments}
        bound = tuple((by_name[n], b) for n, b in block.arguments)
        return Computation(formula.expression, bound, formula.result, formula.unit, formula.domain)
    if block.ends is None:
        return None
    found = recipe(exam, registry, block)
    if found is None or found.missing:
        return None
    written = {s: q.si for s, q in found.written}
    return Computation(
        found.expression.xreplace(written),
        found.bound,
        block.symbol,
        block.unit.text,
        shown=found.shown,
    )
