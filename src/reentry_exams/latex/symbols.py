"""The symbol table of a document (its nomenclature) and the differentials built from it."""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ..quantities.units import Unit
from .tokens import canonical

__all__ = (
    "FORBIDDEN",
    "SymbolEntry",
    "SymbolTable",
    "differential",
    "differentials",
    "forbidden",
    "is_differential",
)

#: Tokens the LaTeX parser gives a meaning of its own; a document cannot declare them.
FORBIDDEN = frozenset({"tag", "d", "rad", "circ", "text", "e", "pi", "partial", "mathit"})


def forbidden(latex: str) -> bool:
    """Whether ``latex`` names a parser artefact that a table may not declare."""
    return latex.strip().lstrip("\\") in FORBIDDEN


_DIFFERENTIALS: dict[sp.Symbol, sp.Symbol] = {}
"""Each differential made so far, by itself: the variable it is the differential of."""


def differential(symbol: sp.Symbol) -> sp.Symbol:
    """The differential ``dX`` of a variable, a nonzero real symbol of its own.

    Derivatives are read as ratios of differentials (Leibniz): along one
    trajectory every variable is a function of one parameter, so
    ``dV/dt = (dV/ds)(ds/dt)`` holds as algebra.
    """
    made = sp.Symbol("d" + sp.latex(symbol), real=True, nonzero=True)
    _DIFFERENTIALS.setdefault(made, symbol)
    return made


def is_differential(expr: object) -> bool:
    """Whether ``expr`` is a differential ``dX`` made by :func:`differential`."""
    return isinstance(expr, sp.Symbol) and expr in _DIFFERENTIALS


def differentials(expr: sp.Expr) -> frozenset[sp.Symbol]:
    """The differentials ``expr`` is written in."""
    return frozenset(s for s in expr.free_symbols if is_differential(s))


@dataclass(frozen=True, slots=True)
class SymbolEntry:
    """One row of the nomenclature."""

    latex: str
    """The symbol as the document writes it, e.g. ``C_{D_p}``."""
    symbol: sp.Symbol
    """The SymPy symbol the derivations use for it."""
    meaning: str
    unit: Unit
    depends: tuple[str, ...]
    """What it varies with (``("t",)``, ``("t", "s")``); ``()`` for a constant."""
    line: int
    """Line of the row in the document."""

    @property
    def is_variable(self) -> bool:
        """Whether ``d`` of it is a differential (it depends on something, or is ``t``/``s``)."""
        return bool(self.depends)


@dataclass(frozen=True, slots=True)
class SymbolTable:
    """The declared symbols of a document, looked up by their canonical LaTeX."""

    entries: tuple[SymbolEntry, ...]
    _index: dict[str, SymbolEntry] = field(init=False, repr=False, compare=False)
    """The entries by canonical LaTeX, the first of each: a document looks a symbol up at
    every occurrence."""
    _hash: int = field(init=False, repr=False, compare=False)
    """The table keys the readers' caches: hashing its entries anew would cost each call."""

    def __post_init__(self) -> None:
        index: dict[str, SymbolEntry] = {}
        for entry in self.entries:
            index.setdefault(canonical(entry.latex), entry)
        object.__setattr__(self, "_index", index)
        object.__setattr__(self, "_hash", hash(self.entries))

    def __hash__(self) -> int:
        return self._hash

    def __reduce__(self) -> tuple[type[SymbolTable], tuple[tuple[SymbolEntry, ...]]]:
        return SymbolTable, (self.entries,)  # the index and hash made anew where it lands

    def lookup(self, latex: str) -> SymbolEntry | None:
        return self._index.get(canonical(latex))

    def by_symbol(self, symbol: sp.Symbol) -> SymbolEntry | None:
        for entry in self.entries:
            if entry.symbol == symbol:
                return entry
        return None
