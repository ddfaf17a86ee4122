"""The units a document may write, taken from SymPy's unit system (``sympy.physics.units``).

Every SI unit (the seven base units and the derived units with names of their own), the
units accepted beside the SI that a solution meets (minute, hour, day, degree, litre,
tonne, bar, electronvolt), and every SI prefix on each unit that takes one: ``MJ``,
``kW``, ``MPa``, ``µm`` (also ``um``), ``g``, ``mbar``. SymPy says what each is: its
scale and its dimension; this module only names them as documents write them, and keeps
the value in SI (a kilogram, not SymPy's gram, is the unit of mass).

Why SymPy's and not pint's registry: SymPy is already what the engine computes with, its
scale factors are exact rationals (the interval checks need ``pi/180``, not a float), and
it adds no dependency. It has no parser for unit strings, which :mod:`.units` is.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from .dimension import BASE, Dimension

__all__ = ("MICRO", "names", "unit_named")

#: The one spelling of the micro prefix in a unit's text; ``u``, ``μ`` and ``\mu`` read as it.
MICRO = "µ"

#: (how a document writes it, SymPy's name for it, whether an SI prefix may stand before it).
_NAMED = (
    ("m", "meter", True),
    ("g", "gram", True),
    ("s", "second", True),
    ("A", "ampere", True),
    ("K", "kelvin", True),
    ("mol", "mole", True),
    ("cd", "candela", True),
    ("rad", "radian", False),
    ("sr", "steradian", False),
    ("Hz", "hertz", True),
    ("N", "newton", True),
    ("Pa", "pascal", True),
    ("J", "joule", True),
    ("W", "watt", True),
    ("C", "coulomb", True),
    ("V", "volt", True),
    ("F", "farad", True),
    ("ohm", "ohm", True),
    ("S", "siemens", True),
    ("Wb", "weber", True),
    ("T", "tesla", True),
    ("H", "henry", True),
    ("lx", "lux", True),
    ("Bq", "becquerel", True),
    ("Gy", "gray", True),
    ("kat", "katal", True),
    ("min", "minute", False),
    ("h", "hour", False),
    ("d", "day", False),
    ("deg", "degree", False),
    ("L", "liter", True),
    ("l", "liter", True),
    ("t", "tonne", True),
    ("bar", "bar", True),
    ("eV", "electronvolt", True),
)
#: SymPy's base dimensions by the names :data:`.dimension.BASE` gives them.
_BASE_OF = {
    "mass": "mass",
    "length": "length",
    "time": "time",
    "temperature": "temperature",
    "current": "current",
    "amount_of_substance": "amount",
    "luminous_intensity": "luminous",
}


@cache
def _si(name: str) -> tuple[sp.Expr, Dimension]:
    """SymPy's unit ``name``'s value in the SI (kilograms, not grams) and its dimension,
    asked once a process, and only for the units a document writes."""
    from sympy.physics import units as sympy_units
    from sympy.physics.units.systems.si import SI

    quantity = getattr(sympy_units, name)
    system = SI.get_dimension_system()
    dependencies = system.get_dimensional_dependencies(SI.get_quantity_dimension(quantity))
    exponents = dict.fromkeys(BASE, 0)
    for base, power in dependencies.items():
        named = _BASE_OF.get(str(base.name))
        if named is None:  # the steradian's solid angle: dimensionless, as the SI has it
            continue
        exponents[named] = power
    # SymPy keeps mass in grams: a kilogram is 1000 of its units.
    factor = SI.get_quantity_scale_factor(quantity) / sp.Integer(1000) ** exponents["mass"]
    return factor, Dimension.of(**exponents)


#: How a document writes each unit: SymPy's name for it, and whether it takes a prefix.
_WRITTEN = {written: (name, prefixable) for written, name, prefixable in _NAMED}


@cache
def _prefixes() -> dict[str, sp.Expr]:
    """Each SI prefix as a document writes it, with its factor (``µ`` and ``u`` for micro)."""
    from sympy.physics.units.prefixes import PREFIXES

    spelled: dict[str, sp.Expr] = {}
    for abbreviation, prefix in PREFIXES.items():
        for written in (MICRO, "u") if abbreviation == "mu" else (abbreviation,):
            spelled[written] = prefix.scale_factor
    return spelled


@cache
def names() -> tuple[str, ...]:
    """Every unit name a document may write, an exact name before a prefixed one of the
    same spelling (``cd`` is the candela, not a centiday)."""
    written = list(_WRITTEN)
    for prefix in _prefixes():
        for base, (_, prefixable) in _WRITTEN.items():
            if prefixable and prefix + base not in _WRITTEN:
                written.append(prefix + base)
    return tuple(dict.fromkeys(written))


@cache
def unit_named(written: str) -> tuple[sp.Expr, Dimension] | None:
    """The SI value and the dimension of the unit a document writes as ``written``, or
    None when the vocabulary has no such unit."""
    if written in _WRITTEN:
        return _si(_WRITTEN[written][0])
    for prefix, factor in _prefixes().items():
        base = written[len(prefix) :]
        if written.startswith(prefix) and _WRITTEN.get(base, ("", False))[1]:
            si, dimension = _si(_WRITTEN[base][0])
            return factor * si, dimension
    return None
