"""An answer as a student writes it → its pieces: the points, the numbers (each with how it was
written), the words (a side, a miss, a touch), the faces and the labels (``enters``, ``first``,
``R =``). The answer's part of the one reader (issue 20): the same tokens and front end as every
other field, never ``eval``; :func:`~solver.parse.answer.grammar.parse_answer` is its entry."""

from .grammar import hint, parse_answer
from .pieces import Answer, Piece
from .written import Written, literal, written

__all__ = ["Answer", "Piece", "Written", "hint", "literal", "parse_answer", "written"]
