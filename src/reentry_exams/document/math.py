"""Every piece of TeX a document writes passes the MathML gate while the document is read.

The same TeX goes to the page (as MathML) and into report.tex (verbatim), so a
formula the gate refuses (an untranslated command, a ``%``, ``^^``, a ``\\style``)
makes the document malformed for ``verify`` and ``build`` alike.
"""

from __future__ import annotations

from collections.abc import Iterator

from ..errors import MathMLError
from ..latex.mathml import to_mathml
from ..latex.tokens import split_chain
from .context import Context
from .converters import excerpt
from .model import Block, ClaimBlock, Prose, QuestionBlock
from .prose import math_of, stray_bindings

__all__ = ("check_math",)


def _math(block: Block) -> Iterator[tuple[str, int, str]]:
    """(TeX, line, how it is shown in an error) of every math span of a block."""
    for latex, line in block.displayed():
        yield latex, line, latex
    for text, inline in block.markdown():
        for span in math_of(text, inline):
            yield span.latex, block.location.line + span.line, f"${span.latex}$"


def check_math(context: Context) -> None:
    """Raise a :class:`DocumentError` at the first TeX that does not become clean MathML, at
    the first binding that binds nothing, and at the first relation where none is checked."""
    for entry in context.symbols:
        _check(context, entry.latex, entry.line, entry.latex)
    for block in context.blocks:
        for latex, line, shown in _math(block):
            _check(context, latex, line, shown)
        for text, inline in block.markdown():
            for offset in stray_bindings(text, inline):
                raise context.error(
                    block.location.line + offset,
                    "a binding {=...} belongs right after a $relation$, with nothing between",
                )
        # A question's relations are what the exam gives ($V_E = 7.9$ km/s): nothing to check.
        if not isinstance(block, Prose | ClaimBlock | QuestionBlock):
            _refuse_relations(context, block)


def _refuse_relations(context: Context, block: Block) -> None:
    """A heading, caption or aside is not checked: a relation there would pass unseen."""
    for text, inline in block.markdown():
        for span in math_of(text, inline):
            if len(split_chain(span.latex)) > 1 or span.binding is not None:
                raise context.error(
                    block.location.line + span.line,
                    f"${span.latex}$ is a relation in a {block.kind}, where relations are not "
                    "checked: move it into the text",
                )


def _check(context: Context, latex: str, line: int, shown: str) -> None:
    try:
        to_mathml(latex)
    except MathMLError as error:
        raise context.error(line, f"{excerpt(shown)}: {error}") from None
