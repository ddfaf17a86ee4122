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
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType

import sympy as sp

from .derivation import Claim, Derivation, Formula
from .figures import PlotFunction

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
    """Functions of SI floats (by keyword) that draw a :class:`~reentry_exams.figures.Plot`."""


def _modules(root: Path) -> list[ModuleType]:
    folder = root / "derivations"
    if not (folder / "symbols.py").is_file():
        raise FileNotFoundError(
            f"{folder}/symbols.py not found: is {root} a reentry-exams project?"
        )
    if str(root) not in sys.path:
        sys.path.insert(0, str(root))
    names = sorted(p.stem for p in folder.glob("*.py") if not p.stem.startswith("_"))
    return [importlib.import_module(f"derivations.{name}") for name in names]


def load_registry(root: Path) -> Registry:
    """Import every module of ``root/derivations`` and index what they define."""
    vocabulary: dict[str, sp.Symbol] = {}
    derivations: dict[str, Derivation] = {}
    definitions: dict[str, dict[sp.Expr, sp.Expr]] = {}
    formulas: dict[str, Formula] = {}
    claims: dict[str, Claim] = {}
    plots: dict[str, PlotFunction] = {}
    for module in _modules(root):
        short = module.__name__.rsplit(".", 1)[-1]
        vocabulary.update(getattr(module, "SYMBOLS", {}) if short == "symbols" else {})
        for derivation in getattr(module, "DERIVATIONS", ()):
            derivations[derivation.name] = derivation
            definitions[derivation.name] = dict(getattr(module, "DEFINITIONS", {}))
        formulas.update({f"{short}.{k}": v for k, v in getattr(module, "FORMULAS", {}).items()})
        claims.update({f"{short}.{k}": v for k, v in getattr(module, "CLAIMS", {}).items()})
        plots.update({f"{short}.{k}": v for k, v in getattr(module, "PLOTS", {}).items()})
    return Registry(vocabulary, derivations, definitions, formulas, claims, plots)
