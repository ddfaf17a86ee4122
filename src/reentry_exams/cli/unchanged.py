"""A run whose inputs and outputs are as the last run left them: answered from hashes alone.

After a ``build`` or ``verify`` that ends with nothing failed, the run is recorded in
``BUILD_DIR/.cache/last-<command>.json``: a digest of everything the run read (the
documents and their folders, ``derivations/``, the project's ``templates/``, the engine's
own source and templates, the installed packages, the options and whether TeX is
installed), the hash of every file it wrote, and the lines it printed. The next run with
the same digest, whose files are all still there byte for byte, prints those lines again
and stops, before SymPy, matplotlib or Jinja is imported. Anything else (an edit, a
deleted or changed output, an unreadable or foreign record) is a full run. A record is
never trusted beyond what it can show: it is only ever a shortcut to a result the full run
gave for the same bytes. A pull request can compute the digest too and commit a record
with the pages it claims: a record is sealed with this user's secret (:mod:`..seal`), and
one it did not seal is a full run.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import shutil
import sys
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from ..atomic import write_file
from ..digest import digest
from ..seal import Seal

__all__ = ("Run", "record", "replay")

FORMAT = 1
"""The record's format: a record of another format is not read."""

_ENGINE = Path(__file__).resolve().parent.parent


def _files(folder: Path, outside: Path | None = None) -> list[Path]:
    """Every file under ``folder``, in a fixed order; hidden folders, caches, links and the
    build folder ``outside`` (a run's own output is not its input) left out."""
    if not folder.is_dir():
        return []
    found = []
    for path in folder.rglob("*"):
        parts = path.relative_to(folder).parts
        if any(p.startswith(".") or p == "__pycache__" for p in parts) or not path.is_file():
            continue
        if path.is_symlink():  # not the project's: never read (a document's is refused)
            continue
        if outside is not None and path.is_relative_to(outside):
            continue
        found.append(path)
    return sorted(found)


def _packages() -> list[str]:
    """The installed distributions, by their metadata folders' names (name and version)."""
    names = []
    for entry in sys.path:
        try:
            with os.scandir(entry or ".") as scan:
                names += [e.name for e in scan if e.name.endswith((".dist-info", ".egg-info"))]
        except OSError:
            continue
    return sorted(names)


_LARGEST = 8 * 1024**2
"""A file larger than this (the reader refuses a document of 2 MB) is known by its size and
modification time, not read whole."""


def _content(path: Path) -> bytes:
    status = path.stat()
    if status.st_size > _LARGEST:
        return f"{status.st_size} {status.st_mtime_ns}".encode()
    return path.read_bytes()


def _hash(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


@dataclass(frozen=True)
class Run:
    """One ``build`` or ``verify``: where it records itself, and the digest of its inputs."""

    command: str
    build_dir: Path
    inputs: str
    root: Path | None = None
    """The project: a secret kept inside it seals nothing (see :meth:`.Seal.of_user`)."""

    @property
    def path(self) -> Path:
        return self.build_dir / ".cache" / f"last-{self.command}.json"

    @classmethod
    def of(cls, args: argparse.Namespace, root: Path, documents: Sequence[Path]) -> Run:
        # serve builds: its runs are builds, recorded as such.
        command = "verify" if getattr(args, "command", "build") == "verify" else "build"
        build_dir = (args.build_dir or root / "build").absolute()
        # The project's solutions, and each document named with its .bib (not the whole
        # folder it stands in: that may be a home folder).
        # Regular files only: a FIFO named as a document would block the read (the reader
        # refuses it; a run that fails is never recorded).
        named = [d.absolute() for d in documents if d.is_file()]
        named += [b for d in named if (b := d.with_suffix(".bib")).is_file()]
        read = [
            _files(root / "solutions", build_dir),
            sorted(named),
            _files(root / "derivations"),
            _files(root / "templates"),
            _files(_ENGINE),
        ]
        options = {
            "command": command,
            "root": str(root),
            "documents": [str(d.absolute()) for d in documents],
            "time_limit": args.time_limit,
            "budget": [getattr(args, "budget", None), getattr(args, "memory_budget", None)],
            "quiet": args.quiet,
            "no_pdf": getattr(args, "no_pdf", None),
            "tex": shutil.which("pdflatex"),
            "python": sys.version,
        }
        parts = [json.dumps(options, sort_keys=True).encode(), *map(str.encode, _packages())]
        for path in (p for group in read for p in group):
            parts += [os.fsencode(path), _content(path)]
        return cls(command, build_dir, digest(parts), root)


def replay(run: Run) -> int | None:
    """The exit status of the recorded run, its lines printed again; None when the record
    does not match the inputs or a file it wrote has changed or gone."""
    try:
        body = Seal.of_user(run.root).opened(run.path.name, run.path.read_bytes())
        data = json.loads(body) if body is not None else None
        if not isinstance(data, dict) or data["format"] != FORMAT or data["inputs"] != run.inputs:
            return None
        outputs = data["outputs"]
        if not isinstance(outputs, dict) or not all(_inside(name) for name in outputs):
            return None
        for name, sha in outputs.items():
            path = run.build_dir / name
            if not path.is_file() or path.stat().st_size > _LARGEST or _hash(path) != sha:
                return None
        lines, status = [str(line) for line in data["lines"]], int(data["status"])
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return None
    for line in lines:
        print(line)
    print("unchanged since the last run: nothing to check or build again", file=sys.stderr)
    return status


def _inside(name: object) -> bool:
    """Whether a recorded output names a file inside the build folder (a record is only
    ever read, never trusted to point elsewhere)."""
    if not isinstance(name, str) or not name:
        return False
    path = Path(name)
    return not path.is_absolute() and ".." not in path.parts


def record(run: Run, written: Iterable[Path], lines: Sequence[str], status: int, now: Run) -> None:
    """Record a run that ended with nothing failed, if its inputs are still those it started
    from (``now``, hashed again at its end: a file saved during the run would otherwise be
    paired with the result of its old bytes). A failure (perhaps a time limit on a busy
    machine) is never replayed, but run again."""
    if status != 0 or now.inputs != run.inputs:
        return
    outputs = {
        p.absolute().relative_to(run.build_dir).as_posix(): _hash(p) for p in written if p.is_file()
    }
    data = {"format": FORMAT, "inputs": run.inputs, "outputs": outputs}
    data.update(lines=list(lines), status=status)
    body = json.dumps(data, indent=1).encode()
    write_file(run.path, Seal.of_user(run.root).sealed(run.path.name, body))
