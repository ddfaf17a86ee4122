"""A run has a budget: past its CPU time the checks left fail, saying why, instead of
running, and its workers share its memory. Each check's own deadline stays as it was."""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest

from reentry_exams.checks import pool
from reentry_exams.checks.budget import Budget
from reentry_exams.cli import main

from . import harness

CASES = Path(__file__).with_name("cases")
BUDGET = "the run's budget of 4 s was spent (--budget)"


def _towers(count: int) -> str:
    """The power-tower case with ``count`` towers, each a block of its own: each would run
    to its deadline (a C loop no signal stops), 11 s of CPU with ``--time-limit 3``."""
    text = (CASES / "power-tower.md").read_text(encoding="utf-8")
    head = text[: text.index("```{equation} (2)")]
    bases = range(9, 9 - count, -1)
    return head + "".join(
        f"```{{equation}} ({n})\n:1: identity\nV = {b}^{{{b}^{{{b}^{b}}}}}\n```\n\n"
        for n, b in enumerate(bases, start=2)
    )


def test_a_run_past_its_budget_fails_the_checks_left_instead_of_running_them(
    tmp_path: Path,
) -> None:
    (tmp_path / "solutions").mkdir()
    document = tmp_path / "solutions" / "towers.md"
    document.write_text(_towers(6), encoding="utf-8")
    run = harness.build(tmp_path, [document], "--no-pdf", "-j", "1", "--budget", "4")
    assert run.code == 1, run.err
    checks = json.loads((run.build / "towers" / "verification.json").read_text("utf-8"))["checks"]
    towers = [c for c in checks if c["id"].startswith("equation-") and c["id"] != "equation-1-1-1"]
    assert len(towers) == 6
    assert all(c["status"] == "failed" and BUDGET in c["detail"] for c in towers), towers
    # On one process, the tower running when the budget ran out is stopped; the rest never start.
    started = [c for c in towers if "it was stopped" in c["detail"]]
    assert len(started) <= 1
    assert sum("it was not started" in c["detail"] for c in towers) == 6 - len(started)
    assert "ran past" not in json.dumps(towers)  # the budget, not the towers' deadlines


def _burn(seconds: float) -> int:
    """Use ``seconds`` of CPU time."""
    end = time.process_time() + seconds
    while time.process_time() < end:
        pass
    return 1


def test_the_budget_is_the_runs_over_every_pool_it_starts() -> None:
    budget = Budget(seconds=0.5)
    tasks = [pool.Task(lambda: _burn(30), 60.0, lambda why: f"instead: {why}")]
    assert pool.run(tasks, 1, budget=budget) == [
        "instead: was stopped: the run's budget of 0.5 s was spent (--budget)"
    ]
    assert budget.left() <= 0
    later = [pool.Task(lambda: 2, 60.0, lambda why: f"instead: {why}")] * 2
    assert (
        pool.run(later, 2, budget=budget)
        == ["instead: was not started: the run's budget of 0.5 s was spent (--budget)"] * 2
    )


def test_what_a_task_spends_is_counted_and_the_rest_runs() -> None:
    budget = Budget(seconds=60.0)
    tasks = [pool.Task(lambda: _burn(0.3), 60.0, str), pool.Task(lambda: 3, 60.0, str)]
    assert pool.run(tasks, 1, budget=budget) == [1, 3]
    assert 0.25 <= budget.spent < 60  # CPU time is counted in ticks of 0.01 s


def _hoard() -> bytes:
    return b"x" * 1024**3


def test_the_workers_share_the_memory_budget() -> None:
    budget = Budget(memory=1024**3)  # 1 GB for two processes: 0.5 GB each
    tasks = [pool.Task(_hoard, 30.0, lambda why: f"instead: {why}"), pool.Task(lambda: 1, 30, str)]
    assert pool.run(tasks, 2, budget=budget) == ["instead: ran out of its 0.5 GB of memory", 1]


@pytest.mark.parametrize("value", ["0", "-1", "nan", "inf", "lots"])
@pytest.mark.parametrize("option", ["--budget", "--memory-budget"])
def test_a_budget_is_a_positive_number(option: str, value: str, capsys) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(SystemExit) as exit:
        main(["verify", option, value, "no-such.md"])
    assert exit.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].startswith("reentry-exams verify: error: argument ") and option in err[-1]
    assert "Traceback" not in "\n".join(err)
