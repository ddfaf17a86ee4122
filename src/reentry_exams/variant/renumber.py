"""Which written number stands for which value, block by block, and the text renumbered.

A block's numbers are the ones the accounting of :mod:`..document.quoted` sees: those the
``{number}`` directives after it quote (with the corrected digits of an erratum), the
values an ``@id`` binding substitutes (the formula's inputs and its result), and the input
an ``input NAME`` binding writes. Each maps its written digits to the variant's; the sign
is kept, as the variant keeps every sign. Two values with one spelling and two new ones,
or a one-digit value the text writes more than once, cannot be told apart: an error at the
block, never a guess.
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Sequence

from ..document.exam import Exam
from ..document.model import (
    Block,
    ClaimBlock,
    EquationBlock,
    Heading,
    NumberBlock,
    Prose,
    input_named,
)
from ..document.quoted import BINDING, REFERENCES, quoted_number, quoted_spans
from ..document.recipes import repeated_numbers
from ..errors import DocumentError
from ..quantities.numbers import Number
from .rescaled import placed, written_text

__all__ = ("Mapping", "renumbered", "renumbered_bindings", "scopes", "written_as_number")

_EXPONENT = re.compile(r"\^\s*\{?\s*[+-]?\d")
Mapping = dict[str, str]
"""Written digits (no sign) -> the variant's digits."""

_CHANGE = re.compile(r"(?P<old>[+-]?\d+(?:\.\d+)?)\s*(?:→|->)\s*(?P<new>[+-]?\d+(?:\.\d+)?)")


def _digits(number: Number | str) -> str:
    """The digits written, no sign; a rescaled number's prefix after them (its unit follows)."""
    return (written_text(number) if isinstance(number, Number) else number).lstrip("+-")


class _Scope:
    """The mapping of one block, refusing a spelling that would stand for two values."""

    def __init__(self, exam: Exam, block: Block) -> None:
        self.exam, self.block, self.mapping = exam, block, Mapping()
        self.what: dict[str, str] = {}

    def add(self, old: Number | str, new: Number | str, what: str) -> None:
        old, new = _digits(old), _digits(new)
        known = self.mapping.setdefault(old, new)
        if known != new:
            raise DocumentError(
                self.exam.path,
                self.block.location.line,
                f"{old} stands here for both {self.what[old]} and {what}, which the variant "
                f"writes as {known} and {new}: write one of them otherwise",
            )
        self.what.setdefault(old, what)


def scopes(
    exam: Exam, inputs: dict[str, Number], numbers: dict[str, Number]
) -> Iterator[tuple[Block, Mapping]]:
    """Each block that writes numbers, with its mapping (``inputs`` and ``numbers``: the
    variant's value of every input and every quoted number)."""
    part = ""
    blocks = exam.blocks
    for index, block in enumerate(blocks):
        if isinstance(block, Heading):
            part = block.id
        if not isinstance(block, Prose | EquationBlock | ClaimBlock) or part == REFERENCES:
            continue
        scope = _Scope(exam, block)
        for following in blocks[index + 1 :]:
            if not isinstance(following, NumberBlock):
                break
            _result(scope, following, numbers)
        for binding in _bindings(block):
            if binding.startswith("@") and (quoted := exam.number(binding[1:])) is not None:
                _result(scope, quoted, numbers)
                for name, bound in quoted.arguments:
                    _bound(scope, bound, inputs, numbers, f"{name} of {quoted.id}")
                for id in repeated_numbers(exam, quoted) if quoted.ends else ():
                    _bound(scope, f"@{id}", inputs, numbers, f"a number {quoted.id} rests on")
            elif (named := input_named(binding)) is not None:
                _bound(scope, named, inputs, numbers, f"the input {named}")
        _single_digits(exam, block, scope)
        yield block, scope.mapping


def _result(scope: _Scope, block: NumberBlock, numbers: dict[str, Number]) -> None:
    new = numbers[block.id]
    scope.add(block.number, new, f"{block.id}")
    if block.erratum and block.changes and (change := _CHANGE.search(block.changes)):
        scope.add(change["new"], new, f"{block.id} as its erratum corrects it")


def _bound(
    scope: _Scope,
    bound: str,
    inputs: dict[str, Number],
    numbers: dict[str, Number],
    what: str,
) -> None:
    if bound.startswith("@"):
        quoted = scope.exam.number(bound[1:])
        if quoted is not None:
            scope.add(quoted.number, numbers[quoted.id], what)
        return
    inp = scope.exam.input(bound)
    if inp is not None:
        scope.add(inp.number, inputs.get(inp.name, inp.number), what)


