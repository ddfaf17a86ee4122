"""Every error of the package derives from the one base class and survives a trip through a
pipe (checks run on worker processes), its message intact."""

from __future__ import annotations

import pickle

import pytest

from reentry_exams import errors

INSTANCES = [
    errors.DocumentError("solutions/x.md", 12, "unknown directive {equashun}", "```{equashun}"),
    errors.ReadingError("the parser dropped part of 'x'"),
    errors.UnitError("unknown unit 'furlong'"),
    errors.NumberError("'6.1.5' is not a decimal number"),
    errors.MathMLError("latex2mathml left the TeX command \\foo untranslated"),
    errors.CheckTimeout(20.0),
    errors.OutputError("build is a symbolic link: the build folder must be a folder of its own"),
    errors.NewExamError("solutions/exam-1.md exists already; nothing was written"),
    errors.RequirementError("--install 'x\\ny': not one pip requirement"),
    errors.DerivationError("formula typo.x: its source 'skipping/velocty' names no step"),
    errors.ProjectError("solutions is a symbolic link: solutions/ is read from the project's"),
    errors.IntegrationError("at t = 150.3 s the integration reached an altitude of -3.6e72 m"),
]


def test_every_error_class_is_listed() -> None:
    classes = {
        value
        for value in vars(errors).values()
        if isinstance(value, type)
        and issubclass(value, Exception)
        and value.__module__ == errors.__name__
    }
    assert classes == {type(e) for e in INSTANCES} | {errors.ReentryExamsError}


@pytest.mark.parametrize("error", INSTANCES, ids=lambda e: type(e).__name__)
def test_an_error_pickles_with_its_message(error: Exception) -> None:
    assert isinstance(error, errors.ReentryExamsError)
    again = pickle.loads(pickle.dumps(error))
    assert type(again) is type(error) and str(again) == str(error)
    assert vars(again) == vars(error)
