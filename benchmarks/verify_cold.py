"""Time ``reentry-exams verify`` on every exam as a cold process: median of 5 runs.

There is no cache yet, so every run is cold; checks run on the default number of
processes (the cores, at most 4). Run with ``make bench``.
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RUNS = 5


def main() -> int:
    times = []
    for run in range(RUNS):
        started = time.perf_counter()
        done = subprocess.run(
            [sys.executable, "-m", "reentry_exams", "verify", "--quiet"],
            cwd=ROOT,
            capture_output=True,
            text=True,
        )
        times.append(time.perf_counter() - started)
        print(f"run {run + 1}: {times[-1]:.2f} s (exit {done.returncode})", flush=True)
    print(
        f"reentry-exams verify, cold process: median {statistics.median(times):.2f} s "
        f"over {RUNS} runs (min {min(times):.2f}, max {max(times):.2f}); target < 6 s"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
