"""What the reader infers, so that a document need not write it: a formula's arguments,
and a simulated case's roles, that are inputs of the same name.

``:formula: ballistic.q_peak`` with no ``:with:`` for ``k``, ``beta``, ``H`` ... takes the
inputs ``k``, ``beta``, ``H`` ... of the table, as ``:with: k=k, beta=beta, H=H`` would
write them; so does a ``{simulation}``'s case for its roles (``H``, ``rho_0``, ``g_0``).
An argument or role that no input names still needs its ``:with:`` value; one the
directive binds keeps its binding.
"""

from __future__ import annotations

from dataclasses import replace

from ..derive.registry import Registry
from ..dynamics.simulation import Simulation
from .exam import CaseUse, Input
from .model import Block, NumberBlock

__all__ = ("with_named_arguments", "with_named_roles")


def with_named_arguments(
    blocks: list[Block], inputs: list[Input], registry: Registry
) -> list[Block]:
    """``blocks`` with each formula number's unbound arguments bound to the inputs of
    their names."""
    names = {i.name for i in inputs}
    out: list[Block] = []
    for block in blocks:
        formula = None
        if isinstance(block, NumberBlock) and block.formula is not None:
            formula = registry.formulas.get(block.formula)
        if formula is None or not isinstance(block, NumberBlock):
            out.append(block)
            continue
        given = {name for name, _ in block.arguments}
        added = tuple(
            (str(s), str(s)) for s in formula.arguments if str(s) not in given and str(s) in names
        )
        out.append(replace(block, arguments=block.arguments + added) if added else block)
    return out


def with_named_roles(use: CaseUse, simulation: Simulation, names: set[str]) -> CaseUse:
    """``use`` with each role its ``:with:`` leaves out bound to the input of its name."""
    given = {role for role, _ in use.bindings}
    added = tuple(
        (r.name, r.name) for r in simulation.roles if r.name not in given and r.name in names
    )
    return replace(use, bindings=use.bindings + added) if added else use
