"""The course's citation rules (the document's section 0.1), as findings for ``lint``.

An equation copied from slides or a book cites its source, and the source's entry says
where to find the equation again: the document's name (``title``), its author, where it
is (``url``, ``howpublished``, ``journal``, ``booktitle`` or ``publisher``) and the page
or slide (``pages``, or a page or slide named in ``howpublished`` or ``note``). An
equation that says it is taken from a source (``:taken-from:``) and cites nothing is named.
These are findings, not verdicts: a document that breaks them still builds.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass

from pybtex.database import BibliographyData, Entry

from .exam import Exam
from .location import Location
from .model import EquationBlock, of_kind

__all__ = ("Finding", "citation_findings")

_WHERE = ("url", "howpublished", "journal", "booktitle", "publisher")
_PAGE = re.compile(r"\b(?:pages?|pp?\.|slides?)\s*\S", re.IGNORECASE)


@dataclass(frozen=True, slots=True)
class Finding:
    """One rule a document breaks, where."""

    location: Location
    message: str


def _missing(entry: Entry) -> list[str]:
    """What the course's rules ask of an entry and it does not say."""
    fields: Mapping[str, str] = {k.lower(): str(v) for k, v in entry.fields.items()}
    people = entry.persons.get("author") or entry.persons.get("editor")
    missing = []
    if not fields.get("title"):
        missing.append("the document's name (title)")
    if not people and not fields.get("author"):
        missing.append("its author (author)")
    if not any(fields.get(name) for name in _WHERE):
        missing.append("where it is (url or howpublished)")
    said = " ".join(fields.get(name, "") for name in ("howpublished", "note"))
    if not fields.get("pages") and not _PAGE.search(said):
        missing.append("the page or slide (pages, or 'page 15' / 'slide 12' in howpublished)")
    return missing


def citation_findings(exam: Exam, bibliography: BibliographyData) -> list[Finding]:
    """Every equation of ``exam`` that breaks the citation rules, in document order."""
    found = []
    for block in of_kind(exam.blocks, EquationBlock):
        if block.cite is None:
            if block.taken_from is not None:
                found.append(
                    Finding(
                        block.location,
                        f"{block.label} is taken from {block.taken_from} but cites nothing: "
                        "add :cite: with its entry in the .bib",
                    )
                )
            continue
        entry = bibliography.entries.get(block.cite)
        if entry is None:  # the reader refuses an undefined key; kept for a .bib edited since
            found.append(Finding(block.location, f"{block.label} cites {block.cite!r}, undefined"))
            continue
        missing = _missing(entry)
        if missing:
            found.append(
                Finding(
                    block.location,
                    f"{block.label} cites {block.cite!r}, whose entry lacks " + "; ".join(missing),
                )
            )
    return found
