"""The sentences of figure verdicts (see :mod:`.wording` for the shared rules)."""

from __future__ import annotations

from collections.abc import Sequence

from ..document.model import NumberBlock
from ..latex.text import Math, Text, sentence, sentences, text
from .bindings import Value
from .number_wording import ORIGIN, listed, quoted
from .verdict import Check, Status
from .wording import quantity_tex

__all__ = ("drawn_with", "drawn_with_failed", "from_inputs", "from_number", "number_at")


def from_inputs(value: Value) -> Text:
    """``$8\\ \\mathrm{m/s}$ from the inputs table (exam data)``."""
    origin = ORIGIN.get(value.kind, value.kind)
    return text(Math(quantity_tex(value.number, value.unit)), f" from the inputs table ({origin})")


def from_number(block: NumberBlock, check: Check) -> Text:
    """``$45.16\\ \\mathrm{m^2/s}$ of 3f (verified)``; an erratum says that the figure draws
    the document's value, not its correction."""
    said = {
        Status.VERIFIED: "verified",
        Status.INPUT: "quoted from the inputs table",
        Status.ERRATUM: "an erratum: drawn as the document writes it"
        + (f", not its correction {check.corrected_text}" if check.corrected_text else ""),
    }.get(check.status, str(check.status))
    return text(number_at(block), f" ({said})")


def number_at(block: NumberBlock) -> Text:
    """``$1.922$ of 2d``."""
    return text(Math(quoted(block)), f" of {block.ref}")


def drawn_with(values: Sequence[Text]) -> Text:
    """``Drawn only with values the checks hold: ...``."""
    return sentence("drawn only with values the checks hold: ", listed(values))


def drawn_with_failed(failing: Sequence[Text], values: Sequence[Text]) -> Text:
    """Which numbers of the figure fail their checks, then every value it is drawn with."""
    one = len(failing) == 1
    head = text(
        "the figure is drawn with ", listed(failing),
        f", which {'fails its' if one else 'fail their'} check: the page would show "
        f"{'a value' if one else 'values'} no check holds",
    )  # fmt: skip
    return sentences(head, text("its values: ", listed(values)))
