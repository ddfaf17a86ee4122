"""docs/authoring.md, followed literally: its commands run and its files written, in order.

The guide's tutorial runs on a copy of the project (its derivations, no solutions): each
``sh`` block is a script whose exit status is 0, or the one its last line announces
(``# exits 1``); each block with ``file=PATH`` is written to that path. It must end in a
built example exam, and its files must be the ones in ``examples/tutorial/``. The example
is a project of its own (it builds as it stands, ``tests/test_examples.py``), so it also
holds what the course's clone gives the tutorial: a ``derivations`` package with the
symbols its exam uses, and nothing else.
"""

from __future__ import annotations

import ast
import importlib.util
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import sympy as sp
from markdown_it import MarkdownIt

from .conftest import ROOT

GUIDE = ROOT / "docs" / "authoring.md"
EXAMPLE = ROOT / "examples" / "tutorial"
EXAM = "tutorial-2030-01-01"
#: What the example holds beyond the tutorial's files, which the course's clone gives the
#: tutorial: what makes its folder a project (docs/authoring.md, "What a project holds").
PROJECT_FILES = {"derivations/__init__.py", "derivations/symbols.py"}


def _blocks() -> list[tuple[str, str]]:
    """(info string, content) of each fenced block of the guide, in order."""
    tokens = MarkdownIt("commonmark").parse(GUIDE.read_text(encoding="utf-8"))
    return [(t.info.strip(), t.content) for t in tokens if t.type == "fence"]


def _project(tmp_path: Path) -> Path:
    project = tmp_path / "course"
    shutil.copytree(
        ROOT / "derivations", project / "derivations", ignore=shutil.ignore_patterns("__pycache__")
    )
    return project


def test_the_tutorial_followed_literally_ends_in_a_built_exam(tmp_path: Path) -> None:
    project = _project(tmp_path)
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    ran = written = 0
    for info, content in _blocks():
        target = re.search(r"\bfile=(\S+)", info)
        if target is not None:
            path = project / target[1]
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(content, encoding="utf-8")
            written += 1
        elif info == "sh":
            announced = re.search(r"^# exits (\d+)\s*$", content, re.M)
            expected = int(announced[1]) if announced else 0
            done = subprocess.run(
                ["bash", "-c", content], cwd=project, env=env, capture_output=True, text=True
            )
            assert done.returncode == expected, f"$ {content}\n{done.stdout}\n{done.stderr}"
            ran += 1
    assert ran >= 4 and written == 2
    assert (project / "build" / EXAM / "index.html").is_file()


def test_the_tutorial_ends_with_the_files_of_the_example() -> None:
    files = {re.search(r"\bfile=(\S+)", info): content for info, content in _blocks()}
    shown = {m[1]: content for m, content in files.items() if m is not None}
    assert set(shown) == {"derivations/terminal.py", f"solutions/{EXAM}.md"}
    for relative, content in shown.items():
        assert (EXAMPLE / relative).read_text(encoding="utf-8") == content, relative
    held = {
        p.relative_to(EXAMPLE).as_posix()
        for p in EXAMPLE.rglob("*")
        if p.is_file() and not {"__pycache__", "build"} & set(p.relative_to(EXAMPLE).parts)
    }
    assert held == set(shown) | PROJECT_FILES


def _symbols(path: Path) -> dict[str, sp.Symbol]:
    """The ``SYMBOLS`` of a ``symbols.py``, loaded under a name of its own (both the
    course's and the example's are ``derivations.symbols`` where they are used)."""
    spec = importlib.util.spec_from_file_location(f"symbols_of_{path.parent.parent.name}", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return dict(module.SYMBOLS)


def _used() -> set[str]:
    """The symbols the example's exam uses: its nomenclature's names, and what its
    derivations import from ``derivations.symbols``."""
    document = (EXAMPLE / "solutions" / f"{EXAM}.md").read_text(encoding="utf-8")
    table = re.search(r"^```\{symbols\}\n(.*?)^```", document, re.M | re.S)
    assert table is not None
    names = {row.split("|")[1].strip() for row in table[1].splitlines() if row.strip()}
    for module in (EXAMPLE / "derivations").glob("*.py"):
        for node in ast.walk(ast.parse(module.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom) and node.module == "derivations.symbols":
                names |= {alias.name for alias in node.names}
    return names


def test_the_examples_symbols_are_the_courses_that_its_exam_uses() -> None:
    own = _symbols(EXAMPLE / "derivations" / "symbols.py")
    course = _symbols(ROOT / "derivations" / "symbols.py")
    assert set(own) == _used()
    for name, symbol in own.items():
        assert symbol.assumptions0 == course[name].assumptions0, name


def test_the_readme_links_the_guide() -> None:
    assert "docs/authoring.md" in (ROOT / "README.md").read_text(encoding="utf-8")
