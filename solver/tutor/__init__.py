"""The tutor: a student writes the working one line at a time and raysolve judges each line at
once and gives hints on request (``raysolve tutor``, :class:`Tutor` in :mod:`solver.api`)."""

from .course import HintCosts
from .judge import TutorError
from .session import LEVELS, Hint, Reply, Session, Summary, Tutor

__all__ = ["LEVELS", "Hint", "HintCosts", "Reply", "Session", "Summary", "Tutor", "TutorError"]
