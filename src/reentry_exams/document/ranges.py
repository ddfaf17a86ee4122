"""``:range-NAME:`` of ``{inputs}``: where a variant of the exam draws an input.

``:range-R_min: 4000..8000 km`` draws R_min between the bounds, on the grid of their last
written digit (``0.70..0.90`` draws 0.70, 0.71, ..., 0.90), in the input's own unit.
``:range-gamma_F: follows -gamma_E`` makes an input that the exam derives from another
follow it. A rounded input (``rounded(-15 deg)``) follows by itself the input with a range whose
value it rounds.

What a range says is checked here, as the document is read: the input exists, the range
is written in its unit and keeps to one sign (a variant keeps the sign of every number it
writes), and a follower follows an input with a range, of its dimension. Whether the
values agree (a follower's with its leader's) is the variant's to check: ranges change
nothing of what verify and build find. The exam's own value need not lie in its range.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence

from ..quantities.numbers import Number
from ..quantities.units import same_dimension
from .exam import Drawn, Follows, Input

__all__ = ("read_ranges",)

_DRAWN = re.compile(
    r"^(?P<low>[+-]?\d+(?:\.\d+)?)\s*\.\.\s*(?P<high>[+-]?\d+(?:\.\d+)?)\s*(?P<unit>.*)$"
)
_FOLLOWS = re.compile(r"^follows\s+(?P<sign>[+-]?)\s*(?P<name>\S+)$")
_SHAPE = "write LOW..HIGH in the input's unit (4000..8000 km), or follows [-]NAME"

Fail = Callable[[int, str], Exception]


def read_ranges(
    ranges: Sequence[tuple[str, str, int]], inputs: list[Input], fail: Fail
) -> list[Input]:
    """``inputs`` with the ``(name, text, line)`` ranges attached, or ``fail(line, why)``."""
    by_name = {i.name: i for i in inputs}
    varies: dict[str, Drawn | Follows] = {}
    for name, text, line in ranges:
        inp = by_name.get(name)
        if inp is None:
            known = ", ".join(by_name) or "none"
            raise fail(line, f"range of {name!r}: no such input (known: {known})")
        if inp.kind == "rounded":
            assert inp.rounds is not None
            of = f"{inp.rounds[0].text} {inp.rounds[1].text}".strip()
            raise fail(
                line,
                f"{name} is the rounding of {of}: a rounded input follows what it rounds; "
                "give the range to that input",
            )
        varies[name] = _drawn(inp, text.strip(), line, fail)
    for name, variation in list(varies.items()):
        if isinstance(variation, Follows):
            _check_follower(by_name[name], variation, by_name, varies, fail)
    return [_with(i, varies.get(i.name)) for i in inputs]


def _with(inp: Input, variation: Drawn | Follows | None) -> Input:
    if variation is None:
        return inp
    return Input(
        inp.name,
        inp.number,
        inp.unit,
        inp.kind,
        inp.rounds,
        inp.provenance,
        inp.location,
        variation,
    )


def _drawn(inp: Input, text: str, line: int, fail: Fail) -> Drawn | Follows:
    if follows := _FOLLOWS.match(text):
        return Follows(follows["name"], -1 if follows["sign"] == "-" else 1, line)
    match = _DRAWN.match(text)
    if match is None:
        raise fail(line, f"range of {inp.name} {text!r}: {_SHAPE}")
    unit = match["unit"].strip()
    if unit and unit != inp.unit.text:
        own = inp.unit.text if inp.unit.text not in ("", "1") else "a pure number, no unit"
        raise fail(line, f"range of {inp.name}: write it in the input's unit, {own}, not {unit}")
    low, high = Number(match["low"]), Number(match["high"])
    if any(n.significant_digits > 15 or n.decimals > 12 for n in (low, high)):
        raise fail(
            line, f"range of {inp.name}: write its bounds with at most 15 digits, 12 decimals"
        )
    if low.value >= high.value:
        raise fail(line, f"range of {inp.name}: {low.text} is not below {high.text}")
    if low.value <= 0 <= high.value:
        raise fail(
            line,
            f"range of {inp.name}: {low.text}..{high.text} holds 0; a variant keeps the sign "
            "of every number it writes, so a range stays on one side of 0",
        )
    if inp.number.value != 0 and (inp.number.value < 0) != (low.value < 0):
        raise fail(
            line,
            f"range of {inp.name}: {low.text}..{high.text} is on the other side of 0 from "
            f"its value {inp.number.text}; a variant keeps the sign of every number it writes",
        )
    return Drawn(low, high, line)


def _check_follower(
    inp: Input,
    follows: Follows,
    by_name: dict[str, Input],
    varies: dict[str, Drawn | Follows],
    fail: Fail,
) -> None:
    leader = by_name.get(follows.name)
    if leader is None or not isinstance(varies.get(follows.name), Drawn):
        raise fail(
            follows.line,
            f"{inp.name} follows {follows.name!r}, which is no input with a LOW..HIGH range",
        )
    if not same_dimension(leader.unit.dimension, inp.unit.dimension):
        raise fail(follows.line, f"{inp.name} and {leader.name} are not of one dimension")
