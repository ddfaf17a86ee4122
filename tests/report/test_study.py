"""The parts of the study view, gathered from a hand-made document: which blocks open a part,
what each holds, and where its question goes."""

from __future__ import annotations

from reentry_exams.document import read_document
from reentry_exams.report.model import Entry
from reentry_exams.report.study import StudyPart, study_items

BODY = """Opening words of the section, in no part.

```{claim} 1a
:answer: False
:unchecked: no formula
```

A remark after the claim, part of its answer.

```{question} 1a
True or false: the speed is constant.
```

## b. {#1b}

The speed is what it was.

```{question}
What is the speed?
```

# 2 Conclusion {#2}

A closing remark.

# 3 Descent {#3}

```{question}
Why does it slow down?
```

Drag.
"""


def _items(write_doc, registry) -> tuple[Entry | StudyPart, ...]:  # type: ignore[no-untyped-def]
    exam = read_document(write_doc(BODY), registry)
    return study_items([Entry(block) for block in exam.blocks])


def _kinds(entries: tuple[Entry, ...]) -> list[str]:
    return [e.kind for e in entries]


def test_parts_are_lettered_headings_claims_outside_them_and_asked_sections(
    write_doc, registry
) -> None:  # type: ignore[no-untyped-def]
    items = _items(write_doc, registry)
    parts = [i for i in items if isinstance(i, StudyPart)]
    assert [p.id for p in parts] == ["1a", "1b", "3"]
    claim, lettered, asked = parts
    # a claim under a section heading: a part of its own, with what follows it
    assert claim.heading is None and _kinds(claim.answers) == ["claim", "prose"]
    # a question comes first, wherever the part writes it
    assert claim.question is not None and claim.question.block.text.startswith("True or false")
    assert lettered.heading is not None and lettered.question is not None
    assert _kinds(lettered.answers) == ["prose"]
    assert asked.heading is not None and _kinds(asked.answers) == ["prose"]
    # what stands in no part is left as it stands, in order: no question among it
    loose = [i.kind for i in items if isinstance(i, Entry)]
    assert loose == ["heading", "prose", "heading", "prose"]


def test_a_part_hides_only_what_it_has(write_doc, registry) -> None:  # type: ignore[no-untyped-def]
    parts = [i for i in _items(write_doc, registry) if isinstance(i, StudyPart)]
    # no checks were attached: nothing to hide, so no "Try it first"
    assert not any(p.hides for p in parts) and [p.anchor for p in parts] == [
        "answers-1a",
        "answers-1b",
        "answers-3",
    ]
