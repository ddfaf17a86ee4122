"""Everything the command line prints passes here: stdout and stderr, made visible.

:func:`main` prints through :func:`visible_streams`, so that no line any command prints
(a table, an error, a note of ``solve`` or ``variant``, a warning of a library) carries a
control character, a separator or a terminal escape, nor starts a workflow command
(:mod:`..visible`). Each value from a document or a file name is made visible where it
enters its message too, so that it shows on its own line (``a\\n::x.md``); this is the
net under that. Text the program writes whole, with its values made visible already (a
progress line rewritten in place, the workflow commands of ``--format github``), is
written through :func:`unescaped`.
"""

from __future__ import annotations

import contextlib
import sys
from collections.abc import Iterator
from typing import Any, TextIO, cast

from ..visible import visible_lines

__all__ = ("unescaped", "visible_streams")


class _Visible:
    """A text stream that writes each text made visible, line by line, to ``stream``
    (anything else is ``stream``'s own: its encoding, its file number)."""

    def __init__(self, stream: TextIO) -> None:
        self.stream = stream

    def write(self, text: str) -> int:
        self.stream.write(visible_lines(text))
        return len(text)

    def __getattr__(self, name: str) -> Any:
        return getattr(self.stream, name)


def unescaped(stream: TextIO) -> TextIO:
    """The stream under ``stream``, for text whose every value is visible already and
    whose own control characters and commands are meant (``\\r``, ``::error``)."""
    return stream.stream if isinstance(stream, _Visible) else stream


@contextlib.contextmanager
def visible_streams() -> Iterator[None]:
    """``sys.stdout`` and ``sys.stderr`` made visible while the command runs."""
    out, err = sys.stdout, sys.stderr
    sys.stdout = cast(TextIO, _Visible(out))
    sys.stderr = cast(TextIO, _Visible(err))
    try:
        yield
    finally:
        sys.stdout.flush()
        sys.stderr.flush()
        sys.stdout, sys.stderr = out, err
