"""Full planar dynamics beside the analytic answers: the equations of motion integrated.

A derivation module defines the cases it tests as :class:`Simulation` objects in
``SIMULATIONS``; the model (:mod:`.model`) integrates the planar point-mass equations of
the document's eqs. (1)/(19), in full or with named terms switched off.
"""

from __future__ import annotations

from .model import Earth, Flight, Terms, Vehicle, fly
from .simulation import Comparison, Derived, Outcome, Role, Simulation

__all__ = (
    "Comparison",
    "Derived",
    "Earth",
    "Flight",
    "Outcome",
    "Role",
    "Simulation",
    "Terms",
    "Vehicle",
    "fly",
)
