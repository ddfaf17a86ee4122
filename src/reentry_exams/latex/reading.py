"""Read a document's LaTeX as SymPy's LaTeX parser does, after a fixed list of normalisations.

The reading is SymPy's LaTeX grammar as SymPy reads it, by our own port (:mod:`.parser`),
proven identical by the tests; what the port does not read, SymPy's own parser reads.

SymPy's ANTLR parser misreads much of what students write, silently: ``S_{ref}``
becomes ``S_{r*e*f}``, ``g(1-x)`` a function call, ``\\frac{dV}{dt}`` the derivative
of a constant, ``\\pi`` a symbol, an evaluation bracket loses its limits. So the
parser never sees a document's symbols. Before parsing, and only in this order:

1. ``\\tag{...}`` and spacing commands (``\\,`` ``\\;`` ``\\!``) are stripped, and a number
   over a number (``1/2``) becomes one fraction: the parser alone reads ``1/2 \\cos x`` as
   ``1/(2 cos x)``; an absolute value sized ``\\left|x\\right|`` becomes ``|x|``, which
   the parser reads (it has no rule for the sized bars, and dropped what followed them);
2. a chain ``a = b = c`` is split into its sides, each read on its own;
3. ``\\frac{dX}{dY}`` (or with ``\\partial``) of declared variables becomes dX/dY,
   ``d`` before a declared variable its differential dX, except the differential
   that closes an integral, which the parser needs;
4. every declared symbol becomes a placeholder ``\\mathit{ZQ..}`` the parser reads as
   one symbol, mapped back afterwards; an undeclared symbol is left alone, so it
   shows up in the reading under the parser's own name;
5. a number followed by a unit (``6157m/s``, ``0.262rad``, ``15^o``, ``5000 N``; see
   :mod:`..quantities.units`) becomes a quantity (a unit name that is also a declared
   symbol is the symbol, ``2W``, unless number and name are the whole side,
   ``h_p = 35392m``), a decimal number its exact rational, ``\\pi`` and a lone ``e``
   the constants;
6. an evaluation bracket ``\\left[F\\right]_{a}^{b}`` becomes F(b) - F(a), F read
   on its own, in the one declared variable it holds.

After parsing, every placeholder must be in the result (else the parser dropped
input) and the text may not end on an operator (the parser drops a trailing ``-``).
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import lru_cache

import sympy as sp

from ..errors import ReadingError
from ..quantities.units import same_dimension
from .dimensions import dimension_of, name_of
from .normalise import Normaliser, Placeholders, Quantity
from .notation import Notation
from .parser import NotRead, Unbalanced, read_latex
from .symbols import SymbolTable, differential
from .tokens import split_chain

__all__ = ("Reading", "read_equation", "read_expression")

_TRAILING_OPERATOR = re.compile(r"(?:[-+*/=]|\\cdot|\\times)\s*$")


@dataclass(frozen=True, slots=True)
class Reading:
    """What the parser made of one equation line (or one expression)."""

    latex: str
    """The line as the document wrote it."""
    sides: tuple[sp.Expr, ...]
    """Each side of the chain, as SymPy expressions over the declared symbols."""
    undeclared: tuple[str, ...]
    """Symbols the parser produced that the table does not declare (misreads show here)."""
    quantities: tuple[Quantity, ...]
    dimension_error: str | None = None
    dimension: str | None = None
    """The dimension every side shares, named (``a speed (m/s)``); None where it cannot be
    said (a side of bare numbers only, or sides that disagree)."""
    numbers: dict[sp.Symbol, Quantity] = field(default_factory=dict)
    """Each decimal or quantity of the line, held as a symbol of its own, and what it is."""

    def pairs(self) -> list[tuple[sp.Expr, sp.Expr]]:
        """The equations of the chain: (a, b), (b, c), ..., numbers in place (SI values)."""
        values = {symbol: quantity.si for symbol, quantity in self.numbers.items()}
        return [(a.xreplace(values), b.xreplace(values)) for a, b in self.held_pairs()]

    def held_pairs(self) -> list[tuple[sp.Expr, sp.Expr]]:
        """The equations of the chain with each written number still a symbol of its own."""
        return list(zip(self.sides, self.sides[1:], strict=False))


@lru_cache(maxsize=4096)
def _parse(text: str) -> sp.Expr:
    """The parser's reading of one normalised side (remembered: the sides of a chain, and
    the same side on several lines, are read once)."""
    if _TRAILING_OPERATOR.search(text):
        raise ReadingError(f"ends on an operator, which the parser would drop: {text.strip()!r}")
    if not text.strip():
        raise ReadingError("an empty side")
    try:
        return read_latex(text)
    except Unbalanced as error:  # SymPy would refuse it: no need to import it to hear so
        raise ReadingError(str(error)) from error
    except NotRead:  # a text SymPy refuses, or one the port leaves to it
        return _sympy_parse(text)


def _sympy_parse(text: str) -> sp.Expr:
    """SymPy's own parser, imported only when needed: with ANTLR it imports
    ``sympy.physics`` (half a second), and its parse costs some 10 ms."""
    from sympy.parsing.latex import LaTeXParsingError, parse_latex

    try:
        return parse_latex(text, backend="antlr")
    except LaTeXParsingError as error:
        raise ReadingError(str(error).splitlines()[0]) from error


def _read_side(latex: str, table: SymbolTable, holders: Placeholders) -> tuple[sp.Expr, object]:
    """One side as an expression, and its dimension (a ValueError where it clashes)."""
    normaliser = Normaliser(table, holders)
    before = len(holders.quantities)
    text = normaliser.normalise(latex)
    parsed = _parse(text)
    names = {str(atom) for atom in parsed.atoms(sp.Symbol)}
    dropped = [name for name in re.findall(r"\\mathit\{(ZQ\w+)\}", text) if name not in names]
    if dropped:
        raise ReadingError(f"the parser dropped part of {latex.strip()!r}")
    for name, inner, lower, upper in normaliser.deferred:
        function = read_expression(inner, table, holders)
        variables = [
            s for s in function.free_symbols if (e := table.by_symbol(s)) and e.is_variable
        ]
        if len(variables) != 1:
            raise ReadingError(f"evaluation bracket over {inner!r}: no single declared variable")
        low, high = (read_expression(x, table, holders) for x in (lower, upper))
        holders.values[name] = function.subs(variables[0], high) - function.subs(variables[0], low)
        holders.dimensions[name] = dimension_of(function, _declared_dims(table), str)
    mapping = {sp.Symbol(n): v for n, v in holders.values.items()}
    mapping.update({sp.Symbol(n): s for n, s in holders.raw_variables.items()})
    expr = parsed.xreplace(mapping)
    dimension: object = None
    # A side of numbers is a substitution, whose bare numbers stand for the values of
    # symbols: it has no dimension to check unless it is one quantity with its unit.
    if (expr.free_symbols - set(holders.numbers)) or (
        parsed.is_Symbol and before + 1 == len(holders.quantities)
    ):
        try:
            dimension = dimension_of(parsed, _dims(holders, parsed), _shown(table, mapping))
        except ValueError as error:
            dimension = error
    return expr, dimension


def _shown(table: SymbolTable, mapping: dict[sp.Symbol, sp.Expr]) -> Callable[[sp.Expr], str]:
    """How a dimension error shows a part of the line: as math in the document's notation
    (``$1 - \\frac{V^{2}}{V_c^{2}}$``), never in Python's."""
    return lambda e: f"${Notation.of(table)(e.xreplace(mapping))}$"


