"""``verify --changed``: the base's version of each changed document, checked as this run
checks, and what it checked that this version no longer does (:mod:`..checks.lapsed`).

The base's document and ``.bib`` are read from git into a temporary folder, never the build
folder, and checked with this engine and this project's ``derivations/``, through the same
verdict cache. A block the change left as it was has the key it has in this run, and every
derivation step too: both are cache hits. What is computed is the base's version of the
blocks the change edited, unless a run on the base (its CI job, with a kept cache) left
them in the cache. A document the base does not have, or has byte for byte as it is now,
is not checked again.
"""

from __future__ import annotations

import tempfile
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path

from ..checks.budget import Budget
from ..checks.cache import CheckCache
from ..checks.lapsed import Lapsed, lapsed
from ..checks.verdict import Check
from ..derive.registry import Registry
from ..document import read_document
from ..document.exam import Exam
from ..errors import DocumentError
from ..pipeline import Tick, verify
from .changed import Base, show

__all__ = ("lapsed_since",)


def lapsed_since(
    base: Base,
    root: Path,
    exams: Sequence[Exam],
    now: Mapping[str, Sequence[Check]],
    registry: Registry,
    *,
    limit: float,
    jobs: int,
    cache: CheckCache | None,
    say: Callable[[str], None],
    tick: Tick | None = None,
    budget: Budget | None = None,
) -> dict[str, list[Lapsed]]:
    """Per exam id, the checks of ``now`` (this run's verdicts) that ``base``'s version of
    the exam's document checked and that this version leaves unchecked or takes as an
    input."""
    with tempfile.TemporaryDirectory(prefix="reentry-exams-base-") as folder:
        olds = _read_base(base, root, exams, registry, Path(folder), say)
        if not olds:
            return {}
        verified = verify(
            olds,
            registry,
            root,
            limit=limit,
            jobs=jobs,
            cache=cache,
            progress=lambda message: say(f"{base.name}'s version: {message}"),
            tick=tick,
            budget=budget,
        )
    return {
        old.id: found
        for old in olds
        if (found := lapsed(verified.checked.of(old), now[old.id], base.name))
    }


def _read_base(
    base: Base,
    root: Path,
    exams: Sequence[Exam],
    registry: Registry,
    folder: Path,
    say: Callable[[str], None],
) -> list[Exam]:
    """The base's version of each exam's document that differs from this one, read from
    copies in ``folder``; a version this engine cannot read is said and left out."""
    olds = []
    for exam in exams:
        text = show(root, base, exam.path)
        if text is None or text == exam.path.read_bytes():
            continue
        copy = folder / exam.path.name
        copy.write_bytes(text)
        bib = show(root, base, exam.path.with_suffix(".bib"))
        if bib is not None:
            copy.with_suffix(".bib").write_bytes(bib)
        try:
            olds.append(read_document(copy, registry))
        except DocumentError as error:
            say(
                f"--changed: {base.name}'s version of {exam.id} cannot be read (line "
                f"{error.line}: {error.message}); its checks are not compared"
            )
    return olds
