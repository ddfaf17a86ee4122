"""Rounded inputs whose rounding nothing checks, as findings for ``lint``.

A ``rounded(<exact>)`` input says that its value is the solution's rounding of an exact
one. That claim is checked where a ``{number}`` quotes the input (``:input: name``); a line
that only substitutes it (``@id``) or quotes it (``input <name>``) takes the value as
written. An input of this kind that no ``{number}`` quotes is named, so that its rounding
is checked once.
"""

from __future__ import annotations

from collections.abc import Iterator

from .citations import Finding
from .exam import Exam
from .model import NumberBlock, of_kind

__all__ = ("rounding_findings",)


def rounding_findings(exam: Exam) -> Iterator[Finding]:
    quoted = {block.input for block in of_kind(exam.blocks, NumberBlock)}
    for inp in exam.inputs:
        if inp.kind != "rounded" or inp.rounds is None or inp.name in quoted:
            continue
        number, unit = inp.rounds
        yield Finding(
            inp.location,
            f"input {inp.name} is the solution's rounding of {number.text} {unit.text}, but no "
            f"{{number}} quotes it, so the rounding is not checked: quote it once, with a "
            f"{{number}} {inp.number.text} {inp.unit.text} that has :input: {inp.name}",
        )
