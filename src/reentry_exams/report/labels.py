"""What a calculator calls its fields and results: the document's symbols and meanings.

A field is named by its symbol and what the nomenclature says it means (``\\gamma_E``,
"flight-path angle at entry"): the nomenclature's row of the input's own name, else of the
symbol the formula gives it, else the inputs table's description of it. A result is named
by its number's ``:about:``, else by the meaning of its symbol. Where two of one calculator
would read alike, each says what sets it apart, computed from the document: a result the
value of the input it is computed at, a field the exam's value. No internal name (an
input's or a number's id) is a label.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass

import sympy as sp

from ..document.exam import Exam
from ..document.model import NumberBlock
from ..latex.notation import Notation

__all__ = ("Label", "field_label", "distinct", "result_label")


@dataclass(frozen=True, slots=True)
class Label:
    symbol: str
    """LaTeX, the document's symbol; empty when the document declares none."""
    meaning: str
    """Authored text (math between ``$``): what the quantity is."""


def field_label(exam: Exam, notation: Notation, name: str, symbol: sp.Symbol | None) -> Label:
    """The label of the field of input ``name``, which a formula gives ``symbol``."""
    inp = exam.input(name)
    assert inp is not None  # the caller took the name from the inputs table
    # the symbols of derivations/ carry assumptions: the input's own name is matched by name
    own = next((e for e in exam.symbols.entries if e.symbol.name == name), None)
    for entry in (own, exam.symbols.by_symbol(symbol) if symbol is not None else None):
        if entry is not None and entry.meaning:
            return Label(entry.latex, entry.meaning)
    latex = notation.name(symbol) if symbol is not None else ""
    return Label(latex, inp.provenance)


def result_label(exam: Exam, notation: Notation, block: NumberBlock, latex: str) -> Label:
    """The label of the result of ``block``, whose symbol the page writes ``latex`` unless
    the document names it (``:symbol: V_{F,1}``)."""
    latex = block.symbol or latex
    if not latex and block.ends:  # the line it ends names it on its left: \frac{a}{g_0} = ...
        latex = block.ends.split("=")[0].strip()
    if block.about:
        return Label(latex, block.about)
    entry = exam.symbols.lookup(latex) if latex else None
    if entry is not None and entry.meaning:
        return Label(latex, entry.meaning)
    return Label(latex, f"the number of {block.ref}")


def distinct(labels: Sequence[Label], apart: Sequence[str]) -> list[Label]:
    """``labels``, each that reads like another with what sets it apart (``apart``, one a
    label: authored text) after its meaning."""
    seen = Counter(labels)
    return [
        Label(label.symbol, f"{label.meaning} ({why})") if seen[label] > 1 and why else label
        for label, why in zip(labels, apart, strict=True)
    ]


def exam_value(exam: Exam, name: str) -> str:
    """``the exam's 8 m/s``: what sets a field apart from another that reads alike."""
    inp = exam.input(name)
    assert inp is not None
    unit = f" {inp.unit.text}" if inp.unit.text not in ("", "1") else ""
    return f"the exam's {inp.number.text}{unit}"


def at_value(exam: Exam, label: Label, name: str) -> str:
    """``from $V$, the exam's 8 m/s``: what sets a result apart, the field of input
    ``name`` (labelled ``label``) it is computed from, named as that field is: the value in
    it is the reader's, not always the exam's."""
    symbol = f"${label.symbol}$" if label.symbol else label.meaning
    return f"from {symbol}, {exam_value(exam, name)}"
