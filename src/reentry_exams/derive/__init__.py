"""The authoring API of ``derivations/``, and behind it the proof engine.

A derivation module imports what it needs from here::

    from reentry_exams.derive import Derivation, Step, Given, Substitute, system, differential

Everything else in this package (the equivalence proofs, the time limit, the registry)
is the engine's own.
"""

from __future__ import annotations

from ..latex.symbols import differential
from .calculus import ChangeVariable, Differentiate, Integrate, Limit, Separate
from .derivation import Derivation, Step, system
from .library import Claim, ClaimResult, Formula
from .names import assuming, negative, positive, real, vocabulary
from .operations import (
    Assumption,
    Definition,
    Divide,
    DivideEquations,
    Given,
    Identity,
    Multiply,
    Neglect,
    Operation,
    Root,
    Solve,
    Substitute,
    SubtractEquations,
)
from .plots import Plot, PlotFunction, plot

__all__ = (
    "Assumption",
    "assuming",
    "ChangeVariable",
    "Claim",
    "ClaimResult",
    "Definition",
    "Derivation",
    "Differentiate",
    "Divide",
    "DivideEquations",
    "Formula",
    "Given",
    "Identity",
    "Integrate",
    "Limit",
    "Multiply",
    "Neglect",
    "negative",
    "Operation",
    "Plot",
    "PlotFunction",
    "Root",
    "Separate",
    "Solve",
    "Step",
    "Substitute",
    "SubtractEquations",
    "differential",
    "plot",
    "positive",
    "real",
    "system",
    "vocabulary",
)
