"""What a nomenclature's meanings may say: each symbol its own meaning, and one that its
unit can measure.

A meaning is prose, and its words are not read as physics. Two things about it are
checked all the same, because a meaning copied from the wrong row breaks them:

- two symbols do not share one meaning (after case and spacing are set aside);
- when the meaning names a quantity of a known dimension, its unit measures that
  dimension: "mass" in kg, "velocity" in m/s, "inverse scale height" in 1/m. The
  quantity is the last word before the meaning's first preposition, when it names one
  ("exit velocity of the first skip" is a velocity, a "drag coefficient" no force); a
  meaning whose words name none, or that names a quantity in other terms ("in units of
  g_0", a ratio), says nothing here. A coefficient is no quantity of one kind: a drag
  coefficient is a number, a ballistic coefficient kg/m².
"""

from __future__ import annotations

import re

from ..quantities.dimension import Dimension
from ..quantities.units import parse_unit

__all__ = ("named_dimension", "same_meaning")

#: Words that name a quantity, with a unit that measures it.
_QUANTITIES = {
    "velocity": "m/s",
    "speed": "m/s",
    "mass": "kg",
    "acceleration": "m/s^2",
    "deceleration": "m/s^2",
    "density": "kg/m^3",
    "pressure": "Pa",
    "area": "m^2",
    "force": "N",
    "lift": "N",
    "drag": "N",
    "weight": "N",
    "thrust": "N",
    "time": "s",
    "duration": "s",
    "angle": "rad",
    "altitude": "m",
    "height": "m",
    "radius": "m",
    "diameter": "m",
    "distance": "m",
    "range": "m",
    "length": "m",
    "temperature": "K",
    "energy": "J",
    "power": "W",
}
#: Where the words that name the quantity end: "velocity | of the first skip".
_PREPOSITIONS = frozenset(
    ("of", "at", "in", "on", "over", "for", "from", "to", "along", "with", "by", "per")
    + ("between", "after", "before", "during", "when")
)
_WORD = re.compile(r"[A-Za-z][A-Za-z-]*")
#: Words after which a meaning names a quantity in other terms than its own unit:
#: "deceleration in units of standard gravity", "velocity relative to V_c".
_RESCALED = re.compile(r"\b(?:in units of|relative to|normali[sz]ed|divided by|over|ratio)\b")


def same_meaning(meaning: str) -> str:
    """A meaning as two rows are compared: its case and spacing set aside."""
    return " ".join(meaning.lower().split())


def named_dimension(meaning: str) -> tuple[str, Dimension] | None:
    """The quantity ``meaning`` names and its dimension, or None when it names none known.

    "inverse" before the quantity inverts it ("inverse scale height": 1/m). A meaning in
    other terms ("in units of", "relative to", a ratio) names none: its unit is its own.
    """
    if _RESCALED.search(meaning.lower()):
        return None
    head: list[str] = []
    for word in _WORD.findall(meaning.lower()):
        if word in _PREPOSITIONS:
            break
        head.append(word)
    word = head[-1].rsplit("-", 1)[-1] if head else ""
    if word not in _QUANTITIES:  # "drag coefficient": the coefficient, not the drag
        return None
    dimension = parse_unit(_QUANTITIES[word]).dimension
    if "inverse" in head[:-1]:
        return f"inverse {word}", Dimension() / dimension
    return word, dimension
