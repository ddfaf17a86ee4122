"""The tokens of SymPy's LaTeX grammar (``sympy/parsing/latex/LaTeX.g4``), as its lexer cuts them.

ANTLR's lexer takes, at each position, the longest text any rule matches, and of rules
that match the same length the first. So ``\\sinh`` is one function token, ``\\sinx`` a
symbol, ``\\left`` is skipped but ``\\left|`` is a bar, and ``d`` before a letter or a
command (spaces between allowed) is one differential token: ``dx``, ``d \\gamma``, even
``d\\left``. Skipped tokens (spaces, ``\\,``, ``\\quad``, ``\\left``, ``\\right``, ...) are
not in the result, but every token keeps its place in the text, which a fraction's
derivative test reads back.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

__all__ = ("FUNC_NORMAL", "LexingError", "Token", "lex")


class LexingError(ValueError):
    """No rule of the grammar's lexer matches at a position."""


@dataclass(frozen=True, slots=True)
class Token:
    """One token of the grammar, named as LaTeX.g4 names it (``LETTER``, ``FUNC_SIN``)."""

    type: str
    text: str
    start: int
    """Index of its first character in the text."""
    stop: int
    """Index of its last character (inclusive, as ANTLR's ``Token.stop``)."""


_SKIP = "skip"
#: The functions of the grammar's ``func_normal`` (each its own token, ``FUNC_SIN``).
_NORMAL = ["exp", "log", "lg", "ln", "sin", "cos", "tan", "csc", "sec", "cot"]
_NORMAL += ["arcsin", "arccos", "arctan", "arccsc", "arcsec", "arccot"]
_NORMAL += ["sinh", "cosh", "tanh", "arsinh", "arcosh", "artanh"]
FUNC_NORMAL = frozenset(f"FUNC_{name.upper()}" for name in _NORMAL)
#: Each rule that matches fixed texts, in the grammar's order (the first wins a tie).
_RULES: tuple[tuple[str, tuple[str, ...]], ...] = (
    (_SKIP, (r"\,", r"\thinspace", r"\:", r"\medspace", r"\;", r"\thickspace", r"\quad")),
    (_SKIP, (r"\qquad", r"\!", r"\negthinspace", r"\negmedspace", r"\negthickspace")),
    (_SKIP, (r"\left", r"\right", r"\vrule", r"\vcenter", r"\vbox", r"\vskip", r"\vspace")),
    (_SKIP, (r"\hfil", r"\*", r"\-", r"\.", r"\/", '\\"', r"\(", r"\=")),
    ("ADD", ("+",)),
    ("SUB", ("-",)),
    ("MUL", ("*",)),
    ("DIV", ("/",)),
    ("L_PAREN", ("(",)),
    ("R_PAREN", (")",)),
    ("L_BRACE", ("{",)),
    ("R_BRACE", ("}",)),
    ("L_BRACE_LITERAL", (r"\{",)),
    ("R_BRACE_LITERAL", (r"\}",)),
    ("L_BRACKET", ("[",)),
    ("R_BRACKET", ("]",)),
    ("BAR", ("|",)),
    ("R_BAR", (r"\right|",)),
    ("L_BAR", (r"\left|",)),
    ("L_ANGLE", (r"\langle",)),
    ("R_ANGLE", (r"\rangle",)),
    ("FUNC_LIM", (r"\lim",)),
    ("LIM_APPROACH_SYM", (r"\to", r"\rightarrow", r"\Rightarrow", r"\longrightarrow")),
    ("LIM_APPROACH_SYM", (r"\Longrightarrow",)),
    ("FUNC_INT", (r"\int", r"\int\limits")),
    ("FUNC_SUM", (r"\sum",)),
    ("FUNC_PROD", (r"\prod",)),
    *((f"FUNC_{name.upper()}", ("\\" + name,)) for name in _NORMAL),
    ("L_FLOOR", (r"\lfloor",)),
    ("R_FLOOR", (r"\rfloor",)),
    ("L_CEIL", (r"\lceil",)),
    ("R_CEIL", (r"\rceil",)),
    ("FUNC_SQRT", (r"\sqrt",)),
    ("FUNC_OVERLINE", (r"\overline",)),
    ("CMD_TIMES", (r"\times",)),
    ("CMD_CDOT", (r"\cdot",)),
    ("CMD_DIV", (r"\div",)),
    ("CMD_FRAC", (r"\frac", r"\dfrac", r"\tfrac")),
    ("CMD_BINOM", (r"\binom",)),
    ("CMD_DBINOM", (r"\dbinom",)),
    ("CMD_TBINOM", (r"\tbinom",)),
    ("CMD_MATHIT", (r"\mathit",)),
    ("UNDERSCORE", ("_",)),
    ("CARET", ("^",)),
    ("COLON", (":",)),
    ("NEQ", (r"\neq",)),
    ("LT", ("<",)),
    ("LTE", (r"\leq", r"\le", r"\leqq", r"\leqslant")),
    ("GT", (">",)),
    ("GTE", (r"\geq", r"\ge", r"\geqq", r"\geqslant")),
    ("BANG", ("!",)),
)
#: The two literals of parser rules (``number``, ``args``), which ANTLR puts first.
_LITERALS = {",": "','", ".": "'.'"}
_FIXED: dict[str, str] = dict(_LITERALS)
for _type, _texts in _RULES:
    for _text in _texts:
        _FIXED.setdefault(_text, _type)
#: Alternatives longest first, so that the first to match is the longest.
_FIXED_TEXT = re.compile("|".join(re.escape(t) for t in sorted(_FIXED, key=len, reverse=True)))
_SPACE = re.compile(r"[ \t\r\n]+")
_COMMAND = re.compile(r"\\[a-zA-Z]+")
_DIFFERENTIAL = re.compile(r"d[ \t\r\n]*(?:[a-zA-Z]|\\[a-zA-Z]+)")
_EQUAL = re.compile(r"&[ \t\r\n]*=|=")
_QUOTES = re.compile(r"'+")


def _longest(text: str, at: int) -> tuple[str, int]:
    """The type and end of the token at ``at`` (``_SKIP`` for a skipped one)."""
    char = text[at]
    if char in " \t\r\n":
        return _SKIP, _end(_SPACE, text, at)
    best, end = "", at
    if fixed := _FIXED_TEXT.match(text, at):
        best, end = _FIXED[fixed.group()], fixed.end()
    if char == "\\":
        symbol = _end(_COMMAND, text, at)
        if symbol > end:  # SYMBOL is the last rule: it wins only by length
            best, end = "SYMBOL", symbol
    elif char == "d" and (differential := _end(_DIFFERENTIAL, text, at)) > at:
        best, end = "DIFFERENTIAL", differential
    elif char.isascii() and char.isalpha():
        best, end = "LETTER", at + 1
    elif char.isascii() and char.isdigit():
        best, end = "DIGIT", at + 1
    elif char in "=&":
        best, end = "EQUAL", _end(_EQUAL, text, at)
    elif char == "'":
        best, end = "SINGLE_QUOTES", _end(_QUOTES, text, at)
    if end == at:
        raise LexingError(f"no token at {at}: {text[at : at + 10]!r}")
    return best, end


def _end(pattern: re.Pattern[str], text: str, at: int) -> int:
    found = pattern.match(text, at)
    return found.end() if found else at


def lex(text: str) -> list[Token]:
    """The tokens of ``text`` that the parser sees, in order."""
    tokens = []
    at = 0
    while at < len(text):
        kind, end = _longest(text, at)
        if kind != _SKIP:
            tokens.append(Token(kind, text[at:end], at, end - 1))
        at = end
    return tokens
