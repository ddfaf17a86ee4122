"""What a substitution may rest on besides an earlier step: an assumption, a definition or
an identity, each with its math.

A substitution that names no step (``using=``) gives its reason as one of these, and the
engine checks that every replacement follows from that math:

- an :class:`Assumption` of the derivation, listed in its ``assumptions``: what the model
  takes as true (``V_c^2 = g R_e`` where ``h << R_e``). Every verdict resting on it says so.
- a :class:`Definition`: a new name for an expression (``L/D`` named ``LD``). The symbol it
  defines stands in no given equation of a derivation that uses it, so a definition can
  only name, never claim.
- an :class:`Identity`: a mathematical identity, which the engine proves replacement by
  replacement (``cos(gamma_E) = 1 - 2 sin^2(gamma_E/2)``).

A text alone proves nothing: :class:`~.operations.Substitute` refuses one when the module
loads.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import sympy as sp

from ..errors import DerivationError
from ..latex.text import Math, Text, authored, text

__all__ = ("Assumption", "Definition", "Identity", "Reason", "assumed", "described")

Equations = tuple[sp.Eq, ...]


@dataclass(frozen=True)
class Assumption:
    """A named modelling assumption, e.g. ``shallow glide: gamma ~ 0``."""

    name: str
    statement: str
    math: Equations = ()
    """What it says as equations, for a substitution to rest on (a neglect names it only)."""

    def __post_init__(self) -> None:
        if not isinstance(self.math, tuple):
            object.__setattr__(self, "math", (self.math,))


@dataclass(frozen=True)
class Definition:
    """``symbol`` is a new name for ``value``: ``statement`` says it in the document's words."""

    symbol: sp.Symbol
    value: sp.Expr
    statement: str

    def __post_init__(self) -> None:
        if not isinstance(self.symbol, sp.Symbol):
            raise DerivationError(
                f"Definition({self.symbol!r}, ...): a definition names one symbol, alone on "
                "its side; an expression equal to another is an Identity or an Assumption"
            )
        if self.symbol in getattr(self.value, "free_symbols", ()):
            raise DerivationError(
                f"Definition({self.symbol}, {self.value}): the symbol it defines is in its value"
            )

    @property
    def math(self) -> Equations:
        return (sp.Eq(self.symbol, self.value, evaluate=False),)


@dataclass(frozen=True)
class Identity:
    """A mathematical identity, ``statement`` in the document's words: the engine proves each
    replacement that cites it (it has no math of its own to follow from: math that nobody
    proves would be an assumption)."""

    statement: str

    @property
    def math(self) -> Equations:
        return ()


Reason = Assumption | Definition | Identity


def described(reason: Reason, latex: Callable[[sp.Basic], str] = sp.latex) -> Text:
    """How a step's verdict names what it rests on (its math printed by ``latex``)."""
    if isinstance(reason, Definition):
        return text("by the definition ", Math(f"{latex(reason.symbol)} = {latex(reason.value)}"))
    if isinstance(reason, Identity):
        return text("by the identity ", authored(reason.statement), ", proved")
    return text("given the assumption ", assumed(reason, latex))


def assumed(assumption: Assumption, latex: Callable[[sp.Basic], str] = sp.latex) -> Text:
    """An assumption as a verdict resting on it names it: its math, if any, and its name."""
    if not assumption.math:
        return authored(assumption.name)
    shown = ", ".join(f"{latex(eq.lhs)} = {latex(eq.rhs)}" for eq in assumption.math)
    return text(Math(shown), " (", authored(assumption.name), ")")