def _bindings(block: Block) -> Iterator[str]:
    if isinstance(block, EquationBlock):
        for line in block.lines:
            yield from line.bindings
    elif isinstance(block, Prose | ClaimBlock):
        for relation in block.relations:
            yield from relation.bindings


def _single_digits(exam: Exam, block: Block, scope: _Scope) -> None:
    """A one-digit value the variant changes must be written once in its block: the
    accounting exempts one-digit numbers (exponents, coefficients), so a second one could
    be any of them."""
    changed = {old for old, new in scope.mapping.items() if len(old) == 1 and old != new}
    if not changed:
        return
    texts = [text for text, _ in block.quoting()]
    if isinstance(block, EquationBlock):
        texts += [c for line in block.lines for c in line.corrections.values()]
    for old in sorted(changed):
        count = sum(1 for text in texts for m in quoted_spans(text) if _standalone(m, old, text))
        if count > 1:
            raise DocumentError(
                exam.path,
                block.location.line,
                f"{old} ({scope.what[old]}) is written {count} times here, and a one-digit "
                "number may be an exponent or a coefficient: the variant cannot tell which "
                f"{old} to change; write the other {old} in words, or quote {scope.what[old]} "
                "in a sentence of its own",
            )


def written_as_number(match: re.Match[str], text: str) -> bool:
    """Whether a number the accounting sees in ``text`` is written as a number of the
    exam (not in a subscript or power, not the 10 of a power of ten)."""
    return _standalone(match, match.group().lstrip("+-"), text)


def _standalone(match: re.Match[str], old: str, text: str) -> bool:
    """Whether ``match`` writes ``old`` as a number of the exam: not in a subscript or a
    power (``V_{f,10}``, ``V^2``), which name and shape symbols, and not the 10 of a
    power of ten."""
    after = text[match.end() :].lstrip()
    power_of_ten = old == "10" and _EXPONENT.match(after) is not None  # 10^{3}, not 10^\circ
    return (
        match.group().lstrip("+-") == old
        and not power_of_ten
        and not _scripted(text[: match.start()])
    )


def _scripted(before: str) -> bool:
    """Whether what follows ``before`` stands in a subscript or superscript."""
    if before.rstrip("{").endswith(("^", "_")):
        return True
    depth = 0
    for index in range(len(before) - 1, -1, -1):
        if before[index] == "}":
            depth += 1
        elif before[index] == "{":
            if depth == 0:
                return index > 0 and before[index - 1] in "^_"
            depth -= 1
    return False


def _replace(text: str, mapping: Mapping, spans: Sequence[re.Match[str]]) -> str:
    out, at = [], 0
    for match in spans:
        written = match.group().lstrip("+-")
        digits = quoted_number(written)
        if digits != written:  # 4.52 \cdot 10^{3}: the mantissa is rewritten, the power kept
            mantissa, _, power = mapping.get(digits, "").partition("e")
            if not power or int(power) != Number(digits).power:
                continue
            start = match.end() - len(written)
            out += [text[at:start], mantissa]
            at = start + len(re.match(r"\d+(?:\.\d+)?", written)[0])  # type: ignore[index]
            continue
        if digits not in mapping or not _standalone(match, digits, text):
            continue
        start = match.end() - len(digits)
        new, taken = placed(mapping[digits], text[match.end() :])
        out += [text[at:start], new]
        at = match.end() + taken
    return "".join(out) + text[at:]


def renumbered(text: str, mapping: Mapping) -> str:
    """``text`` with each number the mapping names written anew, and the reasons of its
    ``unchecked`` bindings too; labels, list markers and addresses untouched."""
    text = _replace(text, mapping, list(quoted_spans(text)))
    return BINDING.sub(lambda m: renumbered_bindings(m.group(), mapping), text)


def renumbered_bindings(text: str, mapping: Mapping) -> str:
    """Bindings ``a | unchecked reason | @id``, with the numbers of each reason renumbered
    (names such as ``step[2]`` are not numbers of the exam)."""
    pieces = text.split("|")
    for index, piece in enumerate(pieces):
        if piece.lstrip("{= ").startswith("unchecked"):  # labels such as (12) kept
            pieces[index] = _replace(piece, mapping, list(quoted_spans(piece)))
    return "|".join(pieces)
