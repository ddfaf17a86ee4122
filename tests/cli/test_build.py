"""`reentry-exams build` on small hand-made documents: what the report promises."""

from __future__ import annotations

import argparse
import atexit
import contextlib
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request
from collections.abc import Iterator
from pathlib import Path

import pytest

from reentry_exams.cli import main
from reentry_exams.cli.serve import Preview
from reentry_exams.render import pdf
from reentry_exams.render.escape import latex_escape
from reentry_exams.render.prose import prose_latex

from ..conftest import ROOT

GOOD = (
    "## a. {#1a}\n\nThe velocity law *of the skip*:\n\n"
    "```{equation} (1)\n:1: gliding/eom[1]\n"
    "m\\frac{dV}{dt} = -D - mg\\sin(\\gamma)\n```\n"
)


#: One cache of verdicts for the builds of this module, which test what is built, not what
#: is checked: a derivation's steps are checked once, not once a test.
CACHE = Path(tempfile.mkdtemp(prefix="reentry-exams-test-cache-"))
atexit.register(shutil.rmtree, CACHE, ignore_errors=True)


def _build(path: Path, build: Path, *extra: str) -> int:
    arguments = ["build", "--root", str(ROOT), "--build-dir", str(build), "--no-pdf", "-j", "1"]
    return main([*arguments, "--cache-dir", str(CACHE), *extra, str(path)])


def _files(folder: Path) -> dict[str, bytes]:
    return {
        p.relative_to(folder).as_posix(): p.read_bytes() for p in folder.rglob("*") if p.is_file()
    }


