"""Mistakes in the document's numbers: a quoted answer or an input changed."""

from __future__ import annotations

import random
from collections.abc import Iterator

from reentry_exams.document.exam import Exam
from reentry_exams.document.model import (
    Block,
    ClaimBlock,
    EquationBlock,
    NumberBlock,
    Prose,
    input_named,
)

from .edits import Document, scaled
from .kinds import Mutant

__all__ = ("changed_answers", "changed_inputs")


def _quoted(exam: Exam) -> Iterator[tuple[NumberBlock, int]]:
    """Each number directive and the line of the block before it that quotes it."""
    blocks = list(exam.blocks)
    for index, block in enumerate(blocks):
        if not isinstance(block, NumberBlock):
            continue
        before: Block = next(b for b in reversed(blocks[:index]) if not isinstance(b, NumberBlock))
        at = next((n for t, n in before.quoting() if block.quoted in t), None)
        if at is not None:
            yield block, at


def _requoted(document: Document, block: NumberBlock, at: int, quoted: str) -> str | None:
    """The document with ``block``'s quoted text written ``quoted`` in the text and in its
    directive."""
    directive = block.location.line
    return document.replaced((at, block.quoted, quoted), (directive, block.quoted, quoted))


def changed_answers(exam: Exam, document: Document, chooser: random.Random) -> Iterator[Mutant]:
    for block, at in _quoted(exam):
        if block.formula is None:
            continue
        number = block.number.text
        new = scaled(number, chooser.uniform(1, 5) * chooser.choice((-1, 1)))
        quoted = block.quoted.replace(number, new, 1)
        text = _requoted(document, block, at, quoted)
        if text is not None:
            description = f"{block.id}: {block.quoted} -> {quoted}"
            yield Mutant("answer", description, text, (at, block.location.line))


def used_inputs(exam: Exam) -> set[str]:
    """The inputs some check reads (a figure's assumption is read by none)."""
    used = set()
    for block in exam.blocks:
        if isinstance(block, NumberBlock):
            used |= {block.input or ""} | {bound for _, bound in block.arguments}
        lines = block.lines if isinstance(block, EquationBlock) else ()
        relations = block.relations if isinstance(block, Prose | ClaimBlock) else ()
        for bindings in [line.bindings for line in lines] + [r.bindings for r in relations]:
            used |= {input_named(b) or "" for b in bindings}
    return used - {""}


def changed_inputs(exam: Exam, document: Document, chooser: random.Random) -> Iterator[Mutant]:
    used = used_inputs(exam)
    for inp in exam.inputs:
        if inp.name not in used:
            continue  # a figure's assumption: no check can see it
        new = scaled(inp.number.text, chooser.uniform(2, 5) * chooser.choice((-1, 1)))
        line = inp.location.line
        cells = document.line(line).split("|")
        cells[1] = cells[1].replace(inp.number.text, new, 1)
        text = document.replaced((line, document.line(line), "|".join(cells)))
        if text is not None:
            description = f"{inp.name}: {inp.number.text} -> {new}"
            yield Mutant("input", description, text, (line,), input=inp.name)
