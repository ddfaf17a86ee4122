"""The mutation benchmark: how many planted mistakes the checker catches, per class.

From each document of ``solutions/`` it plants mistakes a student editing it would make
(``mutation.py`` says which, and what counts as caught), checks every mutant on the
cores, and prints the detection rate per class, then every mutant that survived with its
line and reason. Survivors the checker cannot see by design are counted apart: a number
*within its stated precision* (the interval rule accepts it) and an *equivalent* mutant
(the line still says the same). Any other survivor is a hole: the exit status is 1.

Run with ``make mutants`` (``--per-class N``, default 40; ``-j N``).
"""

from __future__ import annotations

import argparse
import functools
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "src"))

from mutation import CLASSES, Mutant, Outcome, baseline, judge, mutants  # noqa: E402

from reentry_exams.checks import pool  # noqa: E402
from reentry_exams.derive.registry import load_registry  # noqa: E402
from reentry_exams.document import read_document  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent


def _report(outcomes: list[Outcome]) -> int:
    counts: dict[str, Counter[str]] = {kind: Counter() for kind in CLASSES}
    for outcome in outcomes:
        counts[outcome.mutant.kind][outcome.result] += 1
    print(
        f"{'class':<10} {'mutants':>7} {'caught':>7} {'precision':>9} {'equivalent':>10} "
        f"{'survived':>8}  rate"
    )
    for kind, found in counts.items():
        total = sum(found.values())
        seen = total - found["precision"] - found["equivalent"]
        rate = f"{100 * found['caught'] / seen:.0f} %" if seen else "-"
        print(
            f"{kind:<10} {total:>7} {found['caught']:>7} {found['precision']:>9} "
            f"{found['equivalent']:>10} {found['survived']:>8}  {rate}   ({CLASSES[kind]})"
        )
    for result, title in (
        ("survived", "Survivors (holes to fix)"),
        ("precision", "Within stated precision (the interval rule accepts them)"),
        ("equivalent", "Equivalent (the changed line says the same)"),
    ):
        shown = [o for o in outcomes if o.result == result]
        if shown:
            print(f"\n{title}:")
            for o in shown:
                lines = ", ".join(map(str, o.mutant.lines))
                print(f"  line {lines} [{o.mutant.kind}] {o.mutant.description}: {o.reason}")
    return 1 if any(o.result == "survived" for o in outcomes) else 0


def _unjudged(mutant: Mutant, why: str) -> Outcome:
    return Outcome(mutant, "survived", f"the judge could not finish: it {why}")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-class", type=int, default=40, help="mutants per class at most")
    parser.add_argument("-j", "--jobs", type=int, default=pool.default_jobs())
    args = parser.parse_args()
    registry = load_registry(ROOT)
    status = 0
    for document in sorted((ROOT / "solutions").glob("*.md")):
        started = time.perf_counter()
        with tempfile.TemporaryDirectory(prefix="reentry-exams-mutants-") as scratch:
            base = baseline(registry, ROOT, document)
            exam = read_document(document, registry)
            planted = mutants(exam, document.read_text("utf-8"), args.per_class)
            print(
                f"{document.name}: {len(planted)} mutants on {args.jobs} processes ...",
                file=sys.stderr,
                flush=True,
            )
            folders = [Path(scratch) / f"m{i}" for i in range(len(planted))]
            # A judge that cannot finish counts against the engine: survived, not caught.
            tasks = [
                pool.Task(
                    functools.partial(judge, m, base, f),
                    600.0,
                    functools.partial(_unjudged, m),
                )
                for m, f in zip(planted, folders, strict=True)
            ]
            outcomes = pool.run(tasks, args.jobs)
        print(
            f"\n{document.name}: {len(outcomes)} mutants, {time.perf_counter() - started:.0f} s\n"
        )
        status = max(status, _report(outcomes))
    return status


if __name__ == "__main__":
    sys.exit(main())
