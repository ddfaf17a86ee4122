"""Every step of every derivation verifies, and every mutated step fails."""

from __future__ import annotations

import dataclasses

import pytest
import sympy as sp

from reentry_exams.derivation import Given
from reentry_exams.registry import load_registry

from .conftest import ROOT

REGISTRY = load_registry(ROOT)
STEPS = [(d, i) for d in REGISTRY.derivations.values() for i in range(len(d.steps))]
IDS = [f"{d.name}/{d.steps[i].name}" for d, i in STEPS]


@pytest.mark.parametrize(("derivation", "index"), STEPS, ids=IDS)
def test_step_verifies(derivation, index) -> None:  # type: ignore[no-untyped-def]
    holds, detail = derivation.check_step(index, 20)
    assert holds, detail


@pytest.mark.parametrize(("derivation", "index"), STEPS, ids=IDS)
def test_mutated_step_fails(derivation, index) -> None:  # type: ignore[no-untyped-def]
    step = derivation.steps[index]
    if isinstance(step.operation, Given):
        pytest.skip("a given step states its source; nothing is derived")
    first = step.result[0]
    mutant = sp.Eq(first.lhs, first.rhs + 1, evaluate=False)
    steps = list(derivation.steps)
    steps[index] = dataclasses.replace(step, result=(mutant, *step.result[1:]))
    mutated = dataclasses.replace(derivation, steps=tuple(steps))
    holds, _ = mutated.check_step(index, 20)
    assert not holds


@pytest.mark.parametrize("name", sorted(REGISTRY.claims))
def test_claims_compute(name: str) -> None:
    result = REGISTRY.claims[name].test()
    assert isinstance(result.holds, bool) and result.detail
