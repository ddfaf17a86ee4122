"""The parts a student works, for the page's study view: each with its question and answers.

A part is a heading whose id is a section's number and a letter (``## a. {#2a}``, ``## C
{#4c}``), or any heading whose section holds a ``{question}``; and a claim that stands in no
such part (``{claim} 1a`` under ``# 1``) is a part of its own. A part runs to the next
heading (or, for a claim, to the next claim). Its question, wherever the document writes it
in the part, comes first; what follows is its answers: the worked solution, its verdicts,
its numbers, its calculator and simulated cases, which the page may hide until the student
asks to check the part. Everything outside a part is shown as it stands.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from ..document.model import ClaimBlock, Heading, QuestionBlock, slug

if TYPE_CHECKING:  # the report's model holds its study view: it imports this module
    from .model import Entry

__all__ = ("StudyPart", "study_items")

#: A part's heading id: a section's number and a letter, ``2d``, ``4c``, ``0.1a``.
_PART_ID = re.compile(r"\d+(?:\.\d+)*[A-Za-z]")


@dataclass(frozen=True)
class StudyPart:
    """One part as the study view shows it: heading, question, then what it may hide."""

    id: str
    """The part as the document names it, ``2d``."""
    heading: Entry | None
    """Its heading; None for a claim that is a part of its own."""
    question: Entry | None
    """Its ``{question}``, if the document copies the question's text."""
    answers: tuple[Entry, ...]

    @property
    def anchor(self) -> str:
        """The id of its answers on the page, ``answers-2d``."""
        return f"answers-{slug(self.id)}"

    @property
    def verdicts(self) -> int:
        """How many verdicts its answers show: what "Try it first" hides, with the rest."""
        return sum(len(e.checks) for e in self.answers)

    @property
    def hides(self) -> bool:
        """Whether it has answers to hide: a verdict, a calculator or a simulated case."""
        return any(e.checks or e.calculator or e.dynamics for e in self.answers)


def _opens(entries: Sequence[Entry], questions: set[str]) -> dict[int, str]:
    """The index of each entry that opens a part, with the part's id."""
    opens: dict[int, str] = {}
    in_part = False
    for index, entry in enumerate(entries):
        block = entry.block
        if isinstance(block, Heading):
            in_part = bool(_PART_ID.fullmatch(block.id)) or block.id in questions
            if in_part:
                opens[index] = block.id
        elif isinstance(block, ClaimBlock) and not in_part:
            opens[index] = block.part
    return opens


def study_items(entries: Sequence[Entry]) -> tuple[Entry | StudyPart, ...]:
    """``entries`` with the entries of each part gathered into a :class:`StudyPart`."""
    asked = {e.block.part: e for e in entries if isinstance(e.block, QuestionBlock)}
    opens = _opens(entries, set(asked))
    items: list[Entry | StudyPart] = []
    current: tuple[str, Entry | None, list[Entry]] | None = None

    def close() -> None:
        if current is not None:
            part, heading, answers = current
            items.append(StudyPart(part, heading, asked.pop(part, None), tuple(answers)))

    for index, entry in enumerate(entries):
        block = entry.block
        if isinstance(block, QuestionBlock) and block.part in opens.values():
            continue  # shown first in its part
        if index in opens:
            close()
            heading = entry if isinstance(block, Heading) else None
            current = (opens[index], heading, [] if heading else [entry])
        elif isinstance(block, Heading):
            close()
            current = None
            items.append(entry)
        elif current is not None:
            current[2].append(entry)
        else:
            items.append(entry)
    close()
    return tuple(items)
