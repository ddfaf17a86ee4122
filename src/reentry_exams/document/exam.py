"""An exam: one solution document read whole, and the inputs its checks start from."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..latex.symbols import SymbolTable
from ..quantities.numbers import Number
from ..quantities.units import Unit
from .location import Location
from .model import Block, Heading, NumberBlock, of_kind

__all__ = ("CaseUse", "Drawn", "Exam", "Follows", "Input")


@dataclass(frozen=True, slots=True)
class Drawn:
    """``:range-NAME: LOW..HIGH``: a variant draws the input between the bounds, on the grid
    of their last written digit, in the input's unit."""

    low: Number
    high: Number
    line: int

    @property
    def decimals(self) -> int:
        return max(self.low.decimals, self.high.decimals)


@dataclass(frozen=True, slots=True)
class Follows:
    """``:range-NAME: follows -OTHER``: a variant sets the input to ``sign`` times OTHER."""

    name: str
    sign: int
    line: int


@dataclass(frozen=True, slots=True)
class Input:
    """A value a check starts from: exam data, a rounding of the solution, or an assumed constant.

    Exam data is exact; a rounding carries its interval; an assumed constant its provenance.
    """

    name: str
    number: Number
    unit: Unit
    kind: str
    """``exact``, ``rounded`` or ``assumed``."""
    rounds: tuple[Number, Unit] | None
    """For ``rounded``: the exact value it stands for."""
    provenance: str
    location: Location
    varies: Drawn | Follows | None = None
    """How a variant of the exam sets it; None: a variant keeps it."""


@dataclass(frozen=True, slots=True)
class CaseUse:
    """``{simulation} name``: a simulated case of ``derivations/`` that the exam runs, beside
    the analytic answers of the part the directive stands in, each role bound to an input."""

    name: str
    """The document's name for this run: its box and figure on the page (``dynamics-NAME``)."""
    case: str
    """``module.name`` of the case in a module's ``SIMULATIONS``."""
    bindings: tuple[tuple[str, str], ...]
    """``(role, input name)`` pairs of ``:with:``."""
    ref: str
    """The part it stands in, ``4b``: whose answers it tests."""
    location: Location
    title: str = ""
    """The document's title for it (``:title:``); the case's own if empty."""


@dataclass(frozen=True, slots=True)
class Exam:
    """One solution document, read whole, every name in it resolved."""

    id: str
    path: Path
    metadata: dict[str, str]
    symbols: SymbolTable
    inputs: tuple[Input, ...]
    blocks: tuple[Block, ...]
    derivations: tuple[str, ...] = ()
    """The derivations its checks rest on, in the order the document first uses them."""
    bibliography: Path | None = None
    """Its ``.bib`` file, when it has one."""
    cases: tuple[CaseUse, ...] = ()
    """The simulated cases it runs, in the order it names them."""

    def input(self, name: str) -> Input | None:
        return next((i for i in self.inputs if i.name == name), None)

    def number(self, id: str) -> NumberBlock | None:
        return next((b for b in of_kind(self.blocks, NumberBlock) if b.id == id), None)

    def parts(self) -> dict[str, str]:
        """The part (the id of the heading above it, ``2d``) each block stands in, by anchor."""
        found, part = {}, ""
        for block in self.blocks:
            if isinstance(block, Heading):
                part = block.id
            found[block.anchor] = part
        return found
