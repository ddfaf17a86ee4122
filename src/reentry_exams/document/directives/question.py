"""``{question}``: the exam's question of a part, its body Markdown and math, shown first.

It stands in the part it asks (the heading's above it); a claim that is a part of its own
(``{claim} 1a`` under ``# 1``) is named by the argument, ```` ```{question} 1a ````.
Whether that part exists is checked once the whole document is read (:mod:`..questions`).
"""

from __future__ import annotations

from ..context import Context
from ..model import QuestionBlock
from ..options import Directive, Spec


def read(directive: Directive, context: Context) -> None:
    part = directive.argument.strip() or context.part
    if not part:
        raise context.error(
            directive.line,
            "{question} stands above every heading: put it in the part it asks, "
            "or name the part, ```{question} 1a",
        )
    first = next((row for line, row in directive.body if line.strip()), None)
    if first is None:
        raise context.error(
            directive.line, f"{{question}} {part} has no text: write the question after it"
        )
    # Located at its text's first line, so that an error in its math names the line it is on.
    text = "\n".join(line for line, row in directive.body if row >= first).strip()
    context.blocks.append(QuestionBlock(part, text, context.at(first), directive.line))


SPEC = Spec("question", read)
