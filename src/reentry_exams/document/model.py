"""The document model: what a solution document says, frozen, each piece with its file and line.

Every block has a ``kind`` (what stages dispatch on) and an ``anchor`` (its id on the page,
in report.tex and in its verdicts). What a block writes is asked of the block itself (its
text lines, its Markdown, its display TeX): no stage tells the kinds apart to find them.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from typing import ClassVar, TypeVar

from ..quantities.numbers import Number
from ..quantities.units import Unit
from .location import Location, slug

__all__ = (
    "Block",
    "ClaimBlock",
    "EquationBlock",
    "EquationLine",
    "FigureBlock",
    "Heading",
    "Location",
    "MissingBlock",
    "NumberBlock",
    "Prose",
    "QuestionBlock",
    "Relation",
    "input_named",
    "of_kind",
    "slug",
)

Lines = Iterator[tuple[str, int]]


class _Writes:
    """What any block writes; each kind overrides what it has."""

    __slots__ = ()
    noun: ClassVar[str | None] = None
    """What a document calls it in an error about its anchor (``equation``), if it has one."""
    location: Location

    @property
    def called(self) -> str:
        """``equation (1)``: how an error names it."""
        return f"{self.noun}"

    def quoting(self) -> Lines:
        """Each (text, line) this block may quote numbers in."""
        return iter(())

    def markdown(self) -> Iterator[tuple[str, bool]]:
        """Each (Markdown, inline) part of its prose."""
        return iter(())

    def displayed(self) -> Lines:
        """Each (TeX, line) it displays as an equation, corrections included."""
        return iter(())


@dataclass(frozen=True, slots=True)
class Heading(_Writes):
    kind: ClassVar[str] = "heading"
    noun: ClassVar[str | None] = "heading id"
    level: int
    text: str
    id: str
    """The document's own id, ``{#2d}``."""
    location: Location

    @property
    def anchor(self) -> str:
        return f"part-{slug(self.id)}"

    @property
    def called(self) -> str:
        return f"heading id {self.id}"

    def quoting(self) -> Lines:
        # Its number (``0.1 Consistency``, ``4 Skip``) is the section's label, not a value.
        yield _SECTION_NUMBER.sub("", self.text, count=1), self.location.line

    def markdown(self) -> Iterator[tuple[str, bool]]:
        yield self.text, True


_SECTION_NUMBER = re.compile(r"^\s*\d+(?:\.\d+)*\.?(?=\s|$)")


@dataclass(frozen=True, slots=True)
class Relation:
    """An equation written inline, ``$x = y${=binding}``: checked like a display line."""

    latex: str
    bindings: tuple[str, ...]
    """What each ``=`` is checked against; empty when the document gives no binding."""
    location: Location
    ref: str
    """The part it stands in, e.g. ``2b``."""
    name: str
    """Its name among the exam's relations, ``2b-3f9a2c-1``, that its checks' ids are made of
    (:func:`.prose.relation_name`): no line number, so text inserted above leaves it."""
    display: bool = False
    """Written as display math (``$$...$$``) in prose, where no binding can follow it."""


@dataclass(frozen=True, slots=True)
class Prose(_Writes):
    """Markdown prose (paragraphs, lists) exactly as written."""

    kind: ClassVar[str] = "prose"
    text: str
    location: Location
    relations: tuple[Relation, ...] = ()

    @property
    def anchor(self) -> str:
        return f"line-{self.location.line}"

    def quoting(self) -> Lines:
        for offset, text in enumerate(self.text.splitlines()):
            yield text, self.location.line + offset

    def markdown(self) -> Iterator[tuple[str, bool]]:
        yield self.text, False


@dataclass(frozen=True, slots=True)
class EquationLine:
    """One line of a numbered display equation."""

    latex: str
    location: Location
    bindings: tuple[str, ...]
    """What each equation of the line's chain is checked against, one per ``=``."""
    corrections: dict[int, str] = field(default_factory=dict)
    """Corrected LaTeX of a pair (0-based pair index), recorded by the document."""
    errata: dict[int, str] = field(default_factory=dict)
    """The document's explanation of each recorded correction."""
    changes: dict[int, str] = field(default_factory=dict)
    """What each erratum changes, as the document names it (``V_e → V_c``)."""


@dataclass(frozen=True, slots=True)
class EquationBlock(_Writes):
    kind: ClassVar[str] = "equation"
    noun: ClassVar[str | None] = "equation"
    label: str
    """The document's number, e.g. ``(28)`` or ``(10.32[1])``."""
    lines: tuple[EquationLine, ...]
    cite: str | None
    location: Location
    taken_from: str | None = None
    """Where the equation is copied from (``:taken-from: slides of lecture 3``), when the
    document says so: the course's rules then ask for a citation (``reentry-exams lint``)."""

    @property
    def anchor(self) -> str:
        return f"eq-{slug(self.label)}"

    @property
    def called(self) -> str:
        return f"equation {self.label}"

    def quoting(self) -> Lines:
        for line in self.lines:
            yield line.latex, line.location.line

    def displayed(self) -> Lines:
        for line in self.lines:
            yield line.latex, line.location.line
            for correction in line.corrections.values():
                yield correction, line.location.line


