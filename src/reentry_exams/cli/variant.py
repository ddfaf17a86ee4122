"""``reentry-exams variant``: a new solution document of the exam, with drawn inputs.

The variant is written to a scratch folder beside its destination, read and checked
there like any document, and moved into place only when every check verifies and none
finds an erratum: a variant that would not verify is a fault of reentry-exams, reported,
never written.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from pathlib import Path

from ..checks.verdict import Status
from ..defaults import DEFAULT_LIMIT, default_jobs
from ..errors import DerivationError, DocumentError
from ..pipeline import load, verify
from ..variant import Variant, VariantError, make_variant
from .solve import exam_document

__all__ = ("run_variant",)


def _say(message: str) -> None:
    print(message, file=sys.stderr, flush=True)


def run_variant(args: argparse.Namespace, root: Path) -> int:
    """Exit 0 with the variant written; 1 when it would not verify; 2 on bad input."""
    path = exam_document(root, args.exam)
    if path is None:
        return 2
    out = (args.out or root / "solutions").absolute()
    try:
        registry, (exam,) = load(root, [path])
        variant = make_variant(exam, registry, args.seed)
    except (VariantError, DocumentError, DerivationError) as error:
        print(f"reentry-exams: {error}", file=sys.stderr)
        return 2
    target = out / f"{variant.id}.md"
    if target.exists() and target.read_text(encoding="utf-8") != variant.text and not args.force:
        print(
            f"reentry-exams: {target} exists and differs from the variant of seed {args.seed}; "
            "remove it or pass --force",
            file=sys.stderr,
        )
        return 2
    for why in variant.redrawn:
        _say(f"redrawn: {why}")
    _say(f"checking the variant of seed {args.seed} before writing it ...")
    failed = _failures(root, exam.bibliography, variant, out)
    if failed is None:
        _say(f"reentry-exams: {out} is not a folder the variant can be written to")
        return 2
    if failed:
        print(
            f"reentry-exams: the variant of seed {args.seed} does not verify, so it was not "
            "written. This is a fault of reentry-exams; please report it with these checks:",
            file=sys.stderr,
        )
        for line in failed:
            print(f"  {line}", file=sys.stderr)
        return 1
    shown = _shown(target)
    also = f" and {Path(shown).with_suffix('.bib').name}" if exam.bibliography else ""
    print(f"wrote {shown}{also}; it verifies, with no erratum")
    for heading, notes in (
        (f"inputs of seed {args.seed}:", variant.drawn),
        ("errata of the original, corrected:", variant.corrected),
        ("numbers recomputed with their values unchanged:", variant.recomputed),
    ):
        if notes:
            print(heading)
            for note in notes:
                print(f"  {note}")
    return 0


def _shown(path: Path) -> str:
    """``path`` relative to the working folder when it is inside it."""
    try:
        return str(path.relative_to(Path.cwd()))
    except ValueError:
        return str(path)


def _failures(
    root: Path, bibliography: Path | None, variant: Variant, out: Path
) -> list[str] | None:
    """Check the variant in a scratch folder in ``out`` and, when nothing fails and no
    erratum is found, move it (and its .bib) into ``out``: what failed, else []."""
    try:
        out.mkdir(parents=True, exist_ok=True)
        scratch = Path(tempfile.mkdtemp(prefix=".variant-", dir=out))
    except OSError:
        return None
    try:
        document = scratch / f"{variant.id}.md"
        document.write_text(variant.text, encoding="utf-8")
        if bibliography is not None:
            shutil.copyfile(bibliography, document.with_suffix(".bib"))
        try:
            registry, exams = load(root, [document])
        except DocumentError as error:
            return [str(error)]
        verified = verify(exams, registry, root, limit=DEFAULT_LIMIT, jobs=default_jobs())
        failed = [
            f"{check.where}: {check.ref} {check.status}: {check.latex}"
            for check in verified.checked.of(exams[0])
            if check.status in (Status.FAILED, Status.ERRATUM)
        ]
        if not failed:
            for made in sorted(scratch.iterdir()):
                made.replace(out / made.name)
        return failed
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
