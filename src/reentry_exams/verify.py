"""Check a document: every equation against its derivation, every number against a recomputation.

A quoted number is verified when the interval of its last digit meets the range
of the recomputation over the intervals of the rounded values it was computed
from. There is no tolerance of any other kind.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from functools import partial
from pathlib import Path
from typing import Any

import mpmath
import sympy as sp
from mpmath import iv

from .derivation import Formula
from .equivalence import equivalent, vanishes
from .errors import CheckTimeout, ReadingError
from .model import ClaimBlock, EquationBlock, EquationLine, Exam, NumberBlock
from .numbers import Number, evaluate_interval, evaluate_point, meets
from .reading import Reading, read_equation
from .registry import Registry
from .timelimit import DEFAULT_LIMIT, within
from .units import parse_unit, same_dimension
from .verdicts import Check, Status

__all__ = ("verify_exam", "verify_steps")

_BINDING = re.compile(r"^(?P<derivation>[\w-]+)/(?P<step>[\w-]+)(?:\[(?P<line>\d+)\])?$")


def _slug(text: str) -> str:
    return re.sub(r"[^\w.]+", "-", text).strip("-")


def _float(value: object) -> float:
    return float(mpmath.mpf(value))


def _range(value: iv.mpf) -> tuple[float, float]:
    return (_float(value.a), _float(value.b))


class _Verifier:
    def __init__(self, exam: Exam, registry: Registry, root: Path, limit: float) -> None:
        self.exam = exam
        self.registry = registry
        self.root = root
        self.limit = limit
        self.numbers: dict[str, Check] = {}

    # -- numbers --------------------------------------------------------------------

    def value_of(self, bound: str) -> tuple[iv.mpf, mpmath.mpf, str]:
        return value_of(self.exam, bound)

    def formula_env(
        self, block: NumberBlock, formula: Formula
    ) -> tuple[dict[sp.Symbol, iv.mpf], dict[sp.Symbol, mpmath.mpf], list[str]]:
        by_name = {str(s): s for s in formula.arguments}
        ranges, points, used = {}, {}, []
        for name, bound in block.arguments:
            if name not in by_name:
                raise KeyError(
                    f"formula {block.formula} takes no argument {name!r} "
                    f"(it takes {', '.join(by_name)})"
                )
            interval, point, description = self.value_of(bound)
            ranges[by_name[name]], points[by_name[name]] = interval, point
            # "V_E = 8000 m/s (exact)" names itself; "gamma_E = gamma_E_rad = ..." says more.
            used.append(
                description if description.startswith(f"{name} = ") else f"{name} = {description}"
            )
        missing = sorted(set(by_name) - {n for n, _ in block.arguments})
        if missing:
            raise KeyError(f"formula {block.formula} also needs {', '.join(missing)}")
        return ranges, points, used

    def check_number(self, block: NumberBlock) -> Check:
        common: dict[str, Any] = dict(
            id=f"answer-{block.id}",
            kind="answer",
            ref=block.ref,
            where=block.location.where(self.root),
            claimed=_float(block.number.rational()),
            claimed_text=block.number.text,
            claimed_interval=_range(block.number.interval()),
            unit=block.unit.text or "1",
        )
        if block.unchecked is not None:
            return Check(status=Status.UNCHECKED, detail=block.unchecked, **common)
        if block.input is not None:
            inp = self.exam.input(block.input)
            assert inp is not None
            if inp.kind == "rounded" and inp.rounds is not None:
                return self.check_rounding(block, inp.rounds, common)
            same = (
                inp.number.rational() * inp.unit.factor
                == block.number.rational() * block.unit.factor
            )
            if not same:
                return Check(
                    status=Status.FAILED,
                    detail=f"the input {inp.name} is {inp.number.text} {inp.unit.text}, "
                    f"the document writes {block.quoted}",
                    **common,
                )
            return Check(
                status=Status.INPUT, detail=f"{inp.name}: {inp.provenance} ({inp.kind})", **common
            )
        if block.same_as is not None:
            earlier = self.exam.number(block.same_as)
            assert earlier is not None
            same = (
                earlier.number.text.lstrip("+") == block.number.text.lstrip("+")
                and same_dimension(earlier.unit.dimension, block.unit.dimension)
                and earlier.unit.factor == block.unit.factor
            )
            status = Status.VERIFIED if same else Status.FAILED
            earlier_status = self.numbers.get(earlier.id)
            note = f" (that number is {earlier_status.status})" if earlier_status else ""
            return Check(
                status=status, detail=f"repeats {earlier.quoted} of {earlier.ref}{note}", **common
            )
        formula = self.registry.formulas.get(block.formula or "")
        if formula is None:
            return Check(
                status=Status.FAILED,
                detail=f"no formula {block.formula!r} in derivations/",
                **common,
            )
        try:
            ranges, points, used = self.formula_env(block, formula)
            computed_range = within(
                self.limit, lambda: evaluate_interval(formula.expression, ranges)
            )
            computed = within(self.limit, lambda: evaluate_point(formula.expression, points))
        except (KeyError, ValueError, ZeroDivisionError, CheckTimeout) as error:
            return Check(status=Status.FAILED, detail=str(error), **common)
        unit = parse_unit(formula.unit)
        if not same_dimension(unit.dimension, block.unit.dimension):
            return Check(
                status=Status.FAILED,
                detail=f"{formula.name} gives {formula.unit}, "
                f"the document quotes {block.unit.text}",
                **common,
            )
        scale = _iv(block.unit.factor)
        quoted = block.number.interval() * scale
        agrees = meets(quoted, computed_range)
        in_quoted_unit = computed / _mp(block.unit.factor)
        corrected = block.number.round_like(in_quoted_unit)
        relative = (
            abs(_float(in_quoted_unit) - _float(block.number.rational()))
            / abs(_float(in_quoted_unit))
            if _float(in_quoted_unit)
            else 0.0
        )
        detail = (
            f"${sp.latex(formula.result)} = {sp.latex(formula.expression)}$ "
            f"({formula.source}) with " + "; ".join(used)
        )
        extra: dict[str, Any] = dict(
            computed=_float(in_quoted_unit), computed_range=_range(computed_range / scale)
        )
        if agrees and block.erratum is None:
            return Check(status=Status.VERIFIED, detail=detail, **common, **extra)
        if agrees:
            return Check(
                status=Status.FAILED,
                detail=f"an erratum is recorded, but the number verifies: {detail}",
                **common,
                **extra,
            )
        status = Status.ERRATUM if block.erratum else Status.FAILED
        why = (
            block.erratum
            or "the document and the recomputation disagree, and no erratum is recorded"
        )
        return Check(
            status=status,
            corrected=corrected,
            detail=f"{why}. Recomputed {corrected} (relative difference {relative:.2%}): {detail}",
            **common,
            **extra,
        )

    def check_rounding(
        self, block: NumberBlock, rounds: tuple[Number, object], common: dict[str, Any]
    ) -> Check:
        exact_number, exact_unit = rounds
        exact = exact_number.rational() * exact_unit.factor  # type: ignore[attr-defined]
        quoted = block.number.interval() * _iv(block.unit.factor)
        value = _iv(exact)
        status = Status.VERIFIED if meets(quoted, value) else Status.FAILED
        shown = _mp(exact / block.unit.factor)
        return Check(
            status=status,
            computed=_float(shown),
            computed_range=(_float(shown), _float(shown)),
            detail=f"rounding of {exact_number.text} {exact_unit.text} = "  # type: ignore[attr-defined]
            f"{mpmath.nstr(shown, 8)} {block.unit.text}",
            corrected=None if status is Status.VERIFIED else block.number.round_like(shown),
            **common,
        )

    # -- equations ------------------------------------------------------------------

    @property
    def positive(self) -> tuple[sp.Expr, ...]:
        """What any derivation declares positive, for checks bound to no single one."""
        return tuple(p for d in self.registry.derivations.values() for p in d.positive)

    def target(self, binding: str) -> tuple[sp.Eq | None, dict[sp.Expr, sp.Expr]]:
        match = _BINDING.match(binding)
        if match is None:
            raise KeyError(
                f"binding {binding!r}: expected derivation/step[line], identity, "
                "@number or unchecked <reason>"
            )
        derivation = self.registry.derivations.get(match["derivation"])
        if derivation is None:
            raise KeyError(f"no derivation {match['derivation']!r} in derivations/")
        result = derivation.step(match["step"]).result
        index = int(match["line"] or 0)
        if index >= len(result):
            raise KeyError(f"step {binding} has {len(result)} equations")
        return result[index], self.registry.definitions.get(derivation.name, {})

    def pair_holds(self, reading: Reading, index: int, binding: str) -> tuple[bool, str]:
        if binding.startswith("@"):
            return self.substitution_holds(reading, index, binding[1:])
        pair = reading.pairs()[index]
        if binding == "identity":
            definitions = {k: v for d in self.registry.definitions.values() for k, v in d.items()}
            difference = (pair[0] - pair[1]).subs(definitions).doit()
            if vanishes(difference, self.limit, self.positive):
                return True, "an identity"
            residual = within(self.limit, lambda: sp.simplify(difference))
            return False, f"not an identity: the difference is ${sp.latex(residual)}$"
        target, definitions = self.target(binding)
        assert target is not None
        mine = (pair[0].subs(definitions), pair[1].subs(definitions))
        goal = (target.lhs.subs(definitions), target.rhs.subs(definitions))
        positive = self.registry.derivations[binding.split("/")[0]].positive
        if equivalent(mine, goal, self.limit, positive):
            return True, f"equivalent to {binding}: ${sp.latex(target)}$"
        return False, f"not equivalent to {binding}: ${sp.latex(target)}$"

    def substitution_holds(self, reading: Reading, index: int, id: str) -> tuple[bool, str]:
        """A line that substitutes numbers: with the formula's inputs and result in place, it holds.

        The quoted number and the formula's result symbol become the recomputed
        value, the formula's arguments their values; every other number stays
        as written. What remains must be an identity.
        """
        block = self.exam.number(id)
        if block is None or block.formula is None:
            raise KeyError(f"@{id}: no number with a :formula: has this id")
        formula = self.registry.formulas[block.formula]
        _, points, _ = self.formula_env(block, formula)
        value = formula.expression.subs({s: sp.Float(points[s], 40) for s in points})
        mapping: dict[sp.Expr, sp.Expr] = {s: sp.Float(points[s], 40) for s in points}
        mapping[formula.result] = value
        held = {
            symbol: value if str(symbol).split(" ")[0] == block.number.text else number
            for symbol, number in reading.numbers.items()
        }
        definitions = {k: v for d in self.registry.definitions.values() for k, v in d.items()}
        pair = reading.held_pairs()[index]
        # A side that is one symbol names the result: V_{F,1} = 8000 exp(...).
        sides = [
            value
            if side.is_Symbol and side not in held
            else side.xreplace(held).subs(definitions).subs(mapping)
            for side in pair
        ]
        difference = (sides[0] - sides[1]).doit()
        size = abs(complex(difference.evalf(30))) if not difference.free_symbols else None
        holds = (
            size is not None and size < 1e-20 * max(1.0, abs(complex(value.evalf(30))))
        ) or vanishes(difference, self.limit, self.positive)
        if not holds:
            difference = within(self.limit, lambda: sp.simplify(difference))
        text = f"the substitution of {block.formula} at the values of {block.quoted}"
        return holds, text + (
            " as written" if holds else f" differs by ${sp.latex(sp.N(difference, 6))}$"
        )

    def check_line(self, block: EquationBlock, number: int, line: EquationLine) -> Iterator[Check]:
        where = line.location.where(self.root)
        base = f"equation-{_slug(block.label)}-{number}"
        reading, error = self.read(line.latex)
        pairs = reading.pairs() if reading else [None] * max(1, len(line.bindings))
        if reading and len(pairs) != len(line.bindings):
            yield Check(
                id=f"{base}-1",
                kind="equation",
                ref=block.label,
                where=where,
                line=number,
                pair=1,
                latex=line.latex,
                status=Status.FAILED,
                parsed=_shown(reading),
                detail=f"the line has {len(pairs)} equations but {len(line.bindings)} bindings",
            )
            return
        for index, binding in enumerate(line.bindings):
            pair = pairs[index] if index < len(pairs) else None
            yield self.check_pair(
                block,
                number,
                line,
                index,
                binding,
                reading,
                pair,
                error,
                f"{base}-{index + 1}",
                where,
            )

    def read(self, latex: str) -> tuple[Reading | None, str | None]:
        try:
            return within(self.limit, lambda: read_equation(latex, self.exam.symbols)), None
        except (ReadingError, CheckTimeout) as error:
            return None, f"cannot read the LaTeX: {error}"

    def verdict(
        self, reading: Reading | None, index: int, binding: str, error: str | None
    ) -> tuple[bool, str]:
        if error is not None or reading is None or index >= len(reading.pairs()):
            return False, error or "cannot read the LaTeX"
        if reading.undeclared:
            return (
                False,
                f"undeclared symbols {', '.join(reading.undeclared)} (a misreading or a typo)",
            )
        if reading.dimension_error:
            return False, f"dimensionally inconsistent: {reading.dimension_error}"
        try:
            return self.pair_holds(reading, index, binding)
        except CheckTimeout as timeout:
            return False, f"the equivalence check {timeout}"
        except KeyError as missing:
            return False, str(missing.args[0])

    def check_pair(
        self,
        block: EquationBlock,
        number: int,
        line: EquationLine,
        index: int,
        binding: str,
        reading: Reading | None,
        pair: tuple[sp.Expr, sp.Expr] | None,
        error: str | None,
        id: str,
        where: str,
    ) -> Check:
        common: dict[str, Any] = dict(
            id=id,
            kind="equation",
            ref=block.label,
            where=where,
            line=number,
            pair=index + 1,
            latex=line.latex,
            parsed=_shown_pair(pair),
        )
        if binding.startswith("unchecked"):
            return Check(
                status=Status.UNCHECKED,
                detail=binding.removeprefix("unchecked").strip() or "unchecked",
                **common,
            )
        holds, detail = self.verdict(reading, index, binding, error)
        number_status = self.numbers.get(binding[1:]) if binding.startswith("@") else None
        correction = line.corrections.get(index)
        if correction is None:
            if holds and number_status is not None and number_status.status is Status.ERRATUM:
                return Check(
                    status=Status.ERRATUM,
                    corrected=number_status.corrected,
                    detail=f"{detail}; but the number {number_status.claimed_text} "
                    f"is an erratum: see {number_status.id}",
                    **common,
                )
            return Check(
                status=Status.VERIFIED if holds else Status.FAILED, detail=detail, **common
            )
        if holds:
            return Check(
                status=Status.FAILED,
                detail=f"an erratum is recorded, but the document's equation verifies: {detail}",
                **common,
            )
        fixed, fixed_error = self.read(correction)
        if fixed is not None and len(fixed.pairs()) != 1:
            fixed, fixed_error = None, "a correction is one equation, lhs = rhs"
        fixed_holds, fixed_detail = self.verdict(fixed, 0, binding, fixed_error)
        if not fixed_holds:
            return Check(
                status=Status.FAILED,
                corrected=correction,
                detail=f"{detail}; and the recorded correction does not verify "
                f"either: {fixed_detail}",
                **common,
            )
        return Check(
            status=Status.ERRATUM,
            corrected=correction,
            detail=f"{line.errata[index]} As written: {detail}. Corrected: {fixed_detail}",
            **common,
        )

    # -- claims ---------------------------------------------------------------------

    def check_claim(self, block: ClaimBlock) -> Check:
        common: dict[str, Any] = dict(
            id=f"claim-{_slug(block.part)}",
            kind="claim",
            ref=block.part,
            where=block.location.where(self.root),
            latex=block.reason,
        )
        if block.unchecked is not None:
            return Check(status=Status.UNCHECKED, detail=block.unchecked, **common)
        claim = self.registry.claims.get(block.test or "")
        if claim is None:
            return Check(
                status=Status.FAILED, detail=f"no claim {block.test!r} in derivations/", **common
            )
        try:
            result = within(self.limit, claim.test)
        except CheckTimeout as timeout:
            return Check(status=Status.FAILED, detail=f"{claim.name} {timeout}", **common)
        assumptions = "; ".join(f"{a.name}: {a.statement}" for a in claim.assumptions)
        verdict = "holds" if result.holds else "does not hold"
        detail = f"{claim.statement}: {verdict}. {result.detail} Assumptions: {assumptions}."
        if result.holds:
            status = Status.FAILED if block.erratum else Status.VERIFIED
            return Check(
                status=status,
                detail=("an erratum is recorded, but " if block.erratum else "") + detail,
                **common,
            )
        if block.erratum:
            return Check(status=Status.ERRATUM, detail=f"{block.erratum} {detail}", **common)
        return Check(status=Status.FAILED, detail=detail, **common)

    def run(self, part: str | None = None) -> list[tuple[int, list[Check]]]:
        """The checks of each block (by index) of the kinds in ``part``, or of all blocks."""
        # Numbers first: a line that substitutes a number reports the number's verdict too.
        # Claims use no number, so their part does not compute them again.
        for block in self.exam.blocks if part in (None, "equations") else ():
            if isinstance(block, NumberBlock):
                check = self.check_number(block)
                self.numbers[block.id] = check
        done: list[tuple[int, list[Check]]] = []
        for index, block in enumerate(self.exam.blocks):
            if part is not None and _PARTS.get(type(block)) != part:
                continue
            if isinstance(block, EquationBlock):
                done.append(
                    (
                        index,
                        [
                            c
                            for n, line in enumerate(block.lines, 1)
                            for c in self.check_line(block, n, line)
                        ],
                    )
                )
            elif isinstance(block, NumberBlock):
                done.append((index, [self.numbers[block.id]]))
            elif isinstance(block, ClaimBlock):
                done.append((index, [self.check_claim(block)]))
        return done


#: How an exam's checks split into parts that can run in parallel.
PARTS = ("equations", "claims")
_PARTS: dict[type, str] = {
    EquationBlock: "equations",
    NumberBlock: "equations",
    ClaimBlock: "claims",
}


def value_of(exam: Exam, bound: str) -> tuple[iv.mpf, mpmath.mpf, str]:
    """(interval, point, description) of a :with: value: an input, @number or literal.

    The point is the value as written (a rounded input or a quoted number as the document has
    it); the interval covers its rounding.
    """
    if bound.startswith("@"):
        block = exam.number(bound[1:])
        assert block is not None  # the reader checked it
        si = block.unit.factor
        return (
            block.number.interval() * _iv(si),
            _mp(block.number.rational() * si),
            f"{block.quoted} (quoted at {bound})",
        )
    inp = exam.input(bound)
    if inp is not None:
        si = inp.unit.factor
        exact = _mp(inp.number.rational() * si)
        if inp.kind == "rounded":
            return (
                inp.number.interval() * _iv(si),
                exact,
                f"{inp.name} = {_quantity(inp.number.text, inp.unit.text)} (rounded)",
            )
        return (
            _iv(inp.number.rational() * si),
            exact,
            f"{inp.name} = {_quantity(inp.number.text, inp.unit.text)} ({inp.kind})",
        )
    match = re.match(r"^(?P<n>[+-]?\d+(?:\.\d+)?)\s*(?P<u>.*)$", bound)
    assert match is not None  # the reader checked it
    unit = parse_unit(match["u"] or "1")
    value = Number(match["n"]).rational() * unit.factor
    return _iv(value), _mp(value), f"{bound} (exact)"


def _quantity(number: str, unit: str) -> str:
    return number if unit in ("", "1") else f"{number} {unit}"


def plot_values(exam: Exam, arguments: tuple[tuple[str, str], ...]) -> dict[str, float]:
    """A figure's ``:with:`` values as SI floats, the points the checks use."""
    return {name: float(value_of(exam, bound)[1]) for name, bound in arguments}


