"""How much of a solution document is bookkeeping: its directive lines, per directive.

A directive line is a fence (```` ```{number} ````, the closing ```` ``` ````) or an option
(``:id:``, ``:1:``, ``:with:`` ...): what the document says to the checker, as against what
it says to a student (prose, the LaTeX lines of an equation, the rows of a table, a claim's
reason). The binding after an inline relation, ``${=skipping/level}``, counts as one line
of its own (the row ``inline``), since it is the same bookkeeping as a ``:N:`` option.
Run with ``make bench`` or ``python benchmarks/bookkeeping.py [DOCUMENT ...]`` (default:
every exam of the repository, the course's ``solutions/*.md`` and each example's,
``benchmarks/exams.py``); the before/after counts in the README come from it.
"""

from __future__ import annotations

import re
import sys
from collections import Counter
from pathlib import Path

from exams import ROOT, exams

_FENCE = re.compile(r"^(`{3,})\{(\w+)\}")
_OPTION = re.compile(r"^:[\w-]+:")
_BINDING = re.compile(r"\$\{=[^}]*\}")


def count(text: str) -> tuple[Counter[str], Counter[str], Counter[str]]:
    """Per directive kind: its blocks, its directive lines, its other lines."""
    blocks: Counter[str] = Counter()
    directive: Counter[str] = Counter()
    content: Counter[str] = Counter()
    fence, kind = "", ""
    for line in text.splitlines():
        if not fence:
            opened = _FENCE.match(line)
            if opened:
                fence, kind = opened.group(1), opened.group(2)
                blocks[kind] += 1
                directive[kind] += 1
            elif bindings := len(_BINDING.findall(line)):
                blocks["inline"] += bindings
                directive["inline"] += bindings
            continue
        if line.strip() == fence:
            directive[kind] += 1
            fence = ""
        elif _OPTION.match(line):
            directive[kind] += 1
        else:
            content[kind] += 1
            if bindings := len(_BINDING.findall(line)):  # in a claim's reason
                blocks["inline"] += bindings
                directive["inline"] += bindings
    return blocks, directive, content


def main(paths: list[str]) -> int:
    documents = [Path(p).absolute() for p in paths] or [e.document for e in exams()]
    for document in documents:
        blocks, directive, content = count(document.read_text(encoding="utf-8"))
        total = sum(directive.values())
        shown = document.relative_to(ROOT) if document.is_relative_to(ROOT) else document
        print(f"{shown}: {total} directive lines in {sum(blocks.values())} blocks")
        for kind in sorted(blocks, key=lambda k: -directive[k]):
            print(
                f"  {kind:<9} {blocks[kind]:>3} blocks {directive[kind]:>4} directive lines "
                f"{content[kind]:>4} other lines"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
