"""A line bound to no step: the step it states, searched among the derivations; of the
derivations its neighbours name first, since several may state one equation."""

from __future__ import annotations

import json
from pathlib import Path

from reentry_exams.cli.main import main

from ..conftest import ROOT

#: The equation of motion along the path is a given of the ballistic, gliding and skipping
#: derivations alike: which one a line is found in is the one its neighbours use.
BODY = """```{equation} (1)
:1: OTHER/eom[1]
m\\frac{dV}{dt} = -D - mg\\sin(\\gamma)
```

# 2 Another part {#2}

```{equation} (2)
:2: DERIVATION/eom[2]
m\\frac{dV}{dt} = -D - mg\\sin(\\gamma)
mV\\frac{d\\gamma}{dt} = L - mg\\cos(\\gamma)(1 - \\frac{V^2}{V_c^2})
```
"""


def _steps(write_doc, tmp_path: Path, derivation: str) -> dict[str, str]:  # type: ignore[no-untyped-def]
    other = "skipping" if derivation == "gliding" else "gliding"
    body = BODY.replace("DERIVATION", derivation).replace("OTHER", other)
    path = write_doc(body, name=f"{derivation}.md")
    build = tmp_path / "build"
    arguments = ["verify", "--quiet", "--no-cache", "--root", str(ROOT), "--build-dir", str(build)]
    assert main([*arguments, str(path)]) == 0
    checks = json.loads((build / path.stem / "verification.json").read_text("utf-8"))["checks"]
    return {c["id"]: c.get("step") for c in checks if c["kind"] == "equation"}


def test_a_line_is_found_in_the_derivation_its_neighbours_name(write_doc, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    """The document names the other derivation first, in another part: the line of (2)
    is found in the one its own part names."""
    assert _steps(write_doc, tmp_path, "gliding")["equation-2-1-1"] == "gliding/eom[1]"
    assert _steps(write_doc, tmp_path, "skipping")["equation-2-1-1"] == "skipping/eom[1]"
