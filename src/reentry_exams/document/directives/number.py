"""``{number} <as written>``: a number the block before it quotes, and how it is checked.

As written: ``{number} 6157m/s``, ``{number} 1.988 \\times 10^{6} W/m^2`` (the number
1.988e6, in powers of ten)."""

from __future__ import annotations

import re

from ...errors import NumberError, UnitError
from ...quantities.numbers import Number, scientific
from ...quantities.units import parse_unit
from ..context import Context
from ..converters import bindings, dotted, name, note, text, unit
from ..inferred import unit_written_after
from ..model import EquationBlock, NumberBlock
from ..options import Directive, Spec
from ..quoted import block_lines, quoted_number, quoted_spans

_KINDS = ("formula", "input", "same-as", "unchecked")
_LEADING = re.compile(r"^[+-]?\d+(?:\.\d+)?")


def _split(quoted: str) -> tuple[str, str] | None:
    """The number a directive quotes (in e-notation when written in powers of ten:
    ``1.988 \\times 10^{6} W/m^2`` is ``1.988e6``) and the unit written after it; None when
    it starts with no number."""
    match = _LEADING.match(quoted)
    if match is None:
        return None
    digits, written = match.group(), quoted[match.end() :]
    if (powered := scientific(digits, written)) is not None:
        digits, written = powered[0], written[powered[1] :]
    return digits, written.strip()


def _written_otherwise(quoted: str, searched: list[tuple[str, int]]) -> bool:
    """Whether the block writes the number ``quoted`` names in another spelling of the same
    unit: ``5.087 \\times 10^{6}\\ \\mathrm{W/m^2}`` for ``5.087 \\times 10^{6} W/m^2``."""
    split = _split(quoted)
    if split is None:
        return False
    digits, written = split
    try:
        unit = parse_unit(written)
    except UnitError:
        return False
    for line_text, _ in searched:
        for span in quoted_spans(line_text):
            if quoted_number(span.group()) != quoted_number(digits):
                continue
            found, _ = unit_written_after(line_text, span.end())
            if found.factor == unit.factor and found.dimension == unit.dimension:
                return True
    return False


def read(directive: Directive, context: Context) -> None:
    quoted = directive.argument.strip()
    line = directive.line
    if not quoted:
        raise context.error(line, "{number} needs the number as written, e.g. ```{number} 6157m/s")
    previous = next((b for b in reversed(context.blocks) if not isinstance(b, NumberBlock)), None)
    searched = [] if previous is None else list(block_lines(previous))
    around = "\n".join(t for t, _ in searched)
    if quoted.replace(" ", "") not in around.replace(" ", "") and not _written_otherwise(
        quoted, searched
    ):
        rows = sorted({row for _, row in searched})
        where = (
            f", lines {rows[0]}-{rows[-1]}"
            if len(rows) > 1
            else f", line {rows[0]}"
            if rows
            else ""
        )
        raise context.error(
            line, f"{quoted!r} does not occur in the block before it{where}", tuple(rows)
        )
    split = _split(quoted)
    if split is None:
        raise context.error(line, f"{quoted!r} does not start with a number")
    digits, written = split
    if "unit" not in directive.options and not written:
        raise context.error(
            line, f"{quoted!r} has no unit: write it, or add :unit: (1 for a pure number)"
        )
    if "unit" in directive.options and written:
        raise context.error(
            line,
            f"{quoted!r} writes its unit, {written!r}, and has a :unit: as well: keep one",
        )
    if "id" not in directive.options:
        raise context.error(line, "{number} needs an :id:")
    if sum(kind in directive.options for kind in _KINDS) != 1:
        raise context.error(
            line, "{number} needs exactly one of :formula:, :input:, :same-as:, :unchecked:"
        )
    try:
        quoted_unit = directive.get("unit") or parse_unit(written)
        number = Number(digits)
    except (UnitError, NumberError) as error:
        raise context.error(line, str(error)) from None
    context.blocks.append(
        NumberBlock(
            quoted=quoted,
            number=number,
            unit=quoted_unit,
            id=directive.get("id"),
            ref=previous.label if isinstance(previous, EquationBlock) else context.part,
            formula=directive.get("formula"),
            arguments=directive.get("with", ()),
            input=directive.get("input"),
            same_as=directive.get("same-as"),
            unchecked=directive.get("unchecked"),
            erratum=directive.get("erratum"),
            location=context.at(line),
            symbol=directive.get("symbol"),
            changes=directive.get("changes"),
            about=directive.get("about"),
        )
    )


SPEC = Spec(
    "number",
    read,
    options={
        "id": name,
        "unit": unit,
        "formula": dotted,
        "with": bindings,
        "input": text,
        "same-as": text,
        "unchecked": note,
        "erratum": note,
        "symbol": text,
        "changes": text,
        "about": note,
    },
)
