"""Sentences with math in them, as segments: no renderer has to find the math again.

An engine-written sentence is a :data:`Text`, a tuple of plain strings and
:class:`Math` pieces. Derivation authors write a detail or a caption with ``$...$``
around its math; :func:`authored` splits it once, where it enters the engine.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ("Math", "Text", "authored", "dollars", "plain", "text")


@dataclass(frozen=True, slots=True)
class Math:
    """Inline math, as TeX."""

    latex: str


Segment = str | Math
Text = tuple[Segment, ...]


def text(*parts: Segment | Text) -> Text:
    """Join strings, math and texts into one text, merging neighbouring strings."""
    out: list[Segment] = []
    for part in parts:
        for segment in part if isinstance(part, tuple) else (part,):
            if isinstance(segment, str) and out and isinstance(out[-1], str):
                out[-1] += segment
            elif segment != "":
                out.append(segment)
    return tuple(out)


def authored(written: str) -> Text:
    """An author's ``"... $x^2$ ..."`` as segments: every second piece between ``$`` is math."""
    pieces = written.split("$")
    if len(pieces) % 2 == 0:  # an odd number of $: no math, all text
        return (written,) if written else ()
    return text(*(Math(p) if i % 2 else p for i, p in enumerate(pieces)))


def dollars(value: Text) -> str:
    """``value`` as one string, math between ``$`` (verification.json, the console)."""
    return "".join(s if isinstance(s, str) else f"${s.latex}$" for s in value)


def plain(value: Text) -> str:
    """``value`` with its math as written TeX and no ``$``."""
    return "".join(s if isinstance(s, str) else s.latex for s in value)
