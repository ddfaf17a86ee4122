"""Read a solution document (Markdown with directives) into the frozen document model.

Directives are fenced blocks, ```` ```{name} argument ````, whose body opens with
``:key: value`` option lines. Every error names the file, the line and what was
expected; nothing in a document is ever evaluated as code.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from pathlib import Path

from markdown_it import MarkdownIt

from .errors import DocumentError
from .model import (
    Block,
    ClaimBlock,
    EquationBlock,
    EquationLine,
    Exam,
    FigureBlock,
    Heading,
    Input,
    Location,
    MissingBlock,
    NumberBlock,
    Prose,
)
from .numbers import Number, NumberError
from .quoted import block_lines, unaccounted_numbers
from .reading import forbidden
from .symbols import SymbolEntry, SymbolTable
from .units import Unit, UnitError, parse_unit

__all__ = ("read_document",)

_OPTION = re.compile(r"^:(?P<key>[\w.-]+):\s?(?P<value>.*)$")
_HEADING_ID = re.compile(r"\s*\{#(?P<id>[\w.-]+)\}\s*$")
#: Ids and citation keys end up in anchors, file names and TeX labels: a safe alphabet only.
_NAME = re.compile(r"[A-Za-z0-9][\w.-]*")
_QUANTITY = re.compile(r"^(?P<number>[+-]?\d+(?:\.\d+)?)\s*(?P<unit>.*)$")
_LATEX_UNIT = {r"^o": "deg", r"^{\circ}": "deg", r"^\circ": "deg", r"\text{ m/s}": "m/s"}
_OPTIONS: dict[str, frozenset[str]] = {
    "exam": frozenset({"course", "source", "date", "title", "authors"}),
    "symbols": frozenset(),
    "inputs": frozenset(),
    "number": frozenset(
        {"id", "unit", "formula", "with", "input", "same-as", "unchecked", "erratum"}
    ),
    "claim": frozenset({"answer", "test", "unchecked", "erratum"}),
    "missing": frozenset(),
    "figure": frozenset({"missing", "caption", "plot", "with"}),
}


class _Reader:
    def __init__(self, path: Path, source: str, vocabulary: dict[str, object]) -> None:
        self.path = path
        self.lines = source.splitlines()
        self.vocabulary = vocabulary
        self.metadata: dict[str, str] = {}
        self.symbols: list[SymbolEntry] = []
        self.inputs: list[Input] = []
        self.blocks: list[Block] = []
        self.part = ""
        self.label = ""

    def error(self, line: int, message: str) -> DocumentError:
        source = self.lines[line - 1] if 0 < line <= len(self.lines) else None
        return DocumentError(self.path, line, message, source)

    def at(self, line: int) -> Location:
        return Location(self.path, line)

    # -- directives -----------------------------------------------------------------

    def options(
        self, name: str, first: int, body: list[str]
    ) -> tuple[dict[str, tuple[str, int]], list[tuple[str, int]]]:
        options: dict[str, tuple[str, int]] = {}
        index = 0
        while index < len(body) and (match := _OPTION.match(body[index])):
            key = match["key"]
            allowed = _OPTIONS.get(name)
            if allowed is not None and key not in allowed and name != "equation":
                expected = ", ".join(sorted(allowed)) or "no options"
                raise self.error(
                    first + index, f"unknown option :{key}: for {{{name}}} (expected {expected})"
                )
            options[key] = (match["value"].strip(), first + index)
            index += 1
        rest = [(text, first + index + offset) for offset, text in enumerate(body[index:])]
        return options, rest

    def directive(self, name: str, argument: str, line: int, body: list[str]) -> None:
        handlers: dict[
            str, Callable[[str, int, dict[str, tuple[str, int]], list[tuple[str, int]]], None]
        ] = {
            "exam": self.exam,
            "symbols": self.symbol_rows,
            "inputs": self.input_rows,
            "equation": self.equation,
            "number": self.number,
            "claim": self.claim,
            "missing": self.missing,
            "figure": self.figure,
        }
        if name not in handlers:
            known = ", ".join(sorted(handlers))
            raise self.error(line, f"unknown directive {{{name}}} (expected one of {known})")
        options, rest = self.options(name, line + 1, body)
        handlers[name](argument, line, options, rest)

    def exam(
        self,
        argument: str,
        line: int,
        options: dict[str, tuple[str, int]],
        rest: list[tuple[str, int]],
    ) -> None:
        for key in ("course", "date"):
            if key not in options:
                raise self.error(line, f"{{exam}} needs :{key}:")
        self.metadata = {key: value for key, (value, _) in options.items()}

    def unit(self, text: str, line: int) -> Unit:
        try:
            return parse_unit(_LATEX_UNIT.get(text.strip(), text))
        except UnitError as error:
            raise self.error(line, str(error)) from error

    def symbol_rows(
        self,
        argument: str,
        line: int,
        options: dict[str, tuple[str, int]],
        rest: list[tuple[str, int]],
    ) -> None:
        for text, row in rest:
            if not text.strip():
                continue
            cells = [c.strip() for c in text.split("|")]
            if len(cells) != 5:
                raise self.error(row, "a symbol row is: latex | name | unit | depends | meaning")
            latex, name, unit, depends, meaning = cells
            if forbidden(latex):
                raise self.error(row, f"{latex!r} is a parser artefact and cannot be declared")
            if name not in self.vocabulary:
                raise self.error(
                    row, f"unknown symbol name {name!r} (not in derivations/symbols.py)"
                )
            if not unit:
                raise self.error(row, f"symbol {latex!r} has no unit (write 1 for a pure number)")
            vary = () if depends in ("-", "") else tuple(d.strip() for d in depends.split(","))
            entry = SymbolEntry(
                latex, self.vocabulary[name], meaning, self.unit(unit, row), vary, row
            )
            if any(e.latex == latex for e in self.symbols):
                raise self.error(row, f"symbol {latex!r} is declared twice")
            self.symbols.append(entry)

    def quantity(self, text: str, line: int) -> tuple[Number, Unit]:
        match = _QUANTITY.match(text.strip())
        if match is None:
            raise self.error(line, f"expected a number with its unit, got {text!r}")
        try:
            number = Number(match["number"])
        except NumberError as error:
            raise self.error(line, str(error)) from error
        return number, self.unit(match["unit"] or "1", line)

    def input_rows(
        self,
        argument: str,
        line: int,
        options: dict[str, tuple[str, int]],
        rest: list[tuple[str, int]],
    ) -> None:
        for text, row in rest:
            if not text.strip():
                continue
            cells = [c.strip() for c in text.split("|")]
            if len(cells) != 4:
                raise self.error(row, "an input row is: name | value unit | kind | provenance")
            name, value, kind, provenance = cells
            number, unit = self.quantity(value, row)
            rounds = None
            if match := re.fullmatch(r"rounded\((?P<of>.+)\)", kind):
                rounds, kind = self.quantity(match["of"], row), "rounded"
            if kind not in ("exact", "rounded", "assumed"):
                raise self.error(
                    row, f"input kind {kind!r}: expected exact, rounded(<value unit>) or assumed"
                )
            if not provenance:
                raise self.error(row, f"input {name!r} needs its provenance")
            self.inputs.append(Input(name, number, unit, kind, rounds, provenance, self.at(row)))

    def equation(
        self,
        argument: str,
        line: int,
        options: dict[str, tuple[str, int]],
        rest: list[tuple[str, int]],
    ) -> None:
        label = argument.strip()
        if not re.fullmatch(r"\(.+\)", label):
            raise self.error(
                line, f"an equation needs its number in parentheses, e.g. (8), got {label!r}"
            )
        body = [(text, row) for text, row in rest if text.strip()]
        cite, cite_line = options.pop("cite", (None, 0))
        if cite is not None and not _NAME.fullmatch(cite):
            raise self.error(cite_line, f":cite: {cite!r}: a key of letters, digits, - _ .")
        lines = []
        for number, (latex, row) in enumerate(body, 1):
            binding, _ = options.pop(str(number), ("", 0))
            if not binding:
                raise self.error(
                    row,
                    f"line {number} of {label} has no :{number}: option "
                    "saying what it is checked against",
                )
            corrections: dict[int, str] = {}
            errata: dict[int, str] = {}
            for key in [
                k for k in options if k.startswith((f"correct-{number}-", f"erratum-{number}-"))
            ]:
                value, option_line = options.pop(key)
                kind, _, pair = key.split("-")
                target = corrections if kind == "correct" else errata
                target[int(pair) - 1] = value
            if set(corrections) != set(errata):
                raise self.error(
                    row,
                    f"line {number} of {label}: every :correct-: needs its :erratum-: explanation",
                )
            lines.append(
                EquationLine(
                    latex.strip(),
                    self.at(row),
                    tuple(b.strip() for b in binding.split("|")),
                    corrections,
                    errata,
                )
            )
        if not lines:
            raise self.error(line, f"equation {label} has no LaTeX lines")
        if options:
            key, (_, option_line) = next(iter(options.items()))
            raise self.error(option_line, f"option :{key}: of {label} matches no line")
        self.label = label
        self.blocks.append(EquationBlock(label, tuple(lines), cite, self.at(line)))

    def number(
        self,
        argument: str,
        line: int,
        options: dict[str, tuple[str, int]],
        rest: list[tuple[str, int]],
    ) -> None:
        quoted = argument.strip()
        if not quoted:
            raise self.error(line, "{number} needs the number as written, e.g. ```{number} 6157m/s")
        previous = next((b for b in reversed(self.blocks) if not isinstance(b, NumberBlock)), None)
        context = _text_of(previous)
        if quoted.replace(" ", "") not in context.replace(" ", ""):
            raise self.error(line, f"{quoted!r} does not occur in the block before it")
        match = re.match(r"^[+-]?\d+(?:\.\d+)?", quoted)
        if match is None:
            raise self.error(line, f"{quoted!r} does not start with a number")
        written_unit = quoted[match.end() :].strip()
        unit_text = options["unit"][0] if "unit" in options else written_unit
        if not unit_text:
            raise self.error(
                line, f"{quoted!r} has no unit: write it, or add :unit: (1 for a pure number)"
            )
        if "id" not in options:
            raise self.error(line, "{number} needs an :id:")
        if not _NAME.fullmatch(options["id"][0]):
            raise self.error(
                options["id"][1], f":id: {options['id'][0]!r}: use letters, digits, - _ ."
            )
        kinds = [k for k in ("formula", "input", "same-as", "unchecked") if k in options]
        if len(kinds) != 1:
            raise self.error(
                line, "{number} needs exactly one of :formula:, :input:, :same-as:, :unchecked:"
            )
        arguments = self.with_pairs(options)
        ref = previous.label if isinstance(previous, EquationBlock) else self.part
        self.blocks.append(
            NumberBlock(
                quoted=quoted,
                number=Number(match.group()),
                unit=self.unit(unit_text, line),
                id=options["id"][0],
                ref=ref,
                formula=options.get("formula", (None, 0))[0],
                arguments=arguments,
                input=options.get("input", (None, 0))[0],
                same_as=options.get("same-as", (None, 0))[0],
                unchecked=options.get("unchecked", (None, 0))[0],
                erratum=options.get("erratum", (None, 0))[0],
                location=self.at(line),
            )
        )

    def with_pairs(self, options: dict[str, tuple[str, int]]) -> tuple[tuple[str, str], ...]:
        """The ``name=value`` pairs of ``:with:``."""
        arguments: list[tuple[str, str]] = []
        if "with" in options:
            value, with_line = options["with"]
            for item in filter(None, (p.strip() for p in value.split(","))):
                name, equals, bound = item.partition("=")
                if not equals:
                    raise self.error(with_line, f"expected name=value in :with:, got {item!r}")
                arguments.append((name.strip(), bound.strip()))
        return tuple(arguments)

    def claim(
        self,
        argument: str,
        line: int,
        options: dict[str, tuple[str, int]],
        rest: list[tuple[str, int]],
    ) -> None:
        if ("test" in options) == ("unchecked" in options):
            raise self.error(line, "{claim} needs exactly one of :test: and :unchecked:")
        reason = "\n".join(text for text, _ in rest).strip()
        self.blocks.append(
            ClaimBlock(
                argument.strip(),
                options.get("answer", ("", 0))[0],
                reason,
                options.get("test", (None, 0))[0],
                options.get("unchecked", (None, 0))[0],
                options.get("erratum", (None, 0))[0],
                self.at(line),
            )
        )

    def missing(
        self,
        argument: str,
        line: int,
        options: dict[str, tuple[str, int]],
        rest: list[tuple[str, int]],
    ) -> None:
        self.blocks.append(MissingBlock("\n".join(t for t, _ in rest).strip(), self.at(line)))

    def figure(
        self,
        argument: str,
        line: int,
        options: dict[str, tuple[str, int]],
        rest: list[tuple[str, int]],
    ) -> None:
        name = argument.strip()
        if not re.fullmatch(r"[a-z0-9][a-z0-9-]*", name):
            raise self.error(
                line, f"{{figure}} needs a name of lowercase letters, digits and -, got {name!r}"
            )
        if "plot" not in options and "missing" not in options:
            raise self.error(line, "{figure} needs :plot: module.name, or :missing: and the reason")
        self.blocks.append(
            FigureBlock(
                name,
                options.get("missing", (None, 0))[0],
                self.at(line),
                plot=options.get("plot", (None, 0))[0],
                arguments=self.with_pairs(options),
                caption=options.get("caption", ("", 0))[0],
            )
        )

    # -- the whole document ---------------------------------------------------------

    def read(self) -> None:
        tokens = MarkdownIt("commonmark").parse("\n".join(self.lines))
        index = 0
        while index < len(tokens):
            token = tokens[index]
            if token.level != 0 or token.map is None:
                index += 1
                continue
            start, end = token.map
            line = start + 1
            if token.type == "fence" and token.info.startswith("{"):
                match = re.match(r"\{(?P<name>[\w-]+)\}\s*(?P<arg>.*)", token.info)
                if match is None:
                    raise self.error(line, f"malformed directive {token.info!r}")
                closing = self.lines[end - 1].strip() if end - 1 < len(self.lines) else ""
                if not closing.startswith("```") or end - 1 == start:
                    raise self.error(line, f"directive {{{match['name']}}} is not closed with ```")
                self.directive(match["name"], match["arg"], line, token.content.splitlines())
            elif token.type == "heading_open":
                inline = tokens[index + 1].content
                found = _HEADING_ID.search(inline)
                if found is None:
                    raise self.error(line, "a heading needs an id, e.g. '## a. {#2a}'")
                text = inline[: found.start()].strip()
                self.part = found["id"]
                self.blocks.append(Heading(int(token.tag[1]), text, found["id"], self.at(line)))
            elif token.type.endswith("_open") or token.type in (
                "fence",
                "code_block",
                "hr",
                "html_block",
            ):
                self.blocks.append(Prose("\n".join(self.lines[start:end]), self.at(line)))
            index += 1


def _text_of(block: Block | None) -> str:
    return "" if block is None else "\n".join(text for text, _ in block_lines(block))


def read_document(path: Path, vocabulary: dict[str, object]) -> Exam:
    """Read ``path`` into an :class:`Exam`; raise :class:`DocumentError` if it is malformed."""
    try:
        source = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as error:
        raise DocumentError(path, 1, f"not UTF-8 text ({error.reason})") from error
    reader = _Reader(path, source, vocabulary)
    reader.read()
    if not reader.metadata:
        raise DocumentError(
            path, 1, "the document needs an {exam} directive with :course: and :date:"
        )
    exam = Exam(
        path.stem,
        path,
        reader.metadata,
        SymbolTable(tuple(reader.symbols)),
        tuple(reader.inputs),
        tuple(reader.blocks),
    )
    _check_references(reader, exam)
    for quoted, line in unaccounted_numbers(exam.blocks):
        raise reader.error(
            line,
            f"{quoted} is quoted without a {{number}} directive after its block "
            f"(add ```{{number}} {quoted} with its check, or :unchecked: and the reason)",
        )
    return exam


def _check_anchors(reader: _Reader, exam: Exam) -> None:
    """Each heading id, equation number, figure name and claim part at most once: the report
    gives each its own anchor."""
    first: dict[tuple[str, str], int] = {}
    for block in exam.blocks:
        if isinstance(block, Heading):
            key = ("heading id", block.anchor)
        elif isinstance(block, EquationBlock):
            key = ("equation", block.label)
        elif isinstance(block, FigureBlock):
            key = ("figure", block.name)
        elif isinstance(block, ClaimBlock):
            key = ("claim", block.part)
        else:
            continue
        line = block.location.line
        if key in first:
            raise reader.error(line, f"{key[0]} {key[1]} is already used at line {first[key]}")
        first[key] = line


def _check_references(reader: _Reader, exam: Exam) -> None:
    """Every id unique, every :with:, :input: and :same-as: naming something declared."""
    _check_anchors(reader, exam)
    seen: dict[str, int] = {}
    for block in exam.blocks:
        if isinstance(block, FigureBlock):
            _check_arguments(reader, exam, block.arguments, block.location.line, seen)
        if not isinstance(block, NumberBlock):
            continue
        line = block.location.line
        if block.id in seen:
            raise reader.error(
                line, f"number id {block.id!r} is already used at line {seen[block.id]}"
            )
        seen[block.id] = line
        if block.input is not None and exam.input(block.input) is None:
            raise reader.error(line, f"undeclared input {block.input!r} (declare it in {{inputs}})")
        if block.same_as is not None and block.same_as not in seen:
            raise reader.error(line, f":same-as: {block.same_as!r} names no earlier number")
        _check_arguments(reader, exam, block.arguments, line, seen)


def _check_arguments(
    reader: _Reader,
    exam: Exam,
    arguments: tuple[tuple[str, str], ...],
    line: int,
    seen: dict[str, int],
) -> None:
    for name, bound in arguments:
        if bound.startswith("@"):
            if bound[1:] not in seen:
                raise reader.error(line, f"{name}={bound}: no earlier number has id {bound[1:]!r}")
        elif not re.match(r"^[+-]?\d", bound) and exam.input(bound) is None:
            raise reader.error(
                line, f"{name}={bound}: undeclared input {bound!r} (declare it in {{inputs}})"
            )
