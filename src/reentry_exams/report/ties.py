"""The inputs a page's calculator ties to another, where the document ties them.

The same two ties as a variant's (:mod:`..variant.draw`): an input whose range says
``follows -OTHER`` is ``-OTHER``, and a rounded input (``rounded(-15 deg)``) is the input
whose exact value it rounds, written with as many decimals as the document writes it. A
rounded input that rounds the value of two inputs, or of none, is tied to nothing.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..document.exam import Exam, Follows, Input

__all__ = ("Tie", "ties")


@dataclass(frozen=True, slots=True)
class Tie:
    """``name`` is ``sign`` times ``leader`` (in SI), rounded to ``decimals`` in its own
    unit when it is the document's rounding of it."""

    name: str
    leader: str
    sign: int
    decimals: int | None
    """None: not rounded (a follower); otherwise the decimals the document writes."""


def ties(exam: Exam) -> dict[str, Tie]:
    """Every tied input by name, a leader's tie before those of the inputs tied to it."""
    found: dict[str, Tie] = {}
    for inp in exam.inputs:
        if isinstance(inp.varies, Follows) and exam.input(inp.varies.name) is not None:
            found[inp.name] = Tie(inp.name, inp.varies.name, inp.varies.sign, None)
        elif (
            inp.rounds is not None
            and inp.number.power == 0  # plain decimals: a rounding the page can write
            and (of := _rounded_of(exam, inp)) is not None
        ):
            found[inp.name] = Tie(inp.name, of.name, 1, inp.number.decimals)
    ordered: dict[str, Tie] = {}

    def place(tie: Tie, seen: frozenset[str]) -> None:
        if tie.name in ordered or tie.name in seen:  # a cycle ties nothing further
            return
        if (lead := found.get(tie.leader)) is not None:
            place(lead, seen | {tie.name})
        ordered[tie.name] = tie

    for tie in found.values():
        place(tie, frozenset())
    return {n: t for n, t in ordered.items() if not _cyclic(ordered, n)}


def leader(tied: dict[str, Tie], name: str) -> str:
    """The input a reader changes to change ``name``: the first of its chain of ties."""
    seen = {name}
    while name in tied and tied[name].leader not in seen:
        name = tied[name].leader
        seen.add(name)
    return name


def _cyclic(tied: dict[str, Tie], name: str) -> bool:
    seen, at = set(), name
    while at in tied:
        if at in seen:
            return True
        seen.add(at)
        at = tied[at].leader
    return False


def _rounded_of(exam: Exam, inp: Input) -> Input | None:
    """The one unrounded input whose exact value ``inp`` rounds."""
    assert inp.rounds is not None
    exact = inp.rounds[0].rational() * inp.rounds[1].factor
    same = [
        i
        for i in exam.inputs
        if i is not inp and i.rounds is None and i.number.rational() * i.unit.factor == exact
    ]
    return same[0] if len(same) == 1 else None
