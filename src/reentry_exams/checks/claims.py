"""Claims: a true/false answer, or a statement the text argues, tested by a computation.

A claim's test says whether its statement holds. A true/false answer is right when it
says what the test found; a statement argued without an answer is right when it holds.

A test belongs to one statement: the document's claim (its ``:statement:``, or the body of
a claim argued without an answer) must be the statement of the derivation's claim,
compared after whitespace, case, ``$`` and bindings are set aside; else the verdict fails
with both texts.

A reason in the body is read only in words the derivation's claim knows (its statement,
or one of its ``reasons``), each saying that the statement holds or that it does not; a
reason read so must say what the answer says. A reason in other words fails the verdict,
unless ``:unchecked-reason:`` says why it is not read: then the verdict says so.
"""

from __future__ import annotations

import re

from ..derive.library import Claim, ClaimResult
from ..derive.timelimit import within
from ..document.model import ClaimBlock, slug
from ..errors import CheckTimeout
from . import claim_wording as wording
from .context import Checker
from .verdict import Check, Status
from .wording import unchecked

__all__ = ("check_claim", "normal")

#: Each claim's outcome, once per process: a test takes no argument and depends only on its
#: derivation, so every exam (and every variant) that cites the claim shares one
#: computation. A test that raised or ran out of time is tried again the next time.
_OUTCOMES: dict[Claim, ClaimResult] = {}


_BINDING = re.compile(r"\{=[^}]*\}")
_SET_ASIDE = re.compile(r"[\s$]|\\left|\\right|\\,")


def normal(statement: str) -> str:
    """A statement as the comparison sees it: its bindings, whitespace, ``$``, sizing and
    the case of its words set aside (not of its math: ``$M > m$`` is not ``$m > M$``), and
    a full stop or the parentheses around it."""
    pieces = _BINDING.sub("", statement).split("$")
    cased = "".join(p if i % 2 else p.lower() for i, p in enumerate(pieces))
    bare = _SET_ASIDE.sub("", cased).rstrip(".")
    return bare[1:-1] if bare.startswith("(") and bare.endswith(")") else bare


def _reasons(claim: Claim) -> dict[str, bool]:
    """The reasons ``claim`` knows, as the comparison sees them, each with whether it says
    that the statement holds: the statement itself, and its ``reasons``."""
    return {normal(claim.statement): True, **{normal(t): says for t, says in claim.reasons}}


def _shown(reason: str) -> str:
    """A reason as the verdict quotes it: without the bindings of its spans."""
    return _BINDING.sub("", reason)


def _outcome(claim: Claim, limit: float) -> ClaimResult:
    if claim not in _OUTCOMES:
        _OUTCOMES[claim] = within(limit, claim.test)
    return _OUTCOMES[claim]


def check_claim(checker: Checker, block: ClaimBlock) -> Check:
    def verdict(status: Status, detail: wording.Text, corrected: str | None = None) -> Check:
        return Check(
            id=f"claim-{slug(block.part)}",
            kind="claim",
            ref=block.part,
            where=block.location.where(checker.root),
            block=block.anchor,
            latex=block.reason,
            status=status,
            detail=detail,
            corrected=corrected,
        )

    if block.unchecked is not None:
        return verdict(Status.UNCHECKED, unchecked(block.unchecked))
    claim = checker.registry.claims[block.test or ""]
    said = block.statement if block.answer else (block.statement or block.reason)
    if said is None:
        return verdict(Status.FAILED, wording.claim_names_no_statement(claim))
    if normal(said) != normal(claim.statement):
        return verdict(Status.FAILED, wording.claim_other_statement(said, claim))
    asserted = block.answer == "True" if block.answer else True
    # What the reason in the body says of the statement: None when there is none to read.
    reading: bool | None = None
    if block.reason and block.unchecked_reason is None:
        known = _reasons(claim)
        if normal(block.reason) not in known:
            return verdict(Status.FAILED, wording.claim_reason_unread(_shown(block.reason), claim))
        reading = known[normal(block.reason)]
    try:
        result = _outcome(claim, checker.limit)
    except CheckTimeout as timeout:
        return verdict(Status.FAILED, wording.claim_timed_out(timeout))
    except (ValueError, TypeError, ArithmeticError) as error:
        return verdict(Status.FAILED, wording.claim_fails(error))
    right = result.holds == asserted
    detail = wording.claim_outcome(claim, result, block.answer or None, right)
    if block.unchecked_reason is not None:
        detail = wording.with_reason_unchecked(detail, block.unchecked_reason)
    elif reading is not None and normal(block.reason) != normal(said):
        detail = wording.with_reason(detail, _shown(block.reason), reading)
    corrected = None if right or not block.answer else ("true" if result.holds else "false")
    if reading is not None and reading != asserted:
        # The reason says the opposite of the answer: one of the two is wrong, whichever
        # the test finds right.
        against = wording.claim_reason_contradicts(_shown(block.reason), reading, block.answer)
        return verdict(Status.FAILED, wording.sentences(against, detail), corrected)
    if right and block.erratum:
        return verdict(Status.FAILED, wording.claim_erratum_but_holds(detail))
    if right:
        return verdict(Status.VERIFIED, detail)
    if block.erratum:
        return verdict(Status.ERRATUM, wording.claim_erratum(block.erratum, detail), corrected)
    return verdict(Status.FAILED, detail, corrected)
