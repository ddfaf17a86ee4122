"""Time ``reentry-exams build`` as a cold process, and the PDF step on its own.

Reports the median of 5 runs of (1) the full build without the PDF
(verification + figures + HTML + report.tex), to compare with the cold verify
of ``verify_cold.py`` (target: within 2 s of it), and (2) latexmk on the
rendered report.tex. There is no cache yet, so every run is cold. Run with
``make bench``.
"""

from __future__ import annotations

import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RUNS = 5
sys.path.insert(0, str(ROOT / "src"))

from reentry_exams.pdf import compile_pdf, tex_available  # noqa: E402


def _median(label: str, times: list[float]) -> None:
    print(
        f"{label}: median {statistics.median(times):.2f} s over {len(times)} runs "
        f"(min {min(times):.2f}, max {max(times):.2f})"
    )


def main() -> int:
    with tempfile.TemporaryDirectory() as scratch:
        build_dir = Path(scratch) / "build"
        times = []
        for run in range(RUNS):
            started = time.perf_counter()
            done = subprocess.run(
                [
                    sys.executable,
                    "-m",
                    "reentry_exams",
                    "build",
                    "--no-pdf",
                    "--quiet",
                    "--build-dir",
                    str(build_dir),
                ],
                cwd=ROOT,
                capture_output=True,
                text=True,
                check=False,
            )
            times.append(time.perf_counter() - started)
            print(f"build run {run + 1}: {times[-1]:.2f} s (exit {done.returncode})", flush=True)
        _median("reentry-exams build --no-pdf, cold process", times)
        if not tex_available():
            print("PDF step: skipped, no latexmk/pdflatex here")
            return 0
        pdf_times = []
        for exam in sorted(p for p in build_dir.iterdir() if (p / "report.tex").is_file()):
            for _ in range(RUNS):
                folder = Path(scratch) / f"pdf-{exam.name}"
                shutil.rmtree(folder, ignore_errors=True)
                shutil.copytree(exam, folder)
                started = time.perf_counter()
                result = compile_pdf(folder, 0)
                pdf_times.append(time.perf_counter() - started)
                if result.status != "built":
                    print(f"{exam.name}: {result.message}")
        _median("PDF step (latexmk on report.tex)", pdf_times)
    return 0


if __name__ == "__main__":
    sys.exit(main())
