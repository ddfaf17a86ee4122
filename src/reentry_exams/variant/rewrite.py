"""The variant's text: the original's lines, with its numbers, errata and inputs rewritten.

Every other byte is the original's: prose, equations, directives and their order. An
erratum is corrected, not carried: an equation is written as its correction says (and
loses its ``:correct-:``, ``:erratum-:`` and ``:changes-:`` options), a number is written
recomputed (and loses ``:erratum:`` and ``:changes:``), a true/false claim takes the
other answer with the erratum's explanation as its reason (which it says is not read).
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass, field

from ..document.exam import Exam
from ..document.model import Block, ClaimBlock, EquationBlock, NumberBlock, Prose, of_kind
from ..errors import DocumentError
from ..quantities.numbers import Number
from .corrected import corrected_line
from .draw import NewInput
from .renumber import Mapping, renumbered, renumbered_bindings, scopes
from .rescaled import placed, written_text

__all__ = ("OPTION_LINE", "Rewritten", "rewrite")

OPTION_LINE = re.compile(r"^\s*:(?P<key>[\w.-]+):")
"""A directive's option line, as the reader takes it (indented with its fence or not)."""
_FENCE = re.compile(r"^\s*`{3,}\s*\{(?P<name>[\w-]+)\}")
_ARGUMENT = re.compile(r"^(?P<head>\s*`{3,}\s*\{number\}\s*)[+-]?\d+(?:\.\d+)?")
_LEADING = re.compile(r"^(?P<space>\s*)[+-]?\d+(?:\.\d+)?")
_ROUNDED = re.compile(r"^(?P<head>\s*rounded\(\s*)[+-]?\d+(?:\.\d+)?")
_MATH = re.compile(r"\$[^$]*\$")


@dataclass
class Rewritten:
    lines: list[str]
    notes: list[str] = field(default_factory=list)
    """What the variant corrected or kept, for its author."""
    scoped: dict[int, Mapping] = field(default_factory=dict)
    """The mapping each renumbered line of the original was renumbered with."""


def rewrite(
    exam: Exam,
    source: list[str],
    inputs: dict[str, NewInput],
    numbers: dict[str, Number],
    title: str,
) -> Rewritten:
    """``source`` (the original's lines) as the variant writes them."""
    done = Rewritten(list(source))
    edits: dict[int, str | None] = {}
    """1-based line -> its new text, or None to drop it."""
    _exam_title(source, edits, title)
    _inputs(exam, source, inputs, edits)
    values = {name: new.number for name, new in inputs.items()}
    for block, mapping in scopes(exam, values, numbers):
        before = set(edits)
        _block(exam, source, block, mapping, edits, done.notes)
        done.scoped.update(dict.fromkeys(set(edits) - before, mapping))
    for block in of_kind(exam.blocks, NumberBlock):
        _number(source, block, numbers[block.id], edits, done.notes)
    done.lines = []
    for line, text in enumerate(source, 1):
        edited = edits.get(line, text)
        if edited is not None:
            done.lines.append(edited)
    return done


def _indent(text: str) -> str:
    return text[: len(text) - len(text.lstrip())]


def _options(source: list[str], fence: int) -> Iterator[tuple[str, int]]:
    """(key, line) of each option of the directive whose fence is at line ``fence``."""
    line = fence + 1
    while line <= len(source) and (match := OPTION_LINE.match(source[line - 1])):
        yield match["key"], line
        line += 1


def _exam_title(source: list[str], edits: dict[int, str | None], title: str) -> None:
    fence = next(
        i + 1 for i, text in enumerate(source) if (m := _FENCE.match(text)) and m["name"] == "exam"
    )
    for key, line in _options(source, fence):
        if key == "title":
            edits[line] = f"{_indent(source[line - 1])}:title: {title}"
            return
    edits[fence] = f"{source[fence - 1]}\n:title: {title}"


def _inputs(
    exam: Exam, source: list[str], inputs: dict[str, NewInput], edits: dict[int, str | None]
) -> None:
    for inp in exam.inputs:
        if (new := inputs.get(inp.name)) is not None:
            edits[inp.location.line] = _row(source[inp.location.line - 1], inp.number, new)


def _row(text: str, old: Number, new: NewInput) -> str:
    """A row of the inputs table with the new value (and the new value it rounds); the
    provenance says how the variant set it, its math renumbered."""
    cells = text.split("|")
    value, rounds = new.number.text, new.rounds.text if new.rounds else None
    cells[1] = _LEADING.sub(lambda m: m["space"] + value, cells[1], count=1)
    if rounds is not None:
        cells[2] = _ROUNDED.sub(lambda m: m["head"] + rounds, cells[2], count=1)
    mapping = {old.text.lstrip("+-"): value.lstrip("+-")}
    provenance = _MATH.sub(lambda m: renumbered(m.group(), mapping), cells[3].rstrip())
    cells[3] = f"{provenance}; in this variant, {new.how}"
    return "|".join(cells)


