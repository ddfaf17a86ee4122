"""The directives of a solution document, one spec a module, by name."""

from __future__ import annotations

from ..options import Spec
from . import (
    claim,
    equation,
    exam,
    figure,
    inputs,
    missing,
    number,
    question,
    simulation,
    symbols,
)

__all__ = ("DIRECTIVES",)

DIRECTIVES: dict[str, Spec] = {
    spec.name: spec
    for spec in (
        exam.SPEC,
        symbols.SPEC,
        inputs.SPEC,
        equation.SPEC,
        number.SPEC,
        claim.SPEC,
        missing.SPEC,
        question.SPEC,
        figure.SPEC,
        simulation.SPEC,
    )
}
