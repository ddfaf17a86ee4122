"""Did you mean: the declared symbols nearest to one the document writes but never declares."""

from __future__ import annotations

from collections.abc import Collection, Mapping

import sympy as sp

from .symbols import SymbolEntry, SymbolTable
from .tokens import canonical

__all__ = ("nearest",)


def _plain(latex: str) -> str:
    return canonical(latex).replace("{", "").replace("}", "").replace("\\", "")


def _distance(a: str, b: str) -> int:
    """Levenshtein distance; a change of case alone counts one, as any other change."""
    previous = list(range(len(b) + 1))
    for i, x in enumerate(a, 1):
        current = [i]
        for j, y in enumerate(b, 1):
            current.append(min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (x != y)))
        previous = current
    return previous[-1]


def nearest(
    written: str,
    table: SymbolTable,
    expected: Collection[sp.Symbol] = (),
    most: int = 2,
    meant: Mapping[str, str] = {},  # noqa: B006 (read only)
) -> list[SymbolEntry]:
    """The declared symbols ``written`` is likeliest a typo of: the nearest by edit distance
    (at most half its length, and at least one), those the matching derivation step uses
    (``expected``) first. When a recorded correction writes a declared symbol in its place
    (``meant``, written to corrected), that symbol alone: a one-letter typo is one edit from
    every one-letter symbol, and the guess should not contradict the correction."""
    instead = {_plain(old): _plain(new) for old, new in meant.items()}
    if _plain(written) in instead:
        return [e for e in table.entries if _plain(e.latex) == instead[_plain(written)]][:most]
    mine = _plain(written)
    limit = max(1, len(mine) // 2)
    names = {str(s) for s in expected}  # by name: a table's symbol may carry other assumptions
    scored = []
    for entry in table.entries:
        theirs = _plain(entry.latex)
        distance = _distance(mine, theirs)
        if 0 < distance <= limit:
            other_letter = theirs[:1].lower() != mine[:1].lower()  # V_e is nearer V_E than R_e
            key = (str(entry.symbol) not in names, distance, other_letter, entry.latex)
            scored.append((key, entry))
    return [entry for _, entry in sorted(scored, key=lambda s: s[0])[:most]]
