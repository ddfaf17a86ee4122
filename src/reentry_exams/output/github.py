"""``--format github``: a GitHub Actions workflow command per failed check and erratum.

A failure is an ``::error``, an erratum a ``::warning``, each on the document's line, so
the pull request shows it on the line a contributor changed; so is a check that lapsed
since the base (``verify --changed``): a line verified there and left unchecked here is
a ``::warning``. Every value is made visible (:mod:`..visible`; no line break, control
character or separator of a document or a file name reaches the log) and then escaped as
the runner expects (``%``, ``\\r``, ``\\n``; in properties also ``:`` and ``,``).
"""

from __future__ import annotations

from collections.abc import Iterable

from ..checks.verdict import Status
from ..visible import visible
from .findings import Finding, lapsed_sentence

__all__ = ("error_command", "workflow_commands")

_LEVEL = {Status.FAILED: "error", Status.ERRATUM: "warning"}


def _data(text: str) -> str:
    return text.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")


def _property(text: str) -> str:
    return _data(text).replace(":", "%3A").replace(",", "%2C")


def error_command(file: str, line: int | None, title: str, message: str) -> str:
    """One ``::error`` command: for a malformed document, which has no verdicts."""
    where = f"file={_property(visible(file))}" + (f",line={line}" if line is not None else "")
    return f"::error {where},title={_property(visible(title))}::{_data(visible(message))}"


def workflow_commands(found: Iterable[Finding]) -> str:
    """The workflow commands, one a line (nothing for an exam where nothing failed)."""
    lines = []
    # Errors first, then what lapsed since the base (an exam may have a dozen errata):
    # GitHub shows at most ten annotations of each level per step.
    for finding in sorted(found, key=_rank):
        level = "warning" if finding.lapsed else _LEVEL.get(finding.check.status)
        if level is None:
            continue
        where = f"file={_property(finding.file)}"
        if finding.line is not None:
            where += f",line={finding.line}"
        title, message = finding.title, finding.message
        if finding.lapsed is not None:
            title = title.removesuffix(str(finding.check.status)) + "no longer checked"
            message = f"{lapsed_sentence(finding.lapsed)}. {message}"
        title = _property(f"{title} ({visible(finding.exam)})")
        lines.append(f"::{level} {where},title={title}::{_data(message)}")
    return "\n".join(lines)


def _rank(finding: Finding) -> int:
    if finding.check.status is Status.FAILED:
        return 0
    return 1 if finding.lapsed else 2
