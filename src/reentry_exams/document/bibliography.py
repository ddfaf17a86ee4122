"""An exam's ``.bib`` file, read while the document is: every cited key must be in it."""

from __future__ import annotations

import re
from pathlib import Path

from pybtex.database import BibliographyData, parse_file
from pybtex.scanner import PybtexError

from ..errors import DocumentError
from .context import Context
from .model import EquationBlock

__all__ = ("check_citations", "read_bibliography")

_KEY = re.compile(r"[A-Za-z0-9][\w.:-]*")


def read_bibliography(path: Path) -> BibliographyData:
    """The entries of ``path``; a :class:`DocumentError` when it cannot be read."""
    try:
        data = parse_file(str(path), bib_format="bibtex")
    except PybtexError as error:
        raise DocumentError(path, 1, f"cannot read the bibliography: {error}") from None
    for key in data.entries:
        if not _KEY.fullmatch(key):
            raise DocumentError(path, 1, f"bibliography key {key!r}: letters, digits, - _ . : only")
    return data


def check_citations(context: Context, bib: Path) -> Path | None:
    """The exam's ``.bib`` if it has one; every ``:cite:`` key must be defined in it."""
    data = read_bibliography(bib) if bib.is_file() else BibliographyData()
    for block in context.blocks:
        if isinstance(block, EquationBlock) and block.cite and block.cite not in data.entries:
            raise context.error(
                block.location.line, f"cites {block.cite!r}, which {bib.name} does not define"
            )
    return bib if bib.is_file() else None
