"""What differs between an equation as written and its correction, token by token.

The changes are found by ``difflib`` over the TeX tokens (spaces aside) and widened to
whole symbols, so that ``V_e`` against ``V_c`` reads ``V_e → V_c``, not ``e → c``. An
erratum names its changes (``:changes-L-P:``); when the line is edited again the changes
move, and the erratum no longer describes the line.
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass

from .tokens import latex_tokens, split_chain

__all__ = (
    "Change",
    "Marked",
    "changes",
    "marked",
    "pair_text",
    "replaced",
    "same_changes",
    "shown",
)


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


def replaced(written: str, corrected: str) -> dict[str, str]:
    """What ``corrected`` writes for each part of ``written`` it replaces: ``{"q": "g"}``."""
    return {c.old: c.new for c in changes(written, corrected) if c.old and c.new}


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


def _runs(a: list[str], b: list[str]) -> list[tuple[int, int, int, int]]:
    """The spans ``a[i1:i2]`` -> ``b[j1:j2]`` that differ, each widened to whole symbols."""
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
        found.append((i1, i2, j1, j2))
    return found


def changes(written: str, corrected: str) -> tuple[Change, ...]:
    """The changes that turn ``written`` into ``corrected``, in the order they occur."""
    a, b = _significant(written), _significant(corrected)
    return tuple(Change("".join(a[i1:i2]), "".join(b[j1:j2])) for i1, i2, j1, j2 in _runs(a, b))


Marked = tuple[tuple[str, bool], ...]
"""TeX in pieces, each marked when it is part of a change; the pieces joined are the TeX."""

#: Sized delimiters drop their \\left and \\right in a marked formula: a mark around one of a
#: pair would split it.
_SIZED = re.compile(r"\\(?:left|right)\s*(\\[{}|]|[()\[\]|.])")


def _balanced(tokens: list[str]) -> bool:
    depth = 0
    for token in tokens:
        depth += (token == "{") - (token == "}")
        if depth < 0:
            return False
    return depth == 0


def _pieces(tokens: list[str], runs: list[tuple[int, int]]) -> Marked:
    out: list[tuple[str, bool]] = []
    position = 0
    for start, end in [*runs, (len(tokens), len(tokens))]:
        for piece, mark in ((tokens[position:start], False), (tokens[start:end], True)):
            if piece:
                if out and piece[0][:1].isalpha() and re.search(r"\\[A-Za-z]+$", out[-1][0]):
                    out[-1] = (out[-1][0] + " ", out[-1][1])  # \rho q, not \rhoq
                out.append((_joined(piece), mark))
        position = end
    return tuple(out)


def _joined(tokens: list[str]) -> str:
    """Tokens as TeX again: a command keeps a space before a letter that follows it."""
    out = ""
    for token in tokens:
        if re.search(r"\\[A-Za-z]+$", out) and token[:1].isalpha():
            out += " "
        out += token
    return out


def marked(written: str, corrected: str) -> tuple[Marked, Marked]:
    """``written`` and ``corrected`` with the tokens that differ marked, each change widened
    to its whole symbol; a change that would cut a brace group is left unmarked."""
    a = _significant(_SIZED.sub(lambda m: m.group(1).removesuffix("."), written))
    b = _significant(_SIZED.sub(lambda m: m.group(1).removesuffix("."), corrected))
    runs_a, runs_b = [], []
    for i1, i2, j1, j2 in _runs(a, b):
        i2, j2 = _with_script(a, i2), _with_script(b, j2)
        if _markable(a, i1, i2) and _markable(b, j1, j2):
            runs_a.append((i1, i2))
            runs_b.append((j1, j2))
    return _pieces(a, _merged(runs_a)), _pieces(b, _merged(runs_b))


#: Commands whose arguments follow them: a mark around the command alone would take the
#: command from its arguments (``{\color{Red}\frac}{a}{b}`` does not compile).
_TAKES_ARGUMENTS = frozenset(
    [
        r"\frac", r"\dfrac", r"\tfrac", r"\sqrt", r"\text", r"\textrm", r"\mathrm",
        r"\mathit", r"\mathbf", r"\mathsf", r"\mathcal", r"\mathbb", r"\boldsymbol",
        r"\operatorname", r"\vec", r"\hat", r"\bar", r"\dot", r"\ddot", r"\tilde",
        r"\overline", r"\underline", r"\overset", r"\underset", r"\left", r"\right",
        r"\big", r"\Big", r"\bigl", r"\bigr", r"\Bigl", r"\Bigr",
    ]
)  # fmt: skip


def _with_script(tokens: list[str], end: int) -> int:
    """A span that ends on ``^`` or ``_`` takes the script's argument with it."""
    while 0 < end < len(tokens) and tokens[end - 1] in ("^", "_"):
        if tokens[end] != "{":
            end += 1
            continue
        depth = 0
        for index in range(end, len(tokens)):
            depth += (tokens[index] == "{") - (tokens[index] == "}")
            if depth == 0:
                end = index + 1
                break
        else:
            return end
    return end


def _markable(tokens: list[str], start: int, end: int) -> bool:
    """Whether a span can be coloured on its own: its braces balanced, no command in it
    that takes arguments, not an optional argument or just after such a command."""
    span = tokens[start:end]
    before = tokens[start - 1] if start > 0 else ""
    return (
        _balanced(span)
        and not any(token in _TAKES_ARGUMENTS for token in span)
        and before not in _TAKES_ARGUMENTS
        and span[:1] != ["["]
        and span[-1:] not in (["^"], ["_"])
    )


def _merged(runs: list[tuple[int, int]]) -> list[tuple[int, int]]:
    out: list[tuple[int, int]] = []
    for start, end in runs:
        if start == end:
            continue
        if out and start <= out[-1][1]:
            out[-1] = (out[-1][0], max(end, out[-1][1]))
        else:
            out.append((start, end))
    return out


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
