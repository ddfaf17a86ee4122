"""The walk over a document's Markdown: headings and prose as blocks, directives by their spec.

Directives are fenced blocks, ```` ```{name} argument ````, whose body opens with
``:key: value`` option lines; :mod:`.directives` holds one spec a directive.
"""

from __future__ import annotations

import re

from markdown_it import MarkdownIt
from markdown_it.token import Token

from .context import Context
from .directives import DIRECTIVES
from .model import Heading, Prose
from .options import Directive, parse_options
from .prose import relations

__all__ = ("read_blocks",)

_HEADING_ID = re.compile(r"\{#(?P<id>[\w.-]+)\}$")
_DIRECTIVE = re.compile(r"\{(?P<name>[\w-]+)\}\s*(?P<arg>.*)")
_PROSE = ("fence", "code_block", "hr", "html_block")


def _directive(context: Context, token: Token, start: int, end: int) -> None:
    line = start + 1
    match = _DIRECTIVE.match(token.info)
    if match is None:
        raise context.error(line, f"malformed directive {token.info!r}")
    closing = context.lines[end - 1].strip() if end - 1 < len(context.lines) else ""
    if not closing.startswith("```") or end - 1 == start:
        raise context.error(line, f"directive {{{match['name']}}} is not closed with ```")
    spec = DIRECTIVES.get(match["name"])
    if spec is None:
        known = ", ".join(sorted(DIRECTIVES))
        raise context.error(
            line, f"unknown directive {{{match['name']}}} (expected one of {known})"
        )
    options, body = parse_options(spec, line + 1, token.content.splitlines(), context.error)
    spec.read(Directive(spec.name, match["arg"], line, options, body), context)


#: A section number: ``4``, ``0.1``.
_SECTION = re.compile(r"\d+(?:\.\d+)*(?![\w.])")


def _heading(context: Context, token: Token, inline: Token, line: int) -> None:
    # Stripped first: a pattern that itself skips the spaces backtracks on a long run of them.
    content = inline.content.rstrip()
    found = _HEADING_ID.search(content, max(0, content.rfind("{#")))
    if found is None:
        raise context.error(line, "a heading needs an id, e.g. '## a. {#2a}'")
    text = content[: found.start()].strip()
    number = _SECTION.match(text)
    if number and _SECTION.fullmatch(found["id"]) and number[0] != found["id"]:
        # A section number is the heading's id: a reader cites one, a link the other.
        raise context.error(
            line, f"the heading is numbered {number[0]}, but its id is {found['id']}: {content!r}"
        )
    context.part = found["id"]
    context.blocks.append(Heading(int(token.tag[1]), text, found["id"], context.at(line)))


def read_blocks(context: Context) -> None:
    """Read every top-level token of the document into ``context``."""
    tokens = MarkdownIt("commonmark").parse("\n".join(context.lines))
    for index, token in enumerate(tokens):
        if token.level != 0 or token.map is None:
            continue
        start, end = token.map
        if token.type == "fence" and token.info.startswith("{"):
            _directive(context, token, start, end)
        elif token.type == "heading_open":
            _heading(context, token, tokens[index + 1], start + 1)
        elif token.type.endswith("_open") or token.type in _PROSE:
            text = "\n".join(context.lines[start:end])
            at = context.at(start + 1)
            context.blocks.append(
                Prose(text, at, relations(text, at, context.part, context.relations))
            )
