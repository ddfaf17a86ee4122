"""The symbols of a project's ``derivations/symbols.py``: made once, imported by name.

::

    m = positive("m")
    gamma = real("gamma")
    gamma_E = negative("gamma_E")
    SYMBOLS = vocabulary(globals())

A derivation module then writes ``from derivations.symbols import m, gamma``, and a
document's nomenclature names the same symbols by their ``name``.
"""

from __future__ import annotations

from collections.abc import Mapping

import sympy as sp

from ..errors import DerivationError

__all__ = ("assuming", "negative", "positive", "real", "vocabulary")


def positive(name: str) -> sp.Symbol:
    """A magnitude: a speed, a mass, a density."""
    return sp.Symbol(name, positive=True)


def negative(name: str) -> sp.Symbol:
    """A quantity below zero wherever the course uses it, such as the flight-path angle of
    an entry from above: SymPy then knows ``|gamma_E| = -gamma_E``."""
    return sp.Symbol(name, negative=True)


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


def assuming(*relations: sp.Rel) -> tuple[sp.Expr, ...]:
    """A derivation's ``positive=`` from the sign and range assumptions it rests on:
    ``assuming(gamma_E < 0, x < 1)`` is ``(-gamma_E, 1 - x)``. A range ``0 < x < 1`` is two
    relations (Python cannot chain SymPy's). One the symbols' own assumptions already decide
    before it gets here (``x > 0`` or ``x >= 0`` of a positive ``x``) adds nothing if true and
    is refused if false, as is ``==`` (Python's, which is False) and an inequality that is
    not strict: ``positive`` means greater than zero."""
    out: list[sp.Expr] = []
    for relation in relations:
        if relation is sp.true or relation is True:
            continue
        if relation is sp.false or relation is False:
            raise DerivationError(
                "assuming(...): a relation is false for its symbols' own assumptions (or is "
                "an ==, which Python decides): write a strict inequality that can hold"
            )
        if isinstance(relation, sp.StrictGreaterThan | sp.StrictLessThan):
            out.append(relation.gts - relation.lts)
        else:
            raise DerivationError(f"assuming({relation}): write a strict inequality, < or >")
    return tuple(out)
