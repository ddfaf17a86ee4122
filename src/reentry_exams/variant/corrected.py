"""An equation line as its corrections write it: the chain ``a = b = c`` again.

A correction rewrites one equation of a line, two neighbouring sides. A side that no
correction writes but that shares its neighbour's error (``-2 R/R_e ... = -2 \\cdot
0.9408 ...``, the same missing parentheses) gets the correction too: what differs between
the side and its neighbour as written is carried over to the neighbour as corrected. When
that cannot be done unambiguously the line is refused, naming it.
"""

from __future__ import annotations

import difflib

from ..document.exam import Exam
from ..document.model import EquationBlock, EquationLine
from ..errors import DocumentError
from ..latex.tokens import latex_tokens, split_chain

__all__ = ("corrected_line",)


def corrected_line(exam: Exam, block: EquationBlock, line: EquationLine) -> str:
    """``line``'s LaTeX with every correction in place."""
    sides = [side.strip() for side in split_chain(line.latex)]
    if not line.corrections:
        return line.latex
    new, fixed = list(sides), set[int]()
    for pair, correction in sorted(line.corrections.items()):
        lhs, _, rhs = (side.strip() for side in _one_equation(correction))
        for index, side in ((pair, lhs), (pair + 1, rhs)):
            if index in fixed and new[index] != side:
                raise _refused(exam, block, line, f"two corrections write side {index + 1} apart")
            new[index], fixed = side, fixed | {index}
    while len(fixed) < len(sides):
        index = next(
            i for i in range(len(sides)) if i not in fixed and (i - 1 in fixed or i + 1 in fixed)
        )
        near = index - 1 if index - 1 in fixed else index + 1
        carried = _carried(sides[near], new[near], sides[index])
        if carried is None:
            raise _refused(
                exam,
                block,
                line,
                f"side {index + 1} shares side {near + 1}'s error, and its correction cannot "
                "be carried over to it; give that equation a correction too",
            )
        new[index], fixed = carried, fixed | {index}
    return " = ".join(new)


def _one_equation(correction: str) -> tuple[str, str, str]:
    sides = split_chain(correction)
    return sides[0], "=", "=".join(sides[1:])


def _carried(base: str, ours: str, theirs: str) -> str | None:
    """``ours`` with what turns ``base`` into ``theirs``: each change applied where its
    ``base`` tokens stand once in ``ours`` as whole symbols (``R``, not the ``R`` of
    ``R_e``); None if one does not."""
    if base == ours:
        return theirs
    a = [t for t, _ in latex_tokens(base)]
    b = [t for t, _ in latex_tokens(theirs)]
    result = [t for t, _ in latex_tokens(ours)]
    for tag, i1, i2, j1, j2 in difflib.SequenceMatcher(a=a, b=b, autojunk=False).get_opcodes():
        if tag == "equal":
            continue
        old = a[i1:i2]
        if not "".join(old).strip():
            return None
        at = [k for k in range(len(result)) if _whole(result, k, old)]
        if len(at) != 1:
            return None
        result[at[0] : at[0] + len(old)] = b[j1:j2]
    return "".join(result)


def _whole(tokens: list[str], start: int, old: list[str]) -> bool:
    """Whether ``old`` stands at ``start`` of ``tokens`` as a whole symbol: not the base
    of a subscript, and not itself a subscript or power."""
    end = start + len(old)
    if tokens[start:end] != old:
        return False
    after = tokens[end] if end < len(tokens) else ""
    before = tokens[start - 1] if start else ""
    return after != "_" and before not in ("_", "^")


def _refused(exam: Exam, block: EquationBlock, line: EquationLine, why: str) -> DocumentError:
    return DocumentError(
        exam.path,
        line.location.line,
        f"the variant cannot correct line {block.lines.index(line) + 1} of {block.label}: {why}",
    )
