"""What the dynamics stage costs a build: cold (nothing cached) and cached.

Cold is, in a fresh process, importing SciPy's integrator and integrating every case of
the real exam, then drawing their figures; cached is reading the cases' records back.
The figures are drawn in the process pool beside the checks, so a build pays them on
the wall clock only where a core is free. Run with ``make bench``.
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RUNS = 5
_PROBE = """
import sys, time
from pathlib import Path
root, cache_dir = Path(sys.argv[1]), Path(sys.argv[2])
from reentry_exams.derive.registry import load_registry
from reentry_exams.document import read_document
from reentry_exams.checks.cache import CheckCache
from reentry_exams.dynamics.simulation import as_record, from_record
registry = load_registry(root)
exam = read_document((root / "solutions" / "ae4870b-2013-04-18.md").absolute(), registry)
t0 = time.perf_counter()
import scipy.integrate  # noqa: F401
t1 = time.perf_counter()
from reentry_exams.simulate import cases, run_case
from reentry_exams.report.figures import draw
found = cases(exam, registry)
outcomes = [run_case(c, 20.0) for c in found]
t2 = time.perf_counter()
for c in found:
    draw(c.simulation.id, c.simulation.plot, c.values)
t3 = time.perf_counter()
cache = CheckCache(cache_dir, root, 20.0)
for c, o in zip(found, outcomes):
    cache.put_simulation(cache.simulation_key(c.name, c.values), as_record(o))
t4 = time.perf_counter()
for c in found:
    from_record(cache.get_simulation(cache.simulation_key(c.name, c.values)))
t5 = time.perf_counter()
print(t1 - t0, t2 - t1, t3 - t2, t5 - t4)
"""


def main() -> int:
    rows = []
    for _ in range(RUNS):
        with tempfile.TemporaryDirectory() as cache:
            done = subprocess.run(
                [sys.executable, "-c", _PROBE, str(ROOT), cache],
                capture_output=True, text=True, check=True,
            )  # fmt: skip
        rows.append([float(x) for x in done.stdout.split()])
    names = (
        "import scipy.integrate",
        "integrate the 4 cases",
        "draw their 4 figures",
        "cached: read back",
    )
    print(f"dynamics stage of ae4870b-2013-04-18, median of {RUNS} fresh processes:")
    for index, name in enumerate(names):
        values = sorted(r[index] for r in rows)
        spread = f"(min {values[0]:.3f}, max {values[-1]:.3f})"
        print(f"  {name:<24} {statistics.median(values):7.3f} s  {spread}")
    cold = statistics.median(r[0] + r[1] for r in rows)
    print(f"  cold, without the figures: {cold:.3f} s (target: under 1 s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
