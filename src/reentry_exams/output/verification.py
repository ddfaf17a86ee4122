"""verification.json: every verdict of an exam, machine-readable (documented in the README)."""

from __future__ import annotations

import json
from collections.abc import Sequence

from ..checks.verdict import Check

__all__ = ("SCHEMA_VERSION", "verification_json")

SCHEMA_VERSION = 4


def verification_json(exam: str, checks: Sequence[Check]) -> str:
    document = {
        "schema_version": SCHEMA_VERSION,
        "exam": exam,
        "checks": [c.as_json() for c in checks],
    }
    return json.dumps(document, indent=2, ensure_ascii=False) + "\n"
