"""Whether a mutant was caught, by its verdicts beside the original's.

A mutant's check is paired with the original's at the same place (its kind, its line, its
index among the relations of its block and its pair), not by id: an edited inline
relation gets a new id (a digest of its LaTeX), and a label names an equation's checks.
A check at a mutated line (anywhere, for the classes of :data:`.kinds.ANYWHERE`; for a
derivation edit, a step or a check that rests on the edited module) is caught when it got
worse: verified, an input or unchecked to an erratum or failed, an erratum to failed. A
check that could not finish (a time limit, a killed worker) got worse by no finding: the
mutant is not caught by it. A mutant whose verdicts check less than the original's
(verified to unchecked or an input) is *weakened*: plain ``verify`` passes it, ``verify
--changed`` warns of it. A survivor is *within stated precision* only with the intervals
that allow it, computed; *equivalent* only with the evidence that it says the same.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from reentry_exams.checks.lapsed import lapsed
from reentry_exams.checks.verdict import Check
from reentry_exams.derive.equivalence import equivalent
from reentry_exams.derive.registry import Registry
from reentry_exams.document.exam import Exam
from reentry_exams.document.model import ClaimBlock, NumberBlock
from reentry_exams.errors import ReadingError
from reentry_exams.latex.reading import read_equation
from reentry_exams.output.findings import lapsed_sentence

from .kinds import ANYWHERE, Mutant, Outcome

__all__ = ("Checked", "judge")

Record = dict[str, Any]
"""A check as verification.json has it."""

_WORSE = {"failed": {"verified", "input", "unchecked", "erratum", None}}
_WORSE["erratum"] = {"verified", "input", "unchecked", None}
_WEAKER = {"unchecked": {"verified", "erratum", "input"}, "input": {"verified", "erratum"}}
_NUMBERS = frozenset({"answer", "input", "digit", "unit", "erratum"})


@dataclass(frozen=True)
class Checked:
    """What checking one document (or one copy of the project) gave."""

    records: list[Record] = field(default_factory=list)
    checks: list[Check] = field(default_factory=list)
    """The verdicts as objects, where the run was in this process (for what ``verify
    --changed`` would say)."""
    exam: Exam | None = None
    malformed: tuple[int, tuple[int, ...], str] | None = None
    """A document that did not read: (line, related lines, message)."""
    refused: str | None = None
    """Derivations that did not load: the message (``derivations/x.py:12: ...``)."""
    unfinished: str | None = None
    """Why the run could not finish."""


def _line(record: Record) -> int | None:
    _, _, line = str(record["where"]).rpartition(":")
    return int(line) if line.isdigit() else None


def _place(record: Record) -> tuple[Any, ...]:
    line = _line(record)
    if line is None:
        return (record["kind"], record["id"])
    return (record["kind"], line, record.get("line"), record.get("pair"))


def _finished(record: Record) -> bool:
    detail = str(record.get("detail", ""))
    return "timed out after" not in detail and "could not finish" not in detail


def _bound(mutant: Mutant, base: Exam, registry: Registry) -> Callable[[Record], bool]:
    """Which checks a mutant's mistake may show in: a derivation edit's, the steps and the
    checks resting on the edited module; another's, those at its lines (or anywhere)."""
    if mutant.module is not None:
        module = mutant.module.removeprefix("derivations/").removesuffix(".py")
        owned = {name for name, owner in registry.modules.items() if owner == module}
        tests = {
            b.location.line
            for b in base.blocks
            if isinstance(b, ClaimBlock) and (b.test or "").split(".")[0] == module
        }
        return lambda r: (
            r["kind"] == "step"
            or r.get("derivation") in owned
            or str(r.get("formula") or "").split(".")[0] == module
            or (r["kind"] == "claim" and _line(r) in tests)
        )
    if mutant.kind in ANYWHERE:
        return lambda r: True
    return lambda r: _line(r) in mutant.lines


def _caught_malformed(mutant: Mutant, checked: Checked) -> Outcome | None:
    if checked.malformed is None:
        return None
    line, related, message = checked.malformed
    if mutant.kind in ANYWHERE or {line, *related} & set(mutant.lines):
        return Outcome(mutant, "caught", f"malformed at line {line}: {message}")
    return Outcome(mutant, "survived", f"malformed elsewhere, line {line}: {message}")


def _weakened(mutant: Mutant, base: Checked, checked: Checked, weaker: list[Record]) -> Outcome:
    shown = ", ".join(f"{r['id']} {r['status']}" for r in weaker)
    warned = [
        lapsed_sentence(item)
        for item in lapsed(base.checks, checked.checks, "the original")
        if item.check.place[1] in mutant.lines
    ]
    changed = f"verify --changed warns: {'; '.join(warned)}" if warned else "no lapse found"
    return Outcome(mutant, "weakened", f"{shown}; {changed}")


