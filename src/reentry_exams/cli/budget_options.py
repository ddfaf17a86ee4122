"""The options that set a run's budget (:mod:`..checks.budget`): ``--budget`` and
``--memory-budget``, each a positive number, with the defaults of :mod:`..defaults`."""

from __future__ import annotations

import argparse
import math

from ..defaults import DEFAULT_BUDGET, DEFAULT_MEMORY_BUDGET

__all__ = ("budget_options",)


def budget_options(command: argparse.ArgumentParser) -> None:
    """Add ``--budget SECONDS`` and ``--memory-budget GB`` to ``command``."""
    command.add_argument(
        "--budget",
        type=_positive,
        default=DEFAULT_BUDGET,
        metavar="SECONDS",
        help="seconds of CPU time all the checks, figures and cases of the run may take "
        f"together (default {DEFAULT_BUDGET:g}); past it, those left fail, saying so",
    )
    command.add_argument(
        "--memory-budget",
        type=_positive,
        default=DEFAULT_MEMORY_BUDGET,
        metavar="GB",
        help="memory the run's checking processes may hold together (default "
        f"{DEFAULT_MEMORY_BUDGET:g} GB; each takes its share, at most 4 GB)",
    )


def _positive(text: str) -> float:
    """A positive, finite number (seconds, GB)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (value > 0 and math.isfinite(value)):
        raise argparse.ArgumentTypeError(f"{text!r}: a positive number is needed")
    return value
