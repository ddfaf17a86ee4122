"""What ``init-ci --install`` may name: one pip requirement, and nothing else.

The workflow pip-installs it on every pull request, so it must not be able to add a step
(a line break), reach the shell (``$``, a backquote, ``;`` outside a marker) or GitHub's
expressions (``${{ github.head_ref }}``, which a branch name fills). It is a requirement
of PEP 508 in plain characters: a name with extras and versions (``reentry-exams==1.2``,
``reentry-exams[x]>=1,<2``), ``NAME @ URL`` or a URL alone (``https://``, ``git+https://``,
``git+ssh://``), then an optional ``; marker``. The workflow passes it through ``env:``,
quoted, as one word.
"""

from __future__ import annotations

import re

from ..errors import RequirementError

__all__ = ("requirement",)

_NAME = r"[A-Za-z0-9](?:[A-Za-z0-9._-]*[A-Za-z0-9])?"
_EXTRAS = rf"\[ *{_NAME}(?: *, *{_NAME})* *\]"
_VERSION = r"(?:===|==|!=|<=|>=|~=|<|>) *[A-Za-z0-9.*+!_-]+"
_VERSIONS = rf"{_VERSION}(?: *, *{_VERSION})*"
_URL = r"(?:https|git\+https|git\+ssh)://[A-Za-z0-9._~:/?#@!&=+%,-]+"
_MARKER_NAME = (
    r"(?:python_version|python_full_version|os_name|sys_platform|platform_release"
    r"|platform_system|platform_version|platform_machine|platform_python_implementation"
    r"|implementation_name|implementation_version|extra)"
)
_QUOTED = r"(?:'[A-Za-z0-9._ +!*<>=~,-]*'|\"[A-Za-z0-9._ +!*<>=~,-]*\")"
_SIDE = rf"(?:{_MARKER_NAME}|{_QUOTED})"
_COMPARISON = rf"\(* *{_SIDE} *(?:===|==|!=|<=|>=|~=|<|>| not +in | in ) *{_SIDE} *\)*"
#: An environment marker: comparisons of its names and quoted strings, with and, or.
_MARKER = rf"{_COMPARISON}(?: +(?:and|or) +{_COMPARISON})*"
_REQUIREMENT = re.compile(
    rf"(?:{_NAME}(?: *{_EXTRAS})?(?: *(?:{_VERSIONS}|\({_VERSIONS}\)| @ {_URL}))?|{_URL})"
    rf"(?: *; *{_MARKER})?"
)
_SHAPE = (
    "one pip requirement: a name with versions (reentry-exams==1.2), NAME @ URL or an "
    "https:// or git+https:// URL, with an optional '; marker'"
)


def requirement(spec: str) -> str:
    """``spec`` if it is one pip requirement in plain characters; :class:`RequirementError`
    naming what is wrong otherwise."""
    odd = re.search(r"[^\x21-\x7e ]", spec)
    if odd is not None:
        raise RequirementError(
            f"--install {spec!r}: a line break or another control or non-ASCII character "
            f"({odd.group()!r}) is not part of {_SHAPE}"
        )
    for mark in ("$", "`", "\\"):
        if mark in spec:
            raise RequirementError(
                f"--install {spec!r}: {mark!r} would reach the shell or GitHub's expressions; "
                f"write {_SHAPE}"
            )
    if _REQUIREMENT.fullmatch(spec.strip()) is None:
        raise RequirementError(f"--install {spec!r}: not {_SHAPE}")
    return spec.strip()
