"""Every step of every derivation: its operation gives what it states, and not a mutant of it.

Each operation is applied once (it is the costly part: integrals, simplifications);
the stated result and a mutated one are then compared with what it gave.
"""

from __future__ import annotations

import dataclasses
import shutil
import subprocess
import sys
from functools import cache

import pytest
import sympy as sp

from reentry_exams.checks.steps import check_derivation
from reentry_exams.checks.verdict import Status
from reentry_exams.derive import (
    Assumption,
    Derivation,
    Divide,
    DivideEquations,
    Given,
    Multiply,
    Solve,
    Step,
    Substitute,
    assuming,
    positive,
    system,
    vocabulary,
)
from reentry_exams.derive import differential as d
from reentry_exams.derive.equivalence import equivalent
from reentry_exams.derive.operations import Equations
from reentry_exams.derive.registry import load_registry
from reentry_exams.errors import DerivationError
from reentry_exams.latex.text import plain

from ..conftest import ROOT

REGISTRY = load_registry(ROOT)
DERIVED = [
    (d.name, i)
    for d in REGISTRY.derivations.values()
    for i, step in enumerate(d.steps)
    if not isinstance(step.operation, Given)
]
IDS = [f"{name}/{REGISTRY.derivations[name].steps[i].name}" for name, i in DERIVED]


@cache
def produced(name: str, index: int) -> Equations:
    derivation = REGISTRY.derivations[name]
    return derivation.steps[index].operation.apply(derivation.input_of(index))


@pytest.mark.parametrize(("name", "index"), DERIVED, ids=IDS)
def test_the_operation_gives_the_stated_result(name: str, index: int) -> None:
    derivation = REGISTRY.derivations[name]
    stated = derivation.steps[index].result
    got = produced(name, index)
    assert len(got) == len(stated)
    for line, (mine, theirs) in enumerate(zip(got, stated, strict=True), 1):
        assert equivalent(mine, theirs, 20, derivation.positive), f"line {line}: {mine} vs {theirs}"


@pytest.mark.parametrize(("name", "index"), DERIVED, ids=IDS)
def test_a_mutated_result_is_not_what_the_operation_gives(name: str, index: int) -> None:
    derivation = REGISTRY.derivations[name]
    first = derivation.steps[index].result[0]
    mutant = sp.Eq(first.lhs, first.rhs + 1, evaluate=False)
    assert not equivalent(produced(name, index)[0], mutant, 20, derivation.positive)


def test_check_step_reports_the_line_that_differs() -> None:
    derivation = REGISTRY.derivations["gliding"]
    index = next(i for i, s in enumerate(derivation.steps) if s.name == "glide")
    step = derivation.steps[index]
    broken = (step.result[0], sp.Eq(step.result[1].lhs, step.result[1].rhs + 1, evaluate=False))
    steps = [
        *derivation.steps[:index],
        dataclasses.replace(step, result=(*broken, *step.result[2:])),
    ]
    outcome = dataclasses.replace(derivation, steps=tuple(steps)).check_step(index, 20)
    assert not outcome.holds and outcome.line == 2


@pytest.mark.parametrize("name", sorted(REGISTRY.claims))
def test_claims_compute(name: str) -> None:
    result = REGISTRY.claims[name].test()
    assert isinstance(result.holds, bool) and result.detail


def _one_step(operation: object, result: sp.Eq) -> Derivation:
    m, D = sp.symbols("m D", positive=True)
    dV, dt = sp.symbols("dV dt", real=True, nonzero=True)
    start = Step("start", Given("Newton"), system((m * dV / dt, -D)))
    return Derivation("test", "test", (), (start, Step("next", operation, result)))  # type: ignore[arg-type]


def test_an_operation_is_applied_exactly_not_up_to_a_factor() -> None:
    m, D = sp.symbols("m D", positive=True)
    dV, dt = sp.symbols("dV dt", real=True, nonzero=True)
    right = system((dV / dt, -D / m))
    assert _one_step(Divide(m), right).check_step(1, 20).holds
    # Dividing by 42 gives another equation with the same solutions: still not this step.
    assert not _one_step(Divide(42), right).check_step(1, 20).holds
    assert not _one_step(Multiply(2), right).check_step(1, 20).holds


def test_a_given_step_that_states_an_identity_is_refused() -> None:
    V, s, t = sp.symbols("V s t", positive=True)
    chain = Derivation(
        "chain",
        "chain",
        (),
        (Step("chain", Given("chain rule"), system((d(V) / d(t), d(V) / d(s) * d(s) / d(t)))),),
    )
    outcome = chain.check_step(0, 20)
    assert not outcome.holds and outcome.identity and outcome.line == 1


