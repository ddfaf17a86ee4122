"""What the dynamics stage costs a build: cold (nothing cached) and cached.

Cold is, in a fresh process, importing SciPy's integrator and integrating every case of
an exam, then drawing their figures; cached is reading the cases' records back. Every exam
of the repository is measured (``benchmarks/exams.py``); one with no simulated case is
named once, after one run.
The figures are drawn in the process pool beside the checks, so a build pays them on
the wall clock only where a core is free. Run with ``make bench``.
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import tempfile

from exams import Exam, exams

RUNS = 5
_PROBE = """
import sys, time
from pathlib import Path
root, document, cache_dir = Path(sys.argv[1]), Path(sys.argv[2]), Path(sys.argv[3])
from reentry_exams.derive.registry import load_registry
from reentry_exams.document import read_document
from reentry_exams.checks.cache import CheckCache
from reentry_exams.dynamics.simulation import as_record, from_record
registry = load_registry(root)
exam = read_document(document, registry)
t0 = time.perf_counter()
import scipy.integrate  # noqa: F401
t1 = time.perf_counter()
from reentry_exams.simulate import cases, run_case
from reentry_exams.report.figures import draw
found = cases(exam, registry)
outcomes = [run_case(c, 20.0) for c in found]
t2 = time.perf_counter()
for c in found:
    draw(c.id, c.simulation.plot, c.values)
t3 = time.perf_counter()
cache = CheckCache(cache_dir, root, 20.0)
for c, o in zip(found, outcomes):
    cache.put_simulation(cache.simulation_key(c.name, c.values), as_record(o))
t4 = time.perf_counter()
for c in found:
    from_record(cache.get_simulation(cache.simulation_key(c.name, c.values)))
t5 = time.perf_counter()
print(t1 - t0, t2 - t1, t3 - t2, t5 - t4, len(found))
"""


def _runs(exam: Exam) -> list[list[float]]:
    """The probe's figures, run by run: RUNS runs, or one for an exam with no case."""
    rows: list[list[float]] = []
    while len(rows) < RUNS and (not rows or rows[0][-1] > 0):
        with tempfile.TemporaryDirectory() as cache:
            done = subprocess.run(
                [sys.executable, "-c", _PROBE, str(exam.root), str(exam.document), cache],
                capture_output=True, text=True, check=True,
            )  # fmt: skip
        rows.append([float(x) for x in done.stdout.split()])
    return rows


def main() -> int:
    for exam in exams():
        rows = _runs(exam)
        count = int(rows[0][-1])
        if count == 0:
            print(f"dynamics stage of {exam.id}: no simulated case")
            continue
        names = (
            "import scipy.integrate",
            f"integrate the {count} cases",
            f"draw their {count} figures",
            "cached: read back",
        )
        print(f"dynamics stage of {exam.id}, median of {RUNS} fresh processes:")
        for index, name in enumerate(names):
            values = sorted(r[index] for r in rows)
            spread = f"(min {values[0]:.3f}, max {values[-1]:.3f})"
            print(f"  {name:<24} {statistics.median(values):7.3f} s  {spread}")
        cold = statistics.median(r[0] + r[1] for r in rows)
        print(f"  cold, without the figures: {cold:.3f} s (target: under 1 s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
