"""Mistakes planted in a solution document, the way a student editing it would make them.

Each :class:`Mutant` is the whole document with one change, in one of seven classes:
a sign flipped in an equation line, a declared symbol swapped for another, the form of
a term changed (an exponent, a factor 2 added or dropped, a fraction inverted), a quoted
answer changed by 1-5 % (in the text and its directive alike), an input changed by
2-5 %, a true/false answer flipped, an inline relation of the prose altered.

:func:`judge` checks a mutant and says whether it was caught: a check at a mutated line
(any line, for an input) got worse, or the document became malformed at a mutated line.
A survivor is put in one of two categories the engine cannot and should not see, with
the evidence: *within stated precision* (the changed number still meets the
recomputation by the interval rule) and *equivalent* (the changed equation still says
the same, pair by pair); any other survivor is a hole.
"""

from __future__ import annotations

import random
from collections.abc import Iterator
from dataclasses import dataclass, field
from decimal import Decimal
from pathlib import Path

from reentry_exams.checks.exam import check_exam
from reentry_exams.checks.verdict import Check, Status
from reentry_exams.derive.equivalence import equivalent
from reentry_exams.derive.registry import Registry
from reentry_exams.document import read_document
from reentry_exams.document.exam import Exam
from reentry_exams.document.model import ClaimBlock, EquationBlock, NumberBlock, Prose
from reentry_exams.errors import DocumentError, ReadingError
from reentry_exams.latex.reading import read_equation
from reentry_exams.latex.symbols import SymbolTable
from reentry_exams.latex.tokens import GREEK, canonical, latex_tokens, split_chain

__all__ = ("CLASSES", "Mutant", "Outcome", "judge", "mutants")

CLASSES = {
    "sign": "a sign flipped in an equation line",
    "symbol": "a declared symbol swapped for another",
    "form": "an exponent changed, a factor 2 added or dropped, a fraction inverted",
    "answer": "a quoted answer changed by 1-5 %",
    "input": "an input changed by 2-5 %",
    "truth": "a true/false answer flipped",
    "relation": "an inline relation of the prose altered",
}
_WORSE = {Status.VERIFIED: 0, Status.INPUT: 0, Status.UNCHECKED: 0, Status.ERRATUM: 1}


@dataclass(frozen=True)
class Mutant:
    kind: str
    """One of :data:`CLASSES`."""
    description: str
    text: str
    """The whole mutated document."""
    lines: tuple[int, ...]
    """The (1-based) lines it changed."""
    latex: tuple[str, str] | None = None
    """For an equation or relation: the line before and after, to tell an equivalent mutant."""


@dataclass(frozen=True)
class Outcome:
    mutant: Mutant
    result: str
    """``caught``, ``precision`` (within stated precision), ``equivalent`` or ``survived``."""
    reason: str


# -- operators on one line of TeX -------------------------------------------------------------


def _atoms(latex: str, table: SymbolTable) -> Iterator[tuple[int, int, str]]:
    """(start, end, canonical) of each declared symbol written in ``latex`` (character offsets)."""
    tokens = latex_tokens(latex)
    index = 0
    while index < len(tokens):
        token, start = tokens[index]
        if (len(token) == 1 and token.isalpha()) or token in GREEK:
            end = index + 1
            if end < len(tokens) and tokens[end][0] == "_":
                end += 1
                if end < len(tokens) and tokens[end][0] == "{":
                    depth = 0
                    while end < len(tokens):
                        depth += {"{": 1, "}": -1}.get(tokens[end][0], 0)
                        end += 1
                        if depth == 0:
                            break
                else:
                    end += 1
            stop = tokens[end - 1][1] + len(tokens[end - 1][0])
            entry = table.lookup(latex[start:stop])
            if entry is not None:
                yield start, stop, canonical(entry.latex)
            index = end
            continue
        index += 1


def _signs(latex: str) -> Iterator[str]:
    for token, offset in latex_tokens(latex):
        if token in "+-":
            yield latex[:offset] + ("-" if token == "+" else "+") + latex[offset + 1 :]


