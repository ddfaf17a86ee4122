"""The sentences of claim and derivation-step verdicts (see :mod:`.wording` for the rest)."""

from __future__ import annotations

import sympy as sp

from ..derive.library import Claim, ClaimResult
from ..derive.operations import Equations, Operation
from ..latex.text import Math, Text, authored, joined, sentence, sentences, text

__all__ = ("Text",)


# -- claims -----------------------------------------------------------------------------------


def claim_timed_out(timeout: object) -> Text:
    return sentence(f"the computation behind the claim {timeout}")


def claim_fails(error: object) -> Text:
    return sentence(f"the computation behind the claim fails: {error}")


def claim_outcome(claim: Claim, result: ClaimResult, answer: str | None, right: bool) -> Text:
    """What the claim's test found and, for a true/false ``answer``, whether it is ``right``."""
    verdict = "it holds" if result.holds else "it does not hold"
    said: Text = ()
    if answer is not None:
        said = (
            f"the document answers “{answer.lower()}”, which is {'right' if right else 'wrong'}",
        )
    assumptions = [
        text(authored(a.statement), " (", authored(a.name), ")") for a in claim.assumptions
    ]
    return sentences(
        text(authored(claim.statement), f": {verdict}"),
        said,
        authored(result.detail),
        text("assumptions: ", *joined(assumptions, "; ")) if assumptions else (),
    )


def claim_names_no_statement(claim: Claim) -> Text:
    return sentence(
        "the true/false answer names no statement (:statement:); its test decides ",
        "“", authored(claim.statement), "”",
    )  # fmt: skip


def claim_other_statement(said: str, claim: Claim) -> Text:
    """The document's claim and the statement its test decides differ: the test is not
    this claim's."""
    return sentence(
        "the document's claim is “", authored(said.strip()), "”, but its test decides “",
        authored(claim.statement), "”: a test belongs to one statement",
    )  # fmt: skip


def with_reason_unchecked(detail: Text) -> Text:
    """A claim's verdict, and that the text the document gives for it (beside the statement
    its test decides) is not checked."""
    return sentences(detail, text("the reason the document gives is not checked"))


def claim_erratum_but_holds(detail: Text) -> Text:
    return sentences(("an erratum is recorded, but the document's answer is right",), detail)


def claim_erratum(why: str, detail: Text) -> Text:
    return sentences(authored(why), detail)


# -- derivation steps -------------------------------------------------------------------------


def given_identity(line: int, stated: sp.Eq) -> Text:
    return sentence(
        f"line {line} of the given step is an identity, which says nothing: ",
        Math(sp.latex(stated)),
    )


def step_given(source: str) -> Text:
    return sentence("given: ", authored(source))


def step_holds(operation: Operation) -> Text:
    return sentence(operation.describe())


def step_use_fails(used: str) -> Text:
    return sentence(f"the substitution rests on step {used}, which does not hold")


def step_unbacked(old: sp.Expr, new: sp.Expr, used: str) -> Text:
    return sentence(
        "the replacement ", Math(f"{sp.latex(old)} \\to {sp.latex(new)}"),
        f" follows from none of what the substitution rests on ({used})",
    )  # fmt: skip


def step_count(produced: Equations, stated: Equations) -> Text:
    return sentence(f"the operation gives {len(produced)} equations, the step states {len(stated)}")


def step_differs(line: int, got: sp.Eq, stated: sp.Eq) -> Text:
    return sentence(
        f"line {line}: the operation gives ", Math(sp.latex(got)), ", the step states ",
        Math(sp.latex(stated)),
    )  # fmt: skip


def step_timed_out(timeout: object) -> Text:
    return sentence(f"the step {timeout}")


def step_fails(error: object) -> Text:
    return sentence(f"the operation fails: {error}")
