"""Edits of one line of TeX: a sign flipped, a symbol swapped, the form of a term changed."""

from __future__ import annotations

from collections.abc import Iterator

from reentry_exams.latex.symbols import SymbolTable
from reentry_exams.latex.tokens import GREEK, canonical, latex_tokens, split_chain

__all__ = ("checked_pairs", "forms", "signs", "swaps")

#: Bindings that leave an equation's algebra unchecked.
ALGEBRA_UNCHECKED = ("unchecked", "input ")


def _atoms(latex: str, table: SymbolTable) -> Iterator[tuple[int, int, str]]:
    """(start, end, canonical) of each declared symbol written in ``latex`` (character offsets)."""
    tokens = latex_tokens(latex)
    index = 0
    while index < len(tokens):
        token, start = tokens[index]
        if (len(token) == 1 and token.isalpha()) or token in GREEK:
            end = index + 1
            if end < len(tokens) and tokens[end][0] == "_":
                end += 1
                if end < len(tokens) and tokens[end][0] == "{":
                    depth = 0
                    while end < len(tokens):
                        depth += {"{": 1, "}": -1}.get(tokens[end][0], 0)
                        end += 1
                        if depth == 0:
                            break
                else:
                    end += 1
            stop = tokens[end - 1][1] + len(tokens[end - 1][0])
            entry = table.lookup(latex[start:stop])
            if entry is not None:
                yield start, stop, canonical(entry.latex)
            index = end
            continue
        index += 1


def signs(latex: str) -> Iterator[str]:
    for token, offset in latex_tokens(latex):
        if token in "+-":
            yield latex[:offset] + ("-" if token == "+" else "+") + latex[offset + 1 :]


def swaps(latex: str, table: SymbolTable) -> Iterator[str]:
    """Each declared symbol replaced by another, of the same dimension where there is one."""
    entries = table.entries
    for start, stop, key in _atoms(latex, table):
        own = next(e for e in entries if canonical(e.latex) == key)
        alike = [e for e in entries if e.unit.dimension == own.unit.dimension and e is not own]
        others = alike or [e for e in entries if e is not own]
        if others:
            swap = others[(entries.index(own)) % len(others)]
            yield latex[:start] + swap.latex + latex[stop:]


def forms(latex: str, table: SymbolTable) -> Iterator[str]:
    tokens = latex_tokens(latex)
    for index, (token, offset) in enumerate(tokens):
        after = tokens[index + 1] if index + 1 < len(tokens) else None
        if token == "^" and after is not None and after[0].isdigit():
            yield latex[: after[1]] + str(int(after[0]) + 1) + latex[after[1] + len(after[0]) :]
        if token == "2" and after is not None and (after[0].isalpha() or after[0] in GREEK):
            yield latex[:offset] + latex[offset + 1 :]  # a factor 2 dropped
        if token == r"\frac":
            groups = _groups(latex, offset + len(token))
            if groups is not None:
                (a, b), (c, d) = groups
                yield latex[:a] + latex[c:d] + latex[b:c] + latex[a:b] + latex[d:]
    for start, _, _ in list(_atoms(latex, table))[:2]:
        yield latex[:start] + "2 " + latex[start:]  # a factor 2 added


def _groups(latex: str, at: int) -> tuple[tuple[int, int], tuple[int, int]] | None:
    """The two brace groups of a ``\\frac`` starting at ``at``: ((start, end), (start, end))."""
    spans = []
    position = at
    for _ in range(2):
        while position < len(latex) and latex[position].isspace():
            position += 1
        if position >= len(latex) or latex[position] != "{":
            return None
        depth, start = 0, position
        for position in range(start, len(latex)):
            depth += {"{": 1, "}": -1}.get(latex[position], 0)
            if depth == 0:
                break
        spans.append((start, position + 1))
        position += 1
    return spans[0], spans[1]


def checked_pairs(original: str, variant: str, bindings: tuple[str, ...]) -> list[int]:
    """The (0-based) pairs of the chain whose check a change touches, among those the
    document checks: a change inside what it leaves unchecked, with its reason, is no
    mistake the checker could see; nor is one in an equation bound to ``input <name>``,
    which checks its number only (a changed input is the input class's). Empty when the
    change touches no checked pair."""
    old, new = split_chain(original), split_chain(variant)
    if len(old) != len(new):
        return list(range(len(bindings))) or [0]  # the chain itself changed
    changed = [i for i, (a, b) in enumerate(zip(old, new, strict=True)) if a != b]
    if len(bindings) == 1:
        return [] if bindings[0].startswith(ALGEBRA_UNCHECKED) else [0]
    pairs = sorted({p for i in changed for p in (i - 1, i) if 0 <= p < len(bindings)})
    return [p for p in pairs if not bindings[p].startswith(ALGEBRA_UNCHECKED)]
