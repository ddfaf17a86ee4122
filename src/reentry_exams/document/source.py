"""A document's file, read safely: a regular file (no link, no pipe), of bounded size, UTF-8.

A document comes from a student through a pull request: it is read as bytes under a size
limit, never followed through a symbolic link, never waited on (a FIFO would block the
build). Its name becomes the exam id, which names a folder and a page address: a safe
alphabet only.
"""

from __future__ import annotations

import os
import re
import stat
from pathlib import Path

from ..errors import DocumentError

__all__ = ("MAX_BYTES", "exam_id", "read_source")

MAX_BYTES = 2_000_000
"""The largest document (or .bib) read: 2 MB."""
_ID = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]{0,63}")


def read_source(path: Path) -> str:
    """The text of ``path``, or a :class:`DocumentError` saying why it cannot be read."""
    try:
        info = os.lstat(path)
    except OSError as error:
        raise DocumentError(path, 1, f"cannot read it: {error.strerror}") from None
    if stat.S_ISLNK(info.st_mode):
        raise DocumentError(
            path, 1, "is a symbolic link: a document is read from a file of its own"
        )
    if not stat.S_ISREG(info.st_mode):
        raise DocumentError(path, 1, "is not a regular file")
    if info.st_size > MAX_BYTES:
        raise DocumentError(path, 1, f"is {info.st_size} bytes; the limit is {MAX_BYTES}")
    flags = os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_NONBLOCK", 0)
    try:
        descriptor = os.open(path, flags)
        with os.fdopen(descriptor, "rb") as stream:
            data = stream.read(MAX_BYTES + 1)
    except OSError as error:
        raise DocumentError(path, 1, f"cannot read it: {error.strerror}") from None
    if len(data) > MAX_BYTES:
        raise DocumentError(path, 1, f"is over {MAX_BYTES} bytes, the limit")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        line = data[: error.start].count(b"\n") + 1
        raise DocumentError(path, line, f"not UTF-8 text ({error.reason})") from None
    if "\0" in text:
        line = text[: text.index("\0")].count("\n") + 1
        raise DocumentError(path, line, "holds a NUL character: not a text document")
    return text


def exam_id(path: Path) -> str:
    """The exam id the file's name gives: letters, digits, ``-`` and ``_``, 64 at most."""
    if not _ID.fullmatch(path.stem) or path.suffix != ".md":
        raise DocumentError(
            path,
            1,
            f"the file name {path.name!r} must be <exam-id>.md, the id of letters, digits, - "
            "and _ (it names the exam's folder and page)",
        )
    return path.stem
