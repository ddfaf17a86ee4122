"""The page's contents ("on this page"): each heading named by its title.

A part the document heads with its letter alone (``## a.``, ``## C``) is named by its
section's number and its letter (``2a``), and by its topic: the first words of its first
paragraph, or, when it opens with equations and has no paragraph of its own, the title of
the derivation its first equation is checked against. Everything is read from the
document; nothing is written for one exam.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from ..document.model import EquationBlock, Heading, Prose
from .model import Entry, Report

__all__ = ("ContentsItem", "contents")

#: A heading that is a part's letter alone: ``a.``, ``C``, ``(b)``, ``d)``.
_BARE_LETTER = re.compile(r"\(?([A-Za-z])[.)]?")
#: A section's own number at the start of its heading: ``2``, ``0.1``.
_NUMBER = re.compile(r"\d+(?:\.\d+)*")
#: Inline math with its optional binding (``$x$``, ``$x${=name}``) and markup.
_MATH = re.compile(r"\$\$?[^$]*\$\$?(?:\{[^}]*\})?")
_LINK = re.compile(r"\[([^\]]*)\]\([^)]*\)")
_MARKUP = re.compile(r"[*_`#>]+")
#: How many words of a paragraph name its part.
WORDS = 6


@dataclass(frozen=True)
class ContentsItem:
    anchor: str
    level: int
    text: str
    """The heading as the document writes it, for headings that are not a bare letter."""
    label: str = ""
    """A bare letter's part: its section's number and its letter (``2a``); else empty."""
    topic: str = ""
    """What a bare letter's part is about, in the document's words; may be empty."""


def _words(text: str) -> str:
    """The first :data:`WORDS` words of ``text`` before its first formula, without markup;
    empty when the paragraph opens with a formula."""
    before = _MATH.split(text, maxsplit=1)[0]
    plain = _MARKUP.sub("", _LINK.sub(r"\1", before))
    words = plain.split()
    if not words:
        return ""
    shown = " ".join(words[:WORDS]).rstrip(",;:.")
    return shown + ("…" if len(words) > WORDS else "")


def _topic(part: Sequence[Entry], titles: Mapping[str, str]) -> str:
    """The first words of the part's first paragraph, else its first equation's derivation."""
    for entry in part:
        if isinstance(entry.block, Prose):
            found = _words(entry.block.text)
            if found:
                return found
    for entry in part:
        if isinstance(entry.block, EquationBlock):
            for line in entry.block.lines:
                for binding in line.bindings:
                    title = titles.get(binding.split("/", 1)[0])
                    if title:
                        return title
    return ""


def contents(report: Report) -> tuple[ContentsItem, ...]:
    """The headings of the report's entries, in order, each named by its title."""
    entries = report.entries
    titles = {d.name: d.title for d in report.derivations}
    out: list[ContentsItem] = []
    number = ""
    headings = [i for i, e in enumerate(entries) if isinstance(e.block, Heading)]
    for at, index in enumerate(headings):
        heading = entries[index].block
        assert isinstance(heading, Heading)
        text = heading.text.strip()
        bare = _BARE_LETTER.fullmatch(text)
        if bare is None:
            found = _NUMBER.match(text)
            if heading.level == 1:
                number = found.group() if found else ""
            out.append(ContentsItem(heading.anchor, heading.level, text))
            continue
        end = headings[at + 1] if at + 1 < len(headings) else len(entries)
        label = number + bare.group(1).lower()
        topic = _topic(entries[index + 1 : end], titles)
        out.append(ContentsItem(heading.anchor, heading.level, text, label, topic))
    return tuple(out)
