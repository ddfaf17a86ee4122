"""An exam's ``.bib`` file, read while the document is: every cited key must be in it.

The ``.bib`` comes from the same pull request as the document and is as hostile: it is
read safely (a regular file, size-limited, no link), and its fields are only ever text.
"""

from __future__ import annotations

import re
from pathlib import Path

from pybtex.database import BibliographyData, parse_string
from pybtex.scanner import PybtexError

from ..errors import DocumentError
from .context import Context
from .model import EquationBlock
from .source import read_source

__all__ = ("check_citations", "read_bibliography")

_KEY = re.compile(r"[A-Za-z0-9][\w.:-]*")


def read_bibliography(path: Path) -> BibliographyData:
    """The entries of ``path``; a :class:`DocumentError` when it cannot be read."""
    text = read_source(path)
    try:
        data = parse_string(text, bib_format="bibtex")
    except PybtexError as error:
        line = getattr(error, "lineno", None) or 1
        raise DocumentError(path, line, f"cannot read the bibliography: {error}") from None
    for key in data.entries:
        if not _KEY.fullmatch(key):
            line = _line_of(text, key)
            raise DocumentError(
                path, line, f"bibliography key {key!r}: letters, digits, - _ . : only"
            )
    return data


def _line_of(text: str, key: str) -> int:
    at = text.find(key)
    return text[:at].count("\n") + 1 if at >= 0 else 1


def check_citations(context: Context, bib: Path) -> Path | None:
    """The exam's ``.bib`` if it has one; every ``:cite:`` key must be defined in it."""
    present = bib.exists() or bib.is_symlink()
    data = read_bibliography(bib) if present else BibliographyData()
    for block in context.blocks:
        if isinstance(block, EquationBlock) and block.cite and block.cite not in data.entries:
            raise context.error(
                block.location.line, f"cites {block.cite!r}, which {bib.name} does not define"
            )
    return bib if present else None
