"""A content-hash cache of verdicts: a check reruns only when what it depends on changed.

Every key starts from a base that hashes the engine's own source, every file of
``derivations/``, the versions of the libraries that compute verdicts (SymPy, mpmath, the
ANTLR runtime of SymPy's LaTeX parser) and the time limit. A derivation's steps add its
name. An exam's checks are keyed task by task, as :mod:`.plan` splits them:

- the task of all its quoted numbers adds the nomenclature, the inputs and every number;
- the task of one block adds the nomenclature and the block as read (its text, its
  bindings, its lines counted from its first). Its entry also holds what the block's
  checks read of the exam (an input, a quoted number: :class:`.context.Checker` notes
  each) and a digest of each as it was; the entry is reused only while each is still the
  same. So an edited input or number reruns the numbers and the blocks that read it, a
  reworded sentence reruns nothing, and a variant of the exam (other inputs, the same
  equations) reuses every block that reads none of what changed.

No key names the document's folder or a line of it: the verdicts say where they stand
relative to the project (``solutions/<file>:<line>``), and they are stored with the line
counted from their block's first and without their block's anchor, both put back from
the block they are read for. So the same document in another checkout, a copy under
another name, or the document with a paragraph inserted above shares its entries.
Any edit to what a key hashes makes a new key, so a cached verdict is never stale; an
unreadable entry is ignored and computed again, and entries not read by a run are pruned
(:meth:`CheckCache.prune`).

Keys are predictable (they hash only what a pull request can read too), so an entry is
not an input: each is sealed with this user's secret (:mod:`..seal`), and one that was not
sealed by it, wherever it lies, is computed again as if it were not there. The MathML a
cached conversion holds goes through the same gate as a fresh one (:mod:`..latex.mathml`).
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Mapping, Sequence
from importlib import metadata
from pathlib import Path
from typing import Any

from ..atomic import write_file
from ..digest import digest
from ..document.exam import Exam
from ..document.location import Location
from ..document.model import Block, NumberBlock
from ..seal import Seal
from .context import Read
from .portable import block_of, nomenclature, placed, portable, read_digest, unplaced
from .verdict import Check, Status

__all__ = ("CheckCache",)

_ENGINE = Path(__file__).resolve().parent.parent
FORMAT = 4
"""The entries' format: ``{"format": 4, "parts": [[record, ...], ...], "reads": [[kind, name,
digest], ...]}``, a list of records for each block of the key, in order (reads: for a block's
entry only); an entry of another format is not read."""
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
    """Verdicts stored as JSON under ``folder``, by content hash, each entry sealed."""

    def __init__(self, folder: Path, root: Path, limit: float) -> None:
        self.folder = folder
        self.root = root.resolve()
        self._read: set[str] = set()
        self._seal = Seal.of_user(self.root)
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

    def numbers_key(self, exam: Exam) -> str:
        """The key of the task of all of ``exam``'s quoted numbers: its nomenclature, its
        inputs and every number."""
        numbers = [portable(exam, b) for b in exam.blocks if isinstance(b, NumberBlock)]
        parts = [nomenclature(exam.symbols, exam.path), portable(exam, exam.inputs), *numbers]
        return _digest([self.base.encode(), b"numbers", *parts])

    def block_key(self, exam: Exam, block: Block) -> str:
        """The key of the task of one block: the nomenclature and the block as read, its lines
        counted from its first. What it reads beside them is in the entry (:meth:`get`)."""
        parts = [
            nomenclature(exam.symbols, exam.path),
            portable(exam, block, block.location.line),
        ]
        return _digest([self.base.encode(), b"block", *parts])

    def get(self, key: str, exam: Exam | None = None, blocks: Sequence[int] = ()) -> Result | None:
        """The verdicts stored under ``key``, placed at ``exam``'s ``blocks`` (the indices of
        the blocks the key is of, in order; by position without an exam); None when there are
        none, when something they read of ``exam`` has changed, or when the entry cannot be
        read whole (it is then computed again)."""
        path = self.folder / f"checks-{key}.json"
        self._read.add(path.name)
        data = self._load(path)
        try:
            if not isinstance(data, dict) or data["format"] != FORMAT:
                return None
            if exam is not None and any(
                read_digest(exam, (kind, name)) != was for kind, name, was in data["reads"]
            ):
                return None
            parts = data["parts"]
            at = list(blocks) if exam is not None else list(range(len(parts)))
            if len(at) != len(parts):
                return None
            here = self._here(exam)
            return [
                (
                    index,
                    [Check.from_record(placed(r, here, block_of(exam, index))) for r in records],
                )
                for index, records in zip(at, parts, strict=True)
            ]
        except (KeyError, TypeError, ValueError):
            return None

    def put(
        self, key: str, result: Result, exam: Exam | None = None, reads: Iterable[Read] = ()
    ) -> None:
        """Store ``result`` (its checks in ``exam``'s document) with a digest of each of
        ``exam``'s inputs and numbers it ``reads``, unless a check failed: a failure may be a
        time limit on a busy machine, which the next run should try again rather than inherit."""
        if any(c.status is Status.FAILED for _, checks in result for c in checks):
            return
        self._read.add(f"checks-{key}.json")
        here = self._here(exam)
        parts = [
            [unplaced(c.as_record(), here, block_of(exam, index)) for c in checks]
            for index, checks in result
        ]
        digests = (
            [[kind, name, read_digest(exam, (kind, name))] for kind, name in sorted(reads)]
            if exam is not None
            else []
        )
        entry = {"format": FORMAT, "parts": parts, "reads": digests}
        self._store(self.folder / f"checks-{key}.json", entry)

    def _here(self, exam: Exam | None) -> str | None:
        """Where ``exam``'s checks say they stand, without the line: ``solutions/<file>``."""
        if exam is None:
            return None
        return Location(exam.path, 0).where(self.root).rpartition(":")[0]

    def prune(self, kinds: Iterable[str] = ("checks", "figure", "simulation", "mathml")) -> None:
        """Remove the entries this run neither read nor wrote: no key reaches them any more.

        Only for a run over every document the cache serves (a build of one exam keeps the
        others' entries)."""
        for pattern in (f"{kind}-*.json" for kind in kinds):
            for path in self.folder.glob(pattern):
                if path.name not in self._read:
                    path.unlink(missing_ok=True)

    def figure_key(self, plot: str, values: Mapping[str, float], formats: Iterable[str]) -> str:
        """The key of a figure: its plot, the values it is drawn with, the formats it is drawn
        in, and matplotlib's version beside the base (the engine, ``derivations/``, the
        libraries)."""
        shown = json.dumps(sorted((k, repr(v)) for k, v in values.items()))
        parts = [self.base.encode(), b"figure", plot.encode(), shown.encode()]
        parts.append(",".join(formats).encode())
        return _digest([*parts, _version("matplotlib").encode()])

    @property
    def _mathml(self) -> Path:
        key = _digest([self.base.encode(), b"mathml", _version("latex2mathml").encode()])
        return self.folder / f"mathml-{key}.json"

    def get_mathml(self) -> dict[str, str]:
        """The TeX-to-MathML conversions this engine made before (none when unreadable)."""
        self._read.add(self._mathml.name)
        data = self._load(self._mathml)
        if not isinstance(data, dict) or data.get("format") != FORMAT:
            return {}
        entries = data.get("conversions")
        if not isinstance(entries, dict):
            return {}
        return {k: v for k, v in entries.items() if isinstance(k, str) and isinstance(v, str)}

    def put_mathml(self, conversions: dict[str, str]) -> None:
        self._read.add(self._mathml.name)
        self._store(self._mathml, {"format": FORMAT, "conversions": conversions})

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
        data = self._load(path)
        return data if isinstance(data, dict) and data.get("format") == FORMAT else None

    def _put_record(self, kind: str, key: str, record: dict[str, Any]) -> None:
        self._read.add(f"{kind}-{key}.json")
        self._store(self.folder / f"{kind}-{key}.json", {**record, "format": FORMAT})

    def _load(self, path: Path) -> Any:
        """The JSON of the entry at ``path``; None when there is none, when it cannot be
        read, or when this user's secret did not seal it (a file a pull request committed)."""
        try:
            body = self._seal.opened(path.name, path.read_bytes())
            return None if body is None else json.loads(body)
        except (OSError, ValueError):
            return None

    def _store(self, path: Path, data: object) -> None:
        write_file(path, self._seal.sealed(path.name, json.dumps(data).encode()))
