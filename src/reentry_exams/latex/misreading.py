"""Where a line may mean something else than the parser reads: the other readings to try.

TeX sets ``\\cos\\gamma\\left(1 - x\\right)`` as the cosine of γ times a bracket, but the
parser reads the cosine of the whole product; ``\\ln 1 - x`` is ln(1) - x to both, though a
student often means ln(1 - x). When a line does not hold as read, a checker tries each
other reading found here; one that holds is the diagnosis: the line is right, but not as
it is written. The other reading is made by adding parentheses to the text, never by
changing what the parser does, so that the line is still read one way only.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass

from .tokens import latex_tokens

__all__ = ("Rewrite", "rewrites")

#: The functions the parser reads with an argument in no parentheses.
_FUNCTIONS = frozenset([r"\sin", r"\cos", r"\tan", r"\ln", r"\log", r"\exp"])
#: A symbol: a letter or a Greek command, with its subscript.
_SYMBOL = re.compile(r"\s*(\\[A-Za-z]+|[A-Za-z])(_\{[^{}]*\}|_[A-Za-z0-9])?")
_OPEN = re.compile(r"\s*(\\left\s*\(|\()")
#: What, right after the symbol, the parser takes into the argument too: a bracket, or a
#: fraction (``\\sin\\gamma_E\\frac{dV}{dh}`` is the sine of the product, as the parser
#: reads a function's bare argument up to the next sign or function).
_TAKEN = re.compile(r"\s*(\\left\s*\(|\(|\\[dt]?frac\b)")
#: Where the product a bare argument runs on to ends, at the top of the text after it.
_PRODUCT_ENDS = frozenset(["+", "-", "=", "<", ">", r"\leq", r"\geq", ","]) | _FUNCTIONS


@dataclass(frozen=True, slots=True)
class Rewrite:
    """The line with parentheses added where they were perhaps meant."""

    latex: str
    """The whole line, rewritten."""
    function: str
    """The function whose argument the parentheses delimit (``\\cos``)."""
    read: str
    """How the parser reads that part, as TeX (``\\cos(\\gamma\\left(1 - x\\right))``)."""
    meant: str
    """The part rewritten, as TeX (``\\cos(\\gamma)\\left(1 - x\\right)``)."""
    swallowed: bool
    """Whether the parser took more than the symbol as the argument (``\\cos\\gamma(…)``);
    otherwise it took less than was meant (``\\ln 1 - x``)."""
    taken: str = ""
    """What the parser took into the argument beside the symbol, as TeX (``\\frac{dV}{dh}``);
    empty when it took less than was meant."""


def _closing(latex: str, start: int) -> int:
    """Where the text that follows a bare function at ``start`` ends: at an ``=``, a
    relation, or the brace or bracket that closes the group it stands in."""
    depth = 0
    for token, offset in latex_tokens(latex[start:]):
        if token in ("{", r"\left"):
            depth += 1
        elif token in ("}", r"\right"):
            if depth == 0:
                return start + offset
            depth -= 1
        elif depth == 0 and token in ("=", "<", ">", r"\leq", r"\geq", ","):
            return start + offset
    return len(latex)


def _group_end(latex: str, start: int) -> int:
    """Where the bracket group that opens at ``start`` closes (after its ``)``)."""
    depth = 0
    for token, offset in latex_tokens(latex[start:]):
        depth += (token == "(") - (token == ")")
        if token == ")" and depth == 0:
            return start + offset + 1
    return len(latex)


def _product_end(latex: str, start: int) -> int:
    """Where the product that starts at ``start`` ends: at a sign, a relation or a function
    outside brackets, or at the bracket that closes the group it stands in."""
    depth = 0
    for token, offset in latex_tokens(latex[start:]):
        if token in ("{", "(", r"\left"):
            depth += 1
        elif token in ("}", ")", r"\right"):
            if depth == 0:
                return start + offset
            depth -= 1
        elif depth == 0 and token in _PRODUCT_ENDS:
            return start + offset
    return len(latex)


def _swallowing(latex: str, name: str, after: int) -> Rewrite | None:
    """``\\cos\\gamma\\left(…\\right)``, ``\\sin\\gamma_E\\frac{dV}{dh}``: a symbol, then a
    bracket or a fraction the parser takes into the argument too."""
    symbol = _SYMBOL.match(latex, after)
    if symbol is None or symbol.group(1) in _FUNCTIONS or not _TAKEN.match(latex, symbol.end()):
        return None
    argument = symbol.group().strip()
    if _OPEN.match(latex, symbol.end()):
        end = _group_end(latex, symbol.end())
    else:
        end = _product_end(latex, symbol.end())
    taken = latex[symbol.end() : end].strip()
    written = latex[: after - len(name)] + f"{name}({argument})" + latex[symbol.end() :]
    read = f"{name}\\left({argument}{taken}\\right)"
    meant = f"{name}({argument}){taken}"
    return Rewrite(written, name, read, meant, swallowed=True, taken=taken)


def _short(latex: str, name: str, after: int) -> Rewrite | None:
    """``\\ln 1 - x``: a logarithm whose argument runs on past the first term."""
    end = _closing(latex, after)
    argument = latex[after:end].strip()
    first = _first_term(argument)
    if first is None:
        return None
    meant = f"{name}\\left({argument}\\right)"
    written = latex[: after - len(name)] + meant + " " + latex[end:]
    read = f"{name}({argument[:first].strip()}) {argument[first:].strip()}"
    return Rewrite(written, name, read, meant, swallowed=False)


def _first_term(argument: str) -> int | None:
    """Where the first ``+`` or ``-`` outside braces ends the first term of ``argument``."""
    depth = 0
    for token, offset in latex_tokens(argument):
        depth += (token in ("{", r"\left")) - (token in ("}", r"\right"))
        if depth == 0 and token in ("+", "-") and argument[:offset].strip():
            return offset
    return None


def rewrites(latex: str) -> Iterator[Rewrite]:
    """Each other reading of ``latex``: one function's argument given its parentheses."""
    for token, offset in latex_tokens(latex):
        if token not in _FUNCTIONS:
            continue
        after = offset + len(token)
        if _OPEN.match(latex, after) or latex[after:].lstrip().startswith("{"):
            continue  # the argument is delimited already
        found = _swallowing(latex, token, after)
        if found is None and token in (r"\ln", r"\log"):
            found = _short(latex, token, after)
        if found is not None:
            yield found
