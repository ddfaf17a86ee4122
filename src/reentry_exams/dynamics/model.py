"""The planar point-mass equations of motion over a spherical, non-rotating Earth.

The state is the speed V, the flight-path angle gamma, the altitude h and the distance s
flown along the surface::

    dV/dt     = -D/m - g sin(gamma)
    V dgamma/dt = L/m - (g - V^2/r) cos(gamma)
    dh/dt     = V sin(gamma)
    ds/dt     = V cos(gamma) R_e / r

with g = mu/r^2, r = R_e + h, mu = g_0 R_e^2 and rho = rho_0 exp(-h/H), the document's
eqs. (1)/(19) with V_c^2 = g r. Earth rotation is not modelled. The analytic answers
neglect terms of these equations; :class:`Terms` switches them off, so that a difference
can be traced to the term that causes it.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from ..errors import IntegrationError

__all__ = ("Earth", "Flight", "Terms", "Vehicle", "before_workers", "equations", "fly")

#: Relative tolerance of every integration; the absolute one is per state component.
RTOL = 1e-10
_ATOL = (1e-6, 1e-12, 1e-5, 1e-5)


@dataclass(frozen=True, slots=True)
class Earth:
    """The planet and its isothermal exponential atmosphere, SI units."""

    radius: float
    g_0: float
    rho_0: float
    scale_height: float

    def density(self, h: float) -> float:
        return self.rho_0 * math.exp(-h / self.scale_height)


@dataclass(frozen=True, slots=True)
class Vehicle:
    """What the equations need of a vehicle: its ballistic coefficient ``m/(C_D S)`` in
    kg/m^2 and its lift-to-drag ratio."""

    ballistic: float
    lift_to_drag: float = 0.0


@dataclass(frozen=True, slots=True)
class Terms:
    """Which terms of the equations are kept; the analytic answers drop some of them.

    - ``weight``: every term in g, along the path and across it;
    - ``curvature``: the Earth's, the centrifugal V^2/r cos(gamma) and R_e/r in ds/dt
      (off, the Earth is flat);
    - ``along_path``: the weight's component along the path, g sin(gamma);
    - ``inverse_square``: g = mu/r^2 (off, g_0 at every altitude);
    - ``altitude``: r = R_e + h in the centrifugal term and in ds/dt (off, r = R_e: h much
      smaller than R_e); gravity follows ``inverse_square``.
    """

    weight: bool = True
    curvature: bool = True
    along_path: bool = True
    inverse_square: bool = True
    altitude: bool = True

    def off(self) -> str:
        """What is switched off, in words (``"nothing"`` for the full equations)."""
        names = [
            name.replace("_", " ")
            for name in ("weight", "curvature", "along_path", "inverse_square", "altitude")
            if not getattr(self, name)
        ]
        return ", ".join(names) or "nothing"


@dataclass(frozen=True)
class Flight:
    """An integrated trajectory: the states at its events, and its samples."""

    t: np.ndarray
    states: np.ndarray
    """Shape (4, n): V, gamma, h, s at each sample."""
    events: dict[str, list[np.ndarray]]
    """Per event name, the state (V, gamma, h, s) each time it happened."""
    ended: str | None
    """The event that ended the flight, if one did."""

    def at(self, event: str, occurrence: int = 0) -> np.ndarray:
        found = self.events.get(event, [])
        if len(found) <= occurrence:
            raise ValueError(f"the flight never reached {event} (occurrence {occurrence + 1})")
        return found[occurrence]


Event = tuple[str, Callable[[float, np.ndarray], float], int, int]
"""(name, function of (t, state) whose zero is the event, direction, how many times it
happens before the flight ends: 0 for never)."""


def equations(
    earth: Earth, vehicle: Vehicle, terms: Terms = Terms()
) -> Callable[[float, np.ndarray], list[float]]:
    """The right-hand side of the equations of motion: d(V, gamma, h, s)/dt at a state."""
    mu = earth.g_0 * earth.radius**2

    def rates(t: float, y: np.ndarray) -> list[float]:
        try:
            return _rates(float(y[0]), float(y[1]), float(y[2]))
        except OverflowError:  # 'math range error' says nothing of the flight
            raise IntegrationError(_out_of_range(t, y, earth)) from None

    def _rates(speed: float, angle: float, h: float) -> list[float]:
        r = earth.radius + h if terms.curvature and terms.altitude else earth.radius
        drag = earth.density(h) * speed**2 / (2 * vehicle.ballistic)
        lift = vehicle.lift_to_drag * drag
        gravity = mu / (earth.radius + h) ** 2 if terms.inverse_square else earth.g_0
        g = gravity if terms.weight else 0.0
        centrifugal = speed**2 / r if terms.curvature else 0.0
        return [
            -drag - (g * math.sin(angle) if terms.along_path else 0.0),
            (lift - (g - centrifugal) * math.cos(angle)) / speed,
            speed * math.sin(angle),
            speed * math.cos(angle) * earth.radius / r,
        ]

    return rates


def _out_of_range(t: float, y: np.ndarray, earth: Earth) -> str:
    """What went past the numbers a float holds at time ``t`` of a flight, in words."""
    speed, angle, h = (float(v) for v in y[:3])
    when = f"at t = {t:.4g} s the integration reached"
    if -h / earth.scale_height > math.log(sys.float_info.max / max(earth.rho_0, 1e-300)):
        return (
            f"{when} an altitude of {h:.4g} m ({-h / 1000:.4g} km below the surface), where "
            f"the air density rho_0 exp(-h/H), with H = {earth.scale_height:g} m, is too large "
            "to compute: these values make the equations too stiff to integrate"
        )
    return (
        f"{when} a speed of {speed:.4g} m/s (altitude {h:.4g} m, flight-path angle "
        f"{angle:.4g} rad), too large to compute with"
    )


def fly(
    earth: Earth,
    vehicle: Vehicle,
    start: Sequence[float],
    events: Sequence[Event],
    terms: Terms = Terms(),
    duration: float = 20_000.0,
    max_step: float = 5.0,
    spacing: float | None = None,
) -> Flight:
    """Integrate from ``start`` (V, gamma, h, s) until a terminal event or ``duration`` s.

    ``solve_ivp`` with DOP853 at rtol 1e-10; each event is located by its root finder.
    ``max_step`` (s) bounds the steps, and so the spacing of the states returned; with
    ``spacing`` (s), for a smooth plot, the states are instead sampled that far apart
    from the solver's own interpolant, at no more steps. SciPy is imported here, not with
    the module: ``verify`` loads every derivation and integrates nothing.
    """
    from scipy.integrate import solve_ivp

    functions = []
    for name, function, direction, terminal in events:

        def event(t: float, y: np.ndarray, f: Callable[..., float] = function) -> float:
            return f(t, y)

        event.direction = direction  # type: ignore[attr-defined]
        event.terminal = terminal or False  # type: ignore[attr-defined]
        event.__name__ = name
        functions.append(event)
    solution = solve_ivp(
        equations(earth, vehicle, terms),
        (0.0, duration),
        list(start),
        method="DOP853",
        rtol=RTOL,
        atol=_ATOL,
        events=functions,
        dense_output=False,
        max_step=max_step,
        t_eval=None if spacing is None else np.arange(0.0, duration, spacing),
    )
    if solution.status < 0:
        raise ValueError(f"the integration failed: {solution.message}")
    found = {
        name: [np.asarray(state) for state in states]
        for (name, *_), states in zip(events, solution.y_events, strict=True)
    }
    ended = next(
        (
            name
            for (name, _, _, terminal), states in zip(events, solution.y_events, strict=True)
            if terminal and len(states) >= terminal
        ),
        None,
    )
    return Flight(solution.t, solution.y, found, ended)


def before_workers() -> None:
    """Import SciPy's integrators (0.5 s and more) here, once, before several workers fork to
    integrate cases: else each worker that integrates one imports them."""
    import scipy.integrate  # noqa: F401
