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

from reentry_exams.derive import (
    Derivation,
    Divide,
    Given,
    Multiply,
    Solve,
    Step,
    Substitute,
    system,
)
from reentry_exams.derive import differential as d
from reentry_exams.derive.equivalence import equivalent
from reentry_exams.derive.operations import Equations
from reentry_exams.derive.registry import load_registry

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
    steps = list(derivation.steps)
    steps[index] = dataclasses.replace(step, result=(*broken, *step.result[2:]))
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
    fall = Derivation(
        "fall",
        "a fall",
        (),
        (
            Step("balance", Given("a steady descent"), system((D, m * g))),
            Step("drag", Substitute({D: V**2}, "a drag law")),
            Step("speed", Solve(V)),
        ),
    )
    assert [s.computed for s in fall.steps] == [False, True, True]
    assert fall.step("speed").result == system((V, sp.sqrt(g * m)))
    assert all(fall.check_step(index, 20).holds for index in range(3))


def test_a_given_step_must_state_its_equations() -> None:
    with pytest.raises(ValueError, match="a given step states its equations"):
        Derivation("empty", "empty", (), (Step("start", Given("nothing")),))


def test_a_step_that_works_on_a_step_that_is_not_there_fails_when_the_module_loads() -> None:
    m, g = sp.symbols("m g", positive=True)
    with pytest.raises(ValueError, match=r"source='balanse' names no earlier step"):
        Derivation(
            "fall",
            "a fall",
            (),
            (
                Step("balance", Given("a steady descent"), system((m, g))),
                Step("twice", Multiply(2), system((2 * m, 2 * g)), source="balanse"),
            ),
        )


def test_a_formula_whose_source_names_no_step_is_refused_at_load(tmp_path) -> None:  # type: ignore[no-untyped-def]
    project = tmp_path / "course"
    shutil.copytree(ROOT / "derivations", project / "derivations")
    extra = project / "derivations" / "typo.py"
    extra.write_text(
        "import sympy as sp\nfrom reentry_exams.derive import Formula\n"
        "FORMULAS = {'x': Formula('x', sp.Symbol('x'), sp.Integer(1), '1', 'skipping/velocty')}\n"
    )
    # In a process of its own (this one has imported the project's derivations), as an
    # author runs it: one line naming the formula, exit 2, no traceback.
    command = [sys.executable, "-m", "reentry_exams", "verify", "--root", str(project)]
    done = subprocess.run(
        [*command, str(ROOT / "solutions" / "ae4870b-2013-04-18.md")],
        capture_output=True,
        text=True,
    )
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert done.stderr.strip() == (
        "reentry-exams: formula typo.x: its source 'skipping/velocty' names no derivation step"
    )
