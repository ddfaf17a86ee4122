"""The inputs of a variant: drawn from their ranges, followed, or rounded, as the table says.

A draw comes from SHA-256 of the exam, the seed, the attempt and the input's name, never
from a generator whose algorithm a Python release may change: a seed gives the same values
on every machine. A value lies on the grid of its range's last written digit.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from decimal import Decimal, localcontext

import mpmath
import sympy as sp

from ..document.exam import Drawn, Exam, Follows, Input
from ..errors import DocumentError
from ..quantities.numbers import Number
from ..solve import literal_exact

__all__ = ("NewInput", "check_literals", "draw", "exact_text")


@dataclass(frozen=True, slots=True)
class NewInput:
    """An input as the variant writes it: its value in its unit, and for a rounded input the
    exact value it now rounds."""

    number: Number
    rounds: Number | None = None
    how: str = ""
    """Where it comes from, for the variant's notes: ``drawn from 4000..8000 km``."""


def exact_text(value: sp.Rational, decimals: int) -> str | None:
    """``value`` written exactly with at least ``decimals`` decimals, or None when twelve
    more do not suffice (a conversion between units of no decimal ratio)."""
    for places in range(max(decimals, 0), max(decimals, 0) + 13):
        scaled = value * 10**places
        if scaled.is_integer:
            with localcontext() as context:
                context.prec = 120
                return f"{Decimal(int(scaled)).scaleb(-places):.{places}f}"
    return None


def _pick(exam: Exam, seed: int, attempt: int, inp: Input, drawn: Drawn) -> Number:
    places = drawn.decimals
    with localcontext() as context:
        context.prec = 60  # the reader allows 15 digits and 12 decimals
        low = int(drawn.low.value.scaleb(places))
        high = int(drawn.high.value.scaleb(places))
        key = f"{exam.id}\0{seed}\0{attempt}\0{inp.name}".encode()
        step = int.from_bytes(hashlib.sha256(key).digest(), "big") % (high - low + 1)
        return Number(f"{Decimal(low + step).scaleb(-places):.{places}f}")


def draw(exam: Exam, seed: int, attempt: int) -> dict[str, NewInput]:
    """The new value of every input a variant changes, by name."""
    new: dict[str, NewInput] = {}
    for inp in exam.inputs:
        if isinstance(inp.varies, Drawn):
            low, high = inp.varies.low.text, inp.varies.high.text
            unit = f" {inp.unit.text}" if inp.unit.text not in ("", "1") else ""
            new[inp.name] = NewInput(
                _pick(exam, seed, attempt, inp, inp.varies), how=f"drawn from {low}..{high}{unit}"
            )
    for inp in exam.inputs:
        if isinstance(inp.varies, Follows):
            leader = exam.input(inp.varies.name)
            assert leader is not None  # the reader checked it
            _agrees(exam, inp, inp.varies, leader)
            value = inp.varies.sign * new[leader.name].number.rational() * leader.unit.factor
            sign = "-" if inp.varies.sign < 0 else ""
            new[inp.name] = NewInput(
                _converted(exam, inp, value / inp.unit.factor, inp.number.decimals),
                how=f"follows {sign}{leader.name}",
            )
    for inp in exam.inputs:
        if inp.rounds is not None and (of := _rounded_of(exam, inp, new)) is not None:
            exact = new[of.name].number.rational() * of.unit.factor
            rounds = _converted(exam, inp, exact / inp.rounds[1].factor, inp.rounds[0].decimals)
            with mpmath.workdps(30):
                value = inp.number.round_like(mpmath.mpf(sp.N(exact / inp.unit.factor, 30)))
            new[inp.name] = NewInput(Number(value), rounds, how=f"rounds {of.name}")
    return new


def _agrees(exam: Exam, inp: Input, follows: Follows, leader: Input) -> None:
    """A follower is, in the original, what it says it follows."""
    if follows.sign * leader.number.rational() * leader.unit.factor != (
        inp.number.rational() * inp.unit.factor
    ):
        sign = "-" if follows.sign < 0 else ""
        raise DocumentError(
            exam.path,
            inp.location.line,
            f"{inp.name} is {inp.number.text} {inp.unit.text}, not {sign}{leader.name} "
            f"({sign}({leader.number.text} {leader.unit.text})), which its range says it "
            "follows: a variant cannot follow it",
        )


def check_literals(exam: Exam, changed: dict[str, NewInput]) -> None:
    """A ``:with:`` literal that is the value of an input the variant changes (``gamma=15
    deg`` beside ``gamma_F = 15 deg``) would keep the old value: refused, at its block."""
    values = {
        name: inp.number.rational() * inp.unit.factor
        for name in changed
        if (inp := exam.input(name)) is not None
    }
    for block in exam.blocks:
        for name, bound in getattr(block, "arguments", ()):
            if bound.startswith("@") or exam.input(bound) is not None:
                continue
            literal = literal_exact(bound)
            same = [n for n, v in values.items() if v != 0 and literal == v]
            opposite = [n for n, v in values.items() if v != 0 and literal == -v]
            if same or opposite:
                said = f"the value of {same[0]}" if same else f"minus the value of {opposite[0]}"
                fix = (
                    f"write {name}={same[0]}"
                    if same
                    else f"bind it to an input that follows -{opposite[0]}"
                )
                raise DocumentError(
                    exam.path,
                    block.location.line,
                    f"{name}={bound} is {said}, which the variant changes, and would stay "
                    f"{bound}: {fix}",
                )


def _rounded_of(exam: Exam, inp: Input, new: dict[str, NewInput]) -> Input | None:
    """The changed input whose value a rounded input rounds, if any; two leave it unclear
    which one it follows."""
    assert inp.rounds is not None
    exact = inp.rounds[0].rational() * inp.rounds[1].factor
    same = [
        i
        for i in exam.inputs
        if i.name in new and i.rounds is None and i.number.rational() * i.unit.factor == exact
    ]
    if len(same) > 1:
        names = " and ".join(i.name for i in same)
        raise DocumentError(
            exam.path,
            inp.location.line,
            f"{inp.name} rounds the value of both {names}, which a variant changes: it "
            "cannot follow both",
        )
    return same[0] if same else None


def _converted(exam: Exam, inp: Input, value: sp.Expr, decimals: int) -> Number:
    text = exact_text(value, decimals) if isinstance(value, sp.Rational) else None
    if text is None:
        raise DocumentError(
            exam.path,
            inp.location.line,
            f"{inp.name}: its new value {sp.N(value, 12)} is not a decimal number in "
            f"{inp.unit.text}; write it in the unit of what it follows",
        )
    return Number(text)