def _iv(value: sp.Expr) -> iv.mpf:
    return evaluate_interval(sp.Integer(1) * value, {})


def _mp(value: sp.Expr) -> mpmath.mpf:
    return evaluate_point(sp.Integer(1) * value, {})


def _shown(reading: Reading) -> str:
    return " = ".join(sp.latex(side) for side in reading.sides)


def _shown_pair(pair: tuple[sp.Expr, sp.Expr] | None) -> str | None:
    return None if pair is None else f"{sp.latex(pair[0])} = {sp.latex(pair[1])}"


def verify_exam(
    exam: Exam, registry: Registry, root: Path, limit: float = DEFAULT_LIMIT
) -> list[Check]:
    """Every equation line, quoted number and claim of ``exam``, in document order."""
    return [check for _, checks in _Verifier(exam, registry, root, limit).run() for check in checks]


def verify_part(
    exam: Exam, registry: Registry, root: Path, part: str, limit: float = DEFAULT_LIMIT
) -> list[tuple[int, list[Check]]]:
    """The checks of one of :data:`PARTS` of ``exam``, by block index, so parts merge in order."""
    return _Verifier(exam, registry, root, limit).run(part)


def verify_steps(registry: Registry, limit: float = DEFAULT_LIMIT) -> list[Check]:
    """Every step of every derivation: its operation applied and compared with what it states."""
    checks = []
    for derivation in registry.derivations.values():
        for index, step in enumerate(derivation.steps):
            try:
                holds, detail = within(limit, partial(derivation.check_step, index, limit))
            except CheckTimeout as timeout:
                holds, detail = False, f"the step {timeout}"
            except (ValueError, TypeError, KeyError) as error:
                holds, detail = False, f"the operation fails: {error}"
            checks.append(
                Check(
                    id=f"step-{derivation.name}-{step.name}",
                    kind="step",
                    ref=f"{derivation.name}/{step.name}",
                    where=f"derivations/{derivation.name}",
                    status=Status.VERIFIED if holds else Status.FAILED,
                    detail=detail,
                    latex=" ; ".join(sp.latex(eq) for eq in step.result),
                )
            )
    return checks
