from __future__ import annotations

import os
import shutil
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from reentry_exams.defaults import JOBS
from reentry_exams.derive.registry import Registry, load_registry

from . import chromium, signals
from .shared_build import SharedBuild

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "benchmarks"))
from exams import projects  # noqa: E402  (benchmarks/exams.py: every exam and its project)

ROOT = Path(__file__).resolve().parent.parent
EXAM = ROOT / "solutions" / "ae4870b-2013-04-18.md"


@pytest.fixture(scope="session")
def browser() -> Iterator[Any]:
    """Debian's chromium, launched once for the session's browser tests (each opens its
    own context, so that no page sees another's state)."""
    yield from chromium.launched()


@pytest.fixture(scope="session")
def registry() -> Registry:
    return load_registry(ROOT)


#: The session's runs on the real exam, by the fixture that reads them.
BUILDS = {"real_build": SharedBuild("real_build", ())}
#: Each example built in a copy of its own folder, from inside it (``example_builds``).
EXAMPLE_BUILDS = {
    root.relative_to(ROOT).as_posix(): SharedBuild(
        f"example-{root.name}", ("--no-pdf",), project=root
    )
    for root in projects()[1:]
}


def pytest_configure(config: pytest.Config) -> None:
    signals.guard()
    # pytest-xdist runs a worker a core already: a command the tests start checks on one
    # process, not on one a core beside them, whose SymPy would warm up twice for nothing.
    # The tests of parallel checking say -j 2.
    os.environ.setdefault(JOBS, "1")


#: The modules with the most test-seconds, each run whole on one worker (``--dist
#: loadscope`` shares a module's fixtures): they start first, longest first, so that the
#: many short modules after them even out the workers' ends, instead of one worker running a
#: slow module alone at the end. The first ones do not wait for the session's build of the
#: real exam, which runs beside them. A module not listed keeps its place, after these.
SLOW_FIRST = (
    # Not waiting for the session's build.
    "cli/test_build.py",
    "derive/test_derivations.py",
    "test_authoring.py",
    "test_example_mistakes.py",
    "test_mutation.py",
    # Reading the session's build, or a copy of its cache.
    "render/test_layout.py",
    "render/test_study.py",
    "checks/test_cache.py",
    "cli/test_variant.py",
    "cli/test_pre_commit.py",
    "variant/test_variant.py",
    "render/test_browser.py",
    "dynamics/test_model.py",
    "document/test_reader.py",
    "cli/test_changed.py",
    "checks/test_deadline.py",
    "checks/test_pool.py",
    "cli/test_init_ci.py",
    "render/test_validators.py",
    "cli/test_changed_base.py",
    "checks/test_plan.py",
    "derive/test_reasons.py",
    "render/test_calculators.py",
    "render/test_pdf.py",
    "output/test_formats.py",
    "report/test_figures.py",
    "latex/test_parser.py",
)


def _slow_first(items: list[pytest.Item]) -> None:
    """``items`` with the modules of :data:`SLOW_FIRST` first, in its order; each module's
    tests keep their order, and so does everything else (a stable sort)."""
    rank = {name: place for place, name in enumerate(SLOW_FIRST)}

    def place(item: pytest.Item) -> int:
        try:
            module = item.path.relative_to(ROOT / "tests").as_posix()
        except ValueError:
            return len(SLOW_FIRST)
        return rank.get(module, len(SLOW_FIRST))

    items.sort(key=place)


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    _slow_first(items)
    wanted = {name for item in items for name in getattr(item, "fixturenames", ())}
    for name, build in BUILDS.items():
        build.place(config)
        if name in wanted:
            build.start()
    for build in EXAMPLE_BUILDS.values():
        build.place(config)
        if "example_builds" in wanted:
            build.start()


def _session_build(config: pytest.Config) -> SharedBuild:
    build = BUILDS["real_build"]
    if build.home == Path():  # collected without the hook (a plugin ran the test directly)
        build.place(config)
    build.wait()
    return build


@pytest.fixture(scope="session")
def real_build(pytestconfig: pytest.Config) -> Path:
    """The real exam built once for the whole session, cold (PDF included where TeX is
    installed): every test that reads the real exam's output reads this one."""
    return _session_build(pytestconfig).folder


@pytest.fixture(scope="session")
def example_builds(pytestconfig: pytest.Config) -> dict[str, SharedBuild]:
    """Every example (``examples/tutorial``: its build) built once for the session, in a
    copy of its folder, with ``reentry-exams build --no-pdf`` run inside it."""
    for build in EXAMPLE_BUILDS.values():
        if build.home == Path():
            build.place(pytestconfig)
        build.wait()
    return EXAMPLE_BUILDS


#: The kinds of cache entry a warm cache holds (not the records of the last run).
CACHED = ("checks-*.json", "figure-*.json", "simulation-*.json", "mathml-*.json")


@pytest.fixture(scope="session")
def warm_cache(pytestconfig: pytest.Config, tmp_path_factory: pytest.TempPathFactory):  # type: ignore[no-untyped-def]
    """``fill(folder)``: a private copy of the cache the session's build of the real exam
    filled, put into ``folder`` (a new one by default), for a test about what a command
    does with the real exam rather than about checking it cold. Its entries name no
    folder, so a copy of the exam anywhere reads them."""

    def fill(folder: Path | None = None) -> Path:
        source = _session_build(pytestconfig).cache
        target = folder or tmp_path_factory.mktemp("warm-cache")
        target.mkdir(parents=True, exist_ok=True)
        for pattern in CACHED:
            for entry in source.glob(pattern):
                shutil.copyfile(entry, target / entry.name)
        return target

    return fill


HEADER = """```{exam}
:course: AE4870B Re-Entry Systems
:date: 2013-04-18
```

```{symbols}
m | m | kg | - | mass
g | g | m/s^2 | - | gravity
V | V | m/s | t | velocity
V_E | V_E | m/s | - | entry velocity
L | L | N | t | lift
D | D | N | t | drag
\\gamma | gamma | rad | t | flight-path angle
\\gamma_E | gamma_E | rad | - | entry flight-path angle
t | t | s | var | time
h | h | m | t | altitude
r | r | m | t | radius
V_c | V_c | m/s | - | circular velocity
R_p | R_p | m | - | parachute radius
```

```{inputs}
V_E | 8000 m/s | exact | exam data
gamma_E | -15 deg | exact | exam data
gamma_E_rad | -0.262 rad | rounded(-15 deg) | the solution's rounding
LD | 1 | exact | exam data
K | 45.16 m^2/s | exact | from the document
```

# 1 Test {#1}

"""


@pytest.fixture
def write_doc(tmp_path: Path):  # type: ignore[no-untyped-def]
    """Write a small hand-made document beside the project's derivations."""

    def write(body: str, name: str = "test-exam.md") -> Path:
        path = tmp_path / name
        path.write_text(HEADER + body, encoding="utf-8")
        return path

    return write


#: A paragraph of two lines and the blank line after it: what :func:`inserted_above` inserts.
ABOVE = "A paragraph written above the first part,\nover two lines.\n\n"


def inserted_above(text: str) -> str:
    """A document's ``text`` with :data:`ABOVE` inserted after its header blocks, right above
    its first heading: every block below moves three lines down, and says what it said."""
    at = text.index("\n# ") + 1
    return text[:at] + ABOVE + text[at:]
