"""A variant of an exam: new inputs drawn from the ranges of its table, every quoted number
recomputed at the digits it was quoted at, the original's errata corrected.

The stages are :mod:`.draw` (the inputs), :mod:`.chain` (the numbers, as the checker
computes them), :mod:`.renumber` (which written number is which) and :mod:`.rewrite` (the
text). A draw that leaves a formula outside its domain, or flips a number's sign, is
drawn again; the variant of a seed is the same text on every machine.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

from ..derive.registry import Registry
from ..document.exam import Drawn, Exam
from ..document.model import NumberBlock, of_kind
from ..document.source import read_source
from ..errors import ReentryExamsError
from ..quantities.numbers import Number
from .chain import Redraw, recompute
from .draw import NewInput, check_literals, draw
from .rewrite import rewrite
from .stale import left_as_written

__all__ = ("ATTEMPTS", "Variant", "VariantError", "make_variant")

ATTEMPTS = 200
"""Draws tried before a variant is given up: a range that rarely fits is a range to fix."""


class VariantError(ValueError, ReentryExamsError):
    """No variant can be made: no range to draw from, or no draw that fits."""


@dataclass(frozen=True)
class Variant:
    id: str
    """The variant's exam id, ``<exam>-variant-<seed>``: its file is ``<id>.md``."""
    text: str
    inputs: dict[str, NewInput]
    drawn: tuple[str, ...]
    """Each changed input, ``R_min = 4721 km (drawn from 4000..8000 km)``."""
    corrected: tuple[str, ...]
    """Each erratum of the original, and how the variant corrects it."""
    recomputed: tuple[str, ...]
    """Each number whose values the variant keeps that is written otherwise all the same:
    the original's was right within the rounding of its inputs, the variant's is computed
    from them as written."""
    left: tuple[str, ...]
    """Each number left as written whose spelling is one the variant changes elsewhere:
    for the author to look at."""
    redrawn: tuple[str, ...]
    """Why each rejected draw was rejected, in order."""
    attempt: int = 0
    """The draw it was made from (``start``, then one more per rejected draw)."""


def make_variant(exam: Exam, registry: Registry, seed: int, start: int = 0) -> Variant:
    """The variant of ``exam`` for ``seed``, from its draw ``start`` on (a DocumentError when
    the document's text does not let a variant be written; a VariantError when its ranges
    do not)."""
    if seed < 0:
        raise VariantError(f"--seed {seed}: a seed is a whole number, 0 or more")
    if not any(isinstance(i.varies, Drawn) for i in exam.inputs):
        raise VariantError(
            f"{exam.path}: no input has a range to draw a variant from; add one to the "
            "inputs table, e.g. :range-R_min: 4000..8000 km (see the README)"
        )
    identity = f"{exam.id}-variant-{seed}"
    if len(identity) > 64:
        raise VariantError(f"--seed {seed}: too long for the exam id {identity[:40]}...")
    redrawn = []
    for attempt in range(start, start + ATTEMPTS):
        inputs = draw(exam, seed, attempt)
        check_literals(exam, inputs)
        try:
            numbers = recompute(exam, registry, inputs)
        except Redraw as why:
            redrawn.append(str(why))
            continue
        source = read_source(exam.path)
        title = f"{exam.metadata.get('title', exam.id)} (variant {seed})"
        done = rewrite(exam, source.splitlines(), inputs, numbers, title)
        drawn = [
            f"{name} = {new.number.text}{_unit(exam, name)} ({new.how})"
            for name, new in inputs.items()
        ]
        text = "\n".join(done.lines) + ("\n" if source.endswith("\n") else "")
        again = tuple(_recomputed(exam, inputs, numbers))
        left = tuple(left_as_written(exam, source.splitlines(), done.scoped))
        return Variant(
            identity,
            text,
            inputs,
            tuple(drawn),
            tuple(done.notes),
            again,
            left,
            tuple(redrawn),
            attempt,
        )
    raise VariantError(
        f"{exam.id}: none of {ATTEMPTS} draws for seed {seed} fits every formula; the last: "
        f"{redrawn[-1]}. Narrow the ranges"
    )


def _recomputed(
    exam: Exam, inputs: dict[str, NewInput], numbers: dict[str, Number]
) -> Iterator[str]:
    for block in of_kind(exam.blocks, NumberBlock):
        if block.formula is None or block.erratum or numbers[block.id] == block.number:
            continue
        kept = all(
            (b[1:] in numbers and numbers[b[1:]] == getattr(exam.number(b[1:]), "number", None))
            if b.startswith("@")
            else b not in inputs
            for _, b in block.arguments
        )
        if kept:
            yield (
                f"{block.ref}: {block.quoted} is written {numbers[block.id].text}, computed from "
                "its values as written; the original's lies within their rounding"
            )


def _unit(exam: Exam, name: str) -> str:
    inp = exam.input(name)
    return f" {inp.unit.text}" if inp is not None and inp.unit.text not in ("", "1") else ""
