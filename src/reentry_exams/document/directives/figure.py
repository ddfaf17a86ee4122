"""``{figure} name``: a plot of a ``derivations/`` module, and/or a figure the seed lost."""

from __future__ import annotations

import re

from ..context import Context
from ..converters import bindings, dotted, text
from ..model import FigureBlock
from ..options import Directive, Spec


def read(directive: Directive, context: Context) -> None:
    name = directive.argument.strip()
    if not re.fullmatch(r"[a-z0-9][a-z0-9-]*", name):
        raise context.error(
            directive.line,
            f"{{figure}} needs a name of lowercase letters, digits and -, got {name!r}",
        )
    if "plot" not in directive.options and "missing" not in directive.options:
        raise context.error(
            directive.line, "{figure} needs :plot: module.name, or :missing: and the reason"
        )
    context.blocks.append(
        FigureBlock(
            name,
            directive.get("missing"),
            context.at(directive.line),
            plot=directive.get("plot"),
            arguments=directive.get("with", ()),
            caption=directive.get("caption", ""),
        )
    )


SPEC = Spec(
    "figure",
    read,
    options={"missing": text, "caption": text, "plot": dotted, "with": bindings},
)
