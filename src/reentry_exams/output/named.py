"""The file ``--output`` names, written as the user means it, never renamed over.

A regular file (or a new one) is replaced whole, as the build writes its own files. A
device or a FIFO (``/dev/null``, a pipe another program reads) is written through: a
rename would put a regular file where the device was. A symbolic link is refused: in a
checkout it may be a pull request's, pointing anywhere the job can write.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

from ..atomic import write_file
from ..errors import OutputError

__all__ = ("write_named",)

_THROUGH = os.O_WRONLY | os.O_NOFOLLOW | os.O_CLOEXEC


def write_named(path: Path, content: str) -> None:
    """Write ``content`` to ``path``: replaced whole if it is a regular file or none,
    written through if it is a device or a FIFO; :class:`OutputError` for a link or a
    folder, ``OSError`` when it cannot be written."""
    try:
        kind: int | None = os.lstat(path).st_mode
    except FileNotFoundError:
        kind = None
    if kind is not None and stat.S_ISLNK(kind):
        raise OutputError(
            "is a symbolic link: --output writes a file of its own (leave it out to print "
            "to stdout)"
        )
    if kind is not None and stat.S_ISDIR(kind):
        raise OutputError("is a folder; name the file to write")
    if kind is None or stat.S_ISREG(kind):
        write_file(path, content)
        return
    descriptor = os.open(path, _THROUGH)  # a FIFO waits here for its reader, as in a shell
    with os.fdopen(descriptor, "wb") as stream:
        became_a_file = stat.S_ISREG(os.fstat(stream.fileno()).st_mode)
        if not became_a_file:
            stream.write(content.encode("utf-8"))
    if became_a_file:  # since it was looked at: it is replaced whole, not overwritten
        write_file(path, content)
