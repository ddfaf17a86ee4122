"""docs/authoring.md, followed literally: its commands run and its files written, in order.

The guide's tutorial runs on a copy of the project (its derivations, no solutions): each
``sh`` block is a script whose exit status is 0, or the one its last line announces
(``# exits 1``); each block with ``file=PATH`` is written to that path. It must end in a
built example exam, and its files must be the ones in ``examples/tutorial/``.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from markdown_it import MarkdownIt

from .conftest import ROOT

GUIDE = ROOT / "docs" / "authoring.md"
EXAMPLE = ROOT / "examples" / "tutorial"
EXAM = "tutorial-2030-01-01"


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


def test_the_readme_links_the_guide() -> None:
    assert "docs/authoring.md" in (ROOT / "README.md").read_text(encoding="utf-8")
