"""Each inline relation's verdict stands beside it, whether or not a binding is written."""

from __future__ import annotations

import re

from reentry_exams.checks.verdict import Check, Status
from reentry_exams.render.prose import prose_html, prose_latex

#: A searched relation (no binding) before two bound ones, then one more searched: the
#: reader numbers all four, 1 to 4, and so are their checks.
TEXT = (
    r"we obtain $\gamma = 0$ and $\gamma_{F,2} = 15^{\circ}${=input gamma_F}, "
    r"$V_{F,2} = 2805m/s${=@v-exit-2}, then $\gamma = -\gamma_E$, at $V$."
)


def _check(relation: int, status: Status) -> Check:
    return Check(
        id=f"relation-{relation}",
        kind="relation",
        ref="4b",
        where="solutions/x.md:1",
        status=status,
        detail=("x",),
        line=relation,
        pair=1,
    )


CHECKS = (
    _check(1, Status.VERIFIED),
    _check(2, Status.INPUT),
    _check(3, Status.ERRATUM),
    _check(4, Status.FAILED),
)


def test_each_badge_links_its_own_relation_in_html() -> None:
    html = prose_html(TEXT, inline=True, checks=CHECKS)
    badges = re.findall(r'<a class="badge mark (\w+)" href="#check-relation-(\d)">', html)
    assert badges == [("verified", "1"), ("input", "2"), ("erratum", "3"), ("failed", "4")]
    # each right after its own math: the first before the text "and"
    assert html.index("check-relation-1") < html.index(" and ")


def test_each_verdict_follows_its_own_relation_in_latex() -> None:
    latex = prose_latex(TEXT, inline=True, checks=CHECKS)
    marks = re.findall(r"\\ReexRelationVerdict\{(\w+)\}", latex)
    assert marks == ["verified", "input", "erratum", "failed"]
    assert latex.index(r"\ReexRelationVerdict{verified}") < latex.index(" and ")
