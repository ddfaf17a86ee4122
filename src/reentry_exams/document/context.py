"""What the reader knows while it reads a document: the state every directive reads into."""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

from ..derive.registry import Registry
from ..errors import DocumentError
from ..latex.symbols import SymbolEntry
from .exam import CaseUse, Input
from .model import Block, Location

__all__ = ("Context",)


@dataclass
class Context:
    path: Path
    lines: list[str]
    registry: Registry
    metadata: dict[str, str] = field(default_factory=dict)
    metadata_line: int = 0
    symbols: list[SymbolEntry] = field(default_factory=list)
    inputs: list[Input] = field(default_factory=list)
    blocks: list[Block] = field(default_factory=list)
    cases: list[CaseUse] = field(default_factory=list)
    """The ``{simulation}`` directives read so far."""
    part: str = ""
    """The id of the heading read last: the part a number or claim belongs to."""
    relations: Counter[str] = field(default_factory=Counter)
    """The relations named so far, by part and digest (:func:`.prose.relation_name`)."""

    def error(self, line: int, message: str, related: tuple[int, ...] = ()) -> DocumentError:
        """A :class:`DocumentError` at ``line``, showing that line of the document."""
        source = self.lines[line - 1] if 0 < line <= len(self.lines) else None
        return DocumentError(self.path, line, message, source, related)

    def at(self, line: int) -> Location:
        return Location(self.path, line)

    def rows(self, body: Iterable[tuple[str, int]], shape: str) -> Iterator[tuple[list[str], int]]:
        """The cells of each row of a table directive (``a | b | c``), blank lines skipped;
        ``shape`` names the columns, and a row with another count of cells is an error."""
        columns = shape.count("|") + 1
        for text, row in body:
            if not text.strip():
                continue
            cells = [cell.strip() for cell in text.split("|")]
            if len(cells) != columns:
                raise self.error(row, shape)
            yield cells, row
