"""``--format github``: one GitHub Actions workflow command per failed check and erratum.

A failure is an ``::error``, an erratum a ``::warning``, each on the document's line, so
the pull request shows it on the line a contributor changed. Values are escaped as the
runner expects (``%``, ``\\r``, ``\\n``; in properties also ``:`` and ``,``).
"""

from __future__ import annotations

from collections.abc import Iterable

from ..checks.verdict import Status
from .findings import Finding, printable

__all__ = ("error_command", "workflow_commands")

_LEVEL = {Status.FAILED: "error", Status.ERRATUM: "warning"}


def _data(text: str) -> str:
    return text.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")


def _property(text: str) -> str:
    return _data(text).replace(":", "%3A").replace(",", "%2C")


def error_command(file: str, line: int | None, title: str, message: str) -> str:
    """One ``::error`` command: for a malformed document, which has no verdicts."""
    where = f"file={_property(file)}" + (f",line={line}" if line is not None else "")
    text = " ".join(printable(message).split())
    return f"::error {where},title={_property(title)}::{_data(text)}"


def workflow_commands(found: Iterable[Finding]) -> str:
    """The workflow commands, one a line (nothing for an exam where nothing failed)."""
    lines = []
    # Errors first: GitHub shows at most ten annotations of each level per step.
    for finding in sorted(found, key=lambda f: f.check.status is not Status.FAILED):
        level = _LEVEL.get(finding.check.status)
        if level is None:
            continue
        where = f"file={_property(finding.file)}"
        if finding.line is not None:
            where += f",line={finding.line}"
        title = _property(f"{finding.title} ({finding.exam})")
        lines.append(f"::{level} {where},title={title}::{_data(finding.message)}")
    return "\n".join(lines)
