"""``serve`` under a hostile build folder and a hostile page: issue 24, breach 4 and the
server left behind.

The build folder may hold what a pull request committed (a link to /etc/passwd, a link
to /), and a page of another site may reach 127.0.0.1 under its own name (DNS
rebinding). The preview serves the build folder's own regular files, to this machine's
pages only, refuses a build folder that is not a build's, and its server dies with it.
"""

from __future__ import annotations

import argparse
import contextlib
import http.client
import os
import secrets
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from reentry_exams.cli.local_site import is_local
from reentry_exams.cli.serve import Preview
from reentry_exams.errors import OutputError
from reentry_exams.output.guard import refuse_foreign

from ..conftest import ROOT
from . import harness

PAGE = b"<!doctype html><title>exam</title>"


def _site(build: Path) -> None:
    """A build folder as a build leaves it, with what a pull request could add to it."""
    (build / "exam" / "figures").mkdir(parents=True)
    (build / ".lock").write_text("")
    (build / "index.html").write_bytes(PAGE)
    (build / "exam" / "index.html").write_bytes(PAGE)
    (build / "exam" / "figures" / "plot.svg").write_text("<svg/>")
    (build / ".cache").mkdir()
    (build / ".cache" / "checks-x.json").write_text("{}")
    (build / "exam" / "leak").symlink_to("/etc/passwd")
    (build / "exam" / "figures" / "leak.svg").symlink_to("/etc/passwd")
    (build / "root").symlink_to("/")
    (build / "exam" / "up").symlink_to("..")
    os.mkfifo(build / "exam" / "fifo")


@contextlib.contextmanager
def _served(build: Path) -> Iterator[int]:
    """The preview's server of ``build`` on a free port, on a thread; its port."""
    preview = Preview(argparse.Namespace(build_dir=build), ROOT, [])
    httpd = preview.server(0)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield httpd.server_address[1]
    finally:
        httpd.shutdown()
        httpd.server_close()


def _get(port: int, path: str, host: str | None = None, timeout: float = 30) -> tuple[int, bytes]:
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=timeout)
    try:
        connection.putrequest("GET", path, skip_host=True)
        if host is not None:
            connection.putheader("Host", host)
        connection.endheaders()
        response = connection.getresponse()
        return response.status, response.read()
    finally:
        connection.close()


@pytest.fixture
def site(tmp_path: Path) -> Iterator[int]:
    build = tmp_path / "build"
    _site(build)
    with _served(build) as port:
        yield port


@pytest.mark.parametrize(
    "path",
    [
        "/exam/leak",
        "/exam/figures/leak.svg",
        "/root/etc/passwd",
        "/root/",
        "/exam/up/exam/index.html",
        "/exam/fifo",
        "/.lock",
        "/.cache/checks-x.json",
        "/exam/../../../../etc/passwd",
        "/%2e%2e/%2e%2e/etc/passwd",
        "/exam/%00",
        "/exam/%ff",
    ],
)
def test_nothing_but_the_build_folders_own_files_is_served(site: int, path: str) -> None:
    status, body = _get(site, path, f"127.0.0.1:{site}")
    assert status == 404
    assert b"root:x:0:0" not in body


@pytest.mark.parametrize(
    ("path", "wanted"),
    [("/", PAGE), ("/index.html", PAGE), ("/exam/", PAGE), ("/exam/figures/plot.svg", b"<svg/>")],
)
def test_the_sites_own_files_are_served(site: int, path: str, wanted: bytes) -> None:
    assert _get(site, path, f"localhost:{site}") == (200, wanted)


def test_a_folder_without_its_slash_is_sent_to_it(site: int) -> None:
    connection = http.client.HTTPConnection("127.0.0.1", site, timeout=30)
    try:
        connection.request("GET", "/exam", headers={"Host": "127.0.0.1"})
        response = connection.getresponse()
        assert (response.status, response.getheader("Location")) == (301, "/exam/")
    finally:
        connection.close()


@pytest.mark.parametrize(
    "host", ["evil.example", "evil.example:8000", "127.0.0.1.evil.example", "localhost.", None]
)
def test_a_request_for_another_host_is_refused(site: int, host: str | None) -> None:
    status, body = _get(site, "/index.html", host)
    assert status == 421
    assert PAGE not in body


@pytest.mark.parametrize(
    ("host", "local"),
    [
        ("127.0.0.1", True),
        ("127.0.0.1:8000", True),
        ("LOCALHOST:80", True),
        ("[::1]:8000", True),
        ("[::1]", True),
        ("localhost:", False),
        ("localhost:80:80", False),
        ("127.0.0.2", False),
        ("", False),
    ],
)
def test_which_hosts_are_this_machines(host: str, local: bool) -> None:
    assert is_local(host) is local


