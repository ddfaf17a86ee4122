"""``{equation} (N)``: a numbered display equation, one LaTeX line per body line.

``:1:`` ... say what each line is checked against, one binding per ``=``, separated
by ``|``; a line without one is checked against the step it states, searched (``step``).
An erratum is ``:correct-L-P:`` with ``:erratum-L-P:`` (line L, pair P) and
``:changes-L-P:``, the changes it makes (``V_e → V_c``), which the engine checks. A
label numbered as a reference numbers it, ``(10.32[1])``, cites that reference (``:cite:``).
"""

from __future__ import annotations

import re

from ...latex.difference import changes as differences
from ...latex.difference import pair_text, shown
from ...latex.tokens import split_chain
from ..context import Context
from ..converters import name, note, text
from ..model import EquationBlock, EquationLine
from ..options import Directive, Spec


def read(directive: Directive, context: Context) -> None:
    label = directive.argument.strip()
    if not re.fullmatch(r"\(.+\)", label):
        raise context.error(
            directive.line, f"an equation needs its number in parentheses, e.g. (8), got {label!r}"
        )
    body = [(latex, row) for latex, row in directive.body if latex.strip()]
    if not body:
        raise context.error(directive.line, f"equation {label} has no LaTeX lines")
    used = {"cite", "taken-from"}
    lines = []
    for number, (latex, row) in enumerate(body, 1):
        binding = directive.options.get(str(number))
        if binding is not None and not binding.value:
            raise context.error(
                row,
                f"line {number} of {label} has an empty :{number}: option: say what it is "
                "checked against, or leave the option out for the step it states",
            )
        used.add(str(number))
        if binding is None:  # the step each '=' states, searched among the derivations
            bindings = ("step",) * max(1, len(split_chain(latex)) - 1)
        else:
            bindings = tuple(b.strip() for b in binding.value.split("|"))
        corrections: dict[int, str] = {}
        errata: dict[int, str] = {}
        changes: dict[int, str] = {}
        kinds = {"correct": corrections, "erratum": errata, "changes": changes}
        for match, option in directive.matching(rf"(correct|erratum|changes)-{number}-(\d+)"):
            pair = int(match[2])
            if not 1 <= pair <= len(bindings):
                raise context.error(
                    option.line,
                    f":{match[0]}: names equation {pair} of line {number}, "
                    f"which has {len(bindings)} (one per '=')",
                )
            kinds[match[1]][pair - 1] = option.value
            used.add(match[0])
        for pair in sorted(corrections):
            said = bindings[pair] if len(bindings) > 1 else bindings[0]
            if said.startswith(("unchecked", "input ")):
                raise context.error(
                    row,
                    f"line {number} of {label}: equation {pair + 1} is bound '{said}', which "
                    "checks no algebra, so its correction could not be checked: bind it to "
                    "what it is checked against",
                )
        if set(corrections) != set(errata):
            raise context.error(
                row, f"line {number} of {label}: every :correct-: needs its :erratum-: explanation"
            )
        for pair in sorted(set(corrections) - set(changes)):
            found = shown(differences(pair_text(latex, pair), corrections[pair]))
            raise context.error(
                row,
                f"line {number} of {label}: the erratum of equation {pair + 1} names no changes; "
                f"add :changes-{number}-{pair + 1}: {found} (what differs from its correction)",
            )
        for pair in sorted(set(changes) - set(corrections)):
            raise context.error(row, f":changes-{number}-{pair + 1}: of {label} has no correction")
        lines.append(
            EquationLine(latex.strip(), context.at(row), bindings, corrections, errata, changes)
        )
    for key, option in directive.options.items():
        if key not in used:
            raise context.error(option.line, f"option :{key}: of {label} matches no line")
    if (source := _NUMBERED_IN.search(label)) and directive.get("cite") is None:
        raise context.error(
            directive.line,
            f"equation {label} is numbered as in reference [{source[1]}], but cites no "
            "reference: add :cite: <its key in the .bib>",
        )
    context.blocks.append(
        EquationBlock(
            label,
            tuple(lines),
            directive.get("cite"),
            context.at(directive.line),
            directive.get("taken-from"),
        )
    )


#: A label that numbers an equation as a reference does: ``(10.32[1])``.
_NUMBERED_IN = re.compile(r"\[(\d+)\]\)$")


SPEC = Spec(
    "equation",
    read,
    options={"cite": name, "taken-from": text},
    patterns={
        r"\d+": text,
        r"correct-\d+-\d+": text,
        r"erratum-\d+-\d+": note,
        r"changes-\d+-\d+": text,
    },
)
