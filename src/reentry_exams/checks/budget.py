"""What one run may spend on its tasks in all: CPU time, and memory at any one time.

Each task has a deadline of its own (:mod:`.pool`), but a document of many slow blocks
would still keep a run going for as many deadlines (twelve power towers took 398 s). The
run's budget counts the CPU time of every task of the run, over every pool it starts (the
checks, the figures, the simulated cases, the base's checks of ``--changed``), in seconds
of the workers' CPU time as the deadlines do: a busy machine gives the run less of a core,
not less of a chance. Past it, the tasks still running are stopped and the others are not
started: each fails with the reason, and none of them is cached. The memory is shared out:
each of the run's worker processes may take its part of it (at most
:data:`WORKER_MEMORY`), so that the workers of one run together stay within it.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..defaults import DEFAULT_BUDGET, DEFAULT_MEMORY_BUDGET

__all__ = ("WORKER_MEMORY", "Budget")

WORKER_MEMORY = 4 * 1024**3
"""The most memory one worker may take, whatever the budget: a check that needs more fails
alone, the machine lives."""


@dataclass
class Budget:
    """The CPU seconds and bytes of memory a run may spend, and the seconds spent so far."""

    seconds: float = DEFAULT_BUDGET
    """Seconds of CPU time the run's tasks may take together."""
    memory: int = int(DEFAULT_MEMORY_BUDGET * 1024**3)
    """Bytes of memory the run's workers may hold together."""
    spent: float = 0.0

    def left(self, running: float = 0.0) -> float:
        """The seconds left, with ``running`` seconds of tasks not finished yet spent too."""
        return self.seconds - self.spent - running

    def spend(self, seconds: float) -> None:
        self.spent += seconds

    def share(self, workers: int) -> int:
        """The bytes of memory each of ``workers`` processes may take."""
        return min(WORKER_MEMORY, self.memory // max(1, workers))

    @property
    def not_started(self) -> str:
        """Why a task was not started, as a task's stand-in is told (after "it")."""
        return f"was not started: the run's budget of {self.seconds:g} s was spent (--budget)"

    @property
    def stopped(self) -> str:
        """Why a task was stopped before its end."""
        return f"was stopped: the run's budget of {self.seconds:g} s was spent (--budget)"
