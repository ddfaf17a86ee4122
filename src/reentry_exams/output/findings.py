"""What the CI formats report: each check as a finding with its file, line and one-line
message, the same for GitHub annotations, JUnit and SARIF."""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass

from ..checks.verdict import Check, Status
from ..latex.text import dollars

__all__ = ("Finding", "findings")


@dataclass(frozen=True, slots=True)
class Finding:
    exam: str
    check: Check
    file: str
    """Relative to the project root, with ``/``: ``solutions/x.md``, ``derivations/eom.py``."""
    line: int | None
    title: str
    """``(28) failed``, ``2d erratum``: the check's label and status."""
    message: str
    """The verdict's sentence on one line, its math between ``$``."""


def _where(check: Check, modules: Mapping[str, str]) -> tuple[str, int | None]:
    if check.kind == "step":  # derivations/<derivation>: the module that defines it
        name = check.where.removeprefix("derivations/")
        return f"derivations/{modules.get(name, name)}.py", None
    path, _, line = check.where.rpartition(":")
    return (path, int(line)) if line.isdigit() else (check.where, None)


def _label(check: Check) -> str:
    place = check.ref
    if check.line:
        place += f" line {check.line}"
    if check.pair and check.pair > 1:
        place += f" equation {check.pair}"
    return place


def findings(
    verdicts: Sequence[tuple[str, Sequence[Check]]], modules: Mapping[str, str]
) -> Iterator[Finding]:
    """Every check of every exam (``(exam id, checks)``), as a finding; ``modules`` names
    the module of each derivation, for a step's file."""
    for exam, checks in verdicts:
        for check in checks:
            file, line = _where(check, modules)
            message = " ".join(dollars(check.detail).split())
            if check.status is Status.ERRATUM and check.corrected:
                message += f" Corrected: {check.corrected}"
            yield Finding(exam, check, file, line, f"{_label(check)} {check.status}", message)
