"""The mutation benchmark in small: mistakes of every class planted in a hand-made document
(and its derivations), checked as the benchmark checks them, each with the outcome its
class should have. (``make mutants`` runs the whole benchmark on the real exam.)"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from reentry_exams.document import read_document

from .conftest import HEADER, ROOT

sys.path.insert(0, str(ROOT / "benchmarks"))
import mutation  # noqa: E402
from mutation.judge import Checked  # noqa: E402

BODY = """```{equation} (1)
:1: gliding/eom[1]
:2: gliding/eom[2]
m\\frac{dV}{dt} = -D - mg\\sin(\\gamma)
mV\\frac{d\\gamma}{dt} = L - mg\\cos(\\gamma)(1 - \\frac{V^2}{V_c^2})
```

```{equation} (2)
:1: skipping/velocity-law
V = V_E \\cdot \\exp\\left(-\\frac{(\\gamma - \\gamma_E)}{\\frac{L}{D}}\\right)
```

The lowest point of the skip: $V = 6157m/s${=@v-low},
where $\\frac{dh}{dt} = V\\sin\\gamma${=gliding/eom[3]}.

```{number} 6157m/s
:id: v-low
:formula: skipping.velocity
:with: V_E=V_E, gamma=0 rad, gamma_E=gamma_E_rad, LD=LD
```

A slip of the pen gave 6175m/s.

```{number} 6175m/s
:id: v-slip
:formula: skipping.velocity
:with: V_E=V_E, gamma=0 rad, gamma_E=gamma_E_rad, LD=LD
:erratum: Two digits are swapped.
:changes: 6175 → 6156
```

The parachute's constant is 45.16m^2/s.

```{number} 45.16m^2/s
:id: k
:input: K
```

```{missing}
The figure of the cases is lost.
```

