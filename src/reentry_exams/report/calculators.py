"""Calculators on the exam page: each part's answers recomputed as a reader changes inputs.

The script is generated at build time from the same SymPy formulas and ``:with:`` bindings
the checks and ``solve`` use, or the side a number ends (:mod:`..document.recipes`)
(``sympy.printing.jscode``). Everything the document names
(its inputs, its numbers' ids, what each formula is given) enters the script in one JSON
value, serialised once, and is read in the browser into ``Map`` objects: no name is code,
an object key or a property of ``Object.prototype`` (``__proto__``, ``constructor``), and
nothing is evaluated from text. The code around it is the formulas' and the engine's own
(``calculators.js``, which writes only values and text, never markup). Fields and results
are named in the exam's words (:mod:`.labels`), and an input the document ties to another
is set from it (:mod:`.ties`). The page without JavaScript shows each calculator filled in
with the exam's values, to the same 4 digits as the script writes them.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass
from decimal import ROUND_HALF_UP, Decimal
from pathlib import Path
from typing import Any

import sympy as sp
from sympy.printing.jscode import jscode

from ..derive.registry import Registry
from ..document.exam import Exam
from ..document.model import NumberBlock, of_kind
from ..document.recipes import computation
from ..latex.notation import Notation
from ..solve import Answer, SolveError, literal_si, solve
from .labels import Label, at_value, distinct, exam_value, field_label, result_label
from .ties import Tie, leader, ties

__all__ = ("Calculator", "Field", "Result", "calculators")


@dataclass(frozen=True)
class Field:
    name: str
    """The input's name in the inputs table: the field's ``name``, never shown."""
    label: Label
    about: str
    """The inputs table's description of it (authored text)."""
    value: str
    unit: str
    tie: str | None = None
    """Authored text, for a field the document ties to another: how (``$= -\\gamma_E$``).
    The field is then read-only, and set from the other."""


@dataclass(frozen=True)
class Result:
    id: str
    """The number's ``:id:``: the output's ``data-number``, never shown."""
    label: Label
    value: str
    """At the exam's own inputs, to 4 significant digits, for the page without JavaScript."""
    unit: str
    original: str
    """The document's value: its digits as written and its unit (``6157 m/s``)."""
    change: str
    """From the document's value to ``value``, in % (``\u22124.2 %``); empty without one."""


@dataclass(frozen=True)
class Calculator:
    part: str
    fields: tuple[Field, ...]
    results: tuple[Result, ...]


def four_digits(value: float) -> str:
    """``value`` to 4 significant digits in plain decimals, as the script writes it
    (``String(Number(x.toPrecision(4)))``): 35396 is ``35400``, 0.6400 is ``0.64``."""
    return format(Decimal(f"{value:.4g}"), "f")


def change(value: float, document: float | None) -> str:
    """The change from ``document`` to ``value`` in %, to a tenth, as the script says it."""
    if document is None or document == 0 or not math.isfinite(value):
        return ""
    percent = 100 * (value - document) / abs(document)
    tenth = Decimal(abs(percent)).quantize(Decimal("0.1"), rounding=ROUND_HALF_UP)
    sign = "" if tenth == 0 else "\u2212" if percent < 0 else "+"
    return f"{sign}{tenth} %"


