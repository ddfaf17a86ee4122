"""What the benchmark plants and what it finds: the classes, a mutant, an outcome."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ("ANYWHERE", "CLASSES", "RESULTS", "Mutant", "Outcome")

#: Each class of mutant, by its short name, with its title.
CLASSES = {
    "sign": "a sign flipped in an equation line",
    "symbol": "a declared symbol swapped for another",
    "form": "an exponent changed, a factor 2 added or dropped, a fraction inverted",
    "answer": "a quoted answer changed by 1-5 %",
    "input": "an input changed by 2-5 %",
    "truth": "a true/false answer flipped",
    "relation": "an inline relation of the prose altered",
    "derivation": "a sign, exponent, symbol or constant edited in a derivation step's "
    "result or a formula",
    "unit": "a quoted number's unit changed (m/s -> km/s), in the text and its directive",
    "unread": "a digit changed in a number of a heading, note, caption, table cell or "
    "figure option",
    "erratum": "an erratum's correction replaced by another wrong number",
    "claim": "a claim's statement edited: a negation inserted, a key word swapped",
    "nomenclature": "a nomenclature entry's unit or meaning changed",
    "label": "two equation labels, or two bindings' targets, exchanged",
    "digit": "a quoted number given one more digit, in the text and its directive",
    "cover-up": "a wrong line rebound as unchecked",
}

#: Classes whose mistake any check may see, not only one at a mutated line: an input, a
#: nomenclature entry and a number no directive names are read wherever the document
#: uses them.
ANYWHERE = frozenset({"input", "nomenclature", "unread"})

#: What a judge may find, in the order the report lists them.
RESULTS = ("caught", "weakened", "precision", "equivalent", "survived")


@dataclass(frozen=True)
class Mutant:
    kind: str
    """One of :data:`CLASSES`."""
    description: str
    text: str
    """The whole mutated file: the document, or for a derivation edit the module."""
    lines: tuple[int, ...]
    """The (1-based) lines of the document whose checks say whether it was caught: those it
    changed, and those whose verdict names what it changed (an equation's line for a
    correction of it)."""
    latex: tuple[str, str] | None = None
    """For an equation or relation: the line before and after, to tell an equivalent mutant."""
    input: str | None = None
    """For a changed input: its name, to find the checks that read it."""
    module: str | None = None
    """For a derivation edit: the module it edits, ``derivations/skipping.py``."""
    twin: Mutant | None = None
    """For a cover-up: the same mistake not covered up, checked beside it to show that the
    line it rebinds is wrong."""


@dataclass(frozen=True)
class Outcome:
    mutant: Mutant
    result: str
    """One of :data:`RESULTS`: ``caught``; ``weakened`` (a verdict now checks less: verified
    to unchecked or an input, which only ``verify --changed`` reports); ``precision`` (the
    changed number still meets its recomputation, by the interval shown); ``equivalent``
    (the change says the same); ``survived`` (a hole)."""
    reason: str
