"""Every number a document quotes is accounted for by a ``{number}`` directive.

A number in prose or in an equation line that no directive after its block
names would pass unchecked and unseen. Not quoted numbers, and so exempt:
single-digit integers (exponents, coefficients, list markers), labels of
equations such as ``(28)`` or ``(10.32[1])``, markdown list markers, and the
text under the ``references`` heading (publication data, typeset from the
.bib).
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Sequence

from .model import Block, Heading, NumberBlock

__all__ = ("block_lines", "unaccounted_numbers")

_NUMBER = re.compile(r"(?<![\w.\\])[+-]?\d+(?:\.\d+)?")
_LABEL = re.compile(r"\(\d+(?:\.\d+)?(?:\[\d+\])?\)")
_LIST_MARKER = re.compile(r"^[ \t]*\d+[.)]\s", re.MULTILINE)
#: An address: a scheme of a few letters before ://, so the pattern cannot backtrack long.
_URL = re.compile(r"[A-Za-z][A-Za-z0-9+.-]{0,15}://\S*")
#: The binding of an inline relation, ``{=gliding/eom[0]}``: names, not numbers.
_BINDING = re.compile(r"\{=[^}]*\}")
#: The heading id whose prose is the reference list.
REFERENCES = "references"


def _blank(pattern: re.Pattern[str], text: str) -> str:
    return pattern.sub(lambda m: " " * len(m.group()), text)


def block_lines(block: Block) -> Iterator[tuple[str, int]]:
    """The text a block quotes numbers in, one (text, line number) per source line:
    prose, equation lines, a claim's reason; nothing for other blocks."""
    return block.quoting()


def _digits(text: str) -> str:
    return text.lstrip("+-")


def unaccounted_numbers(blocks: Sequence[Block]) -> Iterator[tuple[str, int]]:
    """(number as written, line) of each quoted number that no ``{number}`` directive names."""
    part = ""
    for index, block in enumerate(blocks):
        if isinstance(block, Heading):
            part = block.id
            continue
        if isinstance(block, NumberBlock) or part == REFERENCES:
            continue
        named = []
        for following in blocks[index + 1 :]:
            if not isinstance(following, NumberBlock):
                break
            named.append(_digits(following.number.text))
        for text, line in block_lines(block):
            cleaned = _blank(_BINDING, _blank(_URL, _blank(_LIST_MARKER, _blank(_LABEL, text))))
            for match in _NUMBER.finditer(cleaned):
                digits = _digits(match.group())
                if len(digits) > 1 and digits not in named:
                    yield match.group(), line
