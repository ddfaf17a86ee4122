"""The derivations of a project: its ``derivations/`` modules, loaded by name.

Each module may define ``DERIVATIONS`` (a tuple of :class:`Derivation`),
``FORMULAS``, ``CLAIMS`` and ``PLOTS`` (dicts by name) and ``DEFINITIONS`` (substitutions
such as ``D -> L/LD`` applied before comparing a document's equation).
Documents refer to them as ``module.name`` (formulas, claims, plots) and
``derivation/step[line]`` (equations); nothing in a document is imported or run.
"""

from __future__ import annotations

import importlib
import sys
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType

import sympy as sp

from ..dynamics.simulation import Simulation
from ..errors import DerivationError
from .derivation import Derivation
from .library import Claim, Formula
from .plots import PlotFunction

__all__ = ("Registry", "load_registry")


@dataclass(frozen=True)
class Registry:
    vocabulary: dict[str, sp.Symbol]
    derivations: dict[str, Derivation]
    definitions: dict[str, dict[sp.Expr, sp.Expr]]
    """Per derivation name, the substitutions applied before comparing equations."""
    formulas: dict[str, Formula]
    claims: dict[str, Claim]
    plots: dict[str, PlotFunction] = field(default_factory=dict)
    """Functions of SI floats (by keyword) that draw a :class:`~.plots.Plot`, each with the
    unit of every value it takes (:func:`~.plots.plot`)."""
    notation: dict[sp.Symbol, str] = field(default_factory=dict)
    """How a document writes the symbols the derivations name for themselves (``LD`` is
    ``L/D``), from each module's ``NOTATION``; a document's nomenclature comes first."""
    simulations: dict[str, Simulation] = field(default_factory=dict)
    """The cases integrated with the full equations of motion, from each module's
    ``SIMULATIONS`` (``module.name``)."""
    owners: dict[str, tuple[str, ...]] = field(default_factory=dict)
    """Per claim and plot (``module.name``), the derivations its module defines: what it
    rests on."""
    modules: dict[str, str] = field(default_factory=dict)
    """Per derivation, the module that defines it (``pull-up``: ``pull_up``)."""

    @property
    def all_definitions(self) -> dict[sp.Expr, sp.Expr]:
        """Every module's definitions, for checks bound to no single derivation."""
        return {k: v for d in self.definitions.values() for k, v in d.items()}

    @property
    def all_positive(self) -> tuple[sp.Expr, ...]:
        """What any derivation declares positive, for checks bound to no single one."""
        return tuple(p for d in self.derivations.values() for p in d.positive)


def _modules(root: Path) -> list[ModuleType]:
    folder = root / "derivations"
    if not (folder / "symbols.py").is_file():
        raise FileNotFoundError(
            f"{folder}/symbols.py not found: is {root} a reentry-exams project?"
        )
    if str(root) not in sys.path:
        sys.path.insert(0, str(root))
    names = sorted(p.stem for p in folder.glob("*.py") if not p.stem.startswith("_"))
    return [_imported(folder, name) for name in names]


def _imported(folder: Path, name: str) -> ModuleType:
    """``derivations.name``; a module that fails to load is named with the file and line
    where it failed (a typo in a step's name is a ``NameError`` there), not a traceback."""
    try:
        return importlib.import_module(f"derivations.{name}")
    except Exception as error:  # an author's module may raise anything while it loads
        frames = [f for f in traceback.extract_tb(error.__traceback__) if _within(f, folder)]
        where = f"{frames[-1].filename}:{frames[-1].lineno}" if frames else f"{folder}/{name}.py"
        said = (
            str(error) if isinstance(error, DerivationError) else f"{type(error).__name__}: {error}"
        )
        raise DerivationError(f"{where}: {said}") from error


def _within(frame: traceback.FrameSummary, folder: Path) -> bool:
    return Path(frame.filename).resolve().is_relative_to(folder.resolve())


def _named_as_written(module: ModuleType, attribute: str, key: object) -> None:
    """A name of ``FORMULAS`` or ``CLAIMS`` is what a document writes after the module's
    name (``:formula: terminal.speed``): a Python identifier."""
    if not (isinstance(key, str) and key.isidentifier()):
        where = getattr(module, "__file__", module.__name__)
        raise DerivationError(
            f"{where}: {attribute} name {key!r} is not a name a document can write as "
            f"module.name: letters, digits and _ (not -), starting with a letter"
        )


def _check_source(registry: Registry, name: str, formula: Formula) -> None:
    """A formula comes from a step of a derivation that a module lists in ``DERIVATIONS``
    (a derivation left out of it would be checked by nothing)."""
    owner = formula.step.owner
    if owner is None or registry.derivations.get(owner.name) is not owner:
        raise DerivationError(
            f"formula {name}: its step {formula.step.name!r} belongs to no derivation "
            "listed in a module's DERIVATIONS"
        )


def _declared(module: ModuleType, name: str, plot: object) -> PlotFunction:
    """A plot of ``PLOTS``, which says the unit of each value it takes: without them, a
    document's value of another kind (a speed for an L/D) would be drawn unnoticed."""
    if not isinstance(plot, PlotFunction):
        raise DerivationError(
            f"{module.__file__}: plot {name} of PLOTS does not say the unit of the values it "
            'takes: decorate it with @plot(V_E="m/s", LD="1", ...) from reentry_exams.derive'
        )
    return plot


def load_registry(root: Path) -> Registry:
    """Import every module of ``root/derivations`` and index what they define."""
    registry = Registry({}, {}, {}, {}, {}, {}, {}, {})
    for module in _modules(root):
        short = module.__name__.rsplit(".", 1)[-1]
        if short == "symbols":
            registry.vocabulary.update(getattr(module, "SYMBOLS", {}))
        own = tuple(d.name for d in getattr(module, "DERIVATIONS", ()))
        for derivation in getattr(module, "DERIVATIONS", ()):
            registry.derivations[derivation.name] = derivation
            registry.modules[derivation.name] = short
            registry.definitions[derivation.name] = dict(getattr(module, "DEFINITIONS", {}))
        for attribute, table in (("FORMULAS", registry.formulas), ("CLAIMS", registry.claims)):
            entries = getattr(module, attribute, {})
            for key in entries:
                _named_as_written(module, attribute, key)
            table.update({f"{short}.{k}": v for k, v in entries.items()})
        registry.notation.update(getattr(module, "NOTATION", {}))
        for name, plot in getattr(module, "PLOTS", {}).items():
            registry.plots[f"{short}.{name}"] = _declared(module, name, plot)
        for name, simulation in getattr(module, "SIMULATIONS", {}).items():
            registry.simulations[f"{short}.{name}"] = simulation
        for name in [*getattr(module, "CLAIMS", {}), *getattr(module, "PLOTS", {})]:
            registry.owners[f"{short}.{name}"] = own
    for name, formula in registry.formulas.items():  # after every module: any may be named
        _check_source(registry, name, formula)
    return registry
