"""SymPy's LaTeX parser (``parse_latex(text, backend="antlr")``), read by our own port.

The same tokens (:mod:`.lexer`), the same parse (:mod:`.grammar`: the first complete one
in ANTLR's order of alternatives) and the same SymPy expression (:mod:`.convert`,
:mod:`.functions`), without ANTLR's runtime: some 20 times faster, and without importing
``sympy.physics``. Where SymPy would raise, or the text holds what the port leaves out
(``bra``, ``ket``, matrices), :class:`NotRead` says so and SymPy's parser must read it:
the port never gives another reading than SymPy's (``tests/latex/test_parser.py``).
"""

from __future__ import annotations

import itertools
from typing import Any

from .convert import Unsupported
from .functions import Converter
from .grammar import NoParse, parse_tokens
from .lexer import LexingError, lex

__all__ = ("NotRead", "Unbalanced", "read_latex")


#: What each parenthesis adds to the count of those left open.
_PAREN = {"L_PAREN": 1, "R_PAREN": -1}
#: Only the rules ``bra`` and ``ket`` take these.
_ANGLES = frozenset({"L_ANGLE", "R_ANGLE"})
#: SymPy's own parser runs out of stack (RecursionError) on parses from about 115 deep (16
#: integrals in a row; measured as this port's depth of the same parse; the documents' go
#: to 41). Deeper than this, the port leaves a text to SymPy: it never reads what SymPy can't.
_DEEPEST = 60
#: Longer texts are SymPy's too: where the grammar is ambiguous the port's time grows as the
#: cube of the tokens, and both conversions recurse once a factor or term.
_LONGEST = 400


class NotRead(ValueError):
    """The port does not read this text (or SymPy's parser would refuse it): ask SymPy."""


class Unbalanced(NotRead):
    """SymPy's parser refuses this text for certain, without being asked: no first part of
    its tokens closes as many parentheses as it opens. Every rule of the grammar that takes
    a ``(`` takes its ``)`` too, and SymPy's parse is of the whole text or of a first part
    of it (``x(`` reads as ``x``), so no parse can be made of such a text."""


def read_latex(text: str) -> Any:
    """What ``parse_latex(text, backend="antlr")`` returns, or :class:`NotRead`."""
    # SymPy first checks the delimiters of matrices, which no rule of the grammar reads.
    if "\\begin{" in text or "\\end{" in text:
        raise NotRead("a matrix")
    try:
        return _read(text)
    except (LexingError, NoParse, Unsupported) as error:
        raise NotRead(str(error)) from error
    except RecursionError as error:  # nested deeper than this recursive reader goes
        raise NotRead("nested too deep") from error


def _read(text: str) -> Any:
    source = text.strip()
    tokens = lex(source)
    balance = list(itertools.accumulate(_PAREN.get(t.type, 0) for t in tokens))
    if balance and 0 not in balance:
        raise Unbalanced(
            "opens a parenthesis it never closes"
            if balance[-1] > 0
            else "closes a parenthesis it never opened"
        )
    if any(t.type in _ANGLES for t in tokens):
        raise NotRead("an angle bracket: a bra or a ket, which the port does not read")
    if len(tokens) > _LONGEST:
        raise NotRead(f"{len(tokens)} tokens, more than {_LONGEST}")
    tree = parse_tokens(tokens)
    if tree.depth() > _DEEPEST:
        raise NotRead(f"nested {tree.depth()} deep, deeper than {_DEEPEST}")
    return Converter(source, tokens, _reread).relation(tree)


def _reread(text: str) -> Any:
    """A derivative's numerator, which SymPy reads anew as a text of its own: where no parse
    takes the whole of it, SymPy's may take a first part, so the port does not say."""
    try:
        return _read(text)
    except (LexingError, NoParse, Unbalanced) as error:
        raise Unsupported(f"the numerator of a derivative: {error}") from error
