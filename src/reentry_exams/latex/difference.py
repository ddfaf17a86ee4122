"""What differs between an equation as written and its correction, token by token.

The changes are found by ``difflib`` over the TeX tokens (spaces aside) and widened to
whole symbols, so that ``V_e`` against ``V_c`` reads ``V_e → V_c``, not ``e → c``. An
erratum names its changes (``:changes-L-P:``); when the line is edited again the changes
move, and the erratum no longer describes the line.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass

from .tokens import latex_tokens, split_chain

__all__ = ("Change", "changes", "pair_text", "same_changes", "shown")


@dataclass(frozen=True, slots=True)
class Change:
    """One change: ``old`` written where ``new`` is meant (either may be empty)."""

    old: str
    new: str

    def __str__(self) -> str:
        if not self.old:
            return f"+ {self.new}"
        if not self.new:
            return f"- {self.old}"
        return f"{self.old} → {self.new}"


def _significant(latex: str) -> list[str]:
    return [token for token, _ in latex_tokens(latex) if not token.isspace()]


def _widened(a: list[str], b: list[str], i: int, j: int) -> tuple[int, int]:
    """Where a change starting at ``a[i]``, ``b[j]`` starts once widened to the whole symbol:
    a subscript or power (``_{e}``, ``^2``) takes its base with it."""

    def same(back: int) -> bool:
        return i >= back and j >= back and a[i - back : i] == b[j - back : j]

    starts = (a[i : i + 1] or b[j : j + 1])[0]
    if same(3) and a[i - 1] == "{" and a[i - 2] in ("_", "^"):  # inside V_{e}
        return i - 3, j - 3
    if same(2) and a[i - 1] in ("_", "^"):  # inside V_e
        return i - 2, j - 2
    if same(1) and starts in ("_", "^"):  # V against V_c
        return i - 1, j - 1
    return i, j


def changes(written: str, corrected: str) -> tuple[Change, ...]:
    """The changes that turn ``written`` into ``corrected``, in the order they occur."""
    a, b = _significant(written), _significant(corrected)
    found = []
    matcher = difflib.SequenceMatcher(a=a, b=b, autojunk=False)
    for tag, i1, i2, j1, j2 in matcher.get_opcodes():
        if tag == "equal":
            continue
        i1, j1 = _widened(a, b, i1, j1)
        # ... and the braces it opened.
        while (
            i2 < len(a)
            and j2 < len(b)
            and a[i2] == b[j2] == "}"
            and a[i1:i2].count("{") > a[i1:i2].count("}")
        ):
            i2, j2 = i2 + 1, j2 + 1
        found.append(Change("".join(a[i1:i2]), "".join(b[j1:j2])))
    return tuple(found)


def pair_text(latex: str, pair: int) -> str:
    """Equation ``pair`` (0-based) of a chain ``a = b = c``, as ``lhs = rhs``."""
    sides = split_chain(latex)
    return f"{sides[pair].strip()} = {sides[pair + 1].strip()}" if pair + 1 < len(sides) else latex


def shown(found: tuple[Change, ...]) -> str:
    """``V_e → V_c; + \\left(`` (nothing for no change)."""
    return "; ".join(str(change) for change in found)


def _normal(text: str) -> str:
    return "".join(text.replace("->", "→").replace("−", "-").split())


def same_changes(declared: str, found: tuple[Change, ...]) -> bool:
    """Whether the changes a document names are the ones found (spaces and ``->`` aside;
    ``none`` for none)."""
    named = _normal(declared)
    return (named in ("", "none")) if not found else named == _normal(shown(found))
