"""What a cache key and a cache entry hold of a document: what it says, not where it stands.

A key part is a block (or the nomenclature, or the inputs) as nested tuples, with the
document's path left out and every line counted from the block's first. A stored verdict
has its ``where`` without the document's path and with its line counted from its block's
first, and its ``block`` without the block's anchor; both are put back from the block it is
read for. So the same document in another checkout, a copy under another name, or the
document with a paragraph inserted above shares its keys and its entries.
"""

from __future__ import annotations

import functools
from dataclasses import fields, is_dataclass
from pathlib import Path
from typing import Any

from ..digest import digest
from ..document.exam import Exam
from ..document.model import Block
from ..latex.symbols import SymbolTable
from .context import Read

__all__ = ("block_of", "nomenclature", "placed", "portable", "read_digest", "unplaced")

#: A check's ``where`` in an entry, for the document's own path.
_HERE = "<document>"
#: A check's ``block`` in an entry, for the anchor of the block it is stored for.
_BLOCK = "<block>"


def portable(exam: Exam, value: object, origin: int | None = None) -> bytes:
    """``value`` as a key part, with ``exam``'s path (which every location in it holds)
    left out, and its lines counted from ``origin`` (left out when None): the same document
    elsewhere, or with text inserted above, has the same key."""
    return repr(_content(value, origin)).replace(repr(exam.path), _HERE).encode()


@functools.lru_cache(maxsize=64)
def nomenclature(table: SymbolTable, path: Path) -> bytes:
    """The nomenclature of the document at ``path`` as a key part (:func:`portable`): every
    block's key holds it, so a table is written out once, not once a block."""
    return repr(_content(table, None)).replace(repr(path), _HERE).encode()


def _content(value: object, origin: int | None) -> object:
    """What ``value`` says, as nested tuples: each field ``line`` in it (a
    :class:`Location`'s, a symbol's row) counted from ``origin``, or None when it is None."""
    if is_dataclass(value) and not isinstance(value, type):
        return (
            type(value).__name__,
            *(
                (f.name, _line(getattr(value, f.name), origin))
                if f.name == "line"
                else (f.name, _content(getattr(value, f.name), origin))
                for f in fields(value)
                if f.repr
            ),
        )
    if isinstance(value, tuple | list):
        return tuple(_content(item, origin) for item in value)
    if isinstance(value, dict):
        return tuple((k, _content(item, origin)) for k, item in value.items())
    return value


def _line(value: object, origin: int | None) -> object:
    """A line counted from ``origin``, or None when it is None."""
    if not isinstance(value, int) or isinstance(value, bool):
        return value
    return None if origin is None else value - origin


def block_of(exam: Exam | None, index: int) -> Block | None:
    """The block at ``index`` of ``exam``, which a part's verdicts stand in."""
    return None if exam is None else exam.blocks[index]


def read_digest(exam: Exam, read: Read) -> str:
    """A digest of what ``read`` names in ``exam`` now (None, when it is not there, too)."""
    kind, name = read
    found = exam.input(name) if kind == "input" else exam.number(name)
    return digest([kind.encode(), portable(exam, found)], 32)


def unplaced(record: dict[str, Any], here: str | None, block: Block | None) -> dict[str, Any]:
    """A check's record as an entry holds it: in ``where``, its document's path left out and
    its line counted from the first of ``block``, the block it is stored for; in ``block``,
    that block's anchor left out (a paragraph's holds its line)."""
    if here is None or block is None:
        return record
    return _moved(record, (here, _HERE), -block.location.line, (block.anchor, _BLOCK))


def placed(record: dict[str, Any], here: str | None, block: Block | None) -> dict[str, Any]:
    """The inverse of :func:`unplaced`, at ``block`` of the document ``here``."""
    if here is None or block is None:
        return record
    return _moved(record, (_HERE, here), block.location.line, (_BLOCK, block.anchor))


def _moved(
    record: dict[str, Any], document: tuple[str, str], shift: int, anchor: tuple[str, str]
) -> dict[str, Any]:
    """``record`` with the document ``document[0]`` of its ``where`` replaced by
    ``document[1]`` and the line moved by ``shift``, and a ``block`` ``anchor[0]`` by
    ``anchor[1]``."""
    moved = dict(record)
    where = record.get("where")
    path, _, line = where.rpartition(":") if isinstance(where, str) else ("", "", "")
    if path == document[0] and line.removeprefix("-").isdigit():
        moved["where"] = f"{document[1]}:{int(line) + shift}"
    if record.get("block") == anchor[0]:
        moved["block"] = anchor[1]
    return moved
