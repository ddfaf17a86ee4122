"""``{exam}``: what the document is the solution of."""

from __future__ import annotations

from ..context import Context
from ..converters import date, text
from ..options import Directive, Spec

_REQUIRED = ("course", "date")


def read(directive: Directive, context: Context) -> None:
    if context.metadata:
        raise context.error(
            directive.line,
            f"a second {{exam}} directive (the first is at line {context.metadata_line})",
        )
    for key in _REQUIRED:
        if key not in directive.options:
            raise context.error(directive.line, f"{{exam}} needs :{key}:")
    context.metadata = {key: option.value for key, option in directive.options.items()}
    context.metadata_line = directive.line


SPEC = Spec(
    "exam",
    read,
    options={"course": text, "source": text, "date": date, "title": text, "authors": text},
)