def calculators(exam: Exam, registry: Registry) -> tuple[tuple[Calculator, ...], str | None]:
    """Each part's calculator, and the script that runs them all (None if there are none).
    An exam with a number that cannot be recomputed at its own inputs has none."""
    numbers = list(of_kind(exam.blocks, NumberBlock))
    computations = {b.id: c for b in numbers if (c := computation(exam, registry, b)) is not None}
    formulas = [b for b in numbers if b.id in computations]
    if not formulas:
        return (), None
    notation = Notation.of(exam.symbols, registry.notation)
    by_id = {b.id: b for b in numbers}
    try:
        answers = {a.id: a for a in solve(exam, registry).answers}
    except SolveError:  # a number its checks fail (overflowing, say): no page to compute
        return (), None
    tied = ties(exam)
    needs: dict[str, dict[str, sp.Symbol | None]] = {}
    """Per number, the inputs it rests on, each with the symbol a formula gives it."""
    direct: dict[str, dict[str, sp.Symbol | None]] = {}
    """Per number, the inputs its own ``:with:`` (or line) binds, not those of its numbers."""
    code, computed = [], []
    for block in numbers:
        needs[block.id] = {block.input: None} if block.input else {}
        direct[block.id] = {}
        if block.id not in computations:
            continue
        recipe = computations[block.id]
        local = {s: sp.Symbol(f"a{i}") for i, (s, _) in enumerate(recipe.bound)}
        references = []
        for symbol, bound in recipe.bound:
            references.append(_reference(bound, by_id, computations, exam))
            if bound.startswith("@"):
                quoted = by_id[bound[1:]]
                if quoted.input is not None and quoted.id not in computations:
                    needs[block.id].setdefault(quoted.input, symbol)
                for name, given in needs.get(bound[1:], {}).items():
                    needs[block.id].setdefault(name, given)
            elif exam.input(bound) is not None:
                needs[block.id].setdefault(bound, symbol)
                direct[block.id].setdefault(bound, symbol)
        checks = "".join(
            f"if (!(({jscode(c.xreplace(local))}) > 0)) throw new RangeError({_json(why)});"
            for c, why in recipe.domain
        )
        params = ", ".join(str(s) for s in local.values())
        body = f"{checks}return {jscode(recipe.expression.xreplace(local))};"
        code.append(f"function ({params}) {{{body}}}")
        unit = float(block.unit.factor) if block.unit.text else 1.0
        edited = sorted({leader(tied, name) for name in needs[block.id]})
        computed.append(
            {
                "id": block.id,
                "unit": _finite(unit),
                "with": references,
                "document": _finite(float(block.number.rational())),
                "needs": edited,
            }
        )
    parts = exam.parts()
    built = []
    for part in dict.fromkeys(parts[b.anchor] for b in formulas):
        mine = [b for b in formulas if parts[b.anchor] == part]
        inputs: dict[str, sp.Symbol | None] = {}
        for block in mine:
            for name, symbol in needs[block.id].items():
                for each in _chain(tied, name):
                    inputs.setdefault(each, symbol if each == name else None)
                if inputs[name] is None:
                    inputs[name] = symbol
        built.append(
            Calculator(
                part,
                _fields(exam, notation, inputs, tied),
                _results(exam, notation, mine, answers, direct),
            )
        )
    return tuple(built), _script(exam, code, computed, tied)


def _chain(tied: Mapping[str, Tie], name: str) -> list[str]:
    """``name`` after the inputs it is tied to, the first of them first."""
    chain = [name]
    while chain[0] in tied and tied[chain[0]].leader not in chain:
        chain.insert(0, tied[chain[0]].leader)
    return chain


def _fields(
    exam: Exam, notation: Notation, inputs: Mapping[str, sp.Symbol | None], tied: Mapping[str, Tie]
) -> tuple[Field, ...]:
    labels = [field_label(exam, notation, name, symbol) for name, symbol in inputs.items()]
    labels = distinct(labels, [exam_value(exam, name) for name in inputs])
    fields = []
    for (name, _), label in zip(inputs.items(), labels, strict=True):
        inp = exam.input(name)
        assert inp is not None
        tie = tied.get(name)
        how = None
        if tie is not None:
            of = field_label(exam, notation, tie.leader, inputs.get(tie.leader)).symbol
            sign = "-" if tie.sign < 0 else ""
            if not of:
                how = "set from another field, as the document ties them"
            elif tie.decimals is not None:
                how = (
                    f"${sign}{of}$ in {inp.unit.text}, rounded to {tie.decimals} decimals, as "
                    "the document writes it"
                )
            else:
                how = f"$= {sign}{of}$, as the document ties them"
        fields.append(Field(name, label, inp.provenance, inp.number.text, inp.unit.text, how))
    return tuple(fields)


