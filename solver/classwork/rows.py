"""A batch's rows: each input row with every cell and what the check made of it, and the batch
of them (shared by the batch runner and its report)."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..check.verdict import Verdict
from .tally import Tally

#: statuses of rows that are not marked (so they weigh in no mark and no mean)
NOT_MARKED = ("not read", "over budget", "bad", "missing")
#: how a student's repeated answers to one exercise count ([batch] attempts of a course file)
ATTEMPTS = ("best", "last", "first", "mean")


@dataclass(slots=True)
class Row:
    """One input row: its line in the file, every cell, and what the check made of it.

    ``status`` is 'right', 'partly', 'wrong'; 'missing' (the answer cell is blank: no answer,
    which scores 0 and is counted apart); 'not read' (the answer cannot be read: the student is
    told how to write it, and it is not marked); 'over budget' (it took longer
    than its budget); or 'bad' (no such exercise, a cell missing or too long).
    """

    line: int
    cells: dict[str, str]
    student: str
    exercise: str
    answer: str
    status: str = "bad"
    verdict: Verdict | None = None
    error: str | None = None
    feedback: str = ""
    expected: str = ""

    @property
    def marked(self) -> bool:
        return self.status not in NOT_MARKED

    @property
    def counts(self) -> bool:
        """Whether the row weighs in the marks: marked, or missing (as 0)."""
        return self.marked or self.status == "missing"

    @property
    def score(self) -> float:
        return self.verdict.share if self.verdict else 0.0


@dataclass
class Batch:
    """A batch's columns and marks. ``rows`` holds the rows only when they are kept
    (:func:`~solver.classwork.batch.run_batch`); a streamed batch keeps its :class:`Tally` alone."""

    columns: list[str]
    rows: list[Row] = field(default_factory=list)
    encoding: str = "UTF-8"
    attempts: str = "best"  # which of a student's answers to an exercise counts: ATTEMPTS
    tally: Tally = field(default_factory=Tally)
    kept: bool = True  # whether every row is in ``rows``

    def add(self, row: Row, keep: bool = True) -> None:
        """Count ``row`` in (and keep it, if ``keep``)."""
        self.tally.add(row)
        if keep:
            self.rows.append(row)

    @property
    def marks(self) -> Tally:
        """The tally of every row (rebuilt if rows were put in ``rows`` by hand)."""
        if self.rows and self.tally.rows != len(self.rows):
            self.tally = Tally()
            for r in self.rows:
                self.tally.add(r)
        return self.tally

    def counted(self) -> dict[tuple[str, str], float]:
        """One score per (student, exercise) answered, by the attempts rule: the best (the
        default, Moodle's "highest grade"), the last, the first or the mean of the student's
        answers to it; a blank answer (missing) scores 0. Every view reads this."""
        return self.marks.counted(self.attempts)

    @property
    def repeated(self) -> int:
        """How many (student, exercise) pairs were answered more than once."""
        return self.marks.repeated

    @property
    def exit_code(self) -> int:
        """2 when a row was bad, else 1 when an answer was not right, else 0."""
        return self.marks.exit_code
