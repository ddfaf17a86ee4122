"""Progress of a long run, on stderr: one updating line on a terminal, plain lines else.

On a terminal (and not under CI, whose logs keep every carriage return) a single line is
rewritten in place: tasks done of all, whose the last one was, and the time so far. Into
a file or a CI log it prints a plain line at each tenth of the work, never a control
character.
"""

from __future__ import annotations

import os
import sys
import time
from typing import TextIO

from ..visible import visible
from .terminal import unescaped

__all__ = ("Progress",)


class Progress:
    """The ``tick`` of :func:`..pipeline.verify`; :meth:`close` ends the updating line."""

    def __init__(self, stream: TextIO | None = None, live: bool | None = None) -> None:
        self.stream = stream or sys.stderr
        self.live = _live(self.stream) if live is None else live
        self.started = time.monotonic()
        self.shown = 0
        """The tenth of the work the last plain line reported."""
        self.width = 0

    def __call__(self, done: int, total: int, whose: str) -> None:
        elapsed = time.monotonic() - self.started
        whose = visible(whose)
        line = f"[{done:>{len(str(total))}}/{total}] {whose}, {elapsed:.1f} s"
        if self.live:  # its own carriage return, under the made-visible stream
            unescaped(self.stream).write("\r" + line.ljust(self.width))
            self.width = max(self.width, len(line))
            self.stream.flush()
            return
        tenth = done * 10 // total
        if tenth > self.shown or done == total:
            self.shown = tenth
            self.stream.write(f"{done} of {total} tasks done ({whose}), {elapsed:.1f} s\n")
            self.stream.flush()

    def close(self) -> None:
        if self.live and self.width:
            unescaped(self.stream).write("\r" + " " * self.width + "\r")
            self.stream.flush()
            self.width = 0


def _live(stream: TextIO) -> bool:
    """A terminal that shows a rewritten line: not a file, not a CI log, not TERM=dumb."""
    if os.environ.get("CI") or os.environ.get("TERM") == "dumb":
        return False
    try:
        return stream.isatty()
    except (AttributeError, ValueError):
        return False
