"""``reentry-exams solve``: an exam's answers recomputed with other inputs, as text or JSON."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ..derive.registry import load_registry
from ..document import read_document
from ..errors import DerivationError, DocumentError
from ..solve import Solution, SolveError, solve
from ..visible import visible_json

__all__ = ("exam_document", "run_solve")


def exam_document(root: Path, exam: str) -> Path | None:
    """The document an EXAM argument names (an id in solutions/, or a .md file); None,
    with one line said, when there is none."""
    path = Path(exam) if exam.endswith(".md") else root / "solutions" / f"{exam}.md"
    if path.is_file():
        return path
    known = ", ".join(p.stem for p in sorted((root / "solutions").glob("*.md"))) or "none"
    print(f"reentry-exams: no exam {exam!r} (known: {known})", file=sys.stderr)
    return None


def run_solve(args: argparse.Namespace, root: Path) -> int:
    """Exit 0 with the answers; 2 with one line on a bad input or document."""
    path = exam_document(root, args.exam)
    if path is None:
        return 2
    try:
        registry = load_registry(root)
        exam = read_document(path.absolute(), registry)
        solution = solve(exam, registry, args.part, args.settings)
    except (SolveError, DocumentError, DerivationError) as error:
        print(f"reentry-exams: {error}", file=sys.stderr)
        return 2
    for note in solution.notes:
        print(f"reentry-exams: note: {note}", file=sys.stderr)
    print(as_json(solution) if args.json else as_text(solution))
    return 0


def as_text(solution: Solution) -> str:
    lines = [f"{solution.exam}{' ' + solution.part if solution.part else ''}, recomputed:"]
    for answer in solution.answers:
        unit = "" if answer.unit == "1" else f" {answer.unit}"
        lines.append(f"  {answer.ref}  {answer.formula_latex}")
        values = ", ".join(f"{name} = {value}" for name, value in answer.substituted)
        lines.append(f"      with {values}")
        result = f"{answer.symbol_latex} = {answer.value:.8g}{unit}"
        lines.append(f"      {result}   (the document: {answer.original})")
    return "\n".join(lines)


def as_json(solution: Solution) -> str:
    document = {
        "exam": solution.exam,
        "part": solution.part,
        "inputs": [{"name": n, "value": v, "unit": u} for n, v, u in solution.inputs],
        "answers": [
            {
                "id": a.id,
                "ref": a.ref,
                "symbol_latex": a.symbol_latex,
                "value": a.value,
                "unit": a.unit,
                "original": a.original,
                "formula_latex": a.formula_latex,
            }
            for a in solution.answers
        ],
    }
    return visible_json(json.dumps(document, indent=2, ensure_ascii=False, allow_nan=False))
