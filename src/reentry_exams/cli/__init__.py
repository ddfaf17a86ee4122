"""The command line: ``reentry-exams verify``, ``build`` and ``serve``."""

from __future__ import annotations

from .main import main

__all__ = ("main",)
