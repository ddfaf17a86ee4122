"""``reentry-exams new EXAM-ID``: the skeleton of a new solution document, ready to build.

The skeleton has what every document has (the exam directive, the nomenclature, the
inputs), one part with an equation checked against a derivation step, a substituted
number with its inputs, and a cited source with its ``.bib`` entry. It builds with exit
0 as written, so that an author starts from a green build and changes one thing at a time.
"""

from __future__ import annotations

import datetime
import re
from pathlib import Path

from ..atomic import write_file
from ..errors import NewExamError

__all__ = ("new_exam",)

_ID = re.compile(r"[a-z0-9]+(?:-[a-z0-9]+)*")

_DOCUMENT = """\
```{exam}
:course: COURSE CODE Course name
:date: {date}
:title: Exam Solution
:authors: your name
```

```{symbols}
m | m | kg | - | mass of the entry vehicle
g | g | m/s^2 | - | gravitational acceleration
V | V | m/s | t | velocity
V_E | V_E | m/s | - | entry velocity
V_c | V_c | m/s | - | circular velocity
L | L | N | t | lift
D | D | N | t | drag
\\gamma | gamma | rad | t | flight-path angle
\\gamma_E | gamma_E | rad | - | flight-path angle at entry
t | t | s | var | time
h | h | m | t | altitude
r | r | m | t | radial distance
```

```{inputs}
V_E | 8000 m/s | exact | exam data
gamma_E_rad | -0.262 rad | rounded(-15 deg) | the solution's rounding
LD | 1 | exact | exam data
```

# 1 Skipping entry {#1}

## a. {#1a}

Along the flight path, drag and the weight's component slow the vehicle down:

```{equation} (1)
:1: gliding/eom[1]
:cite: lecture-notes
m\\frac{dV}{dt} = -D - mg\\sin(\\gamma)
```

## b. {#1b}

With a lift-to-drag ratio of 1, the velocity at the lowest point of the skip, where the
flight-path angle is zero, follows from the velocity law of the skip:

```{equation} (2)
:1: @v-low | @v-low
V = 8000 \\cdot \\exp\\left(-\\frac{(0 - -0.262rad)}{1}\\right) = 6157m/s
```

```{number} -0.262rad
:id: gamma-entry
:input: gamma_E_rad
```

```{number} 6157m/s
:id: v-low
:formula: skipping.velocity
:with: V_E=V_E, gamma=0 rad, gamma_E=gamma_E_rad, LD=LD
```
"""

_BIBLIOGRAPHY = """\
@misc{lecture-notes,
  author={The lecturer},
  title={Planar equations of motion},
  howpublished={lecture 2 of COURSE CODE Course name, slide 12},
  note={Accessed: {date}}
}
"""


def new_exam(root: Path, exam_id: str) -> list[Path]:
    """Write ``solutions/EXAM-ID.md`` and its ``.bib``; NewExamError when the id is not a
    lower-case, hyphenated name or either file exists (nothing is overwritten)."""
    if not _ID.fullmatch(exam_id):  # not match with $, which lets a final newline by
        raise NewExamError(
            f"{exam_id!r} is not an exam id: lower-case letters and digits, words joined by "
            "hyphens (it names the document and its folder of the site), e.g. ae4870b-2014-01-30"
        )
    folder = root / "solutions"
    paths = [folder / f"{exam_id}.md", folder / f"{exam_id}.bib"]
    existing = [p for p in paths if p.exists()]
    if existing:
        raise NewExamError(f"{existing[0]} exists already; nothing was written")
    today = datetime.date.today().isoformat()  # the exam's own date replaces it
    for path, text in zip(paths, (_DOCUMENT, _BIBLIOGRAPHY), strict=True):
        write_file(path, text.replace("{date}", today))
    return paths
