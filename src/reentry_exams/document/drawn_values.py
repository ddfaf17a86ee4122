"""The values a figure is drawn with: checked ones only.

``build`` draws the figures; ``verify`` does not. So that ``verify`` still checks every
value they use, each must be one it checks anyway: a figure's ``:with:`` binds an input of
the inputs table (shown on the page with its kind and provenance) or a quoted number whose
check runs (``@id``; not one left ``:unchecked:``), and each of the kind the plot says it
takes (``@plot(LD="1")``: an L/D cannot take a speed). A simulated case's values follow
the same rule, stricter (:mod:`.cases`).

A literal in a figure (``LD=0.64``) is refused, not accepted as a declared constant: no
check would ever hold it against anything, and the inputs table is already where a
document declares a value it does not compute, with its provenance, shown on the page,
changed by ``solve --set`` and drawn anew by a variant. A second place to declare one
would be followed by none of them; moving the value costs the author one row. A literal
in a number's ``:with:`` (``gamma=0 rad``) stays: the number's check uses it, and its
verdict names it. Each broken rule is a malformed document (exit 2), at the figure's line.
"""

from __future__ import annotations

from ..quantities.named import dimension_name
from ..quantities.units import Unit, same_dimension
from .context import Context
from .model import FigureBlock, NumberBlock, of_kind

__all__ = ("check_drawn_values", "check_figure_value", "kind_name")

_LITERAL_START = tuple("+-0123456789.")


def check_figure_value(
    context: Context, block: FigureBlock, name: str, bound: str, seen: dict[str, int]
) -> None:
    """``name=bound`` of a figure names an earlier number or an input; a literal is refused."""
    line = block.location.line
    if bound.startswith("@"):
        if bound[1:] not in seen:
            raise context.error(
                line, f"figure {block.name}: {name}={bound}: no earlier number has id {bound[1:]!r}"
            )
        return
    if any(i.name == bound for i in context.inputs):
        return
    if bound.startswith(_LITERAL_START):
        raise context.error(
            line,
            f"figure {block.name}: {name}={bound} is a literal, which verify checks against "
            f"nothing: bind {name} to an input of the inputs table (a row with its "
            "provenance) or to a checked number (@id)",
        )
    raise context.error(
        line,
        f"figure {block.name}: {name}={bound}: undeclared input {bound!r} (declare it in "
        "{inputs}, with its provenance, or bind a checked number with @id)",
    )


def _origin(context: Context, id: str) -> NumberBlock | None:
    """The number ``id`` stands for, through its ``:same-as:`` repeats."""
    numbers = {b.id: b for b in of_kind(context.blocks, NumberBlock)}
    block = numbers.get(id)
    for _ in range(len(numbers)):
        if block is None or block.same_as is None:
            break
        block = numbers.get(block.same_as)
    return block


def _unit_of(context: Context, block: FigureBlock, name: str, bound: str) -> Unit | None:
    if not bound.startswith("@"):
        found = next((i for i in context.inputs if i.name == bound), None)
        return found.unit if found is not None else None
    number = _origin(context, bound[1:])
    if number is not None and number.unchecked is not None:
        raise context.error(
            block.location.line,
            f"figure {block.name}: {name}={bound} is a number left :unchecked:, so verify "
            "checks nothing of it: a figure draws only checked values (an input, or a "
            "number with a :formula:, an :input: or a :same-as:)",
        )
    return number.unit if number is not None else None


def _kind_problem(has: Unit, wanted: Unit) -> str | None:
    """Why a value in unit ``has`` cannot be used where ``wanted`` (SI) is, or None."""
    if not same_dimension(has.dimension, wanted.dimension):
        return f"is {kind_name(has)}"
    if wanted.text == "rad" and has.text in ("", "1"):
        return "is a pure number without the unit an angle needs (deg or rad)"
    return None


def _check_figure_kinds(context: Context, block: FigureBlock) -> None:
    if block.plot is None:
        return
    plot = context.registry.plots[block.plot]
    for name, bound in block.arguments:
        has = _unit_of(context, block, name, bound)
        wanted = plot.units[name]
        problem = None if has is None else _kind_problem(has, wanted)
        if problem is not None:
            raise context.error(
                block.location.line,
                f"figure {block.name}: {name}={bound} {problem}, but {name} of plot "
                f"{block.plot} is {kind_name(wanted)}: bind a value of that kind",
            )


def kind_name(unit: Unit) -> str:
    """``a speed (m/s)``, ``dimensionless``; an angle is named one (``an angle (deg)``)."""
    return (
        f"an angle ({unit.text})" if unit.text in ("deg", "rad") else dimension_name(unit.dimension)
    )


def check_drawn_values(context: Context) -> None:
    """Every figure's values of the kinds they are used as."""
    for block in of_kind(context.blocks, FigureBlock):
        _check_figure_kinds(context, block)