def _swaps(latex: str, table: SymbolTable) -> Iterator[str]:
    entries = table.entries
    for start, stop, key in _atoms(latex, table):
        own = next(e for e in entries if canonical(e.latex) == key)
        alike = [e for e in entries if e.unit.dimension == own.unit.dimension and e is not own]
        others = alike or [e for e in entries if e is not own]
        if others:
            swap = others[(entries.index(own)) % len(others)]
            yield latex[:start] + swap.latex + latex[stop:]


def _forms(latex: str, table: SymbolTable) -> Iterator[str]:
    tokens = latex_tokens(latex)
    for index, (token, offset) in enumerate(tokens):
        after = tokens[index + 1] if index + 1 < len(tokens) else None
        if token == "^" and after is not None and after[0].isdigit():
            yield latex[: after[1]] + str(int(after[0]) + 1) + latex[after[1] + len(after[0]) :]
        if token == "2" and after is not None and (after[0].isalpha() or after[0] in GREEK):
            yield latex[:offset] + latex[offset + 1 :]  # a factor 2 dropped
        if token == r"\frac":
            groups = _groups(latex, offset + len(token))
            if groups is not None:
                (a, b), (c, d) = groups
                yield latex[:a] + latex[c:d] + latex[b:c] + latex[a:b] + latex[d:]
    for start, _, _ in list(_atoms(latex, table))[:2]:
        yield latex[:start] + "2 " + latex[start:]  # a factor 2 added


def _groups(latex: str, at: int) -> tuple[tuple[int, int], tuple[int, int]] | None:
    """The two brace groups of a ``\\frac`` starting at ``at``: ((start, end), (start, end))."""
    spans = []
    position = at
    for _ in range(2):
        while position < len(latex) and latex[position].isspace():
            position += 1
        if position >= len(latex) or latex[position] != "{":
            return None
        depth, start = 0, position
        for position in range(start, len(latex)):
            depth += {"{": 1, "}": -1}.get(latex[position], 0)
            if depth == 0:
                break
        spans.append((start, position + 1))
        position += 1
    return spans[0], spans[1]


# -- the mutants of a document -----------------------------------------------------------------


def _replace_line(text: str, line: int, new: str) -> str:
    lines = text.split("\n")
    lines[line - 1] = new
    return "\n".join(lines)


def _scaled(written: str, percent: float) -> str:
    """``written`` times ``1 + percent/100``, with as many decimals (one more if that
    would not change it)."""
    value = Decimal(written)
    places = -value.as_tuple().exponent  # type: ignore[operator]
    for extra in range(4):
        quantum = Decimal(1).scaleb(-(places + extra))
        shown = (value * Decimal(str(1 + percent / 100))).quantize(quantum)
        if shown != value:
            return str(shown)
    return str(value + 1)


def _equation_lines(exam: Exam) -> Iterator[tuple[str, int, tuple[str, ...]]]:
    for block in exam.blocks:
        if isinstance(block, EquationBlock):
            for line in block.lines:
                yield line.latex, line.location.line, line.bindings


def _checked(original: str, variant: str, bindings: tuple[str, ...]) -> bool:
    """Whether a change touches an equation of the chain the document has checked: a change
    inside what it leaves unchecked, with its reason, is no mistake the checker could see;
    nor is one in an equation bound to ``input <name>``, which checks its number only (a
    changed input is the input class's)."""
    old, new = split_chain(original), split_chain(variant)
    if len(old) != len(new):
        return True
    changed = [i for i, (a, b) in enumerate(zip(old, new, strict=True)) if a != b]
    if len(bindings) == 1:
        return not bindings[0].startswith(_ALGEBRA_UNCHECKED)
    pairs = {p for i in changed for p in (i - 1, i) if 0 <= p < len(bindings)}
    return any(not bindings[p].startswith(_ALGEBRA_UNCHECKED) for p in pairs)


#: Bindings that leave an equation's algebra unchecked.
_ALGEBRA_UNCHECKED = ("unchecked", "input ")