def _block(
    exam: Exam,
    source: list[str],
    block: Block,
    mapping: Mapping,
    edits: dict[int, str | None],
    notes: list[str],
) -> None:
    if isinstance(block, Prose):
        for text, line in block.quoting():
            edits[line] = renumbered(text, mapping)
    elif isinstance(block, EquationBlock):
        _equation(exam, source, block, mapping, edits, notes)
    elif isinstance(block, ClaimBlock):
        _claim(exam, source, block, mapping, edits, notes)


def _equation(
    exam: Exam,
    source: list[str],
    block: EquationBlock,
    mapping: Mapping,
    edits: dict[int, str | None],
    notes: list[str],
) -> None:
    for number, line in enumerate(block.lines, 1):
        written = corrected_line(exam, block, line)
        edits[line.location.line] = _indent(source[line.location.line - 1]) + renumbered(
            written, mapping
        )
        for pair, erratum in sorted(line.errata.items()):
            notes.append(
                f"{block.label} line {number}, equation {pair + 1}: written as the original's "
                f"correction ({line.changes.get(pair, '')}): {erratum}"
            )
    for key, option in _options(source, block.location.line):
        if re.fullmatch(r"(correct|erratum|changes)-\d+-\d+", key):
            edits[option] = None
        elif key.isdigit():
            edits[option] = renumbered_bindings(source[option - 1], mapping)


def _claim(
    exam: Exam,
    source: list[str],
    block: ClaimBlock,
    mapping: Mapping,
    edits: dict[int, str | None],
    notes: list[str],
) -> None:
    options = dict(_options(source, block.location.line))
    last = max(options.values(), default=block.location.line)
    body = range(last + 1, _closing(source, last) + 1)
    if block.erratum is None:
        for line in body:
            edits[line] = renumbered(source[line - 1], mapping)
        return
    if not block.answer:
        raise DocumentError(
            exam.path,
            block.location.line,
            f"claim {block.part} records an erratum but no true/false answer: the variant "
            "cannot correct a statement it would have to rewrite",
        )
    right = "False" if block.answer == "True" else "True"
    answer = options["answer"]
    # The erratum's explanation becomes the reason: prose that no claim knows, said so.
    indent = _indent(source[answer - 1])
    edits[answer] = (
        f"{indent}:answer: {right}\n"
        f"{indent}:unchecked-reason: the original's erratum, which no test reads"
    )
    edits[options["erratum"]] = None
    for line in body:
        edits[line] = None
    reason = renumbered(_unbound_relations(block.erratum), mapping)
    if body:
        edits[body.start] = reason
    else:  # after the last option, whatever became of it (dropped, or rewritten)
        prior = edits.get(last, source[last - 1])
        edits[last] = reason if prior is None else f"{prior}\n{reason}"
    notes.append(
        f"claim {block.part}: answered {right}, not the original's {block.answer}, with the "
        f"erratum's explanation as its reason: {block.erratum}"
    )


def _unbound_relations(note: str) -> str:
    """An erratum's explanation as a reason: an equation it writes in its math is the
    erratum's, which no step checks, and says so (a reason's relations need a binding)."""
    return _MATH.sub(
        lambda m: (
            m.group() + ("{=unchecked as the original's erratum wrote it}" * ("=" in m.group()))
        ),
        note,
    )


def _closing(source: list[str], after: int) -> int:
    """The last line of a directive's body: the line before its closing fence."""
    line = after + 1
    while line <= len(source) and not source[line - 1].strip().startswith("```"):
        line += 1
    return line - 1


def _number(
    source: list[str],
    block: NumberBlock,
    new: Number,
    edits: dict[int, str | None],
    notes: list[str],
) -> None:
    fence = block.location.line
    argument = source[fence - 1]
    head = _ARGUMENT.match(argument)
    if head is not None:  # the number, and a rescaled one's unit after it
        written, taken = placed(written_text(new), argument[head.end() :])
        edits[fence] = head["head"] + written + argument[head.end() + taken :]
    if block.erratum is not None:
        notes.append(
            f"{block.ref}: {block.number.text} ({block.id}) was an erratum of the original, "
            f"written here recomputed as {new.text}: {block.erratum}"
        )
        for key, line in _options(source, fence):
            if key in ("erratum", "changes"):
                edits[line] = None
    if block.formula is None and block.input is None and block.same_as is None and not block.ends:
        notes.append(f"{block.ref}: {block.quoted} ({block.id}) is unchecked and kept as written")
