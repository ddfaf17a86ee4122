"""Time ``reentry-exams build`` as a process, cold and cached, and the PDF step on its own.

Reports medians of 5 runs: the full build without the PDF (verification,
figures, HTML, report.tex), cold (``--no-cache``) and cached, to compare with
the cold verify of ``verify_cold.py`` (target: within 2 s of it); and latexmk
on the rendered report.tex, which no cache shortens. Run with ``make bench``.
"""

from __future__ import annotations

import shutil
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "src"))

from verify_cold import RUNS, _time, report  # noqa: E402

from reentry_exams.render.pdf import compile_pdf, tex_available  # noqa: E402


def main() -> int:
    with tempfile.TemporaryDirectory() as scratch:
        build_dir = Path(scratch) / "build"
        common = ["build", "--quiet", "--no-pdf", "--build-dir", str(build_dir)]
        report(
            "reentry-exams build --no-pdf, cold",
            [_time([*common, "--no-cache"]) for _ in range(RUNS)],
        )
        report("reentry-exams build --no-pdf, cached", [_time(common) for _ in range(RUNS)])
        if not tex_available():
            print("PDF step: skipped, no latexmk/pdflatex here")
            return 0
        times = []
        for exam in sorted(p for p in build_dir.iterdir() if (p / "report.tex").is_file()):
            for _ in range(RUNS):
                folder = Path(scratch) / f"pdf-{exam.name}"
                shutil.rmtree(folder, ignore_errors=True)
                shutil.copytree(exam, folder)
                started = time.perf_counter()
                result = compile_pdf(folder, 0)
                times.append(time.perf_counter() - started)
                if result.status != "built":
                    print(f"{exam.name}: {result.message}")
        report("PDF step (latexmk on report.tex)", times)
    return 0


if __name__ == "__main__":
    sys.exit(main())