def _mutate_lines(exam: Exam, text: str, kind: str) -> Iterator[Mutant]:
    raw = text.split("\n")
    for latex, line, bindings in _equation_lines(exam):
        if kind == "sign":
            variants = _signs(latex)
        elif kind == "symbol":
            variants = _swaps(latex, exam.symbols)
        else:
            variants = _forms(latex, exam.symbols)
        for variant in (v for v in variants if _checked(latex, v, bindings)):
            changed = raw[line - 1].replace(latex, variant, 1)
            yield Mutant(
                kind,
                f"{latex!r} -> {variant!r}",
                _replace_line(text, line, changed),
                (line,),
                (latex, variant),
            )


def _mutate_answers(exam: Exam, text: str, chooser: random.Random) -> Iterator[Mutant]:
    raw = text.split("\n")
    blocks = list(exam.blocks)
    for index, block in enumerate(blocks):
        if not isinstance(block, NumberBlock) or block.formula is None:
            continue
        before = next(b for b in reversed(blocks[:index]) if not isinstance(b, NumberBlock))
        number = block.number.text
        new = _scaled(number, chooser.uniform(1, 5) * chooser.choice((-1, 1)))
        quoted = block.quoted.replace(number, new, 1)
        at = next((n for t, n in before.quoting() if block.quoted in t), None)
        if at is None:
            continue
        mutated = _replace_line(text, at, raw[at - 1].replace(block.quoted, quoted, 1))
        directive = block.location.line
        mutated = _replace_line(mutated, directive, raw[directive - 1].replace(number, new, 1))
        yield Mutant("answer", f"{block.id}: {block.quoted} -> {quoted}", mutated, (at, directive))


def _used_inputs(exam: Exam) -> set[str]:
    used = set()
    for block in exam.blocks:
        if isinstance(block, NumberBlock):
            used |= {block.input or ""} | {bound for _, bound in block.arguments}
        lines = block.lines if isinstance(block, EquationBlock) else ()
        relations = block.relations if isinstance(block, Prose | ClaimBlock) else ()
        for bindings in [line.bindings for line in lines] + [r.bindings for r in relations]:
            used |= {b.removeprefix("input ").strip() for b in bindings if b.startswith("input ")}
    return used


def _mutate_inputs(exam: Exam, text: str, chooser: random.Random) -> Iterator[Mutant]:
    raw = text.split("\n")
    for inp in exam.inputs:
        if inp.name not in _used_inputs(exam):
            continue  # a figure's assumption: no check can see it
        new = _scaled(inp.number.text, chooser.uniform(2, 5) * chooser.choice((-1, 1)))
        line = inp.location.line
        cells = raw[line - 1].split("|")
        cells[1] = cells[1].replace(inp.number.text, new, 1)
        yield Mutant(
            "input",
            f"{inp.name}: {inp.number.text} -> {new}",
            _replace_line(text, line, "|".join(cells)),
            (line,),
        )


def _mutate_truths(exam: Exam, text: str) -> Iterator[Mutant]:
    raw = text.split("\n")
    for block in exam.blocks:
        if isinstance(block, ClaimBlock) and block.answer and block.test:
            flipped = "True" if block.answer == "False" else "False"
            line = next(
                n
                for n in range(block.location.line, len(raw) + 1)
                if raw[n - 1].startswith(":answer:")
            )
            # The claim's verdict names the claim: its directive's line.
            yield Mutant(
                "truth",
                f"{block.part}: {block.answer} -> {flipped}",
                _replace_line(text, line, f":answer: {flipped}"),
                (line, block.location.line),
            )


def _mutate_relations(exam: Exam, text: str) -> Iterator[Mutant]:
    raw = text.split("\n")
    for block in exam.blocks:
        if not isinstance(block, Prose | ClaimBlock):
            continue
        for relation in block.relations:
            line = relation.location.line
            variants = [
                v
                for v in (*_signs(relation.latex), *_swaps(relation.latex, exam.symbols))
                if _checked(relation.latex, v, relation.bindings)
            ][:3]
            for variant in variants:
                changed = raw[line - 1].replace(f"${relation.latex}$", f"${variant}$", 1)
                yield Mutant(
                    "relation",
                    f"{relation.latex!r} -> {variant!r}",
                    _replace_line(text, line, changed),
                    (line,),
                    (relation.latex, variant),
                )


