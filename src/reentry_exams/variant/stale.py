"""Numbers a variant leaves as written although they may be ones it changes.

The variant rewrites a number where the bookkeeping says which value it is. A number
written elsewhere (a heading, a ``{missing}`` note, a figure's caption, a block that no
directive or binding ties to that value) is left as written; when its spelling is that
of a value the variant changes, the author is told, line by line, to look at it.
"""

from __future__ import annotations

import re
from collections.abc import Iterator

from ..document.exam import Exam
from ..document.model import Heading
from ..document.quoted import REFERENCES, quoted_spans
from .renumber import Mapping, written_as_number
from .rewrite import OPTION_LINE

__all__ = ("left_as_written",)

_PARENTHESISED = re.compile(r"\((?P<digits>\d+\.\d+)\)")


def left_as_written(exam: Exam, source: list[str], scoped: dict[int, Mapping]) -> Iterator[str]:
    """One note per number of ``source`` (the original's lines) left as written whose
    spelling (of two digits or more) is one the variant writes anew elsewhere."""
    changed: dict[str, set[str]] = {}
    for mapping in scoped.values():
        for old, new in mapping.items():
            if old != new and len(old.replace(".", "")) > 1:
                changed.setdefault(old, set()).add(new)
    skipped = {i.location.line for i in exam.inputs} | set(_references(exam, len(source)))
    for line, text in enumerate(source, 1):
        if line in skipped or OPTION_LINE.match(text) or text.lstrip().startswith("```"):
            continue
        mapping = scoped.get(line, {})
        for match in _PARENTHESISED.finditer(text):  # (0.8)^2: read as a label, left alone
            if match["digits"] in changed:
                yield (
                    f"line {line}: ({match['digits']}) is left as written, as a label would "
                    "be; if it is a number of the exam, write it without the parentheses"
                )
        for match in quoted_spans(text):
            digits = match.group().lstrip("+-")
            if digits in changed and digits not in mapping and written_as_number(match, text):
                news = " or ".join(sorted(changed[digits]))
                yield (
                    f"line {line}: {digits} is left as written; the variant writes {digits} "
                    f"as {news} where it knows the value, and this one may be it"
                )


def _references(exam: Exam, last: int) -> range:
    """The lines under the references heading: publication data, not the exam's."""
    headings = [b.location.line for b in exam.blocks if isinstance(b, Heading)]
    start = next(
        (b.location.line for b in exam.blocks if isinstance(b, Heading) and b.id == REFERENCES),
        None,
    )
    if start is None:
        return range(0)
    end = next((line for line in headings if line > start), last + 1)
    return range(start, end)
