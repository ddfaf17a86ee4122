"""dynamics.json: each analytic answer beside the full-dynamics integration (in the README)."""

from __future__ import annotations

import json
from collections.abc import Sequence

from ..dynamics.model import RTOL
from ..simulate import Simulated

__all__ = ("SCHEMA_VERSION", "dynamics_json")

SCHEMA_VERSION = 1


def _number(value: float | None, digits: int = 10) -> float | None:
    return None if value is None else float(f"{value:.{digits}g}")


def dynamics_json(exam: str, simulated: Sequence[Simulated]) -> str:
    cases = []
    results = []
    for case in simulated:
        simulation = case.simulation
        cases.append(
            {
                "id": case.id,
                "ref": case.ref,
                "title": case.title,
                "inputs": [
                    {
                        "symbol": symbol,
                        "name": inp.name,
                        "value": inp.number.text,
                        "unit": inp.unit.text,
                        "source": f"{inp.kind}: {inp.provenance}",
                    }
                    for symbol, inp in case.inputs
                ],
                "derived": [
                    {"symbol": d.symbol, "value": _number(d.value), "unit": d.unit, "how": d.how}
                    for d in case.outcome.derived
                ],
                "end_condition": simulation.end_condition,
                "remainder": simulation.remainder,
                "error": case.outcome.error,
            }
        )
        for comparison in case.outcome.comparisons:
            results.append(
                {
                    "case": case.id,
                    "quantity": comparison.quantity,
                    "unit": comparison.unit,
                    "analytic": _number(comparison.analytic),
                    "simulated": _number(comparison.simulated),
                    "relative_difference": _number(comparison.relative_difference, 4),
                    "cause": comparison.cause,
                    "without_cause": _number(comparison.without),
                    "residual": _number(comparison.residual, 2),
                    "note": comparison.note,
                }
            )
    document = {
        "schema_version": SCHEMA_VERSION,
        "exam": exam,
        "integrator": f"scipy.integrate.solve_ivp, DOP853, rtol {RTOL:g}",
        "cases": cases,
        "results": results,
    }
    return json.dumps(document, indent=2, ensure_ascii=False) + "\n"
