"""Re-solve an exam with other inputs: the document's chain of numbers, recomputed.

Every quoted number with a ``:formula:`` is recomputed in document order from its
``:with:`` values, and every number that ends its line from the side before it
(:mod:`.document.recipes`): the inputs (as the exam gives them, or as ``--set`` changes them), the
earlier numbers at full precision (not as the solution rounded them), and literals. The
formulas are the ones the checks use, so a re-solved answer is the one the checker would
accept for those inputs.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass

import mpmath
import sympy as sp

from .derive.library import Formula
from .derive.registry import Registry
from .document.converters import excerpt, quantity
from .document.exam import Exam, Input
from .document.model import NumberBlock, of_kind
from .document.recipes import Computation, computation
from .errors import ReentryExamsError
from .latex.notation import Notation
from .quantities.named import dimension_name
from .quantities.numbers import MAX_DIGITS, Number
from .quantities.units import Unit, parse_unit, same_dimension

__all__ = (
    "Answer",
    "SolveError",
    "Solution",
    "evaluate",
    "literal_exact",
    "literal_si",
    "si_value",
    "solve",
)

_SETTING = re.compile(
    r"^(?P<name>[^=\s]+)=(?P<number>[+-]?\d+(?:\.\d+)?(?:[eE][+-]?\d+)?)\s*(?P<unit>.*)$"
)
_DIGITS = 30


class SolveError(ValueError, ReentryExamsError):
    """An input that cannot be used: unknown, of another dimension, or outside a formula's
    domain. One line, for the command line."""


@dataclass(frozen=True)
class Answer:
    """One quoted answer, recomputed."""

    id: str
    ref: str
    symbol_latex: str
    value: float
    """In the unit the document quotes it in."""
    unit: str
    original: str
    """The answer as the document writes it."""
    formula_latex: str
    substituted: tuple[tuple[str, str], ...]
    """(symbol, value as substituted) of each argument, in the document's notation."""


@dataclass(frozen=True)
class Solution:
    exam: str
    part: str | None
    inputs: tuple[tuple[str, float, str], ...]
    """(name, value, unit) of every input, the changed ones as given."""
    answers: tuple[Answer, ...]
    notes: tuple[str, ...] = ()
    """What a change did not reach: an input no formula of the exam uses."""


def _setting(exam: Exam, text: str) -> tuple[Input, mpmath.mpf, float, str]:
    """``NAME=VALUE[UNIT]``: the input, its SI value, and the value and unit as given."""
    match = _SETTING.match(text.strip())
    known = ", ".join(i.name for i in exam.inputs)
    if match is None:
        raise SolveError(f"--set {excerpt(text)!r}: write NAME=VALUE[UNIT], e.g. R_min=7000km")
    inp = exam.input(match["name"])
    if inp is None:
        raise SolveError(f"--set {excerpt(text)}: no input {match['name']!r} (known: {known})")
    # Before mpmath reads it: 5000 digits would meet Python's limit on an integer's digits.
    mantissa, _, power = match["number"].lower().partition("e")
    if len(mantissa.lstrip("+-").replace(".", "").lstrip("0")) > MAX_DIGITS or len(power) > 5:
        raise SolveError(
            f"--set {excerpt(text)}: a value is written with at most {MAX_DIGITS} digits, "
            "and a power of ten of at most 4 digits (7.5e3)"
        )
    try:
        unit = parse_unit(match["unit"].strip()) if match["unit"].strip() else inp.unit
    except ValueError as error:
        raise SolveError(f"--set {excerpt(text)}: {error}") from error
    if not same_dimension(unit.dimension, inp.unit.dimension):
        raise SolveError(
            f"--set {excerpt(text)}: {inp.name} is {dimension_name(inp.unit.dimension)}; "
            f"{match['number']} {unit.text or '(no unit)'} is {dimension_name(unit.dimension)}"
        )
    if not math.isfinite(float(match["number"])):
        raise SolveError(f"--set {excerpt(text)}: {match['number']} is not a finite number")
    value = mpmath.mpf(match["number"]) * mpmath.mpf(sp.N(unit.factor, _DIGITS))
    if not mpmath.isfinite(value):
        raise SolveError(f"--set {excerpt(text)}: {match['number']} is not a finite number")
    return inp, value, float(match["number"]), unit.text or inp.unit.text


def si_value(number: Number, unit: Unit) -> mpmath.mpf:
    """A written number in SI units, at the 30 digits solve and the variants work at."""
    return mpmath.mpf(sp.N(number.rational() * unit.factor, _DIGITS))


def solve(
    exam: Exam, registry: Registry, part: str | None = None, settings: Sequence[str] = ()
) -> Solution:
    """Every formula number of ``exam`` (of ``part`` only, if given), recomputed."""
    with mpmath.workdps(_DIGITS):
        return _solve(exam, registry, part, settings)


