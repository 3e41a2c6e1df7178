"""A line of working as a student writes it → its structure and values: the working's part of the
one reader. :func:`read_line` finds a line's chains (``head = member = …``), labels and runs of
words on the project's tokens; :class:`Line` reads a span into values with names bound
(:class:`WorkParser`, never ``eval``); :func:`places_of` and :func:`written_at` say how each
number was written, as the answer reader says it (:class:`~solver.parse.answer.Written`)."""

from ..answer.vocabulary import T_ENTRY, T_EXIT
from .names import (
    DERIVED,
    SCALARS,
    T_NAMED,
    VECTORS,
    NamedVec,
    WorkParser,
    canon,
    is_math_name,
)
from .read import (
    Chain,
    Label,
    Line,
    Places,
    Span,
    Words,
    component_texts,
    places_of,
    read_line,
    written_at,
    written_of,
)
from .text import BarError, Prepared, phrase, prepare

__all__ = [
    "DERIVED",
    "SCALARS",
    "T_ENTRY",
    "T_EXIT",
    "T_NAMED",
    "VECTORS",
    "BarError",
    "Chain",
    "Label",
    "Line",
    "NamedVec",
    "Places",
    "Prepared",
    "Span",
    "Words",
    "WorkParser",
    "canon",
    "component_texts",
    "is_math_name",
    "phrase",
    "places_of",
    "prepare",
    "read_line",
    "written_at",
    "written_of",
]
