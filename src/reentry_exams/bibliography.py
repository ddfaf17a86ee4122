"""The bibliography of an exam, from its ``.bib`` file, formatted by pybtex."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from pybtex.database import BibliographyData, parse_file
from pybtex.plugin import find_plugin
from pybtex.scanner import PybtexError

from .errors import DocumentError

__all__ = ("Reference", "references")


@dataclass(frozen=True)
class Reference:
    key: str
    label: str
    """The number shown, ``[1]``, in the order of the .bib file."""
    html: str
    """Formatted by pybtex's HTML backend, which escapes the text."""
    latex: str


def references(path: Path | None, cited: tuple[str, ...], where: dict[str, int]) -> list[Reference]:
    """Every entry of ``path``; a cited key that it lacks is a :class:`DocumentError`.

    ``where`` gives, per cited key, the line of the document citing it.
    """
    data = BibliographyData() if path is None else _parse(path)
    for key in cited:
        if key not in data.entries:
            source = Path(str(path)) if path else Path("references.bib")
            raise DocumentError(
                source.with_suffix(".md"),
                where.get(key, 1),
                f"cites {key!r}, which {source.name} does not define",
            )
    if not data.entries:
        return []
    for key in data.entries:
        if not re.fullmatch(r"[A-Za-z0-9][\w.:-]*", key):
            raise DocumentError(
                Path(str(path)), 1, f"bibliography key {key!r}: letters, digits, - _ . : only"
            )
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


def _parse(path: Path) -> BibliographyData:
    try:
        return parse_file(str(path), bib_format="bibtex")
    except PybtexError as error:
        raise DocumentError(path, 1, f"cannot read the bibliography: {error}") from None
