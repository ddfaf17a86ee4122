"""Mistakes in what the document says in words, and in numbers no directive names: a digit
of a heading, note, caption, table cell or figure option; a claim's statement; a
nomenclature entry."""

from __future__ import annotations

import re
from collections.abc import Iterator

from reentry_exams.document.exam import Exam
from reentry_exams.document.model import ClaimBlock, FigureBlock, Heading, MissingBlock
from reentry_exams.document.quoted import quoted_spans

from .edits import Document, another_digit
from .kinds import Mutant

__all__ = ("edited_claims", "edited_nomenclature", "unread_numbers")

#: Words whose negation a claim's statement may take, and how it reads negated.
NEGATIONS = (
    ("is", "is not"),
    ("are", "are not"),
    ("approaches", "does not approach"),
    ("assumes", "does not assume"),
    ("independent", "not independent"),
    ("can", "cannot"),
)
#: Key words of a statement, and one that says the opposite.
ANTONYMS = (
    ("independent", "dependent"),
    ("infinity", "zero"),
    ("maximum", "minimum"),
    ("increases", "decreases"),
    ("only", "also"),
    ("constant", "variable"),
    ("lowest", "highest"),
    ("entry", "exit"),
    ("ballistic", "gliding"),
)
_MATH = re.compile(r"\$[^$]*\$(?:\{=[^}]*\})?")


def _numbers(text: str) -> Iterator[str]:
    """The numbers of two digits or more in ``text`` as the accounting of quoted numbers
    sees them (labels, list markers, addresses aside), not part of a name (``WGS-84``)."""
    for match in quoted_spans(text):
        start = match.start() + (match.group()[0] in "+-")
        if start > 1 and text[start - 1] == "-" and text[start - 2].isalnum():
            continue
        if sum(c.isdigit() for c in match.group()) >= 2:
            yield match.group()


def _places(exam: Exam, document: Document) -> Iterator[tuple[str, int, str]]:
    """(where, line, text) of each place a number no check reads may stand."""
    for block in exam.blocks:
        at = block.location.line
        if isinstance(block, Heading):
            yield "heading", at, block.text
        elif isinstance(block, MissingBlock):
            for line in document.body(at):
                yield "{missing} note", line, document.line(line)
        elif isinstance(block, FigureBlock):
            for key, line in document.options(at).items():
                if key in ("caption", "missing", "with"):
                    yield f"figure :{key}:", line, document.line(line).split(":", 2)[2]
    for inp in exam.inputs:
        cells = document.line(inp.location.line).split("|")
        if len(cells) > 3:
            yield f"inputs table, {inp.name}'s provenance", inp.location.line, cells[-1]


def unread_numbers(exam: Exam, document: Document) -> Iterator[Mutant]:
    """A digit changed in each number of two or more digits where no directive names it."""
    for where, line, text in _places(exam, document):
        for number in _numbers(text):
            new = another_digit(number)
            changed = document.line(line).replace(text, text.replace(number, new, 1), 1)
            mutated = document.replaced((line, document.line(line), changed))
            if mutated is not None:
                yield Mutant("unread", f"{where}: {number} -> {new}", mutated, (line,))


def _outside_math(text: str, word: str) -> re.Match[str] | None:
    prose = _MATH.sub(lambda m: " " * len(m.group()), text)
    return re.search(rf"\b{re.escape(word)}\b", prose)


def _edits(line: str) -> Iterator[tuple[str, str]]:
    """The first negation and the first antonym that apply to ``line``, as (what, line)."""
    for table, what in ((NEGATIONS, "negated"), (ANTONYMS, "key word swapped")):
        for word, other in table:
            found = _outside_math(line, word)
            if found is not None:
                yield (
                    f"{what}: {word!r} -> {other!r}",
                    line[: found.start()] + other + line[found.end() :],
                )
                break


def edited_claims(exam: Exam, document: Document) -> Iterator[Mutant]:
    """Each tested claim's statement negated, and with a key word swapped for its opposite
    (an unchecked claim says so with its reason: it is not edited)."""
    for block in exam.blocks:
        if not isinstance(block, ClaimBlock) or block.test is None:
            continue
        body = [line for line in document.body(block.location.line) if document.line(line)]
        done: set[str] = set()
        for line in body:
            for what, changed in _edits(document.line(line)):
                kind = what.split(":")[0]
                if kind in done:
                    continue
                done.add(kind)
                text = document.replaced((line, document.line(line), changed))
                if text is not None:
                    lines = (block.location.line, line)
                    yield Mutant("claim", f"claim {block.part}, {what}", text, lines)


def edited_nomenclature(exam: Exam, document: Document) -> Iterator[Mutant]:
    """Each nomenclature entry given the unit of the next entry of another dimension, and
    the meaning of the next entry."""
    entries = exam.symbols.entries
    for index, entry in enumerate(entries):
        following = [*entries[index + 1 :], *entries[:index]]
        cells = document.line(entry.line).split("|")
        other = next((e for e in following if e.unit.dimension != entry.unit.dimension), None)
        if other is not None and len(cells) == 5:
            unit = [*cells[:2], f" {other.unit.text or '1'} ", *cells[3:]]
            text = document.replaced((entry.line, document.line(entry.line), "|".join(unit)))
            if text is not None:
                description = f"{entry.latex}: unit {entry.unit.text} -> {other.unit.text}"
                yield Mutant("nomenclature", description, text, (entry.line,))
        meaning = next((e for e in following if e.meaning != entry.meaning), None)
        if meaning is not None and len(cells) == 5:
            said = [*cells[:4], f" {meaning.meaning}"]
            text = document.replaced((entry.line, document.line(entry.line), "|".join(said)))
            if text is not None:
                description = f"{entry.latex}: meaning {entry.meaning!r} -> {meaning.meaning!r}"
                yield Mutant("nomenclature", description, text, (entry.line,))
