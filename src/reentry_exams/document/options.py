"""Directives as declarative specs: the options each takes, with a converter for each.

As myst-parser's ``option_spec``: a converter turns an option's text into its
value or raises ValueError with what was expected; the reader adds the file and
line. An option given twice, or one the directive does not take, is an error.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .context import Context

__all__ = ("Directive", "Option", "Spec", "parse_options")

_OPTION = re.compile(r"^:(?P<key>[\w.-]+):\s?(?P<value>.*)$")

Converter = Callable[[str], Any]


@dataclass(frozen=True, slots=True)
class Option:
    """One option as written: its converted value, its text and its line."""

    value: Any
    text: str
    line: int


@dataclass(frozen=True)
class Directive:
    """One directive as read: name, argument, options, and the body after the options."""

    name: str
    argument: str
    line: int
    options: Mapping[str, Option]
    body: tuple[tuple[str, int], ...]
    """Each line after the options, with its line number."""

    def get(self, key: str, default: Any = None) -> Any:
        option = self.options.get(key)
        return default if option is None else option.value

    def matching(self, pattern: str) -> list[tuple[re.Match[str], Option]]:
        """The options whose key matches ``pattern`` whole, in the order written."""
        found = ((re.fullmatch(pattern, key), option) for key, option in self.options.items())
        return [(match, option) for match, option in found if match]


@dataclass(frozen=True)
class Spec:
    """What a directive takes and how it is read into the document."""

    name: str
    read: Callable[[Directive, Context], None]
    options: Mapping[str, Converter] = field(default_factory=dict)
    """Option names and their converters."""
    patterns: Mapping[str, Converter] = field(default_factory=dict)
    """Option names given by a pattern (``\\d+`` for ``:1:``), and their converters."""

    def converter(self, key: str) -> Converter | None:
        if key in self.options:
            return self.options[key]
        return next((c for p, c in self.patterns.items() if re.fullmatch(p, key)), None)

    def expected(self) -> str:
        names = [*sorted(self.options), *(f"<{p}>" for p in self.patterns)]
        return ", ".join(names) or "no options"


def parse_options(
    spec: Spec, first: int, lines: list[str], fail: Callable[[int, str], Exception]
) -> tuple[dict[str, Option], tuple[tuple[str, int], ...]]:
    """The leading ``:key: value`` lines of a body starting at line ``first``, and the rest."""
    options: dict[str, Option] = {}
    index = 0
    while index < len(lines) and (match := _OPTION.match(lines[index])):
        key, raw, line = match["key"], match["value"].strip(), first + index
        convert = spec.converter(key)
        if convert is None:
            raise fail(
                line, f"unknown option :{key}: for {{{spec.name}}} (expected {spec.expected()})"
            )
        if key in options:
            raise fail(line, f"option :{key}: is given twice (first at line {options[key].line})")
        try:
            options[key] = Option(convert(raw), raw, line)
        except ValueError as error:
            raise fail(line, f":{key}: {error}") from None
        index += 1
    rest = tuple((content, first + index + offset) for offset, content in enumerate(lines[index:]))
    return options, rest
