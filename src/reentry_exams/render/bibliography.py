"""The bibliography of an exam: its cited entries, as plain text and safe links.

No field of a ``.bib`` is trusted: each becomes text (its TeX accents decoded, then
escaped by the renderer like any prose), never markup or TeX. A link is shown only for
an ``http(s)`` address of plain characters, or for a DOI the engine itself turns into a
``https://doi.org/`` address; anything else is text. Entries the exam does not cite are
left out.
"""

from __future__ import annotations

import codecs
import re
from dataclasses import dataclass

import latexcodec  # noqa: F401  (registers the "ulatex" codec)
from pybtex.database import Entry

from ..document.bibliography import read_bibliography
from ..document.exam import Exam
from ..document.model import EquationBlock, of_kind

__all__ = ("Reference", "references")

_URL = re.compile(r"https?://[A-Za-z0-9._~:/?=+%#@!$,;&-]+")
_DOI = re.compile(r"10\.\d{4,9}/[-._;()/:A-Za-z0-9]+")
_WHERE = ("journal", "booktitle", "howpublished", "publisher", "school", "institution")


@dataclass(frozen=True)
class Reference:
    key: str
    label: str
    """The number shown, ``1``, in the order the exam first cites it."""
    text: str
    """Authors, title, where and when, as plain text."""
    link: str | None
    """A safe ``http(s)`` address, or None."""


def _plain(value: str) -> str:
    """A field as text: TeX accents decoded, grouping braces and runs of spaces dropped."""
    try:
        decoded = str(codecs.decode(value, "ulatex"))  # type: ignore[call-overload]
    except (UnicodeError, ValueError):
        decoded = value
    return " ".join(decoded.replace("{", "").replace("}", "").split())


def _people(entry: Entry, role: str) -> str:
    names = []
    for person in entry.persons.get(role, ()):
        parts = [*person.first_names, *person.middle_names, *person.prelast_names]
        names.append(" ".join(_plain(p) for p in [*parts, *person.last_names]))
    return ", ".join(names)


def _link(entry: Entry) -> str | None:
    url = str(entry.fields.get("url", "")).strip()
    if _URL.fullmatch(url):
        return url
    doi = str(entry.fields.get("doi", "")).strip()
    return f"https://doi.org/{doi}" if _DOI.fullmatch(doi) else None


def _text(entry: Entry) -> str:
    fields = {name: _plain(value) for name, value in entry.fields.items()}
    where = next((fields[name] for name in _WHERE if fields.get(name)), "")
    pieces = [_people(entry, "author") or _people(entry, "editor"), fields.get("title", ""), where]
    pieces += [fields.get(name, "") for name in ("volume", "pages", "year", "note")]
    doi = fields.get("doi", "")
    if doi:
        pieces.append(f"doi:{doi}")
    url = fields.get("url", "")
    if url and not _URL.fullmatch(url):
        pieces.append(url)  # not a safe address: shown, not linked
    return ". ".join(piece for piece in pieces if piece) + "."


def references(exam: Exam) -> list[Reference]:
    """The entries ``exam`` cites, in the order it first cites them (the reader has checked
    each key is in its ``.bib``)."""
    if exam.bibliography is None:
        return []
    data = read_bibliography(exam.bibliography)
    cited = dict.fromkeys(b.cite for b in of_kind(exam.blocks, EquationBlock) if b.cite)
    return [
        Reference(key, str(number), _text(data.entries[key]), _link(data.entries[key]))
        for number, key in enumerate(cited, 1)
    ]
