"""A batch's rows: each input row with every cell and what the check made of it, and the batch
of them (shared by the batch runner and its report)."""

from __future__ import annotations

from dataclasses import dataclass, field

from .verdict import Verdict

#: statuses of rows that are not marked (so they weigh in no mark and no mean)
NOT_MARKED = ("not read", "over budget", "bad")


@dataclass
class Row:
    """One input row: its line in the file, every cell, and what the check made of it.

    ``status`` is 'right', 'partly', 'wrong'; 'not read' (the answer cannot be read: the
    student is told how to write it, and it is not marked); 'over budget' (it took longer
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


@dataclass
class Batch:
    columns: list[str]
    rows: list[Row] = field(default_factory=list)
    encoding: str = "UTF-8"

    @property
    def exit_code(self) -> int:
        """2 when a row was bad, else 1 when an answer was not right, else 0."""
        if any(r.status == "bad" for r in self.rows):
            return 2
        return 0 if all(r.status == "right" for r in self.rows) else 1
