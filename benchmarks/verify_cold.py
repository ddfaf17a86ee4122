"""Time ``reentry-exams verify`` on every exam as a process: cold and cached, median of 5.

Cold runs pass ``--no-cache`` (every check computed); cached runs reuse the
verdicts of the content-hash cache, as a second run on unchanged sources does.
Checks run on the default number of processes (the cores, at most 4).
Run with ``make bench``.
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RUNS = 5


def _time(arguments: list[str]) -> float:
    started = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-m", "reentry_exams", *arguments],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
    )
    if done.returncode not in (0, 1):
        print(done.stderr, file=sys.stderr)
    return time.perf_counter() - started


def report(label: str, times: list[float], target: str = "") -> None:
    print(
        f"{label}: median {statistics.median(times):.2f} s over {len(times)} runs "
        f"(min {min(times):.2f}, max {max(times):.2f}){target}",
        flush=True,
    )


def main() -> int:
    with tempfile.TemporaryDirectory() as scratch:
        common = ["verify", "--quiet", "--build-dir", str(Path(scratch) / "build")]
        report(
            "reentry-exams verify, cold",
            [_time([*common, "--no-cache"]) for _ in range(RUNS)],
            "; target < 6 s",
        )
        _time(common)
        report("reentry-exams verify, cached", [_time(common) for _ in range(RUNS)])
    return 0


if __name__ == "__main__":
    sys.exit(main())
