"""How fast reentry-exams answers: every row of the fast-feedback table, as a process.

Each row is the median of 5 runs (20 copies: 1 run), with the min and max and its target.
Everything starts from a clean state: a temporary copy of the real document in a folder of
its own, a fresh build folder, and each edit made on that copy. Subprocesses run with
Python's bytecode cache allowed, as on a user's machine (this machine's environment sets
PYTHONDONTWRITEBYTECODE, which would add the compilation of every module to every run).
Peak memory is the largest resident set of the main process or of any worker.
Run with ``make bench``; the figures in the README come from it.
"""

from __future__ import annotations

import os
import resource
import shutil
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
EXAM = ROOT / "solutions" / "ae4870b-2013-04-18.md"
RUNS = 5
#: An equation line of the document, and a word of its prose, edited run after run.
EQUATION = "m\\frac{dV}{dt} = -D\n"
PROSE = "This contains an exam solution."
ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}


def _command(*arguments: str) -> list[str]:
    return [sys.executable, "-m", "reentry_exams", *arguments, "--root", str(ROOT)]


def _run(arguments: list[str]) -> float:
    started = time.perf_counter()
    done = subprocess.run(arguments, capture_output=True, text=True, check=False, env=ENV)
    elapsed = time.perf_counter() - started
    if done.returncode not in (0, 1):
        raise SystemExit(f"{' '.join(arguments)} failed:\n{done.stderr}")
    return elapsed


def _copy(folder: Path, name: str = EXAM.stem) -> Path:
    """The real document (and its .bib) in ``folder``, as ``name``."""
    folder.mkdir(parents=True, exist_ok=True)
    for source in EXAM.parent.glob(f"{EXAM.stem}.*"):
        (folder / f"{name}{source.suffix}").write_bytes(source.read_bytes())
    return folder / f"{name}.md"


def _edit(path: Path, old: str, new: str) -> None:
    text = path.read_text(encoding="utf-8")
    if old not in text:
        raise SystemExit(f"{path}: {old!r} is not in the document any more; update the bench")
    path.write_text(text.replace(old, new, 1), encoding="utf-8")


def _row(label: str, times: list[float], target: str) -> tuple[str, str, str, str]:
    median = statistics.median(times)
    spread = f"{min(times):.2f}-{max(times):.2f}" if len(times) > 1 else "1 run"
    return label, f"{median:.2f} s", spread, target


def _repeat(prepare: Callable[[int], None], arguments: list[str]) -> list[float]:
    times = []
    for run in range(RUNS):
        prepare(run)
        times.append(_run(arguments))
    return times


def _port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def _page(url: str) -> bytes | None:
    try:
        with urllib.request.urlopen(url, timeout=2) as response:
            return bytes(response.read())
    except OSError:
        return None


