"""Units set upright where a document writes them after a number in an equation.

TeX sets ``35392m`` as a number times the variable m, in italics; a unit is text, set
upright: ``35392\\ \\mathrm{m}``. The units are found as the reader finds them
(:func:`..quantities.units.unit_after_number`, with the same rule for a name that is also a
declared symbol), so the page shows as a unit exactly what is checked as one. Only the
typography changes: the numbers, the units and their order stay as written.
"""

from __future__ import annotations

from collections.abc import Callable

from ..errors import UnitError
from ..quantities.units import unit_after_number
from .tokens import latex_tokens, split_chain

__all__ = ("upright_units",)


def _side(latex: str, is_symbol: Callable[[str], bool]) -> str:
    out, position = [], 0
    for token, offset in latex_tokens(latex):
        if offset < position or not token[0].isdigit():
            continue
        end = offset + len(token)

        def whole(stop: int, start: int = offset) -> bool:
            return latex[:start].strip() in ("", "-", "+") and not latex[stop:].strip()

        try:
            found = unit_after_number(latex, end, is_symbol, whole)
        except UnitError:
            found = None
        if found is None:
            continue
        unit, stop = found
        written = latex[end:stop]
        if "\\" in written or unit == "deg":  # \text{m/s}, \mathrm{km}, ^\circ: upright already
            continue
        out += [latex[position:end], f"\\ \\mathrm{{{written.strip()}}}"]
        position = stop
    return "".join(out) + latex[position:]


def upright_units(latex: str, is_symbol: Callable[[str], bool]) -> str:
    """``latex`` with each plain unit after a number (``6157m/s``) as ``6157\\ \\mathrm{m/s}``."""
    return "=".join(_side(side, is_symbol) for side in split_chain(latex))
