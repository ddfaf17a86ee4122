"""``{missing}``: what the seed lacks (a question text, an answer), shown as missing."""

from __future__ import annotations

from ..context import Context
from ..model import MissingBlock
from ..options import Directive, Spec


def read(directive: Directive, context: Context) -> None:
    body = "\n".join(text for text, _ in directive.body).strip()
    context.blocks.append(MissingBlock(body, context.at(directive.line)))


SPEC = Spec("missing", read)