def _declared_dims(table: SymbolTable) -> dict[sp.Symbol, object]:
    return {e.symbol: e.unit.dimension for e in table.entries}


def _dims(holders: Placeholders, expr: sp.Expr) -> dict[sp.Symbol, object]:
    dims: dict[sp.Symbol, object] = {sp.Symbol(n): d for n, d in holders.dimensions.items()}
    for symbol in expr.free_symbols:
        if symbol not in dims:
            dims[symbol] = None
    return dims


def read_expression(latex: str, table: SymbolTable, holders: Placeholders | None = None) -> sp.Expr:
    """Read one expression (no ``=``) over the declared symbols."""
    holders = holders if holders is not None else Placeholders()
    return _read_side(latex, table, holders)[0]


def _sides(dimensions: list[object]) -> str:
    """``the left side is dimensionless, the right side is a density (kg/m³)``."""
    if len(dimensions) == 2:
        left, right = (name_of(d) for d in dimensions)
        return f"the left side is {left}, the right side is {right}"
    return "; ".join(f"side {i} is {name_of(d)}" for i, d in enumerate(dimensions, 1))


@lru_cache(maxsize=64)
def _declared(table: SymbolTable) -> frozenset[sp.Symbol]:
    """Every declared symbol and its differential (once per table, not once per line)."""
    return frozenset(e.symbol for e in table.entries) | {
        differential(e.symbol) for e in table.entries
    }


@lru_cache(maxsize=4096)
def read_equation(latex: str, table: SymbolTable) -> Reading:
    """Read one line of a displayed equation, chain and all (remembered per process: the
    parser costs ~35 ms a line, and most lines of a rebuilt document are unchanged)."""
    holders = Placeholders()
    sides, dimensions = [], []
    for side in split_chain(latex):
        expr, dimension = _read_side(side, table, holders)
        sides.append(expr)
        dimensions.append(dimension)
    if len(sides) < 2:
        raise ReadingError("not an equation: no '=' outside braces")
    declared = _declared(table) | set(holders.numbers)
    undeclared = sorted({str(s) for expr in sides for s in expr.free_symbols if s not in declared})
    error = next((str(d) for d in dimensions if isinstance(d, ValueError)), None)
    known = [d for d in dimensions if d is not None and not isinstance(d, ValueError)]
    if error is None and any(not same_dimension(known[0], d) for d in known[1:]):
        error = "the sides have different dimensions: " + _sides(known)
    if undeclared:
        error = None  # a dimension verdict over undeclared symbols would mean nothing
    return Reading(
        latex=latex,
        sides=tuple(sides),
        undeclared=tuple(undeclared),
        quantities=tuple(holders.quantities),
        numbers=dict(holders.numbers),
        dimension_error=error,
        dimension=name_of(known[0]) if known and error is None else None,
    )