def _serve(scratch: Path) -> list[float]:
    """Seconds from saving a one-equation edit to the served page showing it."""
    document = _copy(scratch / "serve")
    port = _port()
    build = scratch / "serve-build"
    server = subprocess.Popen(
        [*_command("serve", "--no-pdf", "--port", str(port)), "--build-dir", str(build)]
        + [str(document)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        env=ENV,
    )
    url = f"http://127.0.0.1:{port}/{EXAM.stem}/index.html"
    times = []
    try:
        deadline = time.monotonic() + 120
        while _page(url) is None and time.monotonic() < deadline:
            time.sleep(0.1)
        for run in range(RUNS):
            before = _page(url)
            _edit(document, EQUATION, EQUATION.replace("= -D", "=" + "\\," * (run + 1) + " -D"))
            saved = time.perf_counter()
            while _page(url) == before and time.perf_counter() - saved < 60:
                time.sleep(0.02)
            times.append(time.perf_counter() - saved)
            _edit(document, "=" + "\\," * (run + 1) + " -D", "= -D")
            undone = time.perf_counter()  # the page is back as it was before the next edit
            while _page(url) != before and time.perf_counter() - undone < 60:
                time.sleep(0.05)
    finally:
        server.terminate()
        server.wait(timeout=30)
    return times


def _peak() -> float:
    """MB: the largest resident set of any finished child (workers included)."""
    return resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024


def main() -> int:
    rows = []
    with tempfile.TemporaryDirectory() as name:
        scratch = Path(name)
        one = _copy(scratch / "one")
        build = str(scratch / "one-build")
        verify = [*_command("verify", "--quiet", "--build-dir", build), str(one)]
        cold_verify = _repeat(lambda _: None, [*verify[:-1], "--no-cache", str(one)])
        rows.append(_row("cold verify --no-cache", cold_verify, "<= 3 s wall on 2 cores"))
        print(*rows[-1], sep=" | ", flush=True)
        build_args = ["build", "--quiet", "--no-pdf", "--build-dir", build]
        cold_build = _repeat(lambda _: None, [*_command(*build_args, "--no-cache"), str(one)])
        peak = _peak()
        target = f"<= cold verify + 1 s ({statistics.median(cold_verify) + 1:.2f} s)"
        rows.append(_row("cold build --no-pdf --no-cache", cold_build, target))
        print(*rows[-1], sep=" | ", flush=True)
        _run([*_command(*build_args), str(one)])
        noop = _repeat(lambda _: None, [*_command(*build_args), str(one)])
        rows.append(_row("no-op build --no-pdf", noop, "<= 0.3 s wall"))
        print(*rows[-1], sep=" | ", flush=True)

        def equation(run: int) -> None:
            spaced = EQUATION.replace("= -D", "=" + "\\," * (run + 1) + " -D")
            _edit(one, EQUATION if run == 0 else previous[0], spaced)
            previous[0] = spaced

        previous = [EQUATION]
        _run(verify)
        edited = _repeat(equation, verify)
        rows.append(_row("one equation edited, verify", edited, "<= 0.8 s wall"))
        print(*rows[-1], sep=" | ", flush=True)

        def prose(run: int) -> None:
            worded = PROSE.replace("exam", f"exam{'s' * (run + 1)}")
            _edit(one, PROSE if run == 0 else words[0], worded)
            words[0] = worded

        words = [PROSE]
        _run([*_command(*build_args), str(one)])
        worded = _repeat(prose, [*_command(*build_args), str(one)])
        rows.append(_row("one prose word edited, build --no-pdf", worded, "<= 0.6 s wall"))
        print(*rows[-1], sep=" | ", flush=True)
        rows.append(_row("serve: save -> page updated", _serve(scratch), "<= 1 s"))
        print(*rows[-1], sep=" | ", flush=True)

        many = [_copy(scratch / "many", f"exam-{index:02d}") for index in range(20)]
        twenty = [*_command("build", "--quiet", "--no-pdf", "--no-cache")]
        twenty += ["--build-dir", str(scratch / "many-build"), *map(str, many)]
        times = [_run(twenty)]
        target = f"<= 6x one exam ({6 * statistics.median(cold_build):.1f} s)"
        rows.append(_row("20 copies of the exam, cold build --no-pdf", times, target))
        print(*rows[-1], sep=" | ", flush=True)
        rows.append(("peak memory of a cold build", f"{peak:.0f} MB", "", "<= 200 MB"))
        print(*rows[-1], sep=" | ", flush=True)
        pdf = _pdf(scratch)
        if pdf:
            rows.append(_row("PDF step (latexmk on report.tex)", pdf, "(TeX's own time)"))
    print()
    print("| what | median | min-max | target |")
    print("|---|---|---|---|")
    for row in rows:
        print("| " + " | ".join(row) + " |")
    return 0


def _pdf(scratch: Path) -> list[float]:
    sys.path.insert(0, str(ROOT / "src"))
    from reentry_exams.render.pdf import compile_pdf, tex_available

    if not tex_available():
        return []
    source = scratch / "one-build" / EXAM.stem
    times = []
    for run in range(RUNS):
        folder = scratch / f"pdf-{run}"
        shutil.copytree(source, folder)
        started = time.perf_counter()
        compile_pdf(folder, 0)
        times.append(time.perf_counter() - started)
    return times


if __name__ == "__main__":
    sys.exit(main())
