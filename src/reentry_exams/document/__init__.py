"""The first stage: a solution document read into the frozen document model.

:func:`read_document` is the only place that raises a :class:`~..errors.DocumentError`:
every structural problem is found here, before any check runs.
"""

from __future__ import annotations

from pathlib import Path

from ..derive.registry import Registry
from ..errors import DocumentError
from ..latex.symbols import SymbolTable
from .arguments import with_named_arguments
from .bibliography import check_citations
from .cases import check_cases
from .context import Context
from .dimensions import check_dimensions
from .ending import with_ending_numbers
from .exam import Exam
from .inferred import with_inferred_numbers
from .math import check_math
from .questions import check_questions
from .quoted import unaccounted_numbers
from .reader import read_blocks
from .references import check_references, derivations_used
from .repeats import with_repeated_numbers
from .source import exam_id, read_source

__all__ = ("read_document",)


def read_document(path: Path, registry: Registry) -> Exam:
    """Read ``path`` into an :class:`Exam`; raise :class:`DocumentError` if it is malformed."""
    source = read_source(path)
    identity = exam_id(path)
    context = Context(path, source.splitlines(), registry)
    read_blocks(context)
    if not context.metadata:
        raise DocumentError(
            path, 1, "the document needs an {exam} directive with :course: and :date:"
        )
    if not context.blocks:
        raise DocumentError(path, 1, "the document has nothing but its {exam}, symbols and inputs")
    check_math(context)  # first: a command TeX must not see is the first thing to say
    context.blocks[:] = with_named_arguments(context.blocks, context.inputs, registry)
    table = SymbolTable(tuple(context.symbols))
    context.blocks[:] = with_ending_numbers(context.blocks, table)
    # Before the references are resolved: a directive may name an inferred number's id.
    context.blocks[:] = with_inferred_numbers(context.blocks, context.inputs)
    context.blocks[:] = with_repeated_numbers(context.blocks, context.inputs)
    check_references(context)
    check_dimensions(context)
    check_cases(context)
    check_questions(context)
    inputs = frozenset(i.name for i in context.inputs)
    for quoted, line in unaccounted_numbers(context.blocks, inputs):
        raise context.error(
            line,
            f"{quoted} is quoted without a {{number}} directive after its block "
            f"(add ```{{number}} {quoted} with its check, or :unchecked: and the reason)",
        )
    bibliography = check_citations(context, path.with_suffix(".bib"))
    return Exam(
        identity,
        path,
        context.metadata,
        table,
        tuple(context.inputs),
        tuple(context.blocks),
        derivations=derivations_used(context),
        bibliography=bibliography,
        cases=tuple(context.cases),
    )
