"""The errata list: one entry per mistake of the document, where it is, and what it changes.

A mistake can show in several checks: a line that writes ``\\ln 1 - 0.64`` at both of its
``=`` signs, a wrong number that a later line only quotes, a number repeated in another
part. The list names each mistake once, at its first place, with the other places beside
it; a check whose erratum is only that of another (a line resting on the number it
quotes, a repeated number) is not a mistake of its own.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

from ..checks.verdict import Check, Status
from ..checks.wording import quantity_tex
from ..document.model import Block, EquationBlock, NumberBlock
from ..latex.difference import Marked, marked, pair_text
from ..latex.text import Math, Text, joined, text
from ..latex.tokens import split_chain
from .equalities import ordinal, said_place

__all__ = ("Erratum", "bare", "errata", "mistake_of", "place", "said_changes")


@dataclass(frozen=True)
class Erratum:
    """One mistake: the check that finds it first, and the same mistake elsewhere."""

    check: Check
    where: str
    """``(12), first and second equalities``, ``(2), second line``, ``(12): 1.922``, ``1f``."""
    written: Marked | None = None
    """What the document wrote, the changed parts marked (an equation's or a number's)."""
    corrected: Marked | None = None
    also: tuple[Check, ...] = ()

    @property
    def changed(self) -> Text:
        """The changes in words: ``$V_e$ for $V_c$; $($ and $)$ missing``."""
        return said_changes(self.check.changes or "")


def place(check: Check, lines: int = 1, pairs: Sequence[int] = ()) -> str:
    """Where on its block an equation's check is: ``line 2``, ``second =``, ``line 2,
    first and third =`` (for the same mistake at ``pairs``, the check's own by default);
    nothing for the only equation of a one-line block. The terminal's words; the page says
    :func:`.equalities.said_place`."""
    parts = []
    if lines > 1 and check.line is not None:
        parts.append(f"line {check.line}")
    at = list(pairs) or ([check.pair] if check.pair is not None else [])
    if check.latex is not None and at and len(split_chain(check.latex)) > 2:
        ordinals = [ordinal(pair) for pair in at]
        listed = ", ".join(ordinals[:-1]) + " and " if len(ordinals) > 1 else ""
        parts.append(f"{listed}{ordinals[-1]} =")
    return ", ".join(parts)


def said_changes(changes: str) -> Text:
    """``V_e → V_c; + \\left(; - \\rho`` as ``$V_e$ written for $V_c$; $($ missing; $\\rho$
    too many``: what a student reads beside the two forms."""
    parts: list[Text] = []
    for change in filter(None, (c.strip() for c in changes.split(";"))):
        if change.startswith("+ "):
            parts.append(text(Math(bare(change[2:])), " missing"))
        elif change.startswith("- "):
            parts.append(text(Math(bare(change[2:])), " too many"))
        elif "→" in change:
            old, new = (bare(side) for side in change.split("→", 1))
            parts.append(text(Math(old), " written for ", Math(new)))
    return text(*joined(parts, "; ")) if parts else ()


def bare(latex: str) -> str:
    """A change's TeX on its own: a sized delimiter without its partner loses ``\\left``."""
    return re.sub(r"\\(?:left|right)\s*", "", latex.strip())


def mistake_of(check: Check) -> str:
    """What an equation's erratum changes, numbers aside: the quoted number's change is the
    number's own erratum."""
    kept = [
        change
        for change in (check.changes or "").split("; ")
        if not all(
            part.strip().lstrip("-").replace(".", "").isdigit() for part in change.split("→")
        )
    ]
    return "; ".join(kept)


def _repeats(check: Check, blocks: Mapping[str, Block]) -> bool:
    """Whether an erratum is only another's: a line with no correction of its own (it rests
    on the number it quotes), or a number that repeats another (``:same-as:``)."""
    if check.kind in ("equation", "relation"):
        return check.status is Status.ERRATUM and check.changes is None
    block = blocks.get(check.block or "")
    return isinstance(block, NumberBlock) and block.same_as is not None


def _entry(checks: list[Check], blocks: Mapping[str, Block]) -> Erratum:
    lead = checks[0]
    block = blocks.get(lead.block or "")
    lines = len(block.lines) if isinstance(block, EquationBlock) else 1
    if lead.kind in ("equation", "relation") and lead.latex is not None:
        at = said_place(lead, lines, [c.pair for c in checks if c.pair is not None])
        where = f"{lead.ref}, {at}" if at else lead.ref
        if lead.corrected and lead.pair is not None:
            written, corrected = marked(pair_text(lead.latex, lead.pair - 1), lead.corrected)
            return Erratum(lead, where, written, corrected, tuple(checks[1:]))
        return Erratum(lead, where, also=tuple(checks[1:]))
    if lead.kind == "answer" and lead.claimed_text and lead.corrected:
        unit = lead.unit or ""
        was = quantity_tex(lead.claimed_text, unit)
        now = quantity_tex(lead.corrected, lead.corrected_unit or unit)
        where = f"{lead.ref}: {lead.claimed_text}"
        return Erratum(lead, where, ((was, True),), ((now, True),))
    if lead.kind == "figure":
        return Erratum(lead, f"figure {lead.ref}")
    return Erratum(lead, lead.ref)


def errata(checks: Iterable[Check], blocks: Mapping[str, Block]) -> tuple[Erratum, ...]:
    """Every mistake once, in document order; failed checks of derivation steps last."""
    groups: dict[tuple[str, ...], list[Check]] = {}
    steps = []
    for check in checks:
        if check.status not in (Status.ERRATUM, Status.FAILED) or _repeats(check, blocks):
            continue
        if check.kind == "step":
            steps.append(check)
            continue
        key: tuple[str, ...] = (check.id,)
        if check.kind == "equation" and check.status is Status.ERRATUM:
            mistake = mistake_of(check)  # only numbers changed: each = is its own mistake
            key = ("equation", check.block or "", str(check.line), mistake or str(check.pair))
        groups.setdefault(key, []).append(check)
    return tuple(_entry(g, blocks) for g in groups.values()) + tuple(
        Erratum(c, c.ref) for c in steps
    )