def mutants(exam: Exam, text: str, per_class: int = 40, seed: int = 2013) -> list[Mutant]:
    """Up to ``per_class`` mutants of each class, drawn with a fixed seed (runs agree)."""
    chooser = random.Random(seed)
    every: dict[str, list[Mutant]] = {
        kind: list(_mutate_lines(exam, text, kind)) for kind in ("sign", "symbol", "form")
    }
    every["answer"] = list(_mutate_answers(exam, text, chooser))
    every["input"] = list(_mutate_inputs(exam, text, chooser))
    every["truth"] = list(_mutate_truths(exam, text))
    every["relation"] = list(_mutate_relations(exam, text))
    chosen = []
    for kind in CLASSES:
        found = every[kind]
        chosen += found if len(found) <= per_class else chooser.sample(found, per_class)
    return chosen


# -- judging a mutant ---------------------------------------------------------------------------


@dataclass
class Baseline:
    """The verdicts of the unmutated document, by the line they name."""

    registry: Registry
    root: Path
    path: Path
    checks: list[Check] = field(default_factory=list)


def _checks(exam: Exam, registry: Registry, root: Path) -> list[Check]:
    return [c for _, block in check_exam(exam, registry, root) for c in block]


def baseline(registry: Registry, root: Path, path: Path) -> Baseline:
    exam = read_document(path, registry)
    return Baseline(registry, root, path, _checks(exam, registry, root))


def _worse(before: Check | None, after: Check) -> bool:
    if after.status is Status.FAILED:
        return before is None or before.status is not Status.FAILED
    if after.status is Status.ERRATUM:
        return before is None or _WORSE.get(before.status, 1) < 1
    return False


def _equivalent_lines(mutant: Mutant, table: SymbolTable, positive: tuple) -> bool:  # type: ignore[type-arg]
    if mutant.latex is None:
        return False
    try:
        old, new = (read_equation(latex, table) for latex in mutant.latex)
    except ReadingError:
        return False
    if old.undeclared or new.undeclared or len(old.pairs()) != len(new.pairs()):
        return False
    return all(
        equivalent(a, b, 20, positive) for a, b in zip(old.pairs(), new.pairs(), strict=True)
    )


def judge(mutant: Mutant, base: Baseline, folder: Path) -> Outcome:
    """Check ``mutant``, written under ``folder`` as the baseline's document is under its
    root (so that every check names the same file and lines)."""
    path = folder / base.path.relative_to(base.root)
    path.parent.mkdir(parents=True, exist_ok=True)
    for sibling in base.path.parent.glob(base.path.stem + ".*"):
        if sibling.suffix != ".md":
            (path.parent / sibling.name).write_bytes(sibling.read_bytes())
    path.write_text(mutant.text, encoding="utf-8")
    try:
        exam = read_document(path, base.registry)
    except DocumentError as error:
        if {error.line, *error.related} & set(mutant.lines):
            return Outcome(mutant, "caught", f"malformed: {error.message}")
        return Outcome(
            mutant, "survived", f"malformed elsewhere, line {error.line}: {error.message}"
        )
    checks = _checks(exam, base.registry, folder)
    before = {c.id: c for c in base.checks}
    named = {str(line) for line in mutant.lines}
    worse = [
        c
        for c in checks
        if _worse(before.get(c.id), c)
        and (mutant.kind == "input" or c.where.rsplit(":", 1)[-1] in named)
    ]
    if worse:
        return Outcome(mutant, "caught", f"{worse[0].id} {worse[0].status}")
    if mutant.kind in ("answer", "input"):
        own = [c for c in checks if c.where.rsplit(":", 1)[-1] in named and c.kind == "answer"]
        shown = "; ".join(
            f"{c.claimed_text} stands for {c.claimed_interval}, the recomputation spans "
            f"{c.computed_range}"
            for c in own
            if c.claimed_interval and c.computed_range
        )
        return Outcome(mutant, "precision", shown or "every check that uses it still meets it")
    positive = base.registry.all_positive
    if _equivalent_lines(mutant, exam.symbols, positive):
        return Outcome(mutant, "equivalent", "the changed line says the same, pair by pair")
    statuses = sorted({f"{c.id} {c.status}" for c in checks if c.where.rsplit(":", 1)[-1] in named})
    return Outcome(mutant, "survived", ", ".join(statuses) or "no check names the line")
