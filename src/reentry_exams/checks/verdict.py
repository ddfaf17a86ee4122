"""Verdicts: one :class:`Check` per equation, step, quoted number, claim and plotted figure."""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from enum import StrEnum
from typing import Any

from ..latex.text import Math, Text, dollars

__all__ = ("Check", "Status")


class Status(StrEnum):
    VERIFIED = "verified"
    """The document agrees with the recomputation or the derivation."""
    ERRATUM = "erratum"
    """The document is wrong, and the correction verifies."""
    INPUT = "input"
    """A value the solution takes from data: shown with its provenance, not counted as verified."""
    UNCHECKED = "unchecked"
    """Nothing to check, with the reason."""
    FAILED = "failed"
    """A broken step, an unrecorded disagreement, a misreading, or a check that timed out."""

    def counted(self, number: int) -> str:
        """``"13 errata"``, ``"1 erratum"``, ``"11 inputs"``, ``"0 failed"``."""
        plural = {"erratum": "errata", "input": "inputs"}.get(self.value, self.value)
        return f"{number} {self.value if number == 1 else plural}"


@dataclass(frozen=True, slots=True)
class Check:
    """One verdict, as it goes into verification.json."""

    id: str
    """Built from the kind, the document's labels and a position within a block (or, for an
    inline relation, a digest of its LaTeX), never from a line of the file: text inserted
    above renames no check. Each is its own within an exam."""
    kind: str
    """``equation``, ``relation``, ``step``, ``answer``, ``claim`` or ``figure``."""
    ref: str
    """The document's label: ``(28)``, ``2d``, ``derivation/step`` for a step, a figure's
    name."""
    where: str
    """``solutions/<file>:<line>``, or ``derivations/<module>`` for a step."""
    status: Status
    detail: Text
    """Why, in a sentence, its math as :class:`Math` segments."""
    block: str | None = None
    """The anchor of the document block it checks (None for a derivation step)."""
    line: int | None = None
    """Index (1-based) of the line within a multi-line equation, or of an inline relation
    among the relations of its block of prose."""
    pair: int | None = None
    """Index (1-based) of the equation within a chain ``a = b = c`` on one line."""
    latex: str | None = None
    parsed: str | None = None
    dimension: str | None = None
    """For an equation: the dimension its sides share, named (``a speed (m/s)``)."""
    corrected: str | None = None
    corrected_unit: str | None = None
    """The unit ``corrected`` is written in, when it is not :attr:`unit` (``35.39`` km for a
    number quoted in m whose last digits its inputs do not decide)."""
    changes: str | None = None
    """For an equation erratum: what differs between the line and its correction."""
    claimed: float | None = None
    claimed_text: str | None = None
    claimed_interval: tuple[float, float] | None = None
    computed: float | None = None
    computed_range: tuple[float, float] | None = None
    unit: str | None = None
    derivation: str | None = None
    """The derivation the check rests on (``gliding``)."""
    step: str | None = None
    """The derivation step (``derivation/step``) a line is checked against, or that a
    number's formula comes from."""
    formula: str | None = None
    """The formula (``module.name``) a quoted number is recomputed with."""
    inputs: tuple[dict[str, str], ...] = ()
    """What a recomputation used, or a figure is drawn with, one ``{symbol, value, unit, kind,
    source_ref}`` each (for a figure, ``symbol`` is the plot's keyword)."""

    @property
    def corrected_text(self) -> str | None:
        """``corrected`` as a sentence says it: with its own unit, when it has one."""
        if self.corrected is None or self.corrected_unit is None:
            return self.corrected
        return f"{self.corrected} {self.corrected_unit}"

    @property
    def place(self) -> tuple[str, int | None]:
        """``where`` as (file, line); no line for a derivation step."""
        path, _, line = self.where.rpartition(":")
        return (path, int(line)) if path and line.isdigit() else (self.where, None)

    def as_json(self) -> dict[str, object]:
        """The check as verification.json has it: the detail one string, math between ``$``."""
        data = {f.name: getattr(self, f.name) for f in fields(self) if f.name != "block"}
        data["status"] = str(self.status)
        data["detail"] = dollars(self.detail)
        for name in ("claimed_interval", "computed_range"):
            if data[name] is not None:
                data[name] = list(data[name])
        data["inputs"] = list(self.inputs)
        return data

    def as_record(self) -> dict[str, object]:
        """Everything, the detail's segments included (the cache's form)."""
        data = asdict(self)
        data["status"] = str(self.status)
        data["detail"] = [s if isinstance(s, str) else {"math": s.latex} for s in self.detail]
        return data

    @classmethod
    def from_record(cls, data: dict[str, Any]) -> Check:
        """The inverse of :meth:`as_record`."""
        values = dict(data)
        values["status"] = Status(values["status"])
        values["detail"] = tuple(
            s if isinstance(s, str) else Math(s["math"]) for s in values["detail"]
        )
        for name in ("claimed_interval", "computed_range"):
            if values.get(name) is not None:
                values[name] = tuple(values[name])
        values["inputs"] = tuple(values.get("inputs", ()))
        return cls(**values)
