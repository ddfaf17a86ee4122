"""``reentry-exams lint``: the course's rules a document may break and still build (its
citations), what it leaves unchecked without saying so (a rounding nothing quotes), and
what a reader may take another way (a symbol after a number that also writes a unit).

Each finding is one line, ``file:line: warning: ...`` (``error`` with ``--strict``), in the
form editors and CI logs link to; the exit status is 1 only with ``--strict`` and a finding.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from pybtex.database import BibliographyData

from ..derive.registry import load_registry
from ..document import read_document
from ..document.bibliography import read_bibliography
from ..document.citations import citation_findings
from ..document.roundings import rounding_findings
from ..document.shadows import shadow_findings
from ..visible import visible

__all__ = ("run_lint",)


def run_lint(args: argparse.Namespace, root: Path, documents: list[Path]) -> int:
    """Read every document (a malformed one is DocumentError) and print its findings."""
    registry = load_registry(root)
    level = "error" if args.strict else "warning"
    count = 0
    for path in documents:
        exam = read_document(path.absolute(), registry)
        bib = read_bibliography(exam.bibliography) if exam.bibliography else BibliographyData()
        findings = [*citation_findings(exam, bib), *rounding_findings(exam), *shadow_findings(exam)]
        for finding in findings:
            where, message = visible(finding.location.where(root)), visible(finding.message)
            print(f"{where}: {level}: {message}")
            count += 1
    noun = "finding" if count == 1 else "findings"
    documents_said = "1 document" if len(documents) == 1 else f"{len(documents)} documents"
    print(f"{count} {noun} in {documents_said}", file=sys.stderr)
    return 1 if args.strict and count else 0
