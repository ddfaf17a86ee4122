"""A whole build that a test session runs once, in a process of its own, beside its tests.

The real exam is built with the repository as its project root; an example
(``examples/<name>/``) is a project of its own, copied into the build's folder and built
there as its users build it, from inside the folder (``reentry-exams build``), so that
nothing is written into the repository.
"""

from __future__ import annotations

import fcntl
import os
import shlex
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

__all__ = ("SharedBuild",)

ROOT = Path(__file__).resolve().parent.parent


class SharedBuild:
    """A whole build, run as a user runs it, in a process of its own.

    The builds a session needs start as soon as its tests are collected, so that they
    run beside the unit tests; a test that reads one waits for it. Under pytest-xdist
    every worker collects every test: the first to take the lock starts the build,
    and all of them read the same folder.
    """

    def __init__(
        self,
        name: str,
        arguments: tuple[str, ...],
        command: str = "build",
        project: Path | None = None,
    ) -> None:
        self.name = name
        self.arguments = arguments
        self.command = command
        self.project = project
        """An example's folder, built in a copy of its own; None for the real project."""
        self.home = Path()

    def place(self, config: pytest.Config) -> None:
        """Under pytest's own temporary folder of this run, which every worker shares (and
        pytest removes with old runs)."""
        base = config._tmp_path_factory.getbasetemp()  # type: ignore[attr-defined]
        shared = base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base
        self.home = shared / f"reentry-exams-{self.name}"

    @property
    def root(self) -> Path:
        """The project folder the build runs in: the repository, or the example's copy."""
        return ROOT if self.project is None else self.home / "project"

    @property
    def folder(self) -> Path:
        return self.home / "build" if self.project is None else self.root / "build"

    @property
    def cache(self) -> Path:
        """The cache the build filled: empty when it started, so the build was cold."""
        return self.home / "cache" if self.project is None else self.folder / ".cache"

    @property
    def exams(self) -> list[str]:
        """The ids of the exams the build writes: every document of the project."""
        source = ROOT if self.project is None else self.project
        return sorted(p.stem for p in (source / "solutions").glob("*.md"))

    def start(self) -> None:
        self.home.mkdir(parents=True, exist_ok=True)
        with open(self.home / "lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            if (self.home / "started").exists():
                return
            command = [sys.executable, "-m", "reentry_exams", self.command, "--quiet"]
            if self.project is None:
                command += ["--root", str(ROOT), "--build-dir", str(self.folder)]
                command += ["--cache-dir", str(self.cache)]
            else:
                ignored = shutil.ignore_patterns("__pycache__", "build")
                shutil.copytree(self.project, self.root, ignore=ignored, dirs_exist_ok=True)
            command += self.arguments
            out, err, status = (shlex.quote(str(self.home / n)) for n in ("out", "err", "status"))
            script = f"{shlex.join(command)} >{out} 2>{err}; echo $? >{status}.new; "
            script += f"mv {status}.new {status}"
            # An example is built from inside its folder, as `cd examples/NAME` and a build.
            cwd = self.home if self.project is None else self.root
            subprocess.Popen(["sh", "-c", script], cwd=cwd, start_new_session=True)
            (self.home / "started").touch()

    def wait(self) -> Path:
        self.start()
        deadline = time.monotonic() + 600  # before the hang guard of pytest-timeout
        while not (self.home / "status").exists():
            assert time.monotonic() < deadline, f"the build {self.name} did not finish"
            time.sleep(0.1)
        code = self.status
        out, err = ((self.home / n).read_text() for n in ("out", "err"))
        assert code != 2, f"the build found a malformed document:\n{err}"
        made = "index.html" if self.command == "build" else "verification.json"
        for exam in self.exams:
            assert (self.folder / exam / made).is_file(), f"exit {code}:\n{out}\n{err}"
        return self.folder

    @property
    def status(self) -> int:
        """The build's exit status, once it has ended."""
        return int((self.home / "status").read_text())
