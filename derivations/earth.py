"""The Earth every simulated case flies over: its radius, standard gravity and the
solution's isothermal atmosphere, four roles each case takes (``*_dynamics`` modules)."""

from __future__ import annotations

from collections.abc import Mapping

from reentry_exams.dynamics import Earth, Role

#: The roles the Earth is made of, as a case lists them: the scale height, the density
#: and gravity at sea level (gravity falls as 1/r^2 above it), the radius.
EARTH_ROLES = (
    Role("H", "H", "m"),
    Role("rho_0", r"\rho_0", "kg/m^3"),
    Role("R_e", "R_e", "m"),
    Role("g_0", "g_0", "m/s^2"),
)


def earth_of(values: Mapping[str, float], scale_height: float | None = None) -> Earth:
    """The Earth of a case's SI ``values``; ``scale_height`` in place of ``H`` (``math.inf``
    for air of constant density)."""
    height = values["H"] if scale_height is None else scale_height
    return Earth(values["R_e"], values["g_0"], values["rho_0"], height)
