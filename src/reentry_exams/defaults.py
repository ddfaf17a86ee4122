"""The defaults the command line shows before any engine module is imported."""

from __future__ import annotations

import os

__all__ = ("DEFAULT_LIMIT", "FORMATS", "default_jobs")

DEFAULT_LIMIT = 20.0
"""Seconds one SymPy operation (an equivalence, a step, a recomputation) may take."""

FORMATS = ("table", "json", "github", "junit", "sarif")
"""What ``verify --format`` writes (:mod:`.output.formats`)."""


def default_jobs() -> int:
    """The cores this process may use, at most 4."""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return max(1, min(4, cores or 1))
