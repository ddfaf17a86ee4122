"""What the CI formats report: each check as a finding with its file, line and one-line
message, the same for GitHub annotations, JUnit and SARIF.

Paths are relative to the repository (``prefix`` is where the project stands in it),
since that is what a pull request's lines are. A derivation step shared by several exams
is one finding, not one per exam. Every text in a finding is made visible
(:mod:`..visible`): an ESC in an author's note or a newline in a file name is spelled out,
since XML cannot hold most control characters and a CI log would run them. With
``verify --changed``, a check the base's version checked and this one no longer does
carries its :class:`~..checks.lapsed.Lapsed`: each format reports it as a warning.
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass

from ..checks.lapsed import Lapsed
from ..checks.verdict import Check, Status
from ..latex.text import dollars
from ..report.errata import place
from ..visible import visible

__all__ = ("Finding", "Lines", "findings", "lapsed_sentence")

_SPACES = re.compile(r"[ \t\r\n]+")


@dataclass(frozen=True, slots=True)
class Finding:
    exam: str
    """The exam's id; ``derivations`` for a step, which exams share."""
    check: Check
    file: str
    """Relative to the repository, with ``/`` (``solutions/x.md``), or absolute for a
    document outside the project; visible."""
    line: int | None
    title: str
    """``(28) failed``, ``2d erratum``: the check's label and status, visible."""
    message: str
    """The verdict's sentence on one line, its math between ``$``, visible."""
    latex: str
    """What the check read, on one line, visible."""
    lapsed: Lapsed | None = None
    """With ``--changed``: what the base's version checked here that this one does not."""


def _one_line(text: str) -> str:
    """``text``'s lines and runs of spaces joined by one space (any other separator stays,
    for :func:`visible` to spell out)."""
    return _SPACES.sub(" ", text).strip(" ")


Lines = Mapping[str, Sequence[tuple[str, int]]]
"""Per step name, the ``(module, line)`` of each ``Step`` of that name."""


def _where(
    check: Check, modules: Mapping[str, str], prefix: str, lines: Lines
) -> tuple[str, int | None]:
    if check.kind == "step":  # derivations/<derivation>: the module that defines it
        name = check.where.removeprefix("derivations/")
        module = modules.get(name, name)
        defined = lines.get(check.ref.partition("/")[2], ())
        # Its own module's step of that name, else the one module that has one.
        at = next((n for m, n in defined if m == module), None)
        if at is None and len(defined) == 1:
            module, at = defined[0]
        return f"{prefix}derivations/{module}.py", at
    path, line = check.place
    return (path if path.startswith("/") else f"{prefix}{path}"), line


def _label(check: Check) -> str:
    place = check.ref
    if check.line:
        place += f" line {check.line}"
    if check.pair and check.pair > 1:
        place += f" equation {check.pair}"
    return place


def lapsed_sentence(lapsed: Lapsed) -> str:
    """``(12), line 3: was verified on main, now unchecked``: where, and what changed."""
    check = lapsed.check
    if check.kind in ("equation", "relation"):
        at = place(check, lines=2)
        if check.kind == "relation":
            at = f"{at}, relation in the text" if at else "relation in the text"
    elif check.kind == "answer":
        at = f"the number {check.claimed_text}" if check.claimed_text else "the number"
    else:
        at = check.kind
    where = f"{check.ref}, {at}" if at else check.ref
    return visible(_one_line(f"{where}: {lapsed.change}"))


def findings(
    verdicts: Sequence[tuple[str, Sequence[Check]]],
    modules: Mapping[str, str],
    prefix: str = "",
    lines: Lines | None = None,
    lapsed: Mapping[str, Sequence[Lapsed]] | None = None,
) -> Iterator[Finding]:
    """Every check of every exam (``(exam id, checks)``), as a finding; ``modules`` names
    the module of each derivation and ``lines`` where each step is written, for a step's
    file and line; ``lapsed``, per exam id, the checks that lapsed since the base."""
    since = {
        (exam, item.check.id): item for exam, items in (lapsed or {}).items() for item in items
    }
    steps: set[str] = set()
    for exam, checks in verdicts:
        for check in checks:
            owner = exam
            if check.kind == "step":
                if check.id in steps:
                    continue
                steps.add(check.id)
                owner = "derivations"
            file, line = _where(check, modules, prefix, lines or {})
            message = _one_line(dollars(check.detail))
            if check.status is Status.ERRATUM and check.corrected:
                message += f" Corrected: {_one_line(check.corrected_text or '')}"
            title = visible(f"{_label(check)} {check.status}")
            latex = visible(_one_line(check.latex or ""))
            gone = since.get((exam, check.id))
            yield Finding(owner, check, visible(file), line, title, visible(message), latex, gone)
