"""``verify --changed [REF]``: only the exams whose document, .bib or derivations changed.

Git says what changed between REF (by default the merge base with the main branch) and
the working tree, untracked files included. An exam is checked when its document or .bib
changed. A change under ``derivations/`` checks every exam: the modules' definitions and
sign assumptions are merged for every exam's identities and substitutions, and the
symbols name every exam's nomenclature, so no module is one exam's alone. Without git,
outside a repository or with an unknown REF, every exam is checked, and the reason is said.
The commit compared with is the :class:`Base` whose version of a document
:mod:`.base_verdicts` checks, and :func:`show` reads that version. A file's name is the
pull request's to choose: each one said is made visible (``notes\\n::x``).
"""

from __future__ import annotations

import re
import shutil
import subprocess
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from ..document.exam import Exam
from ..visible import visible

__all__ = ("Base", "repository_prefix", "select", "show")

_MAINS = ("origin/main", "main", "origin/master", "master")
_HASH = re.compile(r"[0-9a-f]{40}")


@dataclass(frozen=True, slots=True)
class Base:
    """The commit ``--changed`` compares with."""

    commit: str
    """Its full hash."""
    name: str
    """As a student reads it: the ref given (``main``; a full hash shortened to 10 digits),
    or for the merge base, the main branch's name."""


def _git(root: Path, *arguments: str) -> str | None:
    try:
        done = subprocess.run(
            ["git", "-C", str(root), *arguments], capture_output=True, text=True, timeout=60
        )
    except (OSError, subprocess.TimeoutExpired):
        return None
    return done.stdout if done.returncode == 0 else None


def _toplevel(root: Path) -> Path | None:
    if shutil.which("git") is None:
        return None
    top = _git(root, "rev-parse", "--show-toplevel")
    return Path(top.strip()) if top else None


def repository_prefix(root: Path) -> str:
    """Where ``root`` stands in its git repository (``course/``, or ``""`` at the top or
    outside one): what a CI platform's paths are relative to."""
    top = _toplevel(root)
    if top is None:
        return ""
    try:
        inside = root.resolve().relative_to(top.resolve()).as_posix()
    except ValueError:
        return ""
    return "" if inside == "." else f"{inside}/"


def _changed(root: Path, ref: str | None) -> tuple[set[Path], str, Base] | str:
    """The files changed since ``ref`` (absolute paths), what they were compared with, in
    a sentence and as a commit, or why git cannot say."""
    if shutil.which("git") is None:
        return "git is not installed"
    top = _toplevel(root)
    if top is None:
        return f"{root} is not in a git repository"
    if ref is None:
        found = next(((m, b) for m in _MAINS if (b := _git(root, "merge-base", "HEAD", m))), None)
        if found is None:
            return "no main or master branch to compare with (give --changed=REF)"
        main, commit = found[0], found[1].strip()
        against = f"the merge base with the main branch, {commit[:10]}"
        ref, name = commit, main
    else:
        commit = (_git(root, "rev-parse", "--verify", "--quiet", f"{ref}^{{commit}}") or "").strip()
        if not commit:
            return f"git knows no commit {ref!r}"
        against, name = ref, ref[:10] if _HASH.fullmatch(ref) else ref
    # -z: paths as they are (no quoting of non-ASCII names), from the repository's top.
    diff = _git(root, "diff", "-z", "--name-only", "--no-renames", "--no-relative", ref, "--")
    untracked = _git(top, "ls-files", "-z", "--others", "--exclude-standard")
    if diff is None or untracked is None:
        return "git diff failed"
    names = [*diff.split("\0"), *untracked.split("\0")]
    return {(top / n).resolve() for n in names if n}, against, Base(commit, name)


def show(root: Path, base: Base, path: Path) -> bytes | None:
    """The bytes of ``path`` (a file of ``root``'s repository) in ``base``, or None when it
    has no such file there (a new document) or git cannot say."""
    top = _toplevel(root)
    if top is None:
        return None
    try:
        inside = path.resolve().relative_to(top.resolve()).as_posix()
        done = subprocess.run(
            ["git", "-C", str(top), "show", f"{base.commit}:{inside}"],
            capture_output=True,
            timeout=60,
        )
    except (ValueError, OSError, subprocess.TimeoutExpired):
        return None
    return done.stdout if done.returncode == 0 else None


def select(
    root: Path, exams: Sequence[Exam], ref: str | None
) -> tuple[list[Exam], list[str], Base | None]:
    """The exams to check, what to say about the others, and the commit compared with
    (None when git cannot say: then every exam is checked)."""
    changed = _changed(root, ref)
    if isinstance(changed, str):
        return list(exams), [f"--changed: {changed}; checking every exam"], None
    files, against, base = changed
    folder = (root / "derivations").resolve()
    derivations = sorted(
        p.relative_to(folder).as_posix()
        for p in files
        if p.is_relative_to(folder) and "__pycache__" not in p.parts
    )
    if derivations:
        shown = ", ".join(f"derivations/{visible(name)}" for name in derivations[:3])
        more = f" and {len(derivations) - 3} more" if len(derivations) > 3 else ""
        return (
            list(exams),
            [
                f"--changed: {shown}{more} changed since {against}; derivations reach every "
                "exam, so every exam is checked"
            ],
            base,
        )
    chosen, said = [], []
    for exam in exams:
        own = [p for p in (exam.path, exam.path.with_suffix(".bib")) if p.resolve() in files]
        if own:
            why = ", ".join(visible(p.name) for p in own)
            said.append(f"checking {exam.id}: changed since {against}: {why}")
            chosen.append(exam)
        else:
            said.append(
                f"skipped {exam.id}: its document, .bib and derivations are unchanged "
                f"since {against}"
            )
    return chosen, said, base
