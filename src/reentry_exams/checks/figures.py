"""Figures: a plotted figure holds when every value it is drawn with is one the checks hold.

``verify`` draws nothing, so a figure is checked by what it is drawn with, its ``:with:``
values: the reader has already made each an input of the inputs table or a checked
number of the right kind (:mod:`..document.drawn_values`). The figure's verdict is
verified when every number it draws has a check that holds (verified, an input, or an
erratum the document records, which the figure draws as the document writes it), and
failed, naming the figure and its line, when one fails: ``build`` would draw it all the
same.
"""

from __future__ import annotations

from ..document.model import FigureBlock
from . import figure_wording as wording
from .bindings import value_of
from .context import Checker
from .numbers import number_verdict
from .verdict import Check, Status

__all__ = ("check_figure", "drawn_ids")


def drawn_ids(block: FigureBlock) -> set[str]:
    """The ids of the quoted numbers a figure is drawn with."""
    return {bound[1:] for _, bound in block.arguments if bound.startswith("@")}


def check_figure(checker: Checker, block: FigureBlock) -> list[Check]:
    """The verdict on the values of a plotted figure (none for a figure only missing)."""
    if block.plot is None:
        return []
    shown, failing, records = [], [], []
    for name, bound in block.arguments:
        value = value_of(checker, bound)
        records.append(
            {"symbol": name, "value": value.number, "unit": value.unit or "1",
             "kind": value.kind, "source_ref": value.source}
        )  # fmt: skip
        number = checker.number(bound[1:]) if bound.startswith("@") else None
        if number is None:
            shown.append(wording.from_inputs(value))
            continue
        verdict = number_verdict(checker, number.id)
        shown.append(wording.from_number(number, verdict))
        if verdict.status is Status.FAILED:
            failing.append(wording.number_at(number))
    return [
        Check(
            id=f"figure-{block.name}",
            kind="figure",
            ref=block.name,
            where=block.location.where(checker.root),
            block=block.anchor,
            status=Status.FAILED if failing else Status.VERIFIED,
            detail=wording.drawn_with_failed(failing, shown)
            if failing
            else wording.drawn_with(shown),
            inputs=tuple(records),
        )
    ]
