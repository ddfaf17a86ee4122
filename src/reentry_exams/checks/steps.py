"""Derivation steps: each operation applied by the engine and compared with the step as written."""

from __future__ import annotations

from collections.abc import Iterator
from functools import partial

import sympy as sp

from ..derive.derivation import Derivation
from ..derive.operations import Given
from ..derive.timelimit import DEFAULT_LIMIT, within
from ..errors import CheckTimeout
from ..latex.text import Text
from . import claim_wording as wording
from .verdict import Check, Status
from .wording import unfinished

__all__ = ("check_derivation", "unfinished_steps")


def _detail(derivation: Derivation, index: int, limit: float) -> tuple[bool, Text]:
    step = derivation.steps[index]
    outcome = within(limit, partial(derivation.check_step, index, limit))
    if outcome.identity and outcome.line is not None:
        return False, wording.given_identity(outcome.line, step.result[outcome.line - 1])
    if outcome.failing_use is not None:
        return False, wording.step_use_fails(outcome.failing_use)
    if outcome.unbacked is not None:
        return False, wording.step_unbacked(*outcome.unbacked)
    if outcome.holds and isinstance(step.operation, Given):
        return True, wording.step_given(step.operation.source)
    if outcome.holds:
        return True, wording.step_holds(step.operation)
    if outcome.line is None:
        return False, wording.step_count(outcome.produced, step.result)
    line = outcome.line
    return False, wording.step_differs(line, outcome.produced[line - 1], step.result[line - 1])


def check_derivation(derivation: Derivation, limit: float = DEFAULT_LIMIT) -> Iterator[Check]:
    """Every step of ``derivation``: its operation applied and compared with what it states."""
    for index, step in enumerate(derivation.steps):
        try:
            holds, detail = _detail(derivation, index, limit)
        except CheckTimeout as timeout:
            holds, detail = False, wording.step_timed_out(timeout)
        except (ValueError, TypeError, KeyError) as error:
            holds, detail = False, wording.step_fails(error)
        yield Check(
            id=f"step-{derivation.name}-{step.name}",
            kind="step",
            ref=f"{derivation.name}/{step.name}",
            where=f"derivations/{derivation.name}",
            status=Status.VERIFIED if holds else Status.FAILED,
            detail=detail,
            latex=" ; ".join(sp.latex(eq) for eq in step.result),
        )


def unfinished_steps(derivation: Derivation, reason: str) -> list[Check]:
    """The checks of ``derivation``'s steps when their task could not finish: each failed."""
    return [
        Check(
            id=f"step-{derivation.name}-{step.name}",
            kind="step",
            ref=f"{derivation.name}/{step.name}",
            where=f"derivations/{derivation.name}",
            status=Status.FAILED,
            detail=unfinished(reason),
            latex=" ; ".join(sp.latex(eq) for eq in step.result),
        )
        for step in derivation.steps
    ]
