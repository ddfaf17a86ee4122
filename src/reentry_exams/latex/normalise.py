"""One side of an equation rewritten so that SymPy's LaTeX parser reads it without guessing.

Every declared symbol, differential, quantity and constant becomes a placeholder
``\\mathit{ZQ..}`` that the parser reads as one symbol; :mod:`.reading` maps the
placeholders back. See :mod:`.reading` for the list of normalisations and their order.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass, field
from itertools import product

import sympy as sp

from ..errors import NumberError, ReadingError, UnitError
from ..quantities.numbers import Number, scientific
from ..quantities.units import DIMENSIONLESS, Unit, parse_unit, unit_after_number
from .symbols import SymbolEntry, SymbolTable, differential
from .tokens import GREEK, latex_tokens

__all__ = ("Normaliser", "Placeholders", "Quantity")

_SPACING = re.compile(r"\\[,;!: ]|\\quad|\\qquad")
_TAG = re.compile(r"\\tag\s*\{[^{}]*\}")
#: A number over a number, ``1/2``: one fraction, as a reader takes ``1/2 \cos x``.
_NUMBER_FRACTION = re.compile(
    r"(?<![\w.}^_])(?<!\^\{)(\d+(?:\.\d+)?)\s*/\s*(\d+(?:\.\d+)?)(?![\w.])"
)
Tokens = list[tuple[str, int]]


@dataclass(frozen=True, slots=True)
class Quantity:
    """A number written with a unit inside an equation."""

    number: Number
    unit: Unit

    @property
    def si(self) -> sp.Expr:
        return self.number.rational() * self.unit.factor


@dataclass
class Placeholders:
    """What each placeholder of a line stands for, shared by the sides of one line."""

    values: dict[str, sp.Expr] = field(default_factory=dict)
    dimensions: dict[str, object] = field(default_factory=dict)
    raw_variables: dict[str, sp.Symbol] = field(default_factory=dict)
    quantities: list[Quantity] = field(default_factory=list)
    numbers: dict[sp.Symbol, Quantity] = field(default_factory=dict)

    def add(self, value: sp.Expr, dimension: object) -> str:
        name = "ZQ" + "".join(next(_names(len(self.values))))
        self.values[name] = value
        self.dimensions[name] = dimension
        return r"\mathit{" + name + "}"


def _names(start: int) -> Iterator[tuple[str, ...]]:
    # Placeholder letters avoid 'd' and 'e', which the parser's lexer treats specially.
    letters = "ABCFGHJKMNPRSTUVWXY"
    for index, combo in enumerate(product(letters, repeat=3)):
        if index >= start:
            yield combo


class Normaliser:
    """Turns one side of an equation into text the parser reads without guessing."""

    def __init__(self, table: SymbolTable, holders: Placeholders) -> None:
        self.table = table
        self.holders = holders
        self.deferred: list[tuple[str, str, str, str]] = []
        """Evaluation brackets: (placeholder, function, lower, upper), read after parsing."""

    def _group_end(self, tokens: Tokens, index: int) -> int:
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

    def _atom_end(self, tokens: Tokens, index: int) -> int | None:
        """End of the symbol starting at ``index`` (base and subscript), or None."""
        token = tokens[index][0]
        if not (len(token) == 1 and token.isalpha()) and token not in GREEK:
            return None
        end = index + 1
        if end < len(tokens) and tokens[end][0] == "_":
            end = self._group_end(tokens, end + 1)
        return end

    def _variable(self, tokens: Tokens, index: int) -> tuple[SymbolEntry, int]:
        end = self._atom_end(tokens, index)
        entry = self.table.lookup(_text(tokens, index, end)) if end else None
        if entry is None or end is None:
            raise ReadingError(f"'d' before {tokens[index][0]!r}, which is not a declared variable")
        if not entry.is_variable:
            raise ReadingError(
                f"'d' before the constant {entry.latex!r} (declare what it varies with)"
            )
        return entry, end

    def _derivative(self, tokens: Tokens, index: int) -> tuple[str, int] | None:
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

    def _number(self, latex: str, tokens: Tokens, index: int) -> tuple[str, int]:
        token, offset = tokens[index]
        after = offset + len(token)
        # 1.988 \times 10^{6}: one number, in powers of ten, its unit after the power.
        powered = scientific(token, latex[after:])
        if powered is not None:
            token, after = powered[0], after + powered[1]
        try:
            number = Number(token)
        except NumberError as error:
            raise ReadingError(str(error)) from error

        def whole(end: int) -> bool:
            before = latex[:offset].strip()
            return before in ("", "-", "+") and not latex[end:].strip()

        try:
            found = unit_after_number(
                latex, after, lambda name: self.table.lookup(name) is not None, whole
            )
            plain = powered is None and "." not in token and len(token.lstrip("0")) < 2
            if found is None and plain:
                return token, index + 1  # a digit of a formula (2 V^2): a quoted number has two
            unit = parse_unit(found[0]) if found else DIMENSIONLESS
        except UnitError as error:
            raise ReadingError(str(error)) from error
        quantity = Quantity(number, unit)
        end = index + 1
        if found:
            self.holders.quantities.append(quantity)
        while end < len(tokens) and tokens[end][1] < (found[1] if found else after):
            end += 1
        # Held as a symbol, so that SymPy cannot fold -2 * 0.9408 into one number.
        held = sp.Symbol(f"{number.text} {unit.text}".strip())
        self.holders.numbers[held] = quantity
        return self.holders.add(held, unit.dimension), end

    def _bracket(self, tokens: Tokens, index: int) -> tuple[str, int] | None:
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
        inner = _text(tokens, index + 2, close)
        lower = _text(tokens, after + 1, sub_end).strip().removeprefix("{").removesuffix("}")
        upper = _text(tokens, sub_end + 1, sup_end).strip().removeprefix("{").removesuffix("}")
        placeholder = self.holders.add(sp.Integer(0), None)
        self.deferred.append((placeholder[len(r"\mathit{") : -1], inner, lower, upper))
        return placeholder, sup_end

    def _differential(self, tokens: Tokens, index: int, integral_open: bool) -> tuple[str, int]:
        """``d`` before a declared variable: its differential, or an integral's variable."""
        entry, end = self._variable(tokens, index + 1)
        if not integral_open:
            return self.holders.add(differential(entry.symbol), entry.unit.dimension), end
        if end != index + 2:
            raise ReadingError(f"integration variable {entry.latex!r} has a subscript")
        raw = tokens[index + 1][0].lstrip("\\")
        self.holders.raw_variables[raw] = entry.symbol
        self.holders.dimensions[raw] = entry.unit.dimension
        return " d" + tokens[index + 1][0] + " ", end

    def _atom(self, tokens: Tokens, index: int, atom_end: int) -> str:
        """A declared symbol's placeholder; ``e`` the constant; an undeclared one left whole."""
        atom = self.table.lookup(_text(tokens, index, atom_end))
        if atom is not None:
            return self.holders.add(atom.symbol, atom.unit.dimension)
        if tokens[index][0] == "e" and atom_end == index + 1:
            return self.holders.add(sp.E, DIMENSIONLESS.dimension)
        # Undeclared: left whole for the parser, so the reading shows it.
        return _text(tokens, index, atom_end)

    def normalise(self, latex: str) -> str:
        latex = _SPACING.sub(" ", _TAG.sub("", latex))
        latex = _NUMBER_FRACTION.sub(r"\\frac{\1}{\2}", latex)
        latex = _plain_bars(latex)
        tokens = latex_tokens(latex)
        out: list[str] = []
        index = 0
        integral_open = False
        while index < len(tokens):
            token = tokens[index][0]
            found = None
            if token == r"\frac":
                found = self._derivative(tokens, index)
            elif token == r"\left":
                found = self._bracket(tokens, index)
            elif token[0].isdigit():
                found = self._number(latex, tokens, index)
            elif token == r"\pi":
                found = self.holders.add(sp.pi, DIMENSIONLESS.dimension), index + 1
            elif token == "d" and index + 1 < len(tokens) and self._atom_end(tokens, index + 1):
                found = self._differential(tokens, index, integral_open)
                integral_open = False
            elif (atom_end := self._atom_end(tokens, index)) is not None:
                found = self._atom(tokens, index, atom_end), atom_end
            if token == r"\int":
                integral_open = True
            if found is None:
                out.append(token)
                index += 1
            else:
                out.append(found[0])
                index = found[1]
        return "".join(out)


def _plain_bars(latex: str) -> str:
    """``\\left|x\\right|`` as ``|x|``: the same absolute value, only sized, which SymPy's
    grammar has no rule for (it drops the rest of the side). A ``\\right|`` that closes
    another ``\\left`` (the evaluation bar of ``\\left. F \\right|_a^b``) stays as written."""
    tokens = latex_tokens(latex)
    out: list[str] = []
    opened: list[bool] = []  # per \left not yet closed: whether it opened a bar
    index = 0
    while index < len(tokens):
        token = tokens[index][0]
        if token in (r"\left", r"\right"):
            after = index + 1
            while after < len(tokens) and tokens[after][0].isspace():
                after += 1
            bar = after < len(tokens) and tokens[after][0] == "|"
            if token == r"\left":
                opened.append(bar)
            elif opened:
                bar = opened.pop() and bar
            else:
                bar = False
            if bar:
                out.append("|")
                index = after + 1
                continue
        out.append(token)
        index += 1
    return "".join(out)


def _text(tokens: Tokens, start: int, end: int | None) -> str:
    return "".join(t for t, _ in tokens[start:end])
