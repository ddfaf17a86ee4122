"""The one summary line of an exam's verdicts, by kind of check and status."""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable

from .verdict import Check, Status

__all__ = ("counts", "summary")

_KINDS = {
    "equation": "equations",
    "relation": "relations in the text",
    "answer": "numbers",
    "claim": "claims (true/false answers and the limits argued)",
    "figure": "figures (the values drawn)",
    "step": "derivation steps",
}


def counts(checks: Iterable[Check]) -> dict[str, dict[str, int]]:
    """Per kind (``equation``, ``answer``, ``claim``, ``figure``, ``step``), the count of each
    status."""
    found: dict[str, Counter[str]] = {}
    for check in checks:
        found.setdefault(check.kind, Counter())[str(check.status)] += 1
    return {kind: dict(counter) for kind, counter in found.items()}


def summary(checks: Iterable[Check]) -> str:
    """``equations: 57 verified, 10 errata, 2 unchecked; numbers: ...``."""
    by_kind = counts(checks)
    parts = []
    for kind, name in _KINDS.items():
        of_kind = by_kind.get(kind, {})
        shown = ", ".join(s.counted(of_kind[s]) for s in Status if of_kind.get(s))
        if shown:
            parts.append(f"{name}: {shown}")
    return "; ".join(parts)
