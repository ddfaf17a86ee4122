"""The mutation benchmark: how many planted mistakes the checker catches, per class.

From each document of ``solutions/`` and the derivations it rests on it plants mistakes a
student editing them would make (``mutation/`` says which, and what counts as caught),
checks every mutant as ``verify`` does (the pipeline's process pool and cache; a
derivation edit by the command line on a copy of the project), and prints the detection
rate per class, then every mutant that was not caught, with its line and reason.
Outcomes the checker cannot or should not count as caught are apart: *weakened* (a
verdict checks less: plain ``verify`` passes it, ``verify --changed`` warns), *within
stated precision* (by the intervals shown) and *equivalent* (the change says the same).
Any other survivor is a hole: the exit status is 1.

Run with ``make mutants`` (``--per-class N``, default 40; ``--derivation-edits N``,
default 12, each a cold check of a copy of the project; ``-j N``).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "src"))

from mutation import (  # noqa: E402
    CLASSES,
    Outcome,
    check_documents,
    check_modules,
    copy_project,
    judge,
    module_mutants,
    mutants,
)

from reentry_exams.checks import pool  # noqa: E402
from reentry_exams.derive.registry import load_registry  # noqa: E402
from reentry_exams.document import read_document  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
_TITLES = {
    "survived": "Survivors (holes to fix)",
    "weakened": "Weakened (plain verify passes them; verify --changed warns)",
    "precision": "Within stated precision (the intervals that allow them)",
    "equivalent": "Equivalent (the change says the same)",
    "caught": "Caught (--show-caught)",
}


def _report(outcomes: list[Outcome], caught: bool = False) -> int:
    counts: dict[str, Counter[str]] = {kind: Counter() for kind in CLASSES}
    for outcome in outcomes:
        counts[outcome.mutant.kind][outcome.result] += 1
    print(
        f"{'class':<12} {'mutants':>7} {'caught':>6} {'weakened':>8} {'precision':>9} "
        f"{'equivalent':>10} {'survived':>8}  rate"
    )
    for kind, found in counts.items():
        total = sum(found.values())
        seen = total - found["precision"] - found["equivalent"]
        rate = f"{100 * found['caught'] / seen:.0f} %" if seen else "-"
        print(
            f"{kind:<12} {total:>7} {found['caught']:>6} {found['weakened']:>8} "
            f"{found['precision']:>9} {found['equivalent']:>10} {found['survived']:>8}  "
            f"{rate:>5}   ({CLASSES[kind]})"
        )
    for result in ("survived", "weakened", "precision", "equivalent", *["caught"] * caught):
        shown = [o for o in outcomes if o.result == result]
        if shown:
            print(f"\n{_TITLES[result]}:")
            for o in shown:
                where = o.mutant.module or "line"
                lines = ", ".join(map(str, o.mutant.lines))
                print(f"  {where} {lines} [{o.mutant.kind}] {o.mutant.description}: {o.reason}")
    return 1 if any(o.result == "survived" for o in outcomes) else 0


def _say(message: str) -> None:
    print(message, file=sys.stderr, flush=True)


def _benchmark(document: Path, args: argparse.Namespace, scratch: Path) -> list[Outcome]:
    registry = load_registry(ROOT)
    project = copy_project(ROOT, document, scratch / "project")
    exam = read_document(project.document, registry)
    started = time.perf_counter()
    [base] = check_documents(project, registry, [None], args.jobs)
    _say(f"{document.name}: the original checked in {time.perf_counter() - started:.0f} s")
    planted = mutants(exam, document.read_text("utf-8"), args.per_class)
    twins = [m.twin for m in planted if m.twin is not None]
    _say(
        f"{document.name}: {len(planted)} document mutants (and {len(twins)} twins of "
        f"cover-ups) on {args.jobs} processes ..."
    )
    started = time.perf_counter()
    # A twin is often a mutant of the sign class too: each text is checked once.
    texts = list(dict.fromkeys(m.text for m in [*planted, *twins]))
    of = dict(zip(texts, check_documents(project, registry, texts, args.jobs), strict=True))
    outcomes = [
        judge(m, base, of[m.text], registry, of[m.twin.text] if m.twin else None) for m in planted
    ]
    _say(f"{document.name}: document mutants checked in {time.perf_counter() - started:.0f} s")
    edits = module_mutants(project.root, registry, exam, args.derivation_edits)
    _say(f"{document.name}: {len(edits)} derivation edits, {args.jobs} copies at a time ...")
    started = time.perf_counter()
    for mutant, result in zip(edits, check_modules(project, edits, args.jobs), strict=True):
        outcomes.append(judge(mutant, base, result, registry))
    _say(f"{document.name}: derivation edits checked in {time.perf_counter() - started:.0f} s")
    return outcomes


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-class", type=int, default=40, help="mutants per class at most")
    parser.add_argument(
        "--derivation-edits", type=int, default=12, help="edits of the derivations at most"
    )
    parser.add_argument("-j", "--jobs", type=int, default=pool.default_jobs())
    parser.add_argument(
        "--show-caught", action="store_true", help="list the caught mutants too, with the check"
    )
    args = parser.parse_args()
    status = 0
    for document in sorted((ROOT / "solutions").glob("*.md")):
        started = time.perf_counter()
        with tempfile.TemporaryDirectory(prefix="reentry-exams-mutants-") as scratch:
            outcomes = _benchmark(document, args, Path(scratch))
        seconds = time.perf_counter() - started
        print(f"\n{document.name}: {len(outcomes)} mutants, {seconds:.0f} s\n")
        status = max(status, _report(outcomes, args.show_caught))
    return status


if __name__ == "__main__":
    sys.exit(main())