def _solve(exam: Exam, registry: Registry, part: str | None, settings: Sequence[str]) -> Solution:
    inputs = {i.name: si_value(i.number, i.unit) for i in exam.inputs}
    shown = {i.name: (float(i.number.rational()), i.unit.text) for i in exam.inputs}
    for text in settings:
        inp, value, given, unit = _setting(exam, text)
        inputs[inp.name], shown[inp.name] = value, (given, unit)
    numbers = list(of_kind(exam.blocks, NumberBlock))
    parts = exam.parts()
    recomputed = [b for b in numbers if b.formula or b.ends]
    if part is not None and not any(parts[b.anchor] == part for b in recomputed):
        known = ", ".join(dict.fromkeys(parts[b.anchor] for b in recomputed))
        raise SolveError(f"part {part!r} quotes no computed answer (parts that do: {known})")
    notation = Notation.of(exam.symbols, registry.notation)
    values: dict[str, mpmath.mpf] = {}
    said = {name: _said(v, u) for name, (v, u) in shown.items()}
    """How each input and each earlier number is shown where it is substituted."""
    answers = []
    bound: set[str | None] = {b.input for b in numbers}
    """What the numbers are computed from: inputs, numbers and literals."""
    for block in numbers:
        computed = computation(exam, registry, block)
        if computed is not None:
            bound.update(b for _, b in computed.bound)
            answer, values[block.id] = _answer(
                block, computed, (inputs, values, said), notation, settings
            )
            said[f"@{block.id}"] = _said(answer.value, answer.unit)
            if part is None or parts[block.anchor] == part:
                answers.append(answer)
            continue
        if block.input is not None:  # a quotation of an input: the input, as changed
            values[block.id] = inputs[block.input]
            said[f"@{block.id}"] = said[block.input]
        elif block.same_as is not None and block.same_as in values:
            values[block.id] = values[block.same_as]
            said[f"@{block.id}"] = said[f"@{block.same_as}"]
        else:  # unchecked: the number as the document writes it
            values[block.id] = si_value(block.number, block.unit)
            said[f"@{block.id}"] = block.quoted
    used = tuple((name, *shown[name]) for name in inputs)
    return Solution(exam.id, part, used, tuple(answers), _unused(exam, bound, settings))


def _unused(exam: Exam, bound: set[str | None], settings: Sequence[str]) -> tuple[str, ...]:
    """A note for each changed input that no number of the exam uses (``bound``: what the
    numbers are computed from), naming the rounded inputs the solution uses in its place."""
    notes = []
    for text in settings:
        name = text.split("=", 1)[0].strip()
        if name in bound:
            continue
        inp = exam.input(name)
        assert inp is not None  # _setting refused an unknown name
        instead = [
            i.name
            for i in exam.inputs
            if i.rounds is not None
            and i.rounds[0].rational() * i.rounds[1].factor
            == inp.number.rational() * inp.unit.factor
        ]
        where = f"; they use the solution's rounding of it, {', '.join(instead)}" if instead else ""
        notes.append(f"{name} changes no answer: no number of the exam uses it{where}")
    return tuple(notes)


def literal_si(bound: str) -> mpmath.mpf:
    """A literal ``:with:`` value (``0 rad``, ``15 deg``) in SI units."""
    return mpmath.mpf(sp.N(literal_exact(bound), _DIGITS))


def literal_exact(bound: str) -> sp.Expr:
    """A literal ``:with:`` value in SI units, exactly (``15 deg``: ``pi/12``)."""
    number, unit = quantity(bound)  # as the reader read it: a number, then its unit
    return number.rational() * unit.factor


def _bound(bound: str, inputs: dict[str, mpmath.mpf], values: dict[str, mpmath.mpf]) -> mpmath.mpf:
    if bound.startswith("@"):
        return values[bound[1:]]
    if bound in inputs:
        return inputs[bound]
    return literal_si(bound)  # the reader resolved every :with: value


def evaluate(
    block: NumberBlock,
    computed: Formula | Computation,
    points: dict[sp.Symbol, mpmath.mpf],
    changed: str,
) -> mpmath.mpf:
    """The SI value of ``block``'s computation at ``points``, or a SolveError, led by
    ``changed`` (what made the values), when they lie outside its domain."""
    at = {s: sp.Float(v, _DIGITS) for s, v in points.items()}
    for condition, why in computed.domain:
        if not sp.N(condition.subs(at)) > 0:
            raise SolveError(f"{changed}: {block.ref}'s {block.quoted} is undefined: {why}")
    result = sp.N(computed.expression.subs(at), _DIGITS)
    if not result.is_real or not result.is_finite or not math.isfinite(float(result)):
        raise SolveError(f"{changed}: {block.ref}'s {block.quoted} is undefined for these values")
    return mpmath.mpf(result)


def _said(value: float, unit: str) -> str:
    return f"{value:.10g}" + ("" if unit in ("", "1") else f" {unit}")


Known = tuple[dict[str, mpmath.mpf], dict[str, mpmath.mpf], dict[str, str]]
"""The inputs' SI values, the earlier numbers' SI values, and how each is shown."""


def _answer(
    block: NumberBlock,
    computed: Computation,
    known: Known,
    notation: Notation,
    settings: Sequence[str],
) -> tuple[Answer, mpmath.mpf]:
    inputs, values, said = known
    points = {s: _bound(b, inputs, values) for s, b in computed.bound}
    shown = {s: said.get(b, b) for s, b in computed.bound}
    changed = " ".join(f"--set {s}" for s in settings) or "the exam's inputs"
    si = evaluate(block, computed, points, changed)
    unit = block.unit if block.unit.text else parse_unit(computed.unit)
    shown_value = si / mpmath.mpf(sp.N(unit.factor, _DIGITS))
    result = computed.result
    if isinstance(result, sp.Symbol):
        name = notation.name(result)
        equation = notation(sp.Eq(result, computed.expression, evaluate=False))
    else:  # the side before the number, as the document writes it
        name = result or ""
        side = computed.shown or notation(computed.expression)
        equation = f"{name} = {side}" if name else side
    substituted = tuple((notation.name(symbol), shown[symbol]) for symbol in points)
    answer = Answer(
        block.id,
        block.ref,
        name,
        float(shown_value),
        unit.text or "1",
        block.quoted,
        equation,
        substituted,
    )
    return answer, si
