"""Mistakes in the document's numbers: an answer or input changed, a unit changed, a digit
added, an erratum's correction replaced by another wrong one."""

from __future__ import annotations

import random
import re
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
from reentry_exams.errors import UnitError
from reentry_exams.quantities.units import Unit, parse_unit

from .edits import Document, one_more_digit, scaled
from .kinds import Mutant

__all__ = ("changed_answers", "changed_inputs", "changed_units", "errata", "more_digits")

#: Units that a prefix does not turn into another of the same dimension.
_OTHER_UNIT = {"rad": "deg", "deg": "rad", "s": "min", "N": "kN", "Pa": "kPa"}
#: A number of two digits or more in TeX (a single digit may be an exponent or a 1/2).
_MULTIDIGIT = re.compile(r"(?<![\w.\\])\d+\.\d+|(?<![\w.\\])\d{2,}(?![\w.])")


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


def _other(unit: Unit) -> str | None:
    """A unit of the same dimension as ``unit`` and another size: ``km/s`` for ``m/s``."""
    text = unit.text
    prefixed = text[1:] if text.startswith("k") else f"k{text}"
    for candidate in (_OTHER_UNIT.get(text), prefixed):
        if candidate is None:
            continue
        try:
            other = parse_unit(candidate)
        except UnitError:
            continue
        if other.dimension == unit.dimension and other.factor != unit.factor:
            return candidate
    return None


def changed_units(exam: Exam, document: Document) -> Iterator[Mutant]:
    """Each number's unit written another of its dimension: in the quoted text and its
    directive, or in its ``:unit:`` (and after the number in the text, where it is written)."""
    for block, at in _quoted(exam):
        if block.unchecked is not None or block.same_as is not None or not block.unit.text:
            continue
        new = _other(block.unit)
        if new is None or block.unit.text == "1":
            continue
        number = block.number.text
        written = block.quoted[block.quoted.index(number) + len(number) :].strip()
        if written:
            quoted = block.quoted.replace(written, new, 1)
            text = _requoted(document, block, at, quoted)
            description = f"{block.id}: {block.quoted} -> {quoted}"
        else:
            option = document.options(block.location.line).get("unit")
            if option is None:
                continue
            edits = [(option, document.line(option), f":unit: {new}")]
            after = re.search(
                rf"{re.escape(number)}\s*(?:\\text\{{\s*)?{re.escape(block.unit.text)}\b",
                document.line(at),
            )
            if after is not None:
                edits.append((at, after.group(), after.group().replace(block.unit.text, new)))
            text = document.replaced(*edits)
            description = f"{block.id}: {number} {block.unit.text} -> {number} {new}"
        if text is not None:
            yield Mutant("unit", description, text, (at, block.location.line))


def more_digits(exam: Exam, document: Document) -> Iterator[Mutant]:
    """Each checked number given one more digit than written, in the text and its directive
    (a number the document records as wrong is left: its erratum's correction carries the
    digits)."""
    for block, at in _quoted(exam):
        if block.unchecked is not None or block.erratum is not None:
            continue
        number = block.number.text
        quoted = block.quoted.replace(number, one_more_digit(number), 1)
        text = _requoted(document, block, at, quoted)
        if text is not None:
            description = f"{block.id}: {block.quoted} -> {quoted}"
            yield Mutant("digit", description, text, (at, block.location.line))


def _corrected(changes: str) -> set[str]:
    """The numbers a ``:changes:`` writes after an arrow: the correction's own numbers."""
    return {
        m.group()
        for item in changes.split(";")
        if "→" in item
        for m in _MULTIDIGIT.finditer(item.split("→", 1)[1])
    }


def errata(exam: Exam, document: Document, chooser: random.Random) -> Iterator[Mutant]:
    """Each number of an erratum's correction replaced by another 1-5 % away: in the
    ``:correct-L-P:`` and its ``:changes-L-P:`` (a number the line itself writes gains an
    ``old → new`` there), or in a number's ``:changes:``."""
    for block in exam.blocks:
        options = document.options(block.location.line)
        if isinstance(block, NumberBlock) and block.changes and "changes" in options:
            line = options["changes"]
            for number in sorted(_corrected(block.changes)):
                new = scaled(number, chooser.uniform(1, 5) * chooser.choice((-1, 1)))
                old = f"→ {number}"
                text = document.replaced((line, old, f"→ {new}"))
                if text is not None:
                    description = f"{block.id}: :changes: {block.changes} ({number} -> {new})"
                    yield Mutant("erratum", description, text, (line, block.location.line))
        if not isinstance(block, EquationBlock):
            continue
        for number_of_line, written in enumerate(block.lines, 1):
            for pair, correction in written.corrections.items():
                key = f"{number_of_line}-{pair + 1}"
                correct, changes = options.get(f"correct-{key}"), options.get(f"changes-{key}")
                if correct is None or changes is None:
                    continue
                targets = _corrected(written.changes.get(pair, ""))
                for match in _MULTIDIGIT.finditer(correction):
                    number = match.group()
                    new = scaled(number, chooser.uniform(1, 5) * chooser.choice((-1, 1)))
                    edits = [(correct, correction, _at(correction, match, new))]
                    if number in targets:
                        edits.append((changes, f"→ {number}", f"→ {new}"))
                    else:
                        said = document.line(changes)
                        edits.append((changes, said, f"{said}; {number} → {new}"))
                    text = document.replaced(*edits)
                    if text is not None:
                        description = f"{block.label} :correct-{key}: {number} -> {new}"
                        lines = (correct, changes, written.location.line)
                        yield Mutant("erratum", description, text, lines)


def _at(text: str, match: re.Match[str], new: str) -> str:
    return text[: match.start()] + new + text[match.end() :]
