"""The mutation benchmark in small: one planted mistake of each class, on a hand-made
document, each caught. (``make mutants`` runs the whole benchmark on the real exam.)"""

from __future__ import annotations

import sys

import pytest

from reentry_exams.document import read_document

from .conftest import HEADER, ROOT

sys.path.insert(0, str(ROOT / "benchmarks"))
import mutation  # noqa: E402

BODY = """```{equation} (1)
:1: gliding/eom[1]
m\\frac{dV}{dt} = -D - mg\\sin(\\gamma)
```

The lowest point of the skip: $V = 6157m/s${=@v-low},
where $\\frac{dh}{dt} = V\\sin\\gamma${=gliding/eom[3]}.

```{number} 6157m/s
:id: v-low
:formula: skipping.velocity
:with: V_E=V_E, gamma=0 rad, gamma_E=gamma_E_rad, LD=LD
```

```{claim} 1a
:answer: False
:test: ballistic.flight_path_angle_changes
:statement: STATEMENT
(dgamma/dt = 0 for ballistic flight)
```
""".replace(
    "STATEMENT",
    "in ballistic flight the flight-path angle changes along the trajectory "
    "($d\\gamma/dt \\neq 0$)",
)


@pytest.fixture(scope="module")
def planted(registry, tmp_path_factory):  # type: ignore[no-untyped-def]
    root = tmp_path_factory.mktemp("mutants")
    path = root / "solutions" / "small.md"
    path.parent.mkdir()
    text = HEADER + BODY
    path.write_text(text, encoding="utf-8")
    base = mutation.baseline(registry, root, path)
    chosen = mutation.mutants(read_document(path, registry), text, per_class=1)
    outcomes = [mutation.judge(m, base, root / f"m{i}") for i, m in enumerate(chosen)]
    return base, outcomes


def test_the_document_itself_verifies(planted) -> None:  # type: ignore[no-untyped-def]
    base, _ = planted
    assert base.checks and all(c.status in ("verified", "input") for c in base.checks)


def test_every_class_is_planted(planted) -> None:  # type: ignore[no-untyped-def]
    _, outcomes = planted
    assert {o.mutant.kind for o in outcomes} == set(mutation.CLASSES)


def test_every_planted_mistake_is_caught(planted) -> None:  # type: ignore[no-untyped-def]
    _, outcomes = planted
    missed = [
        f"{o.mutant.kind}: {o.mutant.description}: {o.result}, {o.reason}"
        for o in outcomes
        if o.result != "caught"
    ]
    assert not missed, "\n".join(missed)
