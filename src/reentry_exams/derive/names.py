"""The symbols of a project's ``derivations/symbols.py``: made once, imported by name.

::

    m = positive("m")
    gamma = real("gamma")
    SYMBOLS = vocabulary(globals())

A derivation module then writes ``from derivations.symbols import m, gamma``, and a
document's nomenclature names the same symbols by their ``name``.
"""

from __future__ import annotations

from collections.abc import Mapping

import sympy as sp

from ..errors import DerivationError

__all__ = ("positive", "real", "vocabulary")


def positive(name: str) -> sp.Symbol:
    """A magnitude: a speed, a mass, a density."""
    return sp.Symbol(name, positive=True)


def real(name: str) -> sp.Symbol:
    """A quantity of either sign, such as a flight-path angle."""
    return sp.Symbol(name, real=True)


def vocabulary(namespace: Mapping[str, object]) -> dict[str, sp.Symbol]:
    """Every symbol bound at the top of ``namespace`` (a module's ``globals()``), by name.

    A symbol bound to a name other than its own (``n = positive("m")``) is refused: the
    document would name one thing and the derivations import another.
    """
    table: dict[str, sp.Symbol] = {}
    for bound, value in namespace.items():
        if not isinstance(value, sp.Symbol):
            continue
        if value.name != bound:
            raise DerivationError(f"symbol {value.name!r} is bound to the name {bound!r}")
        table[bound] = value
    return table
