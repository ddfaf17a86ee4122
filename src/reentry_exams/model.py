"""The document model: what a solution document says, frozen, each piece with its file and line."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from .numbers import Number
from .symbols import SymbolTable
from .units import Unit

__all__ = (
    "Block",
    "ClaimBlock",
    "EquationBlock",
    "EquationLine",
    "Exam",
    "FigureBlock",
    "Heading",
    "Input",
    "Location",
    "MissingBlock",
    "NumberBlock",
    "Prose",
)


@dataclass(frozen=True, slots=True)
class Location:
    """Where something stands in a document."""

    path: Path
    line: int
    """1-based line number."""

    def where(self, root: Path) -> str:
        try:
            shown = self.path.resolve().relative_to(root.resolve())
        except ValueError:
            shown = self.path
        return f"{shown.as_posix()}:{self.line}"


@dataclass(frozen=True, slots=True)
class Heading:
    level: int
    text: str
    anchor: str
    location: Location


@dataclass(frozen=True, slots=True)
class Prose:
    """Markdown prose (paragraphs, lists) exactly as written."""

    text: str
    location: Location


@dataclass(frozen=True, slots=True)
class EquationLine:
    """One line of a numbered display equation."""

    latex: str
    location: Location
    bindings: tuple[str, ...]
    """What each equation of the line's chain is checked against, one per ``=``."""
    corrections: dict[int, str] = field(default_factory=dict)
    """Corrected LaTeX of a pair (0-based pair index), recorded by the document."""
    errata: dict[int, str] = field(default_factory=dict)
    """The document's explanation of each recorded correction."""


@dataclass(frozen=True, slots=True)
class EquationBlock:
    label: str
    """The document's number, e.g. ``(28)`` or ``(10.32[1])``."""
    lines: tuple[EquationLine, ...]
    cite: str | None
    location: Location


@dataclass(frozen=True, slots=True)
class NumberBlock:
    """A number quoted by the document, and how it is checked."""

    quoted: str
    """Exactly as written, e.g. ``6157m/s``."""
    number: Number
    unit: Unit
    id: str
    ref: str
    """The label of the equation or part it belongs to, e.g. ``(30)`` or ``4b``."""
    formula: str | None
    arguments: tuple[tuple[str, str], ...]
    input: str | None
    same_as: str | None
    unchecked: str | None
    erratum: str | None
    location: Location


@dataclass(frozen=True, slots=True)
class ClaimBlock:
    part: str
    answer: str
    reason: str
    test: str | None
    unchecked: str | None
    erratum: str | None
    location: Location


@dataclass(frozen=True, slots=True)
class MissingBlock:
    text: str
    location: Location


@dataclass(frozen=True, slots=True)
class FigureBlock:
    """A figure: plotted by ``derivations/`` (``plot``), or one the seed lost (``missing``).

    A lost figure may be redrawn: it then has both, and the report says it is a
    reconstruction, not the original.
    """

    name: str
    missing: str | None
    location: Location
    plot: str | None = None
    """``module.name`` of a plot in a module's ``PLOTS``."""
    arguments: tuple[tuple[str, str], ...] = ()
    """``(name, value)`` pairs of ``:with:``: an input's name, ``@id`` or a literal."""
    caption: str = ""
    """The document's caption, verbatim (the plot adds what it assumes)."""


Block = Heading | Prose | EquationBlock | NumberBlock | ClaimBlock | MissingBlock | FigureBlock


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


@dataclass(frozen=True, slots=True)
class Exam:
    """One solution document, read whole."""

    id: str
    path: Path
    metadata: dict[str, str]
    symbols: SymbolTable
    inputs: tuple[Input, ...]
    blocks: tuple[Block, ...]

    def input(self, name: str) -> Input | None:
        return next((i for i in self.inputs if i.name == name), None)

    def number(self, id: str) -> NumberBlock | None:
        return next((b for b in self.blocks if isinstance(b, NumberBlock) and b.id == id), None)
