"""Ordered choice over tokens: a rule's parses at a position, best first, each end once.

ANTLR's ALL(*) prediction (LL mode) takes, at each decision, the lowest-numbered
alternative that still leads to a parse of the whole input; a loop or an optional part
prefers to go on. The parse it builds is therefore the first complete one in the
lexicographic order of the decisions, in the order they are taken. A rule at a position
yields its candidate parses in that order; of candidates that end at the same token only
the first can ever be chosen (what follows depends on the end alone), so later ones are
dropped, and each rule's candidates at each position are computed once, as asked for.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

from .lexer import Token

__all__ = ("Node", "Parses", "Rules", "Stream", "optional", "present", "repeated", "rule")

T = TypeVar("T")
R = TypeVar("R", bound="Rules")


@dataclass(frozen=True, slots=True)
class Node:
    """A rule's parse: its rule, its parts (rules and tokens), and its span of tokens."""

    rule: str
    parts: tuple[Node | Token, ...]
    start: int
    """Index of the first token."""
    stop: int
    """Index after the last token."""

    def child(self, rule: str) -> Node | None:
        """The first part that is a parse of ``rule`` (as ANTLR's ``ctx.rule()``)."""
        return next((p for p in self.parts if isinstance(p, Node) and p.rule == rule), None)

    def token(self, *types: str) -> Token | None:
        """The first part that is a token of one of ``types`` (as ``ctx.TYPE()``)."""
        return next((p for p in self.parts if isinstance(p, Token) and p.type in types), None)

    def depth(self) -> int:
        """How many parses deep the deepest part lies (1 for a parse of tokens only)."""
        deepest, stack = 0, [(self, 1)]
        while stack:
            node, depth = stack.pop()
            deepest = max(deepest, depth)
            stack.extend((p, depth + 1) for p in node.parts if isinstance(p, Node))
        return deepest


class Stream(Generic[T]):
    """Candidates ``(end, parse)`` in priority order, each end once, computed as needed.

    Several consumers may iterate one stream at once: each reads the candidates found so
    far and asks the source for more only past the end of them.
    """

    __slots__ = ("_ends", "_items", "_source")

    def __init__(self, source: Iterator[tuple[int, T]]) -> None:
        self._source: Iterator[tuple[int, T]] | None = source
        self._items: list[tuple[int, T]] = []
        self._ends: set[int] = set()

    def __iter__(self) -> Iterator[tuple[int, T]]:
        items = self._items
        k = 0
        while True:
            if k < len(items):
                yield items[k]
                k += 1
            elif self._source is None or not self._more(self._source):
                return

    def _more(self, source: Iterator[tuple[int, T]]) -> bool:
        for item in source:
            if item[0] not in self._ends:
                self._ends.add(item[0])
                self._items.append(item)
                return True
        self._source = None
        return False


def repeated(
    item: Callable[[int], Iterable[tuple[int, T]]], at: int
) -> Iterator[tuple[int, tuple[T, ...]]]:
    """``item*`` at ``at``: longest first, as ANTLR's greedy loop (going on is alternative 1).

    A depth-first walk: after every continuation from a position has been tried, stopping
    there is the next candidate. Each item takes at least one token, so a position reached
    again has had all its continuations tried already, and is skipped.
    """
    explored: set[int] = set()
    stack: list[tuple[int, Iterator[tuple[int, T]], tuple[T, ...]]] = [(at, iter(item(at)), ())]
    while stack:
        position, candidates, items = stack[-1]
        for end, found in candidates:
            if end not in explored:
                stack.append((end, iter(item(end)), (*items, found)))
                break
        else:
            stack.pop()
            explored.add(position)
            yield position, items


Parses = Iterable[tuple[int, Node]]


class Rules:
    """What every rule reads: the tokens, their types (and an end mark), the parses found."""

    def __init__(self, tokens: list[Token]) -> None:
        self.tokens = tokens
        self.types = [t.type for t in tokens] + ["EOF"]
        self._found: dict[tuple[str, int], Stream[Any]] = {}

    def memo(
        self, key: tuple[str, int], source: Callable[[int], Iterator[tuple[int, T]]]
    ) -> Stream[T]:
        """The stream of ``key`` (a rule and a position), made once from ``source(position)``."""
        stream = self._found.get(key)
        if stream is None:
            stream = self._found[key] = Stream(source(key[1]))
        return stream

    def optional_token(self, type: str, at: int) -> Iterator[tuple[int, Token | None]]:
        """``TYPE?``: with the token first, then without."""
        if self.types[at] == type:
            yield at + 1, self.tokens[at]
        yield at, None


def rule(
    first: frozenset[str],
) -> Callable[[Callable[[R, int], Iterator[tuple[int, Node]]]], Callable[[R, int], Parses]]:
    """A rule's parses at a position, computed once, and only where it can start: ``first``
    holds the types of token it can start with."""

    def memoised(
        method: Callable[[R, int], Iterator[tuple[int, Node]]],
    ) -> Callable[[R, int], Parses]:
        name = method.__name__

        def parses(self: R, at: int) -> Parses:
            if self.types[at] not in first:
                return ()
            return self.memo((name, at), lambda i: method(self, i))

        return parses

    return memoised


def optional(parses: Iterable[tuple[int, T]], at: int) -> Iterator[tuple[int, T | None]]:
    """``rule?``: with it first (ANTLR's greedy choice), then without."""
    yield from parses
    yield at, None


def present(*parts: Node | Token | None) -> tuple[Node | Token, ...]:
    """The parts that are there, in order."""
    return tuple(p for p in parts if p is not None)
