"""The bibliography of an exam, from its ``.bib`` file, formatted by pybtex for each format."""

from __future__ import annotations

from dataclasses import dataclass

from pybtex.plugin import find_plugin

from ..document.bibliography import read_bibliography
from ..document.exam import Exam

__all__ = ("Reference", "references")


@dataclass(frozen=True)
class Reference:
    key: str
    label: str
    """The number shown, ``[1]``, in the order of the .bib file."""
    html: str
    """Formatted by pybtex's HTML backend, which escapes the text."""
    latex: str


def references(exam: Exam) -> list[Reference]:
    """Every entry of the exam's ``.bib`` (the reader has checked each cited key is there)."""
    if exam.bibliography is None:
        return []
    data = read_bibliography(exam.bibliography)
    if not data.entries:
        return []
    style = find_plugin("pybtex.style.formatting", "plain")(
        label_style="number", sorting_style="none"
    )
    html, latex = (
        find_plugin("pybtex.backends", "html")(),
        find_plugin("pybtex.backends", "latex")(),
    )
    return [
        Reference(entry.key, entry.label, entry.text.render(html), entry.text.render(latex))
        for entry in style.format_bibliography(data)
    ]