def test_a_step_whose_operation_determines_it_may_leave_its_result_to_the_engine() -> None:
    m, g, V, D = sp.symbols("m g V D", positive=True)
    law = Assumption("a drag law", "$D = V^2$", math=system((D, V**2)))
    fall = Derivation(
        "fall",
        "a fall",
        (law,),
        (
            Step("balance", Given("a steady descent"), system((D, m * g))),
            Step("drag", Substitute({D: V**2}, law)),
            Step("speed", Solve(V)),
        ),
    )
    assert [s.computed for s in fall.steps] == [False, True, True]
    assert fall.step("speed").result == system((V, sp.sqrt(g * m)))
    assert all(fall.check_step(index, 20).holds for index in range(3))


def test_a_given_step_must_state_its_equations() -> None:
    with pytest.raises(ValueError, match="a given step states its equations"):
        Derivation("empty", "empty", (), (Step("start", Given("nothing")),))


def test_a_step_works_on_an_earlier_step_of_its_own_derivation_only() -> None:
    m, g = sp.symbols("m g", positive=True)
    elsewhere = Derivation("other", "other", (), (Step("start", Given("x"), system((m, g))),))
    with pytest.raises(DerivationError, match=r"source='start' is no earlier step of it"):
        Derivation(
            "fall",
            "a fall",
            (),
            (
                Step("balance", Given("a steady descent"), system((m, g))),
                Step("twice", Multiply(2), system((2 * m, 2 * g)), source=elsewhere.steps[0]),
            ),
        )
    with pytest.raises(DerivationError, match=r"source= takes the step object, not 'balance'"):
        Step("twice", Multiply(2), system((2 * m, 2 * g)), source="balance")  # type: ignore[arg-type]


def test_lines_are_numbered_from_1_in_python_as_in_the_document() -> None:
    with pytest.raises(DerivationError, match=r"Solve\(on=0\): lines are numbered from 1"):
        Solve(sp.Symbol("V"), on=0)
    with pytest.raises(DerivationError, match=r"numerator=0"):
        DivideEquations(0, 1)


def _load(tmp_path, module: str) -> subprocess.CompletedProcess[str]:  # type: ignore[no-untyped-def]
    """``verify`` of the real exam in a copy of the project with ``module`` added to its
    derivations, in a process of its own, as an author runs it."""
    project = tmp_path / "course"
    shutil.copytree(ROOT / "derivations", project / "derivations")
    (project / "derivations" / "added.py").write_text(module)
    command = [sys.executable, "-m", "reentry_exams", "verify", "--root", str(project)]
    return subprocess.run(
        [*command, str(ROOT / "solutions" / "ae4870b-2013-04-18.md")],
        capture_output=True,
        text=True,
    )


def test_a_typo_in_a_step_reference_is_named_with_its_file_and_line(tmp_path) -> None:  # type: ignore[no-untyped-def]
    done = _load(
        tmp_path,
        "import sympy as sp\n"
        "from reentry_exams.derive import Derivation, Given, Multiply, Step, system\n"
        "m, g = sp.symbols('m g', positive=True)\n"
        "balance = Step('balance', Given('a steady descent'), system((m, g)))\n"
        "twice = Step('twice', Multiply(2), system((2 * m, 2 * g)), source=balanse)\n",
    )
    assert done.returncode == 2 and "Traceback" not in done.stderr
    added = tmp_path / "course" / "derivations" / "added.py"
    assert done.stderr.strip() == (
        f"reentry-exams: {added}:5: NameError: name 'balanse' is not defined"
    )


def test_a_formula_from_free_text_or_an_unlisted_derivation_is_refused_at_load(tmp_path) -> None:  # type: ignore[no-untyped-def]
    done = _load(
        tmp_path,
        "import sympy as sp\nfrom reentry_exams.derive import Formula\n"
        "FORMULAS = {'x': Formula('x', sp.Symbol('x'), sp.Integer(1), '1', 'skipping/velocty')}\n",
    )
    assert done.returncode == 2 and "Traceback" not in done.stderr
    added = tmp_path / "course" / "derivations" / "added.py"
    assert done.stderr.strip() == (
        f"reentry-exams: {added}:3: formula x: its step is the step object a derivation "
        "lists, not 'skipping/velocty'"
    )
    done = _load(
        tmp_path / "unlisted",
        "import sympy as sp\n"
        "from reentry_exams.derive import Derivation, Formula, Given, Step, system\n"
        "m, g = sp.symbols('m g', positive=True)\n"
        "start = Step('start', Given('a steady descent'), system((m, g)))\n"
        "fall = Derivation('fall', 'a fall', (), (start,))\n"
        "FORMULAS = {'x': Formula.from_step('x', start, 'kg')}\n",
    )
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert done.stderr.strip() == (
        "reentry-exams: formula added.x: its step 'start' belongs to no derivation listed "
        "in a module's DERIVATIONS"
    )


