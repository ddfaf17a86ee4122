"""A simulated case: what it integrates, from which inputs, and what it compares.

A derivation module names its cases in ``SIMULATIONS``. A case takes its values by role
(``V_E``, ``B_1``, ``h_open``: physics, no exam's names); a document runs it with a
``{simulation}`` directive that binds each role to an input of its table. It integrates
with those values (in SI units) and returns one :class:`Comparison` per analytic result
it tests, each with the term whose neglect explains the difference and the integration
with that term switched off.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

__all__ = (
    "Comparison",
    "Derived",
    "Outcome",
    "Simulation",
    "Role",
    "as_record",
    "from_record",
)


@dataclass(frozen=True, slots=True)
class Role:
    """A value a case takes: the name a document binds it by, how the page writes it, and
    the SI unit of its dimension (an input of another dimension, such as an angle without
    a unit, is refused)."""

    name: str
    """The role, ``V_E``: what ``:with: V_E=...`` of a ``{simulation}`` binds."""
    symbol: str
    """LaTeX, as the document writes the quantity (``V_E``)."""
    unit: str = "1"
    """The SI unit it is used in: ``m/s``, ``m``, ``rad``, ``kg/m^3``, ``1``."""


@dataclass(frozen=True, slots=True)
class Derived:
    """A value a case derives from its inputs before it integrates (the lift loading from
    the document's own density at the lowest point), with how."""

    symbol: str
    value: float
    unit: str
    how: str
    """A sentence with its math between ``$``."""


@dataclass(frozen=True, slots=True)
class Comparison:
    """One analytic result beside the full dynamics."""

    quantity: str
    unit: str
    analytic: float
    simulated: float | None
    """None where the full dynamics never gets there (:attr:`note` says why)."""
    cause: str
    """The neglected term that explains the difference, and how it acts."""
    without: float
    """The full dynamics rerun with that term switched off: the difference should vanish."""
    note: str = ""

    @property
    def relative_difference(self) -> float | None:
        """None where the full dynamics never gets there, or the analytic value is 0."""
        if self.simulated is None or self.analytic == 0:
            return None
        return (self.simulated - self.analytic) / self.analytic

    @property
    def residual(self) -> float:
        """What is left of the difference with the term switched off, relative (absolute
        where the analytic value is 0)."""
        if self.analytic == 0:
            return self.without
        return (self.without - self.analytic) / self.analytic


@dataclass(frozen=True, slots=True)
class Outcome:
    """What a case computed: the values it derived, and its comparisons."""

    derived: tuple[Derived, ...]
    comparisons: tuple[Comparison, ...]
    error: str | None = None
    """Why the case could not be integrated with the document's values, when it could not."""

    @property
    def worst_residual(self) -> float:
        """The largest relative difference left with the neglected terms switched off."""
        return max((abs(c.residual) for c in self.comparisons), default=0.0)

    @property
    def explained(self) -> bool:
        """Whether switching the terms off shrinks every difference it can be told from."""
        return all(
            abs(c.residual) < abs(c.relative_difference)
            for c in self.comparisons
            if c.relative_difference is not None
        )


@dataclass(frozen=True)
class Simulation:
    """A case integrated with the full equations of motion; the document that runs it says
    in which part (its ``{simulation}`` directive stands there)."""

    title: str
    """The page's title of it, unless the document gives its own (``:title:``)."""
    roles: tuple[Role, ...]
    end_condition: str
    run: Callable[[Mapping[str, float]], Outcome]
    """From the SI values of :attr:`roles` by name, the outcome."""
    remainder: str = ""
    """What is left of a difference with the cause's terms switched off, where that is
    not nothing: an assumption about the solution that no term of the equations is."""
    plot: Callable[..., Any] | None = None
    """A plot function (as in ``PLOTS``) of the same values by keyword: the analytic and
    the full trajectories on one figure."""


def as_record(outcome: Outcome) -> dict[str, Any]:
    """An outcome as JSON, for the cache."""
    return {
        "derived": [dataclasses.asdict(d) for d in outcome.derived],
        "comparisons": [dataclasses.asdict(c) for c in outcome.comparisons],
        "error": outcome.error,
    }


def from_record(record: Mapping[str, Any]) -> Outcome | None:
    """The outcome a record holds, or None if it is not one (a spoiled cache entry)."""
    try:
        return Outcome(
            tuple(Derived(**d) for d in record["derived"]),
            tuple(Comparison(**c) for c in record["comparisons"]),
            record["error"],
        )
    except (KeyError, TypeError):
        return None