def _serve(*arguments: str) -> subprocess.CompletedProcess[str]:
    """``serve`` run as a user runs it, which must end by itself: one that serves instead
    is stopped after a while, and so is a server it left."""
    token = secrets.token_hex(8)
    env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1", harness.MARKER: token}
    command = [sys.executable, "-m", "reentry_exams", "serve", "--no-pdf", "--root", str(ROOT)]
    try:
        return subprocess.run(
            [*command, *arguments], env=env, capture_output=True, text=True, timeout=120
        )
    except subprocess.TimeoutExpired:
        pytest.fail(f"serve {' '.join(arguments)} served instead of refusing")
    finally:
        _end_orphans(token)


def _end_orphans(token: str) -> None:
    """An orphan (its parent is init now) that carries this test's token is the test's,
    though the guard of tests/signals.py cannot see that it descends from it."""
    for left in harness.processes_of(token):
        subprocess.run(["kill", "-KILL", str(left)], check=False)


def test_the_filesystems_root_is_not_served() -> None:
    done = _serve("--port", "0", "--build-dir", "/")
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr == (
        f"reentry-exams: / holds the project {ROOT}: name a build folder of its own\n"
    )


def test_a_folder_that_is_not_a_builds_is_not_served(tmp_path: Path) -> None:
    (tmp_path / "private.txt").write_text("a note")
    done = _serve("--port", "0", "--build-dir", str(tmp_path))
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr == (
        f"reentry-exams: {tmp_path} is not a build folder: it holds files and no .lock of a "
        "build; name a new or empty folder, or one a build wrote\n"
    )


@pytest.mark.parametrize("port", ["-1", "99999", "65536"])
def test_a_port_out_of_range_is_refused(port: str) -> None:
    done = _serve("--port", port)
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr == (
        f"reentry-exams: --port {port} is not a port: 0 to 65535 (0: any free one)\n"
    )


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def _answers(port: int) -> bool:
    """Whether an HTTP server answers on ``port`` (a bound socket alone accepts connections
    before anything serves them: the preview binds before its first build)."""
    try:
        _get(port, "/", f"127.0.0.1:{port}", timeout=5)
    except OSError:
        return False
    return True


@pytest.mark.skipif(sys.platform != "linux", reason="PR_SET_PDEATHSIG is Linux's")
def test_the_server_dies_with_a_killed_preview(tmp_path: Path) -> None:
    # A malformed document: the first build fails at once and the server starts anyway.
    document = tmp_path / "broken.md"
    document.write_text("```{equashun}\n```\n")
    token, port = secrets.token_hex(8), _free_port()
    env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1", harness.MARKER: token}
    command = [sys.executable, "-m", "reentry_exams", "serve", "--no-pdf", "--port", str(port)]
    command += ["--root", str(ROOT), "--build-dir", str(tmp_path / "build"), str(document)]
    preview = subprocess.Popen(
        command, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
    )
    try:
        deadline = time.monotonic() + 120
        while not _answers(port) and preview.poll() is None and time.monotonic() < deadline:
            time.sleep(0.2)
        assert _answers(port), "the preview never served"
        preview.send_signal(signal.SIGKILL)
        preview.wait(30)
        deadline = time.monotonic() + 60
        while _answers(port) and time.monotonic() < deadline:
            time.sleep(0.2)
        assert not _answers(port), "the server still answers after its preview was killed"
        harness.assert_no_process_left(token, grace=30)
    finally:
        preview.kill()
        preview.wait(30)
        _end_orphans(token)


@pytest.mark.parametrize(
    "folder",
    [
        lambda project: project / "build",  # the project's own, whatever else it holds
        lambda project: project / "new",
        lambda project: project / "empty",
        lambda project: project / "built",  # one a build wrote: it holds the build's lock
    ],
    ids=["the-projects-own", "new", "empty", "a-builds"],
)
def test_a_build_folder_of_its_own_may_be_served(tmp_path: Path, folder) -> None:  # type: ignore[no-untyped-def]
    (tmp_path / "build" / "bdist.linux-x86_64").mkdir(parents=True)
    (tmp_path / "empty").mkdir()
    (tmp_path / "built").mkdir()
    (tmp_path / "built" / ".lock").write_text("")
    (tmp_path / "built" / "index.html").write_bytes(PAGE)
    refuse_foreign(folder(tmp_path), tmp_path)


def test_a_lock_that_is_a_link_does_not_make_a_build_folder(tmp_path: Path) -> None:
    (tmp_path / "home").mkdir()
    (tmp_path / "home" / "notes.txt").write_text("a note")
    (tmp_path / "home" / ".lock").symlink_to(tmp_path / "elsewhere")
    with pytest.raises(OutputError, match="symbolic link"):
        refuse_foreign(tmp_path / "home", tmp_path / "project")
