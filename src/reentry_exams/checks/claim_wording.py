"""The sentences of claim and derivation-step verdicts (see :mod:`.wording` for the rest)."""

from __future__ import annotations

import sympy as sp

from ..derive.library import Claim, ClaimResult
from ..derive.operations import Equations, Operation
from ..latex.text import Math, Text, authored, joined, sentence, sentences, text

__all__ = ("Text", "sentences")


# -- claims -----------------------------------------------------------------------------------


def claim_timed_out(timeout: object) -> Text:
    return sentence(f"the computation behind the claim {timeout}")


def claim_fails(error: object) -> Text:
    return sentence(f"the computation behind the claim fails: {error}")


def _capital(statement: str) -> Text:
    """An author's statement quoted at the start of a sentence: its first letter a capital."""
    return authored(statement[:1].upper() + statement[1:])


def claim_outcome(claim: Claim, result: ClaimResult, answer: str | None, right: bool) -> Text:
    """What the claim's test found and, for a true/false ``answer``, whether it is ``right``,
    in one sentence that says what is true: ``“...” is false, as the document answers``,
    never ``it does not hold ... which is right``."""
    truth = "true" if result.holds else "false"
    if answer is None:
        found = text(authored(claim.statement), ": it holds" if result.holds else ": it is false")
    elif right:
        found = text("“", _capital(claim.statement), f"” is {truth}, as the document answers")
    else:
        found = text(
            "“", _capital(claim.statement), f"” is {truth}, not {answer.lower()} as the document "
            "answers",
        )  # fmt: skip
    assumptions = [
        text(authored(a.statement), " (", authored(a.name), ")") for a in claim.assumptions
    ]
    return sentences(
        found,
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


def with_reason_unchecked(detail: Text, why: str) -> Text:
    """A claim's verdict, and that the reason the document gives for it is not read."""
    return sentences(detail, text("the reason the document gives is not checked: ", authored(why)))


def _says(holds: bool) -> str:
    return "is true" if holds else "is false"


def with_reason(detail: Text, reason: str, holds: bool) -> Text:
    """A claim's verdict, and what the reason the document gives says of its statement."""
    return sentences(
        detail,
        text(
            "the document's reason, “",
            authored(reason.strip()),
            f"”, says the statement {_says(holds)}",
        ),
    )


def claim_reason_unread(reason: str, claim: Claim) -> Text:
    """The body gives a reason in words that the claim's derivation does not know."""
    return sentence(
        "the document's reason, “", authored(reason.strip()), "”, is neither the statement its "
        "test decides (“", authored(claim.statement), "”) nor a reason that the claim "
        f"{claim.name} knows: it says what no test decides (:unchecked-reason: says why, when "
        "it is not to be read)",
    )  # fmt: skip


def claim_reason_contradicts(reason: str, holds: bool, answer: str) -> Text:
    """The reason in the body says the opposite of the answer."""
    stand = f"the document answers “{answer.lower()}”" if answer else "the document argues it"
    return sentence(
        stand, ", but its reason, “", authored(reason.strip()),
        f"”, says the statement {_says(holds)}",
    )  # fmt: skip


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
