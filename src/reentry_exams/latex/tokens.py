"""LaTeX as tokens: commands, escapes, spaces, numbers and single characters."""

from __future__ import annotations

import re

__all__ = ("GREEK", "canonical", "latex_tokens", "split_chain")

_TOKEN = re.compile(r"\\[A-Za-z]+|\\.|\s+|\d+(?:\.\d+)?|.", re.S)

#: The Greek letters a symbol may be named by.
GREEK = frozenset(
    [
        r"\alpha",
        r"\beta",
        r"\gamma",
        r"\delta",
        r"\epsilon",
        r"\varepsilon",
        r"\zeta",
        r"\eta",
        r"\theta",
        r"\vartheta",
        r"\iota",
        r"\kappa",
        r"\lambda",
        r"\mu",
        r"\nu",
        r"\xi",
        r"\pi",
        r"\rho",
        r"\varrho",
        r"\sigma",
        r"\tau",
        r"\upsilon",
        r"\phi",
        r"\varphi",
        r"\chi",
        r"\psi",
        r"\omega",
        r"\Gamma",
        r"\Delta",
        r"\Theta",
        r"\Lambda",
        r"\Xi",
        r"\Pi",
        r"\Sigma",
        r"\Upsilon",
        r"\Phi",
        r"\Psi",
        r"\Omega",
    ]
)


def latex_tokens(latex: str) -> list[tuple[str, int]]:
    """Split LaTeX into (token, offset): commands, escapes, spaces, numbers, characters."""
    return [(m.group(), m.start()) for m in _TOKEN.finditer(latex)]


def canonical(latex: str) -> str:
    """One spelling per symbol: spaces dropped, every subscript braced (``V_c`` -> ``V_{c}``)."""
    tokens = [t for t, _ in latex_tokens(latex) if not t.isspace()]
    out: list[str] = []
    index = 0
    while index < len(tokens):
        token = tokens[index]
        if token == "_" and index + 1 < len(tokens) and tokens[index + 1] != "{":
            out.append("_{" + tokens[index + 1] + "}")
            index += 2
            continue
        out.append(token)
        index += 1
    return "".join(out)


def split_chain(latex: str) -> list[str]:
    """Split ``a = b = c`` at the ``=`` signs outside braces and ``\\left ... \\right``."""
    sides, depth, start = [], 0, 0
    for token, offset in latex_tokens(latex):
        if token in ("{", r"\left"):
            depth += 1
        elif token in ("}", r"\right"):
            depth -= 1
        elif token == "=" and depth == 0:
            sides.append(latex[start:offset])
            start = offset + 1
    sides.append(latex[start:])
    return sides
