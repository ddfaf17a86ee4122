"""``--format sarif``: SARIF 2.1.0 for code-scanning views.

One result per failed check (level ``error``), per erratum (``warning``) and, with
``verify --changed``, per check the base's version checked and this one leaves unchecked
or takes as an input (``warning``), on the document's line, under one rule each; a stable
fingerprint (the exam and the check's id, which holds no line of the file) lets a view
follow a result across commits.
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from pathlib import Path
from urllib.parse import quote

from .. import __version__
from ..checks.verdict import Status
from ..visible import visible_json
from .findings import Finding, lapsed_sentence

__all__ = ("sarif_json",)

SCHEMA = "https://json.schemastore.org/sarif-2.1.0.json"
_LAPSED = "no-longer-checked"
_RULES = {
    str(Status.FAILED): (
        "failed",
        "error",
        "A check of the solution failed",
        "An equation, number or claim of the solution does not follow from its derivation "
        "or recomputation, and the document records no erratum for it.",
    ),
    str(Status.ERRATUM): (
        "erratum",
        "warning",
        "The solution is wrong here, and the document records it",
        "The document records an erratum here, and its correction verifies.",
    ),
    _LAPSED: (
        _LAPSED,
        "warning",
        "A check the base's version made is no longer made",
        "The base's version of the document checked this (it verified, recorded an erratum, "
        "failed or quoted an input), and this version leaves it unchecked or only quotes an "
        "input: nothing checks what it says now.",
    ),
}


def _uri(file: str) -> str:
    """A relative path percent-encoded, an absolute one as a ``file://`` URI."""
    if file.startswith("/"):
        return Path(file).as_uri()
    return quote(file)


def sarif_json(found: Iterable[Finding]) -> str:
    rules = [
        {
            "id": rule,
            "shortDescription": {"text": short},
            "fullDescription": {"text": full},
            "defaultConfiguration": {"level": level},
        }
        for rule, level, short, full in _RULES.values()
    ]
    results = []
    for finding in found:
        key = _LAPSED if finding.lapsed else str(finding.check.status)
        rule = _RULES.get(key)
        if rule is None:
            continue
        text = f"{finding.title}: {finding.message}"
        if finding.lapsed is not None:
            text = f"{lapsed_sentence(finding.lapsed)}. {finding.message}"
        region = {"startLine": finding.line} if finding.line is not None else None
        location: dict[str, object] = {"artifactLocation": {"uri": _uri(finding.file)}}
        if region:
            location["region"] = region
        results.append(
            {
                "ruleId": rule[0],
                "ruleIndex": list(_RULES).index(key),
                "level": rule[1],
                "message": {"text": text},
                "locations": [{"physicalLocation": location}],
                "partialFingerprints": {"checkId/v1": f"{finding.exam}/{finding.check.id}"},
            }
        )
    log = {
        "$schema": SCHEMA,
        "version": "2.1.0",
        "runs": [
            {
                "tool": {
                    "driver": {
                        "name": "reentry-exams",
                        "version": __version__,
                        "rules": rules,
                    }
                },
                "results": results,
            }
        ],
    }
    return visible_json(json.dumps(log, indent=2, ensure_ascii=False)) + "\n"
