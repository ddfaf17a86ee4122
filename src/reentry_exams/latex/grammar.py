"""The expression rules of SymPy's ``LaTeX.g4``, each an ordered choice (see :mod:`.choice`).

Each method is the rule of the same name, its alternatives in the grammar's order; the
operands (atoms, functions) are in :mod:`.operands`. The left-recursive rules are loops,
as ANTLR rewrites them: ``additive`` is ``mp ((ADD | SUB) mp)*``, to the left, and so are
``relation``, ``mp`` and ``exp``.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from itertools import chain

from .choice import Node, Parses, optional, present, repeated, rule
from .lexer import Token
from .operands import ATOM, FUNC, SIGNS, UNARY, Operands

__all__ = ("NoParse", "parse_tokens")


class NoParse(ValueError):
    """No parse of the grammar takes all the tokens."""


_PRODUCTS = frozenset({"MUL", "CMD_TIMES", "CMD_CDOT", "DIV", "CMD_DIV", "COLON"})
_RELATIONS = frozenset({"EQUAL", "LT", "LTE", "GT", "GTE", "NEQ"})
_OPEN = frozenset({"L_PAREN", "L_BRACKET", "L_BRACE", "L_BRACE_LITERAL"})
_NOFUNC = _OPEN | ATOM | {"BAR", "L_FLOOR", "L_CEIL"}
_COMP = _NOFUNC | FUNC
_ROUNDINGS = (("floor", "L_FLOOR", "R_FLOOR"), ("ceil", "L_CEIL", "R_CEIL"))


def parse_tokens(tokens: list[Token]) -> Node:
    """The parse ANTLR makes of ``tokens``: the first that takes them all (a ``relation``).

    ``bra`` and ``ket`` are not among the rules: tokens with an angle bracket, which only
    they take, are the caller's to refuse."""
    for end, node in _Grammar(tokens).relation(0):
        if end == len(tokens):
            return node
    raise NoParse("no parse takes every token")


