"""The questions a document copies from the exam: each names a part the document has.

A ``{question}`` asks the part of the heading above it, or the part its argument names: a
heading's id (``2d``) or a claim's part (``1a``). One that names no such part would be shown
nowhere, so it is a malformed document at the directive's line. Two questions of one part
share an anchor, which :mod:`.references` refuses already.
"""

from __future__ import annotations

from .context import Context
from .model import ClaimBlock, Heading, QuestionBlock, of_kind

__all__ = ("check_questions",)


def check_questions(context: Context) -> None:
    """Raise at the first question whose part neither a heading nor a claim of the document is."""
    parts = {h.id for h in of_kind(context.blocks, Heading)}
    parts |= {c.part for c in of_kind(context.blocks, ClaimBlock)}
    for question in of_kind(context.blocks, QuestionBlock):
        if question.part not in parts:
            known = ", ".join(sorted(parts)) or "none"
            raise context.error(
                question.line,
                f"{{question}} {question.part} names no part of the document "
                f"(the headings' ids and the claims' parts: {known})",
            )
