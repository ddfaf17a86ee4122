"""Figures as a derivation module draws them: a plot function returns a :class:`Plot`.

A plot function takes SI floats by keyword (the figure's ``:with:`` values,
resolved like a formula's) and returns the matplotlib figure, a caption naming
what it assumes, and the key values it drew, so a test can hold them against
the verification. It says the SI unit of each value it takes with :func:`plot`,
so that a document cannot give it a value of another kind (a speed for an L/D)::

    @plot(K="m^2/s", V_1="m/s")
    def parachute_radius(*, K: float, V_1: float) -> Plot: ...
"""

from __future__ import annotations

import inspect
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from ..errors import DerivationError, UnitError
from ..quantities.units import Unit, parse_unit

__all__ = ("Plot", "PlotFunction", "plot")


@dataclass(frozen=True)
class Plot:
    figure: Any
    """A ``matplotlib.figure.Figure`` made with ``Figure()``, not pyplot (no global state)."""
    caption: str
    """Plain text with inline ``$math$``; names every assumed value the plot uses."""
    data: Mapping[str, float] = field(default_factory=dict)
    """Key values drawn, in SI units, by name (e.g. ``skip-1-lowest-altitude``)."""
    alt: str = ""
    """A one-sentence description for readers who cannot see the figure."""


@dataclass(frozen=True)
class PlotFunction:
    """A plot function of a module's ``PLOTS``, with the SI unit of each value it takes."""

    function: Callable[..., Plot]
    units: Mapping[str, Unit]
    """Per keyword, the SI unit the value is passed in (``1`` for a pure number)."""

    @property
    def name(self) -> str:
        return self.function.__name__

    def required(self) -> tuple[str, ...]:
        """The keywords without a default: a figure must give each."""
        parameters = inspect.signature(self.function).parameters.values()
        return tuple(p.name for p in parameters if p.default is p.empty)

    def __call__(self, **values: float) -> Plot:
        return self.function(**values)


def plot(**units: str) -> Callable[[Callable[..., Plot]], PlotFunction]:
    """Declare the SI unit of every keyword a plot function takes: ``@plot(V_E="m/s",
    LD="1", gamma_E="rad")``. A keyword left out, one the function does not take, and a
    unit that is not SI (``km``, ``deg``: the values arrive in SI) fail when the module
    loads."""

    def declared(function: Callable[..., Plot]) -> PlotFunction:
        taken = list(inspect.signature(function).parameters)
        missing = [n for n in taken if n not in units]
        unknown = [n for n in units if n not in taken]
        if missing or unknown:
            said = [f"no unit for {', '.join(missing)}"] if missing else []
            said += [f"{', '.join(unknown)} not taken"] if unknown else []
            raise DerivationError(
                f"plot {function.__name__} takes {', '.join(taken) or 'nothing'}: "
                f"@plot must give the unit of each ({'; '.join(said)})"
            )
        parsed = {}
        for name, text in units.items():
            try:
                unit = parse_unit(text)
            except UnitError as error:
                raise DerivationError(f"plot {function.__name__}, {name}: {error}") from None
            if unit.factor != 1:
                raise DerivationError(
                    f"plot {function.__name__}, {name}: {text} is not an SI unit, and the "
                    "values arrive in SI (m, not km; rad, not deg)"
                )
            parsed[name] = unit
        return PlotFunction(function, parsed)

    return declared
