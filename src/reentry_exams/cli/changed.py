"""``verify --changed [REF]``: only the exams whose document, .bib or derivations changed.

Git says what changed between REF (by default the merge base with the main branch) and
the working tree, untracked files included. An exam is checked when its document or .bib
changed, or a module of ``derivations/`` it rests on, or one such a module imports (read
from the modules' import statements, never by running them). Without git, outside a
repository or with an unknown REF, every exam is checked, and the reason is said.
"""

from __future__ import annotations

import ast
import shutil
import subprocess
from collections.abc import Sequence
from pathlib import Path

from ..derive.registry import Registry
from ..document.exam import Exam
from ..document.model import ClaimBlock, FigureBlock, NumberBlock, of_kind

__all__ = ("select",)

_MAINS = ("origin/main", "main", "origin/master", "master")


def _git(root: Path, *arguments: str) -> str | None:
    try:
        done = subprocess.run(
            ["git", "-C", str(root), *arguments], capture_output=True, text=True, timeout=60
        )
    except (OSError, subprocess.TimeoutExpired):
        return None
    return done.stdout if done.returncode == 0 else None


def _changed(root: Path, ref: str | None) -> tuple[set[Path], str] | str:
    """The files changed since ``ref`` (absolute paths) and what they were compared with,
    or why git cannot say."""
    if shutil.which("git") is None:
        return "git is not installed"
    top = _git(root, "rev-parse", "--show-toplevel")
    if top is None:
        return f"{root} is not in a git repository"
    if ref is None:
        base = next((b for m in _MAINS if (b := _git(root, "merge-base", "HEAD", m))), None)
        if base is None:
            return "no main or master branch to compare with (give --changed REF)"
        against = f"the merge base with the main branch, {base.strip()[:10]}"
        ref = base.strip()
    else:
        if _git(root, "rev-parse", "--verify", "--quiet", f"{ref}^{{commit}}") is None:
            return f"git knows no commit {ref!r}"
        against = ref
    diff = _git(root, "diff", "--name-only", "--no-renames", ref, "--")
    untracked = _git(root, "ls-files", "--others", "--exclude-standard", "--full-name")
    if diff is None or untracked is None:
        return "git diff failed"
    folder = Path(top.strip())
    names = [*diff.splitlines(), *untracked.splitlines()]
    return {(folder / name).resolve() for name in names if name}, against


def _imports(folder: Path) -> dict[str, set[str]]:
    """Per module of ``derivations/``, the modules of it that it imports."""
    found: dict[str, set[str]] = {}
    for path in sorted(folder.glob("*.py")):
        try:
            tree = ast.parse(path.read_text(encoding="utf-8"))
        except (OSError, SyntaxError, ValueError):
            found[path.stem] = set()
            continue
        names: set[str] = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                module = (node.module or "").removeprefix("derivations").lstrip(".")
                names |= {module} if module else {a.name for a in node.names}
            elif isinstance(node, ast.Import):
                names |= {a.name.removeprefix("derivations.") for a in node.names}
        found[path.stem] = {n.split(".")[0] for n in names}
    return found


def _rests_on(exam: Exam, registry: Registry, imports: dict[str, set[str]]) -> set[str]:
    """The modules of ``derivations/`` an exam's checks use, and all they import."""
    used = {registry.modules[d] for d in exam.derivations if d in registry.modules}
    for block in of_kind(exam.blocks, NumberBlock):
        if block.formula:
            used.add(block.formula.split(".")[0])
    for figure in of_kind(exam.blocks, FigureBlock):
        if figure.plot:
            used.add(figure.plot.split(".")[0])
    used |= {b.test.split(".")[0] for b in of_kind(exam.blocks, ClaimBlock) if b.test}
    todo = list(used)
    while todo:
        for imported in imports.get(todo.pop(), set()):
            if imported in imports and imported not in used:
                used.add(imported)
                todo.append(imported)
    return used


def select(
    root: Path, exams: Sequence[Exam], registry: Registry, ref: str | None
) -> tuple[list[Exam], list[str]]:
    """The exams to check, and what to say about the others."""
    changed = _changed(root, ref)
    if isinstance(changed, str):
        return list(exams), [f"--changed: {changed}; checking every exam"]
    files, against = changed
    folder = (root / "derivations").resolve()
    modules = {p.stem for p in files if p.parent == folder and p.suffix == ".py"}
    imports = _imports(folder)
    chosen, said = [], []
    for exam in exams:
        own = [p for p in (exam.path, exam.path.with_suffix(".bib")) if p.resolve() in files]
        rests = sorted(_rests_on(exam, registry, imports) & modules)
        if own or rests:
            why = ", ".join([*(p.name for p in own), *(f"derivations/{m}.py" for m in rests)])
            said.append(f"checking {exam.id}: changed since {against}: {why}")
            chosen.append(exam)
        else:
            said.append(
                f"skipped {exam.id}: its document, .bib and derivations are unchanged "
                f"since {against}"
            )
    return chosen, said
