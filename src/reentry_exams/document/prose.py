"""The math of a document's Markdown: every ``$...$`` of its prose, with its line.

Prose is read with markdown-it-py and its dollarmath plugin, the same way the
renderers read it, so that the math found here is exactly the math they set. An
inline relation carries its binding right after the math, ``$x = y${=identity}``:
a token of its own (``relation_binding``) that the renderers show as its verdict.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

from markdown_it import MarkdownIt
from mdit_py_plugins.dollarmath import dollarmath_plugin

from ..digest import digest
from ..latex.tokens import split_chain
from .location import Location, slug
from .model import Relation

__all__ = ("Span", "markdown", "math_of", "relation_name", "relations", "stray_bindings")

_MATH = ("math_inline", "math_single", "math_block")
BINDING = "relation_binding"


def _binding(state: Any, silent: bool) -> bool:
    """``{=...}`` right after an inline math span: the binding of that relation."""
    if not state.src.startswith("{=", state.pos) or state.pending:
        return False
    if not state.tokens or state.tokens[-1].type != "math_inline":
        return False
    end = state.src.find("}", state.pos + 2)
    if end < 0:
        return False
    if not silent:
        token = state.push(BINDING, "", 0)
        token.content = state.src[state.pos + 2 : end].strip()
    state.pos = end + 1
    return True


def markdown() -> MarkdownIt:
    """The one Markdown reading of prose: CommonMark, no raw HTML, ``$math$`` as tokens, and
    the bindings of inline relations."""
    md = MarkdownIt("commonmark", {"html": False}).use(
        dollarmath_plugin, allow_space=True, allow_digits=True
    )
    md.inline.ruler.after("math_inline", BINDING, _binding)
    return md


_MARKDOWN = markdown()


@dataclass(frozen=True, slots=True)
class Span:
    """One math span of some prose."""

    latex: str
    line: int
    """Its line offset within the prose."""
    binding: str | None
    """The text of the ``{=...}`` after it, if any."""
    display: bool = False


def math_of(text: str, inline: bool = False) -> Iterator[Span]:
    """Each math span of Markdown ``text``, with its line offset and binding."""
    tokens = _MARKDOWN.parseInline(text) if inline else _MARKDOWN.parse(text)
    for token in tokens:
        line = token.map[0] if token.map else 0
        if token.type in _MATH:
            yield Span(token.content, line, None, token.type == "math_block")
        # Within a paragraph, each line break moves the math that follows one line down.
        children = token.children or []
        for index, child in enumerate(children):
            if child.type in _MATH:
                after = children[index + 1] if index + 1 < len(children) else None
                bound = after.content if after is not None and after.type == BINDING else None
                yield Span(child.content, line, bound)
            line += child.type in ("softbreak", "hardbreak")


def stray_bindings(text: str, inline: bool = False) -> Iterator[int]:
    """The line offset of each ``{=`` that is no binding: text, not right after ``$math$``."""
    tokens = _MARKDOWN.parseInline(text) if inline else _MARKDOWN.parse(text)
    for token in tokens:
        line = token.map[0] if token.map else 0
        for child in token.children or []:
            if child.type == "text" and "{=" in child.content:
                yield line
            line += child.type in ("softbreak", "hardbreak")


def relation_name(ref: str, latex: str, seen: Counter[str]) -> str:
    """``4b-3f9a2c-1``: a relation's name among its exam's, that its checks' ids are made of.

    The part it stands in, the first six hex digits of a digest of its LaTeX (a run of
    white space counted as one space), and which of that part's relations with that digest
    it is, 1 for the first (within a paragraph, its order there): the same LaTeX written
    again, or, should two digests agree, other LaTeX, is told apart. ``seen`` counts the
    names given so far. No line number: text inserted above leaves every name, and so the
    fingerprint a code-scanning view follows a finding by. A digest rather than a count of
    the part's relations, which one added early in the part would shift, handing each
    finding after it to its neighbour; editing a relation renames it, as it says
    something else.
    """
    base = f"{slug(ref)}-{digest([' '.join(latex.split()).encode()], 6)}"
    seen[base] += 1
    return f"{base}-{seen[base]}"


def relations(text: str, at: Location, ref: str, seen: Counter[str]) -> tuple[Relation, ...]:
    """The inline relations of Markdown ``text`` written from ``at`` on: every math span with
    an ``=`` outside braces, and every span with a binding after it, each named
    (:func:`relation_name`, counted in ``seen``). A relation with no binding after it states
    the step each ``=`` is searched for (``step``)."""
    found = []
    for span in math_of(text):
        sides = len(split_chain(span.latex))
        if sides > 1 or span.binding is not None:
            if span.binding:
                bindings = tuple(b.strip() for b in span.binding.split("|"))
            else:  # the step each '=' states, searched, as for a display line without :N:
                bindings = () if span.display else ("step",) * (sides - 1)
            where = Location(at.path, at.line + span.line)
            name = relation_name(ref, span.latex, seen)
            found.append(Relation(span.latex, bindings, where, ref, name, span.display))
    return tuple(found)
