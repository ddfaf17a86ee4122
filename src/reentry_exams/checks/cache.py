"""A content-hash cache of verdicts: a check reruns only when what it depends on changed.

Every key starts from a base that hashes the engine's own source, every file of
``derivations/``, the versions of the libraries that compute verdicts (SymPy, mpmath, the
ANTLR runtime of SymPy's LaTeX parser) and the time limit. A derivation's steps add its
name. An exam's checks are keyed task by task, as :mod:`.plan` splits them: each adds what
every check of the exam may read (where the document is, its nomenclature, its inputs and
all its quoted numbers) and then the one block the task checks, as read (its text, its
bindings, its place in the file). So an edit to one equation, or to a word of prose,
reruns only that block's checks; a number or a symbol edited reruns the exam's. Any edit
to what a key hashes makes a new key, so a cached verdict is never stale; an unreadable
entry is ignored and computed again, and entries not read by a run are pruned
(:meth:`CheckCache.prune`).
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Mapping
from importlib import metadata
from pathlib import Path
from typing import Any

from ..atomic import write_file
from ..digest import digest
from ..document.exam import Exam
from ..document.model import Block, NumberBlock
from .verdict import Check, Status

__all__ = ("CheckCache",)

_ENGINE = Path(__file__).resolve().parent.parent
FORMAT = 2
"""The entries' format: ``{"format": 2, "parts": [[block index, [record, ...]], ...]}``;
an entry of another format is not read."""

Result = list[tuple[int, list[Check]]]
_LIBRARIES = ("sympy", "mpmath", "antlr4-python3-runtime")


def _version(name: str) -> str:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "absent"


def _digest(parts: Iterable[bytes]) -> str:
    """A key: 32 hex digits of the package's digest."""
    return digest(parts, 32)


def _files(folder: Path) -> list[bytes]:
    paths = sorted(p for p in folder.rglob("*.py") if "__pycache__" not in p.parts)
    return [p.relative_to(folder).as_posix().encode() + b"\0" + p.read_bytes() for p in paths]


class CheckCache:
    """Verdicts stored as JSON under ``folder``, by content hash."""

    def __init__(self, folder: Path, root: Path, limit: float) -> None:
        self.folder = folder
        self.root = root.resolve()
        self._read: set[str] = set()
        self.base = _digest(
            [
                *_files(_ENGINE),
                *_files(root / "derivations"),
                *(f"{name}=={_version(name)}".encode() for name in _LIBRARIES),
                repr(limit).encode(),
            ]
        )

    def steps_key(self, derivation: str) -> str:
        """The key of one derivation's steps."""
        return _digest([self.base.encode(), b"steps", derivation.encode()])

    def exam_key(self, exam: Exam) -> str:
        """What every check of ``exam`` may read: where it is (its checks say where they
        stand, its id is the file's name), its nomenclature, inputs and quoted numbers."""
        numbers = [repr(b).encode() for b in exam.blocks if isinstance(b, NumberBlock)]
        where = str(exam.path.resolve()).encode()
        parts = [self.base.encode(), where, repr(exam.symbols).encode(), repr(exam.inputs).encode()]
        return _digest([*parts, *numbers])

    @staticmethod
    def task_key(exam_key: str, block: Block | None) -> str:
        """The key of one task of an exam: its block (None: the task of all its numbers)."""
        return _digest([exam_key.encode(), repr(block).encode()])

    def get(self, key: str) -> Result | None:
        """The verdicts stored under ``key``, by block index; None when there are none, or
        the entry cannot be read whole (it is then computed again)."""
        path = self.folder / f"checks-{key}.json"
        self._read.add(path.name)
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
            if data["format"] != FORMAT:
                return None
            return [
                (int(index), [Check.from_record(item) for item in records])
                for index, records in data["parts"]
            ]
        except (OSError, json.JSONDecodeError, KeyError, TypeError, ValueError):
            return None

    def put(self, key: str, result: Result) -> None:
        """Store ``result``, unless a check failed: a failure may be a time limit on a busy
        machine, which the next run should try again rather than inherit."""
        if any(c.status is Status.FAILED for _, checks in result for c in checks):
            return
        self._read.add(f"checks-{key}.json")
        parts = [[index, [c.as_record() for c in checks]] for index, checks in result]
        write_file(
            self.folder / f"checks-{key}.json", json.dumps({"format": FORMAT, "parts": parts})
        )

    def prune(self, kinds: Iterable[str] = ("checks", "figure", "simulation", "mathml")) -> None:
        """Remove the entries this run neither read nor wrote: no key reaches them any more.

        Only for a run over every document the cache serves (a build of one exam keeps the
        others' entries)."""
        for pattern in (f"{kind}-*.json" for kind in kinds):
            for path in self.folder.glob(pattern):
                if path.name not in self._read:
                    path.unlink(missing_ok=True)

    def figure_key(self, plot: str, values: Mapping[str, float]) -> str:
        """The key of a figure: its plot, the values it is drawn with, and matplotlib's
        version beside the base (the engine, ``derivations/``, the libraries)."""
        shown = json.dumps(sorted((k, repr(v)) for k, v in values.items()))
        parts = [self.base.encode(), b"figure", plot.encode(), shown.encode()]
        return _digest([*parts, _version("matplotlib").encode()])

    @property
    def _mathml(self) -> Path:
        key = _digest([self.base.encode(), b"mathml", _version("latex2mathml").encode()])
        return self.folder / f"mathml-{key}.json"

    def get_mathml(self) -> dict[str, str]:
        """The TeX-to-MathML conversions this engine made before (none when unreadable)."""
        self._read.add(self._mathml.name)
        try:
            data = json.loads(self._mathml.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return {}
        if not isinstance(data, dict) or data.get("format") != FORMAT:
            return {}
        entries = data.get("conversions")
        if not isinstance(entries, dict):
            return {}
        return {k: v for k, v in entries.items() if isinstance(k, str) and isinstance(v, str)}

    def put_mathml(self, conversions: dict[str, str]) -> None:
        self._read.add(self._mathml.name)
        write_file(self._mathml, json.dumps({"format": FORMAT, "conversions": conversions}))

    def get_figure(self, key: str) -> dict[str, Any] | None:
        """A drawn figure's record (see :mod:`..report.figures`), or None."""
        return self._get_record("figure", key)

    def put_figure(self, key: str, record: dict[str, Any]) -> None:
        self._put_record("figure", key, record)

    def simulation_key(self, case: str, values: Mapping[str, float]) -> str:
        """The key of a simulated case: its name, its SI values and SciPy's version beside
        the base (the engine, ``derivations/``, the libraries)."""
        shown = json.dumps(sorted((k, repr(v)) for k, v in values.items()))
        parts = [self.base.encode(), b"simulation", case.encode(), shown.encode()]
        return _digest([*parts, _version("scipy").encode()])

    def get_simulation(self, key: str) -> dict[str, Any] | None:
        """A simulated case's outcome as a record (see :mod:`..dynamics.simulation`), or None."""
        return self._get_record("simulation", key)

    def put_simulation(self, key: str, record: dict[str, Any]) -> None:
        self._put_record("simulation", key, record)

    def _get_record(self, kind: str, key: str) -> dict[str, Any] | None:
        path = self.folder / f"{kind}-{key}.json"
        self._read.add(path.name)
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None
        return data if isinstance(data, dict) and data.get("format") == FORMAT else None

    def _put_record(self, kind: str, key: str, record: dict[str, Any]) -> None:
        self._read.add(f"{kind}-{key}.json")
        write_file(self.folder / f"{kind}-{key}.json", json.dumps({**record, "format": FORMAT}))
