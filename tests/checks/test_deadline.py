"""A check that cannot finish fails alone, and says why; the others still get verdicts."""

from __future__ import annotations

import json
import time
from pathlib import Path

from reentry_exams.cli import main

from ..conftest import ROOT

TOWER = """
## a. {#1a}

```{equation} (1)
:1: identity
V = 9^{9^{9^9}}
```

```{equation} (2)
:1: gliding/eom[1]
m\\frac{dV}{dt} = -D - mg\\sin(\\gamma)
```
"""


def test_an_equation_that_cannot_be_checked_in_time_fails_alone(write_doc, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    path = write_doc(TOWER)
    build = tmp_path / "build"
    started = time.monotonic()
    arguments = ["verify", "--quiet", "--no-cache", "--time-limit", "1", "-j", "2"]
    code = main([*arguments, "--root", str(ROOT), "--build-dir", str(build), str(path)])
    assert time.monotonic() - started < 60
    assert code == 1
    checks = json.loads((build / "test-exam" / "verification.json").read_text())["checks"]
    verdicts = {c["ref"]: (c["status"], c["detail"]) for c in checks if c["kind"] == "equation"}
    status, detail = verdicts["(1)"]
    assert status == "failed" and "could not finish" in detail
    assert verdicts["(2)"][0] == "verified"