```{claim} 1a
:answer: False
:test: ballistic.flight_path_angle_changes
:statement: STATEMENT
($\\frac{d\\gamma}{dt} = 0${=unchecked the claim tests it} for ballistic flight)
```
""".replace(
    "STATEMENT",
    "in ballistic flight the flight-path angle changes along the trajectory "
    "($d\\gamma/dt \\neq 0$)",
)

#: The small document: an input's provenance, which no check reads, quotes a number (the
#: unread class's survivor).
SMALL = (
    HEADER.replace(
        "K | 45.16 m^2/s | exact | from the document",
        "K | 45.16 m^2/s | exact | from the document, eq. (18) at 45.16",
    )
    + BODY
)
assert SMALL != HEADER + BODY

#: What each class's planted mistakes should come to, by a word of their description.
EXPECTED = {
    "sign": [("", "caught")],
    "symbol": [("", "caught")],
    "form": [("", "caught")],
    "answer": [("", "caught")],
    "input": [("", "caught")],
    "truth": [("", "caught")],
    "relation": [("", "caught")],
    "unit": [("v-low", "caught"), ("k:", "caught")],
    "unread": [("provenance", "caught")],
    "erratum": [("", "caught")],
    "claim": [("", "caught")],
    "nomenclature": [("unit", "caught"), ("meaning", "caught")],
    "label": [("targets", "caught"), ("labels", "caught")],
    "digit": [("v-low", "caught"), ("k:", "precision")],
    "cover-up": [("", "weakened")],
}


@pytest.fixture(scope="module")
def project(registry, tmp_path_factory):  # type: ignore[no-untyped-def]
    source = tmp_path_factory.mktemp("source")
    document = source / "solutions" / "small.md"
    document.parent.mkdir()
    document.write_text(SMALL, encoding="utf-8")
    made = mutation.copy_project(ROOT, document, tmp_path_factory.mktemp("mutants") / "project")
    [base] = mutation.check_documents(made, registry, [None], jobs=1)
    return made, base


@pytest.fixture(scope="module")
def outcomes(project, registry):  # type: ignore[no-untyped-def]
    made, base = project
    exam = read_document(made.document, registry)
    every = mutation.mutants(exam, made.document.read_text("utf-8"), per_class=1000)
    chosen = []
    for kind, wanted in EXPECTED.items():
        for word, _ in wanted:
            chosen.append(next(m for m in every if m.kind == kind and word in m.description))
    twins = [m.twin for m in chosen if m.twin is not None]
    texts = [m.text for m in [*chosen, *twins]]
    checked = dict(zip(texts, mutation.check_documents(made, registry, texts, jobs=1), strict=True))
    return [
        mutation.judge(m, base, checked[m.text], registry, checked[m.twin.text] if m.twin else None)
        for m in chosen
    ]


def test_the_document_itself_verifies(project) -> None:  # type: ignore[no-untyped-def]
    _, base = project
    statuses = {r["id"]: r["status"] for r in base.records}
    assert statuses.pop("answer-v-slip") == "erratum"
    # The relation in 1a's reason is the claim's to test, and bound unchecked.
    (reason,) = (i for i in statuses if i.startswith("relation-1a-"))
    assert statuses.pop(reason) == "unchecked"
    assert statuses and set(statuses.values()) <= {"verified", "input"}, statuses


def test_every_class_is_planted() -> None:
    assert set(EXPECTED) | {"derivation"} == set(mutation.CLASSES)


def test_each_class_comes_to_its_outcome(outcomes) -> None:  # type: ignore[no-untyped-def]
    wanted = [(kind, result) for kind, found in EXPECTED.items() for _, result in found]
    got = [(o.mutant.kind, o.result) for o in outcomes]
    shown = "\n".join(
        f"{o.mutant.kind}: {o.mutant.description}: {o.result}, {o.reason}" for o in outcomes
    )
    assert got == wanted, shown


def test_a_cover_up_is_weakened_and_verify_changed_warns(outcomes) -> None:  # type: ignore[no-untyped-def]
    [cover] = [o for o in outcomes if o.mutant.kind == "cover-up"]
    assert "was verified on the original, now unchecked" in cover.reason


def test_a_survivor_within_precision_shows_its_interval(outcomes) -> None:  # type: ignore[no-untyped-def]
    [met] = [o for o in outcomes if o.result == "precision"]
    assert met.reason == (
        "45.160 stands for [45.1595, 45.1605], the input K is 45.16: they meet on [45.16, 45.16]"
    )


def test_derivation_edits_are_checked_by_the_command_line(project, registry) -> None:  # type: ignore[no-untyped-def]
    made, base = project
    exam = read_document(made.document, registry)
    [edit] = mutation.module_mutants(made.root, registry, exam, count=1)
    path = made.root / "derivations" / "skipping.py"
    source = path.read_text("utf-8")
    typo = mutation.Mutant(
        "derivation",
        "a step named by a typo",
        source.replace("source=weightless,", "source=weightles,", 1),
        (1,),
        module="derivations/skipping.py",
    )
    outcomes = [
        mutation.judge(m, base, c, registry)
        for m, c in zip(
            [edit, typo], mutation.check_modules(made, [edit, typo], jobs=2), strict=True
        )
    ]
    assert [o.result for o in outcomes] == ["caught", "caught"], outcomes
    assert outcomes[1].reason.startswith("derivations refused to load: derivations/skipping.py:"), (
        outcomes[1].reason
    )


def _record(status: str, **fields: object) -> dict[str, object]:
    return {
        "id": "x",
        "kind": "equation",
        "where": "solutions/a.md:5",
        "line": 1,
        "pair": 1,
        "status": status,
        "detail": "",
        **fields,
    }


@pytest.mark.parametrize(
    ("before", "after", "result"),
    [
        (_record("verified"), _record("failed"), "caught"),
        # A check that could not finish found nothing: not caught.
        (
            _record("verified"),
            _record("failed", detail="The check could not finish: it ran past 41 s."),
            "survived",
        ),
        # A relation's new id (a digest of its LaTeX) is paired by its place: failed before.
        (
            _record("failed", id="relation-2b-aaaaaa-1-1", kind="relation"),
            _record("failed", id="relation-2b-bbbbbb-1-1", kind="relation"),
            "survived",
        ),
        (_record("verified"), _record("unchecked"), "weakened"),
        (_record("verified"), _record("input"), "weakened"),
    ],
)
def test_the_judge(project, registry, before, after, result) -> None:  # type: ignore[no-untyped-def]
    _, base = project
    mutant = mutation.Mutant("sign", "planted", "", (5,))
    original = Checked([before], exam=base.exam)
    assert mutation.judge(mutant, original, Checked([after], exam=base.exam), registry).result == (
        result
    )


def test_a_survivor_is_within_precision_only_with_its_intervals(project, registry) -> None:  # type: ignore[no-untyped-def]
    _, base = project
    mutant = mutation.Mutant("answer", "planted", "", (5,))
    number = {"kind": "answer", "claimed_text": "6157", "claimed_interval": [6156.5, 6157.5]}
    original = Checked([_record("verified", **number)], exam=base.exam)
    unproven = Checked([_record("verified", **number)], exam=base.exam)
    assert mutation.judge(mutant, original, unproven, registry).result == "survived"
    proven = Checked(
        [_record("verified", **number, computed_range=[6153.0, 6159.2])], exam=base.exam
    )
    outcome = mutation.judge(mutant, original, proven, registry)
    assert (outcome.result, outcome.reason) == (
        "precision",
        "6157 stands for [6156.5, 6157.5], the recomputation spans [6153, 6159.2]: they meet "
        "on [6156.5, 6157.5]",
    )


def test_the_project_copy_holds_the_derivations_and_the_document(project) -> None:  # type: ignore[no-untyped-def]
    made, _ = project
    assert (made.root / "derivations" / "symbols.py").is_file()
    assert Path(made.document).read_text("utf-8") == SMALL
