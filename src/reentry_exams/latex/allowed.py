"""What a document's TeX may contain: an allowlist of commands, and limits on its size.

The same TeX goes to the page (through latex2mathml) and into report.tex (verbatim), so
one gate serves both: only these commands, which typeset mathematics and nothing else.
Every definition, assignment, file or output primitive (``\\def``, ``\\let``,
``\\catcode``, ``\\csname``, ``\\input``, ``\\openin``, ``\\write``, ``\\pdfobj``, ...) and
every command that restyles the page (``\\color``, ``\\hspace``, ``\\rule``, ``\\style``)
is refused, as is anything not listed here.
"""

from __future__ import annotations

import re

from .tokens import GREEK, latex_tokens

__all__ = ("COMMANDS", "MAX_DEPTH", "MAX_LENGTH", "refusal")

_FUNCTIONS = {
    r"\sin", r"\cos", r"\tan", r"\cot", r"\sec", r"\csc", r"\arcsin", r"\arccos", r"\arctan",
    r"\sinh", r"\cosh", r"\tanh", r"\exp", r"\ln", r"\log", r"\lg", r"\min", r"\max", r"\lim",
    r"\sup", r"\inf", r"\det",
}  # fmt: skip
_STRUCTURE = {
    r"\frac", r"\dfrac", r"\tfrac", r"\sqrt", r"\left", r"\right", r"\big", r"\Big",
    r"\bigl", r"\bigr", r"\Bigl", r"\Bigr", r"\int", r"\iint", r"\oint", r"\sum", r"\prod",
    r"\text", r"\textrm", r"\mathrm", r"\mathit", r"\mathbf", r"\mathsf", r"\mathcal",
    r"\displaystyle", r"\textstyle", r"\quad", r"\qquad", r"\vec", r"\hat", r"\bar",
    r"\operatorname", r"\mathbb", r"\boldsymbol", r"\limits", r"\nolimits",
    r"\dot", r"\ddot", r"\tilde", r"\overline", r"\underline", r"\overset", r"\underset",
}  # fmt: skip
_SYMBOLS = {
    r"\partial", r"\nabla", r"\infty", r"\cdot", r"\times", r"\div", r"\pm", r"\mp",
    r"\approx", r"\sim", r"\simeq", r"\equiv", r"\neq", r"\ne", r"\le", r"\leq", r"\ge",
    r"\geq", r"\ll", r"\gg", r"\to", r"\rightarrow", r"\leftarrow", r"\Rightarrow",
    r"\Leftarrow", r"\leftrightarrow", r"\mapsto", r"\propto", r"\circ", r"\prime",
    r"\ldots", r"\cdots", r"\dots", r"\langle", r"\rangle", r"\vert", r"\mid", r"\parallel",
    r"\perp", r"\angle", r"\in", r"\notin", r"\cup", r"\cap", r"\forall", r"\exists",
    r"\varpi", r"\ell", r"\hbar",
}  # fmt: skip
#: Escaped characters: spacing, braces and the specials written as text.
_ESCAPES = {
    "\\,",
    "\\;",
    "\\:",
    "\\!",
    "\\ ",
    "\\{",
    "\\}",
    "\\|",
    "\\%",
    "\\#",
    "\\&",
    "\\_",
    "\\$",
}

COMMANDS = frozenset(GREEK | _FUNCTIONS | _STRUCTURE | _SYMBOLS | _ESCAPES)
"""Every command a document's math may use."""

MAX_LENGTH = 2000
"""Characters in one piece of math: an equation line, a relation, a symbol."""
MAX_DEPTH = 24
"""Nesting of braces, parentheses and brackets in one piece of math."""

_OPEN, _CLOSE = "{([", "})]"
#: Text inside ``\\text{...}`` that TeX sets in text mode, where ``^`` and ``_`` stop the run
#: ("Missing $ inserted") though latex2mathml shows them.
_TEXT_SCRIPT = re.compile(r"\\(?:text|textrm)\s*\{[^{}]*[\^_][^{}]*\}")


def refusal(latex: str) -> str | None:
    """Why ``latex`` may not be a document's math, or None when it may."""
    if len(latex) > MAX_LENGTH:
        return f"is {len(latex)} characters long; the limit is {MAX_LENGTH}"
    depth = deepest = 0
    for token, _ in latex_tokens(latex):
        if token.startswith("\\") and token not in COMMANDS:
            return (
                f"uses {token}, which is not among the commands a document's math may use "
                "(the README lists them)"
            )
        if token in _OPEN or token == r"\left":
            depth += 1
            deepest = max(deepest, depth)
        elif token in _CLOSE or token == r"\right":
            depth -= 1
    if deepest > MAX_DEPTH:
        return f"nests {deepest} deep; the limit is {MAX_DEPTH}"
    script = _TEXT_SCRIPT.search(latex)
    if script:
        return (
            f"writes {script.group()}, which TeX cannot set (^ and _ are math, not text): "
            "write a unit as \\mathrm{m/s^2}"
        )
    return None