def _resting_on(law: sp.Eq, mapping: dict[sp.Expr, sp.Expr], result: sp.Eq) -> Derivation:
    """A derivation whose second step substitutes ``mapping`` into its first, ``using`` a
    given ``law``."""
    m, g, D = sp.symbols("m g D", positive=True)
    given = Step("law", Given("a law"), system(law))
    start = Step("balance", Given("a steady descent"), system((D, m * g)))
    step = Step("drag", Substitute(mapping, using=given), system(result), source=start)
    return Derivation("rest", "rest", (), (given, start, step))


def test_a_substitution_rests_on_the_step_it_names() -> None:
    m, g, D, V = sp.symbols("m g D V", positive=True)
    holds = _resting_on(sp.Eq(D, V**2), {D: V**2}, sp.Eq(V**2, m * g))
    assert holds.check_step(2, 20).holds
    # The replacement is not what the law says: the line computes, but it does not follow.
    unbacked = _resting_on(sp.Eq(D, V**2), {D: 2 * V**2}, sp.Eq(2 * V**2, m * g))
    outcome = unbacked.check_step(2, 20)
    assert not outcome.holds and outcome.unbacked == (D, 2 * V**2, "step rest/law")
    failed = list(check_derivation(unbacked))[2]
    assert failed.status is Status.FAILED and "follows from none of what the substitution" in plain(
        failed.detail
    )
    # A replacement that satisfies the law but is not its solution for a positive V.
    g, h = sp.symbols("g h", positive=True)
    wrong_root = _resting_on(sp.Eq(V**2, 2 * g * h), {V: -sp.sqrt(2 * g * h)}, sp.Eq(D, m * g))
    assert wrong_root.check_step(2, 20).unbacked is not None
    right_root = _resting_on(sp.Eq(V**2, 2 * g * h), {V: sp.sqrt(2 * g * h)}, sp.Eq(D, m * g))
    assert right_root.check_step(2, 20).holds
    # The law it names says nothing (a given identity): the substitution does not hold.
    empty = _resting_on(sp.Eq(D, D, evaluate=False), {D: V**2}, sp.Eq(V**2, m * g))
    assert empty.check_step(2, 20).failing_use == "rest/law"
    failed = list(check_derivation(empty))[2]
    assert "rests on step rest/law, which does not hold" in plain(failed.detail)


def test_a_substitution_needs_a_reason_or_a_step() -> None:
    with pytest.raises(DerivationError, match="needs using= .* or because="):
        Substitute({sp.Symbol("D"): 1})


def test_a_symbol_bound_to_another_name_is_refused() -> None:
    assert vocabulary({"m": positive("m"), "two": 2}) == {"m": positive("m")}
    with pytest.raises(DerivationError, match="symbol 'm' is bound to the name 'n'"):
        vocabulary({"n": positive("m")})


def test_sign_and_range_assumptions_become_what_is_positive() -> None:
    x, gamma_E = sp.Symbol("x", positive=True), sp.Symbol("gamma_E", real=True)
    assert assuming(gamma_E < 0, x > 0, x < 1) == (-gamma_E, 1 - x)  # x > 0 it knows
    with pytest.raises(DerivationError, match="strict inequality"):
        assuming(x <= 1)
    with pytest.raises(DerivationError, match="is false for its symbols' own assumptions"):
        assuming(x < 0)
    with pytest.raises(DerivationError, match="an =="):
        assuming(x == 1)  # type: ignore[arg-type]


def test_a_formula_named_with_a_hyphen_is_refused_when_the_module_loads(tmp_path) -> None:  # type: ignore[no-untyped-def]
    """A new user named a formula ``q-peak``, as steps are named: a document could never
    write ``:formula: added.q-peak``, so the module is refused, saying why."""
    done = _load(
        tmp_path,
        "import sympy as sp\n"
        "from reentry_exams.derive import Derivation, Formula, Given, Step, system\n"
        "m, g = sp.symbols('m g', positive=True)\n"
        "balance = Step('balance', Given('a steady descent'), system((m, g)))\n"
        "DERIVATIONS = (\n"
        "    Derivation(name='added', title='Added', assumptions=(), steps=(balance,)),\n"
        ")\n"
        "FORMULAS = {'q-peak': Formula.from_step('q-peak', balance, 'kg')}\n",
    )
    assert done.returncode == 2 and "Traceback" not in done.stderr
    added = tmp_path / "course" / "derivations" / "added.py"
    assert done.stderr.strip() == (
        f"reentry-exams: {added}: FORMULAS name 'q-peak' is not a name a document can write "
        "as module.name: letters, digits and _ (not -), starting with a letter"
    )
