"""The math of a document's Markdown: every ``$...$`` of its prose, with its line.

Prose is read with markdown-it-py and its dollarmath plugin, the same way the
renderers read it, so that the math found here is exactly the math they set.
"""

from __future__ import annotations

from collections.abc import Iterator

from markdown_it import MarkdownIt
from mdit_py_plugins.dollarmath import dollarmath_plugin

__all__ = ("markdown", "math_of")


def markdown() -> MarkdownIt:
    """The one Markdown reading of prose: CommonMark, no raw HTML, ``$math$`` as tokens."""
    return MarkdownIt("commonmark", {"html": False}).use(
        dollarmath_plugin, allow_space=True, allow_digits=True
    )


_MARKDOWN = markdown()
_MATH = ("math_inline", "math_single", "math_block")


def math_of(text: str, inline: bool = False) -> Iterator[tuple[str, int]]:
    """(TeX, line offset within ``text``) of each math span of Markdown ``text``."""
    tokens = _MARKDOWN.parseInline(text) if inline else _MARKDOWN.parse(text)
    for token in tokens:
        line = token.map[0] if token.map else 0
        if token.type in _MATH:
            yield token.content, line
        # Within a paragraph, each line break moves the math that follows one line down.
        for child in token.children or []:
            if child.type in _MATH:
                yield child.content, line
            line += child.type in ("softbreak", "hardbreak")
