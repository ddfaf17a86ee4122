"""Read a document's LaTeX with SymPy's LaTeX parser, after a fixed list of normalisations.

SymPy's ANTLR parser misreads much of what students write, silently: ``S_{ref}``
becomes ``S_{r*e*f}``, ``g(1-x)`` a function call, ``\\frac{dV}{dt}`` the derivative
of a constant, ``\\pi`` a symbol, an evaluation bracket loses its limits. So the
parser never sees a document's symbols. Before parsing, and only in this order:

1. ``\\tag{...}`` and spacing commands (``\\,`` ``\\;`` ``\\!``) are stripped;
2. a chain ``a = b = c`` is split into its sides, each read on its own;
3. ``\\frac{dX}{dY}`` (or with ``\\partial``) of declared variables becomes dX/dY,
   ``d`` before a declared variable its differential dX, except the differential
   that closes an integral, which the parser needs;
4. every declared symbol becomes a placeholder ``\\mathit{ZQ..}`` the parser reads as
   one symbol, mapped back afterwards; an undeclared symbol is left alone, so it
   shows up in the reading under the parser's own name;
5. a number followed by a unit (``6157m/s``, ``0.262rad``, ``15^o``) becomes a
   quantity, a decimal number its exact rational, ``\\pi`` and a lone ``e`` the
   constants;
6. an evaluation bracket ``\\left[F\\right]_{a}^{b}`` becomes F(b) - F(a), F read
   on its own, in the one declared variable it holds.

After parsing, every placeholder must be in the result (else the parser dropped
input) and the text may not end on an operator (the parser drops a trailing ``-``).
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, field
from itertools import product

import sympy as sp
from sympy.parsing.latex import LaTeXParsingError, parse_latex
from sympy.physics.units import Dimension

from .errors import ReadingError
from .numbers import Number
from .symbols import FORBIDDEN, SymbolEntry, SymbolTable, canonical, differential, latex_tokens
from .units import DIMENSIONLESS, Unit, UnitError, parse_unit, same_dimension

__all__ = ("Quantity", "Reading", "read_equation", "read_expression", "split_chain")

_GREEK = frozenset(
    [
        r"\alpha",
        r"\beta",
        r"\gamma",
        r"\delta",
        r"\epsilon",
        r"\varepsilon",
        r"\zeta",
        r"\eta",
        r"\theta",
        r"\vartheta",
        r"\iota",
        r"\kappa",
        r"\lambda",
        r"\mu",
        r"\nu",
        r"\xi",
        r"\pi",
        r"\rho",
        r"\varrho",
        r"\sigma",
        r"\tau",
        r"\upsilon",
        r"\phi",
        r"\varphi",
        r"\chi",
        r"\psi",
        r"\omega",
        r"\Gamma",
        r"\Delta",
        r"\Theta",
        r"\Lambda",
        r"\Xi",
        r"\Pi",
        r"\Sigma",
        r"\Upsilon",
        r"\Phi",
        r"\Psi",
        r"\Omega",
    ]
)
_UNIT_AFTER_NUMBER = re.compile(
    r"\s*(?:\\text\{\s*(?P<text>[A-Za-z/^0-9*]+)\s*\}"
    r"|(?P<deg>\^\s*o(?![A-Za-z])|\^\s*\{\s*\\circ\s*\}|\^\s*\\circ(?![A-Za-z]))"
    r"|(?P<plain>(?:km|kg|m|s|rad)(?:\^\{?-?\d\}?)?(?:/(?:km|kg|m|s|rad)(?:\^\{?-?\d\}?)?)*)"
    r"(?![A-Za-z\\]))"
)
_SPACING = re.compile(r"\\[,;!: ]|\\quad|\\qquad")
_TAG = re.compile(r"\\tag\s*\{[^{}]*\}")
_TRAILING_OPERATOR = re.compile(r"(?:[-+*/=]|\\cdot|\\times)\s*$")


@dataclass(frozen=True, slots=True)
class Quantity:
    """A number written with a unit inside an equation."""

    number: Number
    unit: Unit

    @property
    def si(self) -> sp.Expr:
        return self.number.rational() * self.unit.factor


@dataclass(frozen=True, slots=True)
class Reading:
    """What the parser made of one equation line (or one expression)."""

    latex: str
    """The line as the document wrote it."""
    normalised: tuple[str, ...]
    """Each side as handed to the parser, placeholders and all."""
    sides: tuple[sp.Expr, ...]
    """Each side of the chain, as SymPy expressions over the declared symbols."""
    undeclared: tuple[str, ...]
    """Symbols the parser produced that the table does not declare (misreads show here)."""
    quantities: tuple[Quantity, ...]
    dimensions: tuple[sp.Expr | None, ...] = field(default=())
    """The dimension of each side; None where the units are inconsistent."""
    dimension_error: str | None = None
    numbers: dict[sp.Symbol, sp.Expr] = field(default_factory=dict)
    """Each decimal or quantity of the line, held as a symbol named by its text: its SI value."""

    def pairs(self) -> list[tuple[sp.Expr, sp.Expr]]:
        """The equations of the chain: (a, b), (b, c), ..., numbers in place."""
        return [(a.xreplace(self.numbers), b.xreplace(self.numbers)) for a, b in self.held_pairs()]

    def held_pairs(self) -> list[tuple[sp.Expr, sp.Expr]]:
        """The equations of the chain with each written number still a symbol of its own."""
        return list(zip(self.sides, self.sides[1:], strict=False))


@dataclass
class _Placeholders:
    values: dict[str, sp.Expr] = field(default_factory=dict)
    dimensions: dict[str, object] = field(default_factory=dict)
    raw_variables: dict[str, sp.Symbol] = field(default_factory=dict)
    quantities: list[Quantity] = field(default_factory=list)
    numbers: dict[sp.Symbol, sp.Expr] = field(default_factory=dict)

    def add(self, value: sp.Expr, dimension: object) -> str:
        name = "ZQ" + "".join(next(_names(len(self.values))))
        self.values[name] = value
        self.dimensions[name] = dimension
        return r"\mathit{" + name + "}"


def _names(start: int):  # type: ignore[no-untyped-def]
    # Placeholder letters avoid 'd' and 'e', which the parser's lexer treats specially.
    letters = "ABCFGHJKMNPRSTUVWXY"
    for index, combo in enumerate(product(letters, repeat=3)):
        if index >= start:
            yield combo


def split_chain(latex: str) -> list[str]:
    """Split ``a = b = c`` at the ``=`` signs outside braces and ``\\left ... \\right``."""
    sides, depth, start = [], 0, 0
    for token, offset in latex_tokens(latex):
        if token in ("{", r"\left"):
            depth += 1
        elif token in ("}", r"\right"):
            depth -= 1
        elif token == "=" and depth == 0:
            sides.append(latex[start:offset])
            start = offset + 1
    sides.append(latex[start:])
    return sides


class _Normaliser:
    """Turns one side of an equation into text the parser reads without guessing."""

    def __init__(self, table: SymbolTable, holders: _Placeholders) -> None:
        self.table = table
        self.holders = holders
        self.deferred: list[tuple[str, str, str, str]] = []

    def _group_end(self, tokens: list[tuple[str, int]], index: int) -> int:
        """Index after the group starting at ``index`` (a brace group or one token)."""
        while index < len(tokens) and tokens[index][0].isspace():
            index += 1
        if index >= len(tokens):
            raise ReadingError("a subscript or group is cut off at the end")
        if tokens[index][0] != "{":
            return index + 1
        depth = 0
        for position in range(index, len(tokens)):
            depth += {"{": 1, "}": -1}.get(tokens[position][0], 0)
            if depth == 0:
                return position + 1
        raise ReadingError("unbalanced braces")

    def _atom_end(self, tokens: list[tuple[str, int]], index: int) -> int | None:
        """End of the symbol starting at ``index`` (base and subscript), or None."""
        token = tokens[index][0]
        if not (len(token) == 1 and token.isalpha()) and token not in _GREEK:
            return None
        end = index + 1
        if end < len(tokens) and tokens[end][0] == "_":
            end = self._group_end(tokens, end + 1)
        return end

    def _entry(self, text: str) -> SymbolEntry | None:
        return self.table.lookup(text)

    def _variable(self, tokens: list[tuple[str, int]], index: int) -> tuple[SymbolEntry, int]:
        end = self._atom_end(tokens, index)
        entry = self._entry(self._text(tokens, index, end)) if end else None
        if entry is None or end is None:
            raise ReadingError(f"'d' before {tokens[index][0]!r}, which is not a declared variable")
        if not entry.is_variable:
            raise ReadingError(
                f"'d' before the constant {entry.latex!r} (declare what it varies with)"
            )
        return entry, end

    @staticmethod
    def _text(tokens: list[tuple[str, int]], start: int, end: int | None) -> str:
        return "".join(t for t, _ in tokens[start:end])

    def _derivative(self, tokens: list[tuple[str, int]], index: int) -> tuple[str, int] | None:
        r"""``\frac{dX}{dY}`` at ``index`` -> (placeholder, end), else None."""
        parts: list[SymbolEntry] = []
        position = index + 1
        for _ in range(2):
            significant = [i for i in range(position, len(tokens)) if not tokens[i][0].isspace()]
            if len(significant) < 3 or tokens[significant[0]][0] != "{":
                return None
            if tokens[significant[1]][0] not in ("d", r"\partial"):
                return None
            body = significant[2]
            end = self._atom_end(tokens, body)
            if end is None:
                return None
            closing = end
            while closing < len(tokens) and tokens[closing][0].isspace():
                closing += 1
            if closing >= len(tokens) or tokens[closing][0] != "}":
                return None
            entry, _ = self._variable(tokens, body)
            parts.append(entry)
            position = closing + 1
        ratio = differential(parts[0].symbol) / differential(parts[1].symbol)
        dimension = parts[0].unit.dimension / parts[1].unit.dimension
        return self.holders.add(ratio, dimension), position

    def _number(self, latex: str, tokens: list[tuple[str, int]], index: int) -> tuple[str, int]:
        token, offset = tokens[index]
        number = Number(token)
        match = _UNIT_AFTER_NUMBER.match(latex, offset + len(token))
        unit_text = None
        if match:
            unit_text = "deg" if match["deg"] else (match["text"] or match["plain"])
            unit_text = re.sub(r"\^\{(-?\d)\}", r"^\1", unit_text)
        if unit_text is None and "." not in token:
            return token, index + 1
        try:
            unit = parse_unit(unit_text) if unit_text else DIMENSIONLESS
        except UnitError as error:
            raise ReadingError(str(error)) from error
        quantity = Quantity(number, unit)
        if unit_text:
            self.holders.quantities.append(quantity)
        end = index + 1
        if match and unit_text:
            while end < len(tokens) and tokens[end][1] < match.end():
                end += 1
        # Held as a symbol, so that SymPy cannot fold -2 * 0.9408 into one number.
        held = sp.Symbol(f"{number.text} {unit.text}".strip())
        self.holders.numbers[held] = quantity.si
        return self.holders.add(held, unit.dimension), end

    def _bracket(self, tokens: list[tuple[str, int]], index: int) -> tuple[str, int] | None:
        r"""``\left[ F \right]_{a}^{b}`` at ``index`` -> (placeholder, end), else None."""
        if tokens[index][0] != r"\left" or index + 1 >= len(tokens) or tokens[index + 1][0] != "[":
            return None
        depth = 0
        for close in range(index, len(tokens) - 1):
            depth += {r"\left": 1, r"\right": -1}.get(tokens[close][0], 0)
            if depth == 0 and tokens[close + 1][0] == "]":
                break
        else:
            raise ReadingError(r"\left[ without its \right]")
        after = close + 2
        while after < len(tokens) and tokens[after][0].isspace():
            after += 1
        if after >= len(tokens) or tokens[after][0] != "_":
            return None
        sub_end = self._group_end(tokens, after + 1)
        if sub_end >= len(tokens) or tokens[sub_end][0] != "^":
            raise ReadingError("an evaluation bracket needs both limits, _{a}^{b}")
        sup_end = self._group_end(tokens, sub_end + 1)
        inner = self._text(tokens, index + 2, close)
        lower = self._text(tokens, after + 1, sub_end).strip().removeprefix("{").removesuffix("}")
        upper = self._text(tokens, sub_end + 1, sup_end).strip().removeprefix("{").removesuffix("}")
        text = self.holders.add(sp.Integer(0), None)
        self.deferred.append((text[len(r"\mathit{") : -1], inner, lower, upper))
        return text, sup_end

    def normalise(self, latex: str) -> str:
        latex = _SPACING.sub(" ", _TAG.sub("", latex))
        tokens = latex_tokens(latex)
        out: list[str] = []
        index = 0
        integral_open = False
        while index < len(tokens):
            token = tokens[index][0]
            if token == r"\frac" and (found := self._derivative(tokens, index)):
                out.append(found[0])
                index = found[1]
                continue
            if token == r"\left" and (found := self._bracket(tokens, index)):
                out.append(found[0])
                index = found[1]
                continue
            if token == r"\int":
                integral_open = True
            if token[0].isdigit():
                text, index = self._number(latex, tokens, index)
                out.append(text)
                continue
            if token == r"\pi":
                out.append(self.holders.add(sp.pi, DIMENSIONLESS.dimension))
                index += 1
                continue
            if token == "d" and index + 1 < len(tokens) and self._atom_end(tokens, index + 1):
                entry, end = self._variable(tokens, index + 1)
                if integral_open:
                    if end != index + 2:
                        raise ReadingError(f"integration variable {entry.latex!r} has a subscript")
                    raw = tokens[index + 1][0].lstrip("\\")
                    self.holders.raw_variables[raw] = entry.symbol
                    self.holders.dimensions[raw] = entry.unit.dimension
                    out.append(" d" + tokens[index + 1][0] + " ")
                    integral_open = False
                else:
                    out.append(self.holders.add(differential(entry.symbol), entry.unit.dimension))
                index = end
                continue
            atom_end = self._atom_end(tokens, index)
            if atom_end is not None:
                atom = self._entry(self._text(tokens, index, atom_end))
                if atom is not None:
                    out.append(self.holders.add(atom.symbol, atom.unit.dimension))
                    index = atom_end
                    continue
                if token == "e" and atom_end == index + 1:
                    out.append(self.holders.add(sp.E, DIMENSIONLESS.dimension))
                    index = atom_end
                    continue
                # Undeclared: left whole for the parser, so the reading shows it.
                out.append(self._text(tokens, index, atom_end))
                index = atom_end
                continue
            out.append(token)
            index += 1
        return "".join(out)


def _agree(a: object, b: object) -> bool:
    """Whether two dimensions agree; None (zero, a bare number) agrees with any."""
    return a is None or b is None or same_dimension(a, b)


def _dimension(
    expr: sp.Expr, dims: dict[sp.Symbol, object], show: Callable[[sp.Expr], object]
) -> object:
    """Dimension of ``expr`` given the dimension of each symbol; raises ValueError on a clash.

    Zero has every dimension, so it is returned as None, which agrees with any.
    """
    one = Dimension(1)
    if expr.is_zero:
        return None
    if expr.is_Symbol:
        if expr not in dims or dims[expr] is None:
            return one
        return dims[expr]
    if expr.is_Number or expr in (sp.pi, sp.E):
        return one
    if expr.is_Add:
        first = _dimension(expr.args[0], dims, show)
        for term in expr.args[1:]:
            other = _dimension(term, dims, show)
            if not _agree(first, other):
                raise ValueError(f"adds {_name(first)} to {_name(other)} in {show(expr)}")
            first = other if first is None else first
        return first
    if expr.is_Mul:
        total = one
        for factor in expr.args:
            dimension = _dimension(factor, dims, show)
            if dimension is None:
                return None
            total = total * dimension
        return total
    if expr.is_Pow:
        base, exponent = expr.args
        if not _agree(_dimension(exponent, dims, show), one):
            raise ValueError(f"the exponent of {show(expr)} has a dimension")
        base_dim = _dimension(base, dims, show)
        if base_dim is None or same_dimension(base_dim, one):
            return base_dim
        if not exponent.is_Rational:
            raise ValueError(f"{show(expr)} raises a dimensioned base to a symbol")
        return base_dim**exponent
    if isinstance(expr, sp.Integral):
        total = _dimension(expr.function, dims, show)
        for limits in expr.limits:
            variable_dim = _dimension(limits[0], dims, show)
            for bound in limits[1:]:
                if not _agree(_dimension(bound, dims, show), variable_dim):
                    raise ValueError(f"a limit of {show(limits[0])} has another dimension")
            if total is None or variable_dim is None:
                return None
            total = total * variable_dim  # type: ignore[operator]
        return total
    if isinstance(expr, sp.Function):
        for argument in expr.args:
            if not _agree(_dimension(argument, dims, show), one):
                raise ValueError(f"{expr.func} of {show(argument)}, which has a dimension")
        return one
    raise ValueError(f"cannot tell the dimension of {show(expr)}")


def _name(dimension: object) -> str:
    return "a pure number" if dimension is None else str(dimension).removeprefix("Dimension")


def _parse(text: str) -> sp.Expr:
    if _TRAILING_OPERATOR.search(text):
        raise ReadingError(f"ends on an operator, which the parser would drop: {text.strip()!r}")
    if not text.strip():
        raise ReadingError("an empty side")
    try:
        return parse_latex(text, backend="antlr")
    except LaTeXParsingError as error:
        raise ReadingError(str(error).splitlines()[0]) from error


def _read_side(
    latex: str, table: SymbolTable, holders: _Placeholders
) -> tuple[str, sp.Expr, object]:
    normaliser = _Normaliser(table, holders)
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
        holders.dimensions[name] = _dimension(function, _declared_dims(table), str)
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
            dimension = _dimension(parsed, _dims(holders, parsed), lambda e: e.xreplace(mapping))
        except ValueError as error:
            dimension = error
    return text, expr, dimension


def _declared_dims(table: SymbolTable) -> dict[sp.Symbol, object]:
    return {e.symbol: e.unit.dimension for e in table.entries}


def _dims(holders: _Placeholders, expr: sp.Expr) -> dict[sp.Symbol, object]:
    dims: dict[sp.Symbol, object] = {sp.Symbol(n): d for n, d in holders.dimensions.items()}
    for symbol in expr.free_symbols:
        if symbol not in dims:
            dims[symbol] = None
    return dims


def read_expression(
    latex: str, table: SymbolTable, holders: _Placeholders | None = None
) -> sp.Expr:
    """Read one expression (no ``=``) over the declared symbols."""
    holders = holders if holders is not None else _Placeholders()
    return _read_side(latex, table, holders)[1]


def read_equation(latex: str, table: SymbolTable) -> Reading:
    """Read one line of a displayed equation, chain and all."""
    holders = _Placeholders()
    texts, sides, dimensions = [], [], []
    for side in split_chain(latex):
        text, expr, dimension = _read_side(side, table, holders)
        texts.append(text)
        sides.append(expr)
        dimensions.append(dimension)
    if len(sides) < 2:
        raise ReadingError("not an equation: no '=' outside braces")
    declared = {e.symbol for e in table.entries} | {differential(e.symbol) for e in table.entries}
    declared |= set(holders.numbers)
    undeclared = sorted({str(s) for expr in sides for s in expr.free_symbols if s not in declared})
    error = next((str(d) for d in dimensions if isinstance(d, ValueError)), None)
    known = [d for d in dimensions if d is not None and not isinstance(d, ValueError)]
    if error is None and any(not same_dimension(known[0], d) for d in known[1:]):
        error = "the sides have different dimensions: " + ", ".join(_name(d) for d in known)
    if undeclared:
        error = None  # a dimension verdict over undeclared symbols would mean nothing
    return Reading(
        latex=latex,
        normalised=tuple(texts),
        sides=tuple(sides),
        undeclared=tuple(undeclared),
        quantities=tuple(holders.quantities),
        numbers=dict(holders.numbers),
        dimensions=tuple(None if isinstance(d, ValueError) else d for d in dimensions),
        dimension_error=error,
    )


def canonical_latex(latex: str) -> str:
    """The symbol-table key of ``latex`` (re-exported for the document reader)."""
    return canonical(latex)


def forbidden(latex: str) -> bool:
    """Whether ``latex`` names a parser artefact that a table may not declare."""
    return latex.strip().lstrip("\\") in FORBIDDEN
