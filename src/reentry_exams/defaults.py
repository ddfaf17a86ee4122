"""The defaults the command line shows before any engine module is imported."""

from __future__ import annotations

import os

__all__ = (
    "DEFAULT_BUDGET",
    "DEFAULT_LIMIT",
    "DEFAULT_MEMORY_BUDGET",
    "FORMATS",
    "JOBS",
    "default_jobs",
    "jobs_setting_error",
)

DEFAULT_LIMIT = 20.0
"""Seconds one SymPy operation (an equivalence, a step, a recomputation) may take."""

DEFAULT_BUDGET = 600.0
"""Seconds of CPU time all the tasks of one run may take together: ten times a cold build
of 20 exams on the 2-core machine this was sized on (57 s), five minutes of both its cores."""

DEFAULT_MEMORY_BUDGET = 8.0
"""GB of memory the worker processes of one run may hold together: a third of that
machine's 24 GB, which its other work shares; each worker takes its part, at most 4 GB."""

FORMATS = ("table", "json", "github", "junit", "sarif")
"""What ``verify --format`` writes (:mod:`.output.formats`)."""


JOBS = "REENTRY_EXAMS_JOBS"
"""The environment variable that sets the default of ``-j``: the share of the machine a CI
job or a test run gives each command, when several run side by side."""


def _setting() -> int | None:
    wanted = os.environ.get(JOBS, "").strip()
    return int(wanted) if wanted.isdigit() and 0 < int(wanted) <= 64 else None


def jobs_setting_error() -> str | None:
    """What is wrong with ``REENTRY_EXAMS_JOBS``, when it is set to no whole number 1..64."""
    if os.environ.get(JOBS, "").strip() and _setting() is None:
        return f"{JOBS}={os.environ[JOBS]!r} is not a number of processes (1 to 64)"
    return None


def default_jobs() -> int:
    """``REENTRY_EXAMS_JOBS`` when set, else the cores this process may use, at most 4."""
    setting = _setting()
    if setting is not None:
        return setting
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return max(1, min(4, cores or 1))
