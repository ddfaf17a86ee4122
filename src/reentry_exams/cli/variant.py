"""``reentry-exams variant``: a new solution document of the exam, with drawn inputs.

The original is checked first: a variant corrects the errata the original records, and an
original with an unrecorded mistake is refused. The variant is written to a scratch folder
of the project's build folder, ``build/.scratch/variant-*`` (never where a build reads
documents from), and checked there as a build checks it: every check, every figure and
every simulated case. The variant holds the build folder's lock meanwhile, as a build
does: a build does not clear its scratch under it, and the next build or variant clears
what a killed one left. A draw whose figures or cases cannot be computed (a vehicle that
never leaves the atmosphere) is drawn again. The variant is written to its destination
only when nothing failed and no erratum was found.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from pathlib import Path

from ..atomic import write_file
from ..checks.budget import Budget
from ..checks.cache import CheckCache
from ..checks.verdict import Status
from ..defaults import DEFAULT_LIMIT, default_jobs
from ..derive.registry import Registry
from ..document.exam import Exam
from ..errors import DerivationError, DocumentError, NumberError, OutputError
from ..output.guard import SCRATCH, claimed
from ..pipeline import load, verify
from ..variant import Variant, VariantError, make_variant
from .commands import budget_of, cache_of, say
from .solve import exam_document

__all__ = ("run_variant",)

REDRAWS = 5
"""Draws tried whose figures or cases cannot be computed, before giving up."""


def run_variant(args: argparse.Namespace, root: Path) -> int:
    """Exit 0 with the variant written; 1 when it (or the original) does not verify; 2 on
    bad input."""
    path = exam_document(root, args.exam)
    if path is None:
        return 2
    out = (args.out or root / "solutions").absolute()
    budget = budget_of(args)  # one for the original's checks and every draw's
    try:
        registry, (exam,) = load(root, [path])
        cache = cache_of(args, root)
        broken = _broken_original(root, registry, exam, cache, budget)
        if broken:
            print(
                f"reentry-exams: the original does not verify ({len(broken)} failed, the "
                f"first: {broken[0]}); a variant corrects only the errata a document "
                "records: fix the original first",
                file=sys.stderr,
            )
            return 1
        return _write(args, root, registry, exam, out, cache, budget)
    except (VariantError, DocumentError, DerivationError, NumberError, OutputError) as error:
        print(f"reentry-exams: {error}", file=sys.stderr)
        return 2
    except OSError as error:
        print(f"reentry-exams: cannot write to {out}: {error.strerror or error}", file=sys.stderr)
        return 2


def _broken_original(
    root: Path, registry: Registry, exam: Exam, cache: CheckCache | None, budget: Budget
) -> list[str]:
    checked = verify(
        [exam], registry, root, limit=DEFAULT_LIMIT, jobs=default_jobs(), cache=cache, budget=budget
    )
    return [f"{c.where} {c.ref}" for c in checked.checked.of(exam) if c.status is Status.FAILED]


def _write(
    args: argparse.Namespace,
    root: Path,
    registry: Registry,
    exam: Exam,
    out: Path,
    cache: CheckCache | None,
    budget: Budget,
) -> int:
    start, unbuilt = 0, []
    for _ in range(REDRAWS):
        variant = make_variant(exam, registry, args.seed, start)
        refused = _refused(out, variant, exam.bibliography, args.force)
        if refused:
            print(f"reentry-exams: {refused}", file=sys.stderr)
            return 2
        for why in variant.redrawn:
            say(f"redrawn: {why}")
        say(f"checking the variant of seed {args.seed} as a build would, before writing it ...")
        failed, cannot = _checked(root, exam.bibliography, variant, out, cache, budget)
        if failed:
            print(
                f"reentry-exams: the variant of seed {args.seed} does not verify, so it was "
                "not written. This is a fault of reentry-exams; please report it with these "
                "checks of the variant:",
                file=sys.stderr,
            )
            for line in failed:
                print(f"  {line}", file=sys.stderr)
            return 1
        if not cannot:
            _report(args.seed, out / f"{variant.id}.md", exam.bibliography is not None, variant)
            return 0
        unbuilt += cannot
        say(f"redrawn: {cannot[0]}")
        start = variant.attempt + 1
    print(
        f"reentry-exams: none of {REDRAWS} draws of seed {args.seed} gives figures and "
        f"cases that can be computed; the last: {unbuilt[-1]}. Narrow the ranges",
        file=sys.stderr,
    )
    return 1


def _refused(out: Path, variant: Variant, bibliography: Path | None, force: bool) -> str | None:
    """Why the variant may not be written to ``out``: a folder in its way, or a file of
    its name with other content (unless ``force``)."""
    names = [(out / f"{variant.id}.md", variant.text.encode("utf-8"))]
    if bibliography is not None:
        names.append((out / f"{variant.id}.bib", bibliography.read_bytes()))
    for target, data in names:
        if target.is_symlink() or (target.exists() and not target.is_file()):
            return f"{target} is in the way: not a regular file"
        if target.exists() and target.read_bytes() != data and not force:
            return (
                f"{target} exists and differs from the variant of this seed; remove it or "
                "pass --force"
            )
    return None


def _checked(
    root: Path,
    bibliography: Path | None,
    variant: Variant,
    out: Path,
    cache: CheckCache | None,
    budget: Budget,
) -> tuple[list[str], list[str]]:
    """Check the variant in a scratch folder of the build folder as a build checks it (with
    the cache: its blocks that read nothing the draw changed are the original's) and, when
    it verifies and builds, write it (and its .bib) into ``out``: the checks that failed,
    and the figures and cases that could not be computed."""
    with claimed(root / "build", say) as build:
        (build / SCRATCH).mkdir(exist_ok=True)
        scratch = Path(tempfile.mkdtemp(prefix="variant-", dir=build / SCRATCH))
        try:
            return _check_in(root, bibliography, variant, out, cache, budget, scratch)
        finally:
            shutil.rmtree(scratch, ignore_errors=True)


def _check_in(
    root: Path,
    bibliography: Path | None,
    variant: Variant,
    out: Path,
    cache: CheckCache | None,
    budget: Budget,
    scratch: Path,
) -> tuple[list[str], list[str]]:
    """:func:`_checked`, in the folder ``scratch``."""
    document = scratch / f"{variant.id}.md"
    write_file(document, variant.text)
    if bibliography is not None:
        write_file(document.with_suffix(".bib"), bibliography.read_bytes())
    try:
        registry, exams = load(root, [document])
    except DocumentError as error:  # named where the variant would have been written
        return [str(error).replace(str(scratch), str(out))], []
    done = verify(
        exams,
        registry,
        root,
        limit=DEFAULT_LIMIT,
        jobs=default_jobs(),
        cache=cache,
        draw=True,
        budget=budget,
    )
    lines = variant.text.splitlines()
    failed = [
        f"line {line}: {c.ref} {c.status}: {lines[line - 1].strip()}"
        if (line := c.place[1])
        else f"{c.ref} {c.status}"
        for c in done.checked.of(exams[0])
        if c.status in (Status.FAILED, Status.ERRATUM)
    ]
    cannot = [
        *(f"figure {d.name}: {d.error}" for d in done.drawn[variant.id].values() if d.error),
        *(
            f"{s.title}: {s.outcome.error}"
            for s in done.simulated.get(variant.id, [])
            if s.outcome.error
        ),
    ]
    if not failed and not cannot:
        out.mkdir(parents=True, exist_ok=True)
        for made in sorted(scratch.iterdir()):  # each written whole, or not at all
            write_file(out / made.name, made.read_bytes())
    return failed, cannot


def _report(seed: int, target: Path, bib: bool, variant: Variant) -> None:
    shown = _shown(target)
    also = f" and {target.with_suffix('.bib').name}" if bib else ""
    print(f"wrote {shown}{also}; it verifies and builds, with no erratum")
    for heading, notes in (
        (f"inputs of seed {seed}:", variant.drawn),
        ("errata of the original, corrected:", variant.corrected),
        ("numbers recomputed with their values unchanged:", variant.recomputed),
        ("numbers left as written (look at them):", variant.left),
    ):
        if notes:
            print(heading)
            for note in notes:
                print(f"  {note}")


def _shown(path: Path) -> str:
    """``path`` relative to the working folder when it is inside it."""
    try:
        return str(path.relative_to(Path.cwd()))
    except ValueError:
        return str(path)