def _results(
    exam: Exam,
    notation: Notation,
    mine: list[NumberBlock],
    answers: Mapping[str, Answer],
    direct: Mapping[str, Mapping[str, sp.Symbol | None]],
) -> tuple[Result, ...]:
    labels = [result_label(exam, notation, b, answers[b.id].symbol_latex) for b in mine]
    apart = []
    for block, label in zip(mine, labels, strict=True):
        # the input its own binding names that those alike do not
        alike = [o for o, other in zip(mine, labels, strict=True) if other == label]
        own = [
            n
            for n in direct[block.id]
            if all(n not in direct[o.id] for o in alike if o is not block)
        ]
        if own:
            shown = field_label(exam, notation, own[0], direct[block.id][own[0]])
            apart.append(at_value(exam, shown, own[0]))
        elif len({answers[o.id].unit for o in alike}) == len(alike):
            apart.append(f"in {answers[block.id].unit}")  # one quantity, in two units
        else:
            apart.append(f"the number of {block.ref}")
    labels = distinct(labels, apart)
    results = []
    for block, label in zip(mine, labels, strict=True):
        answer = answers[block.id]
        document = float(block.number.rational())
        # its digits and unit, as the result beside it is written (not the TeX it is quoted in)
        unit = f" {block.unit.text}" if block.unit.text not in ("", "1") else ""
        results.append(
            Result(block.id, label, four_digits(answer.value), answer.unit,
                   f"{block.number.text}{unit}", change(answer.value, document))
        )  # fmt: skip
    return tuple(results)


def _reference(
    bound: str, by_id: dict[str, NumberBlock], computed: Mapping[str, object], exam: Exam
) -> list[Any]:
    """A ``:with:`` value as the script's data: ``["input", name]``, ``["number", id]`` (an
    earlier number's result) or ``["value", SI value]`` (a constant)."""
    if bound.startswith("@"):
        block = by_id[bound[1:]]
        if block.id in computed:
            return ["number", block.id]
        if block.input is not None:
            return ["input", block.input]
        return ["value", _finite(float(block.number.rational() * block.unit.factor))]
    if exam.input(bound) is not None:
        return ["input", bound]
    return ["value", _finite(float(literal_si(bound)))]  # the same reading of a literal as solve's


def _finite(value: float) -> float | None:
    """``value``, or None (JSON has no infinity; the script reads it as NaN)."""
    return value if math.isfinite(value) else None


def _json(value: object) -> str:
    """``value`` as JSON that is also a safe JavaScript expression wherever the script is
    put: no ``<`` (so no ``</script`` or ``<!--``), and U+2028/U+2029, which end a line in
    older JavaScript, escaped with everything else outside ASCII."""
    text = json.dumps(value, ensure_ascii=True, allow_nan=False, separators=(",", ":"))
    return text.replace("<", "\\u003c")


def _script(
    exam: Exam, code: list[str], computed: list[dict[str, Any]], tied: Mapping[str, Tie]
) -> str:
    inputs = [
        [
            i.name,
            {
                "si": _finite(float(i.number.rational() * i.unit.factor)),
                "factor": _finite(float(i.unit.factor)),
            },
        ]
        for i in exam.inputs
    ]
    ties = [
        [t.name, {"leader": t.leader, "sign": t.sign, "decimals": t.decimals}]
        for t in tied.values()
    ]
    data = _json({"inputs": inputs, "ties": ties, "numbers": computed})
    formulas = "".join(f"  {function},\n" for function in code)
    return f"{_PROLOGUE}const EXAM = {data};\nconst FORMULAS = [\n{formulas}];\n{_PAGE}"


_PROLOGUE = """"use strict";
// reentry-exams: each part's answers recomputed from its inputs, generated from the
// derivations' formulas. The exam's names and values are the one JSON value EXAM, read
// into Maps; nothing is evaluated from text.
"""

_PAGE = (Path(__file__).parent / "calculators.js").read_text(encoding="utf-8")
"""The engine's code that runs the calculators of every page, the same for every exam."""
