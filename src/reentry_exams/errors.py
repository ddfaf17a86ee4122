"""The errors reentry-exams raises: one base class, each also a built-in, each pickling.

Checks run on worker processes, so every error may travel back through a pipe:
an error whose constructor takes other arguments than its message defines
``__reduce__`` (as pint's errors do).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from .visible import visible

__all__ = (
    "CheckTimeout",
    "DerivationError",
    "DocumentError",
    "IntegrationError",
    "MathMLError",
    "NewExamError",
    "NumberError",
    "OutputError",
    "ProjectError",
    "ReadingError",
    "ReentryExamsError",
    "RequirementError",
    "UnitError",
)


class ReentryExamsError(Exception):
    """Base class of every error this package raises on purpose."""


def _shortened(text: str, keep: int = 100) -> str:
    """``text`` with its middle cut when long: a line of 20,000 terms is not repeated whole,
    and the end, where a message says what is wrong, stays."""
    if len(text) <= 3 * keep:
        return text
    return f"{text[:keep]} ... [{len(text) - 2 * keep} characters] ... {text[-keep:]}"


class DocumentError(ValueError, ReentryExamsError):
    """A solution document is malformed: syntax, unknown directive, missing unit, ...

    Reads like Jinja's ``TemplateSyntaxError``: file, line, the offending source
    line and what was expected.
    """

    def __init__(
        self,
        path: Path | str,
        line: int,
        message: str,
        source: str | None = None,
        related: tuple[int, ...] = (),
    ) -> None:
        self.path = Path(path)
        self.line = line
        self.message = message
        self.source = source
        self.related = related
        """Other lines the error is about (the block a number was looked for in)."""
        super().__init__(str(self))

    def __str__(self) -> str:
        # Path, message and line are the document's (or its name's): each is shown on its
        # own line, with nothing a terminal or a CI log would act on.
        text = f"{visible(str(self.path))}:{self.line}: {visible(_shortened(self.message))}"
        if self.source is not None and self.source.strip():
            text += f"\n    {visible(_shortened(self.source.strip()))}"
        return text

    def __reduce__(self) -> tuple[Any, ...]:
        return (type(self), (self.path, self.line, self.message, self.source, self.related))


class ReadingError(ValueError, ReentryExamsError):
    """The LaTeX of an equation could not be read safely (parse error or dropped input)."""


class UnitError(ValueError, ReentryExamsError):
    """A unit is not in the grammar or names an unknown unit."""


class NumberError(ValueError, ReentryExamsError):
    """A text is not a plain decimal number, or an expression cannot be evaluated."""


class MathMLError(ValueError, ReentryExamsError):
    """TeX that does not become clean MathML; the message says what is left."""


class OutputError(OSError, ReentryExamsError):
    """The build folder cannot be written safely: a link where a folder of its own should be."""


class ProjectError(ValueError, ReentryExamsError):
    """A folder of the project cannot be read safely: a link where a folder of its own
    should be (:mod:`.cli.project_folders`)."""


class DerivationError(ValueError, ReentryExamsError):
    """A derivation module says something the engine can check is wrong when it loads: a
    step that works on a step that is not there, a formula from a step that is not there."""


class IntegrationError(ArithmeticError, ReentryExamsError):
    """A simulated case's flight left the numbers a float holds (a density past 1e308): the
    message says when, and what went out of range."""


class NewExamError(ValueError, ReentryExamsError):
    """A new exam's skeleton cannot be written: its id is not one, or its files exist."""


class RequirementError(ValueError, ReentryExamsError):
    """What ``init-ci --install`` names is not one pip requirement."""


class CheckTimeout(TimeoutError, ReentryExamsError):
    """A SymPy operation ran past the time limit of its check."""

    def __init__(self, seconds: float) -> None:
        self.seconds = seconds
        super().__init__(str(self))

    def __str__(self) -> str:
        return f"timed out after {self.seconds:g} s"

    def __reduce__(self) -> tuple[Any, ...]:
        return (type(self), (self.seconds,))
