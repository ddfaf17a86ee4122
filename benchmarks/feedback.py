"""How fast reentry-exams answers: every row of the fast-feedback table, as a process.

Each row is the median of 5 runs (20 copies: 1 run), with the min and max and its target.
Everything starts from a clean state: a temporary copy of the real document in a folder of
its own, a fresh build folder, and each edit made on that copy. Subprocesses run with
Python's bytecode cache allowed, as on a user's machine (this machine's environment sets
PYTHONDONTWRITEBYTECODE, which would add the compilation of every module to every run).
Peak memory is the largest resident set of the main process or of any worker.
Run with ``make bench``; the figures in the README come from it.

The rows that edit, serve and compare with a baseline run on the real exam, whose text
they edit and which the baseline commit has; the cold and no-op builds are measured for
every exam of the repository too (``benchmarks/every_exam.py``).
"""

from __future__ import annotations

import argparse
import os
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

from baseline import Side, checked_out, this_tree
from comparison import Compared, compare, copies
from every_exam import table

ROOT = Path(__file__).resolve().parent.parent
EXAM = ROOT / "solutions" / "ae4870b-2013-04-18.md"
RUNS = 5
#: An equation line of the document, and a word of its prose, edited run after run.
EQUATION = "m\\frac{dV}{dt} = -D\n"
PROSE = "This contains an exam solution."
ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}


def _command(*arguments: str) -> list[str]:
    return [sys.executable, "-m", "reentry_exams", *arguments, "--root", str(ROOT)]


def _run(arguments: list[str], cwd: Path | None = None) -> float:
    started = time.perf_counter()
    done = subprocess.run(arguments, capture_output=True, text=True, check=False, env=ENV, cwd=cwd)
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


#: Runs a command and prints the largest resident set of it and its workers, in kB: the
#: benchmark's own children include the 20 copies and the baseline's runs, so the peak of
#: one build is taken in a process of its own.
_PEAK = (
    "import resource, subprocess, sys; subprocess.run(sys.argv[1:], "
    "capture_output=True); print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)"
)


def _peak(arguments: list[str]) -> float:
    """MB: the largest resident set of any process of one run of ``arguments``."""
    done = subprocess.run(
        [sys.executable, "-c", _PEAK, *arguments], capture_output=True, text=True, check=True
    )
    return int(done.stdout.split()[-1]) / 1024


def _cold(verb: str, documents: dict[str, list[Path]]) -> Callable[[Side, Path], list[str]]:
    extra = ["--no-pdf"] if verb == "build" else []
    return lambda side, build: side.command(
        verb, "--quiet", *extra, "--no-cache", "--build-dir", str(build),
        *map(str, documents[side.name]),
    )  # fmt: skip


def _ab(revision: str, scratch: Path, runs: int) -> tuple[list[Compared], float]:
    """The A/B rows against ``revision``, and this tree's median cold build (seconds)."""
    new = this_tree()
    with checked_out(revision) as old:
        one = {s.name: copies(s, scratch / f"ab-one-{i}") for i, s in enumerate((new, old))}
        many = {s.name: copies(s, scratch / f"ab-many-{i}", 20) for i, s in enumerate((new, old))}
        rows = []
        for label, verb, documents, count in (
            ("cold verify --no-cache", "verify", one, runs),
            ("cold build --no-pdf --no-cache", "build", one, runs),
            ("20 copies, cold build --no-pdf --no-cache", "build", many, 1),
        ):
            rows.append(compare(label, (new, old), _cold(verb, documents), scratch / "ab", count))
            _print_ab(rows[-1], old.name)
    return rows, rows[1].median("new", "wall")


def _print_ab(row: Compared, old: str) -> None:
    print(
        f"{row.label} | this tree {row.median('new', 'wall'):.2f} s wall, "
        f"{row.median('new', 'cpu'):.2f} s CPU | {old} {row.median('old', 'wall'):.2f} s wall, "
        f"{row.median('old', 'cpu'):.2f} s CPU | CPU ratio {row.ratio('cpu'):.2f}, "
        f"wall ratio {row.ratio('wall'):.2f}",
        flush=True,
    )


def _ab_table(rows: list[Compared], old: str) -> list[str]:
    lines = [
        f"| what | this tree: wall | CPU | {old}: wall | CPU | CPU ratio | wall ratio | target |",
        "|---|---|---|---|---|---|---|---|",
    ]
    targets = ["CPU ratio <= 0.5", "CPU ratio <= 0.5", ""]
    for row, target in zip(rows, targets, strict=True):
        lines.append(
            f"| {row.label} | {row.median('new', 'wall'):.2f} s | {row.median('new', 'cpu'):.2f} s "
            f"| {row.median('old', 'wall'):.2f} s | {row.median('old', 'cpu'):.2f} s "
            f"| {row.ratio('cpu'):.2f} | {row.ratio('wall'):.2f} | {target} |"
        )
    return lines


