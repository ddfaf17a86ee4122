"""``verify --format``: the verdicts for a machine (json) or a CI platform (github, junit,
sarif); ``table``, for a terminal, is :mod:`.console`'s. JSON keeps every value, with
what a terminal or a CI log would act on as a ``\\u`` escape (:func:`..visible.visible_json`)."""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence

from ..checks.lapsed import Lapsed
from ..checks.verdict import Check
from ..defaults import FORMATS
from ..visible import visible_json
from .findings import Lines, findings, lapsed_sentence
from .github import workflow_commands
from .junit import junit_xml
from .sarif import sarif_json
from .verification import SCHEMA_VERSION

__all__ = ("FORMATS", "formatted")


def formatted(
    kind: str,
    verdicts: Sequence[tuple[str, Sequence[Check]]],
    modules: Mapping[str, str],
    prefix: str = "",
    lines: Lines | None = None,
    lapsed: Mapping[str, Sequence[Lapsed]] | None = None,
) -> str:
    """The verdicts of every exam (``(exam id, checks)``) in format ``kind`` (not table);
    ``prefix`` is where the project stands in its repository (``course/``), ``lines``
    where each derivation step is written, ``lapsed`` (per exam id, with ``--changed``)
    the checks the base's version made that this one does not."""
    if kind == "json":
        document = {
            "schema_version": SCHEMA_VERSION,
            "exams": [
                {
                    "exam": exam,
                    "checks": [c.as_json() for c in checks],
                    "lapsed": [_lapsed_json(item) for item in (lapsed or {}).get(exam, ())],
                }
                for exam, checks in verdicts
            ],
        }
        return visible_json(json.dumps(document, indent=2, ensure_ascii=False)) + "\n"
    found = list(findings(verdicts, modules, prefix, lines, lapsed))
    if kind == "github":
        return workflow_commands(found)
    if kind == "junit":
        return junit_xml(found)
    if kind == "sarif":
        return sarif_json(found)
    raise ValueError(f"unknown format {kind!r} (expected one of {', '.join(FORMATS)})")


def _lapsed_json(item: Lapsed) -> dict[str, str]:
    return {
        "id": item.check.id,
        "was": str(item.was),
        "now": str(item.check.status),
        "base": item.base,
        "message": lapsed_sentence(item),
    }
