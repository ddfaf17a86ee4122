"""``--format junit``: one test case per check, one test suite per exam.

A failed check is a ``<failure>``, an unchecked one ``<skipped>`` with its reason; a
verified check, an input and an erratum pass (an erratum is the document's recorded
mistake, not a broken build), the erratum with its correction in ``<system-out>``. Each
case names its file and line, as pytest's JUnit files do. With ``verify --changed``, a
check the base's version checked and this one does not says so first in its message.
Every text is the finding's, made visible, so that the XML holds no character XML 1.0
forbids, whatever a label holds.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable
from xml.etree import ElementTree

from ..checks.verdict import Status
from ..visible import visible
from .findings import Finding, lapsed_sentence

__all__ = ("junit_xml",)


def junit_xml(found: Iterable[Finding]) -> str:
    by_exam: dict[str, list[Finding]] = defaultdict(list)
    for finding in found:
        by_exam[finding.exam].append(finding)
    root = ElementTree.Element("testsuites", name="reentry-exams")
    totals = {"tests": 0, "failures": 0, "skipped": 0}
    for exam, cases in by_exam.items():
        failures = sum(f.check.status is Status.FAILED for f in cases)
        skipped = sum(f.check.status is Status.UNCHECKED for f in cases)
        suite = ElementTree.SubElement(
            root,
            "testsuite",
            name=visible(exam),
            tests=str(len(cases)),
            failures=str(failures),
            errors="0",
            skipped=str(skipped),
        )
        for finding in cases:
            _case(suite, finding)
        for key, value in (("tests", len(cases)), ("failures", failures), ("skipped", skipped)):
            totals[key] += value
    root.attrib.update({key: str(value) for key, value in totals.items()}, errors="0")
    ElementTree.indent(root)
    return ElementTree.tostring(root, encoding="unicode", xml_declaration=True) + "\n"


def _case(suite: ElementTree.Element, finding: Finding) -> None:
    check = finding.check
    case = ElementTree.SubElement(
        suite,
        "testcase",
        classname=visible(f"{finding.exam}.{check.kind}"),
        name=f"{finding.title.rsplit(' ', 1)[0]} [{visible(check.id)}]",
        file=finding.file,
    )
    if finding.line is not None:
        case.set("line", str(finding.line))
    message = finding.message
    if finding.lapsed is not None:
        message = f"{lapsed_sentence(finding.lapsed)}. {message}"
    if check.status is Status.FAILED:
        failure = ElementTree.SubElement(case, "failure", message=message, type="failed")
        failure.text = finding.latex
    elif check.status is Status.UNCHECKED:
        ElementTree.SubElement(case, "skipped", message=message)
    else:
        out = ElementTree.SubElement(case, "system-out")
        out.text = f"{check.status}: {message}"
