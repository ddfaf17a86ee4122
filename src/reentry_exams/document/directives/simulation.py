"""``{simulation} name``: a simulated case of ``derivations/`` run beside the part it stands in.

``:case: module.name`` names the case, ``:with: role=input, ...`` binds each role it takes
to an input of the inputs table, ``:title:`` names it on the page (the case's own title
otherwise). Its part is the heading's above it, or the claim's right before it (a claim
is a part of its own, ``1j``): the page shows it at the end of that part. Whether the
case and its roles exist is checked once the whole document is read (:mod:`..cases`), as
a figure's plot is.
"""

from __future__ import annotations

import re

from ..context import Context
from ..converters import bindings, dotted, text
from ..exam import CaseUse
from ..model import ClaimBlock
from ..options import Directive, Spec


def read(directive: Directive, context: Context) -> None:
    name = directive.argument.strip()
    if not re.fullmatch(r"[a-z0-9][a-z0-9-]*", name):
        raise context.error(
            directive.line,
            f"{{simulation}} needs a name of lowercase letters, digits and -, got {name!r}",
        )
    if "case" not in directive.options:
        raise context.error(
            directive.line,
            f"{{simulation}} {name} needs :case: module.name, a case of a module's SIMULATIONS",
        )
    if not context.part:
        raise context.error(
            directive.line,
            f"{{simulation}} {name} stands above every heading: put it in the part whose "
            "answers it tests",
        )
    before = context.blocks[-1] if context.blocks else None
    part = before.part if isinstance(before, ClaimBlock) else context.part
    context.cases.append(
        CaseUse(
            name,
            directive.get("case"),
            directive.get("with", ()),
            part,
            context.at(directive.line),
            directive.get("title", ""),
        )
    )


SPEC = Spec("simulation", read, options={"case": dotted, "with": bindings, "title": text})
