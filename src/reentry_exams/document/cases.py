"""The simulated cases a document runs: each a case of ``derivations/``, each role bound once
to an input of the kind it needs.

A case takes its values from the inputs table only, as its page lists them: with their
provenance, changed by ``solve --set``, drawn anew by a variant. An ``@id`` number or a
literal is refused, as a literal is in a figure: no input row, no provenance to show.
``build`` integrates the cases and ``verify`` does not, so each broken rule is a malformed
document (exit 2) at the directive's line, for both.
"""

from __future__ import annotations

from ..dynamics.simulation import Role, Simulation
from ..quantities.named import dimension_name
from ..quantities.units import parse_unit, same_dimension
from .arguments import with_named_roles
from .context import Context
from .drawn_values import kind_name
from .exam import CaseUse, Input

__all__ = ("case_misfit", "check_cases")


def case_misfit(role: Role, inp: Input) -> str | None:
    """Why input ``inp`` cannot be bound to ``role`` of a case, or None if it can."""
    unit = parse_unit(role.unit)
    if not same_dimension(unit.dimension, inp.unit.dimension):
        return (
            f"the input {inp.name} is {kind_name(inp.unit)}, where the case "
            f"needs {dimension_name(unit.dimension)}"
        )
    if role.unit == "rad" and inp.unit.text in ("", "1"):
        return f"the input {inp.name} is an angle and needs its unit (deg or rad)"
    return None


def _check_roles(context: Context, use: CaseUse, simulation: Simulation) -> None:
    line = use.location.line
    takes = [role.name for role in simulation.roles]
    given = [role for role, _ in use.bindings]
    said = f"simulation {use.name}: case {use.case}"
    for index, role in enumerate(given):
        if role not in takes:
            raise context.error(
                line, f"{said} takes no role {role!r} (it takes {', '.join(takes)})"
            )
        if role in given[:index]:
            raise context.error(line, f"{said}: role {role} is bound twice")
    missing = [role for role in takes if role not in given]
    if missing:
        raise context.error(
            line, f"{said} also needs {', '.join(missing)} (bind each to an input: role=input)"
        )


def _check_values(context: Context, use: CaseUse, simulation: Simulation) -> None:
    roles = {role.name: role for role in simulation.roles}
    inputs = {i.name: i for i in context.inputs}
    for role, bound in use.bindings:
        said = f"simulation {use.name}: {role}={bound}"
        inp = inputs.get(bound)
        if inp is None:
            kind = "a number" if bound.startswith("@") else f"undeclared input {bound!r}"
            raise context.error(
                use.location.line,
                f"{said}: {kind}, where a case takes an input of the inputs table (declare "
                "it in {inputs}, with its provenance)",
            )
        problem = case_misfit(roles[role], inp)
        if problem is not None:
            raise context.error(use.location.line, f"{said}: {problem}")


def check_cases(context: Context) -> None:
    """Each ``{simulation}`` named once, its case known, its roles bound to fitting inputs."""
    seen: dict[str, int] = {}
    for use in context.cases:
        if use.name in seen:
            raise context.error(
                use.location.line,
                f"simulation name {use.name!r} is already used at line {seen[use.name]}",
            )
        seen[use.name] = use.location.line
    names = {i.name for i in context.inputs}
    for index, use in enumerate(context.cases):
        line = use.location.line
        simulation = context.registry.simulations.get(use.case)
        if simulation is None:
            known = ", ".join(sorted(context.registry.simulations)) or "none"
            raise context.error(
                line, f"no simulated case {use.case!r} in derivations/ (known: {known})"
            )
        use = context.cases[index] = with_named_roles(use, simulation, names)
        _check_roles(context, use, simulation)
        _check_values(context, use, simulation)