def test_a_good_document_builds_its_page_and_report(write_doc, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    build = tmp_path / "build"
    assert _build(write_doc(GOOD), build) == 0
    page = (build / "test-exam" / "index.html").read_text()
    assert 'id="part-1a"' in page and 'id="eq-1"' in page
    assert "<math" in page and "\\frac" not in page.split("<main ")[1].split('id="derivations"')[0]
    assert (build / "index.html").is_file() and (build / "test-exam" / "report.tex").is_file()
    assert "\\begin{equation*}" in (build / "test-exam" / "report.tex").read_text()


def test_untranslated_tex_is_refused_and_the_old_build_stays(
    write_doc, tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    build = tmp_path / "build"
    path = write_doc(GOOD)
    assert _build(path, build) == 0
    before = _files(build / "test-exam")
    from ..conftest import HEADER

    line = HEADER.count("\n") + GOOD.count("\n") + 2  # the line after the blank one
    path = write_doc(GOOD + "\nThe rate is $\\foo{V}$ here.\n")
    assert _build(path, build) == 2
    error = capsys.readouterr().err
    assert f"{path}:{line}: " in error
    assert "\\foo" in error and "untranslated" in error
    assert _files(build / "test-exam") == before


def test_the_error_names_the_line_of_the_math(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    from ..conftest import HEADER

    body = GOOD + "\nfirst line\nsecond line with $\\foo$\n"
    path = write_doc(body)
    assert _build(path, tmp_path / "build") == 2
    line = HEADER.count("\n") + body.count("\n")
    assert (
        f"{path}:{line}: $\\foo$: uses \\foo, which is not among the commands"
        in capsys.readouterr().err
    )


def test_prose_cannot_inject_markup(write_doc, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    hostile = (
        GOOD + "\n<script>alert(1)</script> and [x](javascript:alert(1)) "
        "and <img src=x onerror=alert(1)>\n"
    )
    build = tmp_path / "build"
    assert _build(write_doc(hostile), build) == 0
    page = (build / "test-exam" / "index.html").read_text()
    # the scripts are the engine's print.js and study.js, the same files for every exam
    assert re.findall(r"<script\b[^>]*>", page) == [
        '<script src="print.js" defer>',
        '<script src="study.js" defer>',
    ]
    assert "javascript:" not in page.replace("[x](javascript:", "")
    assert "&lt;script&gt;" in page and "<img src=x" not in page


def test_tex_specials_in_prose_are_escaped() -> None:
    assert latex_escape("50% & $5 #1 a_b {c} ~ ^ \\") == (
        r"50\% \& \$5 \#1 a\_b \{c\} \textasciitilde{} \textasciicircum{} \textbackslash{}"
    )
    # math stays TeX, the text around it is escaped
    assert prose_latex("cost: 5% of $\\frac{a}{b}$ & more", inline=True) == (
        r"cost: 5\% of $\frac{a}{b}$ \& more"
    )


def test_failed_checks_are_shown_and_exit_1(write_doc, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    wrong = GOOD.replace("-D - mg", "-D + mg")
    build = tmp_path / "build"
    assert _build(write_doc(wrong), build) == 1
    page = (build / "test-exam" / "index.html").read_text()
    errata = page.split('id="errata"')[1].split("</section>")[0]
    assert 'href="#eq-1-line-1"' in errata and "failed" in errata  # lands on the line
    assert 'id="eq-1-line-1"' in page and 'id="check-equation-1-1-1"' in page


def test_without_tex_the_pdf_is_skipped_with_the_way_to_install_it(
    write_doc,
    tmp_path: Path,
    monkeypatch,
    capsys,  # type: ignore[no-untyped-def]
) -> None:
    monkeypatch.setattr(pdf.shutil, "which", lambda name: None)
    path = write_doc(GOOD)
    code = main(["build", "--root", str(ROOT), "--build-dir", str(tmp_path), "-j", "1", str(path)])
    out = capsys.readouterr().out
    assert code == 0
    assert "PDF skipped" in out and "texlive-latex-recommended" in out and "pdflatex" in out
    assert not (tmp_path / "test-exam" / "report.pdf").exists()


def test_serve_rebuilds_and_keeps_the_last_good_build(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path = write_doc(GOOD)
    args = argparse.Namespace(
        build_dir=tmp_path / "build",
        cache_dir=CACHE,  # it is about serving, not about checking
        time_limit=20.0,
        jobs=1,
        no_pdf=True,
        quiet=True,
    )
    preview = Preview(args, ROOT, [path])
    assert preview.rebuild() == 0
    httpd = preview.server(0)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    url = f"http://127.0.0.1:{httpd.server_address[1]}/test-exam/index.html"
    try:
        good = urllib.request.urlopen(url).read()
        assert b'id="eq-1"' in good
        path.write_text(path.read_text() + "\n```{equashun}\n```\n")
        assert preview.rebuild() is None
        err = capsys.readouterr().err
        assert "unknown directive {equashun}" in err and "still serving the last good build" in err
        assert urllib.request.urlopen(url).read() == good
    finally:
        httpd.shutdown()


@contextlib.contextmanager
def _watching(preview: Preview) -> Iterator[threading.Event]:
    """``preview`` watching on a thread of its own; the event is set at each rebuild."""
    rebuilt = threading.Event()
    preview.rebuild = lambda: rebuilt.set()  # type: ignore[method-assign]
    stop = threading.Event()
    watcher = threading.Thread(target=preview.watch, args=(stop,), daemon=True)
    watcher.start()
    try:
        yield rebuilt
    finally:
        stop.set()
        watcher.join(5)


def test_serve_watches_the_documents(write_doc, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    path = write_doc(GOOD)
    args = argparse.Namespace(
        build_dir=tmp_path / "build", time_limit=20.0, jobs=1, no_pdf=True, quiet=True
    )
    preview = Preview(args, ROOT, [path])
    preview.root = path.parent  # watch the temporary folder, not the project's
    (path.parent / "solutions").mkdir()
    with _watching(preview) as rebuilt:
        for _ in range(50):
            (path.parent / "solutions" / "x.md").write_text("changed")
            if rebuilt.wait(0.2):
                break
        assert rebuilt.is_set()


@pytest.mark.parametrize("option", ["--help"])
def test_help_names_every_command(option: str, capsys) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(SystemExit):
        main([option])
    out = capsys.readouterr().out
    assert all(command in out for command in ("verify", "build", "serve"))


def test_a_correction_that_is_not_clean_tex_is_refused(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    from ..conftest import HEADER

    wrong = GOOD.replace("-D - mg", "-D + mg").replace(
        ":1: gliding/eom[1]\n",
        ":1: gliding/eom[1]\n"
        ":correct-1-1: \\input{secret} m\\frac{dV}{dt} = -D - mg\\sin(\\gamma)\n"
        ":erratum-1-1: the sign\n",
    )
    path = write_doc(wrong)
    assert _build(path, tmp_path / "build") == 2
    line = (
        HEADER.count("\n") + wrong.splitlines().index("m\\frac{dV}{dt} = -D + mg\\sin(\\gamma)") + 1
    )
    assert f":{line}: " in capsys.readouterr().err


def test_serve_on_a_busy_port_says_so(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    import socket

    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        port = busy.getsockname()[1]
        code = main(
            ["serve", "--port", str(port), "--root", str(ROOT), "--build-dir", str(tmp_path)]
        )
    assert code == 2
    assert f"cannot serve on 127.0.0.1:{port}" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("math", "refusal"),
    [
        ("x^^5cinput{secret}", "'^^' means something else to TeX"),  # ^^5c is a backslash to TeX
        ("a % b", "'%' means something else to TeX"),
        ("\\style{position:fixed;inset:0}{x}", "uses \\style, which is not among the commands"),
    ],
)
def test_math_that_tex_or_the_page_would_read_otherwise_is_refused(
    write_doc,
    tmp_path: Path,
    capsys,
    math: str,
    refusal: str,  # type: ignore[no-untyped-def]
) -> None:
    assert _build(write_doc(GOOD + f"\nSee ${math}$.\n"), tmp_path / "build") == 2
    assert refusal in capsys.readouterr().err


@pytest.mark.skipif(not pdf.tex_available(), reason="needs pdflatex")
def test_tex_cannot_touch_the_site(write_doc, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    # A code block that tries to close the verbatim and write over the page.
    hostile = (
        GOOD + "\n```\n\\end{verbatim}\\immediate\\openout15=index.html"
        "\\immediate\\write15{pwned}\\immediate\\closeout15\n```\n"
    )
    build = tmp_path / "build"
    main(
        [
            "build",
            "--root",
            str(ROOT),
            "--build-dir",
            str(build),
            "-j",
            "1",
            str(write_doc(hostile)),
        ]
    )
    page = (build / "test-exam" / "index.html").read_text()
    assert page.startswith("<!DOCTYPE html>") and "pwned" not in page.split("<main ")[0]
    assert (build / "test-exam" / "report.pdf").is_file()
    # nothing TeX wrote came back: only the PDF
    assert sorted(p.name for p in (build / "test-exam").iterdir()) == [
        "index.html",
        "print.js",
        "report.pdf",
        "report.tex",
        "study.js",
        "style.css",
        "verification.json",
    ]


def test_verify_leaves_the_report_in_place(write_doc, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    path, build = write_doc(GOOD), tmp_path / "build"
    assert _build(path, build) == 0
    page = (build / "test-exam" / "index.html").read_bytes()
    assert (
        main(["verify", "--quiet", "--root", str(ROOT), "--build-dir", str(build), str(path)]) == 0
    )
    assert (build / "test-exam" / "index.html").read_bytes() == page
    assert (build / "test-exam" / "verification.json").is_file()


def test_serve_survives_a_half_edited_derivation(
    write_doc, tmp_path: Path, monkeypatch, capsys
) -> None:  # type: ignore[no-untyped-def]
    from reentry_exams.cli import serve

    def broken(*args: object) -> int:
        raise NameError("name 'gamm' is not defined")

    monkeypatch.setattr(serve, "run_build", broken)
    args = argparse.Namespace(build_dir=tmp_path, time_limit=20.0, jobs=1, no_pdf=True, quiet=True)
    assert Preview(args, ROOT, [write_doc(GOOD)]).rebuild() is None
    err = capsys.readouterr().err
    assert "NameError while building: name 'gamm' is not defined" in err
    assert "still serving the last good build" in err


def test_the_index_lists_the_exams_with_failures_first_each_with_its_counts_and_bar(
    write_doc, tmp_path: Path
) -> None:  # type: ignore[no-untyped-def]
    good = write_doc(GOOD, "a-good.md")
    wrong = write_doc(GOOD.replace("-D - mg", "-D + mg"), "b-wrong.md")
    build = tmp_path / "build"
    arguments = ["build", "--root", str(ROOT), "--build-dir", str(build), "--no-pdf", "-j", "1"]
    assert main([*arguments, "--cache-dir", str(CACHE), str(good), str(wrong)]) == 1
    index = (build / "index.html").read_text()
    assert index.index('href="b-wrong/index.html"') < index.index('href="a-good/index.html"')
    failing = index.split('href="b-wrong/index.html"')[1].split("</li>")[0]
    assert '<span class="count failed">1 failed</span>' in failing
    assert re.search(r'<rect class="failed" x="\d+" y="0" width="1" height="1"/>', failing)
    passing = index.split('href="a-good/index.html"')[1].split("</li>")[0]
    assert '<span class="count verified">' in passing and "failed" not in passing


def test_serve_watches_a_document_outside_the_project_but_not_its_build(
    write_doc, tmp_path: Path
) -> None:  # type: ignore[no-untyped-def]
    path = write_doc(GOOD)  # in a temporary folder, not under ROOT/solutions
    build = path.parent / "build"  # a build folder inside the document's folder
    build.mkdir()
    args = argparse.Namespace(build_dir=build, time_limit=20.0, jobs=1, no_pdf=True, quiet=True)
    preview = Preview(args, ROOT, [path])
    with _watching(preview) as rebuilt:
        for _ in range(10):  # writes to the build folder are the build's own: no rebuild
            (build / "index.html").write_text("written by a build")
            assert not rebuilt.wait(0.1)
        for _ in range(50):
            path.write_text(path.read_text() + "\n")
            if rebuilt.wait(0.2):
                break
        assert rebuilt.is_set()


def test_a_terminated_serve_stops_its_server(write_doc, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    command = [sys.executable, "-m", "reentry_exams", "serve", "--no-pdf", "--port", str(port)]
    command += ["--root", str(ROOT), "--build-dir", str(tmp_path / "build"), "-j", "1"]
    command += ["--cache-dir", str(CACHE)]  # it is about the process, not about checking
    server = subprocess.Popen([*command, str(write_doc(GOOD))], stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}/"
    try:
        for _ in range(600):
            try:
                urllib.request.urlopen(url, timeout=1).close()
                break
            except OSError:
                time.sleep(0.1)
        server.terminate()  # SIGTERM, as a task runner stops it
        server.wait(30)
        time.sleep(0.5)
        with pytest.raises(OSError):  # nothing left holding the port
            urllib.request.urlopen(url, timeout=1)
    finally:
        server.kill()


def test_a_tex_error_of_the_pdf_names_the_document_line(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    # x__1 passes the math gate and MathML, but TeX stops at it ("Double subscript").
    if not pdf.tex_available():
        pytest.skip("no pdflatex here")
    path = write_doc(GOOD + "\nA subscript written twice, $x__1$, in the prose.\n")
    line = path.read_text().splitlines().index("A subscript written twice, $x__1$, in the prose.")
    build = tmp_path / "build"
    arguments = ["build", "--root", str(ROOT), "--build-dir", str(build), "-j", "1"]
    assert main([*arguments, "--cache-dir", str(CACHE), str(path)]) == 1
    out = capsys.readouterr().out
    said = next(o for o in out.splitlines() if "PDF failed" in o)
    assert said.startswith(f"{path}:{line + 1}: PDF failed: ")
    assert re.search(r"\(report\.tex:\d+\)$", said)
    assert "    A subscript written twice, $x__1$, in the prose." in out


def test_a_renamed_figure_is_drawn_under_its_new_name_from_the_cache(
    write_doc, tmp_path: Path
) -> None:  # type: ignore[no-untyped-def]
    figure = (
        "```{{figure}} {name}\n:plot: figures.parachute_radius\n"
        ":with: K=K, V_1=V_E, V_2=V_E, V_3=V_E\n```\n"
    )
    build, cache = tmp_path / "build", tmp_path / "cache"
    arguments = ["build", "--root", str(ROOT), "--build-dir", str(build), "--no-pdf", "-j", "1"]
    path = write_doc(GOOD + figure.format(name="radius"))
    assert main([*arguments, "--cache-dir", str(cache), str(path)]) == 0
    write_doc(GOOD + figure.format(name="radius-plot"))  # same plot, same values
    assert main([*arguments, "--cache-dir", str(cache), str(path)]) == 0
    page = (build / "test-exam" / "index.html").read_text()
    assert 'id="figure-radius-plot"' in page and "figures/radius-plot.svg" in page


def test_a_build_without_the_pdf_draws_no_pdf_figure(write_doc, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    """The PDF figures are for report.pdf: a build that compiles none draws none (half of a
    figure's cost), and a later build with the PDF draws them, from the same cache."""
    figure = (
        "```{figure} radius\n:plot: figures.parachute_radius\n"
        ":with: K=K, V_1=V_E, V_2=V_E, V_3=V_E\n```\n"
    )
    path, build, cache = write_doc(GOOD + figure), tmp_path / "build", tmp_path / "cache"
    arguments = ["build", "--root", str(ROOT), "--build-dir", str(build), "-j", "1"]
    assert main([*arguments, "--no-pdf", "--cache-dir", str(cache), str(path)]) == 0
    folder = build / "test-exam"
    assert (folder / "figures" / "radius.svg").is_file()
    assert not (folder / "figures" / "radius.pdf").exists()
    assert (folder / "report.tex").is_file()
    if not pdf.tex_available():
        pytest.skip("no pdflatex here: the PDF figure is drawn only for report.pdf")
    assert main([*arguments, "--cache-dir", str(cache), str(path)]) == 0
    assert (folder / "figures" / "radius.pdf").read_bytes().startswith(b"%PDF")
    assert (folder / "report.pdf").is_file()
    # Drawn in both formats, the figure serves a build that needs only the SVG.
    capsys.readouterr()
    again = ["build", "--root", str(ROOT), "--build-dir", str(tmp_path / "again"), "-j", "1"]
    assert main([*again, "--no-pdf", "--cache-dir", str(cache), str(path)]) == 0
    assert "drawing" not in capsys.readouterr().err
    assert not (tmp_path / "again" / "test-exam" / "figures" / "radius.pdf").exists()


def test_the_default_of_jobs_comes_from_the_environment(monkeypatch, capsys) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.setenv("REENTRY_EXAMS_JOBS", "3")
    with pytest.raises(SystemExit):
        main(["verify", "--help"])
    assert "(default 3: $REENTRY_EXAMS_JOBS" in " ".join(capsys.readouterr().out.split())
    monkeypatch.setenv("REENTRY_EXAMS_JOBS", "many")
    with pytest.raises(SystemExit) as exited:
        main(["verify", "--root", str(ROOT)])
    assert exited.value.code == 2
    assert "REENTRY_EXAMS_JOBS='many' is not a number of processes" in capsys.readouterr().err
