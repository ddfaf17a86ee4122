from __future__ import annotations

from pathlib import Path

import pytest

from reentry_exams.registry import Registry, load_registry

ROOT = Path(__file__).resolve().parent.parent
EXAM = ROOT / "solutions" / "ae4870b-2013-04-18.md"


@pytest.fixture(scope="session")
def registry() -> Registry:
    return load_registry(ROOT)


@pytest.fixture(scope="session")
def real_build(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The real exam built once for the whole session (PDF included where TeX is installed):
    every test that reads the real exam's output reads this one."""
    from reentry_exams.cli import main

    build = tmp_path_factory.mktemp("real-build")
    status = main(
        ["build", "--quiet", "--no-cache", "--root", str(ROOT), "--build-dir", str(build)]
    )
    assert status != 2, "the build found a malformed document"
    assert (build / EXAM.stem / "index.html").is_file(), f"no exam page (exit status {status})"
    return build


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
