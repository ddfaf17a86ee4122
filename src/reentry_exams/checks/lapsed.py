"""Checks that the base's version of a document made and this version no longer makes.

``verify --changed=REF`` checks REF's version of each changed document too, and compares:
a check that REF's version verified (or found an erratum in, or failed, or took as an
input) and that this version leaves ``unchecked`` has lapsed, and so has one REF's version
verified (or found an erratum in) that this version takes as an ``input``. A wrong line
rebound as ``unchecked`` passes every check; this is how a reviewer hears of it. (A check
that failed on REF and is an input now is not said: that is how a quoted input whose value
was wrong reads once it is put right.)

Checks are matched by their id, their kind and their label, never by a line number: an
edit above a line moves it without changing what it is.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass

from .verdict import Check, Status

__all__ = ("Lapsed", "lapsed")

_LAPSES = {
    Status.UNCHECKED: {Status.VERIFIED, Status.ERRATUM, Status.FAILED, Status.INPUT},
    Status.INPUT: {Status.VERIFIED, Status.ERRATUM},
}
"""For a status now, the statuses on the base from which it is a lapse."""


@dataclass(frozen=True, slots=True)
class Lapsed:
    """A check this version leaves unchecked, or takes as an input, that the base checked."""

    check: Check
    """The check as it is now: ``unchecked`` or ``input``."""
    was: Status
    """Its verdict in the base's version of the document."""
    base: str
    """The base as the reader knows it: ``main``, ``origin/main``, a commit's short hash."""

    @property
    def change(self) -> str:
        """``was verified on main, now unchecked``."""
        was = {
            Status.VERIFIED: f"was verified on {self.base}",
            Status.ERRATUM: f"was an erratum on {self.base} (its correction verified)",
            Status.FAILED: f"failed on {self.base}",
            Status.INPUT: f"was checked against the inputs table on {self.base}",
        }[self.was]
        now = "unchecked" if self.check.status is Status.UNCHECKED else "an input"
        return f"{was}, now {now}"


def lapsed(before: Iterable[Check], now: Iterable[Check], base: str) -> list[Lapsed]:
    """The checks of ``now`` that check less than the check of the same id in ``before``
    (the base's verdicts), in the order of ``now``. An id the base has twice is ambiguous,
    and a check whose kind or label differs is another check: neither is compared."""
    before = list(before)
    seen = Counter(check.id for check in before)
    known = {check.id: check for check in before if seen[check.id] == 1}
    found = []
    for check in now:
        old = known.get(check.id)
        if old is None or (old.kind, old.ref) != (check.kind, check.ref):
            continue
        if old.status in _LAPSES.get(check.status, ()):
            found.append(Lapsed(check, old.status, base))
    return found
