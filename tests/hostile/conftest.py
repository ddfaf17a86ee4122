"""The hostile suite (make hostile): whole builds of hostile documents, kills, fuzzing.

Marked ``hostile`` and left out of ``make test``, which stays fast; CI runs it as its own step.
"""

from __future__ import annotations

import pytest


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    here = __file__.rsplit("/", 1)[0]
    for item in items:
        if str(item.path).startswith(here):
            item.add_marker(pytest.mark.hostile)
