"""Sentences with math in them, as segments: no renderer has to find the math again.

An engine-written sentence is a :data:`Text`, a tuple of plain strings and
:class:`Math` pieces. Derivation authors write a detail or a caption with ``$...$``
around its math; :func:`authored` splits it once, where it enters the engine.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = (
    "Math",
    "Text",
    "authored",
    "dollars",
    "joined",
    "plain",
    "sentence",
    "sentences",
    "text",
)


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


def sentence(*parts: Segment | Text) -> Text:
    """``parts`` as one sentence: its first letter a capital, a full stop at its end (and
    only one: an author's note that ends in one keeps it)."""
    joined = list(text(*parts))
    if not joined:
        return ()
    if isinstance(joined[0], str):
        joined[0] = joined[0][:1].upper() + joined[0][1:]
    last = joined[-1]
    if isinstance(last, Math):
        joined.append(".")
    elif not last.rstrip().endswith((".", "?", "!")):
        joined[-1] = last.rstrip() + "."
    return tuple(joined)


def sentences(*parts: Text) -> Text:
    """Sentences one after the other, a space between."""
    out: list[Segment | Text] = []
    for part in parts:
        if part:
            out.extend((" ", sentence(part)) if out else (sentence(part),))
    return text(*out)


def joined(items: list[Text], separator: str) -> list[Text]:
    """``items`` with ``separator`` after each but the last, for :func:`text`."""
    return [text(item, separator if i < len(items) - 1 else "") for i, item in enumerate(items)]
