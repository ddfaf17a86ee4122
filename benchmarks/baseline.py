"""An earlier commit of the project, checked out beside it and run as it was then.

``make bench`` compares the engine with a baseline commit on the same machine in the same
run (the machine's speed drifts from day to day, and a ratio measured side by side does
not). :class:`Side` is one of the two: a project folder (its ``solutions/``,
``derivations/``, and ``templates/`` where it has them) and the engine that runs it, the
working tree's or the baseline's ``src/`` put first on ``PYTHONPATH``. Both use this
virtual environment, so the libraries are the same. The baseline is a detached ``git
worktree`` in a temporary folder, removed afterwards.
"""

from __future__ import annotations

import contextlib
import os
import resource
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

__all__ = ("Side", "Timing", "checked_out", "timed")

ROOT = Path(__file__).resolve().parent.parent
#: As on a user's machine: this machine's environment sets PYTHONDONTWRITEBYTECODE, which
#: would add the compilation of every module to every run.
_ENVIRONMENT = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}


@dataclass(frozen=True)
class Timing:
    """One run of a command: seconds on the clock, and of CPU in it and in every process it
    started (its check workers), as the kernel counts them."""

    wall: float
    cpu: float


@dataclass(frozen=True)
class Side:
    """A project and the engine that runs it."""

    name: str
    """What the table calls it: ``this tree`` or the baseline's short hash."""
    root: Path
    engine: Path
    """The ``src`` folder whose ``reentry_exams`` the commands import."""

    @property
    def exam(self) -> Path:
        return self.root / "solutions" / "ae4870b-2013-04-18.md"

    def command(self, *arguments: str) -> list[str]:
        return [sys.executable, "-m", "reentry_exams", *arguments, "--root", str(self.root)]

    @property
    def environment(self) -> dict[str, str]:
        return {**_ENVIRONMENT, "PYTHONPATH": str(self.engine)}


def timed(side: Side, arguments: list[str], cwd: Path | None = None) -> Timing:
    """Run ``arguments`` (a command of ``side``) to its end: exit 0 or 1, else stop the
    benchmark with what it printed."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    started = time.perf_counter()
    done = subprocess.run(
        arguments, capture_output=True, text=True, check=False, env=side.environment, cwd=cwd
    )
    wall = time.perf_counter() - started
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode not in (0, 1):
        raise SystemExit(f"{side.name}: {' '.join(arguments)} failed:\n{done.stderr}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return Timing(wall, cpu)


def this_tree() -> Side:
    return Side("this tree", ROOT, ROOT / "src")


@contextlib.contextmanager
def checked_out(revision: str) -> Iterator[Side]:
    """``revision`` in a detached worktree of its own, for the length of the block."""
    short = subprocess.run(
        ["git", "-C", str(ROOT), "rev-parse", "--short", revision],
        capture_output=True,
        text=True,
        check=False,
    )
    if short.returncode != 0:
        raise SystemExit(f"--baseline {revision}: git knows no such commit here")
    with tempfile.TemporaryDirectory(prefix="reentry-exams-baseline-") as scratch:
        folder = Path(scratch) / "tree"
        subprocess.run(
            [
                "git",
                "-C",
                str(ROOT),
                "worktree",
                "add",
                "--detach",
                "--quiet",
                str(folder),
                revision,
            ],
            check=True,
        )
        try:
            side = Side(short.stdout.strip(), folder, folder / "src")
            probe = subprocess.run(
                [sys.executable, "-c", "import reentry_exams; print(reentry_exams.__file__)"],
                capture_output=True,
                text=True,
                check=True,
                env=side.environment,
            )
            if not Path(probe.stdout.strip()).is_relative_to(folder):
                raise SystemExit(f"the baseline's engine is not the one imported: {probe.stdout}")
            yield side
        finally:
            subprocess.run(
                ["git", "-C", str(ROOT), "worktree", "remove", "--force", str(folder)],
                check=False,
            )
