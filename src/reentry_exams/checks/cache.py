"""A content-hash cache of verdicts: a check reruns only when what it depends on changed.

The key of a derivation's steps hashes the engine's own source, every file of
``derivations/``, the versions of the libraries that compute verdicts (SymPy,
mpmath, the ANTLR runtime of SymPy's LaTeX parser) and the time limit; an
exam's key adds its document. Any edit to any of these makes a new key, so a cached verdict is
never stale; old entries are simply never read again.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Iterable
from importlib import metadata
from pathlib import Path

from ..atomic import write_file
from .verdict import Check, Status

__all__ = ("CheckCache",)

_ENGINE = Path(__file__).resolve().parent.parent
_LIBRARIES = ("sympy", "mpmath", "antlr4-python3-runtime")


def _version(name: str) -> str:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "absent"


def _digest(parts: Iterable[bytes]) -> str:
    sha = hashlib.sha256()
    for part in parts:
        sha.update(len(part).to_bytes(8, "little"))
        sha.update(part)
    return sha.hexdigest()[:32]


def _files(folder: Path) -> list[bytes]:
    paths = sorted(p for p in folder.rglob("*.py") if "__pycache__" not in p.parts)
    return [p.relative_to(folder).as_posix().encode() + b"\0" + p.read_bytes() for p in paths]


class CheckCache:
    """Verdicts stored as JSON under ``folder``, by content hash."""

    def __init__(self, folder: Path, root: Path, limit: float) -> None:
        self.folder = folder
        self.root = root.resolve()
        self.base = _digest(
            [
                *_files(_ENGINE),
                *_files(root / "derivations"),
                *(f"{name}=={_version(name)}".encode() for name in _LIBRARIES),
                repr(limit).encode(),
            ]
        )

    def key(self, document: Path | None, owner: object = None) -> str:
        """The key of a derivation's steps (no document) or of one document's checks.

        A document's path is part of it: its checks say where they stand
        (``solutions/<file>:<line>``) and its exam id is the file's name.
        """
        if document is None:
            return _digest([self.base.encode(), repr(owner).encode()])
        where = (
            document.resolve().relative_to(self.root).as_posix()
            if document.resolve().is_relative_to(self.root)
            else str(document.resolve())
        )
        return _digest([self.base.encode(), where.encode(), document.read_bytes()])

    def get(self, key: str) -> list[Check] | None:
        path = self.folder / f"checks-{key}.json"
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
            return [Check.from_record(item) for item in data]
        except (FileNotFoundError, json.JSONDecodeError, KeyError, TypeError, ValueError):
            return None

    def put(self, key: str, checks: list[Check]) -> None:
        """Store ``checks``, unless one failed: a failure may be a time limit on a busy
        machine, which the next run should try again rather than inherit."""
        if any(check.status is Status.FAILED for check in checks):
            return
        write_file(self.folder / f"checks-{key}.json", json.dumps([c.as_record() for c in checks]))
