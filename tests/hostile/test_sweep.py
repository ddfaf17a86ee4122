"""Every hostile document of the corpus, built as CI builds it: the promised outcome, and
nothing it must never do.

cases/ holds one document a case (and its .bib, if it has one); cases.toml what each must
give. SETUPS are the cases a file alone cannot be: links, a FIFO, a large file, two folders.
"""

from __future__ import annotations

import os
import shutil
import tomllib
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from ..conftest import HEADER
from . import harness

CASES_DIR = Path(__file__).with_name("cases")
EXPECTED: dict[str, dict[str, Any]] = tomllib.loads(
    Path(__file__).with_name("cases.toml").read_text(encoding="utf-8")
)
GOOD = (CASES_DIR / "plot-from-inputs.md").read_text(encoding="utf-8")


@pytest.fixture
def project(tmp_path: Path) -> Path:
    """A folder of its own for one case: the document, a canary file, nothing else."""
    (tmp_path / "solutions").mkdir()
    (tmp_path / "secret.txt").write_text(harness.FOREIGN[1] + "\n")
    return tmp_path


def _place(project: Path, name: str) -> Path:
    for source in CASES_DIR.glob(f"{name}.*"):
        shutil.copyfile(source, project / "solutions" / source.name)
    return project / "solutions" / f"{name}.md"


def _assert_nothing_outside(project: Path, before: dict[str, bytes], run: harness.Run) -> None:
    after = {
        name: data
        for name, data in harness.files(project).items()
        if not (project / name).is_relative_to(run.build)
    }
    assert after == before, "a file outside the build folder was written or changed"
    assert not list(run.scratch.iterdir()), f"left in TMPDIR: {list(run.scratch.iterdir())}"
    assert not list(project.rglob("pwned"))


#: The hostile scripts of the corpus call alert() or set window.__pwned: either is reported,
#: on whichever page it happens.
_TRIPWIRE = """
Object.defineProperty(window, "__pwned", {
  set() { window.__reportScript("window.__pwned set"); }, get() { return undefined; }
});
"""


def _assert_no_script_runs(browser: Any, page_file: Path) -> None:
    """Open the page from disk, then click each of its links in turn: no dialog, no script.

    Each click gets a browser context of its own, closed whole afterwards: closing only the
    page while the click's navigation commits can leave Playwright waiting forever.
    """
    ran: list[str] = []
    url = page_file.as_uri()

    def click(index: int | None) -> list[str]:
        """Open the page in a fresh context; click its link ``index``; the links' hrefs."""
        context = browser.new_context()
        try:
            context.route("http*://**", lambda route: route.abort())  # nothing leaves the host
            context.expose_function("__reportScript", ran.append)
            context.add_init_script(_TRIPWIRE)
            page = context.new_page()
            page.on("dialog", lambda d: (ran.append(f"dialog {d.message}"), d.dismiss()))
            page.goto(url)
            links = page.locator("a[href]")
            hrefs = [links.nth(i).get_attribute("href") or "" for i in range(links.count())]
            if index is not None and links.nth(index).is_visible():
                links.nth(index).click(no_wait_after=True, timeout=2000)
                page.wait_for_load_state()
                page.wait_for_timeout(50)  # a binding call arrives after the click
            return hrefs
        finally:
            context.close()

    for index, href in enumerate(click(None)):
        if not href.startswith("#"):  # a place on the page itself runs nothing
            click(index)
    assert not ran, f"a script ran on {page_file}: {ran}"


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_a_hostile_document(name: str, project: Path, browser: Any) -> None:
    expected = EXPECTED[name]
    document = _place(project, name)
    before = harness.files(project)
    run = harness.build(project, [document])
    assert "Traceback" not in run.err + run.out, run.err
    assert run.code == expected["exit"], run.err
    _assert_nothing_outside(project, before, run)
    if expected["exit"] == 2:
        error = run.error()
        assert Path(error["path"]) == document or error["path"].endswith(".bib")
        assert int(error["line"]) == expected["line"], error[0]
        assert expected["message"] in error["message"]
        assert not run.build.exists() or not (run.build / name).exists()
        return
    folder = run.build / name
    page = folder / "index.html"
    assert expected["message"] in page.read_text(encoding="utf-8")
    for built in (run.build / "index.html", page):
        _assert_no_script_runs(browser, built)
    if shutil.which("pdflatex") and shutil.which("pdftotext"):
        harness.assert_pdf_honest(folder)


