"""Every number a document quotes is accounted for by a ``{number}`` directive.

A number in prose, an equation line, a claim's reason, a heading, a figure's caption or
the reason it is lost, or a ``{missing}`` note, that no directive after its block names,
would pass unchecked and unseen: one rule wherever it stands. Accounted for without a
directive: the numbers of an equation bound to ``@id`` (the substitution check tests each
one, and a repeat of ``id``'s result takes its verdict) or to ``input <name>`` (its one
number is that input, checked against the inputs table). Not quoted numbers, and so
exempt: single-digit integers (exponents, coefficients, list markers), labels of
equations such as ``(28)`` or ``(10.32[1])``, a heading's section number (``0.1``),
markdown list markers, and the text under the ``references`` heading (publication data,
typeset from the .bib).
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

from ..latex.tokens import split_chain
from ..quantities.numbers import POWER_OF_TEN, scientific
from .model import (
    Block,
    ClaimBlock,
    EquationBlock,
    Heading,
    NumberBlock,
    Prose,
    Relation,
    input_named,
)

__all__ = (
    "BINDING",
    "LABEL",
    "block_lines",
    "named_after",
    "quoted_number",
    "quoted_spans",
    "signed_digits",
    "Unnamed",
    "unaccounted_numbers",
    "unnamed",
)

_NUMBER = re.compile(
    rf"(?<![\w.\\])[+-]?\d+(?:\.\d+)?(?:{POWER_OF_TEN}|[eE][+-]?\d{{1,4}}(?![\w.]))?"
)
#: The label of an equation cited in text, ``(28)`` or ``(10.32[1])``: not a quoted number.
LABEL = re.compile(r"\(\d+(?:\.\d+)?(?:\[\d+\])?\)")
_LIST_MARKER = re.compile(r"^[ \t]*\d+[.)]\s", re.MULTILINE)
#: An address: a scheme of a few letters before ://, so the pattern cannot backtrack long.
_URL = re.compile(r"[A-Za-z][A-Za-z0-9+.-]{0,15}://\S*")
#: The binding of an inline relation, ``{=gliding/eom[1]}``: names, not numbers.
BINDING = re.compile(r"\{=[^}]*\}")
#: The heading id whose prose is the reference list.
REFERENCES = "references"


def _blank(pattern: re.Pattern[str], text: str) -> str:
    return pattern.sub(lambda m: " " * len(m.group()), text)


def block_lines(block: Block) -> Iterator[tuple[str, int]]:
    """The text a block quotes numbers in, one (text, line number) per source line:
    prose, equation lines, a claim's reason; nothing for other blocks."""
    return block.quoting()


def _checked_sides(latex: str, bindings: tuple[str, ...], inputs: frozenset[str]) -> str:
    """``latex`` with each side of an equation bound to ``@id`` or an input blanked: its
    numbers are that binding's to check."""
    sides = split_chain(latex)
    covered = {
        side
        for index, binding in enumerate(bindings[: len(sides) - 1])
        if binding.startswith("@") or input_named(binding) in inputs
        for side in (index, index + 1)
    }
    return "=".join(" " * len(side) if i in covered else side for i, side in enumerate(sides))


def _relations_checked(
    text: str, line: int, relations: tuple[Relation, ...], inputs: frozenset[str]
) -> str:
    for relation in relations:
        if relation.location.line == line and relation.latex in text:
            text = text.replace(
                relation.latex, _checked_sides(relation.latex, relation.bindings, inputs), 1
            )
    return text


def _quoting(block: Block, inputs: frozenset[str]) -> Iterator[tuple[str, int]]:
    """What :func:`block_lines` gives, less what the bindings of its equations check."""
    if isinstance(block, EquationBlock):
        for written in block.lines:
            yield _checked_sides(written.latex, written.bindings, inputs), written.location.line
        return
    relations = block.relations if isinstance(block, Prose | ClaimBlock) else ()
    for text, line in block_lines(block):
        yield _relations_checked(text, line, relations, inputs), line


def quoted_spans(text: str) -> Iterator[re.Match[str]]:
    """Each number of ``text`` the accounting sees, as a match of ``text`` itself: labels,
    list markers, addresses and bindings aside."""
    cleaned = _blank(BINDING, _blank(_URL, _blank(_LIST_MARKER, _blank(LABEL, text))))
    return _NUMBER.finditer(cleaned)


def quoted_number(text: str) -> str:
    """A quoted number as a directive writes it: unsigned, a power of ten in e-notation."""
    bare = text.lstrip("+-")
    mantissa = re.match(r"\d+(?:\.\d+)?", bare)
    if mantissa is not None and (powered := scientific(mantissa[0], bare[mantissa.end() :])):
        return powered[0]
    return bare


def signed_digits(text: str) -> str:
    """A number as written (``-0.262``, ``1.988 \\times 10^{6}``), its sign kept: the digits
    a :class:`~reentry_exams.quantities.numbers.Number` of it holds."""
    return ("-" if text.startswith("-") else "") + quoted_number(text)


@dataclass(frozen=True, slots=True)
class Unnamed:
    """A quoted number that no directive names and no binding checks, where it stands."""

    index: int
    """The position of its block among the document's blocks."""
    part: str
    """The id of the heading above it."""
    text: str
    """The source line it stands on, as the accounting reads it."""
    line: int
    match: re.Match[str]
    """The number, a match of ``text``."""


def named_after(blocks: Sequence[Block], index: int) -> set[str]:
    """The numbers the ``{number}`` directives right after block ``index`` quote, as
    :func:`quoted_number` writes them."""
    named = set()
    for following in blocks[index + 1 :]:
        if not isinstance(following, NumberBlock):
            break
        named.add(quoted_number(following.number.text))
    return named


def unnamed(blocks: Sequence[Block], inputs: frozenset[str] = frozenset()) -> Iterator[Unnamed]:
    """Each quoted number that no ``{number}`` directive after its block names and no
    binding checks (``inputs`` are the names of the exam's inputs)."""
    part = ""
    for index, block in enumerate(blocks):
        if isinstance(block, Heading):
            part = block.id
        if isinstance(block, NumberBlock) or part == REFERENCES:
            continue
        named = named_after(blocks, index)
        for text, line in _quoting(block, inputs):
            for match in quoted_spans(text):
                digits = quoted_number(match.group())
                if len(digits) > 1 and digits not in named:
                    yield Unnamed(index, part, text, line, match)


def unaccounted_numbers(
    blocks: Sequence[Block], inputs: frozenset[str] = frozenset()
) -> Iterator[tuple[str, int]]:
    """(number as written, line) of each quoted number that no ``{number}`` directive names
    and no binding checks (``inputs`` are the names of the exam's inputs)."""
    for number in unnamed(blocks, inputs):
        yield number.match.group(), number.line
