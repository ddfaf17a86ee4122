"""The operand rules of SymPy's ``LaTeX.g4``: atoms (names, numbers, fractions) and functions.

Each method is the rule of the same name, its alternatives in the grammar's order (see
:mod:`.choice`); the expression rules they call are in :mod:`.grammar`. ``bra`` and ``ket``
are left out (see :func:`.grammar.parse_tokens`).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Iterator
from itertools import chain

from .choice import Node, Parses, Rules, optional, present, rule
from .lexer import FUNC_NORMAL, Token

__all__ = ("ATOM", "FUNC", "NORMAL", "SIGNS", "UNARY", "Operands")

NORMAL = FUNC_NORMAL
NAMES = frozenset({"LETTER", "SYMBOL"})
SIGNS = frozenset({"ADD", "SUB"})
_BINOMS = frozenset({"CMD_BINOM", "CMD_DBINOM", "CMD_TBINOM"})
_CLOSING = {"L_PAREN": "R_PAREN", "L_BRACKET": "R_BRACKET", "L_BRACE": "R_BRACE"}
_CLOSING["L_BRACE_LITERAL"] = "R_BRACE_LITERAL"
ATOM = NAMES | _BINOMS | {"DIGIT", "DIFFERENTIAL", "CMD_MATHIT", "CMD_FRAC"}
FUNC = NORMAL | NAMES | {"FUNC_INT", "FUNC_SQRT", "FUNC_OVERLINE", "FUNC_SUM", "FUNC_PROD"}
FUNC |= {"FUNC_LIM"}
UNARY = FUNC | ATOM | SIGNS | set(_CLOSING) | {"BAR", "L_FLOOR", "L_CEIL"}
Pair = tuple[int, tuple[Node, Node]]


class Operands(Rules, ABC):
    """The rules of atoms and functions, over the expression rules of a subclass."""

    @abstractmethod
    def expr(self, at: int) -> Parses: ...

    @abstractmethod
    def additive(self, at: int) -> Parses: ...

    @abstractmethod
    def mp(self, at: int) -> Parses: ...

    @abstractmethod
    def mp_nofunc(self, at: int) -> Parses: ...

    @abstractmethod
    def equality(self, at: int) -> Parses: ...

    def braced(self, at: int, opening: str = "L_BRACE") -> Iterator[tuple[int, Node]]:
        """``L_BRACE expr R_BRACE`` (or another pair of brackets): the parse of the expr."""
        if self.types[at] == opening:
            for end, inner in self.expr(at + 1):
                if self.types[end] == _CLOSING[opening]:
                    yield end + 1, inner

    def _pair(
        self, first: Callable[[int], Parses], then: Callable[[int], Parses], at: int
    ) -> Iterator[Pair]:
        for end, one in first(at):
            for stop, other in then(end):
                yield stop, (one, other)

    @rule(ATOM)
    def atom(self, at: int) -> Iterator[tuple[int, Node]]:
        kind, token = self.types[at], self.tokens[at]
        if kind in NAMES:
            for end, parts in self._decorations(at + 1):
                yield end, Node("atom", (token, *parts), at, end)
        elif kind == "DIFFERENTIAL":
            yield at + 1, Node("atom", (token,), at, at + 1)
        else:
            made = {"DIGIT": self.number, "CMD_MATHIT": self.mathit, "CMD_FRAC": self.frac}
            for end, inner in made.get(kind, self.binom)(at):
                yield end, Node("atom", (inner,), at, end)

    def _decorations(self, at: int) -> Iterator[tuple[int, tuple[Node | Token, ...]]]:
        """``(subexpr? SINGLE_QUOTES? | SINGLE_QUOTES? subexpr?)`` after a name."""
        for end, sub in optional(self.subexpr(at), at):
            for stop, quotes in self.optional_token("SINGLE_QUOTES", end):
                yield stop, present(sub, quotes)
        for end, quotes in self.optional_token("SINGLE_QUOTES", at):
            for stop, sub in optional(self.subexpr(end), end):
                yield stop, present(quotes, sub)

    def number(self, at: int) -> Iterator[tuple[int, Node]]:
        """``DIGIT+ (',' DIGIT DIGIT DIGIT)* ('.' DIGIT+)?``, each loop longest first."""
        digits = at
        while self.types[digits] == "DIGIT":
            digits += 1
        for whole in range(digits, at, -1):
            groups = [whole]
            while self.types[groups[-1]] == "','" and all(
                self.types[groups[-1] + k] == "DIGIT" for k in (1, 2, 3)
            ):
                groups.append(groups[-1] + 4)
            for grouped in reversed(groups):
                for stop in self._decimals(grouped):
                    yield stop, Node("number", tuple(self.tokens[at:stop]), at, stop)

    def _decimals(self, at: int) -> Iterator[int]:
        if self.types[at] == "'.'" and self.types[at + 1] == "DIGIT":
            last = at + 1
            while self.types[last + 1] == "DIGIT":
                last += 1
            yield from range(last + 1, at + 1, -1)
        yield at

    def mathit(self, at: int) -> Iterator[tuple[int, Node]]:
        """``CMD_MATHIT L_BRACE LETTER* R_BRACE``: its parts are the letters."""
        if self.types[at + 1] == "L_BRACE":
            end = at + 2
            while self.types[end] == "LETTER":
                end += 1
            if self.types[end] == "R_BRACE":
                yield end + 1, Node("mathit", tuple(self.tokens[at + 2 : end]), at, end + 1)

    @rule(frozenset({"CMD_FRAC"}))
    def frac(self, at: int) -> Iterator[tuple[int, Node]]:
        """``CMD_FRAC (DIGIT | L_BRACE expr R_BRACE) (DIGIT | L_BRACE expr R_BRACE)``."""
        for end, upper in self._digit_or_braced(at + 1):
            for stop, lower in self._digit_or_braced(end):
                yield stop, Node("frac", (self.tokens[at], upper, lower), at, stop)

    def _digit_or_braced(self, at: int) -> Iterator[tuple[int, Node | Token]]:
        if self.types[at] == "DIGIT":
            yield at + 1, self.tokens[at]
        yield from self.braced(at)

    def binom(self, at: int) -> Iterator[tuple[int, Node]]:
        for stop, (n, k) in self._pair(self.braced, self.braced, at + 1):
            yield stop, Node("binom", (n, k), at, stop)

    @rule(FUNC)
    def func(self, at: int) -> Iterator[tuple[int, Node]]:
        kind, token = self.types[at], self.tokens[at]
        found: Iterator[tuple[int, tuple[Node | Token, ...]]]
        if kind in NORMAL:
            found = self._normal(at + 1)
        elif kind in NAMES:
            found = self._called(at + 1)
        elif kind == "FUNC_INT":
            found = self._integral(at + 1)
        elif kind == "FUNC_SQRT":  # (L_BRACKET root=expr R_BRACKET)? L_BRACE base=expr R_BRACE
            found = (
                (stop, present(base, root and Node("root", (root,), root.start, root.stop)))
                for end, root in optional(self.braced(at + 1, "L_BRACKET"), at + 1)
                for stop, base in self.braced(end)
            )
        elif kind == "FUNC_OVERLINE":
            found = ((stop, (base,)) for stop, base in self.braced(at + 1))
        elif kind == "FUNC_LIM":  # FUNC_LIM limit_sub mp
            found = ((stop, pair) for stop, pair in self._pair(self._limit_sub, self.mp, at + 1))
        else:  # (FUNC_SUM | FUNC_PROD) (subeq supexpr | supexpr subeq) mp
            scripts = chain(
                self._pair(self._subeq, self.supexpr, at + 1),
                self._pair(self.supexpr, self._subeq, at + 1),
            )
            found = ((stop, (*s, body)) for end, s in scripts for stop, body in self.mp(end))
        for stop, parts in found:
            yield stop, Node("func", (token, *parts), at, stop)

    def _normal(self, at: int) -> Iterator[tuple[int, tuple[Node | Token, ...]]]:
        """After a ``func_normal``: ``(subexpr? supexpr? | supexpr? subexpr?)`` then
        ``(L_PAREN func_arg R_PAREN | func_arg_noparens)``."""
        scripts = chain(
            ((stop, present(a, b)) for end, a in optional(self.subexpr(at), at)
             for stop, b in optional(self.supexpr(end), end)),
            ((stop, present(a, b)) for end, a in optional(self.supexpr(at), at)
             for stop, b in optional(self.subexpr(end), end)),
        )  # fmt: skip
        for end, parts in scripts:
            if self.types[end] == "L_PAREN":
                for close, argument in self.func_arg(end + 1):
                    if self.types[close] == "R_PAREN":
                        yield close + 1, (*parts, argument)
            for stop, body in self.mp_nofunc(end):
                yield stop, (*parts, Node("func_arg_noparens", (body,), end, stop))

    def _called(self, at: int) -> Iterator[tuple[int, tuple[Node | Token, ...]]]:
        """After a name: ``(subexpr? SINGLE_QUOTES? | SINGLE_QUOTES? subexpr?)``
        ``L_PAREN args R_PAREN``."""
        for end, parts in self._decorations(at):
            if self.types[end] == "L_PAREN":
                for close, args in self.args(end + 1):
                    if self.types[close] == "R_PAREN":
                        yield close + 1, (*parts, args)

    def _integral(self, at: int) -> Iterator[tuple[int, tuple[Node | Token, ...]]]:
        """``(subexpr supexpr | supexpr subexpr)? (additive? DIFFERENTIAL | frac | additive)``."""
        limits: Iterator[tuple[int, tuple[Node, ...]]] = chain(
            self._pair(self.subexpr, self.supexpr, at),
            self._pair(self.supexpr, self.subexpr, at),
            [(at, ())],
        )
        for end, bounds in limits:
            for add, integrand in optional(self.additive(end), end):
                if self.types[add] == "DIFFERENTIAL":
                    yield add + 1, (*bounds, *present(integrand, self.tokens[add]))
            for stop, body in chain(self.frac(end), self.additive(end)):
                yield stop, (*bounds, body)

    @rule(UNARY)
    def func_arg(self, at: int) -> Iterator[tuple[int, Node]]:
        """``expr | (expr ',' func_arg)``."""
        for end, first in self.expr(at):
            yield end, Node("func_arg", (first,), at, end)
        for end, first in self.expr(at):
            if self.types[end] == "','":
                for stop, rest in self.func_arg(end + 1):
                    yield stop, Node("func_arg", (first, rest), at, stop)

    @rule(UNARY)
    def args(self, at: int) -> Iterator[tuple[int, Node]]:
        """``(expr ',' args) | expr``."""
        for end, first in self.expr(at):
            if self.types[end] == "','":
                for stop, rest in self.args(end + 1):
                    yield stop, Node("args", (first, rest), at, stop)
        for end, first in self.expr(at):
            yield end, Node("args", (first,), at, end)

    def _limit_sub(self, at: int) -> Iterator[tuple[int, Node]]:
        """``UNDERSCORE L_BRACE (LETTER | SYMBOL) LIM_APPROACH_SYM expr
        (CARET ((L_BRACE (ADD | SUB) R_BRACE) | ADD | SUB))? R_BRACE``."""
        types = self.types
        opening = ("UNDERSCORE", "L_BRACE")
        if types[at : at + 2] != list(opening) or types[at + 2] not in NAMES:
            return
        if types[at + 3] != "LIM_APPROACH_SYM":
            return
        for end, approach in self.expr(at + 4):
            directions: list[tuple[int, Token]] = []
            if types[end] == "CARET":
                braced = types[end + 1] == "L_BRACE" and types[end + 3] == "R_BRACE"
                if braced and types[end + 2] in SIGNS:
                    directions.append((end + 4, self.tokens[end + 2]))
                if types[end + 1] in SIGNS:
                    directions.append((end + 2, self.tokens[end + 1]))
            for stop, direction in optional(directions, end):
                if types[stop] == "R_BRACE":
                    parts = present(self.tokens[at + 2], approach, direction)
                    yield stop + 1, Node("limit_sub", parts, at, stop + 1)

    @rule(frozenset({"UNDERSCORE"}))
    def subexpr(self, at: int) -> Iterator[tuple[int, Node]]:
        """``UNDERSCORE (atom | L_BRACE expr R_BRACE)``."""
        for end, inner in chain(self.atom(at + 1), self.braced(at + 1)):
            yield end, Node("subexpr", (inner,), at, end)

    @rule(frozenset({"CARET"}))
    def supexpr(self, at: int) -> Iterator[tuple[int, Node]]:
        """``CARET (atom | L_BRACE expr R_BRACE)``."""
        for end, inner in chain(self.atom(at + 1), self.braced(at + 1)):
            yield end, Node("supexpr", (inner,), at, end)

    def _subeq(self, at: int) -> Iterator[tuple[int, Node]]:
        """``UNDERSCORE L_BRACE equality R_BRACE``."""
        if self.types[at] == "UNDERSCORE" and self.types[at + 1] == "L_BRACE":
            for end, equality in self.equality(at + 2):
                if self.types[end] == "R_BRACE":
                    yield end + 1, Node("subeq", (equality,), at, end + 1)
