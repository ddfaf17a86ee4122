"""What's wrong, in one minute: the mistakes that change an answer, ranked, and the slips.

Each erratum of the list (:mod:`.errata`) is one of

- a wrong answer: a quoted number or a true/false answer (a claim) that is an erratum or
  fails;
- a mistake an answer rests on: a line whose step a later answer rests on (:mod:`.graph`),
  or a number a later answer quotes, unless all it changes is brackets (``\\left(``), how
  the line is set and not what it computes with;
- a slip: any other, listed after, grouped by what it changes.

Wrong answers come first, the most wrong first (a true/false answer wholly, a number by
its relative error), then the mistakes by how many answers rest on them; ties keep the
list's order. Every sentence is made of the checked values.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

from ..checks.verdict import Check, Status
from ..document.model import Block, ClaimBlock
from ..latex.text import Text, authored, dollars, joined, text
from .errata import Erratum, bare, mistake_of, said_changes
from .graph import Answer, Upstream, answers, resting

__all__ = ("Overview", "SlipGroup", "Wrong", "overview", "typesetting")

_BRACKETS = {"(", ")", "[", "]", "\\{", "\\}", "\\lbrace", "\\rbrace", "{", "}", "|"}


@dataclass(frozen=True)
class Wrong:
    """A mistake that changes an answer, in one sentence."""

    erratum: Erratum
    said: Text
    rests: tuple[Answer, ...] = ()
    """The answers that rest on it."""

    @property
    def answer(self) -> bool:
        """Whether it is a wrong answer itself (not a mistake one rests on)."""
        return self.erratum.check.kind in ("answer", "claim")


@dataclass(frozen=True)
class SlipGroup:
    """Slips that change the same thing, none an answer rests on."""

    what: Text
    items: tuple[Erratum, ...]


@dataclass(frozen=True)
class Overview:
    wrong: tuple[Wrong, ...] = ()
    slips: tuple[SlipGroup, ...] = ()

    @property
    def slip_count(self) -> int:
        return sum(len(g.items) for g in self.slips)

    @property
    def said(self) -> str:
        """``12 errata: 9 change an answer, 3 slips change none.``"""
        total = len(self.wrong) + self.slip_count
        if not total:
            return "Nothing: every check agrees with the document."
        noun = Status.ERRATUM.counted(total)
        changes = f"{len(self.wrong)} {'changes' if len(self.wrong) == 1 else 'change'} an answer"
        slips = self.slip_count
        rest = f", {slips} {'slip changes' if slips == 1 else 'slips change'} none" if slips else ""
        return f"{noun}: {changes}{rest}."


def typesetting(changes: str) -> bool:
    """Whether ``changes`` (``+ \\left(; + \\right)``) only adds or removes brackets."""
    parts = [c.strip() for c in changes.split(";") if c.strip()]
    return bool(parts) and all(c[:2] in ("+ ", "- ") and bare(c[2:]) in _BRACKETS for c in parts)


def _weight(check: Check) -> float:
    """How wrong an answer is: a true/false answer or a failure wholly, a number by its
    relative error."""
    if check.kind == "claim" or check.status is Status.FAILED:
        return 1.0
    if check.claimed is None or check.computed is None or check.computed == 0:
        return 1.0
    return abs(check.claimed - check.computed) / abs(check.computed)


def _listed(found: Sequence[Answer]) -> str:
    labels = list(dict.fromkeys(a.label for a in found))
    if len(labels) > 1:
        return ", ".join(labels[:-1]) + " and " + labels[-1]
    return labels[0]


def _rest_on(found: Sequence[Answer]) -> Text:
    if not found:
        return ()
    verb = "rests" if len(found) == 1 else "rest"
    return text(f"; {_listed(found)} {verb} on it")


def _claim_said(check: Check, block: Block | None) -> Text:
    if check.status is Status.FAILED:
        return text(f"{check.ref}: the answer could not be confirmed")
    answer = block.answer.strip() if isinstance(block, ClaimBlock) else ""
    statement = block.statement if isinstance(block, ClaimBlock) else None
    opposite = {"true": "True", "false": "False"}
    right = opposite["true" if answer.lower() == "false" else "false"]
    about = text(": ", authored(statement)) if statement else ()
    if answer.lower() in opposite:
        return text(
            f"{check.ref}: the answer is \u201c{right}\u201d, not \u201c{answer}\u201d", about
        )
    return text(f"{check.ref}: the statement argued does not hold", about)


def _number_said(check: Check) -> Text:
    if check.status is Status.FAILED or not check.corrected_text:
        return text(f"{check.ref}: {check.claimed_text or 'a number'} could not be confirmed")
    unit = f" {check.unit}" if check.unit and check.unit != "1" else ""
    written = f"{check.claimed_text}{unit}"
    corrected = check.corrected_text
    if check.corrected_unit is None and unit:
        corrected += unit
    return text(f"{check.ref}: {written} should be {corrected}")


def _changed(item: Erratum) -> Text:
    """What an equation's erratum changes, its quoted numbers aside, in words."""
    mistake = mistake_of(item.check)
    if mistake:
        return said_changes(mistake)
    if item.check.changes:  # only a number it quotes
        return text(*joined([text(c.strip()) for c in item.check.changes.split(";")], "; "))
    return ("does not hold as written",)


def _said(item: Erratum, block: Block | None, rests: Sequence[Answer]) -> Text:
    check = item.check
    if check.kind == "claim":
        said = _claim_said(check, block)
    elif check.kind == "answer":
        said = _number_said(check)
    else:
        said = text(f"{item.where}: ", _changed(item))
    return text(said, _rest_on(rests), ".")


def overview(
    errata: Iterable[Erratum], checks: Iterable[Check], blocks: Sequence[Block], upstream: Upstream
) -> Overview:
    """The ``errata`` ranked: the mistakes that change an answer, then the slips, grouped."""
    found = answers(checks, blocks, upstream)
    position: Mapping[str, int] = {b.anchor: i for i, b in enumerate(blocks)}
    by_anchor = {b.anchor: b for b in blocks}
    ranked: list[tuple[tuple[int, float, int], Wrong]] = []
    slips: dict[str, list[Erratum]] = {}
    said: dict[str, Text] = {}
    for order, item in enumerate(errata):
        check = item.check
        rests = resting((check, *item.also), found, position)
        block = by_anchor.get(check.block or "")
        wrong = Wrong(item, _said(item, block, rests), rests)
        if wrong.answer:
            ranked.append(((0, -_weight(check), order), wrong))
        elif rests and not typesetting(mistake_of(check)):
            ranked.append(((1, -float(len(rests)), order), wrong))
        else:
            what = _changed(item)
            slips.setdefault(dollars(what), []).append(item)
            said.setdefault(dollars(what), what)
    ranked.sort(key=lambda pair: pair[0])
    groups = tuple(SlipGroup(said[key], tuple(items)) for key, items in slips.items())
    return Overview(tuple(w for _, w in ranked), groups)
