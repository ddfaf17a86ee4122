"""Where on its block a check is, said as a reader of the page says it, and the anchor a
link to it lands on.

A chain ``a = b = c`` on one line has an equality at each ``=``; the page numbers each
``=`` above the sign (``a \\overset{1}{=} b \\overset{2}{=} c``), and a verdict about one
of them is headed by its name, ``Second equality``, so that a row of verdicts is never a
row of bare words. A block of several lines names its line the same way, ``(2), second
line``, where the errata list points at it; under the line itself a verdict needs no line.
The terminal's shorter ``line 2, first =`` is :func:`.errata.place`. A link to an
equation's check lands on its line (:func:`landing`), not on the verdict below it.
"""

from __future__ import annotations

from collections.abc import Sequence

from ..checks.verdict import Check
from ..latex.tokens import split_chain

__all__ = ("equalities_said", "landing", "line_anchor", "numbered", "ordinal", "said_place")

_ORDINALS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth")


def ordinal(number: int) -> str:
    """``first`` for 1, ``ninth`` past the list is ``9th``."""
    return _ORDINALS[number - 1] if 0 < number <= len(_ORDINALS) else f"{number}th"


def _chained(check: Check) -> bool:
    """Whether the check is about one ``=`` of a chain with more than one."""
    return check.latex is not None and check.pair is not None and len(split_chain(check.latex)) > 2


def equalities_said(check: Check, pairs: Sequence[int] = ()) -> str:
    """``second equality``, ``first and second equalities`` (the same mistake at ``pairs``,
    the check's own by default); nothing for a line with one ``=``."""
    if not _chained(check):
        return ""
    at = sorted(set(pairs)) or [check.pair or 1]
    names = [ordinal(pair) for pair in at]
    listed = ", ".join(names[:-1]) + " and " + names[-1] if len(names) > 1 else names[0]
    return f"{listed} {'equalities' if len(names) > 1 else 'equality'}"


def said_place(check: Check, lines: int = 1, pairs: Sequence[int] = ()) -> str:
    """Where in its block a check is: ``second line``, ``second equality``, ``third line,
    first and second equalities``; nothing for the only equation of a one-line block."""
    parts = []
    if lines > 1 and check.line is not None:
        parts.append(f"{ordinal(check.line)} line")
    said = equalities_said(check, pairs)
    if said:
        parts.append(said)
    return ", ".join(parts)


def numbered(shown: str, checks: Sequence[Check]) -> str:
    """The line as the page sets it, each ``=`` numbered above the sign when a verdict
    below names one of several; else the line as it is."""
    sides = split_chain(shown)
    if len(sides) < 3 or not any(_chained(c) for c in checks):
        return shown
    out = sides[0]
    for number, side in enumerate(sides[1:], 1):
        out += f"\\overset{{{number}}}{{=}}{side}"
    return out


def line_anchor(block: str, line: int) -> str:
    """The id of line ``line`` (1-based) of the equation block ``block``: ``eq-2-line-2``."""
    return f"{block}-line-{line}"


def landing(check: Check) -> str:
    """The id a link to ``check`` lands on: its equation's line, else the verdict itself."""
    if check.kind == "equation" and check.block and check.line is not None:
        return line_anchor(check.block, check.line)
    return f"check-{check.id}"
