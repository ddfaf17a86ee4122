"""The Earth every simulated case flies over, from the inputs table: its radius, standard
gravity and the solution's isothermal atmosphere (``*_dynamics`` modules)."""

from __future__ import annotations

from collections.abc import Mapping

from reentry_exams.dynamics import Earth, SimulationInput

#: The inputs-table rows the Earth is made of, as a case lists them.
EARTH_INPUTS = (
    SimulationInput("H", "H", "m"),
    SimulationInput("rho_0", r"\rho_0", "kg/m^3"),
    SimulationInput("R_e", "R_e", "m"),
    SimulationInput("g_0", "g_0", "m/s^2"),
)


def earth_of(values: Mapping[str, float], scale_height: float | None = None) -> Earth:
    """The Earth of a case's SI ``values``; ``scale_height`` in place of ``H`` (``math.inf``
    for air of constant density)."""
    height = values["H"] if scale_height is None else scale_height
    return Earth(values["R_e"], values["g_0"], values["rho_0"], height)