def _ci_run(scratch: Path, cold_build: float) -> tuple[str, str, str, str]:
    """A course repository of 20 copies, its cache kept from the run on main (as a CI job
    restores it), and a pull request that edits one: the workflow's lint, verify of what
    changed, and build of the site."""
    course = scratch / "course"
    shutil.copytree(
        ROOT / "derivations", course / "derivations", ignore=shutil.ignore_patterns("__pycache__")
    )
    documents = [_copy(course / "solutions", f"exam-{i:02d}") for i in range(20)]
    git = ["git", "-C", str(course), "-c", "user.name=b", "-c", "user.email=b@b"]
    for step in (["init", "-q", "-b", "main"], ["add", "."], ["commit", "-q", "-m", "course"]):
        subprocess.run([*git, *step], check=True)
    # The run on main, whose cache the pull request's run finds.
    _run(
        [
            sys.executable,
            "-m",
            "reentry_exams",
            "build",
            "--quiet",
            "--no-pdf",
            "--root",
            str(course),
        ]
    )
    subprocess.run([*git, "checkout", "-q", "-b", "pr"], check=True)
    _edit(documents[7], PROSE, PROSE.replace("exam", "exams"))
    subprocess.run([*git, "commit", "-q", "-am", "a contribution"], check=True)
    root = ["--root", str(course)]
    steps = [
        [sys.executable, "-m", "reentry_exams", "lint", "--strict", *root],
        [sys.executable, "-m", "reentry_exams", "verify", "--changed=main", "--format", "github",
         *root],
        [sys.executable, "-m", "reentry_exams", "build", "--no-pdf", "--quiet", *root],
    ]  # fmt: skip
    took = sum(_run(step, cwd=course) for step in steps)
    return (
        "CI run of 20 copies, one changed (lint, verify --changed, build), cached",
        f"{took:.2f} s",
        "1 run",
        f"<= 2x one cold exam ({2 * cold_build:.1f} s)",
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", metavar="REV", help="a commit to compare with, side by side")
    parser.add_argument("--runs", type=int, default=RUNS, help=f"runs a row (default {RUNS})")
    args = parser.parse_args(argv)
    rows = []
    with tempfile.TemporaryDirectory() as name:
        scratch = Path(name)
        compared: list[Compared] = []
        if args.baseline:
            compared, cold_build_wall = _ab(args.baseline, scratch, args.runs)
        one = _copy(scratch / "one")
        build = str(scratch / "one-build")
        verify = [*_command("verify", "--quiet", "--build-dir", build), str(one)]
        build_args = ["build", "--quiet", "--no-pdf", "--build-dir", build]
        cold_build = _repeat(lambda _: None, [*_command(*build_args, "--no-cache"), str(one)])
        peak = _peak([*_command(*build_args, "--no-cache"), str(one)])
        if not args.baseline:
            cold_build_wall = statistics.median(cold_build)
            rows.append(_row("cold build --no-pdf --no-cache", cold_build, ""))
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
        if compared:
            many = compared[2].median("new", "wall")
            limit = 8 * cold_build_wall
            rows.append(
                ("20 copies, cold build (the A/B row)", f"{many:.2f} s", "1 run",
                 f"<= 8x one exam ({limit:.1f} s): {'met' if many <= limit else '**missed**'}")
            )  # fmt: skip
        rows.append(_ci_run(scratch, cold_build_wall))
        print(*rows[-1], sep=" | ", flush=True)
        rows.append(("peak memory of a cold build", f"{peak:.0f} MB", "", "<= 200 MB"))
        print(*rows[-1], sep=" | ", flush=True)
        pdf = _pdf(scratch)
        if pdf:
            rows.append(_row("PDF step (pdflatex passes on report.tex)", pdf, "(TeX's own time)"))
        every = table(scratch / "every-exam", RUNS, {EXAM: (cold_build, noop)})
    print()
    if compared:
        print("\n".join(_ab_table(compared, args.baseline)))
        print()
    print("| what | median | min-max | target |")
    print("|---|---|---|---|")
    for row in rows:
        print("| " + " | ".join(row) + " |")
    print()
    print("\n".join(every))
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
