"""reentry-exams: turn a worked exam solution into a machine-checked solution manual."""

from __future__ import annotations

__all__ = ("__version__",)

__version__ = "0.1.0"
