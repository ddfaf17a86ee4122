"""Claims: a true/false reason or a limit the text argues, tested by a derivation's computation."""

from __future__ import annotations

from ..derive.timelimit import within
from ..document.model import ClaimBlock, slug
from ..errors import CheckTimeout
from . import wording
from .context import Checker
from .verdict import Check, Status

__all__ = ("check_claim",)


def check_claim(checker: Checker, block: ClaimBlock) -> Check:
    def verdict(status: Status, detail: wording.Text) -> Check:
        return Check(
            id=f"claim-{slug(block.part)}",
            kind="claim",
            ref=block.part,
            where=block.location.where(checker.root),
            block=block.anchor,
            latex=block.reason,
            status=status,
            detail=detail,
        )

    if block.unchecked is not None:
        return verdict(Status.UNCHECKED, (block.unchecked,))
    claim = checker.registry.claims[block.test or ""]
    try:
        result = within(checker.limit, claim.test)
    except CheckTimeout as timeout:
        return verdict(Status.FAILED, wording.claim_timed_out(claim, timeout))
    detail = wording.claim_outcome(claim, result)
    if result.holds and block.erratum:
        return verdict(Status.FAILED, wording.claim_erratum_but_holds(detail))
    if result.holds:
        return verdict(Status.VERIFIED, detail)
    if block.erratum:
        return verdict(Status.ERRATUM, wording.claim_erratum(block.erratum, detail))
    return verdict(Status.FAILED, detail)
