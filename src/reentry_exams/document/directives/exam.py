"""``{exam}``: what the document is the solution of."""

from __future__ import annotations

from ..context import Context
from ..converters import text
from ..options import Directive, Spec

_REQUIRED = ("course", "date")


def read(directive: Directive, context: Context) -> None:
    for key in _REQUIRED:
        if key not in directive.options:
            raise context.error(directive.line, f"{{exam}} needs :{key}:")
    context.metadata = {key: option.value for key, option in directive.options.items()}
    context.metadata_line = directive.line


SPEC = Spec(
    "exam",
    read,
    options={"course": text, "source": text, "date": text, "title": text, "authors": text},
)
