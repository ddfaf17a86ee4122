"""Calculators on the exam page: each part's answers recomputed as a reader changes inputs.

The script is generated at build time from the same SymPy formulas and ``:with:`` bindings
the checks and ``solve`` use, or the side a number ends (:mod:`..document.recipes`)
(``sympy.printing.jscode``). Everything the document names
(its inputs, its numbers' ids, what each formula is given) enters the script in one JSON
value, serialised once, and is read in the browser into ``Map`` objects: no name is code,
an object key or a property of ``Object.prototype`` (``__proto__``, ``constructor``), and
nothing is evaluated from text. The code around it is the formulas' and this module's own.
The page without JavaScript shows each calculator filled in with the exam's values.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import sympy as sp
from sympy.printing.jscode import jscode

from ..derive.registry import Registry
from ..document.exam import Exam
from ..document.model import NumberBlock, of_kind
from ..document.recipes import computation
from ..latex.notation import Notation
from ..solve import SolveError, literal_si, solve

__all__ = ("Calculator", "Field", "Result", "calculators")


@dataclass(frozen=True)
class Field:
    name: str
    """The input's name in the inputs table: the field's ``name``."""
    label: str
    """LaTeX: the symbol the formulas give it."""
    value: str
    unit: str


@dataclass(frozen=True)
class Result:
    id: str
    """The number's ``:id:``: the output's ``data-number``."""
    label: str
    value: str
    """At the exam's own inputs, for the page without JavaScript."""
    unit: str
    original: str


@dataclass(frozen=True)
class Calculator:
    part: str
    fields: tuple[Field, ...]
    results: tuple[Result, ...]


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
    needs: dict[str, dict[str, str]] = {}
    """Per number, the inputs it rests on, each with the symbol a formula gives it."""
    code, computed = [], []
    for block in numbers:
        needs[block.id] = {block.input: block.input} if block.input else {}
        if block.id not in computations:
            continue
        recipe = computations[block.id]
        local = {s: sp.Symbol(f"a{i}") for i, (s, _) in enumerate(recipe.bound)}
        references = []
        for symbol, bound in recipe.bound:
            references.append(_reference(bound, by_id, computations, exam))
            if bound.startswith("@"):
                needs[block.id].update(needs.get(bound[1:], {}))
            elif exam.input(bound) is not None:
                needs[block.id].setdefault(bound, notation.name(symbol))
        checks = "".join(
            f"if (!(({jscode(c.xreplace(local))}) > 0)) throw new RangeError({_json(why)});"
            for c, why in recipe.domain
        )
        params = ", ".join(str(s) for s in local.values())
        body = f"{checks}return {jscode(recipe.expression.xreplace(local))};"
        code.append(f"function ({params}) {{{body}}}")
        unit = float(block.unit.factor) if block.unit.text else 1.0
        computed.append({"id": block.id, "unit": _finite(unit), "with": references})
    parts = exam.parts()
    built = []
    for part in dict.fromkeys(parts[b.anchor] for b in formulas):
        mine = [b for b in formulas if parts[b.anchor] == part]
        inputs: dict[str, str] = {}
        for block in mine:
            inputs.update({k: v for k, v in needs[block.id].items() if k not in inputs})
        fields = []
        for name, label in inputs.items():
            inp = exam.input(name)
            assert inp is not None
            fields.append(Field(name, label, inp.number.text, inp.unit.text))
        results = tuple(
            Result(b.id, answers[b.id].symbol_latex, f"{answers[b.id].value:.10g}",
                   answers[b.id].unit, b.quoted)
            for b in mine
        )  # fmt: skip
        built.append(Calculator(part, tuple(fields), results))
    return tuple(built), _script(exam, code, computed)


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


def _script(exam: Exam, code: list[str], computed: list[dict[str, Any]]) -> str:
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
    data = _json({"inputs": inputs, "numbers": computed})
    formulas = "".join(f"  {function},\n" for function in code)
    return (
        f"{_PROLOGUE}const EXAM = {data};\n{_TABLES}const FORMULAS = [\n{formulas}];\n{_EPILOGUE}"
    )


_PROLOGUE = """"use strict";
// reentry-exams: each part's answers recomputed from its inputs, generated from the
// derivations' formulas. The exam's names and values are the one JSON value EXAM, read
// into Maps; nothing is evaluated from text.
"""

_TABLES = """const INPUTS = new Map(EXAM.inputs);
const UNIT_OF = new Map(EXAM.numbers.map((number) => [number.id, number.unit]));
"""

_EPILOGUE = """function finite(x) {
  if (!Number.isFinite(x)) throw new RangeError("undefined for these values");
  return x;
}
function argument([kind, what], v, n) {
  if (kind === "input") return v.get(what);
  if (kind === "number") return n.get(what);
  return what === null ? NaN : what;
}
function compute(v) {
  const n = new Map();
  EXAM.numbers.forEach((number, i) => {
    const values = number.with.map((reference) => argument(reference, v, n));
    n.set(number.id, finite(FORMULAS[i](...values)));
  });
  return n;
}
function update(form, edited) {
  const v = new Map();
  for (const [name, input] of INPUTS) v.set(name, input.si === null ? NaN : input.si);
  let bad = null;
  for (const field of form.querySelectorAll("input[name]")) {
    const message = form.querySelector(`[data-for="${CSS.escape(field.name)}"]`);
    if (message) message.textContent = "";
    const input = INPUTS.get(field.name);
    if (input === undefined) continue;
    const text = field.value.trim();
    const value = Number(text);
    if (text === "" || !Number.isFinite(value)) {
      bad = [field, text === "" ? "a value is needed" : "not a number"];
      continue;
    }
    v.set(field.name, value * input.factor);
  }
  let n = null;
  if (bad === null) {
    try { n = compute(v); } catch (error) { bad = [edited, error.message]; }
  }
  for (const output of form.querySelectorAll("output[data-number]")) {
    const id = output.dataset.number;
    output.value = n === null ? "\\u2014" : (n.get(id) / UNIT_OF.get(id)).toPrecision(10);
  }
  if (bad !== null && bad[0]) {
    const message = form.querySelector(`[data-for="${CSS.escape(bad[0].name)}"]`);
    if (message) message.textContent = bad[1];
  }
}
for (const form of document.querySelectorAll("form.calculator")) {
  form.addEventListener("input", (event) => update(form, event.target));
  form.addEventListener("submit", (event) => event.preventDefault());
}
"""