class _Grammar(Operands):
    def _chain(
        self,
        rule: str,
        base: Parses,
        ops: frozenset[str],
        operand: Callable[[int], Parses],
        at: int,
    ) -> Iterator[tuple[int, Node]]:
        """``rule: rule OP rule | operand`` as ANTLR reads it: ``operand (OP operand)*``,
        to the left."""

        def item(i: int) -> Iterator[tuple[int, tuple[Token, Node]]]:
            if self.types[i] in ops:
                for end, right in operand(i + 1):
                    yield end, (self.tokens[i], Node(rule, (right,), i + 1, end))

        for end, first in base:
            for stop, pairs in self.memo((rule + "*", end), lambda i: repeated(item, i)):
                node = Node(rule, (first,), at, end)
                for op, right in pairs:
                    node = Node(rule, (node, op, right), at, right.stop)
                yield stop, node

    @rule(UNARY)
    def relation(self, at: int) -> Iterator[tuple[int, Node]]:
        return self._chain("relation", self.expr(at), _RELATIONS, self.expr, at)

    def expr(self, at: int) -> Parses:
        return self.additive(at)

    @rule(UNARY)
    def additive(self, at: int) -> Iterator[tuple[int, Node]]:
        return self._chain("additive", self.mp(at), SIGNS, self.mp, at)

    @rule(UNARY)
    def mp(self, at: int) -> Iterator[tuple[int, Node]]:
        return self._chain("mp", self.unary(at), _PRODUCTS, self.unary, at)

    @rule(UNARY)
    def mp_nofunc(self, at: int) -> Iterator[tuple[int, Node]]:
        return self._chain("mp_nofunc", self.unary_nofunc(at), _PRODUCTS, self.unary_nofunc, at)

    @rule(UNARY)
    def unary(self, at: int) -> Iterator[tuple[int, Node]]:
        return self._unary("unary", self.unary, self.postfix, at)

    @rule(UNARY)
    def unary_nofunc(self, at: int) -> Iterator[tuple[int, Node]]:
        return self._unary("unary_nofunc", self.unary_nofunc, self.postfix_nofunc, at)

    def _unary(
        self, rule: str, signed: Callable[[int], Parses], more: Callable[[int], Parses], at: int
    ) -> Iterator[tuple[int, Node]]:
        """``(ADD | SUB) unary | postfix+``, or for ``unary_nofunc``
        ``(ADD | SUB) unary_nofunc | postfix postfix_nofunc*``."""
        if self.types[at] in SIGNS:
            for end, inner in signed(at + 1):
                yield end, Node(rule, (self.tokens[at], inner), at, end)
        for end, first in self.postfix(at):
            for stop, others in self.memo((rule + "*", end), lambda i: repeated(more, i)):
                yield stop, Node(rule, (first, *others), at, stop)

    @rule(_COMP)
    def postfix(self, at: int) -> Iterator[tuple[int, Node]]:
        return self._postfix("postfix", self.exp(at), at)

    @rule(_NOFUNC)
    def postfix_nofunc(self, at: int) -> Iterator[tuple[int, Node]]:
        return self._postfix("postfix_nofunc", self.exp_nofunc(at), at)

    def _postfix(self, rule: str, base: Parses, at: int) -> Iterator[tuple[int, Node]]:
        for end, exp in base:
            for stop, found in self.memo(
                ("postfix_op*", end), lambda i: repeated(self.postfix_op, i)
            ):
                yield stop, Node(rule, (exp, *found), at, stop)

    def postfix_op(self, at: int) -> Iterator[tuple[int, Node | Token]]:
        if self.types[at] == "BANG":
            yield at + 1, self.tokens[at]
        yield from self.eval_at(at)

    @rule(frozenset({"BAR"}))
    def eval_at(self, at: int) -> Iterator[tuple[int, Node]]:
        """``BAR (eval_at_sup | eval_at_sub | eval_at_sup eval_at_sub)``."""
        sup, sub = self._evaluated("CARET", at + 1), self._evaluated("UNDERSCORE", at + 1)
        for end, high in chain(sup, sub):
            yield end, Node("eval_at", (high,), at, end)
        for end, high in self._evaluated("CARET", at + 1):
            for stop, low in self._evaluated("UNDERSCORE", end):
                yield stop, Node("eval_at", (high, low), at, stop)

    def _evaluated(self, mark: str, at: int) -> Iterator[tuple[int, Node]]:
        """``eval_at_sup: CARET L_BRACE (expr | equality) R_BRACE`` (or ``_sub``)."""
        rule = "eval_at_sup" if mark == "CARET" else "eval_at_sub"
        if self.types[at] == mark and self.types[at + 1] == "L_BRACE":
            for end, inner in chain(self.expr(at + 2), self.equality(at + 2)):
                if self.types[end] == "R_BRACE":
                    yield end + 1, Node(rule, (inner,), at, end + 1)

    @rule(UNARY)
    def equality(self, at: int) -> Iterator[tuple[int, Node]]:
        for end, left in self.expr(at):
            if self.types[end] == "EQUAL":
                for stop, right in self.expr(end + 1):
                    yield stop, Node("equality", (left, right), at, stop)

    @rule(_COMP)
    def exp(self, at: int) -> Iterator[tuple[int, Node]]:
        return self._exp("exp", self.comp(at), at)

    @rule(_NOFUNC)
    def exp_nofunc(self, at: int) -> Iterator[tuple[int, Node]]:
        return self._exp("exp_nofunc", self.comp_nofunc(at), at)

    def _exp(self, rule: str, base: Parses, at: int) -> Iterator[tuple[int, Node]]:
        """``exp CARET (atom | L_BRACE expr R_BRACE) subexpr? | comp``, as a loop."""

        def power(i: int) -> Iterator[tuple[int, tuple[int, Node, Node | None]]]:
            if self.types[i] == "CARET":
                for end, exponent in chain(self.atom(i + 1), self.braced(i + 1)):
                    for stop, sub in optional(self.subexpr(end), end):
                        yield stop, (stop, exponent, sub)

        for end, comp in base:
            for stop, found in self.memo((rule + "^*", end), lambda i: repeated(power, i)):
                node = Node(rule, (comp,), at, end)
                for until, exponent, sub in found:
                    node = Node(rule, present(node, exponent, sub), at, until)
                yield stop, node

    @rule(_COMP)
    def comp(self, at: int) -> Iterator[tuple[int, Node]]:
        for end, inner in chain(self.group(at), self.abs_group(at), self.func(at), self._rest(at)):
            yield end, Node("comp", (inner,), at, end)

    @rule(_NOFUNC)
    def comp_nofunc(self, at: int) -> Iterator[tuple[int, Node]]:
        for end, inner in chain(self.group(at), self.abs_group(at), self._rest(at)):
            yield end, Node("comp_nofunc", (inner,), at, end)

    def _rest(self, at: int) -> Iterator[tuple[int, Node]]:
        """``atom | floor | ceil``, the last alternatives of ``comp``."""
        yield from self.atom(at)
        for name, opening, closing in _ROUNDINGS:
            if self.types[at] == opening:
                for end, inner in self.expr(at + 1):
                    if self.types[end] == closing:
                        yield end + 1, Node(name, (inner,), at, end + 1)

    def group(self, at: int) -> Iterator[tuple[int, Node]]:
        if self.types[at] in _OPEN:
            for end, inner in self.braced(at, self.types[at]):
                yield end, Node("group", (inner,), at, end)

    def abs_group(self, at: int) -> Iterator[tuple[int, Node]]:
        if self.types[at] == "BAR":
            for end, inner in self.expr(at + 1):
                if self.types[end] == "BAR":
                    yield end + 1, Node("abs_group", (inner,), at, end + 1)
