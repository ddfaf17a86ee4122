"""Calculators on the exam page: each part's answers recomputed as a reader changes inputs.

The script is generated at build time from the same SymPy formulas and ``:with:`` bindings
the checks and ``solve`` use (``sympy.printing.jscode``). Every name and value of the
document enters it as JSON, never as code; nothing is evaluated from text in the browser.
The page without JavaScript shows each calculator filled in with the exam's values.
"""

from __future__ import annotations

import json
from dataclasses import dataclass

import sympy as sp
from sympy.printing.jscode import jscode

from ..derive.registry import Registry
from ..document.exam import Exam
from ..document.model import NumberBlock, of_kind
from ..latex.notation import Notation
from ..solve import literal_si, solve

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
    """Each part's calculator, and the script that runs them all (None if there are none)."""
    numbers = list(of_kind(exam.blocks, NumberBlock))
    formulas = [b for b in numbers if b.formula is not None]
    if not formulas:
        return (), None
    notation = Notation.of(exam.symbols, registry.notation)
    by_id = {b.id: b for b in numbers}
    answers = {a.id: a for a in solve(exam, registry).answers}
    needs: dict[str, dict[str, str]] = {}
    """Per number, the inputs it rests on, each with the symbol a formula gives it."""
    code = []
    for block in numbers:
        needs[block.id] = {block.input: block.input} if block.input else {}
        if block.formula is None:
            continue
        formula = registry.formulas[block.formula]
        by_name = {str(s): s for s in formula.arguments}
        local = {by_name[n]: sp.Symbol(f"a{i}") for i, (n, _) in enumerate(block.arguments)}
        arguments = []
        for name, bound in block.arguments:
            arguments.append(_value_js(bound, by_id, exam))
            if bound.startswith("@"):
                needs[block.id].update(needs.get(bound[1:], {}))
            elif exam.input(bound) is not None:
                needs[block.id].setdefault(bound, notation.name(by_name[name]))
        checks = "".join(
            f"if (!(({jscode(c.xreplace(local))}) > 0)) throw new RangeError({json.dumps(why)});"
            for c, why in formula.domain
        )
        body = f"{checks}return {jscode(formula.expression.xreplace(local))};"
        params = ", ".join(str(s) for s in local.values())
        code.append(
            f"n[{json.dumps(block.id)}] = finite((function ({params}) {{{body}}})"
            f"({', '.join(arguments)}));"
        )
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
    return tuple(built), _script(exam, code, numbers)


def _value_js(bound: str, by_id: dict[str, NumberBlock], exam: Exam) -> str:
    """A ``:with:`` value as JavaScript: an input, an earlier number, or a constant."""
    if bound.startswith("@"):
        block = by_id[bound[1:]]
        if block.formula is not None:
            return f"n[{json.dumps(block.id)}]"
        if block.input is not None:
            return f"v[{json.dumps(block.input)}]"
        return repr(float(block.number.rational() * block.unit.factor))
    if exam.input(bound) is not None:
        return f"v[{json.dumps(bound)}]"
    return repr(float(literal_si(bound)))  # the same reading of a literal as solve's


def _script(exam: Exam, code: list[str], numbers: list[NumberBlock]) -> str:
    inputs = {
        i.name: {"si": float(i.number.rational() * i.unit.factor), "factor": float(i.unit.factor)}
        for i in exam.inputs
    }
    units = {b.id: float(b.unit.factor) if b.unit.text else 1.0 for b in numbers}
    return (
        _PROLOGUE.replace("@INPUTS@", json.dumps(inputs)).replace("@UNITS@", json.dumps(units))
        + "function compute(v) {\n  const n = {};\n  "
        + "\n  ".join(code)
        + "\n  return n;\n}\n"
        + _EPILOGUE
    )


_PROLOGUE = """"use strict";
// reentry-exams: each part's answers recomputed from its inputs, generated from the
// derivations' formulas. Data enters as JSON; nothing is evaluated from text.
const INPUTS_OF_THE_EXAM = @INPUTS@;
const UNIT_OF = @UNITS@;
function finite(x) {
  if (!Number.isFinite(x)) throw new RangeError("undefined for these values");
  return x;
}
"""

_EPILOGUE = """function update(form, edited) {
  const v = {};
  for (const [name, input] of Object.entries(INPUTS_OF_THE_EXAM)) v[name] = input.si;
  let bad = null;
  for (const field of form.querySelectorAll("input[name]")) {
    const message = form.querySelector(`[data-for="${CSS.escape(field.name)}"]`);
    if (message) message.textContent = "";
    const text = field.value.trim();
    const value = Number(text);
    if (text === "" || !Number.isFinite(value)) {
      bad = [field, text === "" ? "a value is needed" : "not a number"];
      continue;
    }
    v[field.name] = value * INPUTS_OF_THE_EXAM[field.name].factor;
  }
  let n = null;
  if (bad === null) {
    try { n = compute(v); } catch (error) { bad = [edited, error.message]; }
  }
  for (const output of form.querySelectorAll("output[data-number]")) {
    const id = output.dataset.number;
    output.value = n === null ? "\\u2014" : (n[id] / UNIT_OF[id]).toPrecision(10);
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