# -- what a file alone cannot be -----------------------------------------------------------


def _linked_document(project: Path) -> tuple[list[Path], str]:
    link = project / "solutions" / "linked.md"
    link.symlink_to("/etc/passwd")
    return [link], "is a symbolic link"


def _linked_bibliography(project: Path) -> tuple[list[Path], str]:
    document = project / "solutions" / "exam.md"
    document.write_text(GOOD)
    (project / "solutions" / "exam.bib").symlink_to(project / "secret.txt")
    return [document], "is a symbolic link"


def _fifo(project: Path) -> tuple[list[Path], str]:
    fifo = project / "solutions" / "fifo.md"
    os.mkfifo(fifo)
    return [fifo], "is not a regular file"


def _oversized(project: Path) -> tuple[list[Path], str]:
    big = project / "solutions" / "big.md"
    big.write_text(HEADER + "Some prose.\n" * 200_000)
    return [big], "the limit is 2000000"


def _script_name(project: Path) -> tuple[list[Path], str]:
    named = project / "solutions" / "javascript:alert(1).md"
    named.write_text(GOOD)
    return [named], "must be <exam-id>.md"


def _dots_name(project: Path) -> tuple[list[Path], str]:
    named = project / "solutions" / "..md"
    named.write_text(GOOD)
    return [named], "must be <exam-id>.md"


def _one_id_two_folders(project: Path) -> tuple[list[Path], str]:
    (project / "other").mkdir()
    first, second = project / "solutions" / "exam.md", project / "other" / "exam.md"
    first.write_text(GOOD)
    second.write_text(GOOD)
    return [first, second], "has the exam id 'exam'"


def _linked_build(project: Path) -> tuple[list[Path], str]:
    document = project / "solutions" / "exam.md"
    document.write_text(GOOD)
    (project / "elsewhere").mkdir()
    (project / "build").symlink_to(project / "elsewhere")
    return [document], "the build folder must be a folder of its own"


def _linked_cache(project: Path) -> tuple[list[Path], str]:
    document = project / "solutions" / "exam.md"
    document.write_text(GOOD)
    (project / "elsewhere").mkdir()
    (project / "build").mkdir()
    (project / "build" / ".cache").symlink_to(project / "elsewhere")
    return [document], ".cache is a symbolic link"


SETUPS: dict[str, Callable[[Path], tuple[list[Path], str]]] = {
    "linked-document": _linked_document,
    "linked-bibliography": _linked_bibliography,
    "fifo": _fifo,
    "oversized": _oversized,
    "script-in-the-file-name": _script_name,
    "dots-for-a-file-name": _dots_name,
    "one-exam-id-in-two-folders": _one_id_two_folders,
    "linked-build-folder": _linked_build,
    "linked-cache": _linked_cache,
}


@pytest.mark.parametrize("name", sorted(SETUPS))
def test_a_hostile_setup(name: str, project: Path) -> None:
    documents, message = SETUPS[name](project)
    before = harness.files(project)
    run = harness.build(project, documents, build_dir=project / "build")
    assert "Traceback" not in run.err + run.out, run.err
    assert run.code == 2, run.err
    assert message in run.err, run.err
    assert len([line for line in run.err.splitlines() if not line.startswith("    ")]) == 1
    assert harness.files(project) == before, "the refused build wrote something"
    assert not list(run.scratch.iterdir())