@dataclass(frozen=True, slots=True)
class NumberBlock(_Writes):
    """A number quoted by the document, and how it is checked."""

    kind: ClassVar[str] = "number"
    quoted: str
    """Exactly as written, e.g. ``6157m/s``."""
    number: Number
    unit: Unit
    id: str
    ref: str
    """The label of the equation or part it belongs to, e.g. ``(30)`` or ``4b``."""
    formula: str | None
    arguments: tuple[tuple[str, str], ...]
    input: str | None
    same_as: str | None
    unchecked: str | None
    erratum: str | None
    location: Location
    symbol: str | None = None
    """The declared symbol whose value it is, when a line names it so (``V_{F,1}``); the
    formula's result otherwise."""
    changes: str | None = None
    """For an erratum: the written and the recomputed digits, ``1.922 → 1.841``."""
    ends: str | None = None
    """The line (its LaTeX) that the number ends, when nothing but that line says how it is
    checked: it is then recomputed from the side before it (:mod:`.ending`)."""
    about: str | None = None
    """What the number is, in the document's words (``:about:``): a calculator's name of
    its result ("speed at the lowest point of the first skip")."""

    @property
    def anchor(self) -> str:
        return f"check-answer-{self.id}"


@dataclass(frozen=True, slots=True)
class ClaimBlock(_Writes):
    kind: ClassVar[str] = "claim"
    noun: ClassVar[str | None] = "claim"
    part: str
    answer: str
    reason: str
    test: str | None
    unchecked: str | None
    erratum: str | None
    location: Location
    relations: tuple[Relation, ...] = ()
    statement: str | None = None
    """The statement a true/false answer decides (``:statement:``), as the exam asks it."""
    unchecked_reason: str | None = None
    """Why the reason in the body is not read (``:unchecked-reason:``)."""

    @property
    def anchor(self) -> str:
        return f"claim-{slug(self.part)}"

    @property
    def called(self) -> str:
        return f"claim {self.part}"

    def quoting(self) -> Lines:
        # The reason follows the directive's options: name the directive's line.
        for text in self.reason.splitlines():
            yield text, self.location.line

    def markdown(self) -> Iterator[tuple[str, bool]]:
        if self.reason:
            yield self.reason, False


@dataclass(frozen=True, slots=True)
class MissingBlock(_Writes):
    kind: ClassVar[str] = "missing"
    text: str
    location: Location

    @property
    def anchor(self) -> str:
        return f"missing-{self.location.line}"

    def quoting(self) -> Lines:
        for text in self.text.splitlines():
            yield text, self.location.line

    def markdown(self) -> Iterator[tuple[str, bool]]:
        yield self.text, True


@dataclass(frozen=True, slots=True)
class QuestionBlock(_Writes):
    """``{question}``: the exam's question of a part, as a TA copies it; shown first in the part.

    Its numbers are the exam's data as the question states them: nothing in it is checked."""

    kind: ClassVar[str] = "question"
    noun: ClassVar[str | None] = "question"
    part: str
    """The part it asks, ``2d``: the heading's above it, or the claim's it names."""
    text: str
    location: Location
    """Its text's first line: where an error in its math is."""
    line: int
    """The directive's line, which names its part."""

    @property
    def anchor(self) -> str:
        return f"question-{slug(self.part)}"

    @property
    def called(self) -> str:
        return f"question {self.part}"

    def markdown(self) -> Iterator[tuple[str, bool]]:
        yield self.text, False


@dataclass(frozen=True, slots=True)
class FigureBlock(_Writes):
    """A figure: plotted by ``derivations/`` (``plot``), or one the seed lost (``missing``).

    A lost figure may be redrawn: it then has both, and the report says it is a
    reconstruction, not the original.
    """

    kind: ClassVar[str] = "figure"
    noun: ClassVar[str | None] = "figure"
    name: str
    missing: str | None
    location: Location
    plot: str | None = None
    """``module.name`` of a plot in a module's ``PLOTS``."""
    arguments: tuple[tuple[str, str], ...] = ()
    """``(name, value)`` pairs of ``:with:``: an input's name, ``@id`` or a literal."""
    caption: str = ""
    """The document's caption, verbatim (the plot adds what it assumes)."""

    @property
    def anchor(self) -> str:
        return f"figure-{self.name}"

    def quoting(self) -> Lines:
        # The caption and the reason a figure is lost follow the directive's options.
        for text in (self.caption, self.missing or ""):
            for line in text.splitlines():
                yield line, self.location.line

    @property
    def called(self) -> str:
        return f"figure {self.name}"

    def markdown(self) -> Iterator[tuple[str, bool]]:
        if self.caption:
            yield self.caption, True


Block = (
    Heading | Prose | EquationBlock | NumberBlock | ClaimBlock | MissingBlock | QuestionBlock
) | FigureBlock
B = TypeVar("B", bound=_Writes)


def of_kind(blocks: Iterable[Block], kind: type[B]) -> list[B]:
    """The blocks of one kind, in document order."""
    return [block for block in blocks if isinstance(block, kind)]


def input_named(binding: str) -> str | None:
    """The input an ``input <name>`` binding names, or None for another binding."""
    return binding.removeprefix("input").strip() if binding.startswith("input ") else None
