"""``{claim} 1a``: a true/false answer or a limit the text argues; the body is its reason.

A true/false answer names the statement it decides (``:statement:``); a claim argued
without an answer states it in its body. A reason in the body is read when the claim's
derivation knows its words; ``:unchecked-reason:`` says why one is not."""

from __future__ import annotations

from ..context import Context
from ..converters import answer, dotted, note
from ..model import ClaimBlock
from ..options import Directive, Spec
from ..prose import relations


def read(directive: Directive, context: Context) -> None:
    if not directive.argument.strip():
        raise context.error(
            directive.line,
            "{claim} names the part whose answer it is, as the heading's id writes it: "
            "```{claim} 1a",
        )
    if ("test" in directive.options) == ("unchecked" in directive.options):
        raise context.error(directive.line, "{claim} needs exactly one of :test: and :unchecked:")
    reason = "\n".join(line for line, _ in directive.body).strip()
    first = next((row for line, row in directive.body if line.strip()), directive.line)
    context.blocks.append(
        ClaimBlock(
            directive.argument.strip(),
            directive.get("answer", ""),
            reason,
            directive.get("test"),
            directive.get("unchecked"),
            directive.get("erratum"),
            context.at(directive.line),
            relations(reason, context.at(first), directive.argument.strip(), context.relations),
            directive.get("statement"),
            directive.get("unchecked-reason"),
        )
    )


SPEC = Spec(
    "claim",
    read,
    options={
        "answer": answer,
        "test": dotted,
        "unchecked": note,
        "erratum": note,
        "statement": note,
        "unchecked-reason": note,
    },
)