def judge(
    mutant: Mutant,
    base: Checked,
    checked: Checked,
    registry: Registry,
    twin: Checked | None = None,
) -> Outcome:
    """Whether ``mutant`` (checked as ``checked``) was caught, beside the original
    (``base``); a cover-up's ``twin`` is its mistake not covered up."""
    if checked.unfinished is not None:
        return Outcome(mutant, "survived", f"the run could not finish: {checked.unfinished}")
    if checked.refused is not None:
        if mutant.module is not None and f"{mutant.module}:" in checked.refused:
            return Outcome(mutant, "caught", f"derivations refused to load: {checked.refused}")
        return Outcome(mutant, "survived", f"refused elsewhere: {checked.refused}")
    malformed = _caught_malformed(mutant, checked)
    if malformed is not None:
        return malformed
    if base.exam is None:
        raise ValueError("the original did not read")
    if twin is not None:
        uncovered = judge(mutant.twin or mutant, base, twin, registry)
        if uncovered.result != "caught":
            return Outcome(
                mutant,
                "survived",
                f"its twin, not covered up, is not caught either: {uncovered.reason}",
            )
    by_place = {_place(r): r for r in base.records}
    by_id = {r["id"]: r for r in base.records}
    bound = _bound(mutant, base.exam, registry)
    paired = [
        (by_place.get(_place(r)) or by_id.get(r["id"]), r) for r in checked.records if bound(r)
    ]
    worse = [
        (b, r) for b, r in paired if (b["status"] if b else None) in _WORSE.get(r["status"], set())
    ]
    # A derivation edit's own steps first: they say where the edit broke the derivation.
    found = sorted(((b, r) for b, r in worse if _finished(r)), key=lambda p: p[1]["kind"] != "step")
    if found:
        b, r = found[0]
        was = f" (was {b['status']})" if b else ""
        return Outcome(mutant, "caught", f"{r['id']} {r['status']}{was}")
    if worse:
        _, r = worse[0]
        return Outcome(mutant, "survived", f"could not finish: {r['id']}: {r['detail']}")
    weaker = [r for b, r in paired if b and b["status"] in _WEAKER.get(r["status"], set())]
    if weaker:
        return _weakened(mutant, base, checked, weaker)
    if mutant.kind in _NUMBERS:
        met = _within(mutant, checked, bound)
        if met is not None:
            return Outcome(mutant, "precision", met)
    same = _equivalent(mutant, base, checked, registry)
    if same is None and mutant.kind == "label":
        same = _retargeted(paired)
    if same is not None:
        return Outcome(mutant, "equivalent", same)
    statuses = sorted({f"{r['id']} {r['status']}" for _, r in paired if _line(r) in mutant.lines})
    return Outcome(mutant, "survived", ", ".join(statuses) or "no check names the line")


def _interval(record: Record, exam: Exam | None) -> tuple[str, float, float] | None:
    """The range a number's verdict compared it with, and what it is: the recomputation's,
    or for a number that quotes an input, that input's value."""
    if record.get("computed_range"):
        low, high = record["computed_range"]
        return "the recomputation spans", float(low), float(high)
    block = next(
        (
            b
            for b in (exam.blocks if exam else ())
            if isinstance(b, NumberBlock) and b.location.line == _line(record)
        ),
        None,
    )
    inp = exam.input(block.input) if exam and block and block.input else None
    if inp is None or block is None:
        return None
    value = float(inp.number.value * inp.unit.factor / block.unit.factor)
    return f"the input {inp.name} is", value, value


def _within(mutant: Mutant, checked: Checked, bound: Callable[[Record], bool]) -> str | None:
    """The intervals by which each number the mutant changed (for an input: each number
    that reads it) still meets its recomputation; None unless each does."""
    if mutant.input is not None:
        own = [
            r
            for r in checked.records
            if any(i.get("source_ref") == mutant.input for i in r.get("inputs", ()))
        ]
    else:
        own = [r for r in checked.records if r["kind"] == "answer" and bound(r)]
    shown = []
    for record in own:
        claimed, computed = record.get("claimed_interval"), _interval(record, checked.exam)
        if not claimed or computed is None:
            return None
        what, bottom, top = computed
        low, high = max(claimed[0], bottom), min(claimed[1], top)
        if low > high:
            return None
        spans = f"{bottom:.6g}" if bottom == top else f"[{bottom:.6g}, {top:.6g}]"
        shown.append(
            f"{record['claimed_text']} stands for [{claimed[0]:.6g}, {claimed[1]:.6g}], "
            f"{what} {spans}: they meet on [{low:.6g}, {high:.6g}]"
        )
    return "; ".join(shown) or None


def _equivalent(mutant: Mutant, base: Checked, checked: Checked, registry: Registry) -> str | None:
    """The evidence that the mutant says what the original says, or None."""
    if mutant.module is not None:
        keys = ("id", "status", "latex", "computed", "detail")
        seen = [{k: r.get(k) for k in keys} for r in checked.records]
        if seen == [{k: r.get(k) for k in keys} for r in base.records]:
            return "every verdict, each step's result included, reads as the original's"
        return None
    if mutant.latex is None or base.exam is None:
        return None
    table = base.exam.symbols
    try:
        old, new = (read_equation(latex, table) for latex in mutant.latex)
    except ReadingError:
        return None
    if old.undeclared or new.undeclared or len(old.pairs()) != len(new.pairs()):
        return None
    positive = registry.all_positive
    if all(equivalent(a, b, 20, positive) for a, b in zip(old.pairs(), new.pairs(), strict=True)):
        return "the changed line says the same, pair by pair"
    return None


def _retargeted(paired: list[tuple[Record | None, Record]]) -> str | None:
    """For bindings' targets exchanged: the evidence that each line still holds against the
    target it now names, or None."""
    moved = [(b, r) for b, r in paired if b is not None and b.get("step") != r.get("step")]
    if not moved or any(b["status"] != r["status"] for b, r in paired if b is not None):
        return None
    shown = ", ".join(f"{r['id']} holds against {r['step']} (was {b['step']})" for b, r in moved)
    return f"each line still holds against the target it now names: {shown}"
